"""The tables of docs/continuum.md, measured: ``python docs/continuum_tables.py``.

Each table is printed as Markdown with the command's own figures (this machine, the
date printed). Runs in a few minutes on 2 cores. ``--layer``, the ``layer`` foundation's
tables, takes longer (its h = 20 mm row alone took 522 s); ``--wide``, the thick layer
on a wide square, about 20 minutes and 12 GB.
"""

from __future__ import annotations

import datetime
import json
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from dea_engine import run  # noqa: E402
from tests.test_continuum import hemisphere, sphere_on_flat_layer, sphere_on_wide_layer  # noqa: E402
from tests.test_layer import layered  # noqa: E402


def hemisphere_table() -> None:
    print(
        "| load off the axis | DEA peak (MPa) | FE peak (MPa) | DEA − FE, peak | DEA − FE, area "
        "| FE refinement | time |"
    )
    print("|---|---|---|---|---|---|---|")
    for tilt in (0.0, 5.0, 10.0, 20.0, 30.0):
        req = hemisphere(tilt, 2.0)
        started = time.perf_counter()
        out = run(req)
        fe = out["cross_check"]
        print(
            f"| {tilt:g}° | {out['summary']['peak_pressure_mpa']:.4f} | {fe['peak_pressure_mpa']:.4f} | "
            f"{fe['peak_difference_percent']:+.2f} % | {fe['area_difference_percent']:+.2f} % | "
            f"{fe['refinement']['peak_change_percent']:+.2f} % | {time.perf_counter() - started:.1f} s |"
        )


def flat_layer_table(grid: int) -> None:
    print(
        "| h (mm) | h/a (FE) | Winkler peak (MPa) | FE peak (MPa) | Winkler − FE, peak "
        "| Winkler − FE, area | FE refinement | layers | time |"
    )
    print("|---|---|---|---|---|---|---|---|---|")
    for h in (0.1, 0.25, 0.5, 1.0, 2.66, 5.0, 9.0):
        started = time.perf_counter()
        out = run(sphere_on_flat_layer(h, n=grid))
        fe = out["cross_check"]
        a = np.sqrt(fe["contact_area_mm2"] / np.pi)
        print(
            f"| {h:g} | {h / a:.2f} | {out['summary']['peak_pressure_mpa']:.3f} | {fe['peak_pressure_mpa']:.3f} | "
            f"{fe['peak_difference_percent']:+.1f} % | {fe['area_difference_percent']:+.1f} % | "
            f"{fe['refinement']['peak_change_percent']:+.2f} % | {fe['refinement']['layers'][-1]} | "
            f"{time.perf_counter() - started:.1f} s |"
        )


def layer_hemisphere_table() -> None:
    """The congruent hemisphere on the ``layer`` foundation, against Winkler and the FE."""
    print(
        "| load off the axis | layer peak (MPa) | FE peak (MPa) | layer − FE, peak "
        "| layer − FE, area | layer − Winkler, peak |"
    )
    print("|---|---|---|---|---|---|")
    for tilt in (0.0, 5.0, 10.0, 20.0, 30.0):
        req = hemisphere(tilt, 2.0)
        winkler = run({k: v for k, v in req.items() if k != "cross_check"})["summary"]["peak_pressure_mpa"]
        out = run(layered(req))
        fe, peak = out["cross_check"], out["summary"]["peak_pressure_mpa"]
        print(
            f"| {tilt:g}° | {peak:.4f} | {fe['peak_pressure_mpa']:.4f} | {fe['peak_difference_percent']:+.2f} % | "
            f"{fe['area_difference_percent']:+.2f} % | {100 * (peak / winkler - 1):+.2f} % |"
        )


def layer_hip_line() -> None:
    """The bundled hips' walking peak on both foundations, each against the FE."""
    for hip, example in (("typical", "typical_hip_radiograph.json"), ("dysplastic", "dysplastic_hip_radiograph.json")):
        req = json.loads((ROOT / "examples" / example).read_text())
        req["loads"]["frames"] = "peak"
        req["cross_check"] = {"method": "fe"}
        for name, request in (("winkler", req), ("layer", layered(req))):
            out = run(request)
            fe, summary = out["cross_check"], out["summary"]
            print(
                f"- {hip} hip, {name}: peak {summary['peak_pressure_mpa']:.3f} MPa ({summary['peak_region']}), "
                f"FE {fe['peak_pressure_mpa']:.3f}; {name} − FE {fe['peak_difference_percent']:+.1f} % in peak, "
                f"{fe['area_difference_percent']:+.1f} % in area; FE refinement "
                f"{fe['refinement']['peak_change_percent']:+.2f} %"
            )


def layer_table(grid: int) -> None:
    """The same spheres on flat layers on the ``layer`` foundation, each against its FE,
    with Winkler's peak beside them."""
    print(
        "| h (mm) | h/a (FE) | Winkler − FE, peak | layer peak (MPa) | FE peak (MPa) | layer − FE, peak "
        "| layer − FE, area | time |"
    )
    print("|---|---|---|---|---|---|---|---|")
    for h in (0.1, 0.25, 0.5, 1.0, 2.66, 5.0, 9.0, 20.0):  # 20 mm: 5 minutes and 7 GB for its FE
        request = sphere_on_flat_layer(h, n=grid)
        winkler = run({k: v for k, v in request.items() if k != "cross_check"})["summary"]["peak_pressure_mpa"]
        started = time.perf_counter()
        out = run(layered(request))
        fe = out["cross_check"]
        a = np.sqrt(fe["contact_area_mm2"] / np.pi)
        print(
            f"| {h:g} | {h / a:.2f} | {100 * (winkler / fe['peak_pressure_mpa'] - 1):+.1f} % | "
            f"{out['summary']['peak_pressure_mpa']:.3f} | {fe['peak_pressure_mpa']:.3f} | "
            f"{fe['peak_difference_percent']:+.1f} % | {fe['area_difference_percent']:+.1f} % | "
            f"{time.perf_counter() - started:.1f} s |"
        )


def wide_layer_table(fe_layers: tuple[int, ...] = (5, 9, 13)) -> None:
    """h = 20 mm (h/a ≈ 2.4) on the wide square: the FE on 25 × 25 vertices with more and
    more element layers through the thickness (``cross_check.layers``: the cross-check
    refines the surface, not the depth), then Winkler and ``layer`` on finer and finer
    meshes of the same square."""
    print("| FE layers | unknowns | FE peak (MPa) | FE area (mm²) | FE surface refinement, peak | time |")
    print("|---|---|---|---|---|---|")
    for layers in fe_layers:
        started = time.perf_counter()
        fe = run(layered(sphere_on_wide_layer(25, layers)))["cross_check"]
        print(
            f"| {layers} | {fe['refinement']['dofs'][-1]:,} | {fe['peak_pressure_mpa']:.3f} | "
            f"{fe['contact_area_mm2']:.1f} | {fe['refinement']['peak_change_percent']:+.2f} % | "
            f"{time.perf_counter() - started:.0f} s |"
        )
    print()
    print(
        "| vertices | centre spacing (mm) | Winkler peak (MPa) | Winkler area (mm²) "
        "| layer peak (MPa) | layer area (mm²) |"
    )
    print("|---|---|---|---|---|---|")
    for n in (17, 25, 49, 97, 193):
        request = sphere_on_wide_layer(n)
        del request["cross_check"]
        winkler, layer = run(request)["summary"], run(layered(request))["summary"]
        x = request["geometry"]["vertices_mm"]
        spacing = x[n // 2 + 1][0] - x[n // 2][0]
        print(
            f"| {n} × {n} | {spacing:.3f} | {winkler['peak_pressure_mpa']:.3f} | {winkler['contact_area_mm2']:.1f} | "
            f"{layer['peak_pressure_mpa']:.3f} | {layer['contact_area_mm2']:.1f} |"
        )


if __name__ == "__main__":
    if "--wide" in sys.argv:  # its 13-layer FE alone took 756 s and 12 GB
        print(f"measured {datetime.date.today()} with `python docs/continuum_tables.py --wide`\n")
        wide_layer_table()
        sys.exit()
    if "--layer" in sys.argv:
        print(f"measured {datetime.date.today()} with `python docs/continuum_tables.py --layer`\n")
        layer_hemisphere_table()
        print()
        layer_table(25)
        print()
        layer_hip_line()
        sys.exit()
    print(f"measured {datetime.date.today()} with `python docs/continuum_tables.py`\n")
    hemisphere_table()
    print()
    flat_layer_table(int(sys.argv[1]) if len(sys.argv) > 1 else 25)
