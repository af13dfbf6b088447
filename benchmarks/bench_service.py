"""Service benchmark: a real `dea serve` (uvicorn + 2 workers) on loopback, SQLite and PostgreSQL.

For each database it prints:

* submit-to-result latency of a one-frame job: POST, poll the job every 2 ms until it
  has succeeded, GET the result; the median (p50) and p90 over ``--latency-jobs`` jobs
  sent one at a time;
* throughput: ``--jobs`` one-frame jobs submitted by 4 client threads, then the time
  until the last succeeded (jobs per second through the 2 workers);
* the server's peak RSS (API process and workers, MB).

The one-frame job is a congruent hemisphere, 2 mm² elements (1,963 springs).
Usage: ``python benchmarks/bench_service.py [--jobs 500] [--latency-jobs 50] [--skip-postgres]``
PostgreSQL: DEA_BENCH_POSTGRES_URL (default postgresql+psycopg://postgres@127.0.0.1:5432/test; its
tables ``jobs``, ``workers`` and ``alembic_version`` are dropped first).
"""

from __future__ import annotations

import argparse
import concurrent.futures
import os
import socket
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import doc_writer
import httpx

from service.core.migrate import drop_service_tables

JOB = {
    "analysis": "hip_contact",
    "geometry": {"kind": "spherical_cap", "radius_mm": 25.0, "axis": [0, 1, 0], "half_angle_deg": 90},
    "mesh": {"element_area_mm2": 2.0},
    "loads": {"cases": [{"label": "axial", "force_n": [0, 2000, 0]}]},
}


def _port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _children(pid: int) -> list[int]:
    found = subprocess.run(["pgrep", "-P", str(pid)], capture_output=True, text=True).stdout.split()
    return [int(p) for p in found]


def _descendants(pid: int) -> list[int]:
    children = _children(pid)
    return children + [d for c in children for d in _descendants(c)]


def process_rss_mb(pid: int, field: str = "VmRSS") -> float | None:
    """One process's ``field`` from /proc (VmRSS current, VmHWM peak) in MB; None once it has gone."""
    try:
        for line in Path(f"/proc/{pid}/status").read_text().splitlines():
            if line.startswith(f"{field}:"):
                return int(line.split()[1]) / 1024
    except FileNotFoundError:
        pass
    return None


def _rss_mb(pid: int, field: str = "VmHWM") -> float:
    """RSS of the server and all its descendants (workers and their compute processes):
    the peak (VmHWM) by default, the current one with ``field="VmRSS"``."""
    return sum(process_rss_mb(p, field) or 0.0 for p in [pid, *_descendants(pid)])


#: A job of a few milliseconds that each worker solves once before the timing starts.
WARM_UP = {
    "analysis": "hip_contact",
    "geometry": {"kind": "spherical_cap", "radius_mm": 25.0, "axis": [0, 1, 0], "half_angle_deg": 90},
    "mesh": {"element_area_mm2": 8.0},
    "loads": {"cases": [{"label": "axial", "force_n": [0, 2000, 0]}]},
}


def submit_to_result(request: dict, workers: int, repeat: int, check, before=None) -> list[float]:
    """Seconds from ``POST /v1/jobs`` to the result read (polling every 20 ms), ``repeat``
    times, on a fresh keyless `dea serve` on SQLite with ``workers`` workers, each of
    them first warmed by a small job of its own (a service that is running, not one
    that is starting: a worker counts as live before its compute process has loaded
    the engine); ``check(result)`` asserts on each result; ``before()``, if given, runs
    before each timed submission (with the service idle). The server and its folder go
    afterwards."""
    import shutil

    folder = tempfile.mkdtemp(prefix="dea-bench-")
    server, base = start_serve(f"sqlite:///{folder}/dea.sqlite3", folder, workers=workers)
    times = []
    try:
        with httpx.Client(base_url=base, timeout=120) as client:
            for job_id in [client.post("/v1/jobs", json=WARM_UP).json()["id"] for _ in range(workers)]:
                _wait(client, job_id, 0.02)
            for _ in range(repeat):
                if before is not None:
                    before()
                t0 = time.perf_counter()
                job = client.post("/v1/jobs", json=request).json()
                while client.get(f"/v1/jobs/{job['id']}").json()["status"] in ("queued", "running"):
                    time.sleep(0.02)
                result = client.get(f"/v1/jobs/{job['id']}/result", headers={"accept-encoding": "gzip"})
                times.append(time.perf_counter() - t0)
                assert result.status_code == 200, result.text[:500]
                check(result.json())
    finally:
        server.terminate()
        server.wait(30)
        shutil.rmtree(folder, ignore_errors=True)
    return times


def start_serve(url: str, folder: str, workers: int = 2, **settings: str) -> tuple[subprocess.Popen, str]:
    """Start `dea serve` on a free loopback port with ``workers`` workers, keyless (loopback
    only) and with any more ``DEA_`` ``settings``; return the process and its base URL
    once every worker is live (at most 60 s)."""
    port = _port()
    env = os.environ | {
        "DEA_DATABASE_URL": url,
        "DEA_PORT": str(port),
        "DEA_WORKERS": str(workers),
        "DEA_AUTH_MODE": "keyless",
        **{f"DEA_{k.upper()}": v for k, v in settings.items()},
    }
    server = subprocess.Popen(
        [sys.executable, "-m", "service.cli", "serve"],
        env=env,
        cwd=folder,
        stdout=open(Path(folder) / "serve.log", "ab"),
        stderr=subprocess.STDOUT,
    )
    base = f"http://127.0.0.1:{port}"
    for _ in range(600):
        try:
            if httpx.get(f"{base}/readyz", timeout=1).json().get("live_workers") == workers or (
                workers == 0 and httpx.get(f"{base}/healthz", timeout=1).status_code == 200
            ):
                return server, base
        except (httpx.TransportError, ValueError):
            pass
        time.sleep(0.1)
    server.terminate()
    raise RuntimeError("dea serve did not become ready within 60 s")


def _wait(client: httpx.Client, job_id: str, poll: float) -> None:
    while client.get(f"/v1/jobs/{job_id}").json()["status"] != "succeeded":
        time.sleep(poll)


def bench(url: str, jobs: int, latency_jobs: int) -> None:
    with tempfile.TemporaryDirectory() as folder:
        server, base = start_serve(url, folder)
        try:
            with httpx.Client(base_url=base, timeout=30) as client:
                latencies = []
                for _ in range(latency_jobs):
                    t0 = time.perf_counter()
                    job_id = client.post("/v1/jobs", json=JOB).json()["id"]
                    _wait(client, job_id, 0.002)
                    client.get(f"/v1/jobs/{job_id}/result", headers={"Accept-Encoding": "gzip"})
                    latencies.append(time.perf_counter() - t0)
                t0 = time.perf_counter()

                def submit(_k: int) -> str:
                    return client.post("/v1/jobs", json=JOB).json()["id"]

                with concurrent.futures.ThreadPoolExecutor(4) as pool:
                    ids = list(pool.map(submit, range(jobs)))
                submitted = time.perf_counter() - t0
                for job_id in ids[::-1]:
                    _wait(client, job_id, 0.01)
                total = time.perf_counter() - t0
                statuses = {client.get(f"/v1/jobs/{j}").json()["status"] for j in ids}
            latencies.sort()
            kind = url.split(":", 1)[0]
            print(
                f"{kind:<22} latency p50 {statistics.median(latencies) * 1e3:6.1f} ms, "
                f"p90 {latencies[int(0.9 * len(latencies))] * 1e3:6.1f} ms ({latency_jobs} jobs one at a time)"
            )
            print(
                f"{'':<22} {jobs} jobs: submitted in {submitted:.2f} s, all done in {total:.2f} s "
                f"({jobs / total:.0f} jobs/s), statuses {sorted(statuses)}; peak RSS {_rss_mb(server.pid):.0f} MB"
            )
        finally:
            server.terminate()
            server.wait(30)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--jobs", type=int, default=500)
    parser.add_argument("--latency-jobs", type=int, default=50)
    parser.add_argument("--skip-postgres", action="store_true")
    parser.add_argument("--write-docs", action="store_true", help=doc_writer.HELP)
    args = parser.parse_args()
    doc_writer.record(args.write_docs, __file__)
    with tempfile.TemporaryDirectory() as folder:
        bench(f"sqlite:///{folder}/bench.sqlite3", args.jobs, args.latency_jobs)
    if not args.skip_postgres:
        url = os.environ.get("DEA_BENCH_POSTGRES_URL", "postgresql+psycopg://postgres@127.0.0.1:5432/test")
        drop_service_tables(url)
        bench(url, args.jobs, args.latency_jobs)


if __name__ == "__main__":
    doc_writer.run(main)
