"""ASGI middleware, outermost first as ``create_app`` stacks them:

``PrivateResponses`` (no-store, nosniff on every answer) -> ``DocsPolicy`` (a CSP on the
API's own pages) -> ``Cors`` -> ``auth.Gate`` (the key, from the headers) -> ``Downloads`` (results being sent,
per key and address) -> ``BodyGuard`` (the body whole, within its size and time) ->
``HeavyWork`` (meshing, drawing, large bodies: a few at a time) -> ``Failsafe`` (an
unexpected error is a 500 problem, never a reset connection) -> the routes.

Each refusal is a problem+json answer (``service.api.problems``) sent before the costly part
it guards has begun.
"""

from __future__ import annotations

import base64
import collections
import hashlib
import logging
import re
from collections.abc import Iterator
from contextlib import contextmanager

import anyio
import anyio.from_thread
from starlette.middleware.cors import CORSMiddleware

from service.api.problems import problem
from service.api.streaming import ResponseCut

log = logging.getLogger("dea.api")

#: A body over this many bytes is parsed as heavy work (a CT mesh, a long cycle).
LARGE_BODY_BYTES = 1024 * 1024
#: How long a heavy request waits for its turn before it is told to come back (503).
HEAVY_WAIT_SECONDS = 20.0


async def send_response(send, response) -> None:
    await send({"type": "http.response.start", "status": response.status_code, "headers": response.raw_headers})
    await send({"type": "http.response.body", "body": response.body})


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


class DocsPolicy:
    """The API's own pages (``/docs``, ``/redoc``) share the viewer's origin, so they get
    a Content-Security-Policy too: scripts from this origin and the page's own inline
    script by its SHA-256 (Swagger UI's start-up), no framing (``frame-ancestors 'none'``),
    nothing from elsewhere. Styles may be inline: both renderers set them at run time."""

    PATHS = ("/docs", "/docs/oauth2-redirect", "/redoc")

    def __init__(self, app):
        self.app = app

    async def __call__(self, scope, receive, send):
        if scope["type"] != "http" or scope["path"] not in self.PATHS:
            return await self.app(scope, receive, send)
        start: dict = {}
        body = bytearray()

        async def buffer(message):  # a small HTML page: hashed whole, then sent
            nonlocal start
            if message["type"] == "http.response.start":
                start = message
                return
            body.extend(message.get("body", b""))
            if message.get("more_body"):
                return
            headers = [(n, v) for n, v in start.get("headers", []) if n.lower() != b"content-security-policy"]
            headers.append((b"content-security-policy", docs_policy(bytes(body)).encode()))
            await send({**start, "headers": headers})
            await send({"type": "http.response.body", "body": bytes(body)})

        await self.app(scope, receive, buffer)


def docs_policy(html: bytes) -> str:
    """The CSP of a documentation page: its inline scripts allowed by hash only."""
    scripts = re.findall(rb"<script>(.*?)</script>", html, flags=re.DOTALL)
    hashes = " ".join(f"'sha256-{base64.b64encode(hashlib.sha256(s).digest()).decode()}'" for s in scripts)
    return (
        f"default-src 'none'; script-src 'self' {hashes}".rstrip()
        + "; style-src 'self' 'unsafe-inline'; img-src 'self' data:; font-src 'self' data:; connect-src 'self'; "
        "worker-src blob:; base-uri 'none'; form-action 'none'; frame-ancestors 'none'"
    )


class Cors(CORSMiddleware):
    """Starlette's CORS, with a refused preflight answered as a problem (400, naming what
    was refused) like every other error."""

    def preflight_response(self, request_headers):
        response = super().preflight_response(request_headers)
        if response.status_code != 400:
            return response
        headers = {k: v for k, v in response.headers.items() if k.lower() not in ("content-length", "content-type")}
        return problem(400, "CORS preflight refused", response.body.decode(), headers=headers)


class BodyGuard:
    """Reads a request's body whole before the route sees it: over ``limit`` bytes (by
    Content-Length or as it streams, chunked too) it is 413; not all in within
    ``timeout_seconds`` it is 408. The route then reads it from memory. Marks a body over
    ``LARGE_BODY_BYTES`` in ``scope["dea.large_body"]`` for ``HeavyWork``."""

    def __init__(self, app, limit: int, timeout_seconds: float):
        self.app, self.limit, self.timeout = app, limit, timeout_seconds

    async def __call__(self, scope, receive, send):
        if scope["type"] != "http" or scope["method"] in ("GET", "HEAD", "OPTIONS", "DELETE"):
            return await self.app(scope, receive, send)
        declared = dict(scope.get("headers") or []).get(b"content-length")
        if declared is not None and declared.isdigit() and int(declared) > self.limit:
            return await send_response(send, self._too_large())
        chunks: list[bytes] = []
        size = 0
        with anyio.move_on_after(self.timeout) as waited:
            while True:
                message = await receive()
                if message["type"] == "http.disconnect":
                    return  # the client left: nobody to answer
                chunk = message.get("body", b"")
                size += len(chunk)
                if size > self.limit:
                    return await send_response(send, self._too_large())
                chunks.append(chunk)
                if not message.get("more_body", False):
                    break
        if waited.cancelled_caught:
            detail = f"the request body did not come in within {self.timeout:g} s (DEA_BODY_TIMEOUT_SECONDS)"
            return await send_response(send, problem(408, "Request timeout", detail, headers={"Connection": "close"}))
        body = b"".join(chunks)
        replayed = False

        async def replay():
            nonlocal replayed
            if not replayed:
                replayed = True
                return {"type": "http.request", "body": body, "more_body": False}
            return await receive()  # after the body: a disconnect, when it comes

        scope["dea.large_body"] = size > LARGE_BODY_BYTES
        await self.app(scope, replay, send)

    def _too_large(self):
        return problem(413, "Request body too large", f"the limit is {self.limit} bytes (DEA_MAX_BODY_BYTES)")


class HeavyGate:
    """The API process's heavy-work slots: ``HeavyWork`` takes one for a request on its
    paths or with a large body, and a route whose work is heavy only for some bodies (a
    submission that meshes a large request) takes one from its thread (``held``). A
    request waits on the event loop, holding no thread, up to ``HEAVY_WAIT_SECONDS``;
    then ``Busy`` (503 with Retry-After). This is what bounds the API process's memory
    and keeps one client's meshing from starving everyone's requests of the interpreter."""

    def __init__(self, slots: int):
        self.slots = anyio.Semaphore(slots)

    async def acquire(self) -> bool:
        with anyio.move_on_after(HEAVY_WAIT_SECONDS):  # the wait for a slot only, not the work
            await self.slots.acquire()
            return True
        return False

    def release(self) -> None:
        self.slots.release()

    @contextmanager
    def held(self, scope) -> Iterator[None]:
        """A slot for the work of this block, from a route's worker thread; nothing if
        the request already holds one (``HeavyWork`` took it for its large body)."""
        if scope.get("dea.heavy_held"):
            yield
            return
        if not anyio.from_thread.run(self.acquire):
            raise Busy()
        try:
            yield
        finally:
            anyio.from_thread.run_sync(self.release)


class Busy(Exception):
    """No heavy-work slot came free in time (503 with Retry-After)."""

    detail = "the service is busy with other large requests; retry shortly (DEA_HEAVY_REQUESTS)"


def busy_response():
    return problem(503, "Busy", Busy.detail, headers={"Retry-After": "2"})


class HeavyWork:
    """Requests on ``paths`` (meshing a preview, drawing a picture) and those with a large
    body (parsing it) each hold one of the ``gate``'s slots while the route works, and
    give it back as the answer starts: sending it (a stream, ``service.api.streaming``) is
    not heavy, and a client that reads slowly must not hold a slot."""

    def __init__(self, app, gate: HeavyGate, suffixes: tuple[str, ...]):
        self.app = app
        self.gate = gate
        self.suffixes = suffixes

    async def __call__(self, scope, receive, send):
        heavy = scope["type"] == "http" and (scope.get("dea.large_body") or scope["path"].endswith(self.suffixes))
        if not heavy:
            return await self.app(scope, receive, send)
        if not await self.gate.acquire():
            return await send_response(send, busy_response())
        held = True
        scope["dea.heavy_held"] = True

        def give_back() -> None:
            nonlocal held
            if held:
                held = False
                scope["dea.heavy_held"] = False
                self.gate.release()

        async def send_and_give_back(message):
            if message["type"] == "http.response.start":
                give_back()
            await send(message)

        try:
            return await self.app(scope, receive, send_and_give_back)
        finally:
            give_back()


class Downloads:
    """At most ``per_key`` answers under ``/v1/jobs/{id}/result`` (the result, its
    pictures and exports) in progress for one API key, and ``per_address`` for one
    client address; one more is 429 with Retry-After. With ``service.api.streaming`` and the
    write deadline, this is what bounds what clients that do not read can hold."""

    def __init__(self, app, per_key: int, per_address: int):
        self.app = app
        self.limits = {
            "key": (per_key, "DEA_MAX_DOWNLOADS_PER_KEY"),
            "address": (per_address, "DEA_MAX_DOWNLOADS_PER_ADDRESS"),
        }
        self.counts: collections.Counter[tuple[str, str]] = collections.Counter()

    async def __call__(self, scope, receive, send):
        if scope["type"] != "http" or "/result" not in scope["path"] or not scope["path"].startswith("/v1/jobs/"):
            return await self.app(scope, receive, send)
        caller = scope.get("dea.caller")
        names = [("address", (scope.get("client") or ("?",))[0])]
        if caller is not None and caller.client_id is not None:
            names.append(("key", caller.client_id))
        for name in names:
            limit, setting = self.limits[name[0]]
            if self.counts[name] >= limit:
                detail = f"{limit} answers are being sent to this {name[0]} already ({setting}); read them first"
                return await send_response(
                    send, problem(429, "Too many downloads", detail, headers={"Retry-After": "1"})
                )
        for name in names:
            self.counts[name] += 1
        try:
            return await self.app(scope, receive, send)
        finally:
            for name in names:
                self.counts[name] -= 1
                if self.counts[name] <= 0:
                    del self.counts[name]


class Failsafe:
    """An error no handler expected: logged with its traceback, answered 500 problem+json
    (if nothing was sent yet), and not raised further, so that the outer middleware adds
    its headers and uvicorn keeps the connection."""

    def __init__(self, app):
        self.app = app

    async def __call__(self, scope, receive, send):
        if scope["type"] != "http":
            return await self.app(scope, receive, send)
        started = False

        async def watching_send(message):
            nonlocal started
            if message["type"] == "http.response.start":
                started = True
            await send(message)

        try:
            await self.app(scope, receive, watching_send)
        except ResponseCut as exc:  # expected, if rare: no traceback
            log.warning("%s %s: %s; the connection is closed", scope["method"], scope["path"], exc)
        except Exception:
            log.exception("unhandled error in %s %s", scope["method"], scope["path"])
            if not started:
                await send_response(send, problem(500, "Internal error", "the service failed; the error is in its log"))
