"""The jobs table as a durable queue: claim, renew, finish, all fenced by lease and attempt.

* **Claim**: one ``UPDATE … WHERE id = (SELECT … LIMIT 1) RETURNING``. It takes a
  queued job that is due, or a running one whose lease has expired (its worker died),
  and it increments ``attempts``. On PostgreSQL the inner select is
  ``FOR UPDATE SKIP LOCKED``, so concurrent workers take different jobs without
  waiting. On SQLite the transaction begins IMMEDIATE (``service.core.db``), so claims
  are serialised by the write lock.
* **Fair shares**: among the due jobs, those of the client (API key) with the fewest
  jobs running now come first, then the oldest. A client that floods the queue keeps
  every idle worker busy, but another client's job waits for at most one of its jobs to
  end, not for the whole flood (no worker is kept idle for fairness, and nothing is
  refused: the order is the share).
* **Fencing**: every later write by the worker names its lease owner and attempt. A
  worker whose lease expired and whose job was claimed again writes nothing, so a job is
  never finished twice.
* **Checkpoints**: a study's worker keeps the rows it has solved with the job
  (``save_checkpoint``, fenced like every write); the next attempt, after a failure or
  a dead worker, resumes from them instead of from zero.
* **Cohorts**: a hip_cohort's members are jobs of their own, claimed like any other (so
  a cohort spreads over every worker that shares the database). The cohort's job waits
  unclaimable (``COHORT_WAITING``), shows ``running`` from its first member's claim on,
  counts its members as they finish (in each member's fenced write) and becomes due
  with the last; the worker that claims it makes its result from the members' outcomes.
* **Retry**: a failed attempt goes back to ``queued`` after ``retry_backoff_seconds ×
  2^(attempt−1)``, until ``max_attempts``; then it ends ``failed``, and the error is kept.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

from sqlalchemy import Engine, and_, func, or_, select, update

from service.core.db import is_sqlite
from service.core.models import COHORT_WAITING, Job

JOBS = Job.__table__


@dataclass(frozen=True)
class Claim:
    job_id: str
    attempt: int
    max_attempts: int
    request_gz: bytes
    checkpoint_gz: bytes | None = None  # a study's rows from an earlier attempt
    analysis: str = ""
    parent_id: str | None = None  # a cohort member's cohort


def claim(engine: Engine, worker_id: str, lease_seconds: float) -> Claim | None:
    """Take the next due job, or None. Atomic: two workers never hold the same attempt."""
    now = time.time()
    job = JOBS.alias("candidate")
    due = or_(
        and_(job.c.status == "queued", job.c.available_at <= now),
        and_(job.c.status == "running", job.c.lease_expires_at < now),
    )
    # Fair shares: each client's jobs running now (a live lease), counted once a claim
    # (running jobs are a few, one a worker); the client with the fewest goes first.
    running = (
        select(JOBS.c.client_id, func.count().label("n"))
        .where(JOBS.c.status == "running", JOBS.c.lease_expires_at >= now)
        .group_by(JOBS.c.client_id)
        .subquery("running")
    )
    candidate = (
        select(job.c.id)
        .select_from(job.outerjoin(running, running.c.client_id.is_not_distinct_from(job.c.client_id)))
        .where(due)
        .order_by(func.coalesce(running.c.n, 0), job.c.available_at, job.c.created_at)
        .limit(1)
    )
    if not is_sqlite(str(engine.url)):
        candidate = candidate.with_for_update(of=job, skip_locked=True)
    statement = (
        update(JOBS)
        .where(JOBS.c.id == candidate.scalar_subquery())
        .values(
            status="running",
            lease_owner=worker_id,
            lease_expires_at=now + lease_seconds,
            attempts=JOBS.c.attempts + 1,
            started_at=func.coalesce(JOBS.c.started_at, now),
        )
        .returning(
            JOBS.c.id,
            JOBS.c.attempts,
            JOBS.c.max_attempts,
            JOBS.c.request_gz,
            JOBS.c.checkpoint_gz,
            JOBS.c.analysis,
            JOBS.c.parent_id,
        )
    )
    with engine.begin() as connection:
        row = connection.execute(statement).first()
        if row is not None and row.parent_id is not None:
            # A cohort is running from its first member's claim on (it waits, unleased,
            # until its last member finishes: no worker claims it before).
            connection.execute(
                update(JOBS)
                .where(JOBS.c.id == row.parent_id, JOBS.c.status == "queued", JOBS.c.available_at >= COHORT_WAITING)
                .values(status="running", started_at=func.coalesce(JOBS.c.started_at, now))
            )
    if row is None:
        return None
    return Claim(row.id, row.attempts, row.max_attempts, row.request_gz, row.checkpoint_gz, row.analysis, row.parent_id)


def _member_finished(connection, claim_: Claim, now: float) -> None:
    """A cohort member has finished (succeeded, or failed for good): one more member
    done in its cohort's progress and, with the last, the cohort made due, so that a
    worker claims it and makes its result. In the member's own transaction, after its
    fenced write: each member counts once, even when two finish at once (the cohort's
    row is locked by the first update; PostgreSQL re-reads it for the second)."""
    if claim_.parent_id is None:
        return
    cohort = JOBS.c.id == claim_.parent_id
    connection.execute(update(JOBS).where(cohort).values(progress_done=JOBS.c.progress_done + 1))
    connection.execute(
        update(JOBS)
        .where(
            cohort,
            JOBS.c.status.in_(("queued", "running")),
            JOBS.c.lease_owner.is_(None),
            JOBS.c.progress_done >= JOBS.c.progress_total,
        )
        .values(status="queued", available_at=now)
    )


def _held(job_id: str, worker_id: str, attempt: int):
    return and_(
        JOBS.c.id == job_id, JOBS.c.status == "running", JOBS.c.lease_owner == worker_id, JOBS.c.attempts == attempt
    )


def renew(engine: Engine, claim_: Claim, worker_id: str, lease_seconds: float, done: int, total: int) -> bool:
    """Extend the lease and record progress; False when the lease is lost or the job cancelled.
    The total was stored with the job; a computation that has not reported yet (0) keeps it."""
    values = {"lease_expires_at": time.time() + lease_seconds, "progress_done": done}
    if total > 0:
        values["progress_total"] = total
    statement = update(JOBS).where(_held(claim_.job_id, worker_id, claim_.attempt)).values(**values)
    with engine.begin() as connection:
        return connection.execute(statement).rowcount == 1


def save_checkpoint(engine: Engine, claim_: Claim, worker_id: str, checkpoint_gz: bytes) -> bool:
    """Keep a study's rows solved so far with its job, if this worker still holds this
    attempt: the next attempt resumes from them."""
    statement = update(JOBS).where(_held(claim_.job_id, worker_id, claim_.attempt)).values(checkpoint_gz=checkpoint_gz)
    with engine.begin() as connection:
        return connection.execute(statement).rowcount == 1


def succeed(
    engine: Engine,
    claim_: Claim,
    worker_id: str,
    result_gz: bytes | None,
    frames: int,
    outcome_json: str | None = None,
) -> bool:
    """Store the result and finish the job, if this worker still holds this attempt; a
    cohort member keeps its ``outcome_json`` instead (no result) and counts towards its
    cohort."""
    now = time.time()
    statement = (
        update(JOBS)
        .where(_held(claim_.job_id, worker_id, claim_.attempt))
        .values(
            status="succeeded",
            result_gz=result_gz,
            outcome_json=outcome_json,
            finished_at=now,
            lease_owner=None,
            lease_expires_at=None,
            progress_done=frames,
            progress_total=frames,
            error=None,
            checkpoint_gz=None,  # the result holds every row
        )
    )
    with engine.begin() as connection:
        stored = connection.execute(statement).rowcount == 1
        if stored:
            _member_finished(connection, claim_, now)
    return stored


def fail(engine: Engine, claim_: Claim, worker_id: str, error: str, backoff_seconds: float, retry: bool = True) -> str:
    """Record a failed attempt: back to ``queued`` after a backoff, or ``failed`` when no
    attempts are left (or ``retry`` is False). Returns the new status, or "" if the lease
    was lost."""
    now = time.time()
    final = not retry or claim_.attempt >= claim_.max_attempts
    values = (
        {"status": "failed", "finished_at": now}
        if final
        else {"status": "queued", "available_at": now + backoff_seconds * 2 ** (claim_.attempt - 1)}
    )
    statement = (
        update(JOBS)
        .where(_held(claim_.job_id, worker_id, claim_.attempt))
        .values(**values, error=error[:4000], lease_owner=None, lease_expires_at=None)
    )
    with engine.begin() as connection:
        changed = connection.execute(statement).rowcount == 1
        if changed and final:
            _member_finished(connection, claim_, now)
    return values["status"] if changed else ""
