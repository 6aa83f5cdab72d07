"""The job queue: atomic claims, leases, heartbeats, recovery of lost jobs, finishing.

A claim is one ``UPDATE ... WHERE id = (SELECT ... LIMIT 1) RETURNING`` statement (with
``FOR UPDATE SKIP LOCKED`` on Postgres), so two workers can never get the same job.
Each claim hands out a fresh lease; every later request of the worker names it, and a
worker whose job was requeued meanwhile is told so (409) instead of writing over the
new attempt.
"""

from __future__ import annotations

import secrets
from datetime import timedelta

import sqlalchemy as sa
from sqlalchemy.orm import Session, aliased

from backend.db import Database
from backend.errors import ConflictError, InvalidInputError, LeaseLostError, NotFoundError
from backend.models import (
    Artifact,
    ArtifactKind,
    Evaluation,
    Job,
    JobKind,
    JobState,
    Run,
    utcnow,
)
from backend.schemas import ClaimedJob, ClaimedRun, Finish, JobPublic
from backend.services import artifacts, evaluations
from backend.services.runs import get_run, mark_run_ended
from backend.settings import Settings

CHECKPOINT_NAME = "checkpoints/latest.pt"


def public(job: Job) -> JobPublic:
    return JobPublic(
        id=job.id, kind=job.kind, run_id=job.run_id, evaluation_id=job.evaluation_id,
        state=job.state, attempts=job.attempts, max_attempts=job.max_attempts,
        worker=job.worker, heartbeat_at=job.heartbeat_at,
        cancel_requested=job.cancel_requested, error=job.error, created_at=job.created_at,
        started_at=job.started_at, finished_at=job.finished_at,
    )


def _claimable() -> sa.ScalarSelect[int]:
    # An alias, so that the subquery does not correlate with the UPDATE's own table.
    q = aliased(Job, name="candidate")
    # Evaluations wait in the queue until their run has succeeded.
    run_done = sa.exists().where(Run.id == q.run_id, Run.status == JobState.SUCCEEDED)
    return (
        sa.select(q.id)
        .where(q.state == JobState.QUEUED, sa.or_(q.kind == JobKind.TRAIN, run_done))
        .order_by(q.id)
        .limit(1)
        .with_for_update(skip_locked=True)
        .scalar_subquery()
    )


def claim(db: Database, settings: Settings, worker: str) -> ClaimedJob | None:
    """Give the oldest claimable job to ``worker``, or None when there is none."""
    recover_stale(db, settings)
    with db.read() as s:
        # Idle workers poll often; without queued work there is no need to take the write lock.
        if s.scalar(sa.select(Job.id).where(Job.state == JobState.QUEUED).limit(1)) is None:
            return None
    now = utcnow()
    lease = secrets.token_urlsafe(24)
    stmt = (
        sa.update(Job)
        .where(Job.id == _claimable(), Job.state == JobState.QUEUED)
        .values(state=JobState.RUNNING, worker=worker, lease=lease, heartbeat_at=now,
                attempts=Job.attempts + 1, cancel_requested=False,
                started_at=sa.func.coalesce(Job.started_at, now))
        .returning(Job.id)
    )
    with db.write() as s:
        job_id = s.execute(stmt).scalar_one_or_none()
        if job_id is None:
            return None
        job = s.get_one(Job, job_id)
        s.refresh(job)
        run = get_run(s, job.run_id)
        ev = s.get(Evaluation, job.evaluation_id) if job.evaluation_id is not None else None
        if job.kind == JobKind.TRAIN:
            run.status, run.worker, run.attempts, run.error = (
                JobState.RUNNING, worker, job.attempts, None)
            run.started_at = run.started_at or now
        elif ev is not None:
            ev.status = JobState.RUNNING
        ckpt = s.scalars(sa.select(Artifact).where(
            Artifact.run_id == run.id, Artifact.name == CHECKPOINT_NAME)).one_or_none()
        return ClaimedJob(
            job_id=job.id, kind=job.kind, lease=lease, attempt=job.attempts,
            max_attempts=job.max_attempts, heartbeat_interval_s=settings.heartbeat_interval_s,
            run=ClaimedRun(id=run.id, task=run.task, arch=run.arch, seed=run.seed,
                           total_steps=run.total_steps, config=run.config,
                           llc_from=run.llc_from_run_id),
            evaluation_id=ev.id if ev else None, evaluation_config=ev.config if ev else None,
            checkpoint=artifacts.public(ckpt) if ckpt else None,
        )


def held_job(session: Session, job_id: int, lease: str) -> Job:
    """The job, if this lease still holds it."""
    job = session.get(Job, job_id)
    if job is None:
        raise NotFoundError(f"job {job_id} does not exist", field="job_id")
    if job.state != JobState.RUNNING or job.lease != lease:
        raise LeaseLostError(
            f"job {job_id} is {job.state.value}"
            + (" under another lease" if job.state == JobState.RUNNING else "")
            + "; stop working on it", field="lease",
        )
    return job


def heartbeat(db: Database, job_id: int, lease: str, steps: int | None) -> bool:
    """Extend the lease; True if the job was cancelled (the worker should stop)."""
    with db.write() as s:
        cancel = s.execute(
            sa.update(Job)
            .where(Job.id == job_id, Job.lease == lease, Job.state == JobState.RUNNING)
            .values(heartbeat_at=utcnow())
            .returning(Job.cancel_requested, Job.run_id, Job.kind)
        ).one_or_none()
        if cancel is None:
            held_job(s, job_id, lease)  # raises the precise reason
            raise LeaseLostError()
        if steps is not None and cancel.kind == JobKind.TRAIN:
            s.execute(sa.update(Run).where(Run.id == cancel.run_id, Run.steps_done < steps)
                      .values(steps_done=steps))
        return bool(cancel.cancel_requested)


def finish(db: Database, job_id: int, body: Finish) -> JobPublic:
    with db.write() as s:
        job = held_job(s, job_id, body.lease)
        run = get_run(s, job.run_id)
        now = utcnow()
        if body.steps is not None and job.kind == JobKind.TRAIN:
            run.steps_done = max(run.steps_done, body.steps)
        if body.outcome == "released":
            # A shutdown is not the job's fault: the attempt is not counted.
            job.state, job.lease, job.worker = JobState.QUEUED, None, None
            job.attempts = max(0, job.attempts - 1)
            if job.kind == JobKind.TRAIN:
                run.status, run.worker, run.attempts = JobState.QUEUED, None, job.attempts
            else:
                _evaluation(s, job).status = JobState.QUEUED
            s.flush()
            return public(job)
        if body.outcome == "retry":
            return _retry(s, job, run, body.error or "the worker gave up on the job")
        state = {"succeeded": JobState.SUCCEEDED, "failed": JobState.FAILED,
                 "cancelled": JobState.CANCELLED}[body.outcome]
        error = body.error if state == JobState.FAILED else None
        if state == JobState.FAILED and not error:
            raise InvalidInputError("error: a failed job must say why", field="error")
        if state == JobState.CANCELLED:
            error = "cancelled"
        if job.kind == JobKind.TRAIN:
            if state == JobState.SUCCEEDED and not _has_checkpoint(s, run.id):
                raise ConflictError(f"run {run.id} has no uploaded checkpoint; upload "
                               f"{CHECKPOINT_NAME} before finishing", field="outcome")
            mark_run_ended(s, run, state, error)
        else:
            ev = _evaluation(s, job)
            if state == JobState.SUCCEEDED:
                if body.result is None:
                    raise InvalidInputError("result: an evaluation must send its result",
                                       field="result")
                evaluations.store_result(s, ev, body.result)
            evaluations.mark_ended(ev, state, error)
        job.state, job.finished_at, job.error, job.lease = state, now, error, None
        s.flush()
        return public(job)


def _retry(session: Session, job: Job, run: Run, error: str) -> JobPublic:
    reason = f"{error} (attempt {job.attempts} of {job.max_attempts})"
    if job.attempts < job.max_attempts:
        job.state, job.lease, job.worker, job.error = JobState.QUEUED, None, None, reason
        if job.kind == JobKind.TRAIN:
            run.status, run.worker, run.error = JobState.QUEUED, None, reason
        else:
            _evaluation(session, job).status = JobState.QUEUED
    else:
        job.state, job.lease, job.error, job.finished_at = (
            JobState.FAILED, None, reason, utcnow())
        if job.kind == JobKind.TRAIN:
            mark_run_ended(session, run, JobState.FAILED, reason)
        else:
            evaluations.mark_ended(_evaluation(session, job), JobState.FAILED, reason)
    session.flush()
    return public(job)


def _evaluation(session: Session, job: Job) -> Evaluation:
    ev = session.get(Evaluation, job.evaluation_id) if job.evaluation_id is not None else None
    if ev is None:
        raise NotFoundError(f"job {job.id} has no evaluation", field="job_id")
    return ev


def _has_checkpoint(session: Session, run_id: int) -> bool:
    return session.scalar(sa.select(sa.func.count()).select_from(Artifact).where(
        Artifact.run_id == run_id, Artifact.kind == ArtifactKind.CHECKPOINT)) != 0


def recover_stale(db: Database, settings: Settings) -> int:
    """Requeue running jobs whose heartbeat is older than the timeout; fail those out of tries.

    A job whose cancel was requested ends cancelled instead. One statement decides all.
    """
    cutoff = utcnow() - timedelta(seconds=settings.heartbeat_timeout_s)
    timeout = f"{settings.heartbeat_timeout_s:g}"
    lost = sa.case(
        (Job.cancel_requested, JobState.CANCELLED.value),
        (Job.attempts >= Job.max_attempts, JobState.FAILED.value),
        else_=JobState.QUEUED.value,
    )
    stale = sa.and_(Job.state == JobState.RUNNING, Job.heartbeat_at < cutoff)
    with db.read() as s:
        if s.scalar(sa.select(Job.id).where(stale).limit(1)) is None:
            return 0
    stmt = (
        sa.update(Job)
        .where(stale)
        .values(state=lost, lease=None)
        .returning(Job.id, Job.kind, Job.run_id, Job.evaluation_id, Job.state, Job.attempts,
                   Job.worker)
    )
    with db.write() as s:
        rows = s.execute(stmt).all()
        for row in rows:
            state = JobState(row.state)
            job = s.get_one(Job, row.id)
            reason = (f"lost its worker {row.worker} (no heartbeat for {timeout} s) on "
                      f"attempt {row.attempts} of {job.max_attempts}")
            job.worker = None if state == JobState.QUEUED else job.worker
            if state != JobState.QUEUED:
                job.finished_at = utcnow()
                job.error = reason if state == JobState.FAILED else "cancelled"
            if row.kind == JobKind.TRAIN:
                run = get_run(s, row.run_id)
                if state == JobState.QUEUED:
                    run.status, run.worker, run.error = JobState.QUEUED, None, reason
                else:
                    mark_run_ended(s, run, state, job.error)
            elif row.evaluation_id is not None:
                ev = s.get_one(Evaluation, row.evaluation_id)
                if state == JobState.QUEUED:
                    ev.status = JobState.QUEUED
                else:
                    evaluations.mark_ended(ev, state, job.error)
        return len(rows)


def refresh_leases(db: Database) -> int:
    """At start: running jobs get a fresh heartbeat deadline.

    Their workers kept training while the service was down and will reconnect; without
    this, every job would look lost the moment the service comes back after a long stop.
    """
    with db.write() as s:
        result = s.execute(sa.update(Job).where(Job.state == JobState.RUNNING)
                           .values(heartbeat_at=utcnow()))
        return int(result.rowcount or 0)  # type: ignore[attr-defined]


def list_jobs(db: Database, run_id: int) -> list[JobPublic]:
    with db.read() as s:
        get_run(s, run_id)
        jobs = s.scalars(sa.select(Job).where(Job.run_id == run_id).order_by(Job.id)).all()
        return [public(j) for j in jobs]


def queue_counts(db: Database) -> dict[JobState, int]:
    with db.read() as s:
        rows = s.execute(sa.select(Job.state, sa.func.count()).group_by(Job.state)).all()
        return {JobState(state): int(n) for state, n in rows}
