"""API keys: who may do what.

A key is a random token (``dea_`` + 43 URL-safe characters, 256 bits), shown once by
``dea keys create``. Only its SHA-256 is stored: the token has full entropy, so a
slow password hash would add nothing. Clients send ``Authorization: Bearer <key>``.

Once any key is active, every ``/v1`` request needs one, and each job belongs to the
key that made it. Another client gets 404 for it, not 403, so that nobody learns
another client's job ids. With no key configured, the service serves loopback only:
``dea serve`` refuses to bind any other address. Each key is limited to
``DEA_RATE_LIMIT_PER_MINUTE`` requests a minute in each API process; over the limit
it gets 429 with ``Retry-After``.
"""

from __future__ import annotations

import hashlib
import hmac
import secrets
import threading
import time
import uuid
from dataclasses import dataclass

from sqlalchemy import select, update
from sqlalchemy.orm import Session

from .models import ApiKey

LOOPBACK_HOSTS = ("127.0.0.1", "::1", "localhost")


class Unauthorized(Exception):
    """No key, or not a valid one (HTTP 401)."""


class RateLimited(Exception):
    """Too many requests for this key (HTTP 429)."""

    def __init__(self, retry_after: int):
        super().__init__(f"rate limit exceeded; retry after {retry_after} s")
        self.retry_after = retry_after


def key_hash(key: str) -> str:
    return hashlib.sha256(key.encode()).hexdigest()


def create_key(session: Session, name: str) -> tuple[ApiKey, str]:
    """A new key for client ``name``: (its record, the key, to be shown once)."""
    key = "dea_" + secrets.token_urlsafe(32)
    record = ApiKey(id=uuid.uuid4().hex, name=name, key_sha256=key_hash(key), created_at=time.time())
    session.add(record)
    return record, key


def list_keys(session: Session) -> list[ApiKey]:
    return list(session.scalars(select(ApiKey).order_by(ApiKey.created_at)))


def revoke_key(session: Session, name: str) -> bool:
    result = session.execute(
        update(ApiKey).where(ApiKey.name == name, ApiKey.revoked_at.is_(None)).values(revoked_at=time.time())
    )
    return result.rowcount == 1


def keys_active(session: Session) -> bool:
    return session.scalar(select(ApiKey.id).where(ApiKey.revoked_at.is_(None)).limit(1)) is not None


class Authenticator:
    """Checks keys against a snapshot of the active ones (SHA-256 -> client id), read from
    the database at most once every ``ttl_seconds`` per API process, so that a request
    costs no query. A key created or revoked takes effect within that time."""

    def __init__(self, ttl_seconds: float = 1.0):
        self.ttl = ttl_seconds
        self._snapshot: dict[str, str] = {}
        self._read_at = -float("inf")
        self._lock = threading.Lock()

    def _active(self, session: Session) -> dict[str, str]:
        now = time.monotonic()
        with self._lock:
            if now - self._read_at > self.ttl:
                rows = session.execute(select(ApiKey.key_sha256, ApiKey.id).where(ApiKey.revoked_at.is_(None)))
                self._snapshot = {digest: client for digest, client in rows}
                self._read_at = now
            return self._snapshot

    def client_id(self, session: Session, authorization: str | None) -> str | None:
        """The client id for this request: None when no key is configured (loopback
        mode); ``Unauthorized`` when keys are configured and this request has no valid one."""
        active = self._active(session)
        if not active:
            return None
        scheme, _, token = (authorization or "").partition(" ")
        if scheme.lower() != "bearer" or not token:
            raise Unauthorized("this service needs an API key: send Authorization: Bearer <key>")
        digest = key_hash(token.strip())
        for known, client in active.items():  # a handful of keys: compare each in constant time
            if hmac.compare_digest(known, digest):
                return client
        raise Unauthorized("unknown or revoked API key")


@dataclass
class _Bucket:
    tokens: float
    updated: float


class RateLimiter:
    """A token bucket per client: ``per_minute`` requests a minute, bursts up to that."""

    def __init__(self, per_minute: int):
        self.per_minute = per_minute
        self._buckets: dict[str, _Bucket] = {}
        self._lock = threading.Lock()

    def check(self, client: str) -> None:
        now = time.monotonic()
        rate = self.per_minute / 60.0
        with self._lock:
            bucket = self._buckets.setdefault(client, _Bucket(float(self.per_minute), now))
            bucket.tokens = min(float(self.per_minute), bucket.tokens + (now - bucket.updated) * rate)
            bucket.updated = now
            if bucket.tokens < 1.0:
                raise RateLimited(max(1, int((1.0 - bucket.tokens) / rate + 0.999)))
            bucket.tokens -= 1.0
