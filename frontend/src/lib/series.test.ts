import { describe, expect, it } from "vitest";
import { alignSeries, band, smoothAggregate } from "./series";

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
