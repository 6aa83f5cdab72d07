"""The job queue: atomic claims, leases, heartbeats, recovery of lost jobs, finishing.

Every change of a job's state goes through :func:`transition`, the only writer of
``jobs.state`` and of the run or evaluation status it mirrors. It works on a job row that
this transaction holds (``SELECT ... FOR UPDATE`` on Postgres; on SQLite every write
transaction holds the database's write lock from its first statement) and checks the
state it expects, so of two racing transitions of one job (recovery and a new claim,
cancel and a claim, two finishes) only the first applies and the second sees the new
state. Locks are always taken in one order: the job's row, then its run, then evaluations.

Each claim hands out a fresh lease; every later request of the worker names it, and a
worker whose job was requeued meanwhile is told so (409, ``LeaseLostError``) instead of
writing over the new attempt.

Why one module: every transition and every claim share one locking order and the one
writer of a job's state; split, the order would be spread over files.
"""

from __future__ import annotations

import json
import secrets
from collections.abc import Collection, Mapping, Sequence
from datetime import UTC, datetime, timedelta
from pathlib import Path
from typing import Any, Final

import sqlalchemy as sa
from sqlalchemy.orm import Session

from backend.db import Database
from backend.errors import (
    ConflictError,
    InvalidInputError,
    LeaseLostError,
    NotFoundError,
    without_paths,
)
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
from backend.schemas import (
    ArtifactPublic,
    ClaimedJob,
    ClaimedRun,
    Finish,
    JobPublic,
    Outcome,
    RunPublic,
)
from backend.services import artifacts, evaluations, runs, videos
from backend.services.runs import get_run
from backend.settings import Settings
from worker.jsonsafe import finite
from worker.run.rundir import CHECKPOINT_NAME, CONFIG_FILE, PROVENANCE_KEY
from worker.service.protocol import VideoProgress


def public(job: Job) -> JobPublic:
    return JobPublic(
        id=job.id, kind=job.kind, run_id=job.run_id, evaluation_id=job.evaluation_id,
        state=job.state, attempts=job.attempts, max_attempts=job.max_attempts,
        worker=job.worker, heartbeat_at=job.heartbeat_at,
        cancel_requested=job.cancel_requested, error=job.error, created_at=job.created_at,
        started_at=job.started_at, finished_at=job.finished_at,
    )


def claimable() -> sa.ColumnElement[bool]:
    """Queued jobs a worker may start now. An evaluation runs once its checkpoint is
    stored (a milestone: while its run still trains), or, of the final checkpoint, once
    its run has succeeded; videos draw replays that are stored already (live ones too)."""
    run_done = sa.exists().where(Run.id == Job.run_id, Run.status == JobState.SUCCEEDED)
    evaluable = sa.and_(Job.wait_step.is_(None),
                        sa.or_(Job.checkpoint_id.is_not(None), run_done))
    return sa.and_(Job.state == JobState.QUEUED,
                   sa.or_(Job.kind.in_([JobKind.TRAIN, JobKind.VIDEO]), evaluable))


KIND_ORDER: Final = (JobKind.TRAIN, JobKind.EVALUATE, JobKind.VIDEO)
"""Ties between kinds never served yet go in this order."""


def kind_order(tops: Mapping[JobKind, int], last_served: Mapping[JobKind, datetime | None]
               ) -> list[JobKind]:
    """The order in which kinds with claimable jobs are served: highest priority first,
    then the kind least recently claimed (round-robin: a flood of one kind cannot starve
    another), then ``KIND_ORDER``. ``tops``: each kind's highest queued priority."""
    never = datetime.min.replace(tzinfo=UTC)

    def key(kind: JobKind) -> tuple[int, datetime, int]:
        return (-tops[kind], last_served.get(kind) or never, KIND_ORDER.index(kind))

    return sorted(tops, key=key)


def last_served(session: Session) -> dict[JobKind, datetime | None]:
    """When a job of each kind was last claimed."""
    return {JobKind(k): t for k, t in session.execute(
        sa.select(Job.kind, sa.func.max(Job.started_at)).group_by(Job.kind))}


def full_kinds(session: Session, settings: Settings) -> dict[JobKind, str]:
    """Kinds at their cap of running jobs, with the reason."""
    caps = {JobKind.VIDEO: settings.max_running_videos,
            JobKind.EVALUATE: settings.max_running_evaluations}
    running = dict(session.execute(sa.select(Job.kind, sa.func.count()).where(
        Job.state == JobState.RUNNING).group_by(Job.kind)).all())
    return {kind: f"{cap} {kind.value} job(s) already run (the service's limit)"
            for kind, cap in caps.items()
            if cap is not None and running.get(kind, 0) >= cap}


def _first_claimable(s: Session, settings: Settings) -> Any:
    """The job the next claim takes (locked), or None."""
    full = full_kinds(s, settings)
    tops = {JobKind(k): int(p) for k, p in s.execute(
        sa.select(Job.kind, sa.func.max(Job.priority)).where(claimable())
        .group_by(Job.kind)) if JobKind(k) not in full}
    for kind in kind_order(tops, last_served(s)):
        row = s.execute(
            sa.select(Job.id, Job.kind, Job.pack_key).where(claimable(), Job.kind == kind)
            .order_by(Job.priority.desc(), Job.id).limit(1)
            .with_for_update(skip_locked=True, of=Job)).one_or_none()
        if row is not None:
            return row
    return None


def _pack_mates(first: int, key: str, n: int) -> sa.Select[Any]:
    """Up to ``n`` more queued train jobs that may train with job ``first``."""
    return (
        sa.select(Job.id)
        .where(Job.state == JobState.QUEUED, Job.kind == JobKind.TRAIN, Job.pack_key == key,
               Job.id != first)
        .order_by(Job.priority.desc(), Job.id)
        .limit(n)
        .with_for_update(skip_locked=True, of=Job)
    )


def claim(db: Database, settings: Settings, worker: str,
          max_jobs: int = 1, *, recover: bool = True) -> list[ClaimedJob]:
    """Give the next claimable job (``kind_order``, then priority, then age) to
    ``worker``; with ``max_jobs`` > 1, also up to
    ``max_jobs - 1`` more train jobs of the same pack key (a pack: runs that differ only
    in their seeds). Empty when there is none. All in one transaction: atomic.

    ``recover``: requeue lost jobs first (not while the service itself could not write).
    """
    if recover:
        recover_stale(db, settings)
    with db.read() as s:
        # Idle workers poll often; without queued work there is no need to take the write lock.
        if s.scalar(sa.select(Job.id).where(Job.state == JobState.QUEUED).limit(1)) is None:
            return []
    with db.write() as s:
        first = _first_claimable(s, settings)
        if first is None:
            return []
        ids = [int(first.id)]
        if max_jobs > 1 and first.kind == JobKind.TRAIN and first.pack_key is not None:
            ids += [int(i) for i in s.scalars(_pack_mates(first.id, first.pack_key,
                                                          max_jobs - 1))]
        pack_id = ids[0] if len(ids) > 1 else None
        claimed = []
        for job_id in ids:
            job = s.get_one(Job, job_id)
            lease = secrets.token_urlsafe(24)
            transition(s, job, JobState.RUNNING, expect={JobState.QUEUED}, worker=worker,
                       lease=lease, pack_id=pack_id)
            claimed.append(_claimed(s, settings, job, lease))
        return claimed


def _claimed(s: Session, settings: Settings, job: Job, lease: str) -> ClaimedJob:
    run = get_run(s, job.run_id)
    ev = s.get(Evaluation, job.evaluation_id) if job.evaluation_id is not None else None
    ckpt = _checkpoint_of(s, job, ev)
    return ClaimedJob(
        job_id=job.id, kind=job.kind, lease=lease, attempt=job.attempts,
        max_attempts=job.max_attempts, heartbeat_interval_s=settings.heartbeat_interval_s,
        run=ClaimedRun(id=run.id, task=run.task, arch=run.arch, seed=run.seed,
                       total_steps=run.total_steps, config=run.config,
                       llc_from=run.llc_from_run_id),
        evaluation_id=ev.id if ev else None, evaluation_config=ev.config if ev else None,
        checkpoint=artifacts.public(ckpt) if ckpt else None,
        video=videos.task(s, settings, job) if job.kind == JobKind.VIDEO else None,
    )


def _checkpoint_of(s: Session, job: Job, ev: Evaluation | None) -> Artifact | None:
    """The checkpoint a claimed job starts from: an evaluation's own (its milestone: exactly
    the file stored when it was chosen, not whatever the run's latest is by now); else
    the run's latest."""
    if job.checkpoint_id is not None:
        return s.get(Artifact, job.checkpoint_id)
    step = ev.config.get("step") if ev is not None else None
    if isinstance(step, int):  # queued at a step before evaluations named their checkpoint
        from worker.run.rundir import milestone_name

        named = s.scalars(sa.select(Artifact).where(
            Artifact.run_id == job.run_id, Artifact.name == milestone_name(step))).one_or_none()
        if named is not None:
            return named
    return s.scalars(sa.select(Artifact).where(
        Artifact.run_id == job.run_id, Artifact.name == CHECKPOINT_NAME)).one_or_none()


def store_artifact(db: Database, store: artifacts.ArtifactStore, job_id: int, lease: str,
                   tmp: Path, name: str, kind: ArtifactKind, size: int, sha: str,
                   step: int | None) -> ArtifactPublic:
    """Store an uploaded file of a held job's run; a checkpoint of a training job (a
    milestone) lets the evaluations waiting for it run."""
    with db.write() as s:
        job = held_job(s, job_id, lease, lock=True)
        if name == CONFIG_FILE and job.kind == JobKind.TRAIN:
            _record_provenance(get_run(s, job.run_id), tmp, size)
        art = store.commit(s, tmp, job.run_id, name, kind, size, sha, step, job.evaluation_id)
        if kind == ArtifactKind.CHECKPOINT and job.kind == JobKind.TRAIN and step is not None:
            _release_waiting(s, evaluations.lock_run(s, job.run_id))
        return artifacts.public(art)


def _record_provenance(run: Run, path: Path, size: int) -> None:
    """What made the run, from the ``config.json`` its worker wrote (absent: unchanged)."""
    if size > 1 << 20:
        return
    try:
        prov = json.loads(path.read_text(encoding="utf-8")).get(PROVENANCE_KEY)
    except (OSError, UnicodeDecodeError, ValueError, AttributeError):
        return
    if isinstance(prov, dict):
        run.provenance = finite(prov)


def _release_waiting(session: Session, run: Run) -> None:
    """Evaluation jobs of ``run`` waiting for a step: those whose checkpoint is now known
    (``evaluations.settled``) take it; those with none near enough fail, saying why."""
    waiting = session.scalars(sa.select(Job).where(
        Job.run_id == run.id, Job.kind == JobKind.EVALUATE, Job.state == JobState.QUEUED,
        Job.wait_step.is_not(None)).order_by(Job.id).with_for_update()).all()
    for job in waiting:
        ckpt, why = evaluations.resolve(session, run, int(job.wait_step or 0))
        if ckpt is not None:
            evaluations.pin(session, job, ckpt)
        elif why is not None:
            ended = f"; run {run.id} {run.status.value}" if run.status.terminal else ""
            transition(session, job, JobState.FAILED, expect={JobState.QUEUED},
                       error=f"{why}{ended}")
    session.flush()


# ---------------------------------------------------------------------------- transitions


def lock_job(session: Session, job_id: int) -> Job:
    """The job's row, held by this transaction until it ends."""
    job = session.scalars(sa.select(Job).where(Job.id == job_id)
                          .with_for_update().execution_options(populate_existing=True)
                          ).one_or_none()
    if job is None:
        raise NotFoundError(f"job {job_id} does not exist", field="job_id")
    return job


def transition(
    session: Session, job: Job, to: JobState, *, expect: Collection[JobState],
    error: str | None = None, worker: str | None = None, lease: str | None = None,
    uncounted: bool = False, pack_id: int | None = None,
) -> None:
    """Move a held job (see :func:`lock_job`) from one of ``expect`` to ``to``, and its run
    (training) or evaluation to match. The only place that writes either state.

    ``error`` is the reason shown on the job and its run (kept when None on a requeue);
    ``worker``, ``lease`` and ``pack_id`` are the new attempt's when ``to`` is running
    (a requeued job leaves its pack); ``uncounted``
    gives a requeued job its attempt back (the worker shut down; not the job's fault).
    """
    if job.state not in expect:
        raise ConflictError(f"job {job.id} is {job.state.value}, not "
                            f"{' or '.join(sorted(s.value for s in expect))}", field="job_id")
    now = utcnow()
    job.state = to
    if error is not None:
        error = without_paths(error)  # workers report their own paths; clients see none
    if to == JobState.RUNNING:
        job.worker, job.lease, job.heartbeat_at, job.pack_id = worker, lease, now, pack_id
        job.attempts += 1
        job.cancel_requested = False
        job.started_at = job.started_at or now
    elif to == JobState.QUEUED:
        job.lease, job.worker, job.pack_id = None, None, None
        if uncounted:
            job.attempts = max(0, job.attempts - 1)
        if error is not None:
            job.error = error
    else:
        job.lease, job.finished_at, job.error = None, now, error
    if job.kind == JobKind.TRAIN:
        _mirror_run(session, job, to, error, now)
    elif job.kind == JobKind.VIDEO:
        videos.mirror(session, job, to, error, now)
    else:
        _mirror_evaluation(session, job, to, error, now)
    session.flush()


def _mirror_run(session: Session, job: Job, to: JobState, error: str | None,
                now: datetime) -> None:
    run = get_run(session, job.run_id)
    run.status, run.attempts = to, job.attempts
    if to == JobState.RUNNING:
        run.worker, run.error = job.worker, None
        run.started_at = run.started_at or now
        return
    if to == JobState.QUEUED:
        run.worker = None
        if error is not None:
            run.error = error
        return
    run.finished_at = now
    run.error = error if to != JobState.SUCCEEDED else None
    # No more checkpoints come: evaluations waiting for a step take the nearest or fail
    # (their jobs after the run's, the lock order of every transition).
    _release_waiting(session, run)
    if to == JobState.SUCCEEDED:
        return
    # Those of the final checkpoint can never run: they end too. Those whose checkpoint
    # (a milestone) is stored still run.
    reason = f"run {run.id} {to.value}"
    waiting = session.scalars(sa.select(Job).where(
        Job.run_id == run.id, Job.kind == JobKind.EVALUATE, Job.state == JobState.QUEUED,
        Job.checkpoint_id.is_(None), Job.wait_step.is_(None),
    ).order_by(Job.id).with_for_update()).all()
    for ev_job in waiting:
        transition(session, ev_job, JobState.CANCELLED, expect={JobState.QUEUED}, error=reason)


def _mirror_evaluation(session: Session, job: Job, to: JobState, error: str | None,
                       now: datetime) -> None:
    ev = _evaluation(session, job)
    ev.status = to
    if to.terminal:
        ev.finished_at = now
        ev.error = None if to == JobState.SUCCEEDED else error


def held_job(session: Session, job_id: int, lease: str, *, lock: bool = False) -> Job:
    """The job, if this lease still holds it (held by the transaction when ``lock``)."""
    job = lock_job(session, job_id) if lock else session.get(Job, job_id)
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


def video_progress(db: Database, job_id: int, body: VideoProgress) -> None:
    """A video job's worker says how many frames it has rendered."""
    with db.write() as s:
        job = held_job(s, job_id, body.lease)
        if job.kind != JobKind.VIDEO:
            raise InvalidInputError(f"job {job_id} is a {job.kind.value} job, not a video job",
                                    field="job_id")
        videos.progress(s, job, body.frames_done, body.frames_total)


def finish(db: Database, job_id: int, body: Finish) -> JobPublic:
    with db.write() as s:
        job = held_job(s, job_id, body.lease, lock=True)
        run = get_run(s, job.run_id)
        running = {JobState.RUNNING}
        if body.steps is not None and job.kind == JobKind.TRAIN:
            run.steps_done = max(run.steps_done, body.steps)
        if body.outcome == Outcome.RELEASED:
            # A shutdown is not the job's fault: the attempt is not counted.
            transition(s, job, JobState.QUEUED, expect=running, uncounted=True)
            return public(job)
        if body.outcome == Outcome.RETRY:
            reason = (f"{body.error or 'the worker gave up on the job'} "
                      f"(attempt {job.attempts} of {job.max_attempts})")
            to = JobState.QUEUED if job.attempts < job.max_attempts else JobState.FAILED
            transition(s, job, to, expect=running, error=reason)
            return public(job)
        state = {Outcome.SUCCEEDED: JobState.SUCCEEDED, Outcome.FAILED: JobState.FAILED,
                 Outcome.CANCELLED: JobState.CANCELLED}[body.outcome]
        error = body.error if state == JobState.FAILED else None
        if state == JobState.FAILED and not error:
            raise InvalidInputError("error: a failed job must say why", field="error")
        if state == JobState.CANCELLED:
            error = "cancelled"
        if state == JobState.SUCCEEDED:
            if job.kind == JobKind.TRAIN and not _has_checkpoint(s, run.id):
                raise ConflictError(f"run {run.id} has no uploaded checkpoint; upload "
                                    f"{CHECKPOINT_NAME} before finishing", field="outcome")
            if job.kind == JobKind.EVALUATE:
                if body.result is None:
                    raise InvalidInputError("result: an evaluation must send its result",
                                            field="result")
                evaluations.store_result(s, _evaluation(s, job), body.result)
            if job.kind == JobKind.VIDEO:
                videos.store_result(s, job)
        transition(s, job, state, expect=running, error=error)
        return public(job)


def cancel_run(db: Database, run_id: int) -> RunPublic:
    """Queued: cancelled at once. Running: the worker is told on its next heartbeat."""
    with db.write() as s:
        job_id = s.scalar(sa.select(Job.id).where(Job.run_id == run_id,
                                                  Job.kind == JobKind.TRAIN))
        if job_id is None:
            get_run(s, run_id)  # raises 404
            raise NotFoundError(f"run {run_id} has no training job", field="run_id")
        run = cancel_train(s, lock_job(s, job_id))
        return runs.public(run)


def cancel_train(s: Session, job: Job) -> Run:
    """Cancel a held training job and its run (see :func:`cancel_run`)."""
    run = get_run(s, job.run_id)
    if run.status == JobState.CANCELLED:
        return run
    if run.status.terminal:
        raise ConflictError(f"run {run.id} already {run.status.value}; nothing to cancel",
                            field="run_id")
    if job.state == JobState.QUEUED:
        transition(s, job, JobState.CANCELLED, expect={JobState.QUEUED},
                   error="cancelled before it started")
    else:
        job.cancel_requested = True
    s.flush()
    return run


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

    A job whose cancel was requested ends cancelled instead. Each job is re-checked under
    its lock: one that was claimed anew, finished or sent a heartbeat meanwhile is left alone.
    """
    cutoff = utcnow() - timedelta(seconds=settings.heartbeat_timeout_s)
    timeout = f"{settings.heartbeat_timeout_s:g}"
    stale = sa.and_(Job.state == JobState.RUNNING, Job.heartbeat_at < cutoff)
    with db.read() as s:
        seen = s.execute(sa.select(Job.id, Job.lease).where(stale).order_by(Job.id)
                         .limit(1000)).all()
    if not seen:
        return 0
    n = 0
    with db.write() as s:
        for job_id, lease in seen:
            job = s.scalars(sa.select(Job).where(Job.id == job_id, Job.lease == lease, stale)
                            .with_for_update(skip_locked=True)
                            .execution_options(populate_existing=True)).one_or_none()
            if job is None:
                continue
            reason = (f"lost its worker {job.worker} (no heartbeat for {timeout} s) on "
                      f"attempt {job.attempts} of {job.max_attempts}")
            if job.cancel_requested:
                transition(s, job, JobState.CANCELLED, expect={JobState.RUNNING},
                           error="cancelled")
            elif job.attempts >= job.max_attempts:
                transition(s, job, JobState.FAILED, expect={JobState.RUNNING}, error=reason)
            else:
                transition(s, job, JobState.QUEUED, expect={JobState.RUNNING}, error=reason)
            n += 1
    return n


def stalled(db: Database, settings: Settings, items: Sequence[RunPublic],
            trouble: str | None) -> None:
    """Say on each running run whose worker cannot report (or has not for a while) why,
    and which runs it trains with (its pack)."""
    running = [r for r in items if r.status == JobState.RUNNING]
    if not running:
        return
    with db.read() as s:
        rows = s.execute(sa.select(Job.run_id, Job.heartbeat_at, Job.pack_id).where(
            Job.run_id.in_([r.id for r in running]), Job.kind == JobKind.TRAIN,
            Job.state == JobState.RUNNING)).all()
        beats = {r.run_id: r.heartbeat_at for r in rows}
        packs = {r.run_id: r.pack_id for r in rows if r.pack_id is not None}
        mates: dict[int, list[int]] = {}
        if packs:
            for run_id, pack_id in s.execute(sa.select(Job.run_id, Job.pack_id).where(
                    Job.pack_id.in_(set(packs.values())), Job.state == JobState.RUNNING)
                    .order_by(Job.run_id)):
                mates.setdefault(int(pack_id or 0), []).append(int(run_id))
    for run in running:
        if run.id in packs:
            run.pack = mates.get(packs[run.id], [run.id])
    now = utcnow()
    late = 2 * settings.heartbeat_interval_s
    for run in running:
        beat = beats.get(run.id)
        silent = (now - beat).total_seconds() if beat is not None else 0.0
        if trouble is not None:
            run.stalled = f"the service cannot store its worker's reports: {trouble}"
        elif silent > late:
            run.stalled = f"no report from its worker {run.worker} for {silent:.0f} s"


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
