"""One service process shared by the API tests keeps the suite fast (startup imports the
engine); tests that need an empty queue or special settings start their own."""

from __future__ import annotations

from collections.abc import Iterator

import httpx
import pytest

from tests.backend.server import ServerProcess, running_server


@pytest.fixture(scope="session")
def server(tmp_path_factory: pytest.TempPathFactory) -> Iterator[ServerProcess]:
    with running_server(tmp_path_factory.mktemp("svc") / "data") as s:
        yield s


@pytest.fixture
def client(server: ServerProcess) -> Iterator[httpx.Client]:
    with server.client() as c:
        yield c


@pytest.fixture
def anon(server: ServerProcess) -> Iterator[httpx.Client]:
    with server.client(auth=False) as c:
        yield c
