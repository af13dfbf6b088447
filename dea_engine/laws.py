"""Constitutive laws of one normal spring: stress, tangent and energy density of strain.

A spring of thickness ``h`` (mm) over an area ``ΔS`` (mm²) with signed strain
``ε = Δl / h`` (negative in compression) stores energy ``ΔS · h · w(ε)`` and carries the
force ``σ(ε) · ΔS`` (N). The seed paper's eq. 19 writes the energy as ``ΔS · w(ε)``,
dropping ``h``; with it restored the linear law is recovered exactly by setting
``H_A0 = E'`` (both are the confined-compression modulus), which the tests check.

Every law here has the same small-strain modulus, ``modulus_mpa`` (``E'`` for the
linear and log laws, ``H_A0`` for the Volokh/Ateshian laws), so that they can be swapped
without re-tuning a model. Stresses are in MPa, tension positive.

Laws
----
``linear``  σ = E' ε                                   (seed eq. 10, 12)
``exact``   σ = H_A0 (λ² − 1) / (2 λ^(2β+1)) exp(β(λ² − 1)),  λ = 1 + ε   (seed eq. 15)
``cubic``   σ = α1 ε + α2 ε² + α3 ε³,  α1 = H_A0, α2 = −H_A0/2, α3 = H_A0 (1+4β)/2
                                                         (seed eq. 16–18)
``log``     σ = E' ln(1 + ε), i.e. the pressure p = −E' ln(1 − e) of Bei & Fregly (2004)
            for the compressive strain e = −ε, as used in OpenSim-JAM.

The ``exact`` and ``log`` laws are defined for ε > −1 (a layer cannot be compressed
through its thickness); outside it their stress is −inf and their energy +inf, which the
solver's line search treats as a step too far.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Literal

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .schemas import LinearCartilage

LawName = Literal["linear", "exact", "cubic", "log"]
FloatArray = NDArray[np.float64]
#: ``f(strain, modulus_mpa, beta)``: stress, tangent or energy density, MPa.
LawFunction = Callable[[FloatArray, float, float], FloatArray]


@dataclass(frozen=True)
class Law:
    """One law as three functions of ``(ε, modulus, β)``.

    barrier : True where the law is defined for ε > −1 only (λ = 1 + ε > 0); outside
        it the functions give −inf (stress), +inf (tangent, energy), evaluated at λ = 1
        so that nothing overflows on the way.
    linear : True where the tangent is constant (the solver's fast path, its reuse of
        one tangent per contact set).
    """

    name: LawName
    stress: LawFunction
    tangent: LawFunction
    energy_density: LawFunction
    barrier: bool = False
    linear: bool = False


def _cubic_coefficients(h: float, b: float) -> tuple[float, float, float]:
    """``(α1, α2, α3)`` of seed eq. 18, MPa."""
    return h, -h / 2.0, h * (1.0 + 4.0 * b) / 2.0


def _cubic_stress(e, h, b):
    a1, a2, a3 = _cubic_coefficients(h, b)
    return e * (a1 + e * (a2 + e * a3))


def _cubic_tangent(e, h, b):  # α1 + 2α2ε + 3α3ε², seed eq. 26/28
    a1, a2, a3 = _cubic_coefficients(h, b)
    return a1 + e * (2.0 * a2 + e * 3.0 * a3)


def _cubic_energy(e, h, b):  # seed eq. 17
    a1, a2, a3 = _cubic_coefficients(h, b)
    return e**2 * (a1 / 2.0 + e * (a2 / 3.0 + e * a3 / 4.0))


def _exact_stress(lam, h, b):  # seed eq. 15
    return 0.5 * h * (lam**2 - 1.0) * lam ** (-2.0 * b - 1.0) * np.exp(b * (lam**2 - 1.0))


def _exact_tangent(lam, h, b):
    l2m1 = lam**2 - 1.0
    return (
        0.5
        * h
        * np.exp(b * l2m1)
        * lam ** (-2.0 * b - 1.0)
        * (2.0 * lam + l2m1 * (2.0 * b * lam - (2.0 * b + 1.0) / lam))
    )


def _exact_energy(lam, h, b):
    if b > 0.0:  # σ = H/(4β) d/dλ [λ^(−2β) exp(β(λ²−1))], so w has this closed form
        return h / (4.0 * b) * (lam ** (-2.0 * b) * np.exp(b * (lam**2 - 1.0)) - 1.0)
    return 0.5 * h * (0.5 * lam**2 - np.log(lam) - 0.5)


def _of_stretch(f: Callable[[FloatArray, float, float], FloatArray], outside: float) -> LawFunction:
    """A function of the stretch λ = 1 + ε as a function of ε, ``outside`` where λ <= 0."""

    def of_strain(e: FloatArray, h: float, b: float) -> FloatArray:
        lam = 1.0 + e
        inside = lam > 0.0
        return np.where(inside, f(np.where(inside, lam, 1.0), h, b), outside)

    return of_strain


#: Every law, by its contract name: the one place a name becomes behaviour.
LAWS: dict[str, Law] = {
    law.name: law
    for law in (
        Law(
            "linear",
            lambda e, h, b: h * e,
            lambda e, h, b: np.full_like(e, h),
            lambda e, h, b: 0.5 * h * e**2,
            linear=True,
        ),
        Law(
            "exact",
            _of_stretch(_exact_stress, -np.inf),
            _of_stretch(_exact_tangent, np.inf),
            _of_stretch(_exact_energy, np.inf),
            barrier=True,
        ),
        Law("cubic", _cubic_stress, _cubic_tangent, _cubic_energy),
        Law(
            "log",
            _of_stretch(lambda lam, h, b: h * np.log(lam), -np.inf),
            _of_stretch(lambda lam, h, b: h / lam, np.inf),
            _of_stretch(lambda lam, h, b: h * (lam * np.log(lam) - (lam - 1.0)), np.inf),
            barrier=True,
        ),
    )
}
LAW_NAMES: tuple[LawName, ...] = tuple(LAWS)  # type: ignore[assignment]


@dataclass(frozen=True)
class CartilageLaw:
    """A spring law ``σ(ε)`` with its constants.

    Parameters
    ----------
    name : one of ``LAW_NAMES``
    modulus_mpa : float, MPa. Small-strain modulus: ``E'`` (linear, log) or ``H_A0``
        (exact, cubic).
    beta : float, dimensionless. The exponential stiffening ``β`` of eq. 15–18 (ignored
        by the linear and log laws).
    """

    name: LawName = "linear"
    modulus_mpa: float = 1.0
    beta: float = 0.0

    def __post_init__(self) -> None:
        if self.name not in LAWS:
            raise ValueError(f"unknown law {self.name!r}; expected one of {LAW_NAMES}")
        if not (np.isfinite(self.modulus_mpa) and self.modulus_mpa > 0):
            raise ValueError("modulus_mpa must be finite and > 0")
        if not (np.isfinite(self.beta) and self.beta >= 0):
            raise ValueError("beta must be finite and >= 0")

    @property
    def law(self) -> Law:
        return LAWS[self.name]

    @property
    def has_barrier(self) -> bool:
        """True where the law is only defined for ε > −1."""
        return self.law.barrier

    @property
    def is_linear(self) -> bool:
        """True where the tangent is the constant ``modulus_mpa``."""
        return self.law.linear

    def cubic_coefficients(self) -> tuple[float, float, float]:
        """``(α1, α2, α3)`` of seed eq. 18, MPa."""
        return _cubic_coefficients(self.modulus_mpa, self.beta)

    def stress(self, strain: ArrayLike) -> FloatArray:
        """σ(ε), MPa, tension positive. ``strain``: (n,) float, dimensionless."""
        return self.law.stress(np.asarray(strain, dtype=np.float64), self.modulus_mpa, self.beta)

    def tangent(self, strain: ArrayLike) -> FloatArray:
        """dσ/dε, MPa."""
        return self.law.tangent(np.asarray(strain, dtype=np.float64), self.modulus_mpa, self.beta)

    def energy_density(self, strain: ArrayLike) -> FloatArray:
        """w(ε) = ∫₀^ε σ dε, MPa (= mJ/mm³)."""
        return self.law.energy_density(np.asarray(strain, dtype=np.float64), self.modulus_mpa, self.beta)


def elastic_layer_moduli(youngs_mpa: float, poisson: float) -> tuple[float, float]:
    """``(E', G)`` of a layer, seed eq. 10: E' = (1−ν)E/((1+ν)(1−2ν)), G = E/(2(1+ν)); MPa."""
    e_prime = (1.0 - poisson) * youngs_mpa / ((1.0 + poisson) * (1.0 - 2.0 * poisson))
    return e_prime, youngs_mpa / (2.0 * (1.0 + poisson))


def cartilage_law(spec: object) -> tuple[CartilageLaw, float]:
    """Law and thickness (mm) of a contract ``cartilage`` object."""
    if isinstance(spec, LinearCartilage):
        e_prime, _ = elastic_layer_moduli(spec.youngs_modulus_mpa, spec.poisson_ratio)
        return CartilageLaw("linear", e_prime), spec.thickness_mm
    return CartilageLaw(spec.law, spec.aggregate_modulus_mpa, spec.beta), spec.thickness_mm  # type: ignore[attr-defined]
