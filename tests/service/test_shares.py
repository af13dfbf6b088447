"""Share links (issue 26, CONTRACT.md "Sharing and views"): a read-only token for one job
that reads that job and nothing else, cannot write, dies at expiry, at revocation and
with its key, is stored hashed, listed without the token and never logged in full."""

from __future__ import annotations

import os
import re
import subprocess
import sys
import time

import httpx
from fastapi.testclient import TestClient
from sqlalchemy import select, update

from service.api.app import create_app
from service.api.auth import revoke_key
from service.api.shares import token_hash
from service.core.db import make_engine, session_factory, transaction
from service.core.models import JobShare
from tests.service.live import LiveServer
from tests.service.test_end_to_end import HIP, wait_for
from tests.service.test_security import SMALL, _auth, _keys


def create_key_in(database_url: str, name: str) -> str:
    """A key made as an operator makes one: ``dea keys create`` (which migrates)."""
    created = subprocess.run(
        [sys.executable, "-m", "service.cli", "keys", "create", name],
        env=os.environ | {"DEA_DATABASE_URL": database_url},
        capture_output=True,
        text=True,
        timeout=60,
        check=True,
    )
    return next(line for line in created.stdout.splitlines() if line.startswith("dea_"))


def _share(client, job_id: str, key: str | None, **body) -> dict:
    response = client.post(f"/v1/jobs/{job_id}/shares", json=body, headers=_auth(key) if key else {})
    assert response.status_code == 201, response.text
    return response.json()


def test_a_share_reads_its_job_and_nothing_else(settings):
    alice, bob = _keys(settings, "alice", "bob")
    with TestClient(create_app(settings)) as client:
        mine = client.post("/v1/jobs", json=SMALL, headers=_auth(alice)).json()["id"]
        other = client.post("/v1/jobs", json=SMALL, headers=_auth(alice)).json()["id"]
        bobs = client.post("/v1/jobs", json=SMALL, headers=_auth(bob)).json()["id"]
        share = _share(client, mine, alice)
        token = share["token"]
        assert token.startswith("dsh_") and share["shared_by"] == "alice" and share["active"] is True
        assert share["viewer_url"].endswith(f"/viewer/?job={mine}#share={token}")  # in the fragment, not the query
        as_share = _auth(token)
        # Reads: the job and what is below it (a queued job's result is 409, past the gate).
        assert client.get(f"/v1/jobs/{mine}", headers=as_share).json()["id"] == mine
        assert client.get(f"/v1/jobs/{mine}/result", headers=as_share).status_code == 409
        described = client.get("/v1/share", headers=as_share).json()
        assert described["job_id"] == mine and described["shared_by"] == "alice"
        assert described["expires_at"] == share["expires_at"]
        # Nothing else: another job of the same key, another key's job, listings, writes.
        for method, path in (
            ("GET", f"/v1/jobs/{other}"),
            ("GET", f"/v1/jobs/{bobs}/result"),
            ("GET", "/v1/jobs"),
            ("GET", "/v1/activities"),
            ("GET", f"/v1/jobs/{mine}/shares"),
            ("POST", f"/v1/jobs/{mine}/shares"),
            ("POST", f"/v1/jobs/{mine}/cancel"),
            ("DELETE", f"/v1/jobs/{mine}"),
            ("DELETE", f"/v1/jobs/{mine}/shares/{share['id']}"),
            ("POST", "/v1/jobs"),
            ("POST", "/v1/geometry/preview"),
            ("GET", "/metrics"),
        ):
            refused = client.request(method, path, headers=as_share, json=SMALL if method == "POST" else None)
            assert refused.status_code in (401, 403), (method, path, refused.status_code)
            if path != "/metrics":  # a metrics key is another kind of key
                assert refused.status_code == 403 and "own job only" in refused.json()["detail"], path
        assert client.get(f"/v1/jobs/{mine}", headers=as_share).json()["status"] == "queued"  # not cancelled
        # Bob cannot share, list or revoke Alice's job (404, as for reading it).
        assert client.post(f"/v1/jobs/{mine}/shares", json={}, headers=_auth(bob)).status_code == 404
        assert client.get(f"/v1/jobs/{mine}/shares", headers=_auth(bob)).status_code == 404
        # A key is not a share: /v1/share is 404 for it.
        assert client.get("/v1/share", headers=_auth(alice)).status_code == 404
        # Listed without the token; stored as its hash only.
        listed = client.get(f"/v1/jobs/{mine}/shares", headers=_auth(alice)).json()["items"]
        assert [s["id"] for s in listed] == [share["id"]] and token not in str(listed)
        with session_factory(make_engine(settings.database_url))() as session:
            stored = session.scalars(select(JobShare.token_sha256)).all()
        assert stored == [token_hash(token)]


def test_a_share_dies_at_revocation_at_expiry_with_its_key_and_with_its_job(settings):
    (alice,) = _keys(settings, "alice")
    engine = make_engine(settings.database_url)
    with TestClient(create_app(settings)) as client:
        job = client.post("/v1/jobs", json=SMALL, headers=_auth(alice)).json()["id"]
        revoked, expiring, keyed, deleted = (_share(client, job, alice) for _ in range(4))
        for share in (revoked, expiring, keyed, deleted):
            assert client.get(f"/v1/jobs/{job}", headers=_auth(share["token"])).status_code == 200
        # Revoked: the next request is refused; revoking again changes nothing.
        path = f"/v1/jobs/{job}/shares/{revoked['id']}"
        assert client.delete(path, headers=_auth(alice)).status_code == 204
        assert client.get(f"/v1/jobs/{job}", headers=_auth(revoked["token"])).status_code == 401
        assert client.delete(path, headers=_auth(alice)).status_code == 204
        assert client.delete(f"/v1/jobs/{job}/shares/{'0' * 32}", headers=_auth(alice)).status_code == 404
        # Expired: its expiry moved into the past in the database, as time would.
        with transaction(session_factory(engine)) as session:
            session.execute(update(JobShare).where(JobShare.id == expiring["id"]).values(expires_at=time.time() - 1))
        answer = client.get(f"/v1/jobs/{job}", headers=_auth(expiring["token"]))
        assert answer.status_code == 401 and "expired or revoked share" in answer.json()["detail"]
        listed = {s["id"]: s for s in client.get(f"/v1/jobs/{job}/shares", headers=_auth(alice)).json()["items"]}
        assert [listed[s["id"]]["active"] for s in (revoked, expiring, keyed)] == [False, False, True]
        assert listed[revoked["id"]]["revoked_at"] is not None and listed[expiring["id"]]["revoked_at"] is None
        # Its job deleted: the link reads nothing (and its rows are gone).
        second = client.post("/v1/jobs", json=SMALL, headers=_auth(alice)).json()["id"]
        gone = _share(client, second, alice)
        assert client.delete(f"/v1/jobs/{second}", headers=_auth(alice)).status_code in (200, 204)
        assert client.get(f"/v1/jobs/{second}", headers=_auth(gone["token"])).status_code == 401
        # The key that shared it revoked: its shares die with it.
        with transaction(session_factory(engine)) as session:
            assert revoke_key(session, "alice")
        assert client.get(f"/v1/jobs/{job}", headers=_auth(keyed["token"])).status_code == 401
        # Lifetimes outside a minute to 90 days are refused, the field named.
    with TestClient(create_app(settings)) as client:
        (carol,) = _keys(settings, "carol")
        time.sleep(1.1)  # the key snapshot is a second old at most
        job = client.post("/v1/jobs", json=SMALL, headers=_auth(carol)).json()["id"]
        for bad in (59, 90 * 24 * 3600 + 1, "soon"):
            answer = client.post(f"/v1/jobs/{job}/shares", json={"expires_in_s": bad}, headers=_auth(carol))
            assert answer.status_code == 422 and answer.json()["errors"][0]["field"] == "expires_in_s", bad


def test_a_live_share_reads_the_result_and_pictures_and_its_token_is_never_logged(tmp_path):
    """Real processes: a keyed ``dea serve`` with its 2 workers solves the job; the share
    reads its result, PNG and frames; the log names the share by its id on each read and
    never holds the token."""
    url = f"sqlite:///{tmp_path / 'shared.sqlite3'}"
    key = create_key_in(url, "planning-frontend")
    server = LiveServer.start(tmp_path, url, auth_mode="keys")
    try:
        owner = {"Authorization": f"Bearer {key}"}
        job = httpx.post(f"{server.base}/v1/jobs", json=HIP, headers=owner).json()["id"]
        wait_for(server.base, job, headers=owner)
        made = httpx.post(f"{server.base}/v1/jobs/{job}/shares", json={"expires_in_s": 3600}, headers=owner)
        share = made.json()
        reader = {"Authorization": f"Bearer {share['token']}"}
        result = httpx.get(f"{server.base}/v1/jobs/{job}/result", headers=reader)
        assert result.status_code == 200 and result.json()["summary"]["peak_pressure_mpa"] > 0
        png = httpx.get(f"{server.base}/v1/jobs/{job}/result.png", headers=reader)
        assert png.status_code == 200 and png.content[:8] == b"\x89PNG\r\n\x1a\n"
        assert httpx.get(f"{server.base}/v1/jobs/{job}/result.frames", headers=reader).status_code == 200
        report = httpx.get(f"{server.base}/v1/jobs/{job}/result.pdf", headers=reader)  # for the surgeon's file
        assert report.status_code == 200 and report.content[:5] == b"%PDF-"
        assert httpx.post(f"{server.base}/v1/jobs", json=HIP, headers=reader).status_code == 403
    finally:
        server.stop()
    log = server.log_path.read_text()
    assert share["token"] not in log and share["token"][4:20] not in log
    assert re.search(rf"share {share['id']} of job {job} made by planning-frontend", log), log[-2000:]
    assert len(re.findall(rf"share {share['id']} read GET /v1/jobs/{job}", log)) >= 4
    assert f"share {share['id']} refused: POST /v1/jobs" in log


def test_frame_ancestors_must_be_origins():
    """DEA_FRAME_ANCESTORS goes into the viewer's CSP: a wildcard, a path or a quote is
    refused at start-up, naming the value; origins and 'self' are taken."""
    import pytest
    from pydantic import ValidationError

    from service.core.settings import Settings

    assert Settings(frame_ancestors=["https://planner.example", "http://127.0.0.1:8080", "'self'"]).frame_ancestors
    for bad in ("*", "https://planner.example/app", "https://a.example; script-src *", "planner.example"):
        with pytest.raises(ValidationError, match="is not an origin"):
            Settings(frame_ancestors=[bad])
