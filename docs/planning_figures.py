"""Draw docs/planning.md's figures and print its numbers, from the bundled examples.

    .venv/bin/python docs/planning_figures.py        # writes docs/img/planning_*.png, prints the tables

Every number printed is computed here, by the engine, on this machine.
"""

from __future__ import annotations

import copy
import json
import time
from pathlib import Path

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from dea_engine import run
from dea_engine.hip.analysis import articulation_for
from dea_engine.hip.indices import PLANE_INDICES, opening_axis, plane_index, rim_edges
from dea_engine.outputs.pictures import pressure_map_png, study_png
from dea_engine.schemas import HipRequest, parse

ROOT = Path(__file__).resolve().parents[1]
IMG = ROOT / "docs" / "img"
EXAMPLES = ROOT / "examples"


def _load(name: str) -> dict:
    return json.loads((EXAMPLES / name).read_text())


def indices_figure(request: dict, target: Path) -> None:
    """The three planes through the head centre, with the rim's crossings and each
    angle, and the opening axis: what each index measures."""
    req = parse(HipRequest, request)
    a = articulation_for(req)
    edges = rim_edges(a)
    points, pole = a.vertices_mm, a.pole
    figure = Figure(figsize=(12.0, 3.6), dpi=100)
    panels = [
        (
            "frontal plane (x = 0), seen from anterior",
            np.array([0, 0, 1.0]),
            np.array([0, 1.0, 0]),
            "lateral",
            [("lateral_ce_deg", "CE")],
        ),
        (
            "sagittal plane (z = 0), seen from lateral",
            np.array([1.0, 0, 0]),
            np.array([0, 1.0, 0]),
            "anterior",
            [("anterior_coverage_deg", "anterior"), ("posterior_coverage_deg", "posterior")],
        ),
        (
            "transverse plane (y = 0), seen from above",
            np.array([1.0, 0, 0]),
            np.array([0, 0, -1.0]),
            "anterior",
            [("anterior_sector_deg", "AASA"), ("posterior_sector_deg", "PASA")],
        ),
    ]
    for k, (title, right, up, right_name, names) in enumerate(panels):
        axes = figure.add_subplot(1, 4, k + 1)
        t = np.linspace(0, 2 * np.pi, 361)
        axes.plot(np.cos(t), np.sin(t), color="0.6", linewidth=1)
        for name, short in names:
            m, r, toward = PLANE_INDICES[name]
            value = plane_index(points, edges, pole, m, r, toward)
            if value is None:
                continue
            start = np.arctan2(pole @ toward, pole @ r)
            arc = np.radians(np.linspace(np.degrees(start), value, 100))
            direction = np.cos(arc)[:, None] * r + np.sin(arc)[:, None] * toward
            xy = np.stack([direction @ right, direction @ up], axis=1)
            axes.plot(*xy.T, color="tab:blue", linewidth=5, solid_capstyle="butt")
            end = np.cos(np.radians(value)) * r + np.sin(np.radians(value)) * toward
            ref = np.stack([[0, 0], [r @ right, r @ up]])
            axes.plot(*ref.T, color="black", linestyle="--", linewidth=1)
            axes.plot([0, end @ right], [0, end @ up], color="tab:red", linewidth=1.5)
            small = np.radians(np.linspace(0, value, 50))
            sweep = 0.35 * (np.cos(small)[:, None] * r + np.sin(small)[:, None] * toward)
            axes.plot(sweep @ right, sweep @ up, color="tab:red", linewidth=1)
            label = 1.32 * end
            axes.annotate(f"{short} {value:.1f}°", (label @ right, label @ up), ha="center", fontsize=8,
                          color="tab:red")  # fmt: skip
        axes.set_title(title, fontsize=8)
        axes.set_aspect("equal")
        axes.set_xlim(-1.6, 1.6)
        axes.set_ylim(-1.6, 1.6)
        axes.set_xticks([])
        axes.set_yticks([])
        axes.set_xlabel(f"→ {right_name}", fontsize=8)
    axes = figure.add_subplot(1, 4, 4)
    n = opening_axis(points, edges, pole)
    rim = points[edges].reshape(-1, 3) / a.radius_mm
    axes.plot(rim[:, 2], rim[:, 1], ".", color="tab:blue", markersize=1.5, label="rim (frontal view)")
    axes.annotate("", (n[2], n[1]), (0, 0), arrowprops={"arrowstyle": "->", "color": "tab:red"})
    inclination = np.degrees(np.arccos(-n[1]))
    anteversion = np.degrees(np.arctan2(n[0], n[2]))
    axes.plot([0, 0], [0, -1], "k--", linewidth=1)
    axes.set_title(f"opening axis n: inclination {inclination:.1f}°\n(from inferior), anteversion {anteversion:.1f}°",
                   fontsize=8)  # fmt: skip
    axes.set_aspect("equal")
    axes.set_xlim(-1.6, 1.6)
    axes.set_ylim(-1.6, 1.6)
    axes.set_xticks([])
    axes.set_yticks([])
    axes.set_xlabel("→ lateral", fontsize=8)
    figure.tight_layout()
    FigureCanvasAgg(figure).print_png(str(target))


def figures_of_merit(result: dict) -> dict:
    s = result["summary"]
    return {
        "peak_mpa": s["peak_pressure_mpa"],
        "mean_mpa": s["mean_pressure_mpa"],
        "area_mm2": s["contact_area_mm2"],
        "peak_exposure": s["peak_exposure_mpa_s"],
        "mean_exposure": s["mean_exposure_mpa_s"],
        "ce": result["geometry"]["indices"]["lateral_ce_deg"],
        "anterior": result["geometry"]["indices"]["anterior_coverage_deg"],
    }


def main() -> None:
    IMG.mkdir(exist_ok=True)
    typical, dysplastic, plan = (
        _load("typical_hip_radiograph.json"),
        _load("dysplastic_hip_radiograph.json"),
        _load("pao_plan.json"),
    )
    indices_figure(dysplastic, IMG / "planning_indices_dysplastic.png")
    indices_figure(typical, IMG / "planning_indices_typical.png")
    refined_plan = copy.deepcopy(plan)
    refined_plan["objective"]["refine"] = True
    started = time.perf_counter()
    study = run(refined_plan)
    seconds = time.perf_counter() - started
    (IMG / "planning_pao_grid.png").write_bytes(study_png(study))
    before, after = study["baseline"], study["refined_result"] or study["best_result"]
    scale = max(before["summary"]["peak_pressure_mpa"], after["summary"]["peak_pressure_mpa"])
    (IMG / "planning_pao_before.png").write_bytes(pressure_map_png(before, None, scale))
    (IMG / "planning_pao_after.png").write_bytes(pressure_map_png(after, None, scale))
    normal = run(typical)
    rows = {
        "dysplastic, before": figures_of_merit(before),
        f"best on the grid {study['best']['values']}": figures_of_merit(study["best_result"]),
        "refined " + str([round(v, 1) for v in study["refined"]["values"]]): figures_of_merit(after),
        "typical normal hip": figures_of_merit(normal),
    }
    print(f"study: {len(study['variants'])} variants + {study['refined']['evaluations']} refinement solves "
          f"in {seconds:.1f} s")  # fmt: skip
    print(f"{'':<34} {'peak':>6} {'mean':>6} {'area':>6} {'peak exp':>8} {'mean exp':>8} {'CE':>5} {'ant':>5}")
    for name, r in rows.items():
        print(f"{name:<34} {r['peak_mpa']:6.2f} {r['mean_mpa']:6.2f} {r['area_mm2']:6.0f} {r['peak_exposure']:8.3f} "
              f"{r['mean_exposure']:8.3f} {r['ce']:5.1f} {r['anterior']:5.1f}")  # fmt: skip
    b, a = rows["dysplastic, before"], figures_of_merit(after)

    def change(key: str) -> str:
        return f"{100 * (a[key] / b[key] - 1):+.0f} %"

    print(f"change: peak {change('peak_mpa')}, mean {change('mean_mpa')}, area {change('area_mm2')}, "
          f"peak exposure {change('peak_exposure')}, CE {a['ce'] - b['ce']:+.1f}°")  # fmt: skip
    # Where lateral coverage alone goes: the grid's anterior = 0 row, up to CE 42°.
    print("lateral correction alone (anterior 0): CE -> peak MPa")
    for v in study["variants"]:
        if v["values"][1] == 0:
            print(f"  {v['indices']['lateral_ce_deg']:5.1f}° -> {v['summary']['peak_pressure_mpa']:.2f}")


if __name__ == "__main__":
    main()
