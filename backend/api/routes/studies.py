"""Sweeps: one request creates tasks x architectures x seeds runs."""

from __future__ import annotations

from fastapi import APIRouter

from backend.api.deps import Authorized, CanRead, ServicesDep
from backend.api.params import Limit, Offset, PathId
from backend.schemas import Page, StudyCreate, StudyPublic
from backend.services import runs

router = APIRouter(prefix="/api/studies", tags=["studies"])


@router.post("", status_code=201, dependencies=[Authorized])
def create_study(body: StudyCreate, services: ServicesDep) -> StudyPublic:
    return runs.create_study(services.db, services.settings, body)


@router.get("", dependencies=[CanRead])
def list_studies(
    services: ServicesDep,
    offset: Offset = 0,
    limit: Limit = 50,
) -> Page[StudyPublic]:
    return runs.list_studies(services.db, offset, limit)


@router.get("/{study_id}", dependencies=[CanRead])
def read_study(study_id: PathId, services: ServicesDep) -> StudyPublic:
    return runs.get_study(services.db, study_id)
