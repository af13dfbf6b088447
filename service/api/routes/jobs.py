"""``/v1/jobs``: submit, list, read, cancel and delete jobs."""

from __future__ import annotations

from typing import Annotated

from fastapi import APIRouter, Header, Query, Request, Response
from fastapi import Path as PathParam
from fastapi.responses import JSONResponse
from sqlalchemy.exc import IntegrityError

from dea_engine import InputError, meshing_estimate
from dea_engine.api import study_variant
from service.api import jobs
from service.api.dependencies import ClientDep, Database, DatabaseDep, SettingsDep
from service.api.errors import BODY_ERRORS, ERRORS
from service.api.problems import documented
from service.api.schemas import (
    EXAMPLE_REQUEST,
    IDEMPOTENCY_KEY,
    PATIENT_REF,
    ContractRequest,
    JobList,
    JobOut,
    JobStatus,
)
from service.core.settings import Settings
from service.core.store import unpack

router = APIRouter(prefix="/v1/jobs", tags=["jobs"])


@router.post(
    "",
    status_code=202,
    response_model=JobOut,
    responses=BODY_ERRORS | {409: documented("Idempotency-Key reused for another request")},
    openapi_extra={"requestBody": {"content": {"application/json": {"example": EXAMPLE_REQUEST}}}},
)
def submit(
    body: ContractRequest,
    http: Request,
    response: Response,
    client_id: ClientDep,
    database: DatabaseDep,
    settings: SettingsDep,
    idempotency_key: Annotated[str | None, Header(alias="Idempotency-Key", pattern=IDEMPOTENCY_KEY)] = None,
    patient_ref: Annotated[str | None, Header(alias="Patient-Ref", pattern=PATIENT_REF)] = None,
) -> JobOut:
    """Queue a contract request. Bad input, or a request over the service's limits
    (elements, elements x frames), is refused here (422) and nothing is stored. A
    request whose check meshes more than DEA_HEAVY_CHECK_ELEMENTS waits for a heavy-work
    slot (503 with Retry-After if none comes free in time)."""
    request = body.model_dump(mode="json", exclude_unset=True)
    return _queued(http, response, database, settings, request, idempotency_key, client_id, patient_ref)


def _queued(
    http: Request,
    response: Response,
    database: Database,
    settings: Settings,
    request: dict,
    idempotency_key: str | None,
    client_id: str | None,
    patient_ref: str | None,
) -> JobOut:
    """Check a request (a large one while it holds a heavy-work slot), store it queued,
    and answer with the job and its ``Location`` once committed."""
    if meshing_estimate(request) > settings.heavy_check_elements:
        # Its check meshes a large surface: it takes its turn with the other heavy work.
        with http.app.state.heavy_gate.held(http.scope):
            checked = jobs.check(request, settings)
    else:
        checked = jobs.check(request, settings)
    try:
        with database.writing() as s:
            job = jobs.create(s, request, settings, idempotency_key, client_id, patient_ref, checked=checked)
            s.flush()
    except IntegrityError:
        # Another request with the same Idempotency-Key committed first: its job is the answer.
        with database.reading() as s:
            job = jobs.repeated(s, request, idempotency_key, client_id)
    response.headers["Location"] = f"/v1/jobs/{job.id}"  # committed: the job is stored
    doorbell = getattr(http.app.state, "doorbell", None)  # ``dea serve``'s own workers: claim it now
    if doorbell is not None:
        doorbell.ring()
    return jobs.job_out(job)


@router.post(
    "/{job_id}/variants/{variant}",
    status_code=202,
    response_model=JobOut,
    responses=ERRORS | {409: documented("the job is not a hip_study")},
)
def solve_variant(
    job_id: str,
    variant: Annotated[int, PathParam(ge=0, le=100_000, description="the variant's index in the result's variants")],
    http: Request,
    response: Response,
    client_id: ClientDep,
    database: DatabaseDep,
    settings: SettingsDep,
) -> JobOut:
    """Queue one variant of a study as a hip_contact job of its own (202, as ``POST
    /v1/jobs``): its result has that member's frames, pictures and report, which the
    study's result keeps for its baseline, best and refined only. The same variant asked
    again is the same job (while it exists); the new job has the study's patient
    reference."""
    with database.reading() as s:
        study = jobs.get(s, job_id, client_id)
        if study.analysis != "hip_study":
            raise jobs.Conflict(f"job {job_id} is a {study.analysis}: variants are a hip_study's")
        request, patient_ref = unpack(study.request_gz), study.patient_ref
    document = study_variant(request, variant)
    key = f"dea-variant:{job_id}:{variant}"
    return _queued(http, response, database, settings, document, key, client_id, patient_ref)


@router.get("", response_model=JobList, responses=ERRORS)
def list_jobs(
    client_id: ClientDep,
    database: DatabaseDep,
    status: JobStatus | None = None,
    limit: Annotated[int, Query(ge=1, le=500)] = 50,
    cursor: Annotated[str | None, Query(min_length=4, max_length=200, pattern=r"^[A-Za-z0-9_=-]+$")] = None,
    patient_ref: Annotated[str | None, Query(pattern=PATIENT_REF)] = None,
) -> JobList:
    """This client's jobs, newest first, a page at a time (``next_cursor``)."""
    try:
        with database.reading() as s:
            rows, next_cursor = jobs.listing(s, status, limit, cursor, client_id, patient_ref)
    except ValueError as exc:
        raise InputError.at("cursor", str(exc)) from None
    return JobList(items=[jobs.job_out(j) for j in rows], next_cursor=next_cursor)


@router.get("/{job_id}", response_model=JobOut, responses=ERRORS)
def get_job(job_id: str, client_id: ClientDep, database: DatabaseDep) -> JobOut:
    """A job's status, progress, timestamps, attempts and error."""
    with database.reading() as s:
        return jobs.job_out(jobs.get(s, job_id, client_id))


@router.delete(
    "/{job_id}",
    responses=ERRORS
    | {
        200: {"model": JobOut, "description": "was queued or running: cancelled, then deleted"},
        204: {"description": "was finished: deleted"},
    },
)
def delete_job(job_id: str, client_id: ClientDep, database: DatabaseDep):
    """Delete a job, its request and its result; it is 404 afterwards. A queued or
    running job is cancelled first (its worker stops and writes nothing) and the
    answer is the job as it ended (200, ``cancelled``); a finished job is 204. To stop
    a job and keep it readable, use ``POST /v1/jobs/{id}/cancel``."""
    with database.writing() as s:
        ended = jobs.delete_job(s, job_id, client_id)
    if ended is None:
        return Response(status_code=204)
    return JSONResponse(ended.model_dump())


@router.post(
    "/{job_id}/cancel",
    response_model=JobOut,
    responses=ERRORS | {409: documented("the job has already succeeded or failed")},
)
def cancel_job(job_id: str, client_id: ClientDep, database: DatabaseDep) -> JobOut:
    """Stop a queued or running job and keep it, readable as ``cancelled`` (its worker
    stops at its next lease renewal and writes nothing). Cancelling a cancelled job
    returns it unchanged; a job that succeeded or failed is 409."""
    with database.writing() as s:
        return jobs.job_out(jobs.cancel(s, job_id, client_id))
