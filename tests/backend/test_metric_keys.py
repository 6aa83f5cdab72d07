"""Metric keys in the service itself, on a real SQLite file: a failed append leaves no
trace in the key cache, and each run has a quota of distinct names."""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest
import sqlalchemy as sa

from backend import migrate
from backend.db import Database
from backend.errors import InvalidInputError
from backend.schemas import MetricRecord, RunCreate
from backend.services import jobs, metrics, runs
from backend.services.metrics import KeyCache
from backend.settings import Settings
from tests.backend.server import TINY


class DiskFullError(Exception):
    """What the injected failure raises."""


@pytest.fixture
def service(tmp_path: Path) -> Iterator[tuple[Database, Settings]]:
    settings = Settings(data_dir=tmp_path / "data", max_metric_keys_per_run=5)
    settings.data_dir.mkdir(parents=True)
    migrate.upgrade(settings.db_url)
    db = Database(settings)
    try:
        yield db, settings
    finally:
        db.dispose()


def _job(db: Database, settings: Settings) -> Any:
    runs.create_run(db, settings, RunCreate(task=1, arch="cen", total_steps=400,
                                            overrides=TINY))
    (job,) = jobs.claim(db, settings, "w")
    return job


def _rec(step: int, **values: float) -> MetricRecord:
    return MetricRecord(step=step, values=values)


def test_a_rolled_back_append_does_not_poison_the_key_cache(
        service: tuple[Database, Settings]) -> None:
    db, settings = service
    job = _job(db, settings)
    keys = KeyCache()
    failing = {"on": True}

    @sa.event.listens_for(db.engine, "before_cursor_execute")
    def _fail(_conn: Any, _cur: Any, statement: str, *_args: Any) -> None:
        if failing["on"] and statement.startswith("INSERT INTO metric_points"):
            raise DiskFullError("database or disk is full")

    with pytest.raises(DiskFullError):
        metrics.append(db, keys, job.job_id, job.lease, [_rec(10, a=1.0)], 100)
    failing["on"] = False
    # On SQLite the rolled-back id of "a" goes to the next new name.
    assert metrics.append(db, keys, job.job_id, job.lease, [_rec(20, b=2.0)], 100) == (1, 1)
    assert metrics.append(db, keys, job.job_id, job.lease, [_rec(10, a=1.0)], 100) == (1, 1)
    got = metrics.curves(db, KeyCache(), job.run.id, ["a", "b"], None)
    assert {k: (v["steps"], v["values"]) for k, v in got.items()} == {
        "a": ([10], [1.0]), "b": ([20], [2.0])}
    assert metrics.curves(db, keys, job.run.id, ["a", "b"], None) == got


def test_each_run_has_a_quota_of_metric_names(service: tuple[Database, Settings]) -> None:
    db, settings = service
    job = _job(db, settings)
    keys = KeyCache()
    quota = settings.max_metric_keys_per_run
    too_many = {f"k{i}": 1.0 for i in range(quota + 1)}
    with pytest.raises(InvalidInputError, match="at most 5") as err:
        metrics.append(db, keys, job.job_id, job.lease, [_rec(1, **too_many)], quota)
    assert err.value.field == "records"
    first = {f"k{i}": 1.0 for i in range(quota - 1)}
    assert metrics.append(db, keys, job.job_id, job.lease, [_rec(1, **first)], quota)[1] == 4
    assert metrics.append(db, keys, job.job_id, job.lease,
                          [_rec(2, k0=2.0, extra=1.0)], quota)[1] == 2  # the fifth name
    with pytest.raises(InvalidInputError, match="6 metric keys"):
        metrics.append(db, keys, job.job_id, job.lease, [_rec(3, sixth=1.0)], quota)
    # Names the run already has are always accepted; a new process counts from the database.
    assert metrics.append(db, KeyCache(), job.job_id, job.lease,
                          [_rec(3, k0=3.0, extra=3.0)], quota)[1] == 2
    with pytest.raises(InvalidInputError):
        metrics.append(db, KeyCache(), job.job_id, job.lease, [_rec(4, sixth=1.0)], quota)
    assert len(metrics.list_keys(db, job.run.id)) == quota
