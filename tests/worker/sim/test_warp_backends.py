"""Backend selection: C MuJoCo or MuJoCo Warp behind one interface."""

from __future__ import annotations

from functools import partial

import numpy as np
import pytest

from worker.sim import warp_env as W
from worker.sim.backends import make_env_batch, validate_backend
from worker.sim.envs import AntTaskEnv
from worker.sim.vector import SerialVectorEnv

pytestmark = pytest.mark.slow


def test_backend_and_device_are_validated() -> None:
    assert validate_backend("warp", "cuda:1") == ("warp", "cuda:1")
    with pytest.raises(ValueError, match="backend must be one of mujoco, warp"):
        validate_backend("mjx", "cpu")
    with pytest.raises(ValueError, match="device must be"):
        validate_backend("warp", "gpu")
    with pytest.raises(ValueError, match="cpu only"):
        validate_backend("mujoco", "cuda")


def test_mujoco_backend_is_the_c_vector_env() -> None:
    vec = make_env_batch([partial(AntTaskEnv, task=1)] * 2)
    assert isinstance(vec, SerialVectorEnv) and vec.obs_dim == 46
    vec.close()


@pytest.mark.skipif(W.available() is not None, reason=str(W.available()))
def test_warp_backend_from_factories() -> None:
    vec = make_env_batch([partial(AntTaskEnv, task=3, hl_period=2)] * 2, backend="warp")
    assert isinstance(vec, W.WarpVectorEnv)
    assert (vec.n, vec.obs_dim, vec.cfg.maze, vec.task.hl_period) == (2, 47, True, 2)
    assert vec.reset([0, 1]).shape == (2, 47)
    assert vec.step(np.zeros((2, 8))).obs.shape == (2, 47)
    vec.close()
