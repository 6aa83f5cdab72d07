"""The worker protocol: claim, heartbeat, metric batches, artifact uploads, finish.

Every call names the lease the claim handed out; a worker that lost its job gets 409.
"""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

from fastapi import APIRouter, Header, Query, Request, Response
from fastapi import Path as PathParam
from starlette.concurrency import run_in_threadpool

from backend.api.deps import Authorized, ServicesDep
from backend.models import ArtifactKind
from backend.schemas import (
    MAX_ID,
    ArtifactPublic,
    ClaimedJob,
    ClaimedPack,
    ClaimPackRequest,
    ClaimRequest,
    Finish,
    Heartbeat,
    HeartbeatReply,
    JobPublic,
    Lease,
    MetricAppendResult,
    MetricBatch,
)
from backend.services import artifacts, jobs, metrics
from worker.service.protocol import VideoProgress

router = APIRouter(prefix="/api/worker", tags=["worker"], dependencies=[Authorized])

JobId = Annotated[int, PathParam(ge=1, le=MAX_ID)]


@router.post("/claim", response_model=None,
             responses={200: {"model": ClaimedJob}, 204: {"description": "no job"}})
def claim(body: ClaimRequest, services: ServicesDep) -> ClaimedJob | Response:
    services.workers.saw(body.worker)
    trouble = services.trouble.recent(services.settings.heartbeat_timeout_s)
    got = jobs.claim(services.db, services.settings, body.worker, recover=trouble is None)
    return got[0] if got else Response(status_code=204)


@router.post("/claim-pack", response_model=None,
             responses={200: {"model": ClaimedPack}, 204: {"description": "no job"}})
def claim_pack(body: ClaimPackRequest, services: ServicesDep) -> ClaimedPack | Response:
    """The oldest claimable job and up to ``max_jobs - 1`` queued train jobs whose runs
    differ from its run only in their seeds, each with its own lease."""
    services.workers.saw(body.worker)
    trouble = services.trouble.recent(services.settings.heartbeat_timeout_s)
    got = jobs.claim(services.db, services.settings, body.worker, body.max_jobs,
                     recover=trouble is None)
    return ClaimedPack(jobs=got) if got else Response(status_code=204)


@router.post("/jobs/{job_id}/heartbeat")
def heartbeat(job_id: JobId, body: Heartbeat, services: ServicesDep) -> HeartbeatReply:
    return HeartbeatReply(cancel=jobs.heartbeat(services.db, job_id, body.lease, body.steps))


@router.post("/jobs/{job_id}/metrics")
def append_metrics(job_id: JobId, body: MetricBatch, services: ServicesDep) -> MetricAppendResult:
    received, inserted = metrics.append(services.db, services.keys, job_id, body.lease,
                                        body.records,
                                        services.settings.max_metric_keys_per_run)
    return MetricAppendResult(received=received, inserted=inserted)


@router.put("/jobs/{job_id}/artifacts/{name:path}", status_code=201,
            openapi_extra={"requestBody": {"required": True, "content": {
                "application/octet-stream": {"schema": {"type": "string",
                                                        "format": "binary"}}}}})
async def upload_artifact(
    job_id: JobId,
    name: Annotated[str, PathParam(max_length=400, pattern=artifacts.ARTIFACT_NAME)],
    request: Request,
    services: ServicesDep,
    x_lease: Annotated[Lease, Header()],
    kind: ArtifactKind = ArtifactKind.FILE,
    step: Annotated[int | None, Query(ge=0, le=10**12)] = None,
) -> ArtifactPublic:
    """Stream a file of the job's run (its path in the run directory is ``name``)."""
    artifacts.check_name(name)
    await run_in_threadpool(_held, services, job_id, x_lease, name)
    tmp, size, sha = await services.store.receive(request.stream(),
                                                  services.settings.max_artifact_bytes)
    try:
        return await run_in_threadpool(_commit, services, job_id, x_lease, tmp, name, kind,
                                       size, sha, step)
    finally:
        tmp.unlink(missing_ok=True)


def _held(services: ServicesDep, job_id: int, lease: str, name: str) -> JobPublic:
    with services.db.read() as s:
        job = jobs.held_job(s, job_id, lease)
        artifacts.check_tree(s, job.run_id, name)  # before a large body is read, not after
        return jobs.public(job)


def _commit(services: ServicesDep, job_id: int, lease: str, tmp: Path, name: str,
            kind: ArtifactKind, size: int, sha: str, step: int | None) -> ArtifactPublic:
    return jobs.store_artifact(services.db, services.store, job_id, lease, tmp, name, kind,
                               size, sha, step)


@router.post("/jobs/{job_id}/progress", status_code=204)
def video_progress(job_id: JobId, body: VideoProgress, services: ServicesDep) -> None:
    """How many frames of a video job are rendered (shown while it renders)."""
    jobs.video_progress(services.db, job_id, body)


@router.post("/jobs/{job_id}/finish")
def finish(job_id: JobId, body: Finish, services: ServicesDep) -> JobPublic:
    return jobs.finish(services.db, job_id, body)
