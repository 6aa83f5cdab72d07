"""The queue: every job, cancel of any job, priorities."""

from __future__ import annotations

from typing import Annotated

from fastapi import APIRouter, Query

from backend.api.deps import Authorized, CanRead, ServicesDep
from backend.api.params import Limit, Offset, PathId, QueryId
from backend.models import JobKind, JobState
from backend.schemas import JobPatch, Page, QueueJob
from backend.services import queue

router = APIRouter(prefix="/api/jobs", tags=["jobs"])


@router.get("", dependencies=[CanRead])
def list_jobs(
    services: ServicesDep,
    state: Annotated[list[JobState] | None, Query(
        max_length=5, description="default: queued and running")] = None,
    kind: JobKind | None = None,
    run: QueryId = None,
    offset: Offset = 0,
    limit: Limit = 100,
) -> Page[QueueJob]:
    """Running jobs first, then the queued ones in the order workers will claim them
    (``position``), then ended ones, newest first."""
    return queue.list_queue(services.db, services.settings, states=state, kind=kind,
                            run_id=run, offset=offset, limit=limit)


@router.get("/{job_id}", dependencies=[CanRead])
def read_job(job_id: PathId, services: ServicesDep) -> QueueJob:
    return queue.read_job(services.db, services.settings, job_id)


@router.patch("/{job_id}", dependencies=[Authorized])
def patch_job(job_id: PathId, body: JobPatch, services: ServicesDep) -> QueueJob:
    """A queued job's priority (higher is claimed first)."""
    return queue.set_priority(services.db, services.settings, job_id, body)


@router.post("/{job_id}/cancel", dependencies=[Authorized])
def cancel_job(job_id: PathId, services: ServicesDep) -> QueueJob:
    """Cancel any queued or running job (training keeps its last checkpoint; an evaluation
    or video leaves nothing half-written)."""
    return queue.cancel_job(services.db, services.settings, job_id)
