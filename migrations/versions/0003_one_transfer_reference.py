"""One stored reference of a run's transfer source: ``runs.llc_from_run_id``.

Configs stored before this also named the source as ``"llc_from": "run:<id>"``. The column
takes the id where it lacks it, and the config's copy is cleared (each worker sets
``llc_from`` to the directory it fetched the source into, as before; the API still shows
``run:<id>``). A config ``llc_from`` of any other form is kept as it is. Downgrade writes
``run:<id>`` back into the configs.

Revision ID: 0003
Revises: 0002
Create Date: 2026-12-15
"""

from collections.abc import Sequence
from typing import Any

import sqlalchemy as sa
from alembic import op

revision: str = "0003"
down_revision: str | None = "0002"
branch_labels: str | Sequence[str] | None = None
depends_on: str | Sequence[str] | None = None

_PREFIX = "run:"
_runs = sa.table(
    "runs",
    sa.column("id", sa.Integer()),
    sa.column("config", sa.JSON()),
    sa.column("llc_from_run_id", sa.Integer()),
)


def _source_id(value: Any) -> int | None:
    if isinstance(value, str) and value.startswith(_PREFIX) and value[len(_PREFIX):].isdigit():
        return int(value[len(_PREFIX):])
    return None


def upgrade() -> None:
    conn = op.get_bind()
    rows = conn.execute(sa.select(_runs.c.id, _runs.c.config, _runs.c.llc_from_run_id)).all()
    for run_id, config, column in rows:
        if not isinstance(config, dict):
            continue
        src = _source_id(config.get("llc_from"))
        if src is None or (column is not None and column != src):
            continue  # not a service reference, or two that disagree: keep both as stored
        conn.execute(sa.update(_runs).where(_runs.c.id == run_id).values(
            config={**config, "llc_from": None}, llc_from_run_id=src))


def downgrade() -> None:
    conn = op.get_bind()
    rows = conn.execute(sa.select(_runs.c.id, _runs.c.config, _runs.c.llc_from_run_id)
                        .where(_runs.c.llc_from_run_id.is_not(None))).all()
    for run_id, config, column in rows:
        if isinstance(config, dict) and config.get("llc_from") is None:
            conn.execute(sa.update(_runs).where(_runs.c.id == run_id).values(
                config={**config, "llc_from": f"{_PREFIX}{column}"}))
