"""The viewer server: a viser server, one :class:`Session` per browser, one clock thread.

Browsers open ``http://HOST:PORT/?replay=ID`` (the API's ``viewer_url``) or
``?run=&evaluation=&terrain=&episode=`` (the dashboard's "Watch", via ``/api/viewer``).
"""

from __future__ import annotations

import logging
import threading
import time
from collections.abc import Callable
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path
from typing import Any, Final

import viser
from pydantic import ValidationError
from viser import _messages

from backend.viewer.client import ApiClient, ViewerError
from backend.viewer.config import ViewerSettings, load_viewer_settings
from backend.viewer.episode import Episode, EpisodeCache, build_episode
from backend.viewer.session import Query, Session

log = logging.getLogger(__name__)

QUERY_TIMEOUT_S: Final = 10.0
STORAGE_PREFIX: Final = "hddrl-query-"


class Viewer:
    """Serves the viewer until :meth:`stop`."""

    def __init__(self, api: ApiClient, settings: ViewerSettings, host: str, port: int) -> None:
        self.api = api
        self.settings = settings
        self.cache = EpisodeCache()
        self.sessions: dict[int, Session] = {}
        self._lock = threading.Lock()
        self._build_lock = threading.Lock()
        self._stopped = threading.Event()
        self._background = ThreadPoolExecutor(max_workers=2, thread_name_prefix="viewer")
        self.server = viser.ViserServer(host=host, port=port, label="hddrl viewer",
                                        verbose=False)
        if port and self.server.get_port() != port:
            # viser moves on to the next free port; the API's links would then be wrong.
            self.server.stop()
            raise ViewerError(f"port {port} is in use")
        self.server.scene.set_up_direction("+z")
        if settings.rendering == "light":
            self.server.scene.configure_environment_map(hdri=None)
            self.server.scene.configure_default_lights(enabled=True, cast_shadow=False)
        self.server.gui.configure_theme(control_width="large", show_logo=False,
                                        show_share_button=False)
        self.server.on_client_connect(self._connect)
        self.server.on_client_disconnect(self._disconnect)
        self._clock = threading.Thread(target=self._run_clock, name="viewer-clock",
                                       daemon=True)
        self._clock.start()

    @property
    def port(self) -> int:
        return self.server.get_port()

    def stop(self) -> None:
        self._stopped.set()
        self._clock.join(5.0)
        self._background.shutdown(wait=True, cancel_futures=True)
        self.server.stop()
        self.api.close()

    def submit(self, fn: Callable[[], None]) -> None:
        """Run ``fn`` on a background thread (requests the clock thread must not wait for)."""
        if self._stopped.is_set():
            return
        try:
            self._background.submit(fn)
        except RuntimeError:  # stopped in between
            log.debug("viewer stopped; background task dropped")

    # ------------------------------------------------------------------ episodes
    def episode(self, summary: dict[str, Any]) -> Episode:
        """The drawable episode of a replay listed by the API (built once, then cached)."""
        key = (int(summary["id"]), str(summary.get("sha256", "")))
        cached = self.cache.get(key)
        if cached is not None:
            return cached
        with self._build_lock:  # two browsers opening one episode build it once
            cached = self.cache.get(key)
            if cached is not None:
                return cached
            episode = build_episode(self.api.replay(key[0]))
            self.cache.put(episode)
            return episode

    def prepare(self, replay_id: int) -> int:
        """Build and cache a replay known only by id; its run's id."""
        with self._build_lock:
            episode = build_episode(self.api.replay(replay_id))
            self.cache.put(episode)
        return int(episode.summary["run_id"])

    # ------------------------------------------------------------------ browsers
    def _connect(self, client: viser.ClientHandle) -> None:
        session = Session(self, client)
        with self._lock:
            self.sessions[client.client_id] = session
        session.open(self._query(client))

    def _disconnect(self, client: viser.ClientHandle) -> None:
        with self._lock:
            self.sessions.pop(client.client_id, None)

    def _query(self, client: viser.ClientHandle) -> Query:
        """The page's query string: viser's websocket URL drops it, so the page is asked
        to put it where the server can read it (its localStorage, under a key of its own).
        """
        key = f"{STORAGE_PREFIX}{client.client_id}"
        # viser has no public call for running page code; its plotting support uses this
        # message the same way.
        client._websock_connection.queue_message(_messages.RunJavascriptMessage(
            source=f"try {{ localStorage.setItem('viser-user:{key}', window.location.search)"
                   f" }} catch (e) {{}}"))
        try:
            search = client.local_storage.get_item(key, timeout=QUERY_TIMEOUT_S) or ""
            client.local_storage.remove_item(key)
        except (RuntimeError, TimeoutError) as exc:
            log.info("viewer client %d: no query string (%s)", client.client_id, exc)
            search = ""
        return Query.parse(search)

    def _run_clock(self) -> None:
        period = 1.0 / self.settings.fps
        while not self._stopped.wait(period):
            with self._lock:
                sessions = list(self.sessions.values())
            now = time.monotonic()
            for s in sessions:
                try:
                    s.tick(now)
                except Exception:  # a broken session must not stop the others
                    log.exception("viewer session %d failed", s.client.client_id)


def start_viewer(api_url: str, token_file: Path | None, host: str, port: int,
                 settings: ViewerSettings) -> Viewer:
    return Viewer(ApiClient.from_token_file(api_url, token_file), settings, host, port)


def start_beside_api(host: str, api_port: int, api_url: str,
                     token_file: Path | None) -> Viewer | None:
    """The viewer that ``hddrl up`` runs beside the API; None (after saying why) if it is
    disabled or cannot start: the API and the workers go on without it."""
    try:
        settings = load_viewer_settings()
    except ValidationError as exc:
        log.error("viewer settings: %s; the viewer is not started", exc)
        return None
    if not settings.enabled:
        return None
    port = settings.viewer_port(api_port)
    try:
        viewer = start_viewer(api_url, token_file, host, port, settings)
    except (ViewerError, OSError) as exc:
        log.error("cannot start the viewer on port %d: %s", port, exc)
        return None
    shown = "127.0.0.1" if host in ("0.0.0.0", "", "::") else host
    log.info("viewer on http://%s:%d", shown, viewer.port)
    return viewer
