// A run's evaluations: per-terrain results beside the paper's row for the same architecture.
import { api, unwrap } from "../api/client";
import { useApi } from "../api/hooks";
import { TERMINAL, type EvaluationPublic, type RunPublic } from "../api/types";
import { terrainLabel } from "../lib/archs";
import { compactSteps, fixed } from "../lib/format";
import { digitsFor, formatCell } from "../lib/table";
import { Link } from "../router";
import { EmptyState, SkeletonRows, StatusBadge, Time } from "./ui";
import { ErrorBanner } from "./ErrorBanner";

type Cell = Record<string, number | null | undefined>;

function PaperRow({ paper, digits }: { paper: Cell | undefined; digits: number }) {
  if (!paper) return <td className="muted" colSpan={3}>not in the paper</td>;
  return (
    <>
      <td className="num muted">{formatCell("return", { mean: paper.return_mean ?? null, std: paper.return_std ?? null, ci: null }, digits)}</td>
      <td className="num muted">{formatCell("ratio", { mean: paper.success_ratio ?? null, std: null, ci: null })}</td>
      <td className="num muted">{formatCell("psuc", { mean: paper.power_success_mean ?? null, std: paper.power_success_std ?? null, ci: null })}</td>
    </>
  );
}

function EvaluationCard({ ev, run, paper }: { ev: EvaluationPublic; run: RunPublic; paper: Record<string, Cell> | undefined }) {
  const cfg = ev.config as {
    episodes?: number; smoothness?: number[]; deterministic?: boolean; seed?: number; draws?: string;
    condition?: { name?: string } & Record<string, unknown>; purpose?: string;
  };
  const cond = cfg.condition?.name && cfg.condition.name !== "nominal"
    ? ` · ${Object.entries(cfg.condition).map(([k, v]) => (k === "name" ? String(v) : `${k} ${String(v)}`)).join(", ")}` : "";
  const terrains = Object.keys(ev.terrains).sort((a, b) => Number(b) - Number(a));
  const checkpoint = ev.checkpoint === "step"
    ? (ev.step != null ? `checkpoint at ${compactSteps(ev.step)} steps` : `checkpoint nearest ${compactSteps(ev.requested_step ?? null)} steps`)
    : `final checkpoint${ev.step != null ? ` (${compactSteps(ev.step)} steps)` : ""}`;
  const retDigits = digitsFor(run.task).return;
  return (
    <article className="card evaluation" data-testid={`evaluation-${ev.id}`}>
      <header className="row gap">
        <h3>Evaluation #{ev.id}</h3>
        <StatusBadge status={ev.status} />
        {cfg.purpose === "watch" && <span className="tag" title="Rolled out for a side-by-side watch; not in Compare's tables">side by side</span>}
        <span className="muted small">
          <span data-testid="evaluation-checkpoint" title={ev.step != null ? `${ev.step.toLocaleString("en-US")} physics steps` : undefined}>{checkpoint}</span> · {cfg.episodes ?? "?"} episodes × {cfg.smoothness?.length ?? "?"} terrain(s) · {cfg.deterministic ? "deterministic" : "stochastic"} · seed {cfg.seed ?? "–"}{cfg.draws === "paired" ? " (paired)" : cfg.draws === "run" ? " (own draws)" : ""}{cond}
          {ev.finished_at ? <> · finished <Time iso={ev.finished_at} /></> : <> · queued <Time iso={ev.created_at} /></>}
        </span>
        <div className="grow" />
        {ev.status === "succeeded" && (
          <Link className="button" to={`/runs/${run.id}?tab=watch&evaluation=${ev.id}`} title="Watch this evaluation's episodes in 3D">
            Watch ▶
          </Link>
        )}
      </header>
      {ev.error && <div className="banner banner-error"><pre>{ev.error}</pre></div>}
      {ev.waiting_for != null && (
        <p className="muted" data-testid="evaluation-waiting" title={ev.waiting ?? undefined}>
          Waiting for the milestone at {compactSteps(ev.waiting_for)} steps (the run has trained {compactSteps(run.steps_done)} so far):
          it starts once the run's checkpoint nearest it is stored, and fails if the run ends without one within 10%.
        </p>
      )}
      {ev.status === "queued" && ev.waiting_for == null && (ev.checkpoint === "step" || run.status === "succeeded")
        && <p className="muted" data-testid="evaluation-ready">Its checkpoint is stored: it starts when a worker is free{run.status === "running" ? ", while the run trains on" : ""}.</p>}
      {ev.status === "queued" && ev.checkpoint === "final" && run.status !== "succeeded" && <p className="muted">Starts when the run has finished training.</p>}
      {terrains.length > 0 && (
        <table className="data-table">
          <thead>
            <tr>
              <th rowSpan={2}>Terrain</th><th rowSpan={2} className="num">Episodes</th>
              <th colSpan={3} className="group">This run</th><th colSpan={3} className="group muted">Paper ({run.label})</th>
              <th rowSpan={2} className="num">Length</th>
            </tr>
            <tr>
              <th className="num">Return</th><th className="num">Ratio</th><th className="num">P_suc</th>
              <th className="num">Return</th><th className="num">Ratio</th><th className="num">P_suc</th>
            </tr>
          </thead>
          <tbody>
            {terrains.map((t) => {
              const c = ev.terrains[t] as Cell;
              return (
                <tr key={t}>
                  <td>{terrainLabel(t)}</td>
                  <td className="num">{c.episodes ?? "–"}</td>
                  <td className="num">{formatCell("return", { mean: c.return_mean ?? null, std: c.return_std ?? null, ci: null }, retDigits)}</td>
                  <td className="num">{formatCell("ratio", { mean: c.success_ratio ?? null, std: null, ci: null })}</td>
                  <td className="num">{formatCell("psuc", { mean: c.power_success_mean ?? null, std: c.power_success_std ?? null, ci: null })}</td>
                  <PaperRow paper={paper?.[t]} digits={retDigits} />
                  <td className="num">{fixed(c.length_mean, 1)}</td>
                </tr>
              );
            })}
          </tbody>
        </table>
      )}
    </article>
  );
}

export function EvaluationList({ run, onEvaluate }: { run: RunPublic; onEvaluate: () => void }) {
  const evals = useApi(`evals:${run.id}`, () => unwrap(api.GET("/api/runs/{run_id}/evaluations", { params: { path: { run_id: run.id } } })), 3000);
  const ref = useApi(`ref:${run.task}`, () => unwrap(api.GET("/api/reference", { params: { query: { task: run.task as 1 | 2 | 3 } } })));
  const rows = ((ref.data?.tasks as Record<string, { arch: string; variant: string; terrains: Record<string, Cell> }[]> | undefined)?.[String(run.task)]) ?? [];
  const paper = rows.find((r) => r.arch === run.arch && r.variant === run.variant)?.terrains;

  if (evals.loading) return <table className="data-table"><tbody><SkeletonRows rows={3} cols={6} /></tbody></table>;
  if (evals.error && !evals.data) return <ErrorBanner error={evals.error} onRetry={evals.reload} />;
  const list = [...(evals.data ?? [])].reverse();
  if (list.length === 0) {
    return (
      <EmptyState title="Not evaluated yet" action={
        run.status === "failed" || run.status === "cancelled" ? undefined
          : <button type="button" className="primary" onClick={onEvaluate}>Evaluate this run</button>
      }>
        An evaluation runs the trained policy on the three terrains (100 episodes each by default) and fills the{" "}
        <Link to={`/compare?task=${run.task}`}>Compare</Link> table.
      </EmptyState>
    );
  }
  return (
    <div className="stack">
      {evals.error && <ErrorBanner error={evals.error} at={evals.at} onRetry={evals.reload} />}
      {list.some((e) => !TERMINAL.has(e.status)) && <span className="live"><i className="live-dot" /> updating</span>}
      {list.map((ev) => <EvaluationCard key={ev.id} ev={ev} run={run} paper={paper} />)}
    </div>
  );
}
