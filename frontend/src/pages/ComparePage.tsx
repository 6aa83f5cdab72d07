// Compare: the paper's table for one task (ours beside the paper's, best highlighted,
// seeds counted, confidence intervals) and learning curves per architecture as the mean
// across seeds with a shaded std band. Exports: CSV and LaTeX of the table, PNG of plots.
import { useEffect, useMemo, useRef, useState } from "react";
import { api, unwrap } from "../api/client";
import { useApi } from "../api/hooks";
import type { CompareResponse, Curve, Finding, RunPublic } from "../api/types";
import { Chart, download, type LineSpec } from "../components/Chart";
import { CompareWatch } from "../components/CompareWatch";
import { SideBySide } from "../components/SideBySide";
import { CONDITION_CHOICES, EvaluateDialog } from "../components/EvaluateDialog";
import { EmptyState, Segmented, Spinner } from "../components/ui";
import { ErrorBanner } from "../components/ErrorBanner";
import { ARCHS, TASKS, TASK_NAME, archColor, archLabel, catalog, terrainLabel } from "../lib/archs";
import { compactSteps, fixed, parseSteps } from "../lib/format";
import {
  METRICS, bestCells, buildTable, cellId, formatCell, formatCi, formatSteps, toCsv, toLatex, type CompareTable,
} from "../lib/table";
import {
  ALL, aggregateTerrains, aggregatesCsv, aggregatesLatex, formatEst, improvementMatrix, terrainName, type Aggregates,
} from "../lib/aggregates";
import { alignSeries, band, smoothAggregate } from "../lib/series";
import { runsNote, withNote, type RunNote } from "../lib/tracker";
import { Link, navigate, useLocation, withQuery } from "../router";

const DEFAULT_CURVES = ["episode/success_ratio", "episode/return"];
const GRID_CHOICES = [100, 250, 500] as const;

function TableView({ table, showPaper, showCi, notes }: { table: CompareTable; showPaper: boolean; showCi: boolean; notes: ReadonlyMap<string, RunNote> }) {
  const best = useMemo(() => bestCells(table), [table]);
  return (
    <div className="table-wrap">
      <table className="compare-table" data-testid="compare-table">
        <thead>
          <tr>
            <th rowSpan={2} className="left">Architecture</th>
            <th rowSpan={2} className="num" title="Evaluated seeds pooled in the row">Seeds</th>
            <th rowSpan={2} className="num" title="Physics steps trained: each evaluated run's checkpoint (ours), the paper's budget (paper rows)">Steps</th>
            {table.terrains.map((t) => <th key={t} colSpan={METRICS.length} className="group">{terrainLabel(t)}</th>)}
          </tr>
          <tr>
            {table.terrains.map((t) => METRICS.map((m) => (
              <th key={`${t}${m.key}`} className="num" title={m.better === "max" ? "higher is better" : "lower is better"}>
                {m.key === "psuc" ? <>P<sub>suc</sub></> : m.label}
              </th>
            )))}
          </tr>
        </thead>
        <tbody>
          {table.rows.map((r, i) => {
            if (r.source === "paper" && !showPaper) return null;
            const paper = r.source === "paper";
            return (
              <tr key={r.key} className={paper ? "paper-row" : "ours-row"} data-arch={r.arch} data-row={r.label}>
                <th className="left">
                  {paper ? <span className="muted">paper{r.label !== archLabel(r.arch, r.variant) ? ` (${r.label})` : ""}</span> : (
                    <span className="arch-tag"><i style={{ background: archColor(r.arch) }} />{r.label}</span>
                  )}
                  {!paper && <RowNote note={notes.get(r.key)} />}
                  {(r.physics?.length ?? 0) > 1 && <span className="tag warn" data-testid="mixed-physics"
                    title={`This row pools runs trained on different physics: ${r.physics?.join("; ")}. Their results are not directly comparable.`}>mixed physics</span>}
                </th>
                <td className="num" title={paper ? "10 seeds x 100 episodes per terrain" : r.seeds.length ? `seeds ${r.seeds.join(", ")}; runs ${r.runs.map((x) => `#${x}`).join(", ")}${r.duplicates?.length ? `; left out (a second run of a seed): ${r.duplicates.map((x) => `#${x}`).join(", ")}` : ""}` : "no evaluated run"}>
                  {paper ? <span className="muted">10</span> : r.seeds.length || <span className="muted">0</span>}
                </td>
                <td className="num" data-testid="row-steps" title={r.steps.length ? r.steps.map((x) => x.toLocaleString("en-US")).join(", ") + " physics steps" : undefined}>
                  {paper ? <span className="muted">{formatSteps(r.steps)}</span> : formatSteps(r.steps)}
                </td>
                {table.terrains.map((t) => METRICS.map((m) => {
                  const c = r.cells[t]?.[m.key] ?? { mean: null, std: null, ci: null };
                  const isBest = best.has(cellId(i, t, m.key));
                  const d = table.digits[m.key];
                  const ci = showCi && !paper ? formatCi(m.key, c, d) + (c.ciOver === "episodes" && formatCi(m.key, c, d) ? " episodes" : "") : "";
                  const episodes = r.episodes[t];
                  return (
                    <td key={`${t}${m.key}`} className={`num${isBest ? " best" : ""}${c.mean == null ? " missing" : ""}`}
                      title={!paper && c.mean != null ? `${formatCell(m.key, c, d)}${formatCi(m.key, c, d) ? `, 95% CI ${formatCi(m.key, c, d)}` : ""}; ${episodes ?? 0} episodes` : undefined}>
                      {formatCell(m.key, c, d)}
                      {ci && <div className="ci">{ci}</div>}
                    </td>
                  );
                }))}
              </tr>
            );
          })}
        </tbody>
      </table>
    </div>
  );
}

/** The names and shared tags of a row's runs, under its label. */
function RowNote({ note }: { note: RunNote | undefined }) {
  if (!note || !note.text) return null;
  return (
    <span className="row-note" data-testid="row-note" title={note.names.length ? `named: ${note.names.join(", ")}` : undefined}>
      {note.namesText && <span className="row-names">{note.namesText}</span>}
      {note.tags.map((t) => <span key={t} className="tag">{t}</span>)}
    </span>
  );
}

function AggregatesView({ agg, stem, archOf, notes }: { agg: Aggregates; stem: string; archOf: ReadonlyMap<string, string>; notes: ReadonlyMap<string, RunNote> }) {
  const terrains = aggregateTerrains(agg);
  const [terrain, setTerrain] = useState(ALL);
  const rows = useMemo(() => Object.keys(agg.iqm), [agg]);
  const matrix = useMemo(() => improvementMatrix(agg, terrain, "success_ratio"), [agg, terrain]);
  const profile = useMemo(() => {
    const lines: LineSpec[] = rows.flatMap((label) => {
      const c = agg.performance_profile.rows[label]?.[terrain];
      if (!c) return [];
      const arch = archOf.get(label);
      return [{ label: withNote(label, notes.get(label) ?? runsNote([], {})), color: arch ? archColor(arch) : "#888", dash: label.endsWith("_TL") ? [6, 3] : undefined,
        values: c.fraction, band: c.low && c.high ? { lower: c.low, upper: c.high } : undefined, width: 2 }];
    });
    return lines;
  }, [agg, rows, terrain, archOf, notes]);
  if (!terrains.length) return <EmptyState title="No evaluated runs">The aggregates need at least one evaluated run.</EmptyState>;
  return (
    <div className="stack" data-testid="compare-aggregates">
      <div className="table-wrap">
        <table className="compare-table" data-testid="iqm-table">
          <thead>
            <tr>
              <th className="left">Architecture</th>
              {terrains.map((t) => <th key={t} className="num">IQM success · {t === ALL ? "all" : terrainLabel(t)}</th>)}
              {terrains.map((t) => <th key={`r${t}`} className="num">IQM return · {t === ALL ? "all" : t}</th>)}
            </tr>
          </thead>
          <tbody>
            {rows.map((label) => (
              <tr key={label} className="ours-row" data-row={label} data-arch={archOf.get(label)}>
                <th className="left">{label}<RowNote note={notes.get(label)} /></th>
                {terrains.map((t) => {
                  const e = agg.iqm[label]?.[t]?.success_ratio;
                  return <td key={t} className={`num${e && !e.reliable ? " unreliable" : ""}`} title={e ? reliability(e.runs, e.reliable, e.low != null) : undefined}>{formatEst(e)}</td>;
                })}
                {terrains.map((t) => <td key={`r${t}`} className="num">{formatEst(agg.iqm[label]?.[t]?.return_mean, 2)}</td>)}
              </tr>
            ))}
          </tbody>
        </table>
      </div>
      <div className="row gap">
        <Segmented label="Terrain" value={terrain} onChange={(t) => setTerrain(t)}
          options={terrains.map((t) => ({ value: t, label: t === ALL ? "All terrains" : t }))} />
      </div>
      {rows.length > 1 && (
        <div className="table-wrap">
          <table className="compare-table" data-testid="improvement-table">
            <caption className="muted small">P(row &gt; column): chance a run of the row has a higher success ratio than a run of the column ({terrainName(terrain)}), 95% CI</caption>
            <thead><tr><th className="left">row \ column</th>{matrix.labels.map((l) => <th key={l} className="num">{l}</th>)}</tr></thead>
            <tbody>
              {matrix.labels.map((l, i) => (
                <tr key={l}><th className="left">{l}</th>
                  {(matrix.cells[i] ?? []).map((c, j) => <td key={j} className={`num${c && !c.reliable ? " unreliable" : ""}`}
                    title={c ? `${c.runs_a} against ${c.runs_b} runs; one-sided exact p = ${c.p_value?.toPrecision(2) ?? "–"} (not corrected for the other pairs)${c.reliable ? "" : "; interval unreliable below 6 runs a side"}` : undefined}>{c ? formatEst(c, 2) : ""}</td>)}
                </tr>
              ))}
            </tbody>
          </table>
        </div>
      )}
      {profile.length > 0 && (
        <Chart title={`Performance profile (${terrainName(terrain)}): fraction of runs with success ratio > τ`} x={agg.performance_profile.taus}
          xKind="ratio" lines={profile} height={240} yRange={[0, 1]} exportName={`${stem}-profile`} testId="performance-profile" />
      )}
    </div>
  );
}

function reliability(runs: number, reliable: boolean, hasInterval: boolean): string {
  if (!hasInterval) return `${runs} run${runs === 1 ? "" : "s"}: no interval across runs`;
  return `${runs} runs${reliable ? "" : "; too few for the interval to hold its 95% coverage"}`;
}

/** The paper's findings for one task, with our evidence and a verdict (computed by the service). */
function ReproductionView({ findings, task, level, tolerance }: { findings: Finding[]; task: number; level: number; tolerance: number }) {
  const mine = findings.filter((f) => f.task === task);
  if (!mine.length) return null;
  const budget = mine[0]?.budget ?? null;
  const steps = (lo: number | null | undefined, hi: number | null | undefined) =>
    lo == null || hi == null ? "–" : lo === hi ? compactSteps(lo) : `${compactSteps(lo)}–${compactSteps(hi)}`;
  const p = (v: number | null | undefined) => (v == null ? "–" : v < 0.001 ? v.toExponential(1) : v.toFixed(3));
  return (
    <div className="table-wrap">
      <table className="compare-table" data-testid="reproduction-table">
        <thead>
          <tr><th className="left">Finding</th><th className="left">Evidence</th><th className="num">P(better) [95% CI]</th><th className="num" title="one-sided exact p for the claim; Holm-adjusted two-sided p across the findings">p (Holm)</th><th className="left">Runs (budget)</th><th className="left">Verdict</th></tr>
        </thead>
        <tbody>
          {mine.map((f) => (
            <tr key={`${f.id}${f.task}`} data-finding={f.id}>
              <th className="left">{f.id}: {f.claim}</th>
              <td className="left small">
                {f.statistic}
                <div className="muted">{f.rows}</div>
                {f.parts.length > 1 && (
                  <ul className="finding-parts" data-testid="finding-parts">
                    {f.parts.map((x) => (
                      <li key={`${x.a}${x.b}`} className={x.tested ? "" : "muted"}>
                        {x.a} vs {x.b}: {x.runs_a.length} against {x.runs_b.length} runs
                        {x.value != null ? `, P = ${formatEst({ value: x.value, low: x.low, high: x.high }, 2)}${x.reliable ? "" : " (interval unreliable)"}, p = ${p(x.p_value)}` : ""}
                        {x.tested ? "" : " — too few runs to count"}
                      </li>
                    ))}
                  </ul>
                )}
              </td>
              <td className={`num${f.value != null && !f.reliable ? " unreliable" : ""}`} title={f.value != null && !f.reliable ? "fewer than 6 runs a side: the interval's coverage falls short of 95%" : undefined}>
                {f.value != null ? formatEst(f) : "–"}<div className="ci">no difference: {f.null}</div>
              </td>
              <td className="num">{p(f.p_value)}<div className="ci">{f.p_adjusted == null ? "too few runs" : `Holm ${p(f.p_adjusted)}`}</div></td>
              <td className="left small" data-testid="finding-runs">
                {f.groups.map((g) => `${g.label}: ${g.runs.length} (${steps(g.steps_min, g.steps_max)})`).join("; ")}
                {f.groups.some((g) => g.without_score.length > 0) && (
                  <div className="muted" data-testid="finding-unscored">
                    no score (left out): {f.groups.filter((g) => g.without_score.length > 0)
                      .map((g) => `${g.label} ${g.without_score.map((x) => `#${x}`).join(", ")}`).join("; ")}
                  </div>
                )}
                {f.groups.some((g) => (g.missing_at_budget ?? []).length > 0) && (
                  <div className="muted" data-testid="finding-missing">
                    without an evaluation at {compactSteps(f.budget ?? null)}: {f.groups.filter((g) => (g.missing_at_budget ?? []).length > 0)
                      .map((g) => `${g.label} ${(g.missing_at_budget ?? []).map((x) => `#${x}`).join(", ")}`).join("; ")}
                  </div>
                )}
              </td>
              <td className={`left verdict-${f.verdict}`}>
                {f.verdict}
                {f.verdict === "inconclusive" && f.runs_needed != null && <div className="muted small">about {f.runs_needed} runs a side would tell</div>}
              </td>
            </tr>
          ))}
        </tbody>
      </table>
      <p className="footnote muted small">
        Each finding: an exact one-sided test on each run's score (its mean over the terrains), Holm's correction across the findings;
        a verdict either way at most {Math.round(level * 100)}% of the time when nothing differs. Three runs a side can never give one; five can.{" "}
        {budget != null
          ? `Judged at a common budget of ${compactSteps(budget)} physics steps: each run's evaluation nearest it, within ${Math.round(tolerance * 100)}% (F1: training up to it).`
          : "Judged at each run's final evaluation (F1: training up to the steps every compared run reached)."}
      </p>
    </div>
  );
}

function curveLines(curves: Curve[], smoothing: number, labels: CompareResponse["run_labels"]): { x: number[]; lines: LineSpec[] } {
  const smoothed = curves.map((c) => smoothAggregate(c, "ema", smoothing));
  const series = smoothed.flatMap((c) => {
    const b = band(c);
    return [{ x: c.steps, y: c.mean }, { x: c.steps, y: b.lower }, { x: c.steps, y: b.upper }];
  });
  const [x, ...ys] = alignSeries(series);
  const lines: LineSpec[] = smoothed.map((c, i) => {
    const seeds = Math.max(0, ...c.n);
    return {
      label: `${withNote(c.label, runsNote(curves[i]?.runs ?? [], labels ?? {}))} (${seeds} seed${seeds === 1 ? "" : "s"})`,
      color: archColor(c.arch),
      dash: c.variant === "transfer" ? [6, 3] : undefined,
      values: ys[3 * i] ?? [],
      band: { lower: ys[3 * i + 1] ?? [], upper: ys[3 * i + 2] ?? [] },
      width: 2,
    };
  });
  return { x, lines };
}

function caption(data: CompareResponse): string {
  const t = TASK_NAME[data.task as 1 | 2 | 3] ?? "";
  return `Task ${data.task} (${t.toLowerCase()}): return mean (std), success ratio, and power of successful episodes `
    + "mean (std), pooled over every evaluation episode of every seed; in brackets: seeds, physics steps trained; "
    + "best of ours in bold; paper values in grey"
    + (data.budget != null ? `; ours at a common budget of ${compactSteps(data.budget)} physics steps (each run's evaluated checkpoint nearest it, within ${Math.round(data.budget_tolerance * 100)}%)` : "")
    + (data.condition !== "nominal" ? `; our evaluations under the ${data.condition.replace("_", " ")} condition.` : ".");
}

/** "1M" where that is exact, else the number itself (the input must not round a budget). */
const budgetText = (b: number | null) => (b == null ? "" : parseSteps(compactSteps(b)) === b ? compactSteps(b) : String(b));

/** Compare at each run's final checkpoint, or at a common budget (the checkpoint nearest a step). */
function BudgetControl({ budget, suggestions, onChange, id = "budget" }: {
  budget: number | null; suggestions: readonly number[]; onChange: (b: number | null) => void;
  /** Prefix of its test ids and list id (two controls on one page). */
  id?: string;
}) {
  const [text, setText] = useState(budgetText(budget));
  const [bad, setBad] = useState(false);
  const input = useRef<HTMLInputElement>(null);
  useEffect(() => setText(budgetText(budget)), [budget]);
  const apply = () => {
    const v = parseSteps(text);
    setBad(text.trim() !== "" && (v == null || v < 1));
    if (text.trim() === "") onChange(null);
    else if (v != null && v >= 1) onChange(v);
  };
  return (
    <form className="row gap budget-control" data-testid={`${id}-control`} onSubmit={(e) => { e.preventDefault(); apply(); }}>
      <Segmented label="Budget" value={budget == null ? "final" : "step"}
        onChange={(m) => (m === "final" ? onChange(null) : text.trim() ? apply() : input.current?.focus())}
        options={[{ value: "final", label: "Final", title: "each run's final evaluation" },
          { value: "step", label: "At step", title: "each run's evaluation nearest a common budget" }]} />
      <input ref={input} aria-label="Budget in physics steps" data-testid={`${id}-input`} value={text} placeholder="e.g. 1M"
        list={`${id}-steps`} onChange={(e) => setText(e.target.value)} onBlur={() => text.trim() && text !== budgetText(budget) && apply()}
        aria-invalid={bad} style={{ width: "6em" }} />
      <datalist id={`${id}-steps`}>{suggestions.map((x) => <option key={x} value={compactSteps(x)} />)}</datalist>
      {bad && <span className="field-error small" role="alert">steps such as 1M or 500000</span>}
    </form>
  );
}

export function ComparePage() {
  // The curves the service keeps aggregates of, with their labels (the catalogue).
  const CURVE_CHOICES = catalog().compare_curves;
  const { path, query } = useLocation();
  const runsParam = query.get("runs");
  const selection = useMemo(() => (runsParam ?? "").split(",").map(Number).filter((n) => Number.isInteger(n) && n > 0), [runsParam]);
  const taskParam = Number(query.get("task") ?? "");
  const task = (TASKS as readonly number[]).includes(taskParam) ? taskParam : selection.length ? null : 1;
  const keys = useMemo(() => {
    const k = (query.get("curves") ?? "").split(",").filter((x) => CURVE_CHOICES.some((c) => c.key === x));
    return k.length ? k : DEFAULT_CURVES;
  }, [query]);
  const conditionParam = query.get("condition");
  const condition = CONDITION_CHOICES.find((c) => c.key === conditionParam)?.key ?? "nominal";
  const budgetParam = parseSteps(query.get("budget") ?? "");
  const budget = budgetParam != null && budgetParam >= 1 ? budgetParam : null;
  // The reproduction view's own budget (its findings at a common budget, as Compare's).
  const reproParam = parseSteps(query.get("repro_budget") ?? "");
  const reproBudget = reproParam != null && reproParam >= 1 ? reproParam : null;
  const gridParam = Number(query.get("grid"));
  const grid = GRID_CHOICES.find((g) => g === gridParam) ?? 250;
  const [smoothing, setSmoothing] = useState(0);
  const [showPaper, setShowPaper] = useState(true);
  const [showCi, setShowCi] = useState(false);
  const [evaluate, setEvaluate] = useState<RunPublic[] | null>(null);
  // The budget the dialog preselects (the page's, when evaluating runs missing at it).
  const [evaluateStep, setEvaluateStep] = useState<number | null>(null);
  const [notice, setNotice] = useState<string | null>(null);
  const set = (changes: Record<string, string | null>) => navigate(withQuery(path, query, changes), { replace: true });

  // The evaluation protocol the cells pool (a key the service lists); absent: its default.
  const protocol = query.get("protocol");
  const key = JSON.stringify({ selection, task, keys, grid, condition, budget, protocol });
  // Every number on this page comes from the service, for a task or a selection alike.
  const data = useApi(key, () => unwrap(api.GET("/api/compare", {
    params: { query: {
      task: (task ?? undefined) as 1 | 2 | 3 | undefined,
      runs: selection.length ? selection.join(",") : undefined,
      curve_keys: keys, grid_points: grid as (typeof GRID_CHOICES)[number],
      condition: condition === "nominal" ? undefined : condition,
      budget: budget ?? undefined,
      protocol: protocol ?? undefined,
    } },
  })), 15000);
  const d = data.data;
  const repro = useApi(`reproduction:${reproBudget ?? ""}`, () => unwrap(api.GET("/api/reproduction", {
    params: { query: { budget: reproBudget ?? undefined } },
  })), 30000);
  const table = useMemo(() => (d ? buildTable(d.task, d.rows) : null), [d]);
  const ours = d?.rows.filter((r) => r.seeds.length > 0) ?? [];
  const anyCurves = d ? Object.values(d.curves).some((l) => l.length > 0) : false;
  const charts = useMemo(() => (d ? keys.map((k) => ({ key: k, ...curveLines(d.curves[k] ?? [], smoothing, d.run_labels) })) : []), [d, keys, smoothing]);
  // Each row's note (its runs' names and shared tags), by row key and by label.
  const notes = useMemo(() => {
    const out = new Map<string, RunNote>();
    for (const r of d?.rows ?? []) {
      const note = runsNote(r.members ?? r.runs, d?.run_labels ?? {});
      out.set(r.key, note);
      out.set(r.label, note);
    }
    return out;
  }, [d]);

  // Marks the moment the page shows its data (read by the render benchmark).
  useEffect(() => {
    if (!d) return;
    let cancelled = false;
    requestAnimationFrame(() => setTimeout(() => {
      if (cancelled) return;
      performance.mark("compare-ready");
      document.documentElement.dataset.compareReady = key;
    }, 0));
    return () => {
      cancelled = true;
    };
  }, [d, key]);

  const activeTask = d?.task ?? task ?? 1;
  const stem = `hddrl-task${activeTask}${d?.source === "selection" ? "-selection" : ""}${condition === "nominal" ? "" : `-${condition}`}${d?.budget != null ? `-at${compactSteps(d.budget)}` : ""}`;
  // The exports carry the aggregates below the table (CSV: a second, tidy block).
  const exportCsv = () => table && d && download(new Blob([toCsv(table, { includePaper: showPaper, includeCi: true, budget: d.budget }) + "\n" + aggregatesCsv(d)], { type: "text/csv" }), `${stem}.csv`);
  const exportTex = () => table && d && download(new Blob([toLatex(table, { includePaper: showPaper, includeCi: showCi, caption: caption(d) }) + "\n" + aggregatesLatex(d, d.task)], { type: "text/x-tex" }), `${stem}.tex`);

  const findUnevaluated = async () => {
    const page = await unwrap(api.GET("/api/runs", { params: { query: { task: activeTask as 1 | 2 | 3, status: ["succeeded"], limit: 500 } } }));
    const evaluated = new Set(d?.rows.flatMap((r) => r.runs) ?? []);
    const todo = page.items.filter((r) => !evaluated.has(r.id));
    setEvaluateStep(d?.budget ?? null);
    if (todo.length) setEvaluate(todo);
    else if (page.items.length === 0) setNotice(`No run of Task ${activeTask} has finished training yet.`);
    else setNotice("Every finished run of this task has an evaluation (or one is queued).");
  };

  // Runs compared without an evaluation at the budget (or of the protocol): evaluate them.
  const evaluateMissing = async (ids: readonly number[] = d?.missing_at_budget ?? [], finished = false) => {
    const missing = new Set(ids);
    const page = await unwrap(api.GET("/api/runs", { params: { query: { task: activeTask as 1 | 2 | 3, limit: 500, status: finished ? ["succeeded"] : undefined } } }));
    const todo = page.items.filter((r) => missing.has(r.id));
    setEvaluateStep(d?.budget ?? null);
    if (todo.length) setEvaluate(todo);
    else setNotice("None of these runs has finished training yet.");
  };
  const budgetSteps = useMemo(() => [...new Set((d?.rows ?? []).flatMap((r) => r.steps))].sort((a, b) => a - b), [d]);

  return (
    <section className="stack">
      <div className="page-head">
        <h1>Compare</h1>
        {selection.length ? (
          <span className="chip">
            {selection.length} selected run{selection.length === 1 ? "" : "s"}
            <button type="button" aria-label="Compare the whole task" onClick={() => set({ runs: null })}>×</button>
          </span>
        ) : null}
        <Segmented label="Task" value={activeTask} onChange={(t) => set({ task: String(t) })}
          options={(d?.source === "selection" ? d.tasks : TASKS).map((t) => ({ value: t, label: `Task ${t} · ${TASK_NAME[t as 1 | 2 | 3]}` }))} />
        <div className="grow" />
        {data.loading && d && <span className="muted small">updating…</span>}
      </div>
      {data.error && <ErrorBanner error={data.error} at={data.at} onRetry={data.reload} />}
      {notice && <div className="banner banner-info">{notice} <button type="button" className="link-button" onClick={() => setNotice(null)}>Dismiss</button></div>}
      {!d && data.loading && <Spinner label="Comparing" />}

      {d && table && (
        <>
          {d.source === "task" && ours.length === 0 && d.budget == null && (
            d.run_ids.length === 0 && !anyCurves ? (
              <div className="banner banner-info" data-testid="compare-empty">
                <strong>No runs of Task {d.task} yet.</strong> The paper's numbers are below; launch a study to put yours beside them.{" "}
                <Link className="button primary" to={`/launch?task=${d.task}&archs=${ARCHS.join(",")}&seeds=3`}>Launch a study</Link>
              </div>
            ) : (
              <div className="banner banner-info">
                <strong>No evaluated runs yet.</strong> The table pools evaluation episodes; curves come from training.{" "}
                <button type="button" className="primary" onClick={() => void findUnevaluated()}>Evaluate finished runs…</button>
              </div>
            )
          )}

          <div className="card">
            <div className="card-head">
              <h2>Evaluation <span className="muted small">mean (std) over pooled episodes · {d.source === "task" ? "all runs of the task" : "selected runs"}</span></h2>
              <div className="grow" />
              {(d.conditions.length > 1 || condition !== "nominal") && (
                <Segmented label="Condition" value={condition} onChange={(c) => set({ condition: c === "nominal" ? null : c })}
                  options={CONDITION_CHOICES.filter((c) => c.key === condition || d.conditions.includes(c.key)).map((c) => ({ value: c.key, label: c.label }))} />
              )}
              <BudgetControl budget={budget} suggestions={budgetSteps} onChange={(b) => set({ budget: b == null ? null : String(b) })} />
              <label className="check-label"><input type="checkbox" checked={showPaper} onChange={(e) => setShowPaper(e.target.checked)} /> Paper values</label>
              <label className="check-label"><input type="checkbox" checked={showCi} onChange={(e) => setShowCi(e.target.checked)} /> 95% CI</label>
              <button type="button" onClick={exportCsv} data-testid="export-csv">CSV</button>
              <button type="button" onClick={exportTex} data-testid="export-latex">LaTeX</button>
            </div>
            {d.budget != null && (
              <div className="banner banner-info" data-testid="budget-banner">
                At a common budget of <strong>{compactSteps(d.budget)}</strong> physics steps: each run's evaluation whose checkpoint is nearest it, within {Math.round(d.budget_tolerance * 100)}% (the Steps column says which).
                {d.missing_at_budget.length > 0 && (
                  <>
                    {" "}{d.missing_at_budget.length} run{d.missing_at_budget.length === 1 ? " has" : "s have"} no evaluation at it and {d.missing_at_budget.length === 1 ? "is" : "are"} left out
                    {" "}(<span data-testid="budget-missing">{d.missing_at_budget.map((x) => `#${x}`).join(", ")}</span>).{" "}
                    <button type="button" className="link-button" onClick={() => void evaluateMissing(d.missing_at_budget)}>Evaluate them at {compactSteps(d.budget)}…</button>
                  </>
                )}
              </div>
            )}
            {d.protocol && (!d.protocol.paper || d.protocols.length > 1 || d.unevaluated.length > 0) && (
              <div className={`banner ${d.protocol.paper ? "banner-info" : "banner-warn"}`} data-testid="protocol-banner">
                Every cell pools <strong>{d.protocol.label}</strong>
                {d.protocol.paper ? " (the paper's protocol)." : ": not the paper's protocol (100 sampled episodes on each of 1.0 / 0.8 / 0.6, nominal), so not comparable with the paper's rows."}
                {d.protocols.length > 1 && (
                  <>{" "}<select aria-label="Evaluation protocol" data-testid="protocol-select" value={d.protocol.key}
                    onChange={(e) => set({ protocol: e.target.value })}>
                    {d.protocols.map((p) => <option key={p.key} value={p.key}>{p.label} ({p.runs} run{p.runs === 1 ? "" : "s"})</option>)}
                  </select></>
                )}
                {d.unevaluated.length > 0 && (
                  <>{" "}{d.unevaluated.length} run{d.unevaluated.length === 1 ? " has" : "s have"} no evaluation of it
                    {" "}(<span data-testid="protocol-missing">{d.unevaluated.map((x) => `#${x}`).join(", ")}</span>).{" "}
                    <button type="button" className="link-button" onClick={() => void evaluateMissing(d.unevaluated, true)}>Evaluate the finished ones…</button></>
                )}
              </div>
            )}
            <TableView table={table} showPaper={showPaper} showCi={showCi} notes={notes} />
            <p className="footnote muted small">
              Best of ours in bold (highest return and ratio, lowest P<sub>suc</sub>) only where its 95% interval across seeds clears every other row's{d.task === 1 ? "; Task 1 ranks flat and hierarchical returns apart, they are not comparable" : ""}.
              Rows hold like runs: a setting that differs from the spec's makes its own row, named by it; a second run of a seed counts once. A row of one seed has no interval across seeds (one over its episodes is marked "episodes").
              CI: {d.ci_method}. Power: sum over the episode of |ctrl · joint velocity|, successful episodes only.
            </p>
          </div>

          <CompareWatch rows={ours} />
          {d.run_ids.length > 0 && (
            <SideBySide task={d.task} title="Watch these side by side" candidates={d.run_ids}
              initial={d.source === "selection" ? d.run_ids : [...new Set([...ours.map((r) => r.runs[0] as number), ...d.run_ids])].slice(0, Math.max(2, ours.length))} />
          )}

          <div className="card">
            <div className="card-head">
              <h2>Aggregates over runs <span className="muted small">rliable: IQM, probability of improvement, performance profile</span></h2>
            </div>
            <AggregatesView agg={d} stem={stem} archOf={new Map(d.rows.map((r) => [r.label, r.arch]))} notes={notes} />
            <p className="footnote muted small">{d.aggregate_method}.</p>
          </div>

          {repro.data && (
            <div className="card">
              <div className="card-head">
                <h2>Reproduction <span className="muted small">the paper's findings, our runs' evidence (all runs, nominal evaluations)</span></h2>
                <div className="grow" />
                <BudgetControl id="repro-budget" budget={reproBudget} suggestions={budgetSteps}
                  onChange={(b) => set({ repro_budget: b == null ? null : String(b) })} />
              </div>
              {repro.data.budget != null && (
                <div className="banner banner-info" data-testid="repro-budget-banner">
                  Findings at a common budget of <strong>{compactSteps(repro.data.budget)}</strong> physics steps: each run's evaluation whose checkpoint is nearest it, within {Math.round(repro.data.budget_tolerance * 100)}%.
                  {repro.data.missing_at_budget.length > 0 && (
                    <>{" "}{repro.data.missing_at_budget.length} run{repro.data.missing_at_budget.length === 1 ? " has" : "s have"} none and {repro.data.missing_at_budget.length === 1 ? "is" : "are"} left out
                      {" "}(<span data-testid="repro-budget-missing">{repro.data.missing_at_budget.map((x) => `#${x}`).join(", ")}</span>).</>
                  )}
                </div>
              )}
              <ReproductionView findings={repro.data.findings} task={d.task} level={repro.data.level} tolerance={repro.data.budget_tolerance} />
            </div>
          )}

          <div className="card">
            <div className="card-head">
              <h2>Training curves <span className="muted small">mean ± std across seeds</span></h2>
              <div className="grow" />
              <div className="curve-picks" role="group" aria-label="Curves">
                {CURVE_CHOICES.map((c) => (
                  <label key={c.key} className="check-label">
                    <input type="checkbox" checked={keys.includes(c.key)} onChange={(e) => {
                      const next = e.target.checked ? [...keys, c.key] : keys.filter((k) => k !== c.key);
                      set({ curves: next.length && next.join(",") !== DEFAULT_CURVES.join(",") ? CURVE_CHOICES.map((x) => x.key).filter((k) => next.includes(k)).join(",") : null });
                    }} /> {c.label}
                  </label>
                ))}
              </div>
              <label className="slider-label">
                Smoothing
                <input type="range" min={0} max={0.95} step={0.05} value={smoothing} onChange={(e) => setSmoothing(Number(e.target.value))} aria-label="Smoothing" />
                <output>{fixed(smoothing, 2)}</output>
              </label>
              <Segmented label="Resolution" value={grid} onChange={(g) => set({ grid: g === 250 ? null : String(g) })}
                options={GRID_CHOICES.map((g) => ({ value: g, label: String(g), title: `${g} points per curve` }))} />
            </div>
            {!anyCurves ? (
              <EmptyState title="No training curves yet">Curves appear once runs of this task have reported their first iterations.</EmptyState>
            ) : (
              <div className="chart-grid two" data-testid="compare-charts">
                {charts.map((c) => (
                  <Chart key={c.key} title={CURVE_CHOICES.find((x) => x.key === c.key)?.label ?? c.key} x={c.x} xKind="steps"
                    lines={c.lines} syncKey="compare" height={260} exportName={`${stem}-${c.key.replace(/\W+/g, "_")}`}
                    yRange={c.key === "episode/success_ratio" ? [0, 1] : undefined} testId={`compare-chart-${c.key}`} />
                ))}
              </div>
            )}
          </div>
        </>
      )}
      {!d && !data.loading && !data.error && <EmptyState title="Nothing to compare" />}
      {evaluate && (
        <EvaluateDialog runs={evaluate} step={evaluateStep} onClose={(n) => {
          setEvaluate(null);
          if (n) setNotice(n.text);
        }} />
      )}
    </section>
  );
}
