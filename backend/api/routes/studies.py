"""Sweeps: one request creates tasks x architectures x seeds runs."""

from __future__ import annotations

from typing import Annotated

from fastapi import APIRouter, Query

from backend.api.deps import Authorized, CanRead, ServicesDep
from backend.api.params import Limit, Offset, PathId
from backend.schemas import DeleteReport, Page, StudyCreate, StudyPatch, StudyPublic
from backend.services import deletion, organise, runs
from backend.services.runs import ArchivedFilter

router = APIRouter(prefix="/api/studies", tags=["studies"])


@router.post("", status_code=201, dependencies=[Authorized])
def create_study(body: StudyCreate, services: ServicesDep) -> StudyPublic:
    return runs.create_study(services.db, services.settings, body)


@router.get("", dependencies=[CanRead])
def list_studies(
    services: ServicesDep,
    offset: Offset = 0,
    limit: Limit = 50,
    archived: ArchivedFilter = "exclude",
) -> Page[StudyPublic]:
    return runs.list_studies(services.db, offset, limit, archived)


@router.get("/{study_id}", dependencies=[CanRead])
def read_study(study_id: PathId, services: ServicesDep) -> StudyPublic:
    return runs.get_study(services.db, study_id)


@router.patch("/{study_id}", dependencies=[Authorized])
def patch_study(study_id: PathId, body: StudyPatch, services: ServicesDep) -> StudyPublic:
    return organise.patch_study(services.db, study_id, body)


@router.delete("/{study_id}", dependencies=[Authorized])
def delete_study(study_id: PathId, services: ServicesDep,
                 dry_run: Annotated[bool, Query()] = False) -> DeleteReport:
    """Delete a study with all its runs (none may be queued or running)."""
    return deletion.delete_study(services.db, services.store, study_id, dry_run)


@router.post("/{study_id}/archive", dependencies=[Authorized])
def archive_study(study_id: PathId, services: ServicesDep) -> StudyPublic:
    return organise.archive_study(services.db, study_id, archived=True)


@router.post("/{study_id}/restore", dependencies=[Authorized])
def restore_study(study_id: PathId, services: ServicesDep) -> StudyPublic:
    return organise.archive_study(services.db, study_id, archived=False)
