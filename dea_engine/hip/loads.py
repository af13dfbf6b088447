"""Hip loads: explicit forces, or an activity of Bergmann et al. (2001) with a posture.

Measured: the hip contact force of the typical patient NPA (Bergmann et al. 2001,
J Biomech 34:859–871, Fig. 6), in % body weight, in the femur frame, at 1 % steps
(``dea_engine/data/``).

Assumed: the hip posture (flexion, adduction, internal rotation) at each instant, which
that data set does not give but which is needed to turn the force from the femur frame
into the joint (pelvis) frame. ``TYPICAL_POSTURES`` holds keyframes of typical adult
kinematics for each activity, written for this engine as round numbers in the usual
ranges of those activities. They were not measured on NPA and are not taken from a data
set. A client that has the patient's posture should send it (``posture`` or
``posture_curve``).

Frames. The joint frame has x anterior, y superior and z lateral. Bergmann's femur frame
has x medial, y anterior and z proximal along the femur's midline. With the femur in
neutral posture (its midline vertical), the force the head exerts on the acetabulum,
which is minus the force on the head, is, in joint axes,

    f_neutral = (minusFy, minusFz, −minusFx)      (anterior, superior, lateral)

The posture then rotates it: f = R_z(flexion) R_x(adduction) R_y(internal rotation)
f_neutral. Flexion turns about the lateral axis (knee forward), adduction about the
anterior axis (knee toward the midline), internal rotation about the femur's axis.
"""

from __future__ import annotations

import csv
from dataclasses import dataclass
from functools import cache
from importlib import resources

import numpy as np
from numpy.typing import NDArray

FloatArray = NDArray[np.float64]


@dataclass(frozen=True, eq=False)
class Frames:
    """The load cases to solve: labels, (k, 3) forces on the acetabulum (N), and for an
    activity the cycle percent, body weight and posture of each."""

    labels: tuple[str, ...]
    forces_n: FloatArray
    cycle_percent: FloatArray | None
    body_weight_n: float | None
    posture_deg: FloatArray | None
    posture_assumed: bool
    activity: str | None
    cycle_duration_s: float | None = None
    cycle_duration_assumed: bool = False

    @property
    def is_cycle(self) -> bool:
        """A whole activity cycle (its frames span time: exposure can be integrated)."""
        return self.cycle_duration_s is not None and len(self.labels) > 1


DATA_FILE = "bergmann2001_fig6_NPA_digitized.csv"
SOURCE = (
    "Bergmann G, Deuretzbacher G, Heller M, Graichen F, Rohlmann A, Strauss J, Duda GN (2001). "
    "Hip contact forces and gait patterns from routine activities. J Biomech 34:859-871 "
    "(HIP98, typical patient NPA, digitised from Fig. 6 at 1 % steps)"
)

#: Contract activity name -> (Bergmann's code, description).
ACTIVITIES: dict[str, tuple[str, str]] = {
    "slow_walking": ("WS", "slow walking, 3.5 km/h"),
    "normal_walking": ("WN", "normal walking, 3.9 km/h"),
    "fast_walking": ("WF", "fast walking, 5.3 km/h"),
    "upstairs": ("SU", "going upstairs, 17 cm steps"),
    "downstairs": ("SD", "going downstairs, 17 cm steps"),
    "standing_up": ("CU", "standing up from a 50 cm chair"),
    "sitting_down": ("CD", "sitting down on a 50 cm chair"),
    "knee_bend": ("KB", "knee bend"),
}

_WALK = {
    "flexion_deg": [(0, 30), (10, 26), (20, 15), (30, 5), (40, -5), (50, -10), (60, 0), (70, 15), (85, 32), (100, 30)],
    "adduction_deg": [(0, 0), (15, 6), (30, 4), (50, 0), (65, -6), (80, -3), (100, 0)],
    "rotation_deg": [(0, 0), (15, 3), (50, -3), (100, 0)],
}

#: ASSUMED typical postures: keyframes (percent of cycle, degrees), interpolated linearly.
TYPICAL_POSTURES: dict[str, dict[str, list[tuple[float, float]]]] = {
    "slow_walking": _WALK,
    "normal_walking": _WALK,
    "fast_walking": _WALK,
    "upstairs": {
        "flexion_deg": [(0, 60), (20, 45), (40, 20), (60, 5), (80, 45), (100, 60)],
        "adduction_deg": [(0, 0), (20, 6), (50, 2), (80, -4), (100, 0)],
        "rotation_deg": [(0, 0), (100, 0)],
    },
    "downstairs": {
        "flexion_deg": [(0, 20), (20, 15), (40, 15), (55, 20), (70, 35), (85, 40), (100, 20)],
        "adduction_deg": [(0, 0), (15, 5), (55, 5), (80, -3), (100, 0)],
        "rotation_deg": [(0, 0), (100, 0)],
    },
    "standing_up": {
        "flexion_deg": [(0, 90), (30, 95), (44, 85), (60, 60), (80, 25), (100, 5)],
        "adduction_deg": [(0, 0), (100, 0)],
        "rotation_deg": [(0, 0), (100, 0)],
    },
    "sitting_down": {
        "flexion_deg": [(0, 5), (20, 20), (45, 70), (70, 90), (100, 90)],
        "adduction_deg": [(0, 0), (100, 0)],
        "rotation_deg": [(0, 0), (100, 0)],
    },
    "knee_bend": {
        "flexion_deg": [(0, 5), (50, 60), (100, 5)],
        "adduction_deg": [(0, 0), (100, 0)],
        "rotation_deg": [(0, 0), (100, 0)],
    },
}

POSTURE_ANGLES = ("flexion_deg", "adduction_deg", "rotation_deg")

#: ASSUMED duration of one cycle of each activity (s), used to turn cycle percent into
#: time for the exposure metrics (MPa·s). Not measured on NPA: the paper's tables give
#: no durations. Walking: the activity's speed over a typical adult stride, in the range
#: of adult cadences of 100–120 steps/min (Perry J, Burnfield JM (2010), Gait Analysis:
#: Normal and Pathological Function, 2nd ed.). The stairs, chair and knee-bend values
#: are round numbers for an unhurried adult, written for this engine. A client that
#: timed its patient sends ``loads.cycle_duration_s``.
CYCLE_DURATIONS_S: dict[str, float] = {
    "slow_walking": 1.25,
    "normal_walking": 1.1,
    "fast_walking": 0.95,
    "upstairs": 1.4,
    "downstairs": 1.3,
    "standing_up": 2.0,
    "sitting_down": 2.5,
    "knee_bend": 3.0,
}


@dataclass(frozen=True)
class ActivityForces:
    """One activity's measured force, femur frame, % body weight.

    cycle_percent : (k,) ; magnitude : (k,) ; on_head : (k, 3) the force ON the head as
    (minusFx, minusFy, minusFz) columns: lateral, posterior, distal positive.
    """

    name: str
    cycle_percent: FloatArray
    magnitude: FloatArray
    minus_components: FloatArray

    @property
    def peak_index(self) -> int:
        return int(np.argmax(self.magnitude))


@cache
def _table() -> dict[str, list[list[float]]]:
    rows: dict[str, list[list[float]]] = {}
    text = resources.files("dea_engine.data").joinpath(DATA_FILE).read_text(encoding="utf-8")
    for row in csv.DictReader(text.splitlines()):
        rows.setdefault(row["activity"], []).append(
            [
                float(row["pct_cycle"]),
                float(row["F_pctBW"]),
                float(row["minusFx_pctBW"]),
                float(row["minusFy_pctBW"]),
                float(row["minusFz_pctBW_derived"]),
            ]
        )
    return rows


def activity_forces(name: str) -> ActivityForces:
    """The measured force curve of a contract activity name."""
    data = np.asarray(_table()[ACTIVITIES[name][0]])
    return ActivityForces(name, data[:, 0], data[:, 1], data[:, 2:5])


def posture_at(keyframes: dict[str, list[tuple[float, float]]], cycle_percent: FloatArray) -> FloatArray:
    """(k, 3) flexion, adduction, rotation (deg) at each cycle percent, interpolated."""
    out = np.empty((len(cycle_percent), 3))
    for j, angle in enumerate(POSTURE_ANGLES):
        pct, value = np.asarray(keyframes[angle], dtype=np.float64).T
        out[:, j] = np.interp(cycle_percent, pct, value)
    return out


def posture_rotations(posture_deg: FloatArray) -> FloatArray:
    """(k, 3, 3) rotations R_z(flexion) R_x(adduction) R_y(rotation); ``posture_deg``: (k, 3)."""
    f, a, r = np.radians(np.asarray(posture_deg, dtype=np.float64)).T
    cf, sf, ca, sa, cr, sr = np.cos(f), np.sin(f), np.cos(a), np.sin(a), np.cos(r), np.sin(r)
    # the product written out (the range of motion turns the femur through hundreds of
    # postures, and nine products of vectors are a fifth of the time of two of 3 x 3 stacks)
    sfsa, cfsa = sf * sa, cf * sa
    out = np.empty((len(f), 3, 3))
    out[:, 0, 0], out[:, 0, 1], out[:, 0, 2] = cf * cr - sfsa * sr, -sf * ca, cf * sr + sfsa * cr
    out[:, 1, 0], out[:, 1, 1], out[:, 1, 2] = sf * cr + cfsa * sr, cf * ca, sf * sr - cfsa * cr
    out[:, 2, 0], out[:, 2, 1], out[:, 2, 2] = -ca * sr, sa, ca * cr
    return out


def frame_rotations(frames: Frames) -> FloatArray:
    """(k, 3, 3) each frame's posture rotation (``posture_rotations``); the identity for
    explicit cases, which are at the neutral posture."""
    if frames.posture_deg is None:
        return np.tile(np.eye(3), (len(frames.labels), 1, 1))
    return posture_rotations(frames.posture_deg)


def acetabulum_forces(forces: ActivityForces, body_weight_n: float, posture_deg: FloatArray) -> FloatArray:
    """(k, 3) force the head exerts on the acetabulum, joint frame, N."""
    m = forces.minus_components
    neutral = np.stack([m[:, 1], m[:, 2], -m[:, 0]], axis=1) * body_weight_n / 100.0
    return np.einsum("kij,kj->ki", posture_rotations(posture_deg), neutral)


def describe_activities() -> list[dict]:
    """What ``dea activities`` and ``GET /v1/activities`` list: measured vs assumed."""
    out = []
    for name, (code, description) in ACTIVITIES.items():
        forces = activity_forces(name)
        k = forces.peak_index
        posture = posture_at(TYPICAL_POSTURES[name], forces.cycle_percent[k : k + 1])[0]
        out.append(
            {
                "name": name,
                "description": description,
                "force_source": SOURCE,
                "force_is": "measured (in vivo, instrumented prosthesis), digitised",
                "bergmann_code": code,
                "peak_force_percent_bw": float(forces.magnitude[k]),
                "peak_cycle_percent": float(forces.cycle_percent[k]),
                "frames": len(forces.cycle_percent),
                "posture_is": "assumed: typical adult kinematics, not measured on the data set's patient",
                "posture_at_peak_deg": dict(zip(POSTURE_ANGLES, [float(v) for v in posture], strict=True)),
                "posture_keyframes": TYPICAL_POSTURES[name],
                "cycle_duration_s": CYCLE_DURATIONS_S[name],
                "cycle_duration_is": "assumed: a typical adult's, not measured on the data set's patient",
            }
        )
    return out
