"""The ``layer`` foundation's compliance: the springs coupled as a thin elastic layer bonded to bone.

Winkler's springs (seed eq. 10, 13) give every element the compliance h/E' of the layer
in confined compression, which is the layer's answer to a *uniform* pressure only. A
bonded elastic layer of thickness h (modulus E, Poisson's ratio ν), loaded by a normal
pressure of wavenumber ξ on its free face, deflects by

    w(ξ) = (h / E') K(ξh) p(ξ),

    K(t) = 2(1 − ν)² / ((1 − 2ν) t) · ((3 − 4ν) sinh 2t − 2t)
           / ((3 − 4ν) cosh 2t + 2t² + (1 + (3 − 4ν)²) / 2),

the classical solution for a layer on a rigid base with a frictionless loaded face (by
Fourier transform of Navier's equations; ``tests/test_layer.py`` checks it against its
thin and thick limits and against an independent solution, the spherical shell's, as
the shell's radius grows). K(0) = 1 (Winkler), K rises to about 2.08 at
ξh ≈ 1.8 (a localised load lets the material flow sideways: the layer is softer than
its springs, the overshoot DEA shows on incongruent contacts) and falls as
2(1 − ν)²/((1 − 2ν) ξh), the half-space, for a thick layer.

On the surface mesh, ξ² is the spectrum of the surface Laplacian −∇² (the cotangent
Laplacian on the vertices: ``surface_laplacian``), so the layer's coupling is K(h √L).
K is replaced by a short sum of resolvents,

    K(t) ≈ Σ_k c_k / (1 + a_k t²),

fitted to the kernel itself (never to a contact answer) over the whole spectrum the
mesh can hold (``kernel_fit``). Each resolvent is one sparse factorisation, made once
per geometry.

The kernel is the infinite layer's. The cartilage ends at its rim (and at the notch) in
a free edge, where the nearly incompressible layer escapes sideways: under a uniform
pressure the edge sinks 3.6 times as far as its springs say (ν = 0.45), 2.4 times at
half a thickness in, 1.3 times at two. That excess f(s) is the plane-strain solution of
the bonded layer's edge, solved once (``dea_engine.fe.free_edge``) and tabulated
(``free_edge_excess``). Behind each rim edge it acts on the strip of elements that
shares its bulge (``LayerCompliance.edge_bulge``). It is the continuum's reason for
shedding a rim's load inward, where Winkler's springs carry it to the edge.

``solve_layer_contact`` then finds the pressures p ≥ 0 that close the gap where they act
and leave it open elsewhere, with the head's three translations carrying the load. This
is the complementary-energy problem, solved by the conjugate-gradient method of
Polonsky & Keer 1999 (Wear 231:206), with the load's three components in place of its
magnitude.

What is assumed: the kernel is the flat layer's. The socket's curvature changes it by
terms of order h/R (on the 25 mm socket the exact spherical-shell compliance of the
cos θ mode, relative to the uniform one, is 1.034 where the flat kernel says 1.048),
and these are left out. Distances are taken along the mesh; the edge's bulge is one
mode a strip, exact for a pressure uniform near the edge. Units: mm, N, MPa.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

import numpy as np
import scipy.sparse as sp
from numpy.typing import NDArray
from scipy.linalg import lapack
from scipy.sparse.linalg import splu
from scipy.spatial import cKDTree

from ..mesh_edges import boundary_edges

FloatArray = NDArray[np.float64]
IntArray = NDArray[np.intp]

#: The poles reach at least this t, past the kernel's maximum (t ≈ 1.8), however thin the layer.
HUMP_T = 4.0
#: The fit's poles are spaced by this factor in a (by its square root in t).
POLE_RATIO = 4.0
#: The smallest t a pole stands for: below it K is within 2 % of its Taylor series.
SMALLEST_POLE_T = 0.25
#: The resolvent fit's worst relative error over the mesh's spectrum must stay below this.
FIT_TOLERANCE = 0.05
#: The compact fit (a constant and two resolvents) is used when it is this close.
COMPACT_TOLERANCE = 0.03
#: The free edge's excess compliance f(s; ν), solved once by ``dea_engine.fe.free_edge``.
FREE_EDGE_TABLE = Path(__file__).resolve().parents[1] / "data" / "free_edge_compliance.csv"


def layer_kernel(t: FloatArray | float, poisson_ratio: float) -> FloatArray:
    """K(ξh) (dimensionless) of the bonded layer: its compliance over the springs' h/E'.

    ``t`` : ξh ≥ 0, any shape. K(0) = 1; K → 2(1 − ν)²/((1 − 2ν) t) for large t.
    """
    t = np.asarray(t, dtype=np.float64)
    kappa = 3.0 - 4.0 * poisson_ratio
    half_space = 2.0 * (1.0 - poisson_ratio) ** 2 / (1.0 - 2.0 * poisson_ratio)
    small = t < 1e-4
    safe = np.where(small, 1.0, np.minimum(t, 30.0))  # past t = 30 the ratio is 1 to 1e-25
    ratio = (kappa * np.sinh(2 * safe) - 2 * safe) / (kappa * np.cosh(2 * safe) + 2 * safe**2 + (1 + kappa**2) / 2)
    ratio = np.where(t > 30.0, 1.0, ratio)
    taylor = 1.0 + kernel_curvature(poisson_ratio) * t**2
    return np.where(small, taylor, half_space * ratio / np.where(small, 1.0, t))


def kernel_curvature(poisson_ratio: float) -> float:
    """β in K(t) = 1 + β t² + O(t⁴), the thin-layer correction to Winkler's springs:
    β = (3 − 4ν)/(3(1 − 2ν)) − 1/(1 − ν), from the series of ``layer_kernel``
    (2.18 at ν = 0.45; 0 at ν = 0, where a thin layer is Winkler's to second order)."""
    nu = poisson_ratio
    return (3.0 - 4.0 * nu) / (3.0 * (1.0 - 2.0 * nu)) - 1.0 / (1.0 - nu)


@dataclass(frozen=True)
class KernelFit:
    """K(t) ≈ Σ c_k / (1 + a_k t²) on 0 ≤ t ≤ t_max.

    poles : (m,) a_k (dimensionless) ; weights : (m,) c_k ; t_max : the fit's range ;
    worst_error : the largest |approximation / K − 1| on the range."""

    poles: FloatArray
    weights: FloatArray
    t_max: float
    worst_error: float

    def __call__(self, t: FloatArray) -> FloatArray:
        t = np.asarray(t, dtype=np.float64)
        return (1.0 / (1.0 + np.multiply.outer(t**2, self.poles))) @ self.weights


def _weights(t: FloatArray, exact: FloatArray, poles: FloatArray) -> FloatArray:
    """The resolvent weights for these poles in relative least squares on the samples
    ``t``, with K(0) = 1 held exactly (a uniform pressure compresses the layer by exactly
    p h/E', as Winkler's springs do): the last weight is 1 − Σ of the others."""
    basis = 1.0 / (1.0 + np.multiply.outer(t**2, poles)) / exact[:, None]
    reduced = basis[:, :-1] - basis[:, -1:]
    rhs = 1.0 - basis[:, -1]
    head, *_ = np.linalg.lstsq(reduced, rhs, rcond=None)
    return np.append(head, 1.0 - head.sum())


def _checked(poisson_ratio: float, t_max: float, poles: FloatArray, weights: FloatArray) -> KernelFit:
    """The fit with its worst relative error on [0, t_max]; ``worst_error`` inf when the
    fit is not positive on the whole half-line (the operator would not be a compliance)."""
    fit = KernelFit(poles, weights, float(t_max), 0.0)
    check = np.linspace(0.0, t_max, 4001)
    error = float(np.max(np.abs(fit(check) / layer_kernel(check, poisson_ratio) - 1.0)))
    beyond = np.geomspace(max(t_max, 1e-3), 1e3 * max(t_max, 1.0), 400)
    if np.min(fit(np.concatenate([check, beyond]))) <= 0.0:
        error = float("inf")
    return KernelFit(poles, weights, float(t_max), error)


def _samples(poisson_ratio: float, t_max: float) -> tuple[FloatArray, FloatArray]:
    t = np.concatenate([np.linspace(0.0, min(1.0, t_max), 60), np.geomspace(min(1.0, t_max), max(t_max, 1.0), 240)])
    return t, layer_kernel(t, poisson_ratio)


def compact_fit(poisson_ratio: float, t_max: float) -> KernelFit:
    """K(t) ≈ c₀ + Σ_k c_k/(1 + a_k t²) on [0, t_max] with two resolvents, or three where
    two cannot hold the kernel within ``COMPACT_TOLERANCE``: a constant beside them (a
    Kerr/Reissner-type two-parameter foundation beside the local term). The poles are
    placed by least squares (``scipy.optimize.least_squares`` on ln a; two from t = 4
    and 1, a third from the two's optimum and t = 0.8 t_max), the weights by
    ``_weights``. The constant is the pole a = 0, whose "resolvent" is the identity: it
    costs no factorisation. Over the typical hip's spectrum (t up to 13.6, ν = 0.45) two
    hold the kernel to 2.2 %, where the ladder's six poles hold 1.3 % (``kernel_fit``
    decides which is used)."""
    t, exact = _samples(poisson_ratio, t_max)
    top = max(t_max, 1.0)
    starts_of_two = ([min(top, HUMP_T), 0.5], [0.8 * top, 0.25 * top])
    two = min((_placed(poisson_ratio, t_max, t, exact, start) for start in starts_of_two), key=lambda f: f.worst_error)
    if two.worst_error <= COMPACT_TOLERANCE:
        return two
    seeded = np.append(1.0 / np.sqrt(two.poles[two.poles > 0.0]), 0.8 * top)
    starts = (seeded, [0.8 * top, 3.7, 1.0], [6.0, 2.0, 0.7])
    three = min((_placed(poisson_ratio, t_max, t, exact, start) for start in starts), key=lambda fit: fit.worst_error)
    return three if three.worst_error < two.worst_error else two


def _placed(poisson_ratio: float, t_max: float, t: FloatArray, exact: FloatArray, start_t: FloatArray) -> KernelFit:
    """The resolvents (and the constant) whose poles least squares places, from poles at
    ``start_t`` (in t), checked (``_checked``)."""
    from scipy.optimize import least_squares

    def poles_of(log_a: FloatArray) -> FloatArray:
        return np.concatenate([np.exp(log_a), [0.0]])

    def residual(log_a: FloatArray) -> FloatArray:
        poles = poles_of(log_a)
        basis = 1.0 / (1.0 + np.multiply.outer(t**2, poles)) / exact[:, None]
        return basis @ _weights(t, exact, poles) - 1.0

    log_a = least_squares(residual, np.log(1.0 / np.asarray(start_t, dtype=np.float64) ** 2)).x
    poles = poles_of(log_a)
    return _checked(poisson_ratio, t_max, poles, _weights(t, exact, poles))


def ladder_fit(poisson_ratio: float, t_max: float) -> KernelFit:
    """K(t) ≈ Σ c_k/(1 + a_k t²) with poles at T, T/2, T/4, … down to
    ``SMALLEST_POLE_T`` (in t), T = max(t_max, ``HUMP_T``): a fit for any range."""
    pole_t = [max(t_max, HUMP_T)]
    while pole_t[-1] / np.sqrt(POLE_RATIO) >= SMALLEST_POLE_T:
        pole_t.append(pole_t[-1] / np.sqrt(POLE_RATIO))
    poles = 1.0 / np.asarray(pole_t) ** 2
    t, exact = _samples(poisson_ratio, t_max)
    return _checked(poisson_ratio, t_max, poles, _weights(t, exact, poles))


@lru_cache(maxsize=64)
def kernel_fit(poisson_ratio: float, t_max: float) -> KernelFit:
    """The resolvent sum fitted to ``layer_kernel`` in relative least squares on
    [0, t_max], with K(0) = 1 held exactly: the compact fit (a constant and two
    resolvents, ``compact_fit``) when it holds the kernel within ``COMPACT_TOLERANCE``,
    else the ladder of poles (``ladder_fit``). Each resolvent is a factorisation and a
    triangular solve in every product of the compliance, so the compact fit's two are
    what makes the layer fast enough for studies; the ladder is kept for the ranges the
    compact fit cannot hold (the half-space's long tail of a thick layer). Raises
    ValueError when neither holds it within ``FIT_TOLERANCE`` or stays positive."""
    fit = compact_fit(poisson_ratio, t_max)
    if fit.worst_error > COMPACT_TOLERANCE:
        fit = ladder_fit(poisson_ratio, t_max)
    if fit.worst_error > FIT_TOLERANCE:
        raise ValueError(
            f"the layer kernel cannot be fitted on 0..{t_max:.3g} (worst error {fit.worst_error:.3g}): "
            "the mesh is too fine or too coarse for the layer's thickness"
        )
    return fit


def surface_laplacian(vertices_mm: FloatArray, faces: IntArray) -> tuple[sp.csc_matrix, sp.csr_matrix]:
    """The cotangent (linear finite-element) −∇² on the mesh's vertices, consistent on
    any triangulation: its stiffness ``S`` (v, v), Σ over each triangle's corners of
    ½ cot(opposite angle) (p_i − p_j)², and the element-to-vertex weights ``W`` (n, v),
    a third of each element's area to each corner (mm²): the vertex lumped areas are
    M = Wᵀ1. The rim has no flux across it (natural boundary: the layer ends there)."""
    v = len(vertices_mm)
    corners = vertices_mm[faces]  # (n, 3, 3)
    stiffness_rows, stiffness_cols, stiffness_vals = [], [], []
    for k in range(3):  # the three corners of every triangle at once
        i, j, o = faces[:, (k + 1) % 3], faces[:, (k + 2) % 3], k
        a = corners[:, (k + 1) % 3] - corners[:, o]
        b = corners[:, (k + 2) % 3] - corners[:, o]
        cot = np.einsum("ij,ij->i", a, b) / np.linalg.norm(np.cross(a, b), axis=1)
        stiffness_rows += [i, j, i, j]
        stiffness_cols += [j, i, i, j]
        stiffness_vals += [-0.5 * cot, -0.5 * cot, 0.5 * cot, 0.5 * cot]
    stiffness = sp.coo_matrix(
        (np.concatenate(stiffness_vals), (np.concatenate(stiffness_rows), np.concatenate(stiffness_cols))), (v, v)
    ).tocsc()
    areas = 0.5 * np.linalg.norm(np.cross(corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0]), axis=1)
    n = len(faces)
    weights = sp.coo_matrix((np.repeat(areas / 3.0, 3), (np.repeat(np.arange(n), 3), faces.ravel())), (n, v)).tocsr()
    return stiffness, weights


@lru_cache(maxsize=1)
def _free_edge_table() -> tuple[FloatArray, FloatArray, FloatArray]:
    """(ν (a,), s (b,), ln(1 + f) (a, b)) from ``FREE_EDGE_TABLE``."""
    data = np.loadtxt(FREE_EDGE_TABLE, delimiter=",", comments="#", skiprows=2)
    ratios, distances = np.unique(data[:, 0]), np.unique(data[:, 1])
    return ratios, distances, np.log1p(data[:, 2].reshape(len(ratios), len(distances)))


def free_edge_excess(distance_over_thickness: FloatArray, poisson_ratio: float) -> FloatArray:
    """f (the distances' shape, dimensionless): how much more than p h/E' a layer sinks
    under a uniform pressure at that distance from a free edge (in thicknesses), from
    the plane-strain solution of ``dea_engine.fe.free_edge``; 0 past the table's last
    distance (12 thicknesses, where f < 1e-3). Linear in the distance and in ln(1 + f)
    between the table's Poisson's ratios; ValueError outside them (0 to 0.495)."""
    ratios, distances, log_excess = _free_edge_table()
    if not ratios[0] <= poisson_ratio <= ratios[-1]:
        raise ValueError(
            f"the free edge is tabulated for Poisson's ratios {ratios[0]:g} to {ratios[-1]:g}, not {poisson_ratio:g}"
        )
    k = min(int(np.searchsorted(ratios, poisson_ratio, side="right")) - 1, len(ratios) - 2)
    weight = (poisson_ratio - ratios[k]) / (ratios[k + 1] - ratios[k])
    row = np.expm1((1 - weight) * log_excess[k] + weight * log_excess[k + 1])
    return np.interp(distance_over_thickness, distances, row, right=0.0)


def rim_distances(
    vertices_mm: FloatArray, faces: IntArray, thickness_mm: float
) -> tuple[FloatArray, FloatArray, IntArray]:
    """Distances (mm) from each element's centroid (n,) and corners (n, 3) to the mesh's
    free edge (its boundary edges: the rim, a notch), inf past 12 thicknesses, and the
    boundary edge nearest each centroid (n,), -1 where none is that near. The edge is
    sampled every h/20, so a distance is within h/40 of the exact one."""
    rim = boundary_edges(faces)
    n = len(faces)
    if not len(rim):  # a closed surface has no free edge
        return np.full(n, np.inf), np.full((n, 3), np.inf), np.full(n, -1, dtype=np.intp)
    start, end = vertices_mm[rim[:, 0]], vertices_mm[rim[:, 1]]
    pieces = np.maximum(np.ceil(np.linalg.norm(end - start, axis=1) / (thickness_mm / 20.0)), 1).astype(np.intp)
    owner = np.repeat(np.arange(len(rim)), pieces + 1)
    first = np.concatenate([[0], np.cumsum(pieces + 1)[:-1]])
    fraction = (np.arange(len(owner)) - first[owner]) / pieces[owner]
    samples = start[owner] + fraction[:, None] * (end - start)[owner]
    tree = cKDTree(samples)
    reach = 12.0 * thickness_mm
    centre, nearest = tree.query(vertices_mm[faces].mean(axis=1), distance_upper_bound=reach)
    corner, _ = tree.query(vertices_mm, distance_upper_bound=reach)
    edge = np.where(np.isfinite(centre), owner[np.minimum(nearest, len(owner) - 1)], -1)
    return centre, corner[faces], edge


def mesh_kernel_fit(
    stiffness: sp.spmatrix, lumped_mm2: FloatArray, thickness_mm: float, poisson_ratio: float
) -> KernelFit:
    """``kernel_fit`` over the spectrum this mesh holds: t up to h √λ_max, with λ_max
    (1/mm²) of M⁻¹S bounded by Gershgorin's max_i 2 S_ii / M_i."""
    top = float(np.max(2.0 * stiffness.diagonal() / lumped_mm2))
    # t_max to 4 significant digits: the fit is then a function of that (a study's
    # variants, whose meshes differ by a rotation's round-off, share one fit), and the
    # fit holds the kernel past the exact bound by at most a part in 10⁴ of the range
    t_max = float(f"{thickness_mm * np.sqrt(top):.4g}")
    return kernel_fit(poisson_ratio, t_max * (1.0 + 1e-4))


class LayerCompliance:
    """G (n, n), mm/MPa: the surface deflection w = G p (mm) of the layer under element
    pressures p (MPa), symmetric in the area-weighted inner product, positive definite.

    G = (h/E') [K_e I + A⁻¹ Wᵀ (K(h√L) − K_e) M⁻¹ W + B]:

    * K_e I, element by element: the kernel at the elements' own scale, K_e = K(π h/ℓ)
      with ℓ = √(2 × the median element area), the finest pattern the elements hold;
    * the layer's coupling K − K_e, made on the vertices, where the cotangent Laplacian
      L = M⁻¹S is consistent (``surface_laplacian``); W moves pressures to the vertices
      and deflections back. K(h√L) = Σ_k c_k (M + a_k h² S)⁻¹ M (``kernel_fit``): m
      resolvents, factorised once as one block-diagonal sparse LU, so a product costs
      one triangular solve (a pole a = 0, the compact fit's constant, is the identity
      and needs none);
    * B, the free edge's bulge (``edge_bulge``).

    Far from an edge a uniform pressure gets exactly p h/E' (K(0) = 1). A pattern finer
    than the vertices can hold gets K_e: on a thick layer, the half-space's stiffness
    rather than Winkler's springs' (which spread a thick layer's contact by up to 26 %).
    K and K_e are positive and B is positive semi-definite, so every eigenvalue of G is
    positive (at least min(K, K_e) h/E').
    """

    def __init__(
        self,
        vertices_mm: FloatArray,
        faces: IntArray,
        areas_mm2: FloatArray,
        thickness_mm: float,
        youngs_modulus_mpa: float,
        poisson_ratio: float,
    ) -> None:
        self.areas_mm2 = np.asarray(areas_mm2, dtype=np.float64)
        nu = poisson_ratio
        self.winkler_mm_per_mpa = thickness_mm * (1 + nu) * (1 - 2 * nu) / (youngs_modulus_mpa * (1 - nu))  # h/E'
        stiffness, self._weights = surface_laplacian(vertices_mm, faces)
        self._weights_t = self._weights.T.tocsr()  # Wᵀ, made once: a transpose is an object a call
        self._lumped = np.asarray(self._weights.sum(axis=0)).ravel()
        self.fit = mesh_kernel_fit(stiffness, self._lumped, thickness_mm, poisson_ratio)
        side = np.sqrt(2.0 * np.median(self.areas_mm2))  # mm: a right triangle's leg
        self.element_kernel = float(layer_kernel(np.pi * thickness_mm / side, nu))  # K_e
        # The free edge's excess f, averaged over each element (centroid ½, corners ⅙
        # each), and the strip of elements behind each rim edge that shares its bulge
        centre, corners, strip = rim_distances(vertices_mm, faces, thickness_mm)
        excess = (
            0.5 * free_edge_excess(centre / thickness_mm, nu)
            + free_edge_excess(corners / thickness_mm, nu).sum(axis=1) / 6.0
        )
        self.edge_excess = np.where(strip >= 0, excess, 0.0)  # no strip (no rim in reach): no bulge
        self._strip_of = np.maximum(strip, 0)
        near = np.flatnonzero(self.edge_excess > 0)
        weight = self.edge_excess[near] * self.areas_mm2[near]  # f_j A_j, mm²
        strips = sp.coo_matrix((weight, (strip[near], near)), (int(self._strip_of.max()) + 1, len(faces)))
        self._strips = strips.tocsr()  # (rim edges, n): Σ_j f_j A_j p_j over a strip
        strip_weight = np.asarray(self._strips.sum(axis=1)).ravel()
        self._strip_weight = np.where(strip_weight > 0, strip_weight, 1.0)
        lumped = sp.diags(self._lumped)
        # A pole a = 0 (the compact fit's constant) is the identity: M⁻¹ W p itself, no factor.
        resolvents = self.fit.poles > 0.0
        self._weights_of_resolvents = self.fit.weights[resolvents]
        self._constant = float(self.fit.weights[~resolvents].sum())
        self._resolvents = Resolvents(lumped, stiffness, thickness_mm, self.fit.poles[resolvents])
        # A product works on the vertices in the resolvents' order (no gather and scatter
        # around each solve) and takes W p and the strips' sums in one sparse product.
        # Each row keeps its entries in their order, so every sum is the same, bit for bit.
        order = self._resolvents.order
        self._vertices = len(order)
        self._load_and_strips = sp.vstack([self._weights_t[order], self._strips], format="csr")
        renamed = np.empty(len(order), dtype=self._weights.indices.dtype)
        renamed[order] = np.arange(len(order))
        self._weights_ordered = sp.csr_matrix(
            (self._weights.data, renamed[self._weights.indices], self._weights.indptr), shape=self._weights.shape
        )
        self._lumped_ordered = self._lumped[order]

    def __call__(self, pressure: FloatArray) -> FloatArray:
        """w = G p for p (n,) or (n, r) MPa: (n,) or (n, r) mm."""
        shape = (-1,) + (1,) * (pressure.ndim - 1)  # a column per right-hand side
        both = self._load_and_strips @ pressure
        vertex_load, strip_sums = both[: self._vertices], both[self._vertices :]  # W p (v,) or (v, r), N
        parts = self._resolvents.solve_ordered(vertex_load)  # (m, v) or (m, v, r)
        # (K − K_e) M⁻¹ W p at the vertices, then back to the elements
        smoothed = vertex_load / self._lumped_ordered.reshape(shape)  # M⁻¹ W p
        coupled = (self._constant - self.element_kernel) * smoothed
        for weight, part in zip(self._weights_of_resolvents, parts, strict=True):  # two or three: no tensordot
            coupled += weight * part
        correction = (self._weights_ordered @ coupled) / self.areas_mm2.reshape(shape)
        bulge = self._bulge(strip_sums, shape)
        return self.winkler_mm_per_mpa * (self.element_kernel * pressure + correction + bulge)

    def edge_bulge(self, pressure: FloatArray) -> FloatArray:
        """The free edge's excess deflection over h/E' (the pressure's shape): in each strip
        behind a rim edge, f_i Σ_j f_j A_j p_j / Σ_j f_j A_j. A uniform pressure gets
        exactly f_i, the edge problem's answer (``free_edge_excess``); a pressure that
        stays clear of the edge gets almost nothing, as the layer there is unloaded and
        has nothing to push out. Symmetric and positive semi-definite (one rank a strip)."""
        return self._bulge(self._strips @ pressure, (-1,) + (1,) * (pressure.ndim - 1))

    def _bulge(self, strip_sums: FloatArray, shape: tuple[int, ...]) -> FloatArray:
        mean = strip_sums / self._strip_weight.reshape(shape)  # f-weighted, per strip
        return self.edge_excess.reshape(shape) * mean[self._strip_of]


#: The banded Cholesky factors are used while they hold at most this many entries each
#: ((bandwidth + 1) x vertices); past it, SuperLU's sparse LU, whose fill grows slower.
BANDED_ENTRIES = 4_000_000


class Resolvents:
    """The m blocks M + a_k h² S (v, v), symmetric positive definite, factorised once;
    ``solve(b)`` gives (M + a_k h² S)⁻¹ b for each k: (m, v) or (m, v, r).

    The vertices are put in reverse Cuthill–McKee order (the surface's stiffness is a
    2D mesh's: its bandwidth then grows as √v, 64 on the typical hip's 1,954 vertices),
    and each block is factorised as a banded Cholesky (LAPACK's pbtrf; its solves are
    pbtrs, two sweeps over the band). On the typical hip the two solves take about a
    third of SuperLU's on the same blocks (measured in ``benchmarks/bench_hip.py``). A
    mesh whose band would exceed ``BANDED_ENTRIES`` uses SuperLU instead (a symmetric
    ordering, MMD on A + Aᵀ, with diagonal pivots: a Cholesky factor's fill)."""

    def __init__(self, lumped: sp.spmatrix, stiffness: sp.spmatrix, thickness_mm: float, poles: FloatArray) -> None:
        from scipy.linalg import cholesky_banded
        from scipy.sparse.csgraph import reverse_cuthill_mckee

        self.count = len(poles)
        blocks = [(lumped + a * thickness_mm**2 * stiffness).tocsr() for a in poles]
        v = lumped.shape[0]
        self.order = reverse_cuthill_mckee(stiffness.tocsr(), symmetric_mode=True) if v else np.zeros(0, np.intp)
        ordered = [block[self.order][:, self.order].tocoo() for block in blocks]
        band = int(max((np.max(np.abs(b.row - b.col)) if b.nnz else 0) for b in ordered)) if ordered else 0
        self.banded = (band + 1) * v <= BANDED_ENTRIES
        if self.banded:
            self.factors = [cholesky_banded(_upper_band(b, band), check_finite=False) for b in ordered]
        else:
            self.factors = [
                splu(b.tocsc(), permc_spec="MMD_AT_PLUS_A", diag_pivot_thresh=0.0, options={"SymmetricMode": True})
                for b in blocks
            ]

    def solve_ordered(self, b: FloatArray) -> FloatArray:
        """(M + a_k h² S)⁻¹ b for each k: (m, v) or (m, v, r), b (v,) or (v, r), both with
        the vertices in ``order`` (the banded factors' own)."""
        if not self.banded:
            natural = np.empty_like(b)
            natural[self.order] = b
            return np.stack([factor.solve(natural)[self.order] for factor in self.factors])
        columns = b.reshape(len(self.order), -1)  # LAPACK's (v, r)
        parts = np.empty((self.count, *b.shape))
        for k, factor in enumerate(self.factors):
            x, info = _PBTRS(factor, columns)  # LAPACK straight: scipy's wrapper cost a third again
            if info != 0:
                raise ValueError(f"pbtrs failed (info {info})")
            parts[k] = x.reshape(b.shape)
        return parts


_PBTRS = lapack.dpbtrs


def _upper_band(block: sp.coo_matrix, band: int) -> FloatArray:
    """A symmetric matrix's upper band in LAPACK's storage: (band + 1, v), row band + i − j
    holding entry (i, j) for i ≤ j."""
    upper = block.row <= block.col
    stored = np.zeros((band + 1, block.shape[0]))
    stored[band + block.row[upper] - block.col[upper], block.col[upper]] = block.data[upper]
    return stored


@dataclass(frozen=True, eq=False)
class LayerContact:
    """A layer contact's equilibrium (or why there is none).

    status : converged | not_converged ; message : why not (None when converged)
    pressure_mpa : (n,) ≥ 0 ; deflection_mm : (n,) the layer's compression w = G p
    displacement_mm : (3,) the head's translation u ; iterations : CG steps
    gap_mm : (n,) the gap left after deformation, s = w + N u + g (0 where p > 0)
    """

    status: str
    message: str | None
    pressure_mpa: FloatArray
    deflection_mm: FloatArray
    displacement_mm: FloatArray
    gap_mm: FloatArray
    iterations: int


class _RigidFit:
    """The translation u (3,) that best closes a gap over the active elements:
    min Σ_active A_i (gap_i + n_i·u)² (the Lagrange multiplier of the force balance),
    u = −P Σ_active A_i n_i gap_i with P the pseudo-inverse of the 3 × 3 normal matrix
    Σ_active A_i n_i n_iᵀ, made once an active set (a CG step fits three gaps on one).
    Directions no active normal has (every normal alike on a flat patch) get no motion:
    the minimum-norm answer, from the matrix's eigenvalues."""

    def __init__(self, normals: FloatArray, weights: FloatArray, active: NDArray[np.bool_]) -> None:
        self.active = active
        self.weighted = normals * np.where(active, weights, 0.0)[:, None]
        values, vectors = np.linalg.eigh(self.weighted.T @ normals)
        kept = values > 1e-12 * max(values[-1], 0.0)
        self.inverse = (vectors[:, kept] / values[kept]) @ vectors[:, kept].T  # (3, 3); zero if none kept

    def __call__(self, gap: FloatArray) -> FloatArray:
        # an unreachable element's gap is inf: masked, not multiplied by its zero weight
        return -(self.inverse @ (self.weighted.T @ np.where(self.active, gap, 0.0)))


def _rigid_fit(normals: FloatArray, weights: FloatArray, gap: FloatArray, active: NDArray[np.bool_]) -> FloatArray:
    """``_RigidFit`` of one gap."""
    return _RigidFit(normals, weights, active)(gap)


def solve_layer_contact(
    compliance: LayerCompliance,
    normals: FloatArray,
    gaps_mm: FloatArray,
    load_n: FloatArray,
    start_mpa: FloatArray,
    tolerance: float,
    max_iterations: int,
) -> LayerContact:
    """Pressures p ≥ 0 (MPa) and the head's translation u (mm) such that the deformed gap
    s = G p + N u + g is zero where p > 0 and ≥ 0 elsewhere, and the springs balance the
    load: −Σ A_i p_i n_i = R (the sign of the Winkler springs, ``springs.group_force``).

    normals : (n, 3) unit rows (the spring directions) ; gaps_mm : (n,) ; load_n : (3,)
    start_mpa : (n,) a first guess (the Winkler pressures, or the previous frame's)
    tolerance : the relative change of the pressures (area-weighted) that ends the
        iteration; the answer then also meets the force balance to round-off.

    The method: conjugate gradients on the complementary energy ½ pᵀA G p + pᵀA g over
    p ≥ 0 (Polonsky & Keer 1999). Their scalar load (mean gap removed, pressures
    scaled) becomes a vector one here: the gap's best rigid fit ``_rigid_fit`` is
    removed, and the pressures are corrected by p_i (1 + n_i·c), which keeps zeros zero,
    to carry the three load components.
    """
    areas = compliance.areas_mm2
    target = -np.asarray(load_n, dtype=np.float64)  # Σ A p n must equal −R
    scale = float(np.linalg.norm(target))
    # An element whose normal misses the head (an infinite gap) can never carry pressure.
    reachable = np.isfinite(gaps_mm)
    p = np.where(reachable, np.maximum(np.asarray(start_mpa, dtype=np.float64), 0.0), 0.0)
    if not np.any(p > 0):
        p = _carrying(areas, normals, reachable, target)
    p = _balanced(p, areas, normals, target)
    if p is None:
        return LayerContact("not_converged", "no contact can carry the load", *_empty(len(areas)), 0)
    direction = np.zeros_like(p)
    previous_norm = 1.0
    conjugate = False
    w = fresh = compliance(p)
    for iteration in range(1, max_iterations + 1):
        active = p > 0.0
        rigid = _RigidFit(normals, areas, active)
        gap = w + gaps_mm
        u = rigid(gap)
        s = gap + normals @ u
        s_active = np.where(active, s, 0.0)
        norm = float(areas @ (s_active * s_active))
        direction = np.where(active, s + (norm / previous_norm if conjugate else 0.0) * direction, 0.0)
        # carrying no force: after a change of the contact set the old direction may
        direction = np.where(active, direction + normals @ rigid(direction), 0.0)
        previous_norm = norm
        compliance_of_direction = compliance(direction)
        q = compliance_of_direction + normals @ rigid(compliance_of_direction)
        weighted_direction = areas * direction
        curvature = float(q @ weighted_direction)
        if curvature <= 0.0:
            break
        step = float(s_active @ weighted_direction) / curvature
        before = p
        stepped = p - step * direction
        overlap = (~active) & (s < 0.0)
        conjugate = not np.any(overlap)
        if conjugate and np.all(stepped >= 0.0):
            # The step keeps every pressure and (its direction carries no force) the load:
            # the deflection follows from the product already made, w − τ G t.
            p = stepped
            w, fresh = w - step * compliance_of_direction, None
        else:
            p = _balanced(np.where(overlap, -step * s, np.maximum(stepped, 0.0)), areas, normals, target)
            if p is None:
                break
            w = fresh = compliance(p)
        change = float(areas @ np.abs(p - before)) / scale
        if change <= tolerance:
            settled = _settled(compliance, p, normals, gaps_mm, target, iteration, fresh)
            if settled is None:
                break
            return settled
    message = f"the layer contact did not settle within {max_iterations} iterations (tolerance {tolerance:g})"
    return LayerContact("not_converged", message, *_empty(len(areas)), max_iterations)


def _balanced(p: FloatArray, areas: FloatArray, normals: FloatArray, target: FloatArray) -> FloatArray | None:
    """p corrected multiplicatively, p_i (1 + n_i·c), to carry the load Σ A p n =
    ``target`` (a few least-squares corrections), or None when it cannot."""
    scale = float(np.linalg.norm(target))
    for _ in range(4):
        force = (areas * p) @ normals
        if np.linalg.norm(force - target) <= 1e-13 * scale:
            return p
        weighted = normals * (areas * p)[:, None]
        # least squares: on a flat surface every normal is the same, the matrix rank 1
        c = np.linalg.lstsq(weighted.T @ normals, target - force, rcond=None)[0]
        p = p * np.maximum(1.0 + normals @ c, 0.0)
    force = (areas * p) @ normals
    return p if np.linalg.norm(force - target) <= 1e-9 * scale else None


def _settled(
    compliance: LayerCompliance,
    p: FloatArray,
    normals: FloatArray,
    gaps_mm: FloatArray,
    target: FloatArray,
    steps: int,
    fresh: FloatArray | None = None,
) -> LayerContact | None:
    """The converged contact: the steps' round-off taken out of the load carried
    (``_balanced``), and the deflection made afresh from the pressures so that the
    updates' round-off does not reach the answer (``fresh``: G p, made from these very
    pressures by the last step, is that already when they carry the load as they are).
    None when the load cannot be carried."""
    areas = compliance.areas_mm2
    balanced = _balanced(p, areas, normals, target)
    if balanced is None:
        return None
    w = fresh if fresh is not None and balanced is p else compliance(balanced)
    gap = w + gaps_mm
    u = _rigid_fit(normals, areas, gap, balanced > 0.0)
    return LayerContact("converged", None, balanced, w, u, gap + normals @ u, steps)


def _carrying(areas: FloatArray, normals: FloatArray, reachable: NDArray[np.bool_], target: FloatArray) -> FloatArray:
    """Without a start: the pressures p = N c that carry the load, (Σ A_i n_i n_iᵀ) c =
    ``target``, where they press (and only on the reachable elements)."""
    weighted = np.where(reachable, areas, 0.0)[:, None] * normals
    c = np.linalg.lstsq(weighted.T @ normals, target, rcond=None)[0]
    return np.where(reachable, np.maximum(normals @ c, 0.0), 0.0)


def _empty(n: int) -> tuple[FloatArray, FloatArray, FloatArray, FloatArray]:
    return np.zeros(n), np.zeros(n), np.zeros(3), np.zeros(n)
