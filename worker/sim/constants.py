"""Every MuJoCo name and index of the heavy Ant, in one place.

Leg order in this module is the *joint* order of the model (FL, HL, HR, FR); the
actuator order of the stock asset is FR, FL, HL, HR. Every index list the
environments and architectures use is derived here from those two orders, so no
other module spells a joint index by hand (spec sections 1.4 and 5).
"""

from __future__ import annotations

from typing import Final

LEGS: Final[tuple[str, ...]] = ("FL", "HL", "HR", "FR")
"""Legs in joint order (qpos[7:15], qvel[6:14] run FL, HL, HR, FR)."""

ACTUATOR_LEG_ORDER: Final[tuple[str, ...]] = ("FR", "FL", "HL", "HR")
"""Legs in the stock asset's actuator order (ctrl runs FR, FL, HL, HR)."""

LEG_NUMBER: Final[dict[str, int]] = {"FL": 1, "HL": 2, "HR": 3, "FR": 4}
"""Suffix of the stock XML joint names (hip_<n>, ankle_<n>) for each leg."""

LEG_JOINTS: Final[dict[str, tuple[str, str]]] = {
    leg: (f"hip_{n}", f"ankle_{n}") for leg, n in LEG_NUMBER.items()
}
JOINT_NAMES: Final[tuple[str, ...]] = tuple(j for leg in LEGS for j in LEG_JOINTS[leg])
"""The 8 hinge joints in joint order."""

ACTUATOR_JOINTS: Final[tuple[str, ...]] = tuple(
    j for leg in ACTUATOR_LEG_ORDER for j in LEG_JOINTS[leg]
)
"""Joint driven by each of the 8 motors, in actuator order."""

ACTUATOR_NAMES: Final[tuple[str, ...]] = tuple(f"motor_{j}" for j in ACTUATOR_JOINTS)
"""Names we give the (unnamed) stock motors."""

ROOT_JOINT: Final = "root"
TORSO_BODY: Final = "torso"
TORSO_GEOM: Final = "torso_geom"
FLOOR_GEOM: Final = "floor"
HFIELD_NAME: Final = "hill"
GOAL_BODY: Final = "goal"
GOAL_GEOM: Final = "goal_geo"
MAZE_MARKER_BODIES: Final[tuple[str, ...]] = ("start", "firs", "second")
"""Maze marker bodies added after `goal`, in the reference's order."""
WALL_GEOM_PREFIX: Final = "wall_"

# Robot bodies whose masses the legacy (MuJoCo 1.50) capsule rule changes.
# Stock body names: leg root ("front_left_leg", ...), then "aux_<n>", then an
# unnamed lower-leg body which the builder names "<leg>_lower".
LEG_ROOT_BODIES: Final[dict[str, str]] = {
    "FL": "front_left_leg",
    "HL": "front_right_leg",  # sic: the stock name of the hind-left leg
    "HR": "back_leg",
    "FR": "right_back_leg",
}
LEG_AUX_BODIES: Final[dict[str, str]] = {leg: f"aux_{n}" for leg, n in LEG_NUMBER.items()}
LEG_LOWER_BODIES: Final[dict[str, str]] = {leg: f"{leg}_lower" for leg in LEGS}

# ---------------------------------------------------------------------------
# Generalised coordinates.
NQ: Final = 15
NV: Final = 14
NU: Final = 8
HINGE_QPOS: Final[tuple[int, ...]] = tuple(range(7, 15))
"""qpos indices of the hinges, joint order."""
HINGE_QVEL: Final[tuple[int, ...]] = tuple(range(6, 14))
"""qvel indices of the hinges, joint order."""

ACTUATOR_TO_JOINT: Final[tuple[int, ...]] = tuple(
    ACTUATOR_JOINTS.index(j) for j in JOINT_NAMES
)
"""ctrl[ACTUATOR_TO_JOINT] is the control in joint order (a roll by -2)."""
JOINT_TO_ACTUATOR: Final[tuple[int, ...]] = tuple(
    JOINT_NAMES.index(j) for j in ACTUATOR_JOINTS
)
"""x_joint[JOINT_TO_ACTUATOR] is x in actuator order."""

LEG_ACTION_SLICE: Final[dict[str, slice]] = {
    leg: slice(2 * i, 2 * i + 2) for i, leg in enumerate(ACTUATOR_LEG_ORDER)
}
"""Slice of an 8-d action (actuator order) that drives each leg."""

JOINT_KINDS: Final[tuple[str, str]] = ("hip", "ankle")
"""The two hinges of a leg, in the order of LEG_JOINTS and of a leg's action slice."""
JOINT_LABELS: Final[tuple[str, ...]] = tuple(
    f"{leg}_{kind}" for leg in LEGS for kind in JOINT_KINDS
)
"""``FL_hip``, ``FL_ankle``, ... for the 8 hinges in joint order."""
LABEL_ACTUATOR: Final[dict[str, int]] = {
    f"{leg}_{kind}": LEG_ACTION_SLICE[leg].start + k
    for leg in LEGS for k, kind in enumerate(JOINT_KINDS)
}
"""Index in the 8-d action (actuator order) of each labelled hinge's motor."""

# ---------------------------------------------------------------------------
# Observation layout (spec 5.1). Offsets of each block in the full vector.
OBS_POS: Final = slice(0, 3)
OBS_QUAT: Final = slice(3, 7)
OBS_JOINT_POS: Final = slice(7, 15)
OBS_LIN_VEL: Final = slice(15, 18)
OBS_ANG_VEL: Final = slice(18, 21)
OBS_JOINT_VEL: Final = slice(21, 29)
OBS_JOINT_FORCE: Final = slice(29, 37)
OBS_LAST_CTRL: Final = slice(37, 45)
OBS_ANGLE: Final = 45
OBS_YAW: Final = 46
OBS_DIM: Final = 46
MAZE_OBS_DIM: Final = 47


def _leg_block(leg: str) -> tuple[int, ...]:
    j = LEGS.index(leg)  # position in joint order
    a = ACTUATOR_LEG_ORDER.index(leg)  # position in actuator order
    hip_knee = (2 * j, 2 * j + 1)
    return (
        tuple(OBS_JOINT_POS.start + k for k in hip_knee)
        + tuple(OBS_JOINT_VEL.start + k for k in hip_knee)
        + tuple(OBS_JOINT_FORCE.start + k for k in hip_knee)
        + (OBS_LAST_CTRL.start + 2 * a, OBS_LAST_CTRL.start + 2 * a + 1)
    )


LEG_OBS: Final[dict[str, tuple[int, ...]]] = {leg: _leg_block(leg) for leg in LEGS}
"""Per-leg 8-value block (spec 5.2): angles, velocities, forces, last ctrl."""

GLOBAL_OBS: Final[tuple[int, ...]] = (
    tuple(range(OBS_POS.start, OBS_QUAT.stop))
    + tuple(range(OBS_LIN_VEL.start, OBS_ANG_VEL.stop))
    + (OBS_ANGLE,)
)
"""G14: position, quaternion, linear and angular velocity, angle to target."""

ANGLE_OBS: Final[tuple[int, ...]] = (OBS_ANGLE,)

ALL_LEGS_OBS: Final[tuple[int, ...]] = tuple(i for leg in LEGS for i in LEG_OBS[leg])
"""The four leg blocks in joint-order legs (FL, HL, HR, FR): 32 values."""

CENTRAL_LLC_OBS: Final[tuple[int, ...]] = tuple(
    range(OBS_JOINT_POS.start, OBS_JOINT_POS.stop)
) + tuple(range(OBS_JOINT_VEL.start, OBS_LAST_CTRL.stop))
"""C_C / D_C low level: indices 7-14 then 21-44 (32 values)."""

LATENT_DIM: Final = 8
LEG_LATENT_SLICE: Final[dict[str, slice]] = {
    leg: slice(2 * i, 2 * i + 2) for i, leg in enumerate(LEGS)
}
"""Slice of the 8-d latent read by each leg's low-level controller (FL, HL, HR, FR)."""

# ---------------------------------------------------------------------------
# Mass: legacy MuJoCo 1.50 capsule masses and principal inertias (spec 1.3),
# before the x10 scaling.
LEGACY_TORSO_MASS: Final = 0.327249
LEGACY_SEGMENT_MASS: Final = 0.036477
LEGACY_LOWER_MASS: Final = 0.064911
LEGACY_TORSO_INERTIA: Final = (8.1812e-3, 8.1812e-3, 8.1812e-3)
LEGACY_SEGMENT_INERTIA: Final = (1.1673e-4, 4.5856e-4)
"""(axial, transverse) of the aux and upper-leg capsules."""
LEGACY_LOWER_INERTIA: Final = (2.0772e-4, 2.3590e-3)
"""(axial, transverse) of the lower-leg capsule."""
MASS_SCALE: Final = 10.0
LEGACY_ROBOT_MASS_SCALED: Final = 8.78710174560547
"""The reference code's hard-coded robot weight (legacy masses x 10)."""

# ---------------------------------------------------------------------------
# Physics and task constants.
FRAME_SKIP: Final = 5
DT: Final = 0.05
"""Seconds per environment step (timestep 0.01 x frame skip 5)."""
HEALTHY_Z: Final = (0.2, 1.0)
RESET_NOISE: Final = 0.1
GEAR: Final = 150.0

NAVIGATE_ID: Final = "hddrl/Navigate-v0"
SEEK_ID: Final = "hddrl/Seek-v0"
MAZE_ID: Final = "hddrl/Maze-v0"
TASK_IDS: Final[dict[int, str]] = {1: NAVIGATE_ID, 2: SEEK_ID, 3: MAZE_ID}
"""Gymnasium ids of the three tasks (registered by ``import worker.sim``)."""
