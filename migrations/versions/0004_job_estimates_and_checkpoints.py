"""job estimates and checkpoints: a job's cost as estimated at the door, and a study's
variants already solved (a retry resumes from them)

Revision ID: 0004
Revises: 0003
Create Date: 2026-12-20
"""

import sqlalchemy as sa
from alembic import op

revision = "0004"
down_revision = "0003"
branch_labels = None
depends_on = None


def upgrade() -> None:
    with op.batch_alter_table("jobs", schema=None) as batch_op:
        # Jobs queued before estimates existed have none (null in the API).
        batch_op.add_column(sa.Column("estimate_json", sa.Text(), nullable=True))
        batch_op.add_column(sa.Column("checkpoint_gz", sa.LargeBinary(), nullable=True))


def downgrade() -> None:
    with op.batch_alter_table("jobs", schema=None) as batch_op:
        batch_op.drop_column("checkpoint_gz")
        batch_op.drop_column("estimate_json")
