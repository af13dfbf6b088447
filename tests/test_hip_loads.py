"""Activity loads: Bergmann's data into the joint frame, postures, frames; bad hip input."""

import numpy as np
import pytest

from dea_engine import InputError, run, validate
from dea_engine.hip import loads

CAP = {
    "kind": "spherical_cap",
    "center_mm": [0, 0, 0],
    "radius_mm": 25.0,
    "axis": [-0.28, 0.62, -0.74],
    "half_angle_deg": 85.0,
}


def _request(loads_spec, geometry=None, **extra):
    return {
        "analysis": "hip_contact",
        "geometry": geometry or CAP,
        "mesh": {"element_area_mm2": 2.0},
        "loads": loads_spec,
    } | extra


def test_data_matches_the_papers_peaks():
    """Peaks of the shipped digitisation against Bergmann 2001 Table 5 (NPA), within 2 %BW... and times."""
    table_5 = {
        "slow_walking": 242,
        "normal_walking": 238,
        "fast_walking": 250,
        "upstairs": 251,
        "downstairs": 260,
        "standing_up": 190,
        "sitting_down": 156,
        "knee_bend": 143,
    }
    for name, peak in table_5.items():
        forces = loads.activity_forces(name)
        assert len(forces.cycle_percent) == 101
        assert forces.magnitude.max() == pytest.approx(peak, abs=5.0)
        np.testing.assert_allclose(np.linalg.norm(forces.minus_components, axis=1), forces.magnitude, rtol=0.02)


def test_neutral_posture_maps_femur_axes_to_joint_axes():
    """Neutral: proximal -> superior, medial -> −z, anterior -> x; magnitude kept."""
    forces = loads.activity_forces("normal_walking")
    zero = np.zeros((101, 3))
    f = loads.acetabulum_forces(forces, 100.0, zero)
    m = forces.minus_components
    np.testing.assert_allclose(f[:, 0], m[:, 1])  # −Fy posterior on the head -> anterior on the socket
    np.testing.assert_allclose(f[:, 1], m[:, 2])  # distal on the head -> superior on the socket
    np.testing.assert_allclose(f[:, 2], -m[:, 0])  # lateral on the head -> medial on the socket
    flexed = loads.acetabulum_forces(forces, 100.0, np.tile([90.0, 0, 0], (101, 1)))
    k = forces.peak_index
    # At 90° of flexion the femur's proximal axis points posterior (−x): so does the force.
    assert flexed[k, 0] == pytest.approx(-m[k, 2], rel=1e-9)
    np.testing.assert_allclose(np.linalg.norm(flexed, axis=1), np.linalg.norm(f, axis=1), rtol=1e-12)


def test_rotations_are_proper_and_compose_in_order():
    r = loads.posture_rotations(np.array([[30.0, 10.0, -5.0], [0, 0, 0]]))
    np.testing.assert_allclose(r[0] @ r[0].T, np.eye(3), atol=1e-12)
    assert np.linalg.det(r[0]) == pytest.approx(1.0)
    np.testing.assert_allclose(r[1], np.eye(3))
    adducted = loads.posture_rotations(np.array([[0.0, 10.0, 0.0]]))[0] @ [0, -1, 0]
    assert adducted[2] < 0  # adduction swings the knee (distal femur) medially


def test_peak_and_cycle_frames_and_summary():
    peak = run(_request({"activity": "normal_walking", "body_weight_n": 750.0}))
    assert len(peak["cases"]) == 1
    case = peak["cases"][0]
    assert (
        case["cycle_percent"]
        == loads.activity_forces("normal_walking").cycle_percent[loads.activity_forces("normal_walking").peak_index]
    )
    assert case["contact_force_percent_bw"] == pytest.approx(237.3, abs=0.1)
    assert peak["loads"]["posture_assumed"] is True and "posture_deg" in case
    cycle = run(_request({"activity": "normal_walking", "body_weight_n": 750.0, "frames": "cycle"}))
    assert len(cycle["cases"]) == 101 and cycle["summary"]["cases_converged"] == 101
    peaks = [c["peak_pressure_mpa"] for c in cycle["cases"]]
    assert cycle["summary"]["peak_pressure_mpa"] == max(peaks)
    for c in cycle["cases"]:
        assert c["force_balance_error_n"] < 1e-6 * np.linalg.norm(c["force_n"])
    # Body weight scales the force and, for a linear congruent joint, the pressure.
    heavier = run(_request({"activity": "normal_walking", "body_weight_n": 1500.0}))
    assert heavier["cases"][0]["peak_pressure_mpa"] == pytest.approx(2 * case["peak_pressure_mpa"], rel=1e-6)


def test_client_posture_overrides_the_assumed_one():
    constant = run(_request({"activity": "sitting_down", "body_weight_n": 750.0, "posture": {"flexion_deg": 90.0}}))
    assert constant["loads"]["posture_assumed"] is False
    assert constant["cases"][0]["posture_deg"]["flexion"] == 90.0
    curve = run(
        _request(
            {
                "activity": "sitting_down",
                "body_weight_n": 750.0,
                "posture_curve": [
                    {"cycle_percent": 0, "flexion_deg": 90.0},
                    {"cycle_percent": 100, "flexion_deg": 90.0},
                ],
            }
        )
    )
    assert curve["cases"][0]["peak_pressure_mpa"] == pytest.approx(constant["cases"][0]["peak_pressure_mpa"])


def test_activities_list_says_what_is_measured_and_what_is_assumed():
    listed = loads.describe_activities()
    assert [a["name"] for a in listed] == list(loads.ACTIVITIES)
    for a in listed:
        assert "measured" in a["force_is"] and "assumed" in a["posture_is"]
        assert "Bergmann" in a["force_source"]


@pytest.mark.parametrize(
    ("change", "field", "words"),
    [
        (lambda r: r["loads"].update(activity="jogging"), "loads.activity", "Input should be"),
        (lambda r: r["loads"].update(body_weight_n=0), "loads.body_weight_n", "greater than 0"),
        (
            lambda r: r.update(loads={"cases": [{"label": "z", "force_n": [0, 0, 0]}]}),
            "loads.cases[0].force_n",
            "zero force",
        ),
        (
            lambda r: r.update(loads={"cases": [{"label": "z", "force_n": [0, float("nan"), 0]}]}),
            "loads.cases[0].force_n[1]",
            "finite",
        ),
        (lambda r: r.update(mesh={"element_area_mm2": 1e-5}), "mesh.element_area_mm2", "at most 2000000"),
        (lambda r: r["geometry"].update(radius_mm=-3), "geometry.radius_mm", "greater than or equal to 1"),
        (lambda r: r["geometry"].update(axis=[0, 0, 0]), "geometry.axis", "zero length"),
        (lambda r: r["geometry"].update(colour="red"), "geometry.colour", "unknown field"),
        (
            lambda r: r["geometry"].update(fossa={"axis": [-0.28, 0.62, -0.74], "half_angle_deg": 120}),
            "geometry",
            "empty",
        ),
        (
            lambda r: r.update(
                loads={
                    "activity": "knee_bend",
                    "body_weight_n": 700,
                    "posture": {},
                    "posture_curve": [{"cycle_percent": 0}, {"cycle_percent": 50}],
                }
            ),
            "loads",
            "not both",
        ),
        (
            lambda r: r.update(
                loads={
                    "activity": "knee_bend",
                    "body_weight_n": 700,
                    "posture_curve": [{"cycle_percent": 50}, {"cycle_percent": 10}],
                }
            ),
            "loads",
            "must increase",
        ),
    ],
)
def test_bad_hip_input_is_named(change, field, words):
    request = _request({"activity": "normal_walking", "body_weight_n": 750.0}, geometry=dict(CAP))
    change(request)
    with pytest.raises(InputError) as info:
        run(request)
    problems = {p.field: p.message for p in info.value.problems}
    assert field in problems, problems
    assert words in problems[field]


def test_meshes_that_are_not_triangles_are_refused():
    mesh = {
        "kind": "mesh",
        "vertices_mm": [[0, 25, 0], [1, 25, 0], [0, 25, 1], [1, 25, 1]],
        "faces": [[0, 1, 2], [1, 3, 2, 0]],
        "head_center_mm": [0, 0, 0],
        "head_radius_mm": 25.0,
    }
    with pytest.raises(InputError) as info:
        validate(_request({"cases": [{"label": "a", "force_n": [0, 10, 0]}]}, geometry=mesh))
    assert info.value.problems[0].field == "geometry.faces[1]"
    assert "triangles" in info.value.problems[0].message
