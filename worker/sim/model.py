"""The heavy Ant, built in code from Gymnasium's stock ``ant.xml`` with MjSpec.

Spec sections 1.2 (XML changes) and 1.3 (run-time mass scaling). No XML is copied:
the stock asset is loaded from the installed Gymnasium package and edited.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Final

import gymnasium
import mujoco
import numpy as np

from worker.sim import constants as C
from worker.sim import terrain

STOCK_ANT_XML: Final = Path(gymnasium.__file__).parent / "envs" / "mujoco" / "assets" / "ant.xml"

MAZE_SCALING: Final = 3.0
"""Edge of one maze cell in metres."""
MAZE_LAYOUT: Final[tuple[str, ...]] = (
    "11111",
    "g00s1",
    "11101",
    "1r0f1",
    "11111",
)
"""Task-3 layout (spec 4.3): 1 wall, 0 free, r start, f/s subgoals, g goal."""
WALL_HALF: Final = (1.5, 1.5, 1.0)
MARKER_HALF: Final = (1.5, 1.5, 0.06)


def cell_centre(row: int, col: int) -> tuple[float, float]:
    """World xy of maze cell (row, col): x = 3 (col - 1), y = -3 (row - 1)."""
    return MAZE_SCALING * (col - 1), -MAZE_SCALING * (row - 1)


def maze_cells(symbol: str) -> list[tuple[float, float]]:
    """Centres of every maze cell holding ``symbol``, row-major."""
    return [
        cell_centre(i, j)
        for i, row in enumerate(MAZE_LAYOUT)
        for j, ch in enumerate(row)
        if ch == symbol
    ]


@dataclass(frozen=True)
class ModelConfig:
    """How the robot model is built.

    Attributes:
        maze: build the Task-3 model (box markers, 17 walls, explicit contact pairs).
        legacy_capsule_mass: overwrite robot masses and inertias with MuJoCo 1.50's
            capsule-as-cylinder values before scaling, so the robot weighs 8.787 kg as in
            the reference (spec 1.3). False keeps modern exact capsules (9.109 kg).
        stale_invweight: scale mass x10 without ``mj_setConst`` afterwards, keeping the
            derived constants (and so the constraint regulariser) of the unscaled model,
            as the reference did. False recomputes them.
        mass_scale: factor applied with ``mj_setTotalmass``.
    """

    maze: bool = False
    legacy_capsule_mass: bool = True
    stale_invweight: bool = True
    mass_scale: float = C.MASS_SCALE


ROBOT_GEOMS: Final[tuple[str, ...]] = (
    C.TORSO_GEOM,
    "aux_1_geom", "left_leg_geom", "left_ankle_geom",
    "aux_2_geom", "right_leg_geom", "right_ankle_geom",
    "aux_3_geom", "back_leg_geom", "third_ankle_geom",
    "aux_4_geom", "rightback_leg_geom", "fourth_ankle_geom",
)
"""The 13 robot geoms of the stock asset."""


def _name_unnamed(spec: mujoco.MjSpec) -> None:
    # The stock lower-leg bodies and motors have no names; give them ours.
    for leg in C.LEGS:
        aux = spec.body(C.LEG_AUX_BODIES[leg])
        (lower,) = aux.bodies
        lower.name = C.LEG_LOWER_BODIES[leg]
    for act, name in zip(spec.actuators, C.ACTUATOR_NAMES, strict=True):
        act.name = name
    actual = tuple(a.target for a in spec.actuators)
    if actual != C.ACTUATOR_JOINTS:
        raise RuntimeError(f"stock ant.xml actuator order changed: {actual}")


def _add_floor(spec: mujoco.MjSpec) -> None:
    spec.delete(spec.geom(C.FLOOR_GEOM))
    hfield = spec.add_hfield(
        name=C.HFIELD_NAME,
        nrow=terrain.NROW,
        ncol=terrain.NCOL,
        size=[terrain.SIZE_X, terrain.SIZE_Y, terrain.ELEVATION_Z, terrain.BASE_Z],
    )
    hfield.userdata = np.zeros(terrain.NROW * terrain.NCOL, dtype=np.float32).tolist()
    spec.worldbody.add_geom(
        name=C.FLOOR_GEOM,
        type=mujoco.mjtGeom.mjGEOM_HFIELD,
        hfieldname=C.HFIELD_NAME,
        pos=[0.0, 0.0, 0.0],
        conaffinity=1,
        condim=3,
        rgba=[0.8, 0.9, 0.8, 1.0],
    )


def _add_marker(spec: mujoco.MjSpec, name: str, rgba: list[float], box: bool) -> None:
    body = spec.worldbody.add_body(name=name, pos=[0.0, 0.0, 0.0])
    geom_name = C.GOAL_GEOM if name == C.GOAL_BODY else f"{name}_geo"
    if box:
        body.add_geom(
            name=geom_name, type=mujoco.mjtGeom.mjGEOM_BOX, size=list(MARKER_HALF),
            pos=[0.0, 0.0, 0.05], rgba=rgba,
        )
    else:
        body.add_geom(
            name=geom_name, type=mujoco.mjtGeom.mjGEOM_CYLINDER, size=[0.25, 0.06, 0.0],
            pos=[0.0, 0.0, 0.05], rgba=rgba,
        )


def _add_maze(spec: mujoco.MjSpec) -> None:
    for k, (x, y) in enumerate(maze_cells("1")):
        spec.worldbody.add_geom(
            name=f"{C.WALL_GEOM_PREFIX}{k}",
            type=mujoco.mjtGeom.mjGEOM_BOX,
            size=list(WALL_HALF),
            pos=[x, y, WALL_HALF[2]],
            contype=1,
            conaffinity=1,
            rgba=[0.4, 0.4, 0.4, 1.0],
        )
    walls = [f"{C.WALL_GEOM_PREFIX}{k}" for k in range(len(maze_cells("1")))]
    # Explicit pairs with MuJoCo's pair defaults (margin 0), as the reference (spec 1.2 item 6).
    for robot_geom in ROBOT_GEOMS:
        for other in [*walls, C.FLOOR_GEOM]:
            spec.add_pair(geomname1=robot_geom, geomname2=other)


def build_spec(config: ModelConfig) -> mujoco.MjSpec:
    """The edited MjSpec (not yet compiled)."""
    spec = mujoco.MjSpec.from_file(str(STOCK_ANT_XML))
    _name_unnamed(spec)
    _add_floor(spec)
    _add_marker(spec, C.GOAL_BODY, [1.0, 0.0, 0.0, 0.5] if config.maze else [0.6, 0.3, 0.3, 1.0],
                box=config.maze)
    if config.maze:
        _add_marker(spec, "start", [0.0, 1.0, 0.0, 0.5], box=True)
        _add_marker(spec, "firs", [0.0, 0.0, 1.0, 0.5], box=True)
        _add_marker(spec, "second", [0.5, 0.5, 0.0, 0.5], box=True)
        _add_maze(spec)
    return spec


def robot_body_ids(model: mujoco.MjModel) -> list[int]:
    """Body ids of the robot (torso and every leg segment)."""
    names = [C.TORSO_BODY]
    for leg in C.LEGS:
        names += [C.LEG_ROOT_BODIES[leg], C.LEG_AUX_BODIES[leg], C.LEG_LOWER_BODIES[leg]]
    return [mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, n) for n in names]


def _apply_legacy_masses(model: mujoco.MjModel) -> None:
    torso = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, C.TORSO_BODY)
    model.body_mass[torso] = C.LEGACY_TORSO_MASS
    model.body_inertia[torso] = C.LEGACY_TORSO_INERTIA
    for leg in C.LEGS:
        for name, mass, (axial, transverse) in (
            (C.LEG_ROOT_BODIES[leg], C.LEGACY_SEGMENT_MASS, C.LEGACY_SEGMENT_INERTIA),
            (C.LEG_AUX_BODIES[leg], C.LEGACY_SEGMENT_MASS, C.LEGACY_SEGMENT_INERTIA),
            (C.LEG_LOWER_BODIES[leg], C.LEGACY_LOWER_MASS, C.LEGACY_LOWER_INERTIA),
        ):
            b = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, name)
            inertia = model.body_inertia[b]
            # Principal axes are already in body_iquat; the capsule axis is the smallest one.
            axis = int(np.argmin(inertia))
            new = np.full(3, transverse)
            new[axis] = axial
            model.body_mass[b] = mass
            model.body_inertia[b] = new


def build_model(config: ModelConfig | None = None) -> mujoco.MjModel:
    """Compile the model and apply the run-time changes of spec 1.3."""
    config = config or ModelConfig()
    return compile_model(build_spec(config), config)


def compile_model(spec: mujoco.MjSpec, config: ModelConfig) -> mujoco.MjModel:
    """Compile ``spec`` (from :func:`build_spec`, possibly extended, e.g. with more height
    fields) and apply the run-time changes of spec 1.3."""
    model = spec.compile()
    # The floor's z offset changes with every terrain (heights are stored in [0, 1] plus an
    # offset), so its pose must not be folded into the world frame at compile time.
    floor = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, C.FLOOR_GEOM)
    model.geom_sameframe[floor] = mujoco.mjtSameFrame.mjSAMEFRAME_NONE
    if config.legacy_capsule_mass:
        _apply_legacy_masses(model)
    mujoco.mj_setTotalmass(model, config.mass_scale * mujoco.mj_getTotalmass(model))
    if not config.stale_invweight:
        data = mujoco.MjData(model)
        mujoco.mj_setConst(model, data)
    return model


def robot_mass(model: mujoco.MjModel) -> float:
    """Total mass of the robot bodies (markers excluded)."""
    return float(sum(model.body_mass[b] for b in robot_body_ids(model)))
