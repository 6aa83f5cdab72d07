// Where "Watch" lands until the 3D viewer (issue 6) is served: the evaluation's episodes and
// its replay files, so that nothing dead-ends.
import { api, unwrap } from "../api/client";
import { useApi } from "../api/hooks";
import { EmptyState, Spinner } from "../components/ui";
import { ErrorBanner } from "../components/ErrorBanner";
import { ReplayVideos } from "../components/VideoExport";
import { terrainLabel } from "../lib/archs";
import { bytes, fixed } from "../lib/format";
import { Link, useLocation } from "../router";

export function ViewerPage() {
  const { query } = useLocation();
  const runId = Number(query.get("run"));
  const evalId = Number(query.get("evaluation"));
  const episodes = useApi(evalId ? `episodes:${evalId}` : null, () => unwrap(api.GET("/api/evaluations/{evaluation_id}/episodes", { params: { path: { evaluation_id: evalId } } })));
  const replays = useApi(runId ? `replays:${runId}:${evalId}` : null, () => unwrap(api.GET("/api/runs/{run_id}/artifacts", {
    params: { path: { run_id: runId }, query: { kind: "replay", evaluation: evalId || undefined } },
  })));

  return (
    <section className="stack narrow">
      <div className="page-head">
        <h1>{runId ? <><Link to={`/runs/${runId}?tab=evaluations`} className="muted">Run #{runId}</Link> / </> : null}Watch</h1>
      </div>
      <div className="banner banner-info">
        The 3D episode viewer is not served by this version yet. The evaluation's episodes and replay files are listed
        below.
      </div>
      {replays.error && <ErrorBanner error={replays.error} onRetry={replays.reload} />}
      {replays.data && replays.data.length > 0 && (
        <div className="card">
          <h2>Replay files</h2>
          <ul>
            {replays.data.map((a) => <li key={a.id}><a href={`/api/artifacts/${a.id}`} download>{a.name}</a> <span className="muted small">{bytes(a.size)}</span></li>)}
          </ul>
        </div>
      )}
      {runId > 0 && <ReplayVideos runId={runId} evaluationId={evalId || undefined} />}
      {!evalId ? <EmptyState title="No evaluation chosen">Open Watch from an evaluation of a run.</EmptyState>
        : episodes.loading ? <Spinner label="Loading episodes" />
          : episodes.error ? <ErrorBanner error={episodes.error} onRetry={episodes.reload} />
            : (
              <table className="data-table">
                <thead><tr><th>Terrain</th><th className="num">Episode</th><th className="num">Return</th><th>Success</th><th className="num">Power</th><th className="num">Length</th></tr></thead>
                <tbody>
                  {(episodes.data ?? []).slice(0, 300).map((e) => (
                    <tr key={`${e.smoothness}-${e.index}`}>
                      <td>{terrainLabel(e.smoothness)}</td><td className="num">{e.index}</td><td className="num">{fixed(e.return, 2)}</td>
                      <td>{e.success ? "yes" : "no"}</td><td className="num">{fixed(e.power, 1)}</td><td className="num">{e.length}</td>
                    </tr>
                  ))}
                </tbody>
              </table>
            )}
    </section>
  );
}
