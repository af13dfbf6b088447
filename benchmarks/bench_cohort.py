"""Cohort benchmark: a hip_cohort of 20 typical-hip cycles through `dea serve` on SQLite.

Prints, for 1, 2 and 4 workers (medians of ``--repeat`` cohorts each):

* the time from submission to the result (``POST /v1/jobs`` until the cohort has
  succeeded and its result is read);
* throughput in members a second;
* that time over the sum of the members' engine times: each member's ``run()`` timed
  alone in this process, one core, just before that cohort (the machine's speed drifts);
  and over the sum of ``dea_engine.api.member_outcome``, which is how a worker solves a
  member (its outcome alone: no lists, no femoral head map without a lesion); the
  medians of the cohorts' ratios.
  Below 1 the workers share the cohort; what is above 1/workers is the per-member
  overhead of checking (at the door, one member after another), queueing, claiming and
  storing, and the cores the workers share (this machine has 2).

Each worker is warmed by a small job first (``bench_service.submit_to_result``).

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
from dea_engine.api import member_outcome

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


def engine_seconds(request: dict, solve=run) -> float:
    """The members' engine times summed: each member's ``solve`` alone, here (warm):
    ``run()``, or ``member_outcome``, as a worker solves a member (its outcome alone)."""
    solve(request["members"][0]["request"])
    total = 0.0
    for member in request["members"]:
        t0 = time.perf_counter()
        solve(member["request"])
        total += time.perf_counter() - t0
    return total


def over_engine_sums(request: dict, workers: int, repeat: int) -> tuple[list[float], list[float], list[float]]:
    """``repeat`` cohorts' submit-to-result seconds on ``workers`` workers, each just after
    the members' two engine sums (``engine_seconds``, run() and member_outcome) are measured
    again, in the same process, with the service idle: the shared machine's speed moves
    by a factor of 2 over minutes here, so each cohort is set against sums of its moment."""
    sums: tuple[list[float], list[float]] = ([], [])

    def every_member_solved(result: dict) -> None:
        assert result["summary"]["succeeded"] == len(request["members"]), result["summary"]

    def measure_sums() -> None:
        sums[0].append(engine_seconds(request))
        sums[1].append(engine_seconds(request, member_outcome))

    walls = bench_service.submit_to_result(request, workers, repeat, every_member_solved, before=measure_sums)
    return walls, *sums


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--members", type=int, default=20)
    parser.add_argument("--workers", type=int, nargs="+", default=[1, 2, 4])
    parser.add_argument("--write-docs", action="store_true", help=doc_writer.HELP)
    args = parser.parse_args()
    doc_writer.record(args.write_docs, __file__)
    request = cohort(args.members)
    print(f"cohort of {args.members} typical-hip cycles (101 frames, 3716 elements each)")
    print(
        "each cohort against the sums of its members' engine times on one core, measured just before it: "
        "run(), and member_outcome (as a worker solves a member: its outcome alone)"
    )
    print("workers   submit-to-result   members/s   run()'s sum   over it   outcomes' sum   over it")
    for workers in args.workers:
        walls, alone, outcomes = over_engine_sums(request, workers, args.repeat)
        wall = statistics.median(walls)
        over_alone = statistics.median(w / a for w, a in zip(walls, alone, strict=True))
        over_outcomes = statistics.median(w / a for w, a in zip(walls, outcomes, strict=True))
        print(
            f"{workers:>7}   {wall:14.2f} s   {args.members / wall:9.2f}   {statistics.median(alone):9.2f} s"
            f"   {over_alone:6.2f}x   {statistics.median(outcomes):11.2f} s   {over_outcomes:6.2f}x"
        )
    print(
        f"peak RSS of this process {resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024:.0f} MB; "
        f"medians of {args.repeat} cohorts; {os.cpu_count()} cores"
    )


if __name__ == "__main__":
    doc_writer.run(main)
