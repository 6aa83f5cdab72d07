// Pure helpers of the tracker views (tested in tracker.test.ts).
import type { RunPublic } from "../api/types";

/** Nested config objects as dotted keys (``ppo.lr``), lists kept whole. */
export function flattenConfig(cfg: Record<string, unknown>, prefix = ""): Record<string, unknown> {
  const out: Record<string, unknown> = {};
  for (const [k, v] of Object.entries(cfg)) {
    if (v && typeof v === "object" && !Array.isArray(v)) Object.assign(out, flattenConfig(v as Record<string, unknown>, `${prefix}${k}.`));
    else out[prefix + k] = v;
  }
  return out;
}

const IGNORED = new Set(["seed"]);

/** The settings (dotted keys) whose values differ between the runs, with each run's value
 * as text; the seed is left out (every run of a study differs in it). */
export function configDiff(runs: Pick<RunPublic, "config">[]): { key: string; values: string[] }[] {
  const flat = runs.map((r) => flattenConfig(r.config as Record<string, unknown>));
  const keys = [...new Set(flat.flatMap((f) => Object.keys(f)))].sort();
  const show = (v: unknown) => (v === undefined ? "–" : typeof v === "string" ? v : JSON.stringify(v));
  return keys
    .filter((k) => !IGNORED.has(k))
    .map((k) => ({ key: k, values: flat.map((f) => show(f[k])) }))
    .filter((row) => new Set(row.values).size > 1);
}

/** Config filters of the address (``config=lr<1e-4;n_envs=8``) as the API's list. */
export function splitFilters(text: string | null): string[] {
  return (text ?? "").split(";").map((s) => s.trim()).filter(Boolean);
}

/** What Compare adds to a row's or series' label: the names its runs were given (two at
 * most, then a count) and the tags every one of them carries. */
export interface RunNote {
  names: string[];
  tags: string[];
  /** "fast-lr, slow-lr +1": two names at most, then a count. */
  namesText: string;
  /** "fast-lr, slow-lr +1 · #ablation", or "" when the runs have neither. */
  text: string;
}

export function runsNote(runIds: readonly number[], labels: Readonly<Record<string, { name?: string | null; tags: string[] }>>): RunNote {
  const ids = [...new Set(runIds)];
  const names = [...new Set(ids.map((id) => labels[String(id)]?.name).filter((n): n is string => Boolean(n)))];
  const tagLists = ids.map((id) => labels[String(id)]?.tags ?? []);
  const tags = (tagLists[0] ?? []).filter((t) => tagLists.every((l) => l.includes(t)));
  const namesText = names.length > 2 ? `${names.slice(0, 2).join(", ")} +${names.length - 2}` : names.join(", ");
  const text = [namesText, tags.map((t) => `#${t}`).join(" ")].filter(Boolean).join(" · ");
  return { names, tags, namesText, text };
}

/** A label with its note: "Dec · lr 0.0001 — fast-lr · #ablation". */
export function withNote(label: string, note: RunNote): string {
  return note.text ? `${label} — ${note.text}` : label;
}
