"""Aggregate statistics over runs as rliable defines them (Agarwal et al., NeurIPS 2021),
with whole runs as the unit of resampling.

The unit is a run (one seed's policy), its scores one number per stratum (here: a terrain of
one task, the score its success ratio or mean return there), given as a (runs, strata)
matrix. The terrains of one task are one policy, so a run's scores are strongly correlated:
intervals resample whole runs (all their strata together), never strata apart as rliable
does for separately trained tasks. Intervals are 95% percentile bootstraps with a fixed
generator per statistic, so a number does not move when something else in the comparison
changes; with one run there is no interval, and below ``RELIABLE_FROM`` runs it is flagged
unreliable (its coverage falls short there).

- :func:`iqm`: interquartile mean, the mean of the middle 50% of all scores (the 25%
  lowest and highest cut, ``floor(n/4)`` each, as ``scipy.stats.trim_mean(x, 0.25)``).
- :func:`performance_profile`: per threshold tau, the fraction of run-stratum scores above
  tau (every run has every stratum, so this is also the mean over strata).

The probability of improvement, with its test, is ``hddrl.stats.verdict.unpaired``.
Written against numpy alone; ``tests/backend/test_rl_stats.py`` checks them by hand.
"""

from __future__ import annotations

import functools
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Final

import numpy as np
import numpy.typing as npt

FArray = npt.NDArray[np.float64]
IArray = npt.NDArray[np.int64]

BOOTSTRAP_REPS: Final = 2000
CONFIDENCE: Final = 0.95
RELIABLE_FROM: Final = 10
"""Runs from which a percentile bootstrap interval is not flagged unreliable (the same
bootstrap of P(A > B) covered 36-92 % of 95 % at 3-5 runs a side, 85-95 % at 10-20:
docs/choices.md)."""
PROFILE_TAUS: Final = tuple(round(t, 2) for t in np.linspace(0.0, 1.0, 21))
"""Success-ratio thresholds of the performance profiles."""
METHOD: Final = (
    "rliable's statistics (Agarwal et al. 2021) over runs: a run's score is its success "
    "ratio (or mean return) on a terrain; IQM = mean of the middle 50% of run-terrain "
    "scores; performance profile = fraction of run-terrain scores above each success ratio; "
    "95% percentile intervals of 2000 bootstrap resamples of whole runs (a run's terrains "
    "stay together: they are one policy), fixed RNG seed, none for one run, flagged "
    f"unreliable below {RELIABLE_FROM} runs. P(A > B): on each run's mean over the terrains "
    "both rows have, with Newcombe's interval and the exact one-sided Mann-Whitney p-value "
    "(hddrl.stats)"
)


@dataclass(frozen=True)
class Estimate:
    """A point estimate and its interval (None where there are no scores, or one run)."""

    value: float | None
    low: float | None
    high: float | None
    runs: int = 0
    reliable: bool = False


def iqm(scores: FArray) -> float:
    """Interquartile mean of the scores (any shape: all of them pooled)."""
    return float(_iqm_rows(np.asarray(scores, dtype=np.float64).reshape(1, -1))[0])


def _iqm_rows(x: FArray) -> FArray:
    """IQM of each row of a (reps, n) matrix."""
    n = x.shape[1]
    cut = n // 4
    return np.asarray(np.sort(x, axis=1)[:, cut:n - cut].mean(axis=1), dtype=np.float64)


@functools.lru_cache(maxsize=32)
def _draws(n: int, seed: int, reps: int) -> IArray:
    """``reps`` resamples of ``n`` run indices (reps, n), from one generator seeded ``seed``.
    They depend on ``n`` alone, so one draw serves every row of that many runs (read-only)."""
    out = np.random.default_rng(seed).integers(0, n, size=(reps, n))
    out.flags.writeable = False
    return out


def _interval(samples: FArray) -> tuple[float | None, float | None]:
    ok = samples[np.isfinite(samples)]
    if ok.size == 0:
        return None, None
    a = (1.0 - CONFIDENCE) / 2 * 100
    lo, hi = np.percentile(ok, [a, 100 - a])
    return float(lo), float(hi)


def runs_matrix(scores: FArray | Sequence[Sequence[float]]) -> FArray:
    """(runs, strata) scores, runs with a non-finite score left out."""
    m = np.asarray(scores, dtype=np.float64)
    m = m.reshape(m.shape[0], -1) if m.size else m.reshape(0, 1)
    return m[np.isfinite(m).all(axis=1)]


def iqm_estimate(scores: FArray | Sequence[Sequence[float]], seed: int = 0,
                 reps: int = BOOTSTRAP_REPS) -> Estimate:
    """IQM of all run-stratum scores, with a whole-run bootstrap interval."""
    m = runs_matrix(scores)
    n = m.shape[0]
    if n == 0:
        return Estimate(None, None, None)
    point = iqm(m)
    if n < 2:
        return Estimate(point, None, None, runs=n)
    boot = _iqm_rows(m[_draws(n, seed, reps)].reshape(reps, -1))
    lo, hi = _interval(boot)
    return Estimate(point, lo, hi, runs=n, reliable=n >= RELIABLE_FROM)


@dataclass(frozen=True)
class Profile:
    taus: list[float]
    fraction: list[float]
    low: list[float] | None
    high: list[float] | None
    runs: int
    reliable: bool


def performance_profile(scores: FArray | Sequence[Sequence[float]],
                        taus: Sequence[float] = PROFILE_TAUS, seed: int = 0,
                        reps: int = BOOTSTRAP_REPS) -> Profile | None:
    """Fraction of run-stratum scores above each tau, with whole-run bootstrap intervals."""
    m = runs_matrix(scores)
    n = m.shape[0]
    if n == 0:
        return None
    t = np.asarray(taus, dtype=np.float64)
    above = (m[:, :, None] > t).mean(axis=1)  # (runs, taus): each run's fraction
    point = above.mean(axis=0)
    if n < 2:
        return Profile([float(v) for v in t], [float(v) for v in point], None, None, n, False)
    # A resample's fraction is the mean of its drawn runs' fractions: counts x fractions.
    idx = _draws(n, seed, reps)
    counts = np.zeros((reps, n))
    np.add.at(counts, (np.arange(reps)[:, None], idx), 1.0)
    boot = np.einsum("rn,nt->rt", counts, above) / n
    a = (1.0 - CONFIDENCE) / 2 * 100
    lo, hi = np.percentile(boot, [a, 100 - a], axis=0)
    return Profile([float(v) for v in t], [float(v) for v in point],
                   [float(v) for v in lo], [float(v) for v in hi], n, n >= RELIABLE_FROM)
