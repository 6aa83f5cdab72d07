import { describe, expect, it } from "vitest";
import {
  aggregateSeeds,
  alignSeries,
  band,
  bucketMeans,
  cumulativeTime,
  groupCurves,
  smoothAggregate,
} from "./aggregate";

describe("bucketMeans", () => {
  it("averages the points that fall in each bucket", () => {
    // span 9, 2 buckets: steps 0..4 -> 0, 5..9 -> 1
    const g = bucketMeans({ steps: [0, 2, 5, 9], values: [1, 3, 10, 20] }, 9, 2);
    expect(Array.from(g)).toEqual([2, 15]);
  });

  it("leaves empty buckets as NaN and ignores missing values", () => {
    const g = bucketMeans({ steps: [0, 1], values: [1, null] }, 9, 2);
    expect(g[0]).toBe(1);
    expect(Number.isNaN(g[1])).toBe(true);
  });
});

describe("aggregateSeeds", () => {
  it("gives mean and sample std across seeds on a common grid", () => {
    const a = { steps: [10, 20, 30, 40], values: [0, 1, 2, 3] };
    const b = { steps: [10, 20, 30, 40], values: [2, 3, 4, 5] };
    const agg = aggregateSeeds([a, b], 4);
    expect(agg.steps).toEqual([10, 20, 30, 40]);
    expect(agg.mean).toEqual([1, 2, 3, 4]);
    for (const s of agg.std) expect(s).toBeCloseTo(Math.SQRT2, 12);
    expect(agg.n).toEqual([2, 2, 2, 2]);
  });

  it("aligns seeds logged at different steps", () => {
    const a = { steps: [100, 200], values: [1, 3] };
    const b = { steps: [150, 190], values: [5, 7] };
    const agg = aggregateSeeds([a, b], 2, 200);
    // buckets: [0, 100.5) and [100.5, 201): a -> 1 | 3, b -> - | 6
    expect(agg.mean).toEqual([1, 4.5]);
    expect(agg.n).toEqual([1, 2]);
    expect(agg.std[0]).toBeNull();
    expect(agg.std[1]).toBeCloseTo(Math.sqrt(4.5), 12);
  });

  it("drops buckets no seed reaches and handles no data", () => {
    const agg = aggregateSeeds([{ steps: [10], values: [1] }], 10, 100);
    expect(agg.steps).toEqual([10]);
    expect(aggregateSeeds([], 10)).toEqual({ steps: [], mean: [], std: [], n: [] });
  });
});

describe("groupCurves", () => {
  it("groups by architecture and variant in the paper's order", () => {
    const s = { steps: [1, 2], values: [1, 1] };
    const out = groupCurves(
      [
        { runId: 3, arch: "cd", variant: "transfer", series: s },
        { runId: 2, arch: "dec", variant: "scratch", series: s },
        { runId: 1, arch: "cen", variant: "scratch", series: s },
        { runId: 4, arch: "cen", variant: "scratch", series: { steps: [1, 2], values: [3, 3] } },
      ],
      2,
    );
    expect(out.map((c) => `${c.arch}/${c.variant}`)).toEqual(["cen/scratch", "dec/scratch", "cd/transfer"]);
    expect(out[0]?.runs).toEqual([1, 4]);
    expect(out[0]?.mean).toEqual([2, 2]);
  });
});

describe("band and smoothing", () => {
  it("is mean minus and plus std, null without std", () => {
    expect(band({ mean: [1, 2], std: [0.5, null] })).toEqual({ lower: [0.5, null], upper: [1.5, null] });
  });

  it("smooths mean and std alike and keeps the grid", () => {
    const agg = { steps: [1, 2], mean: [0, 2], std: [1, 1], n: [2, 2] };
    const out = smoothAggregate(agg, "mean", 0.01);
    expect(out.steps).toEqual([1, 2]);
    expect(out.mean).toEqual([0, 1]);
    expect(out.std).toEqual([1, 1]);
    expect(smoothAggregate(agg, "ema", 0)).toBe(agg);
  });
});

describe("alignSeries", () => {
  it("puts series on the union of their x values with gaps as null", () => {
    const [x, a, b] = alignSeries([
      { x: [1, 3], y: [10, 30] },
      { x: [2, 3], y: [20, Number.NaN] },
    ]);
    expect(x).toEqual([1, 2, 3]);
    expect(a).toEqual([10, null, 30]);
    expect(b).toEqual([null, 20, null]);
  });
});

describe("cumulativeTime", () => {
  it("sums collect and train time per iteration", () => {
    const t = cumulativeTime(
      [100, 200, 250, 300],
      { steps: [100, 200, 300], values: [1, 2, 3] },
      { steps: [100, 200, 300], values: [0.5, 0.5, 0.5] },
    );
    expect(t.get(100)).toBe(1.5);
    expect(t.get(200)).toBe(4);
    expect(t.get(250)).toBe(4);
    expect(t.get(300)).toBe(7.5);
  });
});
