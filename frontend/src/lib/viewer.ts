// Where "Watch" goes: the 3D episode viewer (issue 6). One place to change when it lands.
export function viewerUrl(runId: number, evaluationId?: number, episode?: { terrain: string; index: number }): string {
  const q = new URLSearchParams({ run: String(runId) });
  if (evaluationId != null) q.set("evaluation", String(evaluationId));
  if (episode) {
    q.set("terrain", episode.terrain);
    q.set("episode", String(episode.index));
  }
  return `/viewer?${q.toString()}`;
}
