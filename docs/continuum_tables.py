"""The tables of docs/continuum.md, measured: ``python docs/continuum_tables.py``.

Each table is printed as Markdown with the command's own figures (this machine, the
date printed). Runs in a few minutes on 2 cores.
"""

from __future__ import annotations

import datetime
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from dea_engine import run
from tests.test_continuum import hemisphere, sphere_on_flat_layer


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


def layer_table(grid: int) -> None:
    """The same spheres on flat layers on the ``layer`` foundation, each against its FE."""
    print("| h (mm) | h/a (FE) | layer peak (MPa) | FE peak (MPa) | layer − FE, peak | layer − FE, area | time |")
    print("|---|---|---|---|---|---|---|")
    for h in (0.1, 0.25, 0.5, 1.0, 2.66, 5.0, 9.0):
        request = sphere_on_flat_layer(h, n=grid)
        request["cartilage"]["foundation"] = "layer"
        started = time.perf_counter()
        out = run(request)
        fe = out["cross_check"]
        a = np.sqrt(fe["contact_area_mm2"] / np.pi)
        print(
            f"| {h:g} | {h / a:.2f} | {out['summary']['peak_pressure_mpa']:.3f} | {fe['peak_pressure_mpa']:.3f} | "
            f"{fe['peak_difference_percent']:+.1f} % | {fe['area_difference_percent']:+.1f} % | "
            f"{time.perf_counter() - started:.1f} s |"
        )


if __name__ == "__main__":
    if "--layer" in sys.argv:
        print(f"measured {datetime.date.today()} with `python docs/continuum_tables.py --layer`\n")
        layer_table(25)
        sys.exit()
    print(f"measured {datetime.date.today()} with `python docs/continuum_tables.py`\n")
    hemisphere_table()
    print()
    flat_layer_table(int(sys.argv[1]) if len(sys.argv) > 1 else 25)
