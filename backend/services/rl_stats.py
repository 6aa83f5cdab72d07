"""Aggregate statistics over runs as rliable defines them (Agarwal et al., NeurIPS 2021).

The unit is a run (one seed's policy), its score one number per stratum (here: a terrain of
one task, the score its success ratio or mean return there). Intervals are 95% percentile
bootstraps that resample runs with replacement independently within each stratum
(stratified bootstrap), with a fixed generator per statistic, so a number does not move
when something else in the comparison changes.

- :func:`iqm`: interquartile mean, the mean of the middle 50% of all scores (the 25%
  lowest and highest cut, ``floor(n/4)`` each, as ``scipy.stats.trim_mean(x, 0.25)``).
- :func:`probability_of_improvement`: P(X > Y) + P(X = Y)/2 for a run X of A and a run Y
  of B on the same stratum (the Mann-Whitney U over n x m), averaged over strata.
- :func:`performance_profile`: per threshold tau, the fraction of runs scoring above tau,
  averaged over strata.

Written against numpy alone; ``tests/backend/test_rl_stats.py`` checks them by hand.
"""

from __future__ import annotations

import functools
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Final

import numpy as np
import numpy.typing as npt

FArray = npt.NDArray[np.float64]
IArray = npt.NDArray[np.int64]
Strata = Sequence[FArray]
"""Scores of one group, one 1-D array of runs per stratum."""

BOOTSTRAP_REPS: Final = 2000
CONFIDENCE: Final = 0.95
PROFILE_TAUS: Final = tuple(round(t, 2) for t in np.linspace(0.0, 1.0, 21))
"""Success-ratio thresholds of the performance profiles."""
METHOD: Final = (
    "rliable (Agarwal et al. 2021): per run, its success ratio (or mean return) on a "
    "terrain; IQM = mean of the middle 50% of runs; probability of improvement "
    "P(A > B) = P(X > Y) + P(X = Y)/2 over runs X of A and Y of B, averaged over terrains; "
    "performance profile = fraction of runs above each success ratio, averaged over "
    "terrains; 95% percentile intervals of 2000 stratified bootstrap resamples (runs "
    "resampled within each terrain), fixed RNG seed; 'all' stratifies over the terrains"
)


@dataclass(frozen=True)
class Estimate:
    """A point estimate and its interval (None where there are no scores)."""

    value: float | None
    low: float | None
    high: float | None


def iqm(scores: FArray) -> float:
    """Interquartile mean of the scores (any shape: all of them pooled)."""
    return float(_iqm_rows(np.asarray(scores, dtype=np.float64).reshape(1, -1))[0])


def _iqm_rows(x: FArray) -> FArray:
    """IQM of each row of a (reps, n) matrix."""
    n = x.shape[1]
    cut = n // 4
    return np.asarray(np.sort(x, axis=1)[:, cut:n - cut].mean(axis=1), dtype=np.float64)


@functools.lru_cache(maxsize=32)
def _draws(sizes: tuple[int, ...], seed: int, reps: int) -> tuple[IArray, ...]:
    """Per stratum of ``sizes`` runs, ``reps`` resamples of its run indices (reps, n_s),
    all from one generator seeded ``seed``. They depend on the sizes alone, so one draw
    serves every row and pair of a comparison with the same run counts (read-only)."""
    rng = np.random.default_rng(seed)
    out = tuple(rng.integers(0, n, size=(reps, n)) for n in sizes)
    for a in out:
        a.flags.writeable = False
    return out


@functools.lru_cache(maxsize=32)
def _counts(sizes: tuple[int, ...], seed: int, reps: int) -> tuple[FArray, ...]:
    """:func:`_draws` as counts: how often each run was drawn per resample (reps, n_s)."""
    out = []
    for idx, n in zip(_draws(sizes, seed, reps), sizes, strict=True):
        flat = (idx + n * np.arange(reps)[:, None]).ravel()
        c = np.bincount(flat, minlength=reps * n).reshape(reps, n).astype(np.float64)
        c.flags.writeable = False
        out.append(c)
    return tuple(out)


def _resample(strata: Strata, seed: int, reps: int) -> list[FArray]:
    """Per stratum, ``reps`` resamples of its runs (reps, n_s)."""
    draws = _draws(tuple(s.size for s in strata), seed, reps)
    return [s[i] for s, i in zip(strata, draws, strict=True)]


def _interval(samples: FArray) -> tuple[float | None, float | None]:
    ok = samples[np.isfinite(samples)]
    if ok.size == 0:
        return None, None
    a = (1.0 - CONFIDENCE) / 2 * 100
    lo, hi = np.percentile(ok, [a, 100 - a])
    return float(lo), float(hi)


def _estimate(point: float, strata: Strata, stat: Callable[[list[FArray]], FArray],
              seed: int, reps: int) -> Estimate:
    boot = stat(_resample(strata, seed, reps))
    lo, hi = _interval(boot)
    return Estimate(point, lo, hi)


def _clean(strata: Strata) -> list[FArray]:
    out = [np.asarray(s, dtype=np.float64).ravel() for s in strata]
    return [s[np.isfinite(s)] for s in out if np.isfinite(s).any()]


def iqm_estimate(strata: Strata, seed: int = 0, reps: int = BOOTSTRAP_REPS) -> Estimate:
    """IQM of all scores with its stratified bootstrap interval."""
    st = _clean(strata)
    if not st:
        return Estimate(None, None, None)
    return _estimate(iqm(np.concatenate(st)), st,
                     lambda rs: _iqm_rows(np.concatenate(rs, axis=1)), seed, reps)


def _wins(x: FArray, y: FArray) -> FArray:
    """(n, m): 1 where run x_i beats y_j, 1/2 where they tie, else 0."""
    return np.asarray((x[:, None] > y[None, :]) + 0.5 * (x[:, None] == y[None, :]),
                      dtype=np.float64)


def probability_of_improvement(a: Strata, b: Strata, seed: int = 0,
                               reps: int = BOOTSTRAP_REPS) -> Estimate:
    """P(A > B), averaged over the strata both have; runs of A and of B resampled
    independently within each stratum. ``a[i]`` and ``b[i]`` are the same stratum."""
    pairs = [(np.asarray(x, dtype=np.float64), np.asarray(y, dtype=np.float64))
             for x, y in zip(a, b, strict=True)]
    pairs = [(x[np.isfinite(x)], y[np.isfinite(y)]) for x, y in pairs]
    pairs = [(x, y) for x, y in pairs if x.size and y.size]
    if not pairs:
        return Estimate(None, None, None)
    point = float(np.mean([_wins(x, y).mean() for x, y in pairs]))
    counts = _counts(tuple(n for x, y in pairs for n in (x.size, y.size)), seed, reps)
    boot = np.zeros(reps)
    for k, (x, y) in enumerate(pairs):
        # A resample's P(X > Y) is cx^T W cy / (n m) with cx, cy the draw counts: one
        # product per stratum instead of reps x n x m comparisons. einsum, not BLAS: a
        # threaded BLAS on these small matrices is 50x slower on a busy machine.
        cx, cy = counts[2 * k], counts[2 * k + 1]
        boot += (np.einsum("rn,nm->rm", cx, _wins(x, y)) * cy).sum(axis=1) / (x.size * y.size)
    lo, hi = _interval(boot / len(pairs))
    return Estimate(point, lo, hi)


def _profile_rows(strata: list[FArray], counts: Sequence[FArray], taus: FArray) -> FArray:
    """(reps, taus): per resample, the mean over strata of the fraction of runs above tau
    (draw counts times the runs' above-tau indicators)."""
    return np.asarray(np.mean(
        [np.einsum("rn,nt->rt", c, (s[:, None] > taus).astype(np.float64)) / s.size
         for s, c in zip(strata, counts, strict=True)],
        axis=0), dtype=np.float64)


@dataclass(frozen=True)
class Profile:
    taus: list[float]
    fraction: list[float]
    low: list[float]
    high: list[float]


def performance_profile(strata: Strata, taus: Sequence[float] = PROFILE_TAUS, seed: int = 0,
                        reps: int = BOOTSTRAP_REPS) -> Profile | None:
    """Fraction of runs scoring above each tau (mean over strata), with intervals."""
    st = _clean(strata)
    if not st:
        return None
    t = np.asarray(taus, dtype=np.float64)
    point = np.mean([(s[:, None] > t).mean(axis=0) for s in st], axis=0)
    boot = _profile_rows(st, _counts(tuple(s.size for s in st), seed, reps), t)
    a = (1.0 - CONFIDENCE) / 2 * 100
    lo, hi = np.percentile(boot, [a, 100 - a], axis=0)
    return Profile([float(v) for v in t], [float(v) for v in point],
                   [float(v) for v in lo], [float(v) for v in hi])
