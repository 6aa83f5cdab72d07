// Run: status, progress and errors; curves; evaluations; checkpoints; config; job attempts.
import { useState } from "react";
import { api, unwrap, type ApiError } from "../api/client";
import { useApi } from "../api/hooks";
import { latestOf, speedOf } from "../api/latest";
import { TERMINAL, type RunPublic } from "../api/types";
import { useAuth } from "../auth";
import { EvaluateDialog } from "../components/EvaluateDialog";
import { ConfigDiff, DeleteDialog, InlineText, ResumeDialog, Tags, patchRun } from "../components/Tracker";
import { EvaluationList } from "../components/EvaluationList";
import { RunCurves } from "../components/RunCurves";
import { SideBySide } from "../components/SideBySide";
import { ReplayVideos } from "../components/VideoExport";
import { ViewerEmbed } from "../components/ViewerEmbed";
import { ArchTag, EmptyState, Modal, ProgressBar, Spinner, StatusBadge, Tabs, Time } from "../components/ui";
import { ErrorBanner } from "../components/ErrorBanner";
import { bytes, compactSteps, duration, etaSeconds, fixed, num } from "../lib/format";
import { catalog, taskName } from "../lib/archs";
import { defaultSteps, fieldDefault } from "../lib/spec";
import { Link, navigate, useLocation, withQuery } from "../router";

type Tab = "curves" | "watch" | "evaluations" | "checkpoints" | "config" | "jobs";

/** Milestone checkpoints (the engine keeps one every `checkpoint_every` steps). */
const MILESTONE = /^checkpoints\/step-\d+\.pt$/;

function Checkpoints({ run, onEvaluate }: { run: RunPublic; onEvaluate: (step: number) => void }) {
  const arts = useApi(`arts:${run.id}`, () => unwrap(api.GET("/api/runs/{run_id}/artifacts", { params: { path: { run_id: run.id } } })),
    TERMINAL.has(run.status) ? null : 10000);
  if (arts.loading) return <Spinner label="Loading checkpoints" />;
  if (arts.error && !arts.data) return <ErrorBanner error={arts.error} onRetry={arts.reload} />;
  const list = (arts.data ?? []).filter((a) => a.kind !== "replay" || a.evaluation_id == null);
  if (list.length === 0) return <EmptyState title="No checkpoints yet">The worker uploads a checkpoint as training goes and at the end.</EmptyState>;
  return (
    <table className="data-table">
      <thead><tr><th>File</th><th>Kind</th><th className="num">Step</th><th className="num">Size</th><th>Uploaded</th><th>SHA-256</th><th /></tr></thead>
      <tbody>
        {list.map((a) => (
          <tr key={a.id}>
            <td><code>{a.name}</code></td>
            <td>{a.kind}</td>
            <td className="num">{a.step != null ? compactSteps(a.step) : "–"}</td>
            <td className="num">{bytes(a.size)}</td>
            <td><Time iso={a.created_at} /></td>
            <td><code className="muted small" title={a.sha256}>{a.sha256.slice(0, 12)}…</code></td>
            <td className="row gap">
              <a href={`/api/artifacts/${a.id}`} download>Download</a>
              {a.step != null && (MILESTONE.test(a.name) || (a.name === "checkpoints/latest.pt" && run.status === "succeeded")) && (
                <button type="button" className="link-button" data-testid={`evaluate-checkpoint-${a.step}`}
                  title="Evaluate this checkpoint (now, also while the run trains)" onClick={() => onEvaluate(a.step as number)}>Evaluate…</button>
              )}
            </td>
          </tr>
        ))}
      </tbody>
    </table>
  );
}

/** Nested config objects as dotted keys (``ppo.lr``), lists kept whole. */
function flatten(cfg: Record<string, unknown>, prefix = ""): Record<string, unknown> {
  const out: Record<string, unknown> = {};
  for (const [k, v] of Object.entries(cfg)) {
    if (v && typeof v === "object" && !Array.isArray(v)) Object.assign(out, flatten(v as Record<string, unknown>, `${prefix}${k}.`));
    else out[prefix + k] = v;
  }
  return out;
}

type Provenance = {
  versions?: Record<string, string | null>;
  git?: { commit?: string | null; dirty?: boolean | null };
  python?: string; cpu?: { model?: string; cores?: number | null }; os?: string;
  backend?: string; device?: string; gpu?: string | null;
};

/** "AMD EPYC 7B13, 16 cores; mujoco on cpu; MuJoCo 3.3.5": the machine a run trained on. */
export function trainedOn(p: Provenance | null | undefined): string {
  if (!p) return "a machine that did not record itself";
  const cpu = p.cpu?.model ? `${p.cpu.model}${p.cpu.cores ? `, ${p.cpu.cores} cores` : ""}` : "an unknown CPU";
  const dev = `${p.backend ?? "mujoco"} on ${p.gpu ?? p.device ?? "cpu"}`;
  const mj = p.versions?.mujoco ? `; MuJoCo ${p.versions.mujoco}` : "";
  return `${cpu}; ${dev}${mj}`;
}

/** "imported from http://lab:8000 run #12" or "imported from node7:/runs/dec_s0". */
export function importedFrom(o: Record<string, unknown>): string {
  const where = o.service ? `${String(o.service)}${o.run_id != null ? ` run #${String(o.run_id)}` : ""}`
    : `${String(o.host ?? "a machine")}${o.path ? `:${String(o.path)}` : ""}`;
  return `imported from ${where}`;
}

function ProvenanceTable({ run }: { run: RunPublic }) {
  const p = run.provenance as Provenance | null | undefined;
  if (!p) return <p className="muted small" data-testid="provenance">What made this run was not recorded (it trained before runs recorded it, or has not uploaded its config yet).</p>;
  const rows: [string, string][] = [
    ...Object.entries(p.versions ?? {}).map(([k, v]): [string, string] => [k, v ?? "not installed"]),
    ["git commit", p.git?.commit ? `${p.git.commit.slice(0, 12)}${p.git.dirty ? " (with uncommitted changes)" : ""}` : "not a git checkout"],
    ["Python", p.python ?? "–"], ["CPU", p.cpu?.model ? `${p.cpu.model} (${p.cpu.cores ?? "?"} cores)` : "–"],
    ["OS", p.os ?? "–"], ["backend", p.backend ?? "–"], ["device", p.gpu ? `${p.device ?? ""} (${p.gpu})` : p.device ?? "–"],
  ];
  return (
    <table className="data-table config-table" data-testid="provenance">
      <caption>What made this run</caption>
      <tbody>{rows.map(([k, v]) => <tr key={k}><th>{k}</th><td><code>{v}</code></td></tr>)}</tbody>
    </table>
  );
}

function ConfigTable({ run }: { run: RunPublic }) {
  const [others, setOthers] = useState("");
  const [diff, setDiff] = useState<number[] | null>(null);
  const cfg = flatten(run.config as Record<string, unknown>);
  // The engine's defaults, from the catalogue, by the field's place in the config.
  const defaults: Record<string, unknown> = { total_steps: defaultSteps(run.arch) };
  for (const f of catalog().fields) {
    const d = fieldDefault(f, run.task);
    if (d != null) defaults[f.path in cfg ? f.path : f.key] = d;
  }
  const keys = Object.keys(cfg).sort();
  return (
    <div className="stack">
      <div className="row gap">
        <Link className="button" to={`/launch?from=${run.id}`}>Launch similar…</Link>
        <button type="button" onClick={() => void navigator.clipboard?.writeText(JSON.stringify(cfg, null, 2))}>Copy as JSON</button>
        <form className="row gap" onSubmit={(e) => {
          e.preventDefault();
          const ids = others.split(/[\s,#]+/).map(Number).filter((n) => Number.isInteger(n) && n > 0 && n !== run.id);
          if (ids.length) setDiff([run.id, ...ids]);
        }}>
          <input aria-label="Compare config with runs" placeholder="compare config with #…" size={18} value={others} onChange={(e) => setOthers(e.target.value)} />
          <button type="submit">Compare config</button>
        </form>
        <span className="muted small">Values that differ from the spec's defaults are marked.</span>
      </div>
      <table className="data-table config-table">
        <tbody>
          {keys.map((k) => {
            const v = cfg[k];
            const changed = k in defaults && JSON.stringify(v) !== JSON.stringify(defaults[k]);
            return (
              <tr key={k} className={changed ? "changed" : ""}>
                <th>{k}</th>
                <td><code>{typeof v === "string" ? v : JSON.stringify(v)}</code>{changed && <span className="tag">default {String(defaults[k])}</span>}</td>
              </tr>
            );
          })}
        </tbody>
      </table>
      <ProvenanceTable run={run} />
      {diff && <ConfigDiff runIds={diff} onClose={() => setDiff(null)} />}
    </div>
  );
}

function Jobs({ run }: { run: RunPublic }) {
  const jobs = useApi(`jobs:${run.id}`, () => unwrap(api.GET("/api/runs/{run_id}/jobs", { params: { path: { run_id: run.id } } })), 5000);
  if (jobs.loading) return <Spinner label="Loading jobs" />;
  if (jobs.error && !jobs.data) return <ErrorBanner error={jobs.error} onRetry={jobs.reload} />;
  return (
    <table className="data-table">
      <thead><tr><th>Job</th><th>Kind</th><th>State</th><th className="num">Attempts</th><th>Worker</th><th>Heartbeat</th><th>Started</th><th>Finished</th><th>Error</th></tr></thead>
      <tbody>
        {(jobs.data ?? []).map((j) => (
          <tr key={j.id}>
            <td>#{j.id}</td><td>{j.kind}{j.evaluation_id ? ` (evaluation #${j.evaluation_id})` : ""}</td>
            <td><StatusBadge status={j.state} />{j.cancel_requested && j.state === "running" ? <span className="tag">cancelling</span> : null}</td>
            <td className="num">{j.attempts} / {j.max_attempts}</td><td>{j.worker ?? "–"}</td>
            <td><Time iso={j.heartbeat_at} /></td><td><Time iso={j.started_at} /></td><td><Time iso={j.finished_at} /></td>
            <td className="error-cell" title={j.error ?? undefined}>{j.error ?? ""}</td>
          </tr>
        ))}
      </tbody>
    </table>
  );
}

/** The machine the run trained on: its worker (host-pid), cores, CPU, memory, GPU, as the
 * worker sampled them (``system/*`` metrics; their curves are in the System charts). */
function SystemFacts({ run }: { run: RunPublic }) {
  const l = run.latest ?? {};
  const v = (k: string) => (l[k] != null && Number.isFinite(l[k]) ? (l[k] as number) : null);
  if (v("system/cores") == null) return null;
  const mb = (x: number | null) => (x == null ? "–" : `${Math.round(x).toLocaleString("en-US")} MiB`);
  return (
    <div className="card" data-testid="system-facts">
      <h3 className="chart-section">System</h3>
      <dl className="facts">
        <div><dt>Worker (host-pid)</dt><dd>{run.worker ?? "–"}</dd></div>
        <div><dt>Cores</dt><dd>{v("system/cores") ?? "–"}</dd></div>
        <div><dt>CPU (last)</dt><dd>{v("system/cpu_percent") != null ? `${Math.round(v("system/cpu_percent") as number)} %` : "–"}</dd></div>
        <div><dt>Peak memory</dt><dd>{mb(v("system/rss_peak_mb"))}</dd></div>
        {v("system/gpu_memory_peak_mb") != null && <div><dt>Peak GPU memory</dt><dd>{mb(v("system/gpu_memory_peak_mb"))}</dd></div>}
      </dl>
    </div>
  );
}

export function RunPage({ id }: { id: number }) {
  const { path, query } = useLocation();
  const { withToken } = useAuth();
  const tab = (query.get("tab") as Tab | null) ?? "curves";
  const [dialog, setDialog] = useState<"cancel" | "evaluate" | "resume" | "delete" | null>(null);
  // The checkpoint the Evaluate dialog preselects (from the Checkpoints tab).
  const [evaluateStep, setEvaluateStep] = useState<number | null>(null);
  const [actionError, setActionError] = useState<string | null>(null);
  const runQ = useApi(`run:${id}`, () => unwrap(api.GET("/api/runs/{run_id}", { params: { path: { run_id: id } } })), 2000);
  const run = runQ.data;
  const live = run ? !TERMINAL.has(run.status) : false;
  const evals = useApi(run ? `evals-watch:${id}` : null, () => unwrap(api.GET("/api/runs/{run_id}/evaluations", { params: { path: { run_id: id } } })), 5000);

  if (!Number.isInteger(id) || id < 1) return <EmptyState title="No such run">Run ids are positive whole numbers.</EmptyState>;
  if (runQ.loading) return <Spinner label={`Loading run #${id}`} />;
  if (!run) {
    if (runQ.error?.status === 404) {
      return <EmptyState title={`Run #${id} does not exist`} action={<Link className="button" to="/runs">All runs</Link>}>It may be in another data directory.</EmptyState>;
    }
    return runQ.error ? <ErrorBanner error={runQ.error} onRetry={runQ.reload} /> : null;
  }

  const latest = latestOf(run);
  const speed = speedOf(run, latest);
  const eta = run.status === "running" ? etaSeconds(run.steps_done, run.total_steps, speed) : null;
  const elapsed = run.started_at ? ((run.finished_at ? Date.parse(run.finished_at) : Date.now()) - Date.parse(run.started_at)) / 1000 : null;
  // A full evaluation before the few episodes a side-by-side watch rolled out.
  const done = (evals.data ?? []).filter((e) => e.status === "succeeded");
  const watchable = done.filter((e) => (e.config as { purpose?: string }).purpose !== "watch").at(-1) ?? done.at(-1);

  const archive = async (on: boolean) => {
    setActionError(null);
    try {
      await withToken(() => unwrap(on ? api.POST("/api/runs/{run_id}/archive", { params: { path: { run_id: run.id } } })
        : api.POST("/api/runs/{run_id}/restore", { params: { path: { run_id: run.id } } })));
      runQ.reload();
    } catch (exc) {
      setActionError((exc as ApiError).message);
    }
  };
  const edit = async (body: { name?: string; tags?: string[]; notes?: string }) => {
    await withToken(() => patchRun(run.id, body));
    runQ.reload();
  };

  const cancel = async () => {
    setActionError(null);
    try {
      await withToken(() => unwrap(api.POST("/api/runs/{run_id}/cancel", { params: { path: { run_id: run.id } } })));
      runQ.reload();
    } catch (exc) {
      setActionError((exc as ApiError).message);
    }
    setDialog(null);
  };

  return (
    <section className="stack">
      {runQ.error && <ErrorBanner error={runQ.error} at={runQ.at} onRetry={runQ.reload} />}
      <div className="page-head">
        <h1>
          <Link to="/runs" className="muted">Runs</Link> / #{run.id}
        </h1>
        <ArchTag arch={run.arch} variant={run.variant} />
        <span className="muted">Task {run.task} · {taskName(run.task)} · seed {run.seed}</span>
        <StatusBadge status={run.status} />
        <div className="grow" />
        <button type="button" onClick={() => navigate(withQuery(path, query, { tab: "watch" }), { replace: true })}
          title={watchable ? "Watch an evaluated episode in 3D" : "Watch the run's live episodes in 3D (evaluate it to replay evaluation episodes)"}>
          Watch ▶
        </button>
        <button type="button" onClick={() => { setEvaluateStep(null); setDialog("evaluate"); }}
          title={run.status === "failed" || run.status === "cancelled" ? "No final checkpoint; its milestones can be evaluated" : undefined}>Evaluate…</button>
        <Link className="button" to={`/compare?task=${run.task}`}>Compare Task {run.task}</Link>
        {!live && <a className="button" href={`/api/runs/${run.id}/bundle`} download={`run-${run.id}.tar`}
          title="The run with its metrics, checkpoints, evaluations and replays, for hddrl import into another service">Download bundle</a>}
        {live && <button type="button" className="danger-ghost" onClick={() => setDialog("cancel")}>Cancel run</button>}
        {!live && !run.archived && (
          <button type="button" onClick={() => setDialog("resume")} title={run.resume?.detail}>
            {run.status === "succeeded" ? "Extend…" : "Resume…"}
          </button>
        )}
        {!live && <button type="button" onClick={() => void archive(!run.archived)}>{run.archived ? "Restore" : "Archive"}</button>}
        {!live && <button type="button" className="danger-ghost" onClick={() => setDialog("delete")}>Delete…</button>}
      </div>
      <div className="card stack" data-testid="run-notes">
        <div className="row gap"><strong>Name</strong><InlineText value={run.name} placeholder="no name" label="run name" onSave={(name) => edit({ name })} />
          {run.archived && <span className="tag">archived</span>}</div>
        <div className="row gap"><strong>Tags</strong><Tags tags={run.tags ?? []} onFilter={(t) => navigate(`/runs?tag=${encodeURIComponent(t)}`)} onChange={(tags) => edit({ tags })} /></div>
        <div className="row gap"><strong>Notes</strong><InlineText value={run.notes} placeholder="no notes" label="run notes" multiline onSave={(notes) => edit({ notes })} /></div>
      </div>
      {actionError && <div className="banner banner-error" role="alert">{actionError}</div>}
      {run.origin && (
        <div className="banner banner-info" data-testid="run-origin">
          This run was {importedFrom(run.origin)}{run.origin.imported_at ? <> on <Time iso={String(run.origin.imported_at)} /></> : null}, trained on {trainedOn(run.provenance as Provenance | null)}.
        </div>
      )}

      <div className="summary card">
        <div className="summary-progress">
          <ProgressBar done={run.steps_done} total={run.total_steps} status={run.status} />
        </div>
        <dl className="facts">
          <div><dt>Steps/s</dt><dd>{speed ? num(Math.round(speed)) : "–"}</dd></div>
          <div><dt>{run.status === "running" ? "ETA" : "Duration"}</dt><dd>{run.status === "running" ? duration(eta) : duration(elapsed)}</dd></div>
          <div><dt>Success ratio</dt><dd>{fixed(latest.successRatio, 3)}</dd></div>
          <div><dt>Attempts</dt><dd>{run.attempts}</dd></div>
          <div><dt>Worker</dt><dd>{run.worker ?? "–"}</dd></div>
          <div><dt>Started</dt><dd><Time iso={run.started_at} /></dd></div>
          <div><dt>Finished</dt><dd><Time iso={run.finished_at} /></dd></div>
          {run.llc_from && <div><dt>Low level from</dt><dd><Link to={`/runs/${run.llc_from}`}>#{run.llc_from}</Link></dd></div>}
          {run.pack && run.pack.length > 1 && <div><dt>Pack</dt><dd>{run.pack.map((id, i) => <span key={id}>{i > 0 && ", "}{id === run.id ? `#${id}` : <Link to={`/runs/${id}`}>#{id}</Link>}</span>)}</dd></div>}
          {run.study_id && <div><dt>Study</dt><dd><Link to={`/runs?study=${run.study_id}`}>#{run.study_id}</Link> · <Link to={`/launch?study=${run.study_id}`}>launch like this</Link></dd></div>}
        </dl>
      </div>
      <SystemFacts run={run} />
      {run.error && (
        <div className={`banner ${run.status === "failed" ? "banner-error" : "banner-warn"}`} role="alert" data-testid="run-error">
          <strong>{run.status === "failed" ? "The run failed." : run.status === "cancelled" ? "Cancelled." : "Note:"}</strong>
          <pre>{run.error}</pre>
          {run.resume && <p className="small">Resume: {run.resume.detail}.</p>}
        </div>
      )}

      <Tabs<Tab> value={tab} onChange={(t) => navigate(withQuery(path, query, { tab: t === "curves" ? null : t }), { replace: true })} tabs={[
        { id: "curves", label: "Curves" },
        { id: "watch", label: "Watch" },
        { id: "evaluations", label: `Evaluations${evals.data?.length ? ` (${evals.data.length})` : ""}` },
        { id: "checkpoints", label: "Checkpoints" },
        { id: "config", label: "Config" },
        { id: "jobs", label: "Jobs" },
      ]} />
      {tab === "curves" && <RunCurves run={run} />}
      {tab === "watch" && (
        <>
          {!query.get("watch") && <ViewerEmbed runId={run.id} evaluationId={Number(query.get("evaluation")) || watchable?.id} />}
          <SideBySide task={run.task} title="Side by side with other runs" candidates={null} initial={[]} fixedRun={run.id} />
          <ReplayVideos runId={run.id} evaluationId={Number(query.get("evaluation")) || watchable?.id} />
        </>
      )}
      {tab === "evaluations" && <EvaluationList run={run} onEvaluate={() => setDialog("evaluate")} />}
      {tab === "checkpoints" && <Checkpoints run={run} onEvaluate={(step) => { setEvaluateStep(step); setDialog("evaluate"); }} />}
      {tab === "config" && <ConfigTable run={run} />}
      {tab === "jobs" && <Jobs run={run} />}

      {dialog === "cancel" && (
        <Modal title={`Cancel run #${run.id}`} onClose={() => setDialog(null)}>
          <p>{run.status === "queued" ? "The run has not started; it ends at once." : "The worker saves a checkpoint at its next heartbeat and stops."}</p>
          <div className="row gap">
            <button type="button" className="danger" onClick={() => void cancel()}>Cancel run</button>
            <button type="button" onClick={() => setDialog(null)}>Keep it</button>
          </div>
        </Modal>
      )}
      {dialog === "resume" && <ResumeDialog run={run} onClose={(r) => { setDialog(null); if (r) runQ.reload(); }} />}
      {dialog === "delete" && (
        <DeleteDialog what={`run #${run.id}`}
          preview={() => unwrap(api.DELETE("/api/runs/{run_id}", { params: { path: { run_id: run.id }, query: { dry_run: true } } }))}
          perform={() => unwrap(api.DELETE("/api/runs/{run_id}", { params: { path: { run_id: run.id } } }))}
          onClose={(report) => { setDialog(null); if (report) navigate("/runs"); }} />
      )}
      {dialog === "evaluate" && (
        <EvaluateDialog runs={[run]} step={evaluateStep} onClose={(notice) => {
          setDialog(null);
          if (notice?.kind === "error") setActionError(notice.text);
          else if (notice) navigate(withQuery(path, query, { tab: "evaluations" }), { replace: true });
          evals.reload();
        }} />
      )}
    </section>
  );
}
