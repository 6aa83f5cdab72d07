"""Organising runs and the queue (issue 23): names, notes and archiving of runs and
studies, tags (``run_tags``; a JSON list on studies), and a priority per job.

Nothing stored changes: every new column is empty (priority 0), so runs keep showing as
before and jobs are claimed in the order they were.

Revision ID: 0009
Revises: 0008
Create Date: 2026-12-18
"""

from collections.abc import Sequence

import sqlalchemy as sa
from alembic import op

revision: str = "0009"
down_revision: str | None = "0008"
branch_labels: str | Sequence[str] | None = None
depends_on: str | Sequence[str] | None = None


def upgrade() -> None:
    with op.batch_alter_table("runs") as batch:
        batch.add_column(sa.Column("name", sa.String(length=200), nullable=True))
        batch.add_column(sa.Column("notes", sa.Text(), nullable=True))
        batch.add_column(sa.Column("archived_at", sa.DateTime(), nullable=True))
    with op.batch_alter_table("studies") as batch:
        batch.add_column(sa.Column("tags", sa.JSON(), nullable=True))
        batch.add_column(sa.Column("notes", sa.Text(), nullable=True))
        batch.add_column(sa.Column("archived_at", sa.DateTime(), nullable=True))
    with op.batch_alter_table("jobs") as batch:
        batch.add_column(sa.Column("priority", sa.Integer(), nullable=False,
                                   server_default="0"))
        batch.create_index("ix_jobs_kind_started_at", ["kind", "started_at"])
    op.create_table(
        "run_tags",
        sa.Column("run_id", sa.Integer(), sa.ForeignKey("runs.id"), primary_key=True),
        sa.Column("tag", sa.String(length=64), primary_key=True),
    )
    op.create_index("ix_run_tags_tag", "run_tags", ["tag"])


def downgrade() -> None:
    op.drop_index("ix_run_tags_tag", table_name="run_tags")
    op.drop_table("run_tags")
    with op.batch_alter_table("jobs") as batch:
        batch.drop_index("ix_jobs_kind_started_at")
        batch.drop_column("priority")
    with op.batch_alter_table("studies") as batch:
        batch.drop_column("archived_at")
        batch.drop_column("notes")
        batch.drop_column("tags")
    with op.batch_alter_table("runs") as batch:
        batch.drop_column("archived_at")
        batch.drop_column("notes")
        batch.drop_column("name")
