"""hip_contact results per the contract, computed for all frames at once.

The force balance of each case is checked independently of the solver: the springs'
forces ``Σ p_i ΔS_i n_i`` on the head plus the load must vanish.
"""

from __future__ import annotations

import gc
from contextlib import contextmanager

import numpy as np
from numpy.typing import NDArray

from ..schemas import Correction
from ..solver import Solution
from . import femur as femoral
from .geometry import REGIONS, Articulation
from .head_map import face_lists, head_map, unit_head
from .indices import coverage_indices, rim_edges, rim_elements
from .lesion import lesion_figures
from .loads import Frames, frame_rotations

FloatArray = NDArray[np.float64]


def per_element(arrays: bool, copy: bool = False):
    """How a per-element field goes into a result: a C-contiguous numpy array (float64;
    int64 for indices) with ``arrays``, else its ``tolist()``; None stays None. ``copy``:
    the array is the result's own, for values that other results share (a mesh, which a
    study's variants and a cycle's head map keep), so that writing into one result's
    field leaves every other as it was."""

    def out(values):
        if values is None:
            return None
        if arrays:
            values = np.array(values, copy=True, order="C") if copy else np.ascontiguousarray(values)
            return values.astype(np.int64, copy=False) if values.dtype.kind in "iu" else values
        return values.tolist()

    return out


def as_lists(document):
    """``document`` with every numpy array in it made a list (``tolist``: the same
    numbers, bit for bit); dicts and lists are copied where they hold one, other values
    kept. The list form of a result built with ``arrays``."""
    if isinstance(document, np.ndarray):
        return document.tolist()
    if isinstance(document, dict):
        return {key: as_lists(value) for key, value in document.items()}
    if isinstance(document, list):
        return [as_lists(value) for value in document]
    return document


def pressure_matrix(solutions: list[Solution], elements: int) -> tuple[FloatArray, NDArray[np.bool_]]:
    """(k, n) contact pressure (MPa, compression positive; zero where not converged) and
    (k,) converged mask."""
    converged = np.array([s.status == "converged" for s in solutions], dtype=bool)
    pressure = np.zeros((len(solutions), elements))
    for k in np.flatnonzero(converged):
        states = solutions[k].states
        assert states is not None
        np.subtract(0.0, states[0].normal_stress, out=pressure[k])  # 0 − σ: no −0.0 where open
    return pressure, converged


def cycle_integral(values: FloatArray, cycle_percent: FloatArray, duration_s: float) -> FloatArray:
    """(n,) the integral over one cycle of (k, n) ``values`` sampled at the frames' cycle
    percents (k,), by the trapezoid rule with the cycle closed: the last frame joins the
    first one a cycle later (a frame at 100 % repeats the one at 0 % and adds nothing).
    Each frame's weight is half the intervals on its two sides, so the integral is one
    product. Units: those of ``values`` times seconds."""
    t = np.asarray(cycle_percent, dtype=np.float64) / 100.0 * duration_s
    dt = np.diff(np.append(t, t[0] + duration_s))  # dt[k]: frame k to the next
    return (0.5 * (dt + np.roll(dt, 1))) @ values


def cycle_metrics(
    pressure: FloatArray, converged: NDArray[np.bool_], areas: FloatArray, frames: Frames, threshold_mpa: float | None
) -> tuple[dict, FloatArray | None, FloatArray | None]:
    """Exposure (MPa·s) and overload summaries, and the per-element exposure and overload
    maps (None where they do not apply). Exposure needs a whole cycle of converged frames
    (a frame without an equilibrium has no pressure to integrate); the overload area
    (elements ever above the threshold) needs only a threshold."""
    summary: dict = dict.fromkeys(("peak_exposure_mpa_s", "mean_exposure_mpa_s", "peak_overload_mpa_s"))
    summary["overload_area_mm2"] = None
    exposure = overload = None
    if threshold_mpa is not None and converged.any():
        ever_above = (pressure[converged] > threshold_mpa).any(axis=0)
        summary["overload_area_mm2"] = float(areas[ever_above].sum())
    if frames.is_cycle and converged.all():
        assert frames.cycle_percent is not None and frames.cycle_duration_s is not None
        exposure = cycle_integral(pressure, frames.cycle_percent, frames.cycle_duration_s)
        summary["peak_exposure_mpa_s"] = float(exposure.max())
        summary["mean_exposure_mpa_s"] = float(exposure @ areas / areas.sum())
        if threshold_mpa is not None:
            overload = cycle_integral(
                np.maximum(pressure - threshold_mpa, 0.0), frames.cycle_percent, frames.cycle_duration_s
            )
            summary["peak_overload_mpa_s"] = float(overload.max())
    return summary, exposure, overload


@contextmanager
def _collector_paused():
    """A result is a tree of fresh lists (375,000 numbers and 10,000 lists for the typical
    cycle) with no reference cycles, and the cyclic garbage collector would walk it again
    and again as it grows: 6 of the 22 ms that building the typical cycle's result took.
    Paused while a result is built, and left as it was. (Moving the result straight to
    the oldest generation with ``gc.freeze``/``gc.unfreeze`` saved another 2.5–4 ms, but
    it moved other young objects there too, where the collector seldom looks: in the
    2,000-job soak of ``tests/service/test_load.py`` the compute processes then grew
    from 154 to 192–214 MB, where they stay at 116 MB without it.)"""
    enabled = gc.isenabled()
    gc.disable()
    try:
        yield
    finally:
        if enabled:
            gc.enable()


#: A case's fields that only a converged frame has (None otherwise).
CONVERGED_FIELDS = (
    "peak_pressure_mpa",
    "peak_location_mm",
    "peak_region",
    "mean_pressure_mpa",
    "contact_area_mm2",
    "contact_area_percent",
    "center_of_pressure_mm",
    "head_displacement_mm",
    "force_balance_error_n",
    "edge_force_percent",
    "pressure_mpa",
)
#: The summary's fields taken from its peak case.
PEAK_CASE_FIELDS = (
    "peak_pressure_mpa",
    "peak_region",
    "cycle_percent",
    "contact_area_percent",
    "contact_force_percent_bw",
    "mean_pressure_mpa",
    "contact_area_mm2",
    "edge_force_percent",
)


def _frame_fields(
    articulation: Articulation,
    frames: Frames,
    pressure: FloatArray,
    solutions: list[Solution],
    edges=None,
    arrays: bool = False,
) -> dict:
    """Each frame's converged fields (``CONVERGED_FIELDS``), as (k, ...) arrays and lists.
    One pass over the (k, n) pressures gives each frame's total Σ p ΔS (N), its first
    moment Σ p ΔS x (N·mm; over the total, the centre of pressure) and the springs'
    force on the head Σ p ΔS n (N) and the part of the total the rim's elements carry:
    the pressures against ΔS (1, x, n, on the rim)."""
    n = len(articulation.areas_mm2)
    areas = articulation.areas_mm2
    rim = rim_elements(articulation, edges)
    sums = pressure @ (
        areas[:, None] * np.column_stack([np.ones(n), articulation.centroids_mm, articulation.normals, rim])
    )
    total, moment, carried, on_rim = sums[:, 0], sums[:, 1:4], sums[:, 4:7], sums[:, 7]
    contact_area = (pressure > 0.0) @ areas
    peak_index = np.argmax(pressure, axis=1)
    with np.errstate(invalid="ignore", divide="ignore"):
        mean = np.where(contact_area > 0, total / contact_area, 0.0)
        centre_of_pressure = moment / total[:, None]
        edge_force = np.where(total > 0, 100.0 * on_rim / total, 0.0)
    return {
        "peak_pressure_mpa": pressure[np.arange(len(pressure)), peak_index],
        "peak_location_mm": articulation.centroids_mm[peak_index].tolist(),
        "peak_region": [REGIONS[r] for r in articulation.regions[peak_index]],
        "mean_pressure_mpa": mean,
        "contact_area_mm2": contact_area,
        "contact_area_percent": 100.0 * contact_area / articulation.articular_area_mm2,
        "center_of_pressure_mm": centre_of_pressure.tolist(),
        "head_displacement_mm": [s.displacement.tolist() if s.status == "converged" else None for s in solutions],
        "force_balance_error_n": np.linalg.norm(frames.forces_n + carried, axis=1),
        "edge_force_percent": edge_force,
        "pressure_mpa": pressure if arrays else pressure.tolist(),  # a case's row: a view, with ``arrays``
        "peak_on_rim": rim[peak_index] & (total > 0),
    }


def edge_warning(edge_force_percent: float) -> str:
    """A case's warning when its peak element touches the rim."""
    return (
        f"edge loading: the peak element touches the rim, where the peak depends on the mesh "
        f"({edge_force_percent:.1f} % of the contact force is on the rim's elements)"
    )


def _cases(frames: Frames, solutions: list[Solution], converged: NDArray[np.bool_], fields: dict) -> list[dict]:
    """One entry per frame (101 at most: bookkeeping, not springs)."""
    magnitude = np.linalg.norm(frames.forces_n, axis=1)
    cases = []
    for k, solution in enumerate(solutions):
        entry: dict = {
            "label": frames.labels[k],
            "status": solution.status,
            "message": solution.message,
            "force_n": frames.forces_n[k].tolist(),
            "iterations": solution.iterations,
            "cycle_percent": None if frames.cycle_percent is None else float(frames.cycle_percent[k]),
            "contact_force_percent_bw": None
            if frames.body_weight_n is None
            else float(100.0 * magnitude[k] / frames.body_weight_n),
        }
        entry["posture_deg"] = (  # null for explicit cases, which have no posture
            None
            if frames.posture_deg is None
            else dict(zip(("flexion", "adduction", "rotation"), frames.posture_deg[k].tolist(), strict=True))
        )
        if converged[k]:
            entry |= {name: _plain(fields[name][k]) for name in CONVERGED_FIELDS}
            entry["warnings"] = [edge_warning(entry["edge_force_percent"])] if fields["peak_on_rim"][k] else []
        else:
            entry |= dict.fromkeys(CONVERGED_FIELDS)
            entry["warnings"] = []
        cases.append(entry)
    return cases


def _plain(value):
    """A numpy scalar as a Python float; lists as they are."""
    return float(value) if isinstance(value, np.floating) else value


def _summary(cases: list[dict], converged: NDArray[np.bool_], peak: FloatArray) -> dict:
    """The cycle's peak case's fields, the counts, and warnings: the peak case's own, how
    many frames' peaks are at the rim, and frames without an equilibrium (the summary is
    over the others: a peak from them alone may be far from the cycle's)."""
    first = ("peak_pressure_mpa", "peak_case", "peak_region", "cycle_percent", "contact_area_percent")
    summary: dict = dict.fromkeys((*first, "contact_force_percent_bw"))
    summary["cases_converged"] = int(converged.sum())
    summary["cases"] = len(cases)
    summary["mean_pressure_mpa"] = summary["contact_area_mm2"] = None
    if converged.any():
        best = int(np.flatnonzero(converged)[np.argmax(peak[converged])])
        summary |= {k: cases[best][k] for k in PEAK_CASE_FIELDS}
        summary["peak_case"] = cases[best]["label"]
    warnings = [] if not converged.any() else list(cases[best]["warnings"])
    at_rim = sum(bool(c["warnings"]) for c in cases)
    if at_rim:
        warnings.append(f"{at_rim} of {len(cases)} cases have their peak element on the rim (edge loading)")
    if not converged.all():
        warnings.append(
            f"{len(cases) - int(converged.sum())} of {len(cases)} cases found no equilibrium: the summary is over "
            "the others, and its peak may not be the activity's"
        )
    summary["warnings"] = warnings
    return summary


def _geometry(
    articulation: Articulation, correction: Correction | None, motion: dict, motion_warnings: list, edges=None
) -> dict:
    indices, index_warnings = coverage_indices(articulation, edges)
    indices |= {name: motion[name] for name in femoral.MOTIONS}
    region_areas = np.bincount(articulation.regions, weights=articulation.areas_mm2, minlength=len(REGIONS))
    return {
        "side": articulation.side,
        "head_center_mm": articulation.head_center_mm.tolist(),
        "head_radius_mm": articulation.radius_mm,
        "articular_area_mm2": articulation.articular_area_mm2,
        "elements": len(articulation.areas_mm2),
        "ce_angle_deg": articulation.ce_angle_deg,
        "fit_rms_mm": articulation.fit_rms_mm,
        "pole": articulation.pole.tolist(),
        "region_areas_mm2": dict(zip(REGIONS, region_areas.tolist(), strict=True)),
        "correction": None if correction is None else correction.model_dump(),
        "indices": indices,
        "warnings": [*articulation.warnings, *index_warnings, *motion_warnings],
    }


def _impingement(rim: femoral.Rim | None, frames: Frames, femur: femoral.FemurShape, cases: list, summary: dict):
    """Each case's ``impinges`` (its posture brings the neck onto the rim; explicit cases
    are at the neutral posture), the summary's ``impinging_frames`` and its warning."""
    flagged = femoral.impinging(rim, femur, frame_rotations(frames))
    for entry, impinges in zip(cases, flagged.tolist(), strict=True):
        entry["impinges"] = impinges
    summary["impinging_frames"] = int(flagged.sum())
    if flagged.any():
        summary["warnings"].append(
            f"{int(flagged.sum())} of {len(cases)} frames' postures bring the femoral neck onto the rim "
            "(impingement): the springs do not model that contact"
        )


def _femoral_head(
    articulation: Articulation,
    frames: Frames,
    pressure: FloatArray,
    converged,
    femur: femoral.FemurShape,
    cache: dict | None = None,
    arrays: bool = False,
) -> tuple[dict, dict | None, list[str]]:
    """The result's ``femoral_head``: the head mesh in the femur frame and, per face, its
    largest pressure over the converged cases and its exposure over a cycle of converged
    frames (null otherwise), carried from the socket through each frame's posture; the
    ``lesion``'s figures (``hip.lesion``; None without one) and their warnings. ``cache``:
    where the map of these same solutions is kept (it does not depend on the femur)."""
    cache = {} if cache is None else cache
    if "head_map" not in cache:
        cache["head_map"] = head_map(articulation, pressure, frame_rotations(frames))
    carried = cache["head_map"]
    near = carried.near_pressure_mpa  # (k, c): every other face is zero in every frame
    peak = None
    if converged.any():  # all converged, as usual: the largest over the map itself, not a copy of it
        peak = carried.spread((near if converged.all() else near[converged]).max(axis=0))
    exposure = None
    if frames.is_cycle and converged.all():
        assert frames.cycle_percent is not None and frames.cycle_duration_s is not None
        exposure = carried.spread(cycle_integral(near, frames.cycle_percent, frames.cycle_duration_s))
    lesion, warnings = None, []
    if femur.lesion is not None:
        unit = unit_head()[0]  # the head's mesh on the unit sphere, as carried is built on it
        lesion, warnings = lesion_figures(
            femur.lesion,
            articulation,
            unit,
            carried.faces,
            carried.areas_mm2,
            carried.pressure_mpa,
            converged,
            exposure,
        )
    out, own = per_element(arrays), per_element(arrays, copy=True)
    head = {
        "vertices_mm": own(carried.vertices_mm),  # carried (cached for a study's femurs) keeps them
        "faces": own(carried.faces) if arrays else face_lists(),  # every head's: unit_head keeps them
        "areas_mm2": own(carried.areas_mm2),
        "peak_pressure_mpa": out(peak),
        "exposure_mpa_s": out(exposure),
    }
    return head, lesion, warnings


@_collector_paused()
def hip_result(
    articulation: Articulation,
    frames: Frames,
    solutions: list[Solution],
    version: str,
    correction: Correction | None = None,
    threshold_mpa: float | None = None,
    femur: femoral.FemurShape | None = None,
    cache: dict | None = None,
    arrays: bool = False,
    with_head_map: bool = True,
) -> dict:
    """The contract result: geometry (with the correction, the coverage indices and the
    range of motion), mesh, one entry per case, the summary and the cycle metrics, and
    the range of motion of ``femur`` (by default the assumed one, ``femur.ASSUMED``).
    ``cache``: ``analysis.Solved.carried``, the head's map of these solutions. With
    ``arrays``, every per-element field is a numpy array (``per_element``); the same
    numbers as the lists, which are made by ``ndarray.tolist`` from these arrays.
    ``with_head_map`` False leaves ``femoral_head`` null when no lesion needs the map (the
    summary and indices are the same): for a cohort's member, whose outcome is those."""
    femur = femur or femoral.femur_of(None, None)
    edges, owners = rim_edges(articulation, with_faces=True)  # once: indices, edge loading, motion
    rim = femoral.rim_of(articulation, (edges, owners))
    motion, motion_warnings = femoral.range_of_motion(rim, femur)
    areas = articulation.areas_mm2
    pressure, converged = pressure_matrix(solutions, len(areas))
    fields = _frame_fields(articulation, frames, pressure, solutions, edges, arrays)
    cases = _cases(frames, solutions, converged, fields)
    summary = _summary(cases, converged, fields["peak_pressure_mpa"])
    metrics, exposure, overload = cycle_metrics(pressure, converged, areas, frames, threshold_mpa)
    summary |= metrics
    summary["threshold_mpa"] = threshold_mpa
    _impingement(rim, frames, femur, cases, summary)
    femoral_head, lesion, lesion_warnings = None, None, []
    if with_head_map or femur.lesion is not None:
        femoral_head, lesion, lesion_warnings = _femoral_head(
            articulation, frames, pressure, converged, femur, cache, arrays
        )
    out, own = per_element(arrays), per_element(arrays, copy=True)
    result = {
        "analysis": "hip_contact",
        "engine_version": version,
        "geometry": _geometry(articulation, correction, motion, motion_warnings, edges),
        "mesh": {  # the articulation's own: a study's variants share its faces and areas
            "vertices_mm": own(articulation.vertices_mm),
            "faces": own(articulation.faces),
            "centroids_mm": own(articulation.centroids_mm),
            "areas_mm2": own(areas),
            "regions": np.array(REGIONS)[articulation.regions].tolist(),  # names: a list either way
            "exposure_mpa_s": out(exposure),
            "overload_mpa_s": out(overload),
        },
        "loads": {
            "activity": frames.activity,
            "body_weight_n": frames.body_weight_n,
            "posture_assumed": frames.posture_assumed,
            "cycle_duration_s": frames.cycle_duration_s,
            "cycle_duration_assumed": frames.cycle_duration_assumed,
        },
        "cases": cases,
        "summary": summary,
        "range_of_motion": motion,
        "femoral_head": femoral_head,
        "cross_check": None,  # with the request's cross_check, ``analysis.solve_request`` puts the twin here
        "lesion": lesion,
    }
    summary["lesion_peak_pressure_mpa"] = summary["lesion_exposure_mpa_s"] = summary["intact_ratio_percent"] = None
    if lesion is not None:
        result["geometry"]["warnings"] += lesion_warnings
        summary["lesion_peak_pressure_mpa"] = lesion["peak_pressure_mpa"]
        summary["lesion_exposure_mpa_s"] = lesion["exposure_mpa_s"]
        summary["intact_ratio_percent"] = lesion["intact_ratio_percent"]
    return result
