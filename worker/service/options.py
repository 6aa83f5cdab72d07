"""A worker's options, read once from the command line and the environment."""

from __future__ import annotations

import math
import os
import socket
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

from worker.service.errors import WorkerError
from worker.service.protocol import (
    MAX_PACK,
    TokenFileError,
    read_token_file,
    safe_name,
)

if TYPE_CHECKING:
    pass

@dataclass(frozen=True)
class WorkerOptions:
    """Everything the worker needs, read once from the command line and the environment.

    Attributes:
        server: base URL of the service, e.g. http://127.0.0.1:8000.
        token: bearer token (from the token file).
        name: worker name the service records with each job.
        work_dir: local run directories (``HDDRL_WORK_DIR``).
        checkpoint_interval_s: least time between checkpoint uploads during training
            (``HDDRL_CHECKPOINT_INTERVAL_S``); the final one is always sent.
        poll_s: wait between claims when the queue is empty (``HDDRL_POLL_S``).
        retry_max_s: longest wait between retries while the service is unreachable.
        timeout_s: HTTP timeout of one request.
        drain_on_stop_s: how long a stopping worker keeps trying to deliver its reports.
        parent_pid: stop when this process is no longer the parent (``hddrl up`` died).
        live_every: record and upload one episode of the current policy every this many
            training iterations, for the viewer's live mode (``HDDRL_LIVE_EVERY``; 0: never).
        cpus: CPUs this worker was given (a Ray actor's); a run's ``torch_threads`` and
            ``env_workers`` are capped at it. None: no cap.
        pack_size: train up to this many queued runs that differ only in their seeds
            together, in one process (``HDDRL_PACK_SIZE``; 1: one job at a time).
    """

    server: str
    token: str
    name: str
    work_dir: Path
    checkpoint_interval_s: float = 15.0
    poll_s: float = 2.0
    retry_max_s: float = 10.0
    timeout_s: float = 30.0
    drain_on_stop_s: float = 8.0
    parent_pid: int | None = None
    live_every: int = 5
    cpus: int | None = None
    pack_size: int = 1

    @classmethod
    def from_env(cls, server: str, token_file: str, name: str | None) -> WorkerOptions:
        path = Path(token_file)
        try:
            token = read_token_file(path)
        except TokenFileError as exc:
            raise WorkerError(str(exc)) from None
        env = os.environ
        parent = env.get("HDDRL_WORKER_PARENT_PID")
        return cls(
            server=server.rstrip("/"), token=token, name=name or default_name(),
            work_dir=Path(env.get("HDDRL_WORK_DIR") or path.resolve().parent / "work"),
            checkpoint_interval_s=_env_float("HDDRL_CHECKPOINT_INTERVAL_S", 15.0),
            poll_s=_env_float("HDDRL_POLL_S", 2.0),
            retry_max_s=_env_float("HDDRL_RETRY_MAX_S", 10.0),
            parent_pid=int(parent) if parent and parent.isdigit() else None,
            live_every=int(_env_float("HDDRL_LIVE_EVERY", 5.0)),
            pack_size=max(1, min(MAX_PACK, int(_env_float("HDDRL_PACK_SIZE", 1.0)))),
        )


def _env_float(name: str, default: float) -> float:
    raw = os.environ.get(name)
    if raw is None or raw == "":
        return default
    try:
        value = float(raw)
    except ValueError:
        raise WorkerError(f"{name} must be a number, got {raw!r}") from None
    if not math.isfinite(value) or value < 0:
        raise WorkerError(f"{name} must be a non-negative number, got {raw!r}")
    return value


def default_name() -> str:
    return safe_name(f"{socket.gethostname()}-{os.getpid()}")
