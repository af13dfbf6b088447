"""A femoral head made from its own outline on an AP radiograph (``geometry.head``,
``"shape": "outline"``): the digitised ``femoral_head.contour`` points themselves, not
their fitted circle.

What the radiograph tells: the head's silhouette, its distance from the fitted centre
R + δ(φ) at each angle φ of the frontal (z, y) plane. What it cannot tell: anything in
front of or behind that plane. The engine's choice for the rest (documented in
docs/two_surfaces.md):

1. δ(φ) is the digitised points' radial deviations, joined linearly around the circle
   (across an undigitised stretch too), sampled at ``SAMPLES`` angles, and kept to its
   first ``HARMONICS`` Fourier harmonics: shape features down to 1/16 of the outline
   (about 10 mm on a 25 mm head) are kept, and what is finer is taken as digitising
   noise (a radiograph's 0.1–0.2 mm pixels; the bundled examples' contours carry
   0.12 mm RMS of it).
2. Out of the plane, the deviation is δ's harmonic extension over the disc the head
   projects onto, read at each direction's AP projection: for a unit direction d,
   w = d_y + i d_z and δ(d) = Re Σ_m c_m w^m, each harmonic fading as cos^m of the
   angle out of the frontal plane. It is the smoothest deviation (least Dirichlet
   energy) that reproduces the outline, equal in front and behind, the outline's mean
   at the anterior and posterior poles; and, harmonic, it is never larger inside the
   disc than on the outline (the maximum principle), so the head reaches no further
   than its silhouette shows. The head is r(d) = R + δ(d) d about the fitted centre.

A circular outline gives δ = 0, the sphere. The silhouette of the head made this way is
the digitised outline (to its harmonics), checked in ``tests/test_head_outline.py``.

The gap along a spring c + t n is the root of f(t) = |p| − R − δ(p/|p|), p = c + t n,
found by a Newton-like iteration from the sphere's root (the slope taken as p̂·n, the
sphere's), for every spring and frame at once. Units: mm, degrees.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from ..errors import InputError
from .geometry import gaps_along
from .head_mesh import turned

FloatArray = NDArray[np.float64]

#: Angles the outline's deviation is sampled at around the circle (FFT).
SAMPLES = 256
#: Fourier harmonics of the outline kept (the module docstring).
HARMONICS = 8
#: An outline must span this much of the circle (degrees) to define a head's shape.
MIN_SPAN_DEG = 180.0
#: Newton steps at most, and the root's tolerance (mm).
NEWTON_STEPS, ROOT_TOLERANCE_MM = 30, 1e-11


@dataclass(frozen=True)
class OutlineHead:
    """radius_mm: the fitted circle's R; coefficients (M + 1,) complex c_m of
    δ(d) = Re Σ c_m w^m, w = d_y + i d_z (mm); max_deviation_mm: the largest δ on the
    outline (and so anywhere, the maximum principle)."""

    radius_mm: float
    coefficients: NDArray[np.complex128]
    max_deviation_mm: float

    def deviation(self, directions: FloatArray) -> FloatArray:
        """(m,) δ(d) (mm) for unit directions (m, 3)."""
        w = directions[:, 1] + 1j * directions[:, 2]
        return np.polynomial.polynomial.polyval(w, self.coefficients).real


def outline_head(contour_zy: FloatArray, centre_zy: FloatArray, radius_mm: float, path: str) -> OutlineHead:
    """The head of the outline's (k, 2) (z, y) points about their fitted circle (centre,
    radius): ``InputError`` at ``path`` for an outline too short to define a shape."""
    relative = contour_zy - centre_zy
    phi = np.arctan2(relative[:, 0], relative[:, 1])  # from superior (y) toward lateral (z)
    order = np.argsort(phi)
    phi, deviation = phi[order], np.hypot(*relative[order].T) - radius_mm
    gaps = np.diff(np.append(phi, phi[0] + 2 * np.pi))
    span = np.degrees(2 * np.pi - gaps.max())
    if span < MIN_SPAN_DEG:
        raise InputError.at(
            path,
            f"the outline spans {span:.0f}° of the head; at least {MIN_SPAN_DEG:.0f}° is needed to define a shape "
            "(digitise the head's outline further round)",
        )
    samples = np.linspace(-np.pi, np.pi, SAMPLES, endpoint=False)
    sampled = np.interp(samples, phi, deviation, period=2 * np.pi)
    # δ(φ) = Re Σ c_m e^{imφ}, and on the outline w = cos φ + i sin φ = e^{iφ}. The FFT of
    # samples from φ = −π: X_m = e^{−imπ} (N/2) c_m for m ≥ 1, and X_0 = N c_0.
    m = np.arange(HARMONICS + 1)
    spectrum = np.fft.rfft(sampled)[: HARMONICS + 1]
    coefficients = spectrum * np.exp(1j * m * np.pi) * np.where(m == 0, 1.0, 2.0) / SAMPLES
    head = OutlineHead(float(radius_mm), coefficients, 0.0)
    on_outline = np.column_stack([np.zeros(SAMPLES), np.cos(samples), np.sin(samples)])
    return OutlineHead(float(radius_mm), coefficients, float(head.deviation(on_outline).max()))


def outline_distances(
    head: OutlineHead, points: FloatArray, directions: FloatArray, rotations: FloatArray
) -> FloatArray:
    """(k, n) the signed distance from each point (n, 3) along its direction to the
    outline head turned by each rotation (k, 3, 3): Newton on f(t) (module docstring)
    from the sphere's root, the springs turned by Qᵀ (row vectors c Q)."""
    k = len(rotations)
    origins, along = turned(points, rotations), turned(directions, rotations)
    t = gaps_along(origins, along, head.radius_mm)
    t = np.where(np.isfinite(t), t, -np.einsum("ij,ij->i", origins, along))

    for _ in range(NEWTON_STEPS):
        p = origins + t[:, None] * along
        length = np.linalg.norm(p, axis=1)
        unit = p / length[:, None]
        value = length - head.radius_mm - head.deviation(unit)
        # f′ ≈ p̂·n: the deviation's own slope along the spring is about δ/R (1 %), left
        # out, so each step gains about two digits instead of doubling them
        change = value / np.einsum("ij,ij->i", unit, along)
        t = t - change
        if np.max(np.abs(change)) < ROOT_TOLERANCE_MM:
            break
    else:
        raise ArithmeticError("the outline head's gaps did not converge")  # pragma: no cover
    return t.reshape(len(points), k).T
