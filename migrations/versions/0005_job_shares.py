"""job shares: read-only, expiring, revocable links to one job

Revision ID: 0005
Revises: 0004
Create Date: 2026-12-21
"""

import sqlalchemy as sa
from alembic import op

revision = "0005"
down_revision = "0004"
branch_labels = None
depends_on = None


def upgrade() -> None:
    op.create_table(
        "job_shares",
        sa.Column("id", sa.String(length=32), nullable=False),
        sa.Column("job_id", sa.String(length=32), nullable=False),
        sa.Column("token_sha256", sa.String(length=64), nullable=False),
        sa.Column("owner_client_id", sa.String(length=32), nullable=True),
        sa.Column("shared_by", sa.String(length=100), nullable=False),
        sa.Column("created_at", sa.Float(), nullable=False),
        sa.Column("expires_at", sa.Float(), nullable=False),
        sa.Column("revoked_at", sa.Float(), nullable=True),
        sa.PrimaryKeyConstraint("id", name=op.f("pk_job_shares")),
        sa.UniqueConstraint("token_sha256", name=op.f("uq_job_shares_token_sha256")),
    )
    with op.batch_alter_table("job_shares", schema=None) as batch_op:
        batch_op.create_index(batch_op.f("ix_job_shares_job_id"), ["job_id"], unique=False)


def downgrade() -> None:
    with op.batch_alter_table("job_shares", schema=None) as batch_op:
        batch_op.drop_index(batch_op.f("ix_job_shares_job_id"))
    op.drop_table("job_shares")
