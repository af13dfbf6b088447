"""What every route needs, as FastAPI dependencies: the settings, the database's
transactions and the calling client. ``create_app`` puts the first two in ``app.state``;
``auth.Gate`` puts the caller in the request's scope before the body is read."""

from __future__ import annotations

from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass
from typing import Annotated

from fastapi import Depends, Request
from fastapi.security import HTTPAuthorizationCredentials, HTTPBearer
from sqlalchemy import Engine
from sqlalchemy.orm import Session, sessionmaker

from service.core.settings import Settings


@dataclass(frozen=True)
class Database:
    """The API's two ways into the database. On SQLite reads go through an engine of
    their own that begins deferred (no write lock); on PostgreSQL both are one engine.

    Each handler opens its own transaction in a ``with`` block and leaves it before it
    returns. Not a ``yield`` dependency, for two reasons found under load:

    * FastAPI closes a request-scoped dependency after the response has gone out, so a
      202 could be sent for a job whose commit then failed (``test_operations.py``
      checks that a failed commit is a 503 and no job);
    * between the handler's return and the dependency's exit, FastAPI validates the
      response in a thread of the pool. With every thread waiting for the write lock,
      the handler that held it could not get one: a deadlock until the lock timed out.
    """

    engine: Engine
    read_engine: Engine
    factory: sessionmaker[Session]
    read_factory: sessionmaker[Session]

    @contextmanager
    def writing(self) -> Iterator[Session]:
        """A transaction that commits when the block ends (a failed commit raises: 503)."""
        with self.factory() as session, session.begin():
            yield session

    @contextmanager
    def reading(self) -> Iterator[Session]:
        """A read-only transaction (deferred BEGIN on SQLite: no write lock)."""
        with self.read_factory() as session, session.begin():
            yield session


def _settings(request: Request) -> Settings:
    return request.app.state.settings


def _database(request: Request) -> Database:
    return request.app.state.database


#: Declares the bearer scheme in the OpenAPI document; ``auth.Gate`` does the checking.
bearer = HTTPBearer(auto_error=False, description="an API key from `dea keys create`")


def _client(
    request: Request, _credentials: Annotated[HTTPAuthorizationCredentials | None, Depends(bearer)]
) -> str | None:
    """The calling client's id (its API key's), as ``auth.Gate`` found it from the
    headers; None in keyless mode."""
    return request.scope["dea.caller"].client_id


SettingsDep = Annotated[Settings, Depends(_settings)]
DatabaseDep = Annotated[Database, Depends(_database)]
ClientDep = Annotated[str | None, Depends(_client)]
