"""The catalogue: tasks, architectures, launchable fields, evaluation conditions."""

from __future__ import annotations

from fastapi import APIRouter

from backend.api.deps import CanRead, ServicesDep
from backend.schemas import Meta
from backend.services import meta as meta_service

router = APIRouter(prefix="/api", tags=["meta"])


@router.get("/meta", dependencies=[CanRead])
def read_meta(services: ServicesDep) -> Meta:
    """What the dashboard offers and how the service checks it, from the engine's own
    definitions and this service's limits."""
    return meta_service.meta(services.settings)
