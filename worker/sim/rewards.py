"""Reward terms as named, small pure functions (spec section 7).

The environment reports every term each step in ``info["reward_terms"]``; each
architecture builds its controllers' rewards from them with :data:`ROUTES`:
``shared`` terms are divided by the number of controllers at that level, the
``ctrl_cost_<leg>_<hip|ankle>`` terms go to the controller that drives that motor (a leg
controller pays its leg's two, a joint controller only its own: issue 20.8).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Final

import numpy as np

from worker.sim import constants as C

Vec2 = Sequence[float] | np.ndarray
"""A 2-vector: a list (fast in pure-Python arithmetic) or an array."""

VELOCITY: Final = "velocity"
"""Torso velocity projected on the direction to the target (m/s), post-step direction."""
SUCCESS_BONUS: Final = "success_bonus"
"""Flat / low-level bonus on the success step (Task 1: 0.2 (300 - t); Task 2: 1 - t/1000)."""
HL_SUCCESS_BONUS: Final = "hl_success_bonus"
"""High-level bonus on the success step (Task 1: 0.02 (300 - t); Task 2: 1 - t/1000)."""
WINDOW_PROGRESS: Final = "window_progress"
"""High-level window displacement projected on the start-of-window target direction (m)."""
SUBGOAL: Final = "subgoal"
"""Task 3: 1 on first entry into each of first subgoal, second subgoal and goal."""
CTRL_COST: Final[dict[str, str]] = {j: f"ctrl_cost_{j}" for j in C.JOINT_LABELS}
"""Per-motor control cost by hinge label (``FL_hip``), weighted and negative: -w a_i^2."""
CTRL_ACTUATOR: Final[dict[str, int]] = {
    CTRL_COST[j]: C.LABEL_ACTUATOR[j] for j in C.JOINT_LABELS
}
"""The action index (actuator order) each control-cost term is paid for."""

REWARD_SCHEME: Final = 2
"""Version of how rewards reach the controllers, recorded in each run's provenance: 2 since
the control cost is paid per motor (issue 20.8; 1 before: per leg, so a Joint / C_J joint
paid its whole leg's cost). Bump it whenever a controller's reward changes."""

TERM_NAMES: Final[tuple[str, ...]] = (
    VELOCITY,
    SUCCESS_BONUS,
    HL_SUCCESS_BONUS,
    WINDOW_PROGRESS,
    SUBGOAL,
    *CTRL_COST.values(),
)

FLAT: Final = "flat"
LOW: Final = "low"
HIGH: Final = "high"
LEVELS: Final = (FLAT, LOW, HIGH)

_CTRL = tuple(CTRL_COST.values())
ROUTES: Final[dict[tuple[int, str], tuple[str, ...]]] = {
    # Task 1: dense. Flat and LLC: (v_g + B)/N - w ||a_k||^2. HLC: window progress + bonus.
    (1, FLAT): (VELOCITY, SUCCESS_BONUS, *_CTRL),
    (1, LOW): (VELOCITY, SUCCESS_BONUS, *_CTRL),
    (1, HIGH): (WINDOW_PROGRESS, HL_SUCCESS_BONUS),
    # Task 2: sparse. LLC rewards are 0 (frozen low levels).
    (2, FLAT): (SUCCESS_BONUS, *_CTRL),
    (2, LOW): (),
    (2, HIGH): (HL_SUCCESS_BONUS,),
    # Task 3: subgoal events only.
    (3, FLAT): (SUBGOAL, *_CTRL),
    (3, LOW): (),
    (3, HIGH): (SUBGOAL,),
}
"""Terms each level's reward is built from, per task."""


def velocity_to_target(xy_before: Vec2, xy_after: Vec2, target: Vec2, dt: float) -> float:
    """v . (g - p) / ||g - p|| with v = (p_after - p_before) / dt and p = p_after."""
    vx = (xy_after[0] - xy_before[0]) / dt
    vy = (xy_after[1] - xy_before[1]) / dt
    dx = target[0] - xy_after[0]
    dy = target[1] - xy_after[1]
    norm = math.hypot(dx, dy)
    if norm == 0.0:
        return 0.0
    return float((vx * dx + vy * dy) / norm)


def ctrl_cost(action: float, weight: float) -> float:
    """-weight * a^2 for one motor's (clipped) action."""
    return -weight * action * action


def success_bonus(success: bool, t: int, t_max: int, weight: float, sparse: bool) -> float:
    """Dense: weight (t_max - t); sparse: weight (1 - t / t_max); 0 unless success."""
    if not success:
        return 0.0
    return weight * (1.0 - t / t_max) if sparse else weight * (t_max - t)


def window_progress(start: Vec2, end: Vec2, target: Vec2) -> float:
    """(p_end - p_start) . (g - p_start) / ||g - p_start||, 0 if p_start == g."""
    dx = target[0] - start[0]
    dy = target[1] - start[1]
    norm = math.hypot(dx, dy)
    if norm == 0.0:
        return 0.0
    return float(((end[0] - start[0]) * dx + (end[1] - start[1]) * dy) / norm)


def power(ctrl_joint_order: np.ndarray, hinge_qvel: np.ndarray) -> float:
    """Sum of |ctrl_i * qdot_i| over the 8 hinges, both in joint order (spec 9)."""
    return float(np.abs(ctrl_joint_order * hinge_qvel).sum())  # both (8,) arrays


def pays(name: str, actions: slice) -> bool:
    """Whether a controller writing ``actions`` (of the 8-d action) pays term ``name``."""
    return bool(actions.start <= CTRL_ACTUATOR[name] < actions.stop)


def level_reward(terms: dict[str, float], task: int, level: str, actions: slice,
                 n_controllers: int) -> float:
    """Reward of one controller at ``level`` that writes ``actions`` (spec 7).

    Shared terms are divided by ``n_controllers``; a controller pays the control cost of
    the motors it drives (a high-level controller drives none: its routes have no cost).
    """
    total = 0.0
    for name in ROUTES[(task, level)]:
        if name in CTRL_ACTUATOR:
            if pays(name, actions):
                total += terms[name]
        else:
            total += terms[name] / n_controllers
    return total
