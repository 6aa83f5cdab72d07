"""Exact rank tests and the intervals and sample sizes that go with them (numpy and scipy).

- :func:`rank_sum_p`: the Mann-Whitney (Wilcoxon rank-sum) test by its exact permutation
  distribution, ties by midranks (the distribution of the rank sum given the tie pattern,
  Streitberg and Roehmel 1986's shift algorithm), Monte Carlo beyond ``EXACT_MAX`` runs.
- :func:`signed_rank_p`: the Wilcoxon signed-rank test for paired differences, exact in the
  same way (zero differences dropped, Wilcoxon's convention).
- :func:`improvement_interval`: Newcombe's (2006, part 2) method 5 interval for
  P(X > Y) + P(X = Y)/2, a score interval that keeps its coverage at a few runs per side.
- :func:`wilson`: Wilson's score interval for a proportion (paired findings).
- :func:`holm`: Holm's (1979) step-down adjusted p-values.
- :func:`runs_needed_unpaired` / :func:`runs_needed_paired`: Noether's (1987) sample sizes.

Both tests' p-values are exact (or Monte Carlo with the +1 correction), so their rate of
false positives is at most the level at every number of runs.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Final

import numpy as np
import numpy.typing as npt
from scipy import optimize, special
from scipy import stats as sps

FArray = npt.NDArray[np.float64]

EXACT_MAX: Final = 100
"""Runs (both sides together) up to which the permutation distribution is enumerated."""
MONTE_CARLO_REPS: Final = 20000
"""Random relabellings beyond ``EXACT_MAX`` (p = (1 + hits) / (1 + reps): still valid)."""
POWER: Final = 0.8
"""The power ``runs_needed`` aims at."""


def _doubled_ranks(z: FArray) -> npt.NDArray[np.int64]:
    """Midranks times two: integers, so sums index an array exactly."""
    return np.asarray(np.rint(2 * sps.rankdata(z)), dtype=np.int64)


def rank_sum_p(x: FArray, y: FArray, seed: int = 0) -> tuple[float, float]:
    """One-sided p-values (x tends higher, x tends lower) of the Mann-Whitney test: the
    chance that a random split of the pooled scores into sides of ``len(x)`` and ``len(y)``
    gives x a rank sum at least (at most) as large as observed."""
    x, y = np.asarray(x, dtype=np.float64), np.asarray(y, dtype=np.float64)
    n, m = x.size, y.size
    if n == 0 or m == 0:
        return 1.0, 1.0
    r = _doubled_ranks(np.concatenate([x, y]))
    observed = int(r[:n].sum())
    if n + m > EXACT_MAX:
        rng = np.random.default_rng(seed)
        sums = r[rng.random((MONTE_CARLO_REPS, n + m)).argsort(axis=1)[:, :n]].sum(axis=1)
        return (float((1 + (sums >= observed).sum()) / (1 + MONTE_CARLO_REPS)),
                float((1 + (sums <= observed).sum()) / (1 + MONTE_CARLO_REPS)))
    # count[k, s]: subsets of k of the items seen so far whose doubled ranks sum to s.
    total = int(r.sum())
    count = np.zeros((n + 1, total + 1))
    count[0, 0] = 1.0
    for ri in r:  # each item joins a subset of k - 1 (all k at once, from the old counts)
        count[1:, ri:] += count[:-1, :total + 1 - ri].copy()
    dist = count[n] / special.comb(n + m, n)
    return (float(min(1.0, dist[observed:].sum())), float(min(1.0, dist[:observed + 1].sum())))


def signed_rank_p(d: FArray) -> tuple[float, float]:
    """One-sided p-values (differences tend positive, tend negative) of the exact Wilcoxon
    signed-rank test: every sign pattern of the nonzero differences equally likely."""
    d = np.asarray(d, dtype=np.float64)
    d = d[d != 0]
    if d.size == 0:
        return 1.0, 1.0
    r = _doubled_ranks(np.abs(d))
    observed = int(r[d > 0].sum())
    total = int(r.sum())
    dist = np.zeros(total + 1)
    dist[0] = 1.0
    for ri in r:  # each rank joins the positive sum with probability 1/2
        shifted = np.zeros_like(dist)
        shifted[ri:] = dist[:total + 1 - ri]
        dist = 0.5 * (dist + shifted)
    return (float(min(1.0, dist[observed:].sum())), float(min(1.0, dist[:observed + 1].sum())))


def smallest_p_unpaired(n: int, m: int) -> float:
    """The smallest one-sided p-value ``n`` against ``m`` runs can give (no ties)."""
    return 1.0 if n == 0 or m == 0 else float(1.0 / special.comb(n + m, n))


def smallest_p_paired(n: int) -> float:
    return 1.0 if n == 0 else 0.5 ** n


def _newcombe_variance(t: float, m: int, n: int) -> float:
    """Hanley and McNeil's variance of the estimate at true value ``t`` (Newcombe's
    method 5, with N* = (m + n)/2 - 1)."""
    k = (m + n) / 2 - 2
    return t * (1 - t) / (m * n) * (1 + k * (1 - t) / (2 - t) + k * t / (1 + t))


def improvement_interval(theta: float, m: int, n: int, confidence: float = 0.95
                         ) -> tuple[float, float]:
    """Newcombe's method 5: the values t with |theta - t| <= z sqrt(V(t)), V as above."""
    z = float(sps.norm.ppf(0.5 + confidence / 2))
    eps = 1e-12

    def below(t: float) -> float:
        return (theta - t) / math.sqrt(_newcombe_variance(t, m, n)) - z

    def above(t: float) -> float:
        return (t - theta) / math.sqrt(_newcombe_variance(t, m, n)) - z

    lo = 0.0 if theta <= eps or below(eps) <= 0 else float(
        optimize.brentq(below, eps, theta - eps / 2))
    hi = 1.0 if theta >= 1 - eps or above(1 - eps) <= 0 else float(
        optimize.brentq(above, theta + eps / 2, 1 - eps))
    return lo, hi


def wilson(p: float, n: int, confidence: float = 0.95) -> tuple[float, float]:
    """Wilson's score interval for a proportion ``p`` of ``n``."""
    z = float(sps.norm.ppf(0.5 + confidence / 2))
    mid = (p + z * z / (2 * n)) / (1 + z * z / n)
    half = z / (1 + z * z / n) * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n))
    return max(0.0, mid - half), min(1.0, mid + half)


def holm(p: Sequence[float]) -> list[float]:
    """Holm's adjusted p-values: reject those <= the level (family-wise error <= level)."""
    order = sorted(range(len(p)), key=lambda i: p[i])
    out = [1.0] * len(p)
    running = 0.0
    for rank, i in enumerate(order):
        running = max(running, min(1.0, (len(p) - rank) * p[i]))
        out[i] = running
    return out


def _z(level: float) -> float:
    return float(sps.norm.ppf(1 - level) + sps.norm.ppf(POWER))


def runs_needed_unpaired(theta: float, level: float) -> int | None:
    """Runs per side for a one-sided rank-sum test at ``level`` to detect P(X > Y) =
    ``theta`` with power ``POWER`` (Noether 1987, equal sides), and at least the runs whose
    smallest attainable p-value is within the level. None: no effect to detect."""
    if abs(theta - 0.5) < 1e-9:
        return None
    n = math.ceil(_z(level) ** 2 / (6 * (theta - 0.5) ** 2))
    while smallest_p_unpaired(n, n) > level:
        n += 1
    return max(n, 2)


def runs_needed_paired(theta: float, level: float) -> int | None:
    """Runs for a one-sided paired test at ``level`` to detect P(D > 0) = ``theta``
    (Noether's sign-test size, which the signed-rank test needs no more than)."""
    if abs(theta - 0.5) < 1e-9:
        return None
    n = math.ceil(_z(level) ** 2 / (4 * (theta - 0.5) ** 2))
    while smallest_p_paired(n) > level:
        n += 1
    return max(n, 2)
