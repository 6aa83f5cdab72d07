"""Verdicts on claims "A beats B" from run-level scores: a test per comparison, Holm's
correction across the comparisons shown together, and three outcomes.

The unit is a run (one seed's training). A run's score on a comparison is the mean of its
scores over the comparison's strata (terrains of one task: one policy, so its strata are
correlated and never resampled apart). Every run must have a score on every stratum.

- :func:`unpaired`: A's runs against B's, the exact one-sided Mann-Whitney test both ways,
  P(A > B) with Newcombe's interval (flagged unreliable below ``RELIABLE_FROM`` runs a side).
- :func:`paired`: each run against itself (two strata of one run), the exact signed-rank test.
- :func:`all_of`: a claim that holds only if each part holds (A beats each of B1, B2, ...):
  the intersection-union test, p = the largest part's p; "contradicted" if any part is
  (Bonferroni over the parts).
- :func:`judge`: per test its two-sided p = 2 min(p_A, p_B); Holm over the tests that could
  reach the level with their number of runs (Tarone 1990: one that cannot is left out of the
  family, which depends on run counts only); then ``supported`` (A better), ``contradicted``
  (B better) or ``inconclusive`` with the runs per side that would detect the observed effect.

The chance of any verdict other than ``inconclusive`` across a family where nothing differs
is at most ``level``: each direction is tested at ``level / 2``.
"""

from __future__ import annotations

from collections.abc import Hashable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any, Final, Literal

import numpy as np

from hddrl.stats import exact

LEVEL: Final = 0.05
"""Family-wise chance of a verdict (either way) when nothing differs."""
RELIABLE_FROM: Final = 6
"""Runs per side from which the interval's coverage was measured at 92-96% (at 3-5: 89-95%)."""

Verdict = Literal["supported", "contradicted", "inconclusive"]
RunScores = Mapping[Any, Mapping[str, float]]
"""run -> stratum -> that run's score there."""


class StatsInputError(ValueError):
    """Scores that cannot be compared as given (the message names what is wrong)."""


@dataclass(frozen=True)
class Test:
    """One comparison's evidence, before the correction across its family."""

    comparison: str
    n_a: int
    n_b: int
    """Distinct runs on each side (paired: the runs with both scores, each side)."""
    probability_of_improvement: float | None
    """P(a run of A beats a run of B) + P(tie)/2 on run-level scores; paired: P(a run's
    A score beats its B score) + P(tie)/2. None for an :func:`all_of` test."""
    ci: tuple[float, float] | None
    ci_reliable: bool
    p_value: float
    """One-sided exact p-value for "A better than B"."""
    p_other: float
    """One-sided exact p-value for "B better than A"."""
    smallest_p: float
    """The smallest one-sided p-value runs as many as these can give."""
    paired: bool = False
    strata: tuple[str, ...] = ()
    parts: tuple[Test, ...] = field(default=())

    @property
    def p_two_sided(self) -> float:
        return min(1.0, 2 * min(self.p_value, self.p_other))

    def runs_needed(self, level: float) -> int | None:
        """Runs per side for a one-sided test at ``level`` to detect the observed effect."""
        if self.parts:
            needs = [p.runs_needed(level) for p in self.parts]
            return None if any(n is None for n in needs) else max(n for n in needs if n)
        if self.probability_of_improvement is None:
            return None
        if self.paired:
            return exact.runs_needed_paired(self.probability_of_improvement, level)
        return exact.runs_needed_unpaired(self.probability_of_improvement, level)


@dataclass(frozen=True)
class Judged:
    test: Test
    p_adjusted: float | None
    """Holm-adjusted two-sided p in its family; None: too few runs to be in it."""
    verdict: Verdict
    runs_needed: int | None
    """Inconclusive: runs per side that would detect the observed effect at the level the
    family asks of it (None: no effect observed, or a verdict was reached)."""

    def as_dict(self) -> dict[str, Any]:
        t = self.test
        return {"comparison": t.comparison, "n_a": t.n_a, "n_b": t.n_b,
                "probability_of_improvement": t.probability_of_improvement,
                "ci": list(t.ci) if t.ci is not None else None, "ci_reliable": t.ci_reliable,
                "p_value": t.p_value, "p_adjusted": self.p_adjusted, "verdict": self.verdict,
                "runs_needed": self.runs_needed}


def run_level(scores: RunScores, strata: Sequence[str], side: str = "") -> dict[Hashable, float]:
    """Each run's mean score over ``strata`` (every run must have all of them)."""
    out: dict[Hashable, float] = {}
    for run, cells in scores.items():
        missing = [s for s in strata if s not in cells]
        if missing:
            raise StatsInputError(f"{side}run {run} has no score on stratum "
                                  f"{', '.join(missing)}: every run needs one on each")
        vals = np.array([cells[s] for s in strata], dtype=np.float64)
        if not np.isfinite(vals).all():
            raise StatsInputError(f"{side}run {run}: scores must be finite numbers")
        out[run] = float(vals.mean())
    return out


def _strata(*sides: RunScores) -> tuple[str, ...]:
    return tuple(sorted({s for side in sides for cells in side.values() for s in cells}))


def _wins(x: np.ndarray, y: np.ndarray) -> float:
    return float(((x[:, None] > y[None, :]) + 0.5 * (x[:, None] == y[None, :])).mean())


def unpaired(comparison: str, a: RunScores, b: RunScores, lower_is_better: bool = False,
             strata: Sequence[str] | None = None) -> Test:
    """A's runs against B's on run-level scores (over ``strata``, default all of theirs)."""
    st = tuple(strata) if strata is not None else _strata(a, b)
    sign = -1.0 if lower_is_better else 1.0
    x = sign * np.array(list(run_level(a, st, "A: ").values()), dtype=np.float64)
    y = sign * np.array(list(run_level(b, st, "B: ").values()), dtype=np.float64)
    p_a, p_b = exact.rank_sum_p(x, y)
    theta: float | None = None
    ci: tuple[float, float] | None = None
    if x.size and y.size:
        theta = _wins(x, y)
        ci = exact.improvement_interval(theta, x.size, y.size)
    return Test(comparison, int(x.size), int(y.size), theta, ci,
                min(x.size, y.size) >= RELIABLE_FROM, p_a, p_b,
                exact.smallest_p_unpaired(x.size, y.size), strata=st)


def paired(comparison: str, a: Mapping[Any, float], b: Mapping[Any, float],
           lower_is_better: bool = False) -> Test:
    """Each run's A score against its own B score (runs with both)."""
    runs = [r for r in a if r in b]
    d = np.array([a[r] - b[r] for r in runs], dtype=np.float64)
    if not np.isfinite(d).all():
        raise StatsInputError("paired scores must be finite numbers")
    if lower_is_better:
        d = -d
    p_a, p_b = exact.signed_rank_p(d)
    n = int(d.size)
    theta: float | None = None
    ci: tuple[float, float] | None = None
    if n:
        theta = float(((d > 0) + 0.5 * (d == 0)).mean())
        ci = exact.wilson(theta, n)
    return Test(comparison, n, n, theta, ci, n >= RELIABLE_FROM, p_a, p_b,
                exact.smallest_p_paired(int((d != 0).sum())), paired=True)


def all_of(comparison: str, parts: Sequence[Test]) -> Test:
    """A claim made of parts that must each hold: supported only if every part is."""
    if not parts:
        raise StatsInputError(f"{comparison}: nothing to compare")
    return Test(comparison, min(p.n_a for p in parts), min(p.n_b for p in parts), None, None,
                all(p.ci_reliable for p in parts), max(p.p_value for p in parts),
                min(1.0, len(parts) * min(p.p_other for p in parts)),
                max(p.smallest_p for p in parts), parts=tuple(parts))


def judge(tests: Sequence[Test], level: float = LEVEL) -> list[Judged]:
    """Verdicts for ``tests`` shown together (Holm across those that can reach ``level``)."""
    if not 0 < level < 1:
        raise StatsInputError(f"level: between 0 and 1; got {level}")
    family = [i for i, t in enumerate(tests) if 2 * t.smallest_p <= level]
    adjusted = dict(zip(family, exact.holm([tests[i].p_two_sided for i in family]),
                        strict=True))
    out = []
    for i, t in enumerate(tests):
        p = adjusted.get(i)
        verdict: Verdict = "inconclusive"
        if p is not None and p <= level:
            verdict = "supported" if t.p_value <= t.p_other else "contradicted"
        # The one-sided level the test faces at Holm's first step in its family (one
        # larger if its runs keep it out today).
        share = level / 2 / (len(family) + (p is None))
        out.append(Judged(t, p, verdict,
                          None if verdict != "inconclusive" else t.runs_needed(share)))
    return out
