"""Operations: a database that does not answer gives 503 problems, /metrics, dea prune."""

import subprocess
import sys
import time

from fastapi.testclient import TestClient
from sqlalchemy import event, update
from sqlalchemy.exc import OperationalError

from service.api.app import create_app
from service.core.db import make_engine
from service.core.models import Job
from service.core.settings import Settings
from service.queue.worker import JobWorker

SMALL = {
    "analysis": "hip_contact",
    "geometry": {"kind": "spherical_cap", "radius_mm": 25.0},
    "mesh": {"element_area_mm2": 8.0},
    "loads": {"cases": [{"label": "a", "force_n": [0, 1000, 0]}]},
}


def test_unreachable_database_is_a_503_problem_not_a_traceback():
    settings = Settings(database_url="postgresql+psycopg://postgres@127.0.0.1:1/test")  # nothing listens on port 1
    with TestClient(create_app(settings), raise_server_exceptions=False) as client:
        response = client.post("/v1/jobs", json=SMALL)
        assert response.status_code == 503 and response.headers["retry-after"] == "2"
        assert response.headers["content-type"] == "application/problem+json"
        assert "Traceback" not in response.text
        assert client.get("/v1/jobs/abc").status_code == 503
        assert client.get("/healthz").status_code == 200  # the process itself is alive
        assert client.get("/readyz").status_code == 503


def test_a_job_is_accepted_only_once_it_is_committed(settings):
    """202 means stored: when the commit fails (the server went away at that instant), the
    answer is a 503 problem, and no job exists. A commit after the response was sent would
    tell the client its job was taken and then lose it."""

    def connection_lost(_connection):
        raise OperationalError("COMMIT", {}, ConnectionError("server closed the connection unexpectedly"))

    with TestClient(create_app(settings), raise_server_exceptions=False) as client:
        event.listen(client.app.state.engine, "commit", connection_lost)
        try:
            refused = client.post("/v1/jobs", json=SMALL)
        finally:
            event.remove(client.app.state.engine, "commit", connection_lost)
        assert refused.status_code == 503, refused.text
        assert refused.headers["content-type"] == "application/problem+json"
        assert client.get("/v1/jobs").json()["items"] == []
        accepted = client.post("/v1/jobs", json=SMALL)  # and the next one is stored
        assert accepted.status_code == 202
        assert [j["id"] for j in client.get("/v1/jobs").json()["items"]] == [accepted.json()["id"]]


def test_metrics_in_prometheus_format(settings):
    with TestClient(create_app(settings)) as client:
        for _ in range(3):
            client.post("/v1/jobs", json=SMALL)
        JobWorker(settings, "w").run_once()
        text = client.get("/metrics").text
    assert "dea_queue_depth 2" in text and 'dea_jobs{status="succeeded"} 1' in text
    assert 'dea_job_duration_seconds_bucket{le="+Inf"} 1' in text and "dea_job_duration_seconds_count 1" in text
    assert "# TYPE dea_job_duration_seconds histogram" in text


def test_metrics_histogram_counts_each_duration_in_its_buckets(settings):
    """Durations set by hand (0.07, 0.3, 0.3, 4 and 400 s): cumulative buckets, sum and count."""
    with TestClient(create_app(settings)) as client:
        ids = [client.post("/v1/jobs", json=SMALL).json()["id"] for _ in range(6)]
        engine = make_engine(settings.database_url)
        with engine.begin() as connection:
            for job_id, seconds in zip(ids, [0.07, 0.3, 0.3, 4.0, 400.0], strict=False):
                connection.execute(
                    update(Job)
                    .where(Job.id == job_id)
                    .values(status="succeeded", started_at=1000.0, finished_at=1000.0 + seconds)
                )
        engine.dispose()
        text = client.get("/metrics").text
    buckets = {
        line.split('le="')[1].split('"')[0]: int(line.split()[-1])
        for line in text.splitlines()
        if line.startswith("dea_job_duration_seconds_bucket")
    }
    assert buckets == {
        "0.05": 0, "0.1": 1, "0.25": 1, "0.5": 3, "1": 3, "2.5": 3, "5": 4,
        "10": 4, "30": 4, "60": 4, "300": 4, "+Inf": 5,
    }  # fmt: skip
    assert "dea_job_duration_seconds_count 5" in text
    total = float(
        next(line for line in text.splitlines() if line.startswith("dea_job_duration_seconds_sum")).split()[1]
    )
    assert abs(total - 404.67) < 1e-6
    assert "dea_queue_depth 1" in text


def test_prune_deletes_only_old_finished_jobs(settings):
    with TestClient(create_app(settings)) as client:
        ids = [client.post("/v1/jobs", json=SMALL).json()["id"] for _ in range(3)]
        worker = JobWorker(settings, "w")
        worker.run_once()
        worker.run_once()
        engine = make_engine(settings.database_url)
        with engine.begin() as connection:  # one finished job is 40 days old
            connection.execute(
                update(Job)
                .where(Job.status == "succeeded")
                .where(Job.id == ids[0])
                .values(finished_at=time.time() - 40 * 86400)
            )
        done = subprocess.run(
            [
                sys.executable,
                "-m",
                "service.cli",
                "prune",
                "--older-than",
                "30d",
                "--database-url",
                settings.database_url,
            ],
            capture_output=True,
            text=True,
            timeout=120,
        )
        assert done.returncode == 0, done.stderr
        assert "deleted 1 finished jobs" in done.stdout
        statuses = {j: client.get(f"/v1/jobs/{j}").status_code for j in ids}
    assert statuses == {ids[0]: 404, ids[1]: 200, ids[2]: 200}
    bad = subprocess.run(
        [
            sys.executable,
            "-m",
            "service.cli",
            "prune",
            "--older-than",
            "soon",
            "--database-url",
            settings.database_url,
        ],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert bad.returncode == 2 and "--older-than" in bad.stderr


def test_json_logs_carry_job_ids_and_never_request_bodies(live_server):
    import json

    import httpx

    server = live_server(log_format="json")
    base = server.base
    secret = {**SMALL, "loads": {"cases": [{"label": "PatientSmithLeftHip", "force_n": [0, 1000, 0]}]}}
    job_id = httpx.post(f"{base}/v1/jobs", json=secret, headers={"Patient-Ref": "P-7"}).json()["id"]
    for _ in range(300):
        if httpx.get(f"{base}/v1/jobs/{job_id}").json()["status"] == "succeeded":
            break
        time.sleep(0.02)
    assert httpx.get(f"{base}/v1/jobs", params={"patient_ref": "P-7"}).json()["items"][0]["id"] == job_id
    time.sleep(0.3)
    server.stop()
    log_file = server.log_path
    lines = [line for line in log_file.read_text().splitlines() if line.strip()]
    entries = []
    for line in lines:  # every line is a JSON object
        try:
            entries.append(json.loads(line))
        except ValueError:
            raise AssertionError(f"a log line that is not JSON: {line!r} in\n{chr(10).join(lines)}") from None
    mine = [e for e in entries if e.get("job_id") == job_id]
    assert {e["status"] for e in mine} >= {"running", "succeeded"} and all(e.get("worker_id") for e in mine)
    text = log_file.read_text()
    assert "PatientSmithLeftHip" not in text and "spherical_cap" not in text  # no request bodies
    assert "P-7" not in text and "GET /v1/jobs?\\u2026 HTTP/1.1" in text  # nor patient refs in queries


def test_a_briefly_locked_database_gives_503_then_recovers_by_itself(tmp_path):
    """SQLite locked by another writer: a request waits its timeout, answers 503 with a
    problem body, and works again once the lock is gone; a worker retries by itself."""
    import sqlite3
    import threading

    from service.core.migrate import upgrade

    path = tmp_path / "dea.sqlite3"
    settings = Settings(database_url=f"sqlite:///{path}", database_timeout_seconds=0.3)
    upgrade(settings)
    with TestClient(create_app(settings)) as client:
        job_id = client.post("/v1/jobs", json=SMALL).json()["id"]
        locker = sqlite3.connect(path, isolation_level=None)
        locker.execute("BEGIN IMMEDIATE")  # another writer holds the lock
        locked = client.post("/v1/jobs", json=SMALL)
        assert locked.status_code == 503 and locked.headers["retry-after"] == "2"
        assert locked.headers["content-type"] == "application/problem+json"
        assert client.get(f"/v1/jobs/{job_id}").status_code == 200  # reads go on (WAL)

        worker = JobWorker(settings, "w")
        stop = threading.Event()
        thread = threading.Thread(target=worker.run_forever, args=(stop,), daemon=True)
        thread.start()
        time.sleep(1.0)  # the worker's claims fail meanwhile; it logs and waits
        assert client.get(f"/v1/jobs/{job_id}").json()["status"] == "queued"
        locker.execute("COMMIT")
        locker.close()
        assert client.post("/v1/jobs", json=SMALL).status_code == 202  # recovered by itself
        for _ in range(200):
            if client.get(f"/v1/jobs/{job_id}").json()["status"] == "succeeded":
                break
            time.sleep(0.05)
        stop.set()
        thread.join(10)
        worker.computer.kill()
        assert client.get(f"/v1/jobs/{job_id}").json()["status"] == "succeeded"
