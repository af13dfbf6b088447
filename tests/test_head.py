"""The femoral head's own shape, ``geometry.head`` (issue 24, item 1): an ellipsoid.

Checked against the sphere it must become with equal semi-axes, against a slow and
obvious version of the same springs (each gap by a scalar root search, each frame by
the general solver), against the posture it turns with, and for the inputs it refuses.
"""

from __future__ import annotations

import copy
import json
import re
from pathlib import Path

import numpy as np
import pytest
from scipy.optimize import brentq

from dea_engine import run
from dea_engine.errors import InputError
from dea_engine.foundations.base import with_gaps
from dea_engine.hip import analysis, head
from dea_engine.hip.loads import posture_rotations
from dea_engine.schemas import EllipsoidHead, HipRequest, parse
from dea_engine.solver import SolverOptions, solve
from tests.helpers import refused_before_running

EXAMPLES = Path(__file__).resolve().parents[1] / "examples"
TYPICAL = json.loads((EXAMPLES / "typical_hip_radiograph.json").read_text())
RADIUS = 25.03  # the typical radiograph's fitted head radius, mm (rounded; checked below)


def _with_head(request: dict, semi_axes) -> dict:
    out = copy.deepcopy(request)
    out["geometry"]["head"] = {"shape": "ellipsoid", "semi_axes_mm": list(semi_axes)}
    return out


def _pressures(result: dict) -> np.ndarray:
    return np.array([c["pressure_mpa"] for c in result["cases"]])


@pytest.mark.parametrize("foundation", ["winkler", "layer"])
def test_an_ellipsoid_of_equal_semi_axes_is_the_sphere(foundation):
    request = copy.deepcopy(TYPICAL)
    request["cartilage"] = {"model": "linear", "foundation": foundation}
    sphere = run(request)
    r = sphere["geometry"]["head_radius_mm"]
    ellipsoid = run(_with_head(request, [r, r, r]))
    assert ellipsoid["summary"]["cases_converged"] == sphere["summary"]["cases_converged"] == 101
    difference = np.abs(_pressures(ellipsoid) - _pressures(sphere)).max()
    assert difference <= 1e-9 * sphere["summary"]["peak_pressure_mpa"], difference


def test_an_aspherical_head_is_the_slow_obvious_solve_of_the_same_springs():
    """Every gap by a scalar root search along the spring (brentq on |D⁻¹Qᵀx| = 1), and
    each frame solved alone by the general Newton–Raphson solver, from nothing: the
    fast path's pressures agree to 1e-8 of the peak on the frames compared, and the
    springs carry the load on every frame."""
    request = _with_head(TYPICAL, [RADIUS - 0.3, RADIUS - 0.5, RADIUS - 0.15])
    fast = run(request)
    assert fast["summary"]["cases_converged"] == 101
    for case in fast["cases"]:
        assert case["force_balance_error_n"] <= 1e-8 * np.linalg.norm(case["force_n"]), case["label"]

    req = parse(HipRequest, request)
    articulation = analysis.articulation_for(req)
    assert abs(articulation.radius_mm - RADIUS) < 0.01
    frames = analysis.frames_for(req)
    system = analysis.spring_system(articulation, req)
    axes = np.asarray(req.geometry.head.semi_axes_mm)
    peak = fast["summary"]["peak_pressure_mpa"]
    for k in (0, 17, 50, 100):
        q = posture_rotations(frames.posture_deg[k : k + 1])[0]
        gaps = np.empty(len(articulation.areas_mm2))
        for i, (c, n) in enumerate(zip(articulation.centroids_mm, articulation.normals, strict=True)):
            on_head = lambda t, c=c, n=n, q=q: np.linalg.norm(q.T @ (c + t * n) / axes) - 1.0  # noqa: E731
            gaps[i] = brentq(on_head, -3.0, 3.0, xtol=1e-14)  # the radiograph's socket lies on the sphere
        slow = solve(with_gaps(system, gaps), frames.forces_n[k], SolverOptions(1e-10, 200))
        assert slow.status == "converged"
        pressure = -slow.states[0].normal_stress
        assert np.abs(pressure - _pressures(fast)[k]).max() <= 1e-8 * peak, k


def _cap(semi_axes, clearance=0.5, half_angle=70.0):
    return {
        "analysis": "hip_contact",
        "geometry": {
            "kind": "spherical_cap",
            "radius_mm": 25.0,
            "half_angle_deg": half_angle,
            "radial_clearance_mm": clearance,
            "head": {"shape": "ellipsoid", "semi_axes_mm": list(semi_axes)},
        },
        "mesh": {"element_area_mm2": 4.0},
        "loads": {"cases": [{"label": "down", "force_n": [0.0, 1500.0, 0.0]}]},
    }


def _ready(req, articulation):
    return head.prepared(req.geometry.head, articulation, req.cartilage.thickness_mm)


def test_a_cap_s_gaps_are_the_closed_form_of_its_ellipsoid():
    """A cap of clearance c about +y over an ellipsoid (a, b, a): along a radial spring of
    direction d the head's surface lies at 1/|D⁻¹d| from the centre, so the gap is
    (R + c) − 1/|D⁻¹d|: at the pole R + c − b."""
    req = parse(HipRequest, _cap([25.0, 24.6, 25.0]))
    articulation = analysis.articulation_for(req)
    gaps = head.frame_gaps(articulation, _ready(req, articulation), np.eye(3)[None], ("down",))[0]
    d = articulation.centroids_mm / np.linalg.norm(articulation.centroids_mm, axis=1, keepdims=True)
    closed_form = 25.0 + 0.5 - 1.0 / np.linalg.norm(d / np.array([25.0, 24.6, 25.0]), axis=1)
    np.testing.assert_allclose(gaps, closed_form, atol=1e-12)
    assert abs(gaps[np.argmax(d[:, 1])] - (25.5 - 24.6)) < 0.02  # the element nearest the pole


def test_the_head_turns_with_the_posture():
    """(a, R, R) turned by R_z(90°) is (R, a, R) unturned: the short axis follows the femur."""
    req = parse(HipRequest, _cap([25.0, 24.6, 25.0]))
    articulation = analysis.articulation_for(req)
    given = _ready(req, articulation)
    turned = head.frame_gaps(articulation, given, posture_rotations(np.array([[90.0, 0, 0]])), ("f",))
    short_x = head.prepared(EllipsoidHead(shape="ellipsoid", semi_axes_mm=[24.6, 25.0, 25.0]), articulation, 2.0)
    unturned = head.frame_gaps(articulation, short_x, np.eye(3)[None], ("f",))
    np.testing.assert_allclose(turned, unturned, atol=1e-12)
    assert not np.allclose(turned, head.frame_gaps(articulation, given, np.eye(3)[None], ("f",)))


def test_a_cycle_recomputes_the_gaps_each_frame_and_balances_the_load():
    request = _with_head(TYPICAL, [RADIUS - 0.4, RADIUS, RADIUS - 0.1])
    req = parse(HipRequest, request)
    articulation = analysis.articulation_for(req)
    frames = analysis.frames_for(req)
    gaps = analysis.head_gaps(req, articulation, frames)
    assert gaps.shape == (101, len(articulation.areas_mm2))
    assert np.ptp(gaps, axis=0).max() > 0.05  # the posture moves the short axes under the springs
    result = run(request)
    assert result["summary"]["cases_converged"] == 101
    for case in result["cases"]:
        assert case["force_balance_error_n"] <= 1e-8 * np.linalg.norm(case["force_n"])


@pytest.mark.parametrize(
    "edit, field, words",
    [
        ({"semi_axes_mm": [25.0, -1.0, 25.0]}, "geometry.head.semi_axes_mm[1]", ""),
        ({"semi_axes_mm": [25.0, 25.0]}, "geometry.head.semi_axes_mm", ""),
        ({"semi_axes_mm": [25.0, 21.0, 25.0]}, "geometry.head.semi_axes_mm[1]", "more than the cartilage's"),
        ({"semi_axes_mm": [25.0, 25.8, 25.0]}, "geometry.head", "through the socket before any load"),
        ({"shape": "egg"}, "geometry.head.shape", ""),
    ],
)
def test_a_head_that_cannot_be_is_refused_naming_its_field(edit, field, words):
    request = _cap([25.0, 24.6, 25.0])
    request["geometry"]["head"] |= edit
    problem = refused_before_running(request)
    assert problem.field == field, problem
    assert words in problem.message, problem.message


def test_the_poke_through_names_its_depth_place_and_frame():
    with pytest.raises(InputError) as caught:
        run(_with_head(TYPICAL, [RADIUS + 0.3, RADIUS, RADIUS]))
    message = caught.value.problems[0].message
    depth = float(re.search(r"reaches ([\d.]+) mm through the socket", message).group(1))
    assert 0.25 < depth <= 0.3 + 0.01  # the semi-axis's 0.3 mm, at the spring nearest its direction
    assert "from the head centre" in message
    assert "in frame 'normal_walking" in message


@pytest.mark.slow
def test_the_finite_element_twin_sees_the_ellipsoidal_head():
    """The FE twin presses the same ellipsoid (each child of a DEA element takes that
    element's gap to the turned head) and agrees with the DEA ``layer`` foundation on it.
    Measured: peak -0.08 %, contact area +5.4 % (on the sphere +1.3 % and +0.9 %); the
    ellipsoid's peak (3.23 MPa) is twice the sphere's (1.68), so a twin that pressed the
    sphere instead would be off by half."""
    request = {
        "analysis": "hip_contact",
        "geometry": {
            "kind": "spherical_cap",
            "radius_mm": 25.0,
            "half_angle_deg": 70.0,
            "head": {"shape": "ellipsoid", "semi_axes_mm": [24.7, 24.85, 24.6]},
        },
        "mesh": {"element_area_mm2": 2.0},
        "cartilage": {"model": "linear", "foundation": "layer"},
        "loads": {"cases": [{"label": "load", "force_n": [200.0, 1800.0, -300.0]}]},
        "cross_check": {"method": "fe"},
    }
    result = run(request)
    twin = result["cross_check"]
    assert twin["status"] == "converged"
    assert abs(twin["peak_difference_percent"]) < 2.0, twin["peak_difference_percent"]
    assert abs(twin["area_difference_percent"]) < 10.0, twin["area_difference_percent"]
    assert twin["force_balance_error_n"] < 1e-3 * 1830
    sphere = copy.deepcopy(request)
    del sphere["geometry"]["head"]
    del sphere["cross_check"]
    assert result["cases"][0]["peak_pressure_mpa"] > 1.5 * run(sphere)["cases"][0]["peak_pressure_mpa"]


def test_a_sphere_head_is_the_default_bit_for_bit():
    request = copy.deepcopy(TYPICAL)
    plain = run(request)
    request["geometry"]["head"] = {"shape": "sphere"}
    assert json.dumps(run(request)) == json.dumps(plain)


@pytest.mark.parametrize("semi_axes", [[25.0, 24.6, 25.0], [25.4, 25.0, 24.8], [25.6, 25.6, 25.6], [24.0, 24.5, 24.9]])
def test_the_one_pass_check_never_passes_a_head_that_reaches_through(semi_axes):
    """``cannot_reach_through`` (one pass, for the door) may only say "safe" when every
    frame's gaps (``frame_gaps``, over a cycle of postures) are open."""
    request = _cap(semi_axes, clearance=0.5)
    req = parse(HipRequest, request)
    articulation = analysis.articulation_for(req)
    postures = np.stack(np.meshgrid([-30, 0, 60], [-20, 0, 20], [-30, 0, 30]), -1).reshape(-1, 3).astype(float)
    try:
        head.frame_gaps(articulation, _ready(req, articulation), posture_rotations(postures), tuple(map(str, postures)))
        reaches = False
    except InputError:
        reaches = True
    safe = head.cannot_reach_through(articulation, _ready(req, articulation))
    assert not (safe and reaches)
    assert safe == (max(semi_axes) <= 25.5)  # the cap's socket: 25 mm + 0.5 mm of clearance


@pytest.mark.slow
def test_the_finite_element_twin_of_a_ct_socket_sees_the_ellipsoidal_head():
    """A CT-style socket (``kind: mesh``: an icosphere's faces within 70° of superior, 25.5
    mm, over a 25 mm head) with and without an ellipsoidal head (25.0, 25.45, 24.8 mm):
    the FE twin's refined triangles take their own gaps to the sphere plus their
    element's shift to the head. Measured: the head raises the DEA ``layer``'s peak
    3.17 -> 4.15 MPa and the FE's 3.60 -> 4.73; the FE is 11.9 % above the DEA on the
    sphere (the socket's 1.9 mm facets, resolved by the FE: tests/test_head_mesh.py says
    why) and 12.2 % with the head, so the head adds 0.3 points of disagreement."""
    import trimesh

    ball = trimesh.creation.icosphere(subdivisions=4, radius=25.5)
    up = ball.triangles_center[:, 1] / 25.5 > np.cos(np.radians(70.0))
    socket = ball.submesh([np.flatnonzero(up)], append=True)  # only the vertices its faces use
    request = {
        "analysis": "hip_contact",
        "geometry": {
            "kind": "mesh",
            "vertices_mm": socket.vertices.tolist(),
            "faces": socket.faces.tolist(),
            "head_center_mm": [0.0, 0.0, 0.0],
            "head_radius_mm": 25.0,
            "head": {"shape": "ellipsoid", "semi_axes_mm": [25.0, 25.45, 24.8]},
        },
        "cartilage": {"model": "linear", "foundation": "layer"},
        "loads": {"cases": [{"label": "load", "force_n": [200.0, 1800.0, -300.0]}]},
        "cross_check": {"method": "fe"},
    }
    sphere = copy.deepcopy(request)
    del sphere["geometry"]["head"]
    with_head, without = run(request), run(sphere)
    assert with_head["cross_check"]["status"] == without["cross_check"]["status"] == "converged"
    fe_rise = with_head["cross_check"]["peak_pressure_mpa"] / without["cross_check"]["peak_pressure_mpa"]
    dea_rise = with_head["cases"][0]["peak_pressure_mpa"] / without["cases"][0]["peak_pressure_mpa"]
    assert dea_rise > 1.2 and abs(fe_rise / dea_rise - 1) < 0.03, (fe_rise, dea_rise)
    extra = with_head["cross_check"]["peak_difference_percent"] - without["cross_check"]["peak_difference_percent"]
    assert abs(extra) < 2.0, extra
