"""The linear unilateral fast path (the hip's) against the general solver it stands beside."""

import json
from pathlib import Path

import numpy as np
import pytest

from dea_engine import solver
from dea_engine.foundations import winkler
from dea_engine.hip import analysis
from dea_engine.schemas import HipRequest, parse
from dea_engine.solver import SolverOptions, solve, solve_linear_unilateral

EXAMPLES = Path(__file__).resolve().parents[1] / "examples"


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


def test_many_loads_at_once_give_what_one_at_a_time_gives(handovers):
    """The side-by-side iteration (``solve_linear_unilateral_many``) against the fast path
    one load at a time, which the test above holds to the general solver: loads in
    random directions (each its own contact set), a load pulling the head out (left to
    the caller: None), and chunks of three loads (the memory bound) as well as one."""
    system = _system()
    rng = np.random.default_rng(5)
    loads = rng.normal(size=(30, 3)) * 400 + np.array([-300, 1500, -1000])
    loads[7] = np.array([0.3, -0.6, 0.7]) * 2000  # out of the socket
    options = SolverOptions(tolerance=1e-10)
    one_by_one = [solve_linear_unilateral(system, load, options) for load in loads]
    assert handovers == ["unstable"]
    together = solver.solve_linear_unilateral_many(system, loads, options)
    assert together[7] is None and sum(s is None for s in together) == 1
    with pytest.MonkeyPatch.context() as patch:
        patch.setattr(solver, "FAST_PATH_BATCH_VALUES", 3 * system.groups[0].size)
        chunked = solver.solve_linear_unilateral_many(system, loads, options)
    for k, (alone, side, chunk) in enumerate(zip(one_by_one, together, chunked, strict=True)):
        if k == 7:
            assert chunk is None
            continue
        for s in (side, chunk):
            assert s.status == "converged" and s.iterations == alone.iterations
            np.testing.assert_allclose(s.displacement, alone.displacement, rtol=1e-12, atol=1e-15)
            np.testing.assert_allclose(s.states[0].normal_stress, alone.states[0].normal_stress, rtol=1e-10, atol=1e-14)
            np.testing.assert_array_equal(s.states[0].engaged, alone.states[0].engaged)
            assert s.states[0].energy == pytest.approx(alone.states[0].energy, rel=1e-12)
            # The energy is ½ Σ σ ε h ΔS: the work the load does, ½ R·u, at equilibrium.
            assert s.states[0].energy == pytest.approx(0.5 * loads[k] @ s.displacement, rel=1e-9)


def test_a_cycle_solved_side_by_side_equals_the_cycle_solved_in_order(monkeypatch):
    """``solve_frames`` (coarse frames in order, the rest side by side) against
    ``solve_in_order`` on the typical hip's walking cycle, and in a clearance socket,
    where a cold start engages no spring and the general solver must take the first
    frame. The general solver is counted: on the congruent hip it takes no frame."""
    taken = []

    def counting(*args, **kwargs):
        taken.append(1)
        return solve(*args, **kwargs)

    monkeypatch.setattr(winkler, "solve", counting)
    monkeypatch.setattr(solver, "solve", counting)
    hip = json.loads((EXAMPLES / "typical_hip_radiograph.json").read_text())
    clearance = {
        **hip,
        "geometry": {
            "kind": "spherical_cap",
            "radius_mm": 25.0,
            "axis": [-0.3, 0.6, -0.7],
            "half_angle_deg": 80,
            "radial_clearance_mm": 0.05,
        },
    }
    for request, general in ((hip, 0), (clearance, 1)):
        req = parse(HipRequest, request)
        system = analysis.spring_system(analysis.articulation_for(req), req)
        forces = analysis.frames_for(req).forces_n
        options = SolverOptions()
        taken.clear()
        side_by_side = winkler.solve_frames(system, forces, options)
        assert len(taken) == general, taken
        in_order = winkler.solve_in_order(system, forces, options)
        assert len(side_by_side) == len(forces) == 101
        for a, b in zip(side_by_side, in_order, strict=True):
            assert a.status == b.status == "converged"
            np.testing.assert_allclose(a.displacement, b.displacement, rtol=1e-9, atol=1e-13)
            np.testing.assert_allclose(a.states[0].normal_stress, b.states[0].normal_stress, rtol=1e-8, atol=1e-12)


def test_loads_with_gaps_of_their_own_side_by_side_equal_each_alone(handovers):
    """Per-load gaps (``gaps_mm``, a head turned with each frame) side by side against
    each load alone on its system with those gaps (``with_gaps``), which the tests above
    hold to the general solver: gaps that differ per load by up to 0.3 mm, so that the
    contact sets differ too, each started from the congruent joint's equilibrium (from
    u = 0 no spring with a gap is closed, and the tangent is singular); and an infinite
    gap, which the side by side refuses."""
    from dea_engine.foundations.base import with_gaps

    system = _system()
    n = system.groups[0].size
    rng = np.random.default_rng(11)
    loads = rng.normal(size=(12, 3)) * 300 + np.array([-300, 1500, -1000])
    gaps = rng.uniform(0.0, 0.3, size=(12, n))
    options = SolverOptions(tolerance=1e-10)
    starts = np.array([s.displacement for s in solver.solve_linear_unilateral_many(system, loads, options)])
    together = solver.solve_linear_unilateral_many(system, loads, options, starts, gaps_mm=gaps)
    engaged_counts = set()
    for k, side in enumerate(together):
        alone = solve_linear_unilateral(with_gaps(system, gaps[k]), loads[k], options, starts[k])
        assert side is not None and side.status == alone.status == "converged"
        np.testing.assert_allclose(side.displacement, alone.displacement, rtol=1e-12, atol=1e-15)
        np.testing.assert_allclose(side.states[0].normal_stress, alone.states[0].normal_stress, rtol=1e-10, atol=1e-14)
        np.testing.assert_array_equal(side.states[0].engaged, alone.states[0].engaged)
        engaged_counts.add(int(side.states[0].engaged.sum()))
    assert len(engaged_counts) > 1 and handovers == []
    gaps[3, 0] = np.inf
    with pytest.raises(ValueError, match="finite"):
        solver.solve_linear_unilateral_many(system, loads, options, gaps_mm=gaps)
