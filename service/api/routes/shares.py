"""Share links (``service.api.shares``): make, list and revoke a job's, and say what the
link a request carries is."""

from __future__ import annotations

import time

from fastapi import APIRouter, Request, Response

from service.api import jobs, shares
from service.api.dependencies import ClientDep, DatabaseDep
from service.api.errors import BODY_ERRORS, ERRORS
from service.api.jobs import NotFound, iso
from service.api.schemas import ShareIn, ShareInfo, ShareList, ShareOut, ShareSelf
from service.core.models import JobShare

router = APIRouter(tags=["shares"])


def share_info(share: JobShare, now: float | None = None) -> ShareInfo:
    now = time.time() if now is None else now
    return ShareInfo(
        id=share.id,
        job_id=share.job_id,
        shared_by=share.shared_by,
        created_at=iso(share.created_at),
        expires_at=iso(share.expires_at),
        revoked_at=iso(share.revoked_at),
        active=share.revoked_at is None and share.expires_at > now,
    )


@router.post("/v1/jobs/{job_id}/shares", status_code=201, response_model=ShareOut, responses=BODY_ERRORS)
def create_share(job_id: str, body: ShareIn, http: Request, client_id: ClientDep, database: DatabaseDep) -> ShareOut:
    """A read-only link to this one job for someone without a key (a surgeon): its token
    reads the job, its result, pictures, frames and exports (GET), and nothing else,
    until it expires or is revoked. The token is shown here once; only its hash is kept."""
    with database.writing() as s:
        jobs.get(s, job_id, client_id)  # another client's job is 404
        share, token = shares.create_share(s, job_id, client_id, body.expires_in_s)
        s.flush()
        info = share_info(share)
    viewer = str(http.base_url).rstrip("/") + f"/viewer/?job={job_id}#share={token}"
    return ShareOut(**info.model_dump(), token=token, viewer_url=viewer)


@router.get("/v1/jobs/{job_id}/shares", response_model=ShareList, responses=ERRORS)
def list_shares(job_id: str, client_id: ClientDep, database: DatabaseDep) -> ShareList:
    """This job's shares, oldest first, revoked and expired ones too; never their tokens."""
    with database.reading() as s:
        jobs.get(s, job_id, client_id)
        return ShareList(items=[share_info(share) for share in shares.list_shares(s, job_id)])


@router.delete("/v1/jobs/{job_id}/shares/{share_id}", status_code=204, responses=ERRORS)
def revoke_share(job_id: str, share_id: str, client_id: ClientDep, database: DatabaseDep) -> Response:
    """Revoke a share at once: its next request is 401. Revoking it again changes nothing."""
    with database.writing() as s:
        jobs.get(s, job_id, client_id)
        if shares.revoke_share(s, job_id, share_id) is None:
            raise NotFound(f"job {job_id} has no share {share_id!r}")
    return Response(status_code=204)


@router.get("/v1/share", response_model=ShareSelf, responses=ERRORS)
def this_share(http: Request) -> ShareSelf:
    """The share link this request carries (``Authorization: Bearer dsh_…``): the job it
    reads, who shared it and until when. 404 for a request with a key, or none."""
    grant = http.scope["dea.caller"].grant
    if grant is None:
        raise NotFound("this request carries no share link")
    return ShareSelf(
        id=grant.share_id, job_id=grant.job_id, shared_by=grant.shared_by, expires_at=iso(grant.expires_at)
    )
