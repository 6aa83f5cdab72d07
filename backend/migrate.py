"""Applying the Alembic migrations from code (at start, and in tests)."""

from __future__ import annotations

import contextlib
import os
from pathlib import Path

import sqlalchemy as sa
from alembic import command
from alembic.config import Config

ROOT = Path(__file__).resolve().parent.parent
ALEMBIC_INI = ROOT / "alembic.ini"


def alembic_config(url: str) -> Config:
    cfg = Config(str(ALEMBIC_INI))
    cfg.set_main_option("script_location", str(ROOT / "migrations"))
    # Passed as an attribute, not an ini option: a URL may contain '%'.
    cfg.attributes["url"] = url
    return cfg


def create_private(url: str) -> None:
    """A new SQLite file is readable by its owner only, like the token (SQLite gives its
    -wal and -shm files the same mode)."""
    parsed = sa.make_url(url)
    if parsed.get_backend_name() != "sqlite" or parsed.database in (None, "", ":memory:"):
        return
    path = Path(parsed.database)
    path.parent.mkdir(parents=True, exist_ok=True)
    with contextlib.suppress(FileExistsError):
        os.close(os.open(path, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o600))


def upgrade(url: str) -> None:
    """Bring the database at ``url`` to the newest schema (creating it if empty)."""
    create_private(url)
    command.upgrade(alembic_config(url), "head")


def check(url: str) -> None:
    """Raise if the models and the migrated schema differ."""
    command.check(alembic_config(url))
