"""Databases for the service tests: a real SQLite file and the machine's real PostgreSQL.

PostgreSQL is at DEA_TEST_POSTGRES_URL (default: 127.0.0.1:5432, trust authentication,
database ``test``). A test that needs it and cannot reach it FAILS, saying so; it does
not skip. ``.ci/run`` starts the server when it is down.
"""

from __future__ import annotations

import os

import pytest
from sqlalchemy import create_engine, text

from service.migrate import upgrade
from service.settings import Settings

POSTGRES_URL = os.environ.get("DEA_TEST_POSTGRES_URL", "postgresql+psycopg://postgres@127.0.0.1:5432/test")
START_HINT = "start it with: pg_ctlcluster --skip-systemctl-redirect $(ls /etc/postgresql) main start"


def reset_postgres(url: str) -> None:
    """Drop this service's tables (and Alembic's record) so that each test starts empty."""
    engine = create_engine(url)
    try:
        with engine.begin() as connection:
            connection.execute(text("DROP TABLE IF EXISTS jobs, workers, alembic_version CASCADE"))
    except Exception as exc:
        pytest.fail(f"PostgreSQL is not reachable at {url} ({type(exc).__name__}: {exc}); {START_HINT}")
    finally:
        engine.dispose()


def fresh_settings(kind: str, tmp_path, **overrides) -> Settings:
    if kind == "sqlite":
        url = f"sqlite:///{tmp_path / 'dea.sqlite3'}"
    else:
        url = POSTGRES_URL
        reset_postgres(url)
    settings = Settings(database_url=url, **overrides)
    upgrade(settings)
    return settings


@pytest.fixture(params=["sqlite", "postgresql"])
def backend(request) -> str:
    return request.param


@pytest.fixture
def settings(backend, tmp_path) -> Settings:
    return fresh_settings(backend, tmp_path, lease_seconds=30.0, retry_backoff_seconds=0.0)
