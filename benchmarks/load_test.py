"""Bounded load test on loopback: 2,000 jobs from 20 concurrent clients against a real
`dea serve` (2 workers), while other clients keep reading job status and results.

Checks and prints: every job succeeds exactly once (attempts == 1), no 5xx answer, the
resident memory (VmRSS) of each of the server's processes (the API, its 2 workers, their
compute processes) sampled through the run, throughput, and latency percentiles of
submissions and reads. Every loop is bounded in count and time, and only 127.0.0.1 is
contacted. ``tests/service/test_load.py`` runs it in the suite.

Usage: ``python benchmarks/load_test.py [--jobs 2000] [--clients 20] [--readers 4] [--database-url URL]``
(PostgreSQL: its tables ``jobs``, ``workers``, ``api_keys``, ``alembic_version`` must not hold
another run's rows; the default is a new SQLite file.)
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
from dataclasses import dataclass, field

import httpx

sys.path.insert(0, os.path.dirname(__file__))
import doc_writer
from bench_service import JOB, _children, _descendants, process_rss_mb, start_serve

#: Memory is "flat" when no process's RSS in the second half of the run exceeds its peak
#: in the first half by more than this fraction plus FLAT_SLACK_MB (allocator noise).
FLAT_FRACTION = 0.10
FLAT_SLACK_MB = 15.0


def percentile(values: list[float], q: float) -> float:
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, int(q * len(ordered)))] if ordered else float("nan")


@dataclass
class LoadReport:
    jobs: int
    clients: int
    readers: int
    database: str
    submitted_s: float = 0.0
    total_s: float = 0.0
    succeeded_once: int = 0
    server_errors: list[str] = field(default_factory=list)
    submit_ms: list[float] = field(default_factory=list)
    read_ms: list[float] = field(default_factory=list)
    #: pid -> [(seconds since start, RSS MB)], sampled every second.
    rss: dict[int, list[tuple[float, float]]] = field(default_factory=dict)
    roles: dict[int, str] = field(default_factory=dict)

    def growth_mb(self) -> dict[str, tuple[float, float]]:
        """Per process: (peak RSS in the first half of the run, peak in the second half), MB."""
        half = self.total_s / 2
        out = {}
        for pid, samples in self.rss.items():
            first = [mb for t, mb in samples if t <= half]
            second = [mb for t, mb in samples if t > half]
            if first and second:
                out[f"{self.roles[pid]} {pid}"] = (max(first), max(second))
        return out

    def memory_flat(self) -> bool:
        return all(late <= early * (1 + FLAT_FRACTION) + FLAT_SLACK_MB for early, late in self.growth_mb().values())

    def ok(self) -> bool:
        return self.succeeded_once == self.jobs and not self.server_errors and self.memory_flat()

    def lines(self) -> list[str]:
        throughput = self.jobs / self.total_s if self.total_s else float("nan")
        out = [
            f"{self.jobs} jobs from {self.clients} clients ({self.readers} readers alongside), "
            f"database {self.database}",
            f"  submitted in {self.submitted_s:.1f} s, all finished in {self.total_s:.1f} s: {throughput:.1f} jobs/s",
            f"  succeeded exactly once: {self.succeeded_once} of {self.jobs}; "
            f"server errors (5xx): {len(self.server_errors)}",
            f"  submit latency p50 {statistics.median(self.submit_ms):.1f} ms, "
            f"p95 {percentile(self.submit_ms, 0.95):.1f} ms, p99 {percentile(self.submit_ms, 0.99):.1f} ms",
            f"  read latency   p50 {statistics.median(self.read_ms):.1f} ms, "
            f"p95 {percentile(self.read_ms, 0.95):.1f} ms, p99 {percentile(self.read_ms, 0.99):.1f} ms "
            f"({len(self.read_ms)} reads)",
            "  RSS peak, first half -> second half of the run (MB): "
            + ", ".join(f"{name} {a:.0f} -> {b:.0f}" for name, (a, b) in self.growth_mb().items()),
            f"  memory flat (second half within {FLAT_FRACTION:.0%} + {FLAT_SLACK_MB:.0f} MB of the first): "
            f"{'yes' if self.memory_flat() else 'NO'}",
        ]
        return out


def run_load(
    jobs: int = 2000,
    clients: int = 20,
    readers: int = 4,
    database_url: str | None = None,
    deadline_seconds: float = 600.0,
    folder: str | None = None,
) -> LoadReport:
    """Start `dea serve`, put the load on it, stop it; the report of what was seen."""
    folder = folder or tempfile.mkdtemp()
    url = database_url or f"sqlite:///{folder}/load.sqlite3"
    report = LoadReport(jobs, clients, readers, url.split(":", 1)[0])
    server, base = start_serve(url, folder)
    ids: list[str] = []
    lock = threading.Lock()
    stop = threading.Event()
    t0 = time.perf_counter()

    def sample() -> None:
        while not stop.is_set():
            children = _descendants(server.pid)
            workers = set(_children(server.pid))
            for pid in [server.pid, *children]:
                mb = process_rss_mb(pid)
                if mb is not None:
                    report.roles.setdefault(
                        pid, "api" if pid == server.pid else "worker" if pid in workers else "compute"
                    )
                    report.rss.setdefault(pid, []).append((time.perf_counter() - t0, mb))
            stop.wait(1.0)

    def submitter(count: int) -> None:
        with httpx.Client(base_url=base, timeout=60) as client:
            for _ in range(count):
                started = time.perf_counter()
                response = client.post("/v1/jobs", json=JOB)
                with lock:
                    report.submit_ms.append((time.perf_counter() - started) * 1e3)
                    if response.status_code >= 500:
                        report.server_errors.append(f"POST {response.status_code}")
                    elif response.status_code == 202:
                        ids.append(response.json()["id"])

    def reader(seed: int) -> None:
        rng = random.Random(seed)
        with httpx.Client(base_url=base, timeout=60) as client:
            while not stop.is_set():
                with lock:
                    pick = rng.choice(ids) if ids else None
                if pick is None:
                    time.sleep(0.01)
                    continue
                path = f"/v1/jobs/{pick}" + ("/result" if rng.random() < 0.3 else "")
                started = time.perf_counter()
                response = client.get(path)
                with lock:
                    report.read_ms.append((time.perf_counter() - started) * 1e3)
                    if response.status_code >= 500:
                        report.server_errors.append(f"GET {path} {response.status_code}")

    try:
        threads = [threading.Thread(target=sample, daemon=True)]
        threads += [threading.Thread(target=reader, args=(k,), daemon=True) for k in range(readers)]
        for thread in threads:
            thread.start()
        per_client = [jobs // clients + (k < jobs % clients) for k in range(clients)]
        submitters = [threading.Thread(target=submitter, args=(n,)) for n in per_client]
        for thread in submitters:
            thread.start()
        for thread in submitters:
            thread.join()
        report.submitted_s = time.perf_counter() - t0
        deadline = time.monotonic() + deadline_seconds
        with httpx.Client(base_url=base, timeout=60) as client:
            pending = set(ids)
            while pending and time.monotonic() < deadline:
                pending -= _succeeded_ids(client, deadline)
                if pending:
                    time.sleep(0.2)
            report.total_s = time.perf_counter() - t0
            stop.set()
            finished = [client.get(f"/v1/jobs/{j}").json() for j in ids]
        report.succeeded_once = sum(1 for j in finished if j["status"] == "succeeded" and j["attempts"] == 1)
    finally:
        stop.set()
        server.terminate()
        server.wait(30)
    return report


def _succeeded_ids(client: httpx.Client, deadline: float) -> set[str]:
    done: set[str] = set()
    cursor = None
    while time.monotonic() < deadline:
        params = {"status": "succeeded", "limit": 500} | ({"cursor": cursor} if cursor else {})
        page = client.get("/v1/jobs", params=params).json()
        done |= {j["id"] for j in page["items"]}
        cursor = page["next_cursor"]
        if not cursor:
            break
    return done


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--jobs", type=int, default=2000)
    parser.add_argument("--clients", type=int, default=20)
    parser.add_argument("--readers", type=int, default=4)
    parser.add_argument("--database-url")
    parser.add_argument("--deadline-seconds", type=float, default=600)
    parser.add_argument("--write-docs", action="store_true", help=doc_writer.HELP)
    args = parser.parse_args()
    doc_writer.record(args.write_docs, __file__)
    folder = tempfile.mkdtemp()
    report = run_load(args.jobs, args.clients, args.readers, args.database_url, args.deadline_seconds, folder)
    print(f"(server log: {folder}/serve.log)")
    print("\n".join(report.lines()))
    return 0 if report.ok() else 1


if __name__ == "__main__":
    sys.exit(doc_writer.run(main))
