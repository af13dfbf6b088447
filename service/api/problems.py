"""Errors as RFC 9457 problem details (``application/problem+json``), in one place: the
responses, what the OpenAPI document says of them, and the exception of each status."""

from __future__ import annotations

from fastapi.responses import JSONResponse

from service.api.schemas import Problem

PROBLEM = "application/problem+json"


def problem(
    status: int, title: str, detail: str | None = None, errors: list[dict] | None = None, headers: dict | None = None
) -> JSONResponse:
    body = Problem(title=title, status=status, detail=detail, errors=errors or []).model_dump()
    return JSONResponse(body, status_code=status, media_type=PROBLEM, headers=headers)


def documented(description: str) -> dict:
    """An error response as the OpenAPI document declares it."""
    return {
        "model": Problem,
        "description": description,
        "content": {PROBLEM: {"schema": {"$ref": "#/components/schemas/Problem"}}},
    }
