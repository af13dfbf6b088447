"""Job logic behind the routes: create (validated at the door), read, list, cancel, result."""

from __future__ import annotations

import base64
import json
import re
import time
import uuid
from dataclasses import dataclass
from datetime import UTC, datetime

from sqlalchemy import and_, delete, or_, select, update
from sqlalchemy.orm import Session

from dea_engine import FieldProblem, InputError, validate
from dea_engine.api import cohort_members
from dea_engine.schemas import at_member
from service.api.schemas import Estimate, JobLinks, JobOut, Progress
from service.api.shares import delete_shares
from service.core.models import COHORT_WAITING, FINISHED, Job
from service.core.settings import Settings
from service.core.store import pack, unpack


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
        estimate=None if job.estimate_json is None else Estimate.model_validate_json(job.estimate_json),
        links=JobLinks(self=f"/v1/jobs/{job.id}", result=f"/v1/jobs/{job.id}/result"),
    )


#: A job id as this service makes them (uuid4 hex); anything else names no job, and is
#: never sent to the database (a NUL byte in a path was a 503 on PostgreSQL).
JOB_ID = re.compile(r"[0-9a-f]{32}")


@dataclass(frozen=True)
class Checked:
    """A request checked at the door: its progress units (frames, variants, a cohort's
    members), its estimate, and a cohort's members' own (units, estimate)."""

    frames: int
    estimate: dict
    members: tuple[tuple[int, dict], ...] = ()


def check(request: dict, settings: Settings) -> Checked:
    """Check a request as the engine will, and against the service's limits, before
    anything is stored; its frame count and its estimate (``check_estimate``). The engine
    bounds the elements from the request's numbers before it meshes (``DEA_MAX_ELEMENTS``)
    and a cross-check's memory (``DEA_JOB_MEMORY_MB``); then the mesh's elements x
    frames (the result's size) is bounded by ``DEA_MAX_RESULT_VALUES``, and a
    cross-check by its elements (``DEA_MAX_FE_ELEMENTS``) and its refined level's
    unknowns, which set its memory (``DEA_MAX_FE_UNKNOWNS``). A cohort's members are each
    a unit of work, each held to these limits (``check_cohort``). ``InputError`` on any,
    naming the field."""
    if request.get("analysis") == "hip_cohort":
        return check_cohort(request, settings)
    described = validate(request, max_elements=settings.max_elements, fe_memory_limit_mb=settings.job_memory_mb)
    limits(request, described, settings)
    return Checked(described["cases"], described["estimate"])


def check_cohort(request: dict, settings: Settings) -> Checked:
    """A hip_cohort checked: at most ``DEA_MAX_COHORT_MEMBERS`` members (counted before
    any is checked), then every member as a request of its own, each problem at
    ``members[k].request....`` naming the member's id."""
    members = request.get("members") or []
    if len(members) > settings.max_cohort_members:
        raise InputError.at(
            "members",
            f"{len(members)} members; this service takes at most {settings.max_cohort_members} a cohort "
            "(DEA_MAX_COHORT_MEMBERS): send it as several cohorts",
        )
    described = validate(request, max_elements=settings.max_elements, fe_memory_limit_mb=settings.job_memory_mb)
    problems: list[FieldProblem] = []
    checked = zip(cohort_members(request), described["member_checks"], strict=True)
    for k, ((member_id, document), one) in enumerate(checked):
        try:
            limits(document, one, settings)
        except InputError as error:
            problems += [at_member(k, member_id, problem) for problem in error.problems]
    if problems:
        raise InputError(problems)
    units = tuple((one["cases"], one["estimate"]) for one in described["member_checks"])
    return Checked(len(units), described["estimate"], units)


def limits(request: dict, described: dict, settings: Settings) -> None:
    """The service's limits on one checked request (``check``), from its description."""
    elements, frames = described.get("elements", described.get("springs", 0)), described["cases"]
    check_estimate(request, described["estimate"], settings)
    if request.get("cross_check") is not None and elements > settings.max_fe_elements:
        raise InputError.at(
            "cross_check",
            f"a finite-element twin of {elements} elements; this service cross-checks at most "
            f"{settings.max_fe_elements} (DEA_MAX_FE_ELEMENTS): larger elements (mesh.element_area_mm2)",
        )
    unknowns = described.get("fe_unknowns")
    if unknowns is not None and unknowns > settings.max_fe_unknowns:
        layers = request["cross_check"].get("layers")  # asked for: they are the field to change
        field, counted, remedy = (
            ("cross_check", "", "")
            if layers is None
            else ("cross_check.layers", f", {layers} layers", " or fewer layers (cross_check.layers)")
        )
        raise InputError.at(
            field,
            f"a finite-element twin of {unknowns} unknowns on its refined level ({elements} elements{counted}); "
            f"this service solves at most {settings.max_fe_unknowns} (DEA_MAX_FE_UNKNOWNS): larger elements "
            f"(mesh.element_area_mm2){remedy}",
        )
    values = described.get("result_values", elements * frames)
    if values > settings.max_result_values:
        field = {"hip_contact": "loads", "hip_study": "base.loads"}.get(request["analysis"], "loads.cases")
        held = (
            f"{elements} elements x {frames} frames = {values} values"
            if "result_values" not in described
            else f"{values} values in the baseline's, the best's and the refined's maps of {elements} elements"
        )
        raise InputError.at(
            field,
            f"{held}; this service takes at most {settings.max_result_values} (DEA_MAX_RESULT_VALUES): "
            "fewer frames or larger elements",
        )


def check_estimate(request: dict, estimate: dict, settings: Settings) -> None:
    """``InputError`` when the engine's estimate of a request cannot fit a job's limits:
    its solver seconds over ``DEA_JOB_TIMEOUT_SECONDS`` (an attempt would be stopped and
    retried from zero, or, for a study, from its last checkpoint), its memory over
    ``DEA_JOB_MEMORY_MB`` (the finite-element twin's is refused by the engine itself,
    at its field). The field named is the one that drives the cost."""
    analysis = request["analysis"]
    seconds, limit = estimate["solver_seconds"], settings.job_timeout_seconds
    if limit is not None and seconds > limit:
        field, remedy = {
            "hip_study": ("vary", 'fewer variants, base.loads.frames = "peak", or Winkler springs'),
            "hip_contact": ("loads", "fewer frames, larger elements (mesh.element_area_mm2), or Winkler springs"),
        }.get(analysis, ("loads.cases", "fewer cases or springs"))
        raise InputError.at(
            field,
            f"about {seconds:,.0f} s of solving (estimated from its elements, frames and foundation); a job "
            f"here may take at most {limit:g} s (DEA_JOB_TIMEOUT_SECONDS): {remedy}",
        )
    memory, cap = estimate["memory_mb"], settings.job_memory_mb
    if cap is not None and memory > cap:
        field = {"hip_study": "base.mesh.element_area_mm2", "hip_contact": "mesh.element_area_mm2"}.get(
            analysis, "interfaces"
        )
        raise InputError.at(
            field,
            f"about {memory:,.0f} MB at its peak (estimated from its elements and frames); a job here may use at "
            f"most {cap} MB (DEA_JOB_MEMORY_MB): larger elements or fewer frames",
        )


def _scoped(idempotency_key: str, client_id: str | None) -> str:
    return f"{client_id or '-'}:{idempotency_key}"  # keys are each client's own


def repeated(session: Session, request: dict, idempotency_key: str | None, client_id: str | None) -> Job:
    """The job that an earlier request with this Idempotency-Key made (``Conflict`` if
    that request was another one)."""
    existing = None
    if idempotency_key is not None:
        existing = session.scalar(select(Job).where(Job.idempotency_key == _scoped(idempotency_key, client_id)))
    if existing is None:
        raise Conflict("this request clashed with another one; send it again")
    if unpack(existing.request_gz) != request:
        raise Conflict("this Idempotency-Key was used for a different request")
    return existing


def create(
    session: Session,
    request: dict,
    settings: Settings,
    idempotency_key: str | None,
    client_id: str | None = None,
    patient_ref: str | None = None,
    *,
    checked: Checked | None = None,
) -> Job:
    """Store a request queued for ``client_id``, its checked frames the progress total. A
    request not yet ``checked`` is checked here (``check``): the API checks before its
    transaction, so that no lock is held while a request is meshed. A repeated
    Idempotency-Key (per client) returns the first job, and a key reused for another
    request is a ``Conflict``. Two requests with the same new key racing: one commits,
    the other's commit is an ``IntegrityError`` (its caller then answers with
    ``repeated``). A hip_cohort is stored as its own job, waiting, and a queued job for
    each member (``_members``), in the same transaction: all or nothing."""
    if checked is None:
        checked = check(request, settings)
    packed = pack(request)
    if idempotency_key is not None:
        existing = session.scalar(select(Job).where(Job.idempotency_key == _scoped(idempotency_key, client_id)))
        if existing is not None:
            return repeated(session, request, idempotency_key, client_id)
        idempotency_key = _scoped(idempotency_key, client_id)
    now = time.time()
    cohort = request["analysis"] == "hip_cohort"
    job = Job(
        id=uuid.uuid4().hex,
        status="queued",
        analysis=request["analysis"],
        request_gz=packed,
        idempotency_key=idempotency_key,
        created_at=now,
        available_at=COHORT_WAITING if cohort else now,
        attempts=0,
        max_attempts=settings.max_attempts,
        progress_done=0,
        progress_total=checked.frames,
        estimate_json=json.dumps(checked.estimate),
        client_id=client_id,
        patient_ref=patient_ref,
    )
    session.add(job)
    if cohort:
        session.add_all(_members(job, request, checked, settings))
    return job


def _members(cohort: Job, request: dict, checked: Checked, settings: Settings) -> list[Job]:
    """A queued job for each of a cohort's members: any worker takes it; when it
    finishes, it counts towards its cohort's progress (``queue.leases``)."""
    return [
        Job(
            id=uuid.uuid4().hex,
            status="queued",
            analysis=document["analysis"],
            request_gz=pack(document),
            created_at=cohort.created_at,
            available_at=cohort.created_at,
            attempts=0,
            max_attempts=settings.max_attempts,
            progress_done=0,
            progress_total=units,
            estimate_json=json.dumps(estimate),
            client_id=cohort.client_id,
            patient_ref=cohort.patient_ref,
            parent_id=cohort.id,
            member_index=k,
        )
        for k, ((_member_id, document), (units, estimate)) in enumerate(
            zip(cohort_members(request), checked.members, strict=True)
        )
    ]


def get(session: Session, job_id: str, client_id: str | None = None) -> Job:
    """The job, if it is this client's (another client's job is "not found", not "forbidden").
    A cohort's member is its cohort's unit of work, not a job of the client's: not found."""
    job = session.get(Job, job_id) if JOB_ID.fullmatch(job_id) else None
    if job is None or job.client_id != client_id or job.parent_id is not None:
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
    """This client's jobs newest first, ``limit`` a page, after ``cursor`` (keyset pagination).
    A cohort is listed as one job: its members are its own units of work, not the client's."""
    query = select(Job).where(
        Job.client_id.is_(None) if client_id is None else Job.client_id == client_id, Job.parent_id.is_(None)
    )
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


def _cancelled(session: Session, job: Job) -> Job:
    """``job`` marked ``cancelled`` if it is still queued or running (read back), and so
    are a cohort's members that are (their workers stop at their next renewal)."""
    ended = {"status": "cancelled", "finished_at": time.time(), "lease_owner": None, "lease_expires_at": None}
    unfinished = Job.status.in_(("queued", "running"))
    if job.analysis == "hip_cohort":
        # the members first, then the cohort: the order a finishing member's worker locks
        # them in (``queue.leases``), so that the two never wait on each other
        session.execute(update(Job).where(Job.parent_id == job.id, unfinished).values(**ended))
    session.execute(update(Job).where(Job.id == job.id, unfinished).values(**ended))
    session.refresh(job)
    return job


def cancel(session: Session, job_id: str, client_id: str | None = None) -> Job:
    """Cancel a queued or running job and keep it, readable as ``cancelled``; a job
    already cancelled is returned as it is. ``Conflict`` for a job that succeeded or
    failed: there is nothing left to stop. Its worker notices at its next lease renewal
    (``queue.renew`` is fenced on ``status='running'``), stops, and writes nothing."""
    job = get(session, job_id, client_id)
    if job.status in ("succeeded", "failed"):
        raise Conflict(f"job {job_id} is {job.status}: there is nothing to cancel")
    return _cancelled(session, job)


def delete_job(session: Session, job_id: str, client_id: str | None = None) -> JobOut | None:
    """Delete a job, its request and its result; afterwards it is 404. A queued or
    running job is cancelled first (its worker stops and writes nothing, since every
    worker write is an UPDATE fenced on the row) and returned as it ended, ``cancelled``;
    a finished one returns None."""
    job = get(session, job_id, client_id)
    ended = None if job.status in FINISHED else job_out(_cancelled(session, job))
    session.execute(delete(Job).where(or_(Job.id == job_id, Job.parent_id == job_id)))
    delete_shares(session, job_id)
    return ended


def result_blob(session: Session, job_id: str, client_id: str | None = None) -> bytes:
    """The stored, compressed contract result; ``Conflict`` until the job has succeeded."""
    job = succeeded(session, job_id, client_id)
    assert job.result_gz is not None
    return job.result_gz


def succeeded(session: Session, job_id: str, client_id: str | None = None) -> Job:
    """The job, if it is this client's and has succeeded (its result is stored, not read);
    ``Conflict`` until then."""
    job = get(session, job_id, client_id)
    if job.status != "succeeded":
        detail = f"job {job_id} is {job.status}"
        if job.status in ("queued", "running"):
            detail += ": its result is not ready yet"
        elif job.error:
            detail += f": {job.error}"
        raise Conflict(detail)
    return job


def prune(session: Session, older_than_seconds: float) -> int:
    """Delete finished jobs (and their results) that finished longer ago than this; the
    number deleted. Queued and running jobs are never pruned; a cohort's members go with
    their cohort (never before it: its result is made from them)."""
    cutoff = time.time() - older_than_seconds
    old = select(Job.id).where(Job.status.in_(FINISHED), Job.finished_at < cutoff, Job.parent_id.is_(None))
    ids = list(session.scalars(old))
    deleted = 0
    for start in range(0, len(ids), 500):  # bounded IN lists
        chunk = ids[start : start + 500]
        deleted += session.execute(delete(Job).where(Job.parent_id.in_(chunk))).rowcount
        deleted += session.execute(delete(Job).where(Job.id.in_(chunk))).rowcount
    return deleted
