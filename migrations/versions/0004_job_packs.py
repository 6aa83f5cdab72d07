"""Packs: a train job's pack key (runs that may train together in one process) and the
pack it was claimed in.

Jobs stored before this have no key and are claimed alone, as before.

Revision ID: 0004
Revises: 0003
Create Date: 2026-12-15
"""

from collections.abc import Sequence

import sqlalchemy as sa
from alembic import op

revision: str = "0004"
down_revision: str | None = "0003"
branch_labels: str | Sequence[str] | None = None
depends_on: str | Sequence[str] | None = None


def upgrade() -> None:
    with op.batch_alter_table("jobs") as batch:
        batch.add_column(sa.Column("pack_key", sa.String(length=64), nullable=True))
        batch.add_column(sa.Column("pack_id", sa.Integer(), nullable=True))
        batch.create_index("ix_jobs_state_pack_key", ["state", "pack_key", "id"])


def downgrade() -> None:
    with op.batch_alter_table("jobs") as batch:
        batch.drop_index("ix_jobs_state_pack_key")
        batch.drop_column("pack_id")
        batch.drop_column("pack_key")
