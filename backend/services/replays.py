"""Replays: a run's recorded episodes, stored as ``.npz`` artifacts of kind ``replay``.

The engine writes them and ``worker.run.replay`` owns the format and the names: evaluation jobs
upload one per episode as ``evaluations/<evaluation>/s<smoothness>_ep<index>.npz``, training
jobs upload live rollouts as ``live/<slot>.npz``. A replay's id is its artifact's
id. The files are read here with numpy alone, so the API never imports the learning code.

The types live here rather than in ``backend.schemas`` because only these routes use them.
"""

from __future__ import annotations

import enum
import math
from collections.abc import Mapping
from datetime import datetime
from typing import Any, Final

import numpy as np
import orjson
import sqlalchemy as sa
from pydantic import BaseModel, Field

from backend.db import Database
from backend.errors import NotFoundError
from backend.models import Artifact, ArtifactKind
from backend.services.artifacts import ArtifactStore
from backend.services.replay_files import (
    ReplayUnreadableError,
    load,
    meta_of_file,
)
from backend.services.runs import get_run
from backend.services.videos import VideoPublic, latest_for
from backend.viewer.config import viewer_link
from worker.run.replay import LIVE_PREFIX, parse_evaluation_name
from worker.sim import constants as C
from worker.sim import terrain as T

LATENT_WIDTH: Final = C.LATENT_DIM
MAX_LIST: Final = 10_000


class ReplaySource(enum.StrEnum):
    EVALUATION = "evaluation"
    LIVE = "live"
    OTHER = "other"


class ReplaySummary(BaseModel):
    """One replay in a run's list: what it is, how it ended, where to watch it."""

    id: int
    run_id: int
    evaluation_id: int | None
    source: ReplaySource
    name: str
    step: int | None
    """Training physics steps of the policy that played it, where the upload said so (live)."""
    task: int | None
    smoothness: float | None
    episode: int | None
    seed: int | None
    """The episode seed: ``AntTaskEnv.reset(seed=...)`` rebuilds terrain, start and target."""
    success: bool | None
    fell: bool | None
    return_: float | None = Field(serialization_alias="return")
    length: int | None
    size: int
    sha256: str
    created_at: datetime
    viewer_url: str
    video: VideoPublic | None = None
    """The newest video of this replay alone (``POST /api/replays/{id}/video``), if any."""
    video_url: str | None = None
    """Its MP4, once rendered."""
    gif_url: str | None = None
    """Its GIF preview, once rendered."""


class TerrainPublic(BaseModel):
    """What rebuilds the exact height field: ``AntTaskEnv(task, smoothness).reset(seed=seed)``
    (``worker.sim``); 1.0 is flat. The surface is ``data * elevation_z`` plus the floor's
    offset, on an ``nrow`` x ``ncol`` grid spanning ``2 size_x`` x ``2 size_y`` metres."""

    task: int
    smoothness: float
    seed: int | None
    nrow: int = T.NROW
    ncol: int = T.NCOL
    size_x: float = T.SIZE_X
    size_y: float = T.SIZE_Y
    elevation_z: float = T.ELEVATION_Z


class ReplayPublic(ReplaySummary):
    """A whole replay. Frame 0 is the initial state, frame k the state after environment
    step k (5 MuJoCo steps of 0.01 s: ``dt`` seconds)."""

    arch: str | None
    dt: float
    hl_period: int | None
    deterministic: bool | None
    target_xy: list[float]
    terrain: TerrainPublic
    qpos: list[list[float]]
    """(T + 1) x 15 generalized positions."""
    actions: list[list[float]]
    """T x 8 clipped actions (actuator order)."""
    power: list[float]
    """T mechanical power values."""
    latent_t: list[int]
    """Step index of each high-level decision (empty for flat architectures)."""
    latents: list[list[float]]
    """K x 8 clipped latents, one per decision."""
    meta: dict[str, Any]
    """Everything the engine stored about the episode."""


def _arrays(raw: Mapping[str, Any], name: str) -> dict[str, np.ndarray]:
    """The arrays of a replay, checked against each other."""

    def get(key: str, shape: tuple[int, ...], dtype: type) -> np.ndarray:
        value = raw.get(key)
        if value is None:
            return np.zeros(shape, dtype=dtype)
        return np.asarray(value, dtype=dtype)

    qpos = get("qpos", (0, C.NQ), np.float32)
    if qpos.ndim != 2 or qpos.shape[1] != C.NQ or qpos.shape[0] < 1:
        raise ReplayUnreadableError(f"{name}: qpos must be (T+1) x {C.NQ}, got {qpos.shape}")
    steps = qpos.shape[0] - 1
    arrays = {
        "qpos": qpos,
        "actions": get("actions", (0, C.NU), np.float32).reshape(-1, C.NU),
        "power": get("power", (0,), np.float32).reshape(-1),
        "latent_t": get("latent_t", (0,), np.int64).reshape(-1),
        "latents": get("latents", (0, LATENT_WIDTH), np.float32).reshape(-1, LATENT_WIDTH),
    }
    for key in ("actions", "power"):
        if arrays[key].shape[0] not in (0, steps):
            raise ReplayUnreadableError(f"{name}: {key} has {arrays[key].shape[0]} rows for "
                                        f"{steps} steps")
    if arrays["latent_t"].shape[0] != arrays["latents"].shape[0]:
        raise ReplayUnreadableError(f"{name}: latent_t and latents differ in length")
    return arrays


# ---------------------------------------------------------------------------- rows


def source_of(name: str) -> ReplaySource:
    if name.startswith(LIVE_PREFIX):
        return ReplaySource.LIVE
    if parse_evaluation_name(name) is not None:
        return ReplaySource.EVALUATION
    return ReplaySource.OTHER


def _num(meta: Mapping[str, Any], key: str, kind: type[int] | type[float]) -> Any:
    value = meta.get(key)
    if isinstance(value, bool) or not isinstance(value, int | float):
        return None
    if isinstance(value, float) and not math.isfinite(value):
        return None
    return kind(value)


def _flag(meta: Mapping[str, Any], key: str) -> bool | None:
    value = meta.get(key)
    return value if isinstance(value, bool) else None


def _summary(art: Artifact, meta: Mapping[str, Any] | None, viewer_base: str,
             video: VideoPublic | None = None) -> ReplaySummary:
    m = meta or {}
    named = parse_evaluation_name(art.name)
    smoothness = _num(m, "smoothness", float)
    episode = _num(m, "index", int)
    if named is not None:  # the name says it even when the file cannot be read
        smoothness = named.smoothness if smoothness is None else smoothness
        episode = named.episode if episode is None else episode
    return ReplaySummary(
        id=art.id, run_id=art.run_id, evaluation_id=art.evaluation_id,
        source=source_of(art.name), name=art.name, step=art.step, task=_num(m, "task", int),
        smoothness=smoothness, episode=episode, seed=_num(m, "seed", int),
        success=_flag(m, "success"), fell=_flag(m, "fell"), return_=_num(m, "return", float),
        length=_num(m, "length", int), size=art.size, sha256=art.sha256,
        created_at=art.created_at,
        viewer_url=viewer_link(viewer_base, replay=art.id, run=art.run_id),
        video=video, video_url=video.video_url if video else None,
        gif_url=video.gif_url if video else None,
    )


def _order(s: ReplaySummary) -> tuple[Any, ...]:
    """Live first (newest first), then evaluations (newest first, smooth terrain first,
    by episode), then anything else by name."""
    rank = {ReplaySource.LIVE: 0, ReplaySource.EVALUATION: 1, ReplaySource.OTHER: 2}[s.source]
    if s.source == ReplaySource.LIVE:
        return (rank, -s.created_at.timestamp(), -s.id)
    if s.source == ReplaySource.EVALUATION:
        return (rank, -(s.evaluation_id or 0), -(s.smoothness or 0.0), s.episode or 0, s.id)
    return (rank, s.name)


def list_for_run(db: Database, store: ArtifactStore, run_id: int, viewer_base: str, *,
                 source: ReplaySource | None = None, evaluation_id: int | None = None,
                 limit: int = MAX_LIST) -> list[ReplaySummary]:
    conds: list[sa.ColumnElement[bool]] = [Artifact.run_id == run_id,
                                           Artifact.kind == ArtifactKind.REPLAY]
    if evaluation_id is not None:
        conds.append(Artifact.evaluation_id == evaluation_id)
    with db.read() as s:
        get_run(s, run_id)
        rows = [a for a in s.scalars(sa.select(Artifact).where(*conds)).all()
                if source is None or source_of(a.name) == source]
        videos = latest_for(s, rows)
        s.expunge_all()
    items = [_summary(a, meta_of_file(store.file_of(a), a.sha256), viewer_base, videos.get(a.id))
             for a in rows]
    items.sort(key=_order)
    return items[:limit]


def read(db: Database, store: ArtifactStore, replay_id: int, viewer_base: str,
         max_bytes: int) -> bytes:
    """The replay as JSON (``ReplayPublic``), serialized here: its arrays are large."""
    with db.read() as s:
        art = s.get(Artifact, replay_id)
        if art is None or art.kind != ArtifactKind.REPLAY:
            raise NotFoundError(f"replay {replay_id} does not exist", field="replay_id")
        video = latest_for(s, [art]).get(art.id)
        s.expunge(art)
    path = store.file_of(art)
    if path is None:
        raise NotFoundError(f"replay {replay_id} has no file", field="replay_id")
    raw = load(path, meta_only=False, max_bytes=max_bytes)
    meta: dict[str, Any] = raw["meta"]
    arrays = _arrays(raw, art.name)
    summary = _summary(art, meta, viewer_base, video)
    if summary.task not in (1, 2, 3):
        raise ReplayUnreadableError(f"{art.name}: meta.task must be 1, 2 or 3")
    target = meta.get("target_xy")
    target_xy = [float(v) for v in target] if isinstance(target, list) and len(target) == 2 \
        else [0.0, 0.0]
    body = {
        **summary.model_dump(mode="json", by_alias=True),
        "arch": meta.get("arch") if isinstance(meta.get("arch"), str) else None,
        "dt": C.DT,
        "hl_period": _num(meta, "hl_period", int),
        "deterministic": _flag(meta, "deterministic"),
        "target_xy": target_xy,
        "terrain": TerrainPublic(task=summary.task, smoothness=summary.smoothness or 1.0,
                                 seed=summary.seed).model_dump(mode="json"),
        **arrays,
        "meta": meta,
    }
    # orjson writes float32 arrays at float32 precision (short numbers) and NaN as null.
    return orjson.dumps(body, option=orjson.OPT_SERIALIZE_NUMPY)
