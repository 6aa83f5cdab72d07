"""Packs of runs: runs that differ only in their seeds train together in one process
(their environments stepped together, each level acting with one batched forward), each in
its own run directory; :func:`train` is a pack of one.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from functools import partial
from pathlib import Path
from typing import Any

import torch as th

from worker.agents.ppo.packed import StackedTrainer, can_stack
from worker.config.train import (
    OUTPUT_FIELDS,
    RUNTIME_FIELDS,
    TrainConfig,
    config_diff,
    pack_key,
    resolve_env_workers,
)
from worker.engine.build import make_env
from worker.engine.device_rollout import DevicePackRollout
from worker.engine.rollout import PackRollout
from worker.engine.sinks import FanoutSink, JsonlSink, MetricsSink
from worker.engine.trainer import RESUMABLE_FIELDS, Trainer, TrainResult
from worker.errors import ConfigError, TrainingDiverged, TrainingError
from worker.run.provenance import collect
from worker.run.rundir import (
    CHECKPOINT,
    CONFIG_FILE,
    METRICS_FILE,
    load_checkpoint,
    load_run_config,
    truncate_metrics,
    truncate_milestones,
    write_config,
    write_run,
)
from worker.sim.backends import EnvBatch, make_env_batch


@dataclass
class _Member:
    """One run of a pack and how it is doing."""

    trainer: Trainer
    sink: FanoutSink
    should_stop: Callable[[], bool] | None
    status: str | None = None
    """None while it trains; then ``finished``, ``stopped`` or ``failed``."""
    error: TrainingError | None = None


def check_pack(configs: Sequence[TrainConfig], out_dirs: Sequence[Path]) -> list[TrainConfig]:
    """Resolve the configs and refuse a pack that cannot train together (one clear line).

    Runs of a pack share everything but the seed (:func:`worker.config.train.pack_key`), have
    distinct seeds and distinct directories, and every directory either is new or holds
    the same run (its config may differ only in the resumable fields).
    """
    if not configs:
        raise TrainingError("a pack needs at least one run")
    if len(configs) != len(out_dirs):
        raise TrainingError(f"{len(configs)} configs but {len(out_dirs)} run directories")
    try:
        cfgs = [c.resolve() for c in configs]
    except ConfigError as exc:
        raise TrainingError(str(exc)) from None
    key = pack_key(cfgs[0])
    for i, c in enumerate(cfgs[1:], start=1):
        if pack_key(c) != key:
            diff = config_diff(cfgs[0], c,
                               ignore=frozenset({"seed"}) | RUNTIME_FIELDS | OUTPUT_FIELDS)
            raise TrainingError(
                f"runs of a pack may differ only in the seed; run {i} (seed {c.seed}) differs "
                f"in {'; '.join(diff)}"
            )
    seeds = [c.seed for c in cfgs]
    dups = sorted({s for s in seeds if seeds.count(s) > 1})
    if dups:
        raise TrainingError(
            f"seed {', '.join(map(str, dups))} is given twice; each run of a pack needs its "
            "own seed"
        )
    dirs = [Path(d).resolve() for d in out_dirs]
    if len(set(dirs)) != len(dirs):
        raise TrainingError("two runs of the pack share a run directory")
    for c, d in zip(cfgs, out_dirs, strict=True):
        if _check_dir(c, Path(d)):
            load_checkpoint(Path(d))  # a resume state that cannot load: refused up front
    return cfgs


def _check_dir(cfg: TrainConfig, out_dir: Path) -> bool:
    """Refuse a directory holding another run; True if it holds a checkpoint to resume."""
    if out_dir.exists() and not out_dir.is_dir():
        raise TrainingError(f"{out_dir} is a file, not a run directory")
    if (out_dir / CONFIG_FILE).exists():
        diff = config_diff(load_run_config(out_dir), cfg, ignore=RESUMABLE_FIELDS)
        if diff:
            raise TrainingError(
                f"{out_dir} holds a different run: {'; '.join(diff)}; use another --out"
            )
    return (out_dir / CHECKPOINT).exists()


def train_pack(
    configs: Sequence[TrainConfig],
    out_dirs: Sequence[Path],
    sinks: Sequence[MetricsSink | None] | None = None,
    should_stop: Sequence[Callable[[], bool] | None] | None = None,
    progress: bool = False,
) -> list[TrainResult]:
    """Train R runs that differ only in their seeds together, each in its own directory.

    All runs' environments are stepped together (threads), each level acts with one batched
    forward for the pack, and each run keeps its own learners, normalisers, RNG streams,
    checkpoint and metrics, so its results do not depend on its pack-mates. A run whose
    ``should_stop`` returns True leaves at the next iteration (``stopped``, checkpoint kept);
    a run that fails (e.g. diverges) ends ``failed`` with its error while the others go on.
    Each run resumes from its own checkpoint. Incompatible inputs raise TrainingError before
    anything is written.
    """
    results, _ = _train_pack(configs, out_dirs, sinks, should_stop, progress)
    return results


def train(
    config: TrainConfig,
    out_dir: Path,
    sink: MetricsSink | None = None,
    should_stop: Callable[[], bool] | None = None,
    progress: bool = False,
) -> TrainResult:
    """Train ``config`` in ``out_dir`` for ``total_steps`` physics steps, resuming if possible
    (a pack of one; a failure is raised, e.g. :class:`TrainingDiverged`)."""
    results, errors = _train_pack([config], [Path(out_dir)], [sink], [should_stop], progress)
    if errors[0] is not None:
        raise errors[0]
    return results[0]


def _train_pack(
    configs: Sequence[TrainConfig],
    out_dirs: Sequence[Path],
    sinks: Sequence[MetricsSink | None] | None,
    should_stop: Sequence[Callable[[], bool] | None] | None,
    progress: bool,
) -> tuple[list[TrainResult], list[TrainingError | None]]:
    dirs = [Path(d) for d in out_dirs]
    cfgs = check_pack(configs, dirs)
    n = len(cfgs)
    sink_list = list(sinks) if sinks is not None else [None] * n
    stop_list = list(should_stop) if should_stop is not None else [None] * n
    if len(sink_list) != n or len(stop_list) != n:
        raise TrainingError(f"a pack of {n} runs needs {n} sinks and {n} stop checks")
    resume = [_check_dir(c, d) for c, d in zip(cfgs, dirs, strict=True)]
    lead = cfgs[0]
    th.set_num_threads(lead.torch_threads)
    factories = [partial(make_env, c) for c in cfgs for _ in range(c.n_envs)]
    vec = make_env_batch(factories, lead.backend, lead.device,
                         resolve_env_workers(lead.env_workers, len(factories)), lead.env_threads,
                         lead.cuda_graph)
    members: list[_Member] = []
    try:
        trainers = [Trainer(c, d, vec.obs_dim) for c, d in zip(cfgs, dirs, strict=True)]
        for t, r in zip(trainers, resume, strict=True):
            if r:
                t.restore(load_checkpoint(t.out_dir))
        # Everything is validated and loaded: only now touch the directories.
        for t, r in zip(trainers, resume, strict=True):
            t.out_dir.mkdir(parents=True, exist_ok=True)
            write_config(t.out_dir, t.cfg, provenance=collect(t.cfg.backend, t.cfg.device))
            truncate_milestones(t.out_dir, t.physics_steps)  # left by an attempt that died
            if r:
                truncate_metrics(t.out_dir, t.physics_steps)
        for t, sink, stop in zip(trainers, sink_list, stop_list, strict=True):
            extra = [sink] if sink is not None else []
            members.append(_Member(t, FanoutSink(JsonlSink(t.out_dir / METRICS_FILE), *extra),
                                   stop))
        _run_members(members, vec, progress)
    finally:
        for m in members:
            m.sink.close()
        vec.close()
    # A failed run reports the steps of its last good checkpoint (what it keeps).
    results = [TrainResult(m.status or "stopped",
                           m.trainer.saved_steps if m.error else m.trainer.physics_steps,
                           m.trainer.out_dir, None if m.error is None else str(m.error))
               for m in members]
    return results, [m.error for m in members]


def _run_members(members: list[_Member], vec: EnvBatch, progress: bool) -> None:
    """The iterations of a pack until every run has finished, stopped or failed."""
    lead = members[0].trainer
    runs = [m.trainer.rollout for m in members]
    rollout = (DevicePackRollout(runs, vec, lead.n_envs, lead.T, lead.cfg.bootstrap_timeouts)
               if lead.cfg.rollout == "device" else PackRollout(runs, vec, lead.n_envs, lead.T))
    rollout.reset([m.trainer.seed_base for m in members])
    total = sum(int(m.trainer.cfg.total_steps or 0) for m in members)
    bar = _progress_bar(total, sum(m.trainer.physics_steps for m in members)) if progress \
        else None
    active = list(range(len(members)))
    stacked: dict[tuple[str, tuple[int, ...]], StackedTrainer] = {}
    try:
        for m in members:
            _write_run(m.trainer, finished=m.trainer.physics_steps >= int(
                m.trainer.cfg.total_steps or 0))
        while True:
            for m in (members[s] for s in active):
                if m.trainer.physics_steps >= int(m.trainer.cfg.total_steps or 0):
                    m.status = "finished"
                elif m.should_stop is not None and m.should_stop():
                    m.status = "stopped"
            still = [s for s in active if members[s].status is None]
            if not still:
                break
            if still != active:
                active = still
                rollout.set_active(active)
            _pack_iteration([members[s] for s in active], rollout, stacked, tuple(active))
            if bar is not None:
                bar.n = min(sum(m.trainer.physics_steps for m in members), total)
                bar.set_postfix({"runs": len(active)}, refresh=False)
                bar.refresh()
    finally:
        if bar is not None:
            bar.close()
    for m in members:
        if m.status == "finished":
            _write_run(m.trainer, finished=True)


def _pack_iteration(active: list[_Member], rollout: PackRollout,
                    stacked: dict[tuple[str, tuple[int, ...]], StackedTrainer],
                    slots: tuple[int, ...]) -> None:
    """Collect one batch for every active run, update each, then checkpoint and log it."""
    t0 = time.perf_counter()
    rollout.collect()
    t1 = time.perf_counter()
    done: list[dict[str, Any]] = [{} for _ in active]
    for level in active[0].trainer.levels:
        learners = [m.trainer.levels[level].learner for m in active]
        if can_stack(learners):  # one batched update for the level of every run
            key = (level, slots)
            if key not in stacked:
                stacked[key] = StackedTrainer(learners)
            for d, st in zip(done, stacked[key].train(), strict=True):
                d[level] = st
    stats: list[dict[str, float] | None] = []
    for m, d in zip(active, done, strict=True):
        try:
            stats.append(m.trainer.update(d))
        except TrainingDiverged as exc:
            m.status, m.error = "failed", exc
            stats.append(None)
    t2 = time.perf_counter()
    rollout.sync()
    for m, train_stats in zip(active, stats, strict=True):
        trainer = m.trainer
        if train_stats is None:
            trainer.tracker.summary()  # its episodes are dropped with the failed update
            continue
        trainer.iteration += 1
        trainer.wall_time += t2 - t0
        steps = trainer.T * trainer.n_envs
        metrics = {
            "physics_steps": float(trainer.physics_steps),
            "iteration": float(trainer.iteration),
            "steps_per_second": steps / max(t2 - t0, 1e-9),
            "time/collect_s": t1 - t0,
            "time/physics_s": rollout.physics_s,
            "time/train_s": t2 - t1,
            "pack/runs": float(len(active)),
            **trainer.tracker.summary(),
            **train_stats,
        }
        trainer.save()
        _write_run(trainer, finished=trainer.physics_steps >= int(trainer.cfg.total_steps or 0))
        m.sink.log(trainer.physics_steps, metrics, trainer.wall_time)


def _write_run(trainer: Trainer, finished: bool) -> None:
    write_run(trainer.out_dir, {
        "task": trainer.cfg.task,
        "arch": trainer.cfg.arch,
        "seed": trainer.cfg.seed,
        "steps": trainer.physics_steps,
        "total_steps": trainer.cfg.total_steps,
        "iteration": trainer.iteration,
        "finished": finished,
        "steps_rule": trainer.cfg.steps_rule,
        "llc_source": trainer.llc_source,
    })


def _progress_bar(total: int, initial: int) -> Any:
    from tqdm import tqdm

    return tqdm(total=total, initial=initial, unit="step", dynamic_ncols=True)
