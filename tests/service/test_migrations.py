"""Alembic: an empty database goes up to head and back down, and models and migrations agree."""

from alembic.autogenerate import compare_metadata
from alembic.runtime.migration import MigrationContext
from sqlalchemy import inspect

from service.core.db import make_engine
from service.core.migrate import current_revision, downgrade, head_revision, upgrade
from service.core.models import Base


def test_upgrade_downgrade_and_no_drift(settings):
    engine = make_engine(settings.database_url)
    assert current_revision(engine) == head_revision(settings)
    with engine.connect() as connection:
        drift = compare_metadata(MigrationContext.configure(connection), Base.metadata)
    assert drift == [], f"models and migrations differ: {drift}"
    downgrade(settings, "base")
    assert set(inspect(make_engine(settings.database_url)).get_table_names()) <= {"alembic_version"}
    upgrade(settings)
    assert {"jobs", "workers"} <= set(inspect(make_engine(settings.database_url)).get_table_names())
