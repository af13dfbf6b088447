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


def configure(log_format: str = "text", level: int = logging.INFO) -> None:
    handler = logging.StreamHandler()
    if log_format == "json":
        handler.setFormatter(JsonFormatter())
    else:
        handler.setFormatter(logging.Formatter("%(asctime)s %(levelname)s %(name)s: %(message)s"))
    root = logging.getLogger()
    root.handlers[:] = [handler]
    root.setLevel(level)
    access = logging.getLogger("uvicorn.access")
    if _without_query not in access.filters:
        access.addFilter(_without_query)
