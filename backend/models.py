"""Storage types (SQLAlchemy 2). The schema itself is created only by ``migrations/``."""

from __future__ import annotations

import enum
from datetime import UTC, datetime
from typing import Any, ClassVar

import sqlalchemy as sa
from sqlalchemy.orm import DeclarativeBase, Mapped, mapped_column

from worker.service.protocol import TERMINAL_STATES, ArtifactKind, JobKind, JobState

__all__ = ["TERMINAL_STATES", "ArtifactKind", "JobKind", "JobState"]


def utcnow() -> datetime:
    return datetime.now(UTC)


class UTCDateTime(sa.TypeDecorator[datetime]):
    """Stored as naive UTC (SQLite has no time zones), returned aware."""

    impl = sa.DateTime
    cache_ok = True

    def process_bind_param(self, value: datetime | None, dialect: sa.Dialect) -> datetime | None:
        if value is None:
            return None
        if value.tzinfo is None:
            raise ValueError("naive datetimes are ambiguous; pass an aware one")
        return value.astimezone(UTC).replace(tzinfo=None)

    def process_result_value(self, value: datetime | None, dialect: sa.Dialect) -> datetime | None:
        return None if value is None else value.replace(tzinfo=UTC)


class Variant(enum.StrEnum):
    """How a run starts: from scratch, or from a Task-1 run's weights (the paper's TL)."""

    SCRATCH = "scratch"
    TRANSFER = "transfer"


def _enum(cls: type[enum.StrEnum]) -> sa.Enum:
    return sa.Enum(
        cls, native_enum=False, length=16, validate_strings=True,
        values_callable=lambda e: [m.value for m in e],
    )


class Base(DeclarativeBase):
    type_annotation_map: ClassVar[dict[Any, Any]] = {
        datetime: UTCDateTime(), dict[str, Any]: sa.JSON(),
    }


class Study(Base):
    __tablename__ = "studies"

    id: Mapped[int] = mapped_column(primary_key=True)
    name: Mapped[str] = mapped_column(sa.String(200))
    spec: Mapped[dict[str, Any]]
    created_at: Mapped[datetime] = mapped_column(default=utcnow)
    tags: Mapped[list[str] | None] = mapped_column(sa.JSON)
    """Labels to find it by (None: none; stored before tags)."""
    notes: Mapped[str | None] = mapped_column(sa.Text)
    archived_at: Mapped[datetime | None]
    """Set while archived: hidden from the default lists, restorable."""


class Run(Base):
    __tablename__ = "runs"
    __table_args__ = (sa.Index("ix_runs_task_arch_status", "task", "arch", "status"),
                      sa.UniqueConstraint("import_key", name="uq_runs_import_key"))

    id: Mapped[int] = mapped_column(primary_key=True)
    study_id: Mapped[int | None] = mapped_column(sa.ForeignKey("studies.id"), index=True)
    task: Mapped[int]
    arch: Mapped[str] = mapped_column(sa.String(8))
    seed: Mapped[int]
    total_steps: Mapped[int] = mapped_column(sa.BigInteger)
    variant: Mapped[Variant] = mapped_column(_enum(Variant))
    config: Mapped[dict[str, Any]]
    llc_from_run_id: Mapped[int | None] = mapped_column(sa.ForeignKey("runs.id"))
    status: Mapped[JobState] = mapped_column(_enum(JobState), default=JobState.QUEUED)
    attempts: Mapped[int] = mapped_column(default=0)
    worker: Mapped[str | None] = mapped_column(sa.String(200))
    steps_done: Mapped[int] = mapped_column(sa.BigInteger, default=0)
    metrics_version: Mapped[int] = mapped_column(default=0)
    """Bumped by every append that stored a new point; derived curves cache on it."""
    error: Mapped[str | None] = mapped_column(sa.Text)
    created_at: Mapped[datetime] = mapped_column(default=utcnow)
    started_at: Mapped[datetime | None]
    finished_at: Mapped[datetime | None]
    provenance: Mapped[dict[str, Any] | None] = mapped_column(sa.JSON)
    """What made the run (``worker.run.provenance.collect``), from its uploaded ``config.json``."""
    origin: Mapped[dict[str, Any] | None] = mapped_column(sa.JSON)
    """An imported run: where its bundle came from (``backend.services.bundles``)."""
    import_key: Mapped[str | None] = mapped_column(sa.String(64))
    """What was trained (``worker.run.bundle.run_key``): set on import and on export, so the
    same run imported twice is found."""
    name: Mapped[str | None] = mapped_column(sa.String(200))
    """A name the user gave it (None: shown as its architecture and seed)."""
    notes: Mapped[str | None] = mapped_column(sa.Text)
    archived_at: Mapped[datetime | None]
    """Set while archived: hidden from the default lists, restorable."""


class RunTag(Base):
    """One label of one run (a table, not a JSON list: ``?tag=`` filters use the index)."""

    __tablename__ = "run_tags"

    run_id: Mapped[int] = mapped_column(sa.ForeignKey("runs.id"), primary_key=True)
    tag: Mapped[str] = mapped_column(sa.String(64), primary_key=True, index=True)


class Job(Base):
    __tablename__ = "jobs"
    __table_args__ = (
        sa.Index("ix_jobs_state_id", "state", "id"),
        sa.Index("ix_jobs_state_heartbeat", "state", "heartbeat_at"),
        sa.Index("ix_jobs_state_pack_key", "state", "pack_key", "id"),
        sa.Index("ix_jobs_kind_started_at", "kind", "started_at"),
    )

    id: Mapped[int] = mapped_column(primary_key=True)
    kind: Mapped[JobKind] = mapped_column(_enum(JobKind))
    run_id: Mapped[int] = mapped_column(sa.ForeignKey("runs.id"), index=True)
    evaluation_id: Mapped[int | None] = mapped_column(sa.ForeignKey("evaluations.id"))
    state: Mapped[JobState] = mapped_column(_enum(JobState), default=JobState.QUEUED)
    attempts: Mapped[int] = mapped_column(default=0)
    max_attempts: Mapped[int]
    worker: Mapped[str | None] = mapped_column(sa.String(200))
    lease: Mapped[str | None] = mapped_column(sa.String(64))
    heartbeat_at: Mapped[datetime | None]
    cancel_requested: Mapped[bool] = mapped_column(default=False)
    pack_key: Mapped[str | None] = mapped_column(sa.String(64))
    """Hash of ``worker.config.train.pack_key`` of a train job's config: jobs with equal keys may
    train together in one pack (one claim). None: claimed alone (and jobs stored before)."""
    pack_id: Mapped[int | None]
    """While in a pack: the id of the pack's first job (the same on every member)."""
    video_id: Mapped[int | None] = mapped_column(sa.ForeignKey("videos.id"))
    """A video job's video."""
    checkpoint_id: Mapped[int | None] = mapped_column(sa.ForeignKey("artifacts.id"))
    """An evaluation job's checkpoint (a milestone, or the final one of a succeeded run)
    once the service holds it: the job may run then, while its run still trains. None: the
    run's final checkpoint, after the run has succeeded (and jobs stored before)."""
    wait_step: Mapped[int | None] = mapped_column(sa.BigInteger)
    """An evaluation job that waits for its run's checkpoint nearest this step (not reached
    yet); cleared when that checkpoint is known (``checkpoint_id``)."""
    priority: Mapped[int] = mapped_column(default=0, server_default="0")
    """Higher is claimed first (the Queue page's reorder); 0 by default."""
    error: Mapped[str | None] = mapped_column(sa.Text)
    created_at: Mapped[datetime] = mapped_column(default=utcnow)
    started_at: Mapped[datetime | None]
    finished_at: Mapped[datetime | None]


class MetricKey(Base):
    """Metric names, stored once; points refer to them by id."""

    __tablename__ = "metric_keys"

    id: Mapped[int] = mapped_column(primary_key=True)
    name: Mapped[str] = mapped_column(sa.String(200), unique=True)


class MetricPoint(Base):
    """One value of one metric of one run at one step; the key makes appends idempotent."""

    __tablename__ = "metric_points"
    __table_args__ = ({"sqlite_with_rowid": False},)

    run_id: Mapped[int] = mapped_column(sa.ForeignKey("runs.id"), primary_key=True)
    key_id: Mapped[int] = mapped_column(sa.ForeignKey("metric_keys.id"), primary_key=True)
    step: Mapped[int] = mapped_column(sa.BigInteger, primary_key=True)
    value: Mapped[float] = mapped_column(sa.Float)
    wall_time: Mapped[float] = mapped_column(sa.Float)


class Evaluation(Base):
    __tablename__ = "evaluations"

    id: Mapped[int] = mapped_column(primary_key=True)
    run_id: Mapped[int] = mapped_column(sa.ForeignKey("runs.id"), index=True)
    status: Mapped[JobState] = mapped_column(_enum(JobState), default=JobState.QUEUED)
    config: Mapped[dict[str, Any]]
    result: Mapped[dict[str, Any] | None] = mapped_column(sa.JSON)
    """What the evaluation returned besides terrains and episodes (e.g. replay_dir)."""
    error: Mapped[str | None] = mapped_column(sa.Text)
    created_at: Mapped[datetime] = mapped_column(default=utcnow)
    finished_at: Mapped[datetime | None]


class EvaluationCell(Base):
    """The aggregate of one evaluation on one terrain (smoothness), as the engine reports it."""

    __tablename__ = "evaluation_cells"

    evaluation_id: Mapped[int] = mapped_column(sa.ForeignKey("evaluations.id"), primary_key=True)
    smoothness: Mapped[str] = mapped_column(sa.String(16), primary_key=True)
    stats: Mapped[dict[str, Any]]


class EvaluationEpisode(Base):
    __tablename__ = "evaluation_episodes"
    # Clustered by evaluation: the comparison reads all episodes of many evaluations.
    __table_args__ = ({"sqlite_with_rowid": False},)

    evaluation_id: Mapped[int] = mapped_column(sa.ForeignKey("evaluations.id"), primary_key=True)
    smoothness: Mapped[str] = mapped_column(sa.String(16), primary_key=True)
    index: Mapped[int] = mapped_column(primary_key=True)
    ret: Mapped[float] = mapped_column("return", sa.Float)
    success: Mapped[bool]
    power: Mapped[float | None] = mapped_column(sa.Float)
    length: Mapped[int]
    extra: Mapped[dict[str, Any]]


class EvaluationSummary(Base):
    """Sufficient statistics of one evaluation's episodes on one terrain, stored with them.

    The comparison pools seeds from these (exact pooled means, population stds and the
    seed bootstrap) instead of reading every episode again.
    """

    __tablename__ = "evaluation_summaries"

    evaluation_id: Mapped[int] = mapped_column(sa.ForeignKey("evaluations.id"), primary_key=True)
    smoothness: Mapped[str] = mapped_column(sa.String(16), primary_key=True)
    episodes: Mapped[int]
    successes: Mapped[int]
    return_sum: Mapped[float] = mapped_column(sa.Float)
    return_m2: Mapped[float] = mapped_column(sa.Float)
    """Sum of squared deviations from this cell's mean return."""
    power_n: Mapped[int]
    """Successful episodes with a known power."""
    power_sum: Mapped[float] = mapped_column(sa.Float)
    power_m2: Mapped[float] = mapped_column(sa.Float)
    length_sum: Mapped[float] = mapped_column(sa.Float)


class CurveRollup(Base):
    """Per-bin sums and counts of one run's curve, kept up to date with each metric batch.

    ``bins`` equal bins over (0, span] (span = 1000 x 2^k >= the run's last step), closed
    on the right: the comparison's grids are unions of whole bins, so its bucket means
    come from these without reading the points.
    """

    __tablename__ = "curve_rollups"

    run_id: Mapped[int] = mapped_column(sa.ForeignKey("runs.id"), primary_key=True)
    key_id: Mapped[int] = mapped_column(sa.ForeignKey("metric_keys.id"), primary_key=True)
    span: Mapped[int] = mapped_column(sa.BigInteger)
    sums: Mapped[bytes] = mapped_column(sa.LargeBinary)
    """float64 little-endian, one per bin."""
    counts: Mapped[bytes] = mapped_column(sa.LargeBinary)
    """uint32 little-endian, one per bin."""


class Video(Base):
    """A video of one or more replays of one draw (MP4 and GIF preview), rendered by a
    video job; its files are artifacts of ``run_id`` (the first replay's run)."""

    __tablename__ = "videos"

    id: Mapped[int] = mapped_column(primary_key=True)
    run_id: Mapped[int] = mapped_column(sa.ForeignKey("runs.id"), index=True)
    key: Mapped[str] = mapped_column(sa.String(64), unique=True)
    """Hash of what the video shows (replay ids and contents, colours, settings): a second
    request for the same video finds this one."""
    replays_key: Mapped[str] = mapped_column(sa.String(1000), index=True)
    """``id:sha256`` of each replay, comma-separated: the videos of a replay's content."""
    replay_ids: Mapped[list[int]] = mapped_column(sa.JSON)
    settings: Mapped[dict[str, Any]]
    """``colors`` and ``config`` (``worker.render.spec.VideoConfig`` fields)."""
    status: Mapped[JobState] = mapped_column(_enum(JobState), default=JobState.QUEUED)
    frames_done: Mapped[int] = mapped_column(default=0)
    frames_total: Mapped[int | None]
    mp4_id: Mapped[int | None] = mapped_column(sa.ForeignKey("artifacts.id"))
    gif_id: Mapped[int | None] = mapped_column(sa.ForeignKey("artifacts.id"))
    error: Mapped[str | None] = mapped_column(sa.Text)
    created_at: Mapped[datetime] = mapped_column(default=utcnow)
    finished_at: Mapped[datetime | None]


class Artifact(Base):
    """A file of a run under ``DATA_DIR/artifacts``; ``name`` is its path in the run directory."""

    __tablename__ = "artifacts"
    __table_args__ = (sa.UniqueConstraint("run_id", "name", name="uq_artifacts_run_name"),)

    id: Mapped[int] = mapped_column(primary_key=True)
    run_id: Mapped[int] = mapped_column(sa.ForeignKey("runs.id"))
    evaluation_id: Mapped[int | None] = mapped_column(sa.ForeignKey("evaluations.id"))
    kind: Mapped[ArtifactKind] = mapped_column(_enum(ArtifactKind))
    name: Mapped[str] = mapped_column(sa.String(400))
    size: Mapped[int] = mapped_column(sa.BigInteger)
    sha256: Mapped[str] = mapped_column(sa.String(64))
    step: Mapped[int | None] = mapped_column(sa.BigInteger)
    created_at: Mapped[datetime] = mapped_column(default=utcnow)


class Watch(Base):
    """Runs side by side on one episode draw (``backend.services.watch``); one row per
    distinct request, so asking again returns the same watch. Its state is not stored:
    it is read from the runs' evaluations and replays each time."""

    __tablename__ = "watches"
    __table_args__ = (sa.UniqueConstraint("key", name="uq_watches_key"),)

    id: Mapped[int] = mapped_column(primary_key=True)
    key: Mapped[str] = mapped_column(sa.String(64))
    """sha256 of the canonical request (runs in order, draw, condition, mode)."""
    task: Mapped[int]
    spec: Mapped[dict[str, Any]]
    """The request as resolved: ``runs``, ``smoothness``, ``seed``, ``episode``,
    ``condition`` (name and parameters), ``deterministic``."""
    created_at: Mapped[datetime] = mapped_column(default=utcnow)
