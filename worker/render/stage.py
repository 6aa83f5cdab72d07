"""The offscreen scene of one video (:class:`Stage`): the task's model with the cropped
terrain coloured by height (a 1 m grid baked into its texture, like the viewer's), one
``MjData`` per robot, the camera that follows them, and MuJoCo's renderer.

Speed: drawing the whole 800 m x 80 m height field costs seconds per frame in software
OpenGL, so the scene is built anew around the episode: the terrain is cropped to the paths
and the target plus a margin (decimated beyond :attr:`VideoConfig.max_side` vertices a side)
and coloured by height through a texture, so bumps of 0.1 m read in the video too
(issue 15.4).
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Sequence
from typing import TYPE_CHECKING, Any, Final

import numpy as np
import numpy.typing as npt

from worker.render.scene import Patch, crop, height_grid, sink_frames, task_env
from worker.render.spec import Actor, Draw, VideoConfig
from worker.sim import constants as C

if TYPE_CHECKING:
    import mujoco

TARGET_RGBA: Final = (0.86, 0.16, 0.16, 1.0)
PATH_WIDTH_PX: Final = 3.0
"""Width of the drawn path (a line, in pixels: cheaper to draw than capsules)."""
GRID_RGB: Final = np.array([40, 52, 40], dtype=np.float64)
GRID_LINE_M: Final = 0.03
"""Width of the grid lines baked into the terrain texture."""
MAZE_ELEVATION_DEG: Final = -70.0
MAZE_EXTRA_DISTANCE_M: Final = 3.0


def terrain_texture(patch: Patch, texels_per_m: int, grid_m: float) -> npt.NDArray[np.uint8]:
    """(H, W, 3) colours by height over the patch with a grid every ``grid_m`` metres.

    MuJoCo maps a 2D texture once over a height field (texrepeat 1): texture column 0 at
    the field's -x edge, texture row 0 at its +y edge.
    """
    from scipy import ndimage

    from worker.render.shading import height_colors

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
        from worker.sim.envs import TASKS

        self.cfg = cfg
        self.actors = list(actors)
        self.frames = max(a.qpos.shape[0] for a in actors)
        env = task_env(draw.task, draw.smoothness, draw.seed)
        grid, z_offset = height_grid(env), env.terrain_offset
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
        self.sinks = self._sinks(draw) if len(actors) == 1 else {}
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

    def _sinks(self, draw: Draw) -> dict[int, int]:
        """Marker body -> first frame its subgoal cell was entered (:func:`sink_frames`)."""
        import mujoco

        out: dict[int, int] = {}
        for marker, frame in sink_frames(draw.task, self.actors[0].qpos[:, :2]).items():
            body = mujoco.mj_name2id(self.model, mujoco.mjtObj.mjOBJ_BODY, marker)
            if body >= 0:
                out[body] = frame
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
