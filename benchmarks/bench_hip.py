"""Hip benchmark: a 101-frame cycle on the bundled typical hip, one frame, and 10^6 elements.

Prints medians and the fastest of ``--repeat`` runs (and peak RSS) of:

* ``run()`` on ``examples/typical_hip_radiograph.json`` (normal walking, 101 frames,
  ~3,700 elements): parsing, meshing, 101 solves, the contract result;
* its stages: meshing (radiograph -> articulation), the 101 solves (as ``run`` solves them,
  and one after another), building the result; and ``run(..., arrays=True)``, whose
  per-element fields are numpy arrays (issue 27), with its result's building;
* one frame's solve, warm-started from the previous frame (the cycle's typical step);
* the same cycle with an ellipsoidal head (semi-axes 0.15-0.5 mm short of the radius):
  run(), and every frame's gaps to the turned head; and with that ellipsoid as a mesh of
  20,480 faces (an icosphere, subdivision 5, scaled), as a CT head would come;
* the range of motion and each frame's impingement flag (``hip.femur``, issue 25), and the
  femoral head's map of every frame (``hip.head_map``), and what the two add to the rest
  of the cycle (issue 25's goal: at most 20 %). The rim's edges are not counted: the
  indices and the edge loading made them before issue 25, and the femur shares them;
* the same cycle on the ``layer`` foundation: run(), its compliance, its 101 solves;
* 10^6 elements on a hemisphere (element area 0.0039 mm²): meshing, one solve.

Usage: ``python benchmarks/bench_hip.py [--repeat 7] [--skip-million]``
"""

from __future__ import annotations

import argparse
import json
import resource
import statistics
import time
from pathlib import Path

import doc_writer
import numpy as np
import trimesh

from dea_engine import __version__, run
from dea_engine.foundations import layer, winkler
from dea_engine.hip import analysis, femur
from dea_engine.hip.head_map import head_map
from dea_engine.hip.indices import rim_edges
from dea_engine.hip.loads import frame_rotations
from dea_engine.hip.results import hip_result, pressure_matrix
from dea_engine.schemas import HipRequest, parse
from dea_engine.solver import SolverOptions, solve, solve_linear_unilateral

ROOT = Path(__file__).resolve().parents[1]
WINKLER_ROW = "run() on the JSON request, whole cycle"
LAYER_ROW = "run(), whole cycle, foundation 'layer'"
ARRAYS_ROW = "run(..., arrays=True), whole cycle (issue 27)"
ROM_ROW = "  range of motion and each frame's impingement (issue 25)"
HEAD_MAP_ROW = "  the femoral head's map, every frame (issue 25)"


def femur_share(request: dict, arrays: bool, repeat: int) -> float:
    """What issue 25's parts add to the typical cycle's ``run()``, as a fraction of the
    rest: ``run()`` as it is against ``run()`` with the range of motion, each frame's
    impingement and the femoral head's map (with what the result makes of it: peak,
    exposure, per-element fields) left out, the two alternated ``repeat`` times so that
    the shared machine's drift falls on both alike; the ratio of their medians."""
    from unittest import mock

    from dea_engine.hip import results

    def no_head(*args, **kwargs):
        return {}, None, []

    def no_motion(rim, shape):
        return dict.fromkeys(femur.MOTIONS), []

    def whole():
        run(request, arrays=arrays)

    def without():
        with (
            mock.patch.object(results.femoral, "range_of_motion", no_motion),
            mock.patch.object(results, "_impingement", lambda *args: None),
            mock.patch.object(results, "_femoral_head", no_head),
        ):
            run(request, arrays=arrays)

    with_parts, without_parts = [], []
    for _ in range(repeat):
        for fn, times in ((whole, with_parts), (without, without_parts)):
            t0 = time.perf_counter()
            fn()
            times.append(time.perf_counter() - t0)
    return statistics.median(with_parts) / statistics.median(without_parts) - 1.0


def timings(fn, repeat: int) -> tuple[float, float]:
    """(median, fastest) seconds of ``repeat`` calls: on a shared machine the fastest
    shows the code's cost, the median what a caller may expect."""
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return statistics.median(times), min(times)


def median_time(fn, repeat: int) -> float:
    return timings(fn, repeat)[0]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=7)
    parser.add_argument("--skip-million", action="store_true")
    parser.add_argument("--write-docs", action="store_true", help=doc_writer.HELP)
    args = parser.parse_args()
    doc_writer.record(args.write_docs, __file__)

    request = json.loads((ROOT / "examples" / "typical_hip_radiograph.json").read_text())
    run(request)  # warm caches (data file, imports)
    req = parse(HipRequest, request)
    frames = analysis.frames_for(req)
    articulation = analysis.articulation_for(req)
    system = analysis.spring_system(articulation, req)
    options = SolverOptions()
    solutions = winkler.solve_frames(system, frames.forces_n, options)
    iterations = [s.iterations for s in solutions]

    print(
        f"typical hip, normal walking cycle: {len(frames.labels)} frames, {len(articulation.areas_mm2)} elements, "
        f"Newton iterations per frame median {statistics.median(iterations):g} (max {max(iterations)})"
    )
    rows = [
        (WINKLER_ROW, lambda: run(request)),
        ("  meshing (radiograph -> springs)", lambda: analysis.articulation_for(req)),
        (
            "  101 solves (coarse in order, the rest side by side)",
            lambda: winkler.solve_frames(system, frames.forces_n, options),
        ),
        ("  101 solves, one after another", lambda: winkler.solve_in_order(system, frames.forces_n, options)),
        ("  building the result", lambda: hip_result(articulation, frames, solutions, __version__)),
        (ARRAYS_ROW, lambda: run(request, arrays=True)),
        (
            "  building the result, arrays",
            lambda: hip_result(articulation, frames, solutions, __version__, arrays=True),
        ),
    ]
    k = int(np.argmax(np.linalg.norm(frames.forces_n, axis=1)))
    start = solutions[k - 1].displacement
    peak = frames.forces_n[k]
    rows += [
        ("one frame, hip path, warm start (peak frame)", lambda: solve_linear_unilateral(system, peak, options, start)),
        ("one frame, hip path, cold start", lambda: solve_linear_unilateral(system, peak, options)),
        ("one frame, general solver, warm start", lambda: solve(system, peak, options, start)),
        ("one frame, general solver, cold start", lambda: solve(system, peak, options)),
    ]
    r = articulation.radius_mm
    ellipsoid = {"shape": "ellipsoid", "semi_axes_mm": [r - 0.3, r - 0.5, r - 0.15]}
    aspherical = {**request, "geometry": {**request["geometry"], "head": ellipsoid}}
    aspherical_req = parse(HipRequest, aspherical)
    rows += [
        ("run(), whole cycle, an ellipsoidal head (issue 24)", lambda: run(aspherical)),
        ("  its gaps, every frame's", lambda: analysis.head_gaps(aspherical_req, articulation, frames)),
    ]
    ball = trimesh.creation.icosphere(subdivisions=5, radius=1.0)
    vertices = ball.vertices * np.array(ellipsoid["semi_axes_mm"]) + articulation.head_center_mm
    meshed = {"shape": "mesh", "vertices_mm": vertices.tolist(), "faces": ball.faces.tolist()}
    mesh_headed = {**request, "geometry": {**request["geometry"], "head": meshed}}
    mesh_req = parse(HipRequest, mesh_headed)
    rows += [
        (f"run(), whole cycle, a mesh head of {len(ball.faces):,} faces", lambda: run(mesh_headed)),
        ("  its gaps, every frame's", lambda: analysis.head_gaps(mesh_req, articulation, frames)),
    ]
    shape = femur.femur_of(req.femur, req.geometry)
    rotations = frame_rotations(frames)

    # The rim's edges are the indices' and the edge loading's (issue 24), made once by
    # hip_result before issue 25 and shared since: what the femur adds is its arcs.
    edges = rim_edges(articulation, with_faces=True)

    def range_and_impingement():
        rim = femur.rim_of(articulation, edges)  # once, as hip_result makes it
        return femur.range_of_motion(rim, shape), femur.impinging(rim, shape, rotations)

    pressure, _ = pressure_matrix(solutions, len(articulation.areas_mm2))
    rows += [
        (ROM_ROW, range_and_impingement),
        (HEAD_MAP_ROW, lambda: head_map(articulation, pressure, rotations)),
    ]
    layered = {**request, "cartilage": {**request.get("cartilage", {}), "foundation": "layer"}}
    layer_req = parse(HipRequest, layered)
    compliance = layer.layer_compliance(articulation, layer_req.cartilage)
    rows += [
        (LAYER_ROW, lambda: run(layered)),
        (
            "  the layer's compliance (once a geometry)",
            lambda: layer.layer_compliance(articulation, layer_req.cartilage),
        ),
        (
            "  101 solves on the layer",
            lambda: layer.solve_layer_frames(system, compliance, frames.forces_n, options),
        ),
    ]
    print(f"{'':<56} {'median':>9}    {'fastest':>9}")
    measured = {}
    for name, fn in rows:
        measured[name] = median, fastest = timings(fn, args.repeat)
        print(f"{name:<56} {median * 1e3:9.2f} ms {fastest * 1e3:9.2f} ms")
    layer_solutions = layer.solve_layer_frames(system, compliance, frames.forces_n, options)
    layer_iterations = [s.iterations for s in layer_solutions]
    resolvents = int(np.count_nonzero(compliance.fit.poles > 0))
    constant = " and a constant" if resolvents < len(compliance.fit.poles) else ""
    print(
        f"layer: {resolvents} resolvents{constant} (kernel fit error {compliance.fit.worst_error:.1%}), "
        f"CG iterations per frame median {statistics.median(layer_iterations):g} (max {max(layer_iterations)})"
    )
    for arrays in (False, True):
        added = femur_share(request, arrays, 3 * args.repeat)
        print(
            f"issue 25's parts (range of motion, impingement, the head's map) over the rest of run(arrays={arrays}): "
            f"{added:.1%} (goal: at most 20 %; medians of {3 * args.repeat} interleaved pairs)"
        )
    ratio = [a / b for a, b in zip(measured[LAYER_ROW], measured[WINKLER_ROW], strict=True)]
    print(f"layer cycle over Winkler's in this run: {ratio[0]:.1f}x by medians, {ratio[1]:.1f}x by the fastest")

    if not args.skip_million:
        big = parse(
            HipRequest,
            {
                "analysis": "hip_contact",
                "geometry": {"kind": "spherical_cap", "radius_mm": 25.0, "axis": [0, 1, 0], "half_angle_deg": 90},
                "mesh": {"element_area_mm2": 2 * np.pi * 25.0**2 / 1_000_000},
                "loads": {"cases": [{"label": "axial", "force_n": [300.0, 2000.0, -200.0]}]},
            },
        )
        t0 = time.perf_counter()
        big_articulation = analysis.articulation_for(big)
        meshing = time.perf_counter() - t0
        big_system = analysis.spring_system(big_articulation, big)
        force = np.array([300.0, 2000.0, -200.0])
        solve_time = median_time(lambda: solve_linear_unilateral(big_system, force, options), max(1, args.repeat // 2))
        solution = solve_linear_unilateral(big_system, force, options)
        print(
            f"hemisphere, {len(big_articulation.areas_mm2)} elements: meshing {meshing:.2f} s (once), "
            f"solve {solve_time:.3f} s (median, {solution.iterations} iterations, {solution.status})"
        )
    print(f"peak RSS {resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024:.0f} MB; medians of {args.repeat} runs")


if __name__ == "__main__":
    doc_writer.run(main)
