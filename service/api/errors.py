"""Every error as ``application/problem+json`` (RFC 9457): the documented error
responses of the routes, and the handlers that turn exceptions into them. A 422 names
each bad field by its JSON path, as the engine and ``dea validate`` name it; no
traceback reaches a client (``middleware.Failsafe`` answers what gets past these)."""

from __future__ import annotations

import logging

from fastapi import FastAPI, Request
from fastapi.exceptions import RequestValidationError
from fastapi.responses import JSONResponse
from sqlalchemy.exc import DBAPIError
from starlette.exceptions import HTTPException as StarletteHTTPException
from starlette.routing import Match

from dea_engine import InputError
from dea_engine.errors import FieldProblem, NothingToDraw, json_path
from dea_engine.schemas import describe_error, field_path, name_members
from service.api import jobs
from service.api.auth import Forbidden, RateLimited, Unauthorized
from service.api.middleware import Busy, busy_response, send_response
from service.api.problems import documented, problem

log = logging.getLogger("dea.api")

#: Every route's documented errors (problem+json); ``BODY_ERRORS`` adds a body's own, for
#: the routes that take one.
ERRORS = {
    401: documented("an API key (or share link) is needed, or it is not valid"),
    403: documented("this API key's scope does not cover this path, or a share link reads another job"),
    404: documented("no such job (or not this client's)"),
    422: documented("bad input: each bad field named by its JSON path"),
    429: documented(
        "this key's rate limit, too many failed keys from this address, or too many answers being sent to this "
        "key or address (DEA_MAX_DOWNLOADS_PER_KEY, DEA_MAX_DOWNLOADS_PER_ADDRESS); see Retry-After"
    ),
    503: documented("the database did not answer, or the service is busy; see Retry-After"),
}
BODY_ERRORS = ERRORS | {
    400: documented("the body is not JSON"),
    408: documented("the request body did not come in within DEA_BODY_TIMEOUT_SECONDS"),
    413: documented("the request body is over DEA_MAX_BODY_BYTES"),
    415: documented("the body is not sent as application/json"),
}


def refusal(exc: Exception) -> JSONResponse:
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


async def send_refusal(_scope, _receive, send, exc: Exception) -> None:
    """``refusal`` for the ASGI middleware (``auth.Gate``), before any route runs."""
    await send_response(send, refusal(exc))


#: The methods a 405's ``Allow`` may name.
HTTP_METHODS = ("DELETE", "GET", "HEAD", "OPTIONS", "PATCH", "POST", "PUT")


def _methods_of_path(app: FastAPI, request: Request) -> list[str]:
    """Every method that some route serves at the request's path (for ``Allow``): each
    method tried against the routes as a request of its own (included routers do not
    report a match on the path alone)."""
    served = []
    for method in HTTP_METHODS:
        scope = {**request.scope, "method": method}
        if any(route.matches(scope)[0] == Match.FULL for route in app.router.routes):
            served.append(method)
    return served


async def _invalid(request: Request, exc: RequestValidationError) -> JSONResponse:
    """FastAPI's validation errors: 400 (not JSON, empty), 415 (not JSON's media type),
    or 422 with each field by its JSON path."""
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
            fields.append(FieldProblem("body", "a request is a JSON object"))
            continue
        where = field_path(loc[1:]) if loc and loc[0] == "body" else json_path(loc[1:] or loc)
        fields.append(describe_error(item, where))
    # a cohort's member is named by its id, as the engine names it (``name_members``)
    fields = [p.__dict__ for p in name_members(InputError(fields), getattr(exc, "body", None)).problems]
    return problem(422, "Invalid request", "; ".join(f"{f['field']}: {f['message']}" for f in fields), fields)


async def _bad_input(_request: Request, exc: InputError) -> JSONResponse:
    return problem(422, "Invalid request", str(exc), exc.as_dicts())


async def _not_found(_request: Request, exc: jobs.NotFound) -> JSONResponse:
    return problem(404, "Not found", str(exc))


async def _conflict(_request: Request, exc: jobs.Conflict) -> JSONResponse:
    return problem(409, "Conflict", str(exc))


async def _nothing_to_draw(_request: Request, exc: NothingToDraw) -> JSONResponse:
    return problem(409, "Conflict", str(exc))


async def _busy(_request: Request, _exc: Busy) -> JSONResponse:
    return busy_response()


async def _database_down(_request: Request, exc: DBAPIError) -> JSONResponse:
    return refusal(exc)


async def _http(request: Request, exc: StarletteHTTPException) -> JSONResponse:
    headers = getattr(exc, "headers", None)
    if exc.status_code == 405:  # Starlette's Allow names one route's methods, not the path's
        headers = {"Allow": ", ".join(_methods_of_path(request.app, request))}
    return problem(exc.status_code, str(exc.detail), headers=headers)


def install_error_handlers(app: FastAPI) -> None:
    """Register every handler on ``app``."""
    app.add_exception_handler(RequestValidationError, _invalid)
    app.add_exception_handler(InputError, _bad_input)
    app.add_exception_handler(jobs.NotFound, _not_found)
    app.add_exception_handler(jobs.Conflict, _conflict)
    app.add_exception_handler(NothingToDraw, _nothing_to_draw)
    app.add_exception_handler(Busy, _busy)
    app.add_exception_handler(DBAPIError, _database_down)
    app.add_exception_handler(StarletteHTTPException, _http)
