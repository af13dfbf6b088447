"""The rbsm solver against closed forms, with rates under refinement where they apply."""

import numpy as np
import pytest

from dea_engine import run
from dea_engine.laws import CartilageLaw
from tests.helpers import footing_2d, plate_3d

F, L, B = 1000.0, 100.0, 10.0  # N, footing length and width (mm)


def _case(request):
    case = run(request)["cases"][0]
    assert case["status"] == "converged", case["message"]
    return case


def _stresses(case):
    return np.array(case["springs"][0]["normal_stress_mpa"])


def _x(request):
    return np.array(request["interfaces"][0]["points_mm"])[:, 0]


@pytest.mark.parametrize("e", [0.0, 5.0, L / 6 - 1.0])
def test_footing_within_the_kern_is_a_trapezoid(e):
    """σ = F/A (1 + 12 e x / L²) over the whole base, so σ = F/A (1 ± 6e/L) at its ends.
    Discrete springs carry the same linear law, with the second moment of the spring
    rows in place of L³/12, an O(pitch²) error: the rate and final error are checked."""
    errors = []
    for n in (25, 50, 100, 200):
        request = footing_2d(n, eccentricity=e, force=F)
        sigma = _stresses(_case(request))
        exact = F / (L * B) * (1 + 12 * e * _x(request) / L**2)
        errors.append(np.max(np.abs(sigma - exact)) / (F / (L * B)))
    errors = np.array(errors)
    if e == 0.0:
        assert errors.max() < 1e-9  # centric: uniform, exactly
        return
    rates = np.log2(errors[:-1] / errors[1:])
    assert np.all(rates > 1.9), rates
    assert errors[-1] < 5e-5
    # The springs sit at segment midpoints: the end values come from the fitted line.
    request = footing_2d(400, eccentricity=e)
    slope, intercept = np.polyfit(_x(request), _stresses(_case(request)), 1)
    ends = np.array([F / (L * B) * (1 - 6 * e / L), F / (L * B) * (1 + 6 * e / L)])
    np.testing.assert_allclose(intercept + slope * np.array([-L / 2, L / 2]), ends, atol=1e-4 * F / (L * B))


@pytest.mark.parametrize("e", [25.0, 35.0])
def test_footing_beyond_the_kern_lifts_off(e):
    """Contact length 3(L/2 − e) and σmax = 2F / (3 B (L/2 − e)) (triangle)."""
    contact_error, peak_error = [], []
    for n in (50, 100, 200, 400):
        request = footing_2d(n, eccentricity=e)
        case = _case(request)
        sigma = _stresses(case)
        closed = np.array(case["springs"][0]["state"]) == "closed"
        assert np.all(sigma[~closed] == 0) and np.all(sigma[closed] > 0)
        contact_error.append(abs(closed.sum() * L / n - 3 * (L / 2 - e)) / (3 * (L / 2 - e)))
        peak_error.append(abs(sigma.max() - 2 * F / (3 * B * (L / 2 - e))) / (2 * F / (3 * B * (L / 2 - e))))
        assert case["force_balance_error_n"] < 1e-9 * F
    assert contact_error[-1] < 0.01 and peak_error[-1] < 0.01, (contact_error, peak_error)
    assert peak_error[-1] < peak_error[0] / 4


def test_plate_in_3d_trapezoid_biaxial():
    """σ = F/A (1 + 12 e_x x / a² + 12 e_y y / b²) within the kern."""
    a, b, ex, ey, force = 100.0, 60.0, 6.0, 4.0, 5000.0
    errors = []
    for nx, ny in ((20, 12), (40, 24), (80, 48)):
        request = plate_3d(nx, ny, size=(a, b), force=force, eccentricity=(ex, ey))
        case = _case(request)
        points = np.array(request["interfaces"][0]["points_mm"])
        exact = force / (a * b) * (1 + 12 * ex * points[:, 0] / a**2 + 12 * ey * points[:, 1] / b**2)
        errors.append(np.max(np.abs(_stresses(case) - exact)) / (force / (a * b)))
        assert case["force_balance_error_n"] < 1e-8 * force
        assert case["moment_balance_error_nmm"] < 1e-8 * force * a
    assert np.all(np.log2(np.array(errors[:-1]) / np.array(errors[1:])) > 1.9)
    assert errors[-1] < 3e-4  # measured 2.26e-4 at 80 x 48


def test_plate_in_3d_lifts_off_along_x():
    a, b, ex, force = 100.0, 60.0, 30.0, 5000.0
    request = plate_3d(200, 6, size=(a, b), force=force, eccentricity=(ex, 0.0))
    case = _case(request)
    sigma = _stresses(case)
    peak = 2 * force / (3 * b * (a / 2 - ex))
    assert sigma.max() == pytest.approx(peak, rel=0.01)
    closed = np.array(case["springs"][0]["state"]) == "closed"
    assert closed.sum() / 6 * a / 200 == pytest.approx(3 * (a / 2 - ex), rel=0.01)


def test_pure_shear():
    """A horizontal force on the interface plane over bonded springs: τ = F/A everywhere,
    slip = τ / k_s, no rotation and no normal stress."""
    k_s, shear_force = 50.0, 300.0
    request = footing_2d(40, force=0.0, horizontal=shear_force, behaviour="bilateral", shear=k_s)
    case = _case(request)
    tau = np.array(case["springs"][0]["shear_stress_mpa"])
    slip = np.array(case["springs"][0]["slip_mm"])
    # The tangent (−n_y, n_x) of the normal (0, 1) points to −x: a force along +x reads negative.
    np.testing.assert_allclose(tau, -shear_force / (L * B), rtol=1e-10)
    np.testing.assert_allclose(slip, -shear_force / (L * B) / k_s, rtol=1e-10)
    np.testing.assert_allclose(_stresses(case), 0.0, atol=1e-12)
    assert abs(case["bodies"]["block"]["rotation_rad"]) < 1e-14


def test_body_hanging_on_tension_only_springs():
    """A body below a fixed ceiling: tension-only springs (normals ceiling -> body, down)
    each stretch by F / (k A) and carry σ = −F/A (tension, compression positive)."""
    request = footing_2d(20, behaviour="tension_only", force=F)
    face = request["interfaces"][0]
    face["normals"] = [[0.0, -1.0]] * 20
    case = _case(request)
    np.testing.assert_allclose(_stresses(case), -F / (L * B), rtol=1e-10)
    assert case["bodies"]["block"]["displacement_mm"][1] == pytest.approx(-F / (L * B) / 1000.0, rel=1e-10)
    pushed = footing_2d(20, behaviour="tension_only", force=-F)
    pushed["interfaces"][0]["normals"] = [[0.0, -1.0]] * 20
    assert run(pushed)["cases"][0]["status"] == "unstable"  # slack ligaments cannot push


def test_slack_and_gaps_engage_once_closed():
    """Uniform gap g: the block travels g before the springs engage, then F/(kA) more."""
    g = 0.05
    case = _case(footing_2d(20, force=F, gaps=[g] * 20))
    assert case["bodies"]["block"]["displacement_mm"][1] == pytest.approx(-(g + F / (L * B * 1000.0)), rel=1e-9)
    # Gaps that differ: only the springs whose gap closed carry load, the others stay open.
    gaps = [0.0] * 10 + [1.0] * 10
    case = _case(footing_2d(20, force=F, gaps=gaps, eccentricity=-25.0))
    sigma = _stresses(case)
    assert np.all(sigma[10:] == 0) and np.all(sigma[:10] > 0)
    assert case["force_balance_error_n"] < 1e-9 * F


@pytest.mark.parametrize("law", ["exact", "cubic", "log"])
def test_uniform_compression_with_a_nonlinear_law(law):
    """Centric load on a layer of thickness h: every spring at σ(ε) = −F/A, u = ε h."""
    h, modulus, force = 2.0, 0.6, 300.0
    request = footing_2d(10, force=force)
    request["interfaces"][0]["normal"] = {
        "behaviour": "compression_only",
        "cartilage": {
            "model": "nonlinear",
            "aggregate_modulus_mpa": modulus,
            "beta": 0.3,
            "law": law,
            "thickness_mm": h,
        },
    }
    request["solver"]["tolerance"] = 1e-10  # the default 1e-6 leaves stresses good to ~1e-7
    case = _case(request)
    strain = case["bodies"]["block"]["displacement_mm"][1] / h
    assert CartilageLaw(law, modulus, 0.3).stress(np.array([strain]))[0] == pytest.approx(-force / (L * B), rel=1e-9)
    np.testing.assert_allclose(_stresses(case), force / (L * B), rtol=1e-9)
    assert -0.9 < strain < -0.3  # well into the non-linear range


def test_linear_elastic_constants_give_e_prime_over_h():
    """k_d = E'/h with E' = (1−ν)E/((1+ν)(1−2ν)), eq. 10 and 13."""
    e_mod, nu, h = 11.85, 0.45, 2.66
    request = footing_2d(10, force=F)
    request["interfaces"][0]["normal"] = {
        "behaviour": "compression_only",
        "youngs_modulus_mpa": e_mod,
        "poisson_ratio": nu,
        "thickness_mm": h,
    }
    case = _case(request)
    k = (1 - nu) * e_mod / ((1 + nu) * (1 - 2 * nu)) / h
    assert case["bodies"]["block"]["displacement_mm"][1] == pytest.approx(-F / (L * B) / k, rel=1e-10)


def test_load_pulling_bodies_apart_is_unstable():
    case = run(footing_2d(10, force=-F))["cases"][0]
    assert case["status"] == "unstable"
    assert "cannot carry the load" in case["message"] and "block u_y" in case["message"]
    assert case["bodies"] is None and case["force_balance_error_n"] is None


def test_mechanism_is_unstable():
    """No shear springs: a horizontal load finds nothing to resist it."""
    case = run(footing_2d(10, force=F, horizontal=10.0))["cases"][0]
    assert case["status"] == "unstable" and "block u_x" in case["message"]


def test_iteration_cap_is_reported():
    case = run(footing_2d(100, eccentricity=35.0, max_iterations=1))["cases"][0]
    assert case["status"] == "not_converged"
    assert "within 1 iterations" in case["message"]
    assert case["iterations"] == 1 and case["bodies"] is None


def test_unresisted_rotation_of_a_sphere_is_not_singular():
    """A sphere in a congruent socket: radial springs cannot resist spin about the centre.
    The solution keeps those rotations at zero and balances the load."""
    rng = np.random.default_rng(1)
    directions = rng.normal(size=(2000, 3))
    directions[:, 1] = np.abs(directions[:, 1])  # the upper hemisphere: the socket
    directions /= np.linalg.norm(directions, axis=1, keepdims=True)
    radius = 25.0
    request = {
        "analysis": "rbsm",
        "dimension": 3,
        "bodies": [{"name": "socket", "fixed": True}, {"name": "head", "centroid_mm": [0, 0, 0]}],
        "interfaces": [
            {
                "bodies": ["socket", "head"],
                "points_mm": (radius * directions).tolist(),
                "normals": (-directions).tolist(),  # from socket into the head
                "areas_mm2": [2 * np.pi * radius**2 / 2000] * 2000,
                "normal": {"behaviour": "compression_only", "stiffness_mpa_per_mm": 5.0},
            }
        ],
        "loads": {
            "cases": [
                {"label": "axial", "body": "head", "force_n": [0, 2000, 0]},
                {"label": "oblique", "body": "head", "force_n": [300, 1500, -400]},
            ]
        },
    }
    for case in run(request)["cases"]:
        assert case["status"] == "converged", case["message"]
        assert np.allclose(case["bodies"]["head"]["rotation_rad"], 0.0, atol=1e-12)
        assert case["force_balance_error_n"] < 1e-8 * 2000
