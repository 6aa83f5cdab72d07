"""The transfer source is stored once (``runs.llc_from_run_id``); older databases that also
named it in the config as ``run:<id>`` are migrated without losing or changing anything."""

from __future__ import annotations

import json
from pathlib import Path

import sqlalchemy as sa
from alembic import command
from sqlalchemy.orm import Session

from backend import migrate
from backend.models import Run
from backend.services.runs import public

BEFORE = "0002"
"""The revision before the one that keeps a single reference."""


def _insert(conn: sa.Connection, run_id: int, config: dict[str, object],
            column: int | None) -> None:
    conn.execute(sa.text(
        "INSERT INTO runs (id, task, arch, seed, total_steps, variant, config, llc_from_run_id, "
        "status, attempts, steps_done, metrics_version, created_at) VALUES (:id, :task, 'cd', 0, "
        "100, :variant, :config, :col, 'queued', 0, 0, 0, '2026-01-01 00:00:00')"),
        {"id": run_id, "task": 1 if column is None and "llc_from" not in config else 2,
         "variant": "scratch" if column is None else "transfer",
         "config": json.dumps(config), "col": column})


def test_the_migration_keeps_one_reference_and_the_api_shows_the_same(tmp_path: Path) -> None:
    url = f"sqlite:///{tmp_path / 'old.db'}"
    cfg = migrate.alembic_config(url)
    command.upgrade(cfg, BEFORE)
    base = {"task": 2, "arch": "cd", "seed": 0, "lr": 3e-5}
    engine = sa.create_engine(url)
    with engine.begin() as conn:
        _insert(conn, 1, {"task": 1, "arch": "cd"}, None)          # the source
        _insert(conn, 2, {**base, "llc_from": "run:1"}, 1)          # as the service wrote it
        _insert(conn, 3, {**base, "llc_from": "run:1"}, None)       # column missing
        _insert(conn, 4, {**base, "llc_from": "/data/run-1"}, None)  # not a service reference
    command.upgrade(cfg, "head")

    def stored() -> dict[int, tuple[object, int | None]]:
        with engine.connect() as conn:
            return {r.id: (json.loads(r.config).get("llc_from"), r.llc_from_run_id)
                    for r in conn.execute(sa.text("SELECT * FROM runs"))}

    assert stored() == {1: (None, None), 2: (None, 1), 3: (None, 1), 4: ("/data/run-1", None)}
    with Session(engine) as s:
        shown = {run.id: public(run) for run in s.scalars(sa.select(Run))}
    assert shown[2].config == {**base, "llc_from": "run:1"} and shown[2].llc_from == 1
    assert shown[3].config["llc_from"] == "run:1" and shown[1].config == {"task": 1, "arch": "cd"}
    assert shown[4].config["llc_from"] == "/data/run-1" and shown[4].llc_from is None
    command.downgrade(cfg, BEFORE)
    assert stored() == {1: (None, None), 2: ("run:1", 1), 3: ("run:1", 1),
                        4: ("/data/run-1", None)}
    engine.dispose()
