"""Connections: what a client may hold of an API process before it has sent a request.

uvicorn times out idle keep-alive connections, but not a connection that trickles its
request headers, and it accepts connections without limit until the process runs out of
file descriptors (then asyncio logs a traceback for every refused ``accept``). Here:
- ``GuardedH11``: a connection whose request headers have not all come in within
  ``DEA_HEADER_TIMEOUT_SECONDS`` (of its opening, or of its last response) is closed, so
  is one whose client has not read its answer's buffered bytes within
  ``DEA_WRITE_TIMEOUT_SECONDS``, and a connection beyond ``DEA_MAX_CONNECTIONS`` (or
  ``DEA_MAX_CONNECTIONS_PER_ADDRESS`` from one address) is closed as soon as it is accepted;
- ``uvicorn_config``: the server with that protocol, the request concurrency limit
  (503 beyond it) and the file-descriptor limit raised to what the system allows.
The body's own deadline (``DEA_BODY_TIMEOUT_SECONDS``, 408) is ``BodyGuard``'s, in
``service.api.middleware``.
"""

from __future__ import annotations

import asyncio
import collections
import logging
import resource
from typing import ClassVar

import h11
import uvicorn
from uvicorn.protocols.http.h11_impl import H11Protocol

from service.core.settings import Settings

log = logging.getLogger("dea.connections")


class GuardedH11(H11Protocol):
    """uvicorn's h11 protocol with a header deadline, a write deadline, and caps on open
    connections in all and from one address."""

    header_timeout_seconds = 10.0
    write_timeout_seconds = 30.0
    max_connections = 1000
    max_connections_per_address = 200
    #: Open connections by client address, shared by every connection of the process.
    by_address: ClassVar[collections.Counter[str]] = collections.Counter()

    def connection_made(self, transport: asyncio.Transport) -> None:  # type: ignore[override]
        super().connection_made(transport)
        self._header_deadline: asyncio.TimerHandle | None = None
        self._write_deadline: asyncio.TimerHandle | None = None
        self._address = self.client[0] if self.client else None
        if self._address is not None:
            self.by_address[self._address] += 1
        if len(self.connections) > self.max_connections or (
            self._address is not None and self.by_address[self._address] > self.max_connections_per_address
        ):
            transport.abort()  # connection_lost follows and forgets it
            return
        self._arm()

    def pause_writing(self) -> None:
        # The client has stopped reading and the transport's buffer is full: it has
        # DEA_WRITE_TIMEOUT_SECONDS to read again, or the connection is closed.
        super().pause_writing()
        if self._write_deadline is None:
            self._write_deadline = self.loop.call_later(self.write_timeout_seconds, self._write_late)

    def resume_writing(self) -> None:
        super().resume_writing()
        if self._write_deadline is not None:
            self._write_deadline.cancel()
            self._write_deadline = None

    def _write_late(self) -> None:
        self._write_deadline = None
        log.info(
            "closing a connection from %s that read nothing for %.0f s (DEA_WRITE_TIMEOUT_SECONDS)",
            self._address,
            self.write_timeout_seconds,
        )
        self.transport.abort()  # its buffer is dropped; the response's stream ends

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
        for timer in (getattr(self, "_header_deadline", None), getattr(self, "_write_deadline", None)):
            if timer is not None:
                timer.cancel()
        address = getattr(self, "_address", None)
        if address is not None:
            self.by_address[address] -= 1
            if self.by_address[address] <= 0:
                del self.by_address[address]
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
        {
            "header_timeout_seconds": settings.header_timeout_seconds,
            "write_timeout_seconds": settings.write_timeout_seconds,
            "max_connections": settings.max_connections,
            "max_connections_per_address": settings.max_connections_per_address,
            "by_address": collections.Counter(),
        },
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
