"""The built dashboard (``frontend/dist``), served at ``/`` by the API process itself.

Unknown paths outside ``/api`` get ``index.html``, so the browser's own routes
(``/runs/12``, ``/compare?task=2``) survive a reload. Hashed files under ``assets/`` are
cached for good; ``index.html`` never is, so a rebuilt dashboard shows at once.

The API token is never written into the page: the token file is readable by its owner
only, and anything served to loopback clients is readable by every local user. The
dashboard takes the token from the address fragment instead (``/#token=...``, which the
browser never sends to a server; see :func:`login_url`) or from the user, and keeps it
in the browser's local storage.
"""

from __future__ import annotations

import html
import json
from collections.abc import Callable
from importlib import resources
from pathlib import Path
from typing import Any, Final
from urllib.parse import quote

from fastapi import FastAPI, Request
from fastapi.openapi.docs import get_swagger_ui_html
from fastapi.responses import FileResponse, HTMLResponse, Response
from starlette.exceptions import HTTPException
from starlette.types import ASGIApp, Message, Receive, Scope, Send

from backend.api.errors import allowed_methods
from backend.errors import NotFoundError

API_PREFIX: Final = "api"
IMMUTABLE: Final = "public, max-age=31536000, immutable"
"""Vite puts a content hash in every name under ``assets/``."""
NO_CACHE: Final = "no-cache"


SECURITY_HEADERS: Final = (
    # No other site may frame the dashboard (clickjacking a signed-in page into launching or
    # cancelling); the viewer, on its own port, sets its own policy.
    (b"content-security-policy", b"frame-ancestors 'self'; base-uri 'self'; object-src 'none'"),
    (b"x-frame-options", b"SAMEORIGIN"),
    (b"x-content-type-options", b"nosniff"),
    (b"referrer-policy", b"no-referrer"),
)


class SecurityHeaders:
    """Adds :data:`SECURITY_HEADERS` to every HTTP response (dashboard pages, API docs, JSON
    and errors alike) that does not set them itself."""

    def __init__(self, app: ASGIApp) -> None:
        self.app = app

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http":
            await self.app(scope, receive, send)
            return

        async def with_headers(message: Message) -> None:
            if message["type"] == "http.response.start":
                headers = list(message.get("headers", []))
                have = {k.lower() for k, _ in headers}
                headers += [(k, v) for k, v in SECURITY_HEADERS if k not in have]
                message = {**message, "headers": headers}
            await send(message)

        await self.app(scope, receive, with_headers)


DOCS_ASSETS: Final = "/docs/assets"
_SWAGGER_FILES: Final = {"swagger-ui-bundle.js": "text/javascript",
                         "swagger-ui.css": "text/css", "favicon.png": "image/png"}


def mount_api_docs(app: FastAPI) -> None:
    """``/docs``: Swagger UI from the pinned ``fastapi-offline`` package, served by this
    process, never from a CDN (the page runs on the origin whose local storage holds the
    token). Create the app with ``docs_url=None``."""
    static = resources.files("fastapi_offline") / "static"

    async def docs_page() -> HTMLResponse:
        return get_swagger_ui_html(
            openapi_url=app.openapi_url or "/openapi.json", title=f"{app.title}: API",
            swagger_js_url=f"{DOCS_ASSETS}/swagger-ui-bundle.js",
            swagger_css_url=f"{DOCS_ASSETS}/swagger-ui.css",
            swagger_favicon_url=f"{DOCS_ASSETS}/favicon.png")

    async def docs_asset(name: str) -> Response:
        media = _SWAGGER_FILES.get(name)
        if media is None:
            raise NotFoundError(f"no API docs file {name}")
        return Response((static / name).read_bytes(), media_type=media,
                        headers={"Cache-Control": "public, max-age=86400"})

    app.add_api_route("/docs", docs_page, methods=["GET"], include_in_schema=False)
    app.add_api_route(DOCS_ASSETS + "/{name}", docs_asset, methods=["GET"],
                      include_in_schema=False)


def login_url(base_url: str, token: str) -> str:
    """The dashboard address that signs the browser in (the token stays out of server logs)."""
    return f"{base_url.rstrip('/')}/#token={quote(token, safe='')}"


def mount_dashboard(app: FastAPI, dist_dir: Path,
                    catalogue: Callable[[], Any] | None = None) -> None:
    """Serve ``dist_dir`` at ``/`` with a single-page-app fallback.

    Call it after every API router is included: the catch-all route matches last. Without
    a build, every page explains how to make one (status 503) and the API works as usual.
    ``catalogue`` (the public ``/api/meta`` body: no run data) is embedded in the page, so
    the dashboard starts without a round trip for it.
    """
    dist = dist_dir.resolve()

    async def dashboard(path: str, request: Request) -> Response:
        if path == API_PREFIX or path.startswith(API_PREFIX + "/"):
            allowed = allowed_methods(request.app, request.scope)
            if allowed:  # the path is an API route's, the method is not
                raise HTTPException(405, headers={"Allow": ", ".join(allowed)})
            raise NotFoundError(f"no API route {request.method} /{path}")
        index = dist / "index.html"
        if not index.is_file():
            return HTMLResponse(missing_build_page(dist), status_code=503,
                                headers={"Cache-Control": NO_CACHE})
        found = _file_in(dist, path)
        if found is not None:
            cache = IMMUTABLE if path.startswith("assets/") else NO_CACHE
            return FileResponse(found, headers={"Cache-Control": cache})
        if "." in path.rsplit("/", 1)[-1]:
            # A missing file (an old asset, a typo), not a page of the app.
            return Response(f"/{path} not found\n", status_code=404, media_type="text/plain")
        if catalogue is None:
            return FileResponse(index, media_type="text/html",
                                headers={"Cache-Control": NO_CACHE})
        return HTMLResponse(_with_catalogue(index.read_text(encoding="utf-8"), catalogue()),
                            headers={"Cache-Control": NO_CACHE})

    app.add_api_route("/{path:path}", dashboard, methods=["GET", "HEAD"],
                      include_in_schema=False, name="dashboard")


def _with_catalogue(page: str, data: Any) -> str:
    """``page`` with ``data`` as a JSON script element (every ``<`` escaped: no text in it
    can end the element)."""
    text = json.dumps(data, separators=(",", ":")).replace("<", "\\u003c")
    tag = f'<script id="hddrl-meta" type="application/json">{text}</script>'
    return page.replace("</head>", f"{tag}</head>", 1)


def _file_in(root: Path, path: str) -> Path | None:
    """``root/path`` if it is a regular file inside ``root`` (no escaping with ``..``)."""
    if not path:
        return None
    try:
        candidate = (root / path).resolve()
    except (OSError, ValueError):
        return None
    if not candidate.is_relative_to(root) or not candidate.is_file():
        return None
    return candidate


def missing_build_page(dist: Path) -> str:
    # Not the absolute path: error pages tell no one how the server's disk is laid out.
    where = html.escape(f"{dist.parent.name}/{dist.name}")
    return f"""<!doctype html>
<html lang="en"><head><meta charset="utf-8"><title>hddrl: dashboard not built</title>
<style>
body {{ font: 15px/1.5 system-ui, sans-serif; max-width: 42rem; margin: 4rem auto;
        padding: 0 1rem; color: #1d232b; }}
code, pre {{ background: #f1f3f6; border-radius: 4px; padding: .1rem .3rem; }}
pre {{ padding: .75rem 1rem; }}
</style></head>
<body>
<h1>The dashboard is not built</h1>
<p>The API is running (<a href="/docs">/docs</a>, <a href="/api/health">/api/health</a>),
but there is no <code>index.html</code> in <code>{where}</code>.</p>
<p>Build it once (Node 20.19 or newer), then reload this page:</p>
<pre>cd frontend &amp;&amp; npm ci &amp;&amp; npm run build</pre>
</body></html>
"""
