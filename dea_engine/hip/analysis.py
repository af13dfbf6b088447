"""The ``"hip_contact"`` analysis: request -> articulation -> springs -> frames -> result.

The acetabulum is fixed and the femoral head is a free rigid body. Only its three
translations are unknowns. Frictionless springs on a sphere, all normal to it, carry
no moment about its centre, so the head's rotation is set by the posture and not by the
contact; it takes no part in the equilibrium (seed sec. 4.2: shear resistance ignored).
One compression-only spring sits at each element centroid, along its normal (seed sec.
3, 4.2), with stiffness from the cartilage law (linear k = E'/h, or non-linear).

Frames of a cycle share the mesh and the spring rows, and each frame starts from the
previous frame's solution.
"""

from __future__ import annotations

import dataclasses

import numpy as np
from numpy.typing import NDArray

from .. import cost
from ..errors import FieldProblem, InputError
from ..foundations import foundation_of
from ..laws import cartilage_law
from ..schemas import (
    ActivityLoads,
    HipCases,
    HipGeometry,
    HipRequest,
    MeshGeometry,
    RadiographGeometry,
    SphericalCapGeometry,
    parse,
)
from ..solver import SolverOptions, SpringSystem
from ..springs import SpringGroup
from ..version import __version__
from . import cross_check, femur, head
from . import loads as hip_loads
from .correction import corrected
from .geometry import (
    REGIONS,
    Articulation,
    cap_articulation,
    head_radius_mm,
    mesh_articulation,
    radiograph_articulation,
)
from .indices import coverage_indices
from .loads import Frames
from .results import hip_result

FloatArray = NDArray[np.float64]


def articulation_for(request: HipRequest) -> Articulation:
    """The articular surface of a checked request (meshed, regions labelled, corrected)."""
    return articulation_of(request.geometry, request.mesh.element_area_mm2)


def articulation_of(geometry: HipGeometry, area: float) -> Articulation:
    """The articular surface of a checked geometry, meshed at ``area`` mm² an element,
    with its ``correction`` applied (``hip.correction``)."""
    return corrected(uncorrected_articulation(geometry, area), geometry.correction)


def uncorrected_articulation(geometry: HipGeometry, area: float) -> Articulation:
    """The articular surface as described, before any correction turns it, with its
    head's sphericity (``head.sphericity_mm``; a correction turns the socket only)."""
    if isinstance(geometry, MeshGeometry):
        articulation = mesh_articulation(geometry)
    elif isinstance(geometry, SphericalCapGeometry):
        articulation = cap_articulation(geometry, area)
    else:
        assert isinstance(geometry, RadiographGeometry)
        articulation = radiograph_articulation(geometry, area)
    if head.is_sphere(geometry.head):
        return articulation
    return dataclasses.replace(
        articulation, head_sphericity_mm=head.sphericity_mm(geometry.head, articulation, geometry)
    )


def frames_for(request: HipRequest) -> Frames:
    """Explicit cases, or an activity's peak instant or whole cycle (N, joint frame)."""
    loads = request.loads
    if isinstance(loads, HipCases):
        forces = np.asarray([c.force_n for c in loads.cases], dtype=np.float64)
        problems = [
            FieldProblem(f"loads.cases[{k}].force_n", "a zero force: there is nothing to solve")
            for k in np.flatnonzero(np.linalg.norm(forces, axis=1) == 0)
        ]
        labels = [c.label for c in loads.cases]
        if len(set(labels)) != len(labels):
            problems.append(FieldProblem("loads.cases", "labels must be unique"))
        if problems:
            raise InputError(problems)
        return Frames(tuple(labels), forces, None, None, None, False, None)
    assert isinstance(loads, ActivityLoads)
    measured = hip_loads.activity_forces(loads.activity)
    pct = measured.cycle_percent
    if loads.posture is not None:
        posture = np.tile(
            [loads.posture.flexion_deg, loads.posture.adduction_deg, loads.posture.rotation_deg], (len(pct), 1)
        )
    elif loads.posture_curve is not None:
        keys = {
            angle: [(k.cycle_percent, getattr(k, angle)) for k in loads.posture_curve]
            for angle in hip_loads.POSTURE_ANGLES
        }
        posture = hip_loads.posture_at(keys, pct)
    else:
        posture = hip_loads.posture_at(hip_loads.TYPICAL_POSTURES[loads.activity], pct)
    forces = hip_loads.acetabulum_forces(measured, loads.body_weight_n, posture)
    chosen = np.arange(len(pct)) if loads.frames == "cycle" else np.array([measured.peak_index])
    duration = loads.cycle_duration_s or hip_loads.CYCLE_DURATIONS_S[loads.activity]
    return Frames(
        tuple(f"{loads.activity} {pct[k]:g}%" for k in chosen),
        forces[chosen],
        pct[chosen],
        loads.body_weight_n,
        posture[chosen],
        loads.posture is None and loads.posture_curve is None,
        loads.activity,
        duration,
        loads.cycle_duration_s is None,
    )


def spring_system(articulation: Articulation, request: HipRequest) -> SpringSystem:
    """One compression-only spring per element on the head's three translations (eq. 20–22:
    for a translation the row n_iᵀ B_i is the spring's direction n_i)."""
    law, thickness = cartilage_law(request.cartilage)
    group = SpringGroup(
        columns=np.arange(3),
        normal_rows=np.asfortranarray(articulation.normals),
        tangent_rows=None,
        areas_mm2=articulation.areas_mm2,
        gaps_mm=articulation.gaps_mm,
        thickness_mm=thickness,
        law=law,
        behaviour="compression_only",
        shear_stiffness=0.0,
        shear_mode="in_contact",
    )
    return SpringSystem(
        (group,),
        3,
        np.zeros(3, dtype=bool),
        articulation.radius_mm,
        ("head u_x (anterior)", "head u_y (superior)", "head u_z (lateral)"),
    )


def head_gaps(
    req: HipRequest, articulation: Articulation, frames: Frames, check_only: bool = False
) -> FloatArray | None:
    """(k, n) each frame's gaps to the request's own head (``hip.head``), or None for the
    sphere; ``InputError`` at ``geometry.head`` for a head that cannot be. ``check_only``:
    the checks alone, every frame's gaps made only where the head may reach through the
    socket in some posture (``head.cannot_reach_through``) or is a mesh."""
    shape = head.prepared(req.geometry.head, articulation, req.cartilage.thickness_mm, geometry=req.geometry)
    if shape is None:
        return None
    if check_only and shape.one_pass_check and head.cannot_reach_through(articulation, shape):
        return None
    return head.frame_gaps(articulation, shape, hip_loads.frame_rotations(frames), frames.labels)


def check_foundation(req: HipRequest) -> None:
    """``InputError`` at ``cartilage`` when its foundation cannot carry this cartilage."""
    foundation_of(req.cartilage).check_cartilage(req.cartilage)


def run(
    request: dict,
    progress=None,
    fe_memory_limit_mb: float | None = None,
    arrays: bool = False,
    with_head_map: bool = True,
) -> dict:
    """Solve a hip_contact request; the result per the contract. ``progress(done, total)``
    is called after each frame (and each level of a cross-check: ``progress_units``). A
    cross-check whose estimated memory is over ``fe_memory_limit_mb`` (by default what
    this process may use, ``cost.memory_limit_mb``) is refused before anything is solved.
    ``arrays``: every per-element field a numpy array (``results.per_element``).
    ``with_head_map`` False: no femoral head map unless a lesion needs it (``femoral_head``
    null: not a contract result, for a caller that reads only the summary and indices)."""
    req = parse(HipRequest, request)
    assert isinstance(req, HipRequest)
    check_foundation(req)
    articulation = articulation_for(req)
    if req.cross_check is not None:
        frames = frames_for(req)
        cross_check.check(req, articulation, frames.labels)
        check_fe_memory(req, estimate(req, articulation, frames), fe_memory_limit_mb)
    return solve_request(req, articulation, progress, arrays=arrays, with_head_map=with_head_map)


def estimate(req: HipRequest, articulation: Articulation, frames: Frames) -> cost.Estimate:
    """The request's solver seconds and memory (``dea_engine.cost``), from its counts."""
    dea_part = foundation_of(req.cartilage).estimate(len(articulation.areas_mm2), len(frames.labels))
    if req.cross_check is None:
        return dea_part
    thickness = req.cartilage.thickness_mm
    unknowns = max(cross_check.level_unknowns(articulation, thickness, req.cross_check.layers))
    layers = cross_check.layers_for(articulation, thickness, req.cross_check.layers)
    return cost.with_fe(dea_part, unknowns, layers)


def check_fe_memory(req: HipRequest, estimated: cost.Estimate, limit_mb: float | None) -> None:
    """``InputError`` at the cross-check (its layers, when given) when its twin's estimated
    memory is over ``limit_mb`` (default: what this process may use)."""
    limit = cost.memory_limit_mb() if limit_mb is None else limit_mb
    if estimated.fe_memory_mb is None or estimated.fe_memory_mb <= limit:
        return
    assert req.cross_check is not None
    given = req.cross_check.layers is not None
    raise InputError.at(
        "cross_check.layers" if given else "cross_check",
        f"the finite-element twin needs about {estimated.fe_memory_mb:,.0f} MB (its sparse factor's fill, "
        f"estimated from its unknowns and layers); {limit:,.0f} MB may be used here: larger elements "
        f"(mesh.element_area_mm2){' or fewer layers' if given else ''}, or raise the bound "
        "(run(..., fe_memory_limit_mb=...), dea solve --fe-memory-mb)",
    )


def progress_units(req: HipRequest, frames: Frames) -> int:
    """What ``progress`` counts to: one unit a frame, and one a cross-check level."""
    return len(frames.labels) + (len(cross_check.LEVELS) if req.cross_check is not None else 0)


@dataclasses.dataclass(frozen=True)
class Solved:
    """A request's frames, each frame's solution and gaps (None: the sphere's): what its
    result is built from. The femur plays no part in it (it only reads the solution), so
    a study that varies the femur alone solves once (``solve_request``'s ``solved``), and
    builds the head's map once (``carried``: ``hip_result`` fills it on first use)."""

    frames: Frames
    solutions: list
    gaps: FloatArray | None
    carried: dict = dataclasses.field(default_factory=dict)


def solved_frames(req: HipRequest, articulation: Articulation, progress=None) -> Solved:
    """Every frame of a checked request solved on its (corrected) articulation, on its
    foundation (``dea_engine.foundations``)."""
    frames = frames_for(req)
    system = spring_system(articulation, req)
    options = SolverOptions(req.solver.tolerance, req.solver.max_iterations)
    total = progress_units(req, frames)
    frame_progress = None if progress is None else (lambda done, _: progress(done, total))
    gaps = head_gaps(req, articulation, frames)
    foundation = foundation_of(req.cartilage)
    solutions = foundation.solve_frames(
        system, articulation, req.cartilage, frames.forces_n, options, frame_progress, gaps_mm=gaps
    )
    return Solved(frames, solutions, gaps)


def solve_request(
    req: HipRequest,
    articulation: Articulation,
    progress=None,
    solved: Solved | None = None,
    arrays: bool = False,
    with_head_map: bool = True,
) -> dict:
    """The result of a checked request on its (corrected) articulation: its frames
    solved (``solved_frames``; or ``solved``, a request's that differs from this one in
    its femur alone), the contract result and any cross-check; with ``arrays``, its
    per-element fields as numpy arrays (``results.per_element``)."""
    femur_shape = femur.femur_of(req.femur, req.geometry, articulation.radius_mm)  # refused before solving
    solved = solved or solved_frames(req, articulation, progress)
    frames, solutions, gaps = solved.frames, solved.solutions, solved.gaps
    total = progress_units(req, frames)
    result = hip_result(
        articulation,
        frames,
        solutions,
        __version__,
        req.geometry.correction,
        req.metrics.threshold_mpa,
        femur_shape,
        solved.carried,
        arrays,
        with_head_map,
    )
    if req.cross_check is not None:
        peaks = np.array(
            [np.nan if c["peak_pressure_mpa"] is None else c["peak_pressure_mpa"] for c in result["cases"]]
        )
        k = cross_check.chosen_case(req, frames.labels, peaks)
        level_progress = None if progress is None else (lambda level: progress(len(solutions) + level, total))
        result["cross_check"] = cross_check.fe_twin(
            req,
            articulation,
            frames.labels[k],
            frames.forces_n[k],
            solutions[k],
            level_progress,
            None if gaps is None else gaps[k],
        )
        if arrays and result["cross_check"]["pressure_mpa"] is not None:
            result["cross_check"]["pressure_mpa"] = np.asarray(result["cross_check"]["pressure_mpa"], dtype=np.float64)
    return result


def estimate_elements(geometry: HipGeometry, element_area_mm2: float) -> int:
    """Springs a geometry will make, from its numbers alone (no meshing), so that a
    service can refuse one too large before it pays for it: a cap's area
    2πR²(1 − cos α) over the element area; for a radiograph the whole sphere's 4πR² (an
    upper bound: its rim is not traced); a mesh's faces."""
    if isinstance(geometry, MeshGeometry):
        return len(geometry.faces)
    if isinstance(geometry, SphericalCapGeometry):
        area = 2.0 * np.pi * geometry.radius_mm**2 * (1.0 - np.cos(np.radians(geometry.half_angle_deg)))
    else:
        assert isinstance(geometry, RadiographGeometry)
        area = 4.0 * np.pi * head_radius_mm(geometry) ** 2
    # Elements of 5e-324 mm² would make an infinite count: cap it (far above any limit).
    return int(min(np.ceil(area / max(element_area_mm2, 1e-300)), 1e18))


def meshing_estimate(request: dict) -> int:
    """Elements that checking this hip_contact request meshes, from its numbers alone
    (``estimate_elements``). ``InputError`` if the request does not parse."""
    req = parse(HipRequest, request)
    assert isinstance(req, HipRequest)
    return estimate_elements(req.geometry, req.mesh.element_area_mm2)


def check_elements(geometry: HipGeometry, element_area_mm2: float, max_elements: int) -> None:
    """``InputError`` when the geometry's estimated elements (``estimate_elements``, no
    meshing) exceed ``max_elements``, naming the field that sets them."""
    elements = estimate_elements(geometry, element_area_mm2)
    if elements <= max_elements:
        return
    if isinstance(geometry, MeshGeometry):
        raise InputError.at("geometry.faces", f"{elements} faces; at most {max_elements} are allowed here")
    raise InputError.at(
        "mesh.element_area_mm2",
        f"{element_area_mm2:g} mm² elements make about {elements} elements; at most {max_elements} are allowed "
        "here: choose larger elements",
    )


def preview(geometry: HipGeometry, element_area_mm2: float, max_elements: int | None = None) -> dict:
    """The articular surface described without solving: side, fitted head (mm), CE
    angle (deg), articular and per-region areas (mm²), element count, warnings.
    ``max_elements``: refused (``InputError``) above it, estimated before meshing."""
    if max_elements is not None:
        check_elements(geometry, element_area_mm2, max_elements)
    a = articulation_of(geometry, element_area_mm2)
    region_areas = np.bincount(a.regions, weights=a.areas_mm2, minlength=len(REGIONS))
    indices, index_warnings = coverage_indices(a)
    return {
        "side": a.side,
        "head_center_mm": a.head_center_mm.tolist(),
        "head_radius_mm": a.radius_mm,
        "fit_rms_mm": a.fit_rms_mm,
        "ce_angle_deg": a.ce_angle_deg,
        "articular_area_mm2": a.articular_area_mm2,
        "elements": len(a.areas_mm2),
        "region_areas_mm2": dict(zip(REGIONS, region_areas.tolist(), strict=True)),
        "indices": indices,
        "warnings": [*a.warnings, *index_warnings],
    }


def validate(request: dict, max_elements: int | None = None, fe_memory_limit_mb: float | None = None) -> dict:
    """Check a hip_contact request and mesh it, without solving. With ``max_elements``,
    a request estimated above it is refused before it is meshed (``check_elements``).
    Its ``estimate`` is what ``run`` estimates, and a cross-check over
    ``fe_memory_limit_mb`` is refused as ``run`` refuses it."""
    req = parse(HipRequest, request)
    assert isinstance(req, HipRequest)
    check_foundation(req)
    femur.femur_of(req.femur, req.geometry)
    if max_elements is not None:
        check_elements(req.geometry, req.mesh.element_area_mm2, max_elements)
    frames = frames_for(req)
    articulation = articulation_for(req)
    femur.femur_of(req.femur, req.geometry, articulation.radius_mm)
    head_gaps(req, articulation, frames, check_only=True)
    estimated = estimate(req, articulation, frames)
    if req.cross_check is not None:
        cross_check.check(req, articulation, frames.labels)
        check_fe_memory(req, estimated, fe_memory_limit_mb)
    foundation_of(req.cartilage).check(articulation, req.cartilage)
    return {
        "analysis": "hip_contact",
        "elements": len(articulation.areas_mm2),
        "articular_area_mm2": articulation.articular_area_mm2,
        "cases": progress_units(req, frames),
        "result_values": len(articulation.areas_mm2) * (len(frames.labels) + (req.cross_check is not None)),
        "fe_unknowns": None
        if req.cross_check is None
        else max(cross_check.level_unknowns(articulation, req.cartilage.thickness_mm, req.cross_check.layers)),
        "estimate": estimated.as_dict(),
        "ce_angle_deg": articulation.ce_angle_deg,
        "warnings": list(articulation.warnings),
        "regions": REGIONS,
    }
