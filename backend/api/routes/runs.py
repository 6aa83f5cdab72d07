"""Runs: create, list, read, cancel, and their metrics, evaluations, jobs and artifacts."""

from __future__ import annotations

from typing import Annotated

from fastapi import APIRouter, Query

from backend.api.deps import Authorized, CanRead, ServicesDep
from backend.api.errors import SafeJSONResponse
from backend.api.params import Limit, Offset, PathId, QueryId
from backend.errors import InvalidInputError
from backend.models import ArtifactKind, JobState
from backend.schemas import (
    ArchCode,
    ArtifactPublic,
    EvaluationCreate,
    EvaluationPublic,
    JobPublic,
    Page,
    RunCreate,
    RunPublic,
    Series,
)
from backend.services import artifacts, evaluations, jobs, metrics, runs

router = APIRouter(prefix="/api/runs", tags=["runs"])

RunId = PathId
MAX_KEYS = 100


@router.post("", status_code=201, dependencies=[Authorized])
def create_run(body: RunCreate, services: ServicesDep) -> RunPublic:
    return runs.create_run(services.db, services.settings, body)


@router.get("", dependencies=[CanRead])
def list_runs(
    services: ServicesDep,
    task: Annotated[int | None, Query(ge=1, le=3)] = None,
    arch: ArchCode | None = None,
    status: JobState | None = None,
    study: QueryId = None,
    offset: Offset = 0,
    limit: Limit = 50,
) -> Page[RunPublic]:
    page = runs.list_runs(services.db, task=task, arch=arch, status=status, study=study,
                          offset=offset, limit=limit)
    jobs.stalled(services.db, services.settings, page.items, _trouble(services))
    return page


def _trouble(services: ServicesDep) -> str | None:
    return services.trouble.recent(services.settings.heartbeat_timeout_s)


@router.get("/{run_id}", dependencies=[CanRead])
def read_run(run_id: RunId, services: ServicesDep) -> RunPublic:
    run = runs.read_run(services.db, run_id)
    jobs.stalled(services.db, services.settings, [run], _trouble(services))
    return run


@router.post("/{run_id}/cancel", dependencies=[Authorized])
def cancel_run(run_id: RunId, services: ServicesDep) -> RunPublic:
    return jobs.cancel_run(services.db, run_id)


@router.get("/{run_id}/jobs", dependencies=[CanRead])
def run_jobs(run_id: RunId, services: ServicesDep) -> list[JobPublic]:
    return jobs.list_jobs(services.db, run_id)


@router.get("/{run_id}/metric-keys", dependencies=[CanRead])
def metric_keys(run_id: RunId, services: ServicesDep) -> list[str]:
    return metrics.list_keys(services.db, run_id)


@router.get("/{run_id}/metrics", dependencies=[CanRead], response_model=dict[str, Series])
def run_metrics(
    run_id: RunId,
    services: ServicesDep,
    keys: Annotated[list[str] | None, Query(max_length=MAX_KEYS,
                                            description="repeat or comma-separate")] = None,
    max_points: Annotated[int | None, Query(ge=3, le=100_000)] = None,
) -> SafeJSONResponse:
    """Curves in step order; ``max_points`` downsamples each, keeping its shape (LTTB)."""
    names = [k for raw in (keys or []) for k in raw.split(",") if k]
    if not names:
        names = metrics.list_keys(services.db, run_id)
    if len(names) > MAX_KEYS:
        raise InvalidInputError(f"keys: at most {MAX_KEYS} keys per request", field="keys")
    if any(len(n) > 200 for n in names):
        raise InvalidInputError("keys: a metric name has at most 200 characters", field="keys")
    # Serialized here, not validated again against the response model: curves are big.
    return SafeJSONResponse(metrics.curves(services.db, services.keys, run_id,
                                           list(dict.fromkeys(names)), max_points))


@router.post("/{run_id}/evaluations", status_code=201, dependencies=[Authorized])
def create_evaluation(run_id: RunId, body: EvaluationCreate,
                      services: ServicesDep) -> EvaluationPublic:
    return evaluations.create(services.db, services.settings, run_id, body)


@router.get("/{run_id}/evaluations", dependencies=[CanRead])
def list_evaluations(run_id: RunId, services: ServicesDep) -> list[EvaluationPublic]:
    return evaluations.list_for_run(services.db, run_id)


@router.get("/{run_id}/artifacts", dependencies=[CanRead])
def list_artifacts(
    run_id: RunId, services: ServicesDep, kind: ArtifactKind | None = None,
    evaluation: QueryId = None,
) -> list[ArtifactPublic]:
    return artifacts.list_for_run(services.db, run_id, kind, evaluation)
