"""hip_contact against closed forms, each with its error under mesh refinement.

K = E'/h is the spring stiffness per unit area (N/mm³); for the default cartilage
(E = 11.85 MPa, ν = 0.45, h = 2.66 mm) K = 16.90 N/mm³.
"""

import itertools

import numpy as np
import pytest
from scipy.optimize import brentq

from dea_engine import run

R, F = 25.0, 2000.0
E, NU, H = 11.85, 0.45, 2.66
K = (1 - NU) * E / ((1 + NU) * (1 - 2 * NU)) / H
AREAS = (4.0, 2.0, 1.0, 0.5)


def cap_request(half_angle=90.0, area=1.0, force=(0.0, F, 0.0), clearance=0.0, axis=(0.0, 1.0, 0.0), **extra):
    geometry = {
        "kind": "spherical_cap",
        "center_mm": [0, 0, 0],
        "radius_mm": R,
        "axis": list(axis),
        "half_angle_deg": half_angle,
        "radial_clearance_mm": clearance,
    } | extra
    return {
        "analysis": "hip_contact",
        "geometry": geometry,
        "mesh": {"element_area_mm2": area},
        "loads": {"cases": [{"label": "load", "force_n": list(force)}]},
    }


def _case(result):
    case = result["cases"][0]
    assert case["status"] == "converged", case["message"]
    assert case["force_balance_error_n"] < 1e-6 * np.linalg.norm(case["force_n"])
    return case


def _distribution_error(result, peak):
    """Largest |p_i − p0 cos θ_i| / p0 over the elements (θ from the load axis)."""
    case = _case(result)
    centroids = np.array(result["mesh"]["centroids_mm"])
    cos_theta = centroids[:, 1] / R
    return np.max(np.abs(np.array(case["pressure_mpa"]) - peak * np.clip(cos_theta, 0, None))) / peak


@pytest.mark.parametrize("half_angle", [90.0, 60.0])
def test_congruent_cap_under_an_axial_load(half_angle):
    """p(θ) = p0 cos θ with p0 = 3F / (2πR²(1 − cos³α)); a hemisphere (α = 90°) gives
    3F/(2πR²), the whole surface in contact."""
    p0 = 3 * F / (2 * np.pi * R**2 * (1 - np.cos(np.radians(half_angle)) ** 3))
    errors = []
    for area in AREAS:
        result = run(cap_request(half_angle, area))
        errors.append(_distribution_error(result, p0))
        case = _case(result)
        assert case["contact_area_percent"] == pytest.approx(100.0)
        exact_area = 2 * np.pi * R**2 * (1 - np.cos(np.radians(half_angle)))
        assert result["geometry"]["articular_area_mm2"] == pytest.approx(exact_area, rel=2e-3)
    if half_angle == 90.0:
        # The rim is a great circle, meshed exactly: only quadrature noise is left
        # (measured 2.9e-5, 7.1e-5, 2.5e-5, 2.2e-5 for 4 .. 0.5 mm² elements).
        assert max(errors) < 1e-4
    else:
        # The rim's chords cut the cap short: the error falls with the element size
        # (measured 4.0e-4, 2.4e-4, 1.0e-4, 4.6e-5).
        assert all(b < a for a, b in itertools.pairwise(errors)) and errors[-1] < 1e-4
    case = _case(run(cap_request(half_angle, 0.5)))
    assert case["peak_pressure_mpa"] == pytest.approx(p0, rel=2e-4)
    assert case["head_displacement_mm"][1] == pytest.approx(p0 / K, rel=2e-4)


def test_incongruent_socket_with_radial_clearance():
    """F = (π/3) K R² δ (1 − x)² (2 + x), x = c/δ; contact area 2πR²(1 − x); peak K(δ − c)."""
    c = 0.05

    def force(delta):
        x = c / delta
        return np.pi / 3 * K * R**2 * delta * (1 - x) ** 2 * (2 + x)

    delta = brentq(lambda d: force(d) - F, c * (1 + 1e-9), 10.0)
    x = c / delta
    area_errors, delta_errors = [], []
    for area in AREAS:
        result = run(cap_request(90.0, area, clearance=c))
        case = _case(result)
        delta_errors.append(abs(case["head_displacement_mm"][1] - delta) / delta)
        area_errors.append(abs(case["contact_area_mm2"] - 2 * np.pi * R**2 * (1 - x)) / (2 * np.pi * R**2 * (1 - x)))
        assert case["peak_pressure_mpa"] == pytest.approx(K * (delta - c), rel=5e-3)
    assert 0.2 < x < 0.8  # a real partial contact (x = 0.307)
    # Measured over 4 .. 0.5 mm²: δ within 6.1e-5, contact area 7.0e-4 falling to 1.1e-4.
    assert max(delta_errors) < 1e-4
    assert area_errors[-1] < 2e-4 and area_errors[-1] < area_errors[0]


def _flat_layer(size_mm: float, pitch_mm: float) -> dict:
    """A flat acetabular 'layer' y = R above the head, triangulated on a square grid."""
    n = round(size_mm / pitch_mm)
    x = np.linspace(-size_mm / 2, size_mm / 2, n + 1)
    gx, gz = np.meshgrid(x, x, indexing="ij")
    vertices = np.stack([gx.ravel(), np.full(gx.size, R), gz.ravel()], axis=1)
    idx = np.arange((n + 1) ** 2).reshape(n + 1, n + 1)
    a, b, c, d = idx[:-1, :-1].ravel(), idx[1:, :-1].ravel(), idx[1:, 1:].ravel(), idx[:-1, 1:].ravel()
    faces = np.concatenate([np.stack([a, b, c], 1), np.stack([a, c, d], 1)])
    return {
        "kind": "mesh",
        "vertices_mm": vertices.tolist(),
        "faces": faces.tolist(),
        "head_center_mm": [0.0, 0.0, 0.0],
        "head_radius_mm": R,
    }


def test_sphere_on_a_flat_layer_through_the_mesh_kind():
    """F = πKRδ²(1 − δ/3R), contact radius √(2Rδ − δ²) ≈ √(2Rδ), peak Kδ."""
    force = 500.0
    delta = brentq(lambda d: np.pi * K * R * d**2 * (1 - d / (3 * R)) - force, 1e-6, R)
    radius = np.sqrt(2 * R * delta - delta**2)
    errors, peak_errors, radius_errors = [], [], []
    for pitch in (2.0, 1.0, 0.5):
        request = {
            "analysis": "hip_contact",
            "geometry": _flat_layer(4 * radius, pitch),
            "loads": {"cases": [{"label": "press", "force_n": [0.0, force, 0.0]}]},
        }
        result = run(request)
        case = _case(result)
        errors.append(abs(case["head_displacement_mm"][1] - delta) / delta)
        peak_errors.append(abs(case["peak_pressure_mpa"] - K * delta) / (K * delta))
        radius_errors.append(abs(np.sqrt(case["contact_area_mm2"] / np.pi) - radius) / radius)
    # Measured for 2, 1, 0.5 mm grids: δ 3.9e-3, 4.8e-4, 1.6e-4; peak 1.1e-2, 6.8e-3, 2.0e-3;
    # contact radius 3.8e-2, 5.1e-3, 5.1e-3.
    assert errors[-1] < 3e-4 and errors[-1] < errors[0]
    assert peak_errors[-1] < 3e-3 and peak_errors[-1] < peak_errors[0]
    assert radius_errors[-1] < 1e-2 and radius_errors[-1] < radius_errors[0]


def test_load_out_of_the_socket_is_unstable():
    case = run(cap_request(force=(0.0, -F, 0.0)))["cases"][0]
    assert case["status"] == "unstable"
    assert "cannot carry the load" in case["message"]
    assert case["peak_pressure_mpa"] is None and case["pressure_mpa"] is None


def test_off_axis_load_on_a_shallow_cap_loads_its_rim():
    """A load 50° off the axis of a 60° cap: contact shrinks toward the rim, and balance holds."""
    tilt = np.radians(50)
    case = _case(run(cap_request(60.0, 1.0, force=(F * np.sin(tilt), F * np.cos(tilt), 0.0))))
    assert case["contact_area_percent"] < 90
    location = np.array(case["peak_location_mm"]) / R
    assert np.degrees(np.arccos(location[1])) > 40  # near the rim, toward the load


def test_fossa_is_excluded_and_regions_cover_the_surface():
    result = run(cap_request(90.0, 1.0, fossa={"axis": [0, 1, 0], "half_angle_deg": 25.0}))
    case = _case(result)
    fossa_area = 2 * np.pi * R**2 * (1 - np.cos(np.radians(25.0)))
    assert result["geometry"]["articular_area_mm2"] == pytest.approx(2 * np.pi * R**2 - fossa_area, rel=3e-3)
    centroids = np.array(result["mesh"]["centroids_mm"]) / R
    assert np.all(centroids[:, 1] < np.cos(np.radians(25.0)) + 1e-9)
    regions = result["mesh"]["regions"]
    assert set(regions) == {"lateral_roof", "anterior_horn", "medial_roof", "posterior_horn"}
    assert case["peak_region"] == "medial_roof"  # the load points at the pole: the deepest ring


@pytest.mark.parametrize("law", ["exact", "cubic", "log"])
def test_nonlinear_cartilage_balances_and_tends_to_linear(law):
    """At small strain every law is the linear law with E' = H_A0."""
    request = cap_request(90.0, 2.0, force=(0.0, 20.0, 0.0))
    request["cartilage"] = {
        "model": "nonlinear",
        "aggregate_modulus_mpa": K * H,
        "beta": 0.3,
        "law": law,
        "thickness_mm": H,
    }
    small = _case(run(request))
    linear = _case(run(cap_request(90.0, 2.0, force=(0.0, 20.0, 0.0))))
    assert small["peak_pressure_mpa"] == pytest.approx(linear["peak_pressure_mpa"], rel=1e-2)
    request["loads"]["cases"][0]["force_n"] = [0.0, 5 * F, 0.0]
    _case(run(request))  # large strain still converges and balances


def test_structured_mesher_for_very_fine_meshes():
    """Above STRUCTURED_ABOVE_ELEMENTS the cube-sphere mesher takes over: near-equal
    areas (within √2), the cap's area within the staircase error, the closed form held."""
    from dea_engine.hip.meshing import STRUCTURED_ABOVE_ELEMENTS

    area = 2 * np.pi * R**2 * (1 - np.cos(np.radians(70.0))) / (1.5 * STRUCTURED_ABOVE_ELEMENTS)
    result = run(cap_request(70.0, area))
    g = result["geometry"]
    assert g["elements"] > STRUCTURED_ABOVE_ELEMENTS
    areas = np.array(result["mesh"]["areas_mm2"])
    assert areas.max() / areas.min() < 1.45
    exact = 2 * np.pi * R**2 * (1 - np.cos(np.radians(70.0)))
    assert g["articular_area_mm2"] == pytest.approx(exact, rel=1e-3)
    p0 = 3 * F / (2 * np.pi * R**2 * (1 - np.cos(np.radians(70.0)) ** 3))
    assert _case(result)["peak_pressure_mpa"] == pytest.approx(p0, rel=2e-3)
