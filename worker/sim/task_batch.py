"""The task logic of :class:`~worker.sim.envs.AntTaskEnv`, batched over many worlds.

Everything an env computes around the physics (observations, reward terms, power,
success / fall / timeout, the high-level window bookkeeping and the Task-3 subgoals) for
E worlds at once, from the physics arrays of any backend. It mirrors ``AntTaskEnv.step``
term by term (tests check the two agree), so a batched simulation only has to supply
qpos, qvel and the joint forces.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from worker.sim import constants as C
from worker.sim import rewards as R
from worker.sim.envs import SUCCESS_RADIUS, TaskConfig

F64 = npt.NDArray[np.float64]
Bools = npt.NDArray[np.bool_]
Ints = npt.NDArray[np.int64]

_ACT_TO_JOINT = np.array(C.ACTUATOR_TO_JOINT)
_TERM = {name: k for k, name in enumerate(R.TERM_NAMES)}
_LEG_COLS = {"FL": slice(2, 4), "HL": slice(4, 6), "HR": slice(6, 8), "FR": slice(0, 2)}
"""Action columns (actuator order) of each leg's control cost, as AntTaskEnv.step."""


def observe(cfg: TaskConfig, qpos: F64, qvel: F64, joint_force: F64, ctrl: F64,
            target: F64) -> F64:
    """(E, D) observations (spec 5.1) from (E, 15) qpos, (E, 14) qvel, (E, 8) hinge forces
    (qfrc_smooth + qfrc_constraint), (E, 8) ctrl and (E, 2) targets."""
    e = qpos.shape[0]
    dim = C.MAZE_OBS_DIM if cfg.maze else C.OBS_DIM
    o = np.empty((e, dim))
    o[:, 0:15] = qpos
    o[:, 15:29] = qvel
    o[:, 29:37] = joint_force
    o[:, 37:45] = ctrl
    w, x, y, z = qpos[:, 3], qpos[:, 4], qpos[:, 5], qpos[:, 6]
    yaw = np.arctan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z))
    theta = np.arctan2(target[:, 1] - qpos[:, 1], target[:, 0] - qpos[:, 0]) - yaw
    theta = np.where(theta >= math.pi, theta - 2 * math.pi,
                     np.where(theta <= -math.pi, theta + 2 * math.pi, theta))
    o[:, 45] = theta
    if cfg.maze:
        o[:, 46] = yaw
    return o


def check_actions(actions: npt.ArrayLike, n: int) -> F64:
    """(n, 8) actions as float64, clipped to [-1, 1]; a clear error for a bad shape or NaN."""
    a = np.asarray(actions, dtype=np.float64)
    if a.shape != (n, C.NU):
        raise ValueError(f"actions must have shape ({n}, {C.NU}), got {a.shape}")
    if not np.isfinite(a).all():
        bad = np.flatnonzero(~np.isfinite(a).all(axis=1)).tolist()
        raise ValueError(f"actions must be finite; rows {bad} are not")
    return np.clip(a, -1.0, 1.0)


@dataclass
class Outcome:
    """What one env step gave, per world (the rows of the stepped worlds)."""

    terms: F64
    """(E, n_terms) reward terms in :data:`R.TERM_NAMES` order."""
    power: F64
    terminated: Bools
    truncated: Bools
    success: Bools
    fell: Bools
    hl_decision: Bools
    length: Ints


class TaskState:
    """Per-world episode state (step counter, last position, target, window, subgoals)."""

    def __init__(self, cfg: TaskConfig, n: int, hl_period: int, bootstrap_timeouts: bool) -> None:
        self.cfg = cfg
        self.n = n
        self.hl_period = hl_period
        self.bootstrap_timeouts = bootstrap_timeouts
        self.t = np.zeros(n, dtype=np.int64)
        self.xy = np.zeros((n, 2))
        self.target = np.zeros((n, 2))
        self.window_start = np.zeros((n, 2))
        self.window_left = np.full(n, hl_period, dtype=np.int64)
        self.armed = np.ones((n, 3), dtype=bool)
        regions = cfg.subgoal_regions
        self._lo = np.array([[r.x[0], r.y[0]] for r in regions]).reshape(-1, 2)
        self._hi = np.array([[r.x[1], r.y[1]] for r in regions]).reshape(-1, 2)

    def start(self, ids: Sequence[int] | Ints, xy: F64, target: F64) -> None:
        """New episodes in worlds ``ids`` starting at ``xy`` (after the reset's forward)."""
        self.t[ids] = 0
        self.xy[ids] = xy
        self.target[ids] = target
        self.window_start[ids] = xy
        self.window_left[ids] = self.hl_period
        self.armed[ids] = True

    def _subgoals(self, ids: Ints, xy: F64) -> tuple[F64, Bools, Bools]:
        e = len(ids)
        if not self.cfg.maze:
            return np.zeros(e), np.zeros(e, dtype=bool), np.zeros(e, dtype=bool)
        inside = ((xy[:, None, :] >= self._lo[None]) & (xy[:, None, :] <= self._hi[None])).all(2)
        hit = inside & self.armed[ids]
        self.armed[ids] &= ~hit
        reward: F64 = hit.sum(axis=1).astype(np.float64)
        entered: Bools = np.any(hit, axis=1)
        return reward, entered, hit[:, 2].copy()

    def advance(self, ids: Ints, a: F64, qpos: F64, qvel: F64) -> Outcome:
        """One env step of worlds ``ids`` with clipped actions ``a``; qpos / qvel after it."""
        cfg = self.cfg
        self.t[ids] += 1
        t = self.t[ids]
        before = self.xy[ids]
        after = qpos[:, :2]
        self.xy[ids] = after
        target = self.target[ids]

        subgoal, entered, reached = self._subgoals(ids, after)
        to_target = target - after
        dist = np.hypot(to_target[:, 0], to_target[:, 1])
        success = reached if cfg.maze else dist < SUCCESS_RADIUS
        z = qpos[:, 2]
        finite = np.isfinite(qpos.sum(axis=1) + qvel.sum(axis=1))
        with np.errstate(invalid="ignore"):
            fell = ~((z >= C.HEALTHY_Z[0]) & (z <= C.HEALTHY_Z[1])) | ~finite
        timeout = t >= cfg.max_steps
        ended = success | fell | timeout

        self.window_left[ids] -= 1
        window_end = (self.window_left[ids] <= 0) | ended | entered
        start = self.window_start[ids]
        g = target - start
        norm = np.hypot(g[:, 0], g[:, 1])
        with np.errstate(invalid="ignore", divide="ignore"):
            prog = ((after - start) * g).sum(axis=1) / norm
        progress = np.where(window_end & (norm != 0.0), prog, 0.0)
        we = np.asarray(ids)[window_end]
        self.window_start[we] = after[window_end]
        self.window_left[we] = self.hl_period

        terms = np.zeros((len(ids), len(R.TERM_NAMES)))
        v = (after - before) / C.DT
        with np.errstate(invalid="ignore", divide="ignore"):
            vel = (v * to_target).sum(axis=1) / dist
        terms[:, _TERM[R.VELOCITY]] = np.where(dist == 0.0, 0.0, vel)
        terms[:, _TERM[R.SUCCESS_BONUS]] = _bonus(success, t, cfg.max_steps, cfg.bonus_weight,
                                                  cfg.sparse)
        terms[:, _TERM[R.HL_SUCCESS_BONUS]] = _bonus(success, t, cfg.max_steps,
                                                     cfg.hl_bonus_weight, cfg.sparse)
        terms[:, _TERM[R.WINDOW_PROGRESS]] = progress
        terms[:, _TERM[R.SUBGOAL]] = subgoal
        w = cfg.ctrl_cost_weight
        for leg, cols in _LEG_COLS.items():
            al = a[:, cols]
            terms[:, _TERM[R.CTRL_COST[leg]]] = -w * (al[:, 0] * al[:, 0] + al[:, 1] * al[:, 1])
        power = np.abs(a[:, _ACT_TO_JOINT] * qvel[:, 6:14]).sum(axis=1)
        terminated = success | fell | (timeout & (not self.bootstrap_timeouts))
        return Outcome(
            terms=terms, power=power, terminated=terminated, truncated=timeout & ~terminated,
            success=success, fell=fell, hl_decision=window_end & ~ended, length=t.copy(),
        )


def _bonus(success: Bools, t: Ints, t_max: int, weight: float, sparse: bool) -> F64:
    value = weight * (1.0 - t / t_max) if sparse else weight * (t_max - t)
    return np.where(success, value, 0.0).astype(np.float64)
