// Organising runs: inline name and notes, tags, resume, archive, delete (with what it
// frees), the config diff and the Runs table's column chooser.
import { useEffect, useState, type ReactNode } from "react";
import { api, unwrap, type ApiError } from "../api/client";
import { useApi } from "../api/hooks";
import type { DeleteReport, RunPublic } from "../api/types";
import { useAuth } from "../auth";
import { bytes, withThousands } from "../lib/format";
import { configDiff } from "../lib/tracker";
import { Modal, Spinner } from "./ui";

/** A value shown as text; "Edit" turns it into an input (Enter or Save stores, Escape drops). */
export function InlineText({ value, placeholder, label, multiline, onSave }: {
  value: string | null | undefined; placeholder: string; label: string; multiline?: boolean;
  onSave: (text: string) => Promise<void>;
}) {
  const [editing, setEditing] = useState(false);
  const [text, setText] = useState(value ?? "");
  const [error, setError] = useState<string | null>(null);
  useEffect(() => { if (!editing) setText(value ?? ""); }, [value, editing]);
  const save = async () => {
    try {
      await onSave(text);
      setEditing(false);
      setError(null);
    } catch (exc) {
      setError((exc as ApiError).message);
    }
  };
  if (!editing) {
    return (
      <span className="inline-edit">
        {value ? <span className={multiline ? "notes-view" : "run-title-name"}>{value}</span> : <span className="placeholder">{placeholder}</span>}
        <button type="button" className="link-button" aria-label={`Edit ${label}`} onClick={() => setEditing(true)}>Edit</button>
      </span>
    );
  }
  const keys = (e: React.KeyboardEvent) => {
    if (e.key === "Escape") setEditing(false);
    if (e.key === "Enter" && (!multiline || e.ctrlKey || e.metaKey)) { e.preventDefault(); void save(); }
  };
  return (
    <span className="inline-edit">
      {multiline
        ? <textarea aria-label={label} value={text} rows={4} cols={60} autoFocus onChange={(e) => setText(e.target.value)} onKeyDown={keys} />
        : <input aria-label={label} value={text} autoFocus onChange={(e) => setText(e.target.value)} onKeyDown={keys} />}
      <button type="button" className="primary" onClick={() => void save()}>Save</button>
      <button type="button" onClick={() => setEditing(false)}>Cancel</button>
      {error && <span className="field-error" role="alert">{error}</span>}
    </span>
  );
}

/** Tags as chips (a click filters the Runs table by it); with ``onChange``, add and remove. */
export function Tags({ tags, onFilter, onChange }: {
  tags: string[]; onFilter?: (tag: string) => void; onChange?: (tags: string[]) => Promise<void>;
}) {
  const [adding, setAdding] = useState("");
  const [error, setError] = useState<string | null>(null);
  const change = async (next: string[]) => {
    try {
      await onChange?.(next);
      setError(null);
    } catch (exc) {
      setError((exc as ApiError).message);
    }
  };
  return (
    <span className="tags" data-testid="tags">
      {tags.map((t) => (
        <span key={t} className="tag-chip">
          {onFilter ? <button type="button" title={`Runs tagged ${t}`} onClick={() => onFilter(t)}>{t}</button> : <span>{t}</span>}
          {onChange && <button type="button" aria-label={`Remove tag ${t}`} onClick={() => void change(tags.filter((x) => x !== t))}>×</button>}
        </span>
      ))}
      {onChange && (
        <form className="inline-edit" onSubmit={(e) => { e.preventDefault(); if (adding.trim()) void change([...tags, adding.trim()]).then(() => setAdding("")); }}>
          <input aria-label="New tag" placeholder="add tag" size={10} value={adding} onChange={(e) => setAdding(e.target.value)} />
        </form>
      )}
      {error && <span className="field-error" role="alert">{error}</span>}
    </span>
  );
}

export function patchRun(runId: number, body: { name?: string; tags?: string[]; notes?: string }): Promise<RunPublic> {
  return unwrap(api.PATCH("/api/runs/{run_id}", { params: { path: { run_id: runId } }, body }));
}

/** Tag or untag the selected runs at once. */
export function TagDialog({ runIds, onClose }: { runIds: number[]; onClose: (text?: string) => void }) {
  const { withToken } = useAuth();
  const [add, setAdd] = useState("");
  const [remove, setRemove] = useState("");
  const [error, setError] = useState<string | null>(null);
  const split = (s: string) => s.split(",").map((t) => t.trim()).filter(Boolean);
  const apply = async () => {
    try {
      await withToken(() => unwrap(api.POST("/api/runs/tags", { body: { run_ids: runIds, add: split(add), remove: split(remove) } })));
      onClose(`Tags changed on ${runIds.length} run${runIds.length === 1 ? "" : "s"}.`);
    } catch (exc) {
      setError((exc as ApiError).message);
    }
  };
  return (
    <Modal title={`Tag ${runIds.length} run${runIds.length === 1 ? "" : "s"}`} onClose={() => onClose()}>
      <div className="stack">
        <label>Add tags (comma-separated) <input aria-label="Tags to add" value={add} onChange={(e) => setAdd(e.target.value)} /></label>
        <label>Remove tags <input aria-label="Tags to remove" value={remove} onChange={(e) => setRemove(e.target.value)} /></label>
        {error && <div className="banner banner-error" role="alert">{error}</div>}
        <div className="row gap">
          <button type="button" className="primary" onClick={() => void apply()}>Apply</button>
          <button type="button" onClick={() => onClose()}>Close</button>
        </div>
      </div>
    </Modal>
  );
}

/** What a delete removes and frees (asked with dry_run first), then the delete itself. */
export function DeleteDialog({ what, preview, perform, onClose }: {
  what: string; preview: () => Promise<DeleteReport>; perform: () => Promise<DeleteReport>;
  onClose: (report?: DeleteReport) => void;
}) {
  const { withToken } = useAuth();
  const [report, setReport] = useState<DeleteReport | null>(null);
  const [error, setError] = useState<string | null>(null);
  useEffect(() => {
    preview().then(setReport, (exc: ApiError) => setError(exc.message));
    // Once per dialog.
  }, []);
  const go = async () => {
    try {
      onClose(await withToken(perform));
    } catch (exc) {
      setError((exc as ApiError).message);
    }
  };
  return (
    <Modal title={`Delete ${what}`} onClose={() => onClose()}>
      <div className="stack" data-testid="delete-dialog">
        {error ? <div className="banner banner-error" role="alert">{error}</div> : !report ? <Spinner label="Counting what it holds" /> : (
          <p>
            This removes {report.runs.length} run{report.runs.length === 1 ? "" : "s"} with {withThousands(report.metric_points)} metric points,{" "}
            {report.evaluations} evaluation{report.evaluations === 1 ? "" : "s"}, {report.videos} video{report.videos === 1 ? "" : "s"} and{" "}
            {report.artifacts} file{report.artifacts === 1 ? "" : "s"}, and frees <strong data-testid="bytes-freed">{bytes(report.bytes_freed)}</strong>
            {report.bytes_kept ? <> ({bytes(report.bytes_kept)} stay: other runs hold the same content)</> : null}. It cannot be undone.
          </p>
        )}
        <div className="row gap">
          <button type="button" className="danger" disabled={!report} onClick={() => void go()}>Delete</button>
          <button type="button" onClick={() => onClose()}>Keep it</button>
        </div>
      </div>
    </Modal>
  );
}

/** Resume (retry) an ended run, optionally extended to more steps. */
export function ResumeDialog({ run, onClose }: { run: RunPublic; onClose: (r?: RunPublic) => void }) {
  const { withToken } = useAuth();
  const [steps, setSteps] = useState(run.status === "succeeded" ? String(run.total_steps * 2) : "");
  const [error, setError] = useState<string | null>(null);
  const go = async () => {
    const n = steps.trim() ? Number(steps.replace(/[_,\s]/g, "")) : undefined;
    try {
      onClose(await withToken(() => unwrap(api.POST("/api/runs/{run_id}/resume", {
        params: { path: { run_id: run.id } }, body: n !== undefined ? { total_steps: n } : {},
      }))));
    } catch (exc) {
      setError((exc as ApiError).message);
    }
  };
  return (
    <Modal title={`${run.status === "succeeded" ? "Extend" : "Resume"} run #${run.id}`} onClose={() => onClose()}>
      <div className="stack">
        <p>{run.resume?.detail ?? "The run trains again from its last checkpoint."}</p>
        <label>Extend to (physics steps; empty: its own {withThousands(run.total_steps)})
          <input aria-label="Total steps" inputMode="numeric" value={steps} onChange={(e) => setSteps(e.target.value)} />
        </label>
        {error && <div className="banner banner-error" role="alert">{error}</div>}
        <div className="row gap">
          <button type="button" className="primary" onClick={() => void go()}>{run.status === "succeeded" ? "Extend" : "Resume"}</button>
          <button type="button" onClick={() => onClose()}>Close</button>
        </div>
      </div>
    </Modal>
  );
}

/** The settings that differ between two or more runs. */
export function ConfigDiff({ runIds, onClose }: { runIds: number[]; onClose: () => void }) {
  const runs = useApi(`diff:${runIds.join(",")}`, () => unwrap(api.GET("/api/runs", {
    params: { query: { ids: runIds, archived: "include", limit: 500 } },
  })));
  let body: ReactNode = <Spinner label="Loading configs" />;
  if (runs.error) body = <div className="banner banner-error" role="alert">{runs.error.message}</div>;
  else if (runs.data) {
    const list = [...runs.data.items].sort((a, b) => runIds.indexOf(a.id) - runIds.indexOf(b.id));
    const rows = configDiff(list);
    body = rows.length === 0 ? <p>These runs have the same settings (seeds aside: {list.map((r) => r.seed).join(", ")}).</p> : (
      <table className="data-table diff-table" data-testid="config-diff">
        <thead><tr><th>Setting</th>{list.map((r) => <th key={r.id}>#{r.id}{r.name ? ` ${r.name}` : ""}</th>)}</tr></thead>
        <tbody>{rows.map((row) => (
          <tr key={row.key}><th><code>{row.key}</code></th>{row.values.map((v, i) => <td key={i} className="differs"><code>{v}</code></td>)}</tr>
        ))}</tbody>
      </table>
    );
  }
  return <Modal title={`Config of ${runIds.length} runs: what differs`} onClose={onClose}>{body}</Modal>;
}

/** Which optional columns the Runs table shows (kept in this browser). */
export function ColumnChooser<K extends string>({ columns, shown, onChange }: {
  columns: { key: K; label: string }[]; shown: Set<K>; onChange: (next: Set<K>) => void;
}) {
  const [open, setOpen] = useState(false);
  return (
    <span className="column-chooser">
      <button type="button" aria-expanded={open} onClick={() => setOpen(!open)}>Columns ▾</button>
      {open && (
        <div className="menu" role="group" aria-label="Columns">
          {columns.map((c) => (
            <label key={c.key}><input type="checkbox" checked={shown.has(c.key)} onChange={() => {
              const next = new Set(shown);
              if (next.has(c.key)) next.delete(c.key);
              else next.add(c.key);
              onChange(next);
            }} /> {c.label}</label>
          ))}
        </div>
      )}
    </span>
  );
}

/** A filter of several choices at once, as a menu of checkboxes (e.g. the Runs table's
 * states); none chosen means all. */
export function CheckMenu<K extends string>({ label, allLabel, options, chosen, onChange }: {
  label: string; allLabel: string; options: readonly K[]; chosen: readonly K[]; onChange: (next: K[]) => void;
}) {
  const [open, setOpen] = useState(false);
  return (
    <span className="column-chooser check-menu">
      <button type="button" aria-expanded={open} aria-label={`Filter by ${label.toLowerCase()}`} title={label}
        onClick={() => setOpen(!open)}>
        {chosen.length ? chosen.join(", ") : allLabel} ▾
      </button>
      {open && (
        <div className="menu" role="group" aria-label={label}>
          {options.map((o) => (
            <label key={o}><input type="checkbox" checked={chosen.includes(o)} onChange={() =>
              onChange(options.filter((x) => (x === o ? !chosen.includes(o) : chosen.includes(x))))} /> {o}</label>
          ))}
          {chosen.length > 0 && <button type="button" className="link-button" onClick={() => onChange([])}>{allLabel}</button>}
        </div>
      )}
    </span>
  );
}
