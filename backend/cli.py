"""``hddrl up`` and ``hddrl serve``: migrations, the API, and supervised local workers.

The HTTP server runs in a thread; the main thread owns the signals and the worker
processes, so SIGTERM or Ctrl-C can stop the workers (which checkpoint first) before
the server goes away.
"""

from __future__ import annotations

import logging
import os
import signal
import subprocess
import sys
import threading
import time
from dataclasses import dataclass, field
from pathlib import Path
from types import FrameType
from typing import Final

import uvicorn
from pydantic import ValidationError

from backend import migrate
from backend.app import create_app
from backend.auth import is_loopback, read_token
from backend.errors import ServiceError
from backend.settings import Settings, load_settings
from backend.static import login_url
from backend.viewer.server import start_beside_api
from worker.service.restarts import Restarts

log = logging.getLogger("hddrl")

STOP_WORKERS_S: Final = 12.0
"""How long workers get to checkpoint and hand their job back before they are killed."""
STOP_SERVER_S: Final = 5.0
PARENT_ENV: Final = "HDDRL_WORKER_PARENT_PID"
"""Tells a local worker whose child it is, so it stops if ``up`` dies without cleaning up."""


def _configure_logging() -> None:
    logging.basicConfig(level=logging.INFO, stream=sys.stderr,
                        format="%(asctime)s %(levelname)s %(name)s: %(message)s")


class _Stop:
    """Set by SIGTERM / SIGINT in the main thread."""

    def __init__(self) -> None:
        self.event = threading.Event()

    def install(self) -> None:
        for sig in (signal.SIGTERM, signal.SIGINT):
            signal.signal(sig, self._handle)

    def _handle(self, signum: int, _frame: FrameType | None) -> None:
        log.info("received %s; stopping", signal.Signals(signum).name)
        self.event.set()


def _start_server(settings: Settings, host: str, port: int) -> tuple[uvicorn.Server,
                                                                      threading.Thread]:
    settings.data_dir.mkdir(parents=True, exist_ok=True)
    migrate.upgrade(settings.db_url)
    settings = settings.with_host(host)
    app = create_app(settings)
    log.info("API token in %s (send it as 'Authorization: Bearer <token>')",
             settings.token_path.resolve())
    if not is_loopback(host):
        log.warning("listening on %s: reads from other hosts need the token too", host)
    if host in ("", "0.0.0.0", "::") and not settings.host_names:
        log.warning("listening on all interfaces: set HDDRL_ALLOWED_HOSTS to the names "
                    "clients use to reach this machine (others get 400)")
    config = uvicorn.Config(app, host=host, port=port, log_level="warning", lifespan="on",
                            timeout_graceful_shutdown=3)
    server = uvicorn.Server(config)
    thread = threading.Thread(target=server.run, name="api", daemon=True)
    thread.start()
    deadline = time.monotonic() + 60
    while not server.started:
        if not thread.is_alive():
            raise RuntimeError(f"the API server did not start on {host}:{port}")
        if time.monotonic() > deadline:
            raise RuntimeError("the API server took more than 60 s to start")
        time.sleep(0.05)
    log.info("API on http://%s:%d (OpenAPI at /openapi.json)", host, port)
    return server, thread


def _start(host: str, port: int, data_dir: str | None
           ) -> tuple[Settings, uvicorn.Server, threading.Thread] | None:
    """Settings, migrations and the server; None (after saying why) if any fails."""
    try:
        settings = load_settings(data_dir=data_dir)
    except ValidationError as exc:
        for err in exc.errors():
            name = "HDDRL_" + "_".join(str(p) for p in err["loc"]).upper()
            log.error("%s: %s", name, err["msg"])
        return None
    try:
        server, thread = _start_server(settings, host, port)
    except (RuntimeError, OSError, ServiceError) as exc:
        log.error("cannot start the service: %s", exc)
        return None
    return settings, server, thread


def _stop_server(server: uvicorn.Server, thread: threading.Thread) -> None:
    server.should_exit = True
    thread.join(STOP_SERVER_S)
    if thread.is_alive():
        server.force_exit = True
        thread.join(2.0)


def serve(host: str, port: int, data_dir: str | None) -> int:
    """The API alone, until SIGTERM / Ctrl-C."""
    _configure_logging()
    stop = _Stop()
    stop.install()
    started = _start(host, port, data_dir)
    if started is None:
        return 2
    _settings, server, thread = started
    while not stop.event.wait(0.5):
        if not thread.is_alive():
            log.error("the API server stopped unexpectedly")
            return 1
    _stop_server(server, thread)
    return 0


def worker_command(server_url: str, token_file: Path) -> list[str]:
    return [sys.executable, "-m", "worker.cli", "worker", "--server", server_url,
            "--token-file", str(token_file)]


@dataclass
class _Slot:
    proc: subprocess.Popen[bytes] | None = None
    restarts: Restarts = field(default_factory=Restarts)
    history: list[int] = field(default_factory=list)


class WorkerPool:
    """N local worker processes; one that exits is replaced (with backoff if it keeps dying)."""

    def __init__(self, n: int, command: list[str], env: dict[str, str]) -> None:
        self.command = command
        self.env = env
        self.slots = [_Slot() for _ in range(n)]

    def tick(self) -> None:
        now = time.monotonic()
        for i, slot in enumerate(self.slots):
            if slot.proc is not None and slot.proc.poll() is not None:
                code = slot.proc.returncode
                delay = slot.restarts.ended(now)
                log.warning("worker %d (pid %d) exited with %s; restarting in %.0f s",
                            i, slot.proc.pid, code, delay)
                slot.proc = None
            if slot.proc is None and slot.restarts.due(now):
                slot.proc = subprocess.Popen(self.command, env=self.env)
                slot.restarts.start(now)
                slot.history.append(slot.proc.pid)
                log.info("worker %d started (pid %d)", i, slot.proc.pid)

    def stop(self, timeout: float) -> None:
        procs = [s.proc for s in self.slots if s.proc is not None and s.proc.poll() is None]
        for p in procs:
            p.send_signal(signal.SIGTERM)
        deadline = time.monotonic() + timeout
        for p in procs:
            try:
                p.wait(max(0.0, deadline - time.monotonic()))
            except subprocess.TimeoutExpired:
                log.warning("worker pid %d did not stop in %.0f s; killing it", p.pid, timeout)
                p.kill()
                p.wait()


def _show_dashboard(url: str, token_path: Path) -> None:
    """The sign-in link goes to the terminal of the person who ran ``up``, never to the
    logs (files, journald, CI output): those name only the token file."""
    log.info("dashboard: %s (sign in with the token in %s)", url, token_path.resolve())
    for stream in (sys.stdout, sys.stderr):
        try:
            is_tty = stream.isatty()
        except (AttributeError, ValueError):
            is_tty = False
        if is_tty:
            # The fragment never reaches a server.
            stream.write(f"\n  Dashboard: {login_url(url, read_token(token_path))}\n\n")
            stream.flush()
            return


def up(host: str, port: int, data_dir: str | None, workers: int) -> int:
    """Migrations, the API (and the dashboard, when built) and ``workers`` local workers."""
    _configure_logging()
    if workers < 0:
        log.error("--workers must be 0 or more")
        return 2
    stop = _Stop()
    stop.install()
    started = _start(host, port, data_dir)
    if started is None:
        return 2
    settings, server, thread = started
    local = "127.0.0.1" if host in ("0.0.0.0", "", "::") else host
    url = f"http://[{local}]:{port}" if ":" in local else f"http://{local}:{port}"
    env = {**os.environ, PARENT_ENV: str(os.getpid()),
           "HDDRL_WORK_DIR": os.environ.get("HDDRL_WORK_DIR",
                                            str((settings.data_dir / "work").resolve()))}
    pool = WorkerPool(workers, worker_command(url, settings.token_path.resolve()), env)
    _show_dashboard(url, settings.token_path)
    # The viewer reads with the read-only token; browsers show it the full one.
    viewer = start_beside_api(host, port, url, settings.read_token_path.resolve(),
                              settings.with_host(host).host_names)
    code = 0
    try:
        while not stop.event.is_set():
            pool.tick()
            if not thread.is_alive():
                log.error("the API server stopped unexpectedly")
                code = 1
                break
            stop.event.wait(1.0)
    finally:
        if viewer is not None:
            viewer.stop()
        pool.stop(STOP_WORKERS_S)
        _stop_server(server, thread)
    return code


def gc(data_dir: str | None, dry_run: bool, min_age_s: float) -> int:
    """``hddrl gc``: the store's files no record refers to, with their size; removed
    unless ``dry_run``. Talks to the database directly (run it on the service's machine)."""
    from backend.db import Database
    from backend.services.artifacts import ArtifactStore
    from backend.services.deletion import collect

    _configure_logging()
    try:
        settings = load_settings(data_dir=data_dir)
    except ValidationError as exc:
        log.error("settings: %s", exc.errors()[0]["msg"])
        return 2
    db = Database(settings)
    try:
        found = collect(db, ArtifactStore(settings.artifact_dir), min_age_s, dry_run)
    finally:
        db.dispose()
    root = settings.artifact_dir
    for o in found:
        sys.stdout.write(f"{o.size:>14,}  {o.path.relative_to(root)}\n")
    total = sum(o.size for o in found)
    verb = "would free" if dry_run else "freed"
    sys.stdout.write(f"{len(found)} orphaned file(s) under {root}; {verb} "
                     f"{total:,} bytes ({total / 2**20:.1f} MiB)\n")
    return 0
