"""One engine per process, sessions that commit or roll back, SQLite made safe for a queue.

SQLite: WAL mode so readers do not block the writer, a busy timeout, and every
transaction opened with ``BEGIN IMMEDIATE``. Taking the write lock up front is what
makes concurrent claims safe: a plain ``BEGIN`` upgrades its lock late and fails with
"database is locked" under contention, whatever the busy timeout.
"""

from __future__ import annotations

import time
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

from sqlalchemy import Engine, create_engine, event
from sqlalchemy.engine import make_url
from sqlalchemy.orm import Session, sessionmaker

#: How long a statement waits for a lock (SQLite) or a connection (PostgreSQL) before
#: it fails; the API then answers 503 and a worker waits and tries again.
DEFAULT_TIMEOUT_SECONDS = 30.0

#: PostgreSQL: pauses (s) between the attempts to open a connection, about 1 s in all.
CONNECT_RETRY_DELAYS = (0.1, 0.3, 0.6)


def is_sqlite(url: str) -> bool:
    return make_url(url).get_backend_name() == "sqlite"


def make_engine(url: str, write: bool = True, timeout_seconds: float = DEFAULT_TIMEOUT_SECONDS) -> Engine:
    """The process's engine for ``url`` (creates a SQLite file's folder). On SQLite a
    ``write`` engine opens every transaction ``BEGIN IMMEDIATE``; a read engine
    (``write=False``) keeps SQLite's deferred BEGIN, so in WAL mode its readers wait for
    no lock and block no writer. Reads must not go through the write engine under load:
    every GET would queue for the write lock with the workers' claims."""
    if is_sqlite(url):
        database = make_url(url).database
        if database and database != ":memory:":
            Path(database).parent.mkdir(parents=True, exist_ok=True)
        engine = create_engine(url, connect_args={"timeout": timeout_seconds, "isolation_level": None})

        @event.listens_for(engine, "connect")
        def _pragmas(dbapi_connection, _record):  # pragma: no cover - exercised through every SQLite test
            cursor = dbapi_connection.cursor()
            cursor.execute("PRAGMA journal_mode=WAL")
            cursor.execute(f"PRAGMA busy_timeout={int(timeout_seconds * 1000)}")
            cursor.execute("PRAGMA foreign_keys=ON")
            cursor.execute("PRAGMA synchronous=NORMAL")
            cursor.close()

        @event.listens_for(engine, "begin")
        def _begin(connection):  # pragma: no cover - as above
            connection.exec_driver_sql("BEGIN IMMEDIATE" if write else "BEGIN")

        return engine
    engine = create_engine(
        url,
        pool_pre_ping=True,  # a connection the server dropped is replaced, not used
        pool_size=5,
        max_overflow=5,
        connect_args={"connect_timeout": max(1, int(timeout_seconds))},
        pool_timeout=timeout_seconds,
    )

    @event.listens_for(engine, "do_connect")
    def _connect_with_retries(dialect, _record, cargs, cparams):
        # A server restarting refuses connections for a moment: try again before the
        # error reaches a request (503) or a worker (which waits and goes on).
        for delay in CONNECT_RETRY_DELAYS:
            try:
                return dialect.connect(*cargs, **cparams)
            except dialect.loaded_dbapi.OperationalError:
                time.sleep(delay)
        return dialect.connect(*cargs, **cparams)

    return engine


def session_factory(engine: Engine) -> sessionmaker[Session]:
    return sessionmaker(engine, expire_on_commit=False)


@contextmanager
def transaction(factory: sessionmaker[Session]) -> Iterator[Session]:
    """A session that commits when the block ends and rolls back if it raises."""
    with factory() as session, session.begin():
        yield session
