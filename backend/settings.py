"""The service's settings: one validated object, read once from ``HDDRL_*`` variables.

Nothing imports a global settings instance; :func:`backend.app.create_app` receives one
and the request handlers get it through ``SettingsDep``.
"""

from __future__ import annotations

from pathlib import Path
from typing import Annotated, Any

from pydantic import Field, field_validator, model_validator
from pydantic_settings import BaseSettings, SettingsConfigDict

from worker.render.spec import MAX_VIDEO_PIXELS
from worker.run.replay import MAX_REPLAY_BYTES

LOOPBACK_HOSTS = frozenset({"127.0.0.1", "::1", "localhost"})

PositiveSeconds = Annotated[float, Field(gt=0, le=86_400)]


class Settings(BaseSettings):
    """Service configuration. Every field can be set as ``HDDRL_<FIELD>``."""

    model_config = SettingsConfigDict(env_prefix="HDDRL_", frozen=True, extra="ignore")

    data_dir: Path = Path("data")
    """Database (by default), artifact store and the API token live here."""
    database_url: str = ""
    """Any SQLAlchemy URL; empty means the SQLite file ``DATA_DIR/hddrl.db``."""
    heartbeat_timeout_s: PositiveSeconds = 60.0
    """A running job whose last heartbeat is older than this is requeued."""
    max_attempts: int = Field(default=3, ge=1, le=100)
    """Claims of one job before a lost heartbeat fails it instead of requeueing it."""
    recovery_interval_s: PositiveSeconds | None = None
    """How often stale jobs are looked for; None means a quarter of the timeout."""
    token_file: Path | None = None
    """Bearer token file; None means ``DATA_DIR/token`` (created on first start)."""
    open_local_reads: bool = True
    """GET requests from a loopback address need no token."""
    allowed_hosts: str = ""
    """Comma-separated host names the API answers to (the ``Host`` header) besides
    localhost, 127.0.0.1 and [::1]; ``hddrl up --host NAME`` adds NAME. ``*``: any (only
    behind a proxy that checks the name itself)."""
    max_body_bytes: int = Field(default=16 * 2**20, ge=1024, le=2**31)
    """Largest JSON request body of the worker protocol (metric batches, results)."""
    max_form_bytes: int = Field(default=256 * 2**10, ge=1024, le=2**31)
    """Largest request body of every other route (launching runs, studies, evaluations)."""
    max_artifact_bytes: int = Field(default=4 * 2**30, ge=1024, le=2**40)
    """Largest artifact upload (checkpoints, replays)."""
    dashboard_dir: Path | None = None
    """Built dashboard served at /; None means ``frontend/dist`` of the checkout, if built."""
    examples_dir: Path | None = None
    """Example studies (bundles) the dashboard offers to load; None means ``examples/`` of
    the checkout. Nothing is loaded unless somebody asks."""
    sqlite_busy_timeout_ms: int = Field(default=30_000, ge=0, le=600_000)
    max_metric_keys_per_run: int = Field(default=2_000, ge=1, le=1_000_000)
    """Distinct metric names one run may report (the engine logs a few dozen per level)."""
    max_replay_bytes: int = Field(default=MAX_REPLAY_BYTES, ge=1024, le=2**34)
    """Largest decompressed replay the API and the video workers read (a small file can
    inflate to gigabytes)."""
    max_video_pixels: int = Field(default=MAX_VIDEO_PIXELS, ge=64 * 64, le=10**12)
    """Most frames x width x height of one video (a whole Task-3 episode at 1920x1080 is
    3.3 G; 20,000 frames at 1920x1080, 41 G, would hold a worker for an hour)."""
    # Limits of what one run may ask for on this service (the engine's own are wider);
    # a request beyond one gets 422 naming the field.
    max_n_envs: int = Field(default=64, ge=1, le=256)
    """Most parallel environments of one run (``n_envs``)."""
    max_batch_size: int = Field(default=1_000_000, ge=1, le=10_000_000)
    """Most physics steps per iteration (``batch_size``)."""
    max_epochs: int = Field(default=100, ge=1, le=1000)
    """Most SGD passes per batch (``epochs``)."""
    max_total_steps: int = Field(default=1_000_000_000, ge=1, le=10_000_000_000)
    """Largest physics-step budget of one run (``total_steps``)."""
    max_minibatch_size: int = Field(default=100_000, ge=1, le=10_000_000)
    """Most transitions per minibatch (``minibatch_size``)."""
    max_hidden_layers: int = Field(default=8, ge=1, le=1000)
    """Most hidden layers of one network (the length of ``hidden``)."""
    max_hidden_width: int = Field(default=1024, ge=1, le=4096)
    """Widest hidden layer (each entry of ``hidden``)."""
    max_lstm_size: int = Field(default=1024, ge=1, le=4096)
    """Largest LSTM cell of a recurrent level (``lstm_size``)."""
    max_seq_len: int = Field(default=1000, ge=1, le=100_000)
    """Longest truncated-BPTT sequence of a recurrent level (``seq_len``)."""
    max_milestones: int = Field(default=1000, ge=1, le=1_000_000)
    """Most milestone checkpoints one run keeps: ``total_steps / checkpoint_every``, rounded
    up (each is kept for good; the defaults give 40)."""
    max_torch_threads: int = Field(default=16, ge=1, le=256)
    """Most PyTorch threads of one run (``torch_threads``)."""
    max_env_workers: int = Field(default=16, ge=1, le=256)
    """Most environment processes of one run (``env_workers``)."""
    max_env_threads: int = Field(default=16, ge=1, le=256)
    """Most environment threads of one run (``env_threads``)."""
    # The queue's limits (docs/choices.md, "Fair claiming"): jobs of a kind that are queued
    # or running, in all and per run; a request past one gets 429 naming the field.
    max_active_training: int = Field(default=5_000, ge=1, le=1_000_000)
    """Training jobs queued or running at once (a study adds one per run)."""
    max_active_evaluations: int = Field(default=2_000, ge=1, le=1_000_000)
    """Evaluation jobs queued or running at once (watch rollouts not counted)."""
    max_active_evaluations_per_run: int = Field(default=60, ge=1, le=10_000)
    max_active_videos: int = Field(default=16, ge=1, le=10_000)
    """Video jobs queued or rendering at once."""
    max_active_videos_per_run: int = Field(default=4, ge=1, le=10_000)
    max_active_watch_rollouts: int = Field(default=16, ge=1, le=10_000)
    """Evaluation jobs that watches queued (one short episode each) at once."""
    max_active_watch_rollouts_per_run: int = Field(default=2, ge=1, le=10_000)
    max_running_videos: int = Field(default=2, ge=1, le=10_000)
    """Workers that may render videos at the same time (the others train and evaluate)."""
    max_running_evaluations: int | None = Field(default=None, ge=1, le=10_000)
    """Workers that may evaluate at the same time (watch rollouts included); None: any."""

    @field_validator("database_url")
    @classmethod
    def _url_has_scheme(cls, v: str) -> str:
        if v and "://" not in v:
            raise ValueError("database_url must be a SQLAlchemy URL such as sqlite:///path.db")
        return v

    @model_validator(mode="after")
    def _recovery_below_timeout(self) -> Settings:
        if self.recovery_interval_s is not None and (
            self.recovery_interval_s > self.heartbeat_timeout_s
        ):
            raise ValueError("recovery_interval_s must not exceed heartbeat_timeout_s")
        return self

    @property
    def db_url(self) -> str:
        if self.database_url:
            return self.database_url
        return f"sqlite:///{(self.data_dir / 'hddrl.db').resolve()}"

    @property
    def host_names(self) -> frozenset[str]:
        return frozenset(h.strip() for h in self.allowed_hosts.split(",") if h.strip())

    def with_host(self, host: str) -> Settings:
        """These settings, also answering to the address the server listens on."""
        if host in ("", "0.0.0.0", "::") or host in self.host_names:
            return self
        return self.model_copy(update={"allowed_hosts": ",".join((*self.host_names, host))})

    @property
    def artifact_dir(self) -> Path:
        return self.data_dir / "artifacts"

    @property
    def token_path(self) -> Path:
        return self.token_file if self.token_file is not None else self.data_dir / "token"

    @property
    def read_token_path(self) -> Path:
        """A second token that allows reads only (the viewer's): beside the token."""
        return self.token_path.with_name(self.token_path.name + ".read")

    @property
    def recovery_every_s(self) -> float:
        if self.recovery_interval_s is not None:
            return self.recovery_interval_s
        return self.heartbeat_timeout_s / 4

    @property
    def heartbeat_interval_s(self) -> float:
        """What workers are told: several beats fit in one timeout."""
        return min(5.0, self.heartbeat_timeout_s / 4)


def load_settings(**overrides: Any) -> Settings:
    """Settings from the environment, with explicit values (e.g. CLI flags) taking precedence."""
    given = {k: v for k, v in overrides.items() if v is not None}
    return Settings(**given)
