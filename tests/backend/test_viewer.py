"""The viewer: scenes built from each task's compiled model, and two headless-Chromium
browsers on one real viser server fed by a real API server, each with its own episode and
playback position, one of them following a run's live episodes.

The browser test is skipped, with the reason, without Node, frontend/node_modules or
/usr/bin/chromium. Screenshots go to test-artifacts/viewer/.
"""

from __future__ import annotations

import contextlib
import json
import os
import shutil
import subprocess
import time
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import httpx
import pytest

from backend.viewer.client import ApiClient
from backend.viewer.config import ViewerSettings
from backend.viewer.scene import PATH_CHUNK, EpisodeScene
from backend.viewer.server import Viewer
from backend.viewer.session import Session
from tests.backend.replay_fixtures import (
    Recorded,
    fulfil_watch,
    live_run,
    record_episode,
    upload_live,
    watch_of,
)
from tests.backend.server import ServerProcess, wait_for
from worker.sim import constants as C
from worker.sim.model import ROBOT_GEOMS

pytestmark = pytest.mark.slow

ROOT = Path(__file__).resolve().parents[2]
SCRIPT = Path(__file__).with_name("viewer_browser.mjs")
CHROMIUM = Path(os.environ.get("CHROMIUM", "/usr/bin/chromium"))
SHOTS = ROOT / "test-artifacts" / "viewer"
ROBOT_BODIES = (C.TORSO_BODY, *C.LEG_ROOT_BODIES.values(), *C.LEG_AUX_BODIES.values(),
                *C.LEG_LOWER_BODIES.values())

Uploaded = dict[int, tuple[dict[str, Any], dict[str, Any], list[Recorded]]]


@pytest.fixture(scope="module")
def uploaded(server: ServerProcess, tmp_path_factory: pytest.TempPathFactory) -> Uploaded:
    """Per task, a run whose worker uploaded two short live episodes."""
    out = tmp_path_factory.mktemp("viewer-replays")
    made: Uploaded = {}
    with server.client() as c:
        for task in (1, 2, 3):
            recs = [record_episode(out, task, 0.8, seed=task * 10 + k, steps=60)
                    for k in range(2)]
            run, job = live_run(c, task, recs)
            made[task] = (run, job, recs)
    return made


@pytest.fixture(scope="module")
def viewer(server: ServerProcess) -> Iterator[Viewer]:
    # Light rendering: Chromium renders WebGL in software here.
    settings = ViewerSettings(poll_s=0.3, rendering="light")
    # The read-only token, as `hddrl up` gives it to the viewer.
    read_token = (server.data_dir / "token.read").read_text().strip()
    v = Viewer(ApiClient(server.url, read_token), settings, "127.0.0.1", 0)
    try:
        yield v
    finally:
        v.stop()


@pytest.mark.parametrize("task", [1, 2, 3])
def test_scene_has_the_models_nodes(viewer: Viewer, uploaded: Uploaded, task: int) -> None:
    run, _, _ = uploaded[task]
    episode = viewer.episode(viewer.api.replays(run["id"])[0])
    scene = EpisodeScene(viewer.server.scene, episode)  # the class a browser's scene uses
    try:
        names = set(scene.nodes)
        bodies = {n.split("/")[3] for n in names if n.startswith("/episode/bodies/")}
        markers = {C.GOAL_BODY, *(C.MAZE_MARKER_BODIES if task == 3 else ())}
        assert bodies == set(ROBOT_BODIES) | markers
        robot_geoms = {n.split("/")[4] for n in names if n.count("/") == 4
                       and n.split("/")[3] in ROBOT_BODIES}
        assert robot_geoms == set(ROBOT_GEOMS)
        walls = {n.split("/")[3] for n in names if n.startswith("/episode/walls/")}
        assert walls == ({f"{C.WALL_GEOM_PREFIX}{k}" for k in range(17)} if task == 3 else set())
        assert {"/episode/floor", "/episode/target", "/episode/outcome"} <= names
        assert len(episode.terrain.faces) > 1000

        scene.show(episode.frames - 1)
        assert scene.nodes["/episode/outcome"].visible
        drawn = [h for h in scene.path if h is not None and h.visible]
        assert len(drawn) == -(-(episode.frames - 1) // PATH_CHUNK)
        torso = episode.body_names.index(C.TORSO_BODY)
        assert tuple(scene.bodies[C.TORSO_BODY].position) == pytest.approx(
            episode.xpos[-1, torso], abs=1e-6)
    finally:
        scene.remove()


class Browser:
    """The Node driver (tests/backend/viewer_browser.mjs) and its line protocol."""

    def __init__(self, urls: list[str]) -> None:
        self.proc = subprocess.Popen(["node", str(SCRIPT), *urls], cwd=ROOT, text=True,
                                     stdin=subprocess.PIPE, stdout=subprocess.PIPE)
        self.ready = self.read()

    def read(self) -> dict[str, Any]:
        assert self.proc.stdout is not None
        line = self.proc.stdout.readline()
        assert line, f"the browser driver exited with {self.proc.wait(10)}"
        reply: dict[str, Any] = json.loads(line)
        assert "error" not in reply, reply
        return reply

    def send(self, **cmd: Any) -> dict[str, Any]:
        assert self.proc.stdin is not None
        self.proc.stdin.write(json.dumps(cmd) + "\n")
        self.proc.stdin.flush()
        return self.read()

    def close(self) -> None:
        if self.proc.poll() is None:
            assert self.proc.stdin is not None
            with contextlib.suppress(BrokenPipeError):  # the driver may have died already
                self.proc.stdin.write(json.dumps({"quit": True}) + "\n")
                self.proc.stdin.flush()
            try:
                self.proc.wait(20)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait()


def _need_browser() -> None:
    if shutil.which("node") is None:
        pytest.skip("node is not installed")
    if not (ROOT / "frontend" / "node_modules" / "playwright-core").is_dir():
        pytest.skip("frontend/node_modules is missing: run 'npm ci' in frontend/")
    if not CHROMIUM.exists():
        pytest.skip(f"{CHROMIUM} is missing (apt-get install chromium)")


def _session_on(viewer: Viewer, replay_id: int) -> Session | None:
    for s in list(viewer.sessions.values()):
        with s.lock:  # a session loads under its lock: see it before or after, not during
            if s.episode is not None and s.episode.replay_id == replay_id:
                return s
    return None


@pytest.mark.browser
@pytest.mark.timeout(240)
def test_two_browsers_each_keep_their_own_position(viewer: Viewer, uploaded: Uploaded,
                                                   server: ServerProcess,
                                                   tmp_path: Path) -> None:
    _need_browser()
    run, job, recs = uploaded[1]
    newest, older = viewer.api.replays(run["id"])  # live, newest first
    query = older["viewer_url"].split("?", 1)[1]
    base = f"http://127.0.0.1:{viewer.port}/"
    hand_over = f"#token={server.token}"  # what the dashboard's Watch link carries
    browser = Browser([f"{base}?{query}&frame=5&play=0{hand_over}",
                       f"{base}?run={run['id']}&live=1&play=0{hand_over}",
                       f"{base}?{query}&play=0#token=not-the-token",
                       f"{base}?{query}&play=0"])
    try:
        assert all(b["width"] > 100 and b["height"] > 100 for b in browser.ready["canvases"])
        a = wait_for(lambda: _session_on(viewer, older["id"]), 60, "page A's episode")
        b = wait_for(lambda: _session_on(viewer, newest["id"]), 60, "page B's live episode")
        assert a is not b and (a.frame, a.playing) == (5, False) and b.frame == 0
        assert b.scene is not None and "/episode/bodies/torso" in b.scene.nodes
        # Pages with a wrong token or none see no run at all.
        locked = wait_for(lambda: (ls := [s for s in list(viewer.sessions.values())
                                          if not s.unlocked]) and len(ls) == 2 and ls, 60,
                          "the two pages without a valid token")
        for s in locked:
            assert s.episode is None and s.scene is None and s.run_dd.options == ("(none)",)

        browser.send(click=[0, "Play"])  # a person presses Play on page A only
        wait_for(lambda: a.frame > 10, 60, "page A to play")
        assert b.frame == 0 and not b.playing

        # A new live episode arrives: page B (live) switches to it, page A stays.
        with httpx.Client(base_url=server.url, headers=server.auth) as c:
            upload_live(c, job, 2, record_episode(tmp_path, 1, 0.8, seed=99, steps=30))
        assert all(s.episode is None for s in locked)
        fresh = viewer.api.replays(run["id"], source="live", limit=1)[0]
        wait_for(lambda: b.episode is not None and b.episode.replay_id == fresh["id"], 30,
                 "page B to switch to the new live episode")
        assert a.episode is not None and a.episode.replay_id == older["id"]

        SHOTS.mkdir(parents=True, exist_ok=True)
        for i, name in enumerate(("replay", "live")):
            reply = browser.send(shot=[i, str(SHOTS / f"{name}.png")])
        assert not reply["errors"], reply["errors"]
    finally:
        browser.close()


def test_websockets_from_other_origins_are_closed(viewer: Viewer) -> None:
    import viser
    from websockets.exceptions import ConnectionClosed
    from websockets.sync.client import connect

    url = f"ws://127.0.0.1:{viewer.port}"
    protocol = [f"viser-v{viser.__version__}"]
    with connect(url, origin="http://attacker.example", subprotocols=protocol,
                 open_timeout=10) as ws:
        with pytest.raises(ConnectionClosed) as closed:
            for _ in range(1000):
                ws.recv(timeout=10)
        assert closed.value.rcvd is not None and closed.value.rcvd.code == 1008
    with connect(url, origin=f"http://localhost:{viewer.port}", subprotocols=protocol,
                 open_timeout=10) as ws:
        assert ws.recv(timeout=10)  # the viewer's own page is served
    assert viewer.origin_allowed(f"http://[::1]:{viewer.port}", f"[::1]:{viewer.port}")
    assert not viewer.origin_allowed(f"http://127.0.0.1:{viewer.port}", "attacker.example")
    assert not viewer.origin_allowed(f"http://127.0.0.1:{viewer.port + 1}", None)


def test_the_viewer_checks_tokens_with_the_api(viewer: Viewer, server: ServerProcess) -> None:
    assert viewer.authorized(server.token)
    assert not viewer.authorized("not-the-token") and not viewer.authorized("")


def test_bumpy_terrain_is_shaded_by_height_and_gridded(viewer: Viewer, server: ServerProcess,
                                                       tmp_path: Path) -> None:
    """At smoothness 0.6 bumps of 0.1 m must read at a glance (issue 15.4): the drawn
    floor's colours follow its height and a grid lies on its surface."""
    import numpy as np

    from backend.viewer.episode import GRID_LIFT_M

    with httpx.Client(base_url=server.url, headers=server.auth) as c:
        run, _ = live_run(c, 1, [record_episode(tmp_path, 1, 0.6, seed=41, steps=20)])
    episode = viewer.episode(viewer.api.replays(run["id"])[0])
    patch = episode.terrain
    z = patch.vertices[:, 2].astype(np.float64)
    assert np.ptp(z) > 0.1  # the patch is bumpy
    brightness = patch.colors.astype(np.int64).sum(axis=1)
    order = np.argsort(z, kind="stable")
    assert np.all(np.diff(brightness[order]) >= 0)  # higher is lighter, everywhere
    # Two points 0.1 m apart in height differ clearly in colour.
    lo, hi = np.quantile(z, 0.3), np.quantile(z, 0.3) + 0.1
    gap = np.interp(hi, z[order], brightness[order]) - np.interp(lo, z[order], brightness[order])
    assert gap > 60, gap
    # The grid is draped over the surface: each line point sits just above the nearest vertex.
    points = patch.grid.reshape(-1, 3)
    assert len(points) > 100
    sample = points[:: max(1, len(points) // 200)]
    nearest = np.argmin(((patch.vertices[None, :, :2] - sample[:, None, :2]) ** 2).sum(-1), 1)
    assert np.abs(sample[:, 2] - GRID_LIFT_M - patch.vertices[nearest, 2]).max() < 0.05

    scene = EpisodeScene(viewer.server.scene, episode)
    try:
        assert {"/episode/floor", "/episode/floor_grid"} <= set(scene.nodes)
    finally:
        scene.remove()


def test_only_the_viewer_and_the_dashboard_may_frame_it(viewer: Viewer,
                                                       server: ServerProcess) -> None:
    """The dashboard embeds the viewer (issue 15.3); another site must not (clickjacking)."""
    r = httpx.get(f"http://127.0.0.1:{viewer.port}/", timeout=10)
    assert r.status_code == 200
    policy = r.headers["content-security-policy"]
    assert policy.startswith("frame-ancestors 'self' ")
    sources = policy.split()[2:]
    assert server.url.rstrip("/") in sources  # the dashboard's origin
    assert f"http://localhost:{server.url.rsplit(':', 1)[1].rstrip('/')}" in sources
    assert "*" not in sources and not any("attacker" in s for s in sources)


def test_a_watch_draws_its_robots_on_one_terrain(viewer: Viewer, server: ServerProcess,
                                                 tmp_path: Path) -> None:
    """Side by side (issue 15.1): one floor, one target, markers once; each robot in its
    architecture's colour, posed at the clock's frame or, once its episode ended, at its
    last one."""
    import numpy as np

    from backend.viewer.scene import LEG_SHADE, hex_rgb

    with server.client() as c:
        watch = watch_of(c, tmp_path, steps=(60, 40))
    episodes = viewer.group([r["replay_id"] for r in watch["runs"]])
    assert [e.frames for e in episodes] == [61, 41]
    assert episodes[0].terrain is episodes[1].terrain  # one patch: one colour range
    colours = [r["colour"] for r in watch["runs"]]
    scene = EpisodeScene(viewer.server.scene, episodes, colours, ["Dec #1", "C_D #2"])
    try:
        names = set(scene.nodes)
        for i in (0, 1):
            bodies = {n.split("/")[4] for n in names if n.startswith(f"/episode/r{i}/bodies/")}
            assert bodies == set(ROBOT_BODIES)
        assert {n.split("/")[3] for n in names if n.startswith("/episode/bodies/")} == {
            C.GOAL_BODY}
        assert sum(n == "/episode/floor" for n in names) == 1
        torso_mesh = next(h for n, h in scene.nodes.items()
                          if n.startswith("/episode/r1/bodies/torso/") and hasattr(h, "color"))
        assert tuple(torso_mesh.color) == hex_rgb(colours[1])  # C_D's colour
        leg = next(h for n, h in scene.nodes.items() if n.startswith(
            f"/episode/r0/bodies/{C.LEG_LOWER_BODIES['FL']}/") and hasattr(h, "color"))
        assert tuple(leg.color) == tuple(round(v * LEG_SHADE) for v in hex_rgb(colours[0]))
        # Every path and target lies on the one patch.
        xy = scene.episode.terrain.vertices[:, :2]
        for e in episodes:
            assert (e.torso[:, :2].min(0) >= xy.min(0)).all()
            assert (e.torso[:, :2].max(0) <= xy.max(0)).all()

        scene.show(50)  # past the end of the second episode
        torso = episodes[0].body_names.index(C.TORSO_BODY)
        for i, frame in ((0, 50), (1, 40)):
            pos = scene.robots[i].bodies[C.TORSO_BODY].position
            assert tuple(pos) == pytest.approx(episodes[i].xpos[frame, torso], abs=1e-6)
        assert scene.nodes["/episode/r1/outcome"].visible
        assert not scene.nodes["/episode/r0/outcome"].visible
        assert scene.frames == 61
        assert np.allclose(scene.centre(50), (episodes[0].torso[50] + episodes[1].torso[40]) / 2)
        scene.set_ghosts(True)
        assert all(m.opacity == pytest.approx(0.4) for r in scene.robots for m in r.meshes)
    finally:
        scene.remove()


@pytest.mark.browser
@pytest.mark.timeout(240)
def test_a_browser_watches_two_runs_side_by_side(viewer: Viewer, server: ServerProcess,
                                                tmp_path: Path) -> None:
    """Opened while the rollouts are queued, the page shows their progress, then both
    robots once they are ready; Play moves both on one clock."""
    _need_browser()
    with server.client() as c:
        queued = watch_of(c, tmp_path, steps=(50, 30), seed=8, fulfil=False)
        url = f"http://127.0.0.1:{viewer.port}/?watch={queued['id']}&play=0#token={server.token}"
        browser = Browser([url])
        try:
            def waiting() -> Session | None:
                return next((s for s in list(viewer.sessions.values())
                             if s.watch is not None and s.watch["id"] == queued["id"]), None)

            session = wait_for(waiting, 60, "the page on the watch")
            wait_for(lambda: "rolling out" in session.info.content, 30, "the progress")
            assert session.scene is None
            fulfil_watch(c, tmp_path, queued, steps=(50, 30))
            wait_for(lambda: session.scene is not None and len(session.scene.robots) == 2, 60,
                     "the page to load both robots")
            scene = session.scene
            assert scene is not None
            start = [tuple(r.bodies[C.TORSO_BODY].position) for r in scene.robots]
            assert "| robot | outcome | steps | return | power |" in session.info.content
            browser.send(click=[0, "Play"])
            wait_for(lambda: session.frame > 35, 60, "the clock to pass the shorter episode")
            moved = [tuple(r.bodies[C.TORSO_BODY].position) for r in scene.robots]
            assert all(a != b for a, b in zip(start, moved, strict=True))
            SHOTS.mkdir(parents=True, exist_ok=True)
            reply = browser.send(shot=[0, str(SHOTS / "side-by-side.png")])
            assert not reply["errors"], reply["errors"]
        finally:
            browser.close()


class _Page:
    """A viewer page as the websocket sees it (viser's messages, no browser): it sends a
    camera message, as viser's page does on connecting, and answers the handshake's
    localStorage request, or stays silent."""

    def __init__(self, port: int) -> None:
        import viser
        from websockets.sync.client import connect

        self.ws = connect(f"ws://127.0.0.1:{port}", origin=f"http://localhost:{port}",
                          subprotocols=[f"viser-v{viser.__version__}"], open_timeout=60,
                          max_size=None)

    def camera(self) -> float:
        import msgspec
        from viser import _messages

        sent = time.monotonic()
        self.ws.send(msgspec.msgpack.encode(_messages.ViewerCameraMessage(
            wxyz=(1.0, 0.0, 0.0, 0.0), position=(0.0, -3.0, 2.0), fov=1.0, near=0.01,
            far=100.0, image_height=480, image_width=640, look_at=(0.0, 0.0, 0.0),
            up_direction=(0.0, 0.0, 1.0)).as_serializable_dict()))
        return sent

    def handshake(self, timeout: float) -> dict[str, Any]:
        """The server's localStorage request: its first reply to the page's camera."""
        import msgspec
        import zstandard

        deadline = time.monotonic() + timeout
        while True:
            raw = self.ws.recv(timeout=max(0.1, deadline - time.monotonic()))
            assert isinstance(raw, bytes)
            inner, size = int.from_bytes(raw[:8], "little"), int.from_bytes(raw[8:16], "little")
            payload = zstandard.ZstdDecompressor().decompress(raw[16:16 + size],
                                                              max_output_size=inner)
            for msg in msgspec.msgpack.decode(payload)["messages"]:
                if msg["type"] == "LocalStorageGetItemRequestMessage":
                    return dict(msg)

    def answer(self, request: dict[str, Any], token: str) -> None:
        import msgspec
        from viser import _messages

        self.ws.send(msgspec.msgpack.encode(_messages.LocalStorageGetItemResponseMessage(
            value=json.dumps({"search": "", "token": token}), error=None,
            request_uuid=request["request_uuid"]).as_serializable_dict()))

    def first_reply_s(self, token: str) -> float:
        sent = self.camera()
        request = self.handshake(timeout=120)
        took = time.monotonic() - sent
        self.answer(request, token)
        return took


def test_unauthenticated_websockets_do_not_stall_the_viewer(server: ServerProcess) -> None:
    """Issue 24.6: 40 clients without a token, each sending one camera message, used to hold
    one of viser's 32 threads each for 10 s while the viewer waited for their pages' local
    storage, and a new client's first reply waited with them. The handshake now holds no
    thread; silent clients are closed after the handshake timeout, and at most so many
    connections may be unauthenticated at once."""
    from websockets.exceptions import ConnectionClosed

    settings = ViewerSettings(poll_s=0.3, rendering="light", handshake_timeout_s=6.0,
                              max_unauthenticated=48)
    read_token = (server.data_dir / "token.read").read_text().strip()
    v = Viewer(ApiClient(server.url, read_token), settings, "127.0.0.1", 0)
    pages: list[_Page] = []
    try:
        first = _Page(v.port)
        baseline = first.first_reply_s(server.token)
        wait_for(lambda: v.unauthenticated() == 0, 60, "the first page to be let in")
        silent = [_Page(v.port) for _ in range(40)]
        pages += silent
        for page in silent:
            page.camera()
        wait_for(lambda: v.unauthenticated() >= 40, 60, "the silent clients to connect")
        time.sleep(1.0)  # their connect callbacks have run: before, each held a thread
        late = _Page(v.port)
        pages.append(late)
        loaded = late.first_reply_s(server.token)
        # Before, this waited for a thread: up to the 10 s handshake wait.
        assert loaded < max(10 * baseline, 2.0), (baseline, loaded)
        # The count is bounded: past it, new connections are closed at once (1013).
        wait_for(lambda: v.unauthenticated() == 40, 60, "the late page to be let in")
        extra = [_Page(v.port) for _ in range(10)]
        pages += extra
        codes = []
        for page in extra:
            try:
                page.ws.recv(timeout=2.0)
                codes.append(None)
            except ConnectionClosed as closed:
                codes.append(closed.rcvd.code if closed.rcvd is not None else -1)
            except TimeoutError:
                codes.append(None)
        assert codes.count(1013) == 2, codes
        assert v.unauthenticated() <= settings.max_unauthenticated
        # A client that never answers is closed after the handshake timeout.
        wait_for(lambda: v.unauthenticated() == 0, 60, "the silent clients to be closed")
        with pytest.raises(ConnectionClosed) as closed:
            for _ in range(10_000):
                silent[0].ws.recv(timeout=30)
        assert closed.value.rcvd is not None and closed.value.rcvd.code == 1008
        # The pages that answered with a token were let in and stay connected.
        assert late.ws.protocol.state.name == "OPEN"
    finally:
        for page in pages:
            page.ws.close()
        v.stop()
