"""An episode drawn in a viser scene: the model's geoms, the terrain, the overlays.

Every node lives under ``/episode`` in one browser's scene (``client.scene``), so each
browser can show its own episode at its own frame. Bodies are frames posed by forward
kinematics; their geoms are meshes in the body frame, as MuJoCo places them.
"""

from __future__ import annotations

from typing import Final

import mujoco
import numpy as np
import numpy.typing as npt
import trimesh
import viser

from backend.viewer.episode import Episode, GeomSpec

ROOT: Final = "/episode"
PATH_CHUNK: Final = 40
"""Frames per path segment node: passed chunks only toggle visibility, the current one
is re-sent, so drawing the path so far costs little per frame."""
PATH_COLOR: Final = (30, 110, 230)
TARGET_COLOR: Final = (220, 40, 40)
GRID_COLOR: Final = (40, 52, 40)
LABEL_LIFT_M: Final = 0.7

Mesh = tuple[npt.NDArray[np.float32], npt.NDArray[np.uint32]]


def geom_mesh(geom: GeomSpec) -> Mesh | None:
    """Vertices and faces of a primitive geom in its own frame; None for other types."""
    size = geom.size
    g = mujoco.mjtGeom
    if geom.kind == g.mjGEOM_SPHERE:
        mesh = trimesh.creation.icosphere(subdivisions=2, radius=size[0])
    elif geom.kind == g.mjGEOM_CAPSULE:  # size: radius, half-length of the cylinder part
        mesh = trimesh.creation.capsule(height=2 * size[1], radius=size[0], count=[16, 16])
    elif geom.kind == g.mjGEOM_CYLINDER:
        mesh = trimesh.creation.cylinder(radius=size[0], height=2 * size[1], sections=24)
    elif geom.kind == g.mjGEOM_BOX:
        mesh = trimesh.creation.box(extents=[2 * size[0], 2 * size[1], 2 * size[2]])
    elif geom.kind == g.mjGEOM_ELLIPSOID:
        mesh = trimesh.creation.icosphere(subdivisions=2, radius=1.0)
        mesh.apply_scale(size)
    else:
        return None
    return (np.asarray(mesh.vertices, dtype=np.float32),
            np.asarray(mesh.faces, dtype=np.uint32))


def _rgb(rgba: tuple[float, float, float, float]) -> tuple[int, int, int]:
    return (round(rgba[0] * 255), round(rgba[1] * 255), round(rgba[2] * 255))


def _set_visible(handle: viser.SceneNodeHandle, visible: bool) -> None:
    if handle.visible != visible:  # each assignment is a message to the browser
        handle.visible = visible


class EpisodeScene:
    """The nodes of one episode in one scene; :meth:`show` poses them at a frame."""

    def __init__(self, scene: viser.SceneApi, episode: Episode) -> None:
        self.scene = scene
        self.episode = episode
        self.nodes: dict[str, viser.SceneNodeHandle] = {}
        self.bodies: dict[str, viser.FrameHandle] = {}
        self.path: list[viser.LineSegmentsHandle | None] = []
        self.shown_frame = -1
        # Only bodies that move get a pose per frame (markers stand still).
        self.moving = [i for i in range(len(episode.body_names))
                       if np.ptp(episode.xpos[:, i], axis=0).max() > 0
                       or np.ptp(episode.xquat[:, i], axis=0).max() > 0]
        self._build()

    # ------------------------------------------------------------------ building
    def _add(self, name: str, handle: viser.SceneNodeHandle) -> None:
        self.nodes[name] = handle

    def _frame(self, name: str) -> viser.FrameHandle:
        handle = self.scene.add_frame(name, show_axes=False)
        self._add(name, handle)
        return handle

    def _build(self) -> None:
        ep = self.episode
        self._frame(ROOT)
        for group in ("bodies", "walls", "path"):
            self._frame(f"{ROOT}/{group}")
        patch = ep.terrain
        # Shaded by height and gridded: uniform shading hides bumps of 0.1 m (issue 15.4).
        floor = trimesh.Trimesh(patch.vertices, patch.faces, vertex_colors=patch.colors,
                                process=False)
        self._add(f"{ROOT}/floor", self.scene.add_mesh_trimesh(
            f"{ROOT}/floor", floor, cast_shadow=False))
        if len(patch.grid):
            self._add(f"{ROOT}/floor_grid", self.scene.add_line_segments(
                f"{ROOT}/floor_grid", patch.grid, GRID_COLOR, thickness=1.0,
                thickness_units="screen"))
        for i, name in enumerate(ep.body_names):
            self.bodies[name] = self._frame(f"{ROOT}/bodies/{name}")
            self.bodies[name].position = ep.xpos[0, i]
            self.bodies[name].wxyz = ep.xquat[0, i]
        for geom in ep.geoms:
            mesh = geom_mesh(geom)
            if mesh is None:
                continue
            parent = f"{ROOT}/bodies/{geom.body}" if geom.body else f"{ROOT}/walls"
            name = f"{parent}/{geom.name}"
            self._add(name, self.scene.add_mesh_simple(
                name, mesh[0], mesh[1], color=_rgb(geom.rgba),
                opacity=geom.rgba[3] if geom.rgba[3] < 1.0 else None,
                position=geom.pos, wxyz=geom.quat))
        self._add_target()
        n_chunks = max(1, -(-(ep.frames - 1) // PATH_CHUNK))
        self.path = [None] * n_chunks
        self._add(f"{ROOT}/outcome", self.scene.add_label(
            f"{ROOT}/outcome", ep.outcome(), visible=False, font_screen_scale=1.2))

    def _add_target(self) -> None:
        t = self.episode.target
        pole = trimesh.creation.cylinder(radius=0.03, height=1.0, sections=12)
        ring = trimesh.creation.annulus(r_min=0.2, r_max=0.25, height=0.02, sections=48)
        self._add(f"{ROOT}/target", self.scene.add_frame(
            f"{ROOT}/target", show_axes=False, position=t))
        self._add(f"{ROOT}/target/pole", self.scene.add_mesh_simple(
            f"{ROOT}/target/pole", np.asarray(pole.vertices, dtype=np.float32),
            np.asarray(pole.faces, dtype=np.uint32), color=TARGET_COLOR, position=(0, 0, 0.5)))
        self._add(f"{ROOT}/target/ring", self.scene.add_mesh_simple(
            f"{ROOT}/target/ring", np.asarray(ring.vertices, dtype=np.float32),
            np.asarray(ring.faces, dtype=np.uint32), color=TARGET_COLOR, position=(0, 0, 0.02)))
        self._add(f"{ROOT}/target/label", self.scene.add_label(
            f"{ROOT}/target/label", "target", position=(0, 0, 1.15)))

    def remove(self) -> None:
        root = self.nodes.get(ROOT)
        if root is not None:
            root.remove()  # removes every node below it
        self.nodes.clear()

    # ------------------------------------------------------------------ posing
    def show(self, frame: int) -> None:
        """Pose bodies, draw the path up to ``frame``, sink reached markers, label the end."""
        ep = self.episode
        frame = int(np.clip(frame, 0, ep.frames - 1))
        for i in self.moving:
            body = self.bodies[ep.body_names[i]]
            body.position = ep.xpos[frame, i]
            body.wxyz = ep.xquat[frame, i]
        for name, start in ep.hidden_from.items():
            _set_visible(self.bodies[name], frame < start)
        self._show_path(frame)
        label = self.nodes[f"{ROOT}/outcome"]
        if frame == ep.frames - 1:
            label.position = ep.torso[frame] + (0.0, 0.0, LABEL_LIFT_M)
        _set_visible(label, frame == ep.frames - 1)
        self.shown_frame = frame

    def _show_path(self, frame: int) -> None:
        torso = self.episode.torso
        current = min(frame // PATH_CHUNK, len(self.path) - 1) if frame > 0 else -1
        for k, handle in enumerate(self.path):
            if k < current:
                if handle is None or handle.points.shape[0] != PATH_CHUNK:
                    self._chunk(k, torso[k * PATH_CHUNK: (k + 1) * PATH_CHUNK + 1])
                else:
                    _set_visible(handle, True)
            elif k == current:
                self._chunk(k, torso[k * PATH_CHUNK: frame + 1])
            elif handle is not None:
                _set_visible(handle, False)

    def _chunk(self, k: int, points: npt.NDArray[np.float64]) -> None:
        name = f"{ROOT}/path/{k}"
        old = self.path[k]
        if points.shape[0] < 2:
            if old is not None:
                old.visible = False
            return
        segments = np.stack([points[:-1], points[1:]], axis=1).astype(np.float32)
        if old is not None:  # colors are per point: both change length together
            old.colors = np.broadcast_to(np.array(PATH_COLOR, dtype=np.uint8), segments.shape)
            old.points = segments
            old.visible = True
            return
        handle = self.scene.add_line_segments(name, segments, PATH_COLOR, thickness=0.03)
        self.path[k] = handle
        self._add(name, handle)
