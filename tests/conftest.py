"""Fixtures shared by the service and worker tests: a PostgreSQL server for the variants
of the queue and recovery tests that run on both databases, and a service of a test
module's own."""

from __future__ import annotations

from collections.abc import Iterator

import httpx
import pytest

from tests.backend.postgres import Postgres, postgres_or_fail
from tests.backend.server import ServerProcess, running_server

IMPLY_SLOW = ("browser", "postgres", "gpu")
"""Markers whose tests also count as slow: ``-m "not slow"`` leaves them out too."""


def pytest_collection_modifyitems(items: list[pytest.Item]) -> None:
    for item in items:
        if any(item.get_closest_marker(m) for m in IMPLY_SLOW):
            item.add_marker(pytest.mark.slow)


@pytest.fixture(scope="session")
def postgres() -> Iterator[Postgres]:
    """One PostgreSQL server for the session; each service gets a database of its own."""
    yield from postgres_or_fail()


@pytest.fixture(scope="module")
def own_server(request: pytest.FixtureRequest,
               tmp_path_factory: pytest.TempPathFactory) -> Iterator[ServerProcess]:
    """A service of this test module's own (SQLite): its workers find only the module's jobs."""
    name = request.module.__name__.rsplit(".", 1)[-1]
    with running_server(tmp_path_factory.mktemp(name) / "data") as s:
        yield s


@pytest.fixture
def own_client(own_server: ServerProcess) -> Iterator[httpx.Client]:
    """A client of :func:`own_server` with the API token."""
    with own_server.client() as client:
        yield client
