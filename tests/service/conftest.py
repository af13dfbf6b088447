"""Databases for the service tests: a real SQLite file and the machine's real PostgreSQL.

PostgreSQL is at DEA_TEST_POSTGRES_URL (default: 127.0.0.1:5432, trust authentication,
database ``test``; under pytest-xdist each worker has its own database beside it,
``test_gw0``, ``test_gw1``, …). A test that needs it and cannot reach it FAILS, saying
so; it does not skip. ``.ci/run`` starts the server when it is down.
"""

from __future__ import annotations

import os

import pytest
from sqlalchemy import create_engine, text
from sqlalchemy.engine import make_url

from service.core.migrate import drop_service_tables, upgrade
from service.core.settings import Settings

START_HINT = "start it with: pg_ctlcluster --skip-systemctl-redirect $(ls /etc/postgresql) main start"


def worker_database(url: str, worker: str | None) -> str:
    """The database of this pytest process: ``url`` itself, or under pytest-xdist
    (``-n 2``, ``-n 3``) a database of the worker's own beside it (``test_gw0``, created on first
    use), so that two workers never drop each other's tables."""
    if not worker:
        return url
    base = make_url(url)
    own = base.set(database=f"{base.database}_{worker}")
    engine = create_engine(base, isolation_level="AUTOCOMMIT")
    try:
        with engine.connect() as connection:
            exists = connection.execute(text("SELECT 1 FROM pg_database WHERE datname = :d"), {"d": own.database})
            if exists.first() is None:
                connection.execute(text(f'CREATE DATABASE "{own.database}"'))
    except Exception:
        pass  # unreachable: the tests that need PostgreSQL fail in reset_postgres, saying so
    finally:
        engine.dispose()
    return own.render_as_string(hide_password=False)


POSTGRES_URL = worker_database(
    os.environ.get("DEA_TEST_POSTGRES_URL", "postgresql+psycopg://postgres@127.0.0.1:5432/test"),
    os.environ.get("PYTEST_XDIST_WORKER"),
)
# The benchmark scripts that the tests import or run (fuzz_service, chaos_soak) read this.
os.environ["DEA_BENCH_POSTGRES_URL"] = POSTGRES_URL


def reset_postgres(url: str) -> None:
    """Drop this service's tables (and Alembic's record) so that each test starts empty."""
    try:
        drop_service_tables(url)
    except Exception as exc:
        pytest.fail(f"PostgreSQL is not reachable at {url} ({type(exc).__name__}: {exc}); {START_HINT}")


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


def assert_results_close(a, b, rel: float = 1e-9, abs_: float = 1e-12, path: str = "") -> None:
    """Two contract results agree: the same structure and strings, numbers within ``rel``
    (workers run one BLAS thread, so sums come in another order: last bits differ)."""
    if isinstance(a, dict):
        assert isinstance(b, dict) and a.keys() == b.keys(), f"{path}: keys differ"
        for key in a:
            assert_results_close(a[key], b[key], rel, abs_, f"{path}.{key}")
    elif isinstance(a, list):
        assert isinstance(b, list) and len(a) == len(b), f"{path}: lengths differ"
        for k, (x, y) in enumerate(zip(a, b, strict=True)):
            assert_results_close(x, y, rel, abs_, f"{path}[{k}]")
    elif isinstance(a, float) or isinstance(b, float):
        assert abs(a - b) <= max(rel * max(abs(a), abs(b)), abs_), f"{path}: {a} != {b}"
    else:
        assert a == b, f"{path}: {a!r} != {b!r}"


def wait_ready(base: str, workers: int = 2, timeout: float = 60.0, process=None, log_path=None) -> None:
    """Wait until `dea serve` at ``base`` reports ``workers`` live workers; fail (with its
    log) if it exits or takes longer than ``timeout`` seconds."""
    import time

    import httpx

    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        try:
            if httpx.get(f"{base}/readyz", timeout=1).json().get("live_workers", 0) >= workers:
                return
        except (httpx.TransportError, ValueError):
            pass
        if process is not None and process.poll() is not None:
            break
        time.sleep(0.1)
    log = log_path.read_text() if log_path is not None and log_path.exists() else ""
    pytest.fail(f"dea serve at {base} did not become ready with {workers} workers: {log[-3000:]}")


@pytest.fixture
def live_server(tmp_path):
    """Start live ``dea`` processes (``tests.service.live.LiveServer.start``'s arguments
    but the folder, which is the test's ``tmp_path``); each is stopped at the end."""
    from tests.service.live import LiveServer

    started: list[LiveServer] = []

    def start(database_url: str | None = None, **kwargs) -> LiveServer:
        url = database_url or f"sqlite:///{tmp_path / 'dea.sqlite3'}"
        server = LiveServer.start(tmp_path, url, **kwargs)
        started.append(server)
        return server

    yield start
    for server in reversed(started):
        server.stop()
