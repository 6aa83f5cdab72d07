"""Runs: create, list, read, cancel, and their metrics, evaluations, jobs and artifacts."""

from __future__ import annotations

from typing import Annotated

from fastapi import APIRouter, Query
from pydantic import Field, StringConstraints

from backend.api.deps import Authorized, CanRead, ServicesDep
from backend.api.errors import SafeJSONResponse
from backend.api.params import Limit, Offset, PathId, QueryId
from backend.errors import InvalidInputError
from backend.models import ArtifactKind, JobState
from backend.schemas import (
    MAX_ID,
    MAX_TAGS,
    ArchCode,
    ArtifactPublic,
    DeleteReport,
    EvaluationCreate,
    EvaluationPublic,
    JobPublic,
    Page,
    ResumeRequest,
    RunCreate,
    RunPatch,
    RunPublic,
    Series,
    TagChange,
)
from backend.services import (
    artifacts,
    deletion,
    evaluations,
    filters,
    jobs,
    metrics,
    organise,
    queue,
    runs,
)
from backend.services.runs import ArchivedFilter

router = APIRouter(prefix="/api/runs", tags=["runs"])

RunId = PathId
MAX_KEYS = 100
_NAME = r"[A-Za-z0-9_./:<>\[\]-]{1,200}"
TagList = Annotated[str, Field(json_schema_extra={
    "pattern": rf"^[^,]{{0,64}}(,[^,]{{0,64}}){{0,{MAX_TAGS - 1}}}$"})]
"""Up to MAX_TAGS tags of at most 64 characters each, comma-separated (checked by
:func:`list_runs`, whose message says so in words)."""
KeyList = Annotated[str, StringConstraints(pattern=rf"^{_NAME}(,{_NAME})*,?$")]
"""Metric names (``MetricName``), comma-separated."""


@router.post("", status_code=201, dependencies=[Authorized])
def create_run(body: RunCreate, services: ServicesDep) -> RunPublic:
    return runs.create_run(services.db, services.settings, body)


@router.get("", dependencies=[CanRead])
def list_runs(
    services: ServicesDep,
    task: Annotated[int | None, Query(ge=1, le=3)] = None,
    arch: ArchCode | None = None,
    status: Annotated[list[JobState] | None, Query(
        max_length=len(JobState), description="runs in any of these states (repeat)")] = None,
    study: QueryId = None,
    offset: Offset = 0,
    limit: Limit = 50,
    tag: Annotated[list[TagList] | None, Query(
        max_length=MAX_TAGS, description="runs with every one of these tags (repeat or "
                                         "comma-separate)")] = None,
    q: Annotated[str | None, Query(max_length=200,
                                   description="text in the name or the notes")] = None,
    config: Annotated[list[filters.FilterText] | None, Query(
        max_length=filters.MAX_FILTERS,
        description="config filters such as 'lr < 1e-4' or 'n_envs = 8' (repeat; all hold)",
    )] = None,
    archived: Annotated[ArchivedFilter, Query(
        description="exclude (default): archived runs are left out; include; only")
    ] = "exclude",
    ids: Annotated[list[Annotated[int, Field(ge=1, le=MAX_ID)]] | None, Query(
        max_length=500, description="only these runs")] = None,
) -> Page[RunPublic]:
    # Each value as TagList says; the tags are those values' parts, deduplicated.
    if any(len(parts := raw.split(",")) > MAX_TAGS or any(len(p) > 64 for p in parts)
           for raw in tag or []):
        raise InvalidInputError(f"tag: at most {MAX_TAGS} tags of at most 64 characters "
                                "in one value", field="tag")
    tags = list(dict.fromkeys(t.strip() for raw in (tag or []) for t in raw.split(",")
                              if t.strip()))
    page = runs.list_runs(services.db, task=task, arch=arch, statuses=status, study=study,
                          offset=offset, limit=limit, tags=tags, q=q,
                          config=filters.parse(config or []), archived=archived,
                          run_ids=ids)
    jobs.stalled(services.db, services.settings, page.items, _trouble(services))
    return page


def _trouble(services: ServicesDep) -> str | None:
    return services.trouble.recent(services.settings.heartbeat_timeout_s)


@router.get("/{run_id}", dependencies=[CanRead])
def read_run(run_id: RunId, services: ServicesDep) -> RunPublic:
    run = runs.read_run(services.db, run_id)
    jobs.stalled(services.db, services.settings, [run], _trouble(services))
    return run


@router.post("/tags", dependencies=[Authorized])
def change_tags(body: TagChange, services: ServicesDep) -> list[RunPublic]:
    """Add and remove tags on several runs at once."""
    return organise.change_tags(services.db, body)


@router.patch("/{run_id}", dependencies=[Authorized])
def patch_run(run_id: RunId, body: RunPatch, services: ServicesDep) -> RunPublic:
    """Change the name, tags or notes (fields left out stay as they are)."""
    return organise.patch_run(services.db, run_id, body)


@router.delete("/{run_id}", dependencies=[Authorized])
def delete_run(run_id: RunId, services: ServicesDep,
               dry_run: Annotated[bool, Query(description="say what would go; delete "
                                                          "nothing")] = False) -> DeleteReport:
    """Delete an ended run with its metrics, evaluations, replays, videos and artifacts."""
    return deletion.delete_run(services.db, services.store, run_id, dry_run)


@router.post("/{run_id}/cancel", dependencies=[Authorized])
def cancel_run(run_id: RunId, services: ServicesDep) -> RunPublic:
    return jobs.cancel_run(services.db, run_id)


@router.post("/{run_id}/resume", dependencies=[Authorized])
def resume_run(run_id: RunId, services: ServicesDep,
               body: ResumeRequest | None = None) -> RunPublic:
    """Train a failed, cancelled or finished run again from its last checkpoint (a
    finished one needs a larger ``total_steps``)."""
    return queue.resume_run(services.db, services.settings, run_id, body or ResumeRequest())


@router.post("/{run_id}/archive", dependencies=[Authorized])
def archive_run(run_id: RunId, services: ServicesDep) -> RunPublic:
    return organise.archive_run(services.db, run_id, archived=True)


@router.post("/{run_id}/restore", dependencies=[Authorized])
def restore_run(run_id: RunId, services: ServicesDep) -> RunPublic:
    return organise.archive_run(services.db, run_id, archived=False)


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
    keys: Annotated[list[KeyList] | None, Query(max_length=MAX_KEYS,
                                                description="repeat or comma-separate")] = None,
    max_points: Annotated[int | None, Query(ge=3, le=100_000)] = None,
) -> SafeJSONResponse:
    """Curves in step order; ``max_points`` downsamples each, keeping its shape (LTTB)."""
    names = [k for raw in (keys or []) for k in raw.split(",") if k]
    if not names:
        names = metrics.list_keys(services.db, run_id)
    # A run has at most HDDRL_MAX_METRIC_KEYS_PER_RUN names: that bounds the answer, however
    # many names the request lists (each at most 200 characters, as the schema says).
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
