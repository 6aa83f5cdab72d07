"""The FastAPI application, built from one Settings object."""

from __future__ import annotations

import asyncio
import contextlib
import logging
import time
from collections.abc import AsyncIterator
from pathlib import Path

import sqlalchemy as sa
from fastapi import FastAPI
from starlette.concurrency import run_in_threadpool

from backend.api import openapi
from backend.api.deps import Services
from backend.api.errors import Gate, SafeJSONResponse, install_error_handlers
from backend.api.routes import (
    bundles,
    compare,
    estimate,
    evaluations,
    examples,
    health,
    meta,
    replays,
    runs,
    studies,
    videos,
    watch,
    worker,
)
from backend.api.routes import jobs as job_routes
from backend.auth import ensure_token
from backend.db import Database
from backend.services import artifacts, jobs
from backend.services import meta as meta_service
from backend.services.artifacts import ArtifactStore
from backend.settings import Settings
from backend.static import SecurityHeaders, mount_api_docs, mount_dashboard
from backend.viewer.config import link_settings

log = logging.getLogger(__name__)
ROOT = Path(__file__).resolve().parent.parent


def build_services(settings: Settings) -> Services:
    settings.data_dir.mkdir(parents=True, exist_ok=True)
    db = Database(settings)
    with db.read() as s:
        revision = s.execute(sa.text("SELECT version_num FROM alembic_version")).scalar()
    return Services(settings=settings, db=db, token=ensure_token(settings.token_path),
                    read_token=ensure_token(settings.read_token_path),
                    store=ArtifactStore(settings.artifact_dir), schema_revision=revision)


ORPHAN_SWEEP_S = 3600.0


async def _collect_orphans(services: Services) -> None:
    try:
        n = await run_in_threadpool(artifacts.collect_orphans, services.db, services.store)
    except Exception:  # the next sweep retries
        log.exception("collecting orphaned artifact files failed")
        return
    if n:
        log.info("removed %d artifact file(s) no record points at", n)


async def _recover_forever(services: Services) -> None:
    """Requeue jobs of lost workers even when no worker asks for work; now and then,
    remove artifact files that interrupted uploads left behind."""
    swept = time.monotonic()
    while True:
        await asyncio.sleep(services.settings.recovery_every_s)
        if time.monotonic() - swept > ORPHAN_SWEEP_S:
            swept = time.monotonic()
            await _collect_orphans(services)
        if services.trouble.recent(services.settings.heartbeat_timeout_s):
            continue  # workers could not report: their silence is not theirs to pay for
        try:
            n = await run_in_threadpool(jobs.recover_stale, services.db, services.settings)
        except Exception:  # a failed sweep must not end the loop; the next one retries
            log.exception("stale job recovery failed")
            continue
        if n:
            log.warning("requeued or ended %d job(s) whose worker stopped sending heartbeats", n)


def create_app(settings: Settings) -> FastAPI:
    """The app; the database must already be migrated (``backend.migrate.upgrade``)."""
    services = build_services(settings)

    @contextlib.asynccontextmanager
    async def lifespan(_app: FastAPI) -> AsyncIterator[None]:
        refreshed = await run_in_threadpool(jobs.refresh_leases, services.db)
        if refreshed:
            log.info("%d running job(s) get one heartbeat timeout to reconnect", refreshed)
        await _collect_orphans(services)
        task = asyncio.create_task(_recover_forever(services))
        try:
            yield
        finally:
            task.cancel()
            with contextlib.suppress(asyncio.CancelledError):
                await task
            services.db.dispose()

    app = FastAPI(
        title="hddrl experiment service",
        version="0.1.0",
        description="Queue training and evaluation runs, collect curves and results, compare "
                    "architectures against the paper. Mutating and worker calls need "
                    "'Authorization: Bearer <token>' (the token is in DATA_DIR/token).",
        lifespan=lifespan,
        default_response_class=SafeJSONResponse,
        docs_url=None, redoc_url=None,  # /docs is served from a pinned package, below
    )
    app.state.services = services
    app.state.viewer_settings = link_settings()  # the replays' viewer links
    install_error_handlers(app)
    openapi.install(app)
    for module in (health, meta, runs, studies, job_routes, estimate, evaluations, compare,
                   worker, replays, videos, watch, bundles, examples):
        app.include_router(module.router)
    app.state.trouble = services.trouble
    app.add_middleware(Gate, token=services.token, hosts=settings.host_names,
                       max_json=settings.max_body_bytes, max_upload=settings.max_artifact_bytes,
                       max_form=settings.max_form_bytes)
    app.add_middleware(SecurityHeaders)  # outermost: the Gate's own refusals get them too
    mount_api_docs(app)
    # Last: the dashboard's catch-all route must not shadow an API route.
    catalogue = meta_service.meta(settings).model_dump(mode="json")  # computed once, here
    mount_dashboard(app, settings.dashboard_dir or ROOT / "frontend" / "dist",
                    catalogue=lambda: catalogue)
    return app
