// Runs side by side on one draw (issue 15.1): pick two to four runs of a task and one episode
// condition; the service uses the episodes they recorded on that draw and rolls out the others
// (one evaluation job per run), the page shows the rollouts' progress, then the 3D viewer with
// every robot on one terrain, in its architecture's colour, and a table of their outcomes.
// The watch's id rides in the page's address (`watch=`), so the view survives a reload.
import { useEffect, useState } from "react";
import { api, unwrap, type ApiError } from "../api/client";
import { useApi } from "../api/hooks";
import type { RunPublic } from "../api/types";
import { useAuth } from "../auth";
import { TERRAIN_NAME } from "../lib/archs";
import { fixed } from "../lib/format";
import { watchViewerUrl } from "../lib/viewer";
import { navigate, useLocation, withQuery } from "../router";
import { CONDITION_CHOICES } from "./EvaluateDialog";
import { ProgressBar, StatusBadge } from "./ui";
import { ErrorBanner } from "./ErrorBanner";
import { VideoExport } from "./VideoExport";
import { ViewerFrame } from "./ViewerEmbed";

export const MAX_WATCH_RUNS = 4;
const TERRAINS = [1.0, 0.8, 0.6];

function runLabel(r: Pick<RunPublic, "id" | "label" | "seed" | "name" | "tags">): string {
  const note = [r.name, ...(r.tags ?? []).map((t) => `#${t}`)].filter(Boolean).join(" ");
  return `${r.label} #${r.id} · seed ${r.seed}${note ? ` — ${note}` : ""}`;
}

/** The run picker and draw form, then the watch's progress and the viewer. */
export function SideBySide({ task, candidates, initial, fixedRun, title }: {
  task: number;
  /** Runs offered (null: every run of the task). */
  candidates: readonly number[] | null;
  /** Runs ticked at first. */
  initial: readonly number[];
  /** A run always in the watch (the run page's own). */
  fixedRun?: number;
  title: string;
}) {
  const { path, query } = useLocation();
  const { withToken } = useAuth();
  const watchId = Number(query.get("watch")) || null;
  const runs = useApi(`watch-runs:${task}`, () => unwrap(api.GET("/api/runs", { params: { query: { task: task as 1 | 2 | 3, limit: 500 } } })));
  const offered = (runs.data?.items ?? [])
    .filter((r) => r.status !== "failed" && r.status !== "cancelled")
    .filter((r) => candidates == null || candidates.includes(r.id) || r.id === fixedRun)
    .sort((a, b) => (a.id === fixedRun ? -1 : b.id === fixedRun ? 1 : a.id - b.id));
  const [picked, setPicked] = useState<number[] | null>(null);
  const start = [...new Set([...(fixedRun ? [fixedRun] : []), ...initial])].slice(0, MAX_WATCH_RUNS);
  const chosen = picked ?? start.filter((id) => offered.length === 0 || offered.some((r) => r.id === id));
  const [smoothness, setSmoothness] = useState(0.8);
  const [seed, setSeed] = useState("0");
  const [episode, setEpisode] = useState("0");
  const [condition, setCondition] = useState<(typeof CONDITION_CHOICES)[number]["key"]>("nominal");
  const [deterministic, setDeterministic] = useState(false);
  const [busy, setBusy] = useState(false);
  const [error, setError] = useState<ApiError | null>(null);

  const toggle = (id: number) => {
    if (id === fixedRun) return;
    setPicked(chosen.includes(id) ? chosen.filter((x) => x !== id) : [...chosen, id].slice(-MAX_WATCH_RUNS));
  };
  const submit = async () => {
    setBusy(true);
    setError(null);
    try {
      const w = await withToken(() => unwrap(api.POST("/api/watch", {
        body: {
          runs: chosen, smoothness, seed: Number(seed.trim() || NaN), episode: Number(episode.trim() || NaN),
          condition, deterministic,
        },
      })));
      navigate(withQuery(path, query, { watch: String(w.id) }), { replace: true });
    } catch (exc) {
      setError(exc as ApiError);
    }
    setBusy(false);
  };

  return (
    <div className="card stack" data-testid="side-by-side">
      <div className="card-head">
        <h2>{title} <span className="muted small">runs on one draw: the same terrain, start and target</span></h2>
        <div className="grow" />
        {watchId != null && (
          <button type="button" onClick={() => navigate(withQuery(path, query, { watch: null }), { replace: true })}>Close side by side</button>
        )}
      </div>
      {watchId == null ? (
        <>
          {runs.error && <ErrorBanner error={runs.error} onRetry={runs.reload} />}
          <div className="row gap wrap" role="group" aria-label="Runs to watch side by side">
            {offered.map((r) => (
              <label key={r.id} className="check-label">
                <input type="checkbox" checked={chosen.includes(r.id)} disabled={r.id === fixedRun}
                  onChange={() => toggle(r.id)} aria-label={`Watch run ${r.id}`} />
                {" "}{runLabel(r)}{r.status !== "succeeded" ? <span className="muted small"> ({r.status})</span> : null}
              </label>
            ))}
            {!runs.loading && offered.length < 2 && <span className="muted">Another run of Task {task} is needed to watch side by side.</span>}
          </div>
          <div className="row gap wrap">
            <label>Terrain{" "}
              <select value={smoothness} onChange={(e) => setSmoothness(Number(e.target.value))} aria-label="Terrain of the draw">
                {TERRAINS.map((s) => <option key={s} value={s}>{s.toFixed(1)} {TERRAIN_NAME[s.toFixed(1)] ?? ""}</option>)}
              </select>
            </label>
            <label>Seed <input id="watch-seed" type="number" min={0} value={seed} onChange={(e) => setSeed(e.target.value)} style={{ width: "7em" }} /></label>
            <label>Episode <input id="watch-episode" type="number" min={0} max={19} value={episode} onChange={(e) => setEpisode(e.target.value)} style={{ width: "4em" }} /></label>
            <label>Condition{" "}
              <select value={condition} onChange={(e) => setCondition(e.target.value as typeof condition)} aria-label="Condition">
                {CONDITION_CHOICES.map((c) => <option key={c.key} value={c.key}>{c.label}</option>)}
              </select>
            </label>
            <label className="check-label"><input type="checkbox" checked={deterministic} onChange={(e) => setDeterministic(e.target.checked)} /> Deterministic</label>
            <button type="button" className="primary" disabled={busy || chosen.length < 2} onClick={() => void submit()}>
              Watch side by side ▶
            </button>
          </div>
          <p className="muted small">
            The seed and episode draw the terrain, start and target, as a paired evaluation with that seed does; episodes the runs
            recorded on it are shown as they are, the others are rolled out by a worker (one evaluation job per run) and kept.
          </p>
          {error && <div className="banner banner-error" role="alert">{error.field ? <strong>{error.field}: </strong> : null}{error.message}</div>}
        </>
      ) : <WatchView id={watchId} />}
    </div>
  );
}

/** One watch: its rollouts' progress, then the viewer and the robots' outcomes. */
export function WatchView({ id }: { id: number }) {
  const [terminal, setTerminal] = useState(false);
  const w = useApi(`watch:${id}`, () => unwrap(api.GET("/api/watch/{watch_id}", { params: { path: { watch_id: id } } })), terminal ? null : 1500);
  const data = w.data;
  const state = data?.state;
  useEffect(() => {
    if (state === "ready" || state === "failed") setTerminal(true);
  }, [state]);
  if (w.error && !data) return <ErrorBanner error={w.error} onRetry={w.reload} />;
  if (!data) return <p className="muted">Loading watch #{id}…</p>;
  const cond = Object.entries(data.condition).map(([k, v]) => (k === "name" ? String(v) : `${k} ${String(v)}`)).join(", ");
  return (
    <div className="stack" data-testid="watch-view" data-state={data.state}>
      <div className="row gap wrap">
        <StatusBadge status={data.state} />
        <span className="muted small">
          Watch #{data.id} · Task {data.task} · terrain {data.smoothness.toFixed(1)} · seed {data.seed}, episode {data.episode} · {cond}
          {data.deterministic ? " · deterministic" : " · stochastic"}
        </span>
      </div>
      {data.state !== "ready" && (
        <div className="stack" data-testid="watch-progress">
          <ProgressBar done={data.ready} total={data.runs.length} status={data.state === "failed" ? "failed" : "running"} />
          <span className="muted small">{data.ready} of {data.runs.length} episodes ready{data.state === "failed" ? " — a rollout failed: ask again to retry it" : "; rolling out the others"}</span>
        </div>
      )}
      <table className="data-table" data-testid="watch-table">
        <thead><tr><th>Robot</th><th>State</th><th>Outcome</th><th className="num">Steps</th><th className="num">Return</th><th className="num">Power</th></tr></thead>
        <tbody>
          {data.runs.map((r) => (
            <tr key={r.run_id} data-run={r.run_id}>
              <td><span className="swatch" style={{ background: r.colour }} aria-hidden /> {r.label} #{r.run_id}</td>
              <td><StatusBadge status={r.state} />{r.detail ? <span className="muted small"> {r.detail}</span> : null}</td>
              <td>{r.state !== "ready" ? "–" : r.success ? "success" : r.fell ? "fell" : "time limit"}</td>
              <td className="num">{r.length ?? "–"}</td>
              <td className="num">{fixed(r.return ?? null, 2)}</td>
              <td className="num">{fixed(r.power ?? null, 1)}</td>
            </tr>
          ))}
        </tbody>
      </table>
      {data.state === "ready" && <ViewerFrame src={watchViewerUrl(data.id)} note={`${data.runs.length} robots on one draw`} />}
      {data.state === "ready" && <VideoExport watchId={data.id} label="Export video of this view" />}
    </div>
  );
}
