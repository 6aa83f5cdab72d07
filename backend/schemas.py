"""Request and response types of the HTTP API (input, storage and output are separate types)."""

from __future__ import annotations

from datetime import datetime
from typing import Annotated, Any, Generic, Literal, TypeVar

from pydantic import BaseModel, Field

from backend.models import Variant
from worker.protocol import (
    MAX_EPISODES,
    MAX_ID,
    MAX_METRIC_RECORDS,
    MAX_METRIC_VALUES,
    MAX_STEPS,
    ArtifactKind,
    ArtifactPublic,
    ClaimedJob,
    ClaimedRun,
    ClaimRequest,
    EpisodeRecord,
    EvaluationResult,
    Finish,
    Finite,
    Heartbeat,
    HeartbeatReply,
    Input,
    JobKind,
    JobPublic,
    JobState,
    Lease,
    LongText,
    MetricAppendResult,
    MetricBatch,
    MetricName,
    MetricRecord,
    Outcome,
    Smoothness,
    Text,
    WorkerName,
)

__all__ = [
    "MAX_EPISODES", "MAX_ID", "MAX_METRIC_RECORDS", "MAX_METRIC_VALUES", "MAX_STEPS",
    "ArtifactKind", "ArtifactPublic", "ClaimRequest", "ClaimedJob", "ClaimedRun",
    "EpisodeRecord", "EvaluationResult", "Finish", "Finite", "Heartbeat", "HeartbeatReply",
    "Input", "JobKind", "JobPublic", "JobState", "Lease", "LongText", "MetricAppendResult",
    "MetricBatch", "MetricName", "MetricRecord", "Outcome", "Smoothness", "Text", "WorkerName",
]

MAX_SEED = 2**31 - 1
MAX_STUDY_RUNS = 500
Id = Annotated[int, Field(ge=1, le=MAX_ID)]

ArchCode = Literal["cen", "dec", "cc", "cd", "dd", "dc"]
TaskId = Literal[1, 2, 3]


# ---------------------------------------------------------------------------- runs


class RunCreate(Input):
    task: TaskId
    arch: ArchCode
    seed: int = Field(default=0, ge=0, le=MAX_SEED)
    total_steps: int | None = Field(default=None, gt=0, le=MAX_STEPS)
    """Physics steps; omitted: the engine's default (the paper's compute)."""
    overrides: dict[Text, Any] = Field(default_factory=dict, max_length=64)
    """Any other TrainConfig field, e.g. batch_size, minibatch_size, epochs, n_envs, lr."""
    llc_from: Id | None = None
    """A succeeded Task-1 run of the same hierarchical architecture whose low level is reused."""


class RunPublic(BaseModel):
    id: int
    study_id: int | None
    task: int
    arch: str
    label: str
    seed: int
    total_steps: int
    variant: Variant
    config: dict[str, Any]
    llc_from: int | None
    status: JobState
    attempts: int
    worker: str | None
    steps_done: int
    progress: float
    error: str | None
    created_at: datetime
    started_at: datetime | None
    finished_at: datetime | None
    stalled: str | None = None
    """Set while the run is running but its worker cannot report (or has not for a while):
    why, e.g. the service's disk is full."""


T = TypeVar("T")


class Page(BaseModel, Generic[T]):
    items: list[T]
    total: int
    offset: int
    limit: int


class StudyCreate(Input):
    name: Text = ""
    tasks: list[TaskId] = Field(min_length=1, max_length=3)
    archs: list[ArchCode] = Field(min_length=1, max_length=6)
    seeds: list[Annotated[int, Field(ge=0, le=MAX_SEED)]] = Field(min_length=1, max_length=100)
    total_steps: int | None = Field(default=None, gt=0, le=MAX_STEPS)
    overrides: dict[Text, Any] = Field(default_factory=dict, max_length=64)
    llc_from: dict[ArchCode, Id] = Field(default_factory=dict)
    """Per hierarchical architecture, the Task-1 run its Task-2/3 runs take the low level from."""


class StudyPublic(BaseModel):
    id: int
    name: str
    spec: dict[str, Any]
    created_at: datetime
    run_ids: list[int]
    status_counts: dict[str, int]


# ---------------------------------------------------------------------------- metrics


class Series(BaseModel):
    steps: list[int]
    values: list[float]


# ---------------------------------------------------------------------------- evaluations


class EvaluationCreate(Input):
    episodes: int = Field(ge=1, le=MAX_EPISODES)
    smoothness: list[Smoothness] = Field(min_length=1, max_length=10)
    deterministic: bool = False
    seed: int = Field(default=12345, ge=0, le=MAX_SEED)


class EvaluationPublic(BaseModel):
    id: int
    run_id: int
    status: JobState
    config: dict[str, Any]
    terrains: dict[str, dict[str, Any]]
    error: str | None
    created_at: datetime
    finished_at: datetime | None


class EpisodePublic(BaseModel):
    smoothness: str
    index: int
    return_: float = Field(serialization_alias="return")
    success: bool
    power: float | None
    length: int
    extra: dict[str, Any]


# ---------------------------------------------------------------------------- comparison


class Interval(BaseModel):
    low: float | None
    high: float | None


class SeedSpread(BaseModel):
    mean: float | None
    std: float | None
    n: int


class TerrainStats(BaseModel):
    """One cell of the paper's table, pooled over all episodes of all seeds (spec section 9)."""

    episodes: int
    return_mean: float | None
    return_std: float | None
    success_ratio: float | None
    power_success_mean: float | None
    power_success_std: float | None
    length_mean: float | None
    per_seed: dict[str, SeedSpread]
    """Mean and std across seeds of each seed's own value."""
    ci95: dict[str, Interval]
    """95% percentile bootstrap intervals of the pooled values (seeds resampled)."""


class CompareRow(BaseModel):
    arch: str
    variant: Variant
    label: str
    seeds: list[int]
    runs: list[int]
    terrains: dict[str, TerrainStats]
    paper: dict[str, dict[str, float | None]] | None
    """The paper's values for this row (Tables 1-3), when it reports one."""
    paper_label: str | None


class Curve(BaseModel):
    arch: str
    variant: Variant
    label: str
    runs: list[int]
    steps: list[int]
    mean: list[float | None]
    std: list[float | None]
    n: list[int]


class CompareResponse(BaseModel):
    task: int
    rows: list[CompareRow]
    curves: dict[str, list[Curve]]
    ci_method: str
    reference_source: str


class Health(BaseModel):
    status: Literal["ok"]
    database: str
    schema_revision: str | None
    queued_jobs: int
    running_jobs: int
