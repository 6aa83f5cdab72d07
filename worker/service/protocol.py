"""The worker protocol: the typed messages a worker and the service exchange over HTTP.

Both sides use these pydantic models (the service to validate what it receives and to
describe its API, the worker to build requests and read replies), so a field renamed on
one side is a type error on the other, not a silent ``KeyError``. Nothing here imports
the web stack or the database: a worker needs only pydantic and httpx.
"""

from __future__ import annotations

import enum
import re
from datetime import datetime
from pathlib import Path
from typing import Annotated, Any, Final

from pydantic import AfterValidator, BaseModel, ConfigDict, Field, StringConstraints

MAX_ID: Final = 2**62
MAX_STEPS: Final = 10_000_000_000
MAX_METRIC_RECORDS: Final = 10_000
MAX_METRIC_VALUES: Final = 200_000
MAX_EPISODES: Final = 100_000
MAX_PACK: Final = 64
"""Most jobs one claim may hand out (a pack of train jobs sharing one process)."""


class JobState(enum.StrEnum):
    """A job's lifecycle: queued -> running -> succeeded | failed | cancelled.

    A running job whose worker is lost goes back to queued (or to failed after the
    maximum number of attempts).
    """

    QUEUED = "queued"
    RUNNING = "running"
    SUCCEEDED = "succeeded"
    FAILED = "failed"
    CANCELLED = "cancelled"

    @property
    def terminal(self) -> bool:
        return self in TERMINAL_STATES


TERMINAL_STATES: Final = frozenset({JobState.SUCCEEDED, JobState.FAILED, JobState.CANCELLED})


class JobKind(enum.StrEnum):
    TRAIN = "train"
    EVALUATE = "evaluate"
    VIDEO = "video"
    """Render replays as an MP4 and a GIF preview (``worker.render``)."""


class ArtifactKind(enum.StrEnum):
    CHECKPOINT = "checkpoint"
    REPLAY = "replay"
    FILE = "file"
    VIDEO = "video"
    """A rendered video or its GIF preview (``videos/<id>.mp4``, ``videos/<id>.gif``)."""


class Outcome(enum.StrEnum):
    """How a worker ends its attempt at a job."""

    SUCCEEDED = "succeeded"
    FAILED = "failed"
    """The job itself cannot succeed (bad config, diverged training): not retried."""
    CANCELLED = "cancelled"
    """The worker stopped because the job was cancelled."""
    RELEASED = "released"
    """The worker shuts down: the job goes back to the queue, the attempt is not counted."""
    RETRY = "retry"
    """A fault of the worker, not of the job: requeued (counted; failed after the maximum)."""


def _utf8(value: str) -> str:
    # Lone surrogates parse from JSON escapes but cannot be stored.
    try:
        value.encode("utf-8")
    except UnicodeEncodeError:
        raise ValueError("text must be valid UTF-8") from None
    return value


Text = Annotated[str, StringConstraints(max_length=200), AfterValidator(_utf8)]
LongText = Annotated[str, StringConstraints(max_length=20_000), AfterValidator(_utf8)]
Lease = Annotated[str, StringConstraints(min_length=1, max_length=64, pattern=r"^[A-Za-z0-9_-]+$")]
WorkerName = Annotated[
    str, StringConstraints(min_length=1, max_length=200, pattern=r"^[A-Za-z0-9_.:@-]+$")
]
MetricName = Annotated[
    str, StringConstraints(min_length=1, max_length=200, pattern=r"^[A-Za-z0-9_./:<>\[\]-]+$")
]
Finite = Annotated[float, Field(allow_inf_nan=False)]
Smoothness = Annotated[float, Field(ge=0.0, le=1.0, allow_inf_nan=False)]


class Input(BaseModel):
    model_config = ConfigDict(extra="forbid")


class ArtifactPublic(BaseModel):
    id: int
    run_id: int
    evaluation_id: int | None
    kind: ArtifactKind
    name: str
    size: int
    sha256: str
    step: int | None
    created_at: datetime


# ---------------------------------------------------------------------------- claim


class ClaimRequest(Input):
    worker: WorkerName


class ClaimPackRequest(Input):
    worker: WorkerName
    max_jobs: int = Field(ge=1, le=MAX_PACK)
    """Most jobs to take: train jobs whose runs differ only in their seeds (one pack)."""


class ClaimedRun(BaseModel):
    id: int
    task: int
    arch: str
    seed: int
    total_steps: int
    config: dict[str, Any]
    llc_from: int | None


class VideoTask(BaseModel):
    """What a video job renders: replays of one draw, in one scene."""

    video_id: int
    replays: list[ArtifactPublic]
    """The replay artifacts, in drawing order (download them by id)."""
    colors: list[str] | None = None
    """One ``#rrggbb`` per replay; None: the model's colour (one replay) or a palette."""
    config: dict[str, Any] = Field(default_factory=dict)
    """``worker.render.spec.VideoConfig`` fields (resolution, ...)."""
    max_replay_bytes: int | None = None
    """The service's limit on what one replay may unpack to (None: the worker's default,
    ``worker.run.replay.MAX_REPLAY_BYTES``), checked before the worker inflates it."""
    max_pixels: int | None = None
    """The service's limit on frames x width x height (None: the worker's default,
    ``worker.render.spec.MAX_VIDEO_PIXELS``), checked before anything renders."""


def video_artifact_names(video_id: int) -> tuple[str, str]:
    """The names a video job uploads its MP4 and its GIF preview under (run artifacts)."""
    return f"videos/{video_id}.mp4", f"videos/{video_id}.gif"


class ClaimedJob(BaseModel):
    job_id: int
    kind: JobKind
    lease: str
    attempt: int
    max_attempts: int
    heartbeat_interval_s: float
    run: ClaimedRun
    evaluation_id: int | None
    evaluation_config: dict[str, Any] | None
    checkpoint: ArtifactPublic | None
    """The run's latest checkpoint on the server: where a requeued job resumes."""
    video: VideoTask | None = None
    """A video job's replays and settings."""


class ClaimedPack(BaseModel):
    """Jobs claimed together: each has its own lease, heartbeat, cancel and finish."""

    jobs: list[ClaimedJob]


# ---------------------------------------------------------------------------- while running


class Heartbeat(Input):
    lease: Lease
    steps: int | None = Field(default=None, ge=0, le=MAX_STEPS * 10)


class HeartbeatReply(BaseModel):
    cancel: bool
    """True once the job was cancelled: checkpoint, then finish with outcome 'cancelled'."""


class VideoProgress(Input):
    """How far a video job's rendering got."""

    lease: Lease
    frames_done: int = Field(ge=0, le=10**6)
    frames_total: int = Field(ge=1, le=10**6)


class MetricRecord(Input):
    """The metrics of one training iteration, as the engine hands them to its sink."""

    step: int = Field(ge=0, le=MAX_STEPS * 10)
    wall_time: Finite = 0.0
    values: dict[MetricName, Finite] = Field(max_length=2_000)


class MetricBatch(Input):
    lease: Lease
    records: list[MetricRecord] = Field(max_length=MAX_METRIC_RECORDS)


class MetricAppendResult(BaseModel):
    received: int
    inserted: int
    """Points that were new; the others were already stored (a retried batch)."""


# ---------------------------------------------------------------------------- finish


class EpisodeRecord(BaseModel):
    model_config = ConfigDict(extra="allow", populate_by_name=True)

    smoothness: Smoothness
    index: int = Field(ge=0, le=10 * MAX_EPISODES)
    return_: Finite = Field(alias="return")
    success: bool
    power: Finite | None = None
    length: int = Field(ge=0, le=10**9)


class EvaluationResult(BaseModel):
    """What ``worker.engine.evaluate.evaluate`` returns, non-finite numbers as null."""

    model_config = ConfigDict(extra="allow")

    terrains: dict[Annotated[str, StringConstraints(max_length=16)], dict[Text, Any]] = Field(
        max_length=10
    )
    episodes: list[EpisodeRecord] = Field(max_length=MAX_EPISODES)


class Finish(Input):
    lease: Lease
    outcome: Outcome
    error: LongText | None = None
    steps: int | None = Field(default=None, ge=0, le=MAX_STEPS * 10)
    result: EvaluationResult | None = None


class JobPublic(BaseModel):
    id: int
    kind: JobKind
    run_id: int
    evaluation_id: int | None
    state: JobState
    attempts: int
    max_attempts: int
    worker: str | None
    heartbeat_at: datetime | None
    cancel_requested: bool
    error: str | None
    created_at: datetime
    started_at: datetime | None
    finished_at: datetime | None


# ---------------------------------------------------------------------------- errors


class ErrorBody(BaseModel):
    """Every error reply of the service: ``error`` is the exception's class name."""

    model_config = ConfigDict(extra="allow")

    detail: str
    field: str | None = None
    error: str = ""


LEASE_LOST: Final = "LeaseLostError"
"""``ErrorBody.error`` of a 409 that means: this worker no longer holds the job."""


# ---------------------------------------------------------------------------- credentials, names

MIN_TOKEN_CHARS: Final = 16


class TokenFileError(ValueError):
    """A token file cannot be used; the message names the file and why."""


def read_token_file(path: Path) -> str:
    """The bearer token in ``path`` (the service's, a worker's, the viewer's: one reader)."""
    try:
        token = path.read_text(encoding="utf-8").strip()
    except OSError as exc:
        raise TokenFileError(f"cannot read token file {path}: {exc}") from None
    if len(token) < MIN_TOKEN_CHARS:
        raise TokenFileError(f"token file {path} holds no usable token "
                             f"(at least {MIN_TOKEN_CHARS} characters)")
    return token


_UNSAFE_NAME = re.compile(r"[^A-Za-z0-9_.:@-]")


def safe_name(raw: str, limit: int = 200) -> str:
    """A worker name the service records: unsafe characters as ``-``, at most ``limit``."""
    return _UNSAFE_NAME.sub("-", raw)[:limit]
