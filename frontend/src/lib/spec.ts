// The launch form's fields and the evaluation defaults, from the service's catalogue:
// defaults, bounds and help text are the engine's (its config dataclasses), never copied here.
import type { FieldMeta } from "../api/types";
import { ARCH_STEPS, catalog } from "./archs";

/** Fields the form shows by name (the others go in its JSON box); labels are the form's. */
export const FORM_FIELDS = [
  { key: "batch_size", label: "Batch size" },
  { key: "minibatch_size", label: "Minibatch" },
  { key: "epochs", label: "Epochs" },
  { key: "n_envs", label: "Environments" },
  { key: "lr", label: "Learning rate" },
] as const;

export type HpKey = (typeof FORM_FIELDS)[number]["key"];

export interface HyperParam {
  key: HpKey;
  label: string;
  /** The engine's documentation of the field. */
  hint: string;
  integer: boolean;
  field: FieldMeta;
  defaultFor: (task: number) => number;
}

/** A field's default in `task` (some, like the learning rate, depend on it). */
export function fieldDefault(f: FieldMeta, task: number): unknown {
  return f.defaults_by_task?.[String(task)] ?? f.default;
}

export function hyperParams(): HyperParam[] {
  const byKey = new Map(catalog().fields.map((f) => [f.key, f]));
  return FORM_FIELDS.flatMap(({ key, label }) => {
    const field = byKey.get(key);
    if (!field) return [];
    return [{ key, label, hint: field.help, integer: field.type === "integer", field,
      defaultFor: (task: number) => Number(fieldDefault(field, task)) }];
  });
}

/** "1 to 64", "> 0 to 1": the bounds the service checks. */
export function bounds(f: FieldMeta): string {
  if (f.minimum == null || f.maximum == null) return "";
  return `${f.exclusive_minimum ? "> " : ""}${f.minimum.toLocaleString("en-US")} to ${f.maximum.toLocaleString("en-US")}`;
}

export function defaultSteps(arch: string): number {
  return ARCH_STEPS[arch] ?? 0;
}

/** The paper's evaluation protocol (spec 9), as the engine's EvalConfig defaults it. */
export function evalDefaults(): {
  episodes: number; smoothness: number[]; deterministic: boolean;
  weak_factor: number; payload_factor: number; obs_noise_std: number;
} {
  const d = Object.fromEntries(catalog().evaluation.map((f) => [f.key, f.default]));
  return { episodes: Number(d.episodes), smoothness: (d.smoothness as number[]) ?? [], deterministic: Boolean(d.deterministic),
    weak_factor: Number(d.weak_factor ?? 0.5), payload_factor: Number(d.payload_factor ?? 1.5), obs_noise_std: Number(d.obs_noise_std ?? 0.1) };
}
