"""Who may do what: API keys stored hashed, per-client isolation (404, not 403), the
loopback rule without keys, rate limits, CORS, and the opaque patient reference."""

import subprocess
import sys

from fastapi.testclient import TestClient
from sqlalchemy import select

from service.app import create_app
from service.auth import create_key, key_hash, revoke_key
from service.db import make_engine, session_factory, transaction
from service.models import ApiKey
from service.settings import Settings

SMALL = {
    "analysis": "hip_contact",
    "geometry": {"kind": "spherical_cap", "radius_mm": 25.0},
    "mesh": {"element_area_mm2": 8.0},
    "loads": {"cases": [{"label": "a", "force_n": [0, 1000, 0]}]},
}


def _keys(settings, *names):
    with transaction(session_factory(make_engine(settings.database_url))) as session:
        return [create_key(session, name)[1] for name in names]


def _auth(key):
    return {"Authorization": f"Bearer {key}"}


def test_keys_are_required_once_configured_and_stored_hashed(settings):
    (key,) = _keys(settings, "planner")
    with TestClient(create_app(settings)) as client:
        anonymous = client.post("/v1/jobs", json=SMALL)
        assert anonymous.status_code == 401 and anonymous.headers["www-authenticate"] == "Bearer"
        assert anonymous.headers["content-type"] == "application/problem+json"
        assert client.get("/v1/jobs", headers=_auth("dea_wrong")).status_code == 401
        assert client.post("/v1/jobs", json=SMALL, headers=_auth(key)).status_code == 202
        assert client.get("/healthz").status_code == 200  # probes need no key
    with session_factory(make_engine(settings.database_url))() as session:
        stored = session.scalars(select(ApiKey.key_sha256)).all()
    assert stored == [key_hash(key)] and key not in str(stored)


def test_one_clients_jobs_are_invisible_to_another(settings):
    alice, bob = _keys(settings, "alice", "bob")
    with TestClient(create_app(settings)) as client:
        job = client.post("/v1/jobs", json=SMALL, headers=_auth(alice)).json()
        for method, path in (
            ("GET", f"/v1/jobs/{job['id']}"),
            ("GET", f"/v1/jobs/{job['id']}/result"),
            ("GET", f"/v1/jobs/{job['id']}/result.png"),
            ("DELETE", f"/v1/jobs/{job['id']}"),
        ):
            assert client.request(method, path, headers=_auth(bob)).status_code == 404, path
        assert client.get("/v1/jobs", headers=_auth(bob)).json()["items"] == []
        assert [j["id"] for j in client.get("/v1/jobs", headers=_auth(alice)).json()["items"]] == [job["id"]]
        # Idempotency keys are each client's own.
        a = client.post("/v1/jobs", json=SMALL, headers=_auth(alice) | {"Idempotency-Key": "k1"}).json()
        b = client.post("/v1/jobs", json=SMALL, headers=_auth(bob) | {"Idempotency-Key": "k1"}).json()
        assert a["id"] != b["id"]


def test_revoked_key_is_refused(settings):
    (key,) = _keys(settings, "old")
    with transaction(session_factory(make_engine(settings.database_url))) as session:
        assert revoke_key(session, "old")
    with TestClient(create_app(settings)) as client:
        # No active key is left: the service is back in loopback mode, and the old key means nothing.
        assert client.get("/v1/jobs").status_code == 200
    (other,) = _keys(settings, "new")
    with TestClient(create_app(settings)) as client:
        assert client.get("/v1/jobs", headers=_auth(key)).status_code == 401
        assert client.get("/v1/jobs", headers=_auth(other)).status_code == 200


def test_rate_limit_per_key(tmp_path, backend):
    from tests.service.conftest import fresh_settings

    settings = fresh_settings(backend, tmp_path, rate_limit_per_minute=5)
    (key,) = _keys(settings, "busy")
    with TestClient(create_app(settings)) as client:
        codes = [client.get("/v1/jobs", headers=_auth(key)).status_code for _ in range(7)]
        assert codes[:5] == [200] * 5 and codes[5] == 429
        limited = client.get("/v1/jobs", headers=_auth(key))
        assert limited.status_code == 429 and int(limited.headers["retry-after"]) >= 1


def test_cors_allow_list(tmp_path, backend):
    from tests.service.conftest import fresh_settings

    settings = fresh_settings(backend, tmp_path, cors_origins=["https://planner.example"])
    with TestClient(create_app(settings)) as client:
        preflight = {"Access-Control-Request-Method": "POST", "Access-Control-Request-Headers": "authorization"}
        ok = client.options("/v1/jobs", headers=preflight | {"Origin": "https://planner.example"})
        assert ok.headers.get("access-control-allow-origin") == "https://planner.example"
        other = client.options("/v1/jobs", headers=preflight | {"Origin": "https://evil.example"})
        assert "access-control-allow-origin" not in other.headers


def test_patient_ref_is_opaque_stored_and_filterable(settings):
    with TestClient(create_app(settings)) as client:
        job = client.post("/v1/jobs", json=SMALL, headers={"Patient-Ref": "P-000123"}).json()
        assert job["patient_ref"] == "P-000123"
        client.post("/v1/jobs", json=SMALL, headers={"Patient-Ref": "P-000999"})
        found = client.get("/v1/jobs", params={"patient_ref": "P-000123"}).json()["items"]
        assert [j["id"] for j in found] == [job["id"]]
        bad = client.post("/v1/jobs", json=SMALL, headers={"Patient-Ref": "Jane Doe"})  # not an opaque code
        assert bad.status_code == 422 and bad.json()["errors"][0]["field"] == "Patient-Ref"


def test_serve_refuses_a_public_address_without_keys(tmp_path):
    env = {
        "DEA_DATABASE_URL": f"sqlite:///{tmp_path / 'dea.sqlite3'}",
        "DEA_HOST": "0.0.0.0",
        "DEA_WORKERS": "0",
        "PATH": "/usr/bin:/bin",
    }
    done = subprocess.run(
        [sys.executable, "-m", "dea_engine.cli", "serve"],
        env=env,
        capture_output=True,
        text=True,
        timeout=120,
        cwd=tmp_path,
    )
    assert done.returncode != 0 and "refusing to serve on 0.0.0.0" in done.stderr


def test_keys_command_line(tmp_path):
    url = f"sqlite:///{tmp_path / 'dea.sqlite3'}"

    def dea(*args):
        return subprocess.run(
            [sys.executable, "-m", "dea_engine.cli", "keys", *args, "--database-url", url],
            capture_output=True,
            text=True,
            timeout=120,
        )

    created = dea("create", "planner")
    assert created.returncode == 0 and created.stdout.strip().startswith("dea_")
    listed = dea("list")
    assert "planner" in listed.stdout and "active" in listed.stdout and created.stdout.strip() not in listed.stdout
    assert dea("create", "planner").returncode == 2  # names are unique
    assert dea("revoke", "planner").returncode == 0 and "revoked" in dea("list").stdout
    settings = Settings(database_url=url)
    with TestClient(create_app(settings)) as client:
        assert client.get("/v1/jobs", headers=_auth(created.stdout.strip())).status_code == 200  # none active


def test_no_response_may_be_cached_or_sniffed(settings):
    with TestClient(create_app(settings)) as client:
        for response in (
            client.post("/v1/jobs", json=SMALL),
            client.get("/v1/jobs"),
            client.get("/v1/jobs/unknown"),
            client.post("/v1/jobs", content=b"x" * (settings.max_body_bytes + 1)),
            client.get("/healthz"),
        ):
            assert response.headers["cache-control"] == "no-store", response.request.url
            assert response.headers["x-content-type-options"] == "nosniff"
