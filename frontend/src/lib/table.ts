// The paper's table (rows: architectures; columns: terrains x Return, Ratio, P_suc):
// shaping, "mean (std)" formatting, best-cell highlighting, CSV and LaTeX export.
import { HIERARCHICAL, TERRAINS, archLabel } from "./archs";
import { compactSteps } from "./format";

export type MetricKey = "return" | "ratio" | "psuc";

export interface MetricDef {
  key: MetricKey;
  label: string;
  latex: string;
  digits: number;
  /** Which end is best: the highest return and ratio, the lowest power. */
  better: "max" | "min";
  hasStd: boolean;
}

export const METRICS: readonly MetricDef[] = [
  { key: "return", label: "Return", latex: "Return", digits: 2, better: "max", hasStd: true },
  { key: "ratio", label: "Ratio", latex: "Ratio", digits: 3, better: "max", hasStd: false },
  { key: "psuc", label: "P_suc", latex: "$P_{suc}$", digits: 2, better: "min", hasStd: true },
];

export interface CellValue {
  mean: number | null;
  std: number | null;
  ci: { low: number | null; high: number | null } | null;
  /** What the interval resampled: seeds, or (a row of one seed) its episodes. */
  ciOver?: "seeds" | "episodes";
}

export interface TableRow {
  arch: string;
  variant: string;
  label: string;
  /** The row's id (ours: the service's row key). */
  key: string;
  source: "ours" | "paper";
  seeds: number[];
  runs: number[];
  /** Evaluated runs left out: another run of the row has their seed. */
  duplicates?: number[];
  /** Physics steps each evaluated run trained (ours), or the paper's budget (one value). */
  steps: number[];
  episodes: Record<string, number>;
  cells: Record<string, Record<MetricKey, CellValue>>;
  /** MuJoCo versions and backends of the row's runs (ours): more than one mixes physics. */
  physics?: string[];
}

export interface CompareTable {
  task: number;
  terrains: string[];
  rows: TableRow[];
  /** Decimals per metric: sparse-reward returns (Tasks 2, 3) are small and get three. */
  digits: Record<MetricKey, number>;
}

export function digitsFor(task: number): Record<MetricKey, number> {
  return { return: task === 1 ? 2 : 3, ratio: 3, psuc: 2 };
}

/** What a table cell needs from a terrain's statistics (the API's TerrainStats or pooled cells). */
export interface StatsLike {
  episodes?: number;
  return_mean: number | null;
  return_std?: number | null;
  success_ratio: number | null;
  power_success_mean: number | null;
  power_success_std?: number | null;
  ci95?: Record<string, { low: number | null; high: number | null }>;
  ci_over?: "seeds" | "episodes";
}

export interface RowLike {
  arch: string;
  variant: string;
  /** The service's name for the row ("Dec · lr 0.0001"); absent: the architecture's. */
  label?: string;
  key?: string;
  duplicates?: number[];
  seeds: number[];
  runs: number[];
  terrains: Record<string, StatsLike>;
  paper?: Record<string, Record<string, number | null>> | null;
  paper_label?: string | null;
  steps?: number[];
  paper_steps?: number | null;
  physics?: string[];
}

const EMPTY: CellValue = { mean: null, std: null, ci: null };

function cellsOf(stats: StatsLike | undefined, withCi: boolean): Record<MetricKey, CellValue> {
  if (!stats) return { return: EMPTY, ratio: EMPTY, psuc: EMPTY };
  const ci = (k: string) => (withCi ? (stats.ci95?.[k] ?? null) : null);
  const ciOver = withCi ? { ciOver: stats.ci_over ?? "seeds" } : {};
  return {
    return: { mean: stats.return_mean, std: stats.return_std ?? null, ci: ci("return_mean"), ...ciOver },
    ratio: { mean: stats.success_ratio, std: null, ci: ci("success_ratio"), ...ciOver },
    psuc: { mean: stats.power_success_mean, std: stats.power_success_std ?? null, ci: ci("power_success_mean"), ...ciOver },
  };
}

/** Our row of each (architecture, variant) and, below it, the paper's, when it reports one. */
export function buildTable(task: number, rows: readonly RowLike[], terrains: readonly string[] = TERRAINS): CompareTable {
  const out: TableRow[] = [];
  for (const r of rows) {
    const cells: TableRow["cells"] = {};
    const episodes: Record<string, number> = {};
    for (const t of terrains) {
      cells[t] = cellsOf(r.terrains[t], true);
      episodes[t] = r.terrains[t]?.episodes ?? 0;
    }
    const label = r.label ?? archLabel(r.arch, r.variant);
    const key = r.key ?? `${r.arch}/${r.variant}/${label}`;
    out.push({ arch: r.arch, variant: r.variant, label, key, source: "ours",
      seeds: r.seeds, runs: r.runs, duplicates: r.duplicates ?? [], steps: r.steps ?? [], episodes, cells, physics: r.physics ?? [] });
    if (r.paper) {
      const pc: TableRow["cells"] = {};
      for (const t of terrains) {
        const p = r.paper[t];
        pc[t] = cellsOf(p ? (p as unknown as StatsLike) : undefined, false);
      }
      out.push({ arch: r.arch, variant: r.variant, label: r.paper_label ?? archLabel(r.arch, r.variant),
        key: `paper:${key}`, source: "paper", seeds: [], runs: [], steps: r.paper_steps != null ? [r.paper_steps] : [], episodes: {}, cells: pc });
    }
  }
  return { task, terrains: [...terrains], rows: out, digits: digitsFor(task) };
}

/** "1M", "500k–1M": the budget a row trained (its runs' range). */
export function formatSteps(steps: readonly number[]): string {
  if (!steps.length) return "–";
  const lo = Math.min(...steps);
  const hi = Math.max(...steps);
  return lo === hi ? compactSteps(lo) : `${compactSteps(lo)}–${compactSteps(hi)}`;
}

export function metric(key: MetricKey): MetricDef {
  return METRICS.find((m) => m.key === key) as MetricDef;
}

function round(v: number, digits: number): number {
  return Number(v.toFixed(digits));
}

/** "99.08 (22.48)", "0.971", "–" for no value; std left out when unknown. */
export function formatCell(key: MetricKey, v: CellValue, digits: number = metric(key).digits): string {
  const m = metric(key);
  if (v.mean == null || !Number.isFinite(v.mean)) return "–";
  const mean = v.mean.toFixed(digits);
  if (!m.hasStd || v.std == null || !Number.isFinite(v.std)) return mean;
  return `${mean} (${v.std.toFixed(digits)})`;
}

export function formatCi(key: MetricKey, v: CellValue, digits: number = metric(key).digits): string {
  if (!v.ci || v.ci.low == null || v.ci.high == null) return "";
  return `[${v.ci.low.toFixed(digits)}, ${v.ci.high.toFixed(digits)}]`;
}

export function cellId(row: number, terrain: string, key: MetricKey): string {
  return `${row}|${terrain}|${key}`;
}

/**
 * The best of our rows per column, bold only where the intervals separate it: its 95%
 * interval across seeds lies clear of every other row's (so each needs two or more seeds;
 * an interval over one seed's episodes says nothing about other seeds). A point estimate
 * ahead by a hair is not "best". In Task 1, flat and hierarchical returns are not
 * comparable (spec 10.1): each group has its own best return.
 */
export function bestCells(table: CompareTable): Set<string> {
  const best = new Set<string>();
  const groupOf = (r: TableRow, key: MetricKey) =>
    table.task === 1 && key === "return" ? (HIERARCHICAL.has(r.arch) ? "hier" : "flat") : "all";
  type Entry = { i: number; v: number; low: number | null; high: number | null };
  for (const t of table.terrains) {
    for (const m of METRICS) {
      const groups = new Map<string, Entry[]>();
      table.rows.forEach((r, i) => {
        if (r.source !== "ours") return;
        const c = r.cells[t]?.[m.key];
        const v = c?.mean;
        if (v == null || !Number.isFinite(v)) return;
        const g = groupOf(r, m.key);
        const list = groups.get(g) ?? [];
        const seeds = c?.ciOver !== "episodes" && r.seeds.length > 1;
        list.push({ i, v: round(v, table.digits[m.key]), low: seeds ? (c?.ci?.low ?? null) : null, high: seeds ? (c?.ci?.high ?? null) : null });
        groups.set(g, list);
      });
      for (const list of groups.values()) {
        if (list.length < 2) continue; // a lone value is not "best" of anything
        const sign = m.better === "max" ? 1 : -1;
        const top = list.reduce((a, b) => (sign * b.v > sign * a.v ? b : a));
        if (list.some((x) => x !== top && x.v === top.v)) continue; // a tie: nothing separates
        const clear = list.every((x) => x === top || (top.low != null && top.high != null && x.low != null && x.high != null
          && (sign > 0 ? top.low > x.high : top.high < x.low)));
        if (clear) best.add(cellId(top.i, t, m.key));
      }
    }
  }
  return best;
}

export interface ExportOptions {
  includePaper: boolean;
  includeCi: boolean;
  /** The common budget our rows were compared at (physics steps); null or absent: final. */
  budget?: number | null;
}

function csvField(v: string | number | null | undefined): string {
  if (v == null) return "";
  const s = typeof v === "number" ? (Number.isFinite(v) ? String(v) : "") : v;
  return /[",\n\r]/.test(s) ? `"${s.replace(/"/g, '""')}"` : s;
}

/** Full-precision numbers, one column per value; empty where there is none. */
export function toCsv(table: CompareTable, opts: ExportOptions): string {
  const head = ["architecture", "variant", "source", "seeds", "runs", "steps", "budget"];
  for (const t of table.terrains) {
    head.push(`${t} episodes`);
    for (const m of METRICS) {
      head.push(`${t} ${m.label} mean`);
      if (m.hasStd) head.push(`${t} ${m.label} std`);
      if (opts.includeCi) head.push(`${t} ${m.label} ci95 low`, `${t} ${m.label} ci95 high`);
    }
  }
  const lines = [head.map(csvField).join(",")];
  for (const r of table.rows) {
    if (r.source === "paper" && !opts.includePaper) continue;
    const row: (string | number | null)[] = [
      r.label, r.variant, r.source, r.source === "ours" ? r.seeds.length : r.steps.length ? 10 : null,
      r.runs.join(" "), r.steps.join(" "), r.source === "ours" ? (opts.budget ?? "final") : null,
    ];
    for (const t of table.terrains) {
      row.push(r.source === "ours" ? (r.episodes[t] ?? 0) : null);
      for (const m of METRICS) {
        const c = r.cells[t]?.[m.key] ?? EMPTY;
        row.push(c.mean);
        if (m.hasStd) row.push(c.std);
        if (opts.includeCi) row.push(c.ci?.low ?? null, c.ci?.high ?? null);
      }
    }
    lines.push(row.map(csvField).join(","));
  }
  return lines.join("\n") + "\n";
}

const LATEX_SPECIAL: Record<string, string> = {
  "\\": "\\textbackslash{}", "&": "\\&", "%": "\\%", $: "\\$", "#": "\\#", _: "\\_",
  "{": "\\{", "}": "\\}", "~": "\\textasciitilde{}", "^": "\\textasciicircum{}",
};

export function latexEscape(s: string): string {
  return s.replace(/[\\&%$#_{}~^]/g, (c) => LATEX_SPECIAL[c] as string);
}

/** A booktabs table in the paper's layout; our best cells in bold, paper rows in grey italics. */
export function toLatex(table: CompareTable, opts: ExportOptions & { caption: string }): string {
  const best = bestCells(table);
  const nT = table.terrains.length;
  const nM = METRICS.length;
  const lines: string[] = [
    "% needs \\usepackage{booktabs} and \\usepackage{xcolor}",
    "\\begin{table}[t]",
    "\\centering",
    `\\caption{${latexEscape(opts.caption)}}`,
    `\\begin{tabular}{l${" c".repeat(nT * nM)}}`,
    "\\toprule",
    " & " + table.terrains.map((t) => `\\multicolumn{${nM}}{c}{Smoothness ${t}}`).join(" & ") + " \\\\",
    table.terrains.map((_, i) => `\\cmidrule(lr){${2 + i * nM}-${1 + (i + 1) * nM}}`).join(" "),
    "Architecture & " + table.terrains.map(() => METRICS.map((m) => m.latex).join(" & ")).join(" & ") + " \\\\",
    "\\midrule",
  ];
  table.rows.forEach((r, i) => {
    if (r.source === "paper" && !opts.includePaper) return;
    const cells: string[] = [];
    for (const t of table.terrains) {
      for (const m of METRICS) {
        const c = r.cells[t]?.[m.key] ?? EMPTY;
        const d = table.digits[m.key];
        let text = formatCell(m.key, c, d).replace("–", "--");
        if (opts.includeCi && r.source === "ours" && formatCi(m.key, c, d)) {
          text += ` {\\scriptsize ${formatCi(m.key, c, d)}}`;
        }
        if (best.has(cellId(i, t, m.key))) text = `\\textbf{${text}}`;
        cells.push(r.source === "paper" ? `\\textcolor{gray}{\\textit{${text}}}` : text);
      }
    }
    const budget = r.steps.length ? `, ${formatSteps(r.steps)}` : "";
    const name = r.source === "paper"
      ? `\\quad\\textit{paper${r.steps.length ? ` (10${budget})` : ""}}`
      : latexEscape(r.label) + (r.seeds.length ? ` (${r.seeds.length}${budget})` : "");
    lines.push(`${name} & ${cells.join(" & ")} \\\\`);
  });
  lines.push("\\bottomrule", "\\end{tabular}", "\\end{table}");
  return lines.join("\n") + "\n";
}
