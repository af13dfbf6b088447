"""Pictures of a hip result: a pressure map per case, a cycle plot, a GLB model, a study's grid.
What may be drawn of a result is decided in ``dea_engine.outputs`` (``render``).

Every function takes the contract result (a dict), so that a stored result can be drawn
again without solving. matplotlib's object API (``Figure`` + Agg canvas) keeps it free
of GUI state and safe in worker processes.

The pressure map shows the acetabulum seen from its opening, looking into the socket
along its pole. It uses an azimuthal equidistant projection: distance from the centre
is the polar angle from the pole (degrees), superior is up, and anterior is to the
right for a right hip (to the left for a left hip, which is the mirror image).
"""

from __future__ import annotations

import io
from dataclasses import dataclass

import numpy as np
import trimesh
from matplotlib import colormaps, patheffects
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.collections import LineCollection
from matplotlib.colors import ListedColormap
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.patches import Patch
from matplotlib.ticker import MaxNLocator
from numpy.typing import NDArray

from ..errors import InputError
from ..hip.cohort import figure as member_figure
from ..hip.meshing import frame_from_axis
from . import labels

FloatArray = NDArray[np.float64]
COLORMAP = "turbo"


def _case(result: dict, label: str | None) -> dict:
    cases = [c for c in result["cases"] if c["status"] == "converged"]
    if not cases:
        raise InputError.at("case", "no case of this result converged: there is no pressure map to draw")
    if label is None:
        label = result["summary"]["peak_case"]
    for case in cases:
        if case["label"] == label:
            return case
    raise InputError.at("case", f"no converged case labelled {label!r}; cases are {[c['label'] for c in cases]}")


def _view(result: dict) -> tuple[FloatArray, FloatArray, FloatArray]:
    """Unit vectors (pole, image right, image up) of the view from the socket's opening."""
    pole = np.asarray(result["geometry"]["pole"], dtype=np.float64)
    up = np.array([0.0, 1.0, 0.0]) - pole[1] * pole
    if np.linalg.norm(up) < 1e-9:
        up = frame_from_axis(pole)[0]
    up /= np.linalg.norm(up)
    right = np.cross(pole, up)
    return pole, right, up


def project(points: FloatArray, result: dict) -> FloatArray:
    """(n, 2) map coordinates (degrees) of (n, 3) points relative to the head centre."""
    pole, right, up = _view(result)
    d = points / np.linalg.norm(points, axis=1, keepdims=True)
    polar = np.degrees(np.arccos(np.clip(d @ pole, -1.0, 1.0)))
    planar = np.stack([d @ right, d @ up], axis=1)
    norm = np.linalg.norm(planar, axis=1, keepdims=True)
    return planar / np.where(norm > 0, norm, 1.0) * polar[:, None]


def _region_borders(faces: NDArray[np.intp], regions: list[str]) -> NDArray[np.intp]:
    """(k, 2) vertex pairs of edges shared by faces of different regions."""
    mesh = trimesh.Trimesh(vertices=np.zeros((faces.max() + 1, 3)), faces=faces, process=False)
    pairs = mesh.face_adjacency
    labels = np.asarray(regions)
    differ = labels[pairs[:, 0]] != labels[pairs[:, 1]]
    return mesh.face_adjacency_edges[differ]


def _png(figure: Figure) -> bytes:
    buffer = io.BytesIO()
    FigureCanvasAgg(figure).print_png(buffer)
    return buffer.getvalue()


#: Elements out of contact (p = 0) are drawn in this grey, apart from the colour scale,
#: so that no contact never reads as low pressure.
NO_CONTACT = "#c8c8c8"


def pressure_map_png(
    result: dict, label: str | None = None, vmax_mpa: float | None = None, reference: str | None = None
) -> bytes:
    """PNG of one case's pressure map (the peak case by default); its colour scale runs
    from 0 to the case's peak, or to ``vmax_mpa`` (to compare two maps on one scale).
    Elements out of contact are grey; the regions are named on the map, their borders
    in the legend; the title says the side, the activity (or case), the patient
    ``reference`` when given, and the contact."""
    figure = Figure(figsize=(6.6, 6.0), dpi=110)
    axes = figure.add_subplot()
    draw_pressure_map(figure, axes, result, label, vmax_mpa, reference)
    figure.tight_layout()
    return _png(figure)


def draw_pressure_map(
    figure: Figure,
    axes,
    result: dict,
    label: str | None = None,
    vmax_mpa: float | None = None,
    reference: str | None = None,
    title: str | None = None,
    colour_bar: bool = True,
):
    """One case's pressure map on ``axes`` with its colour bar (``pressure_map_png``);
    ``title`` instead of ``map_title``'s; without ``colour_bar`` the caller draws one
    for several maps (from the returned mappable)."""
    case = _case(result, label)
    vertices = np.asarray(result["mesh"]["vertices_mm"], dtype=np.float64)
    faces = np.asarray(result["mesh"]["faces"], dtype=np.intp)
    pressure = np.asarray(case["pressure_mpa"], dtype=np.float64)
    side = result["geometry"]["side"]
    xy = project(vertices, result)
    if side == "left":
        xy[:, 0] *= -1  # the mirror image: anterior on the left, as the clinician sees it
    colours = colormaps[COLORMAP].with_extremes(bad=NO_CONTACT)  # masked = out of contact
    mesh = axes.tripcolor(
        xy[:, 0],
        xy[:, 1],
        faces,
        facecolors=np.ma.masked_less_equal(pressure, 0.0),
        cmap=colours,
        vmin=0.0,
        vmax=vmax_mpa if vmax_mpa is not None else max(float(pressure.max()), 1e-12),
        edgecolors="none",
    )
    borders = _region_borders(faces, result["mesh"]["regions"])
    axes.add_collection(LineCollection(xy[borders], colors="white", linewidths=1.2))
    _name_regions(axes, xy, faces, result)
    peak = project(np.asarray([case["peak_location_mm"]]), result)[0]
    if side == "left":
        peak[0] *= -1
    axes.plot(*peak, marker="x", color="black", markersize=12, markeredgewidth=2.5)
    axes.annotate(
        f"peak {case['peak_pressure_mpa']:.2f} MPa\n{labels.label(case['peak_region'])}",
        peak,
        xytext=(8, 8) if peak[1] < 0 else (8, -26),  # toward the map's middle, clear of the title
        textcoords="offset points",
        fontsize=9,
        path_effects=[patheffects.withStroke(linewidth=2.5, foreground="white")],
    )
    if colour_bar:
        # a scale fixed below the peak saturates: its bar says so with an arrow at the top
        over = vmax_mpa is not None and float(pressure.max()) > vmax_mpa
        colourbar = figure.colorbar(mesh, ax=axes, shrink=0.85, extend="max" if over else "neither")
        fixed = f", scale fixed at {vmax_mpa:.3g}" if vmax_mpa is not None else ""
        colourbar.set_label("contact pressure (MPa)" + fixed)
    _map_frame(axes, xy, side)
    axes.set_title(
        title if title is not None else map_title(result, case, reference),
        fontsize=10,
        parse_math=False,  # a label is the client's text, drawn as written ("$" is no mathtext)
    )
    return mesh


def _map_frame(axes, xy: FloatArray, side: str) -> None:
    """A map's square frame, its axes' directions named for the side, and its legend."""
    extent = float(np.abs(xy).max()) * 1.08
    axes.set_xlim(-extent, extent)
    axes.set_ylim(-extent, extent)
    axes.set_aspect("equal")
    anterior_right = side != "left"
    axes.set_xlabel(
        ("posterior  <-  " if anterior_right else "anterior  <-  ")
        + "degrees from the pole"
        + ("  ->  anterior" if anterior_right else "  ->  posterior")
    )
    axes.set_ylabel("inferior  <-  degrees from the pole  ->  superior")
    axes.legend(
        handles=[
            Line2D([], [], color="white", linewidth=2, label="region border",
                   path_effects=[patheffects.withStroke(linewidth=4, foreground="0.3")]),
            Patch(facecolor=NO_CONTACT, edgecolor="0.5", label="no contact"),
            Line2D([], [], marker="x", color="black", linestyle="none", markersize=9, label="peak"),
        ],
        loc="upper center",
        bbox_to_anchor=(0.5, -0.11),
        ncol=3,
        frameon=False,
        fontsize=8,
    )  # fmt: skip


def cross_check_png(result: dict, reference: str | None = None) -> bytes:
    """PNG of the finite-element twin beside the DEA on its case: the DEA's map and the
    FE's on one colour scale (0 to the larger peak), and their difference DEA − FE (MPa,
    a diverging scale symmetric about 0). ``InputError`` when the result has no converged
    cross-check."""
    fe = result.get("cross_check")
    if fe is None or fe["status"] != "converged":
        raise InputError.at("cross_check", "this result has no converged finite-element cross-check to draw")
    case = _case(result, fe["case"])
    vertices = np.asarray(result["mesh"]["vertices_mm"], dtype=np.float64)
    faces = np.asarray(result["mesh"]["faces"], dtype=np.intp)
    dea = np.asarray(case["pressure_mpa"], dtype=np.float64)
    twin = np.asarray(fe["pressure_mpa"], dtype=np.float64)
    xy = project(vertices, result)
    if result["geometry"]["side"] == "left":
        xy[:, 0] *= -1  # the mirror image, as on the single map
    top = max(float(dea.max()), float(twin.max()), 1e-12)
    spread = max(float(np.abs(dea - twin).max()), 1e-12)
    figure = Figure(figsize=(15.0, 5.4), dpi=100)
    borders = _region_borders(faces, result["mesh"]["regions"])
    extent = float(np.abs(xy).max()) * 1.08
    panels = (
        (f"DEA (springs): peak {dea.max():.2f} MPa", np.ma.masked_less_equal(dea, 0.0), COLORMAP, 0.0, top),
        (f"FE (continuum): peak {twin.max():.2f} MPa", np.ma.masked_less_equal(twin, 0.0), COLORMAP, 0.0, top),
        (
            f"DEA − FE: peak {fe['peak_difference_percent']:+.1f} %, area {fe['area_difference_percent']:+.1f} %",
            np.ma.masked_where((dea <= 0) & (twin <= 0), dea - twin),
            "RdBu_r",
            -spread,
            spread,
        ),
    )
    for k, (title, values, cmap, low, high) in enumerate(panels):
        axes = figure.add_subplot(1, 3, k + 1)
        mesh = axes.tripcolor(
            xy[:, 0], xy[:, 1], faces, facecolors=values, cmap=colormaps[cmap].with_extremes(bad=NO_CONTACT),
            vmin=low, vmax=high, edgecolors="none",
        )  # fmt: skip
        axes.add_collection(LineCollection(xy[borders], colors="0.35" if k == 2 else "white", linewidths=1.0))
        axes.set_xlim(-extent, extent)
        axes.set_ylim(-extent, extent)
        axes.set_aspect("equal")
        axes.set_title(title, fontsize=10)
        axes.set_xticks([])
        axes.set_yticks([])
        figure.colorbar(mesh, ax=axes, shrink=0.8).set_label("DEA − FE (MPa)" if k == 2 else "contact pressure (MPa)")
    moved = fe["refinement"]["peak_change_percent"]
    title = map_title(result, case, reference).replace("\n", " · ") + f" · FE: {fe['dofs']} unknowns"
    if moved is not None:
        title += f", its last refinement moved its peak {moved:+.1f} %"
    figure.suptitle(title, fontsize=10, parse_math=False)
    figure.tight_layout()
    return _png(figure)


def map_title(result: dict, case: dict, reference: str | None = None) -> str:
    """ "right hip · normal walking 19% · patient REF" over "contact 67.5 % of 3626 mm²"."""
    what = labels.case_label(case["label"]) if result["loads"].get("activity") else case["label"]
    head = f"{result['geometry']['side']} hip · {what}" + (f" · patient {reference}" if reference else "")
    return f"{head}\ncontact {case['contact_area_percent']:.1f} % of {result['geometry']['articular_area_mm2']:.0f} mm²"


def _name_regions(axes, xy: FloatArray, faces: NDArray[np.intp], result: dict) -> None:
    """Each region's name at the area-weighted centre of its faces on the map."""
    centres = xy[faces].mean(axis=1)
    regions = np.asarray(result["mesh"]["regions"])
    areas = np.asarray(result["mesh"]["areas_mm2"], dtype=np.float64)
    for name in dict.fromkeys(result["mesh"]["regions"]):
        mine = regions == name
        where = (areas[mine] @ centres[mine]) / areas[mine].sum()
        axes.annotate(
            labels.label(name),
            where,
            ha="center",
            va="center",
            fontsize=8,
            color="black",
            path_effects=[patheffects.withStroke(linewidth=2.5, foreground="white")],
        )


def cycle_png(result: dict) -> bytes:
    """PNG of peak pressure and contact area over the cycle (cases with a cycle percent)."""
    cases = [c for c in result["cases"] if c["status"] == "converged" and c.get("cycle_percent") is not None]
    if len(cases) < 2:
        raise InputError.at("loads.frames", "a cycle plot needs an activity solved over its cycle (frames: cycle)")
    pct = np.array([c["cycle_percent"] for c in cases])
    figure = Figure(figsize=(7.0, 4.0), dpi=110)
    axes = figure.add_subplot()
    axes.plot(pct, [c["peak_pressure_mpa"] for c in cases], color="tab:red", label="peak pressure")
    axes.set_xlabel("cycle (%)")
    axes.set_ylabel("peak pressure (MPa)", color="tab:red")
    area = axes.twinx()
    area.plot(pct, [c["contact_area_percent"] for c in cases], color="tab:blue", label="contact area")
    area.set_ylabel("contact area (% of articular area)", color="tab:blue")
    area.set_ylim(0, 105)
    axes.set_ylim(bottom=0)
    axes.set_xlim(0, 100)
    axes.grid(alpha=0.3)
    axes.set_title(
        f"{result['loads']['activity'] or 'cycle'}: peak {result['summary']['peak_pressure_mpa']:.2f} MPa "
        f"at {result['summary']['cycle_percent']:g} %",
        fontsize=10,
        parse_math=False,
    )
    figure.tight_layout()
    return _png(figure)


def head_view_xy(points: FloatArray, side: str) -> FloatArray:
    """(n, 2) map coordinates (degrees) of points on the femoral head (n, 3), seen from
    above: distance from the middle is the angle from the head's top (+y), lateral is to
    the right and anterior up (a left hip mirrored, so lateral is to the left)."""
    d = points / np.linalg.norm(points, axis=1, keepdims=True)
    polar = np.degrees(np.arccos(np.clip(d[:, 1], -1.0, 1.0)))
    planar = np.stack([d[:, 2] if side != "left" else -d[:, 2], d[:, 0]], axis=1)
    norm = np.linalg.norm(planar, axis=1, keepdims=True)
    return planar / np.where(norm > 0, norm, 1.0) * polar[:, None]


def femoral_head_png(result: dict, reference: str | None = None) -> bytes:
    """PNG of the femoral head's map (``femoral_head``): its peak pressure over the cases
    and, over a cycle, its exposure, on the upper hemisphere seen from above, with a
    lesion's outline (``lesion``) in black. Faces never loaded are grey."""
    head = result["femoral_head"]
    vertices = np.asarray(head["vertices_mm"], dtype=np.float64)
    faces = np.asarray(head["faces"], dtype=np.intp)
    upper = (vertices[faces][:, :, 1] > -0.05 * result["geometry"]["head_radius_mm"]).all(axis=1)
    xy = head_view_xy(vertices, result["geometry"]["side"])
    maps = [("peak pressure over the cases (MPa)", head["peak_pressure_mpa"])]
    if head.get("exposure_mpa_s") is not None:
        maps.append(("exposure over the cycle (MPa·s)", head["exposure_mpa_s"]))
    figure = Figure(figsize=(5.6 * len(maps), 5.6), dpi=110)
    outline = None
    if result.get("lesion") is not None:
        inside = np.zeros(len(faces), dtype=bool)
        inside[np.asarray(result["lesion"]["faces"], dtype=np.intp)] = True
        outline = _region_borders(faces, ["lesion" if i else "intact" for i in inside])
    for k, (label, values) in enumerate(maps):
        axes = figure.add_subplot(1, len(maps), k + 1)
        values = np.asarray(values, dtype=np.float64)
        mesh = axes.tripcolor(
            xy[:, 0],
            xy[:, 1],
            faces[upper],
            facecolors=np.ma.masked_less_equal(values[upper], 0.0),
            cmap=colormaps[COLORMAP].with_extremes(bad=NO_CONTACT),
            vmin=0.0,
            vmax=max(float(values.max()), 1e-12),
            edgecolors="none",
        )
        if outline is not None and len(outline):
            axes.add_collection(LineCollection(xy[outline], colors="black", linewidths=1.6))
        figure.colorbar(mesh, ax=axes, shrink=0.8).set_label(label)
        axes.set_xlim(-95, 95)
        axes.set_ylim(-95, 95)
        axes.set_aspect("equal")
        lateral_right = result["geometry"]["side"] != "left"
        axes.set_xlabel(
            ("medial <- " if lateral_right else "lateral <- ")
            + "degrees from the top"
            + (" -> lateral" if lateral_right else " -> medial")
        )
        axes.set_ylabel("posterior <- degrees from the top -> anterior")
    title = f"femoral head, {result['geometry']['side']} hip, seen from above"
    if reference:
        title = f"{reference}: {title}"
    lesion = result.get("lesion")
    if lesion is not None:
        title += (
            f"\nlesion (black): JIC {lesion['jic_type']}, {lesion['area_mm2']:.0f} mm², peak "
            f"{lesion['peak_pressure_mpa']:.2f} MPa"
        )
    figure.suptitle(title, fontsize=10, parse_math=False)
    figure.tight_layout()
    return _png(figure)


def pressure_glb(result: dict, label: str | None = None) -> bytes:
    """GLB (binary glTF) of the acetabular surface, pressure as vertex colours (turbo,
    0 to the case's peak), vertices in mm relative to the head centre; beside it (moved
    2.5 head radii laterally, +z), the femoral head with its peak over the cases, on
    the same colour scale when the result has its map (nodes ``acetabulum`` and
    ``femoral_head``)."""
    case = _case(result, label)
    vertices = np.asarray(result["mesh"]["vertices_mm"], dtype=np.float64)
    faces = np.asarray(result["mesh"]["faces"], dtype=np.intp)
    pressure = np.asarray(case["pressure_mpa"], dtype=np.float64)
    areas = np.asarray(result["mesh"]["areas_mm2"], dtype=np.float64)
    # Vertex pressure: area-weighted mean of the faces around it.
    weight = np.zeros(len(vertices))
    total = np.zeros(len(vertices))
    for k in range(3):
        np.add.at(weight, faces[:, k], areas)
        np.add.at(total, faces[:, k], areas * pressure)
    vertex_pressure = total / np.where(weight > 0, weight, 1.0)
    scale = max(float(pressure.max()), 1e-12)
    colours = (colormaps[COLORMAP](vertex_pressure / scale) * 255).astype(np.uint8)
    mesh = trimesh.Trimesh(vertices, faces, vertex_colors=colours, process=False)
    head = result.get("femoral_head")
    if head is None or head.get("peak_pressure_mpa") is None:
        return mesh.export(file_type="glb")
    scene = trimesh.Scene()
    scene.add_geometry(mesh, node_name="acetabulum", geom_name="acetabulum")
    head_faces = np.asarray(head["faces"], dtype=np.intp)
    head_colours = (colormaps[COLORMAP](np.clip(np.asarray(head["peak_pressure_mpa"]) / scale, 0, 1)) * 255).astype(
        np.uint8
    )
    lateral = np.array([0.0, 0.0, 2.5 * result["geometry"]["head_radius_mm"]])
    beside = np.asarray(head["vertices_mm"], dtype=np.float64) + lateral
    ball = trimesh.Trimesh(beside, head_faces, face_colors=head_colours, process=False)
    scene.add_geometry(ball, node_name="femoral_head", geom_name="femoral_head")
    return scene.export(file_type="glb")


# ---------------------------------------------------------------- studies


#: What ``variant=`` may name in a study's pictures, and the result each one is.
INFEASIBLE = "infeasible (outside a bound, or not converged)"


def study_png(result: dict) -> bytes:
    """PNG of a study's objective (or, without one, the peak pressure) over its grid: a
    heat map over the first two axes, or a line over a single one. Infeasible variants
    are crossed out, the best is starred, the refined point (where it improved) is a
    diamond. With more than two axes, the others are held at the best variant's values
    (or their first ones)."""
    figure = Figure(figsize=(6.8, 5.0), dpi=110)
    draw_study(figure, figure.add_subplot(), result)
    figure.tight_layout()
    return _png(figure)


def draw_study(figure: Figure, axes, result: dict) -> None:
    """A study's grid on ``axes`` (``study_png``)."""
    objective = result["objective"]
    metric = (objective["minimise"] or objective["maximise"]) if objective else "peak_pressure_mpa"
    axes_in = result["axes"]
    best = result["best"]
    held = best["values"] if best else [a["values"][0] for a in axes_in]
    shown = [
        (k, v)
        for k, v in enumerate(result["variants"])
        if all(v["values"][i] == held[i] for i in range(2, len(axes_in)))
    ]
    grid = _StudyGrid(
        first=np.array([v["values"][0] for _, v in shown], dtype=np.float64),
        second=None if len(axes_in) == 1 else np.array([v["values"][1] for _, v in shown], dtype=np.float64),
        value=np.array([np.nan if v["summary"].get(metric) is None else v["summary"][metric] for _, v in shown]),
        feasible=np.array([v["feasible"] for _, v in shown], dtype=bool),
        best=next((k for k, (index, _) in enumerate(shown) if best and index == best["variant"]), None),
    )
    refined = result.get("refined")
    if refined is not None and not refined["improved"]:
        refined = None  # it found nothing better than the grid's best: nothing to mark
    if grid.second is None:
        _study_line(axes, grid, axes_in[0]["path"], metric, refined)
    else:
        _study_map(figure, axes, grid, (axes_in[0]["path"], axes_in[1]["path"]), metric, refined)
    axes.set_title(_study_title(objective, metric, axes_in, held), fontsize=9, parse_math=False)


@dataclass(frozen=True)
class _StudyGrid:
    """The variants shown: their first (and second) axis values, the metric, which are
    feasible, and the position of the best among them (None: not shown)."""

    first: FloatArray
    second: FloatArray | None
    value: FloatArray
    feasible: NDArray[np.bool_]
    best: int | None


def _star(axes, x: float, y: float) -> None:
    axes.plot(x, y, marker="*", color="gold", markeredgecolor="black", markersize=18, label="best")


def _refined_mark(axes, x: float, y: float, value: float | None) -> None:
    """The refinement's point (``refined``), off the grid: a diamond, its value beside it."""
    label = "refined" + ("" if value is None else f" {value:.3g}")
    axes.plot(x, y, marker="D", color="white", markeredgecolor="black", markersize=9, linestyle="none", label=label)


def grid_colours() -> ListedColormap:
    """The viewer's grid colours (``viewer/src/study.js``): turbo from 5 % to 95 %."""
    return ListedColormap(colormaps[COLORMAP](np.linspace(0.05, 0.95, 256)))


def _study_line(axes, grid: _StudyGrid, path: str, metric: str, refined: dict | None) -> None:
    """One axis: the metric along it, the infeasible crossed out, the best starred, the
    refined point (``refined``, when it improved) marked."""
    order = np.argsort(grid.first)
    axes.plot(grid.first[order], grid.value[order], color="tab:red", marker="o", label="variants")
    axes.plot(grid.first[~grid.feasible], grid.value[~grid.feasible], "kx", markersize=10, label=INFEASIBLE)
    if grid.best is not None:
        _star(axes, grid.first[grid.best], grid.value[grid.best])
    if refined is not None:
        _refined_mark(axes, refined["values"][0], refined["value"], refined["value"])
    axes.set_xlabel(labels.titled(path))
    axes.set_ylabel(labels.titled(metric))
    axes.grid(alpha=0.3)
    axes.legend(fontsize=8)


def _study_map(figure, axes, grid: _StudyGrid, paths: tuple[str, str], metric: str, refined: dict | None) -> None:
    """Two axes: the metric as a heat map (the viewer's colours, ``grid_colours``) with
    each cell's value written in it; the refined point marked where it improved."""
    first, second = grid.first, grid.second
    assert second is not None
    xs, ys = np.unique(first), np.unique(second)
    cells = np.full((len(ys), len(xs)), np.nan)
    cells[np.searchsorted(ys, second), np.searchsorted(xs, first)] = grid.value
    image = axes.pcolormesh(_edges(xs), _edges(ys), cells, cmap=grid_colours(), shading="flat")
    figure.colorbar(image, ax=axes, shrink=0.85).set_label(labels.titled(metric))
    outline = [patheffects.withStroke(linewidth=3.5, foreground="black")]
    axes.plot(
        first[~grid.feasible],
        second[~grid.feasible],
        "x",
        color="white",
        markersize=11,
        markeredgewidth=2.0,
        path_effects=outline,
        label=INFEASIBLE,
    )
    halo = [patheffects.withStroke(linewidth=2, foreground="white")]
    for k, value in enumerate(grid.value):
        axes.annotate(
            f"{value:.3g}",
            (first[k], second[k]),
            ha="center",
            va="bottom",
            fontsize=7,
            xytext=(0, 7),
            textcoords="offset points",
            color="black",
            path_effects=halo,
        )
    if grid.best is not None:
        _star(axes, first[grid.best], second[grid.best])
    if refined is not None:
        _refined_mark(axes, refined["values"][0], refined["values"][1], refined["value"])
    axes.set_xlabel(labels.titled(paths[0]))
    axes.set_ylabel(labels.titled(paths[1]))
    axes.legend(fontsize=8, loc="upper center", bbox_to_anchor=(0.5, -0.13), ncol=3, frameon=False)


def _study_title(objective: dict | None, metric: str, axes_in: list[dict], held: list[float]) -> str:
    """What is optimised subject to what, and the values the further axes are held at."""
    goal = ("minimise" if objective["minimise"] else "maximise") if objective else "no objective: shown"
    bounds = bounds_text(objective) if objective else ""
    title = f"{goal} {labels.label(metric)}" + (f" subject to {bounds}" if bounds else "")
    if len(axes_in) > 2:
        title += (
            "\n("
            + ", ".join(f"{labels.titled(a['path'])} = {held[i]:g}" for i, a in enumerate(axes_in) if i >= 2)
            + ")"
        )
    return title


def bounds_text(objective: dict) -> str:
    """ "25 ≤ lateral CE angle ≤ 40 °, ..." for an objective's bounds."""
    return ", ".join(
        (f"{b['min']:g} ≤ " if b["min"] is not None else "")
        + labels.label(b["metric"])
        + (f" ≤ {b['max']:g}" if b["max"] is not None else "")
        + (f" {labels.unit(b['metric'])}" if labels.unit(b["metric"]) else "")
        for b in objective["subject_to"]
    )


def _edges(centres: FloatArray) -> FloatArray:
    """Cell edges around sorted cell centres (half-way between; one unit wide alone)."""
    if len(centres) == 1:
        return np.array([centres[0] - 0.5, centres[0] + 0.5])
    mid = 0.5 * (centres[1:] + centres[:-1])
    return np.concatenate([[2 * centres[0] - mid[0]], mid, [2 * centres[-1] - mid[-1]]])


def cohort_png(result: dict, reference: str | None = None) -> bytes:
    """PNG of a cohort's statistics: one panel a figure the request named, the members'
    values as a histogram with each member a tick beneath it, the median (solid) and the
    5th and 95th percentiles (dashed) marked, and n, mean and sd in the panel's title.
    A figure no member has is a panel that says so."""
    names = list(result["statistics"])
    columns = 1 if len(names) == 1 else 2
    rows = -(-len(names) // columns)
    figure = Figure(figsize=(4.2 * columns, 2.9 * rows + 0.5), dpi=110)
    succeeded = [m for m in result["members"] if m["status"] == "succeeded"]
    for k, name in enumerate(names):
        axes = figure.add_subplot(rows, columns, k + 1)
        _cohort_panel(axes, name, result["statistics"][name], [member_figure(m, name) for m in succeeded])
    counts = result["summary"]
    title = f"cohort of {counts['members']} hips: {counts['succeeded']} solved, {counts['failed']} failed"
    figure.suptitle(title + (f" · {reference}" if reference else ""), fontsize=10)
    figure.tight_layout()
    return _png(figure)


def _cohort_panel(axes, name: str, stats: dict, values: list[float | None]) -> None:
    shown = np.array([v for v in values if v is not None], dtype=np.float64)
    axes.set_xlabel(labels.titled(name), fontsize=8)
    axes.tick_params(labelsize=7)
    if not len(shown):
        axes.text(0.5, 0.5, "no member has this figure", ha="center", va="center", transform=axes.transAxes)
        axes.set_yticks([])
        return
    axes.hist(shown, bins=min(30, max(5, int(np.sqrt(len(shown))) + 1)), color="#4c72b0", alpha=0.85)
    axes.plot(shown, np.zeros_like(shown), "|", color="black", markersize=8, clip_on=False)
    axes.axvline(stats["median"], color="#c44e52", linewidth=1.5)
    for quantile in ("p5", "p95"):
        axes.axvline(stats[quantile], color="#c44e52", linewidth=1.0, linestyle="--")
    spread = "" if stats["sd"] is None else f", sd {stats['sd']:.3g}"
    axes.set_title(f"n {stats['n']}, mean {stats['mean']:.3g}{spread}; median, p5-p95", fontsize=8)
    axes.set_ylabel("members", fontsize=8)
    axes.yaxis.set_major_locator(MaxNLocator(integer=True))
