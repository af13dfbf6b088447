"""A doorbell between ``dea serve``'s API and its own workers: a pipe to each worker, on
which the API writes a byte each time it queues work, and on which an idle worker waits.

Without it an idle worker finds new work only at its next claim, which it makes less
often the longer it has found none (``DEA_IDLE_POLL_MAX_SECONDS``, 250 ms by default):
a job submitted to an idle service waited up to that long before any worker took it,
longer than a typical cycle takes to solve (about 60 ms). With it, an idle worker's
wait between claims ends as soon as the bell rings.

The bell only hastens a claim; it never decides one: a worker still claims at least
every ``DEA_IDLE_POLL_MAX_SECONDS``, and a ring that finds a pipe full (its worker busy)
or gone (its worker dead) is dropped. Ringing never blocks the API: the pipes are
written without blocking, under one lock that a worker's restart also takes, so that no
byte goes to a file descriptor that was closed and used again. Pipes rather than a
shared ``multiprocessing.Event``: that event's ``set`` waits for every sleeper to wake,
and a worker killed while it slept never does (``service.serve.WorkerPool``). Workers of
another ``dea worker`` process, or on other machines, have no bell and poll as before.
"""

from __future__ import annotations

import os
import select
import threading
from multiprocessing.connection import Connection


class Bells:
    """The API's side: the write end of each worker's pipe, by the worker's index."""

    def __init__(self) -> None:
        self._lock = threading.Lock()
        self._ends: dict[int, Connection] = {}

    def attach(self, worker: int, writer: Connection) -> None:
        """Worker ``worker``'s (new) pipe; a pipe it had before is closed."""
        os.set_blocking(writer.fileno(), False)
        with self._lock:
            old = self._ends.pop(worker, None)
            if old is not None:
                old.close()
            self._ends[worker] = writer

    def ring(self) -> None:
        """A byte to every worker, dropped where a pipe is full or its reader gone."""
        with self._lock:
            for writer in self._ends.values():
                try:
                    os.write(writer.fileno(), b".")
                except OSError:  # full (BlockingIOError: the worker is busy) or gone (BrokenPipeError)
                    pass

    def close(self) -> None:
        with self._lock:
            for writer in self._ends.values():
                writer.close()
            self._ends.clear()


class Doorbell:
    """A worker's side: the read end of its pipe from ``dea serve``."""

    def __init__(self, reader: Connection):
        self.reader: Connection | None = reader
        os.set_blocking(reader.fileno(), False)

    @property
    def silent(self) -> bool:
        """The API's end has closed: this bell rings no more."""
        return self.reader is None

    def wait(self, seconds: float) -> bool:
        """Wait until the bell rings or ``seconds`` pass; True if it rang. Every ring so
        far is taken at once (one claim answers them all)."""
        if self.reader is None:
            return False
        ready, _, _ = select.select([self.reader.fileno()], [], [], seconds)
        if not ready:
            return False
        while True:
            try:
                taken = os.read(self.reader.fileno(), 65536)
            except BlockingIOError:
                return True
            if not taken:  # end of file: the API's process has gone
                self.reader.close()
                self.reader = None
                return False
