"""Bounded load test on loopback: 2,000 jobs from 20 concurrent clients against a real
`dea serve` (2 workers), while other clients keep reading job status and results.

Checks and prints: every job succeeds exactly once (attempts == 1), no 5xx answer, the
server's RSS (API, workers and their compute processes) early and late in the run
(memory flat), throughput, and latency percentiles of submissions and reads. Every loop
is bounded in count and time, and only 127.0.0.1 is contacted.

Usage: ``python benchmarks/load_test.py [--jobs 2000] [--clients 20] [--database-url URL]``
"""

from __future__ import annotations

import argparse
import os
import random
import statistics
import sys
import tempfile
import threading
import time

import httpx

sys.path.insert(0, os.path.dirname(__file__))
from bench_service import JOB, _rss_mb, start_serve


def percentile(values: list[float], q: float) -> float:
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, int(q * len(ordered)))] if ordered else float("nan")


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--jobs", type=int, default=2000)
    parser.add_argument("--clients", type=int, default=20)
    parser.add_argument("--readers", type=int, default=4)
    parser.add_argument("--database-url")
    parser.add_argument("--deadline-seconds", type=float, default=600)
    args = parser.parse_args()
    folder = tempfile.mkdtemp()
    url = args.database_url or f"sqlite:///{folder}/load.sqlite3"
    server, base = start_serve(url, folder)
    ids: list[str] = []
    submit_ms: list[float] = []
    read_ms: list[float] = []
    server_errors: list[str] = []
    lock = threading.Lock()
    stop = threading.Event()
    try:
        rss_start = _rss_mb(server.pid, "VmRSS")
        per_client = args.jobs // args.clients

        def submitter() -> None:
            with httpx.Client(base_url=base, timeout=30) as client:
                for _ in range(per_client):
                    t0 = time.perf_counter()
                    response = client.post("/v1/jobs", json=JOB)
                    with lock:
                        submit_ms.append((time.perf_counter() - t0) * 1e3)
                        if response.status_code >= 500:
                            server_errors.append(f"POST {response.status_code}")
                        else:
                            ids.append(response.json()["id"])

        def reader() -> None:
            rng = random.Random(1)
            with httpx.Client(base_url=base, timeout=30) as client:
                while not stop.is_set():
                    with lock:
                        pick = rng.choice(ids) if ids else None
                    if pick is None:
                        time.sleep(0.01)
                        continue
                    path = f"/v1/jobs/{pick}" + ("/result" if rng.random() < 0.3 else "")
                    t0 = time.perf_counter()
                    response = client.get(path)
                    with lock:
                        read_ms.append((time.perf_counter() - t0) * 1e3)
                        if response.status_code >= 500:
                            server_errors.append(f"GET {response.status_code}")

        t0 = time.perf_counter()
        readers = [threading.Thread(target=reader, daemon=True) for _ in range(args.readers)]
        for r in readers:
            r.start()
        submitters = [threading.Thread(target=submitter) for _ in range(args.clients)]
        for s in submitters:
            s.start()
        for s in submitters:
            s.join()
        submitted = time.perf_counter() - t0
        rss_mid = _rss_mb(server.pid, "VmRSS")
        deadline = time.monotonic() + args.deadline_seconds
        with httpx.Client(base_url=base, timeout=30) as client:
            pending = set(ids)
            while pending and time.monotonic() < deadline:
                page = client.get("/v1/jobs", params={"status": "succeeded", "limit": 500}).json()
                cursor = page["next_cursor"]
                done = {j["id"] for j in page["items"]}
                while cursor and time.monotonic() < deadline:
                    page = client.get("/v1/jobs", params={"status": "succeeded", "limit": 500, "cursor": cursor}).json()
                    done |= {j["id"] for j in page["items"]}
                    cursor = page["next_cursor"]
                pending -= done
                if pending:
                    time.sleep(0.2)
            total = time.perf_counter() - t0
            stop.set()
            jobs = [client.get(f"/v1/jobs/{j}").json() for j in ids]
        rss_end = _rss_mb(server.pid, "VmRSS")
    finally:
        stop.set()
        server.terminate()
        server.wait(30)
    once = sum(1 for j in jobs if j["status"] == "succeeded" and j["attempts"] == 1)
    print(
        f"{len(ids)} jobs from {args.clients} clients ({args.readers} readers alongside), database "
        f"{url.split(':', 1)[0]}"
    )
    print(f"  submitted in {submitted:.1f} s, all finished in {total:.1f} s: {len(ids) / total:.0f} jobs/s")
    print(f"  succeeded exactly once: {once} of {len(ids)}; server errors (5xx): {len(server_errors)}")
    print(
        f"  submit latency p50 {statistics.median(submit_ms):.1f} ms, p95 {percentile(submit_ms, 0.95):.1f} ms, "
        f"p99 {percentile(submit_ms, 0.99):.1f} ms"
    )
    print(
        f"  read latency   p50 {statistics.median(read_ms):.1f} ms, p95 {percentile(read_ms, 0.95):.1f} ms, "
        f"p99 {percentile(read_ms, 0.99):.1f} ms ({len(read_ms)} reads)"
    )
    print(
        f"  server RSS (current): {rss_start:.0f} MB when ready, {rss_mid:.0f} MB after submitting, "
        f"{rss_end:.0f} MB at the end"
    )
    return 0 if once == len(ids) == args.jobs and not server_errors else 1


if __name__ == "__main__":
    sys.exit(main())
