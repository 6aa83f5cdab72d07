"""The viewer's view of the service: a few GET requests over HTTP.

The viewer reads replays through the public API, like any client, so it can run beside
the API (``hddrl up``) or on its own (``python -m backend.viewer --api URL``).
"""

from __future__ import annotations

import logging
from pathlib import Path
from typing import Any

import httpx

from worker.service.protocol import TokenFileError, read_token_file

log = logging.getLogger(__name__)


class ViewerError(Exception):
    """The viewer could not get what it asked the service for."""


class ApiClient:
    def __init__(self, api_url: str, token: str | None = None, timeout_s: float = 30.0) -> None:
        headers = {"Authorization": f"Bearer {token}"} if token else {}
        self.http = httpx.Client(base_url=api_url.rstrip("/"), headers=headers,
                                 timeout=timeout_s)

    @classmethod
    def from_token_file(cls, api_url: str, token_file: Path | None) -> ApiClient:
        token = None
        if token_file is not None and token_file.is_file():
            try:
                token = read_token_file(token_file)
            except TokenFileError as exc:  # as before: no token; the page asks for one
                log.warning("%s; the viewer starts without a token", exc)
        return cls(api_url, token)

    def close(self) -> None:
        self.http.close()

    def _get(self, path: str, **params: Any) -> Any:
        query = {k: v for k, v in params.items() if v is not None}
        try:
            resp = self.http.get(path, params=query)
        except httpx.HTTPError as exc:
            raise ViewerError(f"the service is unreachable ({exc})") from None
        if resp.status_code >= 400:
            try:
                detail = resp.json().get("detail", resp.text)
            except ValueError:
                detail = resp.text[:300]
            raise ViewerError(f"GET {path}: {resp.status_code} {detail}")
        return resp.json()

    def token_valid(self, token: str) -> bool:
        """Whether the service accepts ``token`` (the API's ``/api/auth``)."""
        if not token or len(token) > 512:
            return False
        try:
            resp = self.http.get("/api/auth", headers={"Authorization": f"Bearer {token}"})
        except httpx.HTTPError as exc:
            raise ViewerError(f"the service is unreachable ({exc})") from None
        if resp.status_code == 401:
            return False
        if resp.status_code >= 400:
            raise ViewerError(f"GET /api/auth: {resp.status_code}")
        return True

    def runs(self, limit: int = 200) -> list[dict[str, Any]]:
        """Newest first."""
        page: dict[str, Any] = self._get("/api/runs", limit=limit)
        items: list[dict[str, Any]] = page["items"]
        return items

    def run(self, run_id: int) -> dict[str, Any]:
        run: dict[str, Any] = self._get(f"/api/runs/{run_id}")
        return run

    def replays(self, run_id: int, source: str | None = None,
                limit: int | None = None) -> list[dict[str, Any]]:
        """Live first (newest first), then evaluation episodes."""
        items: list[dict[str, Any]] = self._get(f"/api/runs/{run_id}/replays", source=source,
                                                limit=limit)
        return items

    def replay(self, replay_id: int) -> dict[str, Any]:
        replay: dict[str, Any] = self._get(f"/api/replays/{replay_id}")
        return replay

    def watch(self, watch_id: int) -> dict[str, Any]:
        """Runs side by side on one draw: state, colours and (once ready) replay ids."""
        watch: dict[str, Any] = self._get(f"/api/watch/{watch_id}")
        return watch
