import { getToken } from "../api/client";

// Where "Watch" goes: the API redirects /api/viewer to the 3D viewer (its own port, which only
// the API knows), keeping these parameters. Without an evaluation it follows the run live.
// The token rides in the fragment: no server sees it, the redirect keeps it, and the viewer
// shows nothing to a browser without it.
function withToken(url: string): string {
  const token = getToken();
  return `${url}${token ? `#token=${encodeURIComponent(token)}` : ""}`;
}

/** Runs side by side on one draw (a watch of the API), paused at the start: every robot
 * stands on its start pose until Play. */
export function watchViewerUrl(watchId: number): string {
  return withToken(`/api/viewer?watch=${watchId}&play=0`);
}

export function viewerUrl(runId: number, evaluationId?: number, episode?: { terrain: string; index: number }): string {
  const q = new URLSearchParams({ run: String(runId) });
  if (evaluationId != null) q.set("evaluation", String(evaluationId));
  else q.set("live", "1");
  if (episode) {
    q.set("terrain", episode.terrain);
    q.set("episode", String(episode.index));
  }
  return withToken(`/api/viewer?${q.toString()}`);
}
