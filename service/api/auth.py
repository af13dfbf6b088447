"""API keys: who may do what, decided before a request's body is read.

A key is a random token (``dea_`` + 43 URL-safe characters, 256 bits), shown once by
``dea keys create``. Only its SHA-256 is stored: the token has full entropy, so a
slow password hash would add nothing. Clients send ``Authorization: Bearer <key>``.

Modes (``DEA_AUTH_MODE``):
- ``keys`` (the default): every ``/v1`` request needs an active key with the ``jobs``
  scope; with no active key every request is 401. ``GET /metrics`` needs a key with
  the ``metrics`` scope (``dea keys create prometheus --scope metrics``).
- ``keyless``: an explicit choice, for one person on one machine. ``dea serve``
  refuses it on any address but loopback, and refuses it on a database in which a key
  was ever created. If a key is created while it runs, the service turns to ``keys``
  within a second and stays so: revoking every key never opens it again.

A share link (``service.api.shares``) is sent the same way and reads its one job only.

Each job belongs to the key that made it; another client gets 404 for it, not 403, so
that nobody learns another client's job ids. Each key is limited to
``DEA_RATE_LIMIT_PER_MINUTE`` requests a minute in each API process, and each address
to ``DEA_AUTH_FAILURES_PER_MINUTE`` requests with a missing or invalid key; over
either it gets 429 with ``Retry-After``.

``Gate`` is the ASGI middleware that does all this from the headers alone, so a caller
without a valid key costs the service no body read, no parse and no thread.
"""

from __future__ import annotations

import hashlib
import hmac
import logging
import secrets
import threading
import time
import uuid
from dataclasses import dataclass

import anyio
from sqlalchemy import select, update
from sqlalchemy.exc import DBAPIError
from sqlalchemy.orm import Session, sessionmaker

from service.api import shares
from service.core.models import KEY_SCOPES, ApiKey

log = logging.getLogger("dea.auth")
LOOPBACK_HOSTS = ("127.0.0.1", "::1", "localhost")
#: The scope each guarded path needs; every other path (probes, the spec) is open.
METRICS_PATH = "/metrics"


class Unauthorized(Exception):
    """No key, or not a valid one (HTTP 401)."""


class Forbidden(Exception):
    """A valid key whose scope does not cover this path (HTTP 403)."""


class RateLimited(Exception):
    """Too many requests for this key, or too many failed ones from this address (HTTP 429)."""

    def __init__(self, retry_after: int, what: str = "rate limit exceeded"):
        super().__init__(f"{what}; retry after {retry_after} s")
        self.retry_after = retry_after


def key_hash(key: str) -> str:
    return hashlib.sha256(key.encode()).hexdigest()


def create_key(session: Session, name: str, scope: str = "jobs") -> tuple[ApiKey, str]:
    """A new key for client ``name``: (its record, the key, to be shown once)."""
    if scope not in KEY_SCOPES:
        raise ValueError(f"scope {scope!r} is not one of {KEY_SCOPES}")
    key = "dea_" + secrets.token_urlsafe(32)
    record = ApiKey(id=uuid.uuid4().hex, name=name, key_sha256=key_hash(key), created_at=time.time(), scope=scope)
    session.add(record)
    return record, key


def list_keys(session: Session) -> list[ApiKey]:
    return list(session.scalars(select(ApiKey).order_by(ApiKey.created_at)))


def revoke_key(session: Session, name: str) -> bool:
    result = session.execute(
        update(ApiKey).where(ApiKey.name == name, ApiKey.revoked_at.is_(None)).values(revoked_at=time.time())
    )
    return result.rowcount == 1


def any_key_ever(session: Session) -> bool:
    """Whether a key was ever created in this database (revoked ones count)."""
    return session.scalar(select(ApiKey.id).limit(1)) is not None


@dataclass(frozen=True)
class Caller:
    """Who is calling: ``client_id`` the key's id (None in keyless mode) and its scope;
    for a share link, ``grant`` (``shares.Grant``), the scope ``share`` and the id of the
    key that shared the job, so that the routes read the job as its owner would."""

    client_id: str | None
    scope: str
    grant: shares.Grant | None = None


@dataclass(frozen=True)
class _Keys:
    active: dict[str, Caller]  # SHA-256 -> caller
    ever: bool  # any key row at all, revoked or not


class Authenticator:
    """Checks keys against a snapshot of the keys table, read at most once every
    ``ttl_seconds`` per API process, so that a request costs no query. A key created or
    revoked takes effect within that time."""

    def __init__(self, mode: str, factory: sessionmaker[Session], ttl_seconds: float = 1.0):
        self.mode = mode
        self.factory = factory
        self.ttl = ttl_seconds
        self._keys = _Keys({}, ever=False)
        self._read_at = -float("inf")
        self._lock = threading.Lock()

    def stale(self) -> bool:
        return time.monotonic() - self._read_at > self.ttl

    def refresh(self) -> None:
        """Read the keys table (blocking: call it from a thread)."""
        with self._lock:
            if not self.stale():
                return
            with self.factory() as session:
                rows = session.execute(select(ApiKey.key_sha256, ApiKey.id, ApiKey.scope, ApiKey.revoked_at)).all()
            active = {digest: Caller(client, scope) for digest, client, scope, revoked in rows if revoked is None}
            ever = bool(rows)
            if ever and not self._keys.ever and self.mode == "keyless":
                log.warning("an API key was created: this service needs keys from now on (keyless mode is over)")
            self._keys = _Keys(active, ever or self._keys.ever)
            self._read_at = time.monotonic()

    def share(self, token: str) -> shares.Grant | None:
        """The grant of a share token, read now (blocking: call it from a thread), so that
        a revocation holds from the next request on."""
        with self.factory() as session:
            return shares.resolve(session, token)

    @property
    def keyless(self) -> bool:
        """Keyless now: chosen explicitly, and no key was ever created."""
        return self.mode == "keyless" and not self._keys.ever

    def caller(self, authorization: str | None) -> Caller:
        """The caller for this ``Authorization`` header; ``Unauthorized`` without a valid key."""
        if self.keyless:
            return Caller(None, "any")
        scheme, _, token = (authorization or "").partition(" ")
        if scheme.lower() != "bearer" or not token.strip():
            raise Unauthorized("this service needs an API key: send Authorization: Bearer <key>")
        active = self._keys.active
        if not active:
            raise Unauthorized("no API key is active on this service; an operator creates one with `dea keys create`")
        digest = key_hash(token.strip())
        for known, caller in active.items():  # a handful of keys: compare each in constant time
            if hmac.compare_digest(known, digest):
                return caller
        raise Unauthorized("unknown or revoked API key")


@dataclass
class _Bucket:
    tokens: float
    updated: float


class RateLimiter:
    """A token bucket per name: ``per_minute`` requests a minute, bursts up to that."""

    def __init__(self, per_minute: int, what: str = "rate limit exceeded"):
        self.per_minute = per_minute
        self.what = what
        self._buckets: dict[str, _Bucket] = {}
        self._lock = threading.Lock()

    def check(self, name: str) -> None:
        """Take one request from ``name``'s bucket; ``RateLimited`` when it is empty."""
        now = time.monotonic()
        rate = self.per_minute / 60.0
        with self._lock:
            bucket = self._buckets.setdefault(name, _Bucket(float(self.per_minute), now))
            bucket.tokens = min(float(self.per_minute), bucket.tokens + (now - bucket.updated) * rate)
            bucket.updated = now
            if bucket.tokens < 1.0:
                raise RateLimited(max(1, int((1.0 - bucket.tokens) / rate + 0.999)), self.what)
            bucket.tokens -= 1.0
            if len(self._buckets) > 100_000:  # addresses are unbounded: forget the full buckets
                full = [k for k, b in self._buckets.items() if b.tokens >= self.per_minute and k != name]
                for k in full:
                    del self._buckets[k]


def needed_scope(path: str) -> str | None:
    """The scope a path needs: ``jobs`` for the API, ``metrics`` for ``/metrics``, None (open)."""
    if path == "/v1" or path.startswith("/v1/"):
        return "jobs"
    if path == METRICS_PATH:
        return "metrics"
    return None


class Gate:
    """ASGI middleware: authenticate and rate-limit from the headers, before the body is
    read. Puts the ``Caller`` in ``scope["dea.caller"]``; refusals go through
    ``respond(scope, receive, send, exc)`` (the app's problem+json answers)."""

    def __init__(self, app, authenticator: Authenticator, per_key: RateLimiter, failures: RateLimiter, respond):
        self.app = app
        self.authenticator = authenticator
        self.per_key = per_key
        self.failures = failures
        self.respond = respond

    async def __call__(self, scope, receive, send):
        if scope["type"] != "http" or scope["method"] == "OPTIONS":  # CORS preflights carry no key
            return await self.app(scope, receive, send)
        need = needed_scope(scope["path"])
        if need is None:
            return await self.app(scope, receive, send)
        try:
            scope["dea.caller"] = await self._caller(scope, need)
        except (Unauthorized, Forbidden, RateLimited, DBAPIError) as exc:
            return await self.respond(scope, receive, send, exc)
        return await self.app(scope, receive, send)

    async def _caller(self, scope, need: str) -> Caller:
        if self.authenticator.stale():
            await anyio.to_thread.run_sync(self.authenticator.refresh)
        address = (scope.get("client") or ("unknown",))[0]
        authorization = None
        for name, value in scope.get("headers") or []:
            if name == b"authorization":
                authorization = value.decode("latin-1")
                break
        scheme, _, token = (authorization or "").partition(" ")
        if scheme.lower() == "bearer" and shares.is_share_token(token.strip()):
            return await self._shared(scope, token.strip(), address, need)
        try:
            caller = self.authenticator.caller(authorization)
        except Unauthorized:
            self.failures.check(f"address:{address}")  # 429 once this address has failed too often
            raise
        if caller.client_id is None:
            return caller  # keyless: loopback only, nothing to limit per key
        if caller.scope != need:
            raise Forbidden(f"this key's scope is {caller.scope!r}; {scope['path']} needs a {need!r} key")
        self.per_key.check(caller.client_id)
        return caller

    async def _shared(self, scope, token: str, address: str, need: str) -> Caller:
        """A share link's caller (``service.api.shares``), in keyless mode too: it reads
        its one job and nothing else."""
        grant = await anyio.to_thread.run_sync(self.authenticator.share, token)
        if grant is None:
            self.failures.check(f"address:{address}")
            raise Unauthorized("unknown, expired or revoked share link")
        if need != "jobs" or not grant.allows(scope["method"], scope["path"]):
            shares.log.warning("share %s refused: %s %s", grant.share_id, scope["method"], scope["path"])
            raise Forbidden(f"a share link reads its own job only (GET /v1/jobs/{grant.job_id} and below)")
        self.per_key.check(f"share:{grant.share_id}")
        shares.log.info("share %s read %s %s", grant.share_id, scope["method"], scope["path"])
        return Caller(grant.owner_client_id, "share", grant)
