"""A doorbell between ``dea serve``'s API and its own workers: a file that the API
changes (a byte added) each time it queues work, and that idle workers look at.

Without it an idle worker finds new work only at its next claim, which it makes less
often the longer it has found none (``DEA_IDLE_POLL_MAX_SECONDS``, 250 ms by default):
a job submitted to an idle service waited up to that long before any worker took it,
longer than a typical cycle takes to solve (about 60 ms). With it, an idle worker looks
at the file's size and time every ``LOOK_SECONDS`` (a ``stat``, microseconds: cheap
where a claim, a database transaction, is not) and claims at once when they change.

The bell only hastens a claim; it never decides one. A ring that is missed (the file
gone, say) leaves the worker to its next claim, as without a bell. Workers of another
``dea worker`` process, or on other machines, have no bell and poll as before. A file,
rather than a shared ``multiprocessing.Event``, because that event's ``set`` waits for
every sleeper to wake, and a worker killed while it slept never does
(``service.serve.WorkerPool``): ringing must never block the API.
"""

from __future__ import annotations

import logging
import os
from pathlib import Path

log = logging.getLogger("dea.doorbell")

#: How often an idle worker looks at the bell (s): 50 stats a second.
LOOK_SECONDS = 0.02
#: The bell's file is emptied when it reaches this size (bytes): one byte a ring.
RESET_BYTES = 4096


class Doorbell:
    """The bell at ``path`` (a file in a folder of ``dea serve``'s own)."""

    def __init__(self, path: str | Path):
        self.path = Path(path)
        self._seen = self._stamp()

    def ring(self) -> None:
        """Add a byte to the file (making it if needed; emptied past ``RESET_BYTES``): its
        size changes with every ring, even two in one tick of the file system's clock. A
        failure is logged, not raised: the workers then find the work at their next claim."""
        try:
            with open(self.path, "ab") as bell:
                bell.write(b".")
                if bell.tell() >= RESET_BYTES:
                    bell.truncate(0)
        except OSError as exc:
            log.warning("the workers' doorbell %s could not be rung (%s): they poll for the work", self.path, exc)

    def rung(self) -> bool:
        """Whether the bell rang since this was last asked (or since it was made)."""
        stamp = self._stamp()
        if stamp == self._seen:
            return False
        self._seen = stamp
        return True

    def _stamp(self) -> tuple[int, int] | None:
        try:
            status = os.stat(self.path)
        except OSError:
            return None
        return status.st_mtime_ns, status.st_size
