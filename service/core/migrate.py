"""Alembic, driven from code: ``dea migrate``, ``dea serve`` on start, ``/readyz``, tests."""

from __future__ import annotations

import logging

from alembic import command
from alembic.config import Config
from alembic.runtime.migration import MigrationContext
from alembic.script import ScriptDirectory
from sqlalchemy import Engine

from service.core.db import make_engine
from service.core.settings import ROOT, Settings


def alembic_config(settings: Settings) -> Config:
    config = Config(str(ROOT / "alembic.ini")) if (ROOT / "alembic.ini").exists() else Config()
    config.set_main_option("script_location", str(settings.migrations_dir))
    config.set_main_option("sqlalchemy.url", settings.database_url.replace("%", "%%"))
    return config


def _run(settings: Settings, action, revision: str) -> None:
    # Through the service's own engine: it creates a SQLite file's folder and sets the
    # pragmas (WAL, busy timeout) that the queue relies on.
    engine = make_engine(settings.database_url)
    try:
        with engine.connect() as connection:
            config = alembic_config(settings)
            config.attributes["connection"] = connection
            action(config, revision)
            connection.commit()
    finally:
        engine.dispose()


def upgrade(settings: Settings, revision: str = "head") -> None:
    _run(settings, command.upgrade, revision)


def downgrade(settings: Settings, revision: str = "base") -> None:
    _run(settings, command.downgrade, revision)


def head_revision(settings: Settings) -> str | None:
    return ScriptDirectory.from_config(alembic_config(settings)).get_current_head()


def current_revision(engine: Engine) -> str | None:
    """The database's Alembic revision (None before the first migration)."""
    with engine.connect() as connection:
        return MigrationContext.configure(connection).get_current_revision()


def _not_the_dialect_banner(record: logging.LogRecord) -> bool:
    # MigrationContext announces its dialect at INFO on every call, and /readyz calls it
    # on every probe: keep the log for what changes (the upgrades run).
    return not record.getMessage().startswith(("Context impl", "Will assume"))


logging.getLogger("alembic.runtime.migration").addFilter(_not_the_dialect_banner)


def drop_service_tables(database_url: str) -> None:
    """Drop every table of this service and Alembic's record of them, so that a database
    starts empty (the tests' and benchmarks' PostgreSQL; never called by the service)."""
    from sqlalchemy import create_engine, text

    from service.core.models import Base

    names = ", ".join([*(table.name for table in Base.metadata.sorted_tables), "alembic_version"])
    engine = create_engine(database_url)
    try:
        with engine.begin() as connection:
            connection.execute(text(f"DROP TABLE IF EXISTS {names} CASCADE"))
    finally:
        engine.dispose()
