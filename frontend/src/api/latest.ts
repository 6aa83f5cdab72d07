// The latest speed and success ratio of many runs, for the runs table. Finished runs are
// asked once; running ones again whenever the table refreshes. At most a few requests at once.
import { useEffect, useMemo, useRef, useState } from "react";
import { api, unwrap } from "./client";
import { TERMINAL, type RunPublic } from "./types";

export const LATEST_KEYS = ["steps_per_second", "episode/success_ratio"] as const;

export interface Latest {
  stepsPerSecond: number | null;
  successRatio: number | null;
  /** The run's status when this was fetched: a terminal one is never fetched again. */
  status: string;
  stepsDone: number;
}

function last(values: number[] | undefined): number | null {
  if (!values || values.length === 0) return null;
  const v = values[values.length - 1];
  return v == null || !Number.isFinite(v) ? null : v;
}

export async function fetchLatest(run: RunPublic): Promise<Latest> {
  const data = await unwrap(api.GET("/api/runs/{run_id}/metrics", {
    params: { path: { run_id: run.id }, query: { keys: [...LATEST_KEYS], max_points: 3 } },
  }));
  return {
    stepsPerSecond: last(data["steps_per_second"]?.values),
    successRatio: last(data["episode/success_ratio"]?.values),
    status: run.status,
    stepsDone: run.steps_done,
  };
}

function stale(run: RunPublic, have: Latest | undefined): boolean {
  if (!have) return true;
  if (TERMINAL.has(have.status as RunPublic["status"])) return false;
  return have.status !== run.status || have.stepsDone !== run.steps_done || run.status === "running";
}

export function useLatest(runs: readonly RunPublic[], concurrency = 4): Map<number, Latest> {
  const cache = useRef(new Map<number, Latest>());
  const busy = useRef(new Set<number>());
  const [version, setVersion] = useState(0);

  useEffect(() => {
    let alive = true;
    const todo = runs.filter((r) => r.status !== "queued" && !busy.current.has(r.id) && stale(r, cache.current.get(r.id)));
    let next = 0;
    const worker = async () => {
      while (alive && next < todo.length) {
        const run = todo[next++] as RunPublic;
        busy.current.add(run.id);
        try {
          const got = await fetchLatest(run);
          cache.current.set(run.id, got);
          if (alive) setVersion((v) => v + 1);
        } catch {
          /* shown as "–"; asked again on the next refresh */
        } finally {
          busy.current.delete(run.id);
        }
      }
    };
    for (let i = 0; i < Math.min(concurrency, todo.length); i++) void worker();
    return () => {
      alive = false;
    };
  }, [runs, concurrency]);

  // A new map per update, so that what depends on it recomputes.
  return useMemo(() => new Map(cache.current), [version]);
}

/** Steps per second: the engine's own figure, else the average since the run started. */
export function speedOf(run: RunPublic, latest: Latest | undefined, now = Date.now()): number | null {
  if (latest?.stepsPerSecond) return latest.stepsPerSecond;
  if (!run.started_at || run.steps_done <= 0) return null;
  const end = run.finished_at ? Date.parse(run.finished_at) : now;
  const secs = (end - Date.parse(run.started_at)) / 1000;
  return secs > 0 ? run.steps_done / secs : null;
}
