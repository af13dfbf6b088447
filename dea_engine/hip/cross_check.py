"""``cross_check: {"method": "fe"}``: the finite-element twin of a hip_contact result.

The same model as the DEA's, as a continuum (CONTRACT.md, "Continuum additions"): the
articular surface (the DEA's mesh, its correction applied) extruded away from the head
by the cartilage thickness into quadratic tetrahedra (``fe.extrusion``), back face bonded,
front face in frictionless unilateral contact with the rigid head sphere, whose three
translations carry the case's force (``fe.contact``). Gaps are the DEA's: each front
triangle starts at its DEA element's gap (on a CT mesh, a refined triangle's own gap
along its element's normal), so that the two differ in the mechanics alone.

Material: the request's E and ν; a non-linear law has no ν, so its small-strain modulus
H_A0 is taken as the layer's E' with ν = 0.45 assumed (a warning says so).

Refinement (``LEVELS``): solved on the DEA's triangles with as many quadratic elements
through the thickness as keep them no thicker than ``MAX_ASPECT`` times the median edge
(``layers_for``), then again with each triangle cut in four, starting from the first
level's pressures. The result is the last level's, per DEA element (its children's
area-weighted mean); ``refinement.peak_change_percent`` is how far its peak moved on
that last refinement (in plane; ``docs/continuum.md`` shows the change through the
thickness too). Where the cartilage is thicker than the FE's contact radius, a warning
says that this figure leaves out the depth (``depth_warning``).
"""

from __future__ import annotations

import time

import numpy as np
from numpy.typing import NDArray

from ..errors import InputError
from ..laws import elastic_layer_moduli
from ..mesh_edges import unique_edges
from ..schemas import HipRequest, LinearCartilage
from ..solver import Solution
from .geometry import Articulation, gaps_along

FloatArray = NDArray[np.float64]

#: Triangles cut in four this many times at each level.
LEVELS = (0, 1)
#: Quadratic elements through the thickness: enough that none is thicker than this many
#: times the surface mesh's median edge (one for the typical hip: 2.66 mm on ~1.5 mm edges).
MAX_ASPECT = 2.0
#: ν of a non-linear law's layer (it has none): the linear law's default, assumed.
ASSUMED_POISSON = 0.45


def require_fe() -> None:
    """``InputError`` when the ``[fe]`` extra (scikit-fem) is not installed here."""
    try:
        import skfem  # noqa: F401
    except ImportError:
        raise InputError.at(
            "cross_check",
            "the finite-element twin needs scikit-fem, which is not installed here: pip install 'dea-engine[fe]'",
        ) from None


def material(cartilage) -> tuple[float, float, float, list[str]]:
    """(E MPa, ν, E'/h MPa/mm, warnings) of the layer for a contract ``cartilage``."""
    if isinstance(cartilage, LinearCartilage):
        e, nu, warnings = cartilage.youngs_modulus_mpa, cartilage.poisson_ratio, []
    else:
        nu = ASSUMED_POISSON
        e_prime = cartilage.aggregate_modulus_mpa
        e = e_prime * (1 + nu) * (1 - 2 * nu) / (1 - nu)
        warnings = [
            f"the {cartilage.law} law is not linear: the finite-element layer is linear elastic with its "
            f"small-strain modulus (E' = {e_prime:g} MPa) and an assumed Poisson ratio of {nu:g}"
        ]
    e_prime, _ = elastic_layer_moduli(e, nu)
    return e, nu, e_prime / cartilage.thickness_mm, warnings


def check(request: HipRequest, articulation: Articulation, labels: tuple[str, ...]) -> None:
    """Refuse, before anything runs, a cross-check that cannot be made: scikit-fem absent,
    a case label that is not a case, or a surface the extrusion cannot serve."""
    from ..fe.extrusion import LayerError, extrude

    spec = request.cross_check
    assert spec is not None
    require_fe()
    if spec.case != "peak" and spec.case not in labels:
        shown = ", ".join(repr(x) for x in labels[:5]) + (", ..." if len(labels) > 5 else "")
        raise InputError.at("cross_check.case", f"no case is labelled {spec.case!r}; give 'peak' or one of {shown}")
    try:  # vectorised: milliseconds even on a fine mesh
        extrude(articulation.vertices_mm, articulation.faces, -articulation.normals, request.cartilage.thickness_mm)
    except LayerError as exc:
        field = "geometry.faces" if request.geometry.kind == "mesh" else "cartilage.thickness_mm"
        raise InputError.at(field, str(exc)) from None


def depth_warning(thickness_mm: float, contact_area_mm2: float, layers: int) -> str | None:
    """What the refinement figure leaves out when the layer is thicker than the contact
    is wide (h > a, a = √(area/π)): the refinement cuts the surface and keeps the layers,
    and there the depth is not resolved. At h/a = 2.45 (docs/continuum.md, the wide
    layer) 5, 9 and 13 layers moved the FE peak −4.8 % and −1.4 %, where the surface's
    refinement said −0.6 %; on the hips (h/a 0.2–0.5) 1 to 2 layers moved it −0.9 %."""
    radius = float(np.sqrt(contact_area_mm2 / np.pi))
    if contact_area_mm2 <= 0.0 or thickness_mm <= radius:
        return None
    return (
        f"the cartilage ({thickness_mm:g} mm) is thicker than the FE's contact radius ({radius:.3g} mm; "
        f"h/a = {thickness_mm / radius:.2f}): its {layers} element layers through the thickness were not "
        "refined, so refinement.peak_change_percent leaves out the depth's error (at h/a 2.45, going from "
        "5 to 9 layers moved the FE peak by -4.8 %); compare a run with more (cross_check.layers)"
    )


def layers_for(articulation: Articulation, thickness_mm: float, requested: int | None = None) -> int:
    """Quadratic elements through the thickness: the request's ``cross_check.layers``,
    else as many as keep each no thicker than ``MAX_ASPECT`` median edges."""
    if requested is not None:
        return requested
    corners = articulation.vertices_mm[articulation.faces]
    edge = float(np.median(np.linalg.norm(corners - np.roll(corners, 1, axis=1), axis=2)))
    return max(1, int(np.ceil(thickness_mm / (MAX_ASPECT * edge))))


def level_unknowns(articulation: Articulation, thickness_mm: float, layers: int | None = None) -> list[int]:
    """Each level's unknowns (the result's ``refinement.dofs``), counted from the surface
    mesh alone, without extruding it: a cost a service can bound before it runs.

    A level's surface has v vertices and e edges (a cut in four adds a vertex on every
    edge: v + e, 2e + 3f, 4f). L prism layers cut into three tetrahedra each have
    (L + 1) v corners, and P2 nodes on L v vertical edges, (L + 1) e edges in the
    surfaces and L e diagonals of the side faces: (2L + 1)(v + e) nodes of 3 unknowns."""
    faces = articulation.faces
    v, f = len(articulation.vertices_mm), len(faces)
    e = len(unique_edges(faces)[0])
    layers = layers_for(articulation, thickness_mm, layers)
    counts = []
    for splits in LEVELS:
        vs, es, fs = v, e, f
        for _ in range(splits):
            vs, es, fs = vs + es, 2 * es + 3 * fs, 4 * fs
        counts.append(3 * (2 * layers + 1) * (vs + es))
    return counts


def chosen_case(request: HipRequest, labels: tuple[str, ...], peaks: FloatArray) -> int:
    """Index of the case to cross-check: the label given, or the DEA's peak case (the
    converged case of highest peak; the first when none converged)."""
    assert request.cross_check is not None
    if request.cross_check.case != "peak":
        return labels.index(request.cross_check.case)
    return int(np.nanargmax(peaks)) if np.any(np.isfinite(peaks)) else 0


def solve_level(
    request: HipRequest,
    articulation: Articulation,
    material_constants: tuple[float, float, float],
    force_n: FloatArray,
    splits: int,
    layers: int,
    start_mpa: FloatArray | None,
    frame_gaps_mm: FloatArray | None = None,
) -> dict:
    """One refinement level: the layer extruded, assembled and pressed. Its contact
    solution, its pressure per DEA element (the children's area-weighted mean, MPa), its
    contact area on the DEA's element areas (mm²), its unknowns and tetrahedra.
    ``frame_gaps_mm`` (n,): the case's own gaps to a head that is not the sphere (turned
    with its posture, ``hip.head``), each child taking its element's."""
    from ..fe.contact import solve_contact
    from ..fe.elastic import assemble
    from ..fe.extrusion import extrude

    youngs, poisson, winkler = material_constants
    layer = extrude(
        articulation.vertices_mm,
        articulation.faces,
        -articulation.normals,
        request.cartilage.thickness_mm,
        layers,
        splits,
    )
    parent = layer.parent
    if request.geometry.kind != "mesh":
        gaps = (articulation.gaps_mm if frame_gaps_mm is None else frame_gaps_mm)[parent]
    else:  # a refined CT triangle's own gap, along its element's normal
        centroids = layer.points_mm[layer.front].mean(axis=1)
        gaps = gaps_along(centroids, articulation.normals[parent], articulation.radius_mm)
        if frame_gaps_mm is not None:  # and the head's own shape there (a face that misses the head: no shift)
            with np.errstate(invalid="ignore"):
                shift = np.where(np.isfinite(articulation.gaps_mm), frame_gaps_mm - articulation.gaps_mm, 0.0)
            gaps = gaps + shift[parent]
    model = assemble(layer, youngs, poisson)
    contact = solve_contact(model, gaps, force_n, winkler, None if start_mpa is None else start_mpa[parent])
    n = len(articulation.areas_mm2)
    flat = np.bincount(parent, weights=model.areas_mm2, minlength=n)
    per_element = np.bincount(parent, weights=contact.pressure_mpa * model.areas_mm2, minlength=n) / flat
    # Contact area on the DEA's (spherical) element areas: each child's share of its element.
    touching = np.bincount(parent, weights=(contact.pressure_mpa > 0) * model.areas_mm2, minlength=n)
    return {
        "contact": contact,
        "pressure": per_element,
        "area": float((touching / flat) @ articulation.areas_mm2),
        "dofs": int(model.dofs),
        "tetrahedra": int(layer.tets.shape[1]),
    }


def _converged_figures(
    request: HipRequest, articulation: Articulation, levels: list[dict], layers: int, dea_pressure: FloatArray | None
) -> tuple[dict, float | None, list[str]]:
    """The converged twin's figures (its pressures, their peak, mean and area, and the
    DEA's differences from it where the DEA converged), the peak's change from the level
    before (None on one level) and a warning when the contact is too small for the layers."""
    last = levels[-1]
    pressure, area = last["pressure"], last["area"]
    peak = float(pressure.max())
    total = float(pressure @ articulation.areas_mm2)
    deep = depth_warning(request.cartilage.thickness_mm, area, layers)
    figures: dict = {
        "peak_pressure_mpa": peak,
        "mean_pressure_mpa": total / area if area > 0 else 0.0,
        "contact_area_mm2": area,
        "contact_area_percent": 100.0 * area / articulation.articular_area_mm2,
        "pressure_mpa": pressure.tolist(),
    }
    if dea_pressure is not None:
        dea_peak = float(dea_pressure.max())
        dea_area = float(articulation.areas_mm2[dea_pressure > 0].sum())
        figures["peak_difference_percent"] = 100.0 * (dea_peak - peak) / peak
        figures["area_difference_percent"] = 100.0 * (dea_area - area) / area
    change = float(100.0 * (peak - levels[-2]["pressure"].max()) / peak) if len(levels) > 1 else None
    return figures, change, [] if deep is None else [deep]


def fe_twin(
    request: HipRequest,
    articulation: Articulation,
    label: str,
    force_n: FloatArray,
    solution: Solution,
    progress=None,
    frame_gaps_mm: FloatArray | None = None,
) -> dict:
    """The contract's ``cross_check`` block for one case. ``progress(level)`` after each
    refinement level. A level that does not converge ends the check with its status and
    message; the DEA's result is not touched. ``frame_gaps_mm`` (n,): the case's gaps to
    the request's own head, when it is not the sphere."""
    from ..fe.elastic import solver_name

    started = time.perf_counter()
    youngs, poisson, winkler, warnings = material(request.cartilage)
    dea_converged = solution.status == "converged"
    dea_pressure = -solution.states[0].normal_stress if dea_converged else None
    assert request.cross_check is not None
    layers = layers_for(articulation, request.cartilage.thickness_mm, request.cross_check.layers)
    levels: list[dict] = []
    start = dea_pressure
    for number, splits in enumerate(LEVELS):
        constants = (youngs, poisson, winkler)
        levels.append(solve_level(request, articulation, constants, force_n, splits, layers, start, frame_gaps_mm))
        start = levels[-1]["pressure"]  # the next level starts from this one's pressures
        if progress is not None:
            progress(number + 1)
        if levels[-1]["contact"].status != "converged":
            break
    last = levels[-1]
    contact = last["contact"]
    out: dict = {
        "method": "fe",
        "case": label,
        "status": contact.status,
        "message": contact.message or None,
        "element": "quadratic tetrahedra (scikit-fem ElementTetP2)",
        "youngs_modulus_mpa": youngs,
        "poisson_ratio": poisson,
        "peak_pressure_mpa": None,
        "mean_pressure_mpa": None,
        "contact_area_mm2": None,
        "contact_area_percent": None,
        "peak_difference_percent": None,
        "area_difference_percent": None,
        "force_balance_error_n": contact.force_error_n,
        "max_penetration_mm": contact.penetration_mm,
        "head_displacement_mm": contact.translation_mm.tolist(),
        "pressure_mpa": None,
        "dofs": last["dofs"],
        "tetrahedra": last["tetrahedra"],
        "linear_solver": solver_name(),
        "seconds": None,
        "refinement": {
            "levels": len(levels),
            "splits": list(LEVELS[: len(levels)]),
            "layers": [layers] * len(levels),
            "dofs": [x["dofs"] for x in levels],
            "peak_pressure_mpa": [
                float(x["pressure"].max()) if x["contact"].status == "converged" else None for x in levels
            ],
            "peak_change_percent": None,
        },
        "warnings": warnings,
    }
    if contact.status == "converged":
        figures, change, deep = _converged_figures(request, articulation, levels, layers, dea_pressure)
        out |= figures
        out["refinement"]["peak_change_percent"] = change
        out["warnings"] = [*warnings, *deep]
    out["seconds"] = time.perf_counter() - started
    return out
