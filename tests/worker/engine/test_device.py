"""Policy, PPO and their buffers live on the run's device (``cfg.device``).

On a CPU-only machine this checks the CPU; where torch sees a GPU it also runs a short
pack on the Warp backend on ``cuda`` (the GPU session runs this file), so a tensor left on
the host, or a ``.numpy()`` of a CUDA tensor, fails here rather than in a long run.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import pytest
import torch as th

from worker.agents.ppo.packed import StackedTrainer, can_stack
from worker.config.train import TrainConfig
from worker.engine.build import make_env
from worker.engine.device_rollout import DevicePackRollout
from worker.engine.rollout import PackRollout
from worker.engine.trainer import Trainer
from worker.sim import warp_env as W
from worker.sim.backends import make_env_batch

pytestmark = pytest.mark.slow

DEVICES = [("mujoco", "cpu", 1, "dec", "host"), ("mujoco", "cpu", 3, "dd", "host"),
           ("mujoco", "cpu", 1, "cd", "device"), ("mujoco", "cpu", 3, "dd", "device")]
if th.cuda.is_available():  # the GPU session: the same checks on CUDA
    DEVICES += [pytest.param(*case, marks=pytest.mark.gpu) for case in (
        ("warp", "cuda", 1, "dec", "host"), ("warp", "cuda", 3, "dd", "host"),
        ("warp", "cuda", 1, "dec", "device"), ("warp", "cuda", 1, "cd", "device"))]


def _tensors(obj: Any) -> list[th.Tensor]:
    if isinstance(obj, th.Tensor):
        return [obj]
    if isinstance(obj, dict):
        return [t for v in obj.values() for t in _tensors(v)]
    if isinstance(obj, list | tuple):
        return [t for v in obj for t in _tensors(v)]
    return []


@pytest.mark.parametrize(("backend", "device", "task", "arch", "loop"), DEVICES)
def test_policy_buffers_and_updates_on_the_run_device(tmp_path: Path, backend: str,
                                                      device: str, task: int,
                                                      arch: str, loop: str) -> None:
    if backend == "warp" and W.available() is not None:
        pytest.skip(str(W.available()))
    cfgs = [TrainConfig.from_dict({"task": task, "arch": arch, "seed": s, "total_steps": 24,
                                   "batch_size": 12, "minibatch_size": 6, "epochs": 1,
                                   "n_envs": 2, "bootstrap_timeouts": True,
                                   "backend": backend, "device": device}).resolve()
            for s in (0, 1)]
    want = th.device(device).type
    trainers = [Trainer(c, tmp_path / str(c.seed)) for c in cfgs]
    vec = make_env_batch([lambda c=c: make_env(c) for c in cfgs for _ in range(c.n_envs)],
                         backend, device)
    try:
        runs = [t.rollout for t in trainers]
        rollout = (DevicePackRollout(runs, vec, 2, trainers[0].T, bootstrap=True)
                   if loop == "device" else PackRollout(runs, vec, 2, trainers[0].T))
        rollout.reset([t.seed_base for t in trainers])
        rollout.collect()
        if isinstance(rollout, DevicePackRollout):  # the loop's own state and buffers
            assert {x.device.type for x in _tensors(vars(rollout))} == {want}
            for lv in rollout.levels.values():
                assert {x.device.type for x in _tensors(vars(lv))} == {want}, lv.name
        for name, stacked in rollout.stacked.items():
            assert {p.device.type for p in stacked.policy.parameters()} == {want}, name
        for t in trainers:
            for name, lv in t.levels.items():
                learner = lv.learner
                assert th.device(learner.rollout_buffer.device).type == want, name
                if learner.trainable.any() and learner.rollout_buffer.size():
                    batch = learner.rollout_buffer.training_batch()
                    assert {x.device.type for x in batch} == {want}, name
                for s in lv.states or ():
                    assert s.device.type == want, name
        done: list[dict[str, Any]] = [{} for _ in trainers]
        for level in trainers[0].levels:  # as the pack's iteration: stacked where it can
            learners = [t.levels[level].learner for t in trainers]
            if can_stack(learners):
                for d, stats in zip(done, StackedTrainer(learners).train(), strict=True):
                    d[level] = stats
        for t, d in zip(trainers, done, strict=True):
            stats = t.update(d)  # the others one by one; statistics come back as numbers
            assert stats and all(isinstance(v, float) for v in stats.values())
        for t in trainers:
            for name, lv in t.levels.items():
                policy = lv.learner.policy
                assert {p.device.type for p in policy.parameters()} == {want}, name
                state = _tensors(policy.optimizer.state_dict()["state"])
                assert state and {x.device.type for x in state} == {want}, name
    finally:
        vec.close()
