"""Liveness and a glance at the queue."""

from __future__ import annotations

from fastapi import APIRouter

from backend.api.deps import ServicesDep
from backend.models import JobState
from backend.schemas import Health
from backend.services import jobs

router = APIRouter(tags=["health"])


@router.get("/api/health")
def health(services: ServicesDep) -> Health:
    counts = jobs.queue_counts(services.db)
    return Health(
        status="ok", database=services.db.engine.dialect.name,
        schema_revision=services.schema_revision,
        queued_jobs=counts.get(JobState.QUEUED, 0), running_jobs=counts.get(JobState.RUNNING, 0),
    )
