"""What handlers need, as ``Annotated`` dependency aliases."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Annotated

from fastapi import Depends, Request
from fastapi.security import HTTPAuthorizationCredentials, HTTPBearer

from backend.auth import is_loopback, token_matches
from backend.db import Database
from backend.errors import UnauthorizedError
from backend.services.artifacts import ArtifactStore
from backend.services.compare import CompareCache
from backend.services.metrics import KeyCache
from backend.settings import Settings


@dataclass
class Services:
    """Everything a request may use, built once per app from the settings."""

    settings: Settings
    db: Database
    token: str
    store: ArtifactStore
    keys: KeyCache = field(default_factory=KeyCache)
    compare_cache: CompareCache = field(default_factory=CompareCache)
    schema_revision: str | None = None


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
    """Reads are open to loopback clients (unless disabled); others need the token."""
    client = request.client.host if request.client else None
    if services.settings.open_local_reads and is_loopback(client):
        return
    require_token(request, services, _creds)


Authorized = Depends(require_token)
CanRead = Depends(read_access)
