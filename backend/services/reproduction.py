"""The reproduction view: the paper's five findings, each compared as the paper compares
it, with an exact test on run-level scores and a verdict (``hddrl.stats.verdict``, the
function ``hddrl stats compare`` runs).

- F1 (Task 1): Dec against Cen, each run's mean training success ratio up to one common
  budget (the one asked for, else the most steps every compared run trained); a run that
  has not trained that far (within the tolerance) does not count.
- F2 (Task 1): each decentralised low level against its centralised counterpart (Dec vs Cen,
  C_D vs C_C, D_D vs D_C), lower mean power of successful episodes; all parts must hold.
- F3 (Tasks 2, 3): each architecture's transfer row against its scratch row (success).
- F4 (Tasks 2, 3): C_D_TL against each other row (success); all parts must hold.
- F5 (every task): each run's own success on 1.0 against on 0.6 (paired).

Scores are those of the comparison (one evaluation per run, one protocol per task: the
paper's where any run has it; at a ``budget``, each run's evaluation nearest it). Rows are
rows of like runs; a finding compares rows that share their training settings (the spec's
where both sides have runs). Holm's correction runs across every finding shown.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any, Final

import numpy as np
import sqlalchemy as sa
from sqlalchemy.orm import Session

from backend.db import Database
from backend.models import Run
from backend.schemas import (
    Finding,
    FindingGroup,
    FindingPart,
    ProtocolInfo,
    ReproductionResponse,
)
from backend.services.aggregates import nice_span, stored_rollups
from backend.services.compare import (
    RUN_COLUMNS,
    Scores,
    _latest,
    _one_per_seed,
    _tables,
    transfer_sources,
)
from backend.services.metrics import KeyCache
from backend.services.rows import RowKey, row_keys
from hddrl.stats import verdict
from worker.run.rundir import MILESTONE_TOLERANCE

SUCCESS, POWER = 1, 3
GRID: Final = 100
PAIRS: Final = (("dec", "cen"), ("cd", "cc"), ("dd", "dc"))
"""F2: each decentralised low level and its centralised counterpart."""
HIER: Final = ("cc", "cd", "dd", "dc")
METHOD: Final = (
    "Each finding: an exact one-sided test on run-level scores (Mann-Whitney; F5: Wilcoxon "
    "signed-rank, paired), a run's score being its mean over the protocol's terrains; a "
    "finding of several parts holds only if each part does (the largest part's p); Holm's "
    "correction across the findings whose runs could reach the level; supported / "
    "contradicted when the corrected two-sided p is at most the level, in the claim's or "
    "the other direction; else inconclusive, with the runs per side that would detect the "
    "observed effect (power 0.8). One run per seed; runs below a finding's budget do not count."
)


@dataclass
class _Finding:
    """A finding before the correction across findings."""

    fid: str
    task: int
    claim: str
    statistic: str
    test: verdict.Test | None
    groups: list[FindingGroup]
    parts: list[FindingPart]
    rows: str
    budget: int | None


def _settings_label(settings: tuple[tuple[str, str], ...]) -> str:
    if not settings:
        return "rows trained with the spec's settings"
    return "rows trained with " + ", ".join(f"{k} {v}".strip() for k, v in settings)


def _pick(rows: Sequence[RowKey], wanted: Sequence[Sequence[tuple[str, str]]],
          members: Mapping[RowKey, list[int]]) -> tuple[tuple[tuple[str, str], ...],
                                                        list[list[RowKey | None]]]:
    """The settings the finding is judged with, and per part the rows (arch, variant) of
    each side under them: the spec's settings if any part has runs on both sides, else the
    settings whose parts have the most runs."""
    options = sorted({r.settings for r in rows}, key=lambda s: (len(s), s))
    best: tuple[Any, ...] | None = None
    for st in options or [()]:
        chosen = []
        for sides in wanted:
            chosen.append([max((r for r in rows if (r.arch, r.variant) == side
                                and r.settings == st),
                               key=lambda r: (r.spec, len(members.get(r, []))), default=None)
                           for side in sides])
        full = [c for c in chosen if all(x is not None and members.get(x) for x in c)]
        rank = (bool(full) and not st, len(full),
                sum(len(members.get(x, [])) for c in full for x in c if x is not None))
        if best is None or rank > best[0]:
            best = (rank, st, chosen)
    assert best is not None
    return best[1], best[2]


def _run_scores(scores: Scores, row: RowKey | None, metric: int, terrains: Sequence[str]
                ) -> dict[int, dict[str, float]]:
    """run -> terrain -> score of ``row``'s runs that have a finite score on every terrain."""
    out: dict[int, dict[str, float]] = {}
    cells = scores.get(row, {}) if row is not None else {}
    for t in terrains:
        for r in cells.get(t, []):
            out.setdefault(r[0], {})[t] = r[metric]
    return {r: v for r, v in out.items()
            if len(v) == len(terrains) and all(np.isfinite(list(v.values())))}


def _group(label: str, ids: Sequence[int], steps: Mapping[int, int],
           missing: Sequence[int] = (), scored: Sequence[int] | None = None) -> FindingGroup:
    """One side: its runs (one per seed), their budget, those without an evaluation at it
    and those without a score (``scored``: the runs that have one; None: all)."""
    got = [steps[i] for i in ids if i in steps]
    left = [] if scored is None else sorted(set(ids) - set(scored))
    return FindingGroup(label=label, runs=sorted(ids), steps_min=min(got, default=None),
                        steps_max=max(got, default=None), missing_at_budget=sorted(missing),
                        without_score=left)


def _part(a: str, b: str, xa: Mapping[int, Any], xb: Mapping[int, Any], t: verdict.Test,
          level: float) -> FindingPart:
    lo, hi = t.ci if t.ci is not None else (None, None)
    return FindingPart(a=a, b=b, runs_a=sorted(xa), runs_b=sorted(xb),
                       value=t.probability_of_improvement, low=lo, high=hi,
                       reliable=t.ci_reliable, p_value=t.p_value,
                       tested=2 * t.smallest_p <= level)


@dataclass(frozen=True)
class _Task:
    """One task's runs as the findings see them."""

    task: int
    scores: Scores
    rows: list[RowKey]
    members: dict[RowKey, list[int]]
    """row -> its runs with an evaluation in the table (one per seed)."""
    everyone: dict[RowKey, list[int]]
    """row -> all its runs."""
    steps: dict[int, int]
    terrains: tuple[str, ...]
    budget: int | None
    missing: frozenset[int]
    """Runs without an evaluation at the budget."""


def _compared(fid: str, task: _Task, claim: str, statistic: str,
              wanted: Sequence[tuple[tuple[str, str], tuple[str, str]]], metric: int,
              level: float, lower_is_better: bool = False) -> _Finding:
    """A finding of parts "row A better than row B" on evaluation scores."""
    settings, chosen = _pick(task.rows, wanted, task.members)
    parts: list[FindingPart] = []
    tests: list[verdict.Test] = []
    groups: list[FindingGroup] = []
    for (ra, rb), ((aa, av), (ba, bv)) in zip(chosen, wanted, strict=True):
        la = ra.label if ra is not None else RowKey(aa, av, "", settings).label
        lb = rb.label if rb is not None else RowKey(ba, bv, "", settings).label
        xa = _run_scores(task.scores, ra, metric, task.terrains)
        xb = _run_scores(task.scores, rb, metric, task.terrains)
        t = verdict.unpaired(f"{la} vs {lb}", xa, xb, lower_is_better,
                             strata=task.terrains)
        part = _part(la, lb, xa, xb, t, level)
        parts.append(part)
        if part.tested:
            tests.append(t)
        for label, row, xs in ((la, ra, xa), (lb, rb, xb)):
            if label not in {g.label for g in groups}:
                gone = [i for i in task.everyone.get(row, []) if i in task.missing] if row else []
                evaluated = task.members.get(row, []) if row is not None else []
                groups.append(_group(label, evaluated, task.steps, gone, list(xs)))
    if tests:
        test: verdict.Test | None = tests[0] if len(tests) == 1 else verdict.all_of(fid, tests)
    else:  # nothing can reach the level yet: runs_needed says how far off
        test = _untestable(task, parts, metric, lower_is_better, chosen)
    return _Finding(fid, task.task, claim, statistic, test, groups, parts,
                    _settings_label(settings), task.budget)


def _untestable(task: _Task, parts: Sequence[FindingPart], metric: int, lower: bool,
                chosen: Sequence[Sequence[RowKey | None]]) -> verdict.Test | None:
    """With no part testable: the parts with runs on both sides as one claim (its
    runs_needed says how many runs a side would do), or None when no part has any."""
    tests = []
    for part, (ra, rb) in zip(parts, chosen, strict=True):
        if part.runs_a and part.runs_b:
            tests.append(verdict.unpaired(part.a, _run_scores(task.scores, ra, metric,
                                                              task.terrains),
                                          _run_scores(task.scores, rb, metric, task.terrains),
                                          lower, strata=task.terrains))
    if not tests:
        return None
    return tests[0] if len(tests) == 1 else verdict.all_of("parts", tests)


def _learning_speed(s: Session, keys: KeyCache, runs: Sequence[Any], level: float,
                    budget: int | None) -> _Finding:
    """F1: each run's mean training success ratio up to one common budget."""
    claim = "Dec learns faster than Cen in Task 1"
    rows_of = row_keys(runs, {}, with_steps=False)  # curves: the budget is chosen apart
    everyone: dict[RowKey, list[Any]] = {}
    for r in runs:
        everyone.setdefault(rows_of[int(r.id)], []).append(r)
    members = {k: [int(r.id) for r in v] for k, v in everyone.items()}
    settings, chosen = _pick(list(everyone), [(("dec", "scratch"), ("cen", "scratch"))],
                             members)
    sides = [everyone.get(row, []) if row is not None else [] for row in chosen[0]]
    # One run per seed (the latest).
    sides = [list({int(r.seed): r for r in sorted(side, key=lambda r: int(r.id))}.values())
             for side in sides]
    if budget is None:
        common = min((int(r.steps_done) for side in sides for r in side), default=0)
        why = "the most every compared run has trained"
    else:
        common = budget
        why = (f"the common budget asked for; runs trained less than "
               f"{1 - MILESTONE_TOLERANCE:.0%} of it do not count")
    kept = [[r for r in side if r.steps_done >= common * (1 - MILESTONE_TOLERANCE)]
            for side in sides]
    key_id = keys.lookup(s, ["episode/success_ratio"]).get("episode/success_ratio")
    auc: list[dict[int, dict[str, float]]] = [{}, {}]
    if key_id is not None and common > 0:
        ids = [int(r.id) for side in kept for r in side]
        rollups = stored_rollups(s, key_id, ids)
        span = max([nice_span(common), *(r.span for r in rollups.values())])
        grid = np.array([(b + 1) * span / GRID for b in range(GRID)])
        for k, side in enumerate(kept):
            for r in side:
                if int(r.id) in rollups:
                    m = rollups[int(r.id)].means(span, GRID)[grid <= common]
                    if np.isfinite(m).any():
                        auc[k][int(r.id)] = {"auc": float(np.nanmean(m))}
    labels = [row.label if row is not None else name
              for row, name in zip(chosen[0], ("Dec", "Cen"), strict=True)]
    t = verdict.unpaired("F1", auc[0], auc[1], strata=("auc",))
    done = {int(r.id): int(r.steps_done) for side in kept for r in side}
    part = _part(labels[0], labels[1], auc[0], auc[1], t, level)
    groups = [_group(labels[k], list(auc[k]), done,
                     sorted({int(r.id) for r in sides[k]} - {int(r.id) for r in kept[k]}))
              for k in (0, 1)]
    return _Finding("F1", 1, claim,
                    f"P(Dec > Cen) on each run's mean training success ratio up to "
                    f"{common:,} physics steps ({why})",
                    t if (auc[0] or auc[1]) else None, groups, [part],
                    _settings_label(settings), budget)


def _bumpy(task: _Task, level: float) -> _Finding:
    """F5: each run's success on 1.0 against its own on 0.6 (runs of every row)."""
    flat: dict[int, float] = {}
    bumpy: dict[int, float] = {}
    for cells in task.scores.values():
        flat |= {r[0]: r[SUCCESS] for r in cells.get("1.0", [])}
        bumpy |= {r[0]: r[SUCCESS] for r in cells.get("0.6", [])}
    t = verdict.paired("F5", flat, bumpy)
    ids = [i for i in flat if i in bumpy]
    every = [i for v in task.everyone.values() for i in v]
    return _Finding("F5", task.task, "Success falls on bumpy terrain",
                    _said(task, "P(a run's success ratio on 1.0 is above its own on 0.6), "
                                "the exact signed-rank test over runs (paired)"),
                    t if ids else None,
                    [_group("all runs", ids, task.steps,
                            [i for i in every if i in task.missing])],
                    [], "runs of every row", task.budget)


def _said(task: _Task, statistic: str) -> str:
    """The statistic's description, naming the budget."""
    if task.budget is None:
        return f"{statistic}; each run's final evaluation"
    return (f"{statistic}; at a common budget of {task.budget:,} physics steps (each "
            f"run's evaluation nearest it, within {MILESTONE_TOLERANCE:.0%})")


def _task(s: Session, task: int, budget: int | None) -> tuple[_Task, list[Any],
                                                               ProtocolInfo | None]:
    runs = list(s.execute(sa.select(*RUN_COLUMNS).where(Run.task == task)
                          .order_by(Run.id)).all())
    sel = _latest(s, task, runs, None, "nominal", budget)
    rows_of = row_keys(runs, transfer_sources(s, runs), with_steps=budget is None)
    latest, _ = _one_per_seed(runs, sel.evaluation, rows_of)
    _, scores = _tables(s, runs, latest, rows_of)
    members: dict[RowKey, list[int]] = {}
    everyone: dict[RowKey, list[int]] = {}
    for r in runs:
        everyone.setdefault(rows_of[int(r.id)], []).append(int(r.id))
        if int(r.id) in latest:
            members.setdefault(rows_of[int(r.id)], []).append(int(r.id))
    terrains = sel.protocol.terrains if sel.protocol is not None else ()
    info = None if sel.protocol is None else ProtocolInfo(
        key=sel.protocol.key, label=sel.protocol.label, paper=sel.protocol.paper,
        runs=len(latest))
    missing = frozenset(int(r.id) for r in runs if int(r.id) not in sel.evaluation) \
        if budget is not None else frozenset()
    return (_Task(task, scores, list(everyone), members, everyone, sel.steps, terrains,
                  budget, missing), runs, info)


def _judged(raw: Sequence[_Finding], level: float) -> list[Finding]:
    tested = [f for f in raw if f.test is not None]
    verdicts = dict(zip((id(f) for f in tested),
                        verdict.judge([f.test for f in tested if f.test is not None], level),
                        strict=True))
    out = []
    for f in raw:
        j = verdicts.get(id(f))
        t = j.test if j is not None else None
        single = t is not None and not t.parts
        lo, hi = (t.ci if single and t is not None and t.ci is not None else (None, None))
        out.append(Finding(
            id=f.fid, task=f.task, claim=f.claim, statistic=f.statistic,  # type: ignore[arg-type]
            value=t.probability_of_improvement if single and t is not None else None,
            low=lo, high=hi, reliable=bool(single and t is not None and t.ci_reliable),
            null=0.5, p_value=t.p_value if t is not None else None,
            p_adjusted=j.p_adjusted if j is not None else None,
            verdict=j.verdict if j is not None else "inconclusive",
            runs_needed=j.runs_needed if j is not None else None,
            groups=f.groups, parts=f.parts, rows=f.rows, budget=f.budget))
    return out


def reproduction(db: Database, keys: KeyCache, budget: int | None = None,
                 level: float = verdict.LEVEL) -> ReproductionResponse:
    """F1-F5 (the paper's findings) per task, from every run of the service: at each run's
    final evaluation, or at a common ``budget`` (the comparison's: each run's evaluation
    nearest it; runs without one are listed as missing)."""
    raw: list[_Finding] = []
    missing: set[int] = set()
    protocols: dict[int, ProtocolInfo | None] = {}
    with db.read() as s:
        for task in (1, 2, 3):
            tk, runs, protocols[task] = _task(s, task, budget)
            if task == 1:
                raw.append(_learning_speed(s, keys, runs, level, budget))
                raw.append(_compared(
                    "F2", tk, "Decentralised low levels use less power",
                    _said(tk, "P(a run of the decentralised low level uses less power than "
                              "one of its centralised counterpart) on each run's mean power "
                              "of successful episodes over the terrains; each pair must hold"),
                    [((a, "scratch"), (b, "scratch")) for a, b in PAIRS], POWER, level,
                    lower_is_better=True))
            else:
                raw.append(_compared(
                    "F3", tk, f"Transfer beats scratch in Task {task}",
                    _said(tk, "P(a transfer run > a scratch run of the same architecture) on "
                              "success ratio over the terrains; each architecture must hold"),
                    [((a, "transfer"), (a, "scratch")) for a in HIER], SUCCESS, level))
                others = sorted({(r.arch, r.variant) for r in tk.members}
                                - {("cd", "transfer")})
                raw.append(_compared(
                    "F4", tk, f"C_D (with transfer) is best in Task {task}",
                    _said(tk, "P(a C_D_TL run > a run of the other row) on success ratio over "
                              "the terrains, against each other row; each must hold"),
                    [(("cd", "transfer"), o) for o in others] or [
                        (("cd", "transfer"), ("cd", "scratch"))], SUCCESS, level))
            raw.append(_bumpy(tk, level))
            missing |= set(tk.missing)
    return ReproductionResponse(findings=_judged(raw, level), level=level, method=METHOD,
                                protocol=protocols, budget=budget,
                                budget_tolerance=MILESTONE_TOLERANCE,
                                missing_at_budget=sorted(missing))
