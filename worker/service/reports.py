"""What a worker reports while a job runs: the heartbeat that keeps its lease, the metric,
checkpoint and live-episode sender (the engine's sink), and video progress.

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

import dataclasses
import logging
import math
import os
import re
import shutil
import threading
import time
from collections import deque
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any, Final

import httpx

from worker.run.rundir import CHECKPOINT_NAME, milestone_name
from worker.service.client import Api, upload
from worker.service.context import Job
from worker.service.errors import LeaseLostError, StoppedError, WorkerError
from worker.service.live import LiveRecorder, LiveReplay
from worker.service.options import WorkerOptions
from worker.service.protocol import Heartbeat as HeartbeatBody
from worker.service.protocol import (
    HeartbeatReply,
    VideoProgress,
)
from worker.service.system import SystemSampler

if TYPE_CHECKING:
    pass

log = logging.getLogger("hddrl.worker")
MAX_POINTS_PER_BATCH: Final = 20_000
MAX_RECORDS_PER_BATCH: Final = 5_000


def metric_name(key: str) -> str:
    """A metric key as the service accepts it (letters, digits and _ . / : < > [ ] -)."""
    return re.sub(r"[^A-Za-z0-9_./:<>\[\]-]", "_", str(key))[:200] or "_"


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
        self.system = SystemSampler()
        self.thread = threading.Thread(target=self._send_loop, name=f"sender-{job.id}",
                                       daemon=True)
        self.thread.start()

    # -- the engine's side ---------------------------------------------------------------
    def log(self, step: int, metrics: Mapping[str, float], wall_time: float) -> None:
        values = {metric_name(k): float(v) for k, v in metrics.items()
                  if isinstance(v, int | float) and math.isfinite(v)}
        values.update(self.system.sample(step))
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
            upload(self.api, self.job.id, self.job.lease, ms.path, milestone_name(ms.step),
                   "checkpoint", ms.step)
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
            upload(self.api, self.job.id, self.job.lease, snap.path, CHECKPOINT_NAME, "checkpoint",
                   snap.step)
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
            upload(self.api, self.job.id, self.job.lease, replay.path, replay.name, "replay",
                   replay.step)
        except LeaseLostError:
            raise
        except WorkerError as exc:  # a live episode is a preview: losing one is fine
            log.warning("job %d: live episode not delivered (%s)", self.job.id, exc)
        finally:
            LiveRecorder.discard(replay)

    def _freeze(self, step: int) -> _Snapshot | None:
        src = self.out_dir / CHECKPOINT_NAME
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


class VideoProgressReporter:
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
