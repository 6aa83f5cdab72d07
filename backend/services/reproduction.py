"""The reproduction view: the paper's five findings, each with the evidence our runs give
(which runs, what budget, a statistic with its 95% interval) and a verdict.

Scores are those of the comparison (each run's latest nominal evaluation, or with a
``budget`` its evaluation nearest that many physics steps, within the comparison's
tolerance; training curves for F1, up to the budget). The statistics are rliable's
(``rl_stats``) or a bootstrap over runs (F5). A verdict needs at least ``MIN_RUNS`` runs
on each side; then ``supported`` when the interval lies on the paper's side of "no
difference", ``contradicted`` when it lies on the other, and ``not enough runs yet`` when
it covers it.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any, Final, Literal

import numpy as np
import numpy.typing as npt
from sqlalchemy.orm import Session

from backend.db import Database
from backend.models import Run, Variant
from backend.schemas import Finding, FindingGroup, ReproductionResponse
from backend.services import rl_stats
from backend.services.aggregates import nice_span, stored_rollups
from backend.services.compare import Scores, _label, _latest, _tables
from backend.services.metrics import KeyCache
from worker.run.rundir import MILESTONE_TOLERANCE

MIN_RUNS: Final = 3
"""Runs per side before a verdict is given."""
SUCCESS, POWER = 1, 3
FArray = npt.NDArray[np.float64]
GRID: Final = 100
DECENTRALISED_LOW: Final = ("dec", "cd", "dd")
CENTRAL_LOW: Final = ("cen", "cc", "dc")


Verdict = Literal["supported", "contradicted", "not enough runs yet"]
FindingId = Literal["F1", "F2", "F3", "F4", "F5"]


def _verdict(est: rl_stats.Estimate, n: Sequence[int], null: float) -> Verdict:
    if min(n, default=0) < MIN_RUNS or est.low is None or est.high is None:
        return "not enough runs yet"
    if est.low > null:
        return "supported"
    if est.high < null:
        return "contradicted"
    return "not enough runs yet"


def _strata(scores: Scores, groups: Sequence[tuple[str, str]], metric: int,
            terrains: Sequence[str]) -> tuple[list[FArray], list[int], list[int]]:
    """Per terrain, the pooled scores of ``groups``; their run ids; their count per terrain."""
    out, ids = [], set()
    for t in terrains:
        vals = [row for g in groups for row in scores.get(g, {}).get(t, [])]
        ids |= {row[0] for row in vals}
        out.append(np.array([row[metric] for row in vals], dtype=np.float64))
    return out, sorted(ids), [a.size for a in out]


@dataclass(frozen=True)
class _At:
    """The budget the findings are judged at, and which runs lack an evaluation at it."""

    budget: int | None
    evaluated: frozenset[int]
    members: dict[tuple[str, str], list[int]]
    """(arch, variant) -> the task's runs."""

    def missing(self, groups: Sequence[tuple[str, str]]) -> list[int]:
        if self.budget is None:
            return []
        return sorted(i for g in groups for i in self.members.get(g, [])
                      if i not in self.evaluated)

    def said(self, statistic: str) -> str:
        """The statistic's description, naming the budget."""
        if self.budget is None:
            return f"{statistic}; each run's final evaluation"
        return (f"{statistic}; at a common budget of {self.budget:,} physics steps (each "
                f"run's evaluation nearest it, within {MILESTONE_TOLERANCE:.0%})")


def _group(label: str, ids: list[int], steps: dict[int, int],
           missing: list[int] | None = None) -> FindingGroup:
    got = [steps[i] for i in ids if i in steps]
    return FindingGroup(label=label, runs=ids, steps_min=min(got, default=None),
                        steps_max=max(got, default=None), missing_at_budget=missing or [])


def _improvement(fid: FindingId, task: int, claim: str, statistic: str, scores: Scores,
                 a: Sequence[tuple[str, str]], b: Sequence[tuple[str, str]], metric: int,
                 la: str, lb: str, steps: dict[int, int], at: _At,
                 lower_is_better: bool = False) -> Finding:
    terrains = sorted({t for g in (*a, *b) for t in scores.get(g, {})}, key=float, reverse=True)
    sa_, ids_a, _ = _strata(scores, a, metric, terrains)
    sb, ids_b, _ = _strata(scores, b, metric, terrains)
    if lower_is_better:  # P(A lower than B) = P(-A > -B)
        sa_, sb = [-x for x in sa_], [-y for y in sb]
    est = rl_stats.probability_of_improvement(sa_, sb)
    return Finding(id=fid, task=task, claim=claim, statistic=at.said(statistic),
                   value=est.value, low=est.low, high=est.high, null=0.5,
                   verdict=_verdict(est, [len(ids_a), len(ids_b)], 0.5), budget=at.budget,
                   groups=[_group(la, ids_a, steps, at.missing(a)),
                           _group(lb, ids_b, steps, at.missing(b))])


def _learning_speed(s: Session, keys: KeyCache, task: int, runs: Sequence[Any],
                    at: _At) -> Finding:
    """F1: each run's mean training success ratio up to the budget both sides reached (or
    the one asked for: runs that have not trained that far, within the tolerance, are
    missing)."""
    claim = "Dec learns faster than Cen in Task 1"
    every = {a: [r for r in runs if r.arch == a and r.variant == Variant.SCRATCH]
             for a in ("dec", "cen")}
    if at.budget is None:
        by = every
        budget = min((max((r.steps_done for r in by[a]), default=0) for a in by), default=0)
        why = "the budget both reached"
    else:
        budget = at.budget
        by = {a: [r for r in rs if r.steps_done >= budget * (1 - MILESTONE_TOLERANCE)]
              for a, rs in every.items()}
        why = (f"the common budget asked for; runs trained less than "
               f"{1 - MILESTONE_TOLERANCE:.0%} of it are left out")
    missing = {a: sorted({r.id for r in every[a]} - {r.id for r in by[a]}) for a in every}
    key_id = keys.lookup(s, ["episode/success_ratio"]).get("episode/success_ratio")
    auc: dict[str, FArray] = {"dec": np.zeros(0), "cen": np.zeros(0)}
    if key_id is not None and budget > 0:
        ids = [r.id for a in by for r in by[a]]
        rollups = stored_rollups(s, key_id, ids)
        span = max([nice_span(budget), *(r.span for r in rollups.values())])
        steps = np.array([(b + 1) * span / GRID for b in range(GRID)])
        for a, members in by.items():
            vals = []
            for r in members:
                if r.id in rollups:
                    m = rollups[r.id].means(span, GRID)[steps <= budget]
                    if np.isfinite(m).any():
                        vals.append(float(np.nanmean(m)))
            auc[a] = np.array(vals)
    est = rl_stats.probability_of_improvement([auc["dec"]], [auc["cen"]])
    done = {r.id: r.steps_done for a in by for r in by[a]}
    return Finding(
        id="F1", task=task, claim=claim,
        statistic=f"P(Dec > Cen) on each run's mean training success ratio up to "
                  f"{budget:,} physics steps ({why})",
        value=est.value, low=est.low, high=est.high, null=0.5,
        verdict=_verdict(est, [auc["dec"].size, auc["cen"].size], 0.5), budget=at.budget,
        groups=[_group("Dec", [r.id for r in by["dec"]], done, missing["dec"]),
                _group("Cen", [r.id for r in by["cen"]], done, missing["cen"])])


def _bumpy(task: int, scores: Scores, steps: dict[int, int], at: _At) -> Finding:
    """F5: per run, success on flat (1.0) minus on bumpy (0.6); mean over runs, bootstrap."""
    diffs, ids = [], []
    for cells in scores.values():
        flat = {row[0]: row[SUCCESS] for row in cells.get("1.0", [])}
        for row in cells.get("0.6", []):
            if row[0] in flat:
                diffs.append(flat[row[0]] - row[SUCCESS])
                ids.append(row[0])
    d = np.array(diffs, dtype=np.float64)
    if d.size:
        boot = d[np.random.default_rng(0).integers(0, d.size, size=(rl_stats.BOOTSTRAP_REPS,
                                                                     d.size))].mean(axis=1)
        lo, hi = np.percentile(boot, [2.5, 97.5])
        est = rl_stats.Estimate(float(d.mean()), float(lo), float(hi))
    else:
        est = rl_stats.Estimate(None, None, None)
    return Finding(id="F5", task=task, claim="Success falls on bumpy terrain",
                   statistic=at.said("mean over runs of success ratio on 1.0 minus on 0.6 "
                                     "(the same run on both), bootstrap over runs"),
                   value=est.value, low=est.low, high=est.high, null=0.0,
                   verdict=_verdict(est, [d.size], 0.0), budget=at.budget,
                   groups=[_group("all runs", sorted(ids), steps,
                                  at.missing(list(at.members)))])


def reproduction(db: Database, keys: KeyCache, budget: int | None = None
                 ) -> ReproductionResponse:
    """F1-F5 (the paper's findings) per task, from every run of the service: at each run's
    final evaluation, or at a common ``budget`` (the comparison's: each run's evaluation
    nearest it; runs without one are listed as missing)."""
    findings: list[Finding] = []
    missing: set[int] = set()
    with db.read() as s:
        for task in (1, 2, 3):
            runs = list(s.query(Run.id, Run.task, Run.arch, Run.variant, Run.seed,
                                Run.steps_done).filter(Run.task == task).all())
            latest, steps, _ = _latest(s, task, runs, None, "nominal", budget)
            _, scores = _tables(s, runs, latest)
            members: dict[tuple[str, str], list[int]] = {}
            for r in runs:
                members.setdefault((r.arch, r.variant.value), []).append(int(r.id))
            at = _At(budget, frozenset(latest), members)
            if task == 1:
                findings.append(_learning_speed(s, keys, task, runs, at))
                findings.append(_improvement(
                    "F2", task, "Decentralised low levels use less power",
                    "P(a decentralised-low run uses less power than a central-low run) on each "
                    "run's mean power of successful episodes, stratified over terrains",
                    scores, [(a, "scratch") for a in DECENTRALISED_LOW],
                    [(a, "scratch") for a in CENTRAL_LOW], POWER, "Dec, C_D, D_D",
                    "Cen, C_C, D_C", steps, at, lower_is_better=True))
            else:
                hier = ("cc", "cd", "dd", "dc")
                findings.append(_improvement(
                    "F3", task, f"Transfer beats scratch in Task {task}",
                    "P(transfer run > scratch run of the same architectures) on success ratio, "
                    "stratified over terrains", scores, [(a, "transfer") for a in hier],
                    [(a, "scratch") for a in hier], SUCCESS, "transfer", "scratch", steps, at))
                others = [g for g in scores if g != ("cd", "transfer")]
                findings.append(_improvement(
                    "F4", task, f"C_D (with transfer) is best in Task {task}",
                    "P(C_D_TL run > a run of any other row) on success ratio, stratified over "
                    "terrains", scores, [("cd", "transfer")], others, SUCCESS, "C_D_TL",
                    ", ".join(_label(*g) for g in others) or "others", steps, at))
            findings.append(_bumpy(task, scores, steps, at))
            if budget is not None:
                missing |= {int(r.id) for r in runs if int(r.id) not in latest}
    return ReproductionResponse(findings=findings, min_runs=MIN_RUNS, budget=budget,
                                budget_tolerance=MILESTONE_TOLERANCE,
                                missing_at_budget=sorted(missing))
