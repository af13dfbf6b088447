"""The linear unilateral fast path (the hip's) against the general solver it stands beside."""

import numpy as np
import pytest

from dea_engine import solver
from dea_engine.hip import analysis
from dea_engine.schemas import HipRequest, parse
from dea_engine.solver import SolverOptions, solve, solve_linear_unilateral


@pytest.fixture
def handovers(monkeypatch) -> list[str]:
    """Each time the fast path hands a case over to the general solver (``solve``, called
    by the fast path through the module), its status; the tests' own calls of ``solve``
    go to the original. A fast path that always handed over would pass the agreement
    check, so the tests count: they fail if it never decides by itself."""
    seen: list[str] = []

    def counting(*args, **kwargs):
        solution = solve(*args, **kwargs)
        seen.append(solution.status)
        return solution

    monkeypatch.setattr(solver, "solve", counting)
    return seen


def _system(clearance=0.0, half_angle=80.0, cartilage=None):
    request = {
        "analysis": "hip_contact",
        "geometry": {
            "kind": "spherical_cap",
            "radius_mm": 25.0,
            "axis": [-0.3, 0.6, -0.7],
            "half_angle_deg": half_angle,
            "radial_clearance_mm": clearance,
        },
        "mesh": {"element_area_mm2": 2.0},
        "loads": {"cases": [{"label": "x", "force_n": [0, 1, 0]}]},
    }
    if cartilage:
        request["cartilage"] = cartilage
    req = parse(HipRequest, request)
    return analysis.spring_system(analysis.articulation_for(req), req)


@pytest.mark.parametrize("clearance", [0.0, 0.05])
def test_fast_path_agrees_with_the_general_solver(clearance, handovers):
    system = _system(clearance)
    rng = np.random.default_rng(11)
    options = SolverOptions(tolerance=1e-10)
    start = None
    for k in range(40):
        force = rng.normal(size=3) * 300 + np.array([-300, 1500, -1000])
        fast = solve_linear_unilateral(system, force, options, start)
        if k == 0 and clearance > 0:
            # A cold start in a clearance socket engages no spring (a singular tangent):
            # the general solver takes that first case, then the fast path goes on from it.
            assert handovers == ["converged"]
            handovers.clear()
        slow = solve(system, force, options)
        assert fast.status == slow.status
        if fast.status != "converged":
            continue
        np.testing.assert_allclose(fast.displacement, slow.displacement, rtol=1e-8, atol=1e-12)
        np.testing.assert_array_equal(
            fast.states[0].engaged & (fast.states[0].normal_stress < 0),
            slow.states[0].engaged & (slow.states[0].normal_stress < 0),
        )
        start = fast.displacement
    assert handovers == [], f"the fast path handed {len(handovers)} of 40 cases over"


def test_fast_path_hands_over_when_it_cannot_decide(handovers):
    system = _system()
    out_of_socket = np.array([0.3, -0.6, 0.7]) * 2000  # pulls the head out: unstable
    assert solve_linear_unilateral(system, out_of_socket).status == "unstable"
    assert handovers == ["unstable"]
    # Non-linear cartilage is not its case: the general solver answers, and agrees.
    nonlinear = _system(cartilage={"model": "nonlinear", "aggregate_modulus_mpa": 40.0, "law": "exact"})
    force = np.array([-300.0, 1500.0, -1000.0])
    a, b = solve_linear_unilateral(nonlinear, force), solve(nonlinear, force)
    np.testing.assert_allclose(a.displacement, b.displacement)
    assert handovers == ["unstable", "converged"]
