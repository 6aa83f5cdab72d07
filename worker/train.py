"""The training engine: one grouped SB3 PPO learner per level, a multi-level rollout
collector, atomic checkpoints, resume, transfer and metrics through a sink.

The run directory's layout (``config.json``, ``run.json``, ``checkpoints/latest.pt``,
``metrics.jsonl``) and its file I/O live in :mod:`worker.rundir`.
"""

from __future__ import annotations

import dataclasses
import hashlib
import json
import math
import os
import time
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from functools import partial
from pathlib import Path
from typing import Any, Final, Protocol

import numpy as np
import numpy.typing as npt
import torch as th

from worker.agents.agent import LATENT_WIDTH, assemble, build_levels
from worker.agents.architectures import Architecture, architecture
from worker.agents.grouped import GroupedPPO
from worker.agents.recurrent import GroupedLSTMStates
from worker.config import ConfigError, PPOSettings, TrainConfig, config_diff
from worker.errors import CheckpointError, TrainingDiverged, TrainingError
from worker.rundir import (
    CHECKPOINT,
    CONFIG_FILE,
    METRICS_FILE,
    RUN_FILE,
    load_checkpoint,
    load_run_config,
    read_json,
    save_checkpoint,
    truncate_metrics,
    write_config,
    write_run,
)
from worker.sim import rewards as R
from worker.sim.envs import AntTaskEnv
from worker.sim.model import ModelConfig
from worker.sim.vector import make_vector_env

__all__ = [
    "CHECKPOINT", "CONFIG_FILE", "METRICS_FILE", "RUN_FILE", "CheckpointError", "FanoutSink",
    "JsonlSink", "MetricsSink", "TrainResult", "Trainer", "TrainingDiverged", "TrainingError",
    "load_checkpoint", "load_run_config", "make_env", "make_learners", "read_json",
    "restore_learners", "train",
]

RESUMABLE_FIELDS: Final = frozenset({"total_steps", "steps_rule", "torch_threads",
                                     "env_workers"})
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
    """``finished`` or ``stopped``."""
    steps: int
    out_dir: Path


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
                  capacity: int) -> dict[str, GroupedPPO]:
    learners = {}
    for k, spec in enumerate(arch.levels):
        learners[spec.level] = GroupedPPO(
            n_groups=spec.n_groups, obs_dim=spec.obs_dim, act_dim=spec.act_dim,
            n_envs=n_envs, capacity_per_env=capacity + 1,
            settings=level_settings(cfg, spec.level), seed=cfg.seed * 7919 + k,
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
    """Refuse a transfer source that does not fit ``cfg``; return its config."""
    src_cfg = load_run_config(src)
    if src_cfg.arch != cfg.arch:
        raise TrainingError(
            f"{what}: {src} is a {src_cfg.arch} run; a {cfg.arch} run needs a {cfg.arch} source"
        )
    if src_cfg.task != 1:
        raise TrainingError(f"{what}: {src} is a Task-{src_cfg.task} run; use a Task-1 run")
    run = read_json(src / RUN_FILE)
    if not run.get("finished"):
        raise TrainingError(
            f"{what}: {src} is unfinished ({run.get('steps', 0)} of "
            f"{src_cfg.total_steps} steps); finish it first"
        )
    return src_cfg


def _add(learner: GroupedPPO, ids: npt.NDArray[np.int64], obs: npt.NDArray[np.float32],
         actions: npt.NDArray[np.float32], values: npt.NDArray[np.float32],
         logp: npt.NDArray[np.float32], starts: npt.NDArray[np.bool_],
         states: GroupedLSTMStates | None) -> None:
    buf: Any = learner.rollout_buffer
    if states is None:
        buf.add(ids, obs, actions, values, logp, starts)
    else:
        buf.add(ids, obs, actions, values, logp, starts, lstm_states=states)


# ---------------------------------------------------------------------------- episodes


@dataclass
class EpisodeTracker:
    """Per-env accumulators of the running episodes and the list of finished ones."""

    n_envs: int
    hierarchical: bool

    def __post_init__(self) -> None:
        e = self.n_envs
        self.ret_low = np.zeros(e)
        self.ret_high = np.zeros(e)
        self.length = np.zeros(e, dtype=np.int64)
        self.power = np.zeros(e)
        self.terms = np.zeros((e, len(R.TERM_NAMES)))
        self.finished: list[dict[str, float]] = []

    def step(self, low: npt.NDArray[np.float64], high: npt.NDArray[np.float64] | None,
             terms: npt.NDArray[np.float64], power: npt.NDArray[np.float64]) -> None:
        self.ret_low += low.sum(axis=1)
        if high is not None:
            self.ret_high += high.sum(axis=1)
        self.length += 1
        self.power += power
        self.terms += terms

    def end(self, i: int, success: bool) -> dict[str, float]:
        rec = {
            "return": float(self.ret_low[i] + self.ret_high[i]),
            "return_low": float(self.ret_low[i]),
            "return_high": float(self.ret_high[i]),
            "length": float(self.length[i]),
            "power": float(self.power[i]),
            "success": float(success),
        }
        for k, name in enumerate(R.TERM_NAMES):
            rec[f"reward/{name}"] = float(self.terms[i, k])
        self.finished.append(rec)
        self.ret_low[i] = self.ret_high[i] = self.power[i] = 0.0
        self.length[i] = 0
        self.terms[i] = 0.0
        return rec

    def summary(self) -> dict[str, float]:
        eps, self.finished = self.finished, []
        if not eps:
            return {"episodes": 0.0}
        out = {"episodes": float(len(eps))}
        keys = ["return", "length", *[f"reward/{n}" for n in R.TERM_NAMES]]
        if self.hierarchical:
            keys += ["return_low", "return_high"]
        for k in keys:
            name = k if k.startswith("reward/") else f"episode/{k}"
            out[name] = float(np.mean([e[k] for e in eps]))
        succ = [e for e in eps if e["success"]]
        out["episode/success_ratio"] = len(succ) / len(eps)
        if succ:
            out["episode/power_success"] = float(np.mean([e["power"] for e in succ]))
        return out


# ---------------------------------------------------------------------------- the trainer


class Trainer:
    """Collects ``batch_size`` physics steps per iteration and updates every trainable level."""

    def __init__(self, cfg: TrainConfig, out_dir: Path) -> None:
        self.cfg = cfg
        self.out_dir = out_dir
        self.arch = architecture(cfg.arch, cfg.task)
        th.set_num_threads(cfg.torch_threads)
        th.manual_seed(cfg.seed)
        self.n_envs = cfg.n_envs
        self.T = steps_per_env(cfg)
        self.vec = make_vector_env([partial(make_env, cfg) for _ in range(self.n_envs)],
                                   resolve_env_workers(cfg.env_workers, self.n_envs))
        self.obs_dim_env = self.vec.obs_dim
        self.learners = make_learners(cfg, self.arch, self.n_envs, self.T)
        self.levels = build_levels(self.arch, self.learners, self.obs_dim_env)
        self.low = self.levels.get(R.LOW) or self.levels[R.FLAT]
        self.high = self.levels.get(R.HIGH)
        self.iteration = 0
        self.physics_steps = 0
        self.wall_time = 0.0
        self.llc_source: dict[str, Any] | None = None
        if cfg.llc_from is not None:
            self._load_low_level(Path(cfg.llc_from))
        if cfg.init_from is not None:
            self._init_flat_from(Path(cfg.init_from))
        self.tracker = EpisodeTracker(self.n_envs, self.arch.hierarchical)
        self._reset_envs(seed_base=cfg.seed * 100_003)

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

    # -- environments --------------------------------------------------------------------
    def _reset_envs(self, seed_base: int) -> None:
        e = self.n_envs
        self.obs = self.vec.reset([seed_base + i for i in range(e)])
        self.latent = np.zeros((e, LATENT_WIDTH))
        self.need_hl = np.ones(e, dtype=bool)
        self.starts = np.ones(e, dtype=bool)  # next decision starts an episode
        self.hl_starts = np.ones(e, dtype=bool)
        self.hl_open = np.zeros(e, dtype=bool)
        self.hl_reward = np.zeros((e, self.high.spec.n_groups if self.high else 0))
        for lv in self.levels.values():
            lv.reset_states(e)

    # -- one iteration -------------------------------------------------------------------
    def _high_decisions(self, buffers: bool) -> None:
        high = self.high
        assert high is not None
        ids = np.flatnonzero(self.need_hl)
        if ids.size == 0:
            return
        learner = high.learner
        x = high.inputs(self.obs[ids])
        if learner.trainable.any():
            learner.obs_rms.update(x)
        xn = learner.obs_rms.normalize(x)
        actions, values, logp, states = high.act(xn, ids, self.hl_starts[ids],
                                                 deterministic=False)
        a = actions.numpy()
        if buffers and learner.trainable.any():
            _add(learner, ids, xn, a, values.numpy(), logp.numpy(), self.hl_starts[ids], states)
            self.hl_open[ids] = True
        lat = np.zeros((ids.size, LATENT_WIDTH))
        assemble(high.spec, np.clip(a, -1.0, 1.0).astype(np.float64), lat)
        self.latent[ids] = lat
        self.hl_reward[ids] = 0.0
        self.need_hl[ids] = False
        self.hl_starts[ids] = False

    def collect(self) -> None:
        """Fill every trainable level's buffer with one batch (T steps per env)."""
        low, high = self.low, self.high
        low_train = bool(low.learner.trainable.any())
        e = self.n_envs
        ids_all = np.arange(e)
        env_actions = np.zeros((e, 8))
        for lv in self.levels.values():
            # A high-level decision still open at the cut stays pending into this batch.
            lv.learner.rollout_buffer.reset(carry_pending=True)
        if self.high is not None:
            self.hl_open &= self.high.learner.rollout_buffer.pending
        for _ in range(self.T):
            if high is not None:
                self._high_decisions(buffers=True)
            x = low.inputs(np.concatenate([self.obs, self.latent], axis=1)
                           if high is not None else self.obs)
            if low_train or not low.learner.obs_rms.frozen:
                low.learner.obs_rms.update(x)
            xn = low.learner.obs_rms.normalize(x)
            actions, values, logp, states = low.act(xn, ids_all, self.starts,
                                                    deterministic=False)
            a = actions.numpy()
            assemble(low.spec, np.clip(a, -1.0, 1.0).astype(np.float64), env_actions)
            if low_train:
                _add(low.learner, ids_all, xn, a, values.numpy(), logp.numpy(), self.starts,
                     states)
            self.starts[:] = False
            batch = self.vec.step(env_actions)
            terms, power, truncated = batch.terms, batch.power, batch.truncated
            dones = batch.terminated | batch.truncated
            if high is not None:
                self.need_hl |= batch.hl_decision | dones
            self.obs = batch.obs
            r_low = terms @ low.rewards.T
            r_high = terms @ high.rewards.T if high is not None else None
            self.tracker.step(r_low, r_high, terms, power)
            if truncated.any():
                self._bootstrap(truncated, batch.final_obs, r_low, r_high)
            if low_train:
                low.learner.rollout_buffer.set_outcome(ids_all, r_low, dones)
            if high is not None and r_high is not None:
                self.hl_reward += r_high
                closing = np.flatnonzero(self.need_hl & self.hl_open)
                if closing.size:
                    high.learner.rollout_buffer.set_outcome(
                        closing, self.hl_reward[closing], dones[closing])
                    self.hl_open[closing] = False
            for i in np.flatnonzero(dones):
                self.tracker.end(int(i), bool(batch.success[i]))
                self.starts[i] = True
                self.hl_starts[i] = True
                self.latent[i] = 0.0
                if self.high is not None:
                    self.need_hl[i] = True
            self.physics_steps += e
        self._finish_buffers()

    def _bootstrap(self, truncated: npt.NDArray[np.bool_], final_obs: npt.NDArray[np.float64],
                   r_low: npt.NDArray[np.float64], r_high: npt.NDArray[np.float64] | None,
                   ) -> None:
        """Timeouts as truncation (option): add gamma V(final obs) to each level's reward."""
        ids = np.flatnonzero(truncated)
        fin = final_obs[ids]
        low, high = self.low, self.high
        x = low.inputs(np.concatenate([fin, self.latent[ids]], axis=1) if high else fin)
        v = low.values(low.learner.obs_rms.normalize(x), ids)
        r_low[ids] += low.learner.gamma * v
        if high is not None and r_high is not None:
            xh = high.inputs(fin)
            vh = high.values(high.learner.obs_rms.normalize(xh), ids)
            r_high[ids] += high.learner.gamma * vh

    def _finish_buffers(self) -> None:
        for lv in self.levels.values():
            learner = lv.learner
            if not learner.trainable.any():
                continue
            buf = learner.rollout_buffer
            if lv is self.high:
                # Bootstrap with V at the pending decision (if any) or at the current obs.
                x = lv.inputs(self.obs)
                last_v = lv.values(learner.obs_rms.normalize(x), np.arange(self.n_envs),
                                   self.hl_starts)
                pend = np.flatnonzero(buf.pending)
                if pend.size:
                    last_v[pend] = buf.values[buf.opened[pend] - 1, pend]
                last_d = self.hl_starts & ~buf.pending
            else:
                full = (np.concatenate([self.obs, self.latent], axis=1)
                        if self.high is not None else self.obs)
                x = lv.inputs(full)
                last_v = lv.values(learner.obs_rms.normalize(x), np.arange(self.n_envs),
                                   self.starts)
                last_d = self.starts.copy()
            buf.compute_returns_and_advantage(last_v, last_d)

    def update(self) -> dict[str, float]:
        out: dict[str, float] = {}
        for lv in self.levels.values():
            learner = lv.learner
            if not learner.trainable.any() or learner.rollout_buffer.size() == 0:
                continue
            stats = learner.train()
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
        self.vec.close()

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
            "torch_rng": th.get_rng_state(),
        }

    def save(self) -> None:
        save_checkpoint(self.out_dir, self.checkpoint_state())

    def restore(self, ckpt: dict[str, Any]) -> None:
        restore_learners({n: lv.learner for n, lv in self.levels.items()}, ckpt, self.out_dir)
        try:
            self.iteration = int(ckpt["iteration"])
            self.physics_steps = int(ckpt["physics_steps"])
            self.wall_time = float(ckpt["wall_time"])
            self.llc_source = ckpt.get("llc_source")
            th.set_rng_state(ckpt["torch_rng"])
        except (KeyError, TypeError, ValueError, RuntimeError) as exc:
            raise CheckpointError(
                f"checkpoint of {self.out_dir} is incomplete: {_one_line(exc)}"
            ) from None
        # Episodes in flight at the checkpoint are not resumed: fresh, seeded episodes.
        self._reset_envs(seed_base=self.cfg.seed * 100_003 + 7 * self.iteration + 1)


# ---------------------------------------------------------------------------- entry point


def _prepare_dir(cfg: TrainConfig, out_dir: Path) -> bool:
    """Create or validate the run directory; True if a checkpoint exists to resume."""
    out_dir.mkdir(parents=True, exist_ok=True)
    if (out_dir / CONFIG_FILE).exists():
        diff = config_diff(load_run_config(out_dir), cfg, ignore=RESUMABLE_FIELDS)
        if diff:
            raise TrainingError(
                f"{out_dir} holds a different run: {'; '.join(diff)}; use another --out"
            )
    write_config(out_dir, cfg)
    return (out_dir / CHECKPOINT).exists()


def _one_line(exc: BaseException) -> str:
    text = str(exc).strip()
    return (text.splitlines()[0][:200] if text else type(exc).__name__)


def train(
    config: TrainConfig,
    out_dir: Path,
    sink: MetricsSink | None = None,
    should_stop: Callable[[], bool] | None = None,
    progress: bool = False,
) -> TrainResult:
    """Train ``config`` in ``out_dir`` for ``total_steps`` physics steps, resuming if possible."""
    try:
        cfg = config.resolve()
    except ConfigError as exc:
        raise TrainingError(str(exc)) from None
    out_dir = Path(out_dir)
    resume = _prepare_dir(cfg, out_dir)
    trainer = Trainer(cfg, out_dir)
    try:
        if resume:
            trainer.restore(load_checkpoint(out_dir))
            truncate_metrics(out_dir, trainer.physics_steps)
    except BaseException:
        trainer.close()
        raise
    total = int(cfg.total_steps or 0)
    sinks: list[MetricsSink] = [JsonlSink(out_dir / METRICS_FILE)]
    if sink is not None:
        sinks.append(sink)
    out = FanoutSink(*sinks)
    bar = _progress_bar(total, trainer.physics_steps) if progress else None
    status = "finished"
    try:
        _write_run(trainer, finished=trainer.physics_steps >= total)
        while trainer.physics_steps < total:
            if should_stop is not None and should_stop():
                status = "stopped"
                break
            metrics = _iteration(trainer)
            trainer.save()
            _write_run(trainer, finished=trainer.physics_steps >= total)
            out.log(trainer.physics_steps, metrics, trainer.wall_time)
            if bar is not None:
                _advance(bar, trainer, metrics, total)
    finally:
        out.close()
        trainer.close()
        if bar is not None:
            bar.close()
    if status == "finished":
        _write_run(trainer, finished=True)
    return TrainResult(status, trainer.physics_steps, out_dir)


def _iteration(trainer: Trainer) -> dict[str, float]:
    t0 = time.perf_counter()
    trainer.collect()
    t1 = time.perf_counter()
    train_stats = trainer.update()
    t2 = time.perf_counter()
    trainer.iteration += 1
    trainer.wall_time += t2 - t0
    steps = trainer.T * trainer.n_envs
    metrics = {
        "physics_steps": float(trainer.physics_steps),
        "iteration": float(trainer.iteration),
        "steps_per_second": steps / max(t2 - t0, 1e-9),
        "time/collect_s": t1 - t0,
        "time/train_s": t2 - t1,
        **trainer.tracker.summary(),
        **train_stats,
    }
    return metrics


def _write_run(trainer: Trainer, finished: bool) -> None:
    write_run(trainer.out_dir, {
        "task": trainer.cfg.task,
        "arch": trainer.cfg.arch,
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


def _advance(bar: Any, trainer: Trainer, metrics: Mapping[str, float], total: int) -> None:
    bar.n = min(trainer.physics_steps, total)
    post = {"sps": f"{metrics['steps_per_second']:.0f}"}
    if "episode/success_ratio" in metrics:
        post["success"] = f"{metrics['episode/success_ratio']:.2f}"
    bar.set_postfix(post, refresh=False)
    bar.refresh()
