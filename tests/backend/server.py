"""A real service process on a free port with its own data directory, for tests."""

from __future__ import annotations

import os
import resource
import signal
import socket
import subprocess
import sys
import time
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import httpx

TINY = {"batch_size": 200, "minibatch_size": 64, "epochs": 1, "n_envs": 2}
"""A training config that runs an iteration in a fraction of a second."""


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


@dataclass
class ServerProcess:
    data_dir: Path
    env: dict[str, str] = field(default_factory=dict)
    port: int = field(default_factory=free_port)
    proc: subprocess.Popen[bytes] | None = None
    max_file_bytes: int | None = None
    """A file size limit (RLIMIT_FSIZE) for the server: a disk that is full past it."""

    @property
    def url(self) -> str:
        return f"http://127.0.0.1:{self.port}"

    @property
    def token_file(self) -> Path:
        return self.data_dir / "token"

    @property
    def token(self) -> str:
        return self.token_file.read_text().strip()

    @property
    def auth(self) -> dict[str, str]:
        return {"Authorization": f"Bearer {self.token}"}

    def start(self, timeout: float = 180.0) -> ServerProcess:
        # Patience, not a check: on a busy machine the service takes a minute to import.
        code = ("import sys; from backend.cli import serve; "
                f"sys.exit(serve('127.0.0.1', {self.port}, {str(self.data_dir)!r}))")
        self.data_dir.parent.mkdir(parents=True, exist_ok=True)
        log = (self.data_dir.parent / f"{self.data_dir.name}-server.log").open("ab")
        self.proc = subprocess.Popen([sys.executable, "-c", code], stdout=log, stderr=log,
                                     env={**os.environ, **self.env},
                                     preexec_fn=self._limits if self.max_file_bytes else None)
        try:
            wait_healthy(self.url, timeout, "the server to start", self.proc)
        except BaseException:
            # A server that did not come up must not outlive its test.
            self.proc.kill()
            self.proc.wait()
            self.proc = None
            raise
        return self

    def _limits(self) -> None:
        assert self.max_file_bytes is not None
        # Writes past the limit fail with EFBIG, as on a full disk, instead of a signal.
        signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
        resource.setrlimit(resource.RLIMIT_FSIZE, (self.max_file_bytes, self.max_file_bytes))

    def stop(self, sig: int = signal.SIGTERM, timeout: float = 20.0) -> int:
        assert self.proc is not None
        self.proc.send_signal(sig)
        code = self.proc.wait(timeout)
        self.proc = None
        return code

    def client(self, auth: bool = True) -> httpx.Client:
        return httpx.Client(base_url=self.url, headers=self.auth if auth else {}, timeout=30)


@contextmanager
def running_server(data_dir: Path, **env: Any) -> Iterator[ServerProcess]:
    server = ServerProcess(data_dir, env={k: str(v) for k, v in env.items()}).start()
    try:
        yield server
    finally:
        if server.proc is not None:
            server.proc.kill()
            server.proc.wait()


def wait_for(predicate: Any, timeout: float, what: str, interval: float = 0.2) -> Any:
    """Poll until ``predicate()`` is truthy; return its value."""
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        value = predicate()
        if value:
            return value
        time.sleep(interval)
    raise AssertionError(f"timed out after {timeout} s waiting for {what}")


def healthy(url: str) -> bool:
    """Whether the service at ``url`` answers its health check now."""
    try:
        return httpx.get(f"{url}/api/health", timeout=1).status_code == 200
    except httpx.TransportError:
        return False


def wait_healthy(url: str, timeout: float, what: str = "the API",
                 proc: subprocess.Popen[bytes] | None = None) -> None:
    """Wait until the service at ``url`` is healthy; fail at once if ``proc`` (the process
    that serves it) has exited."""
    def up() -> bool:
        if proc is not None and proc.poll() is not None:
            raise RuntimeError(f"{what}: the process exited with {proc.returncode}")
        return healthy(url)

    wait_for(up, timeout, what, interval=0.1)


class ProtocolWorker:
    """Speaks the worker protocol by hand, for tests of the service without training."""

    def __init__(self, client: httpx.Client, name: str = "test-worker") -> None:
        self.client = client
        self.name = name

    def claim(self) -> dict[str, Any] | None:
        r = self.client.post("/api/worker/claim", json={"worker": self.name})
        assert r.status_code in (200, 204), r.text
        return r.json() if r.status_code == 200 else None

    def heartbeat(self, job: dict[str, Any], steps: int | None = None) -> httpx.Response:
        return self.client.post(f"/api/worker/jobs/{job['job_id']}/heartbeat",
                                json={"lease": job["lease"], "steps": steps})

    def metrics(self, job: dict[str, Any], records: list[dict[str, Any]]) -> httpx.Response:
        return self.client.post(f"/api/worker/jobs/{job['job_id']}/metrics",
                                json={"lease": job["lease"], "records": records})

    def upload(self, job: dict[str, Any], name: str, data: bytes, kind: str = "checkpoint",
               step: int | None = None) -> httpx.Response:
        params: dict[str, Any] = {"kind": kind}
        if step is not None:
            params["step"] = step
        return self.client.put(f"/api/worker/jobs/{job['job_id']}/artifacts/{name}",
                               params=params, content=data,
                               headers={"X-Lease": job["lease"]})

    def finish(self, job: dict[str, Any], outcome: str, **extra: Any) -> httpx.Response:
        return self.client.post(f"/api/worker/jobs/{job['job_id']}/finish",
                                json={"lease": job["lease"], "outcome": outcome, **extra})

    def complete_training(self, job: dict[str, Any]) -> None:
        """Upload a checkpoint and finish the job as succeeded."""
        assert self.upload(job, "checkpoints/latest.pt", b"weights", step=1).status_code == 201
        r = self.finish(job, "succeeded", steps=job["run"]["total_steps"])
        assert r.status_code == 200, r.text


def create_run(client: httpx.Client, **body: Any) -> dict[str, Any]:
    payload = {"task": 1, "arch": "cen", "seed": 0, "total_steps": 400, "overrides": TINY,
               **body}
    r = client.post("/api/runs", json=payload)
    assert r.status_code == 201, r.text
    result: dict[str, Any] = r.json()
    return result


def children(pid: int) -> set[int]:
    """Child process ids (Linux /proc)."""
    try:
        text = Path(f"/proc/{pid}/task/{pid}/children").read_text()
    except FileNotFoundError:
        return set()
    return {int(x) for x in text.split()}


def is_worker_process(pid: int) -> bool:
    """Whether ``pid`` runs ``python -m worker.cli worker ...``."""
    try:
        args = Path(f"/proc/{pid}/cmdline").read_bytes().split(b"\0")
    except FileNotFoundError:
        return False
    return b"worker.cli" in args and b"worker" in args and b"--token-file" in args


def gone(pid: int) -> bool:
    """Exited (or a zombie waiting to be reaped)."""
    try:
        return Path(f"/proc/{pid}/stat").read_text().split()[2] == "Z"
    except FileNotFoundError:
        return True
