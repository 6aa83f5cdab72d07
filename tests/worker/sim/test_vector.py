"""Vector envs: worker processes give exactly the in-process trajectories."""

from __future__ import annotations

from functools import partial

import numpy as np

from worker.config.train import TrainConfig
from worker.engine.build import make_env
from worker.sim.vector import ProcessVectorEnv, SerialVectorEnv, ThreadedVectorEnv


def test_process_and_serial_vector_envs_agree() -> None:
    cfg = TrainConfig(task=1, arch="cd", smoothness=0.8).resolve()
    factories = [partial(make_env, cfg) for _ in range(3)]
    serial = SerialVectorEnv(factories)
    procs = ProcessVectorEnv(factories, 2)
    try:
        np.testing.assert_array_equal(serial.reset([1, 2, 3]), procs.reset([1, 2, 3]))
        rng = np.random.default_rng(0)
        ended = 0
        for _ in range(400):
            a = rng.uniform(-1, 1, size=(3, 8))
            s, p = serial.step(a), procs.step(a)
            for field in ("obs", "terms", "power", "terminated", "truncated", "hl_decision",
                          "length", "qpos"):
                np.testing.assert_array_equal(getattr(s, field), getattr(p, field))
            ended += int((s.terminated | s.truncated).sum())
        assert ended >= 3  # auto-reset exercised (time limit 300)
        np.testing.assert_array_equal(serial.qpos([2, 0]), procs.qpos([2, 0]))
        sub = serial.step(np.zeros((1, 8)), ids=[1]), procs.step(np.zeros((1, 8)), ids=[1])
        np.testing.assert_array_equal(sub[0].obs, sub[1].obs)
    finally:
        procs.close()
    assert all(p.poll() is not None for p in procs.procs) or not procs.procs


def test_threaded_vector_env_is_bit_identical_to_serial() -> None:
    cfg = TrainConfig(task=1, arch="cd", smoothness=0.8).resolve()
    factories = [partial(make_env, cfg) for _ in range(5)]
    serial, threaded = SerialVectorEnv(factories), ThreadedVectorEnv(factories, 3)
    try:
        np.testing.assert_array_equal(serial.reset([4, 5, 6, 7, 8]),
                                      threaded.reset([4, 5, 6, 7, 8]))
        rng = np.random.default_rng(1)
        for _ in range(350):  # past the time limit of 300: auto-resets inside the threads
            a = rng.uniform(-1, 1, size=(5, 8))
            s, t = serial.step(a), threaded.step(a)
            for field in ("obs", "terms", "power", "terminated", "truncated", "length", "qpos",
                          "final_obs"):
                np.testing.assert_array_equal(getattr(s, field), getattr(t, field))
        sub = serial.step(np.ones((2, 8)), ids=[3, 1]), threaded.step(np.ones((2, 8)), ids=[3, 1])
        np.testing.assert_array_equal(sub[0].obs, sub[1].obs)
    finally:
        threaded.close()
