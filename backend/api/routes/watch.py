"""Runs side by side on one episode draw: ask for a watch, then follow it until ready."""

from __future__ import annotations

from fastapi import APIRouter, Response

from backend.api.deps import Authorized, CanRead, ServicesDep
from backend.api.params import PathId
from backend.api.routes.replays import ViewerBase
from backend.services import watch
from backend.services.watch import WatchCreate, WatchPublic

router = APIRouter(prefix="/api/watch", tags=["watch"])


@router.post("", status_code=201, dependencies=[Authorized],
             responses={200: {"model": WatchPublic, "description": "Asked for before"}})
def create_watch(body: WatchCreate, services: ServicesDep, viewer: ViewerBase,
                 response: Response) -> WatchPublic:
    """Two to four runs of one task on one draw (terrain, start, target) and condition.

    Episodes the runs have recorded on that draw are used as they are; for the others an
    evaluation job rolls the episode out (one per run) and stores it as a replay. The same
    request again returns the same watch (200) and queues again only failed rollouts.
    """
    out, created = watch.create(services.db, services.settings, body, viewer)
    if not created:
        response.status_code = 200
    return out


@router.get("/{watch_id}", dependencies=[CanRead])
def read_watch(watch_id: PathId, services: ServicesDep, viewer: ViewerBase) -> WatchPublic:
    """The watch's state and, per run, its colour and (once ready) replay and outcome."""
    return watch.read(services.db, watch_id, viewer)
