"""Episodes drawn in a viser scene: the model's geoms, the terrain, the overlays.

Every node lives under ``/episode`` in one browser's scene (``client.scene``), so each
browser can show its own episode at its own frame. Bodies are frames posed by forward
kinematics; their geoms are meshes in the body frame, as MuJoCo places them.

Several episodes of one draw (a watch, issue 15.1) share the terrain, walls, markers and
target; each robot is drawn in its own colour under ``/episode/r<i>``, with its own path
and outcome, all posed at one frame of one clock.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Final

import mujoco
import numpy as np
import numpy.typing as npt
import trimesh
import viser

from backend.viewer.episode import Episode, GeomSpec
from worker.sim import constants as C

ROOT: Final = "/episode"
PATH_CHUNK: Final = 40
"""Frames per path segment node: passed chunks only toggle visibility, the current one
is re-sent, so drawing the path so far costs little per frame."""
PATH_COLOR: Final = (30, 110, 230)
TARGET_COLOR: Final = (220, 40, 40)
GRID_COLOR: Final = (40, 52, 40)
LABEL_LIFT_M: Final = 0.7
GHOST_OPACITY: Final = 0.4
"""Robots drawn as ghosts of one another: see-through, so overlapping ones both show."""
LEG_SHADE: Final = 0.7
"""A coloured robot's legs: its colour darkened to this fraction, so the torso stands out."""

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


def hex_rgb(colour: str) -> tuple[int, int, int]:
    """``#rrggbb`` to an RGB tuple."""
    return (int(colour[1:3], 16), int(colour[3:5], 16), int(colour[5:7], 16))


def _set_visible(handle: viser.SceneNodeHandle, visible: bool) -> None:
    if handle.visible != visible:  # each assignment is a message to the browser
        handle.visible = visible


class _Robot:
    """One episode's robot in a scene: its bodies and geoms, its path, its outcome label."""

    def __init__(self, owner: EpisodeScene, episode: Episode, prefix: str,
                 bodies: Sequence[str], colour: tuple[int, int, int] | None,
                 label: str | None, overlays: bool = True) -> None:
        self.owner = owner
        self.episode = episode
        self.prefix = prefix
        self.colour = colour
        self.label = label
        self.overlays = overlays
        """A path and an outcome label (not for a group's markers)."""
        self.bodies: dict[str, viser.FrameHandle] = {}
        self.meshes: list[viser.MeshHandle] = []
        self.path: list[viser.LineSegmentsHandle | None] = []
        index = {n: i for i, n in enumerate(episode.body_names)}
        # Only bodies that move get a pose per frame (markers stand still).
        self.moving = [(n, index[n]) for n in bodies
                       if np.ptp(episode.xpos[:, index[n]], axis=0).max() > 0
                       or np.ptp(episode.xquat[:, index[n]], axis=0).max() > 0]
        self._build(bodies, index)

    def _build(self, bodies: Sequence[str], index: dict[str, int]) -> None:
        ep, o = self.episode, self.owner
        if self.prefix != ROOT:
            o._frame(self.prefix)
            o._frame(f"{self.prefix}/bodies")
            o._frame(f"{self.prefix}/path")
        for name in bodies:
            self.bodies[name] = o._frame(f"{self.prefix}/bodies/{name}")
            self.bodies[name].position = ep.xpos[0, index[name]]
            self.bodies[name].wxyz = ep.xquat[0, index[name]]
        for geom in ep.geoms:
            if geom.body not in self.bodies:
                continue
            mesh = geom_mesh(geom)
            if mesh is None:
                continue
            name = f"{self.prefix}/bodies/{geom.body}/{geom.name}"
            colour = _rgb(geom.rgba)
            if self.colour is not None and geom.body in ep.robot:
                shade = 1.0 if geom.body == C.TORSO_BODY else LEG_SHADE
                colour = (round(self.colour[0] * shade), round(self.colour[1] * shade),
                          round(self.colour[2] * shade))
            handle = o.scene.add_mesh_simple(
                name, mesh[0], mesh[1], color=colour,
                opacity=geom.rgba[3] if geom.rgba[3] < 1.0 else None,
                position=geom.pos, wxyz=geom.quat)
            o._add(name, handle)
            if geom.body in ep.robot:
                self.meshes.append(handle)
        if not self.overlays:
            return
        n_chunks = max(1, -(-(ep.frames - 1) // PATH_CHUNK))
        self.path = [None] * n_chunks
        text = ep.outcome() if self.label is None else f"{self.label}: {ep.outcome()}"
        o._add(f"{self.prefix}/outcome", o.scene.add_label(
            f"{self.prefix}/outcome", text, visible=False, font_screen_scale=1.2))
        if self.label is not None and C.TORSO_BODY in self.bodies:
            name = f"{self.prefix}/bodies/{C.TORSO_BODY}/name"
            o._add(name, o.scene.add_label(name, self.label, position=(0.0, 0.0, 0.45)))

    def show(self, frame: int) -> None:
        ep = self.episode
        frame = int(np.clip(frame, 0, ep.frames - 1))
        for name, i in self.moving:
            body = self.bodies[name]
            body.position = ep.xpos[frame, i]
            body.wxyz = ep.xquat[frame, i]
        self._show_path(frame)
        label = self.owner.nodes[f"{self.prefix}/outcome"]
        if frame == ep.frames - 1:
            label.position = ep.torso[frame] + (0.0, 0.0, LABEL_LIFT_M)
        _set_visible(label, frame == ep.frames - 1)

    def ghost(self, on: bool) -> None:
        for mesh in self.meshes:
            want = GHOST_OPACITY if on else None
            if mesh.opacity != want:
                mesh.opacity = want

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
        name = f"{self.prefix}/path/{k}"
        old = self.path[k]
        if points.shape[0] < 2:
            if old is not None:
                old.visible = False
            return
        segments = np.stack([points[:-1], points[1:]], axis=1).astype(np.float32)
        colour = self.colour or PATH_COLOR
        if old is not None:  # colors are per point: both change length together
            old.colors = np.broadcast_to(np.array(colour, dtype=np.uint8), segments.shape)
            old.points = segments
            old.visible = True
            return
        handle = self.owner.scene.add_line_segments(name, segments, colour, thickness=0.03)
        self.path[k] = handle
        self.owner._add(name, handle)


class EpisodeScene:
    """The nodes of one episode, or of several on one draw, in one scene; :meth:`show`
    poses them at a frame (each robot at its own last frame once its episode ended)."""

    def __init__(self, scene: viser.SceneApi, episode: Episode | Sequence[Episode],
                 colours: Sequence[str] | None = None,
                 labels: Sequence[str] | None = None) -> None:
        self.scene = scene
        self.episodes = [episode] if isinstance(episode, Episode) else list(episode)
        if not self.episodes:
            raise ValueError("a scene needs an episode")
        self.episode = self.episodes[0]
        self.nodes: dict[str, viser.SceneNodeHandle] = {}
        self.robots: list[_Robot] = []
        self.world: dict[str, viser.FrameHandle] = {}
        """Bodies of the world drawn once for all robots (markers), in a group."""
        self.shown_frame = -1
        self.ghosts = False
        self._sink: dict[str, int] = {}
        """A group's marker -> the frame it sinks at (Task 3)."""
        self._build(colours, labels)

    @property
    def frames(self) -> int:
        """Frames of the longest episode: the clock's length."""
        return max(ep.frames for ep in self.episodes)

    @property
    def bodies(self) -> dict[str, viser.FrameHandle]:
        """The (first) robot's bodies, and the markers."""
        return {**self.world, **self.robots[0].bodies}

    @property
    def path(self) -> list[viser.LineSegmentsHandle | None]:
        return self.robots[0].path

    def centre(self, frame: int) -> npt.NDArray[np.float64]:
        """Where the robots are at ``frame``: the mean of their torsos."""
        return np.asarray(np.mean([ep.torso[min(frame, ep.frames - 1)]
                                   for ep in self.episodes], axis=0), dtype=np.float64)

    # ------------------------------------------------------------------ building
    def _add(self, name: str, handle: viser.SceneNodeHandle) -> None:
        self.nodes[name] = handle

    def _frame(self, name: str) -> viser.FrameHandle:
        handle = self.scene.add_frame(name, show_axes=False)
        self._add(name, handle)
        return handle

    def _build(self, colours: Sequence[str] | None, labels: Sequence[str] | None) -> None:
        ep = self.episode
        self._frame(ROOT)
        for group in ("bodies", "walls", "path"):
            self._frame(f"{ROOT}/{group}")
        patch = ep.terrain  # a group's episodes share one patch: one colour range
        # Shaded by height and gridded: uniform shading hides bumps of 0.1 m (issue 15.4).
        floor = trimesh.Trimesh(patch.vertices, patch.faces, vertex_colors=patch.colors,
                                process=False)
        self._add(f"{ROOT}/floor", self.scene.add_mesh_trimesh(
            f"{ROOT}/floor", floor, cast_shadow=False))
        if len(patch.grid):
            self._add(f"{ROOT}/floor_grid", self.scene.add_line_segments(
                f"{ROOT}/floor_grid", patch.grid, GRID_COLOR, thickness=1.0,
                thickness_units="screen"))
        for geom in ep.geoms:
            if geom.body is not None:
                continue
            mesh = geom_mesh(geom)
            if mesh is None:
                continue
            name = f"{ROOT}/walls/{geom.name}"
            self._add(name, self.scene.add_mesh_simple(
                name, mesh[0], mesh[1], color=_rgb(geom.rgba),
                opacity=geom.rgba[3] if geom.rgba[3] < 1.0 else None,
                position=geom.pos, wxyz=geom.quat))
        self._add_target()
        if len(self.episodes) == 1:
            colour = hex_rgb(colours[0]) if colours else None
            label = labels[0] if labels else None
            self.robots = [_Robot(self, ep, ROOT, ep.body_names, colour, label)]
            return
        world = [n for n in ep.body_names if n not in ep.robot]
        self.world = _Robot(self, ep, ROOT, world, None, None, overlays=False).bodies
        for i, e in enumerate(self.episodes):
            colour = hex_rgb(colours[i]) if colours else None
            label = labels[i] if labels else None
            self.robots.append(_Robot(self, e, f"{ROOT}/r{i}",
                                      [n for n in e.body_names if n in e.robot], colour, label))
        # A marker sinks once the first robot reached its subgoal (Task 3).
        for e in self.episodes:
            for name, start in e.hidden_from.items():
                self._sink[name] = min(start, self._sink.get(name, start))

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
        """Pose bodies, draw the paths up to ``frame``, sink reached markers, label the ends."""
        frame = int(np.clip(frame, 0, self.frames - 1))
        for robot in self.robots:
            robot.show(frame)
        if len(self.robots) == 1:
            for name, start in self.episode.hidden_from.items():
                _set_visible(self.robots[0].bodies[name], frame < start)
        else:
            for name, start in self._sink.items():
                if name in self.world:
                    _set_visible(self.world[name], frame < start)
        self.shown_frame = frame

    def set_ghosts(self, on: bool) -> None:
        """Draw every robot see-through (ghosts of one another), or solid again."""
        self.ghosts = on
        for robot in self.robots:
            robot.ghost(on)
