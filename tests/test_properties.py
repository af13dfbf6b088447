"""Property tests over random bodies and loads: balance, no tension, no penetration."""

import numpy as np
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from dea_engine import run
from dea_engine.kinematics import point_displacements


@st.composite
def plates(draw):
    """A free body on a random cloud of springs, pressed by a load whose line of action
    passes inside the cloud's footprint (so an equilibrium exists)."""
    seed = draw(st.integers(0, 2**32 - 1))
    rng = np.random.default_rng(seed)
    n = draw(st.integers(4, 300))
    law = draw(st.sampled_from(["stiffness", "linear", "exact", "cubic", "log"]))
    points = np.c_[rng.uniform(-40, 40, size=(n, 2)), rng.uniform(-0.5, 0.5, n)]
    shear = draw(st.sampled_from([None, 0.5, 20.0]))
    # Tilted normals without shear springs need not balance sideways (a true mechanism),
    # so they come only with shear springs.
    tilt = 0.0 if shear is None else draw(st.floats(0.0, 0.3))
    normals = np.c_[rng.normal(size=(n, 2)) * tilt, np.ones(n)]
    weights = rng.dirichlet(np.ones(n) * 0.5)
    point = weights @ points  # inside the convex hull of the springs
    force = draw(st.floats(10.0, 5000.0))
    if law == "stiffness":
        normal = {"behaviour": "compression_only", "stiffness_mpa_per_mm": draw(st.floats(1.0, 1e5))}
    elif law == "linear":
        normal = {
            "behaviour": "compression_only",
            "youngs_modulus_mpa": draw(st.floats(1.0, 50.0)),
            "poisson_ratio": 0.45,
            "thickness_mm": 2.0,
        }
    else:
        normal = {
            "behaviour": "compression_only",
            "cartilage": {
                "model": "nonlinear",
                "aggregate_modulus_mpa": draw(st.floats(50.0, 500.0)),
                "beta": draw(st.floats(0.05, 0.6)),
                "law": law,
                "thickness_mm": 2.0,
            },
        }
    face = {
        "bodies": ["bed", "body"],
        "points_mm": points.tolist(),
        "normals": normals.tolist(),
        "areas_mm2": rng.uniform(0.2, 3.0, n).tolist(),
        "normal": normal,
        "gaps_mm": (rng.uniform(0, 0.02, n) * draw(st.sampled_from([0, 1]))).tolist(),
    }
    horizontal = [0.0, 0.0]
    if shear is not None:
        face["shear"] = {"stiffness_mpa_per_mm": shear, "mode": "always"}
        horizontal = (rng.uniform(-0.2, 0.2, 2) * force).tolist()
    centroid = [float(rng.uniform(-10, 10)), float(rng.uniform(-10, 10)), 5.0]
    return {
        "analysis": "rbsm",
        "dimension": 3,
        "bodies": [{"name": "bed", "fixed": True}, {"name": "body", "centroid_mm": centroid}],
        "interfaces": [face],
        "loads": {
            "cases": [{"label": "p", "body": "body", "force_n": [*horizontal, -force], "point_mm": point.tolist()}]
        },
    }


@settings(max_examples=60, deadline=None, derandomize=True, suppress_health_check=[HealthCheck.too_slow])
@given(plates())
def test_random_plates_balance_and_respect_contact(request):
    case = run(request)["cases"][0]
    assert case["status"] == "converged", case["message"]
    force = np.linalg.norm(request["loads"]["cases"][0]["force_n"])
    assert case["force_balance_error_n"] <= 1e-6 * force
    assert case["moment_balance_error_nmm"] <= 1e-6 * force * 100.0
    springs = case["springs"][0]
    sigma = np.array(springs["normal_stress_mpa"])
    closed = np.array(springs["state"]) == "closed"
    assert np.all(sigma >= 0.0), "a compression-only spring in tension"
    assert np.all(sigma[~closed] == 0.0)
    # No open spring penetrates: its opening plus its gap is >= 0, from the body's motion.
    face = request["interfaces"][0]
    body = case["bodies"]["body"]
    dofs = np.r_[body["displacement_mm"], body["rotation_rad"]]
    points = np.array(face["points_mm"])
    normals = np.array(face["normals"])
    normals /= np.linalg.norm(normals, axis=1, keepdims=True)
    opening = np.sum(point_displacements(dofs, points, np.array(request["bodies"][1]["centroid_mm"])) * normals, axis=1)
    gaps = np.array(face["gaps_mm"])
    scale = max(np.abs(opening).max(), 1e-12)
    assert np.all(opening[~closed] + gaps[~closed] >= -1e-9 * scale)
    assert np.all(opening[closed] + gaps[closed] <= 1e-9 * scale)


def test_a_line_search_that_finds_no_decrease_ends_the_solve_at_once(monkeypatch):
    """Issue 10: a failed line search used to leave the step length at 0, so the solver
    repeated the same step until max_iterations (up to 100 x 40 energy evaluations) and
    then said only that it ran out of iterations. No halving allowed here: the first
    line search fails, and the solve ends there, saying why."""
    from dea_engine import constants, run
    from tests.helpers import footing_2d

    monkeypatch.setattr(constants, "MAX_LINE_SEARCH_HALVINGS", 0)
    case = run(footing_2d(10, max_iterations=100))["cases"][0]
    assert case["status"] == "not_converged" and case["iterations"] == 1
    assert "line search found no decrease" in case["message"]
