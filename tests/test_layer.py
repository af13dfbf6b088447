"""The ``layer`` foundation (issue 13, item 2; dea_engine/foundations/).

Closed forms: the bonded layer's kernel meets Winkler (K = 1) in the thin limit and the
Boussinesq half-space in the thick one; a uniform pressure compresses the layer by
exactly p h/E' away from a free edge; a cosine pressure on a flat layer is deflected by
K(ξh) h/E'; the free edge's table is the plane-strain solution it says it is. Against
the FE twin: a sphere on a flat bonded layer within 10 % in peak and area where Winkler
is 35 % off; the congruent hemisphere and the typical hip, where the free rim decides.
Conservation: the pressures balance the load, none pulls, no element is penetrated.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from dea_engine import run
from dea_engine.errors import InputError
from dea_engine.foundations import layer as layer_foundation
from dea_engine.foundations import layer_compliance
from dea_engine.foundations.layer_compliance import (
    COMPACT_TOLERANCE,
    FIT_TOLERANCE,
    LayerCompliance,
    free_edge_excess,
    kernel_curvature,
    kernel_fit,
    layer_kernel,
    rim_distances,
    solve_layer_contact,
    surface_laplacian,
)
from dea_engine.hip import analysis
from dea_engine.schemas import HipRequest, parse
from tests.test_continuum import flat_surface, hemisphere, sphere_on_flat_layer, sphere_on_wide_layer

E, NU = 11.85, 0.45
E_PRIME = E * (1 - NU) / ((1 + NU) * (1 - 2 * NU))
EXAMPLES = Path(__file__).resolve().parents[1] / "examples"


def layered(request: dict) -> dict:
    return {**request, "cartilage": {**request.get("cartilage", {"model": "linear"}), "foundation": "layer"}}


@pytest.mark.parametrize("nu", [0.0, 0.3, 0.45, 0.49])
def test_the_kernel_is_winkler_when_thin_and_the_half_space_when_thick(nu):
    assert layer_kernel(0.0, nu) == 1.0
    for t in (1e-3, 1e-2):  # thin: K = 1 + β t² + O(t⁴), β from the series in closed form
        assert abs(layer_kernel(t, nu) - (1 + kernel_curvature(nu) * t**2)) < 2 * (1 + kernel_curvature(nu) ** 2) * t**4
    t = 1e-2  # and the closed-form β against the kernel's own (Richardson) curvature at 0
    curvature = (16 * (layer_kernel(t, nu) - 1) - (layer_kernel(2 * t, nu) - 1)) / (12 * t**2)
    assert abs(curvature - kernel_curvature(nu)) < 1e-5 * max(1.0, kernel_curvature(nu) ** 2)
    # Thick (t = ξh large): Boussinesq, w = 2(1 − ν²) p / (E ξ); in K's terms (h/E' K)
    for t in (25.0, 40.0, 400.0):
        xi_h_compliance = 2 * (1 - nu**2) / E * (E * (1 - nu) / ((1 + nu) * (1 - 2 * nu))) / t
        np.testing.assert_allclose(layer_kernel(t, nu), xi_h_compliance, rtol=1e-9)


def shell_compliance(degree_term: float, loaded_mm: float, bonded_mm: float, nu: float) -> float:
    """The radial compliance (mm/MPa over E = 1) of a spherical shell bonded at radius
    ``bonded_mm`` and pressed by p Y_l (no shear) at ``loaded_mm``, for l(l + 1) =
    ``degree_term``: Navier's equations solved exactly by the four solutions ∇(r^n Y)
    and r²∇(r^n Y) + α r r^n Y, n = l and −l−1, α = −((4n+2)(1−2ν) + 2n)/(n + 5 − 4ν)."""
    lam, mu = nu / ((1 + nu) * (1 - 2 * nu)), 1 / (2 * (1 + nu))
    degree = (-1 + np.sqrt(1 + 4 * degree_term)) / 2

    def radial(kind: int, n: float, r: float):  # U, V, dU/dr, dV/dr, radii over loaded_mm
        x = r / loaded_mm
        if kind == 0:
            return (
                n * x ** (n - 1),
                x ** (n - 1),
                n * (n - 1) * x ** (n - 2) / loaded_mm,
                (n - 1) * x ** (n - 2) / loaded_mm,
            )
        a = -((4 * n + 2) * (1 - 2 * nu) + 2 * n) / (n + 5 - 4 * nu)
        return (n + a) * x ** (n + 1), x ** (n + 1), (n + a) * (n + 1) * x**n / loaded_mm, (n + 1) * x**n / loaded_mm

    kinds = [(0, degree), (1, degree), (0, -degree - 1), (1, -degree - 1)]
    outer = [radial(k, n, bonded_mm) for k, n in kinds]
    inner = [radial(k, n, loaded_mm) for k, n in kinds]
    r = loaded_mm
    normal = [lam * (du + 2 * u / r - degree_term * v / r) + 2 * mu * du for u, v, du, dv in inner]
    shear = [mu * (dv - v / r + u / r) for u, v, du, dv in inner]
    matrix = np.array([[o[0] for o in outer], [o[1] for o in outer], normal, shear])
    c = np.linalg.solve(matrix, [0.0, 0.0, -1.0, 0.0])
    return float(sum(ci * i[0] for ci, i in zip(c, inner, strict=True)))


@pytest.mark.parametrize("xi_h", [0.3, 1.0, 2.0, 5.0])
def test_the_kernel_is_the_flat_limit_of_the_spherical_shell(xi_h):
    """An independent solution: a spherical shell of thickness h bonded outside, pressed
    inside by a degree-l harmonic; as its radius grows at ξ = √(l(l+1))/R, it becomes the
    flat layer (measured: within 2e-5 at R = 10⁴ h)."""
    h, radius = 1.0, 1e4
    e_prime = (1 - NU) / ((1 + NU) * (1 - 2 * NU))
    shell = shell_compliance((xi_h / h * radius) ** 2, radius, radius + h, NU) * e_prime / h
    np.testing.assert_allclose(shell, layer_kernel(xi_h, NU), rtol=1e-4)


def test_the_kernel_softens_localised_loads_most_near_xi_h_of_two():
    t = np.linspace(0.0, 10.0, 2001)
    k = layer_kernel(t, NU)
    assert k.min() > 0
    top = t[np.argmax(k)]
    assert 1.5 < top < 2.2 and 2.0 < k.max() < 2.2, (top, k.max())  # 2.08 at t = 1.83 for ν = 0.45
    assert 2.0 < kernel_curvature(NU) < 2.4


@pytest.mark.parametrize("t_max", [0.3, 1.5, 6.0, 14.0, 43.0, 120.0])
def test_the_resolvent_fit_holds_the_kernel_and_stays_a_compliance(t_max):
    fit = kernel_fit(NU, t_max)
    assert fit.worst_error <= FIT_TOLERANCE
    assert abs(fit.weights.sum() - 1.0) < 1e-12  # a uniform pressure: exactly Winkler
    t = np.concatenate([np.linspace(0, t_max, 3001), np.geomspace(t_max, 1e4 * t_max, 300)])
    assert np.min(fit(t)) > 0
    np.testing.assert_allclose(fit(t[t <= t_max]), layer_kernel(t[t <= t_max], NU), rtol=FIT_TOLERANCE)


def test_over_the_hips_spectrum_a_constant_and_two_resolvents_hold_the_kernel():
    """The compact fit (issue 27): on the typical hip (t up to 13.6) a constant and two
    resolvents hold the kernel within 3 %, so the compliance has two factorisations, not
    six; its constant is the pole a = 0, which needs none. A thick layer's long tail is
    beyond it: the ladder takes over there, and still holds the kernel."""
    compact = kernel_fit(NU, 13.6)
    assert len(compact.poles) == 3 and np.count_nonzero(compact.poles == 0.0) == 1
    assert compact.worst_error <= COMPACT_TOLERANCE and abs(compact.weights.sum() - 1.0) < 1e-12
    t = np.concatenate([np.linspace(0, 13.6, 3001), np.geomspace(13.6, 1e5, 300)])
    assert np.min(compact(t)) > 0  # a compliance: positive on every wavenumber, not only the mesh's
    thick = kernel_fit(NU, 120.0)
    assert np.all(thick.poles > 0) and len(thick.poles) > 3 and thick.worst_error <= FIT_TOLERANCE


def test_the_banded_cholesky_and_superlu_give_one_compliance(monkeypatch):
    """The resolvents' two factorisations (``Resolvents``: a banded Cholesky in reverse
    Cuthill-McKee order, or SuperLU past ``BANDED_ENTRIES``) are the same operator: on
    the typical hip their products agree to round-off, for one pressure and for three."""
    articulation, banded, _ = layer_problem(json.loads((EXAMPLES / "typical_hip_radiograph.json").read_text()))
    monkeypatch.setattr(layer_compliance, "BANDED_ENTRIES", 0)
    _, lu, _ = layer_problem(json.loads((EXAMPLES / "typical_hip_radiograph.json").read_text()))
    assert banded._resolvents.banded and not lu._resolvents.banded
    rng = np.random.default_rng(7)
    for p in (rng.random(len(articulation.areas_mm2)), rng.random((len(articulation.areas_mm2), 3))):
        np.testing.assert_allclose(banded(p), lu(p), rtol=1e-11, atol=1e-14)


def test_the_layers_stopping_rule_leaves_the_peaks_where_a_hundred_times_tighter_one_puts_them():
    """``cg_tolerance``: the default solver.tolerance (1e-6) stops the layer's steps at a
    change of 1e-4; on the typical cycle every frame's peak is then within 1e-4 (measured
    1.8e-5) of the peaks that a request a hundred times tighter gets, in far fewer steps."""
    request = layered(json.loads((EXAMPLES / "typical_hip_radiograph.json").read_text()))
    default, tight = run(request), run(request | {"solver": {"tolerance": 1e-8}})
    assert layer_foundation.cg_tolerance(1e-6) == pytest.approx(1e-4)
    ours = np.array([c["peak_pressure_mpa"] for c in default["cases"]])
    tighter = np.array([c["peak_pressure_mpa"] for c in tight["cases"]])
    assert np.max(np.abs(ours / tighter - 1.0)) < 1e-4
    assert sum(c["iterations"] for c in default["cases"]) < 0.7 * sum(c["iterations"] for c in tight["cases"])
    assert all(c["force_balance_error_n"] < 1e-6 * np.linalg.norm(c["force_n"]) for c in default["cases"])


def flat_compliance(n: int, half_mm: float, h: float) -> tuple[LayerCompliance, np.ndarray, np.ndarray]:
    vertices, faces = flat_surface(n, half_mm, 0.0)
    centroids = vertices[faces].mean(axis=1)
    cross = np.cross(vertices[faces[:, 1]] - vertices[faces[:, 0]], vertices[faces[:, 2]] - vertices[faces[:, 0]])
    areas = 0.5 * np.linalg.norm(cross, axis=1)
    return LayerCompliance(vertices, faces, areas, h, E, NU), centroids, areas


def test_a_pattern_finer_than_the_vertices_gets_the_kernel_at_the_element_scale():
    """A pressure pattern that puts no load on any vertex (Wᵀp = 0: finer than the
    vertices can hold) gets only the elements' own term K_e = K(π h/ℓ): on a thick
    layer, nearly the half-space's stiffness, not Winkler's springs' (K_e < 0.5 here)."""
    h = 4.0
    vertices, faces = flat_surface(21, 10.0, 0.0)
    compliance, _, areas = flat_compliance(21, 10.0, h)
    _, weights = surface_laplacian(vertices, faces)
    dense = weights.toarray()  # (n, v)
    r = np.random.default_rng(7).standard_normal(len(areas))
    p = r - dense @ np.linalg.lstsq(dense, r, rcond=None)[0]  # the part of r with Wᵀp = 0
    np.testing.assert_allclose(dense.T @ p, 0.0, atol=1e-10)
    w = compliance(p) - compliance.edge_bulge(p) * h / E_PRIME
    side = np.sqrt(2 * np.median(areas))
    assert compliance.element_kernel == pytest.approx(float(layer_kernel(np.pi * h / side, NU)))
    assert compliance.element_kernel < 0.5
    np.testing.assert_allclose(w, compliance.element_kernel * h / E_PRIME * p, atol=1e-9 * np.abs(w).max())


def test_a_uniform_pressure_compresses_the_layer_by_p_h_over_e_prime_away_from_the_edge():
    """Confined compression (Winkler's own answer) where no free edge is within 12 h; the
    edge's excess, element by element, elsewhere; nothing else."""
    h = 0.5
    compliance, centroids, areas = flat_compliance(41, 10.0, h)
    w = compliance(np.full(len(areas), 0.7))
    np.testing.assert_allclose(w, 0.7 * h / E_PRIME * (1 + compliance.edge_excess), rtol=1e-10)
    inner = np.max(np.abs(centroids[:, [0, 2]]), axis=1) < 10.0 - 12 * h - 1.0
    assert inner.sum() > 100
    np.testing.assert_allclose(w[inner], 0.7 * h / E_PRIME, rtol=1e-10)
    rim = np.max(np.abs(centroids[:, [0, 2]]), axis=1) > 10.0 - 0.5
    assert np.all(compliance.edge_excess[rim] > 1.0)  # an element on the edge sinks > twice as far


def test_a_closed_surface_has_no_edge_and_compresses_uniformly_by_p_h_over_e_prime():
    import trimesh

    sphere = trimesh.creation.icosphere(3, radius=25.0)
    compliance = LayerCompliance(sphere.vertices, sphere.faces, sphere.area_faces, 2.66, E, NU)
    assert not compliance.edge_excess.any()
    np.testing.assert_allclose(compliance(np.full(len(sphere.faces), 0.7)), 0.7 * 2.66 / E_PRIME, rtol=1e-10)


def test_the_free_edge_table_is_the_plane_strain_solution():
    """A fresh solve of the edge problem on half the table's elements agrees with the
    table within 1 %; ν = 0 has no edge effect at all (confined compression makes no
    lateral stress then); the excess falls to nothing far from the edge."""
    from dea_engine.fe.free_edge import edge_profile

    s, f = edge_profile(NU, along=120, through=12)
    table = free_edge_excess(s[s <= 12], NU)
    np.testing.assert_allclose(table, f[s <= 12], atol=0.01 * f[0])
    assert 2.4 < table[0] < 2.7  # 2.56: the edge sinks 3.6 times as far as the springs say
    np.testing.assert_allclose(free_edge_excess(np.linspace(0, 12, 50), 0.0), 0.0, atol=1e-9)
    assert free_edge_excess(np.array([11.9]), NU)[0] < 1e-3 and free_edge_excess(np.array([12.5]), NU)[0] == 0.0


def test_the_distance_to_the_rim_is_measured_along_the_surface():
    vertices, faces = flat_surface(11, 5.0, 0.0)
    centre, corners, _ = rim_distances(vertices, faces, 1.0)
    centroids = vertices[faces].mean(axis=1)
    exact = 5.0 - np.max(np.abs(centroids[:, [0, 2]]), axis=1)
    np.testing.assert_allclose(centre, exact, atol=1.0 / 40)
    assert corners.min() == 0.0


def test_the_compliance_is_symmetric_and_positive_definite():
    compliance, _, areas = flat_compliance(9, 5.0, 3.0)
    dense = compliance(np.eye(len(areas)))  # column j: the deflection under a unit p_j
    work = areas[:, None] * dense  # A G: the energy's matrix
    np.testing.assert_allclose(work, work.T, atol=1e-12 * np.abs(work).max())
    assert np.linalg.eigvalsh(0.5 * (work + work.T)).min() > 0


@pytest.mark.parametrize(("wavelength_mm", "tolerance"), [(40.0, 0.05), (20.0, 0.05), (10.0, 0.05), (5.0, 0.10)])
def test_a_cosine_pressure_is_deflected_by_the_kernel(wavelength_mm, tolerance):
    """On a flat square (no flux across its edges), p = cos(2πx/λ) with the edges on its
    crests is a mode of the layer: w = K(2πh/λ) h/E' p (K from 1.30 to 2.07 here,
    Winkler's 1), to the mesh's accuracy: measured 0.9 % at λ = 40 mm, 1.4 % at 20,
    2.3 % at 10 and 7.3 % at 5, which is 10 elements a wavelength (the vertex average
    damps it, and the elements' own K_e = 0.36 takes the difference)."""
    h, half = 2.66, 20.0
    compliance, centroids, _ = flat_compliance(81, half, h)
    xi = 2 * np.pi / wavelength_mm
    p = np.cos(xi * (centroids[:, 0] + half))
    w = compliance(p) - compliance.edge_bulge(p) * h / E_PRIME  # the coupling alone, not the edge's part
    expected = layer_kernel(xi * h, NU) * h / E_PRIME * p
    assert np.max(np.abs(w - expected)) <= tolerance * np.max(np.abs(expected)), wavelength_mm
    winkler = h / E_PRIME * p
    assert np.max(np.abs(w - winkler)) > 0.25 * np.max(np.abs(winkler))  # the coupling is there


def test_the_laplacian_has_no_flux_across_the_rim():
    vertices, faces = flat_surface(7, 3.0, 0.0)
    stiffness, weights = surface_laplacian(vertices, faces)
    np.testing.assert_allclose(stiffness @ np.ones(len(vertices)), 0.0, atol=1e-12)
    assert abs(stiffness - stiffness.T).max() < 1e-14
    np.testing.assert_allclose(weights.sum(), 36.0)  # the square's area, shared out to the vertices


@pytest.mark.parametrize("h", [0.25, 2.66])
def test_a_sphere_on_a_flat_layer_follows_the_continuum(h):
    """Winkler is 4 % (h 0.25) and 35 % (h 2.66) above the FE peak here (docs/continuum.md);
    the layer is within 10 % in peak and area (measured −1.7 % and +1.0 % in peak, +4.2 %
    and +2.4 % in area)."""
    out = run(layered(sphere_on_flat_layer(h)))
    fe = out["cross_check"]
    assert fe["status"] == "converged"
    assert abs(fe["peak_difference_percent"]) < 10.0, fe["peak_difference_percent"]
    assert abs(fe["area_difference_percent"]) < 10.0, fe["area_difference_percent"]


@pytest.mark.soak
def test_a_sphere_on_a_thick_wide_layer_follows_the_continuum():
    """The thick end of the issue's range, h/a ≈ 2.4 (h = 20 mm), on a layer 2.9 h wide:
    the layer within 10 % of the FE in peak and area where Winkler is 9 % and 27 % off
    (measured −4.1 % and +4.9 %; Winkler +9.1 % and +27.0 %). The FE gets 9 quadratic
    layers through the 20 mm (``cross_check.layers``), not the default 5 (its peak then
    moves −4.8 %, more than its surface refinement says). About 4 minutes and 7 GB."""
    req = sphere_on_wide_layer(25, layers=9)
    out = run(layered(req))
    fe = out["cross_check"]
    assert fe["status"] == "converged" and fe["refinement"]["layers"] == [9, 9]
    assert any("thicker than the FE's contact radius" in w for w in fe["warnings"])  # 9 do not silence it
    h_over_a = 20.0 / np.sqrt(fe["contact_area_mm2"] / np.pi)
    assert 2.2 < h_over_a < 2.6, h_over_a
    assert abs(fe["peak_difference_percent"]) < 10.0, fe["peak_difference_percent"]
    assert abs(fe["area_difference_percent"]) < 10.0, fe["area_difference_percent"]
    winkler = run({k: v for k, v in req.items() if k != "cross_check"})["summary"]
    assert winkler["peak_pressure_mpa"] > 1.05 * fe["peak_pressure_mpa"]  # where Winkler is off, the layer is not
    assert winkler["contact_area_mm2"] > 1.2 * fe["contact_area_mm2"]
    assert out["cases"][0]["force_balance_error_n"] < 1e-6 * 500.0


def test_faces_the_head_can_never_reach_carry_nothing_on_the_layer():
    """A flat layer wider than the head: its outer faces' normals miss the sphere, so
    their gap is infinite. The layer's iteration leaves them unloaded and converges
    (it once met 0 × inf there and stopped with a LinAlgError)."""
    req = sphere_on_flat_layer(9.0)
    req.pop("cross_check")
    vertices, faces = flat_surface(31, 30.0, 25.0)  # corners 42 mm off the axis; the head's radius is 25
    req["geometry"] |= {"vertices_mm": vertices.tolist(), "faces": faces.tolist()}
    out = run(layered(req))
    assert any("face away from the head" in w for w in out["geometry"]["warnings"])
    case = out["cases"][0]
    assert case["status"] == "converged", case["message"]
    off_axis = np.hypot(*np.asarray(out["mesh"]["centroids_mm"])[:, [0, 2]].T)
    unreachable = off_axis > 25.0
    assert unreachable.sum() > 100
    assert np.all(np.asarray(case["pressure_mpa"])[unreachable] == 0.0)
    assert case["force_balance_error_n"] < 1e-6 * 500.0


def test_in_the_thin_limit_winkler_layer_and_fe_meet():
    thin = sphere_on_flat_layer(0.1)
    winkler = run({k: v for k, v in thin.items() if k != "cross_check"})["summary"]["peak_pressure_mpa"]
    out = run(layered(thin))
    layer, fe = out["summary"]["peak_pressure_mpa"], out["cross_check"]["peak_pressure_mpa"]
    assert abs(layer - fe) / fe < 0.02 and abs(winkler - fe) / fe < 0.02, (winkler, layer, fe)


@pytest.mark.parametrize("tilt_deg", [0.0, 5.0])
def test_on_a_congruent_hemisphere_the_layer_is_within_one_percent_of_winkler(tilt_deg):
    """Measured −0.51 % (0°) and −0.28 % (5°) in peak: the layer's coupling alone would be
    −1.9 % (the socket-wide cos θ pattern is softened by K(h√2/R) ≈ 1.05), the rim's free
    edge gives it back by shedding load inward, as the continuum does."""
    req = hemisphere(tilt_deg, 2.0)
    req.pop("cross_check", None)
    winkler = run(req)["summary"]
    layer = run(layered(req))["summary"]
    change = layer["peak_pressure_mpa"] / winkler["peak_pressure_mpa"] - 1
    assert abs(change) < 0.01, change


# the tilted load is a soak (20-26 s of FE); the axial one stays in the quick suite
@pytest.mark.parametrize("tilt_deg", [0.0, pytest.param(30.0, marks=pytest.mark.soak)])
def test_on_a_congruent_hemisphere_the_layer_follows_the_continuum_off_the_axis(tilt_deg):
    """Winkler − FE is −0.09 % at 0° and −5.5 % at 30° (the rim); layer − FE −0.6 % and
    +0.7 % (docs/continuum.md)."""
    fe = run(layered(hemisphere(tilt_deg, 2.0)))["cross_check"]
    assert fe["status"] == "converged"
    assert abs(fe["peak_difference_percent"]) < 2.0, fe["peak_difference_percent"]


@pytest.mark.soak  # 50 s: the FE twin of the typical hip; the layer's flat and hemisphere checks stay quick
def test_on_the_typical_hip_the_layer_follows_the_continuum():
    """Walking's peak frame: Winkler − FE −12.2 % in peak (its contact carries load to
    the free rim, which the continuum sheds inward); layer − FE −0.5 % (docs)."""
    req = json.loads((EXAMPLES / "typical_hip_radiograph.json").read_text())
    req["loads"]["frames"] = "peak"
    fe = run(layered(req) | {"cross_check": {"method": "fe"}})["cross_check"]
    assert fe["status"] == "converged"
    assert abs(fe["peak_difference_percent"]) < 3.0, fe["peak_difference_percent"]
    assert abs(fe["area_difference_percent"]) < 5.0, fe["area_difference_percent"]


def layer_problem(request: dict):
    req = parse(HipRequest, layered(request))
    articulation = analysis.articulation_for(req)
    compliance = layer_foundation.layer_compliance(articulation, req.cartilage)
    return articulation, compliance, analysis.frames_for(req).forces_n


@pytest.mark.parametrize(
    "request_",
    [sphere_on_flat_layer(2.66), hemisphere(30.0, 2.0)],
    ids=["sphere on a flat layer", "hemisphere, load 30 degrees off"],
)
def test_the_pressures_balance_the_load_pull_nowhere_and_penetrate_nothing(request_):
    articulation, compliance, forces = layer_problem({k: v for k, v in request_.items() if k != "cross_check"})
    force = forces[0]
    start = np.full(len(articulation.areas_mm2), 0.1)  # a poor start: the method must find the set
    contact = solve_layer_contact(compliance, articulation.normals, articulation.gaps_mm, force, start, 1e-8, 500)
    assert contact.status == "converged", contact.message
    p = contact.pressure_mpa
    resultant = -(articulation.areas_mm2 * p) @ articulation.normals
    np.testing.assert_allclose(resultant, force, atol=1e-9 * np.linalg.norm(force))
    assert p.min() >= 0.0
    compression = float(contact.deflection_mm[p > 0].max())
    assert contact.gap_mm.min() >= -1e-6 * compression  # no penetration
    assert np.abs(contact.gap_mm[p > 0]).max() <= 1e-6 * compression  # closed where it presses
    np.testing.assert_array_equal(contact.deflection_mm, compliance(p))  # made from p, bit for bit


def test_every_frames_deflection_is_made_from_its_own_pressures_bit_for_bit():
    """A converged contact's deflection is G p of the pressures it returns, not the
    steps' running update of it: whether the last step made G p afresh (then it is
    kept) or updated it (then it is made again). Twelve frames of the typical cycle,
    each started from the one before, end both ways."""
    articulation, compliance, forces = layer_problem(json.loads((EXAMPLES / "typical_hip_radiograph.json").read_text()))
    start = np.zeros(len(articulation.areas_mm2))
    for force in forces[::8]:
        contact = solve_layer_contact(compliance, articulation.normals, articulation.gaps_mm, force, start, 1e-4, 500)
        assert contact.status == "converged", contact.message
        np.testing.assert_array_equal(contact.deflection_mm, compliance(contact.pressure_mpa))
        start = contact.pressure_mpa


def test_from_no_start_the_layer_finds_the_same_contact():
    """Without a first guess (all pressures zero: the Winkler springs found none) the
    iteration starts from the pressures that carry the load along their normals, and
    ends where it ends from the Winkler springs' answer."""
    articulation, compliance, forces = layer_problem(hemisphere(30.0, 2.0) | {"cross_check": None})
    n = len(articulation.areas_mm2)
    args = (compliance, articulation.normals, articulation.gaps_mm, forces[0])
    cold = solve_layer_contact(*args, np.zeros(n), 1e-8, 500)
    warm = solve_layer_contact(*args, np.full(n, 0.5), 1e-8, 500)
    assert cold.status == warm.status == "converged", (cold.message, warm.message)
    np.testing.assert_allclose(cold.pressure_mpa, warm.pressure_mpa, atol=1e-6 * warm.pressure_mpa.max())
    resultant = -(articulation.areas_mm2 * cold.pressure_mpa) @ articulation.normals
    np.testing.assert_allclose(resultant, forces[0], atol=1e-9 * np.linalg.norm(forces[0]))


def test_a_load_the_socket_cannot_carry_is_unstable_on_the_layer_and_the_cycle_goes_on():
    """A 60° cap loaded along its rim plane: no position of the head lets its springs,
    or its layer, carry the load. That frame is ``unstable`` with the springs' reason
    (it once stopped the whole run with a LinAlgError), and the frame after it is
    solved afresh, as if it stood alone."""
    along_axis, sideways = [0.0, 2000.0, 0.0], [2000.0, 0.0, 0.0]
    cap = {
        "analysis": "hip_contact",
        "geometry": {"kind": "spherical_cap", "radius_mm": 25.0, "half_angle_deg": 60.0},
        "mesh": {"element_area_mm2": 2.0},
    }
    cases = [{"label": label, "force_n": f} for label, f in [("a", along_axis), ("b", sideways), ("c", along_axis)]]
    out = run(layered(cap | {"loads": {"cases": cases}}))
    winkler = run(cap | {"loads": {"cases": cases[1:2]}})["cases"][0]
    statuses = [case["status"] for case in out["cases"]]
    assert statuses == ["converged", "unstable", "converged"], statuses
    assert out["cases"][1]["message"] == winkler["message"] and "cannot carry the load" in winkler["message"]
    assert out["cases"][1]["pressure_mpa"] is None and out["cases"][1]["peak_pressure_mpa"] is None
    alone = run(layered(cap | {"loads": {"cases": cases[2:]}}))["cases"][0]
    np.testing.assert_allclose(out["cases"][2]["pressure_mpa"], alone["pressure_mpa"], rtol=0, atol=1e-12)
    assert out["summary"]["cases_converged"] == 2


def test_a_study_on_the_layer_goes_on_past_a_variant_without_an_equilibrium():
    """A 40° cap cannot carry a load 45° off its axis, a 100° one can: the study reports
    the first as a row with its reason and picks the second (it once stopped the whole
    study with a LinAlgError)."""
    base = {
        "analysis": "hip_contact",
        "geometry": {"kind": "spherical_cap", "radius_mm": 25.0, "half_angle_deg": 60.0},
        "cartilage": {"model": "linear", "foundation": "layer"},
        "mesh": {"element_area_mm2": 2.0},
        "loads": {"cases": [{"label": "a", "force_n": [1000.0, 1000.0, 0.0]}]},
    }
    study = run(
        {
            "analysis": "hip_study",
            "base": base,
            "vary": [{"path": "geometry.half_angle_deg", "values": [40, 100]}],
            "objective": {"minimise": "peak_pressure_mpa"},
        }
    )
    shallow, deep = study["variants"]
    assert shallow["status"] == "not_converged" and not shallow["feasible"]
    assert "'a': unstable: the springs cannot carry the load" in shallow["message"]
    assert deep["status"] == "converged" and study["best"]["values"] == [100.0]
    alone = run(base | {"geometry": base["geometry"] | {"half_angle_deg": 100.0}})["summary"]
    assert deep["summary"]["peak_pressure_mpa"] == alone["peak_pressure_mpa"]


def test_the_typical_hip_cycle_on_the_layer():
    req = json.loads((EXAMPLES / "typical_hip_radiograph.json").read_text())
    winkler = run(req)
    out = run(layered(req))
    assert out["summary"]["cases_converged"] == 101
    # the rim sheds load inward: the cycle's peak rises, by 13.3 % measured (the FE: +13.9 %)
    assert 1.05 < out["summary"]["peak_pressure_mpa"] / winkler["summary"]["peak_pressure_mpa"] < 1.25
    for case in out["cases"]:
        assert min(case["pressure_mpa"]) >= 0.0
        # |F + Σ A p n|, from the reported pressures: the load carried
        assert case["force_balance_error_n"] <= 1e-8 * np.linalg.norm(case["force_n"]), case["label"]


@pytest.mark.parametrize(
    "cartilage, words",
    [
        ({"model": "nonlinear", "foundation": "layer"}, "needs model 'linear'"),
        ({"model": "linear", "foundation": "springs"}, "'winkler' or 'layer'"),
        ({"model": "linear", "foundation": "layer", "poisson_ratio": 0.498}, "0 to 0.495"),
    ],
)
def test_a_foundation_that_cannot_be_is_refused_with_its_field(cartilage, words):
    req = json.loads((EXAMPLES / "typical_hip_radiograph.json").read_text())
    with pytest.raises(InputError) as caught:
        run({**req, "cartilage": cartilage})
    field = "cartilage.poisson_ratio" if "poisson_ratio" in cartilage else "cartilage.foundation"
    assert caught.value.problems[0].field == field
    assert words in caught.value.problems[0].message


def test_an_rbsm_interface_refuses_the_layer_foundation():
    req = json.loads((EXAMPLES / "stem_interface_2d.json").read_text())
    req["interfaces"][0]["normal"] = {"cartilage": {"model": "linear", "foundation": "layer"}}
    with pytest.raises(InputError) as caught:
        run(req)
    assert caught.value.problems[0].field == "interfaces[0].normal.cartilage.foundation"
    assert "hip_contact" in caught.value.problems[0].message


def test_a_turned_socket_reuses_the_compliance_and_a_bent_one_does_not(monkeypatch):
    """``layer._kept_compliance``: a corrected socket (the same faces and areas, turned)
    gets the compliance already made; one whose vertices moved otherwise gets a new one."""
    import dataclasses

    from dea_engine.hip.correction import corrected
    from dea_engine.schemas import Correction

    req = parse(HipRequest, layered(json.loads((EXAMPLES / "typical_hip_radiograph.json").read_text())))
    articulation = analysis.articulation_for(req)
    made = []
    monkeypatch.setattr(layer_foundation, "layer_compliance", lambda s, c: made.append(s) or object())
    layer_foundation._last.clear()
    first = layer_foundation._kept_compliance(articulation, req.cartilage)
    turned = corrected(articulation, Correction(lateral_deg=20.0))
    assert layer_foundation._kept_compliance(turned, req.cartilage) is first and len(made) == 1
    bent = dataclasses.replace(turned, vertices_mm=turned.vertices_mm * np.array([1.0, 1.0, 1.01]))
    assert layer_foundation._kept_compliance(bent, req.cartilage) is not first and len(made) == 2
    layer_foundation._last.clear()
