"""The device-resident pack rollout (``rollout: device``) computes what the host loop does.

On C MuJoCo (numpy batches as CPU tensors) with the host loop's noise order, its buffers,
normalisers and episode metrics equal the host loop's over two collects with an update in
between (episode ends, timeouts bootstrapped, tau windows and a decision pending across the
cut); with its own noise order a run collects and updates the same alone and in a pack;
the option is recorded in the run's config; a short pack trains on Warp's CPU device.
"""

from __future__ import annotations

import json
from collections.abc import Iterator
from pathlib import Path

import numpy as np
import pytest
import torch as th

from worker.agents.ppo.packed import StackedTrainer, can_stack
from worker.cli import main
from worker.config.train import TrainConfig, pack_key
from worker.engine.build import make_env
from worker.engine.device_rollout import DevicePackRollout, Noise
from worker.engine.pack import train, train_pack
from worker.engine.rollout import PackRollout
from worker.engine.trainer import Trainer
from worker.errors import ConfigError, TrainingError
from worker.sim import rewards as R
from worker.sim import warp_env as W
from worker.sim.backends import make_env_batch

pytestmark = pytest.mark.slow

E = 2


@pytest.fixture(autouse=True)
def _one_thread() -> Iterator[None]:
    """One torch thread, as a run's default ``torch_threads`` (many threads on a loaded
    2-core machine make the small matmuls 10 x slower)."""
    before = th.get_num_threads()
    th.set_num_threads(1)
    yield
    th.set_num_threads(before)


def _cfg(arch: str, seed: int, t: int, **kw: object) -> TrainConfig:
    return TrainConfig.from_dict({"task": 1, "arch": arch, "seed": seed, "total_steps": 10**6,
                                  "batch_size": E * t, "minibatch_size": 64, "epochs": 1,
                                  "n_envs": E, "bootstrap_timeouts": True, **kw}).resolve()


def _pack(tmp: Path, arch: str, seeds: tuple[int, ...], t: int, device: bool,
          noise: Noise = "batch", **kw: object) -> tuple[list[Trainer], PackRollout]:
    cfgs = [_cfg(arch, s, t, **kw) for s in seeds]
    trainers = [Trainer(c, tmp / str(c.seed)) for c in cfgs]
    vec = make_env_batch([lambda c=c: make_env(c) for c in cfgs for _ in range(E)])
    runs = [tr.rollout for tr in trainers]
    rollout = (DevicePackRollout(runs, vec, E, t, bootstrap=True, noise=noise) if device
               else PackRollout(runs, vec, E, t))
    rollout.reset([tr.seed_base for tr in trainers])
    return trainers, rollout


def _same_buffers(a: Trainer, b: Trainer, tol: float) -> None:
    for name, lv in a.levels.items():
        ba, bb = lv.learner.rollout_buffer, b.levels[name].learner.rollout_buffer
        assert np.array_equal(ba.closed_counts(), bb.closed_counts()), name
        xa, xb = ba.training_batch(), bb.training_batch()
        for field, x, y in zip(xa._fields, xa, xb, strict=True):
            assert x.shape == y.shape, (name, field)
            assert th.allclose(x, y, rtol=tol, atol=tol), (name, field)
        ra, rb = lv.learner.obs_rms, b.levels[name].learner.obs_rms
        assert ra.count == rb.count, name
        assert np.allclose(ra.mean, rb.mean, rtol=tol, atol=tol), name
        assert np.allclose(ra.var, rb.var, rtol=tol, atol=tol), name


@pytest.mark.parametrize(("arch", "task"), [("dec", 1), ("cd", 1), ("dd", 3), ("cen", 3)])
def test_the_device_loop_equals_the_host_loop(tmp_path: Path, arch: str, task: int) -> None:
    # Task 1, 153 steps per env: the second batch crosses the 300-step time limit
    # (bootstrapped timeouts) and cuts a tau-window (5 steps), so a decision is pending
    # across the cut. Task 3 (recurrent flat and high levels, maze subgoals): 43 steps.
    t = 153 if task == 1 else 43
    host_t, host = _pack(tmp_path / "h", arch, (0, 1), t, device=False, task=task)
    dev_t, dev = _pack(tmp_path / "d", arch, (0, 1), t, device=True, noise="step",
                       task=task)
    assert isinstance(dev, DevicePackRollout)
    seen = [0.0, 0.0]
    for it in range(2):
        host.collect()
        dev.collect()
        for k, (a, b) in enumerate(zip(host_t, dev_t, strict=True)):
            _same_buffers(a, b, 1e-6)
            for name, lv in a.levels.items():  # the rewards the advantages came from
                buf = lv.learner.rollout_buffer
                ti, ei = buf.valid_indices()
                theirs = dev.levels[name].rewards[k][th.from_numpy(ti), th.from_numpy(ei)]
                assert np.allclose(buf.rewards[ti, ei], theirs.numpy(), atol=1e-6), name
            if R.HIGH in a.levels:
                pending = a.levels[R.HIGH].learner.rollout_buffer.pending
                assert np.array_equal(pending, dev.levels[R.HIGH].pending[k].numpy())
            sa, sb = a.tracker.summary(), b.tracker.summary()
            assert sa.keys() == sb.keys()
            for key, value in sa.items():
                assert sb[key] == pytest.approx(value, rel=1e-9, abs=1e-9), key
            seen[k] += sa["episodes"]
            assert a.physics_steps == b.physics_steps == (it + 1) * t * E
            for name, lv in a.levels.items():  # recurrent states carried across the cut
                for x, y in zip(lv.states or (), b.levels[name].states or (), strict=True):
                    assert th.allclose(x, y, rtol=1e-6, atol=1e-6), name
        if arch in ("cd", "dd"):  # the cut fell inside a window: carried over
            assert dev.levels[R.HIGH].pending.any()
        for a, b in zip(host_t, dev_t, strict=True):
            a.update()
            b.update()
            for name, lv in a.levels.items():
                pa = lv.learner.policy.state_dict()
                pb = b.levels[name].learner.policy.state_dict()
                for key, value in pa.items():
                    assert th.allclose(value, pb[key], rtol=1e-5, atol=1e-6), (name, key)
        host.sync()
        dev.sync()
    if task == 1:
        assert min(seen) >= E  # every env ended an episode (a fall or the time limit)


@pytest.mark.parametrize("freeze_rms", [True, False])
def test_a_frozen_low_level_task_2_equals_the_host_loop(tmp_path: Path,
                                                        freeze_rms: bool) -> None:
    # Task 2 with a transferred, frozen low level (llc_from): only the high level learns;
    # the low level's normaliser learns unless freeze_llc_normalizer.
    src = tmp_path / "src"
    assert train(_cfg("cd", 5, 4, total_steps=8), src).status == "finished"
    kw = {"task": 2, "llc_from": str(src), "freeze_llc_normalizer": freeze_rms}
    t = 48
    host_t, host = _pack(tmp_path / "h", "cd", (0, 1), t, device=False, **kw)
    dev_t, dev = _pack(tmp_path / "d", "cd", (0, 1), t, device=True, noise="step", **kw)
    loaded = [tr.levels[R.LOW].learner.obs_rms.count for tr in dev_t]  # the source's
    for _ in range(2):
        host.collect()
        dev.collect()
        for a, b in zip(host_t, dev_t, strict=True):
            assert not b.levels[R.LOW].learner.trainable.any()
            assert b.levels[R.LOW].learner.rollout_buffer.size() == 0
            _same_buffers(a, b, 1e-6)
            assert a.tracker.summary() == pytest.approx(b.tracker.summary())
            a.update()
            b.update()
        host.sync()
        dev.sync()
    low = [tr.levels[R.LOW].learner.obs_rms.count for tr in dev_t]
    assert low == (loaded if freeze_rms else [c + 2 * t * E for c in loaded])


@pytest.mark.parametrize(("arch", "task"), [("cd", 1), ("dd", 3)])
def test_a_run_collects_and_updates_the_same_alone_and_in_a_pack(tmp_path: Path, arch: str,
                                                                 task: int) -> None:
    t = 40
    alone_t, alone = _pack(tmp_path / "a", arch, (1,), t, device=True, task=task)
    pack_t, pack = _pack(tmp_path / "p", arch, (0, 1, 2), t, device=True, task=task)
    alone.collect()
    pack.collect()
    _same_buffers(alone_t[0], pack_t[1], 0.0)  # bit-identical
    assert pack_t[0].levels[R.LOW].learner.rollout_buffer.training_batch().actions.ne(
        pack_t[1].levels[R.LOW].learner.rollout_buffer.training_batch().actions).any()
    alone_t[0].update()
    for name in pack_t[0].levels:  # as the pack's iteration: stacked where it can
        learners = [tr.levels[name].learner for tr in pack_t]
        if can_stack(learners):
            StackedTrainer(learners).train()
        else:
            for learner in learners:
                learner.train()
    for name, lv in alone_t[0].levels.items():
        mine = lv.learner.policy.state_dict()
        theirs = pack_t[1].levels[name].learner.policy.state_dict()
        for key, value in mine.items():
            assert th.allclose(value, theirs[key], rtol=1e-5, atol=1e-7), (name, key)


def test_the_batch_noise_is_each_steps_own_standard_normal(tmp_path: Path) -> None:
    # The training noise order: the actions' standardised noise, recovered from the
    # buffer, is N(0, 1) and fresh at every step of every env.
    trainers, pack = _pack(tmp_path, "dec", (0, 1), 64, device=True)
    pack.collect()
    for tr in trainers:
        learner = tr.levels[R.FLAT].learner
        batch = learner.rollout_buffer.training_batch()  # env-major: env 0's steps first
        with th.no_grad():
            mean, log_std, _ = learner.policy.evaluate_group_major(
                batch.observations.transpose(0, 1))
        eps = (batch.actions.transpose(0, 1) - mean) / log_std.exp()  # (G, N, A)
        assert abs(float(eps.mean())) < 0.05 and abs(float(eps.std()) - 1.0) < 0.05
        assert not th.isclose(eps[:, :-1], eps[:, 1:]).all(-1).any()  # no draw reused


def test_runs_leave_a_device_pack(tmp_path: Path) -> None:
    trainers, pack = _pack(tmp_path, "dec", (0, 1, 2), 20, device=True)
    alone_t, alone = _pack(tmp_path / "a", "dec", (2,), 20, device=True)
    for _ in range(2):
        pack.collect()
        alone.collect()
    pack.set_active([2])  # runs 0 and 1 left: run 2 goes on with its episodes in flight
    pack.collect()
    alone.collect()
    _same_buffers(alone_t[0], trainers[2], 0.0)


def test_the_rollout_option_is_recorded(tmp_path: Path,
                                        capsys: pytest.CaptureFixture[str]) -> None:
    old = TrainConfig.from_dict({"task": 1, "arch": "dec"}).resolve()  # an old config.json
    assert old.rollout == "host"
    dev = TrainConfig.from_dict({"task": 1, "arch": "dec", "rollout": "device"}).resolve()
    assert pack_key(dev) != pack_key(old)  # other noise: never one pack, never resumed
    with pytest.raises(ConfigError, match="rollout must be one of host, device"):
        TrainConfig.from_dict({"task": 1, "arch": "dec", "rollout": "gpu"}).resolve()
    out = tmp_path / "run"
    code = main(["train", "--task", "1", "--arch", "dec", "--seed", "3", "--steps", "8",
                 "--batch-size", "8", "--minibatch-size", "4", "--epochs", "1",
                 "--n-envs", "2", "--rollout", "device", "--out", str(out)])
    assert code == 0, capsys.readouterr()
    assert json.loads((out / "config.json").read_text())["rollout"] == "device"
    assert len((out / "metrics.jsonl").read_text().splitlines()) == 1
    cfg = {"task": 1, "arch": "dec", "seed": 3, "batch_size": 8, "minibatch_size": 4,
           "epochs": 1, "n_envs": 2}
    resumed = train_pack([TrainConfig.from_dict({**cfg, "total_steps": 16,
                                                 "rollout": "device"})], [out])
    assert [(r.status, r.steps) for r in resumed] == [("finished", 16)]
    with pytest.raises(TrainingError, match="rollout"):  # a run keeps its loop
        train_pack([TrainConfig.from_dict({**cfg, "total_steps": 24})], [out])


@pytest.mark.skipif(W.available() is not None, reason=str(W.available()))
def test_a_short_device_pack_trains_on_warp_cpu(tmp_path: Path) -> None:
    kw = {"task": 1, "arch": "cd", "batch_size": 16, "minibatch_size": 8, "epochs": 1,
          "n_envs": 2, "bootstrap_timeouts": True, "backend": "warp", "rollout": "device"}
    cfgs = [TrainConfig.from_dict({**kw, "seed": s, "total_steps": 32}) for s in (0, 1)]
    dirs = [tmp_path / f"s{s}" for s in (0, 1)]
    results = train_pack(cfgs, dirs)
    assert [(r.status, r.steps) for r in results] == [("finished", 32)] * 2
    for d in dirs:
        stored = json.loads((d / "config.json").read_text())
        assert (stored["backend"], stored["rollout"]) == ("warp", "device")
        lines = [json.loads(x)["metrics"] for x in (d / "metrics.jsonl").read_text(
            ).splitlines()]
        assert len(lines) == 2
        assert all(np.isfinite(v) for m in lines for v in m.values())
