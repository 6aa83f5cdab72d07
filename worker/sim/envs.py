"""The three tasks as Gymnasium environments (spec sections 3-5).

One class, :class:`AntTaskEnv`, parametrised by a frozen :class:`TaskConfig`; the
three registered ids differ only in that config. The env also keeps the high-level
window bookkeeping (period tau, window start position, subgoal-triggered decisions)
so that hierarchical architectures can read ``info["hl_decision"]`` and the
``window_progress`` term instead of re-deriving them.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace
from typing import Any, Final, NamedTuple

import gymnasium
import mujoco
import numpy as np
from gymnasium import spaces

from worker.sim import constants as C
from worker.sim import model as M
from worker.sim import rewards as R
from worker.sim import terrain

SUCCESS_RADIUS: Final = 0.25


@dataclass(frozen=True)
class Region:
    """Axis-aligned maze cell (edges included)."""

    x: tuple[float, float]
    y: tuple[float, float]

    def contains(self, px: float, py: float) -> bool:
        return self.x[0] <= px <= self.x[1] and self.y[0] <= py <= self.y[1]


class StepOutcome(NamedTuple):
    """One step of an env (:meth:`AntTaskEnv.advance`): ``step``'s values but the reward."""

    obs: np.ndarray
    terms: dict[str, float]
    """The reward terms (``info["reward_terms"]``)."""
    power: float
    terminated: bool
    truncated: bool
    success: bool
    fell: bool
    timeout: bool
    """Ended by the time limit alone."""
    hl_decision: bool
    t: int


def _cell_region(symbol: str) -> Region:
    (cx, cy) = M.maze_cells(symbol)[0]
    h = M.MAZE_SCALING / 2
    return Region((cx - h, cx + h), (cy - h, cy + h))


@dataclass(frozen=True)
class TaskConfig:
    """Everything that distinguishes the three tasks.

    Attributes:
        task: 1 (navigate, dense), 2 (seek, sparse) or 3 (maze).
        max_steps: time limit in environment steps (each = 5 physics steps of 0.01 s).
        target_range: (min, max) start-to-target distance; targets are drawn uniformly
            in the square [-max, max]^2 and rejected until the distance fits.
        sparse: success bonus form; dense weight (t_max - t), sparse weight (1 - t/t_max).
        bonus_weight: flat / low-level success bonus weight (Task 1: 0.2).
        hl_bonus_weight: high-level success bonus weight (Task 1: 0.02, Task 2: 1).
        ctrl_cost_weight: control cost weight per squared action (Task 1: 0.05).
        start_xy: nominal torso start position.
        maze: the Task-3 model, regions and subgoals.
    """

    task: int
    max_steps: int
    target_range: tuple[float, float] = (0.5, 5.0)
    sparse: bool = False
    bonus_weight: float = 0.2
    hl_bonus_weight: float = 0.02
    ctrl_cost_weight: float = 0.05
    start_xy: tuple[float, float] = (0.0, 0.0)
    maze: bool = False
    subgoal_regions: tuple[Region, ...] = field(default_factory=tuple)


TASKS: Final[dict[int, TaskConfig]] = {
    1: TaskConfig(task=1, max_steps=300),
    2: TaskConfig(task=2, max_steps=1000, target_range=(0.5, 10.0), sparse=True,
                  bonus_weight=1.0, hl_bonus_weight=1.0, ctrl_cost_weight=0.0),
    3: TaskConfig(task=3, max_steps=1600, sparse=True, bonus_weight=0.0, hl_bonus_weight=0.0,
                  ctrl_cost_weight=0.0, start_xy=M.maze_cells("r")[0], maze=True,
                  subgoal_regions=(_cell_region("f"), _cell_region("s"), _cell_region("g"))),
}
"""Per-task defaults (spec section 4)."""

MAZE_GOAL_XY: Final = M.maze_cells("g")[0]


def _validate_smoothness(value: object) -> float:
    try:
        return terrain.validate_smoothness(value)  # type: ignore[arg-type]
    except (TypeError, ValueError) as exc:
        raise ValueError(f"smoothness: {exc}") from None


def sample_target(rng: np.random.Generator, cfg: TaskConfig, start: np.ndarray) -> np.ndarray:
    """The episode's target: the maze goal, or uniform in the square [-max, max]^2 until
    its distance to ``start`` lies in ``cfg.target_range``."""
    if cfg.maze:
        return np.array(MAZE_GOAL_XY, dtype=np.float64)
    lo, hi = cfg.target_range
    while True:
        t = rng.uniform(-hi, hi, size=2)
        d = math.hypot(t[0] - start[0], t[1] - start[1])
        if lo <= d <= hi:
            return t


def initial_state(
    rng: np.random.Generator, cfg: TaskConfig, qpos0: np.ndarray
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(qpos, qvel, target) of a new episode, drawn from ``rng`` in the env's order.

    Shared by :class:`AntTaskEnv` and the batched backends so that one seed gives the same
    episode everywhere.
    """
    qpos = qpos0.copy()
    qpos[0], qpos[1] = cfg.start_xy
    qpos += rng.uniform(-C.RESET_NOISE, C.RESET_NOISE, size=C.NQ)
    yaw = rng.uniform(-math.pi, math.pi)
    qpos[3:7] = (math.cos(yaw / 2), 0.0, 0.0, math.sin(yaw / 2))
    qvel = C.RESET_NOISE * rng.standard_normal(C.NV)
    return qpos, qvel, sample_target(rng, cfg, qpos[:2])


class AntTaskEnv(gymnasium.Env[np.ndarray, np.ndarray]):
    """The heavy Ant on a height field, walking to a target (Tasks 1, 2) or through a maze (3).

    Args:
        task: 1, 2 or 3 (the registered ids pass it).
        smoothness: terrain smoothness in [0, 1]; 1.0 is exactly flat.
        resample_terrain: draw a fresh terrain at every reset (evaluation protocol);
            otherwise a terrain is drawn at the first reset and at every seeded reset.
        bootstrap_timeouts: report the time limit as ``truncated`` (SB3 then bootstraps)
            instead of the reference's terminal ``terminated``.
        hl_period: high-level period tau in environment steps.
        model_config: fidelity switches of the robot model.
        task_config: override the task's defaults (advanced).
    """

    metadata: dict[str, Any] = {"render_modes": []}  # noqa: RUF012

    def __init__(
        self,
        task: int = 1,
        smoothness: float = 1.0,
        resample_terrain: bool = False,
        bootstrap_timeouts: bool = False,
        hl_period: int = 5,
        model_config: M.ModelConfig | None = None,
        task_config: TaskConfig | None = None,
    ) -> None:
        if task not in TASKS:
            raise ValueError(f"task must be one of {sorted(TASKS)}, got {task!r}")
        if isinstance(hl_period, bool) or not isinstance(hl_period, int) or hl_period < 1:
            raise ValueError(f"hl_period must be a positive integer, got {hl_period!r}")
        self.cfg = task_config or TASKS[task]
        self.smoothness = _validate_smoothness(smoothness)
        self.resample_terrain = bool(resample_terrain)
        self.bootstrap_timeouts = bool(bootstrap_timeouts)
        self.hl_period = hl_period
        self.model_config = replace(model_config or M.ModelConfig(), maze=self.cfg.maze)
        """The robot model's configuration (what batched backends rebuild it from)."""
        self.model = M.build_model(self.model_config)
        self.data = mujoco.MjData(self.model)
        self._sampler = terrain.TerrainSampler()

        obs_dim = C.MAZE_OBS_DIM if self.cfg.maze else C.OBS_DIM
        self.observation_space = spaces.Box(-np.inf, np.inf, shape=(obs_dim,), dtype=np.float64)
        self.action_space = spaces.Box(-1.0, 1.0, shape=(C.NU,), dtype=np.float32)

        self._ids_goal = mujoco.mj_name2id(self.model, mujoco.mjtObj.mjOBJ_BODY, C.GOAL_BODY)
        self._ids_floor = mujoco.mj_name2id(self.model, mujoco.mjtObj.mjOBJ_GEOM, C.FLOOR_GEOM)
        self._hfield_id = mujoco.mj_name2id(self.model, mujoco.mjtObj.mjOBJ_HFIELD, C.HFIELD_NAME)
        self._marker_ids = [
            mujoco.mj_name2id(self.model, mujoco.mjtObj.mjOBJ_BODY, n)
            for n in C.MAZE_MARKER_BODIES
        ] if self.cfg.maze else []
        self._act_to_joint = np.array(C.ACTUATOR_TO_JOINT)
        self._obs = np.zeros(obs_dim)
        self._terrain_drawn = False
        self.terrain_offset = 0.0
        self.target_xy = np.zeros(2)
        self._target = [0.0, 0.0]
        self.t = 0
        self._xy = np.zeros(2)
        self._window_start = np.zeros(2)
        self._window_left = 0
        self._armed = [True, True, True]

    # ------------------------------------------------------------------ terrain
    def set_terrain(self, data: np.ndarray, offset: float) -> None:
        """Install height-field data (in [0, 1], row-major) and the floor's z offset."""
        adr = self.model.hfield_adr[self._hfield_id]
        n = terrain.NROW * terrain.NCOL
        self.model.hfield_data[adr : adr + n] = data
        self.model.geom_pos[self._ids_floor, 2] = offset
        self.terrain_offset = float(offset)

    def draw_terrain(self) -> None:
        """Draw a fresh terrain of the env's smoothness from its RNG."""
        adr = self.model.hfield_adr[self._hfield_id]
        out = self.model.hfield_data[adr : adr + terrain.NROW * terrain.NCOL]
        _, offset = self._sampler.sample(self.np_random, self.smoothness, out=out)
        self.model.geom_pos[self._ids_floor, 2] = offset
        self.terrain_offset = float(offset)
        self._terrain_drawn = True

    def ground_height(self, x: float, y: float) -> float:
        """Terrain surface height at (x, y), bilinear between grid points."""
        adr = self.model.hfield_adr[self._hfield_id]
        grid = self.model.hfield_data[adr : adr + terrain.NROW * terrain.NCOL].reshape(
            terrain.NROW, terrain.NCOL
        )
        c = (x + terrain.SIZE_X) / (2 * terrain.SIZE_X) * (terrain.NCOL - 1)
        r = (y + terrain.SIZE_Y) / (2 * terrain.SIZE_Y) * (terrain.NROW - 1)
        c0, r0 = math.floor(c), math.floor(r)
        fc, fr = c - c0, r - r0
        z = (
            grid[r0, c0] * (1 - fc) * (1 - fr) + grid[r0, c0 + 1] * fc * (1 - fr)
            + grid[r0 + 1, c0] * (1 - fc) * fr + grid[r0 + 1, c0 + 1] * fc * fr
        )
        return float(z) * terrain.ELEVATION_Z + self.terrain_offset

    # ---------------------------------------------------------------- episodes
    def reset(
        self, *, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[np.ndarray, dict[str, Any]]:
        super().reset(seed=seed)
        if self.smoothness != 1.0 and (
            self.resample_terrain or seed is not None or not self._terrain_drawn
        ):
            self.draw_terrain()
        m, d = self.model, self.data
        mujoco.mj_resetData(m, d)
        qpos, qvel, self.target_xy = initial_state(self.np_random, self.cfg, m.qpos0)
        d.qpos[:] = qpos
        d.qvel[:] = qvel
        self._target = self.target_xy.tolist()
        m.body_pos[self._ids_goal, :2] = self.target_xy
        if self.cfg.maze:
            for bid, sym in zip(self._marker_ids, "rfs", strict=True):
                m.body_pos[bid] = (*M.maze_cells(sym)[0], 0.0)
        mujoco.mj_forward(m, d)
        self.t = 0
        self._xy = d.qpos[:2].copy()
        self._armed = [True, True, True]
        self._window_start = self._xy.copy()
        self._window_left = self.hl_period
        obs = self._observe()
        info = {
            "target_xy": self.target_xy.copy(),
            "distance": self._distance(),
            "success": False,
            "hl_decision": True,
            "t": 0,
        }
        return obs, info

    def _distance(self) -> float:
        (tx, ty), (px, py) = self._target, self._xy
        return math.hypot(tx - px, ty - py)

    def _observe(self) -> np.ndarray:
        d, o = self.data, self._obs
        o[0:15] = d.qpos
        o[15:29] = d.qvel
        np.add(d.qfrc_smooth[6:14], d.qfrc_constraint[6:14], out=o[29:37])
        o[37:45] = d.ctrl
        px, py, _, w, x, y, z = o[0:7].tolist()
        yaw = math.atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z))
        theta = math.atan2(self._target[1] - py, self._target[0] - px) - yaw
        if theta >= math.pi:
            theta -= 2 * math.pi
        elif theta <= -math.pi:
            theta += 2 * math.pi
        o[45] = theta
        if self.cfg.maze:
            o[46] = yaw
        return o.copy()

    def _check_action(self, action: np.ndarray) -> np.ndarray:
        a = np.asarray(action, dtype=np.float64)
        if a.shape != (C.NU,):
            raise ValueError(f"action must have shape ({C.NU},), got {a.shape}")
        if not math.isfinite(a.sum()):
            raise ValueError(f"action must be finite, got {a.tolist()}")
        return np.minimum(np.maximum(a, -1.0), 1.0)

    def _subgoal_reward(self) -> tuple[float, bool, bool]:
        """(reward, entered a cell, reached the goal) for the current position."""
        if not self.cfg.maze:
            return 0.0, False, False
        px, py = self._xy
        reward, entered, goal = 0.0, False, False
        for k, region in enumerate(self.cfg.subgoal_regions):
            if self._armed[k] and region.contains(px, py):
                self._armed[k] = False
                reward += 1.0
                entered = True
                if k == 2:
                    goal = True
                else:  # visual only: sink the reached marker
                    self.model.body_pos[self._marker_ids[k + 1], 2] = -1.0
        return reward, entered, goal

    def step(self, action: np.ndarray) -> tuple[np.ndarray, float, bool, bool, dict[str, Any]]:
        out = self.advance(action)
        reward = R.level_reward(out.terms, self.cfg.task, R.FLAT, slice(0, C.NU), 1)
        info = {
            "target_xy": self.target_xy.copy(),
            "distance": self._distance(),
            "success": out.success,
            "fell": out.fell,
            "timeout": out.timeout,
            "power": out.power,
            "reward_terms": out.terms,
            "hl_decision": out.hl_decision,
            "t": out.t,
        }
        return out.obs, reward, out.terminated, out.truncated, info

    def advance(self, action: np.ndarray) -> StepOutcome:
        """One step, returning what a vector env uses (``step`` adds the flat reward and
        the info dict: the per-step Python is what keeps two physics threads apart)."""
        a = self._check_action(action)
        m, d, cfg = self.model, self.data, self.cfg
        d.ctrl[:] = a
        before = self._xy
        mujoco.mj_step(m, d, C.FRAME_SKIP)
        self.t += 1
        t = self.t
        after = d.qpos[:2].tolist()
        self._xy = after
        self._target = target = self.target_xy.tolist()

        subgoal, entered, reached_goal = self._subgoal_reward()
        success = reached_goal if cfg.maze else self._distance() < SUCCESS_RADIUS
        z = float(d.qpos[2])
        finite = math.isfinite(float(d.qpos.sum()) + float(d.qvel.sum()))
        fell = not (C.HEALTHY_Z[0] <= z <= C.HEALTHY_Z[1]) or not finite
        timeout = t >= cfg.max_steps
        ended = success or fell or timeout

        self._window_left -= 1
        window_end = self._window_left <= 0 or ended or entered
        progress = R.window_progress(self._window_start, after, target) if window_end else 0.0
        if window_end:
            self._window_start = after
            self._window_left = self.hl_period

        w = cfg.ctrl_cost_weight
        al = a.tolist()
        velocity = R.velocity_to_target(before, after, target, C.DT)
        bonus = R.success_bonus(success, t, cfg.max_steps, cfg.bonus_weight, cfg.sparse)
        terms = {
            R.VELOCITY: velocity,
            R.SUCCESS_BONUS: bonus,
            R.HL_SUCCESS_BONUS: R.success_bonus(success, t, cfg.max_steps,
                                                cfg.hl_bonus_weight, cfg.sparse),
            R.WINDOW_PROGRESS: progress,
            R.SUBGOAL: subgoal,
        }
        for name, i in R.CTRL_ACTUATOR.items():
            terms[name] = R.ctrl_cost(al[i], w)
        obs = self._observe()
        terminated = success or fell or (timeout and not self.bootstrap_timeouts)
        return StepOutcome(
            obs=obs, terms=terms, power=R.power(a[self._act_to_joint], d.qvel[6:14]),
            terminated=terminated, truncated=timeout and not terminated, success=success,
            fell=fell, timeout=timeout and not success and not fell,
            hl_decision=window_end and not ended, t=t)
