"""The worker: takes jobs from the experiment service over HTTP and runs them.

Only HTTP (httpx) connects a worker to the service, so the same worker runs beside the
service or on another machine. Nothing here imports the web stack.

What makes it lose nothing:

* Metrics are queued in memory and sent by a background thread; while the service is
  unreachable the engine keeps training and the queue grows, and is delivered when the
  service is back. Appends are idempotent on the server (run, key, step).
* A checkpoint is uploaded only after every metric up to its step was acknowledged, and
  a new attempt always resumes from the server's checkpoint. Milestone checkpoints
  (``checkpoints/step-<N>.pt``) go up as they are written, each before any checkpoint of
  a later step, so the server holds every milestone up to its checkpoint. So whatever attempt runs
  next, the points before its starting step are stored, and the points after it are
  produced again.
* A heartbeat thread keeps the lease; its reply carries the cancel flag. A worker that
  lost its lease (the service requeued the job) stops without writing anything more.
"""

from __future__ import annotations

import contextlib
import dataclasses
import fcntl
import hashlib
import json
import logging
import math
import os
import re
import shutil
import signal
import socket
import tempfile
import threading
import time
from collections import deque
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from functools import partial
from pathlib import Path
from types import FrameType
from typing import TYPE_CHECKING, Any, Final, TypeVar

import httpx
from pydantic import ValidationError

from worker.jsonsafe import finite
from worker.live import LiveRecorder, LiveReplay
from worker.protocol import (
    LEASE_LOST,
    MAX_PACK,
    ArtifactPublic,
    ClaimedJob,
    ClaimedPack,
    ClaimPackRequest,
    ClaimRequest,
    ErrorBody,
    EvaluationResult,
    Finish,
    HeartbeatReply,
    JobKind,
    Outcome,
    TokenFileError,
    VideoProgress,
    read_token_file,
    safe_name,
    video_artifact_names,
)
from worker.protocol import Heartbeat as HeartbeatBody
from worker.replay import evaluation_name

if TYPE_CHECKING:
    from worker.config import TrainConfig

log = logging.getLogger("hddrl.worker")
_T = TypeVar("_T")

CHECKPOINT: Final = "checkpoints/latest.pt"
RUN_FILES: Final = ("config.json", "run.json", CHECKPOINT)
"""What another machine needs of a run directory to resume, transfer or evaluate it."""
MAX_POINTS_PER_BATCH: Final = 20_000
MAX_RECORDS_PER_BATCH: Final = 5_000
RETRY_STATUS: Final = frozenset({429, 500, 502, 503, 504, 507})
"""Answers that mean "not now": the service is busy, restarting, or out of disk."""
DOWNLOAD_TRIES: Final = 5
"""Downloads whose checksum does not match (replaced meanwhile) before the job is retried."""


class WorkerError(Exception):
    """The worker cannot go on with this job."""


class LeaseLostError(WorkerError):
    """The service gave this job to another attempt (or ended it)."""


class RefusedError(WorkerError):
    """The service refused a request (4xx): sending it again would not help."""


class TransientError(WorkerError):
    """Something that may work on another attempt (e.g. an artifact replaced mid-download)."""


class StoppedError(WorkerError):
    """The worker is shutting down."""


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


# ---------------------------------------------------------------------------- HTTP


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


def metric_name(key: str) -> str:
    """A metric key as the service accepts it (letters, digits and _ . / : < > [ ] -)."""
    return re.sub(r"[^A-Za-z0-9_./:<>\[\]-]", "_", str(key))[:200] or "_"


def sha256_file(path: Path) -> str:
    h = hashlib.sha256()
    with path.open("rb") as fh:
        for block in iter(lambda: fh.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


# ---------------------------------------------------------------------------- one job


@dataclass
class Job:
    """A claimed job and the flags that end it."""

    claim: ClaimedJob
    stopping: Callable[[], bool]
    """True once the worker shuts down."""
    cancelled: threading.Event = field(default_factory=threading.Event)
    lost: threading.Event = field(default_factory=threading.Event)
    steps: int = 0

    @property
    def id(self) -> int:
        return self.claim.job_id

    @property
    def lease(self) -> str:
        return self.claim.lease

    @property
    def run_id(self) -> int:
        return self.claim.run.id

    def should_stop(self) -> bool:
        return self.stopping() or self.cancelled.is_set() or self.lost.is_set()


class Heartbeat(threading.Thread):
    """Keeps the lease. A beat that fails is sent again until its interval is over, so a
    busy service (503) or a lost reply costs no beat; the timeout allows several."""

    def __init__(self, opts: WorkerOptions, job: Job) -> None:
        super().__init__(name=f"heartbeat-{job.id}", daemon=True)
        self.job = job
        self.done = threading.Event()
        self.interval = job.claim.heartbeat_interval_s
        self.api = Api(dataclasses.replace(opts, timeout_s=max(0.5, self.interval),
                                           retry_max_s=max(0.1, self.interval / 4)),
                       gone=lambda: self.done.is_set() or self.job.lost.is_set())

    def run(self) -> None:
        try:
            while not self.done.wait(self.interval):
                self.beat()
        finally:
            self.api.close()

    def beat(self) -> None:
        body = HeartbeatBody(lease=self.job.lease, steps=self.job.steps)
        try:
            resp = self.api.request(
                "POST", f"/api/worker/jobs/{self.job.id}/heartbeat",
                deadline=time.monotonic() + self.interval, json=body.model_dump(mode="json"),
            )
        except LeaseLostError as exc:
            log.warning("job %d: %s", self.job.id, exc)
            self.job.lost.set()
        except (StoppedError, WorkerError) as exc:
            log.info("job %d: heartbeat not delivered (%s); training goes on", self.job.id, exc)
        else:
            if HeartbeatReply.model_validate(resp.json()).cancel:
                self.job.cancelled.set()


@dataclass(frozen=True)
class _Snapshot:
    path: Path
    step: int


class ServiceSink:
    """The engine's MetricsSink: queues metrics and checkpoints for a sender thread.

    ``log`` never blocks on the network. The engine saves its checkpoint (and a milestone,
    when one is due) before it logs an iteration, so at ``log(step)`` the checkpoint on
    disk is the one of ``step``; a hard link freezes it for upload once the metrics up to
    ``step`` are acknowledged. Milestones are written once and never change: they are
    uploaded from where they lie, with their step.
    """

    def __init__(self, opts: WorkerOptions, job: Job, out_dir: Path,
                 live: LiveRecorder | None = None) -> None:
        self.opts = opts
        self.job = job
        self.out_dir = out_dir
        self.snap_dir = out_dir / ".upload"
        shutil.rmtree(self.snap_dir, ignore_errors=True)
        self.snap_dir.mkdir(parents=True)
        self.queue: deque[dict[str, Any]] = deque()
        self.delivered_step = -1
        self.pending: _Snapshot | None = None
        self.milestones: deque[_Snapshot] = deque()
        """Milestones written by this attempt, not yet uploaded (oldest first)."""
        self.uploading: _Snapshot | None = None
        self.frozen = 0
        self.uploaded_step = -1
        self.last_snapshot = 0.0
        self.lock = threading.Condition()
        self.closing = False
        self.api = Api(opts, gone=self._give_up)
        self.deadline: float | None = None
        self.error: BaseException | None = None
        self.live = live
        self.live_pending: LiveReplay | None = None
        self.thread = threading.Thread(target=self._send_loop, name=f"sender-{job.id}",
                                       daemon=True)
        self.thread.start()

    # -- the engine's side ---------------------------------------------------------------
    def log(self, step: int, metrics: Mapping[str, float], wall_time: float) -> None:
        values = {metric_name(k): float(v) for k, v in metrics.items()
                  if isinstance(v, int | float) and math.isfinite(v)}
        from worker.rundir import milestone_name  # the engine is loaded by now

        milestone = self.out_dir / milestone_name(step)
        now = time.monotonic()
        snap = None
        if now - self.last_snapshot >= self.opts.checkpoint_interval_s:
            snap = self._freeze(step)
            self.last_snapshot = now
        with self.lock:
            self.queue.append({"step": int(step), "wall_time": float(wall_time),
                               "values": values})
            if milestone.exists():
                self.milestones.append(_Snapshot(milestone, int(step)))
            if snap is not None:
                self._replace_pending(snap)
            self.job.steps = max(self.job.steps, int(step))
            self.lock.notify_all()
        iteration = int(metrics.get("iteration", 0))
        if self.live is not None and self.live.due(iteration) and not self.job.should_stop():
            self._record_live(iteration, int(step))

    def _record_live(self, iteration: int, step: int) -> None:
        assert self.live is not None
        try:
            replay = self.live.record(iteration, step)
        except Exception as exc:  # a failed rollout must not stop training
            log.warning("job %d: live rollout at iteration %d failed: %s", self.job.id,
                        iteration, exc)
            return
        with self.lock:
            old, self.live_pending = self.live_pending, replay
            self.lock.notify_all()
        if old is not None:  # never taken by the sender: only the newest matters
            LiveRecorder.discard(old)

    def close(self) -> None:
        """Called by the engine when training ends; delivery goes on until ``drain``."""

    def drain(self, final_step: int | None, timeout: float | None) -> None:
        """Deliver everything, then the checkpoint of ``final_step``; raise if that failed."""
        with self.lock:
            newest = max(self.uploaded_step, self.pending.step if self.pending else -1)
        snap = None
        if final_step is not None and final_step > newest:
            snap = self._freeze(final_step)
        with self.lock:
            self._replace_pending(snap)
            self.closing = True
            self.deadline = None if timeout is None else time.monotonic() + timeout
            self.lock.notify_all()
        self.thread.join()
        self.api.close()
        if self.error is not None:
            raise self.error

    # -- the sender thread ---------------------------------------------------------------
    def _give_up(self) -> bool:
        if self.job.lost.is_set():
            return True
        return self.deadline is not None and time.monotonic() > self.deadline

    def _send_loop(self) -> None:
        try:
            while True:
                with self.lock:
                    while (not self.queue and self.pending is None and self.live_pending is None
                           and not self.milestones and not self.closing):
                        self.lock.wait(1.0)
                    if (self.closing and not self.queue and self.pending is None
                            and self.live_pending is None and not self.milestones):
                        return
                self._send_metrics()
                self._send_milestones()
                self._send_checkpoint()
                self._send_live()
        except BaseException as exc:  # handed to the training thread by drain()
            if isinstance(exc, LeaseLostError):
                self.job.lost.set()
            self.error = exc
        finally:
            shutil.rmtree(self.snap_dir, ignore_errors=True)

    def _send_metrics(self) -> None:
        with self.lock:
            batch: list[dict[str, Any]] = []
            n = 0
            for rec in self.queue:
                if batch and (n + len(rec["values"]) > MAX_POINTS_PER_BATCH
                              or len(batch) >= MAX_RECORDS_PER_BATCH):
                    break
                batch.append(rec)
                n += len(rec["values"])
        if not batch:
            return
        self.api.request("POST", f"/api/worker/jobs/{self.job.id}/metrics",
                         json={"lease": self.job.lease, "records": batch})
        with self.lock:
            for _ in batch:
                self.queue.popleft()
            self.delivered_step = max(self.delivered_step, max(r["step"] for r in batch))

    def _send_milestones(self) -> None:
        while True:
            with self.lock:
                if not self.milestones:
                    return
                ms = self.milestones[0]
                # Like checkpoints: never ahead of the metrics the service acknowledged.
                if ms.step > self.delivered_step and self.queue:
                    return
            from worker.rundir import milestone_name

            upload(self.api, self.job, ms.path, milestone_name(ms.step), "checkpoint", ms.step)
            with self.lock:
                self.milestones.popleft()

    def _send_checkpoint(self) -> None:
        with self.lock:
            snap = self.pending
            # Never a checkpoint ahead of the metrics the service has acknowledged, nor of
            # a milestone not yet uploaded.
            if snap is None or (snap.step > self.delivered_step and self.queue) or (
                    self.milestones and self.milestones[0].step <= snap.step):
                return
            self.uploading = snap
        try:
            upload(self.api, self.job, snap.path, CHECKPOINT, "checkpoint", snap.step)
        finally:
            with self.lock:
                self.uploading = None
        with self.lock:
            self.uploaded_step = max(self.uploaded_step, snap.step)
            if self.pending is snap:
                self.pending = None
            else:
                snap.path.unlink(missing_ok=True)

    def _send_live(self) -> None:
        with self.lock:
            replay, self.live_pending = self.live_pending, None
        if replay is None:
            return
        try:
            upload(self.api, self.job, replay.path, replay.name, "replay", replay.step)
        except LeaseLostError:
            raise
        except WorkerError as exc:  # a live episode is a preview: losing one is fine
            log.warning("job %d: live episode not delivered (%s)", self.job.id, exc)
        finally:
            LiveRecorder.discard(replay)

    def _freeze(self, step: int) -> _Snapshot | None:
        src = self.out_dir / CHECKPOINT
        if not src.exists():
            return None
        # A new name each time: the sender may be reading an older snapshot right now.
        self.frozen += 1
        dst = self.snap_dir / f"latest-{step}-{self.frozen}.pt"
        try:
            os.link(src, dst)
        except OSError:  # a file system without hard links
            shutil.copy2(src, dst)
        return _Snapshot(dst, step)

    def _replace_pending(self, snap: _Snapshot | None) -> None:
        if snap is None:
            return
        old, self.pending = self.pending, snap
        if old is not None and old.path != snap.path and old is not self.uploading:
            old.path.unlink(missing_ok=True)


def upload(api: Api, job: Job, path: Path, name: str, kind: str, step: int | None) -> None:
    params: dict[str, Any] = {"kind": kind}
    if step is not None:
        params["step"] = step
    api.request("PUT", f"/api/worker/jobs/{job.id}/artifacts/{name}", params=params,
                content=path.read_bytes(),
                headers={"X-Lease": job.lease, "Content-Type": "application/octet-stream"})


# ---------------------------------------------------------------------------- the loop


class WorkDir:
    """This worker's own directory under ``work_dir``: ``worker-<k>``, the first one no
    other live worker holds (an exclusive lock on its ``.lock`` for the worker's life).

    Local workers of one ``hddrl up`` share ``HDDRL_WORK_DIR``; without this, two of them
    fetching the same source run, or a requeued job and its old attempt, would write the
    same files. A restarted worker takes a free slot again and finds its caches there.
    """

    def __init__(self, root: Path) -> None:
        root.mkdir(parents=True, exist_ok=True)
        for k in range(10_000):
            path = root / f"worker-{k}"
            path.mkdir(exist_ok=True)
            fh = (path / ".lock").open("a")
            try:
                fcntl.flock(fh, fcntl.LOCK_EX | fcntl.LOCK_NB)
            except OSError:
                fh.close()
                continue
            self.path, self._lock = path, fh
            return
        raise WorkerError(f"no free worker directory under {root}")

    def close(self) -> None:
        with contextlib.suppress(OSError):
            fcntl.flock(self._lock, fcntl.LOCK_UN)
        self._lock.close()


class Worker:
    def __init__(self, opts: WorkerOptions) -> None:
        self.opts = opts
        self.shutdown = threading.Event()
        self.api = Api(opts, gone=self.stopping)
        self._dir: WorkDir | None = None

    @property
    def work_dir(self) -> Path:
        if self._dir is None:
            self._dir = WorkDir(self.opts.work_dir)
        return self._dir.path

    def stopping(self) -> bool:
        if self.opts.parent_pid is not None and os.getppid() != self.opts.parent_pid:
            self.shutdown.set()
        return self.shutdown.is_set()

    def run(self, max_jobs: int | None) -> int:
        done = 0
        try:
            log.info("worker %s: working in %s", self.opts.name, self.work_dir)
            while not self.stopping() and (max_jobs is None or done < max_jobs):
                try:
                    claimed = self._claim(max_jobs - done if max_jobs is not None else None)
                except StoppedError:
                    break
                if not claimed:
                    self.shutdown.wait(self.opts.poll_s)
                    continue
                jobs = [Job(c, self.stopping) for c in claimed]
                if len(jobs) == 1:
                    self.run_job(jobs[0])
                else:
                    self.run_pack(jobs)
                done += len(jobs)
        finally:
            self.api.close()
            if self._dir is not None:
                self._dir.close()
                self._dir = None
        return 0

    def _claim(self, room: int | None) -> list[ClaimedJob]:
        """The next job, or (``HDDRL_PACK_SIZE`` > 1) a pack of train jobs."""
        size = self.opts.pack_size if room is None else min(self.opts.pack_size, room)
        if size <= 1:
            resp = self.api.request("POST", "/api/worker/claim", json=ClaimRequest(
                worker=self.opts.name).model_dump(mode="json"))
            return [] if resp.status_code == 204 else [ClaimedJob.model_validate(resp.json())]
        resp = self.api.request("POST", "/api/worker/claim-pack", json=ClaimPackRequest(
            worker=self.opts.name, max_jobs=size).model_dump(mode="json"))
        return [] if resp.status_code == 204 else ClaimedPack.model_validate(resp.json()).jobs

    def run_job(self, job: Job) -> None:
        log.info("job %d: %s of run %d (attempt %d)", job.id, job.claim.kind.value, job.run_id,
                 job.claim.attempt)
        beat = Heartbeat(self.opts, job)
        beat.start()
        try:
            run = {JobKind.TRAIN: self._train, JobKind.VIDEO: self._video}.get(
                job.claim.kind, self._evaluate)
            self._guard(job, partial(run, job))
        finally:
            beat.done.set()
            beat.join(5)

    # -- training --------------------------------------------------------------------------
    def _prepare(self, job: Job) -> tuple[TrainConfig, Path] | None:
        """The job's config and run directory, synced with the service; None (after
        finishing it as failed) if the job cannot start."""
        from worker.config import TrainConfig

        out_dir = self.work_dir / f"run-{job.run_id}"
        config = dict(job.claim.run.config)
        try:
            self._sync_run_dir(job, out_dir)
            source = job.claim.run.llc_from
            if source is not None:
                config["llc_from"] = str(self._fetch_run(int(source)))
            if self.opts.cpus is not None:
                config.update(thread_limits(config, self.opts.cpus))
            return TrainConfig.from_dict(config), out_dir
        except (LeaseLostError, StoppedError, TransientError):
            raise
        except Exception as exc:  # the job cannot start; say why instead of crashing
            self._finish(job, Outcome.FAILED, error=f"could not prepare the run: {exc}")
            return None

    def _sink(self, job: Job, cfg: TrainConfig, out_dir: Path) -> ServiceSink:
        live = (LiveRecorder(out_dir, self.opts.live_every, cfg.smoothness)
                if self.opts.live_every > 0 else None)
        return ServiceSink(self.opts, job, out_dir, live)

    def _train(self, job: Job) -> None:
        from worker.train import TrainingDiverged, train

        prepared = self._prepare(job)
        if prepared is None:
            return
        cfg, out_dir = prepared
        sink = self._sink(job, cfg, out_dir)
        outcome, error, steps = Outcome.SUCCEEDED, None, None
        try:
            result = train(cfg, out_dir, sink=sink, should_stop=job.should_stop)
            steps = result.steps
            if result.status != "finished":
                outcome = Outcome.CANCELLED if job.cancelled.is_set() else Outcome.RELEASED
        except TrainingDiverged as exc:
            outcome, error = Outcome.FAILED, f"training diverged: {exc}"
        except Exception as exc:
            outcome, error = Outcome.FAILED, f"{type(exc).__name__}: {exc}"
        self._conclude(job, out_dir, sink, outcome, error, steps)

    def _conclude(self, job: Job, out_dir: Path, sink: ServiceSink, outcome: Outcome,
                  error: str | None, steps: int | None) -> None:
        """Deliver what training left (metrics, then the checkpoint, then the run files)
        and finish the job."""
        if job.lost.is_set():
            raise LeaseLostError("lease lost while training")
        stopping = outcome == Outcome.RELEASED
        final = _checkpoint_step(out_dir) if (out_dir / CHECKPOINT).exists() else None
        # Metrics first, then the checkpoint they lead up to (the last good one on failure).
        sink.drain(final, timeout=self.opts.drain_on_stop_s if stopping else None)
        deadline = time.monotonic() + self.opts.drain_on_stop_s if stopping else None
        for name in ("config.json", "run.json", "metrics.jsonl"):
            path = out_dir / name
            if path.exists():
                self._upload(job, path, name, "file", None, deadline)
        self._finish(job, outcome, error=error, steps=steps, deadline=deadline)
        log.info("job %d: %s%s", job.id, outcome.value, f" ({error})" if error else "")

    def run_pack(self, jobs: list[Job]) -> None:
        """Train jobs whose runs differ only in their seeds together (``train_pack``); each
        keeps its own lease, heartbeat, cancel, checkpoint and finish."""
        log.info("pack of %d: jobs %s (runs %s)", len(jobs), [j.id for j in jobs],
                 [j.run_id for j in jobs])
        beats = [Heartbeat(self.opts, j) for j in jobs]
        for b in beats:
            b.start()
        try:
            from worker.train import train_pack  # seconds to import: the leases beat meanwhile

            members: list[tuple[Job, TrainConfig, Path]] = []
            for job in jobs:
                prepared = self._guard(job, partial(self._prepare, job))
                if prepared is not None:
                    members.append((job, *prepared))
            if not members:
                return
            sinks = [self._sink(j, c, d) for j, c, d in members]
            try:
                results = train_pack([c for _, c, _ in members], [d for _, _, d in members],
                                     sinks=list(sinks),
                                     should_stop=[j.should_stop for j, _, _ in members])
                ends: list[tuple[Outcome, str | None, int | None]] = [
                    (Outcome.SUCCEEDED, None, r.steps) if r.status == "finished"
                        else (Outcome.FAILED, f"training failed: {r.error}", r.steps)
                        if r.status == "failed"
                        else (Outcome.CANCELLED if j.cancelled.is_set() else Outcome.RELEASED,
                              None, r.steps)
                        for (j, _, _), r in zip(members, results, strict=True)]
            except Exception as exc:  # the pack as a whole could not train
                log.exception("pack of %d failed", len(members))
                ends = [(Outcome.FAILED, f"{type(exc).__name__}: {exc}", None)] * len(members)
            for (job, _, out_dir), sink, (outcome, error, steps) in zip(members, sinks, ends,
                                                                         strict=True):
                self._guard(job, partial(self._conclude, job, out_dir, sink, outcome, error,
                                         steps))
        finally:
            for b in beats:
                b.done.set()
            for b in beats:
                b.join(5)

    def _guard(self, job: Job, fn: Callable[[], _T]) -> _T | None:
        """``fn`` for one job (alone or of a pack), its failure ending that job only."""
        try:
            return fn()
        except LeaseLostError as exc:
            log.warning("job %d: lease lost (%s); dropping it", job.id, exc)
        except StoppedError as exc:
            log.warning("job %d: %s; handing it back", job.id, exc)
            self._finish_quietly(job, Outcome.RELEASED, None)
        except RefusedError as exc:
            # The service will not take what this job produces: trying again cannot help.
            log.error("job %d: %s", job.id, exc)
            self._finish_quietly(job, Outcome.FAILED, f"the service refused a report: {exc}")
        except Exception as exc:  # a fault of this worker, not of the job: let it retry
            log.exception("job %d: worker error", job.id)
            self._finish_quietly(job, Outcome.RETRY, f"worker {self.opts.name}: "
                                                     f"{type(exc).__name__}: {exc}")
        return None

    def _sync_run_dir(self, job: Job, out_dir: Path) -> None:
        """Make the local run directory start where the service's checkpoint is."""
        ckpt = job.claim.checkpoint
        local = out_dir / CHECKPOINT
        if ckpt is None:
            # No checkpoint on the server: start from scratch, whatever is here.
            for name in (CHECKPOINT, "run.json", "metrics.jsonl"):
                (out_dir / name).unlink(missing_ok=True)
            return
        if local.exists() and sha256_file(local) == ckpt.sha256:
            return
        # The engine drops local metric lines past the checkpoint it resumes from.
        self.api.download(ckpt, local)

    def _fetch_run(self, run_id: int, step: int | None = None) -> Path:
        """A finished run's files (a transfer source or the run to evaluate), cached; with
        ``step``, also its milestone of that step if the service has one (else the latest
        checkpoint is the one of that step: a run from before milestones)."""
        dest = self.work_dir / "sources" / f"run-{run_id}"
        resp = self.api.request("GET", f"/api/runs/{run_id}/artifacts")
        by_name = {a.name: a for a in map(ArtifactPublic.model_validate, resp.json())}
        names: list[str] = list(RUN_FILES)
        if step is not None:
            from worker.rundir import milestone_name

            if milestone_name(step) in by_name:
                names.append(milestone_name(step))
        for name in names:
            art = by_name.get(name)
            if art is None:
                raise WorkerError(f"run {run_id} has no {name} on the service")
            path = dest / name
            if not path.exists() or sha256_file(path) != art.sha256:
                self.api.download(art, path)
        return dest

    def _fetch_checkpoint(self, job: Job, ckpt: ArtifactPublic) -> tuple[Path, Path]:
        """The run directory and the one checkpoint file an evaluation at a step takes:
        exactly the artifact its claim names (a milestone, stored while the run may still
        train), with the run's config. A running run has not uploaded its ``config.json``
        yet: the run's config as the service stores it stands in."""
        from worker.config import TrainConfig
        from worker.rundir import write_config

        dest = self.work_dir / "sources" / f"run-{job.run_id}"
        resp = self.api.request("GET", f"/api/runs/{job.run_id}/artifacts")
        by_name = {a.name: a for a in map(ArtifactPublic.model_validate, resp.json())}
        for name in ("config.json", "run.json"):
            art = by_name.get(name)
            path = dest / name
            if art is None:
                if name == "config.json":
                    dest.mkdir(parents=True, exist_ok=True)
                    write_config(dest, TrainConfig.from_dict(dict(job.claim.run.config))
                                 .resolve())
                else:
                    path.unlink(missing_ok=True)  # not a stale one of an earlier fetch
            elif not path.exists() or sha256_file(path) != art.sha256:
                self.api.download(art, path)
        path = dest / ckpt.name
        if not path.exists() or sha256_file(path) != ckpt.sha256:
            self.api.download(ckpt, path)
        return dest, path

    # -- evaluation --------------------------------------------------------------------------
    def _evaluate(self, job: Job) -> None:
        from worker.config import EvalConfig
        from worker.evaluate import evaluate

        ev_id = int(job.claim.evaluation_id or 0)
        try:
            raw = dict(job.claim.evaluation_config or {})
            cfg = EvalConfig.from_record(raw)
            checkpoint: Path | None = None
            if cfg.step is not None and job.claim.checkpoint is not None:
                run_dir, checkpoint = self._fetch_checkpoint(job, job.claim.checkpoint)
            else:
                run_dir = self._fetch_run(job.run_id, cfg.step)
            replay_dir = self.work_dir / "evaluations" / f"evaluation-{ev_id}"
            shutil.rmtree(replay_dir, ignore_errors=True)
            result = evaluate(run_dir, cfg, replay_dir=replay_dir, checkpoint=checkpoint)
            # Local paths mean nothing to the service; replays are artifacts of the run.
            payload = EvaluationResult.model_validate(finite(
                {k: v for k, v in result.items() if k not in {"run_dir", "replay_dir"}}))
        except (LeaseLostError, StoppedError, TransientError):
            raise
        except Exception as exc:
            self._finish(job, Outcome.FAILED, error=f"{type(exc).__name__}: {exc}")
            return
        if replay_dir.is_dir():
            for path in sorted(replay_dir.rglob("*.npz")):
                rel = path.relative_to(replay_dir).as_posix()
                self._upload(job, path, evaluation_name(ev_id, rel), "replay", None, None)
        self._finish(job, Outcome.SUCCEEDED, result=payload)
        shutil.rmtree(replay_dir, ignore_errors=True)
        log.info("job %d: evaluation %d stored (%s, %s physics steps)", job.id, ev_id,
                 result.get("checkpoint"), result.get("steps"))

    # -- videos ------------------------------------------------------------------------------
    def _video(self, job: Job) -> None:
        """Render the job's replays (``worker.video``, in a child process with offscreen
        GL), reporting frames as they are done; upload the MP4 and the GIF preview."""
        from worker.video import (
            RendererUnavailableError,
            RenderRequest,
            VideoError,
            render_in_subprocess,
        )

        task = job.claim.video
        if task is None or not task.replays:
            self._finish(job, Outcome.FAILED, error="a video job without replays to draw")
            return
        root = self.work_dir / "videos"
        paths = []
        for art in task.replays:
            path = root / "replays" / f"{art.sha256}.npz"  # content-addressed: a cache
            if not path.exists() or sha256_file(path) != art.sha256:
                self.api.download(art, path)
            paths.append(str(path))
        out_dir = root / f"video-{task.video_id}"
        shutil.rmtree(out_dir, ignore_errors=True)
        reporter = _VideoProgress(self.api, job)
        try:
            files = render_in_subprocess(
                RenderRequest(replays=paths, out_dir=str(out_dir), config=task.config,
                              colors=task.colors,
                              names=[f"replay {a.id}" for a in task.replays]),
                progress=reporter, should_stop=job.should_stop)
        except RendererUnavailableError as exc:
            self._finish(job, Outcome.FAILED, error=f"worker {self.opts.name}: {exc}")
            return
        except VideoError as exc:
            if job.lost.is_set():
                raise LeaseLostError("lease lost while rendering") from None
            if job.should_stop():
                outcome = Outcome.CANCELLED if job.cancelled.is_set() else Outcome.RELEASED
                self._finish(job, outcome)
                return
            self._finish(job, Outcome.FAILED, error=str(exc))
            return
        reporter(files.frames, files.frames, force=True)
        mp4_name, gif_name = video_artifact_names(task.video_id)
        self._upload(job, files.mp4, mp4_name, "video", None, None)
        self._upload(job, files.gif, gif_name, "video", None, None)
        self._finish(job, Outcome.SUCCEEDED)
        shutil.rmtree(out_dir, ignore_errors=True)
        log.info("job %d: video %d stored (%d frames, %.1f s)", job.id, task.video_id,
                 files.frames, files.seconds)

    # -- reports -----------------------------------------------------------------------------
    def _upload(self, job: Job, path: Path, name: str, kind: str, step: int | None,
                deadline: float | None) -> None:
        api = Api(self.opts, gone=lambda: job.lost.is_set() or (
            deadline is not None and time.monotonic() > deadline))
        try:
            upload(api, job, path, name, kind, step)
        finally:
            api.close()

    def _finish_quietly(self, job: Job, outcome: Outcome, error: str | None) -> None:
        """A last report that may fail (the service is gone): it will requeue the job."""
        try:
            self._finish(job, outcome, error=error, deadline=time.monotonic() + 5)
        except WorkerError as exc:
            log.warning("job %d: could not report %s (%s)", job.id, outcome.value, exc)

    def _finish(self, job: Job, outcome: Outcome, *, error: str | None = None,
                steps: int | None = None, result: EvaluationResult | None = None,
                deadline: float | None = None) -> None:
        body = Finish(lease=job.lease, outcome=outcome,
                      error=error[:20_000] if error is not None else None, steps=steps,
                      result=result)
        api = Api(self.opts, gone=lambda: job.lost.is_set() or (
            deadline is not None and time.monotonic() > deadline))
        try:
            api.request("POST", f"/api/worker/jobs/{job.id}/finish",
                        json=body.model_dump(mode="json", by_alias=True))
        finally:
            api.close()


class _VideoProgress:
    """Sends a video job's rendered frames to the service, at most once a second; a report
    that fails is dropped (the next one says more)."""

    def __init__(self, api: Api, job: Job, every_s: float = 1.0) -> None:
        self.api, self.job, self.every_s = api, job, every_s
        self.last = -math.inf

    def __call__(self, done: int, total: int, *, force: bool = False) -> None:
        now = time.monotonic()
        if not force and now - self.last < self.every_s:
            return
        self.last = now
        body = VideoProgress(lease=self.job.lease, frames_done=done, frames_total=total)
        try:
            self.api.request("POST", f"/api/worker/jobs/{self.job.id}/progress",
                             retry=False, json=body.model_dump(mode="json"))
        except LeaseLostError:
            self.job.lost.set()  # stops the render
        except (httpx.TransportError, WorkerError) as exc:
            log.info("job %d: progress not delivered (%s)", self.job.id, exc)


def thread_limits(config: Mapping[str, Any], cpus: int) -> dict[str, int]:
    """A run's torch threads and environment processes, bounded by the worker's CPUs.

    Both are resumable settings (``worker.train.RESUMABLE_FIELDS``): results do not depend
    on them, so a worker may change them.
    """
    from worker.train import resolve_env_workers

    env_workers = resolve_env_workers(config.get("env_workers"), int(config["n_envs"]))
    # Physics threads default to every CPU the process may use: on a shared machine
    # (several local workers, Ray actors) that is more than this worker's share.
    env_threads = config.get("env_threads")
    return {"torch_threads": min(int(config.get("torch_threads", 1)), cpus),
            "env_workers": min(env_workers, cpus),
            "env_threads": cpus if env_threads is None else min(int(env_threads), cpus)}


def _checkpoint_step(out_dir: Path) -> int | None:
    """The step of the checkpoint on disk, from run.json written beside it."""
    try:
        data = json.loads((out_dir / "run.json").read_text(encoding="utf-8"))
        return int(data["steps"])
    except (OSError, ValueError, KeyError, TypeError):
        return None


def run_worker(server: str, token_file: str, name: str | None = None,
               max_jobs: int | None = None) -> int:
    """Take jobs from ``server`` until SIGTERM / Ctrl-C (or ``max_jobs`` jobs); exit code."""
    if not logging.getLogger().handlers:
        logging.basicConfig(level=logging.INFO,
                            format="%(asctime)s %(levelname)s %(name)s: %(message)s")
        logging.getLogger("httpx").setLevel(logging.WARNING)
    try:
        opts = WorkerOptions.from_env(server, token_file, name)
    except WorkerError as exc:
        log.error("%s", exc)
        return 2
    opts.work_dir.mkdir(parents=True, exist_ok=True)
    worker = Worker(opts)

    def _stop(signum: int, _frame: FrameType | None) -> None:
        log.info("worker %s: %s received; finishing the current iteration",
                 opts.name, signal.Signals(signum).name)
        worker.shutdown.set()

    if threading.current_thread() is threading.main_thread():
        signal.signal(signal.SIGTERM, _stop)
        signal.signal(signal.SIGINT, _stop)
    log.info("worker %s: taking jobs from %s", opts.name, opts.server)
    return worker.run(max_jobs)
