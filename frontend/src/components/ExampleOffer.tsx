// The empty Runs page's offer: load an example study shipped with the service (only on a
// click; nothing is loaded by itself), then show it in Compare with its verdicts.
import { useState } from "react";
import { api, unwrap, type ApiError } from "../api/client";
import { useApi } from "../api/hooks";
import { useAuth } from "../auth";
import { navigate } from "../router";

function mib(bytes: number): string {
  return `${(bytes / 2 ** 20).toFixed(1)} MiB`;
}

export function ExampleOffer({ onLoaded }: { onLoaded: () => void }) {
  const { withToken } = useAuth();
  const examples = useApi("examples", () => unwrap(api.GET("/api/examples")));
  const [busy, setBusy] = useState(false);
  const [error, setError] = useState<string | null>(null);
  const example = examples.data?.find((e) => e.loaded_runs < e.runs);
  if (!example) return null;

  const load = async () => {
    setBusy(true);
    setError(null);
    try {
      await withToken(() => unwrap(api.POST("/api/examples/{name}/load", { params: { path: { name: example.name } } })));
      onLoaded();
      navigate("/compare?task=1");
    } catch (exc) {
      setError((exc as ApiError).message);
    } finally {
      setBusy(false);
    }
  };

  return (
    <div className="example-offer" data-testid="example-offer">
      <button type="button" className="button" onClick={() => void load()} disabled={busy}>
        {busy ? "Loading the example study…" : "Load the example study"}
      </button>
      <div className="empty-text">
        {example.title}: {example.runs} finished runs with their curves, evaluations and replays ({mib(example.size_bytes)}).
      </div>
      {error && <div className="error-text" role="alert">{error}</div>}
    </div>
  );
}
