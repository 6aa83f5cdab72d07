"""The one exception hierarchy of the service.

Services raise these; ``backend.api.errors`` maps them to HTTP responses in one place.
Each class's docstring is its default message.
"""

from __future__ import annotations

import re
from typing import ClassVar

_ABSOLUTE_PATH = re.compile(r"(?<![\w.:/~-])/(?!api/)(?:[\w.@+-]+/)+[\w.@+-]*")
"""A POSIX path of two or more components not inside a word, URL or relative path (API
routes, ``/api/...``, are no server paths)."""


def without_paths(text: str) -> str:
    """``text`` with each absolute server path cut to its last part or two
    (``/srv/data/work/worker-0/run-3/checkpoints/latest.pt`` -> ``.../checkpoints/latest.pt``):
    error texts tell no client how the server's disk is laid out."""
    def cut(m: re.Match[str]) -> str:
        parts = [p for p in m.group(0).split("/") if p]
        return ".../" + "/".join(parts[-min(2, len(parts) - 1):])

    return _ABSOLUTE_PATH.sub(cut, text)


class ServiceError(Exception):
    """The request could not be served."""

    status_code: ClassVar[int] = 400

    def __init__(self, message: str | None = None, *, field: str | None = None) -> None:
        self.message = message or (self.__doc__ or "").strip()
        self.field = field
        super().__init__(self.message)


class InvalidInputError(ServiceError):
    """A value in the request is invalid."""

    status_code = 422


class NotFoundError(ServiceError):
    """No such resource."""

    status_code = 404


class ConflictError(ServiceError):
    """The resource is not in a state that allows this."""

    status_code = 409


class LeaseLostError(ConflictError):
    """This worker no longer holds the job (it was requeued, finished or cancelled)."""


class QueueFullError(ServiceError):
    """The queue holds as many jobs of this kind as the service allows; wait for some to
    finish or cancel some."""

    status_code = 429


class UnauthorizedError(ServiceError):
    """A valid 'Authorization: Bearer <token>' header is required."""

    status_code = 401


class PayloadTooLargeError(ServiceError):
    """The request body is too large."""

    status_code = 413


class InsufficientStorageError(ServiceError):
    """The service is out of disk space."""

    status_code = 507


class UnavailableError(ServiceError):
    """The service is busy; retry shortly."""

    status_code = 503
