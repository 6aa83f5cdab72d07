"""The batched task logic (torch, any device) against the C env's own, on the same states.

C MuJoCo envs walk under random controls; their qpos / qvel / joint forces after every
step go through :class:`~worker.sim.task_batch.TaskState` and must give the env's
observations, reward terms, power and flags. Configs are shrunk so that successes,
falls, timeouts (terminal and truncated), window ends and maze subgoals all happen.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest
import torch as th

from worker.sim import rewards as R
from worker.sim import task_batch as TB
from worker.sim.envs import TASKS, AntTaskEnv, Region, TaskConfig

FLAGS = {"terminated": None, "truncated": None, "success": "success", "fell": "fell",
         "hl_decision": "hl_decision", "length": "t"}


def _configs() -> list[tuple[int, TaskConfig]]:
    sx, sy = TASKS[3].start_xy
    maze = replace(TASKS[3], max_steps=25, subgoal_regions=(
        Region((sx - 0.15, sx + 0.15), (sy - 0.15, sy + 0.15)),  # entered at the start
        Region((sx - 2.0, sx + 0.02), (sy - 2.0, sy + 2.0)),
        Region((sx + 0.03, sx + 2.0), (sy - 2.0, sy + 2.0))))
    return [(1, replace(TASKS[1], max_steps=20, target_range=(0.1, 0.5))),
            (2, replace(TASKS[2], max_steps=15, target_range=(0.1, 0.4))),
            (3, maze)]


@pytest.mark.parametrize("bootstrap", [False, True])
@pytest.mark.parametrize("task, cfg", _configs())
def test_batched_task_logic_equals_the_c_env(task: int, cfg: TaskConfig,
                                             bootstrap: bool) -> None:
    n, steps = 6, 45
    envs = [AntTaskEnv(task=task, task_config=cfg, hl_period=3, bootstrap_timeouts=bootstrap)
            for _ in range(n)]
    state = TB.TaskState(cfg, n, 3, bootstrap, device="cpu")
    cpu = th.device("cpu")
    obs = np.stack([e.reset(seed=40 + i)[0] for i, e in enumerate(envs)])
    state.start(th.arange(n), th.from_numpy(obs[:, :2]),
                th.from_numpy(np.stack([e.target_xy for e in envs])))

    def observed(rows: np.ndarray, ids: th.Tensor, ctrl: th.Tensor) -> np.ndarray:
        o = TB.observe(cfg, th.from_numpy(rows[:, :15]), th.from_numpy(rows[:, 15:29]),
                       th.from_numpy(rows[:, 29:37]), ctrl, state.target[ids])
        return o.numpy()

    np.testing.assert_allclose(observed(obs, th.arange(n), th.zeros(n, 8, dtype=th.float64)),
                               obs, rtol=0, atol=1e-12)
    rng = np.random.default_rng(task)
    seen = {k: 0 for k in ("success", "fell", "terminated", "truncated", "hl_decision",
                           "subgoal")}
    for _ in range(steps):
        ids = np.sort(rng.choice(n, size=int(rng.integers(1, n + 1)), replace=False))
        a = rng.uniform(-1.3, 1.3, size=(len(ids), 8))  # beyond the limits: clipping too
        res = [envs[i].step(a[k]) for k, i in enumerate(ids)]
        rows = np.stack([r[0] for r in res])
        at = TB.check_actions(a, len(ids), cpu)
        idt = th.from_numpy(ids)
        out = state.advance(idt, at, th.from_numpy(rows[:, :15]), th.from_numpy(rows[:, 15:29]))
        got = out.numpy()
        infos = [r[4] for r in res]
        want_terms = np.array([[inf["reward_terms"][k] for k in R.TERM_NAMES] for inf in infos])
        np.testing.assert_allclose(got["terms"], want_terms, rtol=1e-12, atol=1e-12)
        np.testing.assert_allclose(got["power"], [inf["power"] for inf in infos], rtol=1e-12)
        np.testing.assert_array_equal(got["terminated"], [r[2] for r in res])
        np.testing.assert_array_equal(got["truncated"], [r[3] for r in res])
        for name, key in FLAGS.items():
            if key is not None:
                np.testing.assert_array_equal(got[name], [inf[key] for inf in infos], name)
        np.testing.assert_allclose(observed(rows, idt, at), rows, rtol=0, atol=1e-12)
        for k in seen:
            seen[k] += int(want_terms[:, R.TERM_NAMES.index(R.SUBGOAL)].sum()) if k == "subgoal" \
                else int(got[k].sum())
        ended = ids[got["terminated"] | got["truncated"]]
        if ended.size:
            fresh = np.stack([envs[i].reset()[0] for i in ended])
            state.start(th.from_numpy(ended), th.from_numpy(fresh[:, :2]),
                        th.from_numpy(np.stack([envs[i].target_xy for i in ended])))
            np.testing.assert_allclose(
                observed(fresh, th.from_numpy(ended), th.zeros(len(ended), 8,
                                                              dtype=th.float64)),
                fresh, rtol=0, atol=1e-12)
    assert seen["hl_decision"] and seen["terminated"], seen
    assert seen["truncated" if bootstrap else "terminated"], seen
    if task == 3:
        assert seen["subgoal"] >= 2 and seen["success"], seen
    else:
        assert seen["success"], seen


def test_actions_are_checked() -> None:
    cpu = th.device("cpu")
    with pytest.raises(ValueError, match="shape"):
        TB.check_actions(np.zeros((2, 7)), 2, cpu)
    with pytest.raises(ValueError, match=r"rows \[1\]"):
        TB.check_actions(np.array([[0.0] * 8, [np.nan] + [0.0] * 7]), 2, cpu)
    a = TB.check_actions(th.full((1, 8), 2.0), 1, cpu)
    assert a.dtype == th.float64 and float(a.max()) == 1.0
