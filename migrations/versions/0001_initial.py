"""Initial schema: studies, runs, jobs, metrics, evaluations, artifacts.

Revision ID: 0001
Revises:
Create Date: 2026-12-13
"""

from collections.abc import Sequence

import sqlalchemy as sa
from alembic import op

revision: str = "0001"
down_revision: str | None = None
branch_labels: str | Sequence[str] | None = None
depends_on: str | Sequence[str] | None = None


def upgrade() -> None:
    op.create_table("metric_keys",
    sa.Column("id", sa.Integer(), nullable=False),
    sa.Column("name", sa.String(length=200), nullable=False),
    sa.PrimaryKeyConstraint("id"),
    sa.UniqueConstraint("name")
    )
    op.create_table("studies",
    sa.Column("id", sa.Integer(), nullable=False),
    sa.Column("name", sa.String(length=200), nullable=False),
    sa.Column("spec", sa.JSON(), nullable=False),
    sa.Column("created_at", sa.DateTime(), nullable=False),
    sa.PrimaryKeyConstraint("id")
    )
    op.create_table("runs",
    sa.Column("id", sa.Integer(), nullable=False),
    sa.Column("study_id", sa.Integer(), nullable=True),
    sa.Column("task", sa.Integer(), nullable=False),
    sa.Column("arch", sa.String(length=8), nullable=False),
    sa.Column("seed", sa.Integer(), nullable=False),
    sa.Column("total_steps", sa.BigInteger(), nullable=False),
    sa.Column("variant", sa.Enum("scratch", "transfer", name="variant", native_enum=False, length=16), nullable=False),
    sa.Column("config", sa.JSON(), nullable=False),
    sa.Column("llc_from_run_id", sa.Integer(), nullable=True),
    sa.Column("status", sa.Enum("queued", "running", "succeeded", "failed", "cancelled", name="jobstate", native_enum=False, length=16), nullable=False),
    sa.Column("attempts", sa.Integer(), nullable=False),
    sa.Column("worker", sa.String(length=200), nullable=True),
    sa.Column("steps_done", sa.BigInteger(), nullable=False),
    sa.Column("metrics_version", sa.Integer(), nullable=False),
    sa.Column("error", sa.Text(), nullable=True),
    sa.Column("created_at", sa.DateTime(), nullable=False),
    sa.Column("started_at", sa.DateTime(), nullable=True),
    sa.Column("finished_at", sa.DateTime(), nullable=True),
    sa.ForeignKeyConstraint(["llc_from_run_id"], ["runs.id"], ),
    sa.ForeignKeyConstraint(["study_id"], ["studies.id"], ),
    sa.PrimaryKeyConstraint("id")
    )
    with op.batch_alter_table("runs", schema=None) as batch_op:
        batch_op.create_index(batch_op.f("ix_runs_study_id"), ["study_id"], unique=False)
        batch_op.create_index("ix_runs_task_arch_status", ["task", "arch", "status"], unique=False)

    op.create_table("evaluations",
    sa.Column("id", sa.Integer(), nullable=False),
    sa.Column("run_id", sa.Integer(), nullable=False),
    sa.Column("status", sa.Enum("queued", "running", "succeeded", "failed", "cancelled", name="jobstate", native_enum=False, length=16), nullable=False),
    sa.Column("config", sa.JSON(), nullable=False),
    sa.Column("result", sa.JSON(), nullable=True),
    sa.Column("error", sa.Text(), nullable=True),
    sa.Column("created_at", sa.DateTime(), nullable=False),
    sa.Column("finished_at", sa.DateTime(), nullable=True),
    sa.ForeignKeyConstraint(["run_id"], ["runs.id"], ),
    sa.PrimaryKeyConstraint("id")
    )
    with op.batch_alter_table("evaluations", schema=None) as batch_op:
        batch_op.create_index(batch_op.f("ix_evaluations_run_id"), ["run_id"], unique=False)

    op.create_table("metric_points",
    sa.Column("run_id", sa.Integer(), nullable=False),
    sa.Column("key_id", sa.Integer(), nullable=False),
    sa.Column("step", sa.BigInteger(), nullable=False),
    sa.Column("value", sa.Float(), nullable=False),
    sa.Column("wall_time", sa.Float(), nullable=False),
    sa.ForeignKeyConstraint(["key_id"], ["metric_keys.id"], ),
    sa.ForeignKeyConstraint(["run_id"], ["runs.id"], ),
    sa.PrimaryKeyConstraint("run_id", "key_id", "step"),
    sqlite_with_rowid=False
    )
    op.create_table("artifacts",
    sa.Column("id", sa.Integer(), nullable=False),
    sa.Column("run_id", sa.Integer(), nullable=False),
    sa.Column("evaluation_id", sa.Integer(), nullable=True),
    sa.Column("kind", sa.Enum("checkpoint", "replay", "file", name="artifactkind", native_enum=False, length=16), nullable=False),
    sa.Column("name", sa.String(length=400), nullable=False),
    sa.Column("size", sa.BigInteger(), nullable=False),
    sa.Column("sha256", sa.String(length=64), nullable=False),
    sa.Column("step", sa.BigInteger(), nullable=True),
    sa.Column("created_at", sa.DateTime(), nullable=False),
    sa.ForeignKeyConstraint(["evaluation_id"], ["evaluations.id"], ),
    sa.ForeignKeyConstraint(["run_id"], ["runs.id"], ),
    sa.PrimaryKeyConstraint("id"),
    sa.UniqueConstraint("run_id", "name", name="uq_artifacts_run_name")
    )
    op.create_table("evaluation_cells",
    sa.Column("evaluation_id", sa.Integer(), nullable=False),
    sa.Column("smoothness", sa.String(length=16), nullable=False),
    sa.Column("stats", sa.JSON(), nullable=False),
    sa.ForeignKeyConstraint(["evaluation_id"], ["evaluations.id"], ),
    sa.PrimaryKeyConstraint("evaluation_id", "smoothness")
    )
    op.create_table("evaluation_episodes",
    sa.Column("evaluation_id", sa.Integer(), nullable=False),
    sa.Column("smoothness", sa.String(length=16), nullable=False),
    sa.Column("index", sa.Integer(), nullable=False),
    sa.Column("return", sa.Float(), nullable=False),
    sa.Column("success", sa.Boolean(), nullable=False),
    sa.Column("power", sa.Float(), nullable=True),
    sa.Column("length", sa.Integer(), nullable=False),
    sa.Column("extra", sa.JSON(), nullable=False),
    sa.ForeignKeyConstraint(["evaluation_id"], ["evaluations.id"], ),
    sa.PrimaryKeyConstraint("evaluation_id", "smoothness", "index"),
    sqlite_with_rowid=False
    )
    op.create_table("jobs",
    sa.Column("id", sa.Integer(), nullable=False),
    sa.Column("kind", sa.Enum("train", "evaluate", name="jobkind", native_enum=False, length=16), nullable=False),
    sa.Column("run_id", sa.Integer(), nullable=False),
    sa.Column("evaluation_id", sa.Integer(), nullable=True),
    sa.Column("state", sa.Enum("queued", "running", "succeeded", "failed", "cancelled", name="jobstate", native_enum=False, length=16), nullable=False),
    sa.Column("attempts", sa.Integer(), nullable=False),
    sa.Column("max_attempts", sa.Integer(), nullable=False),
    sa.Column("worker", sa.String(length=200), nullable=True),
    sa.Column("lease", sa.String(length=64), nullable=True),
    sa.Column("heartbeat_at", sa.DateTime(), nullable=True),
    sa.Column("cancel_requested", sa.Boolean(), nullable=False),
    sa.Column("error", sa.Text(), nullable=True),
    sa.Column("created_at", sa.DateTime(), nullable=False),
    sa.Column("started_at", sa.DateTime(), nullable=True),
    sa.Column("finished_at", sa.DateTime(), nullable=True),
    sa.ForeignKeyConstraint(["evaluation_id"], ["evaluations.id"], ),
    sa.ForeignKeyConstraint(["run_id"], ["runs.id"], ),
    sa.PrimaryKeyConstraint("id")
    )
    with op.batch_alter_table("jobs", schema=None) as batch_op:
        batch_op.create_index(batch_op.f("ix_jobs_run_id"), ["run_id"], unique=False)
        batch_op.create_index("ix_jobs_state_heartbeat", ["state", "heartbeat_at"], unique=False)
        batch_op.create_index("ix_jobs_state_id", ["state", "id"], unique=False)



def downgrade() -> None:
    with op.batch_alter_table("jobs", schema=None) as batch_op:
        batch_op.drop_index("ix_jobs_state_id")
        batch_op.drop_index("ix_jobs_state_heartbeat")
        batch_op.drop_index(batch_op.f("ix_jobs_run_id"))

    op.drop_table("jobs")
    op.drop_table("evaluation_episodes")
    op.drop_table("evaluation_cells")
    op.drop_table("artifacts")
    op.drop_table("metric_points")
    with op.batch_alter_table("evaluations", schema=None) as batch_op:
        batch_op.drop_index(batch_op.f("ix_evaluations_run_id"))

    op.drop_table("evaluations")
    with op.batch_alter_table("runs", schema=None) as batch_op:
        batch_op.drop_index("ix_runs_task_arch_status")
        batch_op.drop_index(batch_op.f("ix_runs_study_id"))

    op.drop_table("runs")
    op.drop_table("studies")
    op.drop_table("metric_keys")
