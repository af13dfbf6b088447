"""Chaos soak: 500 jobs through a real `dea serve` while a random worker or compute process
is SIGKILLed every few seconds, and the API (with it the supervisor of the workers) now
and then, then started again on the same database and port.

Clients submit with an Idempotency-Key each and retry through outages, as a front-end
should. At the end every job must have succeeded exactly once (one job per key, the job
count equals the submissions) with a whole result: each result is parsed and compared
with the engine's own result for its request. It prints the kills, the restarts, the
attempts per job and the verdict; exit 1 if any job is lost, failed, doubled or wrong.

Usage: ``python benchmarks/chaos_soak.py [--jobs 500] [--kill-every 3] [--api-every 25]
[--kills N] [--database sqlite|postgresql] [--seed 1]``
"""

from __future__ import annotations

import argparse
import collections
import json
import os
import random
import signal
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path

import doc_writer
import httpx
from bench_service import _children, _port
from sqlalchemy import create_engine, func, select, text

from dea_engine import run
from service.core.migrate import drop_service_tables

ROOT = Path(__file__).resolve().parents[1]
#: How long after the stop a worker or compute process may still be exiting (see main).
LEFT_GRACE_SECONDS = 20.0
#: How often a wait for the jobs says how many are left.
PROGRESS_SECONDS = 30.0
POSTGRES_URL = os.environ.get("DEA_BENCH_POSTGRES_URL", "postgresql+psycopg://postgres@127.0.0.1:5432/test")


def requests() -> list[dict]:
    """A few kinds of job: one frame at three sizes, and the typical hip's walking cycle."""
    cap = {"kind": "spherical_cap", "radius_mm": 25.0, "half_angle_deg": 90}
    one = [
        {
            "analysis": "hip_contact",
            "geometry": cap,
            "mesh": {"element_area_mm2": area},
            "loads": {"cases": [{"label": "axial", "force_n": [0, 2000, 0]}]},
        }
        for area in (8.0, 2.0, 0.5)
    ]
    return [*one, json.loads((ROOT / "examples" / "typical_hip_radiograph.json").read_text())]


def _cmdline(pid: int) -> bytes:
    try:
        return Path(f"/proc/{pid}/cmdline").read_bytes()
    except FileNotFoundError:
        return b""


def _spawned(pid: int) -> list[int]:
    """Children of ``pid`` that multiprocessing spawned (workers, compute processes), not its resource tracker."""
    return [child for child in _children(pid) if b"spawn_main" in _cmdline(child)]


class Service:
    """`dea serve` on a fixed port, restartable."""

    def __init__(self, url: str, folder: str, port: int):
        self.env = os.environ | {
            "DEA_DATABASE_URL": url,
            "DEA_PORT": str(port),
            "DEA_AUTH_MODE": "keyless",
            "DEA_LEASE_SECONDS": "3",
            "DEA_WORKER_HEARTBEAT_SECONDS": "0.5",
            "DEA_RETRY_BACKOFF_SECONDS": "0.2",
            "DEA_MAX_ATTEMPTS": "50",  # every kill costs its job an attempt
            "DEA_RATE_LIMIT_PER_MINUTE": "1000000",
        }
        self.folder, self.base = folder, f"http://127.0.0.1:{port}"
        self.process: subprocess.Popen | None = None

    def start(self) -> None:
        self.process = subprocess.Popen(
            [sys.executable, "-m", "service.cli", "serve"],
            env=self.env,
            cwd=self.folder,
            stdout=open(Path(self.folder) / "serve.log", "ab"),
            stderr=subprocess.STDOUT,
        )

    def stop(self) -> None:
        if self.process is not None:
            self.process.terminate()
            self.process.wait(30)


def chaos(
    service: Service, stop: threading.Event, kill_every: float, api_every: float, budget: float, rng, kills, seen
) -> None:
    """Kill a worker or compute process every ``kill_every`` s (on average), the API every
    ``api_every`` s, until ``stop`` or ``budget`` kills in all: a budget ends the chaos on a
    machine so slow that a kill a second lets no worker finish starting (a livelock of the
    soak, not of the service), and the jobs left then end without it."""
    next_api = time.monotonic() + api_every
    while not stop.wait(kill_every * rng.uniform(0.5, 1.5)):
        if kills["worker"] + kills["compute"] + kills["api"] >= budget:
            log(f"the chaos ends: its {budget:g} kills are spent")
            return
        process = service.process
        if process is None:
            continue
        if process.poll() is not None:  # it ended by itself: a defect (the verdict fails), and restarted
            kills["exited by itself"] += 1
            log(f"`dea serve` (pid {process.pid}) exited by itself with {process.returncode}: starting it again")
            service.start()
            continue
        if time.monotonic() > next_api:
            process.kill()  # the API and the workers' supervisor; the workers stop when they see it gone
            process.wait()
            kills["api"] += 1
            time.sleep(rng.uniform(0.5, 2.0))
            service.start()
            next_api = time.monotonic() + api_every
            continue
        workers = _spawned(process.pid)
        computes = [c for w in workers for c in _spawned(w)]
        seen.update(workers + computes)
        kind, pool = rng.choice([("worker", workers), ("compute", computes)])
        if pool:
            try:
                os.kill(rng.choice(pool), signal.SIGKILL)
                kills[kind] += 1
            except ProcessLookupError:
                pass


def log(message: str) -> None:
    """A progress line, at once (a soak that hangs shows where it waits)."""
    print(f"[{time.strftime('%H:%M:%S')}] {message}", flush=True)


def _call(method: str, url: str, **kwargs) -> httpx.Response:
    """A request retried through outages (connection refused, 503), as a client should."""
    while True:
        try:
            response = httpx.request(method, url, timeout=30, **kwargs)
            if response.status_code != 503:
                return response
        except httpx.TransportError:
            pass
        time.sleep(0.2)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--jobs", type=int, default=500)
    parser.add_argument("--kill-every", type=float, default=3.0, help="seconds between kills (on average)")
    parser.add_argument("--api-every", type=float, default=25.0, help="seconds between API kills")
    parser.add_argument(
        "--kills", type=float, default=float("inf"), help="kills in all, then no more (default: no end)"
    )
    parser.add_argument("--database", choices=["sqlite", "postgresql"], default="sqlite")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--log", help="keep the servers' log in this file")
    parser.add_argument("--write-docs", action="store_true", help=doc_writer.HELP)
    args = parser.parse_args()
    doc_writer.record(args.write_docs, __file__)
    rng = random.Random(args.seed)
    kinds = requests()
    expected = [json.loads(json.dumps(run(r))) for r in kinds]
    with tempfile.TemporaryDirectory() as folder:
        if args.database == "sqlite":
            url = f"sqlite:///{folder}/chaos.sqlite3"
        else:
            url = POSTGRES_URL
            drop_service_tables(url)
        service = Service(url, folder, _port())
        log(f"service folder {folder} (its serve.log)")
        service.start()
        _call("GET", f"{service.base}/healthz")
        kills: collections.Counter = collections.Counter()
        seen: set[int] = set()  # every worker and compute process met
        stop = threading.Event()
        killer = threading.Thread(
            target=chaos, args=(service, stop, args.kill_every, args.api_every, args.kills, rng, kills, seen)
        )
        started = time.monotonic()
        killer.start()
        plan = [rng.randrange(len(kinds)) for _ in range(args.jobs)]
        ids = []
        for n, kind in enumerate(plan):
            response = _call(
                "POST", f"{service.base}/v1/jobs", json=kinds[kind], headers={"Idempotency-Key": f"soak-{n}"}
            )
            ids.append(response.json()["id"])
        log(f"{len(ids)} jobs submitted; waiting for them to end")
        waiting, reported = list(ids), time.monotonic()
        while waiting:
            job = _call("GET", f"{service.base}/v1/jobs/{waiting[0]}").json()
            if job["status"] not in ("queued", "running"):
                waiting.pop(0)
                continue
            if time.monotonic() - reported > PROGRESS_SECONDS:
                reported = time.monotonic()
                alive = service.process is not None and service.process.poll() is None
                log(
                    f"{len(waiting)} jobs not ended; job {job['id']} {job['status']} (attempt {job['attempts']}); "
                    f"kills {dict(kills)}; `dea serve` {'up' if alive else 'down'}"
                )
            time.sleep(0.2)
        stop.set()
        killer.join()
        elapsed = time.monotonic() - started
        jobs = [_call("GET", f"{service.base}/v1/jobs/{job_id}").json() for job_id in ids]
        wrong = []
        for job, kind in zip(jobs, plan, strict=True):
            if job["status"] != "succeeded":
                wrong.append(f"{job['id']}: {job['status']} ({job['error']})")
                continue
            result = _call("GET", f"{service.base}/v1/jobs/{job['id']}/result").json()
            mine, theirs = result["cases"], expected[kind]["cases"]
            if [c["label"] for c in mine] != [c["label"] for c in theirs] or any(
                abs(a["peak_pressure_mpa"] - b["peak_pressure_mpa"]) > 1e-9 * b["peak_pressure_mpa"]
                or len(a["pressure_mpa"]) != len(b["pressure_mpa"])
                for a, b in zip(mine, theirs, strict=True)
            ):
                wrong.append(f"{job['id']}: its result differs from the engine's")
        service.stop()
        # A process whose supervisor is gone notices within a second of being up; one
        # still starting (Python and numpy loading: seconds on a loaded machine, when a
        # kill every second keeps restarting them) notices once it is. Left running
        # means still there LEFT_GRACE_SECONDS after the stop. (The one that CI counted on
        # 2026-12-15 was no late starter: a stopped worker hung for ever in the
        # interpreter's exit; see service.serve.end_worker_process.)
        deadline = time.monotonic() + LEFT_GRACE_SECONDS
        while True:
            left = [p for p in seen if Path(f"/proc/{p}").exists() and b"spawn_main" in _cmdline(p)]
            if not left or time.monotonic() > deadline:
                break
            time.sleep(0.5)
        if args.log:
            Path(args.log).write_bytes((Path(folder) / "serve.log").read_bytes())
        engine = create_engine(url)
        with engine.connect() as connection:
            stored = connection.execute(select(func.count()).select_from(text("jobs"))).scalar_one()
        engine.dispose()
    attempts = collections.Counter(j["attempts"] for j in jobs)
    print(f"{args.jobs} jobs on {args.database} in {elapsed:.0f} s")
    print(f"kills: {kills['worker']} workers, {kills['compute']} compute processes, {kills['api']} API restarts")
    print("attempts per job: " + ", ".join(f"{a}: {n}" for a, n in sorted(attempts.items())))
    right = args.jobs - len(wrong)
    print(f"jobs stored: {stored} (submitted {args.jobs}); succeeded with the engine's result: {right}")
    print(f"worker and compute processes met: {len(seen)}; left running after the service stopped: {len(left)}")
    if kills["exited by itself"]:
        wrong.append(f"`dea serve` exited by itself {kills['exited by itself']} times (its log: --log)")
    if wrong or stored != args.jobs or len(set(ids)) != args.jobs or left:
        print("FAILED:\n  " + "\n  ".join(wrong[:20]))
        return 1
    print("every job ended exactly once, with a whole result")
    return 0


if __name__ == "__main__":
    sys.exit(doc_writer.run(main))
