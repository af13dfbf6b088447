"""Linear elasticity of a layer with scikit-fem: quadratic tetrahedra, back face bonded.

Element: 10-node quadratic tetrahedra (``ElementTetP2``). Decided over linear ones: at
cartilage's ν = 0.45 (λ/μ = 9) linear tetrahedra lock, stiffening the layer by several
per cent until the mesh is far finer than the DEA's; one quadratic element through the
thickness already holds the parabolic bulge of a thin bonded layer (the thin-layer
theory's own profile), and confined compression (a linear field) is exact. Mixed u–p
elements are not needed short of ν → 0.5, which the contract excludes (ν < 0.5).

The contact is carried by one pressure per front triangle (``trace``): row T of ``B``
is ∫_T n_T · φ_j dA over the triangle, so that B·u is each triangle's mean normal
displacement times its area and Bᵀp the nodal forces of pressures p (MPa). That is the
DEA's own unknown (one pressure per element), and it keeps the nodal forces of a
quadratic face, whose corners take no share of a uniform pressure, out of the contact
conditions.
"""

from __future__ import annotations

import functools
import os
from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp
from numpy.typing import NDArray
from scipy.sparse.linalg import splu
from skfem import Basis, ElementTetP2, ElementVector, FacetBasis, MeshTet
from skfem.assembly import Dofs
from skfem.models.elasticity import lame_parameters

from .extrusion import Layer

FloatArray = NDArray[np.float64]
IntArray = NDArray[np.intp]


@dataclass(frozen=True, eq=False)
class LayerModel:
    """A layer assembled: its stiffness on the free (unbonded) degrees of freedom.

    stiffness : (f, f) sparse, N/mm, its upper triangle ; trace : (m, f) sparse, mm² (``B`` above)
    areas_mm2 : (m,) flat areas of the front triangles ; dofs : all degrees of freedom
    free : (f,) the free ones among them ; doflocs_mm : (3, dofs) where each one sits
    """

    layer: Layer
    stiffness: sp.csr_matrix
    trace: sp.csr_matrix
    areas_mm2: FloatArray
    free: IntArray
    dofs: int
    doflocs_mm: FloatArray


ELEMENT = ElementVector(ElementTetP2())
#: Tetrahedra whose 30 × 30 matrices are formed at once: scikit-fem's basis values for a
#: chunk (about 18 MB, and some five times that while its matrices are formed) are made
#: and dropped in turn, never for the whole layer.
CHUNK_ELEMENTS = 2048


def facet_index(mesh: MeshTet, triangles: IntArray) -> IntArray:
    """(m,) scikit-fem facet numbers of ``triangles`` (m, 3) vertex indices."""
    n = mesh.p.shape[1]
    facets = np.sort(mesh.facets, axis=0).astype(np.int64)
    keys = (facets[0] * n + facets[1]) * n + facets[2]
    wanted = np.sort(triangles, axis=1).astype(np.int64)
    wanted_keys = (wanted[:, 0] * n + wanted[:, 1]) * n + wanted[:, 2]
    order = np.argsort(keys)
    found = order[np.searchsorted(keys, wanted_keys, sorter=order)]
    assert np.array_equal(keys[found], wanted_keys), "a front triangle is not a facet of the layer"
    return found


def element_matrices(gradients: FloatArray, weights: FloatArray, lam: float, mu: float) -> FloatArray:
    """(e, 30, 30) element stiffness ∫ σ(φ_j) : ε(φ_i) dV, σ = λ tr(ε) I + 2μ ε (N/mm;
    λ, μ in MPa), from the basis functions' gradients at the quadrature points,
    ``gradients`` (30, 3, 3, e, q): ∂(φ_i)_c/∂x_k, and their weights (e, q) mm³.

    The form of scikit-fem's ``linear_elasticity``, formed by batched matrix products
    instead of one pass over the arrays per pair of basis functions (900 for a quadratic
    tetrahedron): measured on the typical hip's refined layer (44,592 tetrahedra), 3.0 s
    against 18.0 s for ``asm``, both with scikit-fem's ``Basis``; with the gradients of
    ``_affine_basis`` the whole stiffness takes 1.9-2.0 s against 3.9-5.5 s
    (2026-12-22, interleaved, one thread), the same matrix to 9e-16 of its largest entry.
    """
    g = gradients * np.sqrt(weights)  # ∂φ_i/∂x_k √w
    strain = 0.5 * (g + g.transpose(0, 2, 1, 3, 4))
    strain = strain.transpose(3, 0, 1, 2, 4).reshape(g.shape[3], g.shape[0], -1)  # (e, 30, 9q)
    divergence = np.einsum("jiieq->ejq", g)  # (e, 30, q)
    return 2.0 * mu * (strain @ strain.transpose(0, 2, 1)) + lam * (divergence @ divergence.transpose(0, 2, 1))


@functools.cache
def _reference_basis() -> tuple[FloatArray, FloatArray]:
    """The basis on scikit-fem's reference tetrahedron (vertices 0, e₁, e₂, e₃, where
    the map to it is the identity): gradients (30, 3, 3, q) ∂(φ̂_i)_c/∂ξ_m and the
    quadrature weights (q,) (order 2, as every element's)."""
    reference = MeshTet(
        np.array([[0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0], [0.0, 0.0, 0.0, 1.0]]), np.arange(4)[:, None]
    )
    basis = Basis(reference, ELEMENT, intorder=2)
    return np.stack([phi[0].grad[:, :, 0, :] for phi in basis.basis]), basis.dx[0].copy()


def _affine_basis(mesh: MeshTet, elements: slice) -> tuple[FloatArray, FloatArray]:
    """The basis's gradients (30, 3, 3, e, q) and weights (e, q) on ``elements`` of
    ``mesh``, which are straight-sided: each is the reference tetrahedron through
    x = A ξ + x₀ (A's columns the edges from vertex 0), so ∇φ = A⁻ᵀ ∇̂φ̂ and dV = |det A| dξ,
    one 3 × 3 inverse an element instead of scikit-fem's ``Basis`` at every point
    (1.6 of the 5.3 s of the typical hip's refined layer)."""
    reference, weights = _reference_basis()
    corners = mesh.p[:, mesh.t[:, elements]]  # (3, 4, e)
    edges = (corners[:, 1:] - corners[:, :1]).transpose(2, 0, 1)  # (e, 3, 3): A, its columns the edges
    gradients = np.einsum("icmq,emk->ickeq", reference, np.linalg.inv(edges), optimize=True)
    return gradients, np.abs(np.linalg.det(edges))[:, None] * weights


def stiffness_matrix(mesh: MeshTet, youngs_mpa: float, poisson: float, column: IntArray) -> sp.csr_matrix:
    """(f, f) stiffness of the whole mesh on the free dofs, N/mm, its upper triangle only
    (it is symmetric; ``Factorised`` takes that half), assembled chunk by chunk.
    ``column`` : (N,) each dof's free index, −1 where it is fixed."""
    lam, mu = lame_parameters(youngs_mpa, poisson)
    n_el = mesh.t.shape[1]
    element_dofs = Dofs(mesh, ELEMENT).element_dofs  # (30, e)
    rows, cols, values = [], [], []
    for start in range(0, n_el, CHUNK_ELEMENTS):
        # Order 2 integrates the P2 stiffness exactly on straight-sided tetrahedra.
        chunk = slice(start, min(start + CHUNK_ELEMENTS, n_el))
        local = element_matrices(*_affine_basis(mesh, chunk), lam, mu)
        dofs = column[element_dofs[:, chunk].T].astype(np.int32)  # (e, 30)
        r = np.broadcast_to(dofs[:, :, None], local.shape)
        c = np.broadcast_to(dofs[:, None, :], local.shape)
        keep = (r >= 0) & (r <= c)  # free rows and columns, upper triangle
        rows.append(r[keep])
        cols.append(c[keep])
        values.append(local[keep])
        del local
    size = int(column.max()) + 1
    return sp.csr_matrix((np.concatenate(values), (np.concatenate(rows), np.concatenate(cols))), shape=(size, size))


def assemble(layer: Layer, youngs_mpa: float, poisson: float) -> LayerModel:
    """Stiffness (back face bonded; upper triangle) and contact trace of a layer; E in MPa."""
    mesh = MeshTet(np.ascontiguousarray(layer.points_mm.T), np.ascontiguousarray(layer.tets))
    front = FacetBasis(mesh, ELEMENT, facets=facet_index(mesh, layer.front), intorder=2)
    back = np.flatnonzero(np.all(mesh.facets >= layer.back_vertex_from, axis=0))
    free = front.complement_dofs(front.get_dofs(back).all())
    column = np.full(front.N, -1, dtype=np.intp)
    column[free] = np.arange(len(free))
    normal = layer.outward.T[:, :, None]  # (3, m, 1)
    values = np.stack(
        [
            np.einsum("itq,itq,tq->t", np.asarray(phi[0]), np.broadcast_to(normal, phi[0].shape), front.dx)
            for phi in front.basis
        ]
    )
    rows = np.broadcast_to(np.arange(len(layer.front)), values.shape)
    cols = column[front.element_dofs]
    keep = cols >= 0  # the back face's dofs are bonded (and take no share of the front's)
    trace = sp.csr_matrix((values[keep], (rows[keep], cols[keep])), shape=(len(layer.front), len(free)))
    areas, dofs, doflocs = front.dx.sum(axis=1), front.N, front.doflocs
    del front  # its gradients (130 MB on the typical hip's refined layer) are not needed
    return LayerModel(layer, stiffness_matrix(mesh, youngs_mpa, poisson, column), trace, areas, free, dofs, doflocs)


class Factorised:
    """A sparse symmetric positive-definite matrix, given by its upper triangle (CSR),
    factorised once and solved many times.

    Intel MKL's PARDISO (``pypardiso``, a parallel supernodal Cholesky with nested
    dissection) where it is installed (x86-64), else SciPy's SuperLU: measured here on
    the typical hip's layer in two quadratic elements through the thickness (91,476
    unknowns), PARDISO factorises in 1.4 s and SuperLU in 14.7 s
    (``benchmarks/bench_fe.py`` prints which one ran).
    """

    def __init__(self, upper: sp.csr_matrix):
        self.size = upper.shape[0]
        self.analyses_kept = 0
        self._upper: sp.csr_matrix | None = None
        self._lu = None
        try:
            import pypardiso
        except ImportError:  # aarch64 or a minimal install: SciPy's own
            self.name, self._pardiso = "superlu", None
        else:
            self.name = "pardiso"
            # pypardiso looks for MKL's library on every solver it makes (ldconfig, then
            # recursive globs of the environment: 0.4 s each here) unless
            # PYPARDISO_MKL_RT names it: found once (``_mkl_runtime``), then named.
            os.environ.setdefault("PYPARDISO_MKL_RT", _mkl_runtime())
            self._pardiso = pypardiso.PyPardisoSolver(mtype=2)  # real symmetric positive definite
        self.refactorise(upper)

    def refactorise(self, upper: sp.csr_matrix) -> None:
        """Factorise ``upper`` in place of the matrix held. When its sparsity pattern is the
        one held, PARDISO redoes only its numerical phase (22) and keeps the analysis (the
        nested-dissection ordering and the symbolic factor): on the typical hip's refined
        layer the analysis is 0.69 of the 1.24 s of a whole factorisation here. Any other
        pattern, or SuperLU, is factorised from the start."""
        if self._pardiso is None:
            full = (upper + sp.triu(upper, k=1).T).tocsc()
            self._lu = splu(full, permc_spec="MMD_AT_PLUS_A", diag_pivot_thresh=0.0, options={"SymmetricMode": True})
            return
        upper = _sorted_csr(upper)
        keep = self._upper is not None and _same_pattern(upper, self._upper)
        _pardiso_factorise(self._pardiso, upper, phase=22 if keep else 12)
        self._upper = upper
        self.analyses_kept += keep

    def solve(self, rhs: FloatArray) -> FloatArray:
        """x with A x = rhs; rhs (f,) or (f, k)."""
        if self._pardiso is None:
            return self._lu.solve(rhs)
        return self._pardiso.solve(self._upper, np.ascontiguousarray(rhs))

    def close(self) -> None:
        """Free the factor's memory (PARDISO keeps it outside Python's reach)."""
        if self._pardiso is not None:
            self._pardiso.free_memory(everything=True)
            self._pardiso = None
        self._lu = None


def _pardiso_factorise(solver, upper: sp.csr_matrix, phase: int) -> None:
    """PARDISO's phase 12 (analysis and numerical factorisation) or 22 (numerical only,
    on the analysis held) of ``upper``. pypardiso's public ``factorize`` is always phase
    12 and keeps a copy of the matrix to compare later solves with (57 MB on the typical
    hip's refined layer, 4.7 million entries): its checks and its one ctypes entry
    are called here instead, and the matrix it compares with is ``upper`` itself (held
    by ``Factorised``, never changed)."""
    solver._check_A(upper)
    solver.set_phase(phase)
    solver._call_pardiso(upper, np.zeros((upper.shape[0], 1)))
    solver.factorized_A = upper


def _sorted_csr(matrix: sp.spmatrix) -> sp.csr_matrix:
    csr = matrix.tocsr()
    csr.sort_indices()
    return csr


def _same_pattern(a: sp.csr_matrix, b: sp.csr_matrix) -> bool:
    return a.shape == b.shape and np.array_equal(a.indptr, b.indptr) and np.array_equal(a.indices, b.indices)


@functools.cache
def _mkl_runtime() -> str:
    """The path of the MKL runtime that pypardiso loads: the ``mkl`` distribution's own
    ``libmkl_rt`` by its installed file list (3 ms), else pypardiso's search (ldconfig,
    then two recursive globs of the environment: 0.78 s here, paid by each process's
    first twin), done once."""
    import importlib.metadata

    try:
        found = [f for f in importlib.metadata.files("mkl") or () if f.name.startswith("libmkl_rt.so")]
    except importlib.metadata.PackageNotFoundError:
        found = []
    for file in sorted(found, key=lambda f: len(str(f))):
        path = os.path.normpath(str(file.locate()))
        if os.path.exists(path):
            return path
    import pypardiso

    return pypardiso.PyPardisoSolver(mtype=2).libmkl._name


def solver_name() -> str:
    """The sparse solver ``Factorised`` will use here."""
    try:
        import pypardiso  # noqa: F401
    except ImportError:
        return "superlu"
    return "pardiso"
