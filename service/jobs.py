"""Job logic behind the routes: create (validated at the door), read, list, cancel, result."""

from __future__ import annotations

import base64
import time
import uuid
from datetime import UTC, datetime

from sqlalchemy import and_, delete, or_, select, update
from sqlalchemy.orm import Session

from dea_engine import validate

from .models import FINISHED, Job
from .schemas import JobLinks, JobOut, Progress
from .settings import Settings
from .store import pack, unpack


class Conflict(Exception):
    """A request that clashes with the job's state (HTTP 409)."""


class NotFound(Exception):
    """No such job (HTTP 404)."""


def iso(seconds: float | None) -> str | None:
    if seconds is None:
        return None
    return datetime.fromtimestamp(seconds, UTC).strftime("%Y-%m-%dT%H:%M:%S.%fZ")


def job_out(job: Job) -> JobOut:
    return JobOut(
        id=job.id,
        status=job.status,
        analysis=job.analysis,
        created_at=iso(job.created_at),
        started_at=iso(job.started_at),
        finished_at=iso(job.finished_at),
        attempts=job.attempts,
        progress=Progress(done=job.progress_done, total=job.progress_total),
        error=job.error,
        patient_ref=job.patient_ref,
        links=JobLinks(self=f"/v1/jobs/{job.id}", result=f"/v1/jobs/{job.id}/result"),
    )


def create(
    session: Session,
    request: dict,
    settings: Settings,
    idempotency_key: str | None,
    client_id: str | None = None,
    patient_ref: str | None = None,
) -> Job:
    """Check the request as the engine will (``InputError`` on bad input: nothing is
    stored), then store it queued for ``client_id``. A repeated Idempotency-Key (per
    client) returns the first job, and a key reused for another request is a ``Conflict``."""
    validate(request)
    packed = pack(request)
    if idempotency_key is not None:
        idempotency_key = f"{client_id or '-'}:{idempotency_key}"  # keys are each client's own
        existing = session.scalar(select(Job).where(Job.idempotency_key == idempotency_key))
        if existing is not None:
            if unpack(existing.request_gz) != unpack(packed):
                raise Conflict("this Idempotency-Key was used for a different request")
            return existing
    now = time.time()
    job = Job(
        id=uuid.uuid4().hex,
        status="queued",
        analysis=request["analysis"],
        request_gz=packed,
        idempotency_key=idempotency_key,
        created_at=now,
        available_at=now,
        attempts=0,
        max_attempts=settings.max_attempts,
        progress_done=0,
        progress_total=0,
        client_id=client_id,
        patient_ref=patient_ref,
    )
    session.add(job)
    return job


def get(session: Session, job_id: str, client_id: str | None = None) -> Job:
    """The job, if it is this client's (another client's job is "not found", not "forbidden")."""
    job = session.get(Job, job_id)
    if job is None or job.client_id != client_id:
        raise NotFound(f"no job {job_id!r}")
    return job


def _cursor(job: Job) -> str:
    return base64.urlsafe_b64encode(f"{job.created_at!r}|{job.id}".encode()).decode()


def _decode_cursor(cursor: str) -> tuple[float, str]:
    try:
        created, job_id = base64.urlsafe_b64decode(cursor.encode()).decode().split("|", 1)
        return float(created), job_id
    except (ValueError, UnicodeDecodeError):
        raise ValueError("not a cursor this service gave out") from None


def listing(
    session: Session,
    status: str | None,
    limit: int,
    cursor: str | None,
    client_id: str | None = None,
    patient_ref: str | None = None,
) -> tuple[list[Job], str | None]:
    """This client's jobs newest first, ``limit`` a page, after ``cursor`` (keyset pagination)."""
    query = select(Job).where(Job.client_id.is_(None) if client_id is None else Job.client_id == client_id)
    if patient_ref is not None:
        query = query.where(Job.patient_ref == patient_ref)
    if status is not None:
        query = query.where(Job.status == status)
    if cursor is not None:
        created, job_id = _decode_cursor(cursor)
        query = query.where(or_(Job.created_at < created, and_(Job.created_at == created, Job.id < job_id)))
    rows = list(session.scalars(query.order_by(Job.created_at.desc(), Job.id.desc()).limit(limit + 1)))
    more = len(rows) > limit
    rows = rows[:limit]
    return rows, (_cursor(rows[-1]) if more and rows else None)


def cancel_or_delete(session: Session, job_id: str, client_id: str | None = None) -> Job | None:
    """Cancel a queued or running job (returns it), or delete a finished one (None)."""
    job = get(session, job_id, client_id)
    if job.status in FINISHED:
        session.execute(delete(Job).where(Job.id == job_id))
        return None
    session.execute(
        update(Job)
        .where(Job.id == job_id, Job.status.in_(("queued", "running")))
        .values(status="cancelled", finished_at=time.time(), lease_owner=None, lease_expires_at=None)
    )
    session.refresh(job)
    return job


def result_blob(session: Session, job_id: str, client_id: str | None = None) -> bytes:
    """The stored, compressed contract result; ``Conflict`` until the job has succeeded."""
    job = get(session, job_id, client_id)
    if job.status != "succeeded" or job.result_gz is None:
        detail = f"job {job_id} is {job.status}"
        if job.status in ("queued", "running"):
            detail += ": its result is not ready yet"
        elif job.error:
            detail += f": {job.error}"
        raise Conflict(detail)
    return job.result_gz


def prune(session: Session, older_than_seconds: float) -> int:
    """Delete finished jobs (and their results) that finished longer ago than this; the
    number deleted. Queued and running jobs are never pruned."""
    cutoff = time.time() - older_than_seconds
    deleted = session.execute(delete(Job).where(Job.status.in_(FINISHED), Job.finished_at < cutoff))
    return deleted.rowcount
