"""The service seen from a worker over HTTP (httpx only): requests retried while it is
unreachable or busy, checksummed downloads, uploads, and the errors that end a job's work."""

from __future__ import annotations

import hashlib
import logging
import os
import tempfile
import time
from collections.abc import Callable
from pathlib import Path
from typing import TYPE_CHECKING, Any, Final

import httpx
from pydantic import ValidationError

from worker.run.bundle import sha256_file
from worker.service.errors import LeaseLostError, RefusedError, StoppedError, TransientError
from worker.service.options import WorkerOptions
from worker.service.protocol import (
    LEASE_LOST,
    ArtifactPublic,
    ErrorBody,
)

if TYPE_CHECKING:
    pass

log = logging.getLogger("hddrl.worker")

RETRY_STATUS: Final = frozenset({429, 500, 502, 503, 504, 507})
"""Answers that mean "not now": the service is busy, restarting, or out of disk."""
DOWNLOAD_TRIES: Final = 5
"""Downloads whose checksum does not match (replaced meanwhile) before the job is retried."""


class Api:
    """The service, seen from a worker; retries while it is unreachable."""

    def __init__(self, opts: WorkerOptions, gone: Callable[[], bool]) -> None:
        self.opts = opts
        self.gone = gone
        self.client = httpx.Client(
            base_url=opts.server, timeout=opts.timeout_s,
            headers={"Authorization": f"Bearer {opts.token}"},
        )

    def close(self) -> None:
        self.client.close()

    def request(self, method: str, path: str, *, retry: bool = True,
                deadline: float | None = None, **kwargs: Any) -> httpx.Response:
        """Send until the service answers (not 5xx); 409 raises LeaseLostError.

        ``retry=False`` makes one attempt and raises ``httpx.TransportError`` if it fails.
        """
        delay = 0.5
        while True:
            try:
                resp = self.client.request(method, path, **kwargs)
            except httpx.TransportError:
                if not retry:
                    raise
                resp = None
            if resp is not None and resp.status_code not in RETRY_STATUS:
                if resp.status_code >= 400:
                    body = _error_body(resp)
                    if resp.status_code == 409 and body.error == LEASE_LOST:
                        raise LeaseLostError(body.detail)
                    raise RefusedError(f"{method} {path}: {resp.status_code} {body.detail}")
                return resp
            if resp is not None and not retry:
                raise httpx.TransportError(f"{method} {path}: {resp.status_code}")
            if self.gone() or (deadline is not None and time.monotonic() > deadline):
                raise StoppedError(f"gave up on {method} {path}: service unreachable")
            wait = _retry_after(resp, delay, self.opts.retry_max_s)
            if deadline is not None:
                wait = max(0.0, min(wait, deadline - time.monotonic()))
            time.sleep(wait)
            delay = min(delay * 2, self.opts.retry_max_s)

    def download(self, artifact: ArtifactPublic, dest: Path) -> None:
        """Fetch an artifact to ``dest`` atomically, checking its sha256 before and after
        the rename (another process may write the same path)."""
        dest.parent.mkdir(parents=True, exist_ok=True)
        delay = 0.5
        mismatches = 0
        while True:
            fd, tmp_name = tempfile.mkstemp(dir=dest.parent, prefix=f".{dest.name}.",
                                            suffix=".download")
            tmp = Path(tmp_name)
            try:
                h = hashlib.sha256()
                with os.fdopen(fd, "wb") as fh, self.client.stream(
                        "GET", f"/api/artifacts/{artifact.id}") as resp:
                    if resp.status_code >= 400 and resp.status_code not in RETRY_STATUS:
                        raise RefusedError(f"artifact {artifact.id}: {resp.status_code}")
                    if resp.status_code < 400:
                        for chunk in resp.iter_bytes():
                            h.update(chunk)
                            fh.write(chunk)
                if resp.status_code < 400:
                    if h.hexdigest() == artifact.sha256:
                        os.replace(tmp, dest)
                        if sha256_file(dest) == artifact.sha256:
                            return
                    mismatches += 1
                    if mismatches >= DOWNLOAD_TRIES:
                        raise TransientError(f"artifact {artifact.id}: checksum mismatch "
                                             f"{mismatches} times")
                    log.info("artifact %d: checksum mismatch; fetching it again", artifact.id)
            except httpx.TransportError:
                pass
            finally:
                tmp.unlink(missing_ok=True)
            if self.gone():
                raise StoppedError(f"gave up downloading artifact {artifact.id}")
            time.sleep(delay)
            delay = min(delay * 2, self.opts.retry_max_s)


def _error_body(resp: httpx.Response) -> ErrorBody:
    try:
        return ErrorBody.model_validate(resp.json())
    except (ValueError, ValidationError):
        return ErrorBody(detail=resp.text[:500])


def _retry_after(resp: httpx.Response | None, default: float, cap: float) -> float:
    """The service's Retry-After (seconds), bounded; else the backoff delay."""
    raw = resp.headers.get("retry-after") if resp is not None else None
    try:
        return min(max(float(raw), 0.05), cap) if raw else default
    except ValueError:
        return default


def _detail(resp: httpx.Response) -> str:
    try:
        return str(resp.json().get("detail", resp.text))
    except (ValueError, AttributeError):
        return resp.text[:500]


def upload(api: Api, job_id: int, lease: str, path: Path, name: str, kind: str,
           step: int | None) -> None:
    """Store ``path`` as the job's artifact ``name`` (the lease proves the job is ours)."""
    params: dict[str, Any] = {"kind": kind}
    if step is not None:
        params["step"] = step
    api.request("PUT", f"/api/worker/jobs/{job_id}/artifacts/{name}", params=params,
                content=path.read_bytes(),
                headers={"X-Lease": lease, "Content-Type": "application/octet-stream"})
