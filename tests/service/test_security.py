"""Who may do what: API keys stored hashed, per-client isolation (404, not 403), the
loopback rule without keys, rate limits, CORS, and the opaque patient reference."""

import subprocess
import sys
import time

import httpx
from fastapi.testclient import TestClient
from sqlalchemy import select

from service.api.app import create_app
from service.api.auth import create_key, key_hash, revoke_key
from service.core.db import make_engine, session_factory, transaction
from service.core.models import ApiKey
from service.core.settings import Settings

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
            ("POST", f"/v1/jobs/{job['id']}/cancel"),
            ("DELETE", f"/v1/jobs/{job['id']}"),
        ):
            assert client.request(method, path, headers=_auth(bob)).status_code == 404, path
        assert client.get("/v1/jobs", headers=_auth(bob)).json()["items"] == []
        assert [j["id"] for j in client.get("/v1/jobs", headers=_auth(alice)).json()["items"]] == [job["id"]]
        # Idempotency keys are each client's own.
        a = client.post("/v1/jobs", json=SMALL, headers=_auth(alice) | {"Idempotency-Key": "k1"}).json()
        b = client.post("/v1/jobs", json=SMALL, headers=_auth(bob) | {"Idempotency-Key": "k1"}).json()
        assert a["id"] != b["id"]


def test_revoking_the_last_key_never_opens_the_service(settings):
    """Finding 1 (issue 9): with the last key revoked, the old code went back to keyless
    mode at run time and answered 200 to anyone; now every /v1 request is 401."""
    with TestClient(create_app(settings)) as client:  # keyless (the suite's mode), no key yet
        assert client.get("/v1/jobs").status_code == 200
        assert client.get("/readyz").json()["auth"] == "keyless"
        (key,) = _keys(settings, "old")
        time.sleep(1.1)  # the key snapshot is a second old at most
        assert client.get("/v1/jobs").status_code == 401  # a key exists: keyless mode is over
        assert client.get("/v1/jobs", headers=_auth(key)).status_code == 200
        with transaction(session_factory(make_engine(settings.database_url))) as session:
            assert revoke_key(session, "old")
        time.sleep(1.1)
        for response in (client.get("/v1/jobs"), client.post("/v1/jobs", json=SMALL), client.get("/v1/activities")):
            assert response.status_code == 401, response.request.url
        assert "no API key is active" in client.get("/v1/jobs", headers=_auth(key)).json()["detail"]
        assert client.get("/readyz").json()["auth"] == "keys"
    with TestClient(create_app(settings)) as client:  # a new process: the same
        assert client.get("/v1/jobs").status_code == 401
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
        # Low finding (issue 9): the refusal was plain text without the private headers.
        assert other.status_code == 400 and other.headers["content-type"] == "application/problem+json"
        assert other.json()["detail"] == "Disallowed CORS origin" and other.headers["cache-control"] == "no-store"


def test_patient_ref_is_opaque_stored_and_filterable(settings):
    with TestClient(create_app(settings)) as client:
        job = client.post("/v1/jobs", json=SMALL, headers={"Patient-Ref": "P-000123"}).json()
        assert job["patient_ref"] == "P-000123"
        client.post("/v1/jobs", json=SMALL, headers={"Patient-Ref": "P-000999"})
        found = client.get("/v1/jobs", params={"patient_ref": "P-000123"}).json()["items"]
        assert [j["id"] for j in found] == [job["id"]]
        bad = client.post("/v1/jobs", json=SMALL, headers={"Patient-Ref": "Jane Doe"})  # not an opaque code
        assert bad.status_code == 422 and bad.json()["errors"][0]["field"] == "Patient-Ref"


def _serve_once(tmp_path, **env) -> subprocess.CompletedProcess:
    base = {"DEA_DATABASE_URL": f"sqlite:///{tmp_path / 'dea.sqlite3'}", "DEA_WORKERS": "0", "PATH": "/usr/bin:/bin"}
    return subprocess.run(
        [sys.executable, "-m", "service.cli", "serve"],
        env=base | env,
        capture_output=True,
        text=True,
        timeout=120,
        cwd=tmp_path,
    )


def test_keyless_mode_is_loopback_only_and_never_on_a_keyed_database(tmp_path):
    refused = _serve_once(tmp_path, DEA_AUTH_MODE="keyless", DEA_HOST="0.0.0.0")
    assert refused.returncode != 0 and "refusing to serve on 0.0.0.0 without keys" in refused.stderr
    _keys(Settings(database_url=f"sqlite:///{tmp_path / 'dea.sqlite3'}"), "once")
    with transaction(session_factory(make_engine(f"sqlite:///{tmp_path / 'dea.sqlite3'}"))) as session:
        revoke_key(session, "once")
    keyed = _serve_once(tmp_path, DEA_AUTH_MODE="keyless", DEA_HOST="127.0.0.1")
    assert keyed.returncode != 0 and "API keys were created in this database" in keyed.stderr


def test_a_live_server_on_every_address_stays_closed_when_its_last_key_is_revoked(tmp_path):
    """Finding 1 as reported: `dea keys create k1; DEA_HOST=0.0.0.0 dea serve`, then
    `dea keys revoke k1`: the old code then listed the keyless jobs and took keyless
    POSTs. Here the default mode (keys) on 0.0.0.0, reached through loopback."""
    from tests.service.live import LiveServer

    url = f"sqlite:///{tmp_path / 'dea.sqlite3'}"
    env = {"DEA_DATABASE_URL": url, "PATH": "/usr/bin:/bin"}
    dea = [sys.executable, "-m", "service.cli"]
    key = subprocess.run([*dea, "keys", "create", "k1"], env=env, capture_output=True, text=True, timeout=120)
    key = key.stdout.strip()
    server = LiveServer.start(
        tmp_path, url, command=("serve", "--workers", "1"), workers=1, host="0.0.0.0", auth_mode="keys"
    )
    base = server.base
    try:
        assert httpx.get(f"{base}/v1/jobs").status_code == 401
        assert httpx.post(f"{base}/v1/jobs", json=SMALL, headers=_auth(key)).status_code == 202
        assert subprocess.run([*dea, "keys", "revoke", "k1"], env=env, timeout=120).returncode == 0
        time.sleep(1.2)
        assert httpx.get(f"{base}/v1/jobs", params={"patient_ref": "P-1"}).status_code == 401
        assert httpx.post(f"{base}/v1/jobs", json=SMALL).status_code == 401
        assert httpx.get(f"{base}/v1/jobs", headers=_auth(key)).status_code == 401
        assert httpx.get(f"{base}/readyz").json()["auth"] == "keys"
    finally:
        server.stop()


def test_invalid_keys_are_rate_limited_per_address(tmp_path, backend):
    """Low finding (issue 9): invalid keys were never rate limited."""
    from tests.service.conftest import fresh_settings

    settings = fresh_settings(backend, tmp_path, auth_mode="keys", auth_failures_per_minute=5)
    (key,) = _keys(settings, "good")
    with TestClient(create_app(settings)) as client:
        codes = [client.get("/v1/jobs", headers=_auth(f"dea_guess{k}")).status_code for k in range(7)]
        assert codes[:5] == [401] * 5 and codes[5:] == [429, 429]
        assert int(client.get("/v1/jobs").headers["retry-after"]) >= 1
        assert client.get("/v1/jobs", headers=_auth(key)).status_code == 200  # a valid key still passes


def test_metrics_need_a_metrics_key(tmp_path, backend):
    """Low finding (issue 9): /metrics needed no key and showed every client's counts."""
    from tests.service.conftest import fresh_settings

    settings = fresh_settings(backend, tmp_path, auth_mode="keys")
    with transaction(session_factory(make_engine(settings.database_url))) as session:
        jobs_key = create_key(session, "planner")[1]
        metrics_key = create_key(session, "prometheus", "metrics")[1]
    with TestClient(create_app(settings)) as client:
        assert client.get("/metrics").status_code == 401
        assert client.get("/metrics", headers=_auth(jobs_key)).status_code == 403
        scraped = client.get("/metrics", headers=_auth(metrics_key))
        assert scraped.status_code == 200 and "dea_queue_depth" in scraped.text
        assert client.get("/v1/jobs", headers=_auth(metrics_key)).status_code == 403
        assert client.get("/healthz").status_code == 200 and client.get("/openapi.json").status_code == 200
    keyless = fresh_settings("sqlite", tmp_path / "keyless", auth_mode="keyless")
    with TestClient(create_app(keyless)) as client:
        assert client.get("/metrics").status_code == 200


def test_the_key_is_checked_before_the_body_is_read(tmp_path):
    """Finding 4 (issue 9): the whole body was read and parsed before authentication
    (a keyless 30 MiB body got its 401 after 3.4 s and 450 MB). Driven as ASGI, the app
    must answer 401 without asking for the body once."""
    import anyio

    from tests.service.conftest import fresh_settings

    settings = fresh_settings("sqlite", tmp_path, auth_mode="keys")
    _keys(settings, "someone")
    app = create_app(settings)
    asked, sent = [], []

    async def receive():
        asked.append(1)
        return {"type": "http.request", "body": b"{" * 1000, "more_body": True}

    async def send(message):
        sent.append(message)

    scope = {
        "type": "http",
        "asgi": {"version": "3.0"},
        "http_version": "1.1",
        "method": "POST",
        "scheme": "http",
        "path": "/v1/jobs",
        "raw_path": b"/v1/jobs",
        "root_path": "",
        "query_string": b"",
        "headers": [(b"content-type", b"application/json"), (b"content-length", b"7000000")],
        "client": ("127.0.0.1", 5000),
        "server": ("127.0.0.1", 8000),
    }

    async def call():
        async with app.router.lifespan_context(app):
            await app(scope, receive, send)

    anyio.run(call)
    assert sent[0]["status"] == 401 and asked == []


def test_keys_command_line(tmp_path):
    url = f"sqlite:///{tmp_path / 'dea.sqlite3'}"

    def dea(*args):
        return subprocess.run(
            [sys.executable, "-m", "service.cli", "keys", *args, "--database-url", url],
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
    with TestClient(create_app(settings)) as client:  # none active: refused, never keyless
        assert client.get("/v1/jobs", headers=_auth(created.stdout.strip())).status_code == 401
        assert client.get("/v1/jobs").status_code == 401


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


def test_the_served_spec_declares_the_security_of_its_mode(tmp_path):
    """Low finding (issue 9): in keyless mode the spec declared a bearer scheme that was
    not enforced. Each mode's /openapi.json now says what that mode enforces."""
    from tests.service.conftest import fresh_settings

    for mode, declared in (("keys", True), ("keyless", False)):
        settings = fresh_settings("sqlite", tmp_path / mode, auth_mode=mode)
        with TestClient(create_app(settings)) as client:
            spec = client.get("/openapi.json").json()
        schemes = "securitySchemes" in spec.get("components", {})
        secured = [op for path in spec["paths"].values() for op in path.values() if op.get("security")]
        assert schemes == declared and bool(secured) == declared, mode
