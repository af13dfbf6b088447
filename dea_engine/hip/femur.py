"""The proximal femur against the socket's rim: the neck axis, bone-on-bone impingement
and the impingement-free range of motion (CONTRACT.md, "Femur additions").

Neck axis. At the neutral posture the unit neck axis v (from the head centre down the
neck) is the distal direction −y turned towards lateral (+z) by t = 180° − neck-shaft
angle, then about the vertical so that the head is anterior to the neck by the
anteversion φ:  v = (−sin φ sin t, −cos t, cos φ sin t). The femur turns with the
posture R = R_z(flexion) R_x(adduction) R_y(internal rotation) (``loads.posture_rotations``,
as the loads do), so in a posture the neck axis is R v.

Impingement. The head-neck junction is where the bone leaves the head: every direction
from the head centre within the alpha angle α of the neck axis (Nötzli et al. 2002, JBJS
Br 84:556). The femur meets the socket's bony rim (the labrum is left out) when some rim
point comes within α of R v. The rim is the socket's outer boundary (``indices.rim_edges``)
after any correction; each rim edge is taken as the great-circle arc between its
vertices' directions, and the angle from a direction w to an arc p→q (normal
n = p × q / |p × q|) is asin |w·n| where w projects inside the arc ((n × p)·w ≥ 0 and
(q × n)·w ≥ 0), else the angle to the nearer end.

Range of motion. For each motion of ``MOTIONS`` (a start posture and a direction in
posture space) the largest angle θ from the start before impingement: the first root
of min over the rim of angle(R(θ) v) − α, bracketed on a ``COARSE_STEP_DEG`` grid up
to ``ROM_LIMIT_DEG``, then narrowed by regula falsi to ``CONTACT_TOLERANCE_DEG``
(``motion_limits``). On a spherical cap of axis a
and half-angle β the rim is the circle at β from a, and the root is where
angle(R(θ) v, a) − β = α (``tests/test_femur.py`` checks every motion against it).
A socket that never reaches the neck within ``ROM_LIMIT_DEG`` gives null, and says so.
Units: degrees; directions are unit vectors in the joint frame (x anterior, y superior,
z lateral).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

from ..errors import InputError
from ..schemas import Femur, HipGeometry, RadiographGeometry
from .geometry import REGIONS, Articulation
from .indices import rim_edges
from .lesion import LesionShape, lesion_of
from .loads import posture_rotations

FloatArray = NDArray[np.float64]

#: The femur assumed where the request leaves a value out (degrees). Toogood et al. 2009
#: (CORR 467:876, 375 adult femurs) found means of 129.2 (neck-shaft) and 9.7 (version);
#: a CT series of 1,070 femurs a median torsion of 14.2 (pmc.ncbi.nlm.nih.gov/articles/
#: PMC4775021); Nötzli et al. 2002 (JBJS Br 84:556) an alpha angle of 42 in normal hips.
ASSUMED = {"neck_shaft_angle_deg": 130.0, "anteversion_deg": 15.0, "alpha_angle_deg": 42.0}
#: The motions of the range of motion: (start posture, direction), postures as
#: (flexion, adduction, internal rotation) in degrees.
MOTIONS: dict[str, tuple[tuple[float, float, float], tuple[float, float, float]]] = {
    "flexion_deg": ((0.0, 0.0, 0.0), (1.0, 0.0, 0.0)),
    "extension_deg": ((0.0, 0.0, 0.0), (-1.0, 0.0, 0.0)),
    "abduction_deg": ((0.0, 0.0, 0.0), (0.0, -1.0, 0.0)),
    "adduction_deg": ((0.0, 0.0, 0.0), (0.0, 1.0, 0.0)),
    "internal_rotation_90_flexion_deg": ((90.0, 0.0, 0.0), (0.0, 0.0, 1.0)),
    "external_rotation_deg": ((0.0, 0.0, 0.0), (0.0, 0.0, -1.0)),
}
#: The farthest a motion is followed (degrees); beyond it no rim is met.
ROM_LIMIT_DEG = 180.0
#: The coarse grid's step (degrees) on which each motion's first impingement is bracketed.
COARSE_STEP_DEG = 2.0
#: How narrow (degrees) the bracket of each first contact is made, and the most steps.
CONTACT_TOLERANCE_DEG = 1e-6
CONTACT_STEPS = 60
#: Coarse angles turned at once (``_coarse_clearance``): 16 steps of 2° are 32°.
COARSE_CHUNK = 16


@dataclass(frozen=True)
class FemurShape:
    """The femur a request describes: its neck axis v (3,) at the neutral posture (after
    any osteotomy), the alpha angle (deg), the angles it came from and which of them were
    assumed, the osteotomy's rotation O (3, 3) of the head and neck about the head centre
    (``osteotomy_rotation``), and the lesion on the unit head, turned by O (or None)."""

    neck_axis: FloatArray
    alpha_deg: float
    neck_shaft_angle_deg: float
    anteversion_deg: float
    assumed: tuple[str, ...]
    osteotomy: FloatArray = field(default_factory=lambda: np.eye(3))
    lesion: LesionShape | None = None


def _about(axis: FloatArray, angle_deg: float) -> FloatArray:
    """Rodrigues: the rotation by ``angle_deg`` about the unit ``axis`` (right hand)."""
    k = np.array([[0.0, -axis[2], axis[1]], [axis[2], 0.0, -axis[0]], [-axis[1], axis[0], 0.0]])
    a = np.radians(angle_deg)
    return np.eye(3) + np.sin(a) * k + (1.0 - np.cos(a)) * k @ k


def osteotomy_rotation(neck: FloatArray, rotation_deg: float, varus_deg: float) -> FloatArray:
    """(3, 3) O = R_x(−varus) · R_{−v}(rotation): first the turn about the neck axis
    pointing into the head (−v; + anterior rotation: the head's top, (0, 1, 0), turns
    towards +x), then the varus turn about the anterior axis (+ varus: v turns away from
    the distal direction, so the neck-shaft angle falls by ``varus_deg``; the head's
    lateral point turns up)."""
    return _about(np.array([1.0, 0.0, 0.0]), -varus_deg) @ _about(-neck, rotation_deg)


def neck_axis(neck_shaft_angle_deg: float, anteversion_deg: float) -> FloatArray:
    """(3,) v = (−sin φ sin t, −cos t, cos φ sin t), t = 180° − neck-shaft angle, φ the
    anteversion (module docstring)."""
    t, phi = np.radians(180.0 - neck_shaft_angle_deg), np.radians(anteversion_deg)
    return np.array([-np.sin(phi) * np.sin(t), -np.cos(t), np.cos(phi) * np.sin(t)])


def femur_of(femur: Femur | None, geometry: HipGeometry | None, radius_mm: float | None = None) -> FemurShape:
    """The request's femur, each value left out assumed (``ASSUMED``); on a radiograph
    the neck-shaft angle may come from its digitised axes (``digitised_neck_shaft_deg``);
    its osteotomy and, given the head's ``radius_mm``, its lesion (``lesion.lesion_of``).
    ``InputError`` at ``femur.*`` for axes on another geometry, axes that give an angle
    outside 90-170°, or a lesion off the head or beyond a hemisphere."""
    given = femur or Femur()
    values = {name: getattr(given, name) for name in ASSUMED}
    unit = "mm" if given.neck_axis_mm is not None else "px" if given.neck_axis_px is not None else None
    if unit is not None:
        if not isinstance(geometry, RadiographGeometry):
            raise InputError.at(f"femur.neck_axis_{unit}", "digitised axes are for a radiograph geometry")
        values["neck_shaft_angle_deg"] = digitised_neck_shaft_deg(
            np.asarray(getattr(given, f"neck_axis_{unit}"), dtype=np.float64),
            np.asarray(getattr(given, f"shaft_axis_{unit}"), dtype=np.float64),
            unit,
        )
    assumed = tuple(name for name, value in values.items() if value is None)
    values = {name: ASSUMED[name] if value is None else float(value) for name, value in values.items()}
    neck = neck_axis(values["neck_shaft_angle_deg"], values["anteversion_deg"])
    cut = given.osteotomy
    turn = np.eye(3) if cut is None else osteotomy_rotation(neck, cut.rotation_deg, cut.varus_deg)
    lesion = None
    if given.lesion is not None and radius_mm is not None:
        lesion = lesion_of(given.lesion, radius_mm, turn)
    return FemurShape(
        turn @ neck,
        values["alpha_angle_deg"],
        values["neck_shaft_angle_deg"],
        values["anteversion_deg"],
        assumed,
        turn,
        lesion,
    )


def digitised_neck_shaft_deg(neck: FloatArray, shaft: FloatArray, unit: str) -> float:
    """The neck-shaft angle (deg) of two digitised axes on the AP radiograph, each (2, 2)
    (lateral, superior): the neck from the head's end to its base, the shaft from proximal
    to distal; 180° less the angle between those directions. ``InputError`` for an axis
    of coincident points or an angle outside 90-170°."""
    for name, axis in (("neck", neck), ("shaft", shaft)):
        if np.hypot(*(axis[1] - axis[0])) == 0.0:
            raise InputError.at(f"femur.{name}_axis_{unit}", "its two points coincide: they give no direction")
    down_neck, down_shaft = (a[1] - a[0] for a in (neck, shaft))
    cosine = down_neck @ down_shaft / (np.hypot(*down_neck) * np.hypot(*down_shaft))
    angle = 180.0 - float(np.degrees(np.arccos(np.clip(cosine, -1.0, 1.0))))
    if not 90.0 <= angle <= 170.0:
        raise InputError.at(
            f"femur.neck_axis_{unit}",
            f"the digitised axes give a neck-shaft angle of {angle:.1f}°, outside 90-170° "
            "(the neck runs from the head's end to its base, the shaft from proximal to distal)",
        )
    return angle


@dataclass(frozen=True)
class Rim:
    """The socket's rim as great-circle arcs: ends p, q (k, 3) unit, the arcs' unit
    normals n (k, 3), the inside tests' n × p and q × n (k, 3), and each arc's region
    (k,) (index into ``REGIONS``, the region of the element that owns the edge)."""

    p: FloatArray
    q: FloatArray
    n: FloatArray
    after_p: FloatArray
    before_q: FloatArray
    regions: NDArray[np.intp]


def rim_of(articulation: Articulation, edges: tuple | None = None) -> Rim | None:
    """The (corrected) socket's rim (module docstring), None for a closed surface.
    ``edges``: its vertex pairs and their elements (``indices.rim_edges(...,
    with_faces=True)``), when the caller has them."""
    pairs, owners = rim_edges(articulation, with_faces=True) if edges is None else edges
    if len(pairs) < 3:
        return None
    unit = articulation.vertices_mm / np.linalg.norm(articulation.vertices_mm, axis=1, keepdims=True)
    p, q = unit[pairs[:, 0]], unit[pairs[:, 1]]
    n = np.cross(p, q)
    n /= np.linalg.norm(n, axis=1, keepdims=True)
    return Rim(p, q, n, np.cross(n, p), np.cross(q, n), articulation.regions[owners])


def rim_angles(rim: Rim, directions: FloatArray) -> tuple[FloatArray, NDArray[np.intp]]:
    """(g,) the angle (rad) from each unit direction (g, 3) to the nearest rim point, and
    (g,) which arc it is on (module docstring)."""
    across = directions @ rim.n.T  # (g, k)
    inside = (directions @ rim.after_p.T >= 0.0) & (directions @ rim.before_q.T >= 0.0)
    ends = np.maximum(directions @ rim.p.T, directions @ rim.q.T)
    # compared as cosines (the nearest is the largest), one arccos a direction
    cosines = np.where(inside, np.sqrt(np.clip(1.0 - across * across, 0.0, 1.0)), ends)
    nearest = np.argmax(cosines, axis=1)
    return np.arccos(np.clip(cosines[np.arange(len(directions)), nearest], -1.0, 1.0)), nearest


def clearance_deg(rim: Rim, femur: FemurShape, rotations: FloatArray) -> FloatArray:
    """(k,) how far (deg) the head-neck junction is from the rim in each posture rotation
    (k, 3, 3): the nearest rim point's angle from the turned neck axis R v, less α;
    at or below zero the femur impinges."""
    angles, _ = rim_angles(rim, rotations @ femur.neck_axis)
    return np.degrees(angles) - femur.alpha_deg


def impinging(rim: Rim | None, femur: FemurShape, rotations: FloatArray) -> NDArray[np.bool_]:
    """(k,) True for the posture rotations (k, 3, 3) in which the femur meets the rim
    (``rim_of``; all False on a surface with no rim, None)."""
    if rim is None:
        return np.zeros(len(rotations), dtype=bool)
    return clearance_deg(rim, femur, rotations) <= 0.0


def _motion_rotations(motions: list[str], angles_deg: FloatArray) -> FloatArray:
    """(m, g, 3, 3) the posture rotations of each motion at each of its angles (m, g)."""
    if not motions:
        return np.zeros((*angles_deg.shape, 3, 3))
    start = np.array([MOTIONS[m][0] for m in motions])[:, None, :]
    direction = np.array([MOTIONS[m][1] for m in motions])[:, None, :]
    return posture_rotations((start + angles_deg[..., None] * direction).reshape(-1, 3)).reshape(
        *angles_deg.shape, 3, 3
    )


def _first_contact(
    rim: Rim,
    femur: FemurShape,
    motions: list[str],
    clear: tuple[FloatArray, FloatArray],
    met: tuple[FloatArray, FloatArray],
) -> tuple[FloatArray, NDArray[np.intp]]:
    """(m,) the angle (deg) at which each motion's clearance reaches zero inside its
    bracket: ``clear`` the (m,) angles and clearances at its low end (clearance > 0),
    ``met`` at its high end (clearance ≤ 0); and (m,) the rim arc met
    there. Regula falsi with the Illinois step (the end kept twice has its clearance
    halved), all motions at once, until the brackets are ``CONTACT_TOLERANCE_DEG`` wide or
    ``CONTACT_STEPS`` are taken: the clearance is continuous, so the bracket always holds
    the crossing, and where it is smooth the steps converge superlinearly."""
    (low, f_low), (high, f_high) = clear, met
    kept = np.zeros(len(motions), dtype=np.int8)  # -1 the low end kept last step, +1 the high
    for _ in range(CONTACT_STEPS):
        if (high - low).max() <= CONTACT_TOLERANCE_DEG:
            break
        middle = high - f_high * (high - low) / (f_high - f_low)
        middle = np.where((middle > low) & (middle < high), middle, 0.5 * (low + high))
        f_middle = clearance_deg(rim, femur, _motion_rotations(motions, middle[:, None]).reshape(-1, 3, 3))
        hit = f_middle <= 0.0
        high, f_high = np.where(hit, middle, high), np.where(hit, f_middle, f_high)
        low, f_low = np.where(hit, low, middle), np.where(hit, f_low, f_middle)
        f_low = np.where(hit & (kept == -1), 0.5 * f_low, f_low)
        f_high = np.where(~hit & (kept == 1), 0.5 * f_high, f_high)
        kept = np.where(hit, -1, 1).astype(np.int8)
    directions = _motion_rotations(motions, high[:, None]).reshape(-1, 3, 3) @ femur.neck_axis
    _, arcs = rim_angles(rim, directions)
    return high, arcs


def _coarse_clearance(rim: Rim, femur: FemurShape, motions: list[str], steps: FloatArray) -> FloatArray:
    """(m, s) each motion's clearance (deg, ``clearance_deg``) at each coarse angle
    ``steps`` (s,), up to the first where it is met: +inf after that (those angles are
    not needed). ``COARSE_CHUNK`` angles at a time, so that a motion that meets the rim
    early (most do within 60°) is not turned through the whole grid."""
    clearance = np.full((len(motions), len(steps)), np.inf)
    turning = np.arange(len(motions))  # the motions that have not met the rim yet
    for first in range(0, len(steps), COARSE_CHUNK):
        angles = steps[first : first + COARSE_CHUNK]
        chunk = np.broadcast_to(angles, (len(turning), len(angles)))
        rotations = _motion_rotations([motions[j] for j in turning], chunk).reshape(-1, 3, 3)
        found = clearance_deg(rim, femur, rotations).reshape(chunk.shape)
        clearance[turning, first : first + len(angles)] = found
        turning = turning[~(found <= 0.0).any(axis=1)]
        if not len(turning):
            break
    return clearance


def motion_limits(rim: Rim, femur: FemurShape) -> dict[str, tuple[float | None, str | None]]:
    """Per motion of ``MOTIONS``, the largest angle (deg) before impingement and the rim
    region met; (None, None) when the rim is not met within ``ROM_LIMIT_DEG``. The first
    crossing is bracketed on a ``COARSE_STEP_DEG`` grid, then narrowed to
    ``CONTACT_TOLERANCE_DEG`` (``_first_contact``). A rim point that comes within the
    neck's reach and leaves it again inside one coarse step would be missed."""
    motions = list(MOTIONS)
    steps = np.arange(0.0, ROM_LIMIT_DEG + 0.5 * COARSE_STEP_DEG, COARSE_STEP_DEG)
    coarse = np.broadcast_to(steps, (len(motions), len(steps)))
    clearance = _coarse_clearance(rim, femur, motions, steps)
    met = clearance <= 0.0
    first = np.argmax(met, axis=1)
    out: dict[str, tuple[float | None, str | None]] = {}
    bracketed = np.array([j for j in range(len(motions)) if met[j].any() and first[j] > 0], dtype=np.intp)
    if len(bracketed):
        chosen, before, after = [motions[j] for j in bracketed], first[bracketed] - 1, first[bracketed]
        angles, arcs = _first_contact(
            rim,
            femur,
            chosen,
            (coarse[bracketed, before], clearance[bracketed, before]),
            (coarse[bracketed, after], clearance[bracketed, after]),
        )
        for motion, angle, arc in zip(chosen, angles, arcs, strict=True):
            out[motion] = (float(angle), REGIONS[rim.regions[arc]])
    for j, motion in enumerate(motions):
        if not met[j].any():
            out[motion] = (None, None)
        elif first[j] == 0:
            _, arcs = rim_angles(rim, femur.neck_axis[None])
            out[motion] = (0.0, REGIONS[rim.regions[arcs[0]]])
    return {motion: out[motion] for motion in motions}


def range_of_motion(rim: Rim | None, femur: FemurShape) -> tuple[dict, list[str]]:
    """The result's ``range_of_motion`` (CONTRACT.md) on the rim (``rim_of``; None: a
    closed surface): the six angles of ``MOTIONS``, ``impingement_region`` for each, and
    the femur they are for; and warnings (the values assumed, a rim never met, a femur
    that impinges at the neutral posture)."""
    femur_out = {
        "neck_shaft_angle_deg": femur.neck_shaft_angle_deg,
        "anteversion_deg": femur.anteversion_deg,
        "alpha_angle_deg": femur.alpha_deg,
        "neck_axis": femur.neck_axis.tolist(),
        "assumed": list(femur.assumed),
    }
    warnings = []
    if femur.assumed:
        values = ", ".join(f"{name} {ASSUMED[name]:g}" for name in femur.assumed)
        warnings.append(f"the femur is assumed where the request leaves it out: {values}")
    if rim is None:
        warnings.append("the articular surface has no rim (it is closed): its range of motion is null")
        out = dict.fromkeys(MOTIONS)
        return out | {"impingement_region": dict.fromkeys(MOTIONS), "femur": femur_out}, warnings
    limits = motion_limits(rim, femur)
    out = {motion: angle for motion, (angle, _) in limits.items()}
    never = [motion for motion, (angle, _) in limits.items() if angle is None]
    if never:
        warnings.append(f"no rim is met within {ROM_LIMIT_DEG:g}° of {', '.join(never)}: null")
    if any(angle == 0.0 for angle in out.values()):
        warnings.append("the femoral neck meets the rim at the neutral posture (its range of motion is 0)")
    regions = {motion: region for motion, (_, region) in limits.items()}
    return out | {"impingement_region": regions, "femur": femur_out}, warnings
