"""Cohort benchmark: a hip_cohort of 20 typical-hip cycles through `dea serve` on SQLite.

Prints, for 1, 2 and 4 workers (medians of ``--repeat`` cohorts each):

* the time from submission to the result (``POST /v1/jobs`` until the cohort has
  succeeded and its result is read);
* throughput in members a second;
* that time over the sum of the members' engine times: each member's ``run()`` timed
  alone in this process, one core, beforehand; and over the sum of ``run(...,
  arrays=True)``, which is how a worker solves a member (it keeps the member's figures,
  not its lists). Below 1 the workers share the cohort; what is above 1/workers is the
  per-member overhead of checking (at the door, one member after another), queueing,
  claiming and storing, and the cores the workers share (this machine has 2).

The members are ``examples/typical_hip_radiograph.json`` with body weights 600-980 N
(each its own request; the same 3,716 elements and 101 frames).

Usage: ``python benchmarks/bench_cohort.py [--repeat 3] [--members 20] [--workers 1 2 4]``
"""

from __future__ import annotations

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")  # one core, before numpy loads
os.environ.setdefault("OMP_NUM_THREADS", "1")

import argparse
import json
import resource
import statistics
import time
from pathlib import Path

import bench_service
import doc_writer

from dea_engine import run

ROOT = Path(__file__).resolve().parents[1]


def cohort(members: int) -> dict:
    typical = json.loads((ROOT / "examples" / "typical_hip_radiograph.json").read_text())

    def weighing(weight_n: float) -> dict:
        return {**typical, "loads": {**typical["loads"], "body_weight_n": weight_n}}

    return {
        "analysis": "hip_cohort",
        "members": [{"id": f"h{k:03d}", "request": weighing(600.0 + 20.0 * k)} for k in range(members)],
        "statistics": ["peak_pressure_mpa", "contact_area_percent"],
    }


def engine_seconds(request: dict, arrays: bool = False) -> float:
    """The members' engine times summed: each member's run() alone, here (warm); with
    ``arrays``, as a worker solves a member (``run(..., arrays=True)``)."""
    run(request["members"][0]["request"], arrays=arrays)
    total = 0.0
    for member in request["members"]:
        t0 = time.perf_counter()
        run(member["request"], arrays=arrays)
        total += time.perf_counter() - t0
    return total


def submit_to_result(request: dict, workers: int, repeat: int) -> list[float]:
    def every_member_solved(result: dict) -> None:
        assert result["summary"]["succeeded"] == len(request["members"]), result["summary"]

    return bench_service.submit_to_result(request, workers, repeat, every_member_solved)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--members", type=int, default=20)
    parser.add_argument("--workers", type=int, nargs="+", default=[1, 2, 4])
    parser.add_argument("--write-docs", action="store_true", help=doc_writer.HELP)
    args = parser.parse_args()
    doc_writer.record(args.write_docs, __file__)
    request = cohort(args.members)
    alone = statistics.median(engine_seconds(request) for _ in range(args.repeat))
    arrays = statistics.median(engine_seconds(request, arrays=True) for _ in range(args.repeat))
    print(f"cohort of {args.members} typical-hip cycles (101 frames, 3716 elements each)")
    print(
        f"sum of the members' engine times on one core: run() {alone:.2f} s, run(arrays=True) (as a worker "
        f"solves a member) {arrays:.2f} s (medians of {args.repeat})"
    )
    print("workers   submit-to-result   members/s   over run()'s sum   over arrays' sum")
    for workers in args.workers:
        wall = statistics.median(submit_to_result(request, workers, args.repeat))
        print(
            f"{workers:>7}   {wall:14.2f} s   {args.members / wall:9.2f}   {wall / alone:15.2f}x"
            f"   {wall / arrays:15.2f}x"
        )
    print(
        f"peak RSS of this process {resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024:.0f} MB; "
        f"medians of {args.repeat} cohorts; {os.cpu_count()} cores"
    )


if __name__ == "__main__":
    doc_writer.run(main)
