"""Rendering in a child process (``python -m worker.render.child REQUEST``).

OpenGL: MuJoCo picks its GL backend (``MUJOCO_GL``) once, when it is first imported, and a
worker has imported it long before (training, evaluation). So a worker renders in a child
process (:func:`render_in_subprocess`) with ``MUJOCO_GL=egl`` (Mesa's software EGL works
without a GPU or display), falling back to ``osmesa``; the child reports progress on its
stdout as JSON lines.
"""

from __future__ import annotations

import ctypes.util
import json
import os
import subprocess
import sys
import tempfile
import threading
import time
from collections.abc import Callable, Mapping, Sequence
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any, Final

import numpy as np

from worker.render.encode import Progress, VideoFiles, render
from worker.render.spec import (
    MAX_VIDEO_PIXELS,
    RendererUnavailableError,
    VideoConfig,
    VideoError,
    actors_of,
    check_replay_files,
    pixels_message,
)
from worker.run.replay import MAX_REPLAY_BYTES

if TYPE_CHECKING:
    pass


GL_DISABLED: Final = frozenset({"disable", "disabled", "off", "false", "0"})
"""``MUJOCO_GL`` values with which MuJoCo loads no GL backend."""


def gl_backends() -> list[str]:
    """The offscreen GL backends to try, in order: ``MUJOCO_GL`` if set (and not
    ``disable``), else EGL and then OSMesa where their libraries are installed. Raises
    :class:`RendererUnavailableError` naming what is missing when there is none."""
    chosen = os.environ.get("MUJOCO_GL", "").strip().lower()
    # "disable" keeps a worker's own process free of GL; the render child picks its own.
    if chosen and chosen not in GL_DISABLED:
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
    """Paths of ``.npz`` replays (``worker.run.replay``) of one draw."""
    out_dir: str
    config: dict[str, Any] = field(default_factory=dict)
    colors: list[str] | None = None
    names: list[str] | None = None
    max_replay_bytes: int = MAX_REPLAY_BYTES
    """Most bytes one replay may unpack to (checked before it is inflated)."""
    max_pixels: int = MAX_VIDEO_PIXELS
    """Most frames x width x height (checked before anything renders)."""


def render_in_subprocess(request: RenderRequest, *, progress: Progress | None = None,
                         should_stop: Callable[[], bool] | None = None,
                         timeout_s: float = 3600.0) -> VideoFiles:
    """Render in a child process (``python -m worker.render.child REQUEST``) with an offscreen GL
    backend, trying EGL, then OSMesa. Raises :class:`VideoError` for bad inputs (not
    retried with another backend) and :class:`RendererUnavailableError` when no backend
    works (with each one's reason)."""
    cfg = VideoConfig.from_dict(request.config)  # bad settings fail here, not in the child
    # So do replays no reader may inflate, and too many pixels: at once, with the reason
    # (in the child, a MemoryError would read as "no backend works").
    check_replay_files([Path(p) for p in request.replays], cfg,
                       max_bytes=request.max_replay_bytes, max_pixels=request.max_pixels,
                       names=request.names)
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
        proc = subprocess.Popen([sys.executable, "-m", "worker.render.child", spec_path], env=env,
                                stdout=subprocess.PIPE, stderr=err_file, text=True,
                                cwd=str(Path(__file__).resolve().parents[2]))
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
    from worker.run.replay import load_replay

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
                replays.append(load_replay(Path(path), req.max_replay_bytes))
            except (OSError, ValueError, KeyError) as exc:
                raise VideoError(f"{Path(path).name} is not a readable replay: {exc}") from None
        draw_of_first = actors_of(replays, req.colors, req.names)  # inputs before GL
        del draw_of_first
        frames = max(int(np.shape(r["qpos"])[0]) for r in replays)
        why = pixels_message(frames, cfg.width, cfg.height, req.max_pixels)
        if why is not None:
            raise VideoError(why)
    except (VideoError, TypeError, ValueError) as exc:
        say({"error": str(exc), "kind": "input"})
        return 2
    except MemoryError:  # the inputs' fault, not GL's: no other backend is tried
        say({"error": "out of memory reading the replays", "kind": "input"})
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


if __name__ == "__main__":
    sys.exit(_main(sys.argv[1:]))
