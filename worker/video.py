"""Videos of replays: an MP4 and a GIF preview, rendered offscreen with MuJoCo's renderer.

One or more replays of the same draw (task, terrain smoothness, episode seed: the same
terrain, start and target) are drawn in one scene, each robot in its colour, on one clock
(a robot whose episode ended stands at its last pose). Frame k is the state after
environment step k (frame 0 the initial state), at 1 / ``DT`` = 20 frames per second: real
time.

Speed: drawing the whole 800 m x 80 m height field costs seconds per frame in software
OpenGL, so the scene is built anew around the episode: the terrain is cropped to the paths
and the target plus a margin (decimated beyond :attr:`VideoConfig.max_side` vertices a side)
and coloured by height through a texture with a 1 m grid baked in, like the viewer
(``worker.shading``), so bumps of 0.1 m read in the video too (issue 15.4).

OpenGL: MuJoCo picks its GL backend (``MUJOCO_GL``) once, when it is first imported, and a
worker has imported it long before (training, evaluation). So a worker renders in a child
process (:func:`render_in_subprocess`, ``python -m worker.video``) with ``MUJOCO_GL=egl``
(Mesa's software EGL works without a GPU or display), falling back to ``osmesa``; the child
reports progress on its stdout. Encoding: ffmpeg from the ``imageio-ffmpeg`` wheel (H.264,
yuv420p, faststart: plays in browsers), the GIF with Pillow.
"""

from __future__ import annotations

import ctypes.util
import itertools
import json
import math
import os
import subprocess
import sys
import tempfile
import threading
import time
from collections.abc import Callable, Iterator, Mapping, Sequence
from dataclasses import asdict, dataclass, field, fields
from pathlib import Path
from typing import TYPE_CHECKING, Any, Final

import numpy as np
import numpy.typing as npt

from worker.sim import constants as C

if TYPE_CHECKING:
    import mujoco

MAX_ACTORS: Final = 4
"""Most replays one video shows together (the side-by-side view shows two to four)."""
MAX_FRAMES: Final = 20_000
"""Most frames one video renders (Task 3's 1600 steps fit many times over)."""
DEFAULT_COLORS: Final[tuple[str, ...]] = ("#1f77b4", "#d62728", "#2ca02c", "#9467bd")
"""Robot colours of a video of several replays when the caller names none."""
TARGET_RGBA: Final = (0.86, 0.16, 0.16, 1.0)
PATH_WIDTH_PX: Final = 3.0
"""Width of the drawn path (a line, in pixels: cheaper to draw than capsules)."""
GRID_RGB: Final = np.array([40, 52, 40], dtype=np.float64)
GRID_LINE_M: Final = 0.03
"""Width of the grid lines baked into the terrain texture."""
MAZE_ELEVATION_DEG: Final = -70.0
MAZE_EXTRA_DISTANCE_M: Final = 3.0
MP4_NAME: Final = "video.mp4"
GIF_NAME: Final = "preview.gif"


class VideoError(Exception):
    """The video cannot be made from these inputs (the message says why)."""


class RendererUnavailableError(VideoError):
    """No offscreen OpenGL for MuJoCo on this machine (the message names what is missing)."""


def _even(name: str, value: int, lo: int, hi: int) -> None:
    if isinstance(value, bool) or not isinstance(value, int) or not lo <= value <= hi \
            or value % 2:
        raise VideoError(f"{name}: an even number of pixels in [{lo}, {hi}], got {value!r}")


@dataclass(frozen=True)
class VideoConfig:
    """How a video is rendered and encoded."""

    width: int = 480
    """Frame width in pixels (even: H.264's yuv420p needs it)."""
    height: int = 360
    """Frame height in pixels (even)."""
    gif_width: int = 240
    """Width of the GIF preview (its height keeps the aspect ratio)."""
    gif_every: int = 2
    """The preview keeps every this many frames (10 frames per second)."""
    crf: int = 26
    """H.264 quality (libx264 CRF: lower is better and larger)."""
    margin_m: float = 6.0
    """Terrain drawn around the paths and the target (the camera sees about this far)."""
    max_side: int = 256
    """Most height-field vertices along one side of the cropped terrain; beyond, decimated."""
    texels_per_m: int = 32
    """Resolution of the terrain's colour texture (capped at 2048 texels a side)."""
    grid_m: float = 1.0
    """Spacing of the grid lines on the terrain (0: none)."""
    distance_m: float = 4.0
    """Camera distance from the robots (more when several robots are far apart)."""
    elevation_deg: float = -28.0
    """Camera elevation (negative: looking down)."""
    shadows: bool = False
    """Shadow maps: an extra pass per frame that software rendering pays dearly for."""
    samples: int = 0
    """Multisampling (anti-aliasing) samples per pixel; 0: off (software rendering)."""

    def __post_init__(self) -> None:
        _even("width", self.width, 64, 1920)
        _even("height", self.height, 64, 1080)
        _even("gif_width", self.gif_width, 32, 640)
        for name, value, lo, hi in (("gif_every", self.gif_every, 1, 10),
                                    ("crf", self.crf, 0, 51),
                                    ("samples", self.samples, 0, 8),
                                    ("max_side", self.max_side, 16, 1024),
                                    ("texels_per_m", self.texels_per_m, 1, 64)):
            if isinstance(value, bool) or not isinstance(value, int) or not lo <= value <= hi:
                raise VideoError(f"{name}: an integer in [{lo}, {hi}], got {value!r}")
        for name, num, flo, fhi in (("margin_m", self.margin_m, 1.0, 50.0),
                                    ("grid_m", self.grid_m, 0.0, 10.0),
                                    ("distance_m", self.distance_m, 1.0, 50.0),
                                    ("elevation_deg", self.elevation_deg, -90.0, 0.0)):
            if isinstance(num, bool) or not isinstance(num, int | float) \
                    or not math.isfinite(num) or not flo <= num <= fhi:
                raise VideoError(f"{name}: a number in [{flo}, {fhi}], got {num!r}")

    @classmethod
    def from_dict(cls, raw: Mapping[str, Any]) -> VideoConfig:
        known = {f.name for f in fields(cls)}
        unknown = sorted(set(raw) - known)
        if unknown:
            raise VideoError(f"unknown video settings {unknown}; known: {sorted(known)}")
        return cls(**dict(raw))

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)


def parse_color(value: str) -> tuple[float, float, float, float]:
    """``#rrggbb`` as RGBA in [0, 1]."""
    if not isinstance(value, str) or len(value) != 7 or value[0] != "#":
        raise VideoError(f"colour: '#rrggbb', got {value!r}")
    try:
        r, g, b = (int(value[k:k + 2], 16) / 255.0 for k in (1, 3, 5))
    except ValueError:
        raise VideoError(f"colour: '#rrggbb', got {value!r}") from None
    return (r, g, b, 1.0)


# ---------------------------------------------------------------------------- inputs


@dataclass(frozen=True)
class Draw:
    """What rebuilds an episode's terrain, start and target (``AntTaskEnv.reset(seed)``)."""

    task: int
    smoothness: float
    seed: int | None


@dataclass(frozen=True)
class Actor:
    """One robot of the video: its replay's poses and its colour (None: the model's)."""

    qpos: npt.NDArray[np.float64]
    """(T + 1, 15)."""
    target_xy: tuple[float, float]
    color: tuple[float, float, float, float] | None = None


def draw_of(meta: Mapping[str, Any], where: str) -> Draw:
    task = meta.get("task")
    if task not in (1, 2, 3):
        raise VideoError(f"{where}: meta.task must be 1, 2 or 3, got {task!r}")
    smoothness = meta.get("smoothness", 1.0)
    if isinstance(smoothness, bool) or not isinstance(smoothness, int | float) \
            or not 0.0 <= float(smoothness) <= 1.0:
        raise VideoError(f"{where}: meta.smoothness must be in [0, 1], got {smoothness!r}")
    seed = meta.get("seed")
    if seed is not None and (isinstance(seed, bool) or not isinstance(seed, int)):
        raise VideoError(f"{where}: meta.seed must be an integer, got {seed!r}")
    return Draw(int(task), float(smoothness), seed)


def actors_of(replays: Sequence[Mapping[str, Any]], colors: Sequence[str] | None = None,
              names: Sequence[str] | None = None) -> tuple[Draw, list[Actor]]:
    """The draw the replays share and one actor per replay (``worker.replay.load_replay``
    dicts). Several replays must be of the same draw: they are drawn on one terrain."""
    if not 1 <= len(replays) <= MAX_ACTORS:
        raise VideoError(f"a video shows 1 to {MAX_ACTORS} replays, got {len(replays)}")
    if colors is not None and len(colors) != len(replays):
        raise VideoError(f"{len(colors)} colours for {len(replays)} replays")
    labels = list(names) if names is not None else [f"replay {i}" for i in range(len(replays))]
    draws = [draw_of(r.get("meta") or {}, labels[i]) for i, r in enumerate(replays)]
    for label, d in zip(labels[1:], draws[1:], strict=True):
        if d != draws[0]:
            raise VideoError(
                f"{label} is of another draw (task {d.task}, smoothness {d.smoothness:g}, seed "
                f"{d.seed}) than {labels[0]} (task {draws[0].task}, smoothness "
                f"{draws[0].smoothness:g}, seed {draws[0].seed}); a video shows one terrain")
    actors = []
    for i, r in enumerate(replays):
        q = np.asarray(r.get("qpos"), dtype=np.float64)
        if q.ndim != 2 or q.shape[1] != C.NQ or q.shape[0] < 1:
            raise VideoError(f"{labels[i]}: qpos must be (T+1) x {C.NQ}, got {q.shape}")
        if q.shape[0] > MAX_FRAMES:
            raise VideoError(f"{labels[i]}: {q.shape[0]} frames; a video has at most "
                             f"{MAX_FRAMES}")
        if not np.isfinite(q).all():
            raise VideoError(f"{labels[i]}: qpos has non-finite values")
        t = (r.get("meta") or {}).get("target_xy") or [0.0, 0.0]
        target = (float(t[0]), float(t[1])) if len(t) == 2 else (0.0, 0.0)
        color = None
        if colors is not None:
            color = parse_color(colors[i])
        elif len(replays) > 1:
            color = parse_color(DEFAULT_COLORS[i])
        actors.append(Actor(qpos=q, target_xy=target, color=color))
    return draws[0], actors


# ---------------------------------------------------------------------------- the scene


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

    def heights(self) -> npt.NDArray[np.float64]:
        from worker.sim import terrain as T

        out: npt.NDArray[np.float64] = self.data.astype(np.float64) * T.ELEVATION_Z \
            + self.z_offset
        return out

    def ground(self, x: npt.ArrayLike, y: npt.ArrayLike) -> npt.NDArray[np.float64]:
        """Surface height at (x, y), bilinear (clamped to the patch)."""
        from scipy import ndimage

        nr, nc = self.data.shape
        x, y = np.atleast_1d(x), np.atleast_1d(y)
        c = (np.asarray(x, dtype=np.float64) - self.x0) / max(self.x1 - self.x0, 1e-9) * (nc - 1)
        r = (np.asarray(y, dtype=np.float64) - self.y0) / max(self.y1 - self.y0, 1e-9) * (nr - 1)
        out: npt.NDArray[np.float64] = ndimage.map_coordinates(
            self.heights(), [np.clip(r, 0, nr - 1), np.clip(c, 0, nc - 1)], order=1)
        return out


def crop(grid: npt.NDArray[np.float32], z_offset: float, xy: npt.NDArray[np.float64],
         margin: float, max_side: int) -> Patch:
    """The height field (NROW x NCOL, the env's) over the bounding box of ``xy`` plus
    ``margin``; a regular subgrid (every ``stride``-th vertex) when larger than ``max_side``."""
    from worker.sim import terrain as T

    lo = xy.min(axis=0) - margin
    hi = xy.max(axis=0) + margin

    def index(v: float, half: float, n: int) -> int:
        return int(np.clip(math.floor((v + half) / (2 * half) * (n - 1)), 0, n - 1))

    c0, c1 = index(lo[0], T.SIZE_X, T.NCOL), index(hi[0], T.SIZE_X, T.NCOL) + 1
    r0, r1 = index(lo[1], T.SIZE_Y, T.NROW), index(hi[1], T.SIZE_Y, T.NROW) + 1
    c1, r1 = min(c1, T.NCOL - 1), min(r1, T.NROW - 1)
    stride = max(1, math.ceil(max(c1 - c0, r1 - r0) / (max_side - 1)))
    # A height field is regular: the last vertex is on the stride, not clamped to c1.
    cols = np.arange(c0, c1 + 1, stride)
    rows = np.arange(r0, r1 + 1, stride)
    if cols.size < 2 or rows.size < 2:
        raise VideoError("the episode's path leaves no terrain to draw")

    def world_x(c: int) -> float:
        return -T.SIZE_X + 2 * T.SIZE_X * c / (T.NCOL - 1)

    def world_y(r: int) -> float:
        return -T.SIZE_Y + 2 * T.SIZE_Y * r / (T.NROW - 1)

    data = np.ascontiguousarray(grid[np.ix_(rows, cols)], dtype=np.float32)
    return Patch(data=data, x0=world_x(int(cols[0])), x1=world_x(int(cols[-1])),
                 y0=world_y(int(rows[0])), y1=world_y(int(rows[-1])), z_offset=z_offset)


def terrain_texture(patch: Patch, texels_per_m: int, grid_m: float) -> npt.NDArray[np.uint8]:
    """(H, W, 3) colours by height over the patch with a grid every ``grid_m`` metres.

    MuJoCo maps a 2D texture once over a height field (texrepeat 1): texture column 0 at
    the field's -x edge, texture row 0 at its +y edge.
    """
    from scipy import ndimage

    from worker.shading import height_colors

    nr, nc = patch.data.shape
    w_m, h_m = patch.x1 - patch.x0, patch.y1 - patch.y0
    width = int(np.clip(round(w_m * texels_per_m), 8, 2048))
    height = int(np.clip(round(h_m * texels_per_m), 8, 2048))
    xs = patch.x0 + (np.arange(width) + 0.5) / width * w_m
    ys = patch.y1 - (np.arange(height) + 0.5) / height * h_m  # row 0 at +y
    cc = (xs - patch.x0) / w_m * (nc - 1)
    rr = (ys - patch.y0) / h_m * (nr - 1)
    R, CC = np.meshgrid(rr, cc, indexing="ij")
    z = ndimage.map_coordinates(patch.heights(), [R, CC], order=1)
    rgb = height_colors(z).astype(np.float64)
    if grid_m > 0:
        # A texel is on a line if a multiple of grid_m falls within it (or GRID_LINE_M).
        half = max(GRID_LINE_M, 1.0 / texels_per_m) / 2
        on_x = np.floor((xs - half) / grid_m) != np.floor((xs + half) / grid_m)
        on_y = np.floor((ys - half) / grid_m) != np.floor((ys + half) / grid_m)
        line = on_y[:, None] | on_x[None, :]
        rgb[line] = 0.6 * rgb[line] + 0.4 * GRID_RGB
    out: npt.NDArray[np.uint8] = np.ascontiguousarray(np.round(rgb).astype(np.uint8))
    return out


class Stage:
    """The scene of one video: a model of the task with the cropped, coloured terrain, one
    ``MjData`` per actor, and an offscreen renderer. :meth:`frame` draws frame ``k``."""

    def __init__(self, draw: Draw, actors: Sequence[Actor], cfg: VideoConfig) -> None:
        import mujoco

        from worker.sim import model as M
        from worker.sim import terrain as T
        from worker.sim.envs import TASKS, AntTaskEnv

        self.cfg = cfg
        self.actors = list(actors)
        self.frames = max(a.qpos.shape[0] for a in actors)
        env = AntTaskEnv(task=draw.task, smoothness=draw.smoothness)
        env.reset(seed=draw.seed if draw.seed is not None else 0)
        hid = mujoco.mj_name2id(env.model, mujoco.mjtObj.mjOBJ_HFIELD, C.HFIELD_NAME)
        adr = int(env.model.hfield_adr[hid])
        grid = env.model.hfield_data[adr: adr + T.NROW * T.NCOL].reshape(T.NROW, T.NCOL)
        z_offset = env.terrain_offset
        if draw.seed is None and draw.smoothness != 1.0:
            # Without the seed the terrain is unknown: flat, not a wrong one (as the viewer).
            grid = np.zeros_like(grid)
            z_offset = 0.0
        torso = [a.qpos[:, :2] for a in actors]
        targets = np.array([a.target_xy for a in actors], dtype=np.float64)
        self.patch = crop(grid, z_offset, np.vstack([*torso, targets]), cfg.margin_m,
                          cfg.max_side)
        spec = M.build_spec(M.ModelConfig(maze=TASKS[draw.task].maze))
        self._terrain(spec, mujoco)
        spec.visual.global_.offwidth = max(cfg.width, 640)
        spec.visual.global_.offheight = max(cfg.height, 480)
        # Multisampling and finely tessellated capsules cost a software rasteriser dearly.
        spec.visual.quality.offsamples = cfg.samples
        spec.visual.quality.numslices = 16
        spec.visual.quality.numstacks = 8
        self.model = spec.compile()
        # The compiler normalizes height-field data to [0, 1]; the crop keeps the field's units.
        self.model.hfield_data[:] = self.patch.data.reshape(-1)
        for name in (C.GOAL_BODY, *C.MAZE_MARKER_BODIES):
            src = mujoco.mj_name2id(env.model, mujoco.mjtObj.mjOBJ_BODY, name)
            dst = mujoco.mj_name2id(self.model, mujoco.mjtObj.mjOBJ_BODY, name)
            if src >= 0 and dst >= 0:
                self.model.body_pos[dst] = env.model.body_pos[src]
        goal = mujoco.mj_name2id(self.model, mujoco.mjtObj.mjOBJ_BODY, C.GOAL_BODY)
        self.model.body_pos[goal, :2] = actors[0].target_xy  # the recorded target
        self.target = np.array([*actors[0].target_xy,
                                float(self.patch.ground(*actors[0].target_xy)[0])])
        self.datas = [mujoco.MjData(self.model) for _ in actors]
        self.sinks = self._sinks(draw, TASKS) if len(actors) == 1 else {}
        self.marker_z = {b: float(self.model.body_pos[b, 2]) for b in self.sinks}
        self.path_z = [self.patch.ground(a.qpos[:, 0], a.qpos[:, 1]) + 0.02 for a in actors]
        self.lookat, self.distance, self.azimuth = self._camera_track()
        self.option = mujoco.MjvOption()
        self.pert = mujoco.MjvPerturb()
        self.camera = mujoco.MjvCamera()
        self.camera.type = mujoco.mjtCamera.mjCAMERA_FREE
        self.maze = TASKS[draw.task].maze
        # In the maze, walls 2 m high hide a robot seen from behind: look down from above.
        self.camera.elevation = min(cfg.elevation_deg, MAZE_ELEVATION_DEG) if self.maze \
            else cfg.elevation_deg
        if self.maze:
            self.distance = self.distance + MAZE_EXTRA_DISTANCE_M
        self.camera.azimuth = self.azimuth
        path_geoms = sum(a.qpos.shape[0] for a in actors) // 2 + 8
        self.renderer = mujoco.Renderer(self.model, cfg.height, cfg.width,
                                        max_geom=self.model.ngeom * len(actors) + path_geoms
                                        + 100)
        flags = self.renderer.scene.flags
        flags[mujoco.mjtRndFlag.mjRND_SHADOW] = int(cfg.shadows)
        flags[mujoco.mjtRndFlag.mjRND_REFLECTION] = 0
        flags[mujoco.mjtRndFlag.mjRND_SKYBOX] = 1

    def _terrain(self, spec: mujoco.MjSpec, mujoco: Any) -> None:
        from worker.sim import terrain as T

        p = self.patch
        nr, nc = p.data.shape
        hfield = spec.hfield(C.HFIELD_NAME)
        hfield.nrow, hfield.ncol = nr, nc
        hfield.size = [(p.x1 - p.x0) / 2, (p.y1 - p.y0) / 2, T.ELEVATION_Z, T.BASE_Z]
        hfield.userdata = p.data.reshape(-1).tolist()
        tex = terrain_texture(p, self.cfg.texels_per_m, self.cfg.grid_m)
        texture = spec.add_texture(name="terrain_shade", type=mujoco.mjtTexture.mjTEXTURE_2D,
                                   width=tex.shape[1], height=tex.shape[0], nchannel=3)
        texture.data = tex.tobytes()
        material = spec.add_material(name="terrain_shade", specular=0.05, shininess=0.1,
                                     reflectance=0.0)
        material.textures[mujoco.mjtTextureRole.mjTEXROLE_RGB] = "terrain_shade"
        floor = spec.geom(C.FLOOR_GEOM)
        floor.pos = [(p.x0 + p.x1) / 2, (p.y0 + p.y1) / 2, p.z_offset]
        floor.material = "terrain_shade"
        floor.rgba = [1.0, 1.0, 1.0, 1.0]

    def _sinks(self, draw: Draw, tasks: Mapping[int, Any]) -> dict[int, int]:
        """Marker body -> first frame its subgoal cell was entered (Task 3: the env sinks
        the next marker once the torso enters a subgoal region)."""
        import mujoco

        cfg = tasks[draw.task]
        if not cfg.maze:
            return {}
        q = self.actors[0].qpos
        out: dict[int, int] = {}
        for region, marker in zip(cfg.subgoal_regions, C.MAZE_MARKER_BODIES[1:], strict=False):
            inside = [i for i in range(1, q.shape[0]) if region.contains(q[i, 0], q[i, 1])]
            body = mujoco.mj_name2id(self.model, mujoco.mjtObj.mjOBJ_BODY, marker)
            if inside and body >= 0:
                out[body] = inside[0]
        return out

    def _camera_track(self) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.float64], float]:
        """Where the camera looks at each frame (the robots' centre, smoothed over 1 s), its
        distance at each frame and its azimuth."""
        n = self.frames
        xy = np.stack([self._pose_xy(a, n) for a in self.actors])  # (actors, frames, 2)
        centre = xy.mean(axis=0)
        k = 21
        pad = np.pad(centre, ((k // 2, k // 2), (0, 0)), mode="edge")
        kernel = np.ones(k) / k
        smooth = np.stack([np.convolve(pad[:, j], kernel, mode="valid") for j in range(2)],
                          axis=1)
        spread = np.linalg.norm(xy - centre[None], axis=2).max(axis=0)
        lookat = np.column_stack([smooth, self.patch.ground(smooth[:, 0], smooth[:, 1]) + 0.3])
        distance = self.cfg.distance_m + 1.5 * np.maximum.accumulate(spread)
        start = centre[0]
        target = np.asarray(self.actors[0].target_xy)
        d = target - start
        # Behind the start, looking toward the target (which then stays in view).
        azimuth = math.degrees(math.atan2(d[1], d[0])) if np.hypot(*d) > 0.1 else 90.0
        return lookat, distance, azimuth

    @staticmethod
    def _pose_xy(actor: Actor, n: int) -> npt.NDArray[np.float64]:
        q = actor.qpos[:, :2]
        if q.shape[0] < n:
            q = np.vstack([q, np.repeat(q[-1:], n - q.shape[0], axis=0)])
        return q

    def frame(self, k: int) -> npt.NDArray[np.uint8]:
        """The RGB image (height, width, 3) of frame ``k``."""
        import mujoco

        for body, start in self.sinks.items():
            self.model.body_pos[body, 2] = self.marker_z[body] - (1.0 if k >= start else 0.0)
        for actor, data in zip(self.actors, self.datas, strict=True):
            data.qpos[:] = actor.qpos[min(k, actor.qpos.shape[0] - 1)]
            mujoco.mj_kinematics(self.model, data)
            mujoco.mj_camlight(self.model, data)
        self.camera.lookat[:] = self.lookat[k]
        self.camera.distance = float(self.distance[k])
        scene = self.renderer.scene
        self.renderer.update_scene(self.datas[0], camera=self.camera, scene_option=self.option)
        self._recolor(scene, 0, 0)
        for i, data in enumerate(self.datas[1:], start=1):
            first = scene.ngeom
            mujoco.mjv_addGeoms(self.model, data, self.option, self.pert,
                                mujoco.mjtCatBit.mjCAT_DYNAMIC, scene)
            self._recolor(scene, i, first)
        for i, actor in enumerate(self.actors):
            self._path(scene, i, actor, k)
        self._pole(scene)
        image: npt.NDArray[np.uint8] = self.renderer.render()
        return image

    def _recolor(self, scene: mujoco.MjvScene, i: int, first: int) -> None:
        import mujoco

        color = self.actors[i].color
        if color is None:
            return
        for g in range(first, scene.ngeom):
            geom = scene.geoms[g]
            if geom.category == mujoco.mjtCatBit.mjCAT_DYNAMIC:
                geom.rgba[:] = color

    def _room(self, scene: mujoco.MjvScene) -> bool:
        return bool(scene.ngeom < scene.maxgeom)

    def _path(self, scene: mujoco.MjvScene, i: int, actor: Actor, k: int) -> None:
        """The torso's path on the ground so far (every second frame)."""
        import mujoco

        last = min(k, actor.qpos.shape[0] - 1)
        pts = np.column_stack([actor.qpos[: last + 1: 2, :2], self.path_z[i][: last + 1: 2]])
        if last % 2:
            pts = np.vstack([pts, [*actor.qpos[last, :2], self.path_z[i][last]]])
        rgba = np.array(actor.color if actor.color is not None else (0.12, 0.43, 0.9, 1.0),
                        dtype=np.float32)
        for a, b in itertools.pairwise(pts):
            if not self._room(scene) or np.allclose(a, b):
                continue
            geom = scene.geoms[scene.ngeom]
            mujoco.mjv_initGeom(geom, mujoco.mjtGeom.mjGEOM_LINE, np.zeros(3), np.zeros(3),
                                np.eye(3).reshape(-1), rgba)
            mujoco.mjv_connector(geom, mujoco.mjtGeom.mjGEOM_LINE, PATH_WIDTH_PX, a, b)
            geom.category = mujoco.mjtCatBit.mjCAT_DECOR
            scene.ngeom += 1

    def _pole(self, scene: mujoco.MjvScene) -> None:
        """A red pole on the target, visible from afar."""
        import mujoco

        if not self._room(scene):
            return
        geom = scene.geoms[scene.ngeom]
        mujoco.mjv_initGeom(geom, mujoco.mjtGeom.mjGEOM_CYLINDER, np.array([0.03, 0.5, 0.0]),
                            self.target + np.array([0.0, 0.0, 0.5]), np.eye(3).reshape(-1),
                            np.array(TARGET_RGBA, dtype=np.float32))
        geom.category = mujoco.mjtCatBit.mjCAT_DECOR
        scene.ngeom += 1

    def close(self) -> None:
        self.renderer.close()


# ---------------------------------------------------------------------------- encoding


@dataclass(frozen=True)
class VideoFiles:
    """What :func:`render` wrote."""

    mp4: Path
    gif: Path
    frames: int
    width: int
    height: int
    gif_frames: int
    fps: float
    seconds: float
    """Wall time of the render and encoding."""
    timings: dict[str, float] = field(default_factory=dict)
    """Seconds spent building the scene, rendering, encoding."""

    def to_dict(self) -> dict[str, Any]:
        out = asdict(self)
        out["mp4"], out["gif"] = str(self.mp4), str(self.gif)
        return out


Progress = Callable[[int, int], None]


def _mp4_writer(path: Path, cfg: VideoConfig, fps: float) -> Any:
    import imageio_ffmpeg

    writer = imageio_ffmpeg.write_frames(
        str(path), (cfg.width, cfg.height), fps=fps, codec="libx264", pix_fmt_in="rgb24",
        pix_fmt_out="yuv420p", quality=None, macro_block_size=2, ffmpeg_log_level="error",
        output_params=["-crf", str(cfg.crf), "-preset", "veryfast", "-movflags", "+faststart"])
    writer.send(None)  # starts ffmpeg
    return writer


def render(replays: Sequence[Mapping[str, Any]], out_dir: Path,
           cfg: VideoConfig | None = None, *, colors: Sequence[str] | None = None,
           names: Sequence[str] | None = None, progress: Progress | None = None,
           should_stop: Callable[[], bool] | None = None) -> VideoFiles:
    """Render ``replays`` (one draw) to ``out_dir``/video.mp4 and preview.gif, in this
    process: MuJoCo must have been imported with a working ``MUJOCO_GL`` (else use
    :func:`render_in_subprocess`). ``progress(done, total)`` after each frame."""
    from PIL import Image

    cfg = cfg or VideoConfig()
    t0 = time.perf_counter()
    draw, actors = actors_of(replays, colors, names)
    out_dir.mkdir(parents=True, exist_ok=True)
    mp4, gif = out_dir / MP4_NAME, out_dir / GIF_NAME
    stage = Stage(draw, actors, cfg)
    t_scene = time.perf_counter() - t0
    fps = 1.0 / C.DT
    gif_h = max(2, round(cfg.gif_width * cfg.height / cfg.width / 2) * 2)
    previews: list[Any] = []
    t_render = t_encode = 0.0
    writer = _mp4_writer(mp4, cfg, fps)
    try:
        for k in range(stage.frames):
            if should_stop is not None and should_stop():
                raise VideoError("stopped")
            t1 = time.perf_counter()
            img = stage.frame(k)
            t2 = time.perf_counter()
            writer.send(np.ascontiguousarray(img))
            if k % cfg.gif_every == 0:
                small = Image.fromarray(img).resize((cfg.gif_width, gif_h),
                                                    Image.Resampling.BILINEAR)
                previews.append(small.quantize(colors=64, method=Image.Quantize.FASTOCTREE,
                                               dither=Image.Dither.NONE))
            t_render += t2 - t1
            t_encode += time.perf_counter() - t2
            if progress is not None:
                progress(k + 1, stage.frames)
    finally:
        writer.close()
        stage.close()
    t3 = time.perf_counter()
    previews[0].save(gif, save_all=True, append_images=previews[1:], loop=0,
                     duration=round(1000 * C.DT * cfg.gif_every), disposal=1)
    t_encode += time.perf_counter() - t3
    return VideoFiles(mp4=mp4, gif=gif, frames=stage.frames, width=cfg.width,
                      height=cfg.height, gif_frames=len(previews), fps=fps,
                      seconds=time.perf_counter() - t0,
                      timings={"scene": t_scene, "render": t_render, "encode": t_encode})


def probe_mp4(path: Path) -> tuple[int, int, int]:
    """(frames, width, height) of an MP4, decoded with the ffmpeg that wrote it."""
    import imageio_ffmpeg

    reader = imageio_ffmpeg.read_frames(str(path))
    meta = reader.__next__()
    width, height = (int(v) for v in meta["size"])
    n = sum(1 for _ in reader)
    return n, width, height


# ---------------------------------------------------------------------------- child process


def gl_backends() -> list[str]:
    """The offscreen GL backends to try, in order: ``MUJOCO_GL`` if set, else EGL and then
    OSMesa where their libraries are installed. Raises :class:`RendererUnavailableError`
    naming what is missing when there is none."""
    chosen = os.environ.get("MUJOCO_GL", "").strip().lower()
    if chosen:
        return [chosen]
    found = [name for name, lib in (("egl", "EGL"), ("osmesa", "OSMesa"))
             if ctypes.util.find_library(lib)]
    if not found:
        raise RendererUnavailableError(
            "no offscreen OpenGL for MuJoCo: libEGL is missing (Debian: apt-get install libegl1 "
            "libegl-mesa0 libgl1-mesa-dri) and so is libOSMesa (Debian: apt-get install "
            "libosmesa6)")
    return found


@dataclass(frozen=True)
class RenderRequest:
    """What the child process renders (a JSON file)."""

    replays: list[str]
    """Paths of ``.npz`` replays (``worker.replay``) of one draw."""
    out_dir: str
    config: dict[str, Any] = field(default_factory=dict)
    colors: list[str] | None = None
    names: list[str] | None = None


def render_in_subprocess(request: RenderRequest, *, progress: Progress | None = None,
                         should_stop: Callable[[], bool] | None = None,
                         timeout_s: float = 3600.0) -> VideoFiles:
    """Render in a child process (``python -m worker.video REQUEST``) with an offscreen GL
    backend, trying EGL, then OSMesa. Raises :class:`VideoError` for bad inputs (not
    retried with another backend) and :class:`RendererUnavailableError` when no backend
    works (with each one's reason)."""
    VideoConfig.from_dict(request.config)  # bad settings fail here, not in the child
    failures = []
    for backend in gl_backends():
        kind, message, files = _child(request, backend, progress, should_stop, timeout_s)
        if files is not None:
            return files
        if kind != "renderer":
            raise VideoError(message)
        failures.append(f"MUJOCO_GL={backend}: {message}")
    raise RendererUnavailableError("no offscreen OpenGL backend works: " + "; ".join(failures))


def _child(request: RenderRequest, backend: str, progress: Progress | None,
           should_stop: Callable[[], bool] | None,
           timeout_s: float) -> tuple[str, str, VideoFiles | None]:
    with tempfile.NamedTemporaryFile("w", suffix=".json", delete=False) as fh:
        json.dump(asdict(request), fh)
        spec_path = fh.name
    env = {**os.environ, "MUJOCO_GL": backend}
    env.pop("PYOPENGL_PLATFORM", None)  # each backend sets its own
    # stderr to a file: a pipe nobody reads while the child runs could fill and block it.
    with tempfile.TemporaryFile("w+") as err_file:
        proc = subprocess.Popen([sys.executable, "-m", "worker.video", spec_path], env=env,
                                stdout=subprocess.PIPE, stderr=err_file, text=True,
                                cwd=str(Path(__file__).resolve().parent.parent))
        why: list[str] = []
        finished = threading.Event()

        def watch() -> None:  # ends a child that hangs (no line to read) or is no longer wanted
            deadline = time.monotonic() + timeout_s
            while not finished.wait(0.5):
                if should_stop is not None and should_stop():
                    why.append("stopped")
                elif time.monotonic() > deadline:
                    why.append(f"rendering took longer than {timeout_s:g} s")
                else:
                    continue
                proc.kill()
                return

        watchdog = threading.Thread(target=watch, name="video-watchdog", daemon=True)
        watchdog.start()
        last: dict[str, Any] = {}
        try:
            assert proc.stdout is not None
            for line in proc.stdout:
                msg = json.loads(line) if line.startswith("{") else {}
                if "done" in msg and progress is not None:
                    progress(int(msg["done"]), int(msg["total"]))
                elif "result" in msg or "error" in msg:
                    last = msg
            code = proc.wait()
        finally:
            finished.set()
            if proc.poll() is None:
                proc.kill()
            proc.wait()
            watchdog.join()
            if proc.stdout is not None:
                proc.stdout.close()
            err_file.seek(0)
            err = err_file.read()[-4000:]
            Path(spec_path).unlink(missing_ok=True)
    if why:
        raise VideoError(why[0])
    if code == 0 and "result" in last:
        r = last["result"]
        return "", "", VideoFiles(
            mp4=Path(r["mp4"]), gif=Path(r["gif"]), frames=r["frames"], width=r["width"],
            height=r["height"], gif_frames=r["gif_frames"], fps=r["fps"], seconds=r["seconds"],
            timings=r.get("timings", {}))
    if "error" in last:
        return str(last.get("kind", "input")), str(last["error"]), None
    tail = err.strip().splitlines()[-1] if err.strip() else f"exit code {code}"
    return "renderer", f"the renderer process died ({tail})", None


def _main(argv: Sequence[str]) -> int:
    """Child entry: render the request in ``argv[0]``; JSON lines on stdout."""
    from worker.replay import load_replay

    def say(msg: Mapping[str, Any]) -> None:
        sys.stdout.write(json.dumps(msg) + "\n")
        sys.stdout.flush()

    try:
        raw = json.loads(Path(argv[0]).read_text(encoding="utf-8"))
        req = RenderRequest(**raw)
        cfg = VideoConfig.from_dict(req.config)
        replays = []
        for path in req.replays:
            try:
                replays.append(load_replay(Path(path)))
            except (OSError, ValueError, KeyError) as exc:
                raise VideoError(f"{Path(path).name} is not a readable replay: {exc}") from None
        draw_of_first = actors_of(replays, req.colors, req.names)  # inputs before GL
        del draw_of_first
    except (VideoError, TypeError, ValueError) as exc:
        say({"error": str(exc), "kind": "input"})
        return 2
    try:
        import mujoco

        mujoco.Renderer(mujoco.MjModel.from_xml_string("<mujoco/>"), 8, 8).close()
    except Exception as exc:  # no usable GL context with this backend
        say({"error": f"{type(exc).__name__}: {exc}", "kind": "renderer"})
        return 3
    last = [0.0]

    def report(done: int, total: int) -> None:
        now = time.monotonic()
        if done == total or now - last[0] >= 0.25:
            last[0] = now
            say({"done": done, "total": total})

    try:
        files = render(replays, Path(req.out_dir), cfg, colors=req.colors, names=req.names,
                       progress=report)
    except VideoError as exc:
        say({"error": str(exc), "kind": "input"})
        return 2
    except Exception as exc:  # a fault of the renderer's code, not of GL: no other backend
        say({"error": f"rendering failed: {type(exc).__name__}: {exc}", "kind": "internal"})
        raise
    say({"result": files.to_dict()})
    return 0


def iter_frames_mp4(path: Path) -> Iterator[npt.NDArray[np.uint8]]:
    """Decoded RGB frames of an MP4 (tests, previews)."""
    import imageio_ffmpeg

    reader = imageio_ffmpeg.read_frames(str(path))
    meta = reader.__next__()
    w, h = (int(v) for v in meta["size"])
    for raw in reader:
        yield np.frombuffer(raw, dtype=np.uint8).reshape(h, w, 3)


if __name__ == "__main__":
    sys.exit(_main(sys.argv[1:]))
