"""A virtual osteotomy: the socket turned rigidly about the femoral head centre.

CONTRACT.md, "Planning additions". In the joint frame (x anterior, y superior, z
lateral), with R_a(t) the right-handed rotation by t about axis a, the socket's points p
(relative to the head centre) become

    p' = R_y(anteversion) · R_z(−anterior) · R_x(lateral) · p

- R_x(lateral) turns superior (+y) toward lateral (+z) and keeps the frontal plane
  x = 0: the lateral CE angle grows by exactly ``lateral_deg``;
- R_z(−anterior) turns superior toward anterior (+x) and keeps the sagittal plane z = 0:
  the anterior coverage grows by exactly ``anterior_deg``;
- R_y(anteversion) turns lateral (+z) toward anterior (+x) about the vertical axis and
  keeps the transverse plane y = 0: the anterior sector angle shrinks and the posterior
  one grows by exactly ``anteversion_deg``.

Everything that belongs to the socket turns: mesh vertices, spring points, spring
directions, the pole, the sourcil, and with them the fossa (it is a hole in the mesh). The gaps do
not change (a rotation about the centre keeps every distance to the head sphere), nor
do the region labels: they are the socket's own anatomy, labelled before it is turned,
as the fragment of a periacetabular osteotomy keeps its cartilage. The head and the
loads stay where they are.
"""

from __future__ import annotations

import dataclasses

import numpy as np
from numpy.typing import NDArray

from ..schemas import Correction
from .geometry import Articulation

FloatArray = NDArray[np.float64]


def _rotation(axis: int, degrees: float) -> FloatArray:
    """(3, 3) right-handed rotation by ``degrees`` about coordinate axis 0, 1 or 2."""
    t = np.radians(degrees)
    c, s = np.cos(t), np.sin(t)
    i, j = [(1, 2), (2, 0), (0, 1)][axis]  # the plane the rotation turns, i toward j
    r = np.eye(3)
    r[i, i] = r[j, j] = c
    r[j, i], r[i, j] = s, -s
    return r


def correction_matrix(correction: Correction) -> FloatArray:
    """(3, 3) R_y(anteversion) · R_z(−anterior) · R_x(lateral)."""
    return (
        _rotation(1, correction.anteversion_deg)
        @ _rotation(2, -correction.anterior_deg)
        @ _rotation(0, correction.lateral_deg)
    )


def is_identity(correction: Correction | None) -> bool:
    """No correction, or all zeros: nothing is turned (the result is bit for bit the same)."""
    return correction is None or (
        correction.lateral_deg == 0 and correction.anterior_deg == 0 and correction.anteversion_deg == 0
    )


def corrected(articulation: Articulation, correction: Correction | None) -> Articulation:
    """The articulation with its socket turned by ``correction`` (the same object when
    there is none)."""
    if is_identity(correction):
        return articulation
    assert correction is not None
    rotation = correction_matrix(correction)

    def turn(points: FloatArray) -> FloatArray:  # (n, 3) rows are points
        return np.ascontiguousarray(points @ rotation.T)

    return dataclasses.replace(
        articulation,
        vertices_mm=turn(articulation.vertices_mm),
        centroids_mm=turn(articulation.centroids_mm),
        normals=turn(articulation.normals),
        pole=rotation @ articulation.pole,
        sourcil_mm=None if articulation.sourcil_mm is None else turn(articulation.sourcil_mm),
    )
