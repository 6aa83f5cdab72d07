"""The API token: random, created on first start, readable by its owner only."""

from __future__ import annotations

import hmac
import ipaddress
import os
import secrets
from pathlib import Path

from backend.errors import ServiceError
from worker.service.protocol import TokenFileError as ProtocolTokenError
from worker.service.protocol import read_token_file


class TokenFileError(ServiceError):
    """The token file cannot be used."""

    status_code = 500


def ensure_token(path: Path) -> str:
    """Read the token at ``path``, creating a new random one (mode 600) if there is none."""
    path.parent.mkdir(parents=True, exist_ok=True)
    try:
        fd = os.open(path, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o600)
    except FileExistsError:
        return read_token(path)
    with os.fdopen(fd, "w", encoding="utf-8") as fh:
        fh.write(secrets.token_urlsafe(32) + "\n")
    return read_token(path)


def read_token(path: Path) -> str:
    try:
        return read_token_file(path)
    except ProtocolTokenError as exc:
        raise TokenFileError(str(exc)) from None


def token_matches(header: str | None, token: str) -> bool:
    if not header or not header.startswith("Bearer "):
        return False
    return hmac.compare_digest(header[len("Bearer "):].strip().encode(), token.encode())


def is_loopback(host: str | None) -> bool:
    if not host:
        return False
    try:
        return ipaddress.ip_address(host).is_loopback
    except ValueError:
        return host == "localhost"
