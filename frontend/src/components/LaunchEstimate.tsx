// The Launch form's estimate: wall time of what it is about to queue, from the measured
// throughput of recent runs of the same task and architecture on the connected workers.
import { api, unwrap } from "../api/client";
import { useApi } from "../api/hooks";
import type { ArchCode } from "../api/types";
import { ARCH_LABEL, type Arch } from "../lib/archs";
import { duration } from "../lib/format";

export function LaunchEstimate({ task, archs, stepsOf, seeds }: {
  task: number; archs: Arch[]; stepsOf: (arch: Arch) => number; seeds: number;
}) {
  const key = archs.length && seeds > 0 ? `estimate:${task}:${archs.map((a) => `${a}=${stepsOf(a)}`).join(",")}:${seeds}` : null;
  const est = useApi(key, () => Promise.all(archs.map((arch) => unwrap(api.GET("/api/estimate", {
    params: { query: { task: task as 1 | 2 | 3, arch: arch as ArchCode, total_steps: stepsOf(arch), runs: seeds } },
  })).then((e) => ({ arch, e })))), 30_000);
  if (!est.data) return null;
  const missing = est.data.filter((x) => x.e.seconds == null).map((x) => ARCH_LABEL[x.arch]);
  const known = est.data.filter((x) => x.e.seconds != null);
  const seconds = known.reduce((a, x) => a + (x.e.seconds ?? 0), 0);
  const workers = est.data[0]?.e.workers ?? 0;
  return (
    <div className="muted small" data-testid="launch-estimate" title={known.map((x) => `${ARCH_LABEL[x.arch]}: ${x.e.detail}`).join("\n")}>
      {known.length > 0 && <>About <strong>{duration(seconds)}</strong> on {workers || 1} worker{workers === 1 || !workers ? "" : "s"}{workers ? "" : " (none is connected now)"}{missing.length ? " for the measured architectures" : ""}. </>}
      {missing.length > 0 && <>No measurement yet for {missing.join(", ")} on Task {task} (no run of it has trained).</>}
    </div>
  );
}
