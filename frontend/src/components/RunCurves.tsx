// A run's curves: every metric the engine logs, grouped into charts, with smoothing and a
// choice of x axis (physics steps or wall time). Live while the run trains.
import { useMemo, useState } from "react";
import { api, unwrap } from "../api/client";
import { useApi } from "../api/hooks";
import { TERMINAL, type RunPublic } from "../api/types";
import { archColor, archLabel, rewardTermsUsed } from "../lib/archs";
import { groupMetricKeys, LEG_COLORS, LINE_COLORS, unusedRewardKeys, type ChartGroup } from "../lib/metrics";
import { alignSeries } from "../lib/series";
import { smooth } from "../lib/smoothing";
import { Chart, type LineSpec, type XKind } from "./Chart";
import { EmptyState, Segmented, Spinner } from "./ui";
import { ErrorBanner } from "./ErrorBanner";

const MAX_POINTS = 1000;

function lineColor(group: ChartGroup, label: string, i: number, run: RunPublic): string {
  if (group.lines.length === 1) return archColor(run.arch);
  return LEG_COLORS[label] ?? LINE_COLORS[i % LINE_COLORS.length] ?? "#555";
}

export function RunCurves({ run }: { run: RunPublic }) {
  const live = !TERMINAL.has(run.status);
  const [smoothing, setSmoothing] = useState(0.6);
  const [xKind, setXKind] = useState<XKind>("steps");
  const [filter, setFilter] = useState("");
  const [allTerms, setAllTerms] = useState(false);

  const keys = useApi(`keys:${run.id}`, () => unwrap(api.GET("/api/runs/{run_id}/metric-keys", { params: { path: { run_id: run.id } } })), live ? 5000 : null);
  const keyList = useMemo(() => keys.data ?? [], [keys.data]);
  const curves = useApi(keyList.length ? `curves:${run.id}:${keyList.join(",")}` : null, () => unwrap(api.GET("/api/runs/{run_id}/metrics", {
    params: { path: { run_id: run.id }, query: { keys: keyList, max_points: MAX_POINTS } },
  })), live ? 3000 : null);

  // Terms the architecture is not trained on are logged too (all zero or unrelated): hidden by default.
  const unused = useMemo(() => unusedRewardKeys(keyList, rewardTermsUsed(run.arch, run.task)), [keyList, run.arch, run.task]);
  const groups = useMemo(() => groupMetricKeys(allTerms ? keyList : keyList.filter((k) => !unused.has(k))),
    [keyList, unused, allTerms]);
  const shown = useMemo(() => groups.filter((g) => !filter || g.title.toLowerCase().includes(filter.toLowerCase())
    || g.lines.some((l) => l.key.includes(filter))), [groups, filter]);

  const charts = useMemo(() => {
    const data = curves.data;
    if (!data) return [];
    return shown.map((g) => {
      const present = g.lines.filter((l) => data[l.key]);
      // Wall time: the engine's training clock when each point was logged.
      const aligned = alignSeries(present.map((l) => {
        const s = data[l.key] as NonNullable<typeof data[string]>;
        return { x: xKind === "wall" ? s.wall_times : s.steps, y: s.values };
      }));
      const [x, ...ys] = aligned;
      const lines: LineSpec[] = [];
      present.forEach((l, i) => {
        const color = lineColor(g, l.label, i, run);
        const raw = ys[i] ?? [];
        if (smoothing > 0) lines.push({ label: `${l.label} (raw)`, color, values: raw, faint: true });
        lines.push({ label: l.label, color, values: smoothing > 0 ? smooth(raw, "ema", smoothing) : raw });
      });
      return { group: g, x, lines };
    });
  }, [curves.data, shown, smoothing, xKind, run]);

  if (keys.loading) return <Spinner label="Loading curves" />;
  if (keys.error && !keys.data) return <ErrorBanner error={keys.error} onRetry={keys.reload} />;
  if (keyList.length === 0) {
    return (
      <EmptyState title={run.status === "queued" ? "Waiting for a worker" : "No curves yet"}>
        {run.status === "queued" ? "Curves appear after the first training iteration." : "The engine has not reported any metrics for this run."}
      </EmptyState>
    );
  }

  let section = "";
  return (
    <div className="stack">
      <div className="toolbar">
        <label className="slider-label">
          Smoothing
          <input type="range" min={0} max={0.99} step={0.01} value={smoothing} onChange={(e) => setSmoothing(Number(e.target.value))} aria-label="Smoothing" />
          <output>{smoothing.toFixed(2)}</output>
        </label>
        <Segmented label="x axis" value={xKind} onChange={setXKind} options={[
          { value: "steps", label: "Steps" },
          { value: "wall", label: "Wall time", title: "training time (collection and updates) when each point was logged" },
        ]} />
        <input type="search" className="search small" placeholder="Filter charts" value={filter} onChange={(e) => setFilter(e.target.value)} aria-label="Filter charts" />
        {unused.size > 0 && (
          <label className="check-label" title={[...unused].join(", ")}>
            <input type="checkbox" checked={allTerms} onChange={(e) => setAllTerms(e.target.checked)} data-testid="all-reward-terms" />
            All reward terms ({unused.size} unused by {archLabel(run.arch)})
          </label>
        )}
        {curves.error && <span className="muted small">refresh failed: {curves.error.message}</span>}
        {live && <span className="live"><i className="live-dot" /> live</span>}
      </div>
      {curves.loading && <Spinner label="Loading curves" />}
      <div className="chart-grid" data-testid="run-charts">
        {charts.map(({ group, x, lines }) => {
          const head = group.section !== section ? <h3 key={`h-${group.section}`} className="chart-section">{group.section}</h3> : null;
          section = group.section;
          return [
            head,
            <Chart key={`${group.section}|${group.title}`} title={group.title} x={x} xKind={xKind} lines={lines}
              syncKey={`run-${run.id}`} exportName={`run${run.id}-${group.title.replace(/[^\w.-]+/g, "_")}`}
              testId={`chart-${group.title}`} height={180} />,
          ];
        })}
      </div>
      {shown.length === 0 && <p className="muted">No chart matches “{filter}”.</p>}
    </div>
  );
}
