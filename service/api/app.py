"""The FastAPI application: ``create_app(settings)`` builds it with its own engine.

The request meets, in order: the ASGI middlewares (``service.api.middleware``; the key is
checked in ``auth.Gate`` before the body is read), FastAPI's validation of the
contract's schemas, a route (``service.api.routes``, a module per resource) and, for
anything refused, a handler of ``service.api.errors``.
"""

from __future__ import annotations

from contextlib import asynccontextmanager

import anyio
from fastapi import FastAPI
from fastapi.routing import APIRoute
from fastapi_offline import FastAPIOffline

from dea_engine import __version__
from service.api.auth import Authenticator, Gate, RateLimiter
from service.api.dependencies import Database
from service.api.errors import install_error_handlers, send_refusal
from service.api.middleware import (
    BodyGuard,
    Cors,
    DocsPolicy,
    Downloads,
    Failsafe,
    HeavyGate,
    HeavyWork,
    PrivateResponses,
)
from service.api.routes import ROUTERS
from service.core.db import is_sqlite, make_engine, session_factory
from service.core.migrate import head_revision
from service.core.settings import Settings, get_settings

#: Paths whose work is heavy whatever their body (``HeavyWork``).
HEAVY_SUFFIXES = (
    "/v1/geometry/preview",
    "/result.png",
    "/result.glb",
    "/result.frames",
    "/result.vtp",
    "/result.pdf",
    "/result.head.png",
)


def create_app(settings: Settings | None = None) -> FastAPI:
    settings = settings or get_settings()
    database = _database(settings)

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
        "(analysis `hip_contact`, `hip_study` or `rbsm`), poll the job, fetch its result.",
        generate_unique_id_function=_operation_id,
    )
    app.state.settings = settings
    app.state.database = database
    app.state.engine = database.engine
    app.state.migrations_head = head_revision(settings)  # cannot change while the process runs
    app.state.authenticator = Authenticator(settings.auth_mode, database.read_factory)
    app.state.heavy_gate = HeavyGate(settings.heavy_requests)
    _add_middleware(app, settings)
    install_error_handlers(app)
    for router in ROUTERS:
        app.include_router(router)
    if settings.auth_mode == "keyless":
        _document_keyless(app)
    return app


def _database(settings: Settings) -> Database:
    engine = make_engine(settings.database_url, timeout_seconds=settings.database_timeout_seconds)
    read_engine = (
        make_engine(settings.database_url, write=False, timeout_seconds=settings.database_timeout_seconds)
        if is_sqlite(settings.database_url)
        else engine
    )
    return Database(engine, read_engine, session_factory(engine), session_factory(read_engine))


def _add_middleware(app: FastAPI, settings: Settings) -> None:
    """Added innermost first: a request meets them in the reverse order."""
    app.add_middleware(Failsafe)
    app.add_middleware(HeavyWork, gate=app.state.heavy_gate, suffixes=HEAVY_SUFFIXES)
    app.add_middleware(BodyGuard, limit=settings.max_body_bytes, timeout_seconds=settings.body_timeout_seconds)
    app.add_middleware(
        Downloads, per_key=settings.max_downloads_per_key, per_address=settings.max_downloads_per_address
    )
    app.add_middleware(
        Gate,
        authenticator=app.state.authenticator,
        per_key=RateLimiter(settings.rate_limit_per_minute),
        failures=RateLimiter(settings.auth_failures_per_minute, "too many requests without a valid key"),
        respond=send_refusal,
    )
    if settings.cors_origins:
        app.add_middleware(
            Cors,
            allow_origins=settings.cors_origins,
            allow_methods=["GET", "POST", "DELETE"],
            allow_headers=["Authorization", "Content-Type", "Idempotency-Key", "Patient-Ref"],
            expose_headers=["Location", "Retry-After"],
        )
    app.add_middleware(DocsPolicy)
    app.add_middleware(PrivateResponses)  # outermost: the 413s, refusals and CORS answers too


def _operation_id(route: APIRoute) -> str:
    return f"{route.tags[0]}-{route.name}" if route.tags else route.name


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
