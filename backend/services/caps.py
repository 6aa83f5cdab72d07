"""How many jobs of a kind may be queued or running, in all and per run (the operator's
``HDDRL_MAX_ACTIVE_*`` settings); a request past a cap gets 429 naming the field.

Counted inside the request's write transaction: exact on SQLite (one writer at a time); on
PostgreSQL two requests at the same moment may pass one cap by one job each.
"""

from __future__ import annotations

from typing import Any, Final

import sqlalchemy as sa
from sqlalchemy.orm import Session

from backend.errors import QueueFullError
from backend.models import Evaluation, Job, JobKind, JobState
from backend.settings import Settings

ACTIVE: Final = (JobState.QUEUED, JobState.RUNNING)
WATCH_PURPOSE: Final = "watch"
"""``Evaluation.config["purpose"]`` of the rollouts a watch queued."""


def is_watch_rollout(config: dict[str, Any] | None) -> bool:
    """An evaluation a watch queued: one episode or a few, not a result to compare."""
    return (config or {}).get("purpose") == WATCH_PURPOSE




def _count(session: Session, kind: JobKind, run_id: int | None = None) -> int:
    conds = [Job.kind == kind, Job.state.in_(ACTIVE)]
    if run_id is not None:
        conds.append(Job.run_id == run_id)
    return int(session.scalar(sa.select(sa.func.count()).select_from(Job).where(*conds)) or 0)


def _watch_rollouts(session: Session, run_id: int | None = None) -> int:
    conds = [Job.kind == JobKind.EVALUATE, Job.state.in_(ACTIVE)]
    if run_id is not None:
        conds.append(Job.run_id == run_id)
    configs = session.scalars(sa.select(Evaluation.config).join(
        Job, Job.evaluation_id == Evaluation.id).where(*conds))
    return sum(1 for c in configs if is_watch_rollout(c))


def _refuse(what: str, have: int, adding: int, cap: int, setting: str, field: str) -> None:
    if have + adding > cap:
        raise QueueFullError(
            f"{field}: {what} already has {have} queued or running (at most {cap}; "
            f"HDDRL_{setting.upper()}); wait for some to finish or cancel some",
            field=field)


def check_training(session: Session, settings: Settings, adding: int, field: str) -> None:
    _refuse("the queue", _count(session, JobKind.TRAIN), adding,
            settings.max_active_training, "max_active_training", field)


def check_evaluations(session: Session, settings: Settings, run_id: int, adding: int,
                      field: str = "conditions") -> None:
    watch_all = _watch_rollouts(session)
    watch_run = _watch_rollouts(session, run_id)
    _refuse("the queue", _count(session, JobKind.EVALUATE) - watch_all, adding,
            settings.max_active_evaluations, "max_active_evaluations", field)
    _refuse(f"run {run_id}", _count(session, JobKind.EVALUATE, run_id) - watch_run, adding,
            settings.max_active_evaluations_per_run, "max_active_evaluations_per_run", field)


def check_watch_rollout(session: Session, settings: Settings, run_id: int) -> None:
    _refuse("the queue (watch rollouts)", _watch_rollouts(session), 1,
            settings.max_active_watch_rollouts, "max_active_watch_rollouts", "runs")
    _refuse(f"run {run_id} (watch rollouts)", _watch_rollouts(session, run_id), 1,
            settings.max_active_watch_rollouts_per_run, "max_active_watch_rollouts_per_run",
            "runs")


def check_video(session: Session, settings: Settings, run_id: int) -> None:
    _refuse("the queue (videos)", _count(session, JobKind.VIDEO), 1,
            settings.max_active_videos, "max_active_videos", "replay_ids")
    _refuse(f"run {run_id} (videos)", _count(session, JobKind.VIDEO, run_id), 1,
            settings.max_active_videos_per_run, "max_active_videos_per_run", "replay_ids")
