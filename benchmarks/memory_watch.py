"""Memory over time: rounds of one-frame jobs through a real `dea serve` on loopback,
printing the current RSS (VmRSS, MB) of the API, each worker and each compute process
after each round. Flat numbers across rounds mean no growth from job to job.

Usage: ``python benchmarks/memory_watch.py [--rounds 3] [--jobs 300]``
"""

from __future__ import annotations

import argparse
import os
import sys
import tempfile
import time
from pathlib import Path

import httpx

sys.path.insert(0, os.path.dirname(__file__))
import doc_writer
from bench_service import JOB, _descendants, process_rss_mb, start_serve


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--jobs", type=int, default=300)
    parser.add_argument("--write-docs", action="store_true", help=doc_writer.HELP)
    args = parser.parse_args()
    doc_writer.record(args.write_docs, __file__)
    folder = tempfile.mkdtemp()
    server, base = start_serve(f"sqlite:///{folder}/m.sqlite3", folder)
    try:
        with httpx.Client(base_url=base, timeout=30) as client:
            for round_ in range(1, args.rounds + 1):
                ids = [client.post("/v1/jobs", json=JOB).json()["id"] for _ in range(args.jobs)]
                for job_id in ids:
                    for _ in range(3000):
                        if client.get(f"/v1/jobs/{job_id}").json()["status"] == "succeeded":
                            break
                        time.sleep(0.005)
                pids = [server.pid, *_descendants(server.pid)]
                print(
                    f"round {round_} ({args.jobs} jobs): "
                    + ", ".join(f"pid {p} {process_rss_mb(p) or 0:.0f} MB" for p in pids if Path(f"/proc/{p}").exists())
                )
    finally:
        server.terminate()
        server.wait(30)


if __name__ == "__main__":
    doc_writer.run(main)
