"""The three task environments: API, observations, rewards, terminations, seeding."""

from __future__ import annotations

import math
import warnings

import gymnasium
import mujoco
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env as gym_check_env
from stable_baselines3.common.env_checker import check_env as sb3_check_env

import worker.sim  # noqa: F401  (registers the ids)
from worker.sim import constants as C
from worker.sim import rewards as R
from worker.sim.constants import TASK_IDS
from worker.sim.envs import AntTaskEnv

IDS = list(TASK_IDS.values())


def _env(task: int = 1, **kw: object) -> AntTaskEnv:
    env = gymnasium.make(TASK_IDS[task], **kw).unwrapped
    assert isinstance(env, AntTaskEnv)
    return env


@pytest.mark.parametrize("env_id", IDS)
@pytest.mark.parametrize("smoothness", [1.0, 0.6])
def test_env_checkers(env_id: str, smoothness: float) -> None:
    env = gymnasium.make(env_id, smoothness=smoothness)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        gym_check_env(env.unwrapped, skip_render_check=True)
        sb3_check_env(env.unwrapped, warn=False)
    obs, info = env.reset(seed=0)
    assert obs.shape == ((47,) if env_id.endswith("Maze-v0") else (46,))
    for _ in range(3):
        obs, r, term, trunc, info = env.step(env.action_space.sample())
        assert np.isfinite(obs).all() and math.isfinite(r)
        assert set(info["reward_terms"]) == set(R.TERM_NAMES)
        for key in ("target_xy", "distance", "success", "power"):
            assert key in info


def test_bad_arguments_name_the_argument() -> None:
    with pytest.raises(ValueError, match="smoothness"):
        gymnasium.make(TASK_IDS[1], smoothness=1.5)
    with pytest.raises(ValueError, match="smoothness"):
        gymnasium.make(TASK_IDS[1], smoothness=float("nan"))
    with pytest.raises(ValueError, match="hl_period"):
        gymnasium.make(TASK_IDS[1], hl_period=0)
    with pytest.raises(gymnasium.error.Error, match="Navigat"):
        gymnasium.make("hddrl/Navigat-v0")
    env = _env()
    env.reset(seed=0)
    with pytest.raises(ValueError, match="action must have shape"):
        env.step(np.zeros(7))
    with pytest.raises(ValueError, match="action must be finite"):
        env.step(np.full(8, np.nan))


def test_observation_equals_mujoco_state() -> None:
    env = _env(3, smoothness=0.8)
    env.reset(seed=1)
    obs, *_ = env.step(np.linspace(-2, 2, 8))
    d = env.data
    np.testing.assert_array_equal(obs[0:3], d.qpos[0:3])
    np.testing.assert_array_equal(obs[3:7], d.qpos[3:7])
    np.testing.assert_array_equal(obs[7:15], d.qpos[7:15])
    np.testing.assert_array_equal(obs[15:21], d.qvel[0:6])
    np.testing.assert_array_equal(obs[21:29], d.qvel[6:14])
    np.testing.assert_allclose(obs[29:37], d.qfrc_smooth[6:14] + d.qfrc_constraint[6:14])
    np.testing.assert_array_equal(obs[37:45], np.clip(np.linspace(-2, 2, 8), -1, 1))
    w, x, y, z = d.qpos[3:7]
    rot = np.zeros(9)
    mujoco.mju_quat2Mat(rot, d.qpos[3:7])
    yaw = math.atan2(rot[3], rot[0])
    assert obs[46] == pytest.approx(yaw)
    theta = math.atan2(0.0 - d.qpos[1], -3.0 - d.qpos[0]) - yaw
    theta = (theta + math.pi) % (2 * math.pi) - math.pi
    assert obs[45] == pytest.approx(theta)


def test_reset_distribution() -> None:
    env = _env(1)
    for seed in range(20):
        obs, info = env.reset(seed=seed)
        assert abs(obs[0]) <= 0.1 and abs(obs[1]) <= 0.1
        assert 0.65 <= obs[2] <= 0.85
        assert obs[4] == 0.0 and obs[5] == 0.0  # pure yaw quaternion
        assert np.linalg.norm(obs[3:7]) == pytest.approx(1.0)
        assert 0.5 <= info["distance"] <= 5.0
        np.testing.assert_array_equal(obs[37:45], 0.0)
        np.testing.assert_array_equal(env.model.body_pos[env._ids_goal][:2], info["target_xy"])
    env2 = _env(2)
    dists = [env2.reset(seed=s)[1]["distance"] for s in range(50)]
    assert max(dists) > 5.0 and all(0.5 <= x <= 10.0 for x in dists)
    env3 = _env(3)
    obs, info = env3.reset(seed=0)
    assert abs(obs[0]) <= 0.1 and abs(obs[1] + 6) <= 0.1
    np.testing.assert_array_equal(info["target_xy"], [-3.0, 0.0])


def test_reward_terms_and_power_by_hand() -> None:
    env = _env(1)
    env.reset(seed=2)
    xy0 = env.data.qpos[:2].copy()
    action = np.array([0.3, -0.2, 1.5, 0.1, -0.4, 0.9, 0.0, -1.7])
    obs, reward, term, trunc, info = env.step(action)
    a = np.clip(action, -1, 1)
    xy1 = env.data.qpos[:2]
    g = env.target_xy
    v = (xy1 - xy0) / 0.05
    direction = (g - xy1) / np.linalg.norm(g - xy1)
    terms = info["reward_terms"]
    assert terms["velocity"] == pytest.approx(float(v @ direction))
    # Actuator order is FR, FL, HL, HR, hip then ankle: one term per motor.
    for i, label in enumerate(("FR_hip", "FR_ankle", "FL_hip", "FL_ankle", "HL_hip",
                               "HL_ankle", "HR_hip", "HR_ankle")):
        assert terms[f"ctrl_cost_{label}"] == pytest.approx(-0.05 * a[i] ** 2)
    assert reward == pytest.approx(float(v @ direction) - 0.05 * float(a @ a))
    ctrl_joint = np.roll(a, -2)
    assert info["power"] == pytest.approx(float(np.abs(ctrl_joint * env.data.qvel[6:14]).sum()))
    # Per-leg routing: (v + B) / 4 - own cost.
    leg = R.level_reward(terms, 1, R.LOW, C.LEG_ACTION_SLICE["HL"], 4)
    assert leg == pytest.approx(float(v @ direction) / 4 - 0.05 * (a[4] ** 2 + a[5] ** 2))
    # Per-joint routing (issue 20.8): the HL ankle pays its own motor's cost only.
    ankle = R.level_reward(terms, 1, R.FLAT, slice(5, 6), 8)
    assert ankle == pytest.approx(float(v @ direction) / 8 - 0.05 * a[5] ** 2)


def _place(env: AntTaskEnv, x: float, y: float, z: float = 0.6) -> None:
    env.data.qpos[0:3] = (x, y, z)
    env.data.qvel[:] = 0.0
    mujoco.mj_forward(env.model, env.data)
    env._xy = env.data.qpos[:2].copy()


def test_success_terminates_with_bonus() -> None:
    env = _env(1)
    env.reset(seed=3)
    env.target_xy = env.data.qpos[:2].copy()
    obs, reward, term, trunc, info = env.step(np.zeros(8))
    assert info["success"] and term and not trunc
    assert info["reward_terms"]["success_bonus"] == pytest.approx(0.2 * (300 - 1))
    assert info["reward_terms"]["hl_success_bonus"] == pytest.approx(0.02 * (300 - 1))
    env2 = _env(2)
    env2.reset(seed=3)
    for _ in range(9):
        env2.step(np.zeros(8))
    env2.target_xy = env2.data.qpos[:2].copy()
    _, reward2, term2, _, info2 = env2.step(np.zeros(8))
    assert term2 and reward2 == pytest.approx(1 - 10 / 1000)


def test_falling_terminates() -> None:
    env = _env(1)
    env.reset(seed=4)
    _place(env, 0.0, 0.0, 1.6)
    _, _, term, _, info = env.step(np.zeros(8))
    assert term and info["fell"] and not info["success"]


@pytest.mark.parametrize("bootstrap", [False, True])
def test_time_limit(bootstrap: bool) -> None:
    env = _env(1, bootstrap_timeouts=bootstrap)
    env.reset(seed=5)
    env.target_xy = np.array([50.0, 50.0])
    for t in range(1, 301):
        _, _, term, trunc, info = env.step(np.zeros(8))
        if t < 300:
            assert not (term or trunc)
    assert info["timeout"]
    assert (term, trunc) == ((False, True) if bootstrap else (True, False))


def test_hl_windows() -> None:
    env = _env(1)
    _, info = env.reset(seed=6)
    assert info["hl_decision"]
    decisions = []
    for _ in range(12):
        _, _, _, _, info = env.step(np.zeros(8))
        decisions.append(info["hl_decision"])
    assert decisions == [False] * 4 + [True] + [False] * 4 + [True] + [False, False]


def test_maze_walls_block() -> None:
    env = _env(3)
    env.reset(seed=7)
    _place(env, 0.0, -6.0)
    lowest = 0.0
    for _ in range(40):
        env.data.qvel[1] = -4.0  # keep pushing south, into the wall at y = -9
        env.step(np.zeros(8))
        lowest = min(lowest, float(env.data.qpos[1]))
    assert lowest > -7.5  # the wall face
    # The same push on the open Task-1 floor goes far beyond.
    free = _env(1)
    free.reset(seed=7)
    _place(free, 0.0, -6.0)
    for _ in range(40):
        free.data.qvel[1] = -4.0
        free.step(np.zeros(8))
    assert free.data.qpos[1] < -9.0


def test_maze_subgoals() -> None:
    env = _env(3)
    env.reset(seed=8)
    _place(env, 6.0, -6.0)
    _, r, term, _, info = env.step(np.zeros(8))
    assert r == 1.0 and info["reward_terms"]["subgoal"] == 1.0 and info["hl_decision"] and not term
    _, r, *_ = env.step(np.zeros(8))
    assert r == 0.0  # pays once
    _place(env, 6.0, 0.0)
    _, r, term, _, info = env.step(np.zeros(8))
    assert r == 1.0 and not term
    _place(env, -3.0, 0.0)
    _, r, term, _, info = env.step(np.zeros(8))
    assert r == 1.0 and term and info["success"]
    env.reset(seed=8)  # re-armed
    _place(env, 6.0, -6.0)
    assert env.step(np.zeros(8))[1] == 1.0


@pytest.mark.parametrize("task", [1, 3])
def test_seeds_reproduce_everything(task: int) -> None:
    a, b = _env(task, smoothness=0.7), _env(task, smoothness=0.7)
    oa, ia = a.reset(seed=11)
    ob, ib = b.reset(seed=11)
    np.testing.assert_array_equal(oa, ob)
    np.testing.assert_array_equal(ia["target_xy"], ib["target_xy"])
    np.testing.assert_array_equal(a.model.hfield_data, b.model.hfield_data)
    rng = np.random.default_rng(0)
    for _ in range(20):
        act = rng.uniform(-1, 1, 8)
        np.testing.assert_array_equal(a.step(act)[0], b.step(act)[0])
    oc, _ = b.reset(seed=12)
    assert not np.array_equal(oa, oc)
    assert not np.array_equal(a.model.hfield_data, b.model.hfield_data)


def test_resample_terrain_draws_each_reset() -> None:
    env = _env(1, smoothness=0.6, resample_terrain=True)
    env.reset(seed=0)
    first = env.model.hfield_data.copy()
    env.reset()
    assert not np.array_equal(first, env.model.hfield_data)
    fixed = _env(1, smoothness=0.6)
    fixed.reset(seed=0)
    first = fixed.model.hfield_data.copy()
    fixed.reset()
    np.testing.assert_array_equal(first, fixed.model.hfield_data)


def test_robot_stands_on_bumpy_terrain() -> None:
    env = _env(1, smoothness=0.6)
    env.reset(seed=9)
    for _ in range(40):
        env.step(np.zeros(8))
    ground = env.ground_height(float(env.data.qpos[0]), float(env.data.qpos[1]))
    # The torso rests above the local ground (stock rest height ~0.6 m on flat ground).
    assert 0.3 < env.data.qpos[2] - ground < 0.9
    # A downward ray from above hits the height field at the terrain height.
    geomid = np.zeros(1, dtype=np.int32)
    x, y = 3.3, -2.1
    dist = mujoco.mj_ray(env.model, env.data, np.array([x, y, 5.0]), np.array([0, 0, -1.0]),
                         None, 1, -1, geomid)
    assert 5.0 - dist == pytest.approx(env.ground_height(x, y), abs=0.02)
