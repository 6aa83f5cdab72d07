"""Videos: rendered replays (MP4 and GIF preview) and the video jobs that render them.

Nothing stored before changes: jobs get an empty ``video_id``.

Revision ID: 0006
Revises: 0005
Create Date: 2026-12-15
"""

from collections.abc import Sequence

import sqlalchemy as sa
from alembic import op

revision: str = "0006"
down_revision: str | None = "0005"
branch_labels: str | Sequence[str] | None = None
depends_on: str | Sequence[str] | None = None


def upgrade() -> None:
    op.create_table("videos",
    sa.Column("id", sa.Integer(), nullable=False),
    sa.Column("run_id", sa.Integer(), nullable=False),
    sa.Column("key", sa.String(length=64), nullable=False),
    sa.Column("replays_key", sa.String(length=1000), nullable=False),
    sa.Column("replay_ids", sa.JSON(), nullable=False),
    sa.Column("settings", sa.JSON(), nullable=False),
    sa.Column("status", sa.Enum("queued", "running", "succeeded", "failed", "cancelled", name="jobstate", native_enum=False, length=16), nullable=False),
    sa.Column("frames_done", sa.Integer(), nullable=False),
    sa.Column("frames_total", sa.Integer(), nullable=True),
    sa.Column("mp4_id", sa.Integer(), nullable=True),
    sa.Column("gif_id", sa.Integer(), nullable=True),
    sa.Column("error", sa.Text(), nullable=True),
    sa.Column("created_at", sa.DateTime(), nullable=False),
    sa.Column("finished_at", sa.DateTime(), nullable=True),
    sa.ForeignKeyConstraint(["gif_id"], ["artifacts.id"], ),
    sa.ForeignKeyConstraint(["mp4_id"], ["artifacts.id"], ),
    sa.ForeignKeyConstraint(["run_id"], ["runs.id"], ),
    sa.PrimaryKeyConstraint("id"),
    sa.UniqueConstraint("key")
    )
    op.create_index("ix_videos_run_id", "videos", ["run_id"])
    op.create_index("ix_videos_replays_key", "videos", ["replays_key"])
    with op.batch_alter_table("jobs") as batch:
        batch.add_column(sa.Column("video_id", sa.Integer(), nullable=True))
        batch.create_foreign_key("fk_jobs_video_id_videos", "videos", ["video_id"], ["id"])


def downgrade() -> None:
    with op.batch_alter_table("jobs") as batch:
        batch.drop_constraint("fk_jobs_video_id_videos", type_="foreignkey")
        batch.drop_column("video_id")
    op.drop_index("ix_videos_replays_key", table_name="videos")
    op.drop_index("ix_videos_run_id", table_name="videos")
    op.drop_table("videos")
