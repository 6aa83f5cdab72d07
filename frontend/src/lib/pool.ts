// The paper's table cells from per-seed evaluation summaries (spec 9): every episode of
// every seed pooled, population std, power over successful episodes only. Exact: pooled
// mean and variance follow from each seed's count, mean and std.

/** One seed's evaluation on one terrain, as worker/evaluate.py reports it. */
export interface SeedCell {
  episodes: number;
  return_mean: number | null;
  return_std: number | null;
  success_ratio: number | null;
  successes?: number | null;
  power_success_mean: number | null;
  power_success_std: number | null;
}

export interface PooledCell {
  episodes: number;
  return_mean: number | null;
  return_std: number | null;
  success_ratio: number | null;
  power_success_mean: number | null;
  power_success_std: number | null;
  per_seed: Record<"return_mean" | "success_ratio" | "power_success_mean", Spread>;
  ci95: Record<"return_mean" | "success_ratio" | "power_success_mean", { low: number | null; high: number | null }>;
}

export interface Spread {
  mean: number | null;
  std: number | null;
  n: number;
}

interface Part {
  n: number;
  mean: number;
  std: number;
}

function successes(c: SeedCell): number {
  if (c.successes != null) return c.successes;
  return Math.round((c.success_ratio ?? 0) * c.episodes);
}

/** Pooled mean and population std of parts given as (count, mean, population std). */
export function poolParts(parts: readonly Part[]): { n: number; mean: number | null; std: number | null } {
  const use = parts.filter((p) => p.n > 0 && Number.isFinite(p.mean));
  const n = use.reduce((a, p) => a + p.n, 0);
  if (n === 0) return { n: 0, mean: null, std: null };
  const mean = use.reduce((a, p) => a + p.n * p.mean, 0) / n;
  const ss = use.reduce((a, p) => a + p.n * ((Number.isFinite(p.std) ? p.std : 0) ** 2 + (p.mean - mean) ** 2), 0);
  return { n, mean, std: Math.sqrt(Math.max(0, ss / n)) };
}

function spread(values: number[]): Spread {
  const n = values.length;
  if (n === 0) return { mean: null, std: null, n };
  const mean = values.reduce((a, v) => a + v, 0) / n;
  const std = n > 1 ? Math.sqrt(values.reduce((a, v) => a + (v - mean) ** 2, 0) / (n - 1)) : null;
  return { mean, std, n };
}

/** Deterministic PRNG (mulberry32), so an interval does not change between renders. */
export function rng(seed: number): () => number {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

export function percentile(sorted: readonly number[], q: number): number | null {
  if (sorted.length === 0) return null;
  const pos = (sorted.length - 1) * q;
  const lo = Math.floor(pos);
  const hi = Math.ceil(pos);
  const a = sorted[lo] as number;
  const b = sorted[hi] as number;
  return a + (b - a) * (pos - lo);
}

/**
 * 95% percentile bootstrap of pooled ratios sum(num) / sum(den), resampling whole seeds
 * (the service does the same); null bounds with fewer than two seeds.
 */
export function bootstrapRatio(
  num: readonly number[],
  den: readonly number[],
  samples = 2000,
  seed = 0,
): { low: number | null; high: number | null } {
  const k = num.length;
  if (k < 2) return { low: null, high: null };
  const rand = rng(seed);
  const vals: number[] = [];
  for (let s = 0; s < samples; s++) {
    let a = 0;
    let b = 0;
    for (let i = 0; i < k; i++) {
      const j = Math.floor(rand() * k);
      a += num[j] as number;
      b += den[j] as number;
    }
    if (b > 0) vals.push(a / b);
  }
  vals.sort((x, y) => x - y);
  return { low: percentile(vals, 0.025), high: percentile(vals, 0.975) };
}

export function poolCells(cells: readonly SeedCell[]): PooledCell {
  const ret = poolParts(cells.map((c) => ({ n: c.episodes, mean: c.return_mean ?? NaN, std: c.return_std ?? 0 })));
  const succ = cells.map(successes);
  const episodes = cells.reduce((a, c) => a + c.episodes, 0);
  const okPower = cells.filter((c, i) => (succ[i] as number) > 0 && c.power_success_mean != null);
  const power = poolParts(
    cells.map((c, i) => ({ n: succ[i] as number, mean: c.power_success_mean ?? NaN, std: c.power_success_std ?? 0 })),
  );
  const retSums = cells.map((c) => c.episodes * (c.return_mean ?? 0));
  const powSums = cells.map((c, i) => (c.power_success_mean == null ? 0 : (succ[i] as number) * c.power_success_mean));
  const powN = cells.map((c, i) => (c.power_success_mean == null ? 0 : (succ[i] as number)));
  return {
    episodes,
    return_mean: ret.mean,
    return_std: ret.std,
    success_ratio: episodes > 0 ? succ.reduce((a, v) => a + v, 0) / episodes : null,
    power_success_mean: power.mean,
    power_success_std: power.std,
    per_seed: {
      return_mean: spread(cells.filter((c) => c.return_mean != null).map((c) => c.return_mean as number)),
      success_ratio: spread(cells.filter((c) => c.success_ratio != null).map((c) => c.success_ratio as number)),
      power_success_mean: spread(okPower.map((c) => c.power_success_mean as number)),
    },
    ci95: {
      return_mean: bootstrapRatio(retSums, cells.map((c) => c.episodes)),
      success_ratio: bootstrapRatio(succ, cells.map((c) => c.episodes)),
      power_success_mean: bootstrapRatio(powSums, powN),
    },
  };
}
