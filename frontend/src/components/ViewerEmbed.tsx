// The 3D viewer inside the dashboard: an iframe on /api/viewer, which redirects to the
// viewer's own port. The token rides in the fragment (never a query string, so neither
// the API's log nor the viewer's sees it); the viewer lets only the dashboard's origin
// frame it (Content-Security-Policy: frame-ancestors) and checks websocket origins.
import { useEffect, useState } from "react";
import { getViewerToken, onTokenChange } from "../api/client";
import { viewerUrl, withToken } from "../lib/viewer";

/** The viewer's read-only token, following changes (sign-in, sign-out). */
function useViewerToken(): string | null {
  const [token, setToken] = useState(getViewerToken());
  useEffect(() => onTokenChange(() => setToken(getViewerToken())), []);
  return token;
}

export function ViewerEmbed({ runId, evaluationId, episode }: {
  runId: number; evaluationId?: number; episode?: { terrain: string; index: number };
}) {
  return <ViewerFrame src={viewerUrl(runId, evaluationId, episode)}
    note={evaluationId != null ? `Episodes of evaluation #${evaluationId}` : "Following the run's live episodes"} />;
}

/** The viewer at `src` (an /api/viewer address), given the read-only token in the fragment. */
export function ViewerFrame({ src: page, note }: { src: string; note: string }) {
  const src = withToken(page, useViewerToken());
  return (
    <div className="stack" data-testid="viewer-embed">
      <div className="toolbar">
        <span className="muted small">{note}</span>
        <div className="grow" />
        <a className="button" href={src} target="_blank" rel="noreferrer">Open in its own tab ↗</a>
      </div>
      <iframe key={src} className="viewer-frame" src={src} title="3D viewer" referrerPolicy="no-referrer"
        allow="fullscreen" style={{ width: "100%", height: "70vh", border: "1px solid #d0d4da", borderRadius: 6 }} />
    </div>
  );
}
