"""The viewer server: a viser server, one :class:`Session` per browser, one clock thread.

Browsers open ``http://HOST:PORT/?replay=ID`` (the API's ``viewer_url``),
``?run=&evaluation=&terrain=&episode=`` (the dashboard's "Watch", via ``/api/viewer``) or
``?watch=ID`` (runs side by side on one draw).

Who sees what: a websocket whose ``Origin`` or ``Host`` is not the viewer's own (a page of
another site, DNS rebinding) is closed at once; a browser sees no run until it presents a
token the API accepts (the dashboard hands it over in the address fragment,
``#token=...``, which no server ever receives; or it is pasted into the viewer). The
viewer itself reads the API with the read-only token.
"""

from __future__ import annotations

import asyncio
import gc
import hashlib
import json
import logging
import threading
import time
import uuid
from collections import OrderedDict
from collections.abc import Callable
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path
from typing import Any, Final
from urllib.parse import urlsplit

import viser
from pydantic import ValidationError
from viser import _messages
from websockets.asyncio.server import Server as WebsocketServer
from websockets.asyncio.server import ServerConnection
from websockets.http11 import Request, Response

from backend.hosts import LOOPBACK_NAMES, host_name
from backend.viewer.client import ApiClient, ViewerError
from backend.viewer.config import ViewerSettings, load_viewer_settings
from backend.viewer.episode import Episode, EpisodeCache, build_episode, build_group
from backend.viewer.query import Query
from backend.viewer.session import Session

log = logging.getLogger(__name__)

STORAGE_PREFIX: Final = "hddrl-query-"
TOKEN_KEY: Final = "hddrl.viewer-token"
"""Where the page keeps a handed-over token (its own origin's local storage)."""
TOKEN_TTL_S: Final = 300.0
POLICY_VIOLATION: Final = 1008
TRY_AGAIN_LATER: Final = 1013
HANDSHAKE_WORKERS: Final = 4
"""Threads that check answered handshakes' tokens and open their sessions (viser's own 32
never wait on a browser)."""
GROUP_CACHE: Final = 4
"""Watches whose episodes stay built."""
# Runs in the page: take a handed-over token (keeping it for reloads), then put the query
# string and the token where the server can read them. viser's page rewrites its address
# (dropping the fragment) before this runs; the navigation entry still has it.
_QUERY_JS: Final = """try {{
  var hash = window.location.hash;
  var nav = performance.getEntriesByType('navigation')[0];
  if (!hash && nav && nav.name.indexOf('#') >= 0) hash = nav.name.slice(nav.name.indexOf('#'));
  var m = /(?:^#|&)token=([^&]+)/.exec(hash);
  if (m) {{
    localStorage.setItem({token_key}, decodeURIComponent(m[1]));
    history.replaceState(null, '', window.location.pathname + window.location.search);
  }}
  localStorage.setItem({key}, JSON.stringify({{search: window.location.search,
    token: localStorage.getItem({token_key}) || ''}}));
}} catch (e) {{}}"""


class Viewer:
    """Serves the viewer until :meth:`stop`."""

    def __init__(self, api: ApiClient, settings: ViewerSettings, host: str, port: int,
                 hosts: frozenset[str] = frozenset()) -> None:
        self.api = api
        self.settings = settings
        self.hosts = frozenset(host_name(h) for h in hosts) | LOOPBACK_NAMES | (
            {host_name(host)} if host not in ("", "0.0.0.0", "::") else set())
        """Names the viewer answers to: the API's allowed hosts."""
        self._tokens: dict[str, float] = {}
        self._unauthenticated: dict[int, float | None] = {}
        """Connections not yet shown a run, by client id: the deadline of their handshake
        (None: the page answered and shows the token form)."""
        self._handshakes = ThreadPoolExecutor(max_workers=HANDSHAKE_WORKERS,
                                              thread_name_prefix="viewer-handshake")
        self.cache = EpisodeCache()
        self._groups: OrderedDict[tuple[int, ...], list[Episode]] = OrderedDict()
        """Watches' episodes by replay ids (an evaluation's replay never changes)."""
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
        # viser has no public hook on the websocket handshake; its connection callbacks
        # run before anything is sent, which is early enough to refuse a foreign page.
        self.server._websock_server.on_client_connect(self._check_origin)
        self.server._websock_server.on_client_disconnect(self._forget)
        self.server.on_client_connect(self._connect)
        self.server.on_client_disconnect(self._disconnect)
        self._guard_framing()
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
        self._handshakes.shutdown(wait=True, cancel_futures=True)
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

    def group(self, replay_ids: list[int]) -> list[Episode]:
        """The episodes of a watch, built together on one terrain patch (then cached)."""
        key = tuple(replay_ids)
        with self._build_lock:
            cached = self._groups.get(key)
            if cached is not None:
                self._groups.move_to_end(key)
                return cached
            episodes = build_group([self.api.replay(i) for i in replay_ids])
            self._groups[key] = episodes
            while len(self._groups) > GROUP_CACHE:
                self._groups.popitem(last=False)
            return episodes

    def prepare(self, replay_id: int) -> int:
        """Build and cache a replay known only by id; its run's id."""
        with self._build_lock:
            episode = build_episode(self.api.replay(replay_id))
            self.cache.put(episode)
        return int(episode.summary["run_id"])

    # ------------------------------------------------------------------ who may look
    def frame_ancestors(self) -> str:
        """Pages that may embed the viewer: its own and the dashboard's (the API's origin
        under every host name the service answers to), no other site (clickjacking)."""
        api = self.api.http.base_url
        port = f":{api.port}" if api.port else ""
        names = sorted({*self.hosts, str(api.host)})
        sources = [f"{scheme}://{f'[{n}]' if ':' in n else n}{port}"
                   for n in names for scheme in ("http", "https")]
        return " ".join(["'self'", *sources])

    def _guard_framing(self) -> None:
        """Send ``Content-Security-Policy: frame-ancestors ...`` with every response.

        viser serves its page from its websockets server and offers no hook on the
        response; websockets calls its server's ``process_response`` on every HTTP
        answer, so it is set there, on the one server bound to this viewer's port.
        """
        policy = f"frame-ancestors {self.frame_ancestors()}"

        def add_policy(_conn: ServerConnection, _req: Request, response: Response) -> None:
            response.headers["Content-Security-Policy"] = policy
            response.headers["X-Content-Type-Options"] = "nosniff"

        for obj in gc.get_objects():
            if isinstance(obj, WebsocketServer) and any(
                    sock.getsockname()[1] == self.port for sock in obj.sockets):
                obj.process_response = add_policy
                return
        raise ViewerError("cannot set the viewer's framing policy: its server was not found")

    def origin_allowed(self, origin: str | None, host: str | None) -> bool:
        """A browser page of the viewer itself (or a client that is no browser page)."""
        if host is not None and host_name(host) not in self.hosts:
            return False
        if origin is None:  # not a browser: no other site's page can be behind it
            return True
        if self.settings.url:
            want = urlsplit(self.settings.url)
            return origin.rstrip("/") == f"{want.scheme}://{want.netloc}"
        try:
            parts = urlsplit(origin)
            port = parts.port
        except ValueError:
            return False
        return (parts.scheme in ("http", "https") and parts.hostname in self.hosts
                and port == self.port)

    async def _check_origin(self, conn: Any) -> None:
        ws = self.server._websock_server._live_connections.get(conn.client_id)
        if ws is None or ws.request is None:
            return
        headers = ws.request.headers
        if not self.origin_allowed(headers.get("Origin"), headers.get("Host")):
            log.warning("viewer: refused a websocket from origin %r (host %r)",
                        headers.get("Origin"), headers.get("Host"))
            await ws.close(POLICY_VIOLATION, "origin not allowed")
            return
        # Every connection starts unauthenticated: at most so many at once, each given so
        # long to answer the handshake (it holds no thread meanwhile).
        with self._lock:
            full = len(self._unauthenticated) >= self.settings.max_unauthenticated
            if not full:
                self._unauthenticated[conn.client_id] = (
                    time.monotonic() + self.settings.handshake_timeout_s)
        if full:
            log.warning("viewer: refused a websocket: %d connections are unauthenticated "
                        "(HDDRL_VIEWER_MAX_UNAUTHENTICATED)", self.settings.max_unauthenticated)
            await ws.close(TRY_AGAIN_LATER, "too many unauthenticated connections")

    async def _forget(self, conn: Any) -> None:
        with self._lock:
            self._unauthenticated.pop(conn.client_id, None)

    def _drop(self, client_id: int, why: str) -> None:
        """Close a connection from any thread (viser's loop owns the socket)."""
        ws = self.server._websock_server._live_connections.get(client_id)
        loop = self.server._event_loop
        if ws is not None and loop is not None and not loop.is_closed():
            asyncio.run_coroutine_threadsafe(ws.close(POLICY_VIOLATION, why), loop)

    def unauthenticated(self) -> int:
        """Connections not yet shown a run (in the handshake or at the token form)."""
        with self._lock:
            return len(self._unauthenticated)

    def _expire_handshakes(self, now: float) -> None:
        with self._lock:
            for cid, session in self.sessions.items():
                if session.unlocked:
                    self._unauthenticated.pop(cid, None)
            late = [cid for cid, deadline in self._unauthenticated.items()
                    if deadline is not None and now > deadline]
            for cid in late:
                del self._unauthenticated[cid]
        for cid in late:
            log.info("viewer client %d: no handshake within %g s; closed", cid,
                     self.settings.handshake_timeout_s)
            self._drop(cid, "no handshake")

    def authorized(self, token: str) -> bool:
        """Whether the API accepts ``token`` (remembered for a few minutes)."""
        key = hashlib.sha256(token.encode()).hexdigest()
        now = time.monotonic()
        with self._lock:
            if self._tokens.get(key, 0.0) > now:
                return True
        if not self.api.token_valid(token):
            return False
        with self._lock:
            self._tokens[key] = now + TOKEN_TTL_S
        return True

    # ------------------------------------------------------------------ browsers
    def _connect(self, client: viser.ClientHandle) -> None:
        session = Session(self, client)
        with self._lock:
            self.sessions[client.client_id] = session
        self._ask_query(client, lambda raw: self._handshakes.submit(self._admit, session, raw))

    def _admit(self, session: Session, raw: str | None) -> None:
        """A page answered the handshake: show it its run, or the token form."""
        query, token = _parse_query(raw, session.client.client_id)
        try:
            ok = bool(token) and self.authorized(token)
        except ViewerError as exc:
            log.warning("viewer client %d: cannot check its token (%s)",
                        session.client.client_id, exc)
            ok = False
        if ok:
            session.open(query)
        else:
            session.require_token(query)

    def _disconnect(self, client: viser.ClientHandle) -> None:
        with self._lock:
            self.sessions.pop(client.client_id, None)

    def _ask_query(self, client: viser.ClientHandle,
                   answered: Callable[[str | None], Any]) -> None:
        """Ask the page for its query string and token: viser's websocket URL drops both,
        so the page puts them where the server can read them (its localStorage, under a key
        of its own). Waits for nothing: ``answered`` gets the value when the page sends it
        (a client that never does is closed by the clock after the handshake timeout), so
        no thread is held by a connection that stays silent.
        """
        key = f"{STORAGE_PREFIX}{client.client_id}"
        conn = client._websock_connection
        request_uuid = uuid.uuid4().hex

        def got(_client_id: int, message: _messages.LocalStorageGetItemResponseMessage) -> None:
            if message.request_uuid != request_uuid:
                return
            conn.unregister_handler(_messages.LocalStorageGetItemResponseMessage, got)
            with self._lock:  # a page: no longer on the handshake's clock
                if client.client_id in self._unauthenticated:
                    self._unauthenticated[client.client_id] = None
            client.local_storage.remove_item(key)
            answered(message.value if message.error is None else None)

        conn.register_handler(_messages.LocalStorageGetItemResponseMessage, got)
        # viser has no public call for running page code; its plotting support uses this
        # message the same way. Its get_item() waits on a thread for the answer: this asks
        # with the same message and is told.
        conn.queue_message(_messages.RunJavascriptMessage(
            source=_QUERY_JS.format(key=json.dumps(f"viser-user:{key}"),
                                    token_key=json.dumps(TOKEN_KEY))))
        conn.queue_message(_messages.LocalStorageGetItemRequestMessage(
            key=key, request_uuid=request_uuid))
        client.flush()

    def _run_clock(self) -> None:
        period = 1.0 / self.settings.fps
        while not self._stopped.wait(period):
            with self._lock:
                sessions = list(self.sessions.values())
            now = time.monotonic()
            self._expire_handshakes(now)
            for s in sessions:
                try:
                    s.tick(now)
                except Exception:  # a broken session must not stop the others
                    log.exception("viewer session %d failed", s.client.client_id)


def _parse_query(raw: str | None, client_id: int) -> tuple[Query, str]:
    """What the page put in its localStorage: its query string and token."""
    try:
        data = json.loads(raw or "{}")
    except ValueError as exc:
        log.info("viewer client %d: no query string (%s)", client_id, exc)
        data = {}
    if not isinstance(data, dict):
        data = {}
    return Query.parse(str(data.get("search", ""))), str(data.get("token", ""))


def start_viewer(api_url: str, token_file: Path | None, host: str, port: int,
                 settings: ViewerSettings, hosts: frozenset[str] = frozenset()) -> Viewer:
    return Viewer(ApiClient.from_token_file(api_url, token_file), settings, host, port, hosts)


def start_beside_api(host: str, api_port: int, api_url: str,
                     token_file: Path | None, hosts: frozenset[str] = frozenset()
                     ) -> Viewer | None:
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
        viewer = start_viewer(api_url, token_file, host, port, settings, hosts)
    except (ViewerError, OSError) as exc:
        log.error("cannot start the viewer on port %d: %s", port, exc)
        return None
    shown = "127.0.0.1" if host in ("0.0.0.0", "", "::") else host
    log.info("viewer on http://%s:%d", shown, viewer.port)
    return viewer
