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

Why one module: the table and the curves share their selection and pooling; the
statistics themselves live in ``backend.services.rl_stats`` and ``aggregates``.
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
    ProtocolInfo,
    RunLabel,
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
from backend.services.protocols import PAPER, Protocol, parse_key, protocol_of
from backend.services.rows import RowKey, deduplicated, row_keys
from backend.services.runs import tags_of
from backend.services.watch import is_watch_rollout
from hddrl.stats import verdict
from worker.agents.architectures import ARCH_CODES, ARCH_LABELS, HIERARCHICAL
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
        ci_over="seeds" if len(seeds) > 1 or episodes is None else "episodes",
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
    budget: int | None = None, protocol: str | None = None,
) -> CompareResponse:
    """All runs of ``task``, or the runs ``run_ids`` of one task (``task`` if the selection
    has runs of it, else its lowest task); each run's final evaluation, or (``budget``) its
    evaluation nearest that many physics steps, within ``MILESTONE_TOLERANCE`` of it; all of
    one protocol (``protocol``, else the paper's where any run has it)."""
    if grid_points not in GRID_POINTS:
        raise InvalidInputError(
            f"grid_points: one of {', '.join(map(str, GRID_POINTS))}; got {grid_points}",
            field="grid_points")
    with db.read() as s:
        if run_ids is None:
            if task is None:
                raise InvalidInputError("task: give a task or runs", field="task")
            reference.for_task(task)  # validates the task
            runs = list(s.execute(sa.select(*RUN_COLUMNS).where(Run.task == task)
                                  .order_by(Run.id)).all())
            tasks = [task]
        else:
            chosen = list(s.execute(sa.select(*RUN_COLUMNS).where(Run.id.in_(list(run_ids)))
                                    .order_by(Run.id)).all())
            missing = sorted(set(run_ids) - {r.id for r in chosen})
            if missing:
                raise NotFoundError(
                    f"runs: no run {', '.join(f'#{i}' for i in missing[:10])}", field="runs")
            tasks = sorted({int(r.task) for r in chosen})
            task = task if task in tasks else tasks[0]
            runs = [r for r in chosen if r.task == task]
        sel = _latest(s, task, runs, [r.id for r in runs] if run_ids is not None else None,
                      condition, budget, protocol)
        rows_of = row_keys(runs, transfer_sources(s, runs), with_steps=budget is None)
        latest, duplicates = _one_per_seed(runs, sel.evaluation, rows_of)
        table_key = ("table", task, tuple(sorted(latest.items())),
                     tuple(sorted((i, rows_of[i].id) for i in latest)))
        hit = cache.get(table_key)
        if hit is None:
            tables, scores = _tables(s, runs, latest, rows_of)
            stats = _run_statistics(scores, task)
            hit = (tables, stats)
            cache.put(table_key, hit, 4096 * (1 + sum(len(t) for t in tables.values()))
                      + 64 * 2**10 * (1 + len(scores)) ** 2 // 8)
        tables, stats = hit
        curves = {k: _curves(s, keys, cache, runs, k, grid_points, rows_of) for k in curve_keys}
        labels = run_labels(s, [int(r.id) for r in runs])
    groups: dict[RowKey, list[Any]] = {}
    for r in runs:
        groups.setdefault(rows_of[int(r.id)], []).append(r)
    if run_ids is None:  # the whole task: also the rows the paper reports and we lack
        have = {(g.arch, g.variant) for g in groups}
        for ref in reference.for_task(task):
            if (ref["arch"], ref["variant"]) not in have:
                groups[RowKey(ref["arch"], ref["variant"], "", ())] = []
    rows = []
    papered: set[tuple[str, str]] = set()
    for key, members in sorted(groups.items(), key=lambda g: _row_order(g[0])):
        evaluated = [r for r in members if r.id in latest]
        # The paper's row beside the first of ours of its architecture (spec settings first).
        paper = None
        if (key.arch, key.variant) not in papered:
            paper = reference.row(task, key.arch, key.variant)
            papered.add((key.arch, key.variant))
        rows.append(CompareRow(
            arch=key.arch, variant=Variant(key.variant), label=key.label, key=key.id,
            spec=key.spec, settings=[f"{k} {v}".strip() for k, v in key.settings],
            source=key.source or None,
            seeds=sorted({r.seed for r in evaluated}), runs=[r.id for r in evaluated],
            members=[int(r.id) for r in members],
            duplicates=sorted(i for i in duplicates if rows_of[i] == key),
            steps=[sel.steps.get(r.id, r.steps_done) for r in evaluated],
            missing_at_budget=[] if budget is None else sorted(
                r.id for r in members if r.id not in sel.evaluation),
            unevaluated=sorted(r.id for r in members if r.id in set(sel.unevaluated)),
            terrains=tables.get(key, {}),
            paper=paper["terrains"] if paper else None,
            paper_label=paper["label"] if paper else None,
            paper_steps=default_steps(key.arch) if paper and key.arch in ARCH_LABELS else None,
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
        conditions=sel.conditions, budget=budget, budget_tolerance=MILESTONE_TOLERANCE,
        missing_at_budget=[] if budget is None else sorted(
            r.id for r in runs if r.id not in sel.evaluation),
        protocol=_protocol_info(sel.protocol, len(latest)),
        protocols=[ProtocolInfo(key=p.key, label=p.label, paper=p.paper, runs=n)
                   for p, n in sel.protocols], run_labels=labels,
        unevaluated=sel.unevaluated)


RUN_COLUMNS: Final = (Run.id, Run.task, Run.arch, Run.variant, Run.seed, Run.steps_done,
                      Run.metrics_version, Run.config, Run.llc_from_run_id, Run.provenance,
                      Run.status)
"""What a comparison reads of each run."""


def run_labels(s: Session, run_ids: list[int]) -> dict[int, RunLabel]:
    """The names and tags of those of ``run_ids`` that have any."""
    names: dict[int, str] = {}
    for i in range(0, len(run_ids), 500):
        for run_id, name in s.execute(sa.select(Run.id, Run.name).where(
                Run.id.in_(run_ids[i:i + 500]), Run.name.is_not(None))):
            names[int(run_id)] = str(name)
    tags = tags_of(s, run_ids)
    return {i: RunLabel(name=names.get(i), tags=tags.get(i, []))
            for i in sorted(set(names) | set(tags))}


def transfer_sources(s: Session, runs: Sequence[Any]) -> dict[int, Any]:
    """The transfer sources of ``runs`` (run id -> its columns), for their rows' names."""
    ids = sorted({int(r.llc_from_run_id) for r in runs if r.llc_from_run_id is not None})
    out: dict[int, Any] = {}
    for i in range(0, len(ids), 500):
        for r in s.execute(sa.select(*RUN_COLUMNS).where(Run.id.in_(ids[i:i + 500]))).all():
            out[int(r.id)] = r
    return out


def _one_per_seed(runs: Sequence[Any], latest: dict[int, int], rows_of: dict[int, RowKey]
                  ) -> tuple[dict[int, int], list[int]]:
    """The evaluations to use, one run per seed and row (two runs of one seed would count
    one seed twice); and the evaluated runs left out for it."""
    by_row: dict[RowKey, list[Any]] = {}
    for r in runs:
        if int(r.id) in latest:
            by_row.setdefault(rows_of[int(r.id)], []).append(r)
    left: list[int] = []
    for members in by_row.values():
        left += deduplicated(members)[1]
    return {r: e for r, e in latest.items() if r not in set(left)}, sorted(left)


def _protocol_info(p: Protocol | None, runs: int) -> ProtocolInfo | None:
    if p is None:
        return None
    return ProtocolInfo(key=p.key, label=p.label, paper=p.paper, runs=runs)


_ARCH_ORDER: Final = {a: i for i, a in enumerate(ARCH_CODES)}


def _row_order(key: RowKey) -> tuple[bool, bool, int, str]:
    """Rows trained with the spec's settings first; scratch before transfer; within each,
    the architectures' fixed order, then the label."""
    return (not key.spec, key.variant != Variant.SCRATCH.value, _ARCH_ORDER.get(key.arch, 99),
            key.label)


@dataclass(frozen=True)
class Selection:
    """The evaluations a comparison uses: one per run, all of one protocol."""

    evaluation: dict[int, int]
    """run id -> its evaluation in the table."""
    steps: dict[int, int]
    """run id -> physics steps of the checkpoint that evaluation evaluated."""
    conditions: list[str]
    """Conditions these runs have succeeded evaluations of (nominal first)."""
    protocol: Protocol | None
    """The protocol of every evaluation used (None: no evaluation under the condition)."""
    protocols: list[tuple[Protocol, int]]
    """The protocols under the condition, with how many runs have an evaluation of each."""
    unevaluated: list[int]
    """Runs without a succeeded evaluation of ``protocol`` (at any checkpoint)."""


def _latest(s: Session, task: int, runs: Sequence[Any], run_ids: list[int] | None,
            condition: str, budget: int | None, protocol: str | None = None) -> Selection:
    """Per run, the succeeded evaluation under ``condition`` and one protocol the table uses.

    The protocol: ``protocol`` (a key) if given; else the paper's if any run has it; else
    the one most runs have (then the most episodes). Without ``budget``: the evaluation of
    the most trained checkpoint (the final one), the latest of those. With one: the
    evaluation whose checkpoint is nearest it, if within ``MILESTONE_TOLERANCE``, the latest
    of equals. Evaluations stored before milestones that report no steps evaluated the
    run's final checkpoint.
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
    seen: set[str] = set()
    by_protocol: dict[Protocol, list[tuple[int, int, int]]] = {}
    for run_id, ev_id, config, result in rows:
        if is_watch_rollout(config):  # an episode or a few to watch, not a result
            continue
        name = condition_of(config)
        seen.add(name)
        if name != condition:
            continue
        step = evaluated_step(config, result)
        by_protocol.setdefault(protocol_of(config), []).append(
            (int(run_id), int(ev_id), done.get(int(run_id), 0) if step is None else step))
    counts = sorted(((p, len({r for r, _, _ in evs})) for p, evs in by_protocol.items()),
                    key=lambda pc: (-pc[1], -pc[0].episodes, pc[0].key))
    chosen: Protocol | None
    if protocol is not None:
        try:
            chosen = parse_key(protocol)
        except ValueError as exc:  # any string is one by the schema: none by that name
            raise NotFoundError(f"protocol: {exc} (the keys are the answer's protocols)",
                                field="protocol") from None
    elif PAPER in by_protocol:
        chosen = PAPER
    else:
        chosen = counts[0][0] if counts else None
    best: dict[int, tuple[tuple[int, int], int, int]] = {}
    for run_id, ev_id, step in by_protocol.get(chosen, []) if chosen is not None else []:
        if budget is None:
            rank = (step, ev_id)
        elif near_enough(step, budget):
            rank = (-abs(step - budget), ev_id)
        else:
            continue
        if run_id not in best or rank > best[run_id][0]:
            best[run_id] = (rank, ev_id, step)
    have = {r for r, _, _ in by_protocol.get(chosen, [])} if chosen is not None else set()
    return Selection({r: b[1] for r, b in best.items()}, {r: b[2] for r, b in best.items()},
                     [c for c in CONDITIONS if c in seen], chosen, counts,
                     sorted(int(r.id) for r in runs if int(r.id) not in have))


Scores = dict[RowKey, dict[str, list[tuple[int, float, float, float]]]]
"""row -> terrain -> (run id, success ratio, mean return, mean power of successful
episodes or NaN) of each run."""


def _tables(
    s: Session, runs: Sequence[Any], latest: dict[int, int], keys: dict[int, RowKey],
) -> tuple[dict[RowKey, dict[str, TerrainStats]], Scores]:
    if not latest:
        return {}, {}
    run_of_eval = {ev: run_id for run_id, ev in latest.items()}
    rows: list[EvaluationSummary] = []
    evals = sorted(run_of_eval)
    for i in range(0, len(evals), 500):
        rows += s.execute(sa.select(EvaluationSummary)
                          .where(EvaluationSummary.evaluation_id.in_(evals[i:i + 500]))).scalars()
    cells: dict[RowKey, dict[str, list[tuple[int, SeedCell]]]] = {}
    for r in rows:
        run_id = run_of_eval[r.evaluation_id]
        cells.setdefault(keys[run_id], {}).setdefault(r.smoothness, []).append(
            (run_id, SeedCell(r.evaluation_id, r.episodes, r.successes, r.return_sum,
                              r.return_m2, r.power_n, r.power_sum, r.power_m2, r.length_sum)))
    out: dict[RowKey, dict[str, TerrainStats]] = {}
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


def _run_statistics(scores: Scores, task: int) -> tuple[
        dict[str, dict[str, IqmCell]], list[Improvement], PerformanceProfile]:
    """IQM, probability of improvement and performance profiles per row, per terrain and
    over all terrains, from each run's scores (whole runs resampled: ``rl_stats``)."""
    groups = sorted(scores, key=_row_order)

    def matrix(group: RowKey, metric: int, terrains: Sequence[str]) -> FArray:
        """(runs, terrains) of the runs that have all of ``terrains``."""
        by_run: dict[int, dict[str, float]] = {}
        for t in terrains:
            for row in scores[group].get(t, []):
                by_run.setdefault(row[0], {})[t] = row[metric]
        return np.array([[v[t] for t in terrains] for v in by_run.values()
                         if len(v) == len(terrains)], dtype=np.float64).reshape(-1, len(terrains))

    def terrains_of(group: RowKey) -> list[str]:
        return sorted(scores[group], key=float, reverse=True)

    iqm_: dict[str, dict[str, IqmCell]] = {}
    profiles: dict[str, dict[str, ProfileCurve]] = {}
    for g in groups:
        label = g.label
        iqm_[label], profiles[label] = {}, {}
        ts = terrains_of(g)
        for t in [*ts, ALL_TERRAINS]:
            cols = ts if t == ALL_TERRAINS else [t]
            cell = {}
            for m, name in enumerate(METRICS, start=1):
                e = rl_stats.iqm_estimate(matrix(g, m, cols))
                cell[name] = Estimate(value=e.value, low=e.low, high=e.high, runs=e.runs,
                                      reliable=e.reliable)
            iqm_[label][t] = IqmCell(**cell)
            prof = rl_stats.performance_profile(matrix(g, 1, cols))
            if prof is not None:
                profiles[label][t] = ProfileCurve(fraction=prof.fraction, low=prof.low,
                                                  high=prof.high, runs=prof.runs,
                                                  reliable=prof.reliable)
    improvement: list[Improvement] = []
    for i, ga in enumerate(groups):
        for gb in groups[i + 1:]:
            shared = sorted(set(scores[ga]) & set(scores[gb]), key=float, reverse=True)
            for t in [*shared, ALL_TERRAINS] if shared else []:
                cols = shared if t == ALL_TERRAINS else [t]
                for m, name in enumerate(METRICS, start=1):
                    if name == "return_mean" and task == 1 and (
                            (ga.arch in HIERARCHICAL) != (gb.arch in HIERARCHICAL)):
                        continue  # Task 1's flat and hierarchical returns differ in kind
                    xa, xb = matrix(ga, m, cols), matrix(gb, m, cols)
                    if not xa.size or not xb.size:
                        continue
                    test = verdict.unpaired("", _by_run(xa, cols), _by_run(xb, cols))
                    improvement += _both_ways(ga.label, gb.label, t, name, test)
    return iqm_, improvement, PerformanceProfile(taus=list(rl_stats.PROFILE_TAUS), rows=profiles)


def _by_run(m: FArray, cols: Sequence[str]) -> dict[int, dict[str, float]]:
    return {i: dict(zip(cols, row.tolist(), strict=True)) for i, row in enumerate(m)}


def _both_ways(la: str, lb: str, terrain: str, metric: str, e: verdict.Test
               ) -> list[Improvement]:
    """P(A > B) and P(B > A) = 1 - P(A > B) (the interval mirrored, the p-values swapped)."""
    lo, hi = e.ci if e.ci is not None else (None, None)
    v = e.probability_of_improvement
    m: Any = metric
    return [Improvement(a=la, b=lb, terrain=terrain, metric=m, value=v, low=lo, high=hi,
                        p_value=e.p_value, runs_a=e.n_a, runs_b=e.n_b, reliable=e.ci_reliable),
            Improvement(a=lb, b=la, terrain=terrain, metric=m,
                        value=None if v is None else 1.0 - v,
                        low=None if hi is None else 1.0 - hi,
                        high=None if lo is None else 1.0 - lo, p_value=e.p_other,
                        runs_a=e.n_b, runs_b=e.n_a, reliable=e.ci_reliable)]


def _episodes(s: Session, evaluation_id: int, smoothness: str) -> FArray:
    rows = s.execute(sa.text(
        'SELECT "return", success, power FROM evaluation_episodes '
        "WHERE evaluation_id = :e AND smoothness = :s ORDER BY \"index\""),
        {"e": evaluation_id, "s": smoothness}).all()
    return np.array([(r[0], float(bool(r[1])), np.nan if r[2] is None else r[2]) for r in rows],
                    dtype=np.float64).reshape(-1, 3).T


def _curves(
    s: Session, keys: KeyCache, cache: CompareCache, runs: Sequence[Any], name: str, g: int,
    rows_of: dict[int, RowKey],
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
    per_group: dict[RowKey, list[int]] = {}
    for r in runs:
        if np.isfinite(per_run[r.id]).any():
            per_group.setdefault(rows_of[int(r.id)], []).append(r.id)
    steps = [round((b + 1) * span / g) for b in range(g)]
    out = []
    for key, ids_ in sorted(per_group.items(), key=lambda x: _row_order(x[0])):
        m = np.vstack([per_run[i] for i in ids_])
        n = np.isfinite(m).sum(axis=0)
        with np.errstate(invalid="ignore", divide="ignore"):
            mean = np.where(n > 0, np.nansum(m, axis=0) / np.maximum(n, 1), np.nan)
            dev = np.where(np.isfinite(m), (m - mean) ** 2, 0.0).sum(axis=0)
            std = np.where(n > 1, np.sqrt(dev / np.maximum(n - 1, 1)), np.nan)
        keep = n > 0
        out.append(Curve(
            arch=key.arch, variant=Variant(key.variant), label=key.label, key=key.id, runs=ids_,
            steps=[st for st, k in zip(steps, keep, strict=True) if k],
            mean=[_opt(v) for v, k in zip(mean, keep, strict=True) if k],
            std=[_opt(v) for v, k in zip(std, keep, strict=True) if k],
            n=[int(v) for v, k in zip(n, keep, strict=True) if k],
        ))
    return out


def _opt(v: float) -> float | None:
    return float(v) if np.isfinite(v) else None
