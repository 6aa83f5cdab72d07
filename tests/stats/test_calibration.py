"""Calibration of the verdicts by simulation (issue 20 item 7): with nothing to find, a
verdict at most ``level`` of the time at 3, 5 and 10 runs a side, on three strongly
correlated strata with ties; with a real effect, the power docs/choices.md states; the
interval's coverage from ``RELIABLE_FROM`` runs a side."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy import stats as sps

from hddrl.stats import exact
from hddrl.stats.verdict import LEVEL, RELIABLE_FROM, judge, unpaired

STRATA = ("1.0", "0.8", "0.6")
RHO = 0.8
"""Correlation of a run's scores across strata (one policy on three terrains)."""


def _draw(rng: np.random.Generator, trials: int, n: int, shift: float, ties: bool
          ) -> np.ndarray:
    """(trials, n, strata) run scores: a run effect shared by its strata plus noise per
    stratum (correlation RHO), a lower mean on rougher strata; ``ties``: success ratios
    of 20 episodes (many exact ties), else continuous."""
    run = rng.normal(size=(trials, n, 1))
    own = rng.normal(size=(trials, n, len(STRATA)))
    z = shift + math.sqrt(RHO) * run + math.sqrt(1 - RHO) * own - np.array([0.0, 0.3, 0.6])
    if not ties:
        return z
    return np.asarray(np.round(sps.norm.cdf(z) * 20) / 20, dtype=np.float64)


def _as_runs(m: np.ndarray, side: str) -> dict[str, dict[str, float]]:
    return {f"{side}{i}": dict(zip(STRATA, row.tolist(), strict=True)) for i, row in enumerate(m)}


def _verdicts(rng: np.random.Generator, trials: int, n: int, shift: float, ties: bool = True
              ) -> list[str]:
    a, b = _draw(rng, trials, n, shift, ties), _draw(rng, trials, n, 0.0, ties)
    return [judge([unpaired("sim", _as_runs(a[k], "a"), _as_runs(b[k], "b"))])[0].verdict
            for k in range(trials)]


def _bound(level: float, trials: int) -> float:
    """The level plus three Monte Carlo standard errors."""
    return level + 3 * math.sqrt(level * (1 - level) / trials)


@pytest.mark.parametrize("n", [3, 5, 10])
def test_no_effect_gives_a_verdict_at_most_level_of_the_time(n: int) -> None:
    trials = 800
    v = _verdicts(np.random.default_rng(n), trials, n, 0.0)
    wrong = sum(x != "inconclusive" for x in v) / trials
    assert wrong <= _bound(LEVEL, trials)
    assert sum(x == "supported" for x in v) / trials <= _bound(LEVEL / 2, trials)


def test_no_effect_across_a_family_of_five_findings() -> None:
    """Holm: the chance of any verdict among five null comparisons is within the level."""
    rng = np.random.default_rng(11)
    trials, hits = 200, 0
    for _ in range(trials):
        tests = []
        for _ in range(5):
            a, b = _draw(rng, 1, 5, 0.0, True)[0], _draw(rng, 1, 5, 0.0, True)[0]
            tests.append(unpaired("sim", _as_runs(a, "a"), _as_runs(b, "b")))
        hits += any(j.verdict != "inconclusive" for j in judge(tests))
    assert hits / trials <= _bound(LEVEL, trials)


POWER_CASES = [  # (runs a side, shift of the run effect in its sd, power at least)
    (5, 2.0, 0.70), (10, 1.5, 0.85), (10, 2.0, 0.95)]
"""As docs/choices.md states them (measured: see there)."""


@pytest.mark.parametrize(("n", "shift", "power"), POWER_CASES)
def test_a_real_effect_is_found_with_the_documented_power(n: int, shift: float,
                                                          power: float) -> None:
    trials = 300
    v = _verdicts(np.random.default_rng(100 + n), trials, n, shift, ties=False)
    assert sum(x == "supported" for x in v) / trials >= power - 3 * math.sqrt(
        power * (1 - power) / trials)
    assert "contradicted" not in v


def test_the_runs_needed_detect_the_effect() -> None:
    """At the runs per side ``runs_needed`` asks for, the effect is found about 80% of the
    time (Noether's size, checked here by simulation)."""
    shift = 1.5
    sd = math.sqrt(RHO + (1 - RHO) / len(STRATA))  # of a run's mean over the strata
    theta = float(sps.norm.cdf(shift / (sd * math.sqrt(2))))
    n = exact.runs_needed_unpaired(theta, LEVEL / 2)
    assert n is not None and 4 <= n <= 15
    trials = 300
    v = _verdicts(np.random.default_rng(7), trials, n, shift, ties=False)
    assert sum(x == "supported" for x in v) / trials >= 0.7


@pytest.mark.parametrize("n", [RELIABLE_FROM, 10])
@pytest.mark.parametrize("shift", [0.0, 1.0, 2.5])
def test_the_interval_covers_from_the_stated_number_of_runs(n: int, shift: float) -> None:
    sd = math.sqrt(RHO + (1 - RHO) / len(STRATA))
    theta = float(sps.norm.cdf(shift / (sd * math.sqrt(2))))
    rng = np.random.default_rng(int(10 * shift) + n)
    trials = 400
    a, b = _draw(rng, trials, n, shift, False), _draw(rng, trials, n, 0.0, False)
    hit = 0
    for k in range(trials):
        t = unpaired("sim", _as_runs(a[k], "a"), _as_runs(b[k], "b"))
        assert t.ci is not None and t.ci_reliable
        hit += t.ci[0] <= theta <= t.ci[1]
    assert hit / trials >= 0.90 - 3 * math.sqrt(0.1 * 0.9 / trials)
