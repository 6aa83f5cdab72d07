// Where the API's validation messages show in the launch form.
import { isArch } from "./archs";
import { FORM_FIELDS } from "./spec";

const HP_KEYS: ReadonlySet<string> = new Set(FORM_FIELDS.map((h) => h.key));

/** The form field an API field name belongs to ("overrides.lr" -> "hp.lr"); "form" if none. */
export function fieldOf(apiField: string, study: boolean): string {
  const f = apiField.replace(/^body\./, "");
  const [head = "", sub] = f.split(".");
  if (head === "overrides") return sub && HP_KEYS.has(sub) ? `hp.${sub}` : "extra";
  if (head === "llc_from") return sub && isArch(sub) ? `llc.${sub}` : "llc";
  if (head === "task" || head === "tasks") return "task";
  if (head === "arch" || head === "archs") return "archs";
  if (head === "seed") return "firstSeed";
  if (head === "seeds") return study ? "seeds" : "firstSeed";
  if (head === "total_steps") return "steps";
  if (head === "name") return "name";
  return "form";
}

/** "overrides.lr: lr must be positive" shown at the lr field reads "lr must be positive". */
export function stripField(message: string, apiField: string): string {
  const f = apiField.replace(/^body\./, "");
  for (const prefix of [f, f.split(".").at(-1)]) {
    if (prefix && message.startsWith(`${prefix}: `)) return message.slice(prefix.length + 2);
  }
  return message;
}

/** Messages per form field (several for one field are joined). */
export function errorsByField(errors: readonly { field: string; message: string }[], study: boolean): Record<string, string> {
  const out: Record<string, string> = {};
  for (const e of errors) {
    const k = fieldOf(e.field, study);
    const msg = stripField(e.message, e.field);
    out[k] = out[k] ? `${out[k]}; ${msg}` : msg;
  }
  return out;
}
