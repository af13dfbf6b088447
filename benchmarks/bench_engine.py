"""Engine benchmark: one rigid plate on 10^4, 10^5 and 10^6 springs, linear and non-linear.

The plate (100 x 100 mm) is pressed eccentrically so that part of it lifts off: the
solve includes contact-area iteration. Each configuration runs in a fresh subprocess
(so that its peak memory is its own) and reports:

* build: turning the arrays into spring rows (``make_group``),
* solve: ``solver.solve`` (Newton–Raphson with contact iteration),
* run: ``dea_engine.run`` on the JSON-shaped request (validation + build + solve +
  result lists), for sizes up to 10^5 (at 10^6 the request itself is ~100 MB of Python
  lists, which measures Python, not the engine),
* peak RSS of the process (MB), and the iterations.

Medians over ``--repeat`` runs. Usage: ``python benchmarks/bench_engine.py [--repeat 5]``.
"""

from __future__ import annotations

import argparse
import json
import resource
import statistics
import subprocess
import sys
import time

import doc_writer
import numpy as np


def _plate_arrays(n: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    side = int(np.sqrt(n) + 0.5)
    x = (np.arange(side) + 0.5) / side * 100.0 - 50.0
    grid_x, grid_y = np.meshgrid(x, x, indexing="ij")
    points = np.stack([grid_x.ravel(), grid_y.ravel(), np.zeros(side * side)], axis=1)
    normals = np.tile([0.0, 0.0, 1.0], (side * side, 1))
    areas = np.full(side * side, 1e4 / (side * side))
    return points, normals, areas


LAWS = {"linear": ("linear", 5.0, 0.0), "exact": ("exact", 5.0, 0.3)}
FORCE_N = np.array([0.0, 0.0, -20000.0])
LOAD_POINT_MM = np.array([30.0, 10.0, 0.0])
CENTROID_MM = np.array([0.0, 0.0, 5.0])


def child(n: int, law_name: str, repeat: int) -> dict:
    from dea_engine import run
    from dea_engine.laws import CartilageLaw
    from dea_engine.solver import SpringSystem, solve
    from dea_engine.springs import make_group

    points, normals, areas = _plate_arrays(n)
    law = CartilageLaw(*LAWS[law_name])
    load = np.concatenate([FORCE_N, np.cross(LOAD_POINT_MM - CENTROID_MM, FORCE_N)])
    builds, solves, runs = [], [], []
    iterations = 0
    for _ in range(repeat):
        t0 = time.perf_counter()
        group = make_group(
            points=points,
            normals=normals,
            areas_mm2=areas,
            gaps_mm=np.zeros(len(areas)),
            first_centroid=np.zeros(3),
            second_centroid=CENTROID_MM,
            first_columns=None,
            second_columns=np.arange(6),
            law=law,
            thickness_mm=2.0,
            behaviour="compression_only",
        )
        system = SpringSystem((group,), 6, np.arange(6) >= 3, 141.4)
        t1 = time.perf_counter()
        solution = solve(system, load)
        t2 = time.perf_counter()
        assert solution.status == "converged", solution.message
        builds.append(t1 - t0)
        solves.append(t2 - t1)
        iterations = solution.iterations
    if len(areas) <= 100_000:
        normal = (
            {"behaviour": "compression_only", "stiffness_mpa_per_mm": 2.5}
            if law_name == "linear"
            else {
                "behaviour": "compression_only",
                "cartilage": {
                    "model": "nonlinear",
                    "aggregate_modulus_mpa": 5.0,
                    "beta": 0.3,
                    "law": "exact",
                    "thickness_mm": 2.0,
                },
            }
        )
        request = {
            "analysis": "rbsm",
            "dimension": 3,
            "bodies": [{"name": "bed", "fixed": True}, {"name": "plate", "centroid_mm": CENTROID_MM.tolist()}],
            "interfaces": [
                {
                    "bodies": ["bed", "plate"],
                    "points_mm": points.tolist(),
                    "normals": normals.tolist(),
                    "areas_mm2": areas.tolist(),
                    "normal": normal,
                }
            ],
            "loads": {
                "cases": [
                    {"label": "p", "body": "plate", "force_n": FORCE_N.tolist(), "point_mm": LOAD_POINT_MM.tolist()}
                ]
            },
        }
        for _ in range(repeat):
            t0 = time.perf_counter()
            result = run(request)
            runs.append(time.perf_counter() - t0)
            assert result["cases"][0]["status"] == "converged"
    return {
        "springs": len(areas),
        "law": law_name,
        "iterations": iterations,
        "build_s": statistics.median(builds),
        "solve_s": statistics.median(solves),
        "run_s": statistics.median(runs) if runs else None,
        "peak_rss_mb": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024,
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=5)
    parser.add_argument("--sizes", type=int, nargs="*", default=[10_000, 100_000, 1_000_000])
    parser.add_argument("--child", nargs=2, metavar=("N", "LAW"), help=argparse.SUPPRESS)
    parser.add_argument("--write-docs", action="store_true", help=doc_writer.HELP)
    args = parser.parse_args()
    doc_writer.record(args.write_docs, __file__)
    if args.child:
        print(json.dumps(child(int(args.child[0]), args.child[1], args.repeat)))
        return
    header = ("springs", "law", "iter", "build (s)", "solve (s)", "run() (s)", "peak RSS (MB)")
    widths = (9, 7, 4, 10, 10, 10, 14)
    print(" ".join(f"{h:>{w}}" for h, w in zip(header, widths, strict=True)))
    for n in args.sizes:
        for law_name in LAWS:
            out = subprocess.run(
                [sys.executable, __file__, "--child", str(n), law_name, "--repeat", str(args.repeat)],
                capture_output=True,
                text=True,
                check=True,
            )
            r = json.loads(out.stdout)
            run_s = f"{r['run_s']:.4f}" if r["run_s"] is not None else "-"
            print(
                f"{r['springs']:>9} {law_name:>7} {r['iterations']:>4} {r['build_s']:>10.4f} "
                f"{r['solve_s']:>10.4f} {run_s:>10} {r['peak_rss_mb']:>14.0f}"
            )
    print("medians over", args.repeat, "runs; each row in its own process")


if __name__ == "__main__":
    doc_writer.run(main)
