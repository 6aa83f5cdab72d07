// Architectures, tasks and terrains: the service's catalogue (GET /api/meta), installed
// once at start (`installCatalog`), so that every table and plot uses the same codes,
// labels and the one colour each architecture has. Nothing here is written by hand: a new
// architecture is one entry in worker/agents/architectures.py.
import type { Meta } from "../api/types";

export type Arch = string;
export type Task = number;

// Filled in place by installCatalog (module bindings stay the same objects).
export const ARCHS: Arch[] = [];
export const HIERARCHICAL: Set<string> = new Set();
export const ARCH_LABEL: Record<string, string> = {};
export const ARCH_HINT: Record<string, string> = {};
export const ARCH_COLOR: Record<string, string> = {};
/** Physics-step budget of a run that gives none. */
export const ARCH_STEPS: Record<string, number> = {};
export const TASKS: Task[] = [];
export const TASK_NAME: Record<number, string> = {};
export const TASK_HINT: Record<number, string> = {};
/** The evaluation terrains of the paper's tables (smoothness keys as the API writes them). */
export const TERRAINS: string[] = [];
export const TERRAIN_NAME: Record<string, string> = {};

let installed: Meta | null = null;

function refill<T>(target: Record<string | number, T>, entries: [string | number, T][]): void {
  for (const k of Object.keys(target)) delete target[k];
  for (const [k, v] of entries) target[k] = v;
}

export function installCatalog(meta: Meta): void {
  installed = meta;
  const archs = meta.architectures;
  ARCHS.splice(0, ARCHS.length, ...archs.map((a) => a.code));
  HIERARCHICAL.clear();
  archs.filter((a) => a.hierarchical).forEach((a) => HIERARCHICAL.add(a.code));
  refill(ARCH_LABEL, archs.map((a) => [a.code, a.label]));
  refill(ARCH_HINT, archs.map((a) => [a.code, a.description]));
  refill(ARCH_COLOR, archs.map((a) => [a.code, a.colour]));
  refill(ARCH_STEPS, archs.map((a) => [a.code, a.default_steps]));
  TASKS.splice(0, TASKS.length, ...meta.tasks.map((t) => t.id));
  refill(TASK_NAME, meta.tasks.map((t) => [t.id, t.name]));
  refill(TASK_HINT, meta.tasks.map((t) => [t.id, t.description]));
  TERRAINS.splice(0, TERRAINS.length, ...meta.terrains.map((t) => t.smoothness));
  refill(TERRAIN_NAME, meta.terrains.map((t) => [t.smoothness, t.name]));
}

/** The installed catalogue (throws before installCatalog: the app waits for it). */
export function catalog(): Meta {
  if (!installed) throw new Error("the catalogue is not loaded yet");
  return installed;
}

export function isArch(code: string): code is Arch {
  return ARCHS.includes(code);
}

/** The reward terms ``arch`` is trained on in ``task`` (from the engine's reward routes);
 * null when the catalogue does not say (an unknown code or an older service: show all). */
export function rewardTermsUsed(arch: string, task: number): ReadonlySet<string> | null {
  const terms = installed?.architectures.find((a) => a.code === arch)?.reward_terms?.[String(task)];
  return terms ? new Set(terms) : null;
}

export function archColor(code: string): string {
  return ARCH_COLOR[code] ?? "#6b7280";
}

export function archLabel(code: string, variant?: string | null): string {
  const base = ARCH_LABEL[code] ?? code;
  return variant === "transfer" ? `${base}_TL` : base;
}

export function taskName(task: number): string {
  return TASK_NAME[task] ?? `Task ${task}`;
}

export function terrainLabel(key: string): string {
  const name = TERRAIN_NAME[key];
  return name ? `${key} ${name}` : key;
}
