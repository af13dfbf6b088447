"""Share links (CONTRACT.md, "Sharing and views"): a read-only token for one job, that
expires and can be revoked, for a surgeon who has no key of the planning back-end.

A token is ``dsh_`` + 43 URL-safe characters (256 bits), shown once when the share is
made; only its SHA-256 is stored, as for keys (``auth``). It is sent like a key,
``Authorization: Bearer <token>``, and ``auth.Gate`` lets it do one thing: GET (or
HEAD) its own job, that job's result, pictures, frames and exports, and ``GET
/v1/share``, which says who shared it and until when. Everything else is 403: another
job, a listing, any write, the job's own shares.

A share is checked against the database on every request (one indexed read), so a
revocation or an expiry holds from the next request on, in every API process; so does
the revocation of the key that made it. Shares are audited in the log by their id,
never by their token: made, revoked, and each request they answer.
"""

from __future__ import annotations

import hashlib
import logging
import re
import secrets
import time
import uuid
from dataclasses import dataclass

from sqlalchemy import delete, select
from sqlalchemy.orm import Session

from service.core.models import ApiKey, JobShare

log = logging.getLogger("dea.shares")

TOKEN_PREFIX = "dsh_"
#: A share's lifetime (seconds): by default a week, at most 90 days, at least a minute.
DEFAULT_SECONDS = 7 * 24 * 3600
MAX_SECONDS = 90 * 24 * 3600
MIN_SECONDS = 60
#: Who shared, in keyless mode (no key has a name there).
KEYLESS_SHARER = "this machine (keyless mode)"
SHARE_ID = re.compile(r"[0-9a-f]{32}")


def token_hash(token: str) -> str:
    return hashlib.sha256(token.encode()).hexdigest()


def is_share_token(token: str) -> bool:
    return token.startswith(TOKEN_PREFIX)


@dataclass(frozen=True)
class Grant:
    """What a valid share token may read: ``job_id``, as ``owner_client_id`` (the key
    that shared it; None in keyless mode) would; ``share_id``, ``shared_by`` and
    ``expires_at`` (UNIX seconds) to say so."""

    share_id: str
    job_id: str
    owner_client_id: str | None
    shared_by: str
    expires_at: float

    def allows(self, method: str, path: str) -> bool:
        """A GET or HEAD of its job or below it (not the job's shares), or of ``/v1/share``."""
        if method not in ("GET", "HEAD"):
            return False
        if path == "/v1/share":
            return True
        own = f"/v1/jobs/{self.job_id}"
        return (path == own or path.startswith(own + "/")) and not path.startswith(own + "/shares")


def create_share(session: Session, job_id: str, owner_client_id: str | None, expires_in_s: int) -> tuple[JobShare, str]:
    """A new share of ``job_id`` (its caller has already read it): (its record, the token,
    to be shown once)."""
    token = TOKEN_PREFIX + secrets.token_urlsafe(32)
    now = time.time()
    shared_by = KEYLESS_SHARER
    if owner_client_id is not None:
        shared_by = session.scalar(select(ApiKey.name).where(ApiKey.id == owner_client_id)) or owner_client_id
    record = JobShare(
        id=uuid.uuid4().hex,
        job_id=job_id,
        token_sha256=token_hash(token),
        owner_client_id=owner_client_id,
        shared_by=shared_by,
        created_at=now,
        expires_at=now + expires_in_s,
    )
    session.add(record)
    log.info("share %s of job %s made by %s, expires in %d s", record.id, job_id, shared_by, expires_in_s)
    return record, token


def list_shares(session: Session, job_id: str) -> list[JobShare]:
    """Every share of the job, oldest first (revoked and expired ones too)."""
    return list(session.scalars(select(JobShare).where(JobShare.job_id == job_id).order_by(JobShare.created_at)))


def revoke_share(session: Session, job_id: str, share_id: str) -> JobShare | None:
    """Revoke one share of the job now (a revoked one stays as it was); None if the job
    has no such share."""
    share = session.get(JobShare, share_id) if SHARE_ID.fullmatch(share_id) else None
    if share is None or share.job_id != job_id:
        return None
    if share.revoked_at is None:
        share.revoked_at = time.time()
        log.info("share %s of job %s revoked", share.id, job_id)
    return share


def delete_shares(session: Session, job_id: str) -> None:
    """With the job: its shares go too (a link to a deleted job reads nothing)."""
    session.execute(delete(JobShare).where(JobShare.job_id == job_id))


def resolve(session: Session, token: str, now: float | None = None) -> Grant | None:
    """The grant of a share token, or None: unknown, revoked, expired, or made by a key
    since revoked."""
    now = time.time() if now is None else now
    share = session.scalar(select(JobShare).where(JobShare.token_sha256 == token_hash(token)))
    if share is None or share.revoked_at is not None or share.expires_at <= now:
        return None
    if share.owner_client_id is not None:
        revoked = session.scalar(select(ApiKey.revoked_at).where(ApiKey.id == share.owner_client_id))
        if revoked is not None:
            return None
    return Grant(share.id, share.job_id, share.owner_client_id, share.shared_by, share.expires_at)
