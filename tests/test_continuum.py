"""The finite-element twin (``dea_engine.fe``, ``hip.cross_check``) against closed forms,
against the DEA where they must agree, and where they must not.

Figures quoted in the comments were measured on this project's machine (docs/continuum.md).
"""

from __future__ import annotations

import copy
import json
from pathlib import Path

import numpy as np
import pytest
import scipy.sparse as sp
import trimesh
from skfem import Basis, MeshTet

from dea_engine import InputError, run, validate
from dea_engine.fe import contact as fe_contact
from dea_engine.fe.contact import solve_contact
from dea_engine.fe.elastic import ELEMENT, Factorised, assemble, stiffness_matrix
from dea_engine.fe.extrusion import LayerError, extrude
from dea_engine.laws import elastic_layer_moduli

EXAMPLES = Path(__file__).resolve().parents[1] / "examples"
E, NU = 11.85, 0.45
E_PRIME = elastic_layer_moduli(E, NU)[0]


def lame_bonded_outside(a: float, b: float, p: float) -> float:
    """Radial displacement (mm) of the inner surface of a thick spherical shell a < r < b
    under internal pressure p, its outer surface held (u(b) = 0). Lamé: u = A r + B/r²,
    σ_rr = (3λ + 2μ) A − 4μ B/r³, with σ_rr(a) = −p and A = −B/b³."""
    lam, mu = E * NU / ((1 + NU) * (1 - 2 * NU)), E / (2 * (1 + NU))
    big_b = p / ((3 * lam + 2 * mu) / b**3 + 4 * mu / a**3)
    return big_b * (1 / a**2 - a / b**3)


def pressed(model, pressure: float) -> np.ndarray:
    """Mean normal displacement (mm) of each front triangle under a uniform pressure."""
    factor = Factorised(model.stiffness)
    u = factor.solve(model.trace.T @ np.full(len(model.areas_mm2), pressure))
    factor.close()
    return (model.trace @ u) / model.areas_mm2


def test_thick_spherical_shell_under_internal_pressure_matches_lame():
    sphere = trimesh.creation.icosphere(subdivisions=3, radius=25.0)
    outward = np.asarray(sphere.face_normals)
    layer = extrude(np.asarray(sphere.vertices), np.asarray(sphere.faces), outward, 5.0, layers=2)
    model = assemble(layer, E, NU)
    u = pressed(model, 1.0)
    mean = float(u @ model.areas_mm2 / model.areas_mm2.sum())
    exact = lame_bonded_outside(25.0, 30.0, 1.0)
    assert abs(mean - exact) / exact <= 0.005, (mean, exact)


def flat_surface(n: int, half_mm: float, y_mm: float) -> tuple[np.ndarray, np.ndarray]:
    """A square n × n grid of vertices in the plane y = y_mm, two triangles a cell."""
    x = np.linspace(-half_mm, half_mm, n)
    gx, gz = np.meshgrid(x, x)
    vertices = np.stack([gx.ravel(), np.full(gx.size, y_mm), gz.ravel()], axis=1)
    idx = np.arange(n * n).reshape(n, n)
    a, b, c, d = idx[:-1, :-1].ravel(), idx[:-1, 1:].ravel(), idx[1:, :-1].ravel(), idx[1:, 1:].ravel()
    return vertices, np.concatenate([np.stack([a, b, d], 1), np.stack([a, d, c], 1)])


#: A wide layer for h = 20 mm: a square 57.2 mm across (2.9 h; twice the width that
#: ``sphere_on_flat_layer`` gives it), its vertices spaced as sinh(β ξ), 1.27 mm at the
#: centre and 5.0 mm at the edge on 25 × 25 vertices.
WIDE_HALF_MM, WIDE_GRADING = 28.6, 2.08


def wide_square(n: int, y_mm: float = 25.0) -> tuple[np.ndarray, np.ndarray]:
    """The wide layer's front face (the plane y = y_mm) on n × n graded vertices."""
    x = WIDE_HALF_MM * np.sinh(WIDE_GRADING * np.linspace(-1.0, 1.0, n)) / np.sinh(WIDE_GRADING)
    gx, gz = np.meshgrid(x, x)
    vertices = np.stack([gx.ravel(), np.full(gx.size, y_mm), gz.ravel()], axis=1)
    _, faces = flat_surface(n, 1.0, y_mm)  # the same grid's triangles
    return vertices, faces


def sphere_on_wide_layer(n: int = 25, layers: int | None = None) -> dict:
    """The 25 mm head on the wide layer, h = 20 mm (h/a ≈ 2.4), n × n vertices, its FE
    twin with ``layers`` through the thickness (None: the cross-check's own): the request."""
    request = sphere_on_flat_layer(20.0)
    vertices, faces = wide_square(n)
    request["geometry"] |= {"vertices_mm": vertices.tolist(), "faces": faces.tolist()}  # its square, widened
    if layers is not None:
        request["cross_check"]["layers"] = layers
    return request


def test_the_stiffness_is_scikit_fem_s_linear_elasticity_on_tetrahedra_of_every_shape():
    """``stiffness_matrix`` forms each element from the reference tetrahedron's gradients
    through its affine map (``elastic._affine_basis``): on a layer of tetrahedra sheared,
    stretched and turned every which way, its upper triangle is scikit-fem's own
    ``linear_elasticity`` assembled point by point, on every dof, to round-off."""
    from skfem import asm
    from skfem.models.elasticity import lame_parameters, linear_elasticity

    vertices, faces = flat_surface(4, 3.0, 0.0)
    layer = extrude(vertices, faces, np.tile([0.0, 1.0, 0.0], (len(faces), 1)), 1.5, layers=2)
    rng = np.random.default_rng(11)
    points = layer.points_mm + rng.uniform(-0.2, 0.2, layer.points_mm.shape)  # no two elements alike
    turn = trimesh.transformations.rotation_matrix(0.7, [1.0, 2.0, 0.5])[:3, :3]
    mesh = MeshTet(np.ascontiguousarray((points @ turn.T).T), np.ascontiguousarray(layer.tets))
    basis = Basis(mesh, ELEMENT, intorder=2)
    expected = asm(linear_elasticity(*lame_parameters(E, NU)), basis)
    ours = stiffness_matrix(mesh, E, NU, np.arange(basis.N))  # every dof free
    upper = sp.triu(expected)
    difference = abs(ours - upper).max()
    assert difference <= 1e-12 * abs(expected).max()
    assert ours.nnz == upper.nnz


def test_confined_compression_of_the_layer_is_e_prime_delta_over_h():
    h = 2.0
    vertices, faces = flat_surface(7, 5.0, 0.0)
    layer = extrude(vertices, faces, np.tile([0.0, 1.0, 0.0], (len(faces), 1)), h, layers=2)
    mesh = MeshTet(np.ascontiguousarray(layer.points_mm.T), np.ascontiguousarray(layer.tets))
    basis = Basis(mesh, ELEMENT, intorder=2)
    back = mesh.facets_satisfying(lambda x: np.isclose(x[1], h))
    fixed = [basis.get_dofs(back).all()]
    for axis, name in ((0, "u^1"), (2, "u^3")):  # the sides slide along the walls, no further
        sides = mesh.facets_satisfying(lambda x, axis=axis: np.isclose(np.abs(x[axis]), 5.0))
        fixed.append(basis.get_dofs(sides).all(name))
    free = basis.complement_dofs(np.concatenate(fixed))
    column = np.full(basis.N, -1, dtype=np.intp)
    column[free] = np.arange(len(free))
    stiffness = stiffness_matrix(mesh, E, NU, column)
    p = 0.7
    force = np.zeros(basis.N)
    front = mesh.facets_satisfying(lambda x: np.isclose(x[1], 0.0))
    # The front pushed away from the head (+y) by p: the load of ∫ p e_y · v dA.
    from skfem import FacetBasis, LinearForm

    @LinearForm
    def push(v, w):
        return p * v[1]

    force = push.assemble(FacetBasis(mesh, ELEMENT, facets=front, intorder=2))
    factor = Factorised(stiffness)
    u = np.zeros(basis.N)
    u[free] = factor.solve(force[free])
    factor.close()
    front_dofs = basis.get_dofs(front).all("u^2")
    delta = u[front_dofs]
    np.testing.assert_allclose(delta, p * h / E_PRIME, rtol=1e-9)


def test_contact_sets_share_one_analysis_and_give_what_fresh_factorisations_give(monkeypatch):
    """Every contact set's matrix has one sparsity pattern, so PARDISO analyses it once a
    level and refactorises numerically after; the pressures are those of a whole
    factorisation of every set (where SciPy's SuperLU runs, every set is analysed)."""
    from dea_engine.fe import elastic

    seen = []
    original = fe_contact.solve_contact

    def recorded(*args, **kwargs):
        seen.append(original(*args, **kwargs))
        return seen[-1]

    phases = []  # what PARDISO was asked to do: 12 analyses and factorises, 22 only factorises
    factorise = elastic._pardiso_factorise

    def counted(solver, upper, phase):
        phases.append(phase)
        return factorise(solver, upper, phase)

    monkeypatch.setattr(fe_contact, "solve_contact", recorded)
    monkeypatch.setattr(elastic, "_pardiso_factorise", counted)
    req = sphere_on_flat_layer(2.66, n=9)
    shared = run(req)["cross_check"]
    kept = list(seen)
    seen.clear()
    if elastic.solver_name() == "pardiso":
        assert phases.count(12) == len(kept) and phases.count(22) == sum(c.factorisations for c in kept) - len(kept)
    monkeypatch.setattr(elastic, "_same_pattern", lambda a, b: False)  # analyse every set
    fresh = run(req)["cross_check"]
    assert shared["status"] == fresh["status"] == "converged"
    assert [c.factorisations for c in kept] == [c.factorisations for c in seen]
    assert all(c.analyses == c.factorisations for c in seen)
    assert sum(c.factorisations for c in kept) > len(kept)  # some level changed its set
    pardiso = elastic.solver_name() == "pardiso"
    counts = [(c.analyses, c.factorisations) for c in kept]
    assert all(analyses == (1 if pardiso else factorisations) for analyses, factorisations in counts), counts
    np.testing.assert_allclose(shared["pressure_mpa"], fresh["pressure_mpa"], rtol=1e-9, atol=1e-12)


def sphere_on_flat_layer(h: float, n: int = 17, force: float = 500.0) -> dict:
    """A flat square layer (a CT-like ``mesh``) pressed by the 25 mm head: the request."""
    k = E_PRIME / h
    travel = np.sqrt(force / (np.pi * k * 25.0))
    vertices, faces = flat_surface(n, 1.6 * np.sqrt(2 * 25.0 * travel), 25.0)  # 1.6 Winkler radii
    return {
        "analysis": "hip_contact",
        "geometry": {
            "kind": "mesh",
            "vertices_mm": vertices.tolist(),
            "faces": faces.tolist(),
            "head_center_mm": [0.0, 0.0, 0.0],
            "head_radius_mm": 25.0,
        },
        "cartilage": {"model": "linear", "youngs_modulus_mpa": E, "poisson_ratio": NU, "thickness_mm": h},
        "loads": {"cases": [{"label": "press", "force_n": [0.0, force, 0.0]}]},
        "cross_check": {"method": "fe"},
    }


@pytest.mark.soak  # 50-60 s of FE on three levels; the peak case's cross-check stays in the quick suite
def test_fe_refinement_converges_on_three_levels(monkeypatch):
    """Uniform refinement (triangles cut in four, layers doubled) of a sphere on a layer:
    the FE peak and the head's travel settle, at an observed order above one."""
    from dea_engine.hip import cross_check

    req = sphere_on_flat_layer(2.66, n=9)
    peaks, travel = [], []
    for splits, layers in ((0, 1), (1, 2), (2, 4)):
        monkeypatch.setattr(cross_check, "LEVELS", (splits,))
        out = run(req | {"cross_check": {"method": "fe", "layers": layers}})["cross_check"]
        assert out["status"] == "converged" and out["refinement"]["layers"] == [layers]
        peaks.append(out["peak_pressure_mpa"])
        travel.append(out["head_displacement_mm"][1])
    for values in (peaks, travel):
        change = np.abs(np.diff(values))
        order = np.log2(change[0] / change[1])
        assert order > 1.0, (values, order)
        assert change[1] / abs(values[-1]) < 0.03, values


def hemisphere(tilt_deg: float, element_area_mm2: float) -> dict:
    """A congruent 25 mm hemisphere under 2,000 N turned ``tilt_deg`` off its axis, with
    its FE twin: the request."""
    force = 2000.0 * np.array([np.sin(np.radians(tilt_deg)), np.cos(np.radians(tilt_deg)), 0.0])
    return {
        "analysis": "hip_contact",
        "geometry": {"kind": "spherical_cap", "radius_mm": 25.0, "half_angle_deg": 90.0},
        "mesh": {"element_area_mm2": element_area_mm2},
        "loads": {"cases": [{"label": "stand", "force_n": force.tolist()}]},
        "cross_check": {"method": "fe"},
    }


@pytest.mark.parametrize(("tilt_deg", "rim_within_deg"), [(0.0, 3.0), (10.0, 3.0)])
def test_congruent_hemisphere_fe_agrees_with_dea(tilt_deg, rim_within_deg):
    """Where the springs are right: a congruent hemisphere, the load along its axis or 10°
    off it (peak within 1 %; at 20° the FE is 2.3 % higher, docs/continuum.md)."""
    req = hemisphere(tilt_deg, 4.0)
    force = np.asarray(req["loads"]["cases"][0]["force_n"])
    result = run(req)
    fe = result["cross_check"]
    assert fe["status"] == "converged" and fe["case"] == "stand"
    assert abs(fe["peak_difference_percent"]) <= 1.0, fe["peak_difference_percent"]
    # The FE's contact reaches within a few degrees of the rim, as the DEA's does.
    centroids = np.asarray(result["mesh"]["centroids_mm"])
    from_load = np.degrees(np.arccos(centroids @ (force / np.linalg.norm(force)) / 25.0))
    polar = np.degrees(np.arccos(centroids[:, 1] / 25.0))
    touching = np.asarray(fe["pressure_mpa"]) > 0
    far_side = from_load > 60.0  # the rim across from the load, where contact would end
    assert polar[touching & far_side].max() >= 90.0 - rim_within_deg - 2.0  # element centroids sit ~1° in
    # Conservation: the FE's pressures balance the load.
    areas = np.asarray(result["mesh"]["areas_mm2"])
    resultant = (np.asarray(fe["pressure_mpa"]) * areas) @ (centroids / 25.0)
    np.testing.assert_allclose(resultant, force, atol=2e-3 * 2000.0)  # spherical vs flat element areas
    assert fe["force_balance_error_n"] < 1e-6 * 2000.0
    assert fe["max_penetration_mm"] < 1e-6


@pytest.mark.soak  # 28 s: the FE on a wide flat layer at three thicknesses
def test_a_sphere_on_a_flat_layer_winkler_overshoots_and_the_thin_limit_meets():
    """Where the springs are wrong: at h/a ≈ 0.44 the Winkler peak is about 36 % above the
    continuum's and its area 14 % smaller; as h/a → 0 they meet (h/a 0.04: 1 %)."""
    thick = run(sphere_on_flat_layer(2.66))["cross_check"]
    # Counted before it runs (a CT-style mesh, two elements through): as the twin had them.
    assert thick["refinement"]["layers"][0] >= 2
    assert validate(sphere_on_flat_layer(2.66))["fe_unknowns"] == thick["dofs"]
    assert 20.0 < thick["peak_difference_percent"] < 50.0, thick["peak_difference_percent"]
    assert thick["area_difference_percent"] < -5.0, thick["area_difference_percent"]
    thin = run(sphere_on_flat_layer(0.1))["cross_check"]
    assert abs(thin["peak_difference_percent"]) < 3.0, thin["peak_difference_percent"]
    assert abs(thin["area_difference_percent"]) < 3.0, thin["area_difference_percent"]


def test_the_typical_hip_cross_check_on_its_peak_case():
    req = json.loads((EXAMPLES / "typical_hip_radiograph.json").read_text())
    req["loads"]["frames"] = "peak"
    req["mesh"] = {"element_area_mm2": 4.0}
    req["cross_check"] = {"method": "fe"}
    seen = []
    result = run(req, progress=lambda done, total: seen.append((done, total)))
    fe = result["cross_check"]
    assert fe["case"] == result["summary"]["peak_case"] and fe["status"] == "converged"
    assert seen == [(1, 3), (2, 3), (3, 3)]  # the frame, then the two levels
    assert len(fe["pressure_mpa"]) == result["geometry"]["elements"]
    assert min(fe["pressure_mpa"]) >= 0.0
    assert fe["refinement"]["levels"] == 2 and fe["refinement"]["peak_change_percent"] is not None
    assert fe["warnings"] == []  # 2.66 mm against a contact radius √(area/π) of about 27 mm: resolved
    dea = result["summary"]["peak_pressure_mpa"]
    assert fe["peak_difference_percent"] == pytest.approx(
        100 * (dea - fe["peak_pressure_mpa"]) / fe["peak_pressure_mpa"]
    )
    assert validate(req)["cases"] == 3
    # The unknowns a service bounds before it runs are the ones the twin had.
    assert validate(req)["fe_unknowns"] == fe["refinement"]["dofs"][-1] == fe["dofs"]
    # With the layers asked for: (2L + 1) nodes through the thickness, 3 unknowns each.
    assert fe["refinement"]["layers"] == [1, 1]
    deeper = validate(req | {"cross_check": {"method": "fe", "layers": 4}})["fe_unknowns"]
    assert deeper == fe["dofs"] // (2 * 1 + 1) * (2 * 4 + 1)


def test_a_layer_thicker_than_the_contact_is_wide_is_said_to_leave_out_the_depth():
    """h > a = √(area/π): the refinement figure does not cover the depth, and the warning says so."""
    from dea_engine.hip.cross_check import depth_warning

    said = depth_warning(20.0, np.pi * 8.0**2, 5)
    assert "h/a = 2.50" in said and "5 element layers" in said and "peak_change_percent" in said
    assert depth_warning(8.0, np.pi * 8.0**2, 4) is None  # as thick as the contact's radius: not thicker
    assert depth_warning(2.66, 2300.0, 1) is None
    assert depth_warning(2.66, 0.0, 1) is None  # no contact, nothing to say about its depth


@pytest.mark.soak  # 18 s of FE; the linear twins stay in the quick suite
def test_a_nonlinear_law_is_twinned_by_its_small_strain_modulus_and_says_so():
    req = json.loads((EXAMPLES / "typical_hip_radiograph.json").read_text())
    req["loads"]["frames"] = "peak"
    req["mesh"] = {"element_area_mm2": 6.0}
    req["cartilage"] = {"model": "nonlinear", "law": "log", "aggregate_modulus_mpa": E_PRIME, "thickness_mm": 2.66}
    req["cross_check"] = {"method": "fe"}
    fe = run(req)["cross_check"]
    assert fe["status"] == "converged"
    assert fe["poisson_ratio"] == 0.45 and fe["youngs_modulus_mpa"] == pytest.approx(E)
    assert any("assumed Poisson ratio" in w for w in fe["warnings"])


def test_an_fe_solve_that_does_not_converge_is_reported_and_the_dea_kept(monkeypatch):
    req = json.loads((EXAMPLES / "typical_hip_radiograph.json").read_text())
    req["loads"]["frames"] = "peak"
    req["mesh"] = {"element_area_mm2": 6.0}
    plain = run(copy.deepcopy(req))
    req["cross_check"] = {"method": "fe"}
    original = fe_contact.solve_contact

    def one_solve(*args, **kwargs):
        return original(*args, **kwargs, max_solves=1)

    monkeypatch.setattr(fe_contact, "solve_contact", one_solve)
    result = run(req)
    fe = result["cross_check"]
    assert fe["status"] == "not_converged" and "did not settle" in fe["message"]
    assert fe["peak_pressure_mpa"] is None and fe["pressure_mpa"] is None
    assert fe["refinement"]["levels"] == 1  # it stopped at the level that failed
    assert fe["refinement"]["peak_pressure_mpa"] == [None]
    assert result["cases"] == plain["cases"] and result["summary"] == plain["summary"]


def test_a_case_without_an_equilibrium_is_not_solved_by_the_fe_either(monkeypatch):
    """A 60° cap loaded along its rim plane: the DEA finds it unstable, and the FE twin,
    pressing on the same surface, cannot carry the force either. It says so before its
    first solve (it once ran its 80 solves and reported a head 1,880 mm away)."""
    req = {
        "analysis": "hip_contact",
        "geometry": {"kind": "spherical_cap", "radius_mm": 25.0, "half_angle_deg": 60.0},
        "mesh": {"element_area_mm2": 2.0},
        "loads": {"cases": [{"label": "sideways", "force_n": [2000.0, 0.0, 0.0]}]},
        "cross_check": {"method": "fe"},
    }
    solves = []
    original = fe_contact.solve_contact

    def counted(*args, **kwargs):
        solution = original(*args, **kwargs)
        solves.append(solution.solves)
        return solution

    monkeypatch.setattr(fe_contact, "solve_contact", counted)
    result = run(req)
    assert result["cases"][0]["status"] == "unstable"
    fe = result["cross_check"]
    assert fe["status"] == "not_converged" and fe["message"].startswith("no equilibrium exists"), fe["message"]
    assert solves == [0] and fe["refinement"]["levels"] == 1
    assert fe["force_balance_error_n"] == 2000.0 and fe["head_displacement_mm"] == [0.0, 0.0, 0.0]
    assert fe["pressure_mpa"] is None and fe["peak_difference_percent"] is None
    # the same surface carries a load along its axis: the check lets that one through
    req["loads"]["cases"][0]["force_n"] = [0.0, 2000.0, 0.0]
    assert run(req)["cross_check"]["status"] == "converged"


def test_a_flat_layer_carries_no_sideways_force_in_the_fe_either():
    """Frictionless contact on a flat layer resists only the force along its normal. The
    DEA's springs find a load with a sideways part unstable, and the FE twin finds no
    equilibrium (it once said "converged" and left 100 N of the 510 N unbalanced)."""
    req = sphere_on_flat_layer(2.66)
    req["loads"]["cases"][0]["force_n"] = [100.0, 500.0, 0.0]
    result = run(req)
    assert result["cases"][0]["status"] == "unstable"
    assert result["cross_check"]["message"].startswith("no equilibrium exists"), result["cross_check"]["message"]


def test_contact_has_no_tension_and_no_penetration():
    vertices, faces = flat_surface(9, 4.0, 25.0)
    layer = extrude(vertices, faces, np.tile([0.0, 1.0, 0.0], (len(faces), 1)), 2.0)
    model = assemble(layer, E, NU)
    centroids = layer.points_mm[layer.front].mean(axis=1)
    from dea_engine.hip.geometry import gaps_along

    gaps = gaps_along(centroids, -layer.outward, 25.0)
    force = np.array([0.0, 300.0, 0.0])  # along the normals: the flat layer resists nothing else
    out = solve_contact(model, gaps, force, E_PRIME / 2.0)
    assert out.status == "converged"
    assert out.force_error_n <= 1e-9 * 300.0
    assert out.pressure_mpa.min() >= 0.0
    gap = model.trace @ out.displacement_mm - (layer.outward * model.areas_mm2[:, None]) @ out.translation_mm
    gap = gap / model.areas_mm2 + gaps
    assert gap.min() >= -1e-6 * out.pressure_mpa.max() / (E_PRIME / 2.0)
    assert np.all(np.abs(gap[out.pressure_mpa > 0]) < 1e-6)  # in contact: closed
    assert 0 < np.count_nonzero(out.pressure_mpa) < len(gaps)  # some of the layer lifts off


# ---------------------------------------------------------------- bad input


def hip_peak(**changes) -> dict:
    req = json.loads((EXAMPLES / "typical_hip_radiograph.json").read_text())
    req["loads"]["frames"] = "peak"
    return req | changes


@pytest.mark.parametrize(
    ("request_changes", "field", "words"),
    [
        ({"cross_check": {"method": "fe", "case": "stairs 3%"}}, "cross_check.case", "no case is labelled"),
        ({"cross_check": {"method": "fea"}}, "cross_check.method", "'fe'"),
        ({"cross_check": {"method": "fe", "levels": 3}}, "cross_check.levels", "unknown field"),
        ({"cross_check": {"method": "fe", "layers": 0}}, "cross_check.layers", "greater than or equal to 1"),
        ({"cross_check": {"method": "fe", "layers": 33}}, "cross_check.layers", "less than or equal to 32"),
        ({"cross_check": {"method": "fe", "layers": 2.5}}, "cross_check.layers", "integer"),
    ],
)
def test_a_cross_check_that_cannot_be_made_is_refused_before_anything_runs(request_changes, field, words):
    for call in (validate, run):
        with pytest.raises(InputError) as caught:
            call(hip_peak(**request_changes))
        problems = caught.value.as_dicts()
        assert problems[0]["field"] == field and words in problems[0]["message"], problems


def test_a_cross_check_on_an_rbsm_request_or_a_study_is_refused():
    stem = json.loads((EXAMPLES / "stem_interface_2d.json").read_text()) | {"cross_check": {"method": "fe"}}
    with pytest.raises(InputError) as caught:
        validate(stem)
    assert caught.value.as_dicts()[0]["field"] == "cross_check"
    study = json.loads((EXAMPLES / "pao_plan.json").read_text())
    study["base"]["cross_check"] = {"method": "fe"}
    with pytest.raises(InputError) as caught:
        validate(study)
    assert caught.value.as_dicts()[0]["field"] == "base.cross_check"


def test_a_surface_too_tight_for_its_thickness_is_refused():
    """A corrugated CT-like surface (0.5 mm waves, 2 mm apart) under a 2.66 mm layer:
    the extruded vertices cross. Refused naming the faces, before anything is solved."""
    vertices, faces = flat_surface(21, 5.0, 25.0)
    vertices[:, 1] += 0.5 * np.sin(2 * np.pi * vertices[:, 0] / 2.0 + 0.3)
    outward = trimesh.Trimesh(vertices, faces, process=False).face_normals
    outward = outward * np.sign(outward[:, 1:2])  # away from the head (+y)
    with pytest.raises(LayerError, match="turns inside out"):
        extrude(vertices, faces, outward, 2.66)
    req = sphere_on_flat_layer(2.66)
    req["geometry"]["vertices_mm"] = vertices.tolist()
    req["geometry"]["faces"] = faces.tolist()
    with pytest.raises(InputError) as caught:
        validate(req)
    problem = caught.value.as_dicts()[0]
    assert problem["field"] == "geometry.faces" and "turns inside out" in problem["message"]
