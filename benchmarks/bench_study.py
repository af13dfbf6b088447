"""Study benchmark: the bundled PAO plan (a 7 x 4 correction grid over the 101-frame
walking cycle of the dysplastic example, 2,828 frames) through ``run()`` on one core,
and submit-to-result through a live ``dea serve`` (SQLite, 2 workers).

Prints medians over ``--repeat`` runs, and peak RSS:

* ``validate()`` (every variant built and checked, the one geometry meshed);
* ``run()`` on the plan, and with ``objective.refine`` (24 more solves at most);
* the same plan with the aspherical example's ellipsoidal head (and its sourcil socket),
  every variant's every frame with gaps of its own;
* ``examples/aspherical_pao_plan.json``: 22 variants at the cycle's peak on the ``layer``;
* the PAO plan's grid on the ``layer`` foundation, and its time over the grid's on
  Winkler's springs (issue 27's goal: within 12x);
* ``examples/osteonecrosis_tro_plan.json``: 7 x 4 femoral osteotomies over the cycle, one
  solve shared by every variant (issue 25's goal: within 2 s on one core);
* through the service: POST /v1/jobs, poll every 20 ms until it has succeeded, GET the
  result (gzip, as a front-end asks for it).

Usage: ``python benchmarks/bench_study.py [--repeat 5] [--skip-service]``
"""

from __future__ import annotations

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")  # one core, before numpy loads
os.environ.setdefault("OMP_NUM_THREADS", "1")

import argparse
import copy
import json
import resource
import statistics
import time
from pathlib import Path

import doc_writer
from bench_hip import median_time

from dea_engine import run, validate

ROOT = Path(__file__).resolve().parents[1]
GRID = "run(): the grid"
LAYER_PLAN = "run(): the grid on the layer (issue 27)"


def service_latency(plan: dict, repeat: int) -> list[float]:
    from bench_service import submit_to_result

    def has_a_best(result: dict) -> None:
        assert result["best"] is not None

    return submit_to_result(plan, 2, repeat, has_a_best)


def interleaved_ratio(numerator, denominator, repeat: int) -> float:
    """The ratio of the medians of two calls' times, alternated ``repeat`` times: the
    rows above run one after another, a minute apart on the layer's, and this machine's
    speed drifts by more than the goal's margin in that time."""
    times: tuple[list[float], list[float]] = ([], [])
    for _ in range(repeat):
        for fn, kept in ((numerator, times[0]), (denominator, times[1])):
            t0 = time.perf_counter()
            fn()
            kept.append(time.perf_counter() - t0)
    return statistics.median(times[0]) / statistics.median(times[1])


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=5)
    parser.add_argument("--skip-service", action="store_true")
    parser.add_argument("--write-docs", action="store_true", help=doc_writer.HELP)
    args = parser.parse_args()
    doc_writer.record(args.write_docs, __file__)
    plan = json.loads((ROOT / "examples" / "pao_plan.json").read_text())
    refined = copy.deepcopy(plan)
    refined["objective"]["refine"] = True
    described = validate(plan)
    result = run(plan)  # warm caches
    frames = sum(v["summary"]["cases"] for v in result["variants"])
    print(
        f"PAO plan: {described['variants']} variants x {frames // described['variants']} frames = {frames} frames, "
        f"{described['elements']} elements; best {result['best']['values']}"
    )
    aspherical_hip = json.loads((ROOT / "examples" / "aspherical_dysplastic_hip.json").read_text())
    aspherical = copy.deepcopy(plan)
    for name in ("head", "sourcil_mm"):
        aspherical["base"]["geometry"][name] = aspherical_hip["geometry"][name]
    layer_plan = json.loads((ROOT / "examples" / "aspherical_pao_plan.json").read_text())
    tro_plan = json.loads((ROOT / "examples" / "osteonecrosis_tro_plan.json").read_text())
    on_layer = copy.deepcopy(plan)
    on_layer["base"]["cartilage"]["foundation"] = "layer"
    rows = [
        ("validate(): every variant checked, one meshing", lambda: validate(plan)),
        (GRID, lambda: run(plan)),
        ("run(): the grid and the refinement", lambda: run(refined)),
        ("run(): the grid, an ellipsoidal head (issue 24)", lambda: run(aspherical)),
        ("run(): aspherical_pao_plan.json (layer, peak)", lambda: run(layer_plan)),
        ("run(): osteonecrosis_tro_plan.json (issue 25)", lambda: run(tro_plan)),
        (LAYER_PLAN, lambda: run(on_layer)),
    ]
    measured = {}
    for name, fn in rows:
        measured[name] = median_time(fn, args.repeat)
        print(f"{name:<52} {measured[name]:7.3f} s")
    print(
        "the PAO plan on the layer over the same on Winkler: "
        f"{interleaved_ratio(lambda: run(on_layer), lambda: run(plan), args.repeat):.1f}x "
        f"(medians of {args.repeat} interleaved pairs; {measured[LAYER_PLAN] / measured[GRID]:.1f}x by the rows above)"
    )
    print(f"peak RSS {resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024:.0f} MB; medians of {args.repeat} runs")
    if not args.skip_service:
        latencies = service_latency(plan, args.repeat)
        print(
            f"service (SQLite, 2 workers): submit-to-result median {statistics.median(latencies):.3f} s "
            f"(min {min(latencies):.3f}, max {max(latencies):.3f}; {len(latencies)} jobs)"
        )


if __name__ == "__main__":
    doc_writer.run(main)
