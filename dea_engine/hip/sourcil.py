"""The socket on its own sphere, from the sourcil digitised on an AP radiograph
(``geometry.sourcil_mm``, CONTRACT.md "Two-surface additions"), and the sourcil's indices.

The sourcil is the sclerotic arc of the acetabular roof, digitised from its medial to its
lateral end as (z lateral, y superior) points. The circle fitted to them (least squares,
``geometry.fit_circle``), with its centre in the radiograph plane, is taken as the great
circle of the socket's sphere: centre e (relative to the head centre) and radius R_s.
Head and socket may then be incongruent: a larger R_s is clearance, an e off the head's
centre is eccentricity.

The articular surface keeps its extent (the rim, the fossa and the regions are found on
the head's sphere, as without a sourcil), and each element is carried out along its
direction d from the head centre onto the socket's sphere, to the point t d with
|t d − e| = R_s (the root outside the head). There:

- the spring's point is c' = t d and its direction the sphere's inward normal
  n = (e − c') / R_s, toward the socket's centre and so toward the head;
- its area is the element's, scaled by the projection of a solid angle from the head
  centre onto the socket's sphere: ΔS' = ΔS (t/R)² / (d · (c' − e)/R_s);
- its gap is the distance along n from c' to the head's sphere (``gaps_along``).

A concentric sourcil of radius R + c is the sphere in a larger sphere: every gap is c
(``tests/test_sourcil.py`` holds it to that closed form's pressures).

Indices (CONTRACT.md): ``tonnis_angle_deg`` is the angle from horizontal of the line
from the sourcil's medial end to its lateral end (positive when the lateral end is
higher), on the AP projection of the (corrected) socket: a lateral correction lowers it
by exactly its angle. ``sourcil_roundness_index_percent`` is Kitamura et al.'s sourcil
roundness index (SRI: "the ratio of the distance from the medial edge of the sourcil to
the most concave point of the acetabular sourcil (A) to the distance from the medial to
the lateral edge of the sourcil (B) ... (A/B) × 100 − 50 (%)", 0 % for a spherical
acetabulum, median 5.9 % in dysplastic and −1.4 % in normal hips): here the most concave
point is the digitised point farthest from the chord, and A its distance along it.
Units: mm, degrees.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from ..errors import InputError

FloatArray = NDArray[np.float64]

#: A sourcil whose points stray further than this share of the head radius (RMS) from
#: their circle is not an arc (2 % of a 25 mm head is 0.5 mm, several times the
#: digitising error of a radiograph at 0.1-0.2 mm a pixel).
NOT_AN_ARC_RMS = 0.02
#: The sourcil's circle must have a radius within these factors of the head's: outside
#: them it is not this head's socket (a mis-digitised or mis-scaled sourcil).
SOCKET_RADIUS_FACTORS = (0.8, 1.5)
#: A gap this far below zero (mm) is rounding: the socket touches the head there.
TOUCHING_MM = 1e-9


@dataclass(frozen=True)
class Sourcil:
    """The sourcil's points (k, 3) relative to the head centre (x = 0 in the radiograph
    plane), and the socket's sphere fitted to them: centre (3,) relative to the head
    centre, radius and the fit's RMS residual (mm)."""

    points_mm: FloatArray
    center_mm: FloatArray
    radius_mm: float
    fit_rms_mm: float


def fitted(
    points: FloatArray,
    circle: tuple[FloatArray, float, float],
    head_center: FloatArray,
    head_radius: float,
    path: str,
) -> Sourcil:
    """The socket's sphere from the sourcil's (k, 2) (z, y) points in mm and the circle
    fitted to them (centre (2,), radius, RMS: ``geometry.fit_circle``), the head's circle
    (centre (2,), radius) from the same radiograph. ``InputError`` at ``path`` for a
    sourcil not an arc or not this head's socket."""
    centre, radius, rms = circle
    if rms > NOT_AN_ARC_RMS * head_radius:
        raise InputError.at(path, f"is not an arc: its points stray {rms:.2f} mm (RMS) from their circle")
    low, high = SOCKET_RADIUS_FACTORS
    if not low * head_radius <= radius <= high * head_radius:
        raise InputError.at(
            path,
            f"its circle's radius {radius:.1f} mm is not within {low:g}-{high:g} times the head's "
            f"{head_radius:.1f} mm: it cannot be this head's socket",
        )
    offset = np.array([0.0, centre[1] - head_center[1], centre[0] - head_center[0]])
    if np.linalg.norm(offset) >= radius:
        raise InputError.at(path, "its circle does not contain the head's centre: it cannot be this head's socket")
    relative = np.column_stack([np.zeros(len(points)), points[:, 1] - head_center[1], points[:, 0] - head_center[0]])
    return Sourcil(relative, offset, float(radius), float(rms))


def check_order(points: FloatArray, path: str) -> None:
    """``InputError`` at ``path`` for a sourcil listed from lateral to medial."""
    if points[-1, 0] <= points[0, 0]:
        raise InputError.at(path, "list the sourcil from its medial end to its lateral end (z grows laterally)")


def onto_socket_sphere(directions: FloatArray, sourcil: Sourcil) -> FloatArray:
    """(n,) the distance t from the head centre along each unit direction (n, 3) to the
    socket's sphere: the root of |t d − e| = R_s outside the head (e inside the sphere,
    so there is one positive root)."""
    along = directions @ sourcil.center_mm
    return along + np.sqrt(along**2 - sourcil.center_mm @ sourcil.center_mm + sourcil.radius_mm**2)


def socket_springs(
    vertices: FloatArray, centroids: FloatArray, areas: FloatArray, head_radius: float, sourcil: Sourcil
) -> tuple[FloatArray, FloatArray, FloatArray, FloatArray]:
    """The head-sphere mesh's vertices (v, 3) and elements (centroids (n, 3), areas (n,))
    carried onto the socket's sphere (the module docstring): vertices, spring points,
    spring directions and areas there."""

    def carried(points: FloatArray) -> tuple[FloatArray, FloatArray]:
        d = points / np.linalg.norm(points, axis=1, keepdims=True)
        return d, onto_socket_sphere(d, sourcil)[:, None] * d

    _, moved_vertices = carried(vertices)
    d, points = carried(centroids)
    outward = (points - sourcil.center_mm) / sourcil.radius_mm
    scaled = areas * (np.linalg.norm(points, axis=1) / head_radius) ** 2 / np.einsum("ij,ij->i", d, outward)
    return moved_vertices, points, -outward, scaled


def check_gaps(gaps: FloatArray, points: FloatArray, path: str) -> None:
    """``InputError`` at ``path`` where the socket's sphere cuts into the head's."""
    if np.any(gaps < -TOUCHING_MM):
        i = int(np.argmin(gaps))
        raise InputError.at(
            path,
            f"its sphere cuts {-gaps[i]:.3g} mm into the head at {np.round(points[i], 2).tolist()} mm from the head "
            "centre: the socket cannot overlap the head before any load",
        )


def tonnis_angle_deg(points: FloatArray) -> float:
    """The angle (deg) from horizontal of the line from the sourcil's medial end to its
    lateral end on the AP projection ((k, 3) points, joint frame): positive when the
    lateral end is higher."""
    (z0, y0), (z1, y1) = points[0, [2, 1]], points[-1, [2, 1]]
    return float(np.degrees(np.arctan2(y1 - y0, z1 - z0)))


def roundness_index_percent(points: FloatArray) -> float:
    """Kitamura et al.'s sourcil roundness index (A/B × 100 − 50, %) on the AP projection
    of (k, 3) points: B the chord from the medial to the lateral end, A the distance
    along it to the point farthest from it (the most concave)."""
    plane = points[:, [2, 1]]
    chord = plane[-1] - plane[0]
    length = float(np.linalg.norm(chord))
    unit = chord / length
    relative = plane - plane[0]
    away = np.abs(relative[:, 0] * unit[1] - relative[:, 1] * unit[0])
    deepest = int(np.argmax(away))
    return float(100.0 * (relative[deepest] @ unit) / length - 50.0)
