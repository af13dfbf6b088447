"""The layouts of `dea serve`, with real processes: stopping it stops its workers; the
API alone with workers elsewhere, sharing only PostgreSQL."""

import subprocess
import time
from pathlib import Path

import httpx

from tests.service.conftest import POSTGRES_URL, reset_postgres
from tests.service.test_end_to_end import HIP, wait_for


def test_stopping_dea_serve_stops_its_workers(live_server):
    """SIGTERM to `dea serve` ends its worker processes too; none is left claiming jobs."""
    import signal

    server = live_server()
    process = server.process
    children = subprocess.run(["pgrep", "-P", str(process.pid)], capture_output=True, text=True).stdout.split()
    assert len(children) >= 2
    workers = [pid for pid in children if b"spawn_main" in Path(f"/proc/{pid}/cmdline").read_bytes()]
    assert len(workers) == 2
    for pid in workers:  # spawned with one BLAS thread each
        assert b"OPENBLAS_NUM_THREADS=1" in Path(f"/proc/{pid}/environ").read_bytes().split(b"\0")
    process.send_signal(signal.SIGTERM)  # to dea serve alone, not to its process group
    process.wait(30)
    time.sleep(0.5)
    alive = [
        pid
        for pid in children
        if Path(f"/proc/{pid}").exists() and "zombie" not in Path(f"/proc/{pid}/status").read_text().lower()
    ]
    assert alive == [], f"workers outlived dea serve: {alive}"


def test_api_alone_and_workers_elsewhere_on_postgres(live_server):
    """The layout for many machines: `dea serve --workers 0` and a separate
    `dea worker --concurrency 2`, sharing only PostgreSQL."""
    reset_postgres(POSTGRES_URL)
    base = live_server(POSTGRES_URL, command=("serve", "--workers", "0"), workers=0).base
    ready = httpx.get(f"{base}/readyz", timeout=5)
    assert ready.status_code == 503 and ready.json()["live_workers"] == 0  # no workers yet: not ready
    job_id = httpx.post(f"{base}/v1/jobs", json=HIP).json()["id"]
    time.sleep(0.3)
    assert httpx.get(f"{base}/v1/jobs/{job_id}").json()["status"] == "queued"
    live_server(POSTGRES_URL, command=("worker", "--concurrency", "2"), wait=False)
    job = wait_for(base, job_id)
    assert job["status"] == "succeeded"
    for _ in range(100):  # the second worker may beat after the first finished the job
        if httpx.get(f"{base}/readyz").json()["live_workers"] == 2:
            break
        time.sleep(0.1)
    assert httpx.get(f"{base}/readyz").json() == {
        "status": "ready",
        "database": True,
        "migrations_at_head": True,
        "live_workers": 2,
        "auth": "keyless",
    }
