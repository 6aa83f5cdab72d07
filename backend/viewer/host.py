"""What a browser's :class:`~backend.viewer.session.Session` needs of the viewer that hosts
it (a Protocol: the session never imports the server, and a test may host it in anything
that has these)."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any, Protocol

from backend.viewer.client import ApiClient
from backend.viewer.config import ViewerSettings
from backend.viewer.episode import Episode


class SessionHost(Protocol):
    api: ApiClient
    """The API, read with the viewer's read-only token."""
    settings: ViewerSettings

    def authorized(self, token: str) -> bool:
        """Whether the API accepts a browser's ``token``."""
        ...

    def episode(self, summary: dict[str, Any]) -> Episode:
        """The drawable episode of a replay listed by the API (shared, cached)."""
        ...

    def group(self, replay_ids: list[int]) -> list[Episode]:
        """The episodes of a watch, on one terrain patch."""
        ...

    def prepare(self, replay_id: int) -> int:
        """Build a replay known only by id; its run's id."""
        ...

    def submit(self, fn: Callable[[], None]) -> None:
        """Run ``fn`` off the clock thread."""
        ...
