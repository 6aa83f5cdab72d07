import { describe, expect, it } from "vitest";
import { bestCells, buildTable, cellId, formatCell, formatCi, latexEscape, toCsv, toLatex, type RowLike } from "./table";

const stats = (ret: number, ratio: number, power: number | null) => ({
  episodes: 100,
  return_mean: ret,
  return_std: 1.234,
  success_ratio: ratio,
  power_success_mean: power,
  power_success_std: power == null ? null : 10,
  ci95: { return_mean: { low: ret - 1, high: ret + 1 }, success_ratio: { low: null, high: null } },
});

const rows: RowLike[] = [
  {
    arch: "cen", variant: "scratch", seeds: [0, 1], runs: [1, 2], steps: [1_000_000, 500_000], paper_steps: 40_000_000,
    terrains: { "1.0": stats(99.081, 0.971, 879.47), "0.8": stats(90, 0.9, 800) },
    paper: { "1.0": { return_mean: 99.08, return_std: 22.48, success_ratio: 0.971, power_success_mean: 879.47, power_success_std: 364.65 } },
    paper_label: "Cen",
  },
  {
    arch: "dec", variant: "scratch", seeds: [0], runs: [3],
    terrains: { "1.0": stats(104.47, 0.993, 578.29), "0.8": stats(90.004, 0.95, null) },
    paper: null,
  },
  { arch: "cd", variant: "scratch", seeds: [0], runs: [4], terrains: { "1.0": stats(120, 0.5, 400) } },
];

describe("formatCell", () => {
  it("writes mean (std) with the paper's digits", () => {
    expect(formatCell("return", { mean: 99.081, std: 22.475, ci: null })).toBe("99.08 (22.48)");
    expect(formatCell("ratio", { mean: 0.9714, std: 0.1, ci: null })).toBe("0.971");
    expect(formatCell("psuc", { mean: 879.47, std: null, ci: null })).toBe("879.47");
    expect(formatCell("psuc", { mean: null, std: null, ci: null })).toBe("–");
  });

  it("takes the number of decimals it is given", () => {
    expect(formatCell("return", { mean: 0.0114, std: 0.06, ci: null }, 3)).toBe("0.011 (0.060)");
  });

  it("writes intervals when both ends are known", () => {
    expect(formatCi("return", { mean: 1, std: 0, ci: { low: 0.5, high: 1.5 } })).toBe("[0.50, 1.50]");
    expect(formatCi("return", { mean: 1, std: 0, ci: { low: null, high: 1 } })).toBe("");
  });
});

describe("buildTable", () => {
  it("puts the paper's row under ours and keeps the terrain order", () => {
    const t = buildTable(1, rows);
    expect(t.terrains).toEqual(["1.0", "0.8", "0.6"]);
    expect(t.rows.map((r) => `${r.label}:${r.source}`)).toEqual(["Cen:ours", "Cen:paper", "Dec:ours", "C_D:ours"]);
    expect(t.rows[1]?.cells["1.0"]?.return).toEqual({ mean: 99.08, std: 22.48, ci: null });
    expect(t.rows[0]?.cells["0.6"]?.return.mean).toBeNull();
    expect(t.rows[0]?.cells["1.0"]?.return.ci).toEqual({ low: 98.081, high: 100.081 });
    expect(t.digits).toEqual({ return: 2, ratio: 3, psuc: 2 });
    expect(buildTable(2, rows).digits.return).toBe(3);
  });
});

describe("bestCells", () => {
  it("bolds the best only where its interval across seeds clears every other row's", () => {
    const t = buildTable(2, rows.map((r) => ({ ...r, seeds: [0, 1] })));
    const best = bestCells(t);
    expect(best.has(cellId(3, "1.0", "return"))).toBe(true); // C_D 120 [119, 121] clear of 104.47 [103.47, 105.47]
    expect(best.has(cellId(1, "1.0", "return"))).toBe(false); // paper rows never compete
    expect(best.has(cellId(2, "1.0", "ratio"))).toBe(false); // Dec 0.993 is ahead, but no interval says so
    expect(best.has(cellId(3, "1.0", "psuc"))).toBe(false);
  });

  it("bolds nothing a point estimate wins by a hair, a tie, or one seed", () => {
    const close = rows.map((r) => ({ ...r, seeds: [0, 1] }));
    const best = bestCells(buildTable(1, close));
    expect(best.has(cellId(0, "0.8", "return"))).toBe(false); // 90.00 and 90.00: a tie
    expect(best.has(cellId(2, "0.8", "return"))).toBe(false);
    const one = bestCells(buildTable(2, rows)); // Dec and C_D: one seed each
    expect(one.has(cellId(3, "1.0", "return"))).toBe(false);
  });

  it("ranks flat and hierarchical returns apart in Task 1", () => {
    const best = bestCells(buildTable(1, rows.map((r) => ({ ...r, seeds: [0, 1] }))));
    expect(best.has(cellId(2, "1.0", "return"))).toBe(true); // Dec 104.47 [103.47, 105.47] vs Cen 99.08 [98.08, 100.08]
    expect(best.has(cellId(3, "1.0", "return"))).toBe(false); // C_D alone among hierarchical
  });

  it("names rows by the service's labels", () => {
    const t = buildTable(1, [{ ...rows[1]!, label: "Dec · lr 0.0001", key: "k1" }]);
    expect(t.rows[0]?.label).toBe("Dec · lr 0.0001");
    expect(t.rows[0]?.key).toBe("k1");
  });
});

describe("toCsv", () => {
  it("writes one column per value at full precision", () => {
    const csv = toCsv(buildTable(1, rows), { includePaper: true, includeCi: false });
    const lines = csv.trim().split("\n");
    expect(lines[0]?.split(",").slice(0, 12)).toEqual([
      "architecture", "variant", "source", "seeds", "runs", "steps", "budget",
      "1.0 episodes", "1.0 Return mean", "1.0 Return std", "1.0 Ratio mean", "1.0 P_suc mean",
    ]);
    expect(lines[1]?.startsWith("Cen,scratch,ours,2,1 2,1000000 500000,final,100,99.081,1.234,0.971,879.47,10,")).toBe(true);
    expect(lines[2]?.startsWith("Cen,scratch,paper,10,,40000000,,,99.08,22.48,0.971,879.47,364.65")).toBe(true);
    expect(lines[3]?.startsWith("Dec,scratch,ours,1,3,,final,100,")).toBe(true); // no steps known
    expect(lines).toHaveLength(5);
  });

  it("names the common budget of our rows", () => {
    const csv = toCsv(buildTable(1, rows), { includePaper: true, includeCi: false, budget: 1_000_000 });
    const lines = csv.trim().split("\n");
    expect(lines[1]?.startsWith("Cen,scratch,ours,2,1 2,1000000 500000,1000000,100,")).toBe(true);
    expect(lines[2]?.startsWith("Cen,scratch,paper,10,,40000000,,,")).toBe(true);
  });

  it("leaves paper rows out on request, adds intervals and quotes awkward text", () => {
    const t = buildTable(1, rows);
    t.rows[0]!.label = 'Cen, "tuned"';
    const csv = toCsv(t, { includePaper: false, includeCi: true });
    expect(csv).not.toContain(",paper,");
    expect(csv).toContain("1.0 Return ci95 low,1.0 Return ci95 high");
    expect(csv).toContain('"Cen, ""tuned""",scratch');
    expect(csv).toContain(",98.081,100.081,");
  });
});

describe("toLatex", () => {
  it("writes the paper's layout with best cells in bold", () => {
    const tex = toLatex(buildTable(2, rows), { includePaper: true, includeCi: false, caption: "Task 2 & more" });
    expect(tex).toContain("\\caption{Task 2 \\& more}");
    expect(tex).toContain("\\begin{tabular}{l c c c c c c c c c}");
    expect(tex).toContain("\\multicolumn{3}{c}{Smoothness 1.0}");
    expect(tex).toContain("\\cmidrule(lr){2-4} \\cmidrule(lr){5-7} \\cmidrule(lr){8-10}");
    expect(tex).toContain("C\\_D (1) & 120.000 (1.234) & 0.500 & 400.00 (10.00)"); // one seed: nothing separates it
    const two = toLatex(buildTable(2, rows.map((r) => ({ ...r, seeds: [0, 1] }))), { includePaper: false, includeCi: false, caption: "x" });
    expect(two).toContain("C\\_D (2) & \\textbf{120.000 (1.234)} & 0.500 & 400.00 (10.00)");
    expect(tex).toContain("\\quad\\textit{paper (10, 40M)} & \\textcolor{gray}{\\textit{99.080 (22.480)}}");
    expect(tex).toContain(" & -- & ");
    expect(tex).toContain("Cen (2, 500k–1M) & ");
    expect(tex).toContain("\\quad\\textit{paper (10, 40M)}");
  });

  it("escapes LaTeX's special characters", () => {
    expect(latexEscape("C_C 50% & #1 {x} $")).toBe("C\\_C 50\\% \\& \\#1 \\{x\\} \\$");
  });
});
