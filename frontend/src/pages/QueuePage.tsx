// Queue: every job (training, evaluation, watch rollout, video) with its place in line;
// cancel any of them, move queued ones up or down by priority.
import { useState } from "react";
import { api, unwrap, type ApiError } from "../api/client";
import { useApi } from "../api/hooks";
import type { QueueJob } from "../api/types";
import { useAuth } from "../auth";
import { EmptyState, Modal, Segmented, SkeletonRows, StatusBadge } from "../components/ui";
import { ErrorBanner } from "../components/ErrorBanner";
import { relativeTime } from "../lib/format";
import { Link, navigate, useLocation, withQuery } from "../router";

type View = "active" | "ended";
const ENDED = ["succeeded", "failed", "cancelled"] as const;
const PURPOSE: Record<QueueJob["purpose"], string> = {
  train: "training", evaluate: "evaluation", watch: "watch rollout", video: "video",
};

function what(j: QueueJob): string {
  if (j.purpose === "video") return `video #${j.video_id}`;
  if (j.evaluation_id != null) return `${PURPOSE[j.purpose]} #${j.evaluation_id}`;
  return PURPOSE[j.purpose];
}

export function QueuePage() {
  const { path, query } = useLocation();
  const { withToken } = useAuth();
  const view: View = query.get("view") === "ended" ? "ended" : "active";
  const [confirm, setConfirm] = useState<QueueJob | null>(null);
  const [notice, setNotice] = useState<{ kind: "ok" | "error"; text: string } | null>(null);
  const jobs = useApi(`queue:${view}`, () => unwrap(api.GET("/api/jobs", {
    params: { query: { state: view === "ended" ? [...ENDED] : undefined, limit: 500 } },
  })), 2000);
  const now = jobs.at ?? Date.now();
  const items = jobs.data?.items ?? [];

  const act = async (label: string, call: () => Promise<unknown>) => {
    try {
      await withToken(call);
      setNotice({ kind: "ok", text: label });
    } catch (exc) {
      setNotice({ kind: "error", text: (exc as ApiError).message });
    }
    jobs.reload();
  };
  const cancel = (j: QueueJob) => act(`Job #${j.id} cancelled${j.kind === "train" && j.state === "running" ? " (its worker stops at its next heartbeat, after a checkpoint)" : ""}.`,
    () => unwrap(api.POST("/api/jobs/{job_id}/cancel", { params: { path: { job_id: j.id } } })));
  const bump = (j: QueueJob, by: number) => act(`Job #${j.id} now has priority ${j.priority + by}.`,
    () => unwrap(api.PATCH("/api/jobs/{job_id}", { params: { path: { job_id: j.id } }, body: { priority: Math.max(-100, Math.min(100, j.priority + by)) } })));

  const running = items.filter((j) => j.state === "running").length;
  const queued = items.filter((j) => j.state === "queued").length;
  return (
    <section className="stack">
      <div className="page-head">
        <h1>Queue</h1>
        <span className="live"><i className={jobs.error ? "live-dot down" : "live-dot"} />
          {view === "active" ? `${running} running · ${queued} queued` : `${jobs.data?.total ?? 0} ended jobs`}</span>
        <div className="grow" />
        <Segmented<View> label="Jobs shown" value={view} onChange={(v) => navigate(withQuery(path, query, { view: v === "active" ? null : v }), { replace: true })}
          options={[{ value: "active", label: "Queued and running" }, { value: "ended", label: "Ended" }]} />
      </div>
      <p className="muted small">
        Workers take the kinds in turn (training, evaluations, videos), highest priority first, oldest first within a kind;
        a cancelled evaluation or video leaves nothing half-written, a cancelled training keeps its last checkpoint and can be resumed.
      </p>
      {notice && (
        <div className={`banner ${notice.kind === "ok" ? "banner-ok" : "banner-error"}`} role="status">
          {notice.text} <button type="button" className="link-button" onClick={() => setNotice(null)}>Dismiss</button>
        </div>
      )}
      {jobs.error && <ErrorBanner error={jobs.error} at={jobs.at} onRetry={jobs.reload} />}
      {!jobs.loading && items.length === 0 ? (
        <EmptyState title={view === "active" ? "Nothing queued or running" : "No ended jobs"}
          action={<Link className="button primary" to="/launch">Launch</Link>}>
          Training, evaluations, watch rollouts and videos appear here while they wait and run.
        </EmptyState>
      ) : (
        <div className="table-wrap">
          <table className="data-table queue-table" data-testid="queue-table">
            <thead><tr>
              <th className="num">#</th><th>Job</th><th>Run</th><th>State</th><th>Worker</th><th>Age</th>
              <th>Progress</th><th className="num">Priority</th><th>Note</th><th />
            </tr></thead>
            <tbody>
              {jobs.loading && !jobs.data ? <SkeletonRows rows={4} cols={10} /> : items.map((j) => (
                <tr key={j.id} data-testid={`job-${j.id}`}>
                  <td className="num" title="Place in line: 1 is claimed next">{j.position ?? "–"}</td>
                  <td>#{j.id} · {what(j)}</td>
                  <td><Link to={`/runs/${j.run_id}`}>#{j.run_id}</Link> <span className="muted small">{j.run_name ?? j.label}</span></td>
                  <td><StatusBadge status={j.state} />{j.cancel_requested && j.state === "running" ? <span className="tag">cancelling</span> : null}</td>
                  <td>{j.worker ?? "–"}</td>
                  <td className="muted" title={j.created_at}>{relativeTime(j.created_at, now)}</td>
                  <td>{j.progress != null ? `${(j.progress * 100).toFixed(0)}%` : "–"}</td>
                  <td className="num">
                    {j.state === "queued" ? (
                      <span className="row gap">
                        <button type="button" className="icon-button" aria-label={`Raise job ${j.id}`} title="Raise priority" onClick={() => void bump(j, 1)}>▲</button>
                        <span>{j.priority}</span>
                        <button type="button" className="icon-button" aria-label={`Lower job ${j.id}`} title="Lower priority" onClick={() => void bump(j, -1)}>▼</button>
                      </span>
                    ) : j.priority}
                  </td>
                  <td className="error-cell" title={j.waiting ?? j.error ?? undefined}>{j.waiting ?? j.error ?? ""}</td>
                  <td>{(j.state === "queued" || j.state === "running") && !j.cancel_requested && (
                    <button type="button" className="danger-ghost" onClick={() => setConfirm(j)}>Cancel</button>
                  )}</td>
                </tr>
              ))}
            </tbody>
          </table>
        </div>
      )}
      {confirm && (
        <Modal title={`Cancel job #${confirm.id}`} onClose={() => setConfirm(null)}>
          <p>
            {confirm.kind === "train"
              ? confirm.state === "running" ? "The training stops at its worker's next heartbeat, after a checkpoint; it can be resumed." : "The run has not started; it ends at once."
              : `The ${PURPOSE[confirm.purpose]} ends at once; ${confirm.state === "running" ? "its worker stops within the episodes or frames at hand, and " : ""}whatever its worker had uploaded for it is removed.`}
          </p>
          <div className="row gap">
            <button type="button" className="danger" onClick={() => { const j = confirm; setConfirm(null); void cancel(j); }}>Cancel job</button>
            <button type="button" onClick={() => setConfirm(null)}>Keep it</button>
          </div>
        </Modal>
      )}
    </section>
  );
}
