"""Runs record what made them and where they came from: ``provenance`` (library versions,
git commit, Python, CPU, OS, backend, device; from the run's ``config.json``), ``origin``
(an imported run: the bundle's source, service or directory) and ``import_key`` (what
was trained, from its files' checksums: importing the same run twice finds the first).

Nothing stored changes: every existing run gets nulls (not recorded, not imported).

Revision ID: 0008
Revises: 0007
Create Date: 2026-12-18
"""

from collections.abc import Sequence

import sqlalchemy as sa
from alembic import op

revision: str = "0008"
down_revision: str | None = "0007"
branch_labels: str | Sequence[str] | None = None
depends_on: str | Sequence[str] | None = None


def upgrade() -> None:
    with op.batch_alter_table("runs") as batch:
        batch.add_column(sa.Column("provenance", sa.JSON(), nullable=True))
        batch.add_column(sa.Column("origin", sa.JSON(), nullable=True))
        batch.add_column(sa.Column("import_key", sa.String(64), nullable=True))
        batch.create_unique_constraint("uq_runs_import_key", ["import_key"])


def downgrade() -> None:
    with op.batch_alter_table("runs") as batch:
        batch.drop_constraint("uq_runs_import_key", type_="unique")
        batch.drop_column("import_key")
        batch.drop_column("origin")
        batch.drop_column("provenance")
