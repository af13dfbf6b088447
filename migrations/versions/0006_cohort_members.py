"""cohort members: a hip_cohort's members are jobs of their own (any worker takes them),
with their cohort's id, their place in it and what their result gives it

Revision ID: 0006
Revises: 0005
Create Date: 2026-12-21
"""

import sqlalchemy as sa
from alembic import op

revision = "0006"
down_revision = "0005"
branch_labels = None
depends_on = None


def upgrade() -> None:
    with op.batch_alter_table("jobs", schema=None) as batch_op:
        batch_op.add_column(sa.Column("parent_id", sa.String(length=32), nullable=True))
        batch_op.add_column(sa.Column("member_index", sa.Integer(), nullable=True))
        batch_op.add_column(sa.Column("outcome_json", sa.Text(), nullable=True))
        batch_op.create_index("ix_jobs_parent_id", ["parent_id"], unique=False)


def downgrade() -> None:
    with op.batch_alter_table("jobs", schema=None) as batch_op:
        batch_op.drop_index("ix_jobs_parent_id")
        batch_op.drop_column("outcome_json")
        batch_op.drop_column("member_index")
        batch_op.drop_column("parent_id")
