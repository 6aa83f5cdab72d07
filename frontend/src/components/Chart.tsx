// One uPlot chart: lines, optional mean +- std bands, a React legend with values under the
// cursor, click-to-hide, drag-to-zoom (double click resets), PNG export.
import { useEffect, useMemo, useRef, useState } from "react";
import uPlot from "uplot";
import "uplot/dist/uPlot.min.css";
import { compactSteps, duration, num } from "../lib/format";

export interface LineSpec {
  label: string;
  color: string;
  values: (number | null)[];
  dash?: number[];
  width?: number;
  /** Shaded band (e.g. mean - std .. mean + std), drawn in the line's colour. */
  band?: { lower: (number | null)[]; upper: (number | null)[] };
  /** Drawn thin and pale, left out of the legend (the raw curve behind a smoothed one). */
  faint?: boolean;
}

/** "ratio": a threshold in [0, 1] (performance profiles). */
export type XKind = "steps" | "wall" | "ratio";

export interface ChartProps {
  title: string;
  x: number[];
  xKind: XKind;
  lines: LineSpec[];
  height?: number;
  /** Charts with the same key share the cursor. */
  syncKey?: string;
  /** File name (without .png) for the export button; no button when absent. */
  exportName?: string;
  yRange?: [number, number];
  testId?: string;
}

function withAlpha(hex: string, alpha: number): string {
  const m = /^#([0-9a-f]{6})$/i.exec(hex);
  if (!m?.[1]) return hex;
  const n = parseInt(m[1], 16);
  return `rgba(${(n >> 16) & 255}, ${(n >> 8) & 255}, ${n & 255}, ${alpha})`;
}

function xFormatter(kind: XKind): (v: number) => string {
  if (kind === "ratio") return (v) => v.toFixed(2);
  return kind === "wall" ? (v) => duration(v) : (v) => compactSteps(v);
}

interface Layout {
  data: uPlot.AlignedData;
  series: uPlot.Series[];
  bands: uPlot.Band[];
  /** Index into uPlot's series of each legend line (null for faint ones). */
  legendIndex: (number | null)[];
  hidden: Set<number>;
}

function layout(x: number[], lines: LineSpec[]): Layout {
  const data: (number | null)[][] = [x];
  const series: uPlot.Series[] = [{}];
  const bands: uPlot.Band[] = [];
  const legendIndex: (number | null)[] = [];
  const hidden = new Set<number>();
  for (const line of lines) {
    if (line.band) {
      data.push(line.band.upper, line.band.lower);
      const hi = data.length - 2;
      series.push({ stroke: "transparent", width: 0, points: { show: false }, spanGaps: true, label: `${line.label} +std` });
      series.push({ stroke: "transparent", width: 0, points: { show: false }, spanGaps: true, label: `${line.label} -std` });
      hidden.add(hi).add(hi + 1);
      bands.push({ series: [hi, hi + 1], fill: withAlpha(line.color, 0.16) });
    }
    data.push(line.values);
    series.push({
      label: line.label,
      stroke: line.faint ? withAlpha(line.color, 0.25) : line.color,
      width: line.width ?? (line.faint ? 1 : 1.75),
      dash: line.dash,
      spanGaps: true,
      points: { show: false },
    });
    if (line.faint) hidden.add(data.length - 1);
    legendIndex.push(line.faint ? null : data.length - 1);
  }
  return { data: data as uPlot.AlignedData, series, bands, legendIndex, hidden };
}

/** Auto range with some headroom; a flat line gets a band around it instead of 0..100. */
function yAuto(_u: uPlot, min: number | null, max: number | null): uPlot.Range.MinMax {
  if (min == null || max == null) return [0, 1];
  if (min === max) {
    const pad = Math.abs(min) > 0 ? Math.abs(min) * 0.1 : 1;
    return [min - pad, max + pad];
  }
  return uPlot.rangeNum(min, max, 0.1, true);
}

function tick(v: number): string {
  const a = Math.abs(v);
  if (a !== 0 && (a < 1e-3 || a >= 1e6)) return v.toExponential(1).replace("e+", "e");
  if (a >= 1e4) return compactSteps(v);
  return String(Number(v.toPrecision(4)));
}

/** Room for the longest tick label, so that small or long numbers are not cut off. */
function yAxisSize(_u: uPlot, values: string[] | null): number {
  const longest = Math.max(3, ...(values ?? []).map((s) => s.length));
  return Math.ceil(longest * 6.6) + 16;
}

function signature(lines: LineSpec[]): string {
  return lines.map((l) => `${l.label}|${l.color}|${l.band ? 1 : 0}|${l.faint ? 1 : 0}|${(l.dash ?? []).join(".")}`).join(";");
}

export function Chart({ title, x, xKind, lines, height = 220, syncKey, exportName, yRange, testId }: ChartProps) {
  const wrap = useRef<HTMLDivElement>(null);
  const plot = useRef<uPlot | null>(null);
  const zoomed = useRef(false);
  const [cursorIdx, setCursorIdx] = useState<number | null>(null);
  const [off, setOff] = useState<Set<string>>(new Set());
  const lay = useMemo(() => layout(x, lines), [x, lines]);
  const sig = signature(lines) + `|${xKind}|${syncKey ?? ""}|${yRange?.join(",") ?? ""}`;
  const layRef = useRef(lay);
  layRef.current = lay;

  useEffect(() => {
    const el = wrap.current;
    if (!el) return;
    const fmtX = xFormatter(xKind);
    const l = layRef.current;
    const opts: uPlot.Options = {
      width: Math.max(200, el.clientWidth),
      height,
      series: l.series,
      bands: l.bands,
      legend: { show: false },
      padding: [8, 12, 0, 4],
      cursor: {
        sync: syncKey ? { key: syncKey } : undefined,
        points: { size: (_u, i) => (l.hidden.has(i) ? 0 : 6) },
        drag: { x: true, y: false, setScale: true },
      },
      scales: { x: { time: false }, y: { range: yRange ?? yAuto } },
      axes: [
        { values: (_u, splits) => splits.map(fmtX), size: 30, gap: 4, stroke: "#5b6472", grid: { stroke: "#eef0f3" }, ticks: { stroke: "#dfe3e8" } },
        { values: (_u, splits) => splits.map(tick), size: yAxisSize, gap: 4, stroke: "#5b6472", grid: { stroke: "#eef0f3" }, ticks: { stroke: "#dfe3e8" } },
      ],
      hooks: {
        setCursor: [(u) => setCursorIdx(u.cursor.idx ?? null)],
        setSelect: [() => { zoomed.current = true; }],
      },
    };
    const u = new uPlot(opts, l.data, el);
    plot.current = u;
    const reset = () => {
      zoomed.current = false;
      u.setData(layRef.current.data, true);
    };
    u.over.addEventListener("dblclick", reset);
    const ro = new ResizeObserver(() => {
      const w = Math.max(200, el.clientWidth);
      if (Math.abs(w - u.width) > 1) u.setSize({ width: w, height });
    });
    ro.observe(el);
    return () => {
      ro.disconnect();
      u.over.removeEventListener("dblclick", reset);
      u.destroy();
      plot.current = null;
    };
    // A new chart only when the shape of the chart changes; data updates go through setData.
  }, [sig, height]);

  useEffect(() => {
    const u = plot.current;
    if (u && u.data !== lay.data) u.setData(lay.data, !zoomed.current);
  }, [lay]);

  useEffect(() => {
    const u = plot.current;
    if (!u) return;
    lines.forEach((line, i) => {
      const idx = lay.legendIndex[i];
      if (idx == null) return;
      const show = !off.has(line.label);
      if (u.series[idx]?.show !== show) u.setSeries(idx, { show });
    });
  }, [off, lines, lay]);

  const toggle = (label: string) =>
    setOff((prev) => {
      const next = new Set(prev);
      if (next.has(label)) next.delete(label);
      else next.add(label);
      return next;
    });

  const at = cursorIdx ?? x.length - 1;
  const fmtX = xFormatter(xKind);
  const legend = lines
    .map((line, i) => ({ line, idx: lay.legendIndex[i] }))
    .filter((e): e is { line: LineSpec; idx: number } => e.idx != null);
  const empty = x.length === 0;

  return (
    <figure className="chart" data-testid={testId}>
      <figcaption>
        <span className="chart-title" title={title}>{title}</span>
        <span className="chart-x">{empty ? "" : `${xKind === "wall" ? "t" : xKind === "ratio" ? "τ" : "step"} ${fmtX(x[at] ?? 0)}`}</span>
        {exportName && !empty && (
          <button type="button" className="icon-button" title="Download as PNG"
            onClick={() => plot.current && exportPng(plot.current, title, legend.map((e) => e.line), exportName)}>
            PNG
          </button>
        )}
      </figcaption>
      <div ref={wrap} className="chart-canvas" style={{ height }} />
      {empty && <div className="chart-empty">no points yet</div>}
      {legend.length > 1 || (legend.length === 1 && legend[0]?.line.band) ? (
        <ul className="chart-legend">
          {legend.map(({ line, idx }) => {
            const v = (lay.data[idx] as (number | null)[])[at];
            return (
              <li key={line.label} className={off.has(line.label) ? "off" : ""} onClick={() => toggle(line.label)} title="click to hide or show">
                <i style={{ background: line.color }} />
                <span>{line.label}</span>
                <b>{num(v ?? null)}</b>
              </li>
            );
          })}
        </ul>
      ) : (
        legend[0] && <div className="chart-value">{num((lay.data[legend[0].idx] as (number | null)[])[at] ?? null)}</div>
      )}
    </figure>
  );
}

/** The plot with a white background, its title and legend, as a PNG download. */
export function exportPng(u: uPlot, title: string, lines: LineSpec[], name: string): void {
  const src = u.ctx.canvas;
  const ratio = src.width / u.width;
  const pad = 12 * ratio;
  const titleH = 28 * ratio;
  const legendH = lines.length ? 24 * ratio * Math.ceil(lines.length / 4) : 0;
  const out = document.createElement("canvas");
  out.width = src.width + 2 * pad;
  out.height = src.height + titleH + legendH + 2 * pad;
  const ctx = out.getContext("2d");
  if (!ctx) return;
  ctx.fillStyle = "#ffffff";
  ctx.fillRect(0, 0, out.width, out.height);
  ctx.fillStyle = "#1d232b";
  ctx.font = `${600} ${14 * ratio}px system-ui, sans-serif`;
  ctx.fillText(title, pad, pad + 16 * ratio);
  ctx.drawImage(src, pad, pad + titleH);
  ctx.font = `${12 * ratio}px system-ui, sans-serif`;
  const colW = (out.width - 2 * pad) / 4;
  lines.forEach((line, i) => {
    const cx = pad + (i % 4) * colW;
    const cy = pad + titleH + src.height + 8 * ratio + Math.floor(i / 4) * 24 * ratio;
    ctx.fillStyle = line.color;
    ctx.fillRect(cx, cy, 14 * ratio, 10 * ratio);
    ctx.fillStyle = "#1d232b";
    ctx.fillText(line.label, cx + 20 * ratio, cy + 10 * ratio);
  });
  out.toBlob((blob) => {
    if (blob) download(blob, `${name}.png`);
  }, "image/png");
}

export function download(blob: Blob, filename: string): void {
  const url = URL.createObjectURL(blob);
  const a = document.createElement("a");
  a.href = url;
  a.download = filename;
  document.body.appendChild(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 1000);
}
