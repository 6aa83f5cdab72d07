"""Bundles: import runs from a bundle (``hddrl import``), export runs or a study as one
(``hddrl export``, the dashboard's "Download bundle"). Logic in ``services.bundles``."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated, Any

from fastapi import APIRouter, Query, Request
from fastapi.responses import FileResponse
from pydantic import Field
from starlette.background import BackgroundTask
from starlette.concurrency import run_in_threadpool

from backend.api.deps import Authorized, CanRead, ServicesDep
from backend.api.params import PathId
from backend.schemas import MAX_ID, ImportResult
from backend.services import bundles

router = APIRouter(tags=["bundles"])

_TAR: dict[int | str, dict[str, Any]] = {200: {"content": {"application/x-tar": {}}}}


@router.put("/api/imports", dependencies=[Authorized],
            openapi_extra={"requestBody": {"required": True, "content": {
                "application/x-tar": {"schema": {"type": "string", "format": "binary"}}}}})
async def import_bundle(request: Request, services: ServicesDep) -> ImportResult:
    """Import the runs of the bundle in the body (``worker.run.bundle`` format). A run that
    is here already is named, not stored twice; a bad bundle is refused whole (422)."""
    tmp, _size, _sha = await services.store.receive(request.stream(),
                                                    services.settings.max_artifact_bytes)
    try:
        return await run_in_threadpool(
            bundles.import_bundle, services.db, services.store, services.keys, tmp,
            max_attempts=services.settings.max_attempts)
    finally:
        tmp.unlink(missing_ok=True)


def _send(services: ServicesDep, request: Request, name: str, run_ids: list[int],
          study_id: int | None) -> FileResponse:
    tmp_dir = services.store.root / "tmp"
    tmp_dir.mkdir(parents=True, exist_ok=True)
    out = tmp_dir / f"export-{id(request)}-{name}"
    bundles.export_bundle(services.db, services.store, out, run_ids=run_ids,
                          study_id=study_id, service=str(request.base_url).rstrip("/"))
    return FileResponse(out, media_type="application/x-tar", filename=name,
                        background=BackgroundTask(Path.unlink, out, missing_ok=True))


@router.get("/api/runs/{run_id}/bundle", dependencies=[CanRead], response_class=FileResponse,
            responses=_TAR)
def export_run(run_id: PathId, request: Request, services: ServicesDep) -> FileResponse:
    """The run (and the transfer source it loads) as a bundle."""
    return _send(services, request, f"run-{run_id}.tar", [run_id], None)


@router.get("/api/studies/{study_id}/bundle", dependencies=[CanRead],
            response_class=FileResponse, responses=_TAR)
def export_study(study_id: PathId, request: Request, services: ServicesDep) -> FileResponse:
    """Every run of the study, with evaluations and replays, as a bundle."""
    return _send(services, request, f"study-{study_id}.tar", [], study_id)


@router.get("/api/bundle", dependencies=[CanRead], response_class=FileResponse,
            responses=_TAR)
def export_runs(request: Request, services: ServicesDep,
                run: Annotated[list[Annotated[int, Field(ge=1, le=MAX_ID)]],
                               Query(min_length=1, max_length=1000)]) -> FileResponse:
    """Several runs as one bundle (``?run=1&run=2``)."""
    return _send(services, request, "runs.tar", list(dict.fromkeys(run)), None)
