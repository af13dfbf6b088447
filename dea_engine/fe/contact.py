"""Frictionless unilateral contact of the layer with the rigid head: augmented Lagrangian.

Unknowns: the layer's free displacements w (mm) and the head's translation d (mm); one
contact pressure p_T (MPa) per front triangle T. With ``B`` the trace of
``elastic.assemble`` and G_T = n_T A_T (the triangle's outward direction times its area),
the gap of triangle T, integrated over it (mm³), is

    gap_T = (B w)_T − G_T · d + g_T A_T        (g_T: the DEA's initial gap, mm)

and the contact conditions are those of the DEA element by element:
p_T ≥ 0, gap_T ≥ 0, p_T gap_T = 0, with the layer in equilibrium (K w = Bᵀ p) and the
head too (Σ p_T G_T = F, F the force on the acetabulum, N).

Method: the augmented Lagrangian p_T = max(0, λ_T − κ_T gap_T), κ_T = β (E'/h) / A_T
(β = ``PENALTY_RATIO`` times the layer's own Winkler stiffness). For fixed λ, the
piecewise quadratic energy is minimised by semi-smooth Newton: each step solves one
linear system on the current contact set (factorised once per set, the head's three
unknowns eliminated by a 3×3 Schur complement) and takes the set again from the signs of
λ − κ gap; a step that leaves the set unchanged is exact. λ is then updated to the
pressures, and the outer loop ends when no triangle penetrates by more than
``rtol`` times the peak's Winkler compression. Pressures are never negative by
construction, and the force balance holds to round-off on every converged set.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp
from numpy.typing import NDArray
from scipy.optimize import nnls

from .elastic import Factorised, LayerModel

FloatArray = NDArray[np.float64]

#: κ over the layer's Winkler stiffness: large enough that each update of λ removes
#: nearly all the penetration, small enough to leave the factorisation well conditioned.
PENALTY_RATIO = 1e5
#: Every contact set's matrix is given the same sparsity pattern, that of K plus every
#: reachable triangle's BᵀB, so that PARDISO analyses it once a level and only
#: refactorises numerically after (``Factorised.refactorise``). The entries a set does not
#: fill hold this fraction of the matrix's largest entry: 14 orders of magnitude below
#: the round-off of the factorisation itself, but not zero, which SciPy would drop.
PATTERN_FILL = 1e-30


@dataclass(frozen=True, eq=False)
class ContactSolution:
    """What the contact solve found.

    pressure_mpa : (m,) per front triangle ; translation_mm : (3,) the head's
    displacement_mm : (f,) the layer's free degrees of freedom
    status : "converged" or "not_converged" ; message : why, when not ("" when converged)
    factorisations, solves : the work done ; analyses : the symbolic analyses among the
    factorisations (1 with PARDISO: every set shares the first one's pattern)
    penetration_mm : the largest mean penetration of a triangle left at the end
    force_error_n : |Σ p_T G_T − F|, the force balance of the pressures (N)
    """

    pressure_mpa: FloatArray
    translation_mm: FloatArray
    displacement_mm: FloatArray
    status: str
    message: str
    factorisations: int
    analyses: int
    solves: int
    penetration_mm: float
    force_error_n: float


def _uncarriable(model: LayerModel, c: FloatArray, force: FloatArray) -> ContactSolution:
    """The answer when no pressures on the reachable faces carry ``force``: nothing solved."""
    areas = model.areas_mm2
    return ContactSolution(
        np.zeros(len(areas)),
        np.zeros(3),
        np.zeros(model.stiffness.shape[0]),
        "not_converged",
        "no equilibrium exists: no pressures on the faces the head can reach carry this force "
        "(it points out of the surface's cover, and the head would slide out); nothing was solved",
        0,
        0,
        0,
        float(np.max(-c / areas, initial=0.0)) + 0.0,  # the head where it started (+ 0.0: no −0.0)
        float(np.linalg.norm(force)),  # no pressure: the whole force unbalanced
    )


def solve_contact(
    model: LayerModel,
    gaps_mm: FloatArray,
    force_n: FloatArray,
    winkler_mpa_per_mm: float,
    start_pressure_mpa: FloatArray | None = None,
    rtol: float = 1e-6,
    max_solves: int = 80,
) -> ContactSolution:
    """Contact of ``model``'s front face with the rigid head under ``force_n`` (3,).

    gaps_mm : (m,) initial gap of each front triangle ; winkler_mpa_per_mm : E'/h, the
    scale of κ ; start_pressure_mpa : (m,) a first guess (the DEA's pressures), whose
    positive entries are the first contact set.
    """
    areas = model.areas_mm2
    g = model.layer.outward * areas[:, None]  # G, (m, 3) mm²
    gaps_mm = np.asarray(gaps_mm, dtype=np.float64)
    reachable = np.isfinite(gaps_mm)  # a face whose normal misses the head never touches it
    c = np.where(reachable, gaps_mm, 0.0) * areas
    kappa = PENALTY_RATIO * winkler_mpa_per_mm / areas
    force = np.asarray(force_n, dtype=np.float64)
    if not _carriable(g[reachable], force):
        # No equilibrium exists, so the iteration below could only run out of solves.
        return _uncarriable(model, c, force)
    if start_pressure_mpa is None or not np.any(np.asarray(start_pressure_mpa) > 0):
        lam = np.zeros(len(areas))
        active = reachable & (gaps_mm <= np.min(gaps_mm[reachable]) + 1e-9)
    else:
        lam = np.maximum(np.asarray(start_pressure_mpa, dtype=np.float64), 0.0)
        active = reachable & (lam > 0)
    factors = _LastFactor(model.stiffness, _pattern_fill(model, reachable))
    solves = 0
    try:
        while solves < max_solves:
            w, d = _solve_set(model, factors, active, lam, kappa, c, g, force)
            solves += 1
            gap = np.where(reachable, model.trace @ w - g @ d + c, np.inf)
            trial = np.where(reachable, lam - kappa * gap, -np.inf)
            now_active = trial > 0
            if not np.any(now_active):  # everything would lift off: keep the closest
                now_active = trial >= trial.max()
            if np.array_equal(now_active, active):
                pressure = np.maximum(trial, 0.0)
                penetration = float(np.max(-gap / areas, initial=0.0))
                reference = max(pressure.max(initial=0.0) / winkler_mpa_per_mm, 1e-300)
                lam = pressure
                if penetration <= rtol * reference:
                    return ContactSolution(
                        pressure,
                        d,
                        w,
                        "converged",
                        "",
                        factors.count,
                        factors.analyses,
                        solves,
                        penetration,
                        float(np.linalg.norm(g.T @ pressure - force)),
                    )
            active = now_active
        pressure = np.maximum(lam, 0.0)
        return ContactSolution(
            pressure,
            d,
            w,
            "not_converged",
            f"the contact set did not settle within {max_solves} solves",
            factors.count,
            factors.analyses,
            solves,
            float(np.max(-gap / areas, initial=0.0)),
            float(np.linalg.norm(g.T @ pressure - force)),
        )
    finally:
        factors.close()


#: A force farther than this fraction of itself from every sum of pressures on the
#: reachable triangles cannot be carried (``_carriable``).
UNCARRIED_RATIO = 1e-6


def _carriable(g_reachable: FloatArray, force: FloatArray) -> bool:
    """Whether pressures p ≥ 0 on the triangles G (k, 3) (n_T A_T, mm²) can carry
    ``force`` (3,) N, Σ p_T G_T = F: whether F lies in the cone of the G_T (non-negative
    least squares on the 3 × k system). A force along a direction that no triangle faces
    (a flat patch's tangent) cannot be: frictionless contact does not resist it, and the
    DEA's springs find such a load unstable too."""
    if len(g_reachable) == 0:
        return False
    _, residual = nnls(g_reachable.T / float(np.abs(g_reachable).max()), force)
    return residual <= UNCARRIED_RATIO * float(np.linalg.norm(force))


def _pattern_fill(model: LayerModel, reachable: NDArray[np.bool_]) -> sp.csr_matrix:
    """(f, f) upper triangle: ``PATTERN_FILL`` times the largest stiffness wherever the
    BᵀB of a reachable triangle has an entry (built from ones: nothing cancels). K's own
    entries are in every set's matrix already."""
    ones = model.trace[reachable].tocsr(copy=True)
    ones.data[:] = 1.0
    structure = sp.triu(ones.T @ ones).tocsr()
    structure.data[:] = PATTERN_FILL * np.abs(model.stiffness.data).max()
    return structure


class _LastFactor:
    """The factorisation of the last contact set only (one is hundreds of MB at the
    hip's size): the outer updates of λ reuse it; a new set refactorises it, on the
    analysis of the first (every set's matrix has ``fill``'s pattern)."""

    def __init__(self, stiffness: sp.csr_matrix, fill: sp.csr_matrix):
        self.stiffness, self.fill = stiffness, fill
        self.key: bytes | None = None
        self.factor: Factorised | None = None
        self.count = 0

    def get(self, key: bytes, coupling) -> Factorised:
        """The factor of K + ``coupling()`` (the set's upper-triangular κBᵀB), made anew
        only when ``key`` (the set) changes."""
        if key != self.key:
            matrix = self.stiffness + (coupling() + self.fill)  # one matrix of K's size, not two
            if self.factor is None:
                self.factor = Factorised(matrix)
            else:
                self.factor.refactorise(matrix)
            self.key = key
            self.count += 1
        return self.factor

    @property
    def analyses(self) -> int:
        return self.count - (self.factor.analyses_kept if self.factor is not None else 0)

    def close(self) -> None:
        if self.factor is not None:
            self.factor.close()
        self.factor = self.key = None


def _solve_set(model, factors, active, lam, kappa, c, g, force):
    """One Newton step on contact set ``active``: (w, d) minimising the augmented energy."""
    b = model.trace[active]
    k_a = kappa[active]
    factor = factors.get(np.packbits(active).tobytes(), lambda: sp.triu(b.T @ sp.diags(k_a) @ b))
    g_a = g[active]
    coupling = -(b.T @ (k_a[:, None] * g_a))  # (f, 3)
    load = lam[active] - k_a * c[active]
    rhs_w = b.T @ load
    rhs_d = force - g_a.T @ load
    y = factor.solve(np.column_stack([rhs_w, coupling]))
    schur = g_a.T @ (k_a[:, None] * g_a) - coupling.T @ y[:, 1:]
    d = np.linalg.lstsq(schur, rhs_d - coupling.T @ y[:, 0], rcond=None)[0]
    return y[:, 0] - y[:, 1:] @ d, d
