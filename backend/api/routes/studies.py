"""Sweeps: one request creates tasks x architectures x seeds runs."""

from __future__ import annotations

from typing import Annotated

from fastapi import APIRouter, Path, Query

from backend.api.deps import Authorized, CanRead, ServicesDep
from backend.schemas import MAX_ID, Page, StudyCreate, StudyPublic
from backend.services import runs

router = APIRouter(prefix="/api/studies", tags=["studies"])


@router.post("", status_code=201, dependencies=[Authorized])
def create_study(body: StudyCreate, services: ServicesDep) -> StudyPublic:
    return runs.create_study(services.db, services.settings, body)


@router.get("", dependencies=[CanRead])
def list_studies(
    services: ServicesDep,
    offset: Annotated[int, Query(ge=0, le=10**9)] = 0,
    limit: Annotated[int, Query(ge=1, le=500)] = 50,
) -> Page[StudyPublic]:
    return runs.list_studies(services.db, offset, limit)


@router.get("/{study_id}", dependencies=[CanRead])
def read_study(study_id: Annotated[int, Path(ge=1, le=MAX_ID)],
               services: ServicesDep) -> StudyPublic:
    return runs.get_study(services.db, study_id)
