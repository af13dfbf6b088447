"""The FastAPI application: ``create_app(settings)`` builds it with its own engine.

Routes are thin: they parse, call ``service.jobs``, and shape the response. Every error
is ``application/problem+json`` (RFC 9457): a 422 names each bad field by its JSON path,
413 is a body over ``DEA_MAX_BODY_BYTES``, and 404 is an unknown job. No traceback
reaches a client.
"""

import gzip
import logging
from collections.abc import Iterator
from contextlib import asynccontextmanager, contextmanager
from typing import Annotated

import anyio
from fastapi import Depends, FastAPI, Header, Query, Request, Response
from fastapi.exceptions import RequestValidationError
from fastapi.middleware.cors import CORSMiddleware
from fastapi.responses import JSONResponse
from fastapi.routing import APIRoute
from fastapi.security import HTTPAuthorizationCredentials, HTTPBearer
from sqlalchemy import text
from sqlalchemy.exc import DBAPIError
from sqlalchemy.orm import Session
from starlette.exceptions import HTTPException as StarletteHTTPException
from starlette.routing import Match

from dea_engine import InputError, __version__
from dea_engine.errors import json_path
from dea_engine.hip.analysis import articulation_for
from dea_engine.hip.geometry import REGIONS
from dea_engine.hip.loads import describe_activities
from dea_engine.schemas import HipRequest, describe_error, field_path

from . import jobs
from .auth import Authenticator, RateLimited, RateLimiter, Unauthorized
from .db import is_sqlite, make_engine, session_factory
from .metrics import live_workers, metrics_text
from .migrate import current_revision, head_revision
from .schemas import (
    EXAMPLE_REQUEST,
    ContractRequest,
    Health,
    JobList,
    JobOut,
    JobStatus,
    Preview,
    PreviewRequest,
    Problem,
    Readiness,
)
from .settings import Settings, get_settings
from .store import unpack

log = logging.getLogger("dea.api")
PROBLEM = "application/problem+json"


def _problem_response(description: str) -> dict:
    return {
        "model": Problem,
        "description": description,
        "content": {PROBLEM: {"schema": {"$ref": "#/components/schemas/Problem"}}},
    }


#: Every route's documented errors (problem+json).
ERRORS = {
    400: _problem_response("the body is not JSON"),
    401: _problem_response("an API key is needed (once keys are configured), or it is not valid"),
    404: _problem_response("no such job (or not this client's)"),
    413: _problem_response("the request body is over DEA_MAX_BODY_BYTES"),
    422: _problem_response("bad input: each bad field named by its JSON path"),
    429: _problem_response("this key's rate limit; see Retry-After"),
    503: _problem_response("the database did not answer; see Retry-After"),
}
NOT_READY = _problem_response("the job has not succeeded: not finished, failed or cancelled")


def problem(
    status: int, title: str, detail: str | None = None, errors: list[dict] | None = None, headers: dict | None = None
) -> JSONResponse:
    body = Problem(title=title, status=status, detail=detail, errors=errors or []).model_dump()
    return JSONResponse(body, status_code=status, media_type=PROBLEM, headers=headers)


def _operation_id(route: APIRoute) -> str:
    return f"{route.tags[0]}-{route.name}" if route.tags else route.name


class BodyLimit:
    """Refuse request bodies over ``limit`` bytes with 413, by Content-Length or as they stream."""

    def __init__(self, app, limit: int):
        self.app, self.limit = app, limit

    async def __call__(self, scope, receive, send):
        if scope["type"] != "http":
            return await self.app(scope, receive, send)
        declared = dict(scope.get("headers") or []).get(b"content-length")
        if declared is not None and declared.isdigit() and int(declared) > self.limit:
            return await self._refuse(send)
        seen = 0

        async def counting_receive():
            nonlocal seen
            message = await receive()
            if message["type"] == "http.request":
                seen += len(message.get("body", b""))
                if seen > self.limit:
                    raise _TooLarge
            return message

        try:
            await self.app(scope, counting_receive, send)
        except _TooLarge:
            await self._refuse(send)

    async def _refuse(self, send):
        response = problem(413, "Request body too large", f"the limit is {self.limit} bytes (DEA_MAX_BODY_BYTES)")
        await send({"type": "http.response.start", "status": 413, "headers": response.raw_headers})
        await send({"type": "http.response.body", "body": response.body})


class _TooLarge(Exception):
    pass


class PrivateResponses:
    """Every response carries patient planning data or could: no cache may keep it
    (``Cache-Control: no-store``), and no browser may guess its type
    (``X-Content-Type-Options: nosniff``)."""

    HEADERS = ((b"cache-control", b"no-store"), (b"x-content-type-options", b"nosniff"))

    def __init__(self, app):
        self.app = app

    async def __call__(self, scope, receive, send):
        if scope["type"] != "http":
            return await self.app(scope, receive, send)

        async def send_private(message):
            if message["type"] == "http.response.start":
                names = {name.lower() for name, _ in message.get("headers", [])}
                extra = [(n, v) for n, v in self.HEADERS if n not in names]
                message = {**message, "headers": [*message.get("headers", []), *extra]}
            await send(message)

        await self.app(scope, receive, send_private)


def _methods_of_path(app: FastAPI, request: Request) -> list[str]:
    """Every method that some route serves at the request's path (for ``Allow``)."""
    methods: set[str] = set()
    for route in app.router.routes:
        match, _ = route.matches(request.scope)
        if match != Match.NONE:
            methods |= getattr(route, "methods", None) or set()
    return sorted(methods)


def create_app(settings: Settings | None = None) -> FastAPI:
    settings = settings or get_settings()
    engine = make_engine(settings.database_url, timeout_seconds=settings.database_timeout_seconds)
    factory = session_factory(engine)
    read_engine = (
        make_engine(settings.database_url, write=False, timeout_seconds=settings.database_timeout_seconds)
        if is_sqlite(settings.database_url)
        else engine
    )
    read_factory = session_factory(read_engine)

    @asynccontextmanager
    async def lifespan(_app: FastAPI):
        # Starlette runs each sync handler in anyio's thread pool, 40 threads by default.
        # More threads than cores only contend for the interpreter lock (and each grows a
        # malloc arena). Under 20 submitters and 4 readers (benchmarks/load_test.py,
        # SQLite) 4, 8 and 16 threads gave 34.6, 40.0 and 31.1 jobs/s.
        anyio.to_thread.current_default_thread_limiter().total_tokens = settings.api_threads
        yield

    app = FastAPI(
        lifespan=lifespan,
        title="DEA contact pressure service",
        version=__version__,
        description="Joint contact pressure by Discrete Element Analysis. Submit a request of the contract "
        "(analysis `hip_contact` or `rbsm`), poll the job, fetch its result.",
        generate_unique_id_function=_operation_id,
    )
    app.state.engine = engine
    head = head_revision(settings)  # the migrations' head cannot change while the process runs
    app.state.settings = settings
    app.add_middleware(BodyLimit, limit=settings.max_body_bytes)
    app.add_middleware(PrivateResponses)  # outermost: the 413s and CORS answers too
    if settings.cors_origins:
        app.add_middleware(
            CORSMiddleware,
            allow_origins=settings.cors_origins,
            allow_methods=["GET", "POST", "DELETE"],
            allow_headers=["Authorization", "Content-Type", "Idempotency-Key", "Patient-Ref"],
            expose_headers=["Location", "Retry-After"],
        )
    limiter = RateLimiter(settings.rate_limit_per_minute)
    authenticator = Authenticator()
    bearer = HTTPBearer(auto_error=False, description="an API key from `dea keys create`")

    # Each handler opens its own transaction, in a `with` block, and leaves it before it
    # returns. Not a `yield` dependency, for two reasons found under load:
    # * FastAPI closes a request-scoped dependency after the response has gone out, so a
    #   202 could be sent for a job whose commit then failed;
    # * between the handler's return and the dependency's exit, FastAPI validates the
    #   response in a thread of the pool. With every thread waiting for the write lock, the
    #   handler that held it could not get one: a deadlock until the lock timed out.
    @contextmanager
    def writing() -> Iterator[Session]:
        """A transaction that commits when the block ends (a failed commit raises: 503)."""
        with factory() as s, s.begin():
            yield s

    @contextmanager
    def reading() -> Iterator[Session]:
        """A read-only transaction (deferred BEGIN on SQLite: no write lock)."""
        with read_factory() as s, s.begin():
            yield s

    def client(credentials: Annotated[HTTPAuthorizationCredentials | None, Depends(bearer)]) -> str | None:
        """The calling client's id (its API key), rate-limited; None when no key is configured."""
        authorization = f"Bearer {credentials.credentials}" if credentials else None
        with read_factory() as s:
            client_id = authenticator.client_id(s, authorization)
        if client_id is not None:  # the limit is per key; keyless mode serves loopback only
            limiter.check(client_id)
        return client_id

    ClientDep = Annotated[str | None, Depends(client)]

    @app.exception_handler(RequestValidationError)
    async def _invalid(_request: Request, exc: RequestValidationError):
        fields = []
        for item in exc.errors():
            loc = tuple(item["loc"])
            where = field_path(loc[1:]) if loc and loc[0] == "body" else json_path(loc[1:] or loc)
            fields.append(describe_error(item, where).__dict__)
        return problem(422, "Invalid request", "; ".join(f"{f['field']}: {f['message']}" for f in fields), fields)

    @app.exception_handler(InputError)
    async def _bad_input(_request: Request, exc: InputError):
        return problem(422, "Invalid request", str(exc), exc.as_dicts())

    @app.exception_handler(Unauthorized)
    async def _unauthorized(_request: Request, exc: Unauthorized):
        return problem(401, "Unauthorized", str(exc), headers={"WWW-Authenticate": "Bearer"})

    @app.exception_handler(RateLimited)
    async def _rate_limited(_request: Request, exc: RateLimited):
        return problem(429, "Too many requests", str(exc), headers={"Retry-After": str(exc.retry_after)})

    @app.exception_handler(jobs.NotFound)
    async def _not_found(_request: Request, exc: jobs.NotFound):
        return problem(404, "Not found", str(exc))

    @app.exception_handler(jobs.Conflict)
    async def _conflict(_request: Request, exc: jobs.Conflict):
        return problem(409, "Conflict", str(exc))

    @app.exception_handler(DBAPIError)
    async def _database_down(_request: Request, exc: DBAPIError):
        # Locked past the busy timeout, or unreachable: the client should come back shortly.
        log.warning("database unavailable: %s", type(exc.orig).__name__ if exc.orig else exc)
        return problem(
            503,
            "Database unavailable",
            "the database did not answer in time; retry shortly",
            headers={"Retry-After": "2"},
        )

    @app.exception_handler(StarletteHTTPException)
    async def _http(request: Request, exc: StarletteHTTPException):
        headers = getattr(exc, "headers", None)
        if exc.status_code == 405:  # Starlette's Allow names one route's methods, not the path's
            headers = {"Allow": ", ".join(_methods_of_path(app, request))}
        return problem(exc.status_code, str(exc.detail), headers=headers)

    @app.exception_handler(Exception)
    async def _unexpected(_request: Request, exc: Exception):
        log.exception("unhandled error")
        return problem(500, "Internal error", "the service failed; the error is in its log")

    @app.post(
        "/v1/jobs",
        status_code=202,
        tags=["jobs"],
        response_model=JobOut,
        responses=ERRORS
        | {
            409: _problem_response("Idempotency-Key reused for another request"),
            413: _problem_response("body over the limit"),
        },
        openapi_extra={"requestBody": {"content": {"application/json": {"example": EXAMPLE_REQUEST}}}},
    )
    def submit(
        body: ContractRequest,
        response: Response,
        client_id: ClientDep,
        idempotency_key: Annotated[str | None, Header(max_length=200)] = None,
        patient_ref: Annotated[
            str | None, Header(alias="Patient-Ref", max_length=64, pattern=r"^[A-Za-z0-9._-]+$")
        ] = None,
    ) -> JobOut:
        """Queue a contract request. Bad input is refused here (422) and nothing is stored."""
        request = body.model_dump(mode="json", exclude_unset=True)
        with writing() as s:
            job = jobs.create(s, request, settings, idempotency_key, client_id, patient_ref)
            s.flush()
        response.headers["Location"] = f"/v1/jobs/{job.id}"  # committed: the job is stored
        return jobs.job_out(job)

    @app.get("/v1/jobs", tags=["jobs"], response_model=JobList, responses=ERRORS)
    def list_jobs(
        client_id: ClientDep,
        status: JobStatus | None = None,
        limit: Annotated[int, Query(ge=1, le=500)] = 50,
        cursor: Annotated[str | None, Query(min_length=4, max_length=200, pattern=r"^[A-Za-z0-9_=-]+$")] = None,
        patient_ref: Annotated[str | None, Query(max_length=64)] = None,
    ) -> JobList:
        """This client's jobs, newest first, a page at a time (``next_cursor``)."""
        try:
            with reading() as s:
                rows, next_cursor = jobs.listing(s, status, limit, cursor, client_id, patient_ref)
        except ValueError as exc:
            raise InputError.at("cursor", str(exc)) from None
        return JobList(items=[jobs.job_out(j) for j in rows], next_cursor=next_cursor)

    @app.get("/v1/jobs/{job_id}", tags=["jobs"], response_model=JobOut, responses=ERRORS)
    def get_job(job_id: str, client_id: ClientDep) -> JobOut:
        """A job's status, progress, timestamps, attempts and error."""
        with reading() as s:
            return jobs.job_out(jobs.get(s, job_id, client_id))

    @app.delete(
        "/v1/jobs/{job_id}",
        tags=["jobs"],
        responses=ERRORS | {200: {"model": JobOut, "description": "cancelled"}, 204: {"description": "deleted"}},
    )
    def delete_job(job_id: str, client_id: ClientDep):
        """Cancel a queued or running job (200, the job), or delete a finished one (204)."""
        with writing() as s:
            job = jobs.cancel_or_delete(s, job_id, client_id)
        if job is None:
            return Response(status_code=204)
        return JSONResponse(jobs.job_out(job).model_dump())

    @app.get(
        "/v1/jobs/{job_id}/result",
        tags=["jobs"],
        responses=ERRORS
        | {
            200: {"content": {"application/json": {}}, "description": "the contract result"},
            409: NOT_READY,
        },
    )
    def get_result(job_id: str, request: Request, client_id: ClientDep) -> Response:
        """The contract result, gzip-encoded when the client accepts it."""
        with reading() as s:
            blob = jobs.result_blob(s, job_id, client_id)
        if "gzip" in request.headers.get("accept-encoding", ""):
            return Response(blob, media_type="application/json", headers={"Content-Encoding": "gzip"})
        return Response(gzip.decompress(blob), media_type="application/json")

    @app.get(
        "/v1/jobs/{job_id}/result.png",
        tags=["jobs"],
        responses=ERRORS
        | {
            200: {"content": {"image/png": {}}, "description": "pressure map"},
            409: NOT_READY,
        },
    )
    def get_result_png(job_id: str, client_id: ClientDep, case: str | None = None) -> Response:
        """A hip case's pressure map (the peak case unless ``case`` names one)."""
        from dea_engine.hip.pictures import pressure_map_png

        result = _hip_result(job_id, client_id)
        return Response(pressure_map_png(result, case), media_type="image/png")

    @app.get(
        "/v1/jobs/{job_id}/result.glb",
        tags=["jobs"],
        responses=ERRORS
        | {
            200: {"content": {"model/gltf-binary": {}}, "description": "3D model"},
            409: NOT_READY,
        },
    )
    def get_result_glb(job_id: str, client_id: ClientDep, case: str | None = None) -> Response:
        """The acetabulum with a case's pressure as vertex colours (binary glTF)."""
        from dea_engine.hip.pictures import pressure_glb

        return Response(pressure_glb(_hip_result(job_id, client_id), case), media_type="model/gltf-binary")

    @app.get("/v1/activities", tags=["activities"], responses=ERRORS)
    def list_activities(_client: ClientDep) -> list[dict]:
        """The activity presets, which of their numbers are measured and which assumed."""
        return describe_activities()

    @app.post("/v1/geometry/preview", tags=["geometry"], response_model=Preview, responses=ERRORS)
    def preview_geometry(body: PreviewRequest, _client: ClientDep) -> Preview:
        """Build the articular surface without solving (for a front-end while a clinician digitises)."""
        request = HipRequest.model_construct(geometry=body.geometry, mesh=body.mesh)
        a = articulation_for(request)
        areas = dict(zip(REGIONS, [float(a.areas_mm2[a.regions == k].sum()) for k in range(len(REGIONS))], strict=True))
        return Preview(
            side=a.side,
            head_center_mm=a.head_center_mm.tolist(),
            head_radius_mm=a.radius_mm,
            fit_rms_mm=a.fit_rms_mm,
            ce_angle_deg=a.ce_angle_deg,
            articular_area_mm2=a.articular_area_mm2,
            elements=len(a.areas_mm2),
            region_areas_mm2=areas,
            warnings=list(a.warnings),
        )

    @app.get(
        "/metrics",
        tags=["health"],
        response_class=Response,
        responses={200: {"content": {"text/plain": {}}, "description": "Prometheus text format"}},
    )
    def metrics() -> Response:
        """Queue depth, jobs by status, job durations (histogram), live workers (Prometheus)."""
        with reading() as s:
            text_ = metrics_text(s, settings)
        return Response(text_, media_type="text/plain; version=0.0.4")

    @app.get("/healthz", tags=["health"], response_model=Health)
    def healthz() -> Health:
        """The process is alive."""
        return Health(status="ok")

    @app.get("/readyz", tags=["health"], response_model=Readiness, responses={503: {"model": Readiness}})
    def readyz():
        """Ready: the database answers, its schema is at the migrations' head, and a worker is alive."""
        database = migrated = False
        live = 0
        try:
            with read_factory() as s:  # a probe takes no write lock
                s.execute(text("SELECT 1"))
                database = True
                live = live_workers(s, settings)
            migrated = current_revision(read_engine) == head
        except Exception:
            log.warning("readiness check failed", exc_info=True)
        ready = database and migrated and live > 0
        body = Readiness(
            status="ready" if ready else "not_ready", database=database, migrations_at_head=migrated, live_workers=live
        )
        return JSONResponse(body.model_dump(), status_code=200 if ready else 503)

    def _hip_result(job_id: str, client_id: str | None) -> dict:
        """The stored hip result, read in a transaction of its own (drawing it takes none)."""
        with reading() as s:
            blob = jobs.result_blob(s, job_id, client_id)
        result = unpack(blob)
        if result.get("analysis") != "hip_contact":
            raise jobs.Conflict("pictures are drawn for hip_contact results only")
        return result

    return app
