"""The queue as people see and steer it: every job with its place in line, cancel of any
job, priorities, resume of an ended run, and the caps on how many jobs of a kind may be
queued (docs/choices.md, "Fair claiming").

Claiming itself (``backend.services.jobs.claim``) serves kinds round-robin; the positions
shown here replay the same rule (``jobs.kind_order``) over the queued jobs.
"""

from __future__ import annotations

from collections.abc import Sequence
from datetime import UTC, datetime, timedelta
from typing import Any, Final

import sqlalchemy as sa
from sqlalchemy.orm import Session

from backend.db import Database
from backend.errors import ConflictError, InvalidInputError, NotFoundError
from backend.models import (
    TERMINAL_STATES,
    Artifact,
    Evaluation,
    Job,
    JobKind,
    JobState,
    Run,
    Video,
)
from backend.schemas import JobPatch, Page, QueueJob, ResumeRequest, RunPublic
from backend.services import caps, jobs, meta, runs
from backend.services.caps import is_watch_rollout
from backend.settings import Settings
from worker.agents.architectures import ARCH_LABELS
from worker.config.train import TrainConfig
from worker.errors import ConfigError
from worker.service.protocol import video_artifact_names

ACTIVE: Final = (JobState.QUEUED, JobState.RUNNING)


# ---------------------------------------------------------------------------- listing


def _purpose(job: Job, configs: dict[int, Any]) -> str:
    if job.kind == JobKind.EVALUATE and is_watch_rollout(configs.get(job.evaluation_id or 0)):
        return "watch"
    return job.kind.value


def _waiting(job: Job, run: Run | None, full: dict[JobKind, str]) -> str | None:
    if job.state != JobState.QUEUED:
        return None
    if job.kind == JobKind.EVALUATE:
        if job.wait_step is not None:
            return f"waits for run {job.run_id}'s checkpoint near {int(job.wait_step):,} steps"
        if job.checkpoint_id is None and (run is None or run.status != JobState.SUCCEEDED):
            state = run.status.value if run is not None else "gone"
            return f"waits for run {job.run_id} to finish training ({state})"
    return full.get(job.kind)


def _positions(session: Session, settings: Settings) -> dict[int, int]:
    """The claim order of the claimable queued jobs (``jobs.kind_order`` applied in turn,
    as if each were claimed now; packs and running caps aside)."""
    rows = session.execute(sa.select(Job.id, Job.kind, Job.priority).where(jobs.claimable())
                           .order_by(Job.priority.desc(), Job.id)).all()
    lines: dict[JobKind, list[tuple[int, int]]] = {}
    for job_id, kind, priority in rows:
        lines.setdefault(JobKind(kind), []).append((int(job_id), int(priority)))
    served: dict[JobKind, datetime | None] = dict(jobs.last_served(session))
    out: dict[int, int] = {}
    heads = {k: 0 for k in lines}
    while len(out) < len(rows):
        tops = {k: lines[k][i][1] for k, i in heads.items() if i < len(lines[k])}
        kind = jobs.kind_order(tops, served)[0]
        out[lines[kind][heads[kind]][0]] = len(out) + 1
        heads[kind] += 1
        served[kind] = _later(served)  # served now: to the back of the round
    return out


def _later(served: dict[JobKind, datetime | None]) -> datetime:
    """A time after every one in ``served``."""
    latest = max((t for t in served.values() if t is not None),
                 default=datetime(2000, 1, 1, tzinfo=UTC))
    return latest + timedelta(microseconds=1)


def list_queue(db: Database, settings: Settings, *, states: Sequence[JobState] | None = None,
               kind: JobKind | None = None, run_id: int | None = None, offset: int = 0,
               limit: int = 100) -> Page[QueueJob]:
    """Jobs (by default the queued and running ones): running first, then queued in
    claim order, then the rest newest first."""
    wanted = list(states or ACTIVE)
    conds: list[sa.ColumnElement[bool]] = [Job.state.in_(wanted)]
    if kind is not None:
        conds.append(Job.kind == kind)
    if run_id is not None:
        conds.append(Job.run_id == run_id)
    with db.read() as s:
        rows = list(s.scalars(sa.select(Job).where(*conds).order_by(Job.id)))
        positions = _positions(s, settings) if JobState.QUEUED in wanted else {}
        full = jobs.full_kinds(s, settings)

        def rank(j: Job) -> tuple[int, float]:
            if j.state == JobState.RUNNING:
                return (0, j.started_at.timestamp() if j.started_at else 0.0)
            if j.state == JobState.QUEUED:
                return (1, positions.get(j.id, 10**9) + j.id / 10**10)
            return (2, -(j.finished_at.timestamp() if j.finished_at else 0.0))

        rows.sort(key=rank)
        page = rows[offset:offset + limit]
        run_ids = list({j.run_id for j in page})
        by_run = {r.id: r for r in s.scalars(sa.select(Run).where(Run.id.in_(run_ids)))}
        ev_ids = [j.evaluation_id for j in page if j.evaluation_id is not None]
        configs: dict[int, Any] = dict(s.execute(sa.select(Evaluation.id, Evaluation.config).where(
            Evaluation.id.in_(ev_ids))).all()) if ev_ids else {}
        vid_ids = [j.video_id for j in page if j.video_id is not None]
        vids = {v.id: v for v in s.scalars(sa.select(Video).where(Video.id.in_(vid_ids)))}
        items = [_public(j, by_run.get(j.run_id), configs, vids, positions, full)
                 for j in page]
        return Page[QueueJob](items=items, total=len(rows), offset=offset, limit=limit)


def _public(j: Job, run: Run | None, configs: dict[int, Any], vids: dict[int, Video],
            positions: dict[int, int], full: dict[JobKind, str]) -> QueueJob:
    progress: float | None = None
    if j.kind == JobKind.TRAIN and run is not None and run.total_steps:
        progress = min(1.0, run.steps_done / run.total_steps)
    video = vids.get(j.video_id or 0)
    if video is not None and video.frames_total:
        progress = min(1.0, video.frames_done / video.frames_total)
    label = (f"{ARCH_LABELS.get(run.arch, run.arch)} s{run.seed} · Task {run.task}"
             if run is not None else f"run {j.run_id}")
    return QueueJob(
        id=j.id, kind=j.kind, purpose=_purpose(j, configs),  # type: ignore[arg-type]
        run_id=j.run_id, run_name=run.name if run is not None else None, label=label,
        evaluation_id=j.evaluation_id, video_id=j.video_id, state=j.state,
        priority=j.priority, position=positions.get(j.id) if j.state == JobState.QUEUED
        else None, waiting=_waiting(j, run, full), worker=j.worker, attempts=j.attempts,
        max_attempts=j.max_attempts, cancel_requested=j.cancel_requested, progress=progress,
        error=j.error, created_at=j.created_at, started_at=j.started_at,
        finished_at=j.finished_at, heartbeat_at=j.heartbeat_at)


def read_job(db: Database, settings: Settings, job_id: int) -> QueueJob:
    with db.read() as s:
        job = s.get(Job, job_id)
        if job is None:
            raise NotFoundError(f"job {job_id} does not exist", field="job_id")
        state = job.state
    page = list_queue(db, settings, states=[state], limit=10**6)
    return next(j for j in page.items if j.id == job_id)


# ---------------------------------------------------------------------------- steering


def cancel_job(db: Database, settings: Settings, job_id: int) -> QueueJob:
    """Cancel any job. Training: queued at once, running at its worker's next heartbeat
    (it keeps its last checkpoint, so it can be resumed). An evaluation or a video: at
    once, queued or running; the running worker loses its lease, and whatever it had
    uploaded for the job (replays, video files) is dropped with it: nothing half-written
    stays. A job cancelled already is returned as it is."""
    with db.write() as s:
        job = jobs.lock_job(s, job_id)
        if job.kind == JobKind.TRAIN:
            jobs.cancel_train(s, job)
        elif job.state == JobState.CANCELLED:
            pass
        elif job.state.terminal:
            raise ConflictError(f"job {job_id} already {job.state.value}; nothing to cancel",
                                field="job_id")
        else:
            was = job.state
            jobs.transition(s, job, JobState.CANCELLED, expect={was},
                            error="cancelled" + (" before it started"
                                                 if was == JobState.QUEUED else ""))
            _discard_partial(s, job)
    return read_job(db, settings, job_id)


def _discard_partial(s: Session, job: Job) -> None:
    """The artifact rows a cancelled evaluation or video job had uploaded (their files go
    with the next orphan sweep)."""
    if job.kind == JobKind.EVALUATE and job.evaluation_id is not None:
        s.execute(sa.delete(Artifact).where(Artifact.evaluation_id == job.evaluation_id))
    elif job.kind == JobKind.VIDEO and job.video_id is not None:
        video = s.get(Video, job.video_id)
        if video is not None:
            video.mp4_id = video.gif_id = None
            s.flush()
            s.execute(sa.delete(Artifact).where(
                Artifact.run_id == video.run_id,
                Artifact.name.in_(video_artifact_names(video.id))))
    s.flush()


def set_priority(db: Database, settings: Settings, job_id: int, body: JobPatch) -> QueueJob:
    with db.write() as s:
        job = jobs.lock_job(s, job_id)
        if job.state != JobState.QUEUED:
            raise ConflictError(f"job {job_id} is {job.state.value}; only a queued job's "
                                "priority can change", field="job_id")
        job.priority = body.priority
    return read_job(db, settings, job_id)


def resume_run(db: Database, settings: Settings, run_id: int,
               body: ResumeRequest) -> RunPublic:
    """Queue an ended run's training again, from its last checkpoint (the worker fetches
    the service's), keeping its metrics and evaluations; ``total_steps`` extends it. A
    failed or cancelled run may resume as it is; a succeeded one only with more steps."""
    with db.write() as s:
        job_id = s.scalar(sa.select(Job.id).where(Job.run_id == run_id,
                                                  Job.kind == JobKind.TRAIN))
        if job_id is None:
            runs.get_run(s, run_id)
            raise NotFoundError(f"run {run_id} has no training job", field="run_id")
        job = jobs.lock_job(s, job_id)
        run = runs.get_run(s, run_id)
        if run.archived_at is not None:
            raise ConflictError(f"run {run_id} is archived; restore it first", field="run_id")
        if not run.status.terminal:
            raise ConflictError(f"run {run_id} is {run.status.value}; only a failed, "
                                "cancelled or finished run resumes", field="run_id")
        total = body.total_steps if body.total_steps is not None else run.total_steps
        if run.status == JobState.SUCCEEDED and total <= run.steps_done:
            field = "total_steps"
            raise (InvalidInputError if body.total_steps is not None else ConflictError)(
                f"total_steps: run {run_id} has finished its {run.steps_done:,} physics steps; "
                "give a larger total_steps to extend it", field=field)
        if total <= run.steps_done:
            raise InvalidInputError(f"total_steps: run {run_id} has trained "
                                    f"{run.steps_done:,} physics steps; give more than that",
                                    field="total_steps")
        if run.llc_from_run_id is not None:
            runs.check_llc_source(s, run.llc_from_run_id, run.task, run.arch)
        caps.check_training(s, settings, 1, "run_id")
        if total != run.total_steps:
            _extend(run, job, settings, total)
        job.max_attempts = job.attempts + settings.max_attempts
        jobs.transition(s, job, JobState.QUEUED, expect=TERMINAL_STATES)
        job.error = job.finished_at = None
        job.cancel_requested = False
        run.error = run.finished_at = None
        s.flush()
    return runs.read_run(db, run_id)


def _extend(run: Run, job: Job, settings: Settings, total: int) -> None:
    try:
        cfg = TrainConfig.from_dict({**run.config, "total_steps": total}).resolve()
    except ConfigError as exc:
        raise InvalidInputError(f"total_steps: {exc}", field="total_steps") from None
    meta.check_limits(cfg, settings, {})
    run.config, run.total_steps = cfg.to_dict(), int(cfg.total_steps or total)
    job.pack_key = runs.pack_hash(cfg)
