"""One browser's viewer: its own GUI, episode and playback position, wired together here.

What it needs of the viewer is :class:`~backend.viewer.host.SessionHost`; the address it
opens is a :class:`~backend.viewer.query.Query`; the Playback folder and its clock are
:mod:`backend.viewer.playback`, the text and plots :mod:`backend.viewer.panels`, every label
:mod:`backend.viewer.labels`. Here: the episode choosers, opening, live and watch polling,
and drawing a frame with the camera.

Every GUI element is created on ``client.gui`` and every scene node on ``client.scene``,
so two browsers never share a position. Callbacks ignore programmatic changes (their
event has no client): only a person's input changes the state.
"""

from __future__ import annotations

import logging
import threading
import time
from collections.abc import Callable
from typing import Any, Final

import numpy as np
import viser
import viser.uplot

from backend.viewer.client import ViewerError
from backend.viewer.episode import Episode
from backend.viewer.host import SessionHost
from backend.viewer.labels import (
    LIVE,
    episode_label,
    robot_label,
    source_key,
    source_label,
    terrain_label,
    watch_progress,
)
from backend.viewer.panels import Panels
from backend.viewer.playback import AtEnd, Playback
from backend.viewer.query import Query
from backend.viewer.scene import EpisodeScene

log = logging.getLogger(__name__)

NONE: Final = "(none)"
CAMERA_OFFSET: Final = np.array([-2.5, -2.5, 1.8])
"""Camera position relative to the torso when an episode opens."""
MAZE_CAMERA_OFFSET: Final = np.array([-2.0, -5.0, 8.0])
"""High enough to see over the 2 m walls of Task 3."""

def _assign(handle: viser.GuiInputHandle[Any], value: Any) -> None:
    """Set a GUI value (viser's setter, which mypy takes for read-only)."""
    handle.value = value  # type: ignore[misc]


class Session:
    """The state and GUI of one connected browser."""

    def __init__(self, host: SessionHost, client: viser.ClientHandle) -> None:
        self.host = host
        self.client = client
        self.lock = threading.RLock()
        self.episode: Episode | None = None
        self.scene: EpisodeScene | None = None
        self.frame = 0
        self.run_id: int | None = None
        self.replays: list[dict[str, Any]] = []
        self.next_poll = 0.0
        self.polling = False
        self.live_next: dict[str, Any] | None = None
        self.camera_at: np.ndarray | None = None
        """Where to point the camera once the browser has reported its own."""
        self.watch: dict[str, Any] | None = None
        """The watch shown or waited for (``GET /api/watch/{id}``)."""
        self.watch_start: Query | None = None
        """Set while the watch's episodes are being rolled out: where to start once ready."""
        # Chooser labels -> what they stand for.
        self._runs: dict[str, dict[str, Any]] = {}
        self._sources: dict[str, str] = {}
        self._terrains: dict[str, float | None] = {}
        self._episodes: dict[str, dict[str, Any]] = {}
        self.unlocked = False
        """True once the browser presented a token the API accepts: before, it sees nothing."""
        self._build_gui()

    # ------------------------------------------------------------------ GUI
    def _user(self, fn: Callable[[], None]) -> Callable[[viser.GuiEvent[Any]], None]:
        """A callback for a person's input: under the lock, errors shown, not raised."""

        def cb(event: viser.GuiEvent[Any]) -> None:
            if event.client is None or not self.unlocked:  # the viewer's own, or locked
                return
            with self.lock:
                self._guarded(fn)

        return cb

    def _guarded(self, fn: Callable[[], None]) -> None:
        try:
            fn()
        except ViewerError as exc:
            self.notify("Viewer", str(exc))
        except Exception as exc:  # one bad replay must not end the session
            log.exception("viewer action failed")
            self.notify("Viewer error", f"{type(exc).__name__}: {exc}")

    def notify(self, title: str, body: str) -> None:
        self.client.add_notification(title, body, auto_close_seconds=8.0, color="red")

    def _build_gui(self) -> None:
        gui = self.client.gui
        self.choosers = gui.add_folder("Episode")
        with self.choosers:
            self.run_dd = gui.add_dropdown("Run", options=(NONE,))
            self.source_dd = gui.add_dropdown("Source", options=(NONE,))
            self.terrain_dd = gui.add_dropdown("Terrain", options=(NONE,))
            self.episode_dd = gui.add_dropdown("Episode", options=(NONE,))
            self.live_cb = gui.add_checkbox("Live", initial_value=False,
                                            hint="Show the newest live episode of this run "
                                                 "and switch when the next one arrives")
            self.refresh_btn = gui.add_button("Refresh lists", icon=viser.Icon.REFRESH)
        self.playback = Playback(gui)
        self.panels = Panels(gui)
        self.run_dd.on_update(self._user(self._on_run))
        self.source_dd.on_update(self._user(self._on_source))
        self.terrain_dd.on_update(self._user(self._on_terrain))
        self.episode_dd.on_update(self._user(self._on_episode))
        self.live_cb.on_update(self._user(self._on_live))
        self.refresh_btn.on_click(self._user(self._on_refresh))
        self.playback.play_btn.on_click(self._user(self._on_play))
        self.playback.slider.on_update(self._user(self._on_scrub))
        self.playback.ghost_cb.on_update(self._user(self._on_ghosts))

    @property
    def info(self) -> viser.GuiMarkdownHandle:
        """The episode's text (or what the viewer waits for)."""
        return self.panels.info

    @property
    def playing(self) -> bool:
        return self.playback.playing

    # ------------------------------------------------------------------ opening
    def require_token(self, query: Query) -> None:
        """Show nothing of any run until a valid token is given; then open ``query``."""
        self.info.content = (
            "**This viewer needs the API token.** Open it from the dashboard's *Watch* "
            "(which hands the token over), or paste the token (`DATA_DIR/token`) below.")
        gui = self.client.gui
        token_in = gui.add_text("API token", initial_value="")
        unlock = gui.add_button("Unlock", icon=viser.Icon.LOCK_OPEN)

        def try_unlock(event: viser.GuiEvent[Any]) -> None:
            if event.client is None:
                return
            with self.lock:
                try:
                    ok = self.host.authorized(token_in.value.strip())
                except ViewerError as exc:
                    self.notify("Viewer", str(exc))
                    return
                if not ok:
                    self.notify("Viewer", "the service does not accept this token")
                    return
            token_in.remove()
            unlock.remove()
            self.open(query)

        unlock.on_click(try_unlock)

    def open(self, query: Query) -> None:
        """The episode the URL asks for (or the newest run's first)."""
        with self.lock:
            self.unlocked = True
            self._guarded(lambda: self._open(query))

    def _open(self, query: Query) -> None:
        if query.watch is not None:
            self._open_watch(query)
            return
        runs = self.host.api.runs()
        self.run_dd.options = tuple(self._run_label(r) for r in runs) or (NONE,)
        self._runs = {self._run_label(r): r for r in runs}
        run_id = query.run
        if query.replay is not None and run_id is None:
            run_id = self.host.prepare(query.replay)
        if run_id is None and runs:
            run_id = int(runs[0]["id"])
        if run_id is None:
            self.info.content = "No runs yet: queue one on the dashboard."
            return
        self._select_run(run_id)
        if query.live:
            _assign(self.live_cb, True)
            chosen = next((r for r in self.replays if r["source"] == LIVE), None)
        elif query.replay is not None:
            chosen = next((r for r in self.replays if r["id"] == query.replay), None)
        else:
            chosen = self._match(query)
        if chosen is None:
            self.info.content = f"Run #{run_id} has no replays yet: evaluate it, or watch it " \
                                "live while it trains."
            return
        self._select(chosen)
        self.load(chosen, start=query.frame, play=query.play)

    def _match(self, query: Query) -> dict[str, Any] | None:
        def fits(r: dict[str, Any]) -> bool:
            return ((query.evaluation is None or r.get("evaluation_id") == query.evaluation)
                    and (query.terrain is None or (r.get("smoothness") is not None
                         and abs(r["smoothness"] - query.terrain) < 1e-6))
                    and (query.episode is None or r.get("episode") == query.episode))

        wanted = [r for r in self.replays if fits(r)]
        # An evaluation episode before a live one, unless only live ones fit.
        return next((r for r in wanted if r["source"] != LIVE), wanted[0] if wanted else None)

    @staticmethod
    def _run_label(r: dict[str, Any]) -> str:
        return (f"#{r['id']} · Task {r['task']} · {r.get('label', r['arch'])} · seed {r['seed']}"
                f" · {r['status']}")

    # ------------------------------------------------------------------ choosers
    def _select_run(self, run_id: int) -> None:
        self.run_id = run_id
        self.replays = self.host.api.replays(run_id)
        label = next((k for k, r in self._runs.items() if r["id"] == run_id), None)
        if label is None:  # older than the listed runs
            run = self.host.api.run(run_id)
            label = self._run_label(run)
            self._runs[label] = run
            self.run_dd.options = (*self.run_dd.options, label)
        _assign(self.run_dd, label)
        keys = list(dict.fromkeys(source_key(r) for r in self.replays))
        self._sources = {source_label(k): k for k in keys}
        self.source_dd.options = tuple(self._sources) or (NONE,)

    def _in_source(self, key: str) -> list[dict[str, Any]]:
        return [r for r in self.replays if source_key(r) == key]

    def _fill_terrains(self, key: str) -> None:
        values = list(dict.fromkeys(r.get("smoothness") for r in self._in_source(key)))
        self._terrains = {terrain_label(s): s for s in values}
        self.terrain_dd.options = tuple(self._terrains) or (NONE,)

    def _fill_episodes(self, key: str, smoothness: float | None) -> None:
        items = [r for r in self._in_source(key) if r.get("smoothness") == smoothness]
        self._episodes = {episode_label(r): r for r in items}
        self.episode_dd.options = tuple(self._episodes) or (NONE,)

    def _select(self, replay: dict[str, Any]) -> None:
        """Point the choosers at ``replay`` (which is in ``self.replays``)."""
        key = source_key(replay)
        _assign(self.source_dd, source_label(key))
        self._fill_terrains(key)
        _assign(self.terrain_dd, terrain_label(replay.get("smoothness")))
        self._fill_episodes(key, replay.get("smoothness"))
        same = next((r for r in self.replays if r["id"] == replay["id"]), replay)
        _assign(self.episode_dd, episode_label(same))

    def _first(self, replays: list[dict[str, Any]]) -> None:
        if replays:
            self._select(replays[0])
            self.load(replays[0])

    def _on_run(self) -> None:
        run = self._runs.get(self.run_dd.value)
        if run is None:
            return
        _assign(self.live_cb, False)
        self._select_run(int(run["id"]))
        chosen = self._match(Query())  # its evaluations before its live episodes
        if chosen is None:
            self.info.content = f"Run #{run['id']} has no replays yet."
            return
        self._first([chosen])

    def _on_source(self) -> None:
        key = self._sources.get(self.source_dd.value)
        if key is not None:
            _assign(self.live_cb, key == LIVE and self.live_cb.value)
            self._first(self._in_source(key))

    def _on_terrain(self) -> None:
        key = self._sources.get(self.source_dd.value)
        if key is not None and self.terrain_dd.value in self._terrains:
            s = self._terrains[self.terrain_dd.value]
            self._first([r for r in self._in_source(key) if r.get("smoothness") == s])

    def _on_episode(self) -> None:
        replay = self._episodes.get(self.episode_dd.value)
        if replay is not None:
            self.load(replay)

    def _on_live(self) -> None:
        if self.live_cb.value and self.run_id is not None:
            self.next_poll = 0.0
            self._poll_live(force=True)

    def _on_refresh(self) -> None:
        current = self.episode.summary if self.episode else None
        if self.run_id is not None:
            self._select_run(self.run_id)
            if current is not None:
                self._select(current)

    # ------------------------------------------------------------------ playback
    def load(self, replay: dict[str, Any], start: int = 0, play: bool = True) -> None:
        self.watch = None
        self.watch_start = None
        self.choosers.visible = True
        self._load([self.host.episode(replay)], start, play)

    def _load(self, episodes: list[Episode], start: int, play: bool,
              colours: list[str] | None = None, labels: list[str] | None = None) -> None:
        if self.scene is not None:
            self.scene.remove()
        self.episode = episodes[0]
        self.live_next = None
        with self.client.atomic():
            self.scene = EpisodeScene(self.client.scene, episodes, colours, labels)
            self.scene.set_ghosts(bool(self.playback.ghost_cb.value) and len(episodes) > 1)
        self.panels.for_episodes(episodes, colours)
        frames = self.scene.frames
        self.frame = min(start, frames - 1)
        self.playback.start(self.frame, frames, play)
        self.camera_at = self.scene.centre(self.frame).copy()
        self._show(self.frame, force=True)

    @property
    def frames(self) -> int:
        """Frames on the clock: the longest episode's."""
        return self.scene.frames if self.scene is not None else 1

    # ------------------------------------------------------------------ side by side
    def _open_watch(self, query: Query) -> None:
        """Runs side by side on one draw: shown once every run's episode is ready; until
        then the rollouts' progress, polled like live episodes."""
        assert query.watch is not None
        self.choosers.visible = False  # a watch is chosen on the dashboard
        self.watch = self.host.api.watch(query.watch)
        self.watch_start = query
        self._watch_progress()

    def _watch_progress(self) -> None:
        w, start = self.watch, self.watch_start
        if w is None or start is None:
            return
        if w["state"] == "ready":
            self.watch_start = None
            runs = w["runs"]
            episodes = self.host.group([int(r["replay_id"]) for r in runs])
            self._load(episodes, start.frame, start.play, [r["colour"] for r in runs],
                       [robot_label(r) for r in runs])
            self.watch = w
            return
        if w["state"] == "failed":
            self.watch_start = None  # nothing more will come: the dashboard asks again
        self.next_poll = time.monotonic() + self.host.settings.poll_s
        self.info.content = watch_progress(w)

    def _poll_watch(self) -> None:
        if self.watch is not None and self.watch_start is not None:
            self.watch = self.host.api.watch(int(self.watch["id"]))
            self._watch_progress()

    def _on_ghosts(self) -> None:
        if self.scene is not None:
            self.scene.set_ghosts(bool(self.playback.ghost_cb.value)
                                  and len(self.scene.episodes) > 1)

    def _on_play(self) -> None:
        if self.episode is not None:
            self.playback.toggle(self.frame, self.frames)

    def _on_scrub(self) -> None:
        if self.episode is not None:
            self.playback.clock = float(self.playback.slider.value)
            self._show(int(self.playback.slider.value), force=True)

    def tick(self, now: float) -> None:
        """Advance playback (called by the viewer's clock thread); never waits for the lock."""
        if not self.lock.acquire(blocking=False):
            return
        try:
            elapsed = self.playback.elapsed(now)
            ep = self.episode
            waiting = self.watch_start is not None
            if (self.live_cb.value or waiting) and now >= self.next_poll and not self.polling:
                # HTTP off the clock thread: a slow API must not stall every browser.
                self.polling = True
                self.host.submit(self._poll_in_background)
            if ep is not None and self.camera_at is not None:
                self._camera(np.zeros(3))
            if ep is None or not self.playback.playing:
                return
            self.playback.advance(elapsed, ep.dt)
            if self.playback.clock >= self.frames - 1:
                self._at_end()
            self._show(int(self.playback.clock))
        finally:
            self.lock.release()

    def _at_end(self) -> None:
        nxt = self.live_next
        if self.playback.at_end(self.frames, nxt is not None,
                                bool(self.live_cb.value)) is AtEnd.NEXT and nxt is not None:
            self.live_next = None
            self.host.submit(lambda: self._locked(lambda: self._switch(nxt)))

    def _poll_in_background(self) -> None:
        try:
            self._locked(self._poll_watch if self.watch_start is not None else self._poll_live)
        finally:
            self.polling = False

    def _locked(self, fn: Callable[[], None]) -> None:
        with self.lock:
            self._guarded(fn)

    def _switch(self, replay: dict[str, Any]) -> None:
        self._select_in_lists(replay)
        self.load(replay)

    def _poll_live(self, force: bool = False) -> None:
        """Load the newest live episode, or queue it until the current one has played."""
        self.next_poll = time.monotonic() + self.host.settings.poll_s
        if self.run_id is None:
            return
        newest = self.host.api.replays(self.run_id, source=LIVE, limit=1)
        if not newest:
            if force:
                self.info.content = f"Run #{self.run_id} has no live episode yet; waiting."
            return
        latest = newest[0]
        current = self.episode.key if self.episode else None
        if current == (latest["id"], latest["sha256"]):
            return
        showing_live = self.episode is not None and self.episode.summary["source"] == LIVE
        if force or not showing_live or not self.playback.playing:
            self._switch(latest)
        else:
            self.live_next = latest

    def _select_in_lists(self, replay: dict[str, Any]) -> None:
        if all(r["id"] != replay["id"] or r["sha256"] != replay["sha256"]
               for r in self.replays):
            assert self.run_id is not None
            self._select_run(self.run_id)
        self._select(replay)

    # ------------------------------------------------------------------ drawing
    def _show(self, frame: int, force: bool = False) -> None:
        ep, scene = self.episode, self.scene
        if ep is None or scene is None:
            return
        frame = max(0, min(frame, scene.frames - 1))
        if frame == scene.shown_frame and not force:
            return
        before = scene.centre(scene.shown_frame if scene.shown_frame >= 0 else frame)
        with self.client.atomic():
            scene.show(frame)
            self._camera(scene.centre(frame) - before)
        self.frame = frame
        _assign(self.playback.slider, frame)
        if self.panels.due(force or frame == scene.frames - 1):
            self.panels.plot(scene.episodes, scene.frames, frame)
            self.panels.describe(scene.episodes, frame, self.watch)

    def _camera(self, delta: np.ndarray) -> None:
        """Aim at a new episode's robot; then follow the torso, keeping the person's angle."""
        cam = self.client.camera
        if cam.update_timestamp == 0.0:  # the browser has not reported its camera yet
            return
        if self.camera_at is not None:
            # viser moves look_at along with position: position first, then look_at.
            maze = self.episode is not None and self.episode.task == 3
            cam.position = self.camera_at + (MAZE_CAMERA_OFFSET if maze else CAMERA_OFFSET)
            cam.look_at = self.camera_at
            self.camera_at = None
        elif self.playback.follow_cb.value and np.any(delta):
            cam.position = np.asarray(cam.position) + delta
