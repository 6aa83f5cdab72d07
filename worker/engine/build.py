"""Factories of the engine: a run's environment and learners, and loading learner state
from a checkpoint. Training, evaluation and inspection build from here, none from another."""

from __future__ import annotations

import dataclasses
import hashlib
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np

from worker.agents.architectures import Architecture
from worker.agents.ppo.learner import GroupedPPO
from worker.agents.ppo.settings import PPOSettings
from worker.config.train import (
    TrainConfig,
)
from worker.errors import CheckpointError
from worker.sim import rewards as R
from worker.sim.envs import AntTaskEnv
from worker.sim.model import ModelConfig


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
            f"checkpoint of {source} does not fit its config: {one_line(exc)}"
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
            f"checkpoint of {source} does not fit its config: {one_line(exc)}"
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


def one_line(exc: BaseException) -> str:
    text = str(exc).strip()
    return (text.splitlines()[0][:200] if text else type(exc).__name__)
