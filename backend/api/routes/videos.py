"""Videos of replays: queue a render, follow its progress, download the MP4 and the GIF."""

from __future__ import annotations

from typing import Any

from fastapi import APIRouter, Response
from fastapi.responses import FileResponse

from backend.api.deps import Authorized, CanRead, ServicesDep
from backend.api.params import PathId
from backend.services import videos
from backend.services.videos import ReplayVideoOptions, VideoOptions, VideoPublic, VideoRequest

router = APIRouter(tags=["videos"])

_QUEUED: dict[int | str, dict[str, Any]] = {
    202: {"model": VideoPublic, "description": "queued or rendering"}}


def _answer(response: Response, video: VideoPublic) -> VideoPublic:
    # 200: the video is done; 202: a worker renders it (poll GET /api/videos/{id}).
    response.status_code = 200 if video.video_url else 202
    return video


@router.post("/api/replays/{replay_id}/video", dependencies=[Authorized], responses=_QUEUED)
def replay_video(replay_id: PathId, services: ServicesDep, response: Response,
                 body: ReplayVideoOptions | None = None) -> VideoPublic:
    """Render the replay as an MP4 and a GIF preview (idempotent: the same request gets
    the same video, queued, rendering or done)."""
    options = body or ReplayVideoOptions()
    request = VideoRequest(replay_ids=[replay_id], **options.model_dump())
    video, _ = videos.request(services.db, services.store, services.settings, request)
    return _answer(response, video)


@router.post("/api/videos", dependencies=[Authorized], responses=_QUEUED)
def create_video(body: VideoRequest, services: ServicesDep, response: Response) -> VideoPublic:
    """A video of one to four replays of one draw in one scene (side by side), each robot
    in its colour (idempotent, as above)."""
    video, _ = videos.request(services.db, services.store, services.settings, body)
    return _answer(response, video)


@router.post("/api/watch/{watch_id}/video", dependencies=[Authorized], responses=_QUEUED)
def watch_video(watch_id: PathId, services: ServicesDep, response: Response,
                body: VideoOptions | None = None) -> VideoPublic:
    """The video of a side-by-side watch once its episodes are ready (409 before): every
    robot on the one terrain in the watch's colours (idempotent, as above)."""
    video, _ = videos.for_watch(services.db, services.store, services.settings, watch_id,
                                body or VideoOptions())
    return _answer(response, video)


@router.get("/api/videos/{video_id}", dependencies=[CanRead])
def read_video(video_id: PathId, services: ServicesDep) -> VideoPublic:
    return videos.get(services.db, video_id)


@router.get("/api/videos/{video_id}/video.mp4", dependencies=[CanRead],
            response_class=FileResponse, responses={200: {"content": {"video/mp4": {}}}})
def video_mp4(video_id: PathId, services: ServicesDep) -> FileResponse:
    art, path = videos.file(services.db, services.store, video_id, "mp4")
    return FileResponse(path, media_type="video/mp4", filename=f"video-{video_id}.mp4",
                        content_disposition_type="inline",
                        headers={"X-Checksum-Sha256": art.sha256})


@router.get("/api/videos/{video_id}/preview.gif", dependencies=[CanRead],
            response_class=FileResponse, responses={200: {"content": {"image/gif": {}}}})
def video_gif(video_id: PathId, services: ServicesDep) -> FileResponse:
    art, path = videos.file(services.db, services.store, video_id, "gif")
    return FileResponse(path, media_type="image/gif", filename=f"video-{video_id}.gif",
                        content_disposition_type="inline",
                        headers={"X-Checksum-Sha256": art.sha256})
