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

from dataclasses import dataclass
from typing import Literal

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .schemas import LinearCartilage

LawName = Literal["linear", "exact", "cubic", "log"]
LAW_NAMES: tuple[LawName, ...] = ("linear", "exact", "cubic", "log")

FloatArray = NDArray[np.float64]


@dataclass(frozen=True)
class CartilageLaw:
    """A spring law ``σ(ε)``.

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
        if self.name not in LAW_NAMES:
            raise ValueError(f"unknown law {self.name!r}; expected one of {LAW_NAMES}")
        if not (np.isfinite(self.modulus_mpa) and self.modulus_mpa > 0):
            raise ValueError("modulus_mpa must be finite and > 0")
        if not (np.isfinite(self.beta) and self.beta >= 0):
            raise ValueError("beta must be finite and >= 0")

    @property
    def has_barrier(self) -> bool:
        """True where the law is only defined for ε > −1."""
        return self.name in ("exact", "log")

    def cubic_coefficients(self) -> tuple[float, float, float]:
        """``(α1, α2, α3)`` of seed eq. 18, MPa."""
        h = self.modulus_mpa
        return h, -h / 2.0, h * (1.0 + 4.0 * self.beta) / 2.0

    def stress(self, strain: ArrayLike) -> FloatArray:
        """σ(ε), MPa, tension positive. ``strain``: (n,) float, dimensionless."""
        eps = np.asarray(strain, dtype=np.float64)
        e_mod = self.modulus_mpa
        if self.name == "linear":
            return e_mod * eps
        if self.name == "cubic":
            a1, a2, a3 = self.cubic_coefficients()
            return eps * (a1 + eps * (a2 + eps * a3))
        lam = 1.0 + eps
        inside = lam > 0.0
        lam_safe = np.where(inside, lam, 1.0)
        if self.name == "log":
            out = e_mod * np.log(lam_safe)
        else:  # exact, eq. 15
            b = self.beta
            out = 0.5 * e_mod * (lam_safe**2 - 1.0) * lam_safe ** (-2.0 * b - 1.0) * np.exp(b * (lam_safe**2 - 1.0))
        return np.where(inside, out, -np.inf)

    def tangent(self, strain: ArrayLike) -> FloatArray:
        """dσ/dε, MPa (the ``α1 + 2α2ε + 3α3ε²`` of seed eq. 26/28 for the cubic law)."""
        eps = np.asarray(strain, dtype=np.float64)
        e_mod = self.modulus_mpa
        if self.name == "linear":
            return np.full_like(eps, e_mod)
        if self.name == "cubic":
            a1, a2, a3 = self.cubic_coefficients()
            return a1 + eps * (2.0 * a2 + eps * 3.0 * a3)
        lam = 1.0 + eps
        inside = lam > 0.0
        lam_safe = np.where(inside, lam, 1.0)
        if self.name == "log":
            out = e_mod / lam_safe
        else:
            b = self.beta
            l2m1 = lam_safe**2 - 1.0
            out = (
                0.5
                * e_mod
                * np.exp(b * l2m1)
                * lam_safe ** (-2.0 * b - 1.0)
                * (2.0 * lam_safe + l2m1 * (2.0 * b * lam_safe - (2.0 * b + 1.0) / lam_safe))
            )
        return np.where(inside, out, np.inf)

    def energy_density(self, strain: ArrayLike) -> FloatArray:
        """w(ε) = ∫₀^ε σ dε, MPa (= mJ/mm³); seed eq. 17 for the cubic law."""
        eps = np.asarray(strain, dtype=np.float64)
        e_mod = self.modulus_mpa
        if self.name == "linear":
            return 0.5 * e_mod * eps**2
        if self.name == "cubic":
            a1, a2, a3 = self.cubic_coefficients()
            return eps**2 * (a1 / 2.0 + eps * (a2 / 3.0 + eps * a3 / 4.0))
        lam = 1.0 + eps
        inside = lam > 0.0
        lam_safe = np.where(inside, lam, 1.0)
        if self.name == "log":
            out = e_mod * (lam_safe * np.log(lam_safe) - eps)
        elif self.beta > 0.0:
            # σ = H/(4β) d/dλ [λ^(−2β) exp(β(λ²−1))], so w has this closed form.
            b = self.beta
            out = e_mod / (4.0 * b) * (lam_safe ** (-2.0 * b) * np.exp(b * (lam_safe**2 - 1.0)) - 1.0)
        else:
            out = 0.5 * e_mod * (0.5 * lam_safe**2 - np.log(lam_safe) - 0.5)
        return np.where(inside, out, np.inf)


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
