"""Connections: what a client may hold of an API process before it has sent a request.

uvicorn times out idle keep-alive connections, but not a connection that trickles its
request headers, and it accepts connections without limit until the process runs out of
file descriptors (then asyncio logs a traceback for every refused ``accept``). Here:
- ``GuardedH11``: a connection whose request headers have not all come in within
  ``DEA_HEADER_TIMEOUT_SECONDS`` (of its opening, or of its last response) is closed, and
  a connection beyond ``DEA_MAX_CONNECTIONS`` is closed as soon as it is accepted;
- ``uvicorn_config``: the server with that protocol, the request concurrency limit
  (503 beyond it) and the file-descriptor limit raised to what the system allows.
The body's own deadline (``DEA_BODY_TIMEOUT_SECONDS``, 408) is ``BodyGuard``'s, in
``service.middleware``.
"""

from __future__ import annotations

import asyncio
import logging
import resource

import h11
import uvicorn
from uvicorn.protocols.http.h11_impl import H11Protocol

from .settings import Settings

log = logging.getLogger("dea.connections")


class GuardedH11(H11Protocol):
    """uvicorn's h11 protocol with a header deadline and a cap on open connections."""

    header_timeout_seconds = 10.0
    max_connections = 1000

    def connection_made(self, transport: asyncio.Transport) -> None:  # type: ignore[override]
        super().connection_made(transport)
        self._header_deadline: asyncio.TimerHandle | None = None
        if len(self.connections) > self.max_connections:
            transport.abort()  # connection_lost follows and forgets it
            return
        self._arm()

    def _arm(self) -> None:
        if self._header_deadline is not None:
            self._header_deadline.cancel()
        self._header_deadline = self.loop.call_later(self.header_timeout_seconds, self._headers_late)

    def _headers_late(self) -> None:
        # IDLE: the client has not finished a request's headers since the timer was set.
        if self.conn.their_state is h11.IDLE and not self.transport.is_closing():
            self.transport.close()

    def on_response_complete(self) -> None:
        super().on_response_complete()
        if not self.transport.is_closing():
            self._arm()  # the next request's headers have the same deadline

    def connection_lost(self, exc: Exception | None) -> None:
        if getattr(self, "_header_deadline", None) is not None:
            self._header_deadline.cancel()
        super().connection_lost(exc)


def raise_open_file_limit() -> int:
    """Raise this process's soft limit of open files to its hard limit; the new limit."""
    soft, hard = resource.getrlimit(resource.RLIMIT_NOFILE)
    if soft < hard:
        resource.setrlimit(resource.RLIMIT_NOFILE, (hard, hard))
    return hard


def uvicorn_config(app, settings: Settings) -> uvicorn.Config:
    protocol = type(
        "GuardedH11",
        (GuardedH11,),
        {"header_timeout_seconds": settings.header_timeout_seconds, "max_connections": settings.max_connections},
    )
    return uvicorn.Config(
        app,
        host=settings.host,
        port=settings.port,
        http=protocol,
        # Requests in progress at once; beyond it uvicorn answers 503. Open connections are
        # capped by the protocol itself, so this one counts requests.
        limit_concurrency=settings.max_connections + 1,
        timeout_keep_alive=5,
        log_level="info",
        log_config=None,
    )
