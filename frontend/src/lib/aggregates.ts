// The service's rliable-style aggregates (IQM, probability of improvement, performance
// profiles), shaped for display and export. Nothing is computed here but layout.
import type { CompareResponse } from "../api/types";
import { latexEscape } from "./table";

export type Aggregates = Pick<CompareResponse, "iqm" | "probability_of_improvement" | "performance_profile" | "aggregate_method">;
export type AggMetric = "success_ratio" | "return_mean";

export const ALL = "all";

export interface Est {
  value: number | null;
  low: number | null;
  high: number | null;
  /** False where too few runs for the interval to hold its coverage (shown in grey). */
  reliable?: boolean;
}

/** Terrains the aggregates cover, as the table orders them (highest smoothness first), then "all". */
export function aggregateTerrains(a: Aggregates): string[] {
  const set = new Set<string>();
  for (const byTerrain of Object.values(a.iqm)) for (const t of Object.keys(byTerrain)) if (t !== ALL) set.add(t);
  const out = [...set].sort((x, y) => Number(y) - Number(x));
  return out.length ? [...out, ALL] : [];
}

export function terrainName(t: string): string {
  return t === ALL ? "all terrains" : t;
}

/** "0.875 [0.750, 1.000]"; "–" without a value. */
export function formatEst(e: Est | undefined, digits = 3): string {
  if (!e || e.value == null || !Number.isFinite(e.value)) return "–";
  const ci = e.low != null && e.high != null ? ` [${e.low.toFixed(digits)}, ${e.high.toFixed(digits)}]` : "";
  return `${e.value.toFixed(digits)}${ci}`;
}

/** P(row > column) for every pair of rows on one terrain and metric (null on the diagonal). */
export type Pair = Aggregates["probability_of_improvement"][number];

export function improvementMatrix(a: Aggregates, terrain: string, metric: AggMetric): { labels: string[]; cells: (Pair | null)[][] } {
  const labels = Object.keys(a.iqm);
  const by = new Map(a.probability_of_improvement
    .filter((p) => p.terrain === terrain && p.metric === metric)
    .map((p) => [`${p.a}\u0000${p.b}`, p]));
  return { labels, cells: labels.map((x) => labels.map((y) => (x === y ? null : (by.get(`${x}\u0000${y}`) ?? null)))) };
}

function csvField(v: string | number | null | undefined): string {
  if (v == null) return "";
  const s = typeof v === "number" ? (Number.isFinite(v) ? String(v) : "") : v;
  return /[",\n\r]/.test(s) ? `"${s.replace(/"/g, '""')}"` : s;
}

/** One tidy block: a line per statistic, row, terrain (and opponent or threshold). */
export function aggregatesCsv(a: Aggregates): string {
  const lines = [["statistic", "row", "versus", "terrain", "metric", "tau", "value", "ci95 low", "ci95 high", "runs"].join(",")];
  const push = (cols: (string | number | null)[]) => lines.push(cols.map(csvField).join(","));
  for (const [row, byTerrain] of Object.entries(a.iqm)) {
    for (const [t, cell] of Object.entries(byTerrain)) {
      for (const m of ["success_ratio", "return_mean"] as const) {
        const e = cell[m];
        push(["iqm", row, null, t, m, null, e.value, e.low, e.high, e.runs]);
      }
    }
  }
  for (const p of a.probability_of_improvement) {
    push(["probability_of_improvement", p.a, p.b, p.terrain, p.metric, null, p.value, p.low, p.high, null]);
  }
  const taus = a.performance_profile.taus;
  for (const [row, byTerrain] of Object.entries(a.performance_profile.rows)) {
    for (const [t, curve] of Object.entries(byTerrain)) {
      taus.forEach((tau, i) => push(["performance_profile", row, null, t, "success_ratio", tau,
        curve.fraction[i] ?? null, curve.low?.[i] ?? null, curve.high?.[i] ?? null, null]));
    }
  }
  return lines.join("\n") + "\n";
}

const tex = (e: Est | undefined | null) => {
  if (!e || e.value == null) return "--";
  const ci = e.low != null && e.high != null ? ` {\\scriptsize [${e.low.toFixed(2)}, ${e.high.toFixed(2)}]}` : "";
  return `${e.value.toFixed(3)}${ci}`;
};

/** Two booktabs tables: IQM of the success ratio per terrain; P(row > column) over all terrains. */
export function aggregatesLatex(a: Aggregates, task: number): string {
  const terrains = aggregateTerrains(a);
  if (!terrains.length) return "";
  const rows = Object.keys(a.iqm);
  const lines = [
    "\\begin{table}[t]",
    "\\centering",
    `\\caption{Task ${task}: interquartile mean of the runs' success ratios (95\\% bootstrap CI over whole runs).}`,
    `\\begin{tabular}{l${" c".repeat(terrains.length)}}`,
    "\\toprule",
    "Architecture & " + terrains.map((t) => (t === ALL ? "All" : `Smoothness ${t}`)).join(" & ") + " \\\\",
    "\\midrule",
    ...rows.map((r) => `${latexEscape(r)} & ${terrains.map((t) => tex(a.iqm[r]?.[t]?.success_ratio)).join(" & ")} \\\\`),
    "\\bottomrule",
    "\\end{tabular}",
    "\\end{table}",
  ];
  if (rows.length > 1) {
    const m = improvementMatrix(a, ALL, "success_ratio");
    lines.push(
      "\\begin{table}[t]",
      "\\centering",
      `\\caption{Task ${task}: probability that a run of the row's architecture has a higher success ratio than one of the column's, each run's mean over the terrains (95\\% Newcombe CI).}`,
      `\\begin{tabular}{l${" c".repeat(m.labels.length)}}`,
      "\\toprule",
      "P(row $>$ column) & " + m.labels.map(latexEscape).join(" & ") + " \\\\",
      "\\midrule",
      ...m.labels.map((r, i) => `${latexEscape(r)} & ${(m.cells[i] ?? []).map((c) => (c ? tex(c) : "")).join(" & ")} \\\\`),
      "\\bottomrule",
      "\\end{tabular}",
      "\\end{table}",
    );
  }
  return lines.join("\n") + "\n";
}
