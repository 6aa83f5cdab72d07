// Launch: one form for a single run or a study (architectures x seeds). The API validates;
// its messages appear at the field they name, and nothing typed is lost (the draft is kept
// in local storage across reloads too).
import { useEffect, useMemo, useState } from "react";
import { api, unwrap, ApiError } from "../api/client";
import { useApi } from "../api/hooks";
import type { ArchCode, RunPublic, StudyPublic, TaskId } from "../api/types";
import { useAuth } from "../auth";
import { Field } from "../components/ui";
import { LaunchEstimate } from "../components/LaunchEstimate";
import { rstInline } from "../lib/rst";
import { ARCHS, ARCH_COLOR, ARCH_HINT, ARCH_LABEL, HIERARCHICAL, TASKS, TASK_HINT, TASK_NAME, isArch, type Arch, type Task } from "../lib/archs";
import { compactSteps, dateTime, parseSteps, relativeTime, withThousands } from "../lib/format";
import { errorsByField } from "../lib/fields";
import { FORM_FIELDS, bounds, defaultSteps, hyperParams, type HpKey } from "../lib/spec";
import { navigate, useLocation } from "../router";

export interface Draft {
  task: Task;
  archs: Arch[];
  seeds: string;
  firstSeed: string;
  steps: string;
  hp: Record<HpKey, string>;
  extra: string;
  /** Transfer source per hierarchical architecture: a run id, "" for none, absent for "newest". */
  llc: Partial<Record<Arch, string>>;
  name: string;
}

const DRAFT_KEY = "hddrl.launch.draft";

export function emptyDraft(): Draft {
  return {
    task: 1, archs: ["cen"], seeds: "1", firstSeed: "0", steps: "",
    hp: Object.fromEntries(FORM_FIELDS.map((f) => [f.key, ""])) as Record<HpKey, string>, extra: "", llc: {}, name: "",
  };
}

function loadDraft(): Draft {
  try {
    const raw = localStorage.getItem(DRAFT_KEY);
    if (raw) return { ...emptyDraft(), ...(JSON.parse(raw) as Partial<Draft>) };
  } catch {
    /* a broken draft is dropped */
  }
  return emptyDraft();
}

/** A draft from a finished run's config ("launch similar"). */
function draftFromRun(run: RunPublic): Draft {
  const d = emptyDraft();
  const cfg = run.config as Record<string, unknown>;
  d.task = (run.task as Task) ?? 1;
  d.archs = isArch(run.arch) ? [run.arch] : [];
  d.firstSeed = String(run.seed + 1);
  d.steps = run.total_steps === defaultSteps(run.arch) ? "" : String(run.total_steps);
  for (const hp of hyperParams()) {
    const v = valueAt(cfg, hp.field.path) ?? cfg[hp.key];
    if (typeof v === "number" && v !== hp.defaultFor(run.task)) d.hp[hp.key] = String(v);
  }
  if (run.llc_from && isArch(run.arch)) d.llc[run.arch] = String(run.llc_from);
  return d;
}

/** A draft from a study's spec ("launch like this"): its task (the first, if it spans
 * several), architectures, as many seeds numbered after its own, steps, overrides (the
 * form's hyperparameters in their fields, the rest as JSON) and transfer sources. */
export function draftFromStudy(study: Pick<StudyPublic, "id" | "name" | "spec">): Draft {
  const d = emptyDraft();
  const spec = study.spec as { tasks?: number[]; archs?: string[]; seeds?: number[]; total_steps?: number | null;
    overrides?: Record<string, unknown>; llc_from?: Record<string, number> };
  const task = (spec.tasks ?? []).find((t) => (TASKS as readonly number[]).includes(t));
  if (task) d.task = task as Task;
  d.archs = ARCHS.filter((a) => (spec.archs ?? []).includes(a));
  const seeds = spec.seeds ?? [];
  if (seeds.length) {
    d.seeds = String(seeds.length);
    d.firstSeed = String(Math.max(...seeds) + 1);
  }
  d.steps = spec.total_steps ? String(spec.total_steps) : "";
  const extra: Record<string, unknown> = {};
  const formKeys = new Set<string>(FORM_FIELDS.map((f) => f.key));
  for (const [k, v] of Object.entries(spec.overrides ?? {})) {
    if (formKeys.has(k) && (typeof v === "number" || typeof v === "string")) d.hp[k as HpKey] = String(v);
    else extra[k] = v;
  }
  d.extra = Object.keys(extra).length ? JSON.stringify(extra) : "";
  for (const [a, id] of Object.entries(spec.llc_from ?? {})) if (isArch(a)) d.llc[a] = String(id);
  d.name = study.name ? `${study.name} (again)` : `like study ${study.id}`;
  return d;
}

/** The value at a dotted path of a (nested) config. */
export function valueAt(cfg: Record<string, unknown>, path: string): unknown {
  let v: unknown = cfg;
  for (const part of path.split(".")) v = v && typeof v === "object" ? (v as Record<string, unknown>)[part] : undefined;
  return v;
}

/** Numbers as numbers; anything else as typed, for the API to judge. */
function value(text: string): number | string {
  const t = text.trim();
  const n = Number(t);
  return t !== "" && Number.isFinite(n) ? n : t;
}

type Errors = Record<string, string>;

export function LaunchPage() {
  const { query } = useLocation();
  const { withToken } = useAuth();
  const [draft, setDraft] = useState<Draft>(loadDraft);
  const [errors, setErrors] = useState<Errors>({});
  const [busy, setBusy] = useState(false);
  const [HYPERPARAMS] = useState(hyperParams);
  const fromRun = query.get("from");
  const fromStudy = query.get("study");
  const [studyTasks, setStudyTasks] = useState<number[]>([]);

  // Prefill: ?from=<run id> copies a run, ?study=<id> a study; ?task=&archs=&seeds= comes
  // from Compare's empty state.
  useEffect(() => {
    if (fromStudy) {
      void unwrap(api.GET("/api/studies/{study_id}", { params: { path: { study_id: Number(fromStudy) } } }))
        .then((study) => {
          setDraft(draftFromStudy(study));
          setStudyTasks(((study.spec as { tasks?: number[] }).tasks ?? []));
        })
        .catch(() => undefined);
      return;
    }
    if (fromRun) {
      void unwrap(api.GET("/api/runs/{run_id}", { params: { path: { run_id: Number(fromRun) } } }))
        .then((run) => setDraft(draftFromRun(run)))
        .catch(() => undefined);
      return;
    }
    const t = Number(query.get("task"));
    const a = (query.get("archs") ?? "").split(",").filter(isArch);
    if (t || a.length) {
      setDraft((d) => ({ ...d, task: (TASKS as readonly number[]).includes(t) ? (t as Task) : d.task,
        archs: a.length ? a : d.archs, seeds: query.get("seeds") ?? d.seeds }));
    }
    // Only on arrival.
  }, []);

  useEffect(() => {
    try {
      localStorage.setItem(DRAFT_KEY, JSON.stringify(draft));
    } catch {
      /* storage full or disabled */
    }
  }, [draft]);

  const update = <K extends keyof Draft>(key: K, v: Draft[K]) => setDraft((d) => ({ ...d, [key]: v }));
  const nSeeds = Number(draft.seeds);
  const seedsOk = Number.isInteger(nSeeds) && nSeeds >= 1;
  const first = Number(draft.firstSeed || 0);
  const isStudy = draft.archs.length !== 1 || nSeeds !== 1 || draft.name.trim() !== "";
  const nRuns = draft.archs.length * (seedsOk ? nSeeds : 0);
  const transferArchs = draft.task === 1 ? [] : draft.archs.filter((a) => HIERARCHICAL.has(a));
  const parsedSteps = parseSteps(draft.steps);
  const totalSteps = draft.archs.reduce((a, arch) => a + (parsedSteps ?? defaultSteps(arch)) * (seedsOk ? nSeeds : 0), 0);

  const stepsDefault = useMemo(() => {
    const kinds = new Set(draft.archs.map((a) => HIERARCHICAL.has(a)));
    if (kinds.size === 2) return "40,000,000 flat · 33,333,333 hierarchical";
    return withThousands(defaultSteps(draft.archs[0] ?? "cen"));
  }, [draft.archs]);

  const toggleArch = (a: Arch) => {
    const has = draft.archs.includes(a);
    update("archs", has ? draft.archs.filter((x) => x !== a) : ARCHS.filter((x) => x === a || draft.archs.includes(x)));
  };

  const submit = async () => {
    const errs: Errors = {};
    let extra: Record<string, unknown> = {};
    if (draft.extra.trim()) {
      try {
        const parsed: unknown = JSON.parse(draft.extra);
        if (!parsed || typeof parsed !== "object" || Array.isArray(parsed)) throw new Error("an object is needed");
        extra = parsed as Record<string, unknown>;
      } catch (exc) {
        errs.extra = `Not a JSON object: ${(exc as Error).message}`;
      }
    }
    if (!seedsOk) errs.seeds = "A whole number of seeds, 1 or more";
    if (Object.keys(errs).length) {
      setErrors(errs);
      return;
    }
    const overrides: Record<string, unknown> = { ...extra };
    for (const hp of HYPERPARAMS) if (draft.hp[hp.key]?.trim()) overrides[hp.key] = value(draft.hp[hp.key]);
    const steps = draft.steps.trim() ? (parsedSteps ?? value(draft.steps)) : undefined;
    const seedStart = value(draft.firstSeed || "0");
    const llc = (arch: Arch): number | undefined => {
      const chosen = draft.llc[arch] ?? newest[arch];
      return chosen ? Number(chosen) : undefined;
    };

    setBusy(true);
    setErrors({});
    try {
      if (!isStudy) {
        const arch = draft.archs[0] as Arch;
        const run = await withToken(() => unwrap(api.POST("/api/runs", { body: {
          task: draft.task as TaskId, arch: arch as ArchCode, seed: seedStart as number, total_steps: steps as number | undefined,
          overrides, llc_from: transferArchs.includes(arch) ? llc(arch) : undefined,
        } })));
        navigate(`/runs/${run.id}`);
      } else {
        const start = typeof seedStart === "number" ? seedStart : 0;
        const llcFrom: Record<string, number> = {};
        for (const a of transferArchs) {
          const id = llc(a);
          if (id) llcFrom[a] = id;
        }
        const study = await withToken(() => unwrap(api.POST("/api/studies", { body: {
          name: draft.name.trim(), tasks: [draft.task as TaskId], archs: draft.archs as ArchCode[],
          seeds: Array.from({ length: nSeeds }, (_, i) => start + i),
          total_steps: steps as number | undefined, overrides, llc_from: llcFrom,
        } })));
        navigate(`/runs?study=${study.id}`);
      }
    } catch (exc) {
      const e = exc instanceof ApiError ? exc : new ApiError(0, { detail: String(exc) });
      const out: Errors = errorsByField(e.errors, isStudy);
      if (!e.errors.length) out.form = e.status === 401 ? "The API token is needed to launch." : e.message;
      else if (out.form === undefined && e.status !== 422) out.form = e.message;
      setErrors(out);
    } finally {
      setBusy(false);
    }
  };

  // Finished Task-1 runs per hierarchical architecture, for the transfer pickers.
  const sourcesKey = transferArchs.length ? transferArchs.join(",") : null;
  const sources = useApi(sourcesKey, async () => {
    const out: Partial<Record<Arch, RunPublic[]>> = {};
    await Promise.all(transferArchs.map(async (a) => {
      const page = await unwrap(api.GET("/api/runs", { params: { query: { task: 1, arch: a as ArchCode, status: ["succeeded"], limit: 100 } } }));
      out[a] = page.items;
    }));
    return out;
  });
  const newest: Partial<Record<Arch, string>> = {};
  for (const a of transferArchs) {
    const first = sources.data?.[a]?.[0];
    if (first) newest[a] = String(first.id);
  }

  const err = (k: string) => errors[k] ?? null;
  const hasErrors = Object.keys(errors).length > 0;

  return (
    <section className="stack narrow">
      <div className="page-head">
        <h1>Launch</h1>
        <div className="grow" />
        <button type="button" className="link-button" onClick={() => { setDraft(emptyDraft()); setErrors({}); }}>Reset to defaults</button>
      </div>
      {fromRun && !fromStudy && <div className="banner banner-info">Prefilled from run #{fromRun} (next seed). Change anything before launching.</div>}
      {fromStudy && (
        <div className="banner banner-info" data-testid="prefilled-study">
          Prefilled from study #{fromStudy}: its architectures, steps and overrides, as many seeds numbered after its own.
          {studyTasks.length > 1 && <> It spans Tasks {studyTasks.join(", ")}; the form launches one task at a time: Task {draft.task} is chosen.</>}
          {" "}Change anything before launching.
        </div>
      )}

      <form className="launch-form" noValidate onSubmit={(e) => { e.preventDefault(); void submit(); }} data-testid="launch-form">
        <fieldset className="card">
          <legend>Task</legend>
          <div className="choice-grid three" role="radiogroup" aria-label="Task">
            {TASKS.map((t) => (
              <label key={t} className={`choice${draft.task === t ? " active" : ""}`}>
                <input type="radio" name="task" value={t} checked={draft.task === t} onChange={() => update("task", t)} />
                <strong>Task {t} · {TASK_NAME[t]}</strong>
                <span className="muted small">{TASK_HINT[t]}</span>
              </label>
            ))}
          </div>
          {err("task") && <div className="field-error" role="alert">{err("task")}</div>}
        </fieldset>

        <fieldset className="card">
          <legend>Architectures</legend>
          <div className="choice-grid three" aria-label="Architectures">
            {ARCHS.map((a) => (
              <label key={a} className={`choice arch-choice${draft.archs.includes(a) ? " active" : ""}`} style={{ ["--arch" as string]: ARCH_COLOR[a] }}>
                <input type="checkbox" name="arch" value={a} checked={draft.archs.includes(a)} onChange={() => toggleArch(a)} />
                <strong><i style={{ background: ARCH_COLOR[a] }} /> {ARCH_LABEL[a]}</strong>
                <span className="muted small">{ARCH_HINT[a]}</span>
              </label>
            ))}
          </div>
          {err("archs") ? <div className="field-error" role="alert">{err("archs")}</div>
            : <div className="field-hint">Several architectures or seeds make a study: one run for each pair.</div>}
        </fieldset>

        <fieldset className="card">
          <legend>Budget and seeds</legend>
          <div className="field-row">
            <Field label="Seeds" htmlFor="f-seeds" error={err("seeds")} hint="runs per architecture">
              <input id="f-seeds" name="seeds" inputMode="numeric" value={draft.seeds} onChange={(e) => update("seeds", e.target.value)} />
            </Field>
            <Field label="First seed" htmlFor="f-first-seed" error={err("firstSeed")} hint={seedsOk && nSeeds > 1 ? `seeds ${first}–${first + nSeeds - 1}` : "seeds count up from here"}>
              <input id="f-first-seed" name="firstSeed" inputMode="numeric" value={draft.firstSeed} onChange={(e) => update("firstSeed", e.target.value)} />
            </Field>
            <Field label="Physics steps" htmlFor="f-steps" error={err("steps")}
              hint={draft.steps.trim() ? (parsedSteps != null ? `${withThousands(parsedSteps)} steps` : "e.g. 40M, 2.5e6, 100000") : `default: ${stepsDefault} (spec)`}>
              <input id="f-steps" name="steps" value={draft.steps} placeholder={stepsDefault} onChange={(e) => update("steps", e.target.value)} />
            </Field>
          </div>
          {isStudy && (
            <div className="spaced"><Field label="Study name" htmlFor="f-name" error={err("name")} hint="optional">
              <input id="f-name" name="name" value={draft.name} onChange={(e) => update("name", e.target.value)} placeholder="e.g. task 1 replication" />
            </Field></div>
          )}
        </fieldset>

        <fieldset className="card">
          <legend>Hyperparameters <span className="muted small">empty: the spec's default</span></legend>
          <div className="field-row five">
            {HYPERPARAMS.map((hp) => (
              <Field key={hp.key} label={hp.label} htmlFor={`f-${hp.key}`} error={err(`hp.${hp.key}`)} hint={<span className="help-text" title={bounds(hp.field)}>{rstInline(hp.hint)}</span>}>
                <input id={`f-${hp.key}`} name={hp.key} inputMode={hp.integer ? "numeric" : "decimal"} value={draft.hp[hp.key] ?? ""}
                  placeholder={hp.integer ? String(hp.defaultFor(draft.task)) : hp.defaultFor(draft.task).toExponential(0).replace("e-", "e-")}
                  onChange={(e) => update("hp", { ...draft.hp, [hp.key]: e.target.value })} />
              </Field>
            ))}
          </div>
          <details open={Boolean(draft.extra.trim() || err("extra"))}>
            <summary>More overrides (JSON)</summary>
            <Field label="Other TrainConfig fields" htmlFor="f-extra" error={err("extra")} hint={<>e.g. <code>{'{"gamma": 0.99, "hl_period": 5}'}</code></>}>
              <textarea id="f-extra" name="extra" rows={3} spellCheck={false} value={draft.extra} onChange={(e) => update("extra", e.target.value)} />
            </Field>
          </details>
        </fieldset>

        {draft.task !== 1 && (
          <fieldset className="card">
            <legend>Transfer source</legend>
            {transferArchs.length === 0 ? (
              <p className="muted">Flat architectures train Tasks 2 and 3 from scratch. Hierarchical ones can reuse the frozen low level of a finished Task-1 run of the same architecture (the paper's TL rows).</p>
            ) : (
              <div className="field-row">
                {transferArchs.map((a) => {
                  const list = sources.data?.[a] ?? [];
                  const chosen = draft.llc[a] ?? newest[a] ?? "";
                  return (
                    <Field key={a} label={`${ARCH_LABEL[a]} low level from`} htmlFor={`f-llc-${a}`} error={err(`llc.${a}`) ?? err("llc")}
                      hint={sources.loading ? "looking for finished Task-1 runs…" : list.length ? `${list.length} finished Task-1 ${ARCH_LABEL[a]} run(s)` : `no finished Task-1 ${ARCH_LABEL[a]} run yet: trains from scratch`}>
                      <select id={`f-llc-${a}`} value={chosen} onChange={(e) => update("llc", { ...draft.llc, [a]: e.target.value })}>
                        <option value="">none: train from scratch</option>
                        {list.map((r) => (
                          <option key={r.id} value={r.id} title={dateTime(r.finished_at)}>#{r.id} · seed {r.seed} · {compactSteps(r.steps_done)} steps · {relativeTime(r.finished_at)}</option>
                        ))}
                        {chosen && !list.some((r) => String(r.id) === chosen) && <option value={chosen}>#{chosen}</option>}
                      </select>
                    </Field>
                  );
                })}
              </div>
            )}
          </fieldset>
        )}

        {err("form") && <div className="banner banner-error" role="alert">{err("form")}</div>}
        <div className="launch-footer">
          <div className="muted">
            {nRuns > 0
              ? <>{isStudy ? "A study of " : ""}<strong>{nRuns} run{nRuns === 1 ? "" : "s"}</strong>{draft.archs.length > 1 || nSeeds > 1 ? ` (${draft.archs.length} architecture${draft.archs.length === 1 ? "" : "s"} × ${nSeeds} seed${nSeeds === 1 ? "" : "s"})` : ""}, {compactSteps(totalSteps)} physics steps in all</>
              : "Choose at least one architecture."}
            <LaunchEstimate task={draft.task} archs={draft.archs} seeds={seedsOk ? nSeeds : 0}
              stepsOf={(arch) => parsedSteps ?? defaultSteps(arch)} />
          </div>
          <button type="submit" className="primary big" disabled={busy} data-testid="launch-submit">
            {busy ? "Launching…" : isStudy ? `Launch study (${nRuns})` : "Launch run"}
          </button>
        </div>
        {hasErrors && !err("form") && <div className="field-error">Fix the fields marked above; your input is kept.</div>}
      </form>
    </section>
  );
}
