"""The exact tests against brute-force enumeration and scipy, and the verdict rules by hand."""

from __future__ import annotations

import itertools
import math

import numpy as np
import pytest
from scipy import stats as sps

from hddrl.stats import exact
from hddrl.stats.verdict import StatsInputError, all_of, judge, paired, unpaired


def _brute_rank_sum(x: np.ndarray, y: np.ndarray) -> tuple[float, float]:
    """Every split of the pooled scores: P(U >= u), P(U <= u)."""
    z = np.concatenate([x, y])
    u = ((x[:, None] > y) + 0.5 * (x[:, None] == y)).sum()
    us = []
    for idx in itertools.combinations(range(z.size), x.size):
        mask = np.zeros(z.size, bool)
        mask[list(idx)] = True
        a, b = z[mask], z[~mask]
        us.append(((a[:, None] > b) + 0.5 * (a[:, None] == b)).sum())
    us_ = np.array(us)
    return float((us_ >= u - 1e-9).mean()), float((us_ <= u + 1e-9).mean())


def test_rank_sum_matches_every_split_with_ties() -> None:
    rng = np.random.default_rng(3)
    for n, m in ((1, 1), (2, 3), (3, 3), (4, 5), (5, 5), (6, 3)):
        for _ in range(3):
            x, y = rng.integers(0, 4, n) / 4, rng.integers(0, 4, m) / 4  # many ties
            assert exact.rank_sum_p(x, y) == pytest.approx(_brute_rank_sum(x, y))


def test_rank_sum_matches_scipy_exact_without_ties() -> None:
    rng = np.random.default_rng(4)
    for n, m in ((3, 3), (5, 5), (10, 10), (7, 12)):
        x, y = rng.normal(0.3, 1, n), rng.normal(0, 1, m)
        got = exact.rank_sum_p(x, y)
        want = (sps.mannwhitneyu(x, y, alternative="greater", method="exact").pvalue,
                sps.mannwhitneyu(x, y, alternative="less", method="exact").pvalue)
        assert got == pytest.approx(want, rel=1e-9)


def test_the_issues_example_three_against_three_with_eight_of_nine_wins() -> None:
    p, _ = exact.rank_sum_p(np.array([0.5, 0.8, 0.9]), np.array([0.1, 0.2, 0.6]))
    assert p == pytest.approx(0.10)  # 2 of the 20 splits do as well
    assert exact.smallest_p_unpaired(3, 3) == pytest.approx(0.05)


def test_monte_carlo_beyond_the_exact_limit_agrees_with_scipy() -> None:
    rng = np.random.default_rng(5)
    x, y = rng.normal(0.2, 1, 60), rng.normal(0, 1, 60)
    got, _ = exact.rank_sum_p(x, y)
    want = sps.mannwhitneyu(x, y, alternative="greater", method="asymptotic").pvalue
    assert got == pytest.approx(want, abs=0.01)


def test_signed_rank_matches_every_sign_pattern() -> None:
    rng = np.random.default_rng(6)
    for n in (1, 3, 6, 9):
        d = rng.integers(-3, 5, n) / 4  # zeros and tied magnitudes
        nz = d[d != 0]
        r = sps.rankdata(np.abs(nz))
        obs = r[nz > 0].sum()
        sums = [sum(ri for ri, s in zip(r, signs, strict=True) if s)
                for signs in itertools.product((0, 1), repeat=nz.size)]
        want = (np.mean([w >= obs - 1e-9 for w in sums]), np.mean([w <= obs + 1e-9
                                                                   for w in sums]))
        assert exact.signed_rank_p(d) == pytest.approx(want)


def test_holm_by_hand() -> None:
    # Sorted 0.01, 0.02, 0.04 -> 3 x 0.01, max(0.03, 2 x 0.02), max(0.04, 0.04).
    assert exact.holm([0.04, 0.01, 0.02]) == pytest.approx([0.04, 0.03, 0.04])
    assert exact.holm([0.5, 0.9]) == pytest.approx([1.0, 1.0])
    assert exact.holm([]) == []


def test_newcombe_interval_holds_its_estimate_and_narrows() -> None:
    for theta in (0.0, 0.3, 0.5, 0.9, 1.0):
        lo, hi = exact.improvement_interval(theta, 5, 5)
        assert 0.0 <= lo <= theta <= hi <= 1.0 and hi - lo > 0.1
    assert (exact.improvement_interval(0.8, 40, 40)[1] - exact.improvement_interval(0.8, 40, 40)[0]
            < exact.improvement_interval(0.8, 5, 5)[1] - exact.improvement_interval(0.8, 5, 5)[0])


def test_runs_needed_grows_as_the_effect_shrinks_and_reaches_the_level() -> None:
    sizes = [exact.runs_needed_unpaired(t, 0.025) for t in (1.0, 0.9, 0.75, 0.6)]
    assert all(s is not None for s in sizes)
    assert sizes == sorted(sizes)  # type: ignore[type-var]
    assert exact.smallest_p_unpaired(sizes[0], sizes[0]) <= 0.025  # type: ignore[arg-type]
    assert exact.runs_needed_unpaired(0.5, 0.025) is None
    assert exact.runs_needed_unpaired(0.0, 0.025) == sizes[0]  # the other way round


def _runs(values: dict[str, list[float]]) -> dict[str, dict[str, float]]:
    """run -> stratum -> score from stratum -> scores of runs r0, r1, ..."""
    out: dict[str, dict[str, float]] = {}
    for stratum, vals in values.items():
        for i, v in enumerate(vals):
            out.setdefault(f"r{i}", {})[stratum] = v
    return out


def test_runs_are_the_unit_their_strata_averaged() -> None:
    a = _runs({"1.0": [0.9, 0.8, 0.7], "0.6": [0.5, 0.6, 0.1]})  # run means 0.7, 0.7, 0.4
    b = _runs({"1.0": [0.6, 0.9, 0.2], "0.6": [0.4, 0.3, 0.2]})  # 0.5, 0.6, 0.2
    t = unpaired("x", a, b)
    assert (t.n_a, t.n_b, t.strata) == (3, 3, ("0.6", "1.0"))
    # 0.7 beats all three (twice), 0.4 beats 0.2 only: 7 of 9.
    assert t.probability_of_improvement == pytest.approx(7 / 9)
    assert not t.ci_reliable
    low = unpaired("x", a, b, lower_is_better=True)
    assert low.probability_of_improvement == pytest.approx(2 / 9)
    assert (low.p_value, low.p_other) == pytest.approx((t.p_other, t.p_value))
    with pytest.raises(StatsInputError, match=r"run r2 has no score on stratum 0\.6"):
        unpaired("x", a, {**b, "r2": {"1.0": 0.3}})


def test_verdicts_three_ways_and_holm_across_the_family() -> None:
    hi = {f"a{i}": {"s": 0.9 + i / 100} for i in range(5)}
    lo = {f"b{i}": {"s": 0.1 + i / 100} for i in range(5)}
    win, lose = unpaired("win", hi, lo), unpaired("lose", lo, hi)
    assert win.p_value == pytest.approx(1 / math.comb(10, 5))
    got = judge([win, lose])
    assert [j.verdict for j in got] == ["supported", "contradicted"]
    assert got[0].p_adjusted == pytest.approx(2 * 2 / 252)  # two-sided, then Holm x 2
    assert got[0].runs_needed is None
    # Three runs a side cannot reach 0.025 either way: left out of the family.
    few = unpaired("few", {k: hi[k] for k in list(hi)[:3]}, {k: lo[k] for k in list(lo)[:3]})
    j = judge([few])[0]
    assert (j.verdict, j.p_adjusted) == ("inconclusive", None)
    assert j.runs_needed is not None and j.runs_needed > 3
    # Many findings at once: Holm makes 5 against 5 with 23 of 25 wins inconclusive.
    near = {f"a{i}": {"s": v} for i, v in enumerate([0.9, 0.8, 0.7, 0.37, 0.6])}
    mid = {f"b{i}": {"s": v} for i, v in enumerate([0.5, 0.4, 0.3, 0.2, 0.36])}
    t = unpaired("near", near, mid)
    assert t.probability_of_improvement == pytest.approx(23 / 25)
    assert judge([t])[0].verdict == "supported"
    null = unpaired("null", hi, hi)
    assert judge([t, null, null, null])[0].verdict == "inconclusive"
    with pytest.raises(StatsInputError, match="level"):
        judge([t], level=1.5)


def test_all_of_needs_every_part() -> None:
    hi = {f"a{i}": {"s": 0.9 + i / 100} for i in range(6)}
    lo = {f"b{i}": {"s": 0.1 + i / 100} for i in range(6)}
    mixed = {f"c{i}": {"s": v} for i, v in enumerate([0.95, 0.2, 0.92, 0.3, 0.97, 0.1])}
    both = all_of("best", [unpaired("vs lo", hi, lo), unpaired("vs mixed", hi, mixed)])
    assert both.p_value == max(p.p_value for p in both.parts)
    assert judge([both])[0].verdict == "inconclusive"
    clear = all_of("best", [unpaired("vs lo", hi, lo), unpaired("vs lo", hi, lo)])
    assert judge([clear])[0].verdict == "supported"
    beaten = all_of("best", [unpaired("vs lo", hi, lo), unpaired("vs hi", lo, hi)])
    assert judge([beaten])[0].verdict == "contradicted"


def test_paired_drop() -> None:
    flat = {i: 0.9 for i in range(6)}
    bumpy = {i: 0.9 - 0.1 * (i + 1) for i in range(6)}
    t = paired("drop", flat, bumpy)
    assert (t.n_a, t.probability_of_improvement, t.p_value) == (6, 1.0, pytest.approx(1 / 64))
    assert judge([t])[0].verdict == "supported"
    same = paired("none", flat, {**flat, 9: 0.1})  # run 9 lacks a flat score: not counted
    assert (same.n_a, same.p_value) == (6, 1.0)


def test_p_adjusted_is_two_sided_then_holm() -> None:
    # Two comparisons, both with a clear effect: the smaller one-sided p is doubled for the
    # two directions and doubled again by Holm's first step (4 x); the other is doubled and
    # then held at least as large as the first (step-down).
    a = {f"a{i}": {"s": 10.0 + i} for i in range(5)}
    b = {f"b{i}": {"s": float(i)} for i in range(5)}
    c = {f"c{i}": {"s": 3.0 + i} for i in range(5)}
    first, second = judge([unpaired("x", a, b), unpaired("y", a, c)])
    assert first.test.p_value == pytest.approx(1 / math.comb(10, 5))
    assert first.p_adjusted == pytest.approx(4 * first.test.p_value)
    assert second.p_adjusted == pytest.approx(max(first.p_adjusted, 2 * second.test.p_value))
