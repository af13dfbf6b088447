"""ORM models: the jobs table (which is also the queue) and the workers' heartbeats."""

from __future__ import annotations

from sqlalchemy import Float, Index, Integer, LargeBinary, MetaData, String, Text
from sqlalchemy.orm import DeclarativeBase, Mapped, mapped_column

#: Every constraint gets a name, so that migrations (and SQLite batch mode) can refer to it.
NAMING_CONVENTION = {
    "ix": "ix_%(column_0_label)s",
    "uq": "uq_%(table_name)s_%(column_0_name)s",
    "ck": "ck_%(table_name)s_%(constraint_name)s",
    "fk": "fk_%(table_name)s_%(column_0_name)s_%(referred_table_name)s",
    "pk": "pk_%(table_name)s",
}

#: A cohort's job is due at this time (UNIX seconds, far beyond any job's) while its
#: members are being solved: no worker claims it before the last member makes it due.
COHORT_WAITING = 1.0e15

JOB_STATUSES = ("queued", "running", "succeeded", "failed", "cancelled")
FINISHED = ("succeeded", "failed", "cancelled")


class Base(DeclarativeBase):
    metadata = MetaData(naming_convention=NAMING_CONVENTION)


class Job(Base):
    """One request and its fate. A worker claims it by setting ``status='running'``, its
    name in ``lease_owner`` and a ``lease_expires_at``; ``attempts`` counts claims and
    fences every later write of that worker (it must still hold attempt N). Times are
    UNIX seconds (UTC), alike on SQLite and PostgreSQL and compared in SQL; the API
    shows them as ISO 8601."""

    __tablename__ = "jobs"

    id: Mapped[str] = mapped_column(String(32), primary_key=True)
    status: Mapped[str] = mapped_column(String(16), nullable=False)
    analysis: Mapped[str] = mapped_column(String(32), nullable=False)
    # The blobs are deferred: a status or a listing does not read them (500 results a page
    # were ~20 MB read and thrown away). Accessing the attribute loads it.
    request_gz: Mapped[bytes] = mapped_column(LargeBinary, nullable=False, deferred=True)
    idempotency_key: Mapped[str | None] = mapped_column(String(200), nullable=True, unique=True)
    created_at: Mapped[float] = mapped_column(Float, nullable=False)
    started_at: Mapped[float | None] = mapped_column(Float, nullable=True)
    finished_at: Mapped[float | None] = mapped_column(Float, nullable=True)
    available_at: Mapped[float] = mapped_column(Float, nullable=False)
    attempts: Mapped[int] = mapped_column(Integer, nullable=False, default=0)
    max_attempts: Mapped[int] = mapped_column(Integer, nullable=False)
    lease_owner: Mapped[str | None] = mapped_column(String(100), nullable=True)
    lease_expires_at: Mapped[float | None] = mapped_column(Float, nullable=True)
    progress_done: Mapped[int] = mapped_column(Integer, nullable=False, default=0)
    progress_total: Mapped[int] = mapped_column(Integer, nullable=False, default=0)
    error: Mapped[str | None] = mapped_column(Text, nullable=True)
    result_gz: Mapped[bytes | None] = mapped_column(LargeBinary, nullable=True, deferred=True)
    client_id: Mapped[str | None] = mapped_column(String(32), nullable=True, index=True)  # the API key's id
    #: The job's cost as estimated at the door (JSON: solver_seconds, memory_mb, fe_memory_mb).
    estimate_json: Mapped[str | None] = mapped_column(Text, nullable=True)
    #: A study's variants solved so far (gzip JSON), written by its worker as it goes: a
    #: retry resumes from them. Deferred, like the other blobs.
    checkpoint_gz: Mapped[bytes | None] = mapped_column(LargeBinary, nullable=True, deferred=True)
    patient_ref: Mapped[str | None] = mapped_column(String(64), nullable=True)
    #: A hip_cohort's member: its cohort's job id and its place in the cohort's members.
    #: The cohort's own job waits (``COHORT_WAITING``) until its last member finishes.
    parent_id: Mapped[str | None] = mapped_column(String(32), nullable=True, index=True)
    member_index: Mapped[int | None] = mapped_column(Integer, nullable=True)
    #: What a finished member gives its cohort (JSON: status, message, summary, indices),
    #: made where it was solved, so that the cohort's result never reads its members' results.
    outcome_json: Mapped[str | None] = mapped_column(Text, nullable=True)

    __table_args__ = (
        Index("ix_jobs_status_available_at", "status", "available_at"),
        Index("ix_jobs_created_at_id", "created_at", "id"),
    )


class Worker(Base):
    """A worker process's heartbeat; ``/readyz`` counts the recent ones."""

    __tablename__ = "workers"

    id: Mapped[str] = mapped_column(String(100), primary_key=True)
    host: Mapped[str] = mapped_column(String(200), nullable=False)
    pid: Mapped[int] = mapped_column(Integer, nullable=False)
    started_at: Mapped[float] = mapped_column(Float, nullable=False)
    last_seen: Mapped[float] = mapped_column(Float, nullable=False)


KEY_SCOPES = ("jobs", "metrics")


class ApiKey(Base):
    """A client's API key, stored as its SHA-256 (the key itself is shown once, at creation).
    A revoked key stays as a row: that any key was ever made is what keeps a database
    out of keyless mode."""

    __tablename__ = "api_keys"

    id: Mapped[str] = mapped_column(String(32), primary_key=True)
    name: Mapped[str] = mapped_column(String(100), nullable=False, unique=True)
    key_sha256: Mapped[str] = mapped_column(String(64), nullable=False, unique=True)
    created_at: Mapped[float] = mapped_column(Float, nullable=False)
    revoked_at: Mapped[float | None] = mapped_column(Float, nullable=True)
    #: ``jobs`` (the /v1 API) or ``metrics`` (``GET /metrics`` only, for a scraper).
    scope: Mapped[str] = mapped_column(String(16), nullable=False, server_default="jobs")


class JobShare(Base):
    """A read-only link to one job (``POST /v1/jobs/{id}/shares``): its token is stored as
    its SHA-256, like a key's. ``owner_client_id`` is the key that shared it (None in
    keyless mode); ``shared_by`` that key's name, shown to whoever opens the link. Times
    are UNIX seconds (UTC). A revoked or expired share stays as a row, for the audit."""

    __tablename__ = "job_shares"

    id: Mapped[str] = mapped_column(String(32), primary_key=True)
    job_id: Mapped[str] = mapped_column(String(32), nullable=False, index=True)
    token_sha256: Mapped[str] = mapped_column(String(64), nullable=False, unique=True)
    owner_client_id: Mapped[str | None] = mapped_column(String(32), nullable=True)
    shared_by: Mapped[str] = mapped_column(String(100), nullable=False)
    created_at: Mapped[float] = mapped_column(Float, nullable=False)
    expires_at: Mapped[float] = mapped_column(Float, nullable=False)
    revoked_at: Mapped[float | None] = mapped_column(Float, nullable=True)
