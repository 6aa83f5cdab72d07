"""Video export (``worker.render``): real episodes rendered offscreen by MuJoCo in a child
process (EGL, else OSMesa), encoded as MP4 and GIF, read back with the decoder we ship."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
import pytest
from PIL import Image

from tests.planted_replays import forged_header, planted_replay, zip_bomb
from worker.render.child import RenderRequest, gl_backends, render_in_subprocess
from worker.render.encode import iter_frames_mp4, probe_mp4
from worker.render.scene import Patch
from worker.render.spec import RendererUnavailableError, VideoConfig, VideoError, actors_of
from worker.render.stage import terrain_texture
from worker.run.replay import load_replay
from worker.run.replay import record_random as record
from worker.run.safe_npz import UnsafeNpzError
from worker.sim import terrain as T

pytestmark = pytest.mark.slow

ARTIFACTS = Path(__file__).resolve().parents[3] / "test-artifacts" / "video"
SMALL = {"width": 192, "height": 144, "gif_width": 96}


def test_one_replay_exports_an_mp4_and_a_gif_of_every_frame(tmp_path: Path) -> None:
    record(tmp_path / "ep.npz", 40)
    seen: list[tuple[int, int]] = []
    files = render_in_subprocess(RenderRequest(
        replays=[str(tmp_path / "ep.npz")], out_dir=str(tmp_path / "out"), config=SMALL),
        progress=lambda done, total: seen.append((done, total)))
    assert (files.frames, files.width, files.height) == (41, 192, 144)
    assert probe_mp4(files.mp4) == (41, 192, 144)  # frame 0 is the initial state
    with Image.open(files.gif) as gif:
        assert gif.n_frames == 21 == files.gif_frames  # every second frame
        assert gif.size == (96, 72)
    assert seen and seen[-1] == (41, 41)
    assert [d for d, _ in seen] == sorted(d for d, _ in seen)
    first = next(iter_frames_mp4(files.mp4))
    ARTIFACTS.mkdir(parents=True, exist_ok=True)
    Image.fromarray(first).save(ARTIFACTS / "one_robot_frame0.png")
    # Not a blank image: terrain, robot and sky differ.
    assert first.reshape(-1, 3).std(axis=0).max() > 20


def test_replays_of_one_draw_share_a_scene_each_robot_in_its_colour(tmp_path: Path) -> None:
    record(tmp_path / "a.npz", 30, action_seed=1)
    record(tmp_path / "b.npz", 20, action_seed=2)
    files = render_in_subprocess(RenderRequest(
        replays=[str(tmp_path / "a.npz"), str(tmp_path / "b.npz")],
        out_dir=str(tmp_path / "out"), config=SMALL, colors=["#ff00ff", "#00ffff"]))
    assert probe_mp4(files.mp4) == (31, 192, 144)  # the longer episode; the other stands
    last = list(iter_frames_mp4(files.mp4))[-1].astype(int)
    ARTIFACTS.mkdir(parents=True, exist_ok=True)
    Image.fromarray(last.astype(np.uint8)).save(ARTIFACTS / "two_robots_last.png")
    r, g, b = last[..., 0], last[..., 1], last[..., 2]
    magenta = ((r > 150) & (b > 150) & (g < 100)).sum()
    cyan = ((g > 150) & (b > 150) & (r < 100)).sum()
    assert magenta > 30 and cyan > 30, (magenta, cyan)


def test_replays_of_different_draws_are_refused(tmp_path: Path) -> None:
    record(tmp_path / "a.npz", 3, seed=3)
    record(tmp_path / "b.npz", 3, seed=4)
    replays = [load_replay(tmp_path / "a.npz"), load_replay(tmp_path / "b.npz")]
    with pytest.raises(VideoError, match="another draw"):
        actors_of(replays, names=["replay 1", "replay 2"])
    with pytest.raises(VideoError, match="1 to 4 replays"):
        actors_of(replays * 3)
    with pytest.raises(VideoError, match="colour"):
        actors_of(replays[:1], colors=["red"])
    # Through the child process: an input error, not a missing renderer.
    with pytest.raises(VideoError, match="another draw"):
        render_in_subprocess(RenderRequest(replays=[str(tmp_path / "a.npz"),
                                                    str(tmp_path / "b.npz")],
                                           out_dir=str(tmp_path / "out")))


def test_bad_settings_name_the_setting() -> None:
    with pytest.raises(VideoError, match="width"):
        VideoConfig.from_dict({"width": 161})
    with pytest.raises(VideoError, match="unknown video settings"):
        VideoConfig.from_dict({"fps": 30})
    with pytest.raises(VideoError, match="elevation_deg"):
        VideoConfig(elevation_deg=10.0)


def test_the_terrain_texture_shows_a_bump_of_ten_centimetres() -> None:
    # Issue 15.4 in videos: a 0.1 m bump on flat ground must read at a glance.
    n = 41
    yy, xx = np.mgrid[0:n, 0:n]
    bump = 0.1 * np.exp(-((xx - 20) ** 2 + (yy - 20) ** 2) / 20.0)
    patch = Patch(data=(bump / T.ELEVATION_Z).astype(np.float32), x0=0.0, x1=8.0, y0=0.0,
                  y1=8.0, z_offset=0.0)
    tex = terrain_texture(patch, texels_per_m=8, grid_m=0.0).astype(int)
    top, base = tex[32, 32], tex[2, 2]  # the middle; a corner
    assert np.abs(top - base).max() > 60, (top, base)
    gridded = terrain_texture(patch, texels_per_m=8, grid_m=1.0).astype(int)
    assert (gridded != tex).any(axis=2).mean() > 0.1  # grid lines every metre


def test_a_render_stops_when_asked(tmp_path: Path) -> None:
    # The worker's cancel / shutdown / lost lease: the child process is ended at once.
    record(tmp_path / "ep.npz", 300)
    seen: list[int] = []
    with pytest.raises(VideoError, match="stopped"):
        render_in_subprocess(RenderRequest(replays=[str(tmp_path / "ep.npz")],
                                           out_dir=str(tmp_path / "out"), config=SMALL),
                             progress=lambda done, total: seen.append(done),
                             should_stop=lambda: bool(seen))
    assert seen and seen[-1] < 301


def test_a_missing_renderer_is_named(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    # Without EGL or OSMesa libraries: a clear error naming both and their packages.
    monkeypatch.delenv("MUJOCO_GL", raising=False)
    monkeypatch.setattr("ctypes.util.find_library", lambda name: None)
    with pytest.raises(RendererUnavailableError, match=r"libEGL is missing.*libOSMesa"):
        gl_backends()
    # A worker started with MUJOCO_GL=disable still renders: the child picks a backend.
    monkeypatch.setenv("MUJOCO_GL", "disable")
    monkeypatch.setattr("ctypes.util.find_library", lambda name: f"lib{name}.so.1")
    assert gl_backends() == ["egl", "osmesa"]
    monkeypatch.undo()
    # A backend that cannot start (OSMesa is not installed here, or forced to fail): the
    # child says why, and the error names the backend.
    record(tmp_path / "ep.npz", 2)
    monkeypatch.setenv("MUJOCO_GL", "osmesa")
    if _has_osmesa():
        pytest.skip("OSMesa is installed: the failing-backend case needs a missing one")
    with pytest.raises(RendererUnavailableError, match="MUJOCO_GL=osmesa"):
        render_in_subprocess(RenderRequest(replays=[str(tmp_path / "ep.npz")],
                                           out_dir=str(tmp_path / "out"), config=SMALL))


def _has_osmesa() -> bool:
    import ctypes.util

    return ctypes.util.find_library("OSMesa") is not None


def test_replays_no_reader_may_inflate_fail_at_once_with_the_reason(tmp_path: Path) -> None:
    """Issue 24.3-24.5, the worker's side: before anything is inflated or rendered, each
    replay is checked as the API checks it (its unpacked size, its ``.npy`` headers against
    the bytes present) and frames x pixels against the limit: a VideoError saying why, not a
    MemoryError or "no offscreen OpenGL backend works". Small planted files only."""
    good = planted_replay(tmp_path / "good.npz")
    forged = forged_header(tmp_path / "forged.npz", good)
    bomb = zip_bomb(tmp_path / "bomb.npz", good, mib=80)
    long = planted_replay(tmp_path / "long.npz", steps=20_000)
    assert forged.stat().st_size < 10_000 and bomb.stat().st_size < 1_000_000

    def render(path: Path, **extra: Any) -> None:
        render_in_subprocess(RenderRequest(replays=[str(path)], out_dir=str(tmp_path / "out"),
                                           config=extra.pop("config", SMALL), **extra))

    with pytest.raises(VideoError, match=r"declares shape \(4294967296, 15\)") as info:
        render(forged)
    assert not isinstance(info.value, RendererUnavailableError)
    with pytest.raises(VideoError, match=r"unpacks to 8\d,\d*|unpacks to \d+ bytes"):
        render(bomb)
    with pytest.raises(VideoError, match="unpacks to"):
        render(good, max_replay_bytes=1024)  # the service's limit, as the job carries it
    with pytest.raises(VideoError, match=r"20,001 frames at 1920x1080 .* at most "
                                         r"4,000,000,000 \(HDDRL_MAX_VIDEO_PIXELS\)"):
        render(long, config={"width": 1920, "height": 1080})
    with pytest.raises(VideoError, match=r"HDDRL_MAX_VIDEO_PIXELS"):
        render(good, max_pixels=1000)
    # The loader itself checks too (the child's own read; any other caller's).
    with pytest.raises(UnsafeNpzError, match="declares shape"):
        load_replay(forged)
    with pytest.raises(UnsafeNpzError, match="unpacks to"):
        load_replay(bomb)
    assert load_replay(long)["qpos"].shape == (20_001, 15)
