"""Clients that do not read, and submissions that mesh in the API (issue 22, findings 1,
2 and 5), against a real `dea serve` (benchmarks/slow_clients.py's reproducers).

On the old code each assertion marked *old* below fails: the whole answer went to
uvicorn as one message, so 20 non-readers of a 16 MB result grew the API by about
500 MB and kept it; nothing timed a response out; no cap stopped one key or address
from holding any number of downloads; and a submission's meshing ran outside the
heavy-work gate."""

import sys
import time
from pathlib import Path

import httpx
import pytest
from fastapi.testclient import TestClient
from sqlalchemy import create_engine
from sqlalchemy.orm import Session

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "benchmarks"))

from slow_clients import cap_body, closed_by_server, non_reader, slow_readers, status_of, store_large_result

from service.api import middleware
from service.api.app import create_app
from service.api.auth import create_key
from tests.service.conftest import POSTGRES_URL, reset_postgres
from tests.service.live import LiveServer

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"


@pytest.mark.soak  # 40 non-readers on two live servers: the reproducer, in .ci/run (25 s)
@pytest.mark.parametrize("backend", ["sqlite", "postgresql"])
def test_clients_that_do_not_read_hold_a_bounded_part_of_the_api(tmp_path, backend):
    """*old*: +500-1,100 MB for 20 non-readers of a 16 MB result, gzip and decompressed
    (each held the whole blob, or its decompressed stream's pieces, in the API)."""
    url = f"sqlite:///{tmp_path / 's.sqlite3'}" if backend == "sqlite" else POSTGRES_URL
    if backend == "postgresql":
        reset_postgres(url)
    server = LiveServer.start(tmp_path, url, workers=0, auth_mode="keyless", max_downloads_per_address=100)
    try:
        job_id = store_large_result(url, 16)
        report = slow_readers(server.base, server.process.pid, job_id, readers=20, settle_seconds=2.0)
    finally:
        server.stop()
    assert report["gzip_statuses"] == report["identity_statuses"] == [200]
    grown = report["identity_after_mb"] - report["before_mb"]
    # The SQLite read pool's page caches (2 MB a connection) are most of what remains.
    assert grown < 80, f"the API grew by {grown:.0f} MB for 20 non-readers of each kind: {report}"


@pytest.mark.slow
def test_a_reader_that_stops_is_cut_off_and_downloads_are_capped_per_key_and_address(tmp_path):
    """*old*: the third download of a key and the third of an address were answered, and
    nothing closed a connection that read nothing."""
    url = f"sqlite:///{tmp_path / 'k.sqlite3'}"
    LiveServer.start(tmp_path, url, command=("migrate",), workers=0, wait=False).process.wait(60)
    engine = create_engine(url)
    with Session(engine) as session, session.begin():
        key_a, secret_a = create_key(session, "planner-a")
        key_b, secret_b = create_key(session, "planner-b")
        id_a, id_b = key_a.id, key_b.id
    engine.dispose()
    job_a, job_b = store_large_result(url, 8, id_a), store_large_result(url, 8, id_b)
    server = LiveServer.start(
        tmp_path,
        url,
        workers=0,
        auth_mode="keys",
        write_timeout_seconds=2,
        max_downloads_per_key=2,
        max_downloads_per_address=2,
    )
    port = server.port
    try:
        hanging = [non_reader(port, f"/v1/jobs/{job_a}/result", "127.0.0.2", key=secret_a) for _ in range(2)]
        assert [status_of(s) for s in hanging] == [200, 200]
        over_key = non_reader(port, f"/v1/jobs/{job_a}/result", "127.0.0.3", key=secret_a)
        over_address = non_reader(port, f"/v1/jobs/{job_b}/result", "127.0.0.2", key=secret_b)
        other = non_reader(port, f"/v1/jobs/{job_b}/result", "127.0.0.3", key=secret_b)
        assert status_of(over_key) == 429, "a third download for one key"
        assert status_of(over_address) == 429, "a third download from one address"
        assert status_of(other) == 200, "another key from another address is not held up"
        # Nothing read for the write deadline (2 s): the server closes them.
        assert all(closed_by_server(s) for s in [*hanging, other])
        again = httpx.get(
            f"{server.base}/v1/jobs/{job_a}/result", headers={"Authorization": f"Bearer {secret_a}"}, timeout=30
        )
        assert again.status_code == 200 and len(again.content) > 8_000_000  # the key's count was given back
        assert "DEA_WRITE_TIMEOUT_SECONDS" in server.log()
    finally:
        server.stop()


@pytest.mark.slow
def test_a_slow_reader_of_a_drawing_does_not_hold_the_heavy_work_slot(tmp_path):
    """A drawing is made while its request holds the heavy-work slot, and sent as a
    stream after it has given the slot back: a client that never reads the typical
    hip's frames (1.6 MB) must not stop a preview (it would wait 20 s, then 503)."""
    url = f"sqlite:///{tmp_path / 'd.sqlite3'}"
    server = LiveServer.start(tmp_path, url, workers=1, auth_mode="keyless")
    try:
        body = (EXAMPLES / "typical_hip_radiograph.json").read_text()
        job = httpx.post(f"{server.base}/v1/jobs", content=body, headers={"content-type": "application/json"}).json()
        deadline = time.monotonic() + 120
        while httpx.get(f"{server.base}/v1/jobs/{job['id']}").json()["status"] != "succeeded":
            assert time.monotonic() < deadline
            time.sleep(0.2)
        slow = [non_reader(server.port, f"/v1/jobs/{job['id']}/result.frames") for _ in range(2)]
        assert [status_of(s) for s in slow] == [200, 200]
        preview = httpx.post(
            f"{server.base}/v1/geometry/preview",
            content=(EXAMPLES / "typical_hip_preview.json").read_text(),
            headers={"content-type": "application/json"},
            timeout=60,
        )
        assert preview.status_code == 200, preview.text
        for s in slow:
            s.close()
    finally:
        server.stop()


def test_a_submission_that_meshes_a_large_surface_waits_for_a_heavy_work_slot(tmp_path, monkeypatch):
    """*old*: the 99,000-element check ran while every heavy-work slot was held (202);
    eight such submissions at once took /healthz to 2.7-8.9 s. Now it waits its turn,
    and without a slot in time it is 503 with Retry-After; a small request does not wait."""
    monkeypatch.setattr(middleware, "HEAVY_WAIT_SECONDS", 0.5)
    from service.core.migrate import upgrade
    from service.core.settings import Settings

    settings = Settings(database_url=f"sqlite:///{tmp_path / 'h.sqlite3'}", auth_mode="keyless")
    upgrade(settings)
    heavy, small = cap_body(0.04, cases=1), cap_body(8.0, cases=1)
    with TestClient(create_app(settings)) as client:
        gate = client.app.state.heavy_gate
        client.portal.call(gate.slots.acquire)  # another heavy request holds the only slot
        try:
            refused = client.post("/v1/jobs", json=heavy)
            assert refused.status_code == 503 and refused.headers["retry-after"] == "2", refused.text
            assert "DEA_HEAVY_REQUESTS" in refused.json()["detail"]
            assert client.post("/v1/jobs", json=small).status_code == 202
        finally:
            client.portal.call(gate.release)
        assert client.post("/v1/jobs", json=heavy).status_code == 202
        assert client.get("/v1/jobs").json()["items"].__len__() == 2  # the refused one stored nothing


def test_a_result_deleted_while_it_is_sent_ends_its_stream_short_with_a_warning(tmp_path, caplog):
    """The result is read a piece at a time, so a job deleted mid-download has no more
    pieces: the stream ends short of its Content-Length (the client sees a cut body, not
    a wrong one) and the log says why, without a traceback."""
    import sqlite3

    from service.core.migrate import upgrade
    from service.core.settings import Settings

    url = f"sqlite:///{tmp_path / 'cut.sqlite3'}"
    settings = Settings(database_url=url, auth_mode="keyless")
    upgrade(settings)
    job_id = store_large_result(url, 4)
    with TestClient(create_app(settings)) as client:
        with client.stream("GET", f"/v1/jobs/{job_id}/result", headers={"accept-encoding": "gzip"}) as answer:
            pieces = answer.iter_raw()
            received = len(next(pieces))
            with sqlite3.connect(tmp_path / "cut.sqlite3") as connection:
                connection.execute("DELETE FROM jobs")
            received += sum(len(piece) for piece in pieces)
            assert received < int(answer.headers["content-length"])
    cut = [r for r in caplog.records if "went away while it was being sent" in r.getMessage()]
    assert len(cut) == 1 and cut[0].exc_info is None
