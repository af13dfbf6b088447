"""The femoral head's own loading map (CONTRACT.md, "Femur additions", ``femoral_head``):
each frame's socket pressure carried onto the head through that frame's posture.

The head is meshed once, as an icosphere of the head radius (``HEAD_SUBDIVISIONS``:
5,120 faces, 1.5 mm² each on a 25 mm head), in the femur frame, which is the joint frame
at the neutral posture. In a frame whose posture rotation is R, the head point at the
neutral direction c lies at R c. The socket element it faces is the one whose direction
from the head centre is nearest R c. The face's pressure in that frame is that
element's, or zero where R c is off the socket. This is nearest-element sampling, so the
map is the socket's own values and needs no smoothing.

The lookup goes through a table on the socket's stereographic plane (``SocketTable``).
A direction u maps to x = u·e₁ / (1 + u·a), y = u·e₂ / (1 + u·a), where a is the
socket's pole and e₁, e₂ are perpendicular to it. That is conformal and finite
everywhere but at −a. Each cell holds the element nearest its middle, or "off" where
that element's centroid is farther than the element reaches (the element count n, which
indexes a column of zeros beside the pressures). For R c the three dot products
are c · (Rᵀ e₁), c · (Rᵀ e₂), c · (Rᵀ a): one matrix product carries every face into
every frame (every face that may come near the socket in some frame: the others are
off in all of them, and stay zero).

Over the cases the map keeps each face's largest pressure (``peak_pressure_mpa``). Over a
cycle of converged frames it keeps the time integral (``exposure_mpa_s``, by the trapezoid
rule of ``results.cycle_integral``). Units: mm, MPa, s.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property, lru_cache

import numpy as np
import trimesh
from numpy.typing import NDArray
from scipy.spatial import cKDTree

from .geometry import Articulation

FloatArray = NDArray[np.float64]

#: Icosphere subdivisions of the head mesh: 4 gives 5,120 faces (2,562 vertices).
HEAD_SUBDIVISIONS = 4
#: The table's cell, in units of the socket's median element width over the radius (on
#: the stereographic plane, where a width w at the pole is w / 2R): 1 makes a cell at the
#: pole two elements wide and one at 90° from it one element wide.
CELL_IN_ELEMENTS = 1.0
#: Frames carried at once: 8 frames' temporaries of a 5,120-face head are about 1 MB.
FRAMES_A_BLOCK = 8


@lru_cache(maxsize=1)
def unit_head() -> tuple[FloatArray, NDArray[np.intp], FloatArray, FloatArray]:
    """The unit icosphere: vertices (v, 3), faces (f, 3), each face's unit centroid
    direction (f, 3) and area (f,): the flat triangles' areas scaled to sum to the
    sphere's 4π (they fall 0.3 % short), so that areas on the head are the sphere's."""
    sphere = trimesh.creation.icosphere(subdivisions=HEAD_SUBDIVISIONS)
    vertices, faces = np.array(sphere.vertices), np.array(sphere.faces, dtype=np.intp)
    centroids = vertices[faces].mean(axis=1)
    areas = np.asarray(sphere.area_faces)
    arrays = (
        vertices,
        faces,
        centroids / np.linalg.norm(centroids, axis=1, keepdims=True),
        areas * (4 * np.pi / areas.sum()),
    )
    for array in arrays:  # shared by every map and result: read-only, and a result gets a copy of the faces
        array.setflags(write=False)
    return arrays


@lru_cache(maxsize=1)
def _face_rows() -> tuple[tuple[int, ...], ...]:
    return tuple(map(tuple, unit_head()[1].tolist()))


def face_lists() -> list[list[int]]:
    """The head mesh's faces (f, 3) as new lists for a list-form result: a caller may
    change them, and the next result's are new again. Their ints are shared (an int
    cannot change), which makes this a third of the time of ``faces.tolist()``."""
    return list(map(list, _face_rows()))


@dataclass(frozen=True)
class HeadMap:
    """The head mesh (femur frame = joint frame at neutral, relative to the head centre,
    mm) and each frame's pressure on the faces that come near the socket in some frame:
    ``near`` (c,) their indices and ``near_pressure_mpa`` (k, c) MPa. Every other face is
    off the socket in every frame, so its pressure is zero throughout; ``spread`` puts
    values of the near faces back on the whole head, and ``pressure_mpa`` is the (k, f)
    map of every face (made on first use: the peak and exposure need only the near ones)."""

    vertices_mm: FloatArray
    faces: NDArray[np.intp]
    areas_mm2: FloatArray
    near: NDArray[np.intp]
    near_pressure_mpa: FloatArray

    def spread(self, values: FloatArray) -> FloatArray:
        """(..., c) values of the near faces -> (..., f), zero on the rest."""
        out = np.zeros((*values.shape[:-1], len(self.faces)))
        out[..., self.near] = values
        return out

    @cached_property
    def pressure_mpa(self) -> FloatArray:
        """(k, f) MPa: each frame's pressure on every face."""
        return self.spread(self.near_pressure_mpa)


@dataclass(frozen=True)
class SocketTable:
    """The socket on its stereographic plane (module docstring): ``axes`` (3, 3) rows e₁,
    e₂, a; the grid's half-width and cell (plane units) and cells a side G; ``elements``
    ((G + 2)², row-major) each cell's element, or n (the element count) where the cell is
    off the socket, as is the grid's border of one cell all round."""

    axes: FloatArray
    half_width: float
    cell: float
    cells: int
    elements: NDArray[np.intp]


def socket_table(articulation: Articulation) -> SocketTable:
    """The lookup table of the module docstring for this (corrected) socket."""
    pole = articulation.pole / np.linalg.norm(articulation.pole)
    first = np.cross(pole, [1.0, 0.0, 0.0] if abs(pole[0]) < 0.9 else [0.0, 1.0, 0.0])
    first /= np.linalg.norm(first)
    axes = np.array([first, np.cross(pole, first), pole])
    directions = articulation.centroids_mm / np.linalg.norm(articulation.centroids_mm, axis=1, keepdims=True)
    corners = (articulation.vertices_mm / np.linalg.norm(articulation.vertices_mm, axis=1, keepdims=True))[
        articulation.faces
    ]
    # the largest angles as the arccos of the smallest cosines (arccos falls): one a row
    reach = np.arccos(np.clip(np.einsum("nci,ni->nc", corners, directions).min(axis=1), -1.0, 1.0))
    polar = np.arccos(np.clip((corners.reshape(-1, 3) @ pole).min(), -1.0, 1.0))
    half_width = float(np.tan(min(polar + reach.max(), np.radians(175.0)) / 2.0))
    width = float(np.median(np.sqrt(articulation.areas_mm2))) / articulation.radius_mm
    cell = CELL_IN_ELEMENTS * width
    cells = int(np.ceil(2.0 * half_width / cell))
    middle = (np.arange(cells) + 0.5) * cell - half_width
    x, y = (v.ravel() for v in np.meshgrid(middle, middle, indexing="ij"))
    inside = np.flatnonzero(x * x + y * y <= half_width**2)
    squared = x[inside] ** 2 + y[inside] ** 2  # the inverse projection: u = (2x, 2y, 1 − r²) / (1 + r²)
    points = np.column_stack([2 * x[inside], 2 * y[inside], 1.0 - squared]) / (1.0 + squared)[:, None]
    # A cell farther from every element than the farthest reach is off whichever is
    # nearest: the bounded search gives up there (n, inf) instead of finding it (a
    # corner of the plane far off the socket took most of the table's time).
    bound = 2.0 * np.sin(min(reach.max(), np.pi) / 2.0) * (1.0 + 1e-9)
    tree = cKDTree(directions, balanced_tree=False, compact_nodes=False)  # built in half the time
    chord, nearest = tree.query(points @ axes, distance_upper_bound=bound)
    found = nearest < len(directions)
    angle = np.full(len(nearest), np.inf)
    angle[found] = 2.0 * np.arcsin(np.clip(chord[found] / 2.0, 0.0, 1.0))
    grid = np.full(cells * cells, len(directions), dtype=np.intp)
    grid[inside] = np.where(angle <= reach[np.minimum(nearest, len(directions) - 1)], nearest, len(directions))
    elements = np.full((cells + 2, cells + 2), len(directions), dtype=np.intp)
    elements[1:-1, 1:-1] = grid.reshape(cells, cells)
    return SocketTable(axes, half_width, cell, cells, elements.ravel())


def head_map(articulation: Articulation, pressure_mpa: FloatArray, rotations: FloatArray) -> HeadMap:
    """Each frame's socket pressure (k, n) carried onto the head through its posture
    rotation (k, 3, 3) (module docstring)."""
    vertices, faces, centres, unit_areas = unit_head()
    radius = articulation.radius_mm
    k, n = pressure_mpa.shape
    if not (pressure_mpa > 0.0).any():
        return HeadMap(vertices * radius, faces, unit_areas * radius**2, np.zeros(0, np.intp), np.zeros((k, 0)))
    table = socket_table(articulation)
    carried = np.einsum("kji,mj->kmi", rotations, table.axes)  # (k, 3, 3): rows Rᵀ e₁, Rᵀ e₂, Rᵀ a
    near = _near_faces(centres, carried[:, 2, :], table)
    # (Rᵀ e) · c for every frame and near face in float32 (it only picks a table cell,
    # ~1/100 of the plane; float32 rounds at 1e-7), ``FRAMES_A_BLOCK`` frames at a time
    # into buffers made once, so that every temporary stays in cache
    towards = np.ascontiguousarray(centres[near].T, dtype=np.float32)
    carried = carried.astype(np.float32)
    offset = np.float32(table.half_width / table.cell + 1.0)  # the border of off cells: row and column 0
    inverse_cell, last, row = np.float32(1.0 / table.cell), table.cells + 1, table.cells + 2
    cells = table.elements.astype(np.int32)
    block, c = FRAMES_A_BLOCK, len(near)
    along = np.empty((block, 3, c), np.float32)  # (Rᵀ e₁, Rᵀ e₂, Rᵀ a) · c
    scale = np.empty((block, 1, c), np.float32)
    plane = np.empty((block, 2, c), np.float32)  # x / cell + offset, y / cell + offset
    cell = np.empty((block, 2, c), np.int32)  # the table's row and column
    element = np.empty((block, c), np.int32)
    padded = np.zeros((block, n + 1))  # a zero column for the faces off the socket
    starts = ((n + 1) * np.arange(block, dtype=np.int32))[:, None]
    looked_up = np.empty((k, c))
    for first in range(0, k, block):
        m = min(block, k - first)
        np.matmul(carried[first : first + m].reshape(-1, 3), towards, out=along[:m].reshape(3 * m, c))
        np.add(along[:m, 2:], np.float32(1.0), out=scale[:m])
        np.maximum(scale[:m], np.float32(1e-12), out=scale[:m])
        np.divide(inverse_cell, scale[:m], out=scale[:m])
        np.multiply(along[:m, :2], scale[:m], out=plane[:m])
        np.add(plane[:m], offset, out=plane[:m])
        np.clip(plane[:m], 0, last, out=plane[:m])
        cell[:m] = plane[:m]  # truncated: every value is ≥ 0, so this is the floor
        np.multiply(cell[:m, 0], row, out=element[:m])
        np.add(element[:m], cell[:m, 1], out=element[:m])
        np.take(cells, element[:m], out=element[:m])  # the element, n where off the socket
        np.add(element[:m], starts[:m], out=element[:m])
        padded[:m, :n] = pressure_mpa[first : first + m]
        np.take(padded, element[:m], out=looked_up[first : first + m])
    return HeadMap(vertices * radius, faces, unit_areas * radius**2, near, looked_up)


def _near_faces(centres: FloatArray, poles: FloatArray, table: SocketTable) -> NDArray[np.intp]:
    """The faces (f,) of unit centre directions ``centres`` (f, 3) that may come near the
    socket in some frame whose socket pole, in the femur frame, is ``poles`` (k, 3).

    A face is near a frame's socket when it lies within the table's disc and a cell and
    a half more of that frame's pole; every other face's cell is off. The poles lie in a
    cone (axis m, half-angle β: their mean direction and the largest angle from it), so
    a face farther than the disc's angle plus β from m is far in every frame: one
    product with m. (A test of each frame for the faces left took longer than looking
    up the few it leaves out: on the typical cycle 67 % of the head's faces are kept,
    against 61 % near some frame.)"""
    reach = min(2.0 * np.arctan(table.half_width + 1.5 * table.cell), np.pi)
    axis = poles.sum(axis=0)
    spread = np.arccos(np.clip(poles @ (axis / np.linalg.norm(axis)), -1.0, 1.0)).max() if axis.any() else np.pi
    return np.flatnonzero(centres @ axis >= np.cos(min(reach + spread, np.pi)) * np.linalg.norm(axis))
