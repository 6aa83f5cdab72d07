// The latest speed and success ratio of a run, as the runs list carries them
// (`latest`: the last value of each metric the runs table shows; no request per row).
import type { RunPublic } from "./types";

export interface Latest {
  stepsPerSecond: number | null;
  successRatio: number | null;
  /** Peak resident memory of the training process (MiB; ``system/rss_peak_mb``). */
  peakMemoryMb: number | null;
}

function finite(v: number | undefined): number | null {
  return v == null || !Number.isFinite(v) ? null : v;
}

export function latestOf(run: RunPublic): Latest {
  const l = run.latest ?? {};
  return { stepsPerSecond: finite(l["steps_per_second"]), successRatio: finite(l["episode/success_ratio"]),
    peakMemoryMb: finite(l["system/rss_peak_mb"]) };
}

/** Steps per second: the engine's own figure, else the average since the run started. */
export function speedOf(run: RunPublic, latest: Latest | undefined, now = Date.now()): number | null {
  if (latest?.stepsPerSecond) return latest.stepsPerSecond;
  if (!run.started_at || run.steps_done <= 0) return null;
  const end = run.finished_at ? Date.parse(run.finished_at) : now;
  const secs = (end - Date.parse(run.started_at)) / 1000;
  return secs > 0 ? run.steps_done / secs : null;
}
