"""The task logic of :class:`~worker.sim.envs.AntTaskEnv`, batched over many worlds in torch.

Everything an env computes around the physics (observations, reward terms, power,
success / fall / timeout, the high-level window bookkeeping and the Task-3 subgoals) for
E worlds at once, as torch ops on the device the physics arrays live on (Warp arrays are
shared zero-copy through ``wp.to_torch``, so on a GPU nothing leaves it). It mirrors
``AntTaskEnv.step`` term by term in float64 (tests check the two agree on the same
states), so a batched simulation only has to supply qpos, qvel and the joint forces.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields

import numpy as np
import numpy.typing as npt
import torch as th

from worker.sim import constants as C
from worker.sim import rewards as R
from worker.sim.envs import SUCCESS_RADIUS, TaskConfig

F64 = th.float64
_ACT_TO_JOINT = list(C.ACTUATOR_TO_JOINT)
_TERM = {name: k for k, name in enumerate(R.TERM_NAMES)}


def observe(cfg: TaskConfig, qpos: th.Tensor, qvel: th.Tensor, joint_force: th.Tensor,
            ctrl: th.Tensor, target: th.Tensor) -> th.Tensor:
    """(E, D) float64 observations (spec 5.1) from (E, 15) qpos, (E, 14) qvel, (E, 8) hinge
    forces (qfrc_smooth + qfrc_constraint), (E, 8) ctrl and (E, 2) targets."""
    yaw = _yaw(qpos)
    theta = th.atan2(target[:, 1] - qpos[:, 1], target[:, 0] - qpos[:, 0]) - yaw
    theta = th.where(theta >= math.pi, theta - 2 * math.pi,
                     th.where(theta <= -math.pi, theta + 2 * math.pi, theta))
    parts = [qpos, qvel, joint_force, ctrl, theta[:, None]]
    if cfg.maze:
        parts.append(yaw[:, None])
    return th.cat([p.to(F64) for p in parts], dim=1)


def _yaw(qpos: th.Tensor) -> th.Tensor:
    w, x, y, z = qpos[:, 3], qpos[:, 4], qpos[:, 5], qpos[:, 6]
    return th.atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z))


def check_actions(actions: npt.ArrayLike | th.Tensor, n: int, device: th.device) -> th.Tensor:
    """(n, 8) actions as float64 on ``device``, clipped to [-1, 1]; a clear error for a bad
    shape or a non-finite value (one scalar read back from the device)."""
    a = th.as_tensor(actions, dtype=F64, device=device) if isinstance(actions, th.Tensor) \
        else th.as_tensor(np.asarray(actions, dtype=np.float64), device=device)
    if tuple(a.shape) != (n, C.NU):
        raise ValueError(f"actions must have shape ({n}, {C.NU}), got {tuple(a.shape)}")
    ok = th.isfinite(a).all(dim=1)
    if not bool(ok.all()):
        bad = th.nonzero(~ok).flatten().tolist()
        raise ValueError(f"actions must be finite; rows {bad} are not")
    return a.clamp(-1.0, 1.0)


@dataclass
class Outcome:
    """What one env step gave, per world (the rows of the stepped worlds), on the device."""

    terms: th.Tensor
    """(E, n_terms) float64 reward terms in :data:`R.TERM_NAMES` order."""
    power: th.Tensor
    terminated: th.Tensor
    truncated: th.Tensor
    success: th.Tensor
    fell: th.Tensor
    hl_decision: th.Tensor
    length: th.Tensor
    """(E,) int64 step counter after this step."""

    def numpy(self) -> dict[str, npt.NDArray[np.generic]]:
        """Every field as a host array (float64, bool or int64)."""
        return {f.name: getattr(self, f.name).cpu().numpy() for f in fields(self)}


class TaskState:
    """Per-world episode state (step counter, last position, target, window, subgoals),
    as tensors on ``device``."""

    def __init__(self, cfg: TaskConfig, n: int, hl_period: int, bootstrap_timeouts: bool,
                 device: th.device | str = "cpu") -> None:
        self.cfg = cfg
        self.n = n
        self.hl_period = hl_period
        self.bootstrap_timeouts = bootstrap_timeouts
        dev = self.device = th.device(device)
        self.t = th.zeros(n, dtype=th.int64, device=dev)
        self.xy = th.zeros((n, 2), dtype=F64, device=dev)
        self.target = th.zeros((n, 2), dtype=F64, device=dev)
        self.window_start = th.zeros((n, 2), dtype=F64, device=dev)
        self.window_left = th.full((n,), hl_period, dtype=th.int64, device=dev)
        self.armed = th.ones((n, 3), dtype=th.bool, device=dev)
        regions = cfg.subgoal_regions
        self._lo = th.tensor([[r.x[0], r.y[0]] for r in regions], dtype=F64,
                             device=dev).reshape(-1, 2)
        self._hi = th.tensor([[r.x[1], r.y[1]] for r in regions], dtype=F64,
                             device=dev).reshape(-1, 2)

    def start(self, ids: th.Tensor, xy: th.Tensor, target: th.Tensor) -> None:
        """New episodes in worlds ``ids`` starting at ``xy`` (after the reset's forward)."""
        xy = xy.to(F64)
        self.t[ids] = 0
        self.xy[ids] = xy
        self.target[ids] = target.to(F64)
        self.window_start[ids] = xy
        self.window_left[ids] = self.hl_period
        self.armed[ids] = True

    def _subgoals(self, ids: th.Tensor, xy: th.Tensor
                  ) -> tuple[th.Tensor, th.Tensor, th.Tensor]:
        e = len(ids)
        if not self.cfg.maze:
            zero = th.zeros(e, dtype=th.bool, device=self.device)
            return th.zeros(e, dtype=F64, device=self.device), zero, zero
        inside = ((xy[:, None, :] >= self._lo[None]) & (xy[:, None, :] <= self._hi[None])).all(2)
        hit = inside & self.armed[ids]
        self.armed[ids] &= ~hit
        return hit.sum(dim=1).to(F64), hit.any(dim=1), hit[:, 2].clone()

    def advance(self, ids: th.Tensor, a: th.Tensor, qpos: th.Tensor, qvel: th.Tensor
                ) -> Outcome:
        """One env step of worlds ``ids`` (int64, on the device) with clipped float64 actions
        ``a``; float64 qpos / qvel after it."""
        cfg = self.cfg
        self.t[ids] += 1
        t = self.t[ids]
        before = self.xy[ids]
        after = qpos[:, :2]
        self.xy[ids] = after
        target = self.target[ids]

        subgoal, entered, reached = self._subgoals(ids, after)
        to_target = target - after
        dist = th.hypot(to_target[:, 0], to_target[:, 1])
        success = reached if cfg.maze else dist < SUCCESS_RADIUS
        z = qpos[:, 2]
        finite = th.isfinite(qpos.sum(dim=1) + qvel.sum(dim=1))
        fell = ~((z >= C.HEALTHY_Z[0]) & (z <= C.HEALTHY_Z[1])) | ~finite
        timeout = t >= cfg.max_steps
        ended = success | fell | timeout

        self.window_left[ids] -= 1
        window_end = (self.window_left[ids] <= 0) | ended | entered
        start = self.window_start[ids]
        g = target - start
        norm = th.hypot(g[:, 0], g[:, 1])
        prog = ((after - start) * g).sum(dim=1) / norm
        progress = th.where(window_end & (norm != 0.0), prog, 0.0)
        we = ids[window_end]
        self.window_start[we] = after[window_end]
        self.window_left[we] = self.hl_period

        v = (after - before) / C.DT
        vel = (v * to_target).sum(dim=1) / dist
        tf = t.to(F64)
        cols = [th.zeros(0)] * len(R.TERM_NAMES)
        cols[_TERM[R.VELOCITY]] = th.where(dist == 0.0, 0.0, vel)
        cols[_TERM[R.SUCCESS_BONUS]] = _bonus(success, tf, cfg.max_steps, cfg.bonus_weight,
                                              cfg.sparse)
        cols[_TERM[R.HL_SUCCESS_BONUS]] = _bonus(success, tf, cfg.max_steps,
                                                 cfg.hl_bonus_weight, cfg.sparse)
        cols[_TERM[R.WINDOW_PROGRESS]] = progress
        cols[_TERM[R.SUBGOAL]] = subgoal
        w = cfg.ctrl_cost_weight
        for name, i in R.CTRL_ACTUATOR.items():
            cols[_TERM[name]] = -w * (a[:, i] * a[:, i])
        power = (a[:, _ACT_TO_JOINT] * qvel[:, 6:14]).abs().sum(dim=1)
        terminated = success | fell | (timeout & (not self.bootstrap_timeouts))
        return Outcome(
            terms=th.stack(cols, dim=1), power=power, terminated=terminated,
            truncated=timeout & ~terminated, success=success, fell=fell,
            hl_decision=window_end & ~ended, length=t.clone(),
        )


def _bonus(success: th.Tensor, t: th.Tensor, t_max: int, weight: float,
           sparse: bool) -> th.Tensor:
    value = weight * (1.0 - t / t_max) if sparse else weight * (t_max - t)
    return th.where(success, value, 0.0)
