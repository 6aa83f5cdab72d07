// Compare's 3D view: one of the compared runs in the embedded viewer (its latest finished
// evaluation, else its live episodes). Several side by side on one draw: SideBySide.
import { useState } from "react";
import { api, unwrap } from "../api/client";
import { useApi } from "../api/hooks";
import type { CompareRow } from "../api/types";
import { ViewerEmbed } from "./ViewerEmbed";

export function CompareWatch({ rows }: { rows: readonly CompareRow[] }) {
  const options = rows.flatMap((r) => r.runs.map((id) => ({ id, label: `#${id} · ${r.label}` })));
  const [open, setOpen] = useState(false);
  const [picked, setPicked] = useState<number | null>(null);
  const runId = picked ?? options[0]?.id ?? null;
  const evals = useApi(open && runId != null ? `evals:${runId}` : null, () => unwrap(api.GET("/api/runs/{run_id}/evaluations", {
    params: { path: { run_id: runId as number } },
  })));
  if (options.length === 0) return null;
  const done = (evals.data ?? []).filter((e) => e.status === "succeeded").at(-1);
  return (
    <div className="card" data-testid="compare-watch">
      <div className="card-head">
        <h2>Watch <span className="muted small">an episode of a compared run in 3D</span></h2>
        <div className="grow" />
        <select aria-label="Run to watch" value={runId ?? ""} onChange={(e) => setPicked(Number(e.target.value))}>
          {options.map((o) => <option key={o.id} value={o.id}>{o.label}</option>)}
        </select>
        <button type="button" onClick={() => setOpen((v) => !v)}>{open ? "Hide" : "Watch ▶"}</button>
      </div>
      {open && runId != null && !evals.loading && <ViewerEmbed runId={runId} evaluationId={done?.id} />}
    </div>
  );
}
