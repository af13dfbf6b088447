"""A study that is accepted finishes, and its retry resumes from the variants already
solved (issue 22, finding 4), with a real `dea serve`, a real worker killed mid-study
and the worker the supervisor starts in its place. *Old*: the retry started from zero
(the issue's layer study: three attempts of 15 minutes, each from the start)."""

import copy
import json
import os
import signal
import subprocess
import time
from pathlib import Path

import httpx
import pytest

from dea_engine import run
from tests.service.conftest import POSTGRES_URL, assert_results_close, reset_postgres
from tests.service.live import LiveServer
from tests.service.test_end_to_end import wait_for

PLAN = json.loads((Path(__file__).resolve().parents[2] / "examples" / "pao_plan.json").read_text())


def _worker_pids(server: LiveServer) -> list[int]:
    children = subprocess.run(["pgrep", "-P", str(server.process.pid)], capture_output=True, text=True).stdout.split()
    return [int(pid) for pid in children if b"spawn_main" in Path(f"/proc/{pid}/cmdline").read_bytes()]


@pytest.mark.soak  # a worker killed mid-study on two live servers: in .ci/run (about 50 s for both)
@pytest.mark.parametrize("backend", ["sqlite", "postgresql"])
def test_a_study_whose_worker_is_killed_resumes_from_its_checkpoint(tmp_path, backend):
    url = f"sqlite:///{tmp_path / 'r.sqlite3'}" if backend == "sqlite" else POSTGRES_URL
    if backend == "postgresql":
        reset_postgres(url)
    study = copy.deepcopy(PLAN)
    study["vary"] = [
        {"path": "geometry.correction.lateral_deg", "values": list(range(0, 40, 1))},
        {"path": "geometry.correction.anterior_deg", "values": list(range(0, 45, 5))},
    ]  # 360 variants of the 101-frame cycle: 8 s or more of one worker. (120 took 2.7 s
    # in CI on 2026-12-22 and ended before the kill below: its worker was killed idle.)
    variants = 40 * 9
    server = LiveServer.start(tmp_path, url, workers=1, auth_mode="keyless", lease_seconds=2)
    try:
        job_id = httpx.post(f"{server.base}/v1/jobs", json=study).json()["id"]
        deadline = time.monotonic() + 60
        while httpx.get(f"{server.base}/v1/jobs/{job_id}").json()["progress"]["done"] < 15:
            assert time.monotonic() < deadline, "the study did not get going"
            time.sleep(0.05)
        # Its rows reach the job at the worker's next lease renewal (every second), and the
        # child writes them at most every CHECKPOINT_SECONDS: 2 s on, the 15 are stored.
        time.sleep(2.0)
        status = httpx.get(f"{server.base}/v1/jobs/{job_id}").json()["status"]
        assert status == "running", f"the study was {status} before its worker was killed: it is too short"
        (worker,) = _worker_pids(server)
        os.kill(worker, signal.SIGKILL)  # its compute process follows it within a second
        job = wait_for(server.base, job_id, timeout=180)
        log = server.log()
    finally:
        server.stop()
    assert job["status"] == "succeeded" and job["attempts"] == 2, job
    resumed = [line for line in log.splitlines() if f"job {job_id} resumes from" in line]
    assert len(resumed) == 1, log[-3000:]
    kept = int(resumed[0].split("resumes from ")[1].split()[0])
    assert 15 <= kept < variants, resumed  # the rows solved before the kill were kept, not solved again
    # The resumed result is the study's result: the same as a run from the start.
    fresh = run(copy.deepcopy(study))
    stored = _stored_result(url, job_id)
    assert_results_close(stored, fresh)


def _stored_result(url: str, job_id: str) -> dict:
    from sqlalchemy import create_engine, select

    from service.core.models import Job
    from service.core.store import unpack

    engine = create_engine(url)
    try:
        with engine.connect() as connection:
            return unpack(connection.execute(select(Job.result_gz).where(Job.id == job_id)).scalar_one())
    finally:
        engine.dispose()
