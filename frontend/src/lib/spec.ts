// The spec's training defaults (spec 8.1; worker/config.py), shown in the launch form.
import { HIERARCHICAL } from "./archs";

export const PAPER_STEPS = 40_000_000;

export function defaultSteps(arch: string): number {
  return HIERARCHICAL.has(arch) ? Math.round((PAPER_STEPS * 5) / 6) : PAPER_STEPS;
}

export function defaultLr(task: number): number {
  return task === 1 ? 3e-4 : 3e-5;
}

export interface HyperParam {
  key: "batch_size" | "minibatch_size" | "epochs" | "n_envs" | "lr";
  label: string;
  hint: string;
  integer: boolean;
  defaultFor: (task: number) => number;
}

export const HYPERPARAMS: readonly HyperParam[] = [
  { key: "batch_size", label: "Batch size", hint: "physics steps per iteration", integer: true, defaultFor: () => 16_000 },
  { key: "minibatch_size", label: "Minibatch", hint: "SGD minibatch per controller", integer: true, defaultFor: () => 128 },
  { key: "epochs", label: "Epochs", hint: "SGD passes per batch", integer: true, defaultFor: () => 10 },
  { key: "n_envs", label: "Environments", hint: "parallel environments", integer: true, defaultFor: () => 8 },
  { key: "lr", label: "Learning rate", hint: "3e-4 in Task 1, 3e-5 in Tasks 2 and 3", integer: false, defaultFor: defaultLr },
];

/** Default evaluation (spec 9): 100 episodes on each of the three terrains. */
export const DEFAULT_EVAL = { episodes: 100, smoothness: [1.0, 0.8, 0.6], deterministic: false };
