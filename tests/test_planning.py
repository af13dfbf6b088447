"""Planning (CONTRACT.md, "Planning additions"): the virtual osteotomy, the coverage
indices, the cycle metrics, checked against closed forms and against the engine itself.

Closed forms used here, for a spherical cap of half-angle α whose axis lies in the
frontal plane at β from superior toward medial, a = (0, cos β, −sin β):
- lateral CE = α − β (frontal plane, the cap's edge on the lateral side);
- anterior and posterior coverage: d = (sin θ, cos θ, 0) is covered while
  cos θ cos β ≥ cos α, so θ = arccos(cos α / cos β);
- anterior and posterior sectors: d = (sin φ, 0, −cos φ) is covered while
  cos φ sin β ≥ cos α, so φ = arccos(cos α / sin β);
- the opening axis is −a: inclination β, anteversion 0;
- head coverage 2πR²(1 − cos α) / 2πR² = 1 − cos α (the meshed area is the
  spherical polygon of the meshed rim: a little less).
"""

from __future__ import annotations

import copy
import json
from pathlib import Path

import numpy as np
import pytest
import trimesh

from dea_engine import run
from dea_engine.errors import InputError
from dea_engine.hip.correction import correction_matrix
from dea_engine.hip.results import cycle_integral
from dea_engine.schemas import INDEX_NAMES, Correction

ROOT = Path(__file__).resolve().parents[1]
TYPICAL = json.loads((ROOT / "examples" / "typical_hip_radiograph.json").read_text())
R = 25.0
ALPHA, BETA = 80.0, 40.0
#: The indices measured on the rim's planes and its opening axis (the others: the head
#: coverage, and issue 24's, which tests/test_two_surface_indices.py and test_sourcil.py hold).
PLANE_AND_AXIS_INDICES = INDEX_NAMES[:7]


def _peak_only(request: dict) -> dict:
    request = copy.deepcopy(request)
    request["loads"]["frames"] = "peak"
    return request


def cap_geometry(alpha=ALPHA, beta=BETA, **extra) -> dict:
    b = np.radians(beta)
    return {
        "kind": "spherical_cap",
        "radius_mm": R,
        "axis": [0.0, float(np.cos(b)), float(-np.sin(b))],
        "half_angle_deg": alpha,
    } | extra


def hip(geometry: dict, force=(0.0, 2000.0, 300.0), area=1.0) -> dict:
    return {
        "analysis": "hip_contact",
        "geometry": geometry,
        "mesh": {"element_area_mm2": area},
        "loads": {"cases": [{"label": "load", "force_n": list(force)}]},
    }


def mesh_geometry() -> dict:
    """A CT-like socket: the icosphere's faces within ALPHA of the cap axis, a hole of
    20° round the axis (a fossa), the head centre off the origin."""
    sphere = trimesh.creation.icosphere(subdivisions=5, radius=R)
    b = np.radians(BETA)
    axis = np.array([0.0, np.cos(b), -np.sin(b)])
    cos = (sphere.triangles_center / R) @ axis
    keep = (cos >= np.cos(np.radians(ALPHA))) & (cos < np.cos(np.radians(20.0)))
    socket = trimesh.Trimesh(sphere.vertices + np.array([3.0, -2.0, 1.0]), sphere.faces[keep])
    socket.remove_unreferenced_vertices()
    return {
        "kind": "mesh",
        "vertices_mm": socket.vertices.tolist(),
        "faces": socket.faces.tolist(),
        "head_center_mm": [3.0, -2.0, 1.0],
        "head_radius_mm": R,
    }


def geometries() -> dict[str, dict]:
    radiograph = copy.deepcopy(TYPICAL["geometry"])
    return {
        "spherical_cap": cap_geometry(fossa={"axis": [0, 1, -1], "half_angle_deg": 15}),
        "radiograph": radiograph,
        "mesh": mesh_geometry(),
    }


def _with_correction(geometry: dict, **angles) -> dict:
    return copy.deepcopy(geometry) | {"correction": angles}


# ---------------------------------------------------------------- the correction


@pytest.mark.parametrize("kind", ["spherical_cap", "radiograph", "mesh"])
def test_no_correction_or_all_zeros_changes_nothing_bit_for_bit(kind):
    geometry = geometries()[kind]
    plain = run(hip(geometry))
    for correction in ({}, {"lateral_deg": 0, "anterior_deg": 0.0, "anteversion_deg": -0.0}):
        turned = run(hip(geometry | {"correction": correction}))
        assert turned["geometry"].pop("correction") == {"lateral_deg": 0.0, "anterior_deg": 0.0, "anteversion_deg": 0.0}
        assert plain["geometry"].pop("correction") is None
        assert json.dumps(turned) == json.dumps(plain)
        plain["geometry"]["correction"] = None


@pytest.mark.parametrize("kind", ["spherical_cap", "radiograph", "mesh"])
def test_each_correction_turns_its_own_index_by_exactly_its_angle(kind):
    """The contract's three statements, on every geometry kind: lateral_deg adds to the
    lateral CE; anterior_deg to the anterior coverage; anteversion_deg takes from the
    anterior sector, adds to the posterior one and to the opening's anteversion."""
    geometry = geometries()[kind]
    before = run(hip(geometry))["geometry"]["indices"]
    for angle in (7.5, -12.0):
        lateral = run(hip(_with_correction(geometry, lateral_deg=angle)))["geometry"]["indices"]
        anterior = run(hip(_with_correction(geometry, anterior_deg=angle)))["geometry"]["indices"]
        version = run(hip(_with_correction(geometry, anteversion_deg=angle)))["geometry"]["indices"]
        assert lateral["lateral_ce_deg"] == pytest.approx(before["lateral_ce_deg"] + angle, abs=1e-9)
        assert anterior["anterior_coverage_deg"] == pytest.approx(before["anterior_coverage_deg"] + angle, abs=1e-9)
        assert anterior["posterior_coverage_deg"] == pytest.approx(before["posterior_coverage_deg"] - angle, abs=1e-9)
        assert version["anterior_sector_deg"] == pytest.approx(before["anterior_sector_deg"] - angle, abs=1e-9)
        assert version["posterior_sector_deg"] == pytest.approx(before["posterior_sector_deg"] + angle, abs=1e-9)
        assert version["anteversion_deg"] == pytest.approx(before["anteversion_deg"] + angle, abs=1e-9)
        assert version["inclination_deg"] == pytest.approx(before["inclination_deg"], abs=1e-9)
        # A rigid turn: the articular area and so the head coverage stay.
        for turned in (lateral, anterior, version):
            assert turned["head_coverage_percent"] == pytest.approx(before["head_coverage_percent"], rel=1e-12)


def test_the_matrix_is_the_contracts_product_of_right_handed_rotations():
    c = Correction(lateral_deg=90, anterior_deg=0, anteversion_deg=0)
    assert correction_matrix(c) @ [0, 1, 0] == pytest.approx([0, 0, 1], abs=1e-15)  # superior -> lateral
    c = Correction(anterior_deg=90)
    assert correction_matrix(c) @ [0, 1, 0] == pytest.approx([1, 0, 0], abs=1e-15)  # superior -> anterior
    c = Correction(anteversion_deg=90)
    assert correction_matrix(c) @ [0, 0, 1] == pytest.approx([1, 0, 0], abs=1e-15)  # lateral -> anterior
    c = Correction(lateral_deg=10, anterior_deg=20, anteversion_deg=30)
    m = correction_matrix(c)
    assert m @ m.T == pytest.approx(np.eye(3), abs=1e-15) and np.linalg.det(m) == pytest.approx(1.0)


def test_turning_the_socket_is_turning_the_load_the_other_way():
    """The springs and the solver see a rigid turn of the socket by Q exactly as the
    load turned by Qᵀ on the socket as it was: the same pressures on the same elements,
    to round-off, and every case in force balance."""
    correction = {"lateral_deg": 12.0, "anterior_deg": -7.0, "anteversion_deg": 15.0}
    q = correction_matrix(Correction(**correction))
    force = np.array([150.0, 2100.0, 400.0])
    turned = run(hip(cap_geometry() | {"correction": correction}, force=force))
    loaded = run(hip(cap_geometry(), force=q.T @ force))
    a, b = turned["cases"][0], loaded["cases"][0]
    assert a["status"] == b["status"] == "converged"
    assert np.allclose(a["pressure_mpa"], b["pressure_mpa"], rtol=1e-9, atol=1e-12)
    assert a["force_balance_error_n"] < 1e-6 * np.linalg.norm(force)
    assert np.allclose(np.array(turned["mesh"]["centroids_mm"]), np.array(loaded["mesh"]["centroids_mm"]) @ q.T)


def test_a_correction_out_of_range_names_its_field():
    with pytest.raises(InputError) as error:
        run(hip(cap_geometry() | {"correction": {"lateral_deg": 95}}))
    assert error.value.problems[0].field == "geometry.correction.lateral_deg"
    with pytest.raises(InputError) as error:
        run(hip(cap_geometry() | {"correction": {"tilt_deg": 5}}))
    assert error.value.problems[0].field == "geometry.correction.tilt_deg"


# ---------------------------------------------------------------- the indices


def _cap_closed_forms(alpha=ALPHA, beta=BETA) -> dict[str, float]:
    a, b = np.radians(alpha), np.radians(beta)
    coverage = np.degrees(np.arccos(np.cos(a) / np.cos(b)))
    sector = np.degrees(np.arccos(np.cos(a) / np.sin(b)))
    return {
        "lateral_ce_deg": alpha - beta,
        "anterior_coverage_deg": coverage,
        "posterior_coverage_deg": coverage,
        "anterior_sector_deg": sector,
        "posterior_sector_deg": sector,
        "inclination_deg": beta,
        "anteversion_deg": 0.0,
    }


@pytest.mark.parametrize(("alpha", "beta"), [(80.0, 40.0), (95.0, 45.0), (70.0, 30.0)])
def test_cap_indices_match_their_closed_forms(alpha, beta):
    measured = run(hip(cap_geometry(alpha, beta), area=0.5))["geometry"]["indices"]
    expected = _cap_closed_forms(alpha, beta)
    for name in PLANE_AND_AXIS_INDICES:
        # The rim is the meshed one: chords between nodes about 0.7 mm apart on a 25 mm head.
        assert measured[name] == pytest.approx(expected[name], abs=0.15), name
    assert measured["head_coverage_percent"] == pytest.approx(100 * (1 - np.cos(np.radians(alpha))), rel=2e-3)
    # the axis leans medially in the frontal plane: the lateral-most point is at the CE angle
    extrusion = 50 * (1 - np.sin(np.radians(min(alpha - beta, 90.0))))
    assert measured["extrusion_index_percent"] == pytest.approx(extrusion, abs=0.05)


def test_a_mesh_rim_is_its_boundary_and_its_hole_is_not():
    """The icosphere socket with a 20° hole: its indices are the cap's (edges of about
    1.2 mm: a coarser rim), the hole changes none of them but the head coverage."""
    measured = run(hip(mesh_geometry()))["geometry"]["indices"]
    expected = _cap_closed_forms()
    for name in PLANE_AND_AXIS_INDICES:
        assert measured[name] == pytest.approx(expected[name], abs=1.0), name
    hole = 1 - np.cos(np.radians(20.0))
    assert measured["head_coverage_percent"] == pytest.approx(100 * (1 - np.cos(np.radians(ALPHA)) - hole), rel=0.02)


def test_the_typical_radiographs_indices_are_what_it_was_built_to():
    """examples/typical_hip_radiograph.py builds its rim through CE 35°, AASA 63°, PASA 105°."""
    indices = run(_peak_only(TYPICAL))["geometry"]["indices"]
    assert indices["lateral_ce_deg"] == pytest.approx(35.0, abs=0.5)
    assert indices["anterior_sector_deg"] == pytest.approx(63.0, abs=0.5)
    assert indices["posterior_sector_deg"] == pytest.approx(105.0, abs=0.5)


def test_an_index_whose_plane_the_rim_misses_is_null_with_a_warning():
    """A 30° cap round superior never reaches the transverse plane through the centre."""
    result = run(hip(cap_geometry(30.0, 0.0), force=(0, 1000, 0)))
    indices = result["geometry"]["indices"]
    assert indices["anterior_sector_deg"] is None and indices["posterior_sector_deg"] is None
    assert indices["lateral_ce_deg"] == pytest.approx(30.0, abs=0.2)
    warned = [w for w in result["geometry"]["warnings"] if "sector" in w]
    assert len(warned) == 2
    # its opening faces straight down: the anteversion has no direction (atan2 of
    # round-off gave 0° or −180° from one mesh to the next)
    assert indices["inclination_deg"] == pytest.approx(0.0, abs=1e-6) and indices["anteversion_deg"] is None
    assert any("anteversion is undefined" in w for w in result["geometry"]["warnings"])


def test_preview_reports_the_indices_after_the_correction():
    from dea_engine.hip.analysis import preview
    from dea_engine.schemas import HipRequest, parse

    geometry = _with_correction(TYPICAL["geometry"], lateral_deg=10)
    req = parse(HipRequest, hip(geometry))
    shown = preview(req.geometry, 1.0)
    assert shown["indices"]["lateral_ce_deg"] == pytest.approx(shown["ce_angle_deg"] + 10, abs=1e-9)


# ---------------------------------------------------------------- cycle metrics


def test_the_cycle_integral_is_the_closed_trapezoid_rule():
    duration = 1.1
    pct = np.linspace(0, 100, 101)  # a frame at 100 % repeats 0 %: the closing step is 0
    constant = np.full((101, 2), 3.0)
    assert cycle_integral(constant, pct, duration) == pytest.approx([3.0 * duration] * 2, rel=1e-12)
    # sin² over one period integrates to T/2; the trapezoid rule is exact for it here.
    values = np.sin(np.pi * pct / 100)[:, None] ** 2
    assert cycle_integral(values, pct, duration)[0] == pytest.approx(duration / 2, rel=1e-12)
    # Frames that do not reach 100 %: the last one joins the first a cycle later.
    pct = np.array([0.0, 25.0, 50.0, 75.0])
    values = np.array([[1.0], [2.0], [3.0], [2.0]])
    expected = duration / 4 * ((1 + 2) / 2 + (2 + 3) / 2 + (3 + 2) / 2 + (2 + 1) / 2)
    assert cycle_integral(values, pct, duration)[0] == pytest.approx(expected, rel=1e-12)


def test_exposure_and_overload_over_the_typical_cycle():
    result = run(TYPICAL | {"metrics": {"threshold_mpa": 1.0}})
    pressure = np.array([c["pressure_mpa"] for c in result["cases"]])
    pct = np.array([c["cycle_percent"] for c in result["cases"]])
    areas = np.array(result["mesh"]["areas_mm2"])
    duration = result["loads"]["cycle_duration_s"]
    assert duration == 1.1 and result["loads"]["cycle_duration_assumed"] is True
    exposure = np.array(result["mesh"]["exposure_mpa_s"])
    # Independently: numpy's trapezoid over the frames 0..100 % (the closing step is 0).
    assert exposure == pytest.approx(np.trapezoid(pressure, pct / 100 * duration, axis=0), rel=1e-12, abs=1e-15)
    summary = result["summary"]
    assert summary["peak_exposure_mpa_s"] == pytest.approx(exposure.max())
    assert summary["mean_exposure_mpa_s"] == pytest.approx(exposure @ areas / areas.sum())
    overload = np.array(result["mesh"]["overload_mpa_s"])
    clipped = np.trapezoid(np.maximum(pressure - 1.0, 0), pct / 100 * duration, axis=0)
    assert overload == pytest.approx(clipped, rel=1e-12, abs=1e-15)
    assert summary["overload_area_mm2"] == pytest.approx(areas[(pressure > 1.0).any(axis=0)].sum())
    assert 0 < summary["peak_overload_mpa_s"] < summary["peak_exposure_mpa_s"]
    # The mean pressure at the peak case: its force over its contact area.
    peak = next(c for c in result["cases"] if c["label"] == summary["peak_case"])
    assert summary["mean_pressure_mpa"] == peak["mean_pressure_mpa"]
    contact = np.array(peak["pressure_mpa"]) > 0
    assert summary["mean_pressure_mpa"] == pytest.approx(
        np.array(peak["pressure_mpa"]) @ areas / areas[contact].sum(), rel=1e-12
    )
    for case in result["cases"]:
        assert case["force_balance_error_n"] < 1e-6 * np.linalg.norm(case["force_n"])


def test_exposure_scales_with_the_cycle_duration_and_overload_vanishes_above_the_peak():
    base = TYPICAL | {"metrics": {"threshold_mpa": 50.0}}
    slow = run(copy.deepcopy(base) | {"loads": TYPICAL["loads"] | {"cycle_duration_s": 2.2}})
    plain = run(base)
    assert slow["loads"]["cycle_duration_assumed"] is False
    assert np.array(slow["mesh"]["exposure_mpa_s"]) == pytest.approx(2 * np.array(plain["mesh"]["exposure_mpa_s"]))
    assert plain["summary"]["peak_overload_mpa_s"] == 0.0 and plain["summary"]["overload_area_mm2"] == 0.0


def test_a_single_frame_has_no_exposure_but_has_its_overload_area():
    result = run(_peak_only(TYPICAL) | {"metrics": {"threshold_mpa": 1.0}})
    summary = result["summary"]
    assert summary["peak_exposure_mpa_s"] is None and result["mesh"]["exposure_mpa_s"] is None
    assert summary["peak_overload_mpa_s"] is None
    assert summary["overload_area_mm2"] > 0


def test_a_corrected_cap_is_the_cap_meshed_already_turned():
    """A cap about superior turned 20° laterally is the cap about (0, cos 20°, sin 20°):
    the same peak, contact area and head displacement (the mesher builds its lattice on the
    cap's axis, so here the two meshes agree to round-off, closer than mesh noise)."""
    t = np.radians(20.0)
    for area in (2.0, 0.5):
        turned = run(hip(cap_geometry(80.0, 0.0) | {"correction": {"lateral_deg": 20}}, area=area))["cases"][0]
        built = run(hip(cap_geometry(80.0, 0.0) | {"axis": [0.0, np.cos(t), np.sin(t)]}, area=area))["cases"][0]
        assert turned["peak_pressure_mpa"] == pytest.approx(built["peak_pressure_mpa"], rel=1e-6)
        assert turned["contact_area_mm2"] == pytest.approx(built["contact_area_mm2"], rel=1e-6)
        assert np.allclose(turned["head_displacement_mm"], built["head_displacement_mm"], rtol=1e-6, atol=1e-12)


def _radiograph_of_a_cap(inclination: float, anteversion: float, alpha: float = 80.0) -> dict:
    """A cap whose opening axis has the given anatomic inclination and anteversion,
    'digitised' on an AP radiograph: the lateral edge where its rim meets the silhouette
    on the lateral side, the anterior and posterior edges as the rim's front and back
    halves projected (lateral to inferior, stopped 6° short of the other silhouette
    crossing), the head as its centre and radius. Image = (z, y) + (100, 80) mm."""
    i, a = np.radians([inclination, anteversion])
    n = np.array([np.sin(i) * np.sin(a), -np.cos(i), np.sin(i) * np.cos(a)])  # out of the socket
    axis = -n
    u = np.cross(axis, [1.0, 0.0, 0.0])
    u /= np.linalg.norm(u)
    v = np.cross(axis, u)
    c, s = np.cos(np.radians(alpha)), np.sin(np.radians(alpha))
    t = np.radians(np.arange(0.0, 360.0, 0.25))
    rim = c * axis + s * (np.cos(t)[:, None] * u + np.sin(t)[:, None] * v)
    # The silhouette crossings (x = 0): u has no x component, so they are at sin t = -c axis_x / (s v_x).
    base = np.arcsin(np.clip(-c * axis[0] / (s * v[0]), -1, 1))
    crossings = [base, np.pi - base]
    points = [c * axis + s * (np.cos(k) * u + np.sin(k) * v) for k in crossings]
    lateral_t = crossings[int(np.argmax([p[2] for p in points]))]
    other_t = crossings[1 - int(np.argmax([p[2] for p in points]))]
    lateral = c * axis + s * (np.cos(lateral_t) * u + np.sin(lateral_t) * v)

    def edge(front: bool) -> list[list[float]]:
        span = np.mod(other_t - lateral_t, 2 * np.pi)
        span = span if (np.sin(lateral_t + span / 2) * v[0] + np.cos(lateral_t + span / 2) * u[0] > 0) == front else (
            span - 2 * np.pi
        )  # fmt: skip
        ts = lateral_t + np.linspace(0, span - np.sign(span) * np.radians(6.0), 40)[1:]
        pts = c * axis + s * (np.cos(ts)[:, None] * u + np.sin(ts)[:, None] * v)
        return (R * pts[:, [2, 1]] + [100.0, 80.0]).tolist()

    assert rim.shape[0] > 0
    return {
        "kind": "radiograph",
        "side": "right",
        "femoral_head": {"center_mm": [100.0, 80.0], "radius_mm": R},
        "lateral_edge_mm": (R * lateral[[2, 1]] + [100.0, 80.0]).tolist(),
        "anterior_edge_mm": edge(True),
        "posterior_edge_mm": edge(False),
    }


@pytest.mark.parametrize(("inclination", "anteversion"), [(45.0, 20.0), (55.0, 10.0), (40.0, 30.0)])
def test_a_radiograph_of_a_known_anteverted_cap_gives_back_its_inclination_and_anteversion(inclination, anteversion):
    result = run(hip(_radiograph_of_a_cap(inclination, anteversion), force=(0, 2000, 0)))
    indices = result["geometry"]["indices"]
    # The rim is rebuilt from great-circle arcs between the digitised points, and closed by
    # one across the 12° left open at the notch (measured: within 0.003°).
    assert indices["inclination_deg"] == pytest.approx(inclination, abs=0.05)
    assert indices["anteversion_deg"] == pytest.approx(anteversion, abs=0.05)
