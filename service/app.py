"""The FastAPI application: ``create_app(settings)`` builds it with its own engine.

Routes are thin: they parse, call ``service.jobs``, and shape the response. Every error
is ``application/problem+json`` (RFC 9457): a 422 names each bad field by its JSON path,
413 is a body over ``DEA_MAX_BODY_BYTES``, and 404 is an unknown job. No traceback
reaches a client.
"""

import logging
import zlib
from collections.abc import Iterator
from contextlib import asynccontextmanager, contextmanager
from typing import Annotated

import anyio
from fastapi import Depends, FastAPI, Header, Query, Request, Response
from fastapi.exceptions import RequestValidationError
from fastapi.responses import JSONResponse, StreamingResponse
from fastapi.routing import APIRoute
from fastapi.security import HTTPAuthorizationCredentials, HTTPBearer
from fastapi_offline import FastAPIOffline
from sqlalchemy import text
from sqlalchemy.exc import DBAPIError, IntegrityError
from sqlalchemy.orm import Session
from starlette.exceptions import HTTPException as StarletteHTTPException
from starlette.routing import Match

from dea_engine import InputError, __version__
from dea_engine.errors import json_path
from dea_engine.hip.analysis import check_elements, preview
from dea_engine.hip.loads import describe_activities
from dea_engine.result_schemas import ContractResult
from dea_engine.schemas import describe_error, field_path

from . import jobs
from .auth import Authenticator, Forbidden, Gate, RateLimited, RateLimiter, Unauthorized
from .db import is_sqlite, make_engine, session_factory
from .metrics import live_workers, metrics_text
from .middleware import BodyGuard, Cors, Failsafe, HeavyWork, PrivateResponses, send_response
from .migrate import current_revision, head_revision
from .problems import documented, problem
from .schemas import (
    EXAMPLE_REQUEST,
    ContractRequest,
    Health,
    JobList,
    JobOut,
    JobStatus,
    Preview,
    PreviewRequest,
    Readiness,
)
from .settings import Settings, get_settings
from .store import unpack

log = logging.getLogger("dea.api")

#: Every route's documented errors (problem+json).
ERRORS = {
    400: documented("the body is not JSON"),
    401: documented("an API key is needed, or it is not valid"),
    403: documented("this API key's scope does not cover this path"),
    404: documented("no such job (or not this client's)"),
    408: documented("the request body did not come in within DEA_BODY_TIMEOUT_SECONDS"),
    413: documented("the request body is over DEA_MAX_BODY_BYTES"),
    415: documented("the body is not sent as application/json"),
    422: documented("bad input: each bad field named by its JSON path"),
    429: documented("this key's rate limit, or too many failed keys from this address; see Retry-After"),
    503: documented("the database did not answer, or the service is busy; see Retry-After"),
}
NOT_READY = documented("the job has not succeeded: not finished, failed or cancelled")
NOT_DRAWN = documented(
    "the job has not succeeded, is not a hip_contact result, or has more elements than DEA_MAX_PICTURE_ELEMENTS"
)
#: Paths whose work is heavy whatever their body (``HeavyWork``).
HEAVY_SUFFIXES = ("/v1/geometry/preview", "/result.png", "/result.glb")
#: Printable ASCII, no space: what an Idempotency-Key or a Patient-Ref may hold (no NUL,
#: nothing the database cannot store).
IDEMPOTENCY_KEY = r"^[!-~]{1,128}$"
#: A case label, as the contract's ``Name`` (1 to 200 characters).
CaseLabel = Annotated[str | None, Query(min_length=1, max_length=200, description="a case label (default: the peak)")]
PATIENT_REF = r"^[A-Za-z0-9._-]{1,64}$"


def _binary(media_type: str, description: str) -> dict:
    return {"content": {media_type: {"schema": {"type": "string", "format": "binary"}}}, "description": description}


def _operation_id(route: APIRoute) -> str:
    return f"{route.tags[0]}-{route.name}" if route.tags else route.name


def _refusal(exc: Exception) -> JSONResponse:
    """The problem+json answer to a refused caller or an unreachable database."""
    if isinstance(exc, Unauthorized):
        return problem(401, "Unauthorized", str(exc), headers={"WWW-Authenticate": "Bearer"})
    if isinstance(exc, Forbidden):
        return problem(403, "Forbidden", str(exc))
    if isinstance(exc, RateLimited):
        return problem(429, "Too many requests", str(exc), headers={"Retry-After": str(exc.retry_after)})
    # Locked past the busy timeout, or unreachable: the client should come back shortly.
    log.warning("database unavailable: %s", type(getattr(exc, "orig", None) or exc).__name__)
    return problem(
        503, "Database unavailable", "the database did not answer in time; retry shortly", headers={"Retry-After": "2"}
    )


async def _send_refusal(_scope, _receive, send, exc: Exception) -> None:
    await send_response(send, _refusal(exc))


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

    # /docs and /redoc from the package's own copies of Swagger UI and ReDoc (no CDN:
    # hospitals run this offline).
    app = FastAPIOffline(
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
    authenticator = Authenticator(settings.auth_mode, read_factory)
    app.state.authenticator = authenticator
    # Added innermost first: the request meets them in the reverse order (service.middleware).
    app.add_middleware(Failsafe)
    app.add_middleware(HeavyWork, slots=settings.heavy_requests, suffixes=HEAVY_SUFFIXES)
    app.add_middleware(BodyGuard, limit=settings.max_body_bytes, timeout_seconds=settings.body_timeout_seconds)
    app.add_middleware(
        Gate,
        authenticator=authenticator,
        per_key=RateLimiter(settings.rate_limit_per_minute),
        failures=RateLimiter(settings.auth_failures_per_minute, "too many requests without a valid key"),
        respond=_send_refusal,
    )
    if settings.cors_origins:
        app.add_middleware(
            Cors,
            allow_origins=settings.cors_origins,
            allow_methods=["GET", "POST", "DELETE"],
            allow_headers=["Authorization", "Content-Type", "Idempotency-Key", "Patient-Ref"],
            expose_headers=["Location", "Retry-After"],
        )
    app.add_middleware(PrivateResponses)  # outermost: the 413s, refusals and CORS answers too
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

    def client(
        request: Request, _credentials: Annotated[HTTPAuthorizationCredentials | None, Depends(bearer)]
    ) -> str | None:
        """The calling client's id (its API key's), as ``auth.Gate`` found it from the
        headers; None in keyless mode. (``bearer`` is here for the OpenAPI document.)"""
        return request.scope["dea.caller"].client_id

    ClientDep = Annotated[str | None, Depends(client)]

    @app.exception_handler(RequestValidationError)
    async def _invalid(request: Request, exc: RequestValidationError):
        fields = []
        for item in exc.errors():
            if item.get("type") == "json_invalid":
                return problem(400, "Bad request", f"the body is not JSON: {item.get('msg', '')}")
            loc = tuple(item["loc"])
            if loc == ("body",) and not item["type"].startswith("union_tag"):  # the body as a whole
                media = request.headers.get("content-type", "").split(";")[0].strip().lower()
                if media != "application/json":
                    detail = f"the body is {media or 'untyped'}; send it as Content-Type: application/json"
                    return problem(415, "Unsupported media type", detail)
                if item.get("type") == "missing":
                    return problem(400, "Bad request", "the body is empty: send a JSON object")
                fields.append({"field": "body", "message": "a request is a JSON object"})
                continue
            where = field_path(loc[1:]) if loc and loc[0] == "body" else json_path(loc[1:] or loc)
            fields.append(describe_error(item, where).__dict__)
        return problem(422, "Invalid request", "; ".join(f"{f['field']}: {f['message']}" for f in fields), fields)

    @app.exception_handler(InputError)
    async def _bad_input(_request: Request, exc: InputError):
        return problem(422, "Invalid request", str(exc), exc.as_dicts())

    @app.exception_handler(jobs.NotFound)
    async def _not_found(_request: Request, exc: jobs.NotFound):
        return problem(404, "Not found", str(exc))

    @app.exception_handler(jobs.Conflict)
    async def _conflict(_request: Request, exc: jobs.Conflict):
        return problem(409, "Conflict", str(exc))

    @app.exception_handler(DBAPIError)
    async def _database_down(_request: Request, exc: DBAPIError):
        return _refusal(exc)

    @app.exception_handler(StarletteHTTPException)
    async def _http(request: Request, exc: StarletteHTTPException):
        headers = getattr(exc, "headers", None)
        if exc.status_code == 405:  # Starlette's Allow names one route's methods, not the path's
            headers = {"Allow": ", ".join(_methods_of_path(app, request))}
        return problem(exc.status_code, str(exc.detail), headers=headers)

    @app.post(
        "/v1/jobs",
        status_code=202,
        tags=["jobs"],
        response_model=JobOut,
        responses=ERRORS | {409: documented("Idempotency-Key reused for another request")},
        openapi_extra={"requestBody": {"content": {"application/json": {"example": EXAMPLE_REQUEST}}}},
    )
    def submit(
        body: ContractRequest,
        response: Response,
        client_id: ClientDep,
        idempotency_key: Annotated[str | None, Header(alias="Idempotency-Key", pattern=IDEMPOTENCY_KEY)] = None,
        patient_ref: Annotated[str | None, Header(alias="Patient-Ref", pattern=PATIENT_REF)] = None,
    ) -> JobOut:
        """Queue a contract request. Bad input, or a request over the service's limits
        (elements, elements x frames), is refused here (422) and nothing is stored."""
        request = body.model_dump(mode="json", exclude_unset=True)
        frames = jobs.check(request, settings)
        try:
            with writing() as s:
                job = jobs.create(s, request, settings, idempotency_key, client_id, patient_ref, frames=frames)
                s.flush()
        except IntegrityError:
            # Another request with the same Idempotency-Key committed first: its job is the answer.
            with reading() as s:
                job = jobs.repeated(s, request, idempotency_key, client_id)
        response.headers["Location"] = f"/v1/jobs/{job.id}"  # committed: the job is stored
        return jobs.job_out(job)

    @app.get("/v1/jobs", tags=["jobs"], response_model=JobList, responses=ERRORS)
    def list_jobs(
        client_id: ClientDep,
        status: JobStatus | None = None,
        limit: Annotated[int, Query(ge=1, le=500)] = 50,
        cursor: Annotated[str | None, Query(min_length=4, max_length=200, pattern=r"^[A-Za-z0-9_=-]+$")] = None,
        patient_ref: Annotated[str | None, Query(pattern=PATIENT_REF)] = None,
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
        responses=ERRORS
        | {
            200: {"model": JobOut, "description": "was queued or running: cancelled, then deleted"},
            204: {"description": "was finished: deleted"},
        },
    )
    def delete_job(job_id: str, client_id: ClientDep):
        """Delete a job, its request and its result; it is 404 afterwards. A queued or
        running job is cancelled first (its worker stops and writes nothing) and the
        answer is the job as it ended (200, ``cancelled``); a finished job is 204. To stop
        a job and keep it readable, use ``POST /v1/jobs/{id}/cancel``."""
        with writing() as s:
            ended = jobs.delete_job(s, job_id, client_id)
        if ended is None:
            return Response(status_code=204)
        return JSONResponse(ended.model_dump())

    @app.post(
        "/v1/jobs/{job_id}/cancel",
        tags=["jobs"],
        response_model=JobOut,
        responses=ERRORS | {409: documented("the job has already succeeded or failed")},
    )
    def cancel_job(job_id: str, client_id: ClientDep) -> JobOut:
        """Stop a queued or running job and keep it, readable as ``cancelled`` (its worker
        stops at its next lease renewal and writes nothing). Cancelling a cancelled job
        returns it unchanged; a job that succeeded or failed is 409."""
        with writing() as s:
            return jobs.job_out(jobs.cancel(s, job_id, client_id))

    @app.get(
        "/v1/jobs/{job_id}/result",
        tags=["jobs"],
        responses=ERRORS
        | {
            200: {"model": ContractResult, "description": "the contract result"},
            409: NOT_READY,
        },
    )
    def get_result(job_id: str, request: Request, client_id: ClientDep) -> Response:
        """The contract result, gzip-encoded when the client accepts it."""
        with reading() as s:
            blob = jobs.result_blob(s, job_id, client_id)
        if accepts_gzip(request.headers.get("accept-encoding", "")):
            return Response(
                blob, media_type="application/json", headers={"Content-Encoding": "gzip", "Vary": "Accept-Encoding"}
            )
        # Decompressed as it is sent: a large result is never whole in memory here.
        return StreamingResponse(
            gunzip_chunks(blob), media_type="application/json", headers={"Vary": "Accept-Encoding"}
        )

    @app.get(
        "/v1/jobs/{job_id}/result.png",
        tags=["jobs"],
        response_class=Response,
        responses=ERRORS | {200: _binary("image/png", "pressure map"), 409: NOT_DRAWN},
    )
    def get_result_png(job_id: str, client_id: ClientDep, case: CaseLabel = None) -> Response:
        """A hip case's pressure map (the peak case unless ``case`` names one)."""
        from dea_engine.hip.pictures import pressure_map_png

        result = _drawable_result(job_id, client_id)
        return Response(pressure_map_png(result, case), media_type="image/png")

    @app.get(
        "/v1/jobs/{job_id}/result.glb",
        tags=["jobs"],
        response_class=Response,
        responses=ERRORS | {200: _binary("model/gltf-binary", "3D model"), 409: NOT_DRAWN},
    )
    def get_result_glb(job_id: str, client_id: ClientDep, case: CaseLabel = None) -> Response:
        """The acetabulum with a case's pressure as vertex colours (binary glTF)."""
        from dea_engine.hip.pictures import pressure_glb

        return Response(pressure_glb(_drawable_result(job_id, client_id), case), media_type="model/gltf-binary")

    @app.get("/v1/activities", tags=["activities"], responses=ERRORS)
    def list_activities(_client: ClientDep) -> list[dict]:
        """The activity presets, which of their numbers are measured and which assumed."""
        return describe_activities()

    @app.post("/v1/geometry/preview", tags=["geometry"], response_model=Preview, responses=ERRORS)
    def preview_geometry(body: PreviewRequest, _client: ClientDep) -> Preview:
        """Build the articular surface without solving (for a front-end while a clinician
        digitises). Refused (422) above DEA_MAX_ELEMENTS, estimated before meshing."""
        check_elements(body.geometry, body.mesh.element_area_mm2, settings.max_elements)
        return Preview(**preview(body.geometry, body.mesh.element_area_mm2))

    @app.get(
        "/metrics",
        tags=["health"],
        response_class=Response,
        responses={
            200: {"content": {"text/plain": {}}, "description": "Prometheus text format"},
            401: ERRORS[401],
            403: ERRORS[403],
        },
    )
    def metrics(_client: ClientDep) -> Response:
        """Queue depth, jobs by status, job durations (histogram), live workers (Prometheus).
        Needs a key with the ``metrics`` scope (keyless mode: loopback, no key)."""
        with reading() as s:
            text_ = metrics_text(s, settings)
        return Response(text_, media_type="text/plain; version=0.0.4")

    @app.get("/healthz", tags=["health"], response_model=Health)
    def healthz() -> Health:
        """The process is alive."""
        return Health(status="ok")

    @app.get("/readyz", tags=["health"], response_model=Readiness, responses={503: {"model": Readiness}})
    def readyz():
        """Ready: the database answers, its schema is at the migrations' head, and a worker
        is alive. ``auth`` says whether keys are needed (``keys``) or not (``keyless``)."""
        database = migrated = False
        live = 0
        try:
            with read_factory() as s:  # a probe takes no write lock
                s.execute(text("SELECT 1"))
                database = True
                live = live_workers(s, settings)
            migrated = current_revision(read_engine) == head
            if authenticator.stale():
                authenticator.refresh()
        except Exception:
            log.warning("readiness check failed", exc_info=True)
        ready = database and migrated and live > 0
        body = Readiness(
            status="ready" if ready else "not_ready",
            database=database,
            migrations_at_head=migrated,
            live_workers=live,
            auth="keyless" if authenticator.keyless else "keys",
        )
        return JSONResponse(body.model_dump(), status_code=200 if ready else 503)

    def _drawable_result(job_id: str, client_id: str | None) -> dict:
        """The stored hip result, if it is small enough to draw here, read in a transaction
        of its own (drawing it takes none)."""
        with reading() as s:
            blob = jobs.result_blob(s, job_id, client_id)
        result = unpack(blob)
        if result.get("analysis") != "hip_contact":
            raise jobs.Conflict("pictures are drawn for hip_contact results only")
        elements = len(result["mesh"]["faces"])
        if elements > settings.max_picture_elements:
            raise jobs.Conflict(
                f"this result has {elements} elements; the service draws at most {settings.max_picture_elements} "
                "(DEA_MAX_PICTURE_ELEMENTS): fetch the result and draw it with `dea solve --png`"
            )
        return result

    if settings.auth_mode == "keyless":
        _document_keyless(app)
    return app


def accepts_gzip(accept_encoding: str) -> bool:
    """Whether an Accept-Encoding header accepts gzip (``gzip;q=0`` refuses it; RFC 9110)."""
    for part in accept_encoding.lower().split(","):
        name, _, params = part.strip().partition(";")
        if name.strip() in ("gzip", "*"):
            q = params.strip().removeprefix("q=") if params.strip().startswith("q=") else "1"
            try:
                return float(q) > 0
            except ValueError:
                return False
    return False


def gunzip_chunks(blob: bytes, chunk: int = 256 * 1024) -> Iterator[bytes]:
    """The decompressed bytes of a gzip blob, a piece at a time."""
    inflater = zlib.decompressobj(wbits=31)
    for start in range(0, len(blob), chunk):
        piece = inflater.decompress(blob[start : start + chunk])
        if piece:
            yield piece
    tail = inflater.flush()
    if tail:
        yield tail


def _document_keyless(app: FastAPI) -> None:
    """In keyless mode the served document declares no security scheme: none is enforced."""

    def openapi() -> dict:
        if app.openapi_schema is None:
            document = FastAPI.openapi(app)
            document.get("components", {}).pop("securitySchemes", None)
            for operations in document.get("paths", {}).values():
                for operation in operations.values():
                    operation.pop("security", None)
            app.openapi_schema = document
        return app.openapi_schema

    app.openapi = openapi  # type: ignore[method-assign]
