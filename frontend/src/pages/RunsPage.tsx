// Runs: the live table. Filters and sorting live in the address; select rows to cancel,
// evaluate or compare them.
import { useMemo, useState } from "react";
import { api, unwrap, type ApiError } from "../api/client";
import { useApi } from "../api/hooks";
import { latestOf, speedOf, type Latest } from "../api/latest";
import { TERMINAL, type ArchCode, type RunPublic } from "../api/types";
import { useAuth } from "../auth";
import { EvaluateDialog } from "../components/EvaluateDialog";
import { ExampleOffer } from "../components/ExampleOffer";
import { ArchTag, EmptyState, Modal, ProgressBar, SkeletonRows, StatusBadge } from "../components/ui";
import { ErrorBanner } from "../components/ErrorBanner";
import { CheckMenu, ColumnChooser, ConfigDiff, InlineText, TagDialog, Tags, patchRun } from "../components/Tracker";
import { splitFilters } from "../lib/tracker";
import { ARCHS, ARCH_LABEL, TASKS, TASK_NAME, isArch } from "../lib/archs";
import { duration, etaSeconds, fixed, num, relativeTime } from "../lib/format";
import { Link, navigate, useLocation, withQuery } from "../router";

const STATUSES = ["queued", "running", "succeeded", "failed", "cancelled"] as const;
type Status = (typeof STATUSES)[number];
const PAGE = 50;
const SERVER_LIMIT = 500;

type SortKey = "id" | "task" | "arch" | "seed" | "status" | "progress" | "speed" | "eta" | "success" | "created";
type Column = "task" | "arch" | "seed" | "status" | "progress" | "speed" | "eta" | "success" | "memory" | "created" | "tags" | "notes";
const COLUMNS: { key: Column; label: string }[] = [
  { key: "task", label: "Task" }, { key: "arch", label: "Arch" }, { key: "seed", label: "Seed" },
  { key: "status", label: "Status" }, { key: "progress", label: "Progress" }, { key: "speed", label: "Steps/s" },
  { key: "eta", label: "ETA" }, { key: "success", label: "Success" }, { key: "memory", label: "Peak memory" },
  { key: "created", label: "Created" },
  { key: "tags", label: "Tags" }, { key: "notes", label: "Notes" },
];
const COLUMNS_KEY = "hddrl.runs.columns";

function loadColumns(): Set<Column> {
  try {
    const raw = localStorage.getItem(COLUMNS_KEY);
    if (raw) return new Set((JSON.parse(raw) as Column[]).filter((c) => COLUMNS.some((x) => x.key === c)));
  } catch {
    /* a broken setting is dropped */
  }
  return new Set(COLUMNS.map((c) => c.key).filter((c) => c !== "notes" && c !== "memory"));
}

interface Row {
  run: RunPublic;
  latest: Latest | undefined;
  speed: number | null;
  eta: number | null;
}

function haystack(r: RunPublic): string {
  return [
    `#${r.id}`, r.id, r.label, r.arch, r.name ?? "", ...(r.tags ?? []), `task${r.task}`, `t${r.task}`, TASK_NAME[r.task as 1 | 2 | 3] ?? "", r.status,
    `seed${r.seed}`, r.worker ?? "", r.study_id ? `study${r.study_id}` : "", r.variant === "transfer" ? "tl transfer" : "",
  ].join(" ").toLowerCase();
}

export function matches(r: RunPublic, q: string): boolean {
  const text = haystack(r);
  return q.toLowerCase().split(/\s+/).filter(Boolean).every((t) => text.includes(t.replace(/\s/g, "")));
}

function sortValue(row: Row, key: SortKey): number | string {
  const r = row.run;
  switch (key) {
    case "id": return r.id;
    case "task": return r.task;
    case "arch": return ARCHS.indexOf(r.arch as (typeof ARCHS)[number]);
    case "seed": return r.seed;
    case "status": return STATUSES.indexOf(r.status);
    case "progress": return r.progress;
    case "speed": return row.speed ?? -1;
    case "eta": return row.eta ?? Number.POSITIVE_INFINITY;
    case "success": return row.latest?.successRatio ?? -1;
    case "created": return r.created_at;
  }
}

function sortRows(rows: Row[], sort: SortKey, dir: number): Row[] {
  const out = [...rows];
  out.sort((a, b) => {
    const x = sortValue(a, sort);
    const y = sortValue(b, sort);
    return (x < y ? -1 : x > y ? 1 : 0) * dir || b.run.id - a.run.id;
  });
  return out;
}

export function RunsPage() {
  const { path, query } = useLocation();
  const { withToken } = useAuth();
  const task = query.get("task");
  const arch = query.get("arch");
  const status = query.get("status");
  // Several states at once: ?status=queued,running (the API takes status repeated).
  const states = useMemo(() => (status ?? "").split(",").filter((x): x is Status => (STATUSES as readonly string[]).includes(x)), [status]);
  const study = query.get("study");
  const tag = query.get("tag");
  const config = query.get("config");
  const archived = query.get("archived");
  const q = query.get("q") ?? "";
  const sort = (query.get("sort") as SortKey | null) ?? "id";
  const dir = query.get("dir") === "asc" ? 1 : -1;
  const page = Math.max(0, Number(query.get("page") ?? 0) || 0);
  const offset = Math.max(0, Number(query.get("offset") ?? 0) || 0);
  const [selected, setSelected] = useState<Set<number>>(new Set());
  const [dialog, setDialog] = useState<"cancel" | "evaluate" | "tag" | "diff" | null>(null);
  const [columns, setColumns] = useState<Set<Column>>(loadColumns);
  const [configText, setConfigText] = useState(config ?? "");
  const show = (c: Column) => columns.has(c);
  const [notice, setNotice] = useState<{ kind: "ok" | "error"; text: string } | null>(null);

  const set = (changes: Record<string, string | null>) =>
    navigate(withQuery(path, query, { page: null, ...changes }), { replace: true });

  const key = JSON.stringify({ task, arch, status, study, offset, tag, config, archived });
  const runs = useApi(key, () => unwrap(api.GET("/api/runs", {
    params: { query: {
      task: task ? (Number(task) as 1 | 2 | 3) : undefined,
      arch: arch && isArch(arch) ? (arch as ArchCode) : undefined,
      status: states.length ? states : undefined,
      study: study ? Number(study) : undefined,
      tag: tag ? [tag] : undefined,
      config: config ? splitFilters(config) : undefined,
      archived: archived === "include" || archived === "only" ? archived : undefined,
      offset, limit: SERVER_LIMIT,
    } },
  })), 2000);

  const items = runs.data?.items;
  const filtered = useMemo(() => (items ?? []).filter((r) => matches(r, q)), [items, q]);
  const now = runs.at ?? Date.now();
  const rows: Row[] = useMemo(() => filtered.map((run) => {
    const l = latestOf(run);
    const speed = speedOf(run, l, now);
    return { run, latest: l, speed, eta: run.status === "running" ? etaSeconds(run.steps_done, run.total_steps, speed) : null };
  }), [filtered, now]);
  const sorted = useMemo(() => sortRows(rows, sort, dir), [rows, sort, dir]);
  const pages = Math.max(1, Math.ceil(sorted.length / PAGE));
  const visible = sorted.slice(page * PAGE, (page + 1) * PAGE);
  const selectedRuns = (items ?? []).filter((r) => selected.has(r.id));
  const filtersOn = Boolean(task || arch || status || study || q || tag || config || archived);
  const chooseColumns = (next: Set<Column>) => {
    setColumns(next);
    try {
      localStorage.setItem(COLUMNS_KEY, JSON.stringify([...next]));
    } catch {
      /* storage disabled */
    }
  };
  const archiveSelected = async () => {
    const done = selectedRuns.filter((r) => TERMINAL.has(r.status) && !r.archived);
    const errors: string[] = [];
    for (const r of done) {
      try {
        await withToken(() => unwrap(api.POST("/api/runs/{run_id}/archive", { params: { path: { run_id: r.id } } })));
      } catch (exc) {
        errors.push(`#${r.id}: ${(exc as ApiError).message}`);
      }
    }
    setNotice(errors.length ? { kind: "error", text: errors.join("; ") }
      : { kind: "ok", text: `Archived ${done.length} run${done.length === 1 ? "" : "s"} (Archived: show, in the filters, to see them).` });
    setSelected(new Set());
    runs.reload();
  };

  const toggle = (id: number) => setSelected((prev) => {
    const next = new Set(prev);
    if (next.has(id)) next.delete(id);
    else next.add(id);
    return next;
  });
  const allVisible = visible.length > 0 && visible.every((r) => selected.has(r.run.id));
  const toggleAll = () => setSelected((prev) => {
    const next = new Set(prev);
    for (const r of visible) {
      if (allVisible) next.delete(r.run.id);
      else next.add(r.run.id);
    }
    return next;
  });

  const header = (k: SortKey, label: string, cls = "") => (
    <th className={`sortable ${cls}`} aria-sort={sort === k ? (dir > 0 ? "ascending" : "descending") : "none"}>
      <button type="button" onClick={() => set({ sort: k === "id" ? null : k, dir: sort === k && dir < 0 ? "asc" : null })}>
        {label}{sort === k ? (dir > 0 ? " ▲" : " ▼") : ""}
      </button>
    </th>
  );

  const cancelSelected = async () => {
    const open = selectedRuns.filter((r) => !TERMINAL.has(r.status));
    let done = 0;
    const errors: string[] = [];
    for (const r of open) {
      try {
        await withToken(() => unwrap(api.POST("/api/runs/{run_id}/cancel", { params: { path: { run_id: r.id } } })));
        done++;
      } catch (exc) {
        errors.push(`#${r.id}: ${(exc as ApiError).message}`);
      }
    }
    setDialog(null);
    setNotice(errors.length
      ? { kind: "error", text: `Cancelled ${done}; ${errors.length} failed: ${errors.join("; ")}` }
      : { kind: "ok", text: `Cancelled ${done} run${done === 1 ? "" : "s"}${open.length < selectedRuns.length ? ` (${selectedRuns.length - open.length} had already ended)` : ""}.` });
    runs.reload();
  };

  return (
    <section className="stack">
      <div className="page-head">
        <h1>Runs</h1>
        <span className="live" title="The table refreshes every 2 seconds">
          <i className={runs.error ? "live-dot down" : "live-dot"} />
          {runs.error ? "offline" : runs.at ? `live · ${runs.data?.total ?? 0} runs` : "loading"}
        </span>
        <div className="grow" />
        <Link className="button primary" to="/launch">Launch</Link>
      </div>

      <div className="toolbar">
        <input type="search" className="search" placeholder="Search: id, arch, status, worker, seed3…" value={q}
          onChange={(e) => set({ q: e.target.value })} aria-label="Search runs" />
        <select value={task ?? ""} onChange={(e) => set({ task: e.target.value })} aria-label="Task">
          <option value="">All tasks</option>
          {TASKS.map((t) => <option key={t} value={t}>Task {t} · {TASK_NAME[t]}</option>)}
        </select>
        <select value={arch ?? ""} onChange={(e) => set({ arch: e.target.value })} aria-label="Architecture">
          <option value="">All architectures</option>
          {ARCHS.map((a) => <option key={a} value={a}>{ARCH_LABEL[a]}</option>)}
        </select>
        <CheckMenu label="Status" allLabel="All statuses" options={STATUSES} chosen={states}
          onChange={(next) => set({ status: next.length ? next.join(",") : null })} />
        <select value={archived ?? ""} onChange={(e) => set({ archived: e.target.value })} aria-label="Archived">
          <option value="">Not archived</option>
          <option value="include">With archived</option>
          <option value="only">Archived only</option>
        </select>
        <form onSubmit={(e) => { e.preventDefault(); set({ config: configText.trim() || null }); }}>
          <input type="search" className="search" placeholder="Config: lr < 1e-4; n_envs = 8" value={configText}
            onChange={(e) => setConfigText(e.target.value)} aria-label="Config filter" title="Config filters (key, = != < <= > >=, value), separated by ; (Enter applies)" />
        </form>
        {study && (
          <span className="chip">study {study} <button type="button" aria-label="Remove study filter" onClick={() => set({ study: null })}>×</button></span>
        )}
        {study && <Link className="button" to={`/launch?study=${study}`}
          title="The Launch form with this study's tasks, architectures, steps and overrides, seeds after its own">Launch like this…</Link>}
        {study && <a className="button" href={`/api/studies/${study}/bundle`} download={`study-${study}.tar`}
          title="Every run of the study with its evaluations and replays, for hddrl import into another service">Download study bundle</a>}
        {tag && (
          <span className="chip">tag {tag} <button type="button" aria-label="Remove tag filter" onClick={() => set({ tag: null })}>×</button></span>
        )}
        <ColumnChooser columns={COLUMNS} shown={columns} onChange={chooseColumns} />
        {filtersOn && <button type="button" className="link-button" onClick={() => navigate("/runs", { replace: true })}>Clear filters</button>}
      </div>

      {selected.size > 0 && (
        <div className="selection-bar" role="toolbar" aria-label="Selected runs">
          <strong>{selected.size} selected</strong>
          <button type="button" className="primary" onClick={() => navigate(`/compare?runs=${[...selected].sort((a, b) => a - b).join(",")}`)}>Compare</button>
          <button type="button" onClick={() => setDialog("evaluate")}>Evaluate…</button>
          <button type="button" onClick={() => setDialog("tag")}>Tag…</button>
          <button type="button" disabled={selected.size < 2} title="The settings that differ" onClick={() => setDialog("diff")}>Config diff</button>
          <button type="button" disabled={!selectedRuns.some((r) => TERMINAL.has(r.status) && !r.archived)} onClick={() => void archiveSelected()}>Archive</button>
          <button type="button" className="danger-ghost" disabled={!selectedRuns.some((r) => !TERMINAL.has(r.status))} onClick={() => setDialog("cancel")}>Cancel runs…</button>
          <button type="button" className="link-button" onClick={() => setSelected(new Set())}>Clear selection</button>
        </div>
      )}
      {notice && (
        <div className={`banner ${notice.kind === "ok" ? "banner-ok" : "banner-error"}`} role="status">
          {notice.text} <button type="button" className="link-button" onClick={() => setNotice(null)}>Dismiss</button>
        </div>
      )}
      {runs.error && <ErrorBanner error={runs.error} at={runs.at} onRetry={runs.reload} />}

      {!runs.loading && items && items.length === 0 && !filtersOn ? (
        <EmptyState title="No runs yet" action={<Link className="button primary" to="/launch">Launch a run or a study</Link>}>
          Runs appear here as soon as they are queued, with live progress, speed and success ratio.
          <ExampleOffer onLoaded={runs.reload} />
        </EmptyState>
      ) : !runs.loading && items && filtered.length === 0 ? (
        <EmptyState title="No runs match" action={<button type="button" onClick={() => navigate("/runs", { replace: true })}>Clear filters</button>}>
          Nothing matches {q ? <>“{q}”</> : "these filters"}.
        </EmptyState>
      ) : (
        <div className="table-wrap">
          <table className="runs-table" data-testid="runs-table">
            <thead>
              <tr>
                <th className="check"><input type="checkbox" aria-label="Select all shown" checked={allVisible} onChange={toggleAll} /></th>
                {header("id", "Run")}
                {show("task") && header("task", "Task")}
                {show("arch") && header("arch", "Arch")}
                {show("seed") && header("seed", "Seed", "num")}
                {show("status") && header("status", "Status")}
                {show("progress") && header("progress", "Progress")}
                {show("speed") && header("speed", "Steps/s", "num")}
                {show("eta") && header("eta", "ETA", "num")}
                {show("success") && header("success", "Success", "num")}
                {show("memory") && <th className="num" title="Peak resident memory of the training process">Peak memory</th>}
                {show("created") && header("created", "Created")}
                {show("tags") && <th>Tags</th>}
                {show("notes") && <th>Notes</th>}
              </tr>
            </thead>
            <tbody>
              {runs.loading && !items ? <SkeletonRows rows={6} cols={2 + columns.size} /> : visible.map(({ run, latest: l, speed, eta }) => (
                <tr key={run.id} className={selected.has(run.id) ? "selected" : ""} onClick={(e) => {
                  if ((e.target as HTMLElement).closest("input, a, button")) return;
                  navigate(`/runs/${run.id}`);
                }}>
                  <td className="check"><input type="checkbox" aria-label={`Select run ${run.id}`} checked={selected.has(run.id)} onChange={() => toggle(run.id)} /></td>
                  <td>
                    <Link to={`/runs/${run.id}`} className="run-id">#{run.id}</Link>{run.study_id ? <span className="muted small"> · s{run.study_id}</span> : null}
                    {run.archived ? <span className="tag">archived</span> : null}
                    <div className="small"><InlineText value={run.name} placeholder="no name" label={`name of run ${run.id}`}
                      onSave={async (name) => { await withToken(() => patchRun(run.id, { name })); runs.reload(); }} /></div>
                  </td>
                  {show("task") && <td title={TASK_NAME[run.task as 1 | 2 | 3]}>{run.task}</td>}
                  {show("arch") && <td><ArchTag arch={run.arch} variant={run.variant} /></td>}
                  {show("seed") && <td className="num">{run.seed}</td>}
                  {show("status") && <td><StatusBadge status={run.status} />{run.error && run.status !== "failed" && run.status !== "cancelled" ? <span className="warn-dot" title={run.error}>!</span> : null}</td>}
                  {show("progress") && <td className="progress-cell"><ProgressBar done={run.steps_done} total={run.total_steps} status={run.status} /></td>}
                  {show("speed") && <td className="num">{speed != null ? num(Math.round(speed)) : "–"}</td>}
                  {show("eta") && <td className="num">{run.status === "running" ? duration(eta) : "–"}</td>}
                  {show("success") && <td className="num">{fixed(l?.successRatio, 3)}</td>}
                  {show("memory") && <td className="num">{l?.peakMemoryMb != null ? `${Math.round(l.peakMemoryMb)} MiB` : "–"}</td>}
                  {show("created") && <td className="muted" title={run.created_at}>{relativeTime(run.created_at, now)}</td>}
                  {show("tags") && <td><Tags tags={run.tags ?? []} onFilter={(t) => set({ tag: t })} /></td>}
                  {show("notes") && <td className="muted small notes-view">{run.notes ?? ""}</td>}
                </tr>
              ))}
            </tbody>
          </table>
        </div>
      )}

      {(pages > 1 || (runs.data && runs.data.total > SERVER_LIMIT)) && (
        <div className="pager">
          <button type="button" disabled={page === 0} onClick={() => set({ page: String(page - 1) })}>‹ Previous</button>
          <span>page {page + 1} of {pages}</span>
          <button type="button" disabled={page >= pages - 1} onClick={() => set({ page: String(page + 1) })}>Next ›</button>
          {runs.data && runs.data.total > SERVER_LIMIT && (
            <span className="muted">
              runs {offset + 1}–{Math.min(offset + SERVER_LIMIT, runs.data.total)} of {runs.data.total} (newest first){" "}
              <button type="button" className="link-button" disabled={offset === 0} onClick={() => set({ offset: String(Math.max(0, offset - SERVER_LIMIT)) })}>newer</button>{" "}
              <button type="button" className="link-button" disabled={offset + SERVER_LIMIT >= runs.data.total} onClick={() => set({ offset: String(offset + SERVER_LIMIT) })}>older</button>
            </span>
          )}
        </div>
      )}

      {dialog === "cancel" && (
        <Modal title="Cancel runs" onClose={() => setDialog(null)}>
          <p>
            Cancel {selectedRuns.filter((r) => !TERMINAL.has(r.status)).length} run(s)? Queued runs end at once; running
            ones save a checkpoint at their next heartbeat and stop.
          </p>
          <div className="row gap">
            <button type="button" className="danger" onClick={() => void cancelSelected()}>Cancel runs</button>
            <button type="button" onClick={() => setDialog(null)}>Keep them</button>
          </div>
        </Modal>
      )}
      {dialog === "tag" && (
        <TagDialog runIds={[...selected]} onClose={(text) => {
          setDialog(null);
          if (text) setNotice({ kind: "ok", text });
          runs.reload();
        }} />
      )}
      {dialog === "diff" && <ConfigDiff runIds={[...selected].sort((a, b) => a - b)} onClose={() => setDialog(null)} />}
      {dialog === "evaluate" && (
        <EvaluateDialog runs={selectedRuns} onClose={(text) => {
          setDialog(null);
          if (text) setNotice(text);
        }} />
      )}
    </section>
  );
}
