import { describe, expect, it } from "vitest";
import { bootstrapRatio, percentile, poolCells, poolParts, rng } from "./pool";

function stats(xs: number[]) {
  const mean = xs.reduce((a, v) => a + v, 0) / xs.length;
  const std = Math.sqrt(xs.reduce((a, v) => a + (v - mean) ** 2, 0) / xs.length);
  return { mean, std };
}

describe("poolParts", () => {
  it("equals mean and population std of the concatenated episodes", () => {
    const a = [1, 2, 3, 10];
    const b = [4, 4, 9];
    const pa = stats(a);
    const pb = stats(b);
    const all = stats([...a, ...b]);
    const pooled = poolParts([{ n: a.length, ...pa }, { n: b.length, ...pb }]);
    expect(pooled.n).toBe(7);
    expect(pooled.mean).toBeCloseTo(all.mean, 12);
    expect(pooled.std).toBeCloseTo(all.std, 12);
  });

  it("has no value without episodes", () => {
    expect(poolParts([])).toEqual({ n: 0, mean: null, std: null });
  });
});

describe("poolCells", () => {
  it("pools returns over episodes and power over successes only", () => {
    const cell = poolCells([
      { episodes: 10, return_mean: 1, return_std: 0, success_ratio: 0.5, successes: 5, power_success_mean: 100, power_success_std: 0 },
      { episodes: 30, return_mean: 3, return_std: 0, success_ratio: 0.1, successes: 3, power_success_mean: 200, power_success_std: 0 },
    ]);
    expect(cell.episodes).toBe(40);
    expect(cell.return_mean).toBeCloseTo(2.5, 12);
    expect(cell.success_ratio).toBeCloseTo(8 / 40, 12);
    expect(cell.power_success_mean).toBeCloseTo((5 * 100 + 3 * 200) / 8, 12);
    expect(cell.per_seed.return_mean.mean).toBe(2);
    expect(cell.per_seed.return_mean.std).toBeCloseTo(Math.SQRT2, 12);
    expect(cell.ci95.return_mean.low).not.toBeNull();
  });

  it("derives successes from the ratio and skips power of seeds without success", () => {
    const cell = poolCells([
      { episodes: 4, return_mean: 0, return_std: 0, success_ratio: 0, power_success_mean: null, power_success_std: null },
      { episodes: 4, return_mean: 1, return_std: 0, success_ratio: 0.5, power_success_mean: 50, power_success_std: 10 },
    ]);
    expect(cell.success_ratio).toBe(0.25);
    expect(cell.power_success_mean).toBe(50);
    expect(cell.power_success_std).toBeCloseTo(10, 12);
    expect(cell.per_seed.power_success_mean.n).toBe(1);
  });
});

describe("bootstrapRatio", () => {
  it("is deterministic and brackets the pooled value", () => {
    const num = [1, 2, 3, 4, 5];
    const den = [1, 1, 1, 1, 1];
    const a = bootstrapRatio(num, den);
    expect(bootstrapRatio(num, den)).toEqual(a);
    expect(a.low as number).toBeLessThan(3);
    expect(a.high as number).toBeGreaterThan(3);
    expect(a.low as number).toBeGreaterThanOrEqual(1);
    expect(a.high as number).toBeLessThanOrEqual(5);
  });

  it("needs two seeds", () => {
    expect(bootstrapRatio([1], [1])).toEqual({ low: null, high: null });
  });

  it("uses a uniform generator and linear percentiles", () => {
    const r = rng(1);
    const xs = Array.from({ length: 1000 }, r);
    expect(Math.min(...xs)).toBeGreaterThanOrEqual(0);
    expect(Math.max(...xs)).toBeLessThan(1);
    expect(percentile([0, 10], 0.25)).toBe(2.5);
  });
});
