"""Evaluations by id, with their episodes; artifact downloads."""

from __future__ import annotations

from fastapi import APIRouter
from fastapi.responses import FileResponse

from backend.api.deps import CanRead, ServicesDep
from backend.api.params import PathId
from backend.schemas import EpisodePublic, EvaluationPublic
from backend.services import artifacts, evaluations

router = APIRouter(tags=["evaluations"])



@router.get("/api/evaluations/{evaluation_id}", dependencies=[CanRead])
def read_evaluation(evaluation_id: PathId, services: ServicesDep) -> EvaluationPublic:
    return evaluations.read(services.db, evaluation_id)


@router.get("/api/evaluations/{evaluation_id}/episodes", dependencies=[CanRead])
def evaluation_episodes(evaluation_id: PathId, services: ServicesDep) -> list[EpisodePublic]:
    return evaluations.episodes(services.db, evaluation_id)


@router.get("/api/artifacts/{artifact_id}", dependencies=[CanRead],
            response_class=FileResponse,
            responses={200: {"content": {"application/octet-stream": {}}}})
def download_artifact(artifact_id: PathId, services: ServicesDep) -> FileResponse:
    art, path = artifacts.locate(services.db, services.store, artifact_id)
    return FileResponse(path, media_type="application/octet-stream",
                        filename=art.name.rsplit("/", 1)[-1],
                        headers={"X-Checksum-Sha256": art.sha256})
