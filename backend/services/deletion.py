"""Deleting runs and studies with everything they own, and collecting orphaned files.

A delete removes a run's jobs, metrics, evaluations (cells, episodes, summaries), videos,
artifacts and tags in one transaction, then the files no remaining record refers to. It
is refused, with the reason, while a run is queued or running (cancel it first), while
another run takes its low level (``llc_from``), or while a video of another run that draws
one of its replays is still queued or rendering. Content that another run's artifact also
holds (the store is content-addressed) stays; a watch that showed the run says it is gone.
``dry_run`` answers what a delete would remove and free, and removes nothing: the
dashboard's confirmation shows it.
"""

from __future__ import annotations

import shutil
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path

import sqlalchemy as sa
from sqlalchemy.orm import Session

from backend.db import Database
from backend.errors import ConflictError, NotFoundError
from backend.models import (
    Artifact,
    CurveRollup,
    Evaluation,
    EvaluationCell,
    EvaluationEpisode,
    EvaluationSummary,
    Job,
    JobState,
    MetricPoint,
    Run,
    RunTag,
    Study,
    Video,
)
from backend.schemas import DeleteReport
from backend.services.artifacts import ArtifactStore
from backend.services.runs import get_run

ACTIVE = (JobState.QUEUED, JobState.RUNNING)


@dataclass
class _Plan:
    runs: list[int]
    studies: list[int]
    freed: set[str] = field(default_factory=set)
    """Blob hashes no other record refers to."""
    report: DeleteReport | None = None


def _check(s: Session, runs: Sequence[Run]) -> None:
    ids = {r.id for r in runs}
    for run in runs:
        if not run.status.terminal:
            raise ConflictError(f"run {run.id} is {run.status.value}: cancel it first; a "
                                "queued or running run is never deleted", field="run_id")
    users = s.execute(sa.select(Run.id, Run.llc_from_run_id).where(
        Run.llc_from_run_id.in_(ids), Run.id.not_in(ids)).order_by(Run.id)).all()
    if users:
        uses = ", ".join(f"run {u} takes its low level from run {src}" for u, src in users[:5])
        raise ConflictError(f"run_id: {uses}; delete those first (or keep this one)",
                            field="run_id")
    replay_ids = set(s.scalars(sa.select(Artifact.id).where(Artifact.run_id.in_(ids))))
    for video in s.scalars(sa.select(Video).where(Video.run_id.not_in(ids),
                                                  Video.status.in_(ACTIVE))):
        shared = replay_ids & set(video.replay_ids)
        if shared:
            raise ConflictError(f"run_id: video {video.id} ({video.status.value}) draws "
                                f"replay {min(shared)} of it; cancel the video first",
                                field="run_id")


def _plan(s: Session, runs: Sequence[Run], studies: Sequence[int], dry_run: bool) -> _Plan:
    _check(s, runs)
    ids = [r.id for r in runs]
    plan = _Plan(runs=ids, studies=list(studies))
    arts = s.execute(sa.select(Artifact.sha256, Artifact.size).where(
        Artifact.run_id.in_(ids))).all()
    shas = {sha for sha, _ in arts}
    elsewhere = set(s.scalars(sa.select(Artifact.sha256).where(
        Artifact.sha256.in_(shas), Artifact.run_id.not_in(ids)).distinct())) if shas else set()
    size_of = dict(arts)
    plan.freed = shas - elsewhere
    ev_ids = list(s.scalars(sa.select(Evaluation.id).where(Evaluation.run_id.in_(ids))))

    def count(model: type, *conds: sa.ColumnElement[bool]) -> int:
        return int(s.scalar(sa.select(sa.func.count()).select_from(model).where(*conds)) or 0)

    plan.report = DeleteReport(
        deleted=not dry_run, runs=ids, studies=list(studies), evaluations=len(ev_ids),
        videos=count(Video, Video.run_id.in_(ids)), artifacts=len(arts),
        metric_points=count(MetricPoint, MetricPoint.run_id.in_(ids)),
        bytes_freed=sum(int(size_of[h]) for h in plan.freed),
        bytes_kept=sum(int(size_of[h]) for h in elsewhere))
    return plan


def _remove_rows(s: Session, plan: _Plan) -> None:
    ids = plan.runs
    ev_ids = sa.select(Evaluation.id).where(Evaluation.run_id.in_(ids)).scalar_subquery()
    s.execute(sa.delete(Job).where(Job.run_id.in_(ids)))
    s.execute(sa.delete(Video).where(Video.run_id.in_(ids)))
    s.execute(sa.delete(Artifact).where(Artifact.run_id.in_(ids)))
    for model in (EvaluationEpisode, EvaluationCell, EvaluationSummary):
        s.execute(sa.delete(model).where(model.evaluation_id.in_(ev_ids)))
    s.execute(sa.delete(Evaluation).where(Evaluation.run_id.in_(ids)))
    s.execute(sa.delete(MetricPoint).where(MetricPoint.run_id.in_(ids)))
    s.execute(sa.delete(CurveRollup).where(CurveRollup.run_id.in_(ids)))
    s.execute(sa.delete(RunTag).where(RunTag.run_id.in_(ids)))
    s.execute(sa.update(Run).where(Run.id.in_(ids)).values(llc_from_run_id=None))
    s.execute(sa.delete(Run).where(Run.id.in_(ids)))
    if plan.studies:
        s.execute(sa.delete(Study).where(Study.id.in_(plan.studies)))
    s.flush()


def _remove_files(db: Database, store: ArtifactStore, plan: _Plan) -> None:
    """Blobs of the deleted records that nothing refers to now (checked again, in a write
    transaction, so an upload of the same content that committed meanwhile keeps its file),
    and the run directories of stores from before content addressing."""
    if plan.freed:
        with db.write() as s:
            used = set(s.scalars(sa.select(Artifact.sha256).where(
                Artifact.sha256.in_(plan.freed)).distinct()))
            for sha in plan.freed - used:
                store.blob(sha).unlink(missing_ok=True)
    for run_id in plan.runs:
        legacy = store.root / f"run-{run_id}"
        if legacy.is_dir():
            shutil.rmtree(legacy, ignore_errors=True)


def delete_run(db: Database, store: ArtifactStore, run_id: int,
               dry_run: bool = False) -> DeleteReport:
    with db.write() as s:
        run = s.scalars(sa.select(Run).where(Run.id == run_id).with_for_update()).one_or_none()
        if run is None:
            get_run(s, run_id)  # the 404
        assert run is not None
        plan = _plan(s, [run], [], dry_run)
        if not dry_run:
            _remove_rows(s, plan)
    if not dry_run:
        _remove_files(db, store, plan)
    assert plan.report is not None
    return plan.report


def delete_study(db: Database, store: ArtifactStore, study_id: int,
                 dry_run: bool = False) -> DeleteReport:
    """The study and all its runs (all of them, or none)."""
    with db.write() as s:
        if s.get(Study, study_id) is None:
            raise NotFoundError(f"study {study_id} does not exist", field="study_id")
        members = list(s.scalars(sa.select(Run).where(Run.study_id == study_id)
                                 .order_by(Run.id).with_for_update()))
        try:
            plan = _plan(s, members, [study_id], dry_run)
        except ConflictError as exc:
            raise ConflictError(exc.message.replace("run_id:", "study_id:"),
                                field="study_id") from None
        if not dry_run:
            _remove_rows(s, plan)
    if not dry_run:
        _remove_files(db, store, plan)
    assert plan.report is not None
    return plan.report


# ---------------------------------------------------------------------------- gc


@dataclass(frozen=True)
class Orphan:
    path: Path
    size: int


def orphans(db: Database, store: ArtifactStore, min_age_s: float) -> list[Orphan]:
    """Files of the store no record refers to, older than ``min_age_s`` (younger ones may
    belong to an upload whose transaction is still open): blobs, stale upload files, and
    old-layout run directories of runs that no longer exist."""
    import time

    cutoff = time.time() - min_age_s
    found: list[Orphan] = []

    def add(path: Path) -> None:
        try:
            st = path.stat()
        except FileNotFoundError:
            return
        if st.st_mtime < cutoff:
            found.append(Orphan(path, st.st_size))

    tmp = store.root / "tmp"
    for path in sorted(tmp.glob("upload-*")) if tmp.is_dir() else ():
        add(path)
    with db.read() as s:
        used = set(s.scalars(sa.select(Artifact.sha256).distinct()))
        runs = set(s.scalars(sa.select(Run.id)))
    blobs = store.root / "blobs"
    for path in sorted(blobs.glob("*/*")) if blobs.is_dir() else ():
        if path.is_file() and path.name not in used:
            add(path)
    for path in sorted(store.root.glob("run-*")):
        suffix = path.name.removeprefix("run-")
        if path.is_dir() and suffix.isdigit() and int(suffix) not in runs:
            for f in sorted(p for p in path.rglob("*") if p.is_file()):
                add(f)
    return found


def collect(db: Database, store: ArtifactStore, min_age_s: float,
            dry_run: bool) -> list[Orphan]:
    """The orphans (see :func:`orphans`); removed unless ``dry_run``."""
    found = orphans(db, store, min_age_s)
    if not dry_run:
        with db.write() as s:  # a blob that an upload committed meanwhile stays
            used = set(s.scalars(sa.select(Artifact.sha256).distinct()))
            for o in found:
                if o.path.parent.parent.name == "blobs" and o.path.name in used:
                    continue
                o.path.unlink(missing_ok=True)
    return found

