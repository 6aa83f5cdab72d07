// Where "Watch" goes: the API redirects /api/viewer to the 3D viewer (its own port, which only
// the API knows), keeping these parameters. Without an evaluation it follows the run live.
// The token rides in the fragment (see `withToken`): no server sees it, the redirect keeps
// it, and the viewer shows nothing to a browser without it.

/** `url` with the viewer's token in its fragment: the read-only token, never the full one
 * (`getViewerToken`); none yet, the viewer asks for one. */
export function withToken(url: string, viewerToken: string | null): string {
  return `${url}${viewerToken ? `#token=${encodeURIComponent(viewerToken)}` : ""}`;
}

/** Runs side by side on one draw (a watch of the API), paused at the start: every robot
 * stands on its start pose until Play. */
export function watchViewerUrl(watchId: number): string {
  return `/api/viewer?watch=${watchId}&play=0`;
}

export function viewerUrl(runId: number, evaluationId?: number, episode?: { terrain: string; index: number }): string {
  const q = new URLSearchParams({ run: String(runId) });
  if (evaluationId != null) q.set("evaluation", String(evaluationId));
  else q.set("live", "1");
  if (episode) {
    q.set("terrain", episode.terrain);
    q.set("episode", String(episode.index));
  }
  return `/api/viewer?${q.toString()}`;
}
