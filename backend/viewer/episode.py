"""A replay made ready to draw: body poses per frame, the terrain around the path, overlays.

Poses come from forward kinematics (``mujoco.mj_kinematics``) of the recorded qpos on
the task's compiled model; the terrain is rebuilt exactly from the episode seed, as
evaluation drew it (``AntTaskEnv.reset(seed=...)``), and cropped around the episode as the
video crops it (``worker.render.scene``: one rule for both).
"""

from __future__ import annotations

import threading
from collections import OrderedDict
from dataclasses import dataclass, field
from typing import Any, Final

import mujoco
import numpy as np
import numpy.typing as npt

from worker.render.scene import height_grid, sink_frames, task_env, window, world_x, world_y
from worker.render.shading import height_colors
from worker.sim import constants as C
from worker.sim import terrain as T
from worker.sim.envs import AntTaskEnv

F64 = npt.NDArray[np.float64]

TERRAIN_MARGIN_M: Final = 6.0
"""Terrain drawn around the path and the target (the field is 800 m x 80 m)."""
TERRAIN_MAX_SIDE: Final = 200
"""Most vertices along one side of the drawn terrain; larger crops are decimated."""
GRID_STEP_M: Final = 1.0
"""Spacing of the grid lines draped over the terrain (more on large patches)."""
GRID_MAX_LINES: Final = 120
"""Most grid lines along one axis; the spacing doubles until the patch fits."""
GRID_LIFT_M: Final = 0.008
"""Grid lines float this far above the surface so they are not hidden in it."""


@dataclass(frozen=True)
class TerrainPatch:
    """The height field around the episode, as a triangle mesh in world coordinates."""

    vertices: npt.NDArray[np.float32]
    faces: npt.NDArray[np.uint32]
    z_offset: float
    colors: npt.NDArray[np.uint8]
    """(vertices, 3) RGB by height (:func:`height_colors`), so bumps read without lighting."""
    grid: npt.NDArray[np.float32]
    """(segments, 2, 3) grid lines draped over the surface, every :data:`GRID_STEP_M` or more."""


def draped_grid(x: F64, y: F64, z: F64) -> npt.NDArray[np.float32]:
    """Line segments at fixed x and fixed y over the surface ``z[row, col]`` on ``(y, x)``."""
    step = GRID_STEP_M
    while max(np.ptp(x), np.ptp(y)) / step > GRID_MAX_LINES:
        step *= 2
    parts = []
    for xi in np.arange(np.ceil(x[0] / step) * step, x[-1] + 1e-9, step):
        zs = np.array([np.interp(xi, x, row) for row in z])
        parts.append(np.stack([np.full_like(y, xi), y, zs], axis=1))
    for yj in np.arange(np.ceil(y[0] / step) * step, y[-1] + 1e-9, step):
        zs = np.array([np.interp(yj, y, col) for col in z.T])
        parts.append(np.stack([x, np.full_like(x, yj), zs], axis=1))
    segments = [np.stack([p[:-1], p[1:]], axis=1) for p in parts if len(p) > 1]
    if not segments:
        return np.zeros((0, 2, 3), dtype=np.float32)
    out = np.concatenate(segments)
    out[..., 2] += GRID_LIFT_M
    return out.astype(np.float32)


@dataclass(frozen=True)
class GeomSpec:
    """One geom of the compiled model, posed in its body's frame (the world's for walls)."""

    name: str
    kind: mujoco.mjtGeom
    size: tuple[float, float, float]
    rgba: tuple[float, float, float, float]
    body: str | None
    """None: attached to the world."""
    pos: tuple[float, float, float]
    quat: tuple[float, float, float, float]


def geometry(model: mujoco.MjModel) -> tuple[GeomSpec, ...]:
    """Every geom but the height field (drawn from :class:`TerrainPatch` instead)."""
    out = []
    for g in range(model.ngeom):
        kind = mujoco.mjtGeom(int(model.geom_type[g]))
        if kind == mujoco.mjtGeom.mjGEOM_HFIELD:
            continue
        b = int(model.geom_bodyid[g])
        out.append(GeomSpec(
            name=mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_GEOM, g) or f"geom_{g}",
            kind=kind, size=tuple(float(v) for v in model.geom_size[g]),  # type: ignore[arg-type]
            rgba=tuple(float(v) for v in model.geom_rgba[g]),  # type: ignore[arg-type]
            body=None if b == 0 else mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_BODY, b),
            pos=tuple(float(v) for v in model.geom_pos[g]),  # type: ignore[arg-type]
            quat=tuple(float(v) for v in model.geom_quat[g]),  # type: ignore[arg-type]
        ))
    return tuple(out)


@dataclass(frozen=True)
class Episode:
    """Everything the scene and the GUI draw of one replay."""

    summary: dict[str, Any]
    """The API's replay fields without the arrays (id, run_id, source, success, ...)."""
    task: int
    dt: float
    body_names: tuple[str, ...]
    """Every body but the world, in model order."""
    geoms: tuple[GeomSpec, ...]
    xpos: F64
    """(frames, bodies, 3) world positions."""
    xquat: F64
    """(frames, bodies, 4) world orientations (w, x, y, z)."""
    power: F64
    latent_t: npt.NDArray[np.int64]
    latents: F64
    target: F64
    """(3,) target on the ground."""
    terrain: TerrainPatch
    hidden_from: dict[str, int] = field(default_factory=dict)
    """Marker body -> first frame at which it has sunk (reached subgoals in Task 3)."""
    robot: frozenset[str] = frozenset()
    """The robot's bodies (the torso's subtree); the others are the world's markers."""

    @property
    def frames(self) -> int:
        return int(self.xpos.shape[0])

    @property
    def torso(self) -> F64:
        return self.xpos[:, self.body_names.index(C.TORSO_BODY)]

    @property
    def replay_id(self) -> int:
        return int(self.summary["id"])

    @property
    def key(self) -> tuple[int, str]:
        return int(self.summary["id"]), str(self.summary.get("sha256", ""))

    def outcome(self) -> str:
        s = self.summary
        length = s.get("length")
        if s.get("success"):
            return f"success in {length} steps ({(length or 0) * self.dt:.2f} s)"
        if s.get("fell"):
            return f"failure: fell at step {length}"
        if s.get("success") is False:
            return f"failure: time limit ({length} steps)"
        return "outcome unknown"


def forward_kinematics(model: mujoco.MjModel, qpos: npt.ArrayLike) -> tuple[F64, F64]:
    """World positions and orientations of bodies 1.. for each row of ``qpos``."""
    q = np.asarray(qpos, dtype=np.float64)
    data = mujoco.MjData(model)
    xpos = np.empty((q.shape[0], model.nbody - 1, 3))
    xquat = np.empty((q.shape[0], model.nbody - 1, 4))
    for i, row in enumerate(q):
        data.qpos[:] = row
        mujoco.mj_kinematics(model, data)
        xpos[i] = data.xpos[1:]
        xquat[i] = data.xquat[1:]
    return xpos, xquat


def terrain_patch(env: AntTaskEnv, xy: F64) -> TerrainPatch:
    """The height field over the bounding box of ``xy`` (k, 2) plus a margin, shaded over
    its own span of heights (one patch: one colour range for every robot drawn on it)."""
    rows, cols = window(xy, TERRAIN_MARGIN_M, TERRAIN_MAX_SIDE)
    x, y = world_x(cols), world_y(rows)
    z = height_grid(env)[np.ix_(rows, cols)] * T.ELEVATION_Z + env.terrain_offset
    gx, gy = np.meshgrid(x, y)  # (rows, cols), like the grid
    vertices = np.stack([gx, gy, z], axis=-1).reshape(-1, 3).astype(np.float32)
    nr, nc = rows.size, cols.size
    k = (np.arange(nr - 1)[:, None] * nc + np.arange(nc - 1)[None, :]).reshape(-1)
    # Two counter-clockwise triangles (seen from above) per grid cell.
    faces = np.concatenate([np.stack([k, k + 1, k + nc + 1], axis=1),
                            np.stack([k, k + nc + 1, k + nc], axis=1)]).astype(np.uint32)
    return TerrainPatch(vertices=vertices, faces=faces, z_offset=env.terrain_offset,
                        colors=height_colors(vertices[:, 2]),
                        grid=draped_grid(x, y, z.astype(np.float64)))


def _terrain_of(replay: dict[str, Any]) -> tuple[int, float, int | None]:
    terrain = replay["terrain"]
    return int(replay["task"]), float(terrain["smoothness"]), terrain.get("seed")


def _poses(replay: dict[str, Any], env: AntTaskEnv) -> tuple[F64, F64, F64, tuple[str, ...]]:
    """Body poses per frame and the target, on ``env``'s model (its goal moved there)."""
    model = env.model
    target_xy = np.asarray(replay.get("target_xy") or [0.0, 0.0], dtype=np.float64)
    goal = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, C.GOAL_BODY)
    model.body_pos[goal, :2] = target_xy  # the recorded target, whatever reset drew
    qpos = np.asarray(replay["qpos"], dtype=np.float64).reshape(-1, C.NQ)
    xpos, xquat = forward_kinematics(model, qpos)
    names = tuple(mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_BODY, b) or f"body_{b}"
                  for b in range(1, model.nbody))
    return xpos, xquat, target_xy, names


def _episode(replay: dict[str, Any], env: AntTaskEnv, poses: tuple[F64, F64, F64,
             tuple[str, ...]], patch: TerrainPatch) -> Episode:
    task = int(replay["task"])
    xpos, xquat, target_xy, names = poses
    model = env.model
    torso_xy = xpos[:, names.index(C.TORSO_BODY), :2]
    torso = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, C.TORSO_BODY)
    robot = frozenset(names[b - 1] for b in range(1, model.nbody)
                      if int(model.body_rootid[b]) == torso)
    target = np.array([target_xy[0], target_xy[1],
                       env.ground_height(float(target_xy[0]), float(target_xy[1]))])
    arrays = ("qpos", "actions", "power", "latent_t", "latents", "meta")
    return Episode(
        summary={k: v for k, v in replay.items() if k not in arrays},
        task=task, dt=float(replay.get("dt", C.DT)), body_names=names, geoms=geometry(model),
        xpos=xpos, xquat=xquat,
        power=np.asarray(replay.get("power") or [], dtype=np.float64),
        latent_t=np.asarray(replay.get("latent_t") or [], dtype=np.int64),
        latents=np.asarray(replay.get("latents") or [], dtype=np.float64).reshape(
            -1, C.LATENT_DIM),
        target=target, terrain=patch,
        hidden_from=sink_frames(task, torso_xy),
        robot=robot,
    )


def build_episode(replay: dict[str, Any]) -> Episode:
    """From ``GET /api/replays/{id}`` to drawable arrays (about 0.2 s)."""
    env = task_env(*_terrain_of(replay))
    poses = _poses(replay, env)
    torso_xy = poses[0][:, poses[3].index(C.TORSO_BODY), :2]
    patch = terrain_patch(env, np.vstack([torso_xy, poses[2][None, :]]))
    return _episode(replay, env, poses, patch)


def build_group(replays: list[dict[str, Any]]) -> list[Episode]:
    """Episodes of one draw, to be drawn together: one terrain patch around every path and
    target (so one colour range for all), shared by every episode.

    They must share task, terrain and episode seed (a watch's replays do): the robots then
    start on one ground; otherwise the terrain would be the first one's alone.
    """
    if not replays:
        return []
    first = _terrain_of(replays[0])
    for r in replays[1:]:
        if _terrain_of(r) != first:
            raise ValueError(f"replay {r.get('id')} is on another draw ({_terrain_of(r)}) "
                             f"than replay {replays[0].get('id')} ({first})")
    env = task_env(*first)
    poses = [_poses(r, env) for r in replays]
    xy = np.vstack([np.vstack([p[0][:, p[3].index(C.TORSO_BODY), :2], p[2][None, :]])
                    for p in poses])
    patch = terrain_patch(env, xy)
    return [_episode(r, env, p, patch) for r, p in zip(replays, poses, strict=True)]


class EpisodeCache:
    """Recently built episodes, shared by every browser (keyed by replay id and content)."""

    def __init__(self, size: int = 8) -> None:
        self.size = size
        self.items: OrderedDict[tuple[int, str], Episode] = OrderedDict()
        self.lock = threading.Lock()

    def get(self, key: tuple[int, str]) -> Episode | None:
        with self.lock:
            ep = self.items.get(key)
            if ep is not None:
                self.items.move_to_end(key)
            return ep

    def put(self, episode: Episode) -> None:
        with self.lock:
            self.items[episode.key] = episode
            self.items.move_to_end(episode.key)
            while len(self.items) > self.size:
                self.items.popitem(last=False)
