// Shaping for the charts: curves the service aggregated (mean and std across seeds) become
// bands, smoothed for display, and several series are aligned on one x axis for uPlot.
// No statistic is computed here: /api/compare computes them all.
import { smooth, type SmoothingKind } from "./smoothing";

export interface Aggregate {
  /** Right edge of each non-empty bucket, in steps. */
  steps: number[];
  mean: (number | null)[];
  /** Sample std (ddof 1); null where fewer than two runs have a value. */
  std: (number | null)[];
  /** Runs with a value in the bucket. */
  n: number[];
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
