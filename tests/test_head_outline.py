"""A radiograph's head made from its own outline, ``geometry.head`` ``"shape": "outline"``
(issue 24, item 1): the sphere again for a circular outline, the outline again as the
head's silhouette, the maximum principle, a root search for its gaps, and the outlines
it refuses."""

from __future__ import annotations

import copy
import json
from pathlib import Path

import numpy as np
import pytest
import trimesh
from scipy.optimize import brentq

from dea_engine import run
from dea_engine.hip import analysis, head, head_outline
from dea_engine.hip.geometry import fit_circle
from dea_engine.hip.loads import posture_rotations
from dea_engine.schemas import HipRequest, parse
from tests.helpers import refused_before_running

EXAMPLES = Path(__file__).resolve().parents[1] / "examples"
TYPICAL = json.loads((EXAMPLES / "typical_hip_radiograph.json").read_text())
_ART = analysis.articulation_for(parse(HipRequest, TYPICAL))
CENTRE_ZY, RADIUS = _ART.head_center_mm[[2, 1]], _ART.radius_mm


def _outline(semi_z, semi_y, count=36, degrees=(-180.0, 180.0)):
    """(count, 2) points of an ellipse about the typical head's centre, φ from superior."""
    phi = np.radians(np.linspace(*degrees, count, endpoint=False))
    return np.column_stack([CENTRE_ZY[0] + semi_z * np.sin(phi), CENTRE_ZY[1] + semi_y * np.cos(phi)])


def _request(contour, clearance=0.3, outline=True) -> dict:
    request = copy.deepcopy(TYPICAL)
    request["geometry"]["femoral_head"] = {"contour_mm": np.asarray(contour).tolist()}
    centre, radius, _ = fit_circle(np.asarray(contour), "test")
    if clearance:  # a socket on its own, larger sphere, so that the outline can lie outside the circle
        t = np.radians(np.linspace(-60.0, 35.0, 9))
        socket = radius + clearance
        request["geometry"]["sourcil_mm"] = np.column_stack(
            [centre[0] + socket * np.sin(t), centre[1] + socket * np.cos(t)]
        ).tolist()
    if outline:
        request["geometry"]["head"] = {"shape": "outline"}
    return request


def _shape(contour):
    centre, radius, _ = fit_circle(np.asarray(contour), "test")
    return head_outline.outline_head(np.asarray(contour), centre, radius, "geometry.head")


def test_a_circular_outline_is_the_sphere():
    circle = _outline(RADIUS, RADIUS)
    sphere, outlined = run(_request(circle, outline=False)), run(_request(circle))
    assert outlined["summary"]["cases_converged"] == sphere["summary"]["cases_converged"] == 101
    peak = sphere["summary"]["peak_pressure_mpa"]
    for a, b in zip(sphere["cases"], outlined["cases"], strict=True):
        assert np.abs(np.subtract(a["pressure_mpa"], b["pressure_mpa"])).max() <= 1e-9 * peak
    assert outlined["geometry"]["indices"]["head_sphericity_mm"] < 1e-9


def _lopsided(count=36):
    """An outline with odd and even harmonics: R + 0.2 cos(φ − 1) + 0.15 sin 3φ."""
    phi = np.linspace(-np.pi, np.pi, count, endpoint=False)
    r = RADIUS + 0.2 * np.cos(phi - 1.0) + 0.15 * np.sin(3 * phi)
    return np.column_stack([CENTRE_ZY[0] + r * np.sin(phi), CENTRE_ZY[1] + r * np.cos(phi)])


@pytest.mark.parametrize("contour", [_outline(RADIUS + 0.3, RADIUS - 0.3), _lopsided()], ids=["ellipse", "lopsided"])
def test_the_head_s_silhouette_is_its_outline_and_never_reaches_beyond_it(contour):
    """Projected on the frontal plane, the head made from an outline has the outline as
    its boundary: its frontal great circle is the outline (the digitised points joined
    about their fitted centre), to 0.02 mm, and no point projects beyond it; and its
    deviation anywhere on the sphere of directions is no larger than on the outline
    (harmonic: the maximum principle)."""
    shape = _shape(contour)
    centre, _, _ = fit_circle(contour, "test")
    digitised = contour - centre
    digitised_angle = np.arctan2(digitised[:, 0], digitised[:, 1])
    order = np.argsort(digitised_angle)
    directions = trimesh.creation.icosphere(subdivisions=6).vertices
    points = (shape.radius_mm + shape.deviation(directions))[:, None] * directions
    zy = points[:, [2, 1]]
    radial, angle = np.hypot(*zy.T), np.arctan2(zy[:, 0], zy[:, 1])
    outline = np.interp(angle, digitised_angle[order], np.hypot(*digitised[order].T), period=2 * np.pi)
    in_plane = np.abs(directions[:, 0]) < 1e-9  # the frontal great circle: the silhouette
    assert in_plane.sum() > 100
    np.testing.assert_allclose(radial[in_plane], outline[in_plane], atol=0.02)
    assert np.all(radial <= outline + 0.02)  # nothing projects beyond the outline
    assert shape.deviation(directions).max() <= shape.max_deviation_mm + 1e-12


def test_the_gaps_are_the_roots_along_each_spring():
    """Each gap by a scalar root search on |p| = R + δ(p̂) (brentq), turned frames too."""
    contour = _outline(RADIUS + 0.25, RADIUS - 0.2)
    req = parse(HipRequest, _request(contour))
    articulation = analysis.articulation_for(req)
    shape = _shape(contour)
    rotations = posture_rotations(np.array([[0.0, 0, 0], [35.0, -8.0, 12.0]]))
    fast = head_outline.outline_distances(shape, articulation.centroids_mm, articulation.normals, rotations)
    for k, q in enumerate(rotations):
        for i in range(0, len(articulation.normals), 211):
            c, n = q.T @ articulation.centroids_mm[i], q.T @ articulation.normals[i]

            def f(t, c=c, n=n):
                p = c + t * n
                return np.linalg.norm(p) - shape.radius_mm - shape.deviation((p / np.linalg.norm(p))[None])[0]

            assert fast[k, i] == pytest.approx(brentq(f, -2.0, 3.0, xtol=1e-13), abs=1e-9)


def test_an_outline_head_over_a_cycle_balances_its_loads():
    result = run(_request(_outline(RADIUS + 0.25, RADIUS - 0.2)))
    assert result["summary"]["cases_converged"] == 101
    for case in result["cases"]:
        assert case["force_balance_error_n"] <= 1e-8 * np.linalg.norm(case["force_n"])
    assert 0.2 < result["geometry"]["indices"]["head_sphericity_mm"] < 0.5


def _cap_with_outline():
    return {
        "analysis": "hip_contact",
        "geometry": {"kind": "spherical_cap", "radius_mm": 25.0, "head": {"shape": "outline"}},
        "loads": {"cases": [{"label": "down", "force_n": [0.0, 1000.0, 0.0]}]},
    }


def _centre_and_radius():
    request = _request(_outline(RADIUS, RADIUS))
    request["geometry"]["femoral_head"] = {"center_mm": CENTRE_ZY.tolist(), "radius_mm": RADIUS}
    return request


@pytest.mark.parametrize(
    "request_of, field, words",
    [
        (_cap_with_outline, "geometry.head.shape", "this geometry has none"),
        (_centre_and_radius, "geometry.head.shape", "this geometry has none"),
        (lambda: _request(_outline(RADIUS, RADIUS, 12, (-60.0, 60.0))), "geometry.head", "spans"),
        (lambda: _request(_outline(RADIUS + 3.0, RADIUS - 3.0), clearance=3.1), "geometry.head", "more than the"),
        (lambda: _request(_outline(RADIUS + 0.3, RADIUS - 0.3), clearance=0), "geometry.head", "through the socket"),
    ],
)
def test_an_outline_that_cannot_be_a_head_is_refused_naming_its_field(request_of, field, words):
    request = request_of()
    problem = refused_before_running(request)
    assert problem.field == field, problem
    assert words in problem.message, problem.message


def test_the_outline_head_turns_with_the_posture():
    """The outline head turned by R_z(90°) (flexion) against the same head's gaps with the
    springs turned back: one surface, one turn."""
    contour = _outline(RADIUS + 0.25, RADIUS - 0.2)
    req = parse(HipRequest, _request(contour))
    articulation = analysis.articulation_for(req)
    ready = head.prepared(req.geometry.head, articulation, req.cartilage.thickness_mm, geometry=req.geometry)
    q = posture_rotations(np.array([[90.0, 0.0, 0.0]]))
    turned = ready.distances(articulation.centroids_mm, articulation.normals, q)[0]
    back = ready.distances(articulation.centroids_mm @ q[0], articulation.normals @ q[0], np.eye(3)[None])[0]
    np.testing.assert_allclose(turned, back, atol=1e-9)
    assert not np.allclose(turned, ready.distances(articulation.centroids_mm, articulation.normals, np.eye(3)[None]))
