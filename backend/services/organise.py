"""Organising runs and studies: names, tags and notes, archiving and restoring.

Nothing here touches what a run trained or measured; an archived run only drops out of
the default lists (``archived=include`` shows it again) until it is restored.
"""

from __future__ import annotations

from collections.abc import Iterable

import sqlalchemy as sa
from sqlalchemy.orm import Session

from backend.db import Database
from backend.errors import ConflictError, NotFoundError
from backend.models import Run, RunTag, Study, utcnow
from backend.schemas import RunPatch, RunPublic, StudyPatch, StudyPublic, TagChange
from backend.services import runs


def _set_tags(session: Session, run_id: int, tags: Iterable[str]) -> None:
    session.execute(sa.delete(RunTag).where(RunTag.run_id == run_id))
    for tag in dict.fromkeys(tags):
        session.add(RunTag(run_id=run_id, tag=tag))
    session.flush()


def patch_run(db: Database, run_id: int, body: RunPatch) -> RunPublic:
    with db.write() as s:
        run = runs.get_run(s, run_id)
        if body.name is not None:
            run.name = body.name or None
        if body.notes is not None:
            run.notes = body.notes or None
        if body.tags is not None:
            _set_tags(s, run_id, body.tags)
        s.flush()
    return runs.read_run(db, run_id)


def change_tags(db: Database, body: TagChange) -> list[RunPublic]:
    """Add then remove tags on every run named; all or none (a missing run: 404)."""
    ids = list(dict.fromkeys(body.run_ids))
    with db.write() as s:
        found = set(s.scalars(sa.select(Run.id).where(Run.id.in_(ids))))
        missing = [i for i in ids if i not in found]
        if missing:
            raise NotFoundError(f"run_ids: run {missing[0]} does not exist", field="run_ids")
        have = runs.tags_of(s, ids)
        remove = set(body.remove)
        for run_id in ids:
            tags = [t for t in [*have.get(run_id, []), *body.add] if t not in remove]
            if len(set(tags)) > 32:
                raise ConflictError(f"add: run {run_id} would have more than 32 tags",
                                    field="add")
            _set_tags(s, run_id, tags)
    page = runs.list_runs(db, archived="include", limit=len(ids), run_ids=ids)
    return page.items


def _study(session: Session, study_id: int) -> Study:
    study = session.get(Study, study_id)
    if study is None:
        raise NotFoundError(f"study {study_id} does not exist", field="study_id")
    return study


def patch_study(db: Database, study_id: int, body: StudyPatch) -> StudyPublic:
    with db.write() as s:
        study = _study(s, study_id)
        if body.name is not None:
            study.name = body.name
        if body.notes is not None:
            study.notes = body.notes or None
        if body.tags is not None:
            study.tags = list(dict.fromkeys(body.tags))
    return runs.get_study(db, study_id)


def _check_archivable(run: Run) -> None:
    if not run.status.terminal:
        raise ConflictError(f"run {run.id} is {run.status.value}: cancel it (or let it "
                            "finish) before archiving it", field="run_id")


def archive_run(db: Database, run_id: int, archived: bool) -> RunPublic:
    """Archive (hide) or restore one run; again on the same state changes nothing."""
    with db.write() as s:
        run = runs.get_run(s, run_id)
        if archived and run.archived_at is None:
            _check_archivable(run)
            run.archived_at = utcnow()
        elif not archived:
            run.archived_at = None
    return runs.read_run(db, run_id)


def archive_study(db: Database, study_id: int, archived: bool) -> StudyPublic:
    """Archive a study with all its runs (none may still be queued or running), or
    restore it with them."""
    with db.write() as s:
        study = _study(s, study_id)
        members = list(s.scalars(sa.select(Run).where(Run.study_id == study_id)
                                 .order_by(Run.id)))
        now = utcnow()
        if archived:
            for run in members:
                _check_archivable(run)
            study.archived_at = study.archived_at or now
            for run in members:
                run.archived_at = run.archived_at or now
        else:
            study.archived_at = None
            for run in members:
                run.archived_at = None
    return runs.get_study(db, study_id)
