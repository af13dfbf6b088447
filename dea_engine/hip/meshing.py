"""Triangle meshes of a region of a sphere, of near-equal element area.

The region is given by a vectorised predicate on unit directions and, optionally, its
boundary loops (unit vectors, each closed). The mesh follows seed sec. 3 ("small areas
ΔS_i ... at approximately 1 mm² per spring"):

1. Interior nodes come from a Fibonacci lattice over the whole sphere. Its pole is
   turned onto the region's centre direction, and its density is chosen so that the
   triangles have about ``element_area_mm2`` each. Lattice nodes closer to a boundary
   than half a spacing are dropped, and the boundary loops, resampled along great
   circles at the same spacing, are added, so the mesh edge follows the rim.
2. The nodes are projected stereographically from the antipode of the centre direction
   and triangulated by Delaunay (scipy). A triangle is kept when its centroid lies in
   the region.
3. Each element's area is the exact area of its spherical triangle (Van Oosterom &
   Strackee), and its spring point is its centroid pushed out onto the sphere. The areas
   therefore sum to the area of the meshed spherical polygon, which differs from the
   region's area by the discretisation of its boundary only.

trimesh supplies the triangle bookkeeping (unused nodes dropped, consistent winding).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
import trimesh
from numpy.typing import NDArray
from scipy.spatial import Delaunay, cKDTree

FloatArray = NDArray[np.float64]
IntArray = NDArray[np.intp]
Predicate = Callable[[FloatArray], NDArray[np.bool_]]


@dataclass(frozen=True, eq=False)
class SphereMesh:
    """A triangulated region of the head sphere.

    vertices_mm : (v, 3), on the sphere, relative to the head centre
    faces : (n, 3) int, wound so that normals point away from the centre
    centroids_mm : (n, 3), each element's centroid on the sphere (its spring point)
    areas_mm2 : (n,), exact spherical triangle areas
    """

    vertices_mm: FloatArray
    faces: IntArray
    centroids_mm: FloatArray
    areas_mm2: FloatArray


def fibonacci_directions(count: int, pole: FloatArray) -> FloatArray:
    """(count, 3) near-uniform unit vectors, their lattice pole along ``pole``."""
    k = np.arange(count) + 0.5
    z = 1.0 - 2.0 * k / count
    phi = np.pi * (3.0 - np.sqrt(5.0)) * k
    r = np.sqrt(1.0 - z**2)
    local = np.stack([r * np.cos(phi), r * np.sin(phi), z], axis=1)
    return local @ frame_from_axis(pole)


def frame_from_axis(axis: FloatArray) -> FloatArray:
    """(3, 3) rows e1, e2, axis: an orthonormal frame whose third row is ``axis``."""
    axis = np.asarray(axis, dtype=np.float64) / np.linalg.norm(axis)
    helper = np.eye(3)[np.argmin(np.abs(axis))]
    e1 = np.cross(axis, helper)
    e1 /= np.linalg.norm(e1)
    return np.stack([e1, np.cross(axis, e1), axis])


def stereographic(directions: FloatArray, centre: FloatArray) -> FloatArray:
    """(m, 2) projection of unit vectors from the antipode of ``centre`` (centre -> origin)."""
    frame = frame_from_axis(centre)
    local = directions @ frame.T
    denominator = 1.0 + local[:, 2:3]
    at_antipode = denominator[:, 0] < 1e-12
    out = local[:, :2] / np.where(at_antipode[:, None], 1.0, denominator)
    out[at_antipode] = (1e12, 0.0)  # the antipode goes to infinity: keep it finite, far outside
    return out


def great_circle_resample(loop: FloatArray, spacing_rad: float, closed: bool = True) -> FloatArray:
    """Unit vectors along the great-circle arcs joining ``loop``'s points, at most
    ``spacing_rad`` apart (the closing arc included when ``closed``)."""
    points = loop / np.linalg.norm(loop, axis=1, keepdims=True)
    ends = np.roll(points, -1, axis=0) if closed else points[1:]
    starts = points if closed else points[:-1]
    angles = np.arccos(np.clip(np.einsum("ij,ij->i", starts, ends), -1.0, 1.0))
    steps = np.maximum(1, np.ceil(angles / spacing_rad).astype(np.intp))
    arc = np.repeat(np.arange(len(starts)), steps)
    t = (np.arange(len(arc)) - np.repeat(np.cumsum(steps) - steps, steps)) / steps[arc]
    angle = angles[arc]
    # Slerp; a zero-length arc (repeated point) keeps its start.
    safe = np.where(angle > 1e-12, angle, 1.0)
    w0 = np.where(angle > 1e-12, np.sin((1 - t) * angle) / np.sin(safe), 1.0)
    w1 = np.where(angle > 1e-12, np.sin(t * angle) / np.sin(safe), 0.0)
    out = w0[:, None] * starts[arc] + w1[:, None] * ends[arc]
    return out if closed else np.concatenate([out, points[-1:]])


def spherical_triangle_areas(a: FloatArray, b: FloatArray, c: FloatArray) -> FloatArray:
    """(n,) areas on the unit sphere of triangles with unit-vector corners (n, 3) each
    (Van Oosterom & Strackee 1983: tan(E/2) = |a·(b×c)| / (1 + a·b + b·c + c·a))."""
    triple = np.abs(np.einsum("ij,ij->i", a, np.cross(b, c)))
    denominator = 1.0 + np.einsum("ij,ij->i", a, b) + np.einsum("ij,ij->i", b, c) + np.einsum("ij,ij->i", c, a)
    return 2.0 * np.arctan2(triple, denominator)


def lattice_count(radius_mm: float, element_area_mm2: float) -> int:
    """Nodes on the whole sphere for triangles of about ``element_area_mm2`` (a sphere of
    N lattice nodes triangulates into about 2N triangles)."""
    return max(12, int(2.0 * np.pi * radius_mm**2 / element_area_mm2 + 0.5))


#: Above this many elements (over the region) the structured mesher takes over from the
#: conforming Delaunay one, whose cost grows to seconds (3 s for 5e5 nodes here).
STRUCTURED_ABOVE_ELEMENTS = 250_000


def structured_sphere(radius_mm: float, element_area_mm2: float) -> tuple[FloatArray, NDArray[np.intp]]:
    """An equiangular cube-sphere: each cube face an N x N grid of equal angles, two
    triangles a cell, projected onto the sphere (cell areas within about √2 of each
    other). Returns unit vertices (6 (N+1)², 3) and faces (12 N², 3); vertices on the
    cube's seams repeat (faces are independent springs, so nothing needs them merged)."""
    n = max(1, int(np.ceil(np.sqrt(4.0 * np.pi * radius_mm**2 / (12.0 * element_area_mm2)))))
    t = np.tan(np.linspace(-np.pi / 4, np.pi / 4, n + 1))
    a, b = np.meshgrid(t, t, indexing="ij")
    one = np.ones_like(a)
    faces_xyz = [(one, a, b), (-one, b, a), (a, one, b), (b, -one, a), (a, b, one), (b, a, -one)]
    vertices = np.concatenate([np.stack([x.ravel(), y.ravel(), z.ravel()], axis=1) for x, y, z in faces_xyz])
    vertices /= np.linalg.norm(vertices, axis=1, keepdims=True)
    grid = np.arange((n + 1) ** 2).reshape(n + 1, n + 1)
    p, q, r, w = grid[:-1, :-1].ravel(), grid[1:, :-1].ravel(), grid[1:, 1:].ravel(), grid[:-1, 1:].ravel()
    cell = np.concatenate([np.stack([p, q, r], axis=1), np.stack([p, r, w], axis=1)])
    offsets = (np.arange(6) * (n + 1) ** 2)[:, None, None]
    return vertices, (cell[None, :, :] + offsets).reshape(-1, 3)


def mesh_region(
    inside: Predicate,
    centre: FloatArray,
    radius_mm: float,
    element_area_mm2: float,
    boundaries: list[FloatArray] = (),  # type: ignore[assignment]
) -> SphereMesh:
    """Mesh the part of the sphere (radius ``radius_mm``) where ``inside`` holds.

    Parameters
    ----------
    inside : unit directions (m, 3) -> (m,) bool
    centre : (3,) the projection's origin; its antipode must lie outside the region
    boundaries : closed loops (k, 3) of unit vectors on the region's edge
    """
    count = lattice_count(radius_mm, element_area_mm2)
    spacing = np.sqrt(4.0 * np.pi / count)  # angular spacing of the lattice, rad
    lattice = fibonacci_directions(count, centre)
    keep = inside(lattice)
    if 2 * np.count_nonzero(keep) > STRUCTURED_ABOVE_ELEMENTS:
        return _structured_region(inside, radius_mm, element_area_mm2)
    rims = [great_circle_resample(loop, spacing) for loop in boundaries if len(loop) >= 2]
    if rims:
        rim = np.concatenate(rims)
        # Drop lattice nodes crowding the rim: closer than half a spacing (as a chord).
        crowded = cKDTree(rim).query(lattice[keep], k=1, distance_upper_bound=0.5 * spacing)[0] < np.inf
        nodes = np.concatenate([lattice[keep][~crowded], rim])
    else:
        nodes = lattice[keep]
    if len(nodes) < 3:
        return SphereMesh(np.zeros((0, 3)), np.zeros((0, 3), dtype=np.intp), np.zeros((0, 3)), np.zeros(0))
    triangles = Delaunay(stereographic(nodes, centre)).simplices
    corners = nodes[triangles]
    centroid_dirs = corners.mean(axis=1)
    centroid_dirs /= np.linalg.norm(centroid_dirs, axis=1, keepdims=True)
    triangles = triangles[inside(centroid_dirs)]
    mesh = trimesh.Trimesh(nodes * radius_mm, triangles, process=False)
    mesh.remove_unreferenced_vertices()
    return _finish(np.asarray(mesh.vertices, dtype=np.float64), np.asarray(mesh.faces, dtype=np.intp), radius_mm)


def _structured_region(inside: Predicate, radius_mm: float, element_area_mm2: float) -> SphereMesh:
    """The structured mesher's faces whose centroid lies in the region (the rim is then
    a staircase of elements, an error of the order of the element size)."""
    unit, faces = structured_sphere(radius_mm, element_area_mm2)
    centroids = unit[faces].sum(axis=1)
    faces = faces[inside(centroids / np.linalg.norm(centroids, axis=1, keepdims=True))]
    used, faces = np.unique(faces, return_inverse=True)
    return _finish(unit[used] * radius_mm, faces.reshape(-1, 3).astype(np.intp), radius_mm)


def _finish(vertices: FloatArray, faces: NDArray[np.intp], radius_mm: float) -> SphereMesh:
    """Outward winding, spherical centroids and exact spherical areas of a sphere mesh."""
    faces = faces.copy()
    # Wind every face so that its normal points away from the centre (outward).
    a, b, c = (vertices[faces[:, k]] for k in range(3))
    inward = np.einsum("ij,ij->i", np.cross(b - a, c - a), a + b + c) < 0
    faces[inward] = faces[inward][:, [0, 2, 1]]
    unit = vertices / radius_mm
    a, b, c = (unit[faces[:, k]] for k in range(3))
    centroids = a + b + c
    centroids /= np.linalg.norm(centroids, axis=1, keepdims=True)
    areas = spherical_triangle_areas(a, b, c) * radius_mm**2
    return SphereMesh(vertices, faces, centroids * radius_mm, areas)
