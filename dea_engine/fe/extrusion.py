"""The cartilage as a continuum: the articular surface extruded into a layer of tetrahedra.

The DEA's surface mesh (its triangles are the DEA's elements) is the layer's *front*
face, the one that touches the head. Every vertex is pushed away from the head by the
thickness ``h`` along its extrusion direction (radial on a sphere; the mean of its faces'
outward normals on a CT mesh), in ``layers`` equal steps. Each triangle then sweeps a
prism per step, cut into three tetrahedra by the rule "a quadrilateral side's diagonal
starts at its lower-numbered bottom vertex", which neighbouring prisms agree on, so the
tetrahedra conform without a search. The *back* face is the last step's surface (bonded
to bone), the rim of the layer its sides (traction-free).

Refinement ``splits``: each triangle cut into four at its edge midpoints (projected onto
the sphere when the surface lies on one), ``splits`` times, before extruding. The
children keep their parent DEA element's index (``parent``), so that FE pressures come
back per DEA element.

A surface that curves more tightly than the thickness (the extruded vertices cross) makes
tetrahedra turned inside out: the layer is refused (``LayerError``), naming how many.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from ..mesh_edges import unique_edges

FloatArray = NDArray[np.float64]
IntArray = NDArray[np.intp]

#: A surface whose vertices all lie this close (relative) to one radius is a sphere:
#: split midpoints are projected back onto it.
ON_SPHERE_TOLERANCE = 1e-6


class LayerError(ValueError):
    """The surface cannot be extruded into a valid layer (the message says why)."""


@dataclass(frozen=True, eq=False)
class Layer:
    """A layer of tetrahedra (mm, the head centre at the origin).

    points_mm : (p, 3) ; tets : (4, t) vertex indices (scikit-fem's layout)
    front : (m, 3) vertex indices of the front triangles (the contact faces)
    parent : (m,) the DEA element each front triangle belongs to
    outward : (m, 3) unit contact direction of each front triangle, away from the head
    back_vertex_from : first vertex index of the back surface (vertices >= it are bonded)
    """

    points_mm: FloatArray
    tets: IntArray
    front: IntArray
    parent: IntArray
    outward: FloatArray
    back_vertex_from: int


def split_triangles(
    vertices: FloatArray, faces: IntArray, directions: FloatArray, on_sphere: bool
) -> tuple[FloatArray, IntArray, FloatArray, IntArray]:
    """Each triangle cut into four at its edge midpoints.

    Returns vertices (v', 3), faces (4n, 3), extrusion directions (v', 3) and each new
    face's old face (4n,). Midpoints go onto the sphere when ``on_sphere``.
    """
    n, nv = len(faces), len(vertices)
    unique, which = unique_edges(faces)
    which = which + nv  # midpoint vertex of edges ab, bc, ca
    mid = 0.5 * (vertices[unique[:, 0]] + vertices[unique[:, 1]])
    mid_dir = directions[unique[:, 0]] + directions[unique[:, 1]]
    mid_dir /= np.linalg.norm(mid_dir, axis=1, keepdims=True)
    if on_sphere:
        radius = 0.5 * (np.linalg.norm(vertices[unique[:, 0]], axis=1) + np.linalg.norm(vertices[unique[:, 1]], axis=1))
        mid = mid / np.linalg.norm(mid, axis=1, keepdims=True) * radius[:, None]
    a, b, c = faces.T
    ab, bc, ca = which
    children = np.concatenate([np.stack(t, axis=1) for t in ((a, ab, ca), (ab, b, bc), (ca, bc, c), (ab, bc, ca))])
    return (
        np.concatenate([vertices, mid]),
        children,
        np.concatenate([directions, mid_dir]),
        np.tile(np.arange(n), 4),
    )


def extrusion_directions(vertices: FloatArray, faces: IntArray, outward: FloatArray) -> FloatArray:
    """(v, 3) unit direction of each vertex away from the head: radial on a sphere,
    else the area-weighted mean of its faces' ``outward`` normals (m, 3)."""
    if on_a_sphere(vertices):
        return vertices / np.linalg.norm(vertices, axis=1, keepdims=True)
    p = vertices[faces]
    area = 0.5 * np.linalg.norm(np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0]), axis=1)
    total = np.zeros_like(vertices)
    for corner in range(3):  # three vectorised scatters, not a loop over elements
        np.add.at(total, faces[:, corner], outward * area[:, None])
    length = np.linalg.norm(total, axis=1, keepdims=True)
    if np.any(length == 0):
        raise LayerError("a vertex belongs to no face with an area: the surface cannot be extruded")
    return total / length


def on_a_sphere(vertices: FloatArray) -> bool:
    """True when every vertex lies on one sphere about the origin."""
    r = np.linalg.norm(vertices, axis=1)
    return bool(np.ptp(r) <= ON_SPHERE_TOLERANCE * r.max())


def extrude(
    vertices: FloatArray,
    faces: IntArray,
    outward: FloatArray,
    thickness_mm: float,
    layers: int = 1,
    splits: int = 0,
) -> Layer:
    """The layer under a surface (module docstring).

    vertices : (v, 3) mm, relative to the head centre ; faces : (n, 3)
    outward : (n, 3) unit direction of each face away from the head (the DEA's spring
        direction reversed)
    """
    vertices = np.asarray(vertices, dtype=np.float64)
    faces = np.asarray(faces, dtype=np.intp)
    outward = np.asarray(outward, dtype=np.float64)
    sphere = on_a_sphere(vertices)
    directions = extrusion_directions(vertices, faces, outward)
    parent = np.arange(len(faces))
    for _ in range(splits):
        vertices, faces, directions, old = split_triangles(vertices, faces, directions, sphere)
        parent = parent[old]
    if sphere:
        centroid = vertices[faces].mean(axis=1)
        face_outward = centroid / np.linalg.norm(centroid, axis=1, keepdims=True)
    else:
        face_outward = outward[parent]
    nv = len(vertices)
    points = np.concatenate([vertices + directions * (thickness_mm * k / layers) for k in range(layers + 1)])
    lo, mid, hi = np.sort(faces, axis=1).T
    tets = []
    for step in range(layers):
        b, t = step * nv, (step + 1) * nv
        tets += [
            np.stack([lo + b, mid + b, hi + b, hi + t]),
            np.stack([lo + b, mid + b, mid + t, hi + t]),
            np.stack([lo + b, lo + t, mid + t, hi + t]),
        ]
    tets = np.concatenate(tets, axis=1)
    check_orientation(points, tets, vertices, np.sort(faces, axis=1), directions, layers)
    return Layer(points, tets, faces, parent, face_outward, layers * nv)


def signed_volumes(points: FloatArray, tets: IntArray) -> FloatArray:
    """(t,) six times each tetrahedron's signed volume, mm³."""
    a, b, c, d = (points[tets[k]] for k in range(4))
    return np.einsum("ij,ij->i", np.cross(b - a, c - a), d - a)


def check_orientation(
    points: FloatArray,
    tets: IntArray,
    vertices: FloatArray,
    sorted_faces: IntArray,
    directions: FloatArray,
    layers: int,
) -> None:
    """Refuse a layer with a tetrahedron turned inside out or flat. In a sound prism the
    three tetrahedra (in ``extrude``'s vertex order) have the signs +s, −s, +s, where s is
    the sign of (b − a) × (c − a) · extrusion on its sorted bottom triangle; one that
    differs means the extruded vertices crossed."""
    a, b, c = (vertices[sorted_faces[:, k]] for k in range(3))
    sweep = directions[sorted_faces].mean(axis=1)
    sign = np.sign(np.einsum("ij,ij->i", np.cross(b - a, c - a), sweep))
    expected = np.tile(np.concatenate([sign, -sign, sign]), layers)
    volume = signed_volumes(points, tets)
    scale = np.abs(volume).max(initial=0.0)
    bad = (volume * expected <= 1e-12 * scale) | (expected == 0)
    if np.any(bad):
        prisms = np.unique(np.flatnonzero(bad) % len(sorted_faces))
        raise LayerError(
            f"the layer extruded by the cartilage thickness turns inside out at {len(prisms)} of "
            f"{len(sorted_faces)} elements (the surface curves more tightly than the thickness, "
            "or folds): a finite-element twin cannot be made of it"
        )
