"""Videos of replays: :func:`render` draws every frame of a :class:`Stage` and encodes an
MP4 and a GIF preview, in this process (a worker uses ``worker.render.child``).

One or more replays of the same draw (task, terrain smoothness, episode seed: the same
terrain, start and target) are drawn in one scene, each robot in its colour, on one clock
(a robot whose episode ended stands at its last pose). Frame k is the state after
environment step k (frame 0 the initial state), at 1 / ``DT`` = 20 frames per second: real
time. Encoding: ffmpeg from the ``imageio-ffmpeg`` wheel (H.264, yuv420p, faststart: plays
in browsers), the GIF with Pillow.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Iterator, Mapping, Sequence
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np
import numpy.typing as npt

from worker.render.spec import GIF_NAME, MP4_NAME, VideoConfig, VideoError, actors_of
from worker.render.stage import Stage
from worker.sim import constants as C

if TYPE_CHECKING:
    pass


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


def iter_frames_mp4(path: Path) -> Iterator[npt.NDArray[np.uint8]]:
    """Decoded RGB frames of an MP4 (tests, previews)."""
    import imageio_ffmpeg

    reader = imageio_ffmpeg.read_frames(str(path))
    meta = reader.__next__()
    w, h = (int(v) for v in meta["size"])
    for raw in reader:
        yield np.frombuffer(raw, dtype=np.uint8).reshape(h, w, 3)
