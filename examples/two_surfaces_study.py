"""docs/two_surfaces.md's synthetic study: lateral correction on heads from spherical to
clearly aspherical, in three dysplastic sockets, on the ``layer`` foundation.

* Heads: the sphere, and ellipsoids whose semi-axes differ from the fitted radius R by
  (+s, −s, 0) mm in each of the six orders over (anterior, superior, lateral), for
  s = 0.1 ... 0.5 mm: 31 heads (head_sphericity_mm about s).
* Sockets: radiographs built as ``dysplastic_hip_radiograph.py`` builds its own, with a
  lateral CE of 5°, 12° and 20° (AASA/PASA 45/85°, 50/92°, 56/98°; extrusion indices
  40.6, 34.8 and 29.1 %), each on its sourcil's sphere, concentric, R + s + 0.1 mm
  (the head's long axis held with 0.1 mm to spare; ASSUMED, as the shapes are).
* Each of the 93 hips: a ``hip_study`` over the lateral correction that takes its CE
  from 15° to 65° by 2.5° (and exactly to 30° and 40°), minimising the peak at the
  normal-walking cycle's peak (the single-leg stance of the FE studies).

Prints, per asphericity: how often the correction to 40° raises the peak over 30° and
where the unbounded optimum lies (its CE), and the same per socket.

    python examples/two_surfaces_study.py            # 195 s on this machine (one core)
"""

from __future__ import annotations

import itertools
import statistics
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))

from typical_hip_radiograph import radiograph_request

from dea_engine import run
from dea_engine.hip.geometry import fit_circle

SOCKETS = {"CE 5°": (5.0, 45.0, 85.0), "CE 12°": (12.0, 50.0, 92.0), "CE 20°": (20.0, 56.0, 98.0)}
ASPHERICITY_MM = (0.0, 0.1, 0.2, 0.3, 0.4, 0.5)
TARGET_CE = sorted({*np.arange(15.0, 65.01, 2.5).tolist(), 30.0, 40.0})


def hip(socket: tuple[float, float, float], deviations: tuple[float, float, float]) -> dict:
    ce, anterior, posterior = socket
    request = radiograph_request(
        {"activity": "normal_walking", "body_weight_n": 750.0, "frames": "peak"},
        ce,
        anterior,
        posterior,
        8.0,
        exact_meeting=True,
    )
    geometry = request["geometry"]
    centre, radius, _ = fit_circle(np.asarray(geometry["femoral_head"]["contour_mm"]), "contour")
    if any(deviations):
        geometry["head"] = {"shape": "ellipsoid", "semi_axes_mm": [radius + d for d in deviations]}
    socket_radius = radius + max(deviations) + 0.1
    angles = np.radians(np.linspace(-40.0, ce, 9))
    geometry["sourcil_mm"] = np.column_stack(
        [centre[0] + socket_radius * np.sin(angles), centre[1] + socket_radius * np.cos(angles)]
    ).tolist()
    request["cartilage"] = {"model": "linear", "foundation": "layer"}
    return request


def heads() -> list[tuple[float, tuple[float, float, float]]]:
    out = [(0.0, (0.0, 0.0, 0.0))]
    for s in ASPHERICITY_MM[1:]:
        out += [(s, order) for order in sorted(set(itertools.permutations((s, -s, 0.0))))]
    return out


def one_hip(socket: tuple[float, float, float], deviations) -> dict:
    """peaks at CE 30 and 40, and the optimum's CE and peak, from one hip_study."""
    ce = socket[0]
    study = run(
        {
            "analysis": "hip_study",
            "base": hip(socket, deviations),
            "vary": [{"path": "geometry.correction.lateral_deg", "values": [t - ce for t in TARGET_CE]}],
            "objective": {"minimise": "peak_pressure_mpa"},
        }
    )
    by_ce = {t: v["summary"]["peak_pressure_mpa"] for t, v in zip(TARGET_CE, study["variants"], strict=True)}
    best = min(by_ce, key=by_ce.get)
    return {"30": by_ce[30.0], "40": by_ce[40.0], "best_ce": best, "best": by_ce[best], "sphericity": None}


def main() -> None:
    started = time.perf_counter()
    rows = []
    for name, socket in SOCKETS.items():
        for s, deviations in heads():
            rows.append({"socket": name, "s": s, "deviations": deviations, **one_hip(socket, deviations)})
    print(
        "| asphericity s (mm) | hips | 40° raises the peak over 30° | optimum CE, median (range) "
        "| optimum at the grid's end (65°) |"
    )
    print("|---|---|---|---|---|")
    for s in ASPHERICITY_MM:
        group = [r for r in rows if r["s"] == s]
        raised = sum(r["40"] > r["30"] for r in group)
        best = [r["best_ce"] for r in group]
        at_end = sum(b >= 65.0 for b in best)
        print(
            f"| {s:.1f} | {len(group)} | {raised} ({100 * raised / len(group):.0f} %) | "
            f"{statistics.median(best):.1f}° ({min(best):.1f}-{max(best):.1f}°) | {at_end} |"
        )
    aspherical = [r for r in rows if r["s"] > 0]
    raised = sum(r["40"] > r["30"] for r in aspherical)
    print(f"\nall aspherical heads: 40° raises the peak over 30° in {raised} of {len(aspherical)} hips")
    print("\n| socket | hips | 40° raises the peak over 30° | optimum CE, median |")
    print("|---|---|---|---|")
    for name in SOCKETS:
        group = [r for r in aspherical if r["socket"] == name]
        raised = sum(r["40"] > r["30"] for r in group)
        print(
            f"| {name} | {len(group)} | {raised} ({100 * raised / len(group):.0f} %) | "
            f"{statistics.median(r['best_ce'] for r in group):.1f}° |"
        )
    print("\n| socket | head (mm, ant/sup/lat) | peak CE 30° | CE 40° | optimum CE | its peak |")
    print("|---|---|---|---|---|---|")
    for r in rows:
        if r["s"] in (0.0, 0.4):
            d = "/".join(f"{x:+.1f}" for x in r["deviations"])
            print(f"| {r['socket']} | {d} | {r['30']:.2f} | {r['40']:.2f} | {r['best_ce']:.1f}° | {r['best']:.2f} |")
    print(f"\n{len(rows)} hips, {len(rows) * len(TARGET_CE)} solves in {time.perf_counter() - started:.0f} s")


if __name__ == "__main__":
    main()
