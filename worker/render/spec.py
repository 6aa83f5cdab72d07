"""What a video is made of, checked before anything renders: its settings
(:class:`VideoConfig`), the draw its replays share and one actor per replay, and the errors
that say why a video cannot be made."""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import asdict, dataclass, fields
from pathlib import Path
from typing import TYPE_CHECKING, Any, Final

import numpy as np
import numpy.typing as npt

from worker.sim import constants as C

if TYPE_CHECKING:
    pass

MAX_ACTORS: Final = 4
"""Most replays one video shows together (the side-by-side view shows two to four)."""
MAX_FRAMES: Final = 20_000
"""Most frames one video renders (Task 3's 1600 steps fit many times over)."""
MAX_VIDEO_PIXELS: Final = 4_000_000_000
"""Most frames x width x height one video renders where no limit is given (the service's
default, ``HDDRL_MAX_VIDEO_PIXELS``): a whole Task-3 episode (1,601 frames) at 1920x1080
is 3.3 G; 20,000 frames at 1920x1080, 41 G, would hold a worker for an hour."""
DEFAULT_COLORS: Final[tuple[str, ...]] = ("#1f77b4", "#d62728", "#2ca02c", "#9467bd")
"""Robot colours of a video of several replays when the caller names none."""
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
    """The draw the replays share and one actor per replay (``worker.run.replay.load_replay``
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


def pixels_message(frames: int, width: int, height: int, max_pixels: int) -> str | None:
    """Why a video of ``frames`` frames at ``width`` x ``height`` is too large to render
    (None: it is not)."""
    pixels = frames * width * height
    if pixels <= max_pixels:
        return None
    most = max_pixels // max(frames, 1)
    return (f"{frames:,} frames at {width}x{height} are {pixels:,} pixels; a video renders "
            f"at most {max_pixels:,} (HDDRL_MAX_VIDEO_PIXELS): choose a resolution of at "
            f"most {most:,} pixels a frame, or a shorter replay")


def check_replay_files(paths: Sequence[Path], cfg: VideoConfig, *, max_bytes: int,
                       max_pixels: int, names: Sequence[str] | None = None) -> int:
    """The frames a video of these replay files has, checked before anything is inflated:
    each file as :func:`worker.run.safe_npz.check_npz` reads it (its unpacked size, its
    ``.npy`` headers against the bytes present) and frames x pixels within
    ``max_pixels``. Raises :class:`VideoError` saying which replay and why."""
    from worker.run.safe_npz import UnsafeNpzError, check_npz

    labels = list(names) if names is not None else [p.name for p in paths]
    frames = 0
    for label, path in zip(labels, paths, strict=True):
        try:
            shapes = check_npz(path, max_bytes)
        except UnsafeNpzError as exc:
            raise VideoError(f"{label} is not a readable replay: {exc} (at most "
                             f"{max_bytes:,} bytes unpacked)") from None
        qpos = shapes.get("qpos")
        if qpos is None or len(qpos) != 2 or qpos[0] < 1:
            raise VideoError(f"{label}: qpos must be (T+1) x {C.NQ}, got {qpos}")
        frames = max(frames, qpos[0])
    why = pixels_message(frames, cfg.width, cfg.height, max_pixels)
    if why is not None:
        raise VideoError(why)
    return frames
