"""What a job handler may do (:class:`JobContext`): talk to the service, use this worker's
directory, fetch a run's files, upload artifacts and finish a job. A handler
(``worker.service.handlers``) gets one context and the :class:`Job` it runs, like a task of
procrastinate gets its ``JobContext``; it never sees the claim loop.
"""

from __future__ import annotations

import logging
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import TypeVar

from worker.run.bundle import sha256_file
from worker.run.rundir import (
    CHECKPOINT_NAME,
    CONFIG_FILE,
    METRICS_FILE,
    RUN_FILE,
    RUN_FILES,
    milestone_name,
)
from worker.service.client import Api, upload
from worker.service.errors import LeaseLostError, RefusedError, StoppedError, WorkerError
from worker.service.options import WorkerOptions
from worker.service.protocol import (
    ArtifactPublic,
    ClaimedJob,
    EvaluationResult,
    Finish,
    Outcome,
)

log = logging.getLogger("hddrl.worker")
_T = TypeVar("_T")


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


class JobContext:
    """The worker's side of a job: its options, its connection to the service and its
    directory (``work_dir``, taken on first use)."""

    def __init__(self, opts: WorkerOptions, api: Api, work_dir: Callable[[], Path]) -> None:
        self.opts = opts
        self.api = api
        self._work_dir = work_dir

    @property
    def work_dir(self) -> Path:
        return self._work_dir()

    def guard(self, job: Job, fn: Callable[[], _T]) -> _T | None:
        """``fn`` for one job (alone or of a pack), its failure ending that job only."""
        try:
            return fn()
        except LeaseLostError as exc:
            log.warning("job %d: lease lost (%s); dropping it", job.id, exc)
        except StoppedError as exc:
            log.warning("job %d: %s; handing it back", job.id, exc)
            self.finish_quietly(job, Outcome.RELEASED, None)
        except RefusedError as exc:
            # The service will not take what this job produces: trying again cannot help.
            log.error("job %d: %s", job.id, exc)
            self.finish_quietly(job, Outcome.FAILED, f"the service refused a report: {exc}")
        except Exception as exc:  # a fault of this worker, not of the job: let it retry
            log.exception("job %d: worker error", job.id)
            self.finish_quietly(job, Outcome.RETRY, f"worker {self.opts.name}: "
                                                    f"{type(exc).__name__}: {exc}")
        return None

    # -- run directories ---------------------------------------------------------------
    def sync_run_dir(self, job: Job, out_dir: Path) -> None:
        """Make the local run directory start where the service's checkpoint is."""
        ckpt = job.claim.checkpoint
        local = out_dir / CHECKPOINT_NAME
        if ckpt is None:
            # No checkpoint on the server: start from scratch, whatever is here.
            for name in (CHECKPOINT_NAME, RUN_FILE, METRICS_FILE):
                (out_dir / name).unlink(missing_ok=True)
            return
        if local.exists() and sha256_file(local) == ckpt.sha256:
            return
        # The engine drops local metric lines past the checkpoint it resumes from.
        self.api.download(ckpt, local)

    def fetch_run(self, run_id: int, step: int | None = None) -> Path:
        """A finished run's files (a transfer source or the run to evaluate), cached; with
        ``step``, also its milestone of that step if the service has one (else the latest
        checkpoint is the one of that step: a run from before milestones)."""
        dest = self.work_dir / "sources" / f"run-{run_id}"
        by_name = self._artifacts(run_id)
        names: list[str] = list(RUN_FILES)
        if step is not None and milestone_name(step) in by_name:
            names.append(milestone_name(step))
        for name in names:
            art = by_name.get(name)
            if art is None:
                raise WorkerError(f"run {run_id} has no {name} on the service")
            self.fetch(art, dest / name)
        return dest

    def fetch_checkpoint(self, job: Job, ckpt: ArtifactPublic) -> tuple[Path, Path]:
        """The run directory and the one checkpoint file an evaluation at a step takes:
        exactly the artifact its claim names (a milestone, stored while the run may still
        train), with the run's config. A running run has not uploaded its ``config.json``
        yet: the run's config as the service stores it stands in."""
        from worker.config.train import TrainConfig
        from worker.run.rundir import write_config

        dest = self.work_dir / "sources" / f"run-{job.run_id}"
        by_name = self._artifacts(job.run_id)
        for name in (CONFIG_FILE, RUN_FILE):
            art = by_name.get(name)
            path = dest / name
            if art is None:
                if name == CONFIG_FILE:
                    dest.mkdir(parents=True, exist_ok=True)
                    write_config(dest, TrainConfig.from_dict(dict(job.claim.run.config))
                                 .resolve())
                else:
                    path.unlink(missing_ok=True)  # not a stale one of an earlier fetch
            else:
                self.fetch(art, path)
        path = dest / ckpt.name
        self.fetch(ckpt, path)
        return dest, path

    def fetch(self, art: ArtifactPublic, path: Path) -> None:
        """``art`` at ``path``, downloaded unless a file with its checksum is there."""
        if not path.exists() or sha256_file(path) != art.sha256:
            self.api.download(art, path)

    def _artifacts(self, run_id: int) -> dict[str, ArtifactPublic]:
        resp = self.api.request("GET", f"/api/runs/{run_id}/artifacts")
        return {a.name: a for a in map(ArtifactPublic.model_validate, resp.json())}

    # -- reports -----------------------------------------------------------------------
    def upload(self, job: Job, path: Path, name: str, kind: str, step: int | None,
               deadline: float | None) -> None:
        api = Api(self.opts, gone=lambda: job.lost.is_set() or (
            deadline is not None and time.monotonic() > deadline))
        try:
            upload(api, job.id, job.lease, path, name, kind, step)
        finally:
            api.close()

    def finish_quietly(self, job: Job, outcome: Outcome, error: str | None) -> None:
        """A last report that may fail (the service is gone): it will requeue the job."""
        try:
            self.finish(job, outcome, error=error, deadline=time.monotonic() + 5)
        except WorkerError as exc:
            log.warning("job %d: could not report %s (%s)", job.id, outcome.value, exc)

    def finish(self, job: Job, outcome: Outcome, *, error: str | None = None,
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
