"""Evaluations at a milestone run while their run trains: an evaluation job names the
checkpoint it evaluates (``checkpoint_id``) once the service holds it, or the step it waits
for (``wait_step``) until then.

Nothing stored is lost: queued evaluations at a step whose checkpoint is stored get it (so
they may run now instead of after their run); every other job keeps both empty and behaves
as before (a final evaluation runs once its run has succeeded).

Revision ID: 0007
Revises: 0006
Create Date: 2026-12-15
"""

import json
from collections.abc import Sequence
from typing import Any

import sqlalchemy as sa
from alembic import op

revision: str = "0007"
down_revision: str | None = "0006"
branch_labels: str | Sequence[str] | None = None
depends_on: str | Sequence[str] | None = None


def upgrade() -> None:
    with op.batch_alter_table("jobs") as batch:
        batch.add_column(sa.Column("checkpoint_id", sa.Integer(), nullable=True))
        batch.add_column(sa.Column("wait_step", sa.BigInteger(), nullable=True))
        batch.create_foreign_key("fk_jobs_checkpoint_id_artifacts", "artifacts",
                                 ["checkpoint_id"], ["id"])
    bind = op.get_bind()
    queued = bind.execute(sa.text(
        "SELECT jobs.id, jobs.run_id, evaluations.config, runs.status FROM jobs "
        "JOIN evaluations ON evaluations.id = jobs.evaluation_id "
        "JOIN runs ON runs.id = jobs.run_id "
        "WHERE jobs.kind = 'evaluate' AND jobs.state = 'queued'")).all()
    for job_id, run_id, raw, status in queued:
        config: Any = json.loads(raw) if isinstance(raw, str) else raw
        step = config.get("step") if isinstance(config, dict) else None
        if not isinstance(step, int) or isinstance(step, bool):
            continue
        # The milestone of that step, else (a succeeded run) its final checkpoint of it.
        art = bind.execute(sa.text(
            "SELECT id FROM artifacts WHERE run_id = :run AND kind = 'checkpoint' AND "
            "(name = :milestone OR (name = 'checkpoints/latest.pt' AND step = :step "
            "AND :succeeded)) ORDER BY name DESC LIMIT 1"),
            {"run": run_id, "milestone": f"checkpoints/step-{step}.pt", "step": step,
             "succeeded": status == "succeeded"}).scalar()
        if art is not None:
            bind.execute(sa.text("UPDATE jobs SET checkpoint_id = :art WHERE id = :id"),
                         {"art": art, "id": job_id})


def downgrade() -> None:
    with op.batch_alter_table("jobs") as batch:
        batch.drop_constraint("fk_jobs_checkpoint_id_artifacts", type_="foreignkey")
        batch.drop_column("wait_step")
        batch.drop_column("checkpoint_id")
