"""The indices issue 24 adds (item 3): ``extrusion_index_percent`` against its closed form
on caps, ``head_sphericity_mm`` against the ellipsoid's bounds and the sphere's zero,
and both (with ``edge_force_percent``) usable as a study's bounds."""

from __future__ import annotations

import copy
import json
from pathlib import Path

import numpy as np
import pytest

from dea_engine import run
from dea_engine.hip import analysis
from dea_engine.schemas import HipRequest, parse

EXAMPLES = Path(__file__).resolve().parents[1] / "examples"


def _indices(request: dict) -> dict:
    req = parse(HipRequest, request)
    return analysis.preview(req.geometry, req.mesh.element_area_mm2)["indices"]


def _cap(axis_tilt_deg: float, half_angle: float, head=None) -> dict:
    t = np.radians(axis_tilt_deg)  # the axis turned from superior toward lateral, in the frontal plane
    geometry = {
        "kind": "spherical_cap",
        "radius_mm": 25.0,
        "axis": [0.0, float(np.cos(t)), float(np.sin(t))],
        "half_angle_deg": half_angle,
    }
    if head is not None:
        geometry["head"] = head
    return {
        "analysis": "hip_contact",
        "geometry": geometry,
        "mesh": {"element_area_mm2": 0.5},
        "loads": {"cases": [{"label": "down", "force_n": [0.0, 1000.0, 0.0]}]},
    }


@pytest.mark.parametrize("tilt, half_angle", [(-20.0, 60.0), (0.0, 45.0), (-40.0, 70.0), (10.0, 90.0)])
def test_the_extrusion_index_is_the_closed_form_of_a_cap(tilt, half_angle):
    """A cap whose axis leans θ_a toward lateral, half-angle α: the rim's lateral-most
    direction has d_z = sin(θ_a + α) (θ_a + α ≤ 90°, the lateral CE angle), so the
    index is 50 (1 − sin(CE)); 0 once the cap covers the head's lateral pole."""
    indices = _indices(_cap(tilt, half_angle))
    ce = tilt + half_angle
    assert indices["lateral_ce_deg"] == pytest.approx(ce, abs=0.05)
    expected = 50.0 * (1.0 - np.sin(np.radians(min(ce, 90.0))))  # CE > 90°: the lateral pole is covered
    assert indices["extrusion_index_percent"] == pytest.approx(expected, abs=0.02)


def test_the_extrusion_index_of_the_examples_against_reference_values():
    """Tannast et al. 2015 (CORR 473:1234) give 17-27 % for normal hips on corrected AP
    radiographs: the typical example lies in it, the dysplastic one above it."""
    typical = _indices(json.loads((EXAMPLES / "typical_hip_radiograph.json").read_text()))
    dysplastic = _indices(json.loads((EXAMPLES / "dysplastic_hip_radiograph.json").read_text()))
    assert 17 <= typical["extrusion_index_percent"] <= 27
    assert dysplastic["extrusion_index_percent"] > 27


def test_head_sphericity_is_zero_for_spheres_and_bounded_for_a_spheroid():
    """A sphere (no head, or semi-axes all R): 0. A spheroid (a, a, b): the fitted sphere's
    radius ρ lies between b and a, so the largest distance max(a − ρ, ρ − b) is at least
    (a − b)/2 and at most a − b."""
    assert _indices(_cap(0.0, 60.0))["head_sphericity_mm"] == 0.0
    round_head = {"shape": "ellipsoid", "semi_axes_mm": [25.0, 25.0, 25.0]}
    assert _indices(_cap(0.0, 60.0, round_head))["head_sphericity_mm"] < 1e-9
    a, b = 25.0, 24.4
    spheroid = {"shape": "ellipsoid", "semi_axes_mm": [a, b, a]}
    value = _indices(_cap(0.0, 60.0, spheroid))["head_sphericity_mm"]
    assert (a - b) / 2 <= value <= (a - b)


def test_the_new_indices_and_the_edge_force_bound_a_study():
    """The PAO plan with ``extrusion_index_percent`` at most 20 % and
    ``edge_force_percent`` at most 5 %: every feasible variant meets both, as its
    summary and indices show, and the bounds are named in the study's result."""
    plan = json.loads((EXAMPLES / "pao_plan.json").read_text())
    plan["vary"] = [{"path": "geometry.correction.lateral_deg", "values": [0, 10, 20, 30]}]
    plan["objective"] = {
        "minimise": "peak_pressure_mpa",
        "subject_to": [
            {"metric": "extrusion_index_percent", "max": 20},
            {"metric": "edge_force_percent", "max": 5},
        ],
    }
    plan["base"]["loads"] = {"activity": "normal_walking", "body_weight_n": 750.0, "frames": "peak"}
    result = run(copy.deepcopy(plan))
    feasible = [v for v in result["variants"] if v["feasible"]]
    assert 0 < len(feasible) < len(result["variants"])
    for variant in result["variants"]:
        meets = variant["indices"]["extrusion_index_percent"] <= 20 and variant["summary"]["edge_force_percent"] <= 5
        assert variant["feasible"] == meets, variant


def test_a_study_reports_the_head_s_sphericity_in_every_variant():
    """The study meshes each geometry once (its cache), and the head's sphericity comes with it."""
    plan = {
        "analysis": "hip_study",
        "base": _cap(0.0, 60.0, {"shape": "ellipsoid", "semi_axes_mm": [25.0, 24.6, 25.0]}),
        "vary": [{"path": "geometry.correction.lateral_deg", "values": [0, 10]}],
        "objective": {"minimise": "peak_pressure_mpa"},
    }
    plan["base"]["geometry"]["radial_clearance_mm"] = 0.1
    study = run(plan)
    for variant in study["variants"]:
        assert variant["indices"]["head_sphericity_mm"] > 0.15
    assert study["baseline"]["geometry"]["indices"]["head_sphericity_mm"] > 0.15
