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

A mesh head (CT, MRI) has no closed form: its distances are ray–triangle intersections
(``head_mesh``). A head that reaches through the socket before any load (a negative
gap) is refused, with the depth, the place and the frame, and so is one with no surface
where a spring meets the sphere. Units: mm.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
import trimesh
from numpy.typing import NDArray

from ..errors import InputError
from ..schemas import EllipsoidHead, Head, HipGeometry, MeshHead, OutlineHead, RadiographGeometry
from . import head_mesh, head_outline
from .geometry import REGIONS, Articulation, fit_circle, gaps_along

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


@dataclass(frozen=True)
class PreparedHead:
    """A head that is not the sphere, checked and ready: ``distances(points (n, 3),
    directions (n, 3), rotations (k, 3, 3))`` -> (k, n) the signed distance along each
    spring to the head turned by each rotation (the nearer root; inf: no surface there),
    the largest distance of its surface from the centre (mm), and whether the door's
    one-pass check (``cannot_reach_through``) is all it needs: true for a closed form
    that meets every spring; a mesh may be open, folded or out of reach of the walk,
    and only every frame's gaps show it."""

    distances: Callable[[FloatArray, FloatArray, FloatArray], FloatArray]
    outer_radius_mm: float
    one_pass_check: bool


def prepared(
    head: Head | None,
    articulation: Articulation,
    thickness_mm: float,
    path: str = "geometry.head",
    geometry: HipGeometry | None = None,
) -> PreparedHead | None:
    """The request's head checked and made ready (None for the sphere); ``InputError`` at
    ``path`` for an ellipsoid beyond the cartilage (``check_semi_axes``), a mesh that
    cannot be a head (``head_mesh.head_surface``) or an outline that cannot
    (``outline_of``; it needs the radiograph ``geometry``)."""
    if is_sphere(head):
        return None
    if isinstance(head, OutlineHead):
        shape = outline_of(geometry, articulation, thickness_mm, path)
        return PreparedHead(
            lambda p, d, r: head_outline.outline_distances(shape, p, d, r),
            shape.radius_mm + max(shape.max_deviation_mm, 0.0),
            True,
        )
    if isinstance(head, EllipsoidHead):
        check_semi_axes(head, articulation.radius_mm, thickness_mm, path)
        axes = np.asarray(head.semi_axes_mm, dtype=np.float64)
        return PreparedHead(lambda p, d, r: ellipsoid_distances(p, d, axes, r), float(axes.max()), True)
    assert isinstance(head, MeshHead)
    surface = head_mesh.head_surface(head, articulation.head_center_mm, path)
    radius = articulation.radius_mm

    def distances(points: FloatArray, directions: FloatArray, rotations: FloatArray) -> FloatArray:
        try:
            return head_mesh.mesh_distances(surface, points, directions, rotations, radius)
        except head_mesh.UndecidedRays as rays:
            if rays.off_edge > rays.undecided / 2:
                why = (
                    f"{rays.off_edge} of {rays.total} springs' rays ran off its edge: "
                    "the head mesh is open where the socket needs it"
                )
            else:
                why = (
                    f"the springs cannot follow this surface ({rays.undecided} of {rays.total} rays met it where it "
                    "folds or is not seen from the head centre): a head mesh must be star-shaped about the head "
                    "centre where the socket meets it"
                )
            raise InputError.at(path, why) from None

    return PreparedHead(
        distances,
        surface.outer_radius_mm,
        False,
    )


def outline_of(
    geometry: HipGeometry | None, articulation: Articulation, thickness_mm: float, path: str
) -> head_outline.OutlineHead:
    """The outline head of a radiograph's digitised head contour (``head_outline``);
    ``InputError`` at ``path`` without one, or where the outline strays from its circle
    by more than the cartilage is thick."""
    contour = None
    if isinstance(geometry, RadiographGeometry):
        spacing = geometry.pixel_spacing_mm or 1.0
        given = geometry.femoral_head.contour_mm or geometry.femoral_head.contour_px
        scale = 1.0 if geometry.femoral_head.contour_mm is not None else spacing
        contour = None if given is None else np.asarray(given, dtype=np.float64) * scale
    if contour is None:
        raise InputError.at(
            f"{path}.shape",
            "'outline' is a radiograph's head made from its digitised femoral_head.contour_mm (or _px): "
            "this geometry has none",
        )
    centre, radius, _ = fit_circle(contour, "geometry.femoral_head.contour")
    shape = head_outline.outline_head(contour, centre, radius, path)
    deviation = np.abs(np.hypot(*(contour - centre).T) - radius).max()
    if deviation > thickness_mm:
        raise InputError.at(
            path,
            f"the outline strays {deviation:.3g} mm from its fitted circle, more than the cartilage's "
            f"{thickness_mm:g} mm",
        )
    return shape


def cannot_reach_through(articulation: Articulation, head: PreparedHead) -> bool:
    """True when no posture can put the head through the socket: the head lies inside the
    ball of its largest radius A (an ellipsoid's largest semi-axis, a mesh's furthest
    vertex), whatever its turn, so along each spring it is no nearer than that ball, and
    if the ball leaves every gap open, so does the head. One pass over the springs,
    instead of every frame's (``frame_gaps``)."""
    points, directions = articulation.centroids_mm, articulation.normals
    ball = gaps_along(points, directions, head.outer_radius_mm)
    with np.errstate(invalid="ignore"):
        bound = articulation.gaps_mm + (ball - gaps_along(points, directions, articulation.radius_mm))
    return bool(np.all(np.isnan(bound) | (bound >= -TOUCHING_MM)))


def frame_gaps(
    articulation: Articulation,
    head: PreparedHead | None,
    rotations: FloatArray,
    labels: tuple[str, ...],
    path: str = "geometry.head",
) -> FloatArray | None:
    """(k, n) each frame's spring gaps (mm) to the head turned by that frame's posture
    rotation (``rotations`` (k, 3, 3)), or None for the sphere (the articulation's own
    gaps then hold in every frame). ``InputError`` at ``path`` where the head reaches
    through the socket before any load, or has no surface where a spring meets the
    sphere (a mesh open where the socket needs it)."""
    if head is None:
        return None
    points, directions = articulation.centroids_mm, articulation.normals
    sphere = gaps_along(points, directions, articulation.radius_mm)
    block = max(1, BLOCK_VALUES // max(len(points), 1))
    gaps = np.empty((len(rotations), len(points)))
    for first in range(0, len(rotations), block):
        part = slice(first, first + block)
        shaped = head.distances(points, directions, rotations[part])
        with np.errstate(invalid="ignore"):  # inf - inf where a spring misses both heads
            gaps[part] = np.where(np.isfinite(articulation.gaps_mm), articulation.gaps_mm + (shaped - sphere), np.inf)
    gaps[np.isnan(gaps)] = np.inf
    missing = np.isinf(gaps) & np.isfinite(articulation.gaps_mm) & np.isfinite(sphere)
    if np.any(missing):
        k, i = np.unravel_index(int(np.argmax(missing)), gaps.shape)
        raise InputError.at(
            path,
            f"the head has no surface along the spring at {_place(articulation, i)} in frame '{labels[k]}' "
            "(a head mesh open where the socket needs it)",
        )
    if np.any(gaps < -TOUCHING_MM):
        k, i = np.unravel_index(int(np.argmin(gaps)), gaps.shape)
        raise InputError.at(
            path,
            f"the head reaches {-gaps[k, i]:.3g} mm through the socket before any load, at the spring at "
            f"{_place(articulation, i)} in frame '{labels[k]}': a smaller head there, or a socket with clearance",
        )
    return np.maximum(gaps, 0.0)


def _place(articulation: Articulation, i: int) -> str:
    where = np.round(articulation.centroids_mm[i], 2).tolist()
    return f"{where} mm from the head centre ({REGIONS[articulation.regions[i]]})"


def surface_points(head: Head, articulation: Articulation, geometry: HipGeometry | None = None) -> FloatArray:
    """(m, 3) points on a head that is not the sphere, relative to its centre, at the
    neutral posture: an ellipsoid's or an outline head's over 2,562 near-uniform
    directions (an icosphere's vertices: u / |D⁻¹u|, (R + δ(u)) u), a mesh's vertices."""
    directions = trimesh.creation.icosphere(subdivisions=4).vertices
    if isinstance(head, EllipsoidHead):
        return directions / np.linalg.norm(directions / np.asarray(head.semi_axes_mm), axis=1, keepdims=True)
    if isinstance(head, OutlineHead):
        shape = outline_of(geometry, articulation, np.inf, "geometry.head")
        return (shape.radius_mm + shape.deviation(directions))[:, None] * directions
    assert isinstance(head, MeshHead)
    return np.asarray(head.vertices_mm, dtype=np.float64) - articulation.head_center_mm


def sphericity_mm(head: Head | None, articulation: Articulation, geometry: HipGeometry | None = None) -> float:
    """``head_sphericity_mm`` (CONTRACT.md): the largest distance of the head's surface
    points (``surface_points``) from their least-squares sphere (the algebraic fit
    |x|² = 2 c·x + k, centre c and radius √(k + |c|²) free); 0 for the sphere."""
    if is_sphere(head):
        return 0.0
    assert head is not None
    points = surface_points(head, articulation, geometry)
    design = np.column_stack([2.0 * points, np.ones(len(points))])
    (cx, cy, cz, k), *_ = np.linalg.lstsq(design, np.einsum("ij,ij->i", points, points), rcond=None)
    centre = np.array([cx, cy, cz])
    radius = np.sqrt(k + centre @ centre)
    return float(np.max(np.abs(np.linalg.norm(points - centre, axis=1) - radius)))
