"""A femoral head given as a triangle mesh (``geometry.head``, ``"shape": "mesh"``: a CT
or MRI surface): its checks, and the distance from each spring along its direction to it,
in every frame's posture.

The distance is an exact ray–triangle intersection with the mesh as given (its faceting
is the user's; ``tests/test_head_mesh.py`` shows an icosphere's error falling with
refinement). A head is nearly a sphere about its centre, so each ray is started on the
face nearest to where it meets the head's sphere and walks across neighbouring faces:

1. the ray c + t n meets the plane of face f at t = ((v₀ − c)·N)/(n·N), N the face's
   normal (v₁ − v₀) × (v₂ − v₀);
2. that point's barycentric coordinates λⱼ = ((vⱼ₊₂ − vⱼ₊₁) × (p − vⱼ₊₁))·N / |N|² say
   whether it is inside f (every λⱼ ≥ 0); if not, the ray goes on to the face across the
   edge opposite the most negative λⱼ.

Every ray walks at once as numpy arrays (a few steps: the start faces come from a table
over directions, ``DIRECTION_CELLS`` cells a cube side, each cell's nearest face). A
ray that has not settled after ``MAX_WALK_STEPS`` steps, or that walked off the mesh's
boundary, is decided by testing it against every face (Möller–Trumbore), the slow and
certain way; a ray that meets no face there finds the head open where the socket needs
it, and the request is refused.

Turning the head by a frame's posture rotation Q about its centre is turning the springs
by Qᵀ: the mesh is prepared once (``head_surface``) and every frame reuses it.
Units: mm.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray
from scipy.spatial import cKDTree

from ..errors import InputError
from ..schemas import MeshHead
from .geometry import gaps_along

FloatArray = NDArray[np.float64]
IntArray = NDArray[np.intp]

#: Cells along each side of each of the cube's six faces in the start-face table: about
#: as many cells as a 20,000-face head has faces, so a walk takes a step or two.
DIRECTION_CELLS = 64
#: A walk that has not found its face in this many steps goes to the test of every face.
MAX_WALK_STEPS = 16
#: A barycentric coordinate this far below zero is rounding: the point is on the face.
ON_FACE = 1e-10
#: Rays times faces at most in one block of the every-face test (its temporaries are
#: about 200 bytes a pair).
BRUTE_FORCE_VALUES = 250_000
#: Faces at most in a head mesh: a CT head of 25 mm radius in triangles of 0.5 mm edges
#: has about 70,000; each face costs about 300 bytes while the gaps are made.
MAX_HEAD_FACES = 200_000
#: Rays the walk may leave to the every-face test: this many, and this share of all
#: (a head that is a sphere's or a bumpy one's leaves none; ``tests/test_head_mesh.py``).
#: More is a surface the walk cannot follow (folded, not star-shaped about the centre),
#: and testing every face for each would cost rays x faces: it is refused.
MAX_UNDECIDED_RAYS, MAX_UNDECIDED_SHARE = 200, 0.005


class UndecidedRays(ValueError):
    """The walk left more rays undecided than ``MAX_UNDECIDED_RAYS`` allows: ``off_edge``
    of them ran off the mesh's boundary, ``total`` is all rays."""

    def __init__(self, undecided: int, off_edge: int, total: int):
        super().__init__(f"{undecided} of {total} rays undecided, {off_edge} off the mesh's edge")
        self.undecided, self.off_edge, self.total = undecided, off_edge, total


@dataclass(frozen=True)
class HeadSurface:
    """A checked head mesh, ready for ray queries.

    vertices_mm : (v, 3) relative to the head centre; faces : (f, 3) vertex indices,
    anticlockwise seen from outside; neighbours : (f, 3) the face across the edge
    opposite each corner, -1 on the mesh's boundary; start_faces : (6, C, C) a face near
    each cell of directions (``direction_cells``); outer_radius_mm : the largest distance
    of a vertex from the centre (no turn brings the head further out); face_rows :
    (f, 4, 4) each face's plane and barycentric forms (``_face_rows``)."""

    vertices_mm: FloatArray
    faces: IntArray
    neighbours: IntArray
    start_faces: IntArray
    outer_radius_mm: float
    face_rows: FloatArray


def _refuse(path: str, why: str) -> None:
    raise InputError.at(path, why)


def _checked_faces(head: MeshHead, vertex_count: int, path: str) -> IntArray:
    """(f, 3) the faces, refused at the first that is not a triangle of existing vertices."""
    if len(head.faces) > MAX_HEAD_FACES:
        _refuse(f"{path}.faces", f"{len(head.faces)} faces; at most {MAX_HEAD_FACES} are allowed")
    sizes = np.fromiter(map(len, head.faces), dtype=np.intp, count=len(head.faces))
    if np.any(sizes != 3):
        k = int(np.argmax(sizes != 3))
        _refuse(f"{path}.faces[{k}]", f"has {sizes[k]} vertices; faces must be triangles")
    faces = np.asarray(head.faces, dtype=np.intp)
    if np.any(faces >= vertex_count):
        k = int(np.argmax(np.any(faces >= vertex_count, axis=1)))
        _refuse(f"{path}.faces[{k}]", f"vertex {int(faces[k].max())} does not exist ({vertex_count} vertices)")
    return faces


def _edge_neighbours(faces: IntArray, path: str) -> IntArray:
    """(f, 3) the face across each edge (opposite corner j), -1 on the boundary. Refuses
    an edge that three or more faces share (not a manifold) and two faces that go along
    their shared edge the same way (inconsistent winding: some normals point in). Of
    three faces on one edge two go the same way, so the manifold is checked first."""
    f = len(faces)
    start = faces[:, [1, 2, 0]].ravel()  # corner j's opposite edge runs j+1 -> j+2
    end = faces[:, [2, 0, 1]].ravel()
    keys = np.minimum(start, end) * (int(faces.max()) + 1) + np.maximum(start, end)
    order = np.argsort(keys, kind="stable")
    sorted_keys = keys[order]
    key_start = np.flatnonzero(np.r_[True, sorted_keys[1:] != sorted_keys[:-1]])
    key_counts = np.diff(np.r_[key_start, len(sorted_keys)])
    if np.any(key_counts > 2):
        at = order[key_start[np.argmax(key_counts > 2)]]
        edge = sorted((int(start[at]), int(end[at])))
        _refuse(f"{path}.faces", f"the edge {edge} is shared by {int(key_counts.max())} faces: not a manifold")
    _, first, counts = np.unique(start * (int(faces.max()) + 1) + end, return_index=True, return_counts=True)
    if np.any(counts > 1):
        at = int(first[np.argmax(counts > 1)])
        k, edge = at // 3, [int(start[at]), int(end[at])]
        _refuse(
            f"{path}.faces[{k}]",
            f"goes along the edge {edge} the same way as another face: the faces are not wound "
            "consistently (each anticlockwise seen from outside the head)",
        )
    neighbours = np.full(3 * f, -1, dtype=np.intp)
    pairs = key_start[key_counts == 2]
    a, b = order[pairs], order[pairs + 1]
    neighbours[a], neighbours[b] = b // 3, a // 3
    return neighbours.reshape(f, 3)


def direction_cells(directions: FloatArray, cells: int = DIRECTION_CELLS) -> tuple[IntArray, IntArray, IntArray]:
    """(cube face, row, column) of each direction (m, 3; any length but 0) on the cube of
    ``cells`` a side."""
    x, y, z = directions.T
    size_x, size_y, size_z = np.abs(x), np.abs(y), np.abs(z)
    on_x = (size_x >= size_y) & (size_x >= size_z)
    on_y = ~on_x & (size_y >= size_z)
    axis = np.where(on_x, 0, np.where(on_y, 1, 2))
    # each direction's coordinates from its major axis on: (major, next, next but one)
    major = np.where(on_x, x, np.where(on_y, y, z))
    after = np.where(on_x, y, np.where(on_y, z, x))
    last = np.where(on_x, z, np.where(on_y, x, y))
    cube = 2 * axis + (major < 0)
    scale = 0.5 * cells / np.abs(major)
    half = 0.5 * cells
    i = np.clip((after * scale + half).astype(np.intp), 0, cells - 1)
    j = np.clip((last * scale + half).astype(np.intp), 0, cells - 1)
    return cube, i, j


def _start_table(vertices: FloatArray, faces: IntArray) -> IntArray:
    """(6, C, C) for each cell of directions, a face near it: each face is put in the cell
    of its centroid's direction (one of a cell's faces wins), and a cell that no centroid
    falls in takes the face whose centroid's direction is nearest its middle."""
    centroids = vertices[faces].mean(axis=1)
    table = np.full((6, DIRECTION_CELLS, DIRECTION_CELLS), -1, dtype=np.intp)
    table[direction_cells(centroids)] = np.arange(len(faces))
    empty = np.flatnonzero(table.ravel() < 0)
    if len(empty):
        cube, i, j = np.unravel_index(empty, table.shape)
        axis, sign = np.divmod(cube, 2)
        middles = np.empty((len(empty), 3))
        rows = np.arange(len(empty))
        middles[rows, axis] = np.where(sign == 1, -1.0, 1.0)
        middles[rows, (axis + 1) % 3] = (i + 0.5) / DIRECTION_CELLS * 2.0 - 1.0
        middles[rows, (axis + 2) % 3] = (j + 0.5) / DIRECTION_CELLS * 2.0 - 1.0
        tree = cKDTree(centroids / np.linalg.norm(centroids, axis=1, keepdims=True))
        _, nearest = tree.query(middles / np.linalg.norm(middles, axis=1, keepdims=True))
        table.ravel()[empty] = nearest
    return table


def head_surface(head: MeshHead, head_center_mm: FloatArray, path: str = "geometry.head") -> HeadSurface:
    """The checked surface of a mesh head: triangles of existing vertices, none of zero
    area, a manifold wound one way, its normals out of the head (the faces' outward
    flux Σ N·ĉ, about twice the area for a head, is positive). ``InputError`` at the
    field otherwise."""
    vertices = np.asarray(head.vertices_mm, dtype=np.float64) - np.asarray(head_center_mm, dtype=np.float64)
    faces = _checked_faces(head, len(vertices), path)
    corners = vertices[faces]
    normals = np.cross(corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0])  # 2 × area × n̂
    doubled = np.linalg.norm(normals, axis=1)
    degenerate = doubled <= 1e-12 * max(float(doubled.max()), 1e-300)
    if np.any(degenerate):
        _refuse(f"{path}.faces[{int(np.argmax(degenerate))}]", "has zero area (its vertices are collinear or repeated)")
    neighbours = _edge_neighbours(faces, path)
    centroids = corners.mean(axis=1)
    lengths = np.linalg.norm(centroids, axis=1)
    if np.any(lengths == 0.0):
        _refuse(f"{path}.faces[{int(np.argmin(lengths))}]", "passes through the head centre")
    outward = float(np.sum(np.einsum("ij,ij->i", normals, centroids) / lengths))
    if outward <= 0.0:
        _refuse(
            f"{path}.faces",
            "the faces' normals point into the head (each face's vertices go clockwise seen from outside): "
            "reverse each face's vertex order",
        )
    return HeadSurface(
        vertices,
        faces,
        neighbours,
        _start_table(vertices, faces),
        float(np.linalg.norm(vertices, axis=1).max()),
        _face_rows(vertices, faces),
    )


def _face_rows(vertices: FloatArray, faces: IntArray) -> FloatArray:
    """(f, 4, 4) per face, four affine forms of a point x (row · [x, 1]): row 0 the
    distance from the face's plane along its unit normal N̂; rows 1–3 the barycentric
    coordinates λⱼ = ((vⱼ₊₂ − vⱼ₊₁) × (x − vⱼ₊₁))·N / |N|² = x·mⱼ − vⱼ₊₁·mⱼ, with
    mⱼ = N × (vⱼ₊₂ − vⱼ₊₁) / |N|², exact for points on the plane."""
    corners = vertices[faces]
    normal = np.cross(corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0])
    squared = np.einsum("ij,ij->i", normal, normal)
    rows = np.empty((len(faces), 4, 4))
    rows[:, 0, :3] = normal / np.sqrt(squared)[:, None]
    rows[:, 0, 3] = -np.einsum("ij,ij->i", rows[:, 0, :3], corners[:, 0])
    for j in range(3):
        a, b = corners[:, (j + 1) % 3], corners[:, (j + 2) % 3]
        m = np.cross(normal, b - a) / squared[:, None]
        rows[:, j + 1, :3] = m
        rows[:, j + 1, 3] = -np.einsum("ij,ij->i", m, a)
    return rows


def _plane_hits(surface: HeadSurface, face: IntArray, origins: FloatArray, directions: FloatArray):
    """Where each ray meets its face's plane: t (m,), the barycentric coordinates (m, 3),
    and whether the ray goes into the head there (n·N < 0) (m,)."""
    rows = np.take(surface.face_rows, face, axis=0)  # (m, 4, 4)
    at_origin = np.einsum("mij,mj->mi", rows[:, :, :3], origins) + rows[:, :, 3]
    along = np.einsum("mij,mj->mi", rows[:, :, :3], directions)
    with np.errstate(divide="ignore", invalid="ignore"):
        t = -at_origin[:, 0] / along[:, 0]
        weights = at_origin[:, 1:] + t[:, None] * along[:, 1:]
    return t, weights, along[:, 0] < 0


def every_face_distances(surface: HeadSurface, origins: FloatArray, directions: FloatArray) -> FloatArray:
    """(m,) the signed distance along each ray to the mesh where the ray goes into the
    head (through a face's outside: Möller–Trumbore's determinant −n·N > 0), the such
    hit nearer to the origin, by testing every face; inf where the ray goes into none
    (it may still leave through the inside of the far side, seen through a hole). The
    slow, certain way: for the rays the walk leaves undecided, and as the tests' reference."""
    corners = surface.vertices_mm[surface.faces]
    v0, e1, e2 = corners[:, 0], corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0]
    out = np.full(len(origins), np.inf)
    block = max(1, BRUTE_FORCE_VALUES // max(len(v0), 1))
    for first in range(0, len(origins), block):
        o, d = origins[first : first + block, None, :], directions[first : first + block, None, :]
        p = np.cross(d, e2)
        det = np.einsum("rfi,fi->rf", p, e1)
        with np.errstate(divide="ignore", invalid="ignore"):
            inverse = 1.0 / det
            s = o - v0
            u = np.einsum("rfi,rfi->rf", s, p) * inverse
            q = np.cross(s, e1)
            v = np.einsum("rfi,rfi->rf", d, q) * inverse
            t = np.einsum("fi,rfi->rf", e2, q) * inverse
        hit = (det > 0) & (u >= -ON_FACE) & (v >= -ON_FACE) & (u + v <= 1.0 + ON_FACE)
        t = np.where(hit, t, np.inf)
        nearest = np.argmin(np.abs(t), axis=1)
        out[first : first + block] = t[np.arange(len(t)), nearest]
    return out


def walk_distances(surface: HeadSurface, origins: FloatArray, directions: FloatArray, aims: FloatArray) -> FloatArray:
    """(m,) the signed distance along each ray (origins, unit directions (m, 3), relative
    to the head centre) to where it goes into the mesh: the walk of the module's
    docstring from the face in the direction of its ``aims`` (m, 3) point (where the ray
    meets the head's sphere), with the every-face test for the rays it leaves undecided
    (a face found that the ray leaves by, a boundary, a walk too long); inf where it
    goes into none."""
    face = surface.start_faces[direction_cells(aims)]
    out = np.full(len(origins), np.inf)
    active = np.arange(len(origins))
    rays = origins, directions  # the active rays' (every ray's at first: no copy)
    across = surface.neighbours.ravel()
    undecided, off_edge = [], 0
    for _ in range(MAX_WALK_STEPS):
        t, weights, entering = _plane_hits(surface, face, *rays)
        worst = np.argmin(weights, axis=1)
        inside = np.isfinite(t) & (np.take_along_axis(weights, worst[:, None], 1)[:, 0] >= -ON_FACE)
        decided = inside & entering
        out[active[decided]] = t[decided]
        onward = np.where(inside, -1, np.take(across, 3 * face + worst))  # found leaving: undecided too
        off_edge += int(np.count_nonzero(~inside & (onward < 0)))
        active, face = active[~decided], onward[~decided]
        on_mesh = face >= 0  # off the boundary, or found leaving: the every-face test decides
        undecided.append(active[~on_mesh])
        active, face = active[on_mesh], face[on_mesh]
        if not len(active):
            break
        rays = np.take(origins, active, 0), np.take(directions, active, 0)
    rest = np.concatenate([*undecided, active])
    if len(rest) > max(MAX_UNDECIDED_RAYS, MAX_UNDECIDED_SHARE * len(origins)):
        raise UndecidedRays(len(rest), off_edge, len(origins))
    if len(rest):
        out[rest] = every_face_distances(surface, origins[rest], directions[rest])
    return out


def mesh_distances(
    surface: HeadSurface, points: FloatArray, directions: FloatArray, rotations: FloatArray, sphere_radius_mm: float
) -> FloatArray:
    """(k, n) the signed distance from each spring point (n, 3) along its direction to the
    mesh head turned by each rotation (k, 3, 3) about its centre: the springs turned by
    Qᵀ against the head as given (row vectors: c Q), each aimed where it meets the
    head's sphere (a distance no turn changes) or, missing it, nearest the centre."""
    guess = gaps_along(points, directions, sphere_radius_mm)
    guess = np.where(np.isfinite(guess), guess, -np.einsum("ij,ij->i", points, directions))
    aims = points + guess[:, None] * directions
    distances = walk_distances(surface, *(turned(v, rotations) for v in (points, directions, aims)))
    return distances.reshape(len(points), len(rotations)).T


def turned(vectors: FloatArray, rotations: FloatArray) -> FloatArray:
    """(n k, 3) each of the vectors (n, 3) as a row times each rotation (k, 3, 3), vector
    by vector (row i k + j is vector i in frame j): v Q_j, i.e. Q_jᵀ v. One matrix
    product for every frame at once, with no copy."""
    k = len(rotations)
    stacked = rotations.transpose(1, 0, 2).reshape(3, 3 * k)  # column 3j + l is Q_j's column l
    return (vectors @ stacked).reshape(-1, 3)
