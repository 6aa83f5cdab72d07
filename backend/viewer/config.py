"""The viewer's settings, read once from ``HDDRL_VIEWER_*`` variables.

The API reads them too: it links every replay to the viewer (``viewer_url``), so the
dashboard never has to know the viewer's port.
"""

from __future__ import annotations

import logging
from typing import Any, Literal
from urllib.parse import urlencode

from pydantic import Field, ValidationError, field_validator
from pydantic_settings import BaseSettings, SettingsConfigDict

log = logging.getLogger(__name__)


class ViewerSettings(BaseSettings):
    """Every field can be set as ``HDDRL_VIEWER_<FIELD>``."""

    model_config = SettingsConfigDict(env_prefix="HDDRL_VIEWER_", frozen=True, extra="ignore")

    enabled: bool = True
    """``hddrl up`` starts the viewer beside the API."""
    port: int | None = Field(default=None, ge=1, le=65_535)
    """The viewer's port; None means the API's port + 1."""
    url: str = ""
    """Base URL the API links to (behind a proxy, say); empty means the host the API was
    reached at, on the viewer's port."""
    poll_s: float = Field(default=2.0, gt=0, le=3600)
    """How often live mode asks the API for a newer live episode."""
    fps: float = Field(default=30.0, gt=0, le=120)
    """Pose updates per second sent to each browser while it plays."""
    max_unauthenticated: int = Field(default=64, ge=1, le=10_000)
    """Connections at once that have not shown a valid token (in the handshake or at the
    token form); more are closed at once (1013, try again later)."""
    handshake_timeout_s: float = Field(default=10.0, gt=0, le=300)
    """How long a new connection may take to answer the handshake (the page's query string
    and token) before it is closed. It holds no thread meanwhile."""
    rendering: Literal["full", "light"] = "full"
    """``light``: no environment map and no shadows, for browsers without a GPU (software
    WebGL renders the full scene slowly)."""

    @field_validator("url")
    @classmethod
    def _url_is_http(cls, v: str) -> str:
        if v and not v.startswith(("http://", "https://")):
            raise ValueError("url must start with http:// or https://")
        return v.rstrip("/")

    def viewer_port(self, api_port: int) -> int:
        return self.port if self.port is not None else api_port + 1

    def base_url(self, scheme: str, host: str, api_port: int) -> str:
        """The viewer's base URL as seen by a client that reached the API at ``host``."""
        if self.url:
            return self.url
        bracketed = f"[{host}]" if ":" in host else host
        return f"{scheme}://{bracketed}:{self.viewer_port(api_port)}"


def viewer_link(base: str, **query: Any) -> str:
    """``base/?k=v...`` with the None values left out."""
    given = {k: v for k, v in query.items() if v is not None}
    return f"{base}/?{urlencode(given)}" if given else f"{base}/"


def load_viewer_settings(**overrides: Any) -> ViewerSettings:
    """From the environment, explicit values (CLI flags) taking precedence."""
    return ViewerSettings(**{k: v for k, v in overrides.items() if v is not None})


def link_settings() -> ViewerSettings:
    """What the API links with: bad ``HDDRL_VIEWER_*`` values are logged (the viewer itself
    refuses to start on them) and the defaults used, so the API still starts."""
    try:
        return load_viewer_settings()
    except ValidationError as exc:
        log.error("viewer settings: %s; linking to the default viewer port", exc)
        return ViewerSettings.model_construct()
