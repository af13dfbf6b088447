"""Alembic environment: the URL comes from the caller (``service.core.migrate``) or DEA_DATABASE_URL."""

from alembic import context
from sqlalchemy import engine_from_config, pool

from service.core.db import is_sqlite
from service.core.models import Base
from service.core.settings import get_settings

config = context.config
url = config.get_main_option("sqlalchemy.url") or get_settings().database_url
target_metadata = Base.metadata


def run_migrations_offline() -> None:
    context.configure(url=url, target_metadata=target_metadata, literal_binds=True, render_as_batch=is_sqlite(url))
    with context.begin_transaction():
        context.run_migrations()


def run_migrations_online() -> None:
    connectable = config.attributes.get("connection")
    if connectable is None:
        connectable = engine_from_config({"sqlalchemy.url": url}, prefix="sqlalchemy.", poolclass=pool.NullPool)
        with connectable.connect() as connection:
            _run(connection)
    else:
        _run(connectable)


def _run(connection) -> None:
    # Batch mode: SQLite cannot ALTER most things in place, so Alembic copies the table.
    context.configure(
        connection=connection, target_metadata=target_metadata, render_as_batch=is_sqlite(str(connection.engine.url))
    )
    with context.begin_transaction():
        context.run_migrations()


if context.is_offline_mode():
    run_migrations_offline()
else:
    run_migrations_online()
