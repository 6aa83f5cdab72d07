"""The one place where exceptions become HTTP responses."""

from __future__ import annotations

import errno
import json
import logging
import threading
import time
from collections.abc import MutableMapping
from typing import Any, Final

import orjson
from fastapi import FastAPI, Request
from fastapi.exceptions import RequestValidationError
from fastapi.responses import JSONResponse
from sqlalchemy.exc import DBAPIError
from starlette.exceptions import HTTPException as StarletteHTTPException
from starlette.routing import Match
from starlette.types import ASGIApp, Message, Receive, Scope, Send

from backend.auth import token_matches
from backend.errors import (
    InsufficientStorageError,
    PayloadTooLargeError,
    ServiceError,
    UnauthorizedError,
    UnavailableError,
    without_paths,
)
from backend.hosts import LOOPBACK_NAMES, host_name
from worker.jsonsafe import finite

log = logging.getLogger(__name__)


class SafeJSONResponse(JSONResponse):
    """Fast JSON (orjson) that cannot fail: NaN becomes null, and text orjson refuses
    (lone surrogates that came in through JSON escapes) is written ASCII-escaped."""

    def render(self, content: Any) -> bytes:
        try:
            return orjson.dumps(content, option=orjson.OPT_NON_STR_KEYS)
        except TypeError:
            return json.dumps(finite(content), ensure_ascii=True, default=str,
                              separators=(",", ":")).encode("ascii")


def _error(status: int, detail: str, field: str | None, kind: str, *,
           headers: dict[str, str] | None = None, **extra: Any) -> JSONResponse:
    # The one place every error body is made: no server path leaves through it.
    return SafeJSONResponse({"detail": without_paths(detail), "field": field, "error": kind,
                             **extra},
                            status_code=status, headers=headers)


RETRY_AFTER_S = 2


class Trouble:
    """The last time the service could not write (database locked, disk full), and why.

    While it is recent, workers' missing heartbeats are the service's fault, not theirs:
    recovery waits, and their runs show as stalled with this reason.
    """

    def __init__(self) -> None:
        self._lock = threading.Lock()
        self._at: float | None = None
        self.reason = ""

    def note(self, reason: str) -> None:
        with self._lock:
            self._at, self.reason = time.monotonic(), reason

    def recent(self, within_s: float) -> str | None:
        """The reason, if the last trouble is younger than ``within_s``."""
        with self._lock:
            if self._at is None or time.monotonic() - self._at > within_s:
                return None
            return self.reason


def storage_error(exc: BaseException) -> ServiceError | None:
    """What a database or file system failure means for the client: busy (503, retry
    soon) or out of space (507); None for anything else."""
    if isinstance(exc, ServiceError):
        return exc if isinstance(exc, UnavailableError | InsufficientStorageError) else None
    if isinstance(exc, OSError) and exc.errno in (errno.ENOSPC, errno.EDQUOT, errno.EFBIG):
        return InsufficientStorageError("the service's disk is full; free space and retry")
    if not isinstance(exc, DBAPIError):
        return None
    text = str(exc.orig).lower()
    code = str(getattr(exc.orig, "sqlstate", "") or "")
    if "disk is full" in text or "disk full" in text or code == "53100":
        return InsufficientStorageError("the database's disk is full; free space and retry")
    if ("database is locked" in text or "database table is locked" in text
            or code in ("55P03", "40P01", "57014", "53300")):
        return UnavailableError("the database is busy (locked by another writer); retry "
                                "shortly")
    return None


def _loc(loc: tuple[int | str, ...]) -> str:
    parts = [str(p) for p in loc]
    if parts and parts[0] in {"body", "query", "path", "header"}:
        parts = parts[1:] or parts
    return ".".join(parts)


DOCUMENTED_METHODS: Final = ("GET", "POST", "PUT", "PATCH", "DELETE")
"""What ``Allow`` lists (HEAD and OPTIONS are the framework's, never documented)."""


def allowed_methods(app: Any, scope: MutableMapping[str, Any]) -> list[str]:
    """The methods some API route answers at this request's path (the dashboard's
    catch-all page route left out)."""
    literal = literal_methods(app, str(scope.get("path", "")))
    if literal:
        return literal
    allowed = []
    for method in DOCUMENTED_METHODS:
        probe = {**scope, "method": method}
        if any(route.matches(probe)[0] == Match.FULL and getattr(route, "name", None) !=
               "dashboard" for route in app.router.routes):
            allowed.append(method)
    return allowed


def literal_methods(app: Any, path: str) -> list[str]:
    """The methods of a path without parameters (``/api/runs/tags``) as the API document
    lists them: that path is those routes', not a parametrised one's (``/api/runs/{run_id}``)
    whose id it cannot be."""
    item = app.openapi().get("paths", {}).get(path) if "{" not in path else None
    return [m for m in DOCUMENTED_METHODS if item and m.lower() in item]


def _method_not_allowed(req: Request, allowed: list[str]) -> JSONResponse:
    return _error(405, "Method Not Allowed", None, "HTTPError",
                  headers={"Allow": ", ".join(allowed)})


def install_error_handlers(app: FastAPI) -> None:
    def storage(req: Request, exc: ServiceError) -> JSONResponse:
        trouble: Trouble = req.app.state.trouble
        trouble.note(exc.message)
        log.warning("%s %s: %s", req.method, req.url.path, exc.message)
        headers = {"Retry-After": str(RETRY_AFTER_S)}
        return _error(exc.status_code, exc.message, None, type(exc).__name__, headers=headers)

    async def service_error(req: Request, exc: Exception) -> JSONResponse:
        assert isinstance(exc, ServiceError)
        if storage_error(exc) is not None:
            return storage(req, exc)
        if exc.status_code >= 500:
            log.error("%s", exc.message)
        return _error(exc.status_code, exc.message, exc.field, type(exc).__name__)

    async def validation_error(req: Request, exc: Exception) -> JSONResponse:
        assert isinstance(exc, RequestValidationError)
        if any(tuple(e.get("loc", ()))[:1] == ("path",) for e in exc.errors()):
            # PATCH /api/runs/tags: no run id, and the route that path names has no PATCH.
            literal = literal_methods(req.app, req.url.path)
            if literal:
                return _method_not_allowed(req, literal)
        errors = [{"field": _loc(tuple(e.get("loc", ()))), "message": str(e.get("msg", ""))}
                  for e in exc.errors()]
        detail = "; ".join(f"{e['field']}: {e['message']}" for e in errors[:10])
        return _error(422, detail or "invalid request", errors[0]["field"] if errors else None,
                      "InvalidInputError", errors=errors[:50])

    async def http_error(req: Request, exc: Exception) -> JSONResponse:
        assert isinstance(exc, StarletteHTTPException)
        headers = dict(exc.headers) if exc.headers else None
        if exc.status_code == 405 and req.url.path.startswith("/api/"):
            # The framework names one route's methods; a path may have several routes.
            allowed = allowed_methods(req.app, req.scope)
            if not allowed:  # only the dashboard's pages matched: no such API route
                return _error(404, f"no API route {req.method} {req.url.path}", None,
                              "NotFoundError")
            return _method_not_allowed(req, allowed)
        return _error(exc.status_code, str(exc.detail), None, "HTTPError", headers=headers)

    async def unexpected(req: Request, exc: Exception) -> JSONResponse:
        mapped = storage_error(exc)
        if mapped is not None:
            return storage(req, mapped)
        log.exception("unhandled error", exc_info=exc)
        return _error(500, f"internal error: {type(exc).__name__}", None, "InternalError")

    app.add_exception_handler(ServiceError, service_error)
    app.add_exception_handler(RequestValidationError, validation_error)
    app.add_exception_handler(StarletteHTTPException, http_error)
    app.add_exception_handler(DBAPIError, unexpected)
    app.add_exception_handler(OSError, unexpected)
    app.add_exception_handler(Exception, unexpected)


READ_METHODS = frozenset({"GET", "HEAD", "OPTIONS"})
class Gate:
    """What every request passes before anything reads its body.

    * The ``Host`` header must name this service (DNS rebinding: a page of another site
      that resolves its name to 127.0.0.1 must not read the API): 400 otherwise.
    * Requests that change anything need the token, checked here, so an anonymous client
      cannot make the server read and parse a large body: 401.
    * Bodies are bounded (declared or chunked): uploads by ``max_upload``, the worker
      protocol by ``max_json``, everything else by the small ``max_form``: 413.
    """

    def __init__(self, app: ASGIApp, *, token: str, hosts: frozenset[str], max_json: int,
                 max_upload: int, max_form: int) -> None:
        self.app = app
        self.token = token
        self.any_host = "*" in hosts
        self.hosts = frozenset(host_name(h) for h in hosts) | LOOPBACK_NAMES
        self.max_json = max_json
        self.max_upload = max_upload
        self.max_form = max_form

    def _limit(self, scope: Scope) -> int:
        if scope["method"] == "PUT":
            return self.max_upload
        return self.max_json if scope["path"].startswith("/api/worker/") else self.max_form

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] not in ("http", "websocket"):
            await self.app(scope, receive, send)
            return
        headers = {k.decode("latin-1"): v.decode("latin-1") for k, v in scope["headers"]}
        host = host_name(headers.get("host", ""))
        if not self.any_host and host not in self.hosts:
            await _error(400, "unknown Host header: this service answers only to its own "
                         "names (HDDRL_ALLOWED_HOSTS)", None, "InvalidHostError")(
                scope, receive, send)
            return
        if scope["type"] != "http":
            await self.app(scope, receive, send)
            return
        if scope["method"] not in READ_METHODS and scope["path"].startswith("/api/") and not (
                token_matches(headers.get("authorization"), self.token)):
            await _error(401, UnauthorizedError().message, None, "UnauthorizedError")(
                scope, receive, send)
            return
        limit = self._limit(scope)
        declared = _content_length(scope)
        if declared is not None and (declared < 0 or declared > limit):
            response = _error(413, f"request body larger than {limit} bytes", None,
                              "PayloadTooLargeError")
            await response(scope, receive, send)
            return
        if scope["method"] != "PUT" and declared is None:
            await self._buffered(scope, receive, send, limit)
            return
        seen = 0

        async def counted() -> Message:
            nonlocal seen
            message = await receive()
            if message["type"] == "http.request":
                seen += len(message.get("body", b""))
                if seen > limit:
                    raise PayloadTooLargeError(f"request body larger than {limit} bytes")
            return message

        await self.app(scope, counted, send)

    async def _buffered(self, scope: Scope, receive: Receive, send: Send, limit: int) -> None:
        """A body of unknown length (chunked): read it here, up to the limit, so that the
        answer to too much is 413 (the framework reports a failed read as a parse error)."""
        parts: list[bytes] = []
        size = 0
        while True:
            message = await receive()
            if message["type"] != "http.request":
                break
            chunk = message.get("body", b"")
            size += len(chunk)
            if size > limit:
                await _error(413, f"request body larger than {limit} bytes", None,
                             "PayloadTooLargeError")(scope, receive, send)
                return
            parts.append(chunk)
            if not message.get("more_body", False):
                break
        body = b"".join(parts)
        sent = False

        async def replay() -> Message:
            nonlocal sent
            if not sent:
                sent = True
                return {"type": "http.request", "body": body, "more_body": False}
            return await receive()

        await self.app(scope, replay, send)


def _content_length(scope: MutableMapping[str, Any]) -> int | None:
    for name, value in scope.get("headers", []):
        if name == b"content-length":
            try:
                return int(value)
            except ValueError:
                return -1
    return None
