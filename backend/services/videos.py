"""Videos of replays: an MP4 and a GIF preview of one or more replays of one draw, rendered
by a worker (``worker.render``) as a video job.

A request names replays (and optionally colours and a resolution); its key hashes what the
video shows: the replays' ids and contents (a live slot replaced by a newer episode is
another video), the colours and the settings. A second request with the same key gets the
same video, queued, rendering or done; one that failed is queued again. The worker reports
the frames it has rendered, uploads ``videos/<id>.mp4`` and ``videos/<id>.gif`` as
artifacts of the first replay's run and finishes the job; only then is the video done.
"""

from __future__ import annotations

import hashlib
import json
import re
from collections.abc import Sequence
from datetime import datetime
from pathlib import Path
from typing import Annotated, Any, Final

import sqlalchemy as sa
from pydantic import BaseModel, ConfigDict, Field, StringConstraints
from sqlalchemy.orm import Session

from backend.db import Database
from backend.errors import ConflictError, InvalidInputError, NotFoundError
from backend.models import Artifact, ArtifactKind, Job, JobKind, JobState, Video
from backend.schemas import MAX_ID, Input
from backend.services import artifacts, caps
from backend.services.artifacts import ArtifactStore
from backend.services.replay_files import (
    ReplayTooLargeError,
    ReplayUnreadableError,
    meta_of,
)
from backend.settings import Settings
from worker.render.spec import MAX_ACTORS, VideoConfig, VideoError, draw_of, pixels_message
from worker.run.safe_npz import NpzTooLargeError, UnsafeNpzError, check_npz
from worker.service.protocol import ArtifactPublic, VideoTask, video_artifact_names

Color = Annotated[str, StringConstraints(pattern=r"^#[0-9a-fA-F]{6}$")]
ReplayId = Annotated[int, Field(ge=1, le=MAX_ID)]
Pixels = Annotated[int, Field(ge=64, le=1920, multiple_of=2)]
ACTIVE: Final = frozenset({JobState.QUEUED, JobState.RUNNING, JobState.SUCCEEDED})
"""States in which a second request for the same video gets it as it is."""


class VideoOptions(Input):
    """How a video looks; every field may be left out."""

    colors: list[Color] | None = Field(default=None, max_length=MAX_ACTORS)
    """One ``#rrggbb`` per replay (default: the model's colour for one replay, a palette
    for several)."""
    width: Pixels | None = None
    """Frame width (even; default 480)."""
    height: Annotated[int, Field(ge=64, le=1080, multiple_of=2)] | None = None
    """Frame height (even; default 360)."""


class ReplayVideoOptions(VideoOptions):
    """How the video of one replay looks."""

    colors: list[Color] | None = Field(default=None, min_length=1, max_length=1)
    """The robot's ``#rrggbb`` (default: its model's colour)."""


def _as_many_colours(schema: dict[str, Any]) -> None:
    # One colour per replay, said in the schema (JSON Schema cannot compare two lengths:
    # one branch per count).
    schema["anyOf"] = [{"properties": {
        "replay_ids": {"minItems": n, "maxItems": n},
        "colors": {"anyOf": [{"type": "null"}, {"minItems": n, "maxItems": n}]}}}
        for n in range(1, MAX_ACTORS + 1)]


class VideoRequest(VideoOptions):
    """A video of one to four replays of the same draw (task, terrain, episode seed), drawn
    together in one scene: a side-by-side view."""

    model_config = ConfigDict(json_schema_extra=_as_many_colours)

    replay_ids: list[ReplayId] = Field(min_length=1, max_length=MAX_ACTORS,
                                       json_schema_extra={"uniqueItems": True})


class VideoPublic(BaseModel):
    """A video and how far its rendering got."""

    id: int
    run_id: int
    """The run whose artifacts hold the files (the first replay's)."""
    replay_ids: list[int]
    status: JobState
    frames_done: int
    frames_total: int | None
    progress: float | None
    """frames_done / frames_total, once the worker has started."""
    error: str | None
    settings: dict[str, Any]
    video_url: str | None
    """The MP4 (H.264), once done."""
    gif_url: str | None
    """The GIF preview, once done."""
    mp4_artifact_id: int | None
    gif_artifact_id: int | None
    created_at: datetime
    finished_at: datetime | None


def public(v: Video) -> VideoPublic:
    done = v.status == JobState.SUCCEEDED and v.mp4_id is not None
    total = v.frames_total
    return VideoPublic(
        id=v.id, run_id=v.run_id, replay_ids=list(v.replay_ids), status=v.status,
        frames_done=v.frames_done, frames_total=total,
        progress=min(1.0, v.frames_done / total) if total else None, error=v.error,
        settings=dict(v.settings),
        video_url=f"/api/videos/{v.id}/video.mp4" if done else None,
        gif_url=f"/api/videos/{v.id}/preview.gif" if done and v.gif_id is not None else None,
        mp4_artifact_id=v.mp4_id, gif_artifact_id=v.gif_id, created_at=v.created_at,
        finished_at=v.finished_at,
    )


def _replays_key(arts: Sequence[Artifact]) -> str:
    return ",".join(f"{a.id}:{a.sha256}" for a in arts)


_FIELD = re.compile(r"^([a-z_]+):")


def _config(options: VideoOptions) -> VideoConfig:
    raw = {k: v for k, v in (("width", options.width), ("height", options.height))
           if v is not None}
    try:
        return VideoConfig.from_dict(raw)
    except VideoError as exc:
        m = _FIELD.match(str(exc))
        raise InvalidInputError(str(exc), field=m.group(1) if m else None) from None


def request(db: Database, store: ArtifactStore, settings: Settings,
            body: VideoRequest) -> tuple[VideoPublic, bool]:
    """The video of these replays, queued if it is new (or failed before); and whether it
    is new work (False: the same video was already queued, rendering or done)."""
    ids = list(body.replay_ids)
    if len(set(ids)) != len(ids):
        raise InvalidInputError("replay_ids: each replay at most once", field="replay_ids")
    if body.colors is not None and len(body.colors) != len(ids):
        raise InvalidInputError(f"colors: {len(body.colors)} colours for {len(ids)} replays",
                                field="colors")
    cfg = _config(body)
    with db.read() as s:
        found = {a.id: a for a in s.scalars(sa.select(Artifact).where(
            Artifact.id.in_(ids), Artifact.kind == ArtifactKind.REPLAY))}
        s.expunge_all()
    missing = [i for i in ids if i not in found]
    if missing:
        raise NotFoundError(f"replay {missing[0]} does not exist", field="replay_ids")
    arts = [found[i] for i in ids]
    draws = []
    for a in arts:
        meta = meta_of(store, a)
        if meta is None:
            raise ReplayUnreadableError(f"replay {a.id} ({a.name}) is not a readable replay")
        try:
            draws.append(draw_of(meta, f"replay {a.id}"))
        except VideoError as exc:
            raise ReplayUnreadableError(str(exc)) from None
    _check_renderable(store, settings, arts, cfg, body)
    for a, d in zip(arts[1:], draws[1:], strict=True):
        if d != draws[0]:
            raise InvalidInputError(
                f"replay_ids: replay {a.id} is of another draw (task {d.task}, smoothness "
                f"{d.smoothness:g}, seed {d.seed}) than replay {arts[0].id} (task "
                f"{draws[0].task}, smoothness {draws[0].smoothness:g}, seed {draws[0].seed}); "
                "a video shows replays of one terrain, start and target", field="replay_ids")
    look = {"colors": body.colors, "config": cfg.to_dict()}
    replays_key = _replays_key(arts)
    key = hashlib.sha256(json.dumps({"replays": replays_key, **look}, sort_keys=True)
                         .encode()).hexdigest()
    try:
        return _queue(db, store, settings, key, replays_key, arts, look)
    except sa.exc.IntegrityError:  # the same request at the same moment: it won
        with db.read() as s:
            video = s.scalars(sa.select(Video).where(Video.key == key)).one()
            return public(video), False


def _check_renderable(store: ArtifactStore, settings: Settings, arts: Sequence[Artifact],
                      cfg: VideoConfig, body: VideoRequest) -> None:
    """What the worker would refuse, refused here before a job is queued: a replay that
    unpacks to more than this service reads or whose headers declare more than it holds
    (409, as ``GET /api/replays/{id}``), and more frames x pixels than
    ``HDDRL_MAX_VIDEO_PIXELS`` (422 naming the resolution, or the replays at the default
    one). Reads the files' zip directories and ``.npy`` headers only."""
    frames = 0
    for a in arts:
        path = store.file_of(a)
        if path is None:
            raise ReplayUnreadableError(f"replay {a.id} ({a.name}): its file is missing")
        try:
            shapes = check_npz(path, settings.max_replay_bytes)
        except NpzTooLargeError as exc:
            raise ReplayTooLargeError(f"replay {a.id}: {exc} (HDDRL_MAX_REPLAY_BYTES)"
                                      ) from None
        except UnsafeNpzError as exc:
            raise ReplayUnreadableError(f"replay {a.id} is not a readable replay: {exc}"
                                        ) from None
        qpos = shapes.get("qpos") or (0,)
        frames = max(frames, qpos[0])
    why = pixels_message(frames, cfg.width, cfg.height, settings.max_video_pixels)
    if why is not None:
        field = "width" if body.width is not None or body.height is not None else "replay_ids"
        raise InvalidInputError(f"{field}: {why}", field=field)


def for_watch(db: Database, store: ArtifactStore, settings: Settings, watch_id: int,
              options: VideoOptions) -> tuple[VideoPublic, bool]:
    """The video of a side-by-side watch (``backend.services.watch``): its runs' replays in
    one scene, each robot in the watch's colour, once every episode is ready."""
    from backend.services import watch as watches

    w = watches.read(db, watch_id)
    if options.colors is not None and len(options.colors) != len(w.runs):
        raise ConflictError(f"colors: {len(options.colors)} colours for the {len(w.runs)} "
                            f"runs of watch {watch_id}", field="colors")
    for r in w.runs:
        if r.state != watches.WatchState.READY or r.replay_id is None:
            why = f": {r.detail}" if r.detail else ""
            raise ConflictError(
                f"watch {watch_id} is {w.state.value}: the episode of run {r.run_id} is "
                f"{r.state.value}{why}; export the video once every episode is ready",
                field="watch_id")
    body = VideoRequest(replay_ids=[int(r.replay_id or 0) for r in w.runs],
                        colors=options.colors or [r.colour for r in w.runs],
                        width=options.width, height=options.height)
    return request(db, store, settings, body)


def _queue(db: Database, store: ArtifactStore, settings: Settings, key: str,
           replays_key: str, arts: Sequence[Artifact],
           look: dict[str, Any]) -> tuple[VideoPublic, bool]:
    with db.write() as s:
        video = s.scalars(sa.select(Video).where(Video.key == key)).one_or_none()
        if video is not None and video.status in ACTIVE and _files_there(s, store, video):
            return public(video), False
        caps.check_video(s, settings, arts[0].run_id)
        if video is None:
            video = Video(run_id=arts[0].run_id, key=key, replays_key=replays_key,
                          replay_ids=[a.id for a in arts], settings=look)
            s.add(video)
        video.status, video.error, video.finished_at = JobState.QUEUED, None, None
        video.frames_done, video.frames_total = 0, None
        video.mp4_id = video.gif_id = None
        s.flush()
        s.add(Job(kind=JobKind.VIDEO, run_id=video.run_id, video_id=video.id,
                  state=JobState.QUEUED, max_attempts=settings.max_attempts))
        s.flush()
        return public(video), True


def _files_there(s: Session, store: ArtifactStore, video: Video) -> bool:
    """A done video whose files were lost is rendered again."""
    if video.status != JobState.SUCCEEDED:
        return True
    for art_id in (video.mp4_id, video.gif_id):
        art = s.get(Artifact, art_id) if art_id is not None else None
        if art is None or store.file_of(art) is None:
            return False
    return True


def get(db: Database, video_id: int) -> VideoPublic:
    with db.read() as s:
        return public(_get(s, video_id))


def _get(s: Session, video_id: int) -> Video:
    video = s.get(Video, video_id)
    if video is None:
        raise NotFoundError(f"video {video_id} does not exist", field="video_id")
    return video


def file(db: Database, store: ArtifactStore, video_id: int,
         which: str) -> tuple[ArtifactPublic, Path]:
    """The MP4 (``which="mp4"``) or the GIF of a done video."""
    with db.read() as s:
        video = _get(s, video_id)
        if video.status != JobState.SUCCEEDED:
            where = (f" ({video.frames_done} of {video.frames_total} frames)"
                     if video.frames_total else "")
            reason = f": {video.error}" if video.error else ""
            raise ConflictError(f"video {video_id} is {video.status.value}{where}{reason}; "
                                "it has no file yet", field="video_id")
        art_id = video.mp4_id if which == "mp4" else video.gif_id
    if art_id is None:
        raise NotFoundError(f"video {video_id} has no {which} file", field="video_id")
    return artifacts.locate(db, store, art_id)


def latest_for(session: Session, arts: Sequence[Artifact]) -> dict[int, VideoPublic]:
    """The newest video of each replay's current content alone (a done one before one
    still rendering), by replay id."""
    keys = {f"{a.id}:{a.sha256}": a.id for a in arts}
    if not keys:
        return {}
    out: dict[int, VideoPublic] = {}
    rows = session.scalars(sa.select(Video).where(Video.replays_key.in_(list(keys)))
                           .order_by(Video.id)).all()
    for v in rows:
        replay = keys[v.replays_key]
        old = out.get(replay)
        if old is None or old.status != JobState.SUCCEEDED or v.status == JobState.SUCCEEDED:
            out[replay] = public(v)
    return out


# ---------------------------------------------------------------------------- the job


def task(session: Session, settings: Settings, job: Job) -> VideoTask:
    """What the worker that claimed ``job`` renders, with this service's limits (the
    worker checks them again before it inflates or renders anything)."""
    video = _get(session, int(job.video_id or 0))
    arts = [session.get(Artifact, i) for i in video.replay_ids]
    return VideoTask(video_id=video.id,
                     replays=[artifacts.public(a) for a in arts if a is not None],
                     colors=video.settings.get("colors"),
                     config=dict(video.settings.get("config") or {}),
                     max_replay_bytes=settings.max_replay_bytes,
                     max_pixels=settings.max_video_pixels)


def mirror(session: Session, job: Job, to: JobState, error: str | None,
           now: datetime) -> None:
    """The video follows its job's state (``jobs.transition``)."""
    video = _get(session, int(job.video_id or 0))
    video.status = to
    if to.terminal:
        video.finished_at = now
        video.error = None if to == JobState.SUCCEEDED else error


def progress(session: Session, job: Job, done: int, total: int) -> None:
    video = _get(session, int(job.video_id or 0))
    video.frames_total = total
    video.frames_done = min(done, total)


def store_result(session: Session, job: Job) -> None:
    """A finishing video job must have uploaded both files."""
    video = _get(session, int(job.video_id or 0))
    names = video_artifact_names(video.id)
    found = {a.name: a for a in session.scalars(sa.select(Artifact).where(
        Artifact.run_id == video.run_id, Artifact.name.in_(names)))}
    for name in names:
        if name not in found:
            raise ConflictError(f"video {video.id}: upload {name} before finishing",
                                field="outcome")
    video.mp4_id, video.gif_id = found[names[0]].id, found[names[1]].id
    if video.frames_total:
        video.frames_done = video.frames_total
