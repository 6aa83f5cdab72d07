import { describe, expect, it } from "vitest";
import { ema, movingAverage, smooth } from "./smoothing";

describe("ema", () => {
  it("returns the input at weight 0", () => {
    expect(ema([1, 5, 3], 0)).toEqual([1, 5, 3]);
  });

  it("is debiased: a constant stays constant from the first point", () => {
    const out = ema([4, 4, 4, 4], 0.9);
    for (const v of out) expect(v).toBeCloseTo(4, 12);
  });

  it("matches a hand computation", () => {
    // w = 0.5: acc 0.5, 1.75 ; norm 0.5, 0.75
    const out = ema([1, 3], 0.5);
    expect(out[0]).toBeCloseTo(1, 12);
    expect(out[1]).toBeCloseTo(1.75 / 0.75, 12);
  });

  it("keeps gaps as gaps and does not let them pull the curve", () => {
    const out = ema([2, null, Number.NaN, 2], 0.8);
    expect(out[1]).toBeNull();
    expect(out[2]).toBeNull();
    expect(out[3]).toBeCloseTo(2, 12);
  });
});

describe("movingAverage", () => {
  it("averages the trailing window", () => {
    expect(movingAverage([1, 2, 3, 4, 5], 2)).toEqual([1, 1.5, 2.5, 3.5, 4.5]);
  });

  it("skips missing values inside the window", () => {
    expect(movingAverage([1, null, 3], 3)).toEqual([1, null, 2]);
  });
});

describe("smooth", () => {
  it("maps amount 0 to the raw values with gaps as null", () => {
    expect(smooth([1, Number.NaN, 2], "ema", 0)).toEqual([1, null, 2]);
  });

  it("maps the amount to a window for the moving average", () => {
    expect(smooth([0, 10], "mean", 0.01)).toEqual([0, 5]);
  });
});
