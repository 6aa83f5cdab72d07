"""The comparison of architectures in one task: the paper's table layout and seed-averaged curves.

Table cells pool every episode of every seed's latest evaluation, as the paper did (spec
section 9: mean and population std over pooled episodes, power over successful episodes
only). Beside them: each seed's own value summarised across seeds (mean, sample std),
and 95% percentile bootstrap intervals of the pooled values, resampling whole seeds
(a seed is the unit that varies most in RL), or episodes when there is a single seed.
"""

from __future__ import annotations

import logging
import threading
from collections import OrderedDict
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any, Final

import numpy as np
import numpy.typing as npt
import sqlalchemy as sa
from sqlalchemy.orm import Session

from backend.db import Database
from backend.models import Evaluation, JobState, Run, Variant
from backend.schemas import (
    CompareResponse,
    CompareRow,
    Curve,
    Interval,
    SeedSpread,
    TerrainStats,
)
from backend.services import reference
from backend.services.metrics import KeyCache
from worker.agents.architectures import ARCH_CODES, ARCH_LABELS

log = logging.getLogger(__name__)

BOOTSTRAP_SAMPLES: Final = 2000
CI_METHOD: Final = (
    "95% percentile bootstrap of the pooled value, 2000 resamples of whole seeds "
    "(of episodes when a row has one seed), fixed RNG seed"
)
DEFAULT_CURVE_KEYS: Final = ("episode/return", "episode/success_ratio")
FArray = npt.NDArray[np.float64]


@dataclass(frozen=True)
class SeedCell:
    """One seed's episodes on one terrain."""

    ret: FArray
    success: npt.NDArray[np.bool_]
    power: FArray
    """NaN where unknown."""
    length: FArray


def _mean(a: FArray) -> float | None:
    return float(a.mean()) if a.size else None


def _std(a: FArray, ddof: int = 0) -> float | None:
    return float(a.std(ddof=ddof)) if a.size > ddof else None


def pooled_cell(seeds: Sequence[SeedCell], rng: np.random.Generator) -> TerrainStats:
    ret = np.concatenate([c.ret for c in seeds])
    succ = np.concatenate([c.success for c in seeds])
    power = np.concatenate([c.power for c in seeds])
    length = np.concatenate([c.length for c in seeds])
    p_ok = power[succ & np.isfinite(power)]
    per_seed: dict[str, list[float]] = {"return_mean": [], "success_ratio": [],
                                        "power_success_mean": [], "length_mean": []}
    for c in seeds:
        per_seed["return_mean"].append(float(c.ret.mean()))
        per_seed["success_ratio"].append(float(c.success.mean()))
        per_seed["length_mean"].append(float(c.length.mean()))
        ok = c.power[c.success & np.isfinite(c.power)]
        if ok.size:
            per_seed["power_success_mean"].append(float(ok.mean()))
    spread = {k: SeedSpread(mean=_mean(np.asarray(v)), std=_std(np.asarray(v), ddof=1), n=len(v))
              for k, v in per_seed.items()}
    return TerrainStats(
        episodes=int(ret.size), return_mean=_mean(ret), return_std=_std(ret),
        success_ratio=_mean(succ.astype(np.float64)), power_success_mean=_mean(p_ok),
        power_success_std=_std(p_ok), length_mean=_mean(length), per_seed=spread,
        ci95=bootstrap(seeds, rng),
    )


def bootstrap(seeds: Sequence[SeedCell], rng: np.random.Generator) -> dict[str, Interval]:
    """Intervals of pooled return mean, success ratio and power over successes."""
    if len(seeds) > 1:
        ok = [c.power[c.success & np.isfinite(c.power)] for c in seeds]
        n = np.array([c.ret.size for c in seeds], dtype=np.float64)
        s_ret = np.array([c.ret.sum() for c in seeds])
        s_succ = np.array([c.success.sum() for c in seeds], dtype=np.float64)
        s_pow = np.array([o.sum() for o in ok])
        n_pow = np.array([o.size for o in ok], dtype=np.float64)
    else:  # one seed: the episodes are the units
        c = seeds[0]
        mask = c.success & np.isfinite(c.power)
        n = np.ones(c.ret.size)
        s_ret, s_succ = c.ret, c.success.astype(np.float64)
        s_pow, n_pow = np.where(mask, c.power, 0.0), mask.astype(np.float64)
    k = n.size
    # Pooled statistics are ratios of per-unit sums, so a resample is a weight vector.
    w = rng.multinomial(k, np.full(k, 1.0 / k), size=BOOTSTRAP_SAMPLES).astype(np.float64)
    with np.errstate(invalid="ignore", divide="ignore"):
        samples = {
            "return_mean": (w @ s_ret) / (w @ n),
            "success_ratio": (w @ s_succ) / (w @ n),
            "power_success_mean": (w @ s_pow) / (w @ n_pow),
        }
    out = {}
    for key, vals in samples.items():
        vals = vals[np.isfinite(vals)]
        if vals.size == 0:
            out[key] = Interval(low=None, high=None)
        else:
            lo, hi = np.percentile(vals, [2.5, 97.5])
            out[key] = Interval(low=float(lo), high=float(hi))
    return out


class CompareCache:
    """Derived data, keyed so that it can never be stale.

    Table cells per (task, latest evaluation of each run): evaluations change rarely.
    Curve buckets per (run, metric, span, grid) and the run's ``metrics_version``: while
    runs train, only the ones that received points are read again.
    """

    def __init__(self, size: int = 32) -> None:
        self._data: OrderedDict[tuple[Any, ...], dict[tuple[str, str], dict[str, TerrainStats]]]
        self._data = OrderedDict()
        self._size = size
        self._buckets: OrderedDict[tuple[int, int, int, int], tuple[int, FArray]] = OrderedDict()
        self._max_buckets = 100_000
        self._lock = threading.Lock()

    def __len__(self) -> int:
        """Number of cached comparison tables."""
        with self._lock:
            return len(self._data)

    def get(self, key: tuple[Any, ...]) -> dict[tuple[str, str], dict[str, TerrainStats]] | None:
        with self._lock:
            hit = self._data.get(key)
            if hit is not None:
                self._data.move_to_end(key)
            return hit

    def put(self, key: tuple[Any, ...],
            value: dict[tuple[str, str], dict[str, TerrainStats]]) -> None:
        with self._lock:
            self._data[key] = value
            while len(self._data) > self._size:
                self._data.popitem(last=False)

    def buckets(self, key: tuple[int, int, int, int], version: int) -> FArray | None:
        """A run's bucket means for (run, metric, span, grid), if its metrics are unchanged."""
        with self._lock:
            hit = self._buckets.get(key)
        return hit[1] if hit is not None and hit[0] == version else None

    def put_buckets(self, key: tuple[int, int, int, int], version: int, value: FArray) -> None:
        with self._lock:
            self._buckets[key] = (version, value)
            while len(self._buckets) > self._max_buckets:
                self._buckets.popitem(last=False)


def compare(
    db: Database, keys: KeyCache, cache: CompareCache, task: int,
    curve_keys: Sequence[str] = DEFAULT_CURVE_KEYS, grid_points: int = 100,
) -> CompareResponse:
    ref_rows = reference.for_task(task)
    with db.read() as s:
        runs = s.execute(sa.select(Run.id, Run.arch, Run.variant, Run.seed, Run.steps_done,
                                   Run.metrics_version)
                         .where(Run.task == task).order_by(Run.id)).all()
        latest = dict(s.execute(
            sa.select(Evaluation.run_id, sa.func.max(Evaluation.id))
            .join(Run, Run.id == Evaluation.run_id)
            .where(Run.task == task, Evaluation.status == JobState.SUCCEEDED)
            .group_by(Evaluation.run_id)).all())
        cache_key = (task, tuple(sorted(latest.items())))
        tables = cache.get(cache_key)
        if tables is None:
            tables = _tables(s, runs, latest)
            cache.put(cache_key, tables)
        curves = {k: _curves(s, keys, cache, runs, k, grid_points) for k in curve_keys}
    groups: dict[tuple[str, str], list[Any]] = {}
    for r in runs:
        groups.setdefault((r.arch, r.variant.value), []).append(r)
    for ref in ref_rows:
        groups.setdefault((ref["arch"], ref["variant"]), [])
    order = {a: i for i, a in enumerate(ARCH_CODES)}
    rows = []
    for (arch, variant), members in sorted(
        groups.items(), key=lambda g: (g[0][1] != Variant.SCRATCH.value, order.get(g[0][0], 99))
    ):
        evaluated = [r for r in members if r.id in latest]
        paper = reference.row(task, arch, variant)
        rows.append(CompareRow(
            arch=arch, variant=Variant(variant), label=_label(arch, variant),
            seeds=sorted({r.seed for r in evaluated}), runs=[r.id for r in evaluated],
            terrains=tables.get((arch, variant), {}),
            paper=paper["terrains"] if paper else None,
            paper_label=paper["label"] if paper else None,
        ))
    return CompareResponse(task=task, rows=rows, curves=curves, ci_method=CI_METHOD,
                           reference_source=str(reference.reference()["source"]))


def _label(arch: str, variant: str) -> str:
    base = ARCH_LABELS.get(arch, arch)
    return f"{base}_TL" if variant == Variant.TRANSFER.value else base


def _tables(
    s: Session, runs: Sequence[Any], latest: dict[int, int],
) -> dict[tuple[str, str], dict[str, TerrainStats]]:
    if not latest:
        return {}
    run_of_eval = {ev: run_id for run_id, ev in latest.items()}
    meta = {r.id: r for r in runs}
    ids = ", ".join(str(int(e)) for e in run_of_eval)
    # The DB-API cursor and column arrays: tens of thousands of episodes per task.
    cursor = s.connection().connection.cursor()
    try:
        cursor.execute(
            'SELECT evaluation_id, smoothness, "return", success, power, length '
            f"FROM evaluation_episodes WHERE evaluation_id IN ({ids})")
        rows = cursor.fetchall()
    finally:
        cursor.close()
    if not rows:
        return {}
    ev_col, smooth_col, ret, succ, power, length = zip(*rows, strict=True)
    run_ids = np.array([run_of_eval[e] for e in ev_col])
    smooth = np.array(smooth_col)
    ret_a = np.array(ret, dtype=np.float64)
    succ_a = np.array(succ, dtype=bool)
    power_a = np.array(power, dtype=np.float64)  # None (unknown) becomes NaN
    length_a = np.array(length, dtype=np.float64)
    # Sort once by (run, terrain); each run's episodes on a terrain are then one slice.
    keys, smooth_code = np.unique(smooth, return_inverse=True)
    order = np.lexsort((smooth_code, run_ids))
    run_s, code_s = run_ids[order], smooth_code[order]
    cuts = np.flatnonzero((np.diff(run_s) != 0) | (np.diff(code_s) != 0)) + 1
    starts, ends = np.r_[0, cuts], np.r_[cuts, run_s.size]
    cells: dict[tuple[str, str], dict[str, list[SeedCell]]] = {}
    for a, b in zip(starts.tolist(), ends.tolist(), strict=True):
        run = meta[int(run_s[a])]
        idx = order[a:b]
        cells.setdefault((run.arch, run.variant.value), {}).setdefault(
            str(keys[code_s[a]]), []).append(
            SeedCell(ret_a[idx], succ_a[idx], power_a[idx], length_a[idx]))
    rng = np.random.default_rng(0)
    return {group: {k: pooled_cell(terrains[k], rng)
                    for k in sorted(terrains, key=float, reverse=True)}
            for group, terrains in cells.items()}


def nice_span(max_step: int) -> int:
    """The grid's extent: 1000 x 2^k >= the furthest step, so it moves rarely as runs train."""
    span = 1000
    while span < max_step:
        span *= 2
    return span


def _curves(
    s: Session, keys: KeyCache, cache: CompareCache, runs: Sequence[Any], name: str, g: int,
) -> list[Curve]:
    """Mean and std across seeds on a common step grid (bucket means per run)."""
    key_id = keys.lookup(s, [name]).get(name)
    top = max((r.steps_done for r in runs), default=0)
    if key_id is None or top <= 0:
        return []
    span = nice_span(top)
    per_run: dict[int, FArray] = {}
    stale = []
    for r in runs:
        hit = cache.buckets((r.id, key_id, span, g), r.metrics_version)
        if hit is None:
            stale.append(r)
        else:
            per_run[r.id] = hit
    for chunk in range(0, len(stale), 500):
        part = stale[chunk:chunk + 500]
        fresh = {r.id: np.full(g, np.nan) for r in part}
        ids = ", ".join(str(int(r.id)) for r in part)
        rows = s.execute(sa.text(
            # Buckets are closed on the right and labelled by their right edge.
            "SELECT run_id, CASE WHEN step >= :span THEN :g - 1 ELSE (step * :g - 1) / :span END "
            "AS b, AVG(value) FROM metric_points "
            f"WHERE key_id = :k AND run_id IN ({ids}) GROUP BY run_id, b"
        ), {"g": g, "span": span, "k": key_id}).all()
        for run_id, b, value in rows:
            fresh[run_id][int(b)] = value
        for r in part:
            cache.put_buckets((r.id, key_id, span, g), r.metrics_version, fresh[r.id])
        per_run.update(fresh)
    per_group: dict[tuple[str, str], list[int]] = {}
    for r in runs:
        if np.isfinite(per_run[r.id]).any():
            per_group.setdefault((r.arch, r.variant.value), []).append(r.id)
    steps = [round((b + 1) * span / g) for b in range(g)]
    out = []
    for (arch, variant), ids_ in sorted(per_group.items()):
        m = np.vstack([per_run[i] for i in ids_])
        n = np.isfinite(m).sum(axis=0)
        with np.errstate(invalid="ignore", divide="ignore"):
            mean = np.where(n > 0, np.nansum(m, axis=0) / np.maximum(n, 1), np.nan)
            dev = np.where(np.isfinite(m), (m - mean) ** 2, 0.0).sum(axis=0)
            std = np.where(n > 1, np.sqrt(dev / np.maximum(n - 1, 1)), np.nan)
        keep = n > 0
        out.append(Curve(
            arch=arch, variant=Variant(variant), label=_label(arch, variant), runs=ids_,
            steps=[st for st, k in zip(steps, keep, strict=True) if k],
            mean=[_opt(v) for v, k in zip(mean, keep, strict=True) if k],
            std=[_opt(v) for v, k in zip(std, keep, strict=True) if k],
            n=[int(v) for v, k in zip(n, keep, strict=True) if k],
        ))
    return out


def _opt(v: float) -> float | None:
    return float(v) if np.isfinite(v) else None


class CompareWarmer:
    """Recomputes a task's comparison in the background after its evaluations change, so
    the first Compare view after new results finds the cache warm (tables ~1 s and curve
    buckets ~0.7 s for 150 runs when cold). Requests for a task coalesce: however many
    arrive while one computation runs, one more follows it."""

    def __init__(self, db: Database, keys: KeyCache, cache: CompareCache) -> None:
        self._db, self._keys, self._cache = db, keys, cache
        self._pending: set[int] = set()
        self._lock = threading.Lock()
        self._thread: threading.Thread | None = None

    def request(self, task: int) -> None:
        with self._lock:
            self._pending.add(task)
            if self._thread is None or not self._thread.is_alive():
                self._thread = threading.Thread(target=self._run, name="compare-warmer",
                                                daemon=True)
                self._thread.start()

    def _run(self) -> None:
        while True:
            with self._lock:
                if not self._pending:
                    self._thread = None
                    return
                task = self._pending.pop()
            try:
                compare(self._db, self._keys, self._cache, task)
            except Exception:  # a warm-up must never take the service down
                log.exception("warming the task-%d comparison failed", task)

    def request_for_run(self, run_id: int) -> None:
        """Warm the comparison of ``run_id``'s task (after one of its evaluations landed)."""
        with self._db.read() as s:
            task = s.execute(sa.select(Run.task).where(Run.id == run_id)).scalar_one_or_none()
        if task is not None:
            self.request(int(task))

    def join(self, timeout: float | None = None) -> None:
        """Wait for the pending warm-ups (tests, shutdown)."""
        thread = self._thread
        if thread is not None:
            thread.join(timeout)
