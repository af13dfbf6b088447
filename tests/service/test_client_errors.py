"""Client errors are 4xx on both databases, never a 503 to be retried for ever (issue 9,
finding 6); pictures never fail on a label, and an unexpected error is a 500 problem
with the private headers (finding 5); content negotiation as RFC 9110 says (low
findings). Each test names what the old code did."""

import concurrent.futures

import pytest
from fastapi.testclient import TestClient

import dea_engine.outputs.pictures
from service.api.app import create_app
from service.api.auth import create_key
from service.core.db import make_engine, session_factory, transaction
from service.queue.worker import JobWorker

SMALL = {
    "analysis": "hip_contact",
    "geometry": {"kind": "spherical_cap", "radius_mm": 25.0},
    "mesh": {"element_area_mm2": 8.0},
    "loads": {"cases": [{"label": "a", "force_n": [0, 1000, 0]}]},
}


@pytest.fixture
def keyed(settings):
    """A client with a key (the stored Idempotency-Key is then `client_id:key`)."""
    with transaction(session_factory(make_engine(settings.database_url))) as session:
        key = create_key(session, "planner")[1]
    with TestClient(create_app(settings), headers={"Authorization": f"Bearer {key}"}) as client:
        yield client


def test_an_over_long_idempotency_key_is_a_422(keyed):
    """Old: a 168-200 character key overflowed the stored VARCHAR(200) on PostgreSQL: 503."""
    for length in (129, 168, 200):
        response = keyed.post("/v1/jobs", json=SMALL, headers={"Idempotency-Key": "k" * length})
        assert response.status_code == 422 and response.json()["errors"][0]["field"] == "Idempotency-Key"
    assert keyed.post("/v1/jobs", json=SMALL, headers={"Idempotency-Key": "k" * 128}).status_code == 202


def test_nul_bytes_and_other_unstorable_values_are_refused_before_the_database(keyed):
    """Old: a NUL byte in a job id or a patient_ref reached PostgreSQL, which refused it: 503."""
    for path in ("/v1/jobs/%00", "/v1/jobs/%00/result", "/v1/jobs/abc%00def/result.png"):
        response = keyed.get(path)
        assert response.status_code == 404 and "retry-after" not in response.headers, path
    assert keyed.delete("/v1/jobs/%00").status_code == 404
    listed = keyed.get("/v1/jobs", params={"patient_ref": "P\x00"})
    assert listed.status_code == 422 and listed.json()["errors"][0]["field"] == "patient_ref"
    idem = keyed.post("/v1/jobs", json=SMALL, headers={"Idempotency-Key": "a b"})  # space: not printable ASCII
    assert idem.status_code == 422


def test_racing_repeats_of_an_idempotency_key_all_get_the_first_job(keyed):
    """Old: 8 concurrent POSTs sharing a new key: the losers' unique-constraint errors were
    503s (12 of 160 on PostgreSQL)."""

    def submit(key: str):
        return keyed.post("/v1/jobs", json=SMALL, headers={"Idempotency-Key": key})

    for round_ in range(5):
        with concurrent.futures.ThreadPoolExecutor(8) as pool:
            responses = list(pool.map(submit, [f"race-{round_}"] * 8))
        assert [r.status_code for r in responses] == [202] * 8
        assert len({r.json()["id"] for r in responses}) == 1
    other = {**SMALL, "loads": {"cases": [{"label": "b", "force_n": [0, 900, 0]}]}}
    assert keyed.post("/v1/jobs", json=other, headers={"Idempotency-Key": "race-0"}).status_code == 409


def test_pictures_draw_labels_literally(settings):
    """Old: a `$` in a label went to matplotlib's mathtext: `$$` and `$x^$` were 500s."""
    with TestClient(create_app(settings)) as client:
        labels = ["$$", "$x^$", r"\frac{$", "50 % $ {}"]
        request = {
            **SMALL,
            "loads": {"cases": [{"label": k, "force_n": [0, 1000 + i, 0]} for i, k in enumerate(labels)]},
        }
        job = client.post("/v1/jobs", json=request).json()["id"]
        assert JobWorker(settings, "w").run_once()
        for label in labels:
            png = client.get(f"/v1/jobs/{job}/result.png", params={"case": label})
            assert png.status_code == 200 and png.content.startswith(b"\x89PNG"), label


def test_an_unexpected_error_is_a_500_problem_with_the_private_headers(settings, monkeypatch):
    """Old: the 500 came from Starlette's outermost middleware, without no-store and
    nosniff, and the error was raised on to uvicorn. A drawing that fails unexpectedly
    (made to fail here: no real input reaches such a bug) must still be a whole answer."""
    with TestClient(create_app(settings), raise_server_exceptions=False) as client:
        job = client.post("/v1/jobs", json=SMALL).json()["id"]
        assert JobWorker(settings, "w").run_once()

        def broken(*_args, **_kwargs):
            raise RuntimeError("a bug")

        monkeypatch.setattr(dea_engine.outputs.pictures, "pressure_map_png", broken)
        response = client.get(f"/v1/jobs/{job}/result.png")
        assert response.status_code == 500 and response.headers["content-type"] == "application/problem+json"
        assert (
            response.headers["cache-control"] == "no-store" and response.headers["x-content-type-options"] == "nosniff"
        )
        assert "a bug" not in response.text  # the reason is in the log, not the answer
        assert client.get("/healthz").status_code == 200


def test_gzip_is_sent_only_when_accepted_and_varies_on_it(settings):
    """Old: `Accept-Encoding: gzip;q=0` still got gzip, and no response said `Vary`."""
    with TestClient(create_app(settings)) as client:
        job = client.post("/v1/jobs", json=SMALL).json()["id"]
        assert JobWorker(settings, "w").run_once()
        path = f"/v1/jobs/{job}/result"
        plain = client.get(path, headers={"Accept-Encoding": "identity"})
        zipped = client.get(path, headers={"Accept-Encoding": "br, gzip;q=0.5"})
        refused = client.get(path, headers={"Accept-Encoding": "gzip;q=0"})
        assert "content-encoding" not in plain.headers and "content-encoding" not in refused.headers
        assert zipped.headers["content-encoding"] == "gzip"
        assert zipped.json() == plain.json() == refused.json()  # httpx undoes the gzip
        assert all(r.headers["vary"] == "Accept-Encoding" for r in (plain, zipped, refused))


def test_a_chunked_body_over_the_limit_is_413(tmp_path):
    """Low finding (issue 9): a chunked body over the limit got 400, not 413 (the limit
    raised inside FastAPI's body read, which answers any error there with 400)."""
    from tests.service.conftest import fresh_settings

    settings = fresh_settings("sqlite", tmp_path, max_body_bytes=4096)

    def chunks():
        for _ in range(10):
            yield b" " * 1000

    with TestClient(create_app(settings)) as client:
        response = client.post("/v1/jobs", content=chunks(), headers={"content-type": "application/json"})
        assert response.status_code == 413 and response.headers["content-type"] == "application/problem+json"
        assert client.post("/v1/jobs", json=SMALL).status_code == 202
