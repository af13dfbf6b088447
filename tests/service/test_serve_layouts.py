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


def test_ctrl_c_stops_dea_serve_cleanly_whenever_it_comes(tmp_path):
    """Ctrl-C (SIGINT to the whole process group, as a terminal sends it), while `dea
    serve` is still importing and starting its workers and once it is serving: it ends
    with 130 and no traceback, and leaves no process. *Old* (issue 22, finding 5): a
    KeyboardInterrupt traceback from the server's imports, or from a worker's (spawned
    with the default SIGINT, before it sets its own)."""
    import os
    import signal

    from tests.service.live import LiveServer

    def default_sigint():  # a shell's background job inherits SIGINT ignored; a terminal's does not
        signal.signal(signal.SIGINT, signal.SIG_DFL)

    for moment in ("starting", "serving"):
        folder = tmp_path / moment
        folder.mkdir()
        server = LiveServer.start(
            folder,
            f"sqlite:///{folder / 'x.sqlite3'}",
            auth_mode="keyless",
            wait=moment == "serving",
            preexec_fn=default_sigint,
        )
        if moment == "starting":
            time.sleep(0.5)
        os.killpg(server.process.pid, signal.SIGINT)
        code = server.process.wait(30)
        deadline = time.monotonic() + 15  # its workers end after it, within their grace
        while (left := _group(server.process.pid)) and time.monotonic() < deadline:
            time.sleep(0.2)
        server.stop()
        log = server.log()
        assert "Traceback" not in log, f"{moment}: {log[-3000:]}"
        # 130 from dea's own handler; -SIGINT if the interrupt came as the interpreter was
        # already ending (Python then re-sends it to itself): both are the shell's "interrupted".
        assert code in (130, -signal.SIGINT), f"{moment}: exit {code}: {log[-2000:]}"
        assert left == "", f"{moment}: processes left: {left}"


def _group(pgid: int) -> str:
    return subprocess.run(["ps", "-o", "pid=,args=", "-g", str(pgid)], capture_output=True, text=True).stdout.strip()
