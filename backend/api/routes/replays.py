"""Replays of a run's episodes, and the way into the 3D viewer."""

from __future__ import annotations

from typing import Annotated

from fastapi import APIRouter, Depends, Query, Request, Response
from fastapi.responses import RedirectResponse

from backend.api.deps import CanRead, ServicesDep
from backend.api.params import PathId, QueryId
from backend.schemas import Smoothness
from backend.services import replays
from backend.services.replays import ReplayPublic, ReplaySource, ReplaySummary
from backend.viewer.config import ViewerSettings, viewer_link

router = APIRouter(tags=["replays"])



def _viewer_settings(request: Request) -> ViewerSettings:
    settings: ViewerSettings = request.app.state.viewer_settings
    return settings


def _viewer_base(request: Request,
                 settings: Annotated[ViewerSettings, Depends(_viewer_settings)]) -> str:
    """The viewer as the caller sees it: the host it reached the API at, the viewer's port."""
    url = request.url
    api_port = url.port or (443 if url.scheme == "https" else 80)
    return settings.base_url(url.scheme, url.hostname or "127.0.0.1", api_port)


ViewerBase = Annotated[str, Depends(_viewer_base)]


@router.get("/api/runs/{run_id}/replays", dependencies=[CanRead])
def list_replays(
    run_id: PathId, services: ServicesDep, viewer: ViewerBase,
    source: ReplaySource | None = None, evaluation: QueryId = None,
    limit: Annotated[int, Query(ge=1, le=replays.MAX_LIST)] = replays.MAX_LIST,
) -> list[ReplaySummary]:
    """Live rollouts first (newest first), then evaluation episodes; each links the viewer."""
    return replays.list_for_run(services.db, services.store, run_id, viewer, source=source,
                                evaluation_id=evaluation, limit=limit)


@router.get("/api/replays/{replay_id}", dependencies=[CanRead], response_model=None,
            responses={200: {"model": ReplayPublic}})
def read_replay(replay_id: PathId, services: ServicesDep, viewer: ViewerBase) -> Response:
    return Response(replays.read(services.db, services.store, replay_id, viewer,
                                 services.settings.max_replay_bytes),
                    media_type="application/json")


@router.get("/api/viewer", status_code=307, response_class=RedirectResponse)
def open_viewer(
    viewer: ViewerBase, run: QueryId = None, evaluation: QueryId = None,
    terrain: Smoothness | None = None,
    episode: Annotated[int | None, Query(ge=0, le=10**7)] = None,
    replay: QueryId = None, live: bool | None = None, watch: QueryId = None,
    frame: Annotated[int | None, Query(ge=0, le=10**7)] = None, play: bool | None = None,
) -> RedirectResponse:
    """Redirect to the viewer on these episodes (the dashboard's "Watch").

    Open to everyone: it reads nothing, and a browser navigating here sends no token.
    """
    return RedirectResponse(
        viewer_link(viewer, run=run, evaluation=evaluation, terrain=terrain, episode=episode,
                    replay=replay, live=None if live is None else int(live), watch=watch,
                    frame=frame, play=None if play is None else int(play)),
        status_code=307)
