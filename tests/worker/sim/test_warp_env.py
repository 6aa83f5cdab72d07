"""MuJoCo Warp backend on Warp's CPU device against the C MuJoCo envs.

Without contacts the two must agree to float32 precision (observations, reward terms,
power, terminations, auto-resets); with contacts they agree statistically (MJWarp keeps at
most 4 contacts per height-field pair, so single trajectories split from C).
"""

from __future__ import annotations

from dataclasses import replace
from functools import partial

import numpy as np
import pytest

from worker.sim import warp_env as W
from worker.sim.envs import TASKS, AntTaskEnv
from worker.sim.vector import SerialVectorEnv, StepBatch

pytestmark = [pytest.mark.slow,
              pytest.mark.skipif(W.available() is not None, reason=str(W.available()))]

FLAGS = ("terminated", "truncated", "success", "fell", "hl_decision", "length")


def _pair(n: int, **kwargs) -> tuple[W.WarpVectorEnv, SerialVectorEnv]:
    return (W.WarpVectorEnv(n, **kwargs),
            SerialVectorEnv([partial(AntTaskEnv, **kwargs) for _ in range(n)]))


def _assert_obs_close(w: np.ndarray, c: np.ndarray) -> None:
    assert w.shape == c.shape
    np.testing.assert_allclose(w[:, :15], c[:, :15], atol=1e-4)  # qpos: float32, tol 1e-6
    np.testing.assert_allclose(w[:, 15:29], c[:, 15:29], atol=1e-2, rtol=2e-3)  # qvel
    np.testing.assert_allclose(w[:, 29:37], c[:, 29:37], atol=2e-2, rtol=1e-3)  # joint forces
    np.testing.assert_array_equal(w[:, 37:45], c[:, 37:45])  # last ctrl
    np.testing.assert_allclose(w[:, 45:], c[:, 45:], atol=1e-4)  # angle (and yaw)


def _assert_steps_agree(w: StepBatch, c: StepBatch) -> None:
    _assert_obs_close(w.obs, c.obs)
    _assert_obs_close(w.final_obs, c.final_obs)
    np.testing.assert_allclose(w.terms, c.terms, atol=2e-3)
    np.testing.assert_allclose(w.power, c.power, rtol=1e-3, atol=1e-2)
    np.testing.assert_allclose(w.qpos, c.qpos, atol=1e-4)
    for name in FLAGS:
        np.testing.assert_array_equal(getattr(w, name), getattr(c, name), err_msg=name)


def _no_contacts(c: SerialVectorEnv) -> bool:
    return all(e.data.ncon == 0 for e in c.envs)


@pytest.mark.parametrize("task, smoothness", [(1, 0.7), (3, 1.0)])
def test_no_contact_steps_equal_c(task: int, smoothness: float) -> None:
    w, c = _pair(4, task=task, smoothness=smoothness, hl_period=1)
    try:
        seeds = [11, 12, 13, 14]
        _assert_obs_close(w.reset(seeds), c.reset(seeds))
        np.testing.assert_allclose(w.terrain_offset, [e.terrain_offset for e in c.envs])
        rng = np.random.default_rng(3)
        for _ in range(2):  # the robot starts in the air; the feet land at about step 3
            a = rng.uniform(-1.2, 1.2, size=(4, 8))  # beyond the limits: clipping too
            bw, bc = w.step(a), c.step(a)
            assert _no_contacts(c)
            _assert_steps_agree(bw, bc)
        assert bw.hl_decision.all()  # hl_period 1: a window closes every step
        np.testing.assert_allclose(w.qpos([2, 0]), c.qpos([2, 0]), atol=1e-4)
    finally:
        w.close()


def test_success_timeout_and_auto_reset_equal_c() -> None:
    near = replace(TASKS[1], target_range=(0.0, 0.2))  # the target within reach at once
    w, c = _pair(3, task=1, smoothness=0.8, task_config=near)
    short = replace(TASKS[1], max_steps=2)
    w2, c2 = _pair(3, task=1, smoothness=0.8, task_config=short, bootstrap_timeouts=True)
    try:
        _assert_obs_close(w.reset([1, 2, 3]), c.reset([1, 2, 3]))
        a = np.zeros((3, 8))
        bw, bc = w.step(a), c.step(a)
        assert bc.success.all() and bc.terminated.all()
        _assert_steps_agree(bw, bc)  # bonus 0.2 (300 - 1); obs of the next episode
        _assert_obs_close(w2.reset([4, 5, 6]), c2.reset([4, 5, 6]))
        for _ in range(2):
            bw, bc = w2.step(a), c2.step(a)
            _assert_steps_agree(bw, bc)
        assert bc.truncated.all() and not bc.terminated.any()
    finally:
        w.close()
        w2.close()


def test_ensemble_with_contacts_agrees_statistically() -> None:
    """32 random-control episodes on rough ground: torso height, displacement and episode
    length match C (measured: dz -0.004 m, d(displacement) +0.10 m; stock mujoco-warp
    without the margin workaround sinks ~3 cm and walks about half as far)."""
    n, steps = 32, 60
    cfg = replace(TASKS[1], max_steps=40)
    out = {}
    for name, vec in zip(("warp", "c"), _pair(n, task=1, smoothness=0.6, task_config=cfg),
                         strict=True):
        vec.reset(list(range(100, 100 + n)))
        start = vec.qpos(range(n))[:, :2]
        rng = np.random.default_rng(7)
        z, lengths, first_end = [], [], {}
        for _ in range(steps):
            b = vec.step(rng.uniform(-1, 1, size=(n, 8)))
            z.append(b.qpos[:, 2])
            done = b.terminated | b.truncated
            lengths += b.length[done].tolist()
            for i in np.flatnonzero(done):
                first_end.setdefault(int(i), b.qpos[i, :2])
        vec.close()
        disp = [np.linalg.norm(xy - start[i]) for i, xy in first_end.items()]
        out[name] = (np.mean(np.array(z)[10:]), np.mean(disp), np.mean(lengths), len(lengths))
    (zw, dw, lw, nw), (zc, dc, lc, nc) = out["warp"], out["c"]
    assert nw >= n and nc >= n
    assert abs(zw - zc) < 0.02, out
    assert abs(dw - dc) < 0.35, out
    assert abs(lw - lc) < 3.0, out


def test_margin_workaround_check() -> None:
    check = W.hfield_margin_check()
    assert check.margin == pytest.approx(0.02)
    assert check.offset == pytest.approx(-1.5 * 0.02, abs=1e-3)  # the known mujoco-warp offset
    assert check.workaround_error < 1e-4
    W.classify_margin_offset(-0.03, 0.02)
    with pytest.raises(W.HfieldMarginFixed, match="remove it"):
        W.classify_margin_offset(0.0, 0.02)  # what a fixed mujoco-warp would measure
    with pytest.raises(W.WarpError, match="unexpected"):
        W.classify_margin_offset(-0.01, 0.02)
    model, raise_z = W.without_floor_margin(AntTaskEnv(task=1).model)
    assert raise_z == pytest.approx(0.02) and W.floor_margin(model) == 0.0
    assert W.without_floor_margin(AntTaskEnv(task=3).model)[1] == 0.0  # maze pairs: margin 0


def test_subset_step_leaves_other_worlds_alone() -> None:
    w = W.WarpVectorEnv(3, task=1, smoothness=1.0)
    try:
        w.reset([1, 2, 3])
        before = w.qpos([0, 1, 2])
        b = w.step(np.full((1, 8), 0.5), ids=[1])
        after = w.qpos([0, 1, 2])
        np.testing.assert_array_equal(after[[0, 2]], before[[0, 2]])
        assert not np.allclose(after[1], before[1])
        assert b.obs.shape == (1, 46) and b.length.tolist() == [1]
        assert w.step(np.zeros((3, 8))).length.tolist() == [1, 2, 1]
        with pytest.raises(ValueError, match="shape"):
            w.step(np.zeros((2, 8)))
        with pytest.raises(ValueError, match="finite"):
            w.step(np.full((3, 8), np.nan))
    finally:
        w.close()


def test_buffer_overflow_is_an_error() -> None:
    w = W.WarpVectorEnv(2, task=1, smoothness=1.0, settings=W.WarpSettings(nconmax=1))
    try:
        w.reset([1, 2])
        with pytest.raises(W.WarpOverflow, match="nconmax"):
            for _ in range(10):  # the feet land at about step 3
                w.step(np.zeros((2, 8)))
    finally:
        w.close()


def test_settings_are_validated() -> None:
    with pytest.raises(ValueError, match="device"):
        W.WarpSettings(device="tpu")
    with pytest.raises(ValueError, match="nconmax"):
        W.WarpSettings(nconmax=0)
    with pytest.raises(ValueError, match="cuda_graph"):
        W.WarpSettings(cuda_graph="yes")  # type: ignore[arg-type]
    wp, _ = W.warp_modules(W.WarpSettings())
    if not wp.is_cuda_available():
        with pytest.raises(W.WarpUnavailable, match="CUDA"):
            W.WarpVectorEnv(1, settings=W.WarpSettings(device="cuda"))


def test_step_tensors_stay_on_the_device_and_match_step() -> None:
    import torch as th

    short = replace(TASKS[1], max_steps=2)  # an auto-reset on the second step
    a, b = (W.WarpVectorEnv(2, task=1, task_config=short) for _ in range(2))
    try:
        a.reset([5, 6])
        b.reset([5, 6])
        dev = a.task.device
        rng = np.random.default_rng(0)
        for _ in range(2):
            act = rng.uniform(-1, 1, size=(2, 8))
            host = a.step(act)
            on_dev = b.step_tensors(th.as_tensor(act, device=dev))
            for name, t in vars(on_dev).items():
                assert t.device == dev, name
            assert on_dev.obs.dtype == th.float64 and on_dev.length.dtype == th.int64
            back = on_dev.to_host()
            for name, v in vars(host).items():
                np.testing.assert_array_equal(getattr(back, name), v, err_msg=name)
                assert getattr(back, name).dtype == v.dtype, name
        assert host.truncated.any() or host.terminated.any()
    finally:
        a.close()
        b.close()
