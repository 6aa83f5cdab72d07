"""The worker: takes jobs from the experiment service over HTTP and runs them.

Only HTTP (httpx) connects a worker to the service, so the same worker runs beside the
service or on another machine. Nothing here imports the web stack. The loop claims a job
(or a pack of train jobs), keeps its lease with a heartbeat and hands it to the handler of
its kind (``worker.service.handlers``); what a handler may do is its
:class:`~worker.service.context.JobContext`.
"""

from __future__ import annotations

import logging
import os
import signal
import threading
from functools import partial
from pathlib import Path
from types import FrameType

from worker.service.client import Api
from worker.service.context import Job, JobContext
from worker.service.errors import StoppedError, WorkerError
from worker.service.handlers import HANDLERS, PACK_HANDLERS
from worker.service.options import WorkerOptions
from worker.service.protocol import (
    ClaimedJob,
    ClaimedPack,
    ClaimPackRequest,
    ClaimRequest,
)
from worker.service.reports import Heartbeat
from worker.service.workdir import WorkDir

log = logging.getLogger("hddrl.worker")


class Worker:
    """The claim loop of one worker."""

    def __init__(self, opts: WorkerOptions) -> None:
        self.opts = opts
        self.shutdown = threading.Event()
        self.api = Api(opts, gone=self.stopping)
        self._dir: WorkDir | None = None
        self.ctx = JobContext(opts, self.api, lambda: self.work_dir)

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
        handler = HANDLERS[job.claim.kind]
        beat = Heartbeat(self.opts, job)
        beat.start()
        try:
            self.ctx.guard(job, partial(handler, self.ctx, job))
        finally:
            beat.done.set()
            beat.join(5)

    def run_pack(self, jobs: list[Job]) -> None:
        """A claimed pack (jobs of one kind, runs that differ only in their seeds)."""
        PACK_HANDLERS[jobs[0].claim.kind](self.ctx, jobs)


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
