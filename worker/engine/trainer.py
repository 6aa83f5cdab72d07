"""One run of the training engine: its learners (one per level), rollout state, counters,
checkpoints, resume and transfer (``llc_from``, ``init_from``).

A pack (:mod:`worker.engine.pack`) steps the environments of its runs together and drives
each run's :class:`Trainer`; the run directory's layout and file I/O live in
:mod:`worker.run.rundir`.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Final

import numpy as np
import numpy.typing as npt
import torch as th

from worker.agents.agent import build_levels
from worker.agents.architectures import architecture
from worker.config.train import (
    OUTPUT_FIELDS,
    RUNTIME_FIELDS,
    TrainConfig,
    TransferSource,
    check_transfer,
)
from worker.engine.build import (
    make_env,
    make_learners,
    one_line,
    params_sha256,
    restore_learners,
    steps_per_env,
)
from worker.engine.rollout import EpisodeTracker, RunRollout
from worker.errors import CheckpointError, ConfigError, TrainingDiverged, TrainingError
from worker.run.rundir import (
    RUN_FILE,
    load_checkpoint,
    load_run_config,
    read_json,
    save_checkpoint,
    save_milestone,
)
from worker.sim import rewards as R
from worker.sim.vector import obs_dim

RESUMABLE_FIELDS: Final = frozenset({"total_steps", "steps_rule", *RUNTIME_FIELDS,
                                     *OUTPUT_FIELDS})
"""Config fields that may change when a run is resumed in the same directory."""


@dataclass(frozen=True)
class TrainResult:
    status: str
    """``finished``, ``stopped`` or (a run of a pack) ``failed``."""
    steps: int
    out_dir: Path
    error: str | None = None
    """Why it failed (``failed`` only)."""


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
                f"llc_from: checkpoint of {src} has no usable low level: {one_line(exc)}"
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
                f"init_from: checkpoint of {src} has no usable flat level: {one_line(exc)}"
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
                f"checkpoint of {self.out_dir} is incomplete: {one_line(exc)}"
            ) from None
        # Episodes in flight at the checkpoint are not resumed: fresh, seeded episodes.
        self.seed_base = self.cfg.seed * 100_003 + 7 * self.iteration + 1


