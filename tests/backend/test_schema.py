"""Settings, migrations and the token file (no server needed)."""

from __future__ import annotations

import stat
from pathlib import Path

import pytest
import sqlalchemy as sa
from alembic import command
from pydantic import ValidationError

from backend import migrate
from backend.auth import ensure_token
from backend.db import Database
from backend.settings import Settings


def test_settings_read_prefixed_environment(monkeypatch: pytest.MonkeyPatch,
                                             tmp_path: Path) -> None:
    monkeypatch.setenv("HDDRL_DATA_DIR", str(tmp_path / "d"))
    monkeypatch.setenv("HDDRL_HEARTBEAT_TIMEOUT_S", "7.5")
    monkeypatch.setenv("HDDRL_DATABASE_URL", "")
    s = Settings()
    assert s.data_dir == tmp_path / "d"
    assert s.heartbeat_timeout_s == 7.5
    assert s.db_url == f"sqlite:///{(tmp_path / 'd' / 'hddrl.db').resolve()}"
    assert s.token_path == tmp_path / "d" / "token"
    monkeypatch.setenv("HDDRL_DATABASE_URL", "postgresql://u@h/db")
    assert Settings().db_url == "postgresql://u@h/db"


@pytest.mark.parametrize(("name", "value"), [
    ("HDDRL_HEARTBEAT_TIMEOUT_S", "-1"),
    ("HDDRL_HEARTBEAT_TIMEOUT_S", "abc"),
    ("HDDRL_MAX_ATTEMPTS", "0"),
    ("HDDRL_DATABASE_URL", "not a url"),
])
def test_settings_refuse_bad_values_naming_the_field(monkeypatch: pytest.MonkeyPatch,
                                                     name: str, value: str) -> None:
    monkeypatch.setenv(name, value)
    with pytest.raises(ValidationError) as err:
        Settings()
    assert name.removeprefix("HDDRL_").lower() in str(err.value)


def test_settings_are_immutable() -> None:
    s = Settings()
    with pytest.raises(ValidationError):
        s.max_attempts = 5  # type: ignore[misc]


def test_migrations_build_the_schema_the_models_describe(tmp_path: Path) -> None:
    url = f"sqlite:///{tmp_path / 'empty.db'}"
    cfg = migrate.alembic_config(url)
    command.upgrade(cfg, "head")
    command.check(cfg)  # raises if the models and the migrated schema differ
    engine = sa.create_engine(url)
    names = set(sa.inspect(engine).get_table_names())
    assert {"runs", "jobs", "metric_points", "metric_keys", "evaluations", "artifacts",
            "evaluation_cells", "evaluation_episodes", "studies"} <= names
    with engine.connect() as conn:
        ddl = conn.execute(sa.text(
            "SELECT sql FROM sqlite_master WHERE name = 'metric_points'")).scalar_one()
    assert "PRIMARY KEY (run_id, key_id, step)" in ddl and "WITHOUT ROWID" in ddl
    command.downgrade(cfg, "base")
    assert set(sa.inspect(engine).get_table_names()) == {"alembic_version"}
    engine.dispose()


def test_database_uses_wal_and_a_busy_timeout(tmp_path: Path) -> None:
    settings = Settings(data_dir=tmp_path, sqlite_busy_timeout_ms=1234)
    migrate.upgrade(settings.db_url)
    db = Database(settings)
    with db.read() as s:
        assert s.execute(sa.text("PRAGMA journal_mode")).scalar() == "wal"
        assert s.execute(sa.text("PRAGMA busy_timeout")).scalar() == 1234
    db.dispose()


def test_token_is_random_private_and_stable(tmp_path: Path) -> None:
    a, b = tmp_path / "a" / "token", tmp_path / "b" / "token"
    ta = ensure_token(a)
    assert len(ta) >= 32
    assert stat.S_IMODE(a.stat().st_mode) == 0o600
    assert ensure_token(a) == ta  # kept across restarts
    assert ensure_token(b) != ta
