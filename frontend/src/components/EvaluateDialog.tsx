// Queue evaluations (spec 9: episodes per terrain, stochastic by default) for one or more runs.
import { useState } from "react";
import { api, unwrap, type ApiError } from "../api/client";
import { useApi } from "../api/hooks";
import type { RunPublic } from "../api/types";
import { useAuth } from "../auth";
import { evalDefaults } from "../lib/spec";
import { TERRAIN_NAME } from "../lib/archs";
import { compactSteps, parseSteps } from "../lib/format";
import { Field, Modal } from "./ui";

const TERRAIN_CHOICES = [1.0, 0.8, 0.6];
/** Robustness conditions (the engine's EvalConfig.condition); parameters default as the engine's. */
export const CONDITION_CHOICES = [
  { key: "nominal", label: "Nominal" },
  { key: "leg_disabled", label: "One leg disabled" },
  { key: "leg_weak", label: "One leg weak" },
  { key: "payload", label: "Torso payload" },
  { key: "obs_noise", label: "Observation noise" },
] as const;
type ConditionKey = (typeof CONDITION_CHOICES)[number]["key"];
const LEGS = ["FL", "HL", "HR", "FR"] as const;
/** The seed every evaluation used before draws were derived per run. */
const PAIRED_SEED = 12345;

/** Milestone checkpoints of a run (the engine keeps one every `checkpoint_every` steps). */
const MILESTONE = /^checkpoints\/step-\d+\.pt$/;

export function EvaluateDialog({ runs, onClose, step: initialStep = null }: {
  runs: readonly RunPublic[];
  onClose: (notice?: { kind: "ok" | "error"; text: string }) => void;
  /** Preselect the checkpoint nearest this many physics steps (e.g. Compare's budget). */
  step?: number | null;
}) {
  const { withToken } = useAuth();
  const [defaults] = useState(evalDefaults);
  const [episodes, setEpisodes] = useState(String(defaults.episodes));
  const [terrains, setTerrains] = useState<number[]>([...defaults.smoothness]);
  const [deterministic, setDeterministic] = useState(defaults.deterministic);
  // Independent: each run its own draws (derived by the service). Paired: one seed for all.
  const [paired, setPaired] = useState(false);
  const [seed, setSeed] = useState(String(PAIRED_SEED));
  const [conditions, setConditions] = useState<ConditionKey[]>(["nominal"]);
  const [leg, setLeg] = useState<(typeof LEGS)[number]>("FL");
  const [weak, setWeak] = useState(String(defaults.weak_factor));
  const [payload, setPayload] = useState(String(defaults.payload_factor));
  const [noise, setNoise] = useState(String(defaults.obs_noise_std));
  const uses = (k: ConditionKey) => conditions.includes(k);
  // Which checkpoint: the final one, or the one nearest a step (a milestone; the service
  // refuses a step with no checkpoint within 10% of it).
  // Failed or cancelled runs have no final checkpoint: only their milestones.
  const noFinal = runs.length > 0 && runs.every((r) => r.status === "failed" || r.status === "cancelled");
  const [atStep, setAtStep] = useState(initialStep != null || noFinal);
  const [stepText, setStepText] = useState(initialStep != null ? String(initialStep) : "");
  const single = runs.length === 1 ? runs[0] : undefined;
  const ckpts = useApi(single ? `ckpts:${single.id}` : null, () => unwrap(api.GET("/api/runs/{run_id}/artifacts", {
    params: { path: { run_id: (single as RunPublic).id }, query: { kind: "checkpoint" } },
  })));
  const steps = [...new Set((ckpts.data ?? []).filter((a) => a.step != null && (MILESTONE.test(a.name)
    || (a.name === "checkpoints/latest.pt" && single?.status === "succeeded"))).map((a) => a.step as number))].sort((a, b) => a - b);
  const [busy, setBusy] = useState(false);
  const [errors, setErrors] = useState<Record<string, string>>({});
  // A failed or cancelled run has no final checkpoint, but its milestones may be evaluated.
  const usable = runs.filter((r) => atStep || (r.status !== "failed" && r.status !== "cancelled"));
  const training = runs.some((r) => r.status === "queued" || r.status === "running");

  const submit = async () => {
    const step = atStep ? parseSteps(stepText) : null;
    if (atStep && (step == null || step < 1)) {
      setErrors({ step: `step: a number of physics steps such as 1000000 or 1M, got ${JSON.stringify(stepText)}` });
      return;
    }
    setBusy(true);
    setErrors({});
    let ok = 0;
    let waiting = 0;
    let ready = 0;
    const failed: string[] = [];
    for (const run of usable) {
      try {
        const made = await withToken(() => unwrap(api.POST("/api/runs/{run_id}/evaluations", {
          params: { path: { run_id: run.id } },
          body: {
            episodes: Number(episodes.trim() || NaN) as number, smoothness: terrains, deterministic,
            ...(paired ? { seed: Number(seed.trim() || NaN) as number } : {}),
            conditions, leg,
            weak_factor: Number(weak.trim() || NaN), payload_factor: Number(payload.trim() || NaN),
            obs_noise_std: Number(noise.trim() || NaN),
            ...(step != null ? { step } : {}),
          },
        })));
        ok++;
        if (made.waiting_for != null) waiting++;
        else if (made.checkpoint === "step" || run.status === "succeeded") ready++;
      } catch (exc) {
        const e = exc as ApiError;
        // A step with no checkpoint near it is about that run: the others may have one.
        const perRun = usable.length > 1 && e.errors.some((fe) => fe.field === "step");
        if (e.status === 422 && ok === 0 && !perRun) {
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
    const when = [
      ready ? `${ready} start${ready === 1 ? "s" : ""} when a worker is free (its checkpoint is stored)` : "",
      waiting ? `${waiting} wait${waiting === 1 ? "s" : ""} for the milestone at ${compactSteps(step)} steps` : "",
      ok - ready - waiting ? `${ok - ready - waiting} start${ok - ready - waiting === 1 ? "s" : ""} when the run has finished` : "",
    ].filter(Boolean).join("; ");
    onClose(failed.length
      ? { kind: "error", text: `Queued ${ok} evaluation(s); ${failed.length} failed: ${failed.join("; ")}` }
      : { kind: "ok", text: `Queued ${ok} evaluation${ok === 1 ? "" : "s"}: ${when}.` });
  };

  return (
    <Modal title={runs.length === 1 ? `Evaluate run #${runs[0]?.id}` : `Evaluate ${runs.length} runs`} onClose={() => onClose()}>
      <form className="stack" onSubmit={(e) => { e.preventDefault(); void submit(); }}>
        {usable.length < runs.length && (
          <p className="muted">{runs.length - usable.length} failed or cancelled run(s) are left out (they have no final checkpoint; at a step, their milestones count).</p>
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
        <Field label="Checkpoint" error={errors.step}
          hint={training
            ? "Milestones: every checkpoint_every steps (1M by default) and at the end. One stored already is evaluated while the run trains on; a step not reached yet waits for its milestone."
            : "Milestones: every checkpoint_every steps (1M by default) and at the end."}>
          <div className="stack">
            <label className="check-label">
              <input type="radio" name="eval-checkpoint" checked={!atStep} disabled={noFinal} onChange={() => setAtStep(false)} />
              Final (the run's latest checkpoint){noFinal ? ": none, the run did not finish" : ""}
            </label>
            <label className="check-label">
              <input type="radio" name="eval-checkpoint" checked={atStep} onChange={() => setAtStep(true)} data-testid="eval-at-step" />
              The checkpoint nearest step
              <input id="eval-step" aria-label="Checkpoint step" inputMode="numeric" value={stepText} disabled={!atStep}
                list={steps.length ? "eval-steps" : undefined} placeholder="e.g. 1M"
                onChange={(e) => setStepText(e.target.value)} style={{ width: "9em" }} />
              {stepText && parseSteps(stepText) != null && <span className="muted small">{compactSteps(parseSteps(stepText))}</span>}
            </label>
            {steps.length > 0 && (
              <datalist id="eval-steps">
                {steps.map((x) => <option key={x} value={x}>{compactSteps(x)}</option>)}
              </datalist>
            )}
            {single && ckpts.data && (
              <div className="row gap small" data-testid="eval-checkpoints">
                {steps.length ? (
                  <>
                    <span className="muted">This run's checkpoints{training ? " so far" : ""}:</span>
                    {steps.map((x) => (
                      <button key={x} type="button" className="milestone-pick"
                        aria-pressed={atStep && parseSteps(stepText) === x} data-testid={`eval-milestone-${x}`}
                        title={`${x.toLocaleString("en-US")} physics steps`}
                        onClick={() => { setAtStep(true); setStepText(String(x)); }}>
                        {compactSteps(x)}
                      </button>
                    ))}
                  </>
                ) : <span className="muted">This run has no checkpoint to choose yet{training ? "; a step not reached yet waits for its milestone" : ""}.</span>}
              </div>
            )}
          </div>
        </Field>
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
        <Field label="Conditions" error={errors.conditions ?? errors.leg ?? errors.weak_factor ?? errors.payload_factor ?? errors.obs_noise_std}
          hint="One evaluation per condition, on the same draws; Compare shows each condition's table.">
          <div className="stack">
            <div className="row gap">
              {CONDITION_CHOICES.map((c) => (
                <label key={c.key} className="check-label">
                  <input type="checkbox" checked={uses(c.key)} data-testid={`condition-${c.key}`}
                    onChange={(e) => setConditions((l) => (e.target.checked ? CONDITION_CHOICES.map((x) => x.key).filter((k) => k === c.key || l.includes(k)) : l.filter((k) => k !== c.key)))} />
                  {c.label}
                </label>
              ))}
            </div>
            {(uses("leg_disabled") || uses("leg_weak")) && (
              <label className="check-label" title="Disabled: the leg's two actuators get control 0, and the policy observes that 0 as the leg's last control">Leg
                <select aria-label="Leg" value={leg} onChange={(e) => setLeg(e.target.value as (typeof LEGS)[number])}>
                  {LEGS.map((l) => <option key={l} value={l}>{l}</option>)}
                </select>
              </label>
            )}
            {uses("leg_weak") && (
              <label className="check-label">Weak leg strength
                <input aria-label="Weak leg strength" inputMode="decimal" value={weak} onChange={(e) => setWeak(e.target.value)} style={{ width: "6em" }} />
              </label>
            )}
            {uses("payload") && (
              <label className="check-label" title="Multiplies the torso's mass and inertia only: x1.5 takes the robot from 8.79 to 10.42 kg (+19 %), not +50 %">Torso mass ×
                <input aria-label="Torso mass factor" inputMode="decimal" value={payload} onChange={(e) => setPayload(e.target.value)} style={{ width: "6em" }} />
                <span className="muted small" data-testid="payload-hint">torso only: ×1.5 is +19 % of the robot's 8.79 kg</span>
              </label>
            )}
            {uses("obs_noise") && (
              <label className="check-label" title="The same std on every input in its raw unit: 0.1 is about 6 degrees on a joint angle and nothing on joint forces of order 100">Noise std
                <input aria-label="Observation noise std" inputMode="decimal" value={noise} onChange={(e) => setNoise(e.target.value)} style={{ width: "6em" }} />
                <span className="muted small" data-testid="noise-hint">raw units on every input: 0.1 ≈ 6° on angles, nil on forces</span>
              </label>
            )}
          </div>
        </Field>
        {errors.form && <div className="banner banner-error">{errors.form}</div>}
        <div className="row gap">
          <button type="submit" className="primary" disabled={busy || usable.length === 0}>
            {busy ? "Queueing…" : `Queue ${usable.length * Math.max(1, conditions.length)} evaluation${usable.length * conditions.length === 1 ? "" : "s"}`}
          </button>
          <button type="button" onClick={() => onClose()}>Cancel</button>
        </div>
      </form>
    </Modal>
  );
}
