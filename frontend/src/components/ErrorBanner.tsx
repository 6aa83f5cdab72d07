// Its own module: it asks for the token (useAuth), and auth.tsx builds its dialog from ui.tsx.
import type { ApiError } from "../api/client";
import { useAuth } from "../auth";

/** An error with what happened, when the shown data is from, and a way to retry. */
export function ErrorBanner({ error, at, onRetry }: { error: ApiError; at?: number | null; onRetry?: () => void }) {
  const { ask } = useAuth();
  const offline = error.status === 0;
  return (
    <div className="banner banner-error" role="alert">
      <strong>{offline ? "The service does not answer." : `Error ${error.status}.`}</strong> {error.message}
      {at ? <span className="banner-note"> Showing data from {new Date(at).toLocaleTimeString()}.</span> : null}
      {error.status === 401 && (
        <button type="button" className="primary" onClick={() => void ask("This service needs the token for reads too (it is not on this machine).").then((ok) => ok && onRetry?.())}>
          Set token
        </button>
      )}
      {onRetry && <button type="button" className="link-button" onClick={onRetry}>Retry now</button>}
    </div>
  );
}
