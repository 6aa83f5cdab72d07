"""A real PostgreSQL server for the tests: ``initdb`` in a temporary directory, a free port,
stopped afterwards (Debian's ``postgresql`` package; ``scripts/test.sh`` installs it).

If the server cannot start, the tests that need it fail, saying why. Only
``HDDRL_TEST_POSTGRES=skip`` skips them (for a machine that cannot run PostgreSQL).
"""

from __future__ import annotations

import os
import pwd
import shutil
import subprocess
import tempfile
import uuid
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path

import pytest

from tests.backend.server import free_port

SKIP_ENV = "HDDRL_TEST_POSTGRES"


def _bin_dir() -> Path | None:
    found = shutil.which("initdb")
    if found:
        return Path(found).resolve().parent
    versions = sorted(Path("/usr/lib/postgresql").glob("*/bin/initdb"),
                      key=lambda p: int(p.parent.parent.name) if p.parent.parent.name.isdigit()
                      else 0)
    return versions[-1].parent if versions else None


@dataclass
class Postgres:
    root: Path
    bin_dir: Path
    port: int
    user: str | None
    """The system user the server runs as (PostgreSQL refuses to run as root)."""

    def _run(self, *args: str) -> subprocess.CompletedProcess[str]:
        cmd = [str(self.bin_dir / args[0]), *args[1:]]
        if self.user is not None:
            cmd = ["runuser", "-u", self.user, "--", *cmd]
        return subprocess.run(cmd, capture_output=True, text=True, timeout=120, check=False)

    @property
    def data(self) -> Path:
        return self.root / "data"

    def start(self) -> None:
        self.root.mkdir(parents=True, exist_ok=True)
        if self.user is not None:
            pw = pwd.getpwnam(self.user)
            os.chown(self.root, pw.pw_uid, pw.pw_gid)
        r = self._run("initdb", "-D", str(self.data), "-U", "postgres", "-A", "trust",
                      "-E", "UTF8", "--no-sync")
        if r.returncode != 0:
            raise RuntimeError(f"initdb failed: {r.stderr.strip() or r.stdout.strip()}")
        opts = (f"-p {self.port} -k {self.root} -c listen_addresses=127.0.0.1 -c fsync=off "
                "-c synchronous_commit=off -c full_page_writes=off -c max_connections=200")
        r = self._run("pg_ctl", "-D", str(self.data), "-o", opts, "-l",
                      str(self.root / "server.log"), "-w", "-t", "60", "start")
        if r.returncode != 0:
            log = (self.root / "server.log").read_text(errors="replace")[-2000:] if (
                self.root / "server.log").exists() else ""
            raise RuntimeError(f"pg_ctl start failed: {r.stderr.strip()} {log}")

    def stop(self) -> None:
        self._run("pg_ctl", "-D", str(self.data), "-m", "immediate", "-w", "stop")

    def new_database(self) -> str:
        """A fresh, empty database; its SQLAlchemy URL."""
        import sqlalchemy as sa

        name = f"hddrl_{uuid.uuid4().hex[:12]}"
        engine = sa.create_engine(self.url("postgres"), isolation_level="AUTOCOMMIT")
        try:
            with engine.connect() as conn:
                conn.exec_driver_sql(f'CREATE DATABASE "{name}"')
        finally:
            engine.dispose()
        return self.url(name)

    def url(self, database: str) -> str:
        return f"postgresql+psycopg://postgres@127.0.0.1:{self.port}/{database}"


@contextmanager
def running_postgres(root: Path) -> Iterator[Postgres]:
    bin_dir = _bin_dir()
    if bin_dir is None:
        raise RuntimeError("PostgreSQL is not installed (apt-get install postgresql; "
                           "scripts/test.sh does it)")
    user = "postgres" if os.geteuid() == 0 else None
    server = Postgres(root, bin_dir, free_port(), user)
    server.start()
    try:
        yield server
    finally:
        server.stop()
        shutil.rmtree(root, ignore_errors=True)


def postgres_or_fail() -> Iterator[Postgres]:
    """For a session fixture: the server, a loud failure, or a skip only when asked for."""
    if os.environ.get(SKIP_ENV, "").lower() == "skip":
        pytest.skip(f"{SKIP_ENV}=skip: the PostgreSQL variants are not run")
    # Not under pytest's temporary directory: the server's user must be able to reach it.
    root = Path(tempfile.mkdtemp(prefix="hddrl-pg-"))
    try:
        with running_postgres(root) as server:
            yield server
            return
    except RuntimeError as exc:
        pytest.fail(f"cannot start PostgreSQL for the tests: {exc} (set {SKIP_ENV}=skip to "
                    "skip these tests deliberately)", pytrace=False)


DATABASES = ["sqlite", pytest.param("postgres", marks=pytest.mark.postgres)]
"""Parameters of a fixture that runs its tests on both databases."""


def database_env(request: pytest.FixtureRequest) -> dict[str, str]:
    """The environment of a service on ``request.param``: SQLite (the data directory's
    file) or a new database on the session's PostgreSQL server."""
    if request.param == "sqlite":
        return {}
    pg: Postgres = request.getfixturevalue("postgres")
    return {"HDDRL_DATABASE_URL": pg.new_database()}
