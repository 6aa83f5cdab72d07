"""The training engine: one grouped SB3 PPO learner per level, a multi-level rollout
collector, atomic checkpoints, resume, transfer and metrics through a sink.

The run directory's layout (``config.json``, ``run.json``, ``checkpoints/latest.pt``, the
milestones ``checkpoints/step-<N>.pt``, ``metrics.jsonl``) and its file I/O live in
:mod:`worker.rundir`.
"""

from __future__ import annotations

import dataclasses
import hashlib
import json
import math
import os
import time
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from functools import partial
from pathlib import Path
from typing import Any, Final, Protocol

import numpy as np
import numpy.typing as npt
import torch as th

from worker.agents.agent import build_levels
from worker.agents.architectures import Architecture, architecture
from worker.agents.ppo.learner import GroupedPPO
from worker.agents.ppo.packed import StackedTrainer, can_stack
from worker.config import (
    OUTPUT_FIELDS,
    RUNTIME_FIELDS,
    ConfigError,
    PPOSettings,
    TrainConfig,
    TransferSource,
    check_transfer,
    config_diff,
    pack_key,
)
from worker.device_rollout import DevicePackRollout
from worker.errors import CheckpointError, TrainingDiverged, TrainingError
from worker.rollout import EpisodeTracker, PackRollout, RunRollout
from worker.rundir import (
    CHECKPOINT,
    CONFIG_FILE,
    METRICS_FILE,
    RUN_FILE,
    load_checkpoint,
    load_run_config,
    read_json,
    save_checkpoint,
    save_milestone,
    truncate_metrics,
    truncate_milestones,
    write_config,
    write_run,
)
from worker.sim import rewards as R
from worker.sim.backends import EnvBatch, make_env_batch
from worker.sim.envs import AntTaskEnv
from worker.sim.model import ModelConfig
from worker.sim.vector import obs_dim

__all__ = [
    "CHECKPOINT", "CONFIG_FILE", "METRICS_FILE", "RUN_FILE", "CheckpointError", "FanoutSink",
    "JsonlSink", "MetricsSink", "TrainResult", "Trainer", "TrainingDiverged", "TrainingError",
    "load_checkpoint", "load_run_config", "make_env", "make_learners", "read_json",
    "restore_learners", "train", "train_pack",
]

RESUMABLE_FIELDS: Final = frozenset({"total_steps", "steps_rule", *RUNTIME_FIELDS,
                                     *OUTPUT_FIELDS})
"""Config fields that may change when a run is resumed in the same directory."""


class MetricsSink(Protocol):
    """Where per-iteration metrics go (the engine knows nothing of files, HTTP or SQL)."""

    def log(self, step: int, metrics: Mapping[str, float], wall_time: float) -> None: ...

    def close(self) -> None: ...


class JsonlSink:
    """Appends one JSON line per iteration to ``metrics.jsonl``."""

    def __init__(self, path: Path) -> None:
        self.path = path
        self._fh = path.open("a", encoding="utf-8")

    def log(self, step: int, metrics: Mapping[str, float], wall_time: float) -> None:
        rec = {"step": step, "wall_time": wall_time, "metrics": dict(metrics)}
        self._fh.write(json.dumps(rec, allow_nan=True) + "\n")
        self._fh.flush()

    def close(self) -> None:
        self._fh.close()


class FanoutSink:
    """Forwards to several sinks."""

    def __init__(self, *sinks: MetricsSink) -> None:
        self.sinks = sinks

    def log(self, step: int, metrics: Mapping[str, float], wall_time: float) -> None:
        for s in self.sinks:
            s.log(step, metrics, wall_time)

    def close(self) -> None:
        for s in self.sinks:
            s.close()


@dataclass(frozen=True)
class TrainResult:
    status: str
    """``finished``, ``stopped`` or (a run of a pack) ``failed``."""
    steps: int
    out_dir: Path
    error: str | None = None
    """Why it failed (``failed`` only)."""


# ---------------------------------------------------------------------------- helpers


def level_settings(cfg: TrainConfig, level: str) -> PPOSettings:
    """PPO settings of one level; Task 3 high and flat levels are recurrent (spec 8.2)."""
    return dataclasses.replace(
        cfg.ppo, lr=cfg.lr, recurrent=cfg.task == 3 and level in (R.FLAT, R.HIGH)
    )


def make_env(cfg: TrainConfig, smoothness: float | None = None,
             resample_terrain: bool = False) -> AntTaskEnv:
    return AntTaskEnv(
        task=cfg.task,
        smoothness=cfg.smoothness if smoothness is None else smoothness,
        resample_terrain=resample_terrain,
        bootstrap_timeouts=cfg.bootstrap_timeouts,
        hl_period=cfg.hl_period,
        model_config=ModelConfig(
            legacy_capsule_mass=cfg.legacy_capsule_mass, stale_invweight=cfg.stale_invweight
        ),
    )


def resolve_env_workers(env_workers: int | None, n_envs: int) -> int:
    """Worker processes for stepping environments: None = one per core, at most 2 per env."""
    if env_workers is not None:
        return env_workers
    cores = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count()
    return max(1, min(cores or 1, n_envs // 2))


def steps_per_env(cfg: TrainConfig) -> int:
    return max(1, int(cfg.batch_size) // cfg.n_envs)


def make_learners(cfg: TrainConfig, arch: Architecture, n_envs: int,
                  capacity: int, device: str = "cpu") -> dict[str, GroupedPPO]:
    """One learner per level; its policy, optimiser and training batches on torch ``device``
    (a training pack passes ``cfg.device``: the simulation's; evaluation and inspection
    stay on the cpu)."""
    learners = {}
    for k, spec in enumerate(arch.levels):
        learners[spec.level] = GroupedPPO(
            n_groups=spec.n_groups, obs_dim=spec.obs_dim, act_dim=spec.act_dim,
            n_envs=n_envs, capacity_per_env=capacity + 1,
            settings=level_settings(cfg, spec.level), seed=cfg.seed * 7919 + k,
            device=device,
        )
    return learners


def restore_learners(learners: Mapping[str, GroupedPPO], ckpt: Mapping[str, Any],
                     source: Path) -> None:
    """Load each level's learner state from a checkpoint; a misfit is a CheckpointError."""
    try:
        for name, learner in learners.items():
            state = ckpt["levels"][name]
            learner.load_state_dict(state)
            learner.obs_rms.frozen = bool(state.get("frozen_rms", False))
    except (KeyError, TypeError, ValueError, RuntimeError, AttributeError) as exc:
        raise CheckpointError(
            f"checkpoint of {source} does not fit its config: {_one_line(exc)}"
        ) from None


def restore_weights(learners: Mapping[str, GroupedPPO], ckpt: Mapping[str, Any],
                    source: Path) -> None:
    """Load each level's networks and normaliser (what acting needs) from a resume
    checkpoint or a milestone; a misfit is a CheckpointError."""
    try:
        for name, learner in learners.items():
            state = ckpt["levels"][name]
            learner.policy.load_state_dict(state["policy"])
            learner.obs_rms.load_state_dict(state["obs_rms"])
            learner.trainable = np.asarray(state["trainable"], dtype=bool).copy()
            learner.obs_rms.frozen = bool(state.get("frozen_rms", False))
    except (KeyError, TypeError, ValueError, RuntimeError, AttributeError) as exc:
        raise CheckpointError(
            f"checkpoint of {source} does not fit its config: {_one_line(exc)}"
        ) from None


def params_sha256(learner: GroupedPPO, group: int) -> str:
    """Hash of one controller's parameters and normaliser (identifies frozen weights)."""
    h = hashlib.sha256()
    for name, tensor in sorted(learner.policy.group_state(group).items()):
        h.update(name.encode())
        h.update(tensor.detach().cpu().numpy().tobytes())
    h.update(np.ascontiguousarray(learner.obs_rms.mean[group]).tobytes())
    h.update(np.ascontiguousarray(learner.obs_rms.var[group]).tobytes())
    return h.hexdigest()


def check_transfer_source(src: Path, cfg: TrainConfig, what: str = "llc_from") -> TrainConfig:
    """Refuse a transfer source that does not fit ``cfg`` (:func:`check_transfer`); return
    its config."""
    src_cfg = load_run_config(src)
    run = read_json(src / RUN_FILE)
    source = TransferSource(
        name=str(src), task=src_cfg.task, arch=src_cfg.arch, succeeded=bool(run.get("finished")),
        state=f"unfinished ({run.get('steps', 0)} of {src_cfg.total_steps} steps)",
    )
    try:
        check_transfer(what, cfg.task, cfg.arch, source)
    except ConfigError as exc:
        raise TrainingError(str(exc)) from None
    return src_cfg


# ---------------------------------------------------------------------------- one run


class Trainer:
    """One run: its learners (one per level), rollout state, counters and checkpoint.

    The environments belong to the pack (:class:`PackTrainer`), which steps them for all its
    runs together; a Trainer alone (no pack) only loads, inspects and saves.
    """

    def __init__(self, cfg: TrainConfig, out_dir: Path, obs_dim_env: int | None = None) -> None:
        self.cfg = cfg
        self.out_dir = out_dir
        self.arch = architecture(cfg.arch, cfg.task)
        th.manual_seed(cfg.seed)  # network initialisation
        self.n_envs = cfg.n_envs
        self.T = steps_per_env(cfg)
        self.obs_dim_env = obs_dim(make_env(cfg)) if obs_dim_env is None else obs_dim_env
        self.learners = make_learners(cfg, self.arch, self.n_envs, self.T, cfg.device)
        self.levels = build_levels(self.arch, self.learners, self.obs_dim_env)
        self.rollout = RunRollout(self.levels, self.n_envs, seed=cfg.seed)
        self.iteration = 0
        self.wall_time = 0.0
        self.llc_source: dict[str, Any] | None = None
        self.saved_steps = 0
        """Physics steps of the checkpoint on disk."""
        self.seed_base = cfg.seed * 100_003
        """Env i of this run starts with seed ``seed_base + i``."""
        if cfg.llc_from is not None:
            self._load_low_level(Path(cfg.llc_from))
        if cfg.init_from is not None:
            self._init_flat_from(Path(cfg.init_from))

    @property
    def physics_steps(self) -> int:
        return self.rollout.physics_steps

    @property
    def tracker(self) -> EpisodeTracker:
        return self.rollout.tracker

    # -- transfer ----------------------------------------------------------------------
    def _load_low_level(self, src: Path) -> None:
        check_transfer_source(src, self.cfg)
        ckpt = load_checkpoint(src)
        low = self.learners[R.LOW]
        try:
            state = ckpt["levels"][R.LOW]
            low.policy.load_state_dict(state["policy"])
            low.obs_rms.load_state_dict(state["obs_rms"])
        except (KeyError, TypeError, ValueError, RuntimeError) as exc:
            raise CheckpointError(
                f"llc_from: checkpoint of {src} has no usable low level: {_one_line(exc)}"
            ) from None
        low.trainable[:] = False
        low.obs_rms.frozen = self.cfg.freeze_llc_normalizer
        self.llc_source = {
            "run_dir": str(src.resolve()),
            "steps": int(ckpt["physics_steps"]),
            "params_sha256": [params_sha256(low, g) for g in range(low.n_groups)],
        }

    def _init_flat_from(self, src: Path) -> None:
        """Flat Task-3 "TL" (recommendation 12): copy a Task-1 flat run's networks.

        First dense layer: the columns of the shared inputs go to their positions in the
        wider Task-3 input; the columns of the extra global inputs start at zero. Second
        dense layer and both heads are copied; the LSTMs stay freshly initialised. The
        normaliser statistics of the shared inputs are copied (new inputs: mean 0, var 1).
        """
        check_transfer_source(src, self.cfg, what="init_from")
        ckpt = load_checkpoint(src)
        try:
            self._copy_flat(ckpt, src)
        except (KeyError, TypeError, ValueError, RuntimeError, IndexError) as exc:
            raise CheckpointError(
                f"init_from: checkpoint of {src} has no usable flat level: {_one_line(exc)}"
            ) from None

    def _copy_flat(self, ckpt: dict[str, Any], src: Path) -> None:
        state = ckpt["levels"][R.FLAT]
        src_spec = architecture(self.cfg.arch, 1).level(R.FLAT)
        dst_spec = self.arch.level(R.FLAT)
        cols = [[dst.obs.index(o) for o in s.obs]
                for s, dst in zip(src_spec.controllers, dst_spec.controllers, strict=True)]
        learner = self.learners[R.FLAT]
        own = learner.policy.state_dict()
        theirs = state["policy"]
        with th.no_grad():
            for name, value in own.items():
                if name not in theirs or ".lstm." in name:
                    continue
                src_v = theirs[name]
                if name.endswith("body.0.weight"):
                    value.zero_()
                    for g, c in enumerate(cols):
                        value[g, c, :] = src_v[g]
                elif src_v.shape == value.shape:
                    value.copy_(src_v)
        learner.policy.load_state_dict(own)
        rms = state["obs_rms"]
        mean, var = np.asarray(rms["mean"]), np.asarray(rms["var"])
        for g, c in enumerate(cols):
            learner.obs_rms.mean[g, c] = mean[g]
            learner.obs_rms.var[g, c] = var[g]
        learner.obs_rms.count = float(rms["count"])
        self.llc_source = {"run_dir": str(src.resolve()), "steps": int(ckpt["physics_steps"]),
                           "kind": "init_from"}

    def update(self, done: Mapping[str, Mapping[str, npt.NDArray[np.float64]]] | None = None
               ) -> dict[str, float]:
        """Update every trainable level (those in ``done`` were updated by the pack, these are
        their statistics); per-controller statistics; TrainingDiverged on non-finite ones."""
        out: dict[str, float] = {}
        for level, lv in self.levels.items():
            learner = lv.learner
            if not learner.trainable.any() or learner.rollout_buffer.size() == 0:
                continue
            stats = done[level] if done is not None and level in done else learner.train()
            for name, values in stats.items():
                for g, ctrl in enumerate(lv.spec.controllers):
                    if learner.trainable[g]:
                        out[f"{ctrl.name}/{name}"] = float(values[g])
            for name, p in learner.policy.named_parameters():
                if not th.isfinite(p).all():
                    raise TrainingDiverged(
                        f"parameter {name} of the {lv.spec.level} level became non-finite at "
                        f"{self.physics_steps} steps; the last good checkpoint is kept"
                    )
        bad = [k for k, v in out.items() if not math.isfinite(v)]
        if bad:
            raise TrainingDiverged(
                f"non-finite training statistics ({', '.join(bad[:4])}) at {self.physics_steps} "
                "steps; the last good checkpoint is kept"
            )
        return out

    def close(self) -> None:
        """Nothing to release (the pack owns the environments)."""

    # -- checkpoints ---------------------------------------------------------------------
    def checkpoint_state(self) -> dict[str, Any]:
        return {
            "task": self.cfg.task,
            "arch": self.cfg.arch,
            "iteration": self.iteration,
            "physics_steps": self.physics_steps,
            "wall_time": self.wall_time,
            "config": self.cfg.to_dict(),
            "llc_source": self.llc_source,
            "levels": {
                name: {**lv.learner.state_dict(), "frozen_rms": lv.learner.obs_rms.frozen}
                for name, lv in self.levels.items()
            },
            "torch_rng": self.rollout.noise.get_state(),
        }

    def milestone_state(self) -> dict[str, Any]:
        """What evaluating the current policy needs: networks and normalisers, without the
        optimiser, KL and RNG state of a resume checkpoint."""
        state = self.checkpoint_state()
        del state["torch_rng"]
        state["milestone"] = True
        state["levels"] = {
            name: {"policy": lv.learner.policy.state_dict(),
                   "obs_rms": lv.learner.obs_rms.state_dict(),
                   "trainable": lv.learner.trainable.copy(),
                   "frozen_rms": lv.learner.obs_rms.frozen}
            for name, lv in self.levels.items()
        }
        return state

    def milestone_due(self, previous: int) -> bool:
        """A milestone is kept when training ends and at the first checkpoint at or past
        each multiple of ``checkpoint_every`` (``previous``: the steps of the one before)."""
        every, now = self.cfg.checkpoint_every, self.physics_steps
        return now >= int(self.cfg.total_steps or 0) or (
            every > 0 and now // every > previous // every)

    def save(self) -> None:
        previous = self.saved_steps
        save_checkpoint(self.out_dir, self.checkpoint_state())
        self.saved_steps = self.physics_steps
        if self.milestone_due(previous):
            save_milestone(self.out_dir, self.milestone_state())

    def restore(self, ckpt: dict[str, Any]) -> None:
        restore_learners({n: lv.learner for n, lv in self.levels.items()}, ckpt, self.out_dir)
        try:
            self.iteration = int(ckpt["iteration"])
            self.rollout.physics_steps = self.saved_steps = int(ckpt["physics_steps"])
            self.wall_time = float(ckpt["wall_time"])
            self.llc_source = ckpt.get("llc_source")
            # Version 1 held the global generator's state: the same format.
            self.rollout.noise.set_state(ckpt["torch_rng"])
        except (KeyError, TypeError, ValueError, RuntimeError) as exc:
            raise CheckpointError(
                f"checkpoint of {self.out_dir} is incomplete: {_one_line(exc)}"
            ) from None
        # Episodes in flight at the checkpoint are not resumed: fresh, seeded episodes.
        self.seed_base = self.cfg.seed * 100_003 + 7 * self.iteration + 1


# ---------------------------------------------------------------------------- packs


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

    Runs of a pack share everything but the seed (:func:`worker.config.pack_key`), have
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


def _one_line(exc: BaseException) -> str:
    text = str(exc).strip()
    return (text.splitlines()[0][:200] if text else type(exc).__name__)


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
            write_config(t.out_dir, t.cfg)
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
