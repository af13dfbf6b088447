"""The container image, built and run for real (issue 10): a bookworm base made by
debootstrap, a host wheelhouse, ``docker build --network none`` (benchmarks/image_build.py).
The running container: ready, computing the bundled example as the engine does here, as a
non-root user, keeping its jobs across a restart in its volume, and `dea keys create`
works through `docker run`. The image's size is printed (``-s``) and asserted sane.

Needs a Docker daemon: `.ci/run` installs docker.io and starts dockerd (vfs, no bridge;
containers on ``--network host``, bound to a loopback port). Without one, this FAILS and
says how to start it; it does not skip."""

import json
import sys
import time
import uuid
from pathlib import Path

import httpx
import pytest

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "benchmarks"))

from image_build import build, daemon_problem, docker, logs  # noqa: E402

from dea_engine import run  # noqa: E402
from tests.service.conftest import assert_results_close  # noqa: E402
from tests.service.live import free_port  # noqa: E402

HIP = json.loads((ROOT / "examples" / "typical_hip_radiograph.json").read_text())


@pytest.fixture(scope="module")
def image():
    problem = daemon_problem()
    if problem:
        pytest.fail(problem)
    tag = f"dea:test-{uuid.uuid4().hex[:8]}"
    report = build(tag, {})
    print(
        f"\nimage {tag}: {report['size_mb']:.0f} MB; "
        + ", ".join(f"{k} {v:.0f} s" for k, v in report["timings_s"].items())
    )
    yield report
    docker("rmi", "-f", tag, check=False)


def _wait_ready(base: str, cid: str, workers: int = 2, timeout: float = 90.0) -> dict:
    """The readiness once ``workers`` workers beat: ``/readyz`` says ready at the first
    one, and the second starts a moment later (CI once read 1 here)."""
    deadline = time.monotonic() + timeout
    ready = None
    while time.monotonic() < deadline:
        try:
            ready = httpx.get(f"{base}/readyz", timeout=2)
            if ready.status_code == 200 and ready.json()["live_workers"] >= workers:
                return ready.json()
        except httpx.TransportError:
            pass
        time.sleep(0.3)
    last = ready.json() if ready is not None else None
    pytest.fail(f"the container never had {workers} live workers (last /readyz: {last}): {logs(cid)[-3000:]}")


def _wait_job(base: str, key: str, job_id: str, timeout: float = 120.0) -> dict:
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        job = httpx.get(f"{base}/v1/jobs/{job_id}", headers={"Authorization": f"Bearer {key}"}, timeout=10).json()
        if job["status"] not in ("queued", "running"):
            return job
        time.sleep(0.2)
    raise AssertionError(f"job {job_id} never finished: {job}")


@pytest.mark.soak
def test_the_image_builds_offline_and_runs_the_service(image):
    tag = image["tag"]
    # The base and the venv, nothing of this machine: 1,698 MB measured, of which MKL and
    # its OpenMP (for the FE twin's PARDISO) are about 1,000 MB; 676 MB before them.
    assert 100 < image["size_mb"] < 2600, image
    volume = f"dea-test-{uuid.uuid4().hex[:8]}"
    port = free_port()
    cid = None
    try:
        # `dea keys create` through `docker run`, into the volume the service will use
        key = docker("run", "--rm", "--network", "none", "-v", f"{volume}:/data", tag, "dea", "keys", "create", "ci")
        assert key.startswith("dea_"), key
        auth = {"Authorization": f"Bearer {key}"}
        cid = docker(
            "run",
            "-d",
            "--network",
            "host",
            "-e",
            "DEA_HOST=127.0.0.1",
            "-e",
            f"DEA_PORT={port}",
            "-v",
            f"{volume}:/data",
            tag,
        )
        base = f"http://127.0.0.1:{port}"
        ready = _wait_ready(base, cid)
        assert ready == {
            "status": "ready",
            "database": True,
            "migrations_at_head": True,
            "live_workers": 2,
            "auth": "keys",
        }
        assert httpx.get(f"{base}/v1/jobs", timeout=10).status_code == 401  # keys are needed
        # not root: the service's processes run as the image's user
        uids = docker("exec", cid, "sh", "-c", "grep '^Uid:' /proc/[0-9]*/status | awk '{print $2}' | sort -u")
        assert set(uids.split()) == {"10001"}, uids
        assert docker("image", "inspect", "--format", "{{.Config.User}}", tag) == "10001:10001"
        # the bundled example, computed inside, equals the engine's result here
        job_id = httpx.post(f"{base}/v1/jobs", json=HIP, headers=auth, timeout=30).json()["id"]
        assert _wait_job(base, key, job_id)["status"] == "succeeded"
        inside = httpx.get(f"{base}/v1/jobs/{job_id}/result", headers=auth, timeout=60).json()
        assert_results_close(inside, json.loads(json.dumps(run(HIP))), rel=1e-7, abs_=1e-9)
        # the finite-element twin runs inside too, on MKL's PARDISO
        twin = {**HIP, "loads": {**HIP["loads"], "frames": "peak"}, "mesh": {"element_area_mm2": 6.0}}
        twin_id = httpx.post(f"{base}/v1/jobs", json=twin | {"cross_check": {"method": "fe"}}, headers=auth, timeout=30)
        assert _wait_job(base, key, twin_id.json()["id"])["status"] == "succeeded"
        fe = httpx.get(f"{base}/v1/jobs/{twin_id.json()['id']}/result", headers=auth, timeout=60).json()["cross_check"]
        assert fe["status"] == "converged" and fe["linear_solver"] == "pardiso", fe["message"]
        # a restart keeps the jobs in the volume, and one queued across it still finishes
        queued = httpx.post(f"{base}/v1/jobs", json=HIP, headers=auth, timeout=30).json()["id"]
        docker("restart", "-t", "20", cid, timeout=120)
        _wait_ready(base, cid)
        assert _wait_job(base, key, queued)["status"] == "succeeded"
        again = httpx.get(f"{base}/v1/jobs/{job_id}/result", headers=auth, timeout=60).json()
        assert again == inside
        output = logs(cid)
        assert "Application startup complete" in output  # the log is read, both streams
        assert "Traceback" not in output and "Permission denied" not in output, output[-3000:]
    finally:
        if cid:
            docker("rm", "-f", cid, check=False)
        docker("volume", "rm", "-f", volume, check=False)
