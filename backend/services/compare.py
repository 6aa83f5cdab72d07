"""The comparison of architectures, for a task or a selection of runs: the paper's table
layout and seed-averaged curves. Every statistic the dashboard shows is computed here.

Table cells pool every episode of every seed's final evaluation (that of its most trained
checkpoint; with a ``budget``, the evaluation whose checkpoint is nearest it), as the paper
did (spec section 9: mean and population std over pooled episodes, power over successful
episodes only). Beside them: each seed's own value summarised across seeds (mean, sample std),
and 95% percentile bootstrap intervals of the pooled values, resampling whole seeds
(a seed is the unit that varies most in RL), or episodes when there is a single seed.

Both come from aggregates stored with the data (``backend.services.aggregates``): per
evaluation and terrain, counts, sums and squared deviations; per run and curve, bin sums.
"""

from __future__ import annotations

import threading
from collections import OrderedDict
from collections.abc import Hashable, Sequence
from dataclasses import dataclass
from typing import Any, Final

import numpy as np
import numpy.typing as npt
import sqlalchemy as sa
from sqlalchemy.orm import Session

from backend.db import Database
from backend.errors import InvalidInputError, NotFoundError
from backend.models import Evaluation, EvaluationSummary, JobState, Run, Variant
from backend.schemas import (
    CompareResponse,
    CompareRow,
    Curve,
    Estimate,
    Improvement,
    Interval,
    IqmCell,
    PerformanceProfile,
    ProfileCurve,
    SeedSpread,
    TerrainStats,
)
from backend.services import reference, rl_stats
from backend.services.aggregates import (
    GRID_POINTS,
    ROLLUP_KEYS,
    computed_rollups,
    nice_span,
    stored_rollups,
)
from backend.services.evaluations import condition_of, evaluated_step
from backend.services.metrics import KeyCache
from backend.services.watch import is_watch_rollout
from worker.agents.architectures import ARCH_CODES, ARCH_LABELS
from worker.config.eval import CONDITIONS
from worker.config.train import default_steps
from worker.run.provenance import NOT_RECORDED, physics_key
from worker.run.rundir import MILESTONE_TOLERANCE, near_enough

BOOTSTRAP_SAMPLES: Final = 2000
PAPER_TRIALS: Final = 10
"""Seeds the paper pooled per row (10 trials x 100 episodes)."""
CI_METHOD: Final = (
    "95% percentile bootstrap of the pooled value, 2000 resamples of whole seeds "
    "(of episodes when a row has one seed), fixed RNG seed per cell"
)
DEFAULT_CURVE_KEYS: Final = ("episode/return", "episode/success_ratio")
CACHE_BYTES: Final = 64 * 2**20
FArray = npt.NDArray[np.float64]

__all__ = ["GRID_POINTS", "ROLLUP_KEYS", "CompareCache", "compare", "nice_span"]


@dataclass(frozen=True)
class SeedCell:
    """One seed's evaluation on one terrain, as its stored summary."""

    evaluation_id: int
    episodes: int
    successes: int
    return_sum: float
    return_m2: float
    power_n: int
    power_sum: float
    power_m2: float
    length_sum: float


class CompareCache:
    """Derived data, least recently used first out, within a budget of bytes.

    Keys name everything the value depends on (the latest evaluation of each run; a run's
    ``metrics_version``), so an entry is never stale, only evicted.
    """

    def __init__(self, max_bytes: int = CACHE_BYTES) -> None:
        self._data: OrderedDict[Hashable, tuple[Any, int]] = OrderedDict()
        self._max = max_bytes
        self._bytes = 0
        self._lock = threading.Lock()

    @property
    def nbytes(self) -> int:
        with self._lock:
            return self._bytes

    def get(self, key: Hashable) -> Any | None:
        with self._lock:
            hit = self._data.get(key)
            if hit is None:
                return None
            self._data.move_to_end(key)
            return hit[0]

    def put(self, key: Hashable, value: Any, nbytes: int) -> None:
        if nbytes > self._max:
            return
        with self._lock:
            old = self._data.pop(key, None)
            if old is not None:
                self._bytes -= old[1]
            self._data[key] = (value, nbytes)
            self._bytes += nbytes
            while self._bytes > self._max:
                _, (_, n) = self._data.popitem(last=False)
                self._bytes -= n


def _spread(values: list[float]) -> SeedSpread:
    a = np.asarray(values, dtype=np.float64)
    return SeedSpread(mean=float(a.mean()) if a.size else None,
                      std=float(a.std(ddof=1)) if a.size > 1 else None, n=int(a.size))


def _pool(n: FArray, sums: FArray, m2: FArray) -> tuple[float | None, float | None]:
    """Mean and population std of the union of parts given as (count, sum, M2)."""
    total = n.sum()
    if total <= 0:
        return None, None
    mean = sums.sum() / total
    use = n > 0
    dev = m2[use].sum() + (n[use] * (sums[use] / n[use] - mean) ** 2).sum()
    return float(mean), float(np.sqrt(max(dev, 0.0) / total))


def pooled_cell(seeds: Sequence[SeedCell], rng: np.random.Generator,
                episodes: FArray | None = None) -> TerrainStats:
    """One table cell; ``episodes`` (return, success, power rows) when there is one seed."""
    n = np.array([c.episodes for c in seeds], dtype=np.float64)
    ret_mean, ret_std = _pool(n, np.array([c.return_sum for c in seeds]),
                              np.array([c.return_m2 for c in seeds]))
    n_pow = np.array([c.power_n for c in seeds], dtype=np.float64)
    pow_mean, pow_std = _pool(n_pow, np.array([c.power_sum for c in seeds]),
                              np.array([c.power_m2 for c in seeds]))
    total = int(n.sum())
    spread = {
        "return_mean": _spread([c.return_sum / c.episodes for c in seeds]),
        "success_ratio": _spread([c.successes / c.episodes for c in seeds]),
        "power_success_mean": _spread([c.power_sum / c.power_n for c in seeds if c.power_n]),
        "length_mean": _spread([c.length_sum / c.episodes for c in seeds]),
    }
    if len(seeds) > 1 or episodes is None:
        units = (n, np.array([c.return_sum for c in seeds]),
                 np.array([c.successes for c in seeds], dtype=np.float64),
                 np.array([c.power_sum for c in seeds]), n_pow)
    else:  # one seed: the episodes are the units
        ret, succ, power = episodes
        mask = (succ > 0) & np.isfinite(power)
        units = (np.ones(ret.size), ret, succ, np.where(mask, power, 0.0),
                 mask.astype(np.float64))
    return TerrainStats(
        episodes=total, return_mean=ret_mean, return_std=ret_std,
        success_ratio=sum(c.successes for c in seeds) / total if total else None,
        power_success_mean=pow_mean, power_success_std=pow_std,
        length_mean=sum(c.length_sum for c in seeds) / total if total else None,
        per_seed=spread, ci95=bootstrap(*units, rng=rng),
    )


def bootstrap(n: FArray, s_ret: FArray, s_succ: FArray, s_pow: FArray, n_pow: FArray,
              rng: np.random.Generator) -> dict[str, Interval]:
    """Intervals of pooled return mean, success ratio and power over successes.

    Each unit (a seed, or an episode) gives its count and sums; the pooled statistics are
    ratios of sums over the units drawn.
    """
    k = n.size
    # Each row resamples k units with replacement; sums over the drawn units.
    idx = rng.integers(0, k, size=(BOOTSTRAP_SAMPLES, k))
    total, n_ok = n[idx].sum(axis=1), n_pow[idx].sum(axis=1)
    with np.errstate(invalid="ignore", divide="ignore"):
        samples = {
            "return_mean": s_ret[idx].sum(axis=1) / total,
            "success_ratio": s_succ[idx].sum(axis=1) / total,
            "power_success_mean": s_pow[idx].sum(axis=1) / n_ok,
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


def compare(
    db: Database, keys: KeyCache, cache: CompareCache, task: int | None = None,
    curve_keys: Sequence[str] = DEFAULT_CURVE_KEYS, grid_points: int = 100,
    run_ids: Sequence[int] | None = None, condition: str = "nominal",
    budget: int | None = None,
) -> CompareResponse:
    """All runs of ``task``, or the runs ``run_ids`` of one task (``task`` if the selection
    has runs of it, else its lowest task); each run's final evaluation, or (``budget``) its
    evaluation nearest that many physics steps, within ``MILESTONE_TOLERANCE`` of it."""
    if grid_points not in GRID_POINTS:
        raise InvalidInputError(
            f"grid_points: one of {', '.join(map(str, GRID_POINTS))}; got {grid_points}",
            field="grid_points")
    cols = (Run.id, Run.task, Run.arch, Run.variant, Run.seed, Run.steps_done,
            Run.metrics_version, Run.provenance)
    with db.read() as s:
        if run_ids is None:
            if task is None:
                raise InvalidInputError("task: give a task or runs", field="task")
            reference.for_task(task)  # validates the task
            runs = list(s.execute(sa.select(*cols).where(Run.task == task)
                                  .order_by(Run.id)).all())
            tasks = [task]
        else:
            chosen = list(s.execute(sa.select(*cols).where(Run.id.in_(list(run_ids)))
                                    .order_by(Run.id)).all())
            missing = sorted(set(run_ids) - {r.id for r in chosen})
            if missing:
                raise NotFoundError(
                    f"runs: no run {', '.join(f'#{i}' for i in missing[:10])}", field="runs")
            tasks = sorted({int(r.task) for r in chosen})
            task = task if task in tasks else tasks[0]
            runs = [r for r in chosen if r.task == task]
        latest, steps_of, conditions = _latest(
            s, task, runs, [r.id for r in runs] if run_ids is not None else None, condition,
            budget)
        table_key = ("table", tuple(sorted(latest.items())))
        hit = cache.get(table_key)
        if hit is None:
            tables, scores = _tables(s, runs, latest)
            stats = _run_statistics(scores)
            hit = (tables, stats)
            cache.put(table_key, hit, 4096 * (1 + sum(len(t) for t in tables.values()))
                      + 64 * 2**10 * (1 + len(scores)) ** 2 // 8)
        tables, stats = hit
        curves = {k: _curves(s, keys, cache, runs, k, grid_points) for k in curve_keys}
    groups: dict[tuple[str, str], list[Any]] = {}
    for r in runs:
        groups.setdefault((r.arch, r.variant.value), []).append(r)
    if run_ids is None:  # the whole task: also the rows the paper reports and we lack
        for ref in reference.for_task(task):
            groups.setdefault((ref["arch"], ref["variant"]), [])
    rows = []
    for (arch, variant), members in sorted(groups.items(), key=lambda g: _row_order(*g[0])):
        evaluated = [r for r in members if r.id in latest]
        paper = reference.row(task, arch, variant)
        rows.append(CompareRow(
            arch=arch, variant=Variant(variant), label=_label(arch, variant),
            seeds=sorted({r.seed for r in evaluated}), runs=[r.id for r in evaluated],
            steps=[steps_of.get(r.id, r.steps_done) for r in evaluated],
            missing_at_budget=[] if budget is None else sorted(
                r.id for r in members if r.id not in latest),
            terrains=tables.get((arch, variant), {}),
            paper=paper["terrains"] if paper else None,
            paper_label=paper["label"] if paper else None,
            paper_steps=default_steps(arch) if paper and arch in ARCH_LABELS else None,
            paper_seeds=PAPER_TRIALS if paper else None,
            physics=sorted({physics_key(r.provenance) or NOT_RECORDED for r in evaluated}),
        ))
    iqm_, improvement, profile = stats
    return CompareResponse(
        task=task, source="task" if run_ids is None else "selection", tasks=tasks,
        run_ids=[r.id for r in runs], rows=rows, curves=curves, ci_method=CI_METHOD,
        reference_source=str(reference.reference()["source"]),
        iqm=iqm_, probability_of_improvement=improvement, performance_profile=profile,
        aggregate_method=rl_stats.METHOD, condition=condition,  # type: ignore[arg-type]
        conditions=conditions, budget=budget, budget_tolerance=MILESTONE_TOLERANCE,
        missing_at_budget=[] if budget is None else sorted(
            r.id for r in runs if r.id not in latest))


_ARCH_ORDER: Final = {a: i for i, a in enumerate(ARCH_CODES)}


def _row_order(arch: str, variant: str) -> tuple[bool, int]:
    """Scratch rows first, then transfer; within each, the architectures' fixed order."""
    return variant != Variant.SCRATCH.value, _ARCH_ORDER.get(arch, 99)


def _label(arch: str, variant: str) -> str:
    base = ARCH_LABELS.get(arch, arch)
    return f"{base}_TL" if variant == Variant.TRANSFER.value else base


def _latest(s: Session, task: int, runs: Sequence[Any], run_ids: list[int] | None,
            condition: str, budget: int | None
            ) -> tuple[dict[int, int], dict[int, int], list[str]]:
    """run id -> the succeeded evaluation under ``condition`` the table uses, and the
    physics steps of the checkpoint it evaluated; and the conditions these runs have
    succeeded evaluations of (nominal first).

    Without ``budget``: the evaluation of the most trained checkpoint (the final one),
    the latest of those. With one: the evaluation whose checkpoint is nearest it, if
    within ``MILESTONE_TOLERANCE``, the latest of equals. Evaluations stored before
    milestones that report no steps evaluated the run's final checkpoint.
    """
    q = (sa.select(Evaluation.run_id, Evaluation.id, Evaluation.config, Evaluation.result)
         .where(Evaluation.status == JobState.SUCCEEDED))
    rows: list[Any] = []
    if run_ids is None:
        rows = list(s.execute(q.join(Run, Run.id == Evaluation.run_id)
                              .where(Run.task == task)).all())
    else:
        for i in range(0, len(run_ids), 500):
            rows += s.execute(q.where(Evaluation.run_id.in_(run_ids[i:i + 500]))).all()
    done = {int(r.id): int(r.steps_done) for r in runs}
    best: dict[int, tuple[tuple[int, int], int, int]] = {}
    seen: set[str] = set()
    for run_id, ev_id, config, result in rows:
        if is_watch_rollout(config):  # an episode or a few to watch, not a result
            continue
        name = condition_of(config)
        seen.add(name)
        if name != condition:
            continue
        step = evaluated_step(config, result)
        if step is None:
            step = done.get(int(run_id), 0)
        if budget is None:
            rank = (step, int(ev_id))
        elif near_enough(step, budget):
            rank = (-abs(step - budget), int(ev_id))
        else:
            continue
        if int(run_id) not in best or rank > best[int(run_id)][0]:
            best[int(run_id)] = (rank, int(ev_id), step)
    return ({r: b[1] for r, b in best.items()}, {r: b[2] for r, b in best.items()},
            [c for c in CONDITIONS if c in seen])


Scores = dict[tuple[str, str], dict[str, list[tuple[int, float, float, float]]]]
"""(arch, variant) -> terrain -> (run id, success ratio, mean return, mean power of
successful episodes or NaN) of each run."""


def _tables(
    s: Session, runs: Sequence[Any], latest: dict[int, int],
) -> tuple[dict[tuple[str, str], dict[str, TerrainStats]], Scores]:
    if not latest:
        return {}, {}
    run_of_eval = {ev: run_id for run_id, ev in latest.items()}
    meta = {r.id: r for r in runs}
    rows: list[EvaluationSummary] = []
    evals = sorted(run_of_eval)
    for i in range(0, len(evals), 500):
        rows += s.execute(sa.select(EvaluationSummary)
                          .where(EvaluationSummary.evaluation_id.in_(evals[i:i + 500]))).scalars()
    cells: dict[tuple[str, str], dict[str, list[tuple[int, SeedCell]]]] = {}
    for r in rows:
        run = meta[run_of_eval[r.evaluation_id]]
        cells.setdefault((run.arch, run.variant.value), {}).setdefault(r.smoothness, []).append(
            (run.id, SeedCell(r.evaluation_id, r.episodes, r.successes, r.return_sum,
                              r.return_m2, r.power_n, r.power_sum, r.power_m2, r.length_sum)))
    out: dict[tuple[str, str], dict[str, TerrainStats]] = {}
    scores: Scores = {}
    for group, terrains in cells.items():
        out[group] = {}
        scores[group] = {}
        for k in sorted(terrains, key=float, reverse=True):
            ordered = sorted(terrains[k], key=lambda x: x[0])
            seeds = [c for _, c in ordered]
            eps = _episodes(s, seeds[0].evaluation_id, k) if len(seeds) == 1 else None
            # One generator per cell: a cell's interval does not move when another changes.
            out[group][k] = pooled_cell(seeds, np.random.default_rng(0), eps)
            scores[group][k] = [(run_id, c.successes / c.episodes, c.return_sum / c.episodes,
                                 c.power_sum / c.power_n if c.power_n else float("nan"))
                                for run_id, c in ordered if c.episodes]
    return out, scores


ALL_TERRAINS: Final = "all"
METRICS: Final = ("success_ratio", "return_mean")


def _run_statistics(scores: Scores) -> tuple[
        dict[str, dict[str, IqmCell]], list[Improvement], PerformanceProfile]:
    """IQM, probability of improvement and performance profiles (``rl_stats``) per row,
    per terrain and over all terrains (stratified), from each run's score."""
    groups = sorted(scores, key=lambda g: _row_order(*g))

    def strata(group: tuple[str, str], metric: int, terrain: str) -> list[FArray]:
        cells = scores[group]
        keys = sorted(cells, key=float, reverse=True) if terrain == ALL_TERRAINS else [terrain]
        return [np.array([row[metric] for row in cells[k]], dtype=np.float64)
                for k in keys if k in cells]

    def terrains_of(group: tuple[str, str]) -> list[str]:
        return [*sorted(scores[group], key=float, reverse=True), ALL_TERRAINS]

    iqm_: dict[str, dict[str, IqmCell]] = {}
    profiles: dict[str, dict[str, ProfileCurve]] = {}
    for g in groups:
        label = _label(*g)
        iqm_[label], profiles[label] = {}, {}
        for t in terrains_of(g):
            cell = {}
            for m, name in enumerate(METRICS, start=1):
                st = strata(g, m, t)
                e = rl_stats.iqm_estimate(st)
                cell[name] = Estimate(value=e.value, low=e.low, high=e.high,
                                      runs=sum(x.size for x in st))
            iqm_[label][t] = IqmCell(**cell)
            prof = rl_stats.performance_profile(strata(g, 1, t))
            if prof is not None:
                profiles[label][t] = ProfileCurve(fraction=prof.fraction, low=prof.low,
                                                  high=prof.high)
    improvement: list[Improvement] = []
    for i, ga in enumerate(groups):
        for gb in groups[i + 1:]:
            shared = [t for t in scores[ga] if t in scores[gb]]
            shared = [*sorted(shared, key=float, reverse=True), ALL_TERRAINS] if shared else []
            for t in shared:
                for m, name in enumerate(METRICS, start=1):
                    sa_, sb = strata(ga, m, t), strata(gb, m, t)
                    if t == ALL_TERRAINS:  # the strata both rows have, aligned
                        keys = [k for k in sorted(scores[ga], key=float, reverse=True)
                                if k in scores[gb]]
                        sa_ = [np.array([r[m] for r in scores[ga][k]]) for k in keys]
                        sb = [np.array([r[m] for r in scores[gb][k]]) for k in keys]
                    e = rl_stats.probability_of_improvement(sa_, sb)
                    la, lb = _label(*ga), _label(*gb)
                    improvement.append(Improvement(a=la, b=lb, terrain=t, metric=name,  # type: ignore[arg-type]
                                                   value=e.value, low=e.low, high=e.high))
                    # P(B > A) = 1 - P(A > B), draw for draw: the reverse interval mirrors.
                    improvement.append(Improvement(
                        a=lb, b=la, terrain=t, metric=name,  # type: ignore[arg-type]
                        value=None if e.value is None else 1.0 - e.value,
                        low=None if e.high is None else 1.0 - e.high,
                        high=None if e.low is None else 1.0 - e.low))
    return iqm_, improvement, PerformanceProfile(taus=list(rl_stats.PROFILE_TAUS), rows=profiles)


def _episodes(s: Session, evaluation_id: int, smoothness: str) -> FArray:
    rows = s.execute(sa.text(
        'SELECT "return", success, power FROM evaluation_episodes '
        "WHERE evaluation_id = :e AND smoothness = :s ORDER BY \"index\""),
        {"e": evaluation_id, "s": smoothness}).all()
    return np.array([(r[0], float(bool(r[1])), np.nan if r[2] is None else r[2]) for r in rows],
                    dtype=np.float64).reshape(-1, 3).T


def _curves(
    s: Session, keys: KeyCache, cache: CompareCache, runs: Sequence[Any], name: str, g: int,
) -> list[Curve]:
    """Mean and std across seeds on a common step grid (bucket means per run)."""
    key_id = keys.lookup(s, [name]).get(name)
    top = max((r.steps_done for r in runs), default=0)
    if key_id is None or top <= 0:
        return []
    rollups = stored_rollups(s, key_id, [r.id for r in runs]) if name in ROLLUP_KEYS else {}
    span = max([nice_span(top), *(r.span for r in rollups.values())])
    # Other curves (and runs stored before rollups existed): bin sums from the points.
    stale = []
    for r in runs:
        if r.id in rollups:
            continue
        hit = cache.get(("bins", r.id, key_id, span, r.metrics_version))
        if hit is None:
            stale.append(r.id)
        else:
            rollups[r.id] = hit
    if stale:
        version = {r.id: r.metrics_version for r in runs}
        for run_id, rollup in computed_rollups(s, key_id, stale, span).items():
            rollups[run_id] = rollup
            cache.put(("bins", run_id, key_id, span, version[run_id]), rollup, rollup.nbytes)
    per_run = {r.id: rollups[r.id].means(span, g) for r in runs}
    per_group: dict[tuple[str, str], list[int]] = {}
    for r in runs:
        if np.isfinite(per_run[r.id]).any():
            per_group.setdefault((r.arch, r.variant.value), []).append(r.id)
    steps = [round((b + 1) * span / g) for b in range(g)]
    out = []
    for (arch, variant), ids_ in sorted(per_group.items(), key=lambda x: _row_order(*x[0])):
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
