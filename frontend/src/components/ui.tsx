// Small building blocks shared by the pages.
import { useEffect, useRef, type ReactNode } from "react";
import type { JobState } from "../api/types";
import { archColor, archLabel } from "../lib/archs";
import { compactSteps, dateTime } from "../lib/format";

export function StatusBadge({ status }: { status: JobState | string }) {
  return <span className={`status status-${status}`}>{status}</span>;
}

export function ArchTag({ arch, variant }: { arch: string; variant?: string | null }) {
  return (
    <span className="arch-tag">
      <i style={{ background: archColor(arch) }} />
      {archLabel(arch, variant)}
    </span>
  );
}

export function ProgressBar({ done, total, status }: { done: number; total: number; status: string }) {
  const frac = total > 0 ? Math.min(1, done / total) : 0;
  return (
    <div className="progress" title={`${done.toLocaleString("en-US")} of ${total.toLocaleString("en-US")} steps`}>
      <div className={`progress-bar progress-${status}`} style={{ width: `${(frac * 100).toFixed(1)}%` }} />
      <span className="progress-text">
        {compactSteps(done)} / {compactSteps(total)} · {(frac * 100).toFixed(frac < 0.1 && frac > 0 ? 1 : 0)}%
      </span>
    </div>
  );
}

export function Spinner({ label = "Loading" }: { label?: string }) {
  return (
    <div className="spinner" role="status">
      <span className="spinner-dot" aria-hidden /> {label}…
    </div>
  );
}

export function SkeletonRows({ rows = 5, cols = 6 }: { rows?: number; cols?: number }) {
  return (
    <>
      {Array.from({ length: rows }, (_, r) => (
        <tr key={r} className="skeleton-row">
          {Array.from({ length: cols }, (_, c) => (
            <td key={c}><span className="skeleton" /></td>
          ))}
        </tr>
      ))}
    </>
  );
}

export function EmptyState({ title, children, action }: { title: string; children?: ReactNode; action?: ReactNode }) {
  return (
    <div className="empty-state">
      <svg viewBox="0 0 48 48" width="48" height="48" aria-hidden>
        <rect x="6" y="10" width="36" height="28" rx="4" fill="none" stroke="currentColor" strokeWidth="2" />
        <path d="M12 32 L20 22 L27 28 L36 16" fill="none" stroke="currentColor" strokeWidth="2" />
      </svg>
      <h3>{title}</h3>
      {children && <div className="empty-text">{children}</div>}
      {action && <div className="empty-action">{action}</div>}
    </div>
  );
}

export function Field({ label, hint, error, children, htmlFor }: {
  label: string; hint?: ReactNode; error?: string | null; children: ReactNode; htmlFor?: string;
}) {
  return (
    <div className={`field${error ? " field-invalid" : ""}`}>
      <label htmlFor={htmlFor}>{label}</label>
      {children}
      {error ? <div className="field-error" role="alert">{error}</div> : hint ? <div className="field-hint">{hint}</div> : null}
    </div>
  );
}

export function Modal({ title, onClose, children }: { title: string; onClose: () => void; children: ReactNode }) {
  const ref = useRef<HTMLDivElement>(null);
  useEffect(() => {
    const onKey = (e: KeyboardEvent) => e.key === "Escape" && onClose();
    document.addEventListener("keydown", onKey);
    ref.current?.querySelector<HTMLElement>("input, button, select, textarea")?.focus();
    return () => document.removeEventListener("keydown", onKey);
  }, [onClose]);
  return (
    <div className="modal-backdrop" onMouseDown={(e) => e.target === e.currentTarget && onClose()}>
      <div className="modal" role="dialog" aria-modal="true" aria-label={title} ref={ref}>
        <header>
          <h2>{title}</h2>
          <button type="button" className="icon-button" aria-label="Close" onClick={onClose}>×</button>
        </header>
        {children}
      </div>
    </div>
  );
}

export function Tabs<T extends string>({ tabs, value, onChange }: {
  tabs: { id: T; label: ReactNode }[]; value: T; onChange: (id: T) => void;
}) {
  return (
    <div className="tabs" role="tablist">
      {tabs.map((t) => (
        <button key={t.id} type="button" role="tab" aria-selected={t.id === value}
          className={t.id === value ? "tab active" : "tab"} onClick={() => onChange(t.id)}>
          {t.label}
        </button>
      ))}
    </div>
  );
}

export function Time({ iso }: { iso: string | null | undefined }) {
  return <time dateTime={iso ?? undefined} title={iso ?? undefined}>{dateTime(iso)}</time>;
}

export function Segmented<T extends string | number>({ options, value, onChange, label }: {
  options: { value: T; label: ReactNode; title?: string }[]; value: T; onChange: (v: T) => void; label?: string;
}) {
  return (
    <div className="segmented" role="radiogroup" aria-label={label}>
      {options.map((o) => (
        <button key={String(o.value)} type="button" role="radio" aria-checked={o.value === value} title={o.title}
          className={o.value === value ? "active" : ""} onClick={() => onChange(o.value)}>
          {o.label}
        </button>
      ))}
    </div>
  );
}
