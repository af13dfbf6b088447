"""api key scopes: a key serves the jobs API or the metrics endpoint

Revision ID: 0003
Revises: 0002
Create Date: 2026-12-14
"""

import sqlalchemy as sa
from alembic import op

revision = "0003"
down_revision = "0002"
branch_labels = None
depends_on = None


def upgrade() -> None:
    with op.batch_alter_table("api_keys", schema=None) as batch_op:
        # Keys made before scopes existed served the jobs API: they keep doing so.
        batch_op.add_column(sa.Column("scope", sa.String(length=16), nullable=False, server_default="jobs"))


def downgrade() -> None:
    with op.batch_alter_table("api_keys", schema=None) as batch_op:
        batch_op.drop_column("scope")
