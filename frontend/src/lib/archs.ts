// Architectures and tasks: codes, labels and the one colour each architecture has everywhere.

export const ARCHS = ["cen", "dec", "cc", "cd", "dd", "dc"] as const;
export type Arch = (typeof ARCHS)[number];

export const HIERARCHICAL: ReadonlySet<string> = new Set(["cc", "cd", "dd", "dc"]);

export const ARCH_LABEL: Record<Arch, string> = {
  cen: "Cen",
  dec: "Dec",
  cc: "C_C",
  cd: "C_D",
  dd: "D_D",
  dc: "D_C",
};

export const ARCH_HINT: Record<Arch, string> = {
  cen: "one central policy",
  dec: "one policy per leg",
  cc: "central high level, central low level",
  cd: "central high level, per-leg low level",
  dd: "per-leg high and low levels",
  dc: "per-leg high level, central low level",
};

/** Okabe-Ito based, distinguishable with the common colour-vision deficiencies. */
export const ARCH_COLOR: Record<Arch, string> = {
  cen: "#0072B2",
  dec: "#E69F00",
  cc: "#009E73",
  cd: "#CC79A7",
  dd: "#D55E00",
  dc: "#6A51A3",
};

export function isArch(code: string): code is Arch {
  return (ARCHS as readonly string[]).includes(code);
}

export function archColor(code: string): string {
  return isArch(code) ? ARCH_COLOR[code] : "#6b7280";
}

export function archLabel(code: string, variant?: string | null): string {
  const base = isArch(code) ? ARCH_LABEL[code] : code;
  return variant === "transfer" ? `${base}_TL` : base;
}

export const TASKS = [1, 2, 3] as const;
export type Task = (typeof TASKS)[number];

export const TASK_NAME: Record<Task, string> = { 1: "Navigate", 2: "Seek", 3: "Maze" };
export const TASK_HINT: Record<Task, string> = {
  1: "walk to a random target, dense reward",
  2: "reach a farther target, sparse reward",
  3: "15 x 15 m maze with two subgoals",
};

export function taskName(task: number): string {
  return TASK_NAME[task as Task] ?? `Task ${task}`;
}

/** The three evaluation terrains of the paper's tables (smoothness keys as the API writes them). */
export const TERRAINS = ["1.0", "0.8", "0.6"] as const;
export const TERRAIN_NAME: Record<string, string> = { "1.0": "flat", "0.8": "uneven", "0.6": "bumpy" };

export function terrainLabel(key: string): string {
  const name = TERRAIN_NAME[key];
  return name ? `${key} ${name}` : key;
}
