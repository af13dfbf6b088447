"""Cartilage laws (seed eq. 10, 15–18, Bei–Fregly): limits, series, derivatives."""

import numpy as np
import pytest

from dea_engine.laws import LAW_NAMES, CartilageLaw
from tests.helpers import is_second_order, taylor_errors

LAWS = [CartilageLaw(name, 0.6, beta) for name in LAW_NAMES for beta in (0.05, 0.6)]
STRAINS = np.linspace(-0.5, 0.3, 17)


@pytest.mark.parametrize("law", LAWS, ids=lambda law: f"{law.name}-b{law.beta}")
def test_tangent_is_the_derivative_of_stress(law):
    errors = taylor_errors(law.stress, lambda d: law.tangent(STRAINS) * d, STRAINS, np.ones_like(STRAINS))
    assert is_second_order(errors), errors


@pytest.mark.parametrize("law", LAWS, ids=lambda law: f"{law.name}-b{law.beta}")
def test_stress_is_the_derivative_of_energy(law):
    errors = taylor_errors(law.energy_density, lambda d: law.stress(STRAINS) * d, STRAINS, np.ones_like(STRAINS))
    assert is_second_order(errors), errors


@pytest.mark.parametrize("law", [law for law in LAWS if law.name != "linear"], ids=lambda law: law.name)
def test_wrong_sign_tangent_fails_the_taylor_check(law):
    """The twin: the tangent with the sign of its ε-dependent part flipped (a typical
    slip, e.g. +2α2ε written −2α2ε) must be caught by the same check."""

    def wrong(d):
        t = law.tangent(STRAINS)
        return (2 * law.modulus_mpa - t) * d

    errors = taylor_errors(law.stress, wrong, STRAINS, np.ones_like(STRAINS))
    assert not is_second_order(errors)


def test_all_laws_share_the_small_strain_modulus():
    """H_A0 = E' recovers the linear law (eq. 19 with the thickness restored)."""
    for name in LAW_NAMES:
        law = CartilageLaw(name, 3.7, 0.3)
        assert law.tangent(np.array([0.0]))[0] == pytest.approx(3.7, rel=1e-12)
        for eps in (1e-3, 1e-4):
            assert law.stress(np.array([-eps]))[0] == pytest.approx(-3.7 * eps, rel=2 * eps)
        assert law.energy_density(np.array([0.0]))[0] == pytest.approx(0.0, abs=1e-15)


@pytest.mark.parametrize(("beta", "largest_gap"), [(0.05, 0.026), (0.3, 0.05), (0.6, 0.083)])
def test_cubic_series_matches_exact_law(beta, largest_gap):
    """Eq. 16 is the series of eq. 15 about ε = 0: the difference falls as ε⁴ and stays
    small on −0.4 <= ε <= 0.4 ("almost coincide", seed sec. 2.1)."""
    exact, cubic = CartilageLaw("exact", 1.0, beta), CartilageLaw("cubic", 1.0, beta)
    small = np.array([1e-2, 5e-3, 2.5e-3])
    diff = np.abs(exact.stress(-small) - cubic.stress(-small))
    orders = np.log(diff[:-1] / diff[1:]) / np.log(2.0)
    assert np.all(orders > 3.7), orders
    eps = np.linspace(-0.4, 0.4, 81)
    gap = np.max(np.abs(exact.stress(eps) - cubic.stress(eps)))
    # Measured (H_A0 = 1): 0.0252 at beta=0.05 and 0.0818 at beta=0.6, at eps = -0.4,
    # i.e. 4.6 % and 12 % of the stress there: "almost coincide" holds best for small beta.
    assert gap < largest_gap


def test_cubic_coefficients_are_eq_18():
    law = CartilageLaw("cubic", 2.0, 0.25)
    assert law.cubic_coefficients() == (2.0, -1.0, 2.0)


def test_barrier_laws_refuse_strain_through_the_layer():
    for name in ("exact", "log"):
        law = CartilageLaw(name, 1.0, 0.3)
        assert law.stress(np.array([-1.0]))[0] == -np.inf
        assert law.energy_density(np.array([-1.2]))[0] == np.inf
        assert law.stress(np.array([-0.99]))[0] < -2.0  # stiffens without bound


def test_log_law_is_bei_fregly():
    law = CartilageLaw("log", 5.0)
    e = np.array([0.1, 0.3])  # compressive strain
    np.testing.assert_allclose(-law.stress(-e), -5.0 * np.log(1 - e), rtol=1e-14)


def test_exact_law_with_beta_zero_has_a_consistent_energy():
    law = CartilageLaw("exact", 1.0, 0.0)
    errors = taylor_errors(law.energy_density, lambda d: law.stress(STRAINS) * d, STRAINS, np.ones_like(STRAINS))
    assert is_second_order(errors)


@pytest.mark.parametrize("bad", [dict(modulus_mpa=0.0), dict(modulus_mpa=float("nan")), dict(beta=-0.1)])
def test_law_parameters_are_checked(bad):
    with pytest.raises(ValueError):
        CartilageLaw("exact", **({"modulus_mpa": 1.0} | bad))
