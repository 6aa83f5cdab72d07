// Curves across seeds: each run's points are averaged into buckets of a common step grid,
// then mean and sample std are taken across runs per bucket (the same rule as the
// service's /api/compare, so curves from both sources line up).
import { ARCHS } from "./archs";
import { smooth, type SmoothingKind } from "./smoothing";

export interface SeriesLike {
  steps: ArrayLike<number>;
  values: ArrayLike<number | null>;
}

export interface Aggregate {
  /** Right edge of each non-empty bucket, in steps. */
  steps: number[];
  mean: (number | null)[];
  /** Sample std (ddof 1); null where fewer than two runs have a value. */
  std: (number | null)[];
  /** Runs with a value in the bucket. */
  n: number[];
}

export interface GroupedCurve extends Aggregate {
  arch: string;
  variant: string;
  runs: number[];
}

/** Bucket index of `step` on a grid of `g` buckets over [0, span]. */
export function bucketOf(step: number, span: number, g: number): number {
  return Math.floor((step * g) / (span + 1));
}

/** Per-bucket mean of one run's points; NaN where the run has none. */
export function bucketMeans(series: SeriesLike, span: number, g: number): Float64Array {
  const sum = new Float64Array(g);
  const cnt = new Uint32Array(g);
  for (let i = 0; i < series.steps.length; i++) {
    const v = series.values[i];
    if (v == null || !Number.isFinite(v)) continue;
    const b = bucketOf(series.steps[i] as number, span, g);
    if (b < 0 || b >= g) continue;
    sum[b] = (sum[b] as number) + v;
    cnt[b] = (cnt[b] as number) + 1;
  }
  const out = new Float64Array(g);
  for (let b = 0; b < g; b++) out[b] = (cnt[b] as number) > 0 ? (sum[b] as number) / (cnt[b] as number) : NaN;
  return out;
}

export function maxStep(series: readonly SeriesLike[]): number {
  let span = 0;
  for (const s of series) {
    const n = s.steps.length;
    if (n > 0) span = Math.max(span, s.steps[n - 1] as number);
  }
  return span;
}

/** Mean and std across `series` on a grid of `gridPoints` buckets over [0, span]. */
export function aggregateSeeds(
  series: readonly SeriesLike[],
  gridPoints: number,
  span: number = maxStep(series),
): Aggregate {
  const g = Math.max(2, Math.floor(gridPoints));
  const out: Aggregate = { steps: [], mean: [], std: [], n: [] };
  if (span <= 0 || series.length === 0) return out;
  const grids = series.map((s) => bucketMeans(s, span, g));
  for (let b = 0; b < g; b++) {
    let n = 0;
    let sum = 0;
    for (const grid of grids) {
      const v = grid[b] as number;
      if (!Number.isNaN(v)) {
        n++;
        sum += v;
      }
    }
    if (n === 0) continue;
    const mean = sum / n;
    let dev = 0;
    for (const grid of grids) {
      const v = grid[b] as number;
      if (!Number.isNaN(v)) dev += (v - mean) ** 2;
    }
    out.steps.push(Math.round(((b + 1) * span) / g));
    out.mean.push(mean);
    out.std.push(n > 1 ? Math.sqrt(dev / (n - 1)) : null);
    out.n.push(n);
  }
  return out;
}

export interface RunSeries {
  runId: number;
  arch: string;
  variant: string;
  series: SeriesLike;
}

/** One aggregate per (architecture, variant), in the paper's row order; scratch before transfer. */
export function groupCurves(runs: readonly RunSeries[], gridPoints: number): GroupedCurve[] {
  const span = maxStep(runs.map((r) => r.series));
  const groups = new Map<string, RunSeries[]>();
  for (const r of runs) {
    const key = `${r.variant}|${r.arch}`;
    const list = groups.get(key) ?? [];
    list.push(r);
    groups.set(key, list);
  }
  const out: GroupedCurve[] = [];
  for (const [key, members] of groups) {
    const [variant = "scratch", arch = ""] = key.split("|");
    const agg = aggregateSeeds(members.map((m) => m.series), gridPoints, span);
    if (agg.steps.length === 0) continue;
    out.push({ arch, variant, runs: members.map((m) => m.runId).sort((a, b) => a - b), ...agg });
  }
  return sortRows(out);
}

/** Scratch rows first, then transfer; within each, the architectures' fixed order. */
export function sortRows<T extends { arch: string; variant: string }>(rows: T[]): T[] {
  const order = (a: string) => {
    const i = (ARCHS as readonly string[]).indexOf(a);
    return i < 0 ? 99 : i;
  };
  return [...rows].sort(
    (x, y) => Number(x.variant !== "scratch") - Number(y.variant !== "scratch") || order(x.arch) - order(y.arch),
  );
}

/** mean - std and mean + std, null where either is missing. */
export function band(agg: Pick<Aggregate, "mean" | "std">): { lower: (number | null)[]; upper: (number | null)[] } {
  const lower = agg.mean.map((m, i) => {
    const s = agg.std[i];
    return m == null || s == null ? null : m - s;
  });
  const upper = agg.mean.map((m, i) => {
    const s = agg.std[i];
    return m == null || s == null ? null : m + s;
  });
  return { lower, upper };
}

/** Display smoothing of an aggregate: mean and std smoothed alike. */
export function smoothAggregate<T extends Aggregate>(agg: T, kind: SmoothingKind, amount: number): T {
  if (amount <= 0) return agg;
  return { ...agg, mean: smooth(agg.mean, kind, amount), std: smooth(agg.std, kind, amount) };
}

/**
 * Align several (x, y) series on the union of their x values, as uPlot wants:
 * [xs, ys1, ys2, ...] with null where a series has no point at that x.
 */
export function alignSeries(series: readonly { x: ArrayLike<number>; y: ArrayLike<number | null> }[]): [
  number[],
  ...(number | null)[][],
] {
  const xs = new Set<number>();
  for (const s of series) for (let i = 0; i < s.x.length; i++) xs.add(s.x[i] as number);
  const x = [...xs].sort((a, b) => a - b);
  if (series.length === 1 && series[0]) {
    const only = series[0];
    const ordered = only.x.length === x.length;
    if (ordered) return [x, Array.from(only.y, (v) => (v == null || !Number.isFinite(v) ? null : v))];
  }
  const index = new Map<number, number>();
  x.forEach((v, i) => index.set(v, i));
  const ys = series.map((s) => {
    const y: (number | null)[] = new Array(x.length).fill(null);
    for (let i = 0; i < s.x.length; i++) {
      const v = s.y[i];
      y[index.get(s.x[i] as number) as number] = v == null || !Number.isFinite(v) ? null : v;
    }
    return y;
  });
  return [x, ...ys];
}

/**
 * Wall-clock seconds at each step, from the per-iteration timings the engine logs
 * (time/collect_s + time/train_s, summed). Used as x axis when the service sends no
 * wall times of its own.
 */
export function cumulativeTime(
  steps: ArrayLike<number>,
  collect: SeriesLike | undefined,
  train: SeriesLike | undefined,
): Map<number, number> {
  const per = new Map<number, number>();
  for (const s of [collect, train]) {
    if (!s) continue;
    for (let i = 0; i < s.steps.length; i++) {
      const v = s.values[i];
      if (v == null || !Number.isFinite(v)) continue;
      const st = s.steps[i] as number;
      per.set(st, (per.get(st) ?? 0) + v);
    }
  }
  const known = [...per.keys()].sort((a, b) => a - b);
  const at = new Map<number, number>();
  let t = 0;
  for (const st of known) {
    t += per.get(st) as number;
    at.set(st, t);
  }
  // Steps without a timing of their own (downsampled keys) take the last known time.
  const out = new Map<number, number>();
  const wanted = Array.from(steps).sort((a, b) => a - b);
  let j = 0;
  let last = 0;
  for (const st of wanted) {
    while (j < known.length && (known[j] as number) <= st) {
      last = at.get(known[j] as number) as number;
      j++;
    }
    out.set(st, last);
  }
  return out;
}
