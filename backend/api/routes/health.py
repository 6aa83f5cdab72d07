"""Liveness and a glance at the queue."""

from __future__ import annotations

from typing import Literal

from fastapi import APIRouter, Request, Response
from pydantic import BaseModel

from backend.api.deps import Credentials, ServicesDep, token_scope
from backend.errors import UnauthorizedError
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


class TokenCheck(BaseModel):
    scope: Literal["full", "read"]
    """full: the token allows everything; read: reads only (the viewer's token)."""
    viewer_token: str
    """The read-only token: what the dashboard hands the 3D viewer (which only reads), so
    the full token never leaves the dashboard's origin."""


@router.get("/api/auth")
def check_token(request: Request, response: Response, services: ServicesDep,
                _creds: Credentials) -> TokenCheck:
    """Whether the bearer token is valid, and for what. Never open without one (not even
    locally): the viewer asks here before it shows a browser anything."""
    scope = token_scope(request, services)
    if scope is None:
        raise UnauthorizedError()
    response.headers["Cache-Control"] = "no-store"
    return TokenCheck(scope=scope, viewer_token=services.read_token)  # type: ignore[arg-type]
