"""``/healthz`` (the process), ``/readyz`` (the database, migrations and workers) and
``/metrics`` (Prometheus text, for a ``metrics``-scoped key)."""

from __future__ import annotations

import logging

from fastapi import APIRouter, Request, Response
from fastapi.responses import JSONResponse
from sqlalchemy import text

from service.api.dependencies import ClientDep, DatabaseDep, SettingsDep
from service.api.errors import ERRORS
from service.api.schemas import Health, Readiness
from service.core.metrics import live_workers, metrics_text
from service.core.migrate import current_revision

log = logging.getLogger("dea.api")

router = APIRouter(tags=["health"])


@router.get(
    "/metrics",
    response_class=Response,
    responses={
        200: {"content": {"text/plain": {}}, "description": "Prometheus text format"},
        401: ERRORS[401],
        403: ERRORS[403],
    },
)
def metrics(_client: ClientDep, database: DatabaseDep, settings: SettingsDep) -> Response:
    """Queue depth, jobs by status, job durations (histogram), live workers (Prometheus).
    Needs a key with the ``metrics`` scope (keyless mode: loopback, no key)."""
    with database.reading() as s:
        text_ = metrics_text(s, settings)
    return Response(text_, media_type="text/plain; version=0.0.4")


@router.get("/healthz", response_model=Health)
def healthz() -> Health:
    """The process is alive."""
    return Health(status="ok")


@router.get("/readyz", response_model=Readiness, responses={503: {"model": Readiness}})
def readyz(request: Request, database: DatabaseDep, settings: SettingsDep):
    """Ready: the database answers, its schema is at the migrations' head, and a worker
    is alive. ``auth`` says whether keys are needed (``keys``) or not (``keyless``)."""
    authenticator = request.app.state.authenticator
    database_up = migrated = False
    live = 0
    try:
        with database.read_factory() as s:  # a probe takes no write lock
            s.execute(text("SELECT 1"))
            database_up = True
            live = live_workers(s, settings)
        migrated = current_revision(database.read_engine) == request.app.state.migrations_head
        if authenticator.stale():
            authenticator.refresh()
    except Exception:
        log.warning("readiness check failed", exc_info=True)
    ready = database_up and migrated and live > 0
    body = Readiness(
        status="ready" if ready else "not_ready",
        database=database_up,
        migrations_at_head=migrated,
        live_workers=live,
        auth="keyless" if authenticator.keyless else "keys",
    )
    return JSONResponse(body.model_dump(), status_code=200 if ready else 503)
