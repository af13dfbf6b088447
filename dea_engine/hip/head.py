"""The femoral head's own shape (``geometry.head``): each spring's gap to it, per frame.

The sphere (``head`` left out, or ``{"shape": "sphere"}``) is the articulation's own
head, and its gaps are the ones meshing made, bit for bit as before. Any other head
changes each spring's gap by the difference of the two heads along that spring,

    gap_i = g_i + t_head(c_i, n_i) − t_sphere(c_i, n_i),

with c_i the spring's point (relative to the head centre), n_i its unit direction toward
the head, g_i the gap meshing gave against the sphere (the cap's radial clearance, a
CT socket's distance) and t(c, n) the signed distance from c along n to a surface, the
root nearer to c (``geometry.gaps_along`` for the sphere). The socket stays where the
geometry put it; only the head changes.

An ellipsoid about the head centre with semi-axes D = diag(a_x, a_y, a_z) in the joint
frame at the neutral posture is, in a frame whose posture rotation is Q (R_z(flexion)
R_x(adduction) R_y(internal rotation), ``loads.posture_rotations``, the rotation the
loads turn with), the surface |D⁻¹ Qᵀ x| = 1. Along c + t n that is the quadratic
|a + t b|² = 1, a = D⁻¹ Qᵀ c, b = D⁻¹ Qᵀ n: a closed form for every frame and spring at
once. With equal semi-axes it is the sphere again, to rounding
(``tests/test_head.py``).

A head that reaches through the socket before any load (a negative gap) is refused,
with the depth, the place and the frame. Units: mm.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from ..errors import InputError
from ..schemas import EllipsoidHead, Head
from .geometry import REGIONS, Articulation, gaps_along

FloatArray = NDArray[np.float64]

#: A gap this far below zero (mm) is rounding, taken as touching; below it the head
#: reaches through the socket.
TOUCHING_MM = 1e-9
#: Frames are turned a block at a time, each block's (frames x springs x 3) temporaries
#: kept near this many values (the gaps themselves are frames x springs, like the result).
BLOCK_VALUES = 250_000


def is_sphere(head: Head | None) -> bool:
    """True when the head is the articulation's own sphere."""
    return head is None or head.shape == "sphere"


def check_semi_axes(head: EllipsoidHead, radius_mm: float, thickness_mm: float, path: str) -> None:
    """``InputError`` at the semi-axis that differs from the head radius by more than the
    cartilage is thick: its head would either reach through the layer or never meet it."""
    for i, axis in enumerate(head.semi_axes_mm):
        if abs(axis - radius_mm) > thickness_mm:
            raise InputError.at(
                f"{path}.semi_axes_mm[{i}]",
                f"{axis:g} mm differs from the head radius {radius_mm:.4g} mm by more than the cartilage's "
                f"{thickness_mm:g} mm",
            )


def ellipsoid_distances(
    points: FloatArray, directions: FloatArray, semi_axes_mm: FloatArray, rotations: FloatArray
) -> FloatArray:
    """(k, n) signed distance from each point (n, 3) along its direction (n, 3) to the
    ellipsoid turned by each rotation (k, 3, 3): the root of |a + t b| = 1 nearer to the
    point (negative inside the ellipsoid); inf where the line misses it.

    The quadratic's coefficients are quadratic forms of one symmetric matrix a frame,
    M_k = Q_k D⁻² Q_kᵀ: |b|² = nᵀM n, a·b = cᵀM n, |a|² = cᵀM c. Each is M's six
    entries (k, 6) times the six products of the spring's coordinates (6, n): three
    matrix products for every frame and spring at once."""
    inverse_squared = 1.0 / np.asarray(semi_axes_mm, dtype=np.float64) ** 2
    m = np.einsum("kij,j,klj->kil", rotations, inverse_squared, rotations)  # (k, 3, 3)
    rows, cols = np.triu_indices(3)
    weights = np.where(rows == cols, 1.0, 2.0)  # an off-diagonal entry counts twice
    entries = m[:, rows, cols] * weights  # (k, 6)

    def form(u: FloatArray, v: FloatArray) -> FloatArray:  # (k, n): uᵀ M_k v
        symmetric = 0.5 * (u[:, rows] * v[:, cols] + u[:, cols] * v[:, rows])  # (n, 6)
        return entries @ symmetric.T

    bb, ab, aa = form(directions, directions), form(points, directions), form(points, points)
    discriminant = ab**2 - bb * (aa - 1.0)
    hits = discriminant >= 0.0
    root = np.sqrt(np.where(hits, discriminant, 0.0))
    near, far = (-ab - root) / bb, (-ab + root) / bb
    return np.where(hits, np.where(np.abs(near) <= np.abs(far), near, far), np.inf)


def cannot_reach_through(articulation: Articulation, head: EllipsoidHead) -> bool:
    """True when no posture can put the head through the socket: the head lies inside the
    ball of its largest semi-axis A, whatever its turn, so along each spring it is no
    nearer than that ball, and if the ball leaves every gap open, so does the head. One
    pass over the springs, instead of every frame's (``frame_gaps``)."""
    points, directions = articulation.centroids_mm, articulation.normals
    ball = gaps_along(points, directions, max(head.semi_axes_mm))
    with np.errstate(invalid="ignore"):
        bound = articulation.gaps_mm + (ball - gaps_along(points, directions, articulation.radius_mm))
    return bool(np.all(np.isnan(bound) | (bound >= -TOUCHING_MM)))


def frame_gaps(
    articulation: Articulation,
    head: Head | None,
    rotations: FloatArray,
    labels: tuple[str, ...],
    path: str = "geometry.head",
) -> FloatArray | None:
    """(k, n) each frame's spring gaps (mm) to the head turned by that frame's posture
    rotation (``rotations`` (k, 3, 3)), or None for the sphere (the articulation's own
    gaps then hold in every frame). ``InputError`` at ``path`` where the head reaches
    through the socket before any load."""
    if is_sphere(head):
        return None
    assert isinstance(head, EllipsoidHead)
    points, directions = articulation.centroids_mm, articulation.normals
    sphere = gaps_along(points, directions, articulation.radius_mm)
    block = max(1, BLOCK_VALUES // max(len(points), 1))
    gaps = np.empty((len(rotations), len(points)))
    for first in range(0, len(rotations), block):
        part = slice(first, first + block)
        shaped = ellipsoid_distances(points, directions, np.asarray(head.semi_axes_mm), rotations[part])
        with np.errstate(invalid="ignore"):  # inf - inf where a spring misses both heads
            gaps[part] = np.where(np.isfinite(articulation.gaps_mm), articulation.gaps_mm + (shaped - sphere), np.inf)
    gaps[np.isnan(gaps)] = np.inf
    if np.any(gaps < -TOUCHING_MM):
        k, i = np.unravel_index(int(np.argmin(gaps)), gaps.shape)
        where = np.round(articulation.centroids_mm[i], 2).tolist()
        raise InputError.at(
            path,
            f"the head reaches {-gaps[k, i]:.3g} mm through the socket before any load, at the spring at {where} mm "
            f"from the head centre ({REGIONS[articulation.regions[i]]}) in frame '{labels[k]}': a smaller semi-axis "
            "there, or a socket with clearance",
        )
    return np.maximum(gaps, 0.0)
