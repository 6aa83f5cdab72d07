"""The rliable-style aggregates against values worked by hand and a direct implementation."""

from __future__ import annotations

import numpy as np
import pytest

from backend.services import rl_stats
from backend.services.rl_stats import (
    iqm,
    iqm_estimate,
    performance_profile,
    probability_of_improvement,
)


def test_iqm_by_hand() -> None:
    assert iqm(np.arange(1.0, 9.0)) == 4.5  # 8 scores: 2 cut each side, mean of 3, 4, 5, 6
    assert iqm(np.array([0.0, 0.0, 1.0, 100.0])) == 0.5  # the outlier is cut
    assert iqm(np.array([0.7])) == 0.7
    assert iqm(np.array([0.2, 0.4, 0.9])) == pytest.approx(0.5)  # n < 4: nothing cut


def test_iqm_and_improvement_match_the_scipy_definitions() -> None:
    """rliable's IQM is trim_mean(x, 0.25); its P(X > Y) is Mann-Whitney U / (n m)."""
    stats = pytest.importorskip("scipy.stats")
    rng = np.random.default_rng(4)
    for n in (1, 2, 5, 10, 17):
        x = rng.integers(0, 11, n) / 10  # success ratios with ties
        y = rng.integers(0, 11, n + 3) / 10
        assert iqm(x) == pytest.approx(stats.trim_mean(x, 0.25))
        u = stats.mannwhitneyu(x, y).statistic / (x.size * y.size)
        assert probability_of_improvement([x], [y]).value == pytest.approx(u)


def test_probability_of_improvement_by_hand() -> None:
    # 1 vs 2 (twice): 0; 2 vs 2 (twice): ties, 1/2 each; 3 vs 2 (twice): 1 -> 3 / 6.
    assert probability_of_improvement([np.array([1.0, 2, 3])],
                                      [np.array([2.0, 2])]).value == 0.5
    # Terrain 1: (2 + 1 + 0.5) / 4; terrain 2: 1; averaged over terrains.
    e = probability_of_improvement([np.array([0.9, 0.8]), np.array([1.0])],
                                   [np.array([0.5, 0.8]), np.array([0.0])])
    assert e.value == pytest.approx((0.875 + 1.0) / 2)
    sure = probability_of_improvement([np.array([0.9, 1.0])], [np.array([0.1, 0.2, 0.3])])
    assert (sure.value, sure.low, sure.high) == (1.0, 1.0, 1.0)
    assert probability_of_improvement([np.array([])], [np.array([1.0])]).value is None


def test_performance_profile_by_hand() -> None:
    p = performance_profile([np.array([0.1, 0.5, 0.9])], taus=(0.0, 0.5, 1.0))
    assert p is not None
    assert p.fraction == pytest.approx([1.0, 1 / 3, 0.0])  # "above": 0.5 is not above 0.5
    # Two terrains: the mean of their fractions, not the pooled fraction.
    p = performance_profile([np.array([1.0]), np.array([0.0, 0.0, 0.0])], taus=(0.5,))
    assert p is not None and p.fraction == [0.5]
    assert all(lo <= f <= hi for lo, f, hi in zip(p.low, p.fraction, p.high, strict=True))
    assert performance_profile([np.array([])]) is None


def _direct_stratified_iqm(strata: list[np.ndarray], seed: int, reps: int
                           ) -> tuple[float, float]:
    """One resample at a time: each terrain's runs drawn with replacement, then the IQM."""
    rng = np.random.default_rng(seed)
    draws = [s[rng.integers(0, s.size, size=(reps, s.size))] for s in strata]
    values = []
    for r in range(reps):
        pooled = np.sort(np.concatenate([d[r] for d in draws]))
        cut = pooled.size // 4
        values.append(pooled[cut:pooled.size - cut].mean())
    lo, hi = np.percentile(values, [2.5, 97.5])
    return float(lo), float(hi)


def test_stratified_bootstrap_matches_a_direct_loop() -> None:
    strata = [np.array([0.2, 0.9, 1.0, 0.95, 0.4]), np.array([0.1, 0.0, 0.3])]
    e = iqm_estimate(strata, seed=3, reps=500)
    assert e.value == iqm(np.concatenate(strata))
    assert (e.low, e.high) == pytest.approx(_direct_stratified_iqm(strata, 3, 500))
    assert e.low is not None and e.high is not None and e.low <= e.value <= e.high
    # Identical runs: no spread to resample.
    flat = iqm_estimate([np.full(6, 0.8)])
    assert (flat.value, flat.low, flat.high) == pytest.approx((0.8, 0.8, 0.8))
    # The interval is fixed by the seed.
    assert iqm_estimate(strata, seed=3, reps=500) == e
    assert rl_stats.iqm_estimate([np.array([np.nan])]).value is None


def test_improvement_interval_covers_and_narrows_with_more_runs() -> None:
    rng = np.random.default_rng(0)
    widths = []
    for n in (5, 40):
        a, b = rng.normal(0.6, 0.2, n), rng.normal(0.5, 0.2, n)
        e = probability_of_improvement([a], [b], seed=1)
        assert e.low is not None and e.high is not None and e.value is not None
        assert 0.0 <= e.low <= e.value <= e.high <= 1.0
        widths.append(e.high - e.low)
    assert widths[1] < widths[0]


def test_improvement_and_profile_bootstraps_match_direct_comparisons() -> None:
    """The draw-count matmuls give exactly what comparing every resampled pair gives."""
    x, y = np.array([0.2, 0.9, 1.0, 0.9, 0.4]), np.array([0.1, 0.9, 0.3, 1.0])
    reps = 300
    rng = np.random.default_rng(5)
    xs = x[rng.integers(0, x.size, size=(reps, x.size))]
    ys = y[rng.integers(0, y.size, size=(reps, y.size))]
    a, b = xs[:, :, None], ys[:, None, :]
    direct = (a > b).mean(axis=(1, 2)) + 0.5 * (a == b).mean(axis=(1, 2))
    e = probability_of_improvement([x], [y], seed=5, reps=reps)
    assert (e.low, e.high) == pytest.approx(tuple(np.percentile(direct, [2.5, 97.5])))

    taus = np.array([0.0, 0.5, 0.95])
    rng = np.random.default_rng(7)
    draws = [s[rng.integers(0, s.size, size=(reps, s.size))] for s in (x, y)]
    frac = np.mean([(d[:, :, None] > taus).mean(axis=1) for d in draws], axis=0)
    prof = performance_profile([x, y], taus=tuple(taus), seed=7, reps=reps)
    assert prof is not None
    assert prof.low == pytest.approx(list(np.percentile(frac, 2.5, axis=0)))
    assert prof.high == pytest.approx(list(np.percentile(frac, 97.5, axis=0)))
