"""Fixtures shared by the service and worker tests: a PostgreSQL server for the variants
of the queue and recovery tests that run on both databases."""

from __future__ import annotations

from collections.abc import Iterator

import pytest

from tests.backend.postgres import Postgres, postgres_or_fail


@pytest.fixture(scope="session")
def postgres() -> Iterator[Postgres]:
    """One PostgreSQL server for the session; each service gets a database of its own."""
    yield from postgres_or_fail()
