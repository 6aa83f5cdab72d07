"""Aggregates for the comparison: evaluation summaries and curve rollups.

Summaries of the evaluations already stored are computed here from their episodes.
Curve rollups start empty: the service builds a run's rollup from its points at the
run's next metric batch, and reads the points of runs without one.

Revision ID: 0002
Revises: 0001
Create Date: 2026-12-15
"""

from collections.abc import Sequence

import sqlalchemy as sa
from alembic import op

revision: str = "0002"
down_revision: str | None = "0001"
branch_labels: str | Sequence[str] | None = None
depends_on: str | Sequence[str] | None = None

_OK = "e.success AND e.power IS NOT NULL"


def upgrade() -> None:
    op.create_table("evaluation_summaries",
    sa.Column("evaluation_id", sa.Integer(), nullable=False),
    sa.Column("smoothness", sa.String(length=16), nullable=False),
    sa.Column("episodes", sa.Integer(), nullable=False),
    sa.Column("successes", sa.Integer(), nullable=False),
    sa.Column("return_sum", sa.Float(), nullable=False),
    sa.Column("return_m2", sa.Float(), nullable=False),
    sa.Column("power_n", sa.Integer(), nullable=False),
    sa.Column("power_sum", sa.Float(), nullable=False),
    sa.Column("power_m2", sa.Float(), nullable=False),
    sa.Column("length_sum", sa.Float(), nullable=False),
    sa.ForeignKeyConstraint(["evaluation_id"], ["evaluations.id"], ),
    sa.PrimaryKeyConstraint("evaluation_id", "smoothness")
    )
    op.create_table("curve_rollups",
    sa.Column("run_id", sa.Integer(), nullable=False),
    sa.Column("key_id", sa.Integer(), nullable=False),
    sa.Column("span", sa.BigInteger(), nullable=False),
    sa.Column("sums", sa.LargeBinary(), nullable=False),
    sa.Column("counts", sa.LargeBinary(), nullable=False),
    sa.ForeignKeyConstraint(["key_id"], ["metric_keys.id"], ),
    sa.ForeignKeyConstraint(["run_id"], ["runs.id"], ),
    sa.PrimaryKeyConstraint("run_id", "key_id")
    )
    # Two passes (means, then squared deviations from them) keep the variances exact.
    op.execute(
        "INSERT INTO evaluation_summaries (evaluation_id, smoothness, episodes, successes, "
        "return_sum, return_m2, power_n, power_sum, power_m2, length_sum) "
        "SELECT e.evaluation_id, e.smoothness, COUNT(*), "
        "SUM(CASE WHEN e.success THEN 1 ELSE 0 END), SUM(e.\"return\"), "
        "SUM((e.\"return\" - a.m) * (e.\"return\" - a.m)), "
        f"SUM(CASE WHEN {_OK} THEN 1 ELSE 0 END), "
        f"COALESCE(SUM(CASE WHEN {_OK} THEN e.power END), 0), "
        f"COALESCE(SUM(CASE WHEN {_OK} THEN (e.power - a.pm) * (e.power - a.pm) END), 0), "
        "SUM(e.length) "
        "FROM evaluation_episodes e JOIN (SELECT evaluation_id, smoothness, "
        "AVG(\"return\") AS m, AVG(CASE WHEN success AND power IS NOT NULL THEN power END) "
        "AS pm FROM evaluation_episodes GROUP BY evaluation_id, smoothness) a "
        "ON a.evaluation_id = e.evaluation_id AND a.smoothness = e.smoothness "
        "GROUP BY e.evaluation_id, e.smoothness")


def downgrade() -> None:
    op.drop_table("curve_rollups")
    op.drop_table("evaluation_summaries")
