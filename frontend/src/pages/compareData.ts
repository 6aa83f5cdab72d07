// Data of the Compare page, from either source: the service's comparison of a whole task,
// or a selection of runs aggregated here (same rules: pooled episodes, seed-resampled
// intervals, bucket-mean curves with the std across seeds).
import { api, unwrap } from "../api/client";
import type { CompareResponse, EvaluationPublic, RunPublic } from "../api/types";
import { groupCurves, sortRows, type GroupedCurve } from "../lib/aggregate";
import { archLabel } from "../lib/archs";
import { poolCells, type SeedCell } from "../lib/pool";
import type { RowLike } from "../lib/table";

export interface CompareData {
  task: number;
  rows: RowLike[];
  curves: Record<string, GroupedCurve[]>;
  /** Runs in the comparison (task mode: those the table or curves use). */
  runIds: number[];
  ciMethod: string;
  source: "task" | "selection";
  /** Tasks present in a selection (a selection may mix them). */
  tasks: number[];
}

export async function fetchTaskCompare(task: number, keys: string[], gridPoints: number): Promise<CompareData> {
  const res: CompareResponse = await unwrap(api.GET("/api/compare", {
    params: { query: { task: task as 1 | 2 | 3, curve_keys: keys, grid_points: gridPoints } },
  }));
  const curves: Record<string, GroupedCurve[]> = {};
  const ids = new Set<number>();
  for (const [k, list] of Object.entries(res.curves)) {
    curves[k] = sortRows(list).map((c) => {
      c.runs.forEach((r) => ids.add(r));
      return { arch: c.arch, variant: c.variant, runs: c.runs, steps: c.steps, mean: c.mean, std: c.std, n: c.n };
    });
  }
  res.rows.forEach((r) => r.runs.forEach((id) => ids.add(id)));
  return {
    task, rows: res.rows, curves, runIds: [...ids].sort((a, b) => a - b), ciMethod: res.ci_method,
    source: "task", tasks: [task],
  };
}

type PaperRow = { arch: string; variant: string; label: string; terrains: Record<string, Record<string, number | null>> };

async function paperRows(task: number): Promise<PaperRow[]> {
  const ref = await unwrap(api.GET("/api/reference", { params: { query: { task: task as 1 | 2 | 3 } } }));
  return ((ref.tasks as Record<string, PaperRow[]> | undefined)?.[String(task)]) ?? [];
}

async function latestEvaluation(runId: number): Promise<EvaluationPublic | undefined> {
  const list = await unwrap(api.GET("/api/runs/{run_id}/evaluations", { params: { path: { run_id: runId } } }));
  return list.filter((e) => e.status === "succeeded").at(-1);
}

async function pool<T, R>(items: readonly T[], limit: number, fn: (item: T) => Promise<R>): Promise<R[]> {
  const out: R[] = new Array(items.length);
  let next = 0;
  const worker = async () => {
    while (next < items.length) {
      const i = next++;
      out[i] = await fn(items[i] as T);
    }
  };
  await Promise.all(Array.from({ length: Math.min(limit, items.length) }, worker));
  return out;
}

export async function fetchSelectionCompare(
  ids: number[], task: number | null, keys: string[], gridPoints: number,
): Promise<CompareData> {
  const runs = await pool(ids, 6, (id) => unwrap(api.GET("/api/runs/{run_id}", { params: { path: { run_id: id } } })));
  const tasks = [...new Set(runs.map((r) => r.task))].sort();
  const t = task != null && tasks.includes(task) ? task : (tasks[0] ?? 1);
  const mine = runs.filter((r) => r.task === t);
  const [paper, evals, series] = await Promise.all([
    paperRows(t),
    pool(mine, 6, (r) => latestEvaluation(r.id)),
    pool(mine, 6, (r) => unwrap(api.GET("/api/runs/{run_id}/metrics", {
      params: { path: { run_id: r.id }, query: { keys, max_points: 1000 } },
    }))),
  ]);

  const groups = new Map<string, { arch: string; variant: string; runs: RunPublic[]; evals: (EvaluationPublic | undefined)[] }>();
  mine.forEach((r, i) => {
    const key = `${r.arch}|${r.variant}`;
    const g = groups.get(key) ?? { arch: r.arch, variant: r.variant, runs: [], evals: [] };
    g.runs.push(r);
    g.evals.push(evals[i]);
    groups.set(key, g);
  });
  const rows: RowLike[] = [];
  for (const g of groups.values()) {
    const evaluated = g.runs.filter((_, i) => g.evals[i]);
    const terrains: RowLike["terrains"] = {};
    const keysOf = new Set(g.evals.flatMap((e) => (e ? Object.keys(e.terrains) : [])));
    for (const tk of keysOf) {
      const cells = g.evals.filter((e): e is EvaluationPublic => Boolean(e?.terrains[tk]))
        .map((e) => e.terrains[tk] as unknown as SeedCell);
      if (cells.length) terrains[tk] = poolCells(cells);
    }
    const p = paper.find((x) => x.arch === g.arch && x.variant === g.variant);
    rows.push({
      arch: g.arch, variant: g.variant, seeds: [...new Set(evaluated.map((r) => r.seed))].sort((a, b) => a - b),
      runs: evaluated.map((r) => r.id), terrains, paper: p?.terrains ?? null, paper_label: p?.label ?? archLabel(g.arch, g.variant),
    });
  }
  const curves: Record<string, GroupedCurve[]> = {};
  for (const k of keys) {
    curves[k] = groupCurves(mine.map((r, i) => ({
      runId: r.id, arch: r.arch, variant: r.variant, series: series[i]?.[k] ?? { steps: [], values: [] },
    })), gridPoints);
  }
  return {
    task: t, rows: sortRows(rows), curves, runIds: mine.map((r) => r.id), source: "selection", tasks,
    ciMethod: "95% percentile bootstrap of the pooled value, 2000 resamples of whole seeds (needs two seeds or more)",
  };
}
