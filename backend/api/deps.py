"""What handlers need, as ``Annotated`` dependency aliases."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Annotated

from fastapi import Depends, Request
from fastapi.security import HTTPAuthorizationCredentials, HTTPBearer

from backend.api.errors import Trouble
from backend.auth import is_loopback, token_matches
from backend.db import Database
from backend.errors import UnauthorizedError
from backend.services.artifacts import ArtifactStore
from backend.services.compare import CompareCache
from backend.services.estimate import WorkersSeen
from backend.services.metrics import KeyCache
from backend.settings import Settings


@dataclass
class Services:
    """Everything a request may use, built once per app from the settings."""

    settings: Settings
    db: Database
    token: str
    """Allows everything."""
    store: ArtifactStore
    read_token: str = ""
    """Allows reads only: what the viewer reads the API with."""
    keys: KeyCache = field(default_factory=KeyCache)
    compare_cache: CompareCache = field(default_factory=CompareCache)
    schema_revision: str | None = None
    trouble: Trouble = field(default_factory=Trouble)
    """When the service last could not write, and why (see ``Trouble``)."""
    workers: WorkersSeen = field(default_factory=WorkersSeen)
    """Workers that asked for work lately (the Launch form's estimate)."""


def _services(request: Request) -> Services:
    services: Services = request.app.state.services
    return services


ServicesDep = Annotated[Services, Depends(_services)]

_bearer = HTTPBearer(auto_error=False, description="The token in DATA_DIR/token")
Credentials = Annotated[HTTPAuthorizationCredentials | None, Depends(_bearer)]


def require_token(request: Request, services: ServicesDep, _creds: Credentials) -> None:
    if not token_matches(request.headers.get("authorization"), services.token):
        raise UnauthorizedError()


def read_access(request: Request, services: ServicesDep, _creds: Credentials) -> None:
    """Reads are open to loopback clients (unless disabled); others need a token."""
    client = request.client.host if request.client else None
    if services.settings.open_local_reads and is_loopback(client):
        return
    if token_scope(request, services) is None:
        raise UnauthorizedError()


def token_scope(request: Request, services: Services) -> str | None:
    """"full" or "read" for a valid bearer token, else None."""
    header = request.headers.get("authorization")
    if token_matches(header, services.token):
        return "full"
    if services.read_token and token_matches(header, services.read_token):
        return "read"
    return None


Authorized = Depends(require_token)
CanRead = Depends(read_access)
