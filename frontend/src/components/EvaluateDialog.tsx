// Queue evaluations (spec 9: episodes per terrain, stochastic by default) for one or more runs.
import { useState } from "react";
import { api, unwrap, type ApiError } from "../api/client";
import type { RunPublic } from "../api/types";
import { useAuth } from "../auth";
import { evalDefaults } from "../lib/spec";
import { TERRAIN_NAME } from "../lib/archs";
import { Field, Modal } from "./ui";

const TERRAIN_CHOICES = [1.0, 0.8, 0.6];
/** The seed every evaluation used before draws were derived per run. */
const PAIRED_SEED = 12345;

export function EvaluateDialog({ runs, onClose }: {
  runs: readonly RunPublic[];
  onClose: (notice?: { kind: "ok" | "error"; text: string }) => void;
}) {
  const { withToken } = useAuth();
  const [defaults] = useState(evalDefaults);
  const [episodes, setEpisodes] = useState(String(defaults.episodes));
  const [terrains, setTerrains] = useState<number[]>([...defaults.smoothness]);
  const [deterministic, setDeterministic] = useState(defaults.deterministic);
  // Independent: each run its own draws (derived by the service). Paired: one seed for all.
  const [paired, setPaired] = useState(false);
  const [seed, setSeed] = useState(String(PAIRED_SEED));
  const [busy, setBusy] = useState(false);
  const [errors, setErrors] = useState<Record<string, string>>({});
  const usable = runs.filter((r) => r.status !== "failed" && r.status !== "cancelled");

  const submit = async () => {
    setBusy(true);
    setErrors({});
    let ok = 0;
    const failed: string[] = [];
    for (const run of usable) {
      try {
        await withToken(() => unwrap(api.POST("/api/runs/{run_id}/evaluations", {
          params: { path: { run_id: run.id } },
          body: {
            episodes: Number(episodes.trim() || NaN) as number, smoothness: terrains, deterministic,
            ...(paired ? { seed: Number(seed.trim() || NaN) as number } : {}),
          },
        })));
        ok++;
      } catch (exc) {
        const e = exc as ApiError;
        if (e.status === 422 && ok === 0) {
          // A value is wrong for every run: show it at the field and keep the dialog open.
          const byField: Record<string, string> = {};
          for (const fe of e.errors) byField[fe.field.split(".")[0] ?? "form"] = fe.message;
          if (!Object.keys(byField).length) byField.form = e.message;
          setErrors(byField);
          setBusy(false);
          return;
        }
        failed.push(`#${run.id}: ${e.message}`);
      }
    }
    setBusy(false);
    onClose(failed.length
      ? { kind: "error", text: `Queued ${ok} evaluation(s); ${failed.length} failed: ${failed.join("; ")}` }
      : { kind: "ok", text: `Queued ${ok} evaluation${ok === 1 ? "" : "s"}; they start when their run has finished.` });
  };

  return (
    <Modal title={runs.length === 1 ? `Evaluate run #${runs[0]?.id}` : `Evaluate ${runs.length} runs`} onClose={() => onClose()}>
      <form className="stack" onSubmit={(e) => { e.preventDefault(); void submit(); }}>
        {usable.length < runs.length && (
          <p className="muted">{runs.length - usable.length} failed or cancelled run(s) are left out.</p>
        )}
        <Field label="Episodes per terrain" htmlFor="eval-episodes" error={errors.episodes} hint="The paper: 100 per seed and terrain">
          <input id="eval-episodes" inputMode="numeric" value={episodes} onChange={(e) => setEpisodes(e.target.value)} />
        </Field>
        <Field label="Terrains" error={errors.smoothness}>
          <div className="row gap">
            {TERRAIN_CHOICES.map((s) => (
              <label key={s} className="check-label">
                <input type="checkbox" checked={terrains.includes(s)}
                  onChange={(e) => setTerrains((t) => (e.target.checked ? [...t, s].sort((a, b) => b - a) : t.filter((x) => x !== s)))} />
                {s.toFixed(1)} {TERRAIN_NAME[s.toFixed(1)]}
              </label>
            ))}
          </div>
        </Field>
        <label className="check-label">
          <input type="checkbox" checked={deterministic} onChange={(e) => setDeterministic(e.target.checked)} />
          Deterministic actions (the paper sampled them)
        </label>
        <Field label="Draws" error={errors.seed}
          hint="Terrains, start poses and targets. Own draws per run make episodes of different runs independent; paired draws suit head-to-head comparisons.">
          <div className="stack">
            <label className="check-label">
              <input type="radio" name="eval-draws" checked={!paired} onChange={() => setPaired(false)} />
              Each run its own draws (independent)
            </label>
            <label className="check-label">
              <input type="radio" name="eval-draws" checked={paired} onChange={() => setPaired(true)} />
              The same draws for every run (paired), seed
              <input id="eval-seed" aria-label="Paired seed" inputMode="numeric" value={seed} disabled={!paired}
                onChange={(e) => setSeed(e.target.value)} style={{ width: "8em" }} />
            </label>
          </div>
        </Field>
        {errors.form && <div className="banner banner-error">{errors.form}</div>}
        <div className="row gap">
          <button type="submit" className="primary" disabled={busy || usable.length === 0}>
            {busy ? "Queueing…" : `Queue ${usable.length} evaluation${usable.length === 1 ? "" : "s"}`}
          </button>
          <button type="button" onClick={() => onClose()}>Cancel</button>
        </div>
      </form>
    </Modal>
  );
}
