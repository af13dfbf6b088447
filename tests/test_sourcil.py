"""The socket on its own sphere from a radiograph's sourcil, ``geometry.sourcil_mm``
(issue 24, item 2), and the sourcil's indices (item 3): against the closed form of a
sphere in a larger sphere, an independent root search for an eccentric socket's gaps,
the correction the Tönnis angle must follow, and the sourcils it refuses."""

from __future__ import annotations

import copy
import json
from pathlib import Path

import numpy as np
import pytest
from scipy.optimize import brentq

from dea_engine import run
from dea_engine.hip import analysis, sourcil
from dea_engine.schemas import HipRequest, parse
from tests.helpers import refused_before_running

EXAMPLES = Path(__file__).resolve().parents[1] / "examples"
TYPICAL = json.loads((EXAMPLES / "typical_hip_radiograph.json").read_text())
_REQ = parse(HipRequest, TYPICAL)
_ART = analysis.articulation_for(_REQ)
CENTRE_ZY = _ART.head_center_mm[[2, 1]]
RADIUS = _ART.radius_mm


def _arc(radius, centre_zy=CENTRE_ZY, degrees=(-60.0, 35.0), count=9):
    """Points of a circle from medial to lateral, at angles from superior toward lateral."""
    t = np.radians(np.linspace(*degrees, count))
    return np.column_stack([centre_zy[0] + radius * np.sin(t), centre_zy[1] + radius * np.cos(t)]).tolist()


def _with_sourcil(points, loads=None, area=None) -> dict:
    request = copy.deepcopy(TYPICAL)
    request["geometry"]["sourcil_mm"] = points
    if loads is not None:
        request["loads"] = loads
    if area is not None:
        request["mesh"] = {"element_area_mm2": area}
    return request


def test_a_concentric_larger_sourcil_is_the_sphere_in_a_larger_sphere():
    """Sourcil radius R + c about the head centre: every gap is c, and under a load F
    along the pole the springs k (u cos θ − c)₊ on the socket's sphere (radius R_s) give
    F = 2π k R_s² [u (1 − cos³θc)/3 − c (1 − cos²θc)/2], cos θc = c/u, and the peak
    k (u − c). Measured: peak within 2e-5 of it, contact area within 0.3 %."""
    clearance, force = 0.1, 1500.0
    loads = {"cases": [{"label": "pole", "force_n": (force * _ART.pole).tolist()}]}
    request = _with_sourcil(_arc(RADIUS + clearance), loads, area=0.5)
    (case,) = run(request)["cases"]
    req = parse(HipRequest, request)
    articulation = analysis.articulation_for(req)
    np.testing.assert_allclose(articulation.gaps_mm, clearance, atol=1e-9)
    group = analysis.spring_system(articulation, req).groups[0]
    k, socket = group.law.modulus_mpa / group.thickness_mm, RADIUS + clearance

    def carried(u):
        cos_c = clearance / u
        return 2 * np.pi * k * socket**2 * (u * (1 - cos_c**3) / 3 - clearance * (1 - cos_c**2) / 2)

    u = brentq(lambda u: carried(u) - force, clearance * (1 + 1e-9), 10.0)
    assert case["peak_pressure_mpa"] == pytest.approx(k * (u - clearance), rel=1e-4)
    assert np.linalg.norm(case["head_displacement_mm"]) == pytest.approx(u, rel=1e-4)
    area = 2 * np.pi * socket**2 * (1 - clearance / u)
    assert case["contact_area_mm2"] == pytest.approx(area, rel=0.01)
    assert case["force_balance_error_n"] <= 1e-8 * force


def test_an_eccentric_sourcil_s_gaps_are_the_distances_to_the_head():
    """A socket sphere 0.6 mm larger with its centre 0.3 mm superior: each spring lies on
    the socket's sphere, points at its centre, and its gap is the distance along it to
    the head's sphere, found by a root search; the walking cycle balances its loads."""
    centre = CENTRE_ZY + np.array([0.0, 0.3])
    request = _with_sourcil(_arc(RADIUS + 0.6, centre))
    articulation = analysis.articulation_for(parse(HipRequest, request))
    e = np.array([0.0, 0.3, 0.0])
    np.testing.assert_allclose(np.linalg.norm(articulation.centroids_mm - e, axis=1), RADIUS + 0.6, rtol=1e-9)
    for i in range(0, len(articulation.gaps_mm), 97):
        c, n = articulation.centroids_mm[i], articulation.normals[i]
        np.testing.assert_allclose(n, (e - c) / (RADIUS + 0.6), atol=1e-12)
        gap = brentq(lambda t, c=c, n=n: np.linalg.norm(c + t * n) - RADIUS, 0.0, 2.0, xtol=1e-13)
        assert articulation.gaps_mm[i] == pytest.approx(gap, abs=1e-9)
    assert 0.25 < articulation.gaps_mm.min() < articulation.gaps_mm.max() < 0.95
    result = run(request)
    assert result["summary"]["cases_converged"] == 101
    for case in result["cases"]:
        assert case["force_balance_error_n"] <= 1e-8 * np.linalg.norm(case["force_n"])


def test_the_tonnis_angle_is_the_ends_line_and_a_lateral_correction_lowers_it_by_its_angle():
    points = _arc(RADIUS + 0.2, degrees=(-50.0, 30.0))
    (z0, y0), (z1, y1) = points[0], points[-1]
    expected = np.degrees(np.arctan2(y1 - y0, z1 - z0))
    request = _with_sourcil(points)
    indices = validate_indices(request)
    assert indices["tonnis_angle_deg"] == pytest.approx(expected, abs=1e-9)
    request["geometry"]["correction"] = {"lateral_deg": 12.0}
    assert validate_indices(request)["tonnis_angle_deg"] == pytest.approx(expected - 12.0, abs=1e-9)
    assert validate_indices(copy.deepcopy(TYPICAL))["tonnis_angle_deg"] is None


def validate_indices(request: dict) -> dict:
    req = parse(HipRequest, request)
    return analysis.preview(req.geometry, req.mesh.element_area_mm2)["indices"]


def test_the_sourcil_roundness_index_is_kitamura_s_ratio():
    """(A/B) × 100 − 50: 0 for any circular arc (its point farthest from the chord is
    the arc's middle, over the chord's middle), 20 % for a concave point at 7/10 of the
    chord, and read from the points as given."""
    circle = np.array(_arc(RADIUS, degrees=(-70.0, 20.0), count=91))
    on_plane = np.column_stack([np.zeros(len(circle)), circle[:, 1], circle[:, 0]])
    assert abs(sourcil.roundness_index_percent(on_plane)) < 1e-9
    lateral_dip = np.array([[0, 0, 0], [0, 3, 7], [0, 0, 10.0]])
    assert sourcil.roundness_index_percent(lateral_dip) == pytest.approx(20.0)


def test_a_sourcil_in_pixels_is_the_same_sourcil():
    spacing = 0.2
    pixels = copy.deepcopy(TYPICAL)
    geometry = pixels["geometry"]
    for name in ("lateral_edge", "anterior_edge", "posterior_edge"):
        geometry[f"{name}_px"] = (np.asarray(geometry.pop(f"{name}_mm")) / spacing).tolist()
    geometry["femoral_head"] = {"contour_px": (np.asarray(geometry["femoral_head"]["contour_mm"]) / spacing).tolist()}
    geometry["pixel_spacing_mm"] = spacing
    geometry["sourcil_px"] = (np.asarray(_arc(RADIUS + 0.2)) / spacing).tolist()
    in_mm = validate_indices(_with_sourcil(_arc(RADIUS + 0.2)))
    assert validate_indices(pixels)["tonnis_angle_deg"] == pytest.approx(in_mm["tonnis_angle_deg"], abs=1e-9)


def _zigzag(points):  # 2 mm up and down about the arc, ends kept
    shift = np.zeros((len(points), 2))
    shift[1:-1, 1] = 2.0 * (-1.0) ** np.arange(len(points) - 2)
    return (np.asarray(points) + shift).tolist()


@pytest.mark.parametrize(
    "points, field, words",
    [
        (_arc(RADIUS + 0.2, count=2), "geometry.sourcil_mm", "at least 3"),
        ([[100.0, 100.0], [105.0, 100.0], [110.0, 100.0]], "geometry.sourcil_mm", "not an arc"),
        (_arc(RADIUS + 0.2)[::-1], "geometry.sourcil_mm", "from its medial end to its lateral end"),
        (_zigzag(_arc(RADIUS + 0.2)), "geometry.sourcil_mm", "not an arc"),
        (_arc(2.0 * RADIUS), "geometry.sourcil_mm", "cannot be this head's socket"),
        (_arc(RADIUS - 0.5), "geometry.sourcil_mm", "into the head"),
    ],
)
def test_a_sourcil_that_cannot_be_is_refused_naming_its_field(points, field, words):
    request = _with_sourcil(points)
    problem = refused_before_running(request)
    assert problem.field.startswith(field), problem
    assert words in problem.message, problem.message
