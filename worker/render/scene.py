"""The scene of a replay, shared by the video (``worker.render.stage``) and the 3D viewer
(``backend.viewer.episode``): the task's env with the episode's terrain, the window of the
height field around the episode, and the frames at which Task 3's markers sink.

Both draw the same ground because both crop it here. (They used to differ: the viewer
rounded a bound to the nearest vertex, which could leave up to half a cell of the episode's
box outside the drawn terrain; the video's rule, the vertex at or below the low bound and
the one past the high bound, covers the box and is the one kept.)

MuJoCo and the simulator load on first use, not on import: a worker that only asks for a
video in a child process stays free of both.
"""

from __future__ import annotations

import logging
import math
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
import numpy.typing as npt

from worker.render.spec import VideoError
from worker.sim import constants as C
from worker.sim import terrain as T

if TYPE_CHECKING:
    from worker.sim.envs import AntTaskEnv

log = logging.getLogger(__name__)

F64 = npt.NDArray[np.float64]
Ints = npt.NDArray[np.int64]

SINKING_MARKERS: tuple[str, ...] = C.MAZE_MARKER_BODIES[1:]
"""Task-3 subgoal markers (first, second) that the env sinks once their cell is entered."""


def task_env(task: int, smoothness: float, seed: int | None) -> AntTaskEnv:
    """The task's env with the episode's terrain, start and target in its model. Without
    the seed the terrain is unknown: flat, not a wrong one."""
    from worker.sim.envs import AntTaskEnv

    env = AntTaskEnv(task=task, smoothness=smoothness)
    env.reset(seed=seed if seed is not None else 0)
    if seed is None and smoothness != 1.0:
        log.warning("replay has no episode seed; drawing its terrain flat")
        env.set_terrain(np.zeros(T.NROW * T.NCOL, dtype=np.float32), 0.0)
    return env


def height_grid(env: AntTaskEnv) -> npt.NDArray[np.float32]:
    """The env's height field as (NROW, NCOL), in the field's units ([0, 1])."""
    import mujoco

    model = env.model
    hid = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_HFIELD, C.HFIELD_NAME)
    adr = int(model.hfield_adr[hid])
    grid: npt.NDArray[np.float32] = model.hfield_data[adr: adr + T.NROW * T.NCOL].reshape(
        T.NROW, T.NCOL)
    return grid


def _index(v: float, half: float, n: int) -> int:
    """The vertex at or below ``v`` on a grid of ``n`` vertices over [-half, half]."""
    return int(np.clip(math.floor((v + half) / (2 * half) * (n - 1)), 0, n - 1))


def window(xy: F64, margin: float, max_side: int) -> tuple[Ints, Ints]:
    """(rows, cols) of the height-field vertices over the bounding box of ``xy`` (k, 2)
    plus ``margin``: every ``stride``-th vertex, so that no side has more than
    ``max_side``. Regular (a height field must be): the last vertex is on the stride."""
    lo = xy.min(axis=0) - margin
    hi = xy.max(axis=0) + margin
    c0 = _index(lo[0], T.SIZE_X, T.NCOL)
    c1 = min(_index(hi[0], T.SIZE_X, T.NCOL) + 1, T.NCOL - 1)
    r0 = _index(lo[1], T.SIZE_Y, T.NROW)
    r1 = min(_index(hi[1], T.SIZE_Y, T.NROW) + 1, T.NROW - 1)
    stride = max(1, math.ceil(max(c1 - c0, r1 - r0) / (max_side - 1)))
    return np.arange(r0, r1 + 1, stride), np.arange(c0, c1 + 1, stride)


def world_x(cols: npt.ArrayLike) -> F64:
    """World x of height-field columns."""
    return np.asarray(-T.SIZE_X + 2 * T.SIZE_X * np.asarray(cols) / (T.NCOL - 1),
                      dtype=np.float64)


def world_y(rows: npt.ArrayLike) -> F64:
    """World y of height-field rows."""
    return np.asarray(-T.SIZE_Y + 2 * T.SIZE_Y * np.asarray(rows) / (T.NROW - 1),
                      dtype=np.float64)


def sink_frames(task: int, torso_xy: F64) -> dict[str, int]:
    """Marker body -> first frame (after frame 0) at which the torso is in the subgoal
    region the marker stands for: the env sinks marker k+1 once region k is entered
    (Task 3; no markers sink in the other tasks)."""
    from worker.sim.envs import TASKS

    cfg = TASKS[task]
    if not cfg.maze:
        return {}
    out: dict[str, int] = {}
    for region, marker in zip(cfg.subgoal_regions, SINKING_MARKERS, strict=False):
        inside = [i for i, (x, y) in enumerate(torso_xy.tolist()) if i > 0
                  and region.contains(x, y)]
        if inside:
            out[marker] = inside[0]
    return out


@dataclass(frozen=True)
class Patch:
    """The cropped height field: data in the field's units ([0, 1] x ELEVATION_Z) on a
    regular (rows, cols) grid with corners (x0, y0) .. (x1, y1)."""

    data: npt.NDArray[np.float32]
    x0: float
    x1: float
    y0: float
    y1: float
    z_offset: float

    def heights(self) -> F64:
        out: F64 = self.data.astype(np.float64) * T.ELEVATION_Z + self.z_offset
        return out

    def ground(self, x: npt.ArrayLike, y: npt.ArrayLike) -> F64:
        """Surface height at (x, y), bilinear (clamped to the patch)."""
        from scipy import ndimage

        nr, nc = self.data.shape
        x, y = np.atleast_1d(x), np.atleast_1d(y)
        c = (np.asarray(x, dtype=np.float64) - self.x0) / max(self.x1 - self.x0, 1e-9) * (nc - 1)
        r = (np.asarray(y, dtype=np.float64) - self.y0) / max(self.y1 - self.y0, 1e-9) * (nr - 1)
        out: F64 = ndimage.map_coordinates(
            self.heights(), [np.clip(r, 0, nr - 1), np.clip(c, 0, nc - 1)], order=1)
        return out


def crop(grid: npt.NDArray[np.float32], z_offset: float, xy: F64, margin: float,
         max_side: int) -> Patch:
    """The height field (NROW x NCOL, the env's) over :func:`window`."""
    rows, cols = window(xy, margin, max_side)
    if cols.size < 2 or rows.size < 2:
        raise VideoError("the episode's path leaves no terrain to draw")
    data = np.ascontiguousarray(grid[np.ix_(rows, cols)], dtype=np.float32)
    x, y = world_x(cols[[0, -1]]), world_y(rows[[0, -1]])
    return Patch(data=data, x0=float(x[0]), x1=float(x[1]), y0=float(y[0]), y1=float(y[1]),
                 z_offset=z_offset)
