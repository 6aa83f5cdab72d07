"""The Launch form's estimate of wall time."""

from __future__ import annotations

from typing import Annotated

from fastapi import APIRouter, Query

from backend.api.deps import CanRead, ServicesDep
from backend.schemas import MAX_STEPS, ArchCode
from backend.services.estimate import Estimate, estimate

router = APIRouter(prefix="/api", tags=["runs"])


@router.get("/estimate", dependencies=[CanRead])
def estimate_launch(
    services: ServicesDep,
    task: Annotated[int, Query(ge=1, le=3)],
    arch: ArchCode,
    total_steps: Annotated[int, Query(ge=1, le=MAX_STEPS, description="per run")],
    runs: Annotated[int, Query(ge=1, le=10_000)] = 1,
) -> Estimate:
    """Wall time of ``runs`` runs of ``total_steps`` each, from recent runs' throughput."""
    return estimate(services.db, services.workers, task, arch, total_steps, runs)
