"""Logging: plain text by default, or one JSON object a line (``DEA_LOG_FORMAT=json``)
with the job and worker ids as fields. Request bodies are never logged: a job is
named by its id, never by its contents; access lines leave out query strings."""

from __future__ import annotations

import json
import logging
import time

FIELDS = ("job_id", "worker_id", "attempt", "status")


class JsonFormatter(logging.Formatter):
    def format(self, record: logging.LogRecord) -> str:
        entry = {
            "ts": time.strftime("%Y-%m-%dT%H:%M:%S", time.gmtime(record.created)) + f".{int(record.msecs):03d}Z",
            "level": record.levelname,
            "logger": record.name,
            "message": record.getMessage(),
        }
        entry |= {k: getattr(record, k) for k in FIELDS if hasattr(record, k)}
        if record.exc_info:
            entry["exception"] = self.formatException(record.exc_info)
        return json.dumps(entry)


def _without_query(record: logging.LogRecord) -> bool:
    """uvicorn's access line names the path only: a query string may hold a patient
    reference (``GET /v1/jobs?patient_ref=…``), and the logs hold no patient data."""
    if isinstance(record.args, tuple) and len(record.args) == 5 and isinstance(record.args[2], str):
        client, method, path, version, status = record.args
        if "?" in path:
            record.args = (client, method, path.split("?", 1)[0] + "?…", version, status)
    return True


class OncePerInterval(logging.Filter):
    """Lets a repeated message through once per ``interval`` seconds, saying how many were
    held back. asyncio logs a traceback for every ``accept()`` refused for lack of file
    descriptors: a flood of half-open connections made 160 MB of log in 35 s."""

    def __init__(self, prefix: str, interval: float = 10.0):
        super().__init__()
        self.prefix, self.interval = prefix, interval
        self._last = -float("inf")
        self._held = 0

    def filter(self, record: logging.LogRecord) -> bool:
        if not record.getMessage().startswith(self.prefix):
            return True
        now = time.monotonic()
        if now - self._last < self.interval:
            self._held += 1
            return False
        held, self._held, self._last = self._held, 0, now
        record.msg = f"{record.getMessage()} ({held} more like it in the last {self.interval:g} s not logged)"
        record.args = ()
        record.exc_info = None  # the reason is in the message; the traceback says nothing more
        return True


ACCEPT_FAILURES = "socket.accept() out of system resource"


def configure(log_format: str = "text", level: int = logging.INFO) -> None:
    handler = logging.StreamHandler()
    if log_format == "json":
        handler.setFormatter(JsonFormatter())
    else:
        handler.setFormatter(logging.Formatter("%(asctime)s %(levelname)s %(name)s: %(message)s"))
    root = logging.getLogger()
    root.handlers[:] = [handler]
    root.setLevel(level)
    accepting = logging.getLogger("asyncio")
    if not any(isinstance(f, OncePerInterval) for f in accepting.filters):
        accepting.addFilter(OncePerInterval(ACCEPT_FAILURES))
    access = logging.getLogger("uvicorn.access")
    if _without_query not in access.filters:
        access.addFilter(_without_query)
