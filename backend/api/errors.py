"""The one place where exceptions become HTTP responses."""

from __future__ import annotations

import json
import logging
from collections.abc import MutableMapping
from typing import Any

import orjson
from fastapi import FastAPI, Request
from fastapi.exceptions import RequestValidationError
from fastapi.responses import JSONResponse
from starlette.exceptions import HTTPException as StarletteHTTPException
from starlette.types import ASGIApp, Message, Receive, Scope, Send

from backend.errors import PayloadTooLargeError, ServiceError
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


def _error(status: int, detail: str, field: str | None, kind: str, **extra: Any) -> JSONResponse:
    return SafeJSONResponse({"detail": detail, "field": field, "error": kind, **extra},
                            status_code=status)


def _loc(loc: tuple[int | str, ...]) -> str:
    parts = [str(p) for p in loc]
    if parts and parts[0] in {"body", "query", "path", "header"}:
        parts = parts[1:] or parts
    return ".".join(parts)


def install_error_handlers(app: FastAPI) -> None:
    async def service_error(_req: Request, exc: Exception) -> JSONResponse:
        assert isinstance(exc, ServiceError)
        if exc.status_code >= 500:
            log.error("%s", exc.message)
        return _error(exc.status_code, exc.message, exc.field, type(exc).__name__)

    async def validation_error(_req: Request, exc: Exception) -> JSONResponse:
        assert isinstance(exc, RequestValidationError)
        errors = [{"field": _loc(tuple(e.get("loc", ()))), "message": str(e.get("msg", ""))}
                  for e in exc.errors()]
        detail = "; ".join(f"{e['field']}: {e['message']}" for e in errors[:10])
        return _error(422, detail or "invalid request", errors[0]["field"] if errors else None,
                      "InvalidInputError", errors=errors[:50])

    async def http_error(_req: Request, exc: Exception) -> JSONResponse:
        assert isinstance(exc, StarletteHTTPException)
        return _error(exc.status_code, str(exc.detail), None, "HTTPError")

    async def unexpected(_req: Request, exc: Exception) -> JSONResponse:
        log.exception("unhandled error", exc_info=exc)
        return _error(500, f"internal error: {type(exc).__name__}", None, "InternalError")

    app.add_exception_handler(ServiceError, service_error)
    app.add_exception_handler(RequestValidationError, validation_error)
    app.add_exception_handler(StarletteHTTPException, http_error)
    app.add_exception_handler(Exception, unexpected)


class BodyLimit:
    """Refuse request bodies above a limit with 413, before they are read into memory.

    Artifact uploads (PUT) have their own, larger limit and are streamed to disk.
    """

    def __init__(self, app: ASGIApp, max_json: int, max_upload: int) -> None:
        self.app = app
        self.max_json = max_json
        self.max_upload = max_upload

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http":
            await self.app(scope, receive, send)
            return
        limit = self.max_upload if scope["method"] == "PUT" else self.max_json
        declared = _content_length(scope)
        if declared is not None and (declared < 0 or declared > limit):
            response = _error(413, f"request body larger than {limit} bytes", None,
                              "PayloadTooLargeError")
            await response(scope, receive, send)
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


def _content_length(scope: MutableMapping[str, Any]) -> int | None:
    for name, value in scope.get("headers", []):
        if name == b"content-length":
            try:
                return int(value)
            except ValueError:
                return -1
    return None

