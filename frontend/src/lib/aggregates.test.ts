import { describe, expect, it } from "vitest";
import { aggregateTerrains, aggregatesCsv, aggregatesLatex, formatEst, improvementMatrix, type Aggregates } from "./aggregates";

const est = (value: number, runs = 2) => ({ value, low: value - 0.1, high: value + 0.1, runs, reliable: false });
const pair = { p_value: 0.1, runs_a: 2, runs_b: 2, reliable: false };
const agg: Aggregates = {
  aggregate_method: "rliable",
  iqm: {
    Cen: { "1.0": { success_ratio: est(0.5), return_mean: est(90) }, "0.6": { success_ratio: est(0.4), return_mean: est(80) }, all: { success_ratio: est(0.45, 4), return_mean: est(85, 4) } },
    Dec: { "1.0": { success_ratio: est(0.9), return_mean: est(99) }, all: { success_ratio: est(0.9), return_mean: est(99) } },
  },
  probability_of_improvement: [
    { a: "Cen", b: "Dec", terrain: "all", metric: "success_ratio", value: 0.25, low: 0.1, high: 0.4, ...pair },
    { a: "Dec", b: "Cen", terrain: "all", metric: "success_ratio", value: 0.75, low: 0.6, high: 0.9, ...pair },
    { a: "Dec", b: "Cen", terrain: "1.0", metric: "success_ratio", value: 1, low: 1, high: 1, ...pair },
  ],
  performance_profile: { taus: [0, 0.5, 1], rows: { Dec: { all: { fraction: [1, 1, 0], low: [1, 0.5, 0], high: [1, 1, 0], runs: 2, reliable: false } } } },
};

describe("aggregates", () => {
  it("orders terrains like the table and adds all", () => {
    expect(aggregateTerrains(agg)).toEqual(["1.0", "0.6", "all"]);
    expect(aggregateTerrains({ ...agg, iqm: {} })).toEqual([]);
  });

  it("formats estimates with their interval", () => {
    expect(formatEst({ value: 0.875, low: 0.75, high: 1 })).toBe("0.875 [0.750, 1.000]");
    expect(formatEst({ value: null, low: null, high: null })).toBe("–");
    expect(formatEst(undefined)).toBe("–");
  });

  it("lays P(row > column) out as a matrix, empty on the diagonal and where not given", () => {
    const m = improvementMatrix(agg, "all", "success_ratio");
    expect(m.labels).toEqual(["Cen", "Dec"]);
    expect(m.cells[0]?.[0]).toBeNull();
    expect(m.cells[0]?.[1]?.value).toBe(0.25);
    expect(m.cells[1]?.[0]?.value).toBe(0.75);
    expect(improvementMatrix(agg, "1.0", "success_ratio").cells[0]?.[1]).toBeNull();
  });

  it("exports one tidy CSV block and LaTeX tables", () => {
    const lines = aggregatesCsv(agg).trim().split("\n");
    expect(lines[0]).toBe("statistic,row,versus,terrain,metric,tau,value,ci95 low,ci95 high,runs");
    expect(lines).toContain("iqm,Cen,,all,success_ratio,,0.45,0.35,0.55,4");
    expect(lines).toContain("probability_of_improvement,Dec,Cen,all,success_ratio,,0.75,0.6,0.9,");
    expect(lines).toContain("performance_profile,Dec,,all,success_ratio,0.5,1,0.5,1,");
    expect(lines).toHaveLength(1 + (3 + 2) * 2 + 3 + 3); // header, IQM x 2 metrics, P(A > B), profile
    const tex = aggregatesLatex(agg, 1);
    expect(tex).toContain("Architecture & Smoothness 1.0 & Smoothness 0.6 & All \\\\");
    expect(tex).toContain("Cen & 0.500 {\\scriptsize [0.40, 0.60]} & 0.400");
    expect(tex).toContain("Dec & 0.750 {\\scriptsize [0.60, 0.90]} &  \\\\");
    expect(aggregatesLatex({ ...agg, iqm: {} }, 1)).toBe("");
  });
});
