"""Honest peaks (issue 24, item 4): each case's ``edge_force_percent`` and the warnings
when a peak element touches the rim or frames find no equilibrium."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
import trimesh

from dea_engine import run
from dea_engine.hip import analysis
from dea_engine.schemas import HipRequest, parse

EXAMPLES = Path(__file__).resolve().parents[1] / "examples"


def _cap(force, half_angle=70.0):
    return {
        "analysis": "hip_contact",
        "geometry": {"kind": "spherical_cap", "radius_mm": 25.0, "half_angle_deg": half_angle},
        "mesh": {"element_area_mm2": 4.0},
        "loads": {"cases": [{"label": "load", "force_n": list(force)}]},
    }


def _rim_by_trimesh(request) -> np.ndarray:
    """The rim's elements found another way: trimesh's boundary edges (edges of one face),
    the loop of them farthest from the pole; a face touches the rim if a vertex is on it."""
    articulation = analysis.articulation_for(parse(HipRequest, request))
    surface = trimesh.Trimesh(articulation.vertices_mm, articulation.faces, process=False)
    counts = np.bincount(surface.edges_unique_inverse, minlength=len(surface.edges_unique))
    free = surface.edges_unique[counts == 1]
    on = np.unique(free.ravel())  # a cap has one boundary loop: its rim
    return np.isin(articulation.faces, on).any(axis=1), articulation


def test_the_edge_force_is_the_closed_form_of_a_centred_load():
    """A congruent cap under a load along its axis: each spring carries
    p_i = (E'/h) max(0, −n_i·u) (seed eq. 10, 13 with ε = n_i·u / h, u the head's displacement,
    n_i the spring's direction), nearly u along the axis, so about cos θ_i; the rim's
    share of Σ p ΔS is then Σ_rim ΔS (−n·u)₊ / Σ ΔS (−n·u)₊, with the rim found by trimesh;
    the springs balance the load."""
    request = _cap([0.0, 1500.0, 0.0])
    result = run(request)
    (case,) = result["cases"]
    rim, articulation = _rim_by_trimesh(request)
    group = analysis.spring_system(articulation, parse(HipRequest, request)).groups[0]
    closing = np.maximum(-articulation.normals @ np.asarray(case["head_displacement_mm"]), 0.0)
    pressure = group.law.modulus_mpa / group.thickness_mm * closing  # E'/h (seed eq. 13)
    np.testing.assert_allclose(case["pressure_mpa"], pressure, rtol=1e-9, atol=1e-12 * pressure.max())
    expected = 100.0 * (articulation.areas_mm2 * closing)[rim].sum() / (articulation.areas_mm2 * closing).sum()
    assert 0.5 < expected < 20  # a band of elements along the rim
    assert case["edge_force_percent"] == pytest.approx(expected, rel=1e-9)
    assert case["force_balance_error_n"] <= 1e-8 * 1500
    assert case["warnings"] == [] and result["summary"]["warnings"] == []
    assert result["summary"]["edge_force_percent"] == case["edge_force_percent"]


def test_a_load_toward_the_rim_warns_of_edge_loading():
    """Tilted 60° from the axis in a 70° cap, the load's peak falls on the rim's elements:
    the case and the summary say so, with the share of the force there."""
    tilt = np.radians(60.0)
    request = _cap([0.0, 1500.0 * np.cos(tilt), 1500.0 * np.sin(tilt)])
    result = run(request)
    (case,) = result["cases"]
    rim, _ = _rim_by_trimesh(request)
    assert rim[int(np.argmax(case["pressure_mpa"]))]
    (warning,) = case["warnings"]
    assert "edge loading" in warning and f"{case['edge_force_percent']:.1f} %" in warning
    assert case["edge_force_percent"] > 20
    assert result["summary"]["warnings"] == [warning, "1 of 1 cases have their peak element on the rim (edge loading)"]


def test_frames_without_an_equilibrium_are_said_in_the_summary():
    """A load pulling the head out of the socket has no equilibrium; the summary is over
    the frame that has one, and says so."""
    request = _cap([0.0, 1500.0, 0.0])
    request["loads"]["cases"].append({"label": "out", "force_n": [0.0, -1500.0, 0.0]})
    result = run(request)
    assert [c["status"] for c in result["cases"]][1] != "converged"
    assert result["cases"][1]["edge_force_percent"] is None and result["cases"][1]["warnings"] == []
    assert result["summary"]["warnings"] == [
        "1 of 2 cases found no equilibrium: the summary is over the others, and its peak may not be the activity's"
    ]


def test_the_dysplastic_example_is_edge_loaded_and_the_typical_one_is_not():
    typical = run(json.loads((EXAMPLES / "typical_hip_radiograph.json").read_text()))
    dysplastic = run(json.loads((EXAMPLES / "dysplastic_hip_radiograph.json").read_text()))
    assert typical["summary"]["warnings"] == []
    assert typical["summary"]["edge_force_percent"] < dysplastic["summary"]["edge_force_percent"]
    assert dysplastic["summary"]["warnings"][0].startswith("edge loading")
    for case in dysplastic["cases"]:
        assert 0 <= case["edge_force_percent"] <= 100
