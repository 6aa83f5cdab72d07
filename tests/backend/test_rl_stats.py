"""The rliable-style aggregates against values worked by hand and a direct implementation;
intervals resample whole runs (a run's terrains together)."""

from __future__ import annotations

import numpy as np
import pytest

from backend.services import rl_stats
from backend.services.rl_stats import iqm, iqm_estimate, performance_profile


def test_iqm_by_hand() -> None:
    assert iqm(np.arange(1.0, 9.0)) == 4.5  # 8 scores: 2 cut each side, mean of 3, 4, 5, 6
    assert iqm(np.array([0.0, 0.0, 1.0, 100.0])) == 0.5  # the outlier is cut
    assert iqm(np.array([0.7])) == 0.7
    assert iqm(np.array([0.2, 0.4, 0.9])) == pytest.approx(0.5)  # n < 4: nothing cut


def test_iqm_matches_the_scipy_definition() -> None:
    stats = pytest.importorskip("scipy.stats")
    rng = np.random.default_rng(4)
    for n in (1, 2, 5, 10, 17):
        x = rng.integers(0, 11, n) / 10  # success ratios with ties
        assert iqm(x) == pytest.approx(stats.trim_mean(x, 0.25))


def test_performance_profile_by_hand() -> None:
    p = performance_profile([[0.1], [0.5], [0.9]], taus=(0.0, 0.5, 1.0))
    assert p is not None
    assert p.fraction == pytest.approx([1.0, 1 / 3, 0.0])  # "above": 0.5 is not above 0.5
    # Two runs on two terrains: the fraction of the four run-terrain scores.
    p = performance_profile([[1.0, 0.0], [0.0, 0.0]], taus=(0.5,))
    assert p is not None and p.fraction == [0.25] and p.runs == 2
    assert p.low is not None and p.high is not None
    assert all(lo <= f <= hi for lo, f, hi in zip(p.low, p.fraction, p.high, strict=True))
    assert performance_profile(np.zeros((0, 2))) is None
    one = performance_profile([[0.3, 0.9]])
    assert one is not None and one.low is None and not one.reliable  # one run: no interval


def _direct_run_bootstrap_iqm(m: np.ndarray, seed: int, reps: int) -> tuple[float, float]:
    """One resample at a time: runs drawn with replacement, all their terrains with them."""
    rng = np.random.default_rng(seed)
    idx = rng.integers(0, m.shape[0], size=(reps, m.shape[0]))
    values = []
    for r in range(reps):
        pooled = np.sort(m[idx[r]].ravel())
        cut = pooled.size // 4
        values.append(pooled[cut:pooled.size - cut].mean())
    lo, hi = np.percentile(values, [2.5, 97.5])
    return float(lo), float(hi)


def test_whole_runs_are_resampled() -> None:
    m = np.array([[0.2, 0.1], [0.9, 0.8], [1.0, 0.9], [0.95, 0.9], [0.4, 0.3]])
    e = iqm_estimate(m, seed=3, reps=500)
    assert e.value == iqm(m) and e.runs == 5 and not e.reliable  # runs, not run-terrains
    assert (e.low, e.high) == pytest.approx(_direct_run_bootstrap_iqm(m, 3, 500))
    assert e.low is not None and e.high is not None and e.low <= e.value <= e.high
    flat = iqm_estimate(np.full((6, 3), 0.8))
    assert (flat.value, flat.low, flat.high) == pytest.approx((0.8, 0.8, 0.8))
    assert iqm_estimate(m, seed=3, reps=500) == e  # fixed by the seed
    assert rl_stats.iqm_estimate([[np.nan]]).value is None
    one = iqm_estimate([[0.5, 0.7]])
    assert one.value == pytest.approx(0.6) and one.low is None and one.runs == 1
    assert iqm_estimate(np.tile(m, (2, 1))).reliable  # 10 runs


def test_correlated_terrains_give_the_wider_interval_of_whole_runs() -> None:
    """The issue's case: three terrains of one policy, strongly correlated. Resampling
    terrains apart (the old stratified bootstrap) gives a narrower interval than resampling
    whole runs; this is the whole-run one."""
    rng = np.random.default_rng(0)
    run = rng.normal(size=(6, 1))
    m = 0.5 + 0.2 * (0.95 * run + 0.3 * rng.normal(size=(6, 3)))
    e = iqm_estimate(m, seed=1)
    apart = []
    r2 = np.random.default_rng(1)
    for _ in range(2000):
        cols = [m[r2.integers(0, 6, 6), k] for k in range(3)]
        apart.append(iqm(np.concatenate(cols)))
    lo, hi = np.percentile(apart, [2.5, 97.5])
    assert e.low is not None and e.high is not None
    assert e.high - e.low > 1.2 * (hi - lo)


def test_profile_bootstrap_matches_direct_resamples() -> None:
    m = np.array([[0.2, 0.1], [0.9, 0.95], [1.0, 0.3], [0.9, 1.0], [0.4, 0.4]])
    taus = np.array([0.0, 0.5, 0.95])
    reps = 300
    idx = np.random.default_rng(7).integers(0, 5, size=(reps, 5))
    frac = np.array([(m[i][:, :, None] > taus).mean(axis=(0, 1)) for i in idx])
    prof = performance_profile(m, taus=tuple(taus), seed=7, reps=reps)
    assert prof is not None and prof.low is not None and prof.high is not None
    assert prof.low == pytest.approx(list(np.percentile(frac, 2.5, axis=0)))
    assert prof.high == pytest.approx(list(np.percentile(frac, 97.5, axis=0)))
