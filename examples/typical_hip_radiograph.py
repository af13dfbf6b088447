"""A typical right hip as a clinician would digitise it on an AP radiograph.

The hip is ASSUMED (a generic normal hip, not a patient), built to the typical values
in the literature:

* femoral head radius 25 mm (typical range 20–30 mm);
* lateral centre-edge (CE) angle 35° (normal 25–40°);
* acetabular sector angles of Anda et al. (CT, at the level of the head centre):
  anterior 63°, posterior 105°, measured from the medial direction.

The acetabular rim is taken to be the circle on the head sphere through the three
points those angles fix: the lateral edge at the CE angle on the silhouette, and the
anterior and posterior rim at the level of the head centre. The example then
"digitises" it as a clinician would: 24 points of the head's outline (with 0.15 mm
of digitising scatter), the lateral edge, and the anterior and posterior edges
projected onto the radiograph plane, each listed from its lateral end to its
inferior end and stopped 8° of rim arc short of where the two meet, so that the
engine closes them along the sphere. Coordinates are on the image (lateral, superior),
in mm, with the head centre at (112, 86).

    python examples/typical_hip_radiograph.py          # summary of the eight activities
    python examples/typical_hip_radiograph.py --write  # rewrites typical_hip_radiograph.json
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
REQUEST_FILE = HERE / "typical_hip_radiograph.json"

RADIUS_MM = 25.0
CE_ANGLE_DEG = 35.0
ANTERIOR_SECTOR_DEG = 63.0
POSTERIOR_SECTOR_DEG = 105.0
IMAGE_CENTRE_MM = np.array([112.0, 86.0])  # (lateral, superior) of the head centre on the image
GAP_AT_NOTCH_DEG = 8.0
BODY_WEIGHT_N = 750.0


def rim_points(
    ce_deg: float = CE_ANGLE_DEG, anterior_deg: float = ANTERIOR_SECTOR_DEG, posterior_deg: float = POSTERIOR_SECTOR_DEG
) -> dict[str, np.ndarray]:
    """Unit directions (joint frame: x anterior, y superior, z lateral) of the rim's
    defining points and the rim circle's axis and half-angle."""
    ce, ant, post = np.radians([ce_deg, anterior_deg, posterior_deg])
    lateral = np.array([0.0, np.cos(ce), np.sin(ce)])
    anterior = np.array([np.sin(ant), 0.0, -np.cos(ant)])  # from medial (−z) toward anterior (+x)
    posterior = np.array([-np.sin(post), 0.0, -np.cos(post)])
    axis = np.cross(anterior - lateral, posterior - lateral)
    axis /= np.linalg.norm(axis)
    if axis @ np.array([0.0, 1.0, -1.0]) < 0:  # toward the socket's depth (superomedial)
        axis = -axis
    return {
        "lateral": lateral,
        "anterior": anterior,
        "posterior": posterior,
        "axis": axis,
        "half_angle_deg": float(np.degrees(np.arccos(axis @ lateral))),
    }


def _rim_arc(start: np.ndarray, axis: np.ndarray, sign: float, count: int, end_angle: float) -> np.ndarray:
    """Points turning ``start`` about ``axis`` by 0..end_angle (rad), direction ``sign``."""
    t = np.linspace(0.0, end_angle, count)[:, None] * sign
    along = (start @ axis) * axis
    across = start - along
    return along + np.cos(t) * across + np.sin(t) * np.cross(axis, across)


def _to_image(directions: np.ndarray) -> list[list[float]]:
    """(lateral, superior) image coordinates (mm) of head-sphere directions."""
    zy = RADIUS_MM * directions[:, [2, 1]] + IMAGE_CENTRE_MM
    return np.round(zy, 3).tolist()


def typical_hip_request(loads: dict | None = None) -> dict:
    """The radiograph request; ``loads`` defaults to normal walking, whole cycle."""
    return radiograph_request(loads)


def radiograph_request(
    loads: dict | None = None,
    ce_deg: float = CE_ANGLE_DEG,
    anterior_deg: float = ANTERIOR_SECTOR_DEG,
    posterior_deg: float = POSTERIOR_SECTOR_DEG,
    gap_at_notch_deg: float = GAP_AT_NOTCH_DEG,
    exact_meeting: bool = False,
) -> dict:
    """A hip digitised as the module docstring says, its rim through the lateral edge at
    ``ce_deg`` and the rim at the head centre's level at the two sector angles; the
    edges stop ``gap_at_notch_deg`` of rim arc short of where they meet: where the rim
    crosses the silhouette again with ``exact_meeting``, else half-way round the rim."""
    rim = rim_points(ce_deg, anterior_deg, posterior_deg)
    axis, lateral = rim["axis"], rim["lateral"]
    # The second crossing of the silhouette (x = 0) is where the anterior and posterior
    # edges meet inferiorly; each edge runs from the lateral edge toward it.
    along = (lateral @ axis) * axis
    across = lateral - along
    turn = np.cross(axis, across)
    sign = 1.0 if turn[0] > 0 else -1.0  # anterior half first: x > 0
    # Where the rim crosses the silhouette again, turning anteriorly from the lateral
    # edge: x(t) = along_x (1 − cos t) + sign · turn_x sin t = 0, tan(t/2) = −sign · turn_x / along_x.
    # (The typical hip keeps the half-way split it was first written with, pi: its rim
    # meets the silhouette again at 177.2°, so its edges stop 5° and 11° short of the
    # meeting instead of 8°, and its request, and the figures published from it, stay.)
    meet = np.pi if exact_meeting is False else float(np.mod(2 * np.arctan2(-sign * turn[0], along[0]), 2 * np.pi))
    gap = np.radians(gap_at_notch_deg)
    anterior = _rim_arc(lateral, axis, sign, 16, meet - gap)[1:]
    posterior = _rim_arc(lateral, axis, -sign, 16, 2 * np.pi - meet - gap)[1:]
    rng = np.random.default_rng(2026)
    angles = np.radians(np.linspace(-150.0, 110.0, 24))  # the outline visible below the sourcil
    contour = IMAGE_CENTRE_MM + RADIUS_MM * np.stack([np.sin(angles), -np.cos(angles)], axis=1)
    contour += rng.normal(scale=0.15, size=contour.shape)
    return {
        "analysis": "hip_contact",
        "geometry": {
            "kind": "radiograph",
            "side": "right",
            "femoral_head": {"contour_mm": np.round(contour, 3).tolist()},
            "lateral_edge_mm": _to_image(lateral[None, :])[0],
            "anterior_edge_mm": _to_image(anterior),
            "posterior_edge_mm": _to_image(posterior),
        },
        "cartilage": {"model": "linear", "youngs_modulus_mpa": 11.85, "poisson_ratio": 0.45, "thickness_mm": 2.66},
        "mesh": {"element_area_mm2": 1.0},
        "loads": loads or {"activity": "normal_walking", "body_weight_n": BODY_WEIGHT_N, "frames": "cycle"},
    }


ACTIVITIES = (
    "fast_walking",
    "normal_walking",
    "slow_walking",
    "standing_up",
    "sitting_down",
    "knee_bend",
    "upstairs",
    "downstairs",
)

#: Seed Table 2 (Yoshida et al.'s DEA): peak pressure (MPa), region, contact area (% of
#: the articular area), % of the cycle at the peak, contact force (%BW).
SEED_TABLE_2 = {
    "fast_walking": (3.28, "lateral_roof", 78.7, 12.5, 274),
    "normal_walking": (3.24, "lateral_roof", 74.3, 14.5, 234),
    "slow_walking": (2.87, "lateral_roof", 81.2, 14.0, 243),
    "standing_up": (8.97, "posterior_horn", 19.7, 35.0, 179),
    "sitting_down": (9.34, "posterior_horn", 17.4, 50.5, 148),
    "knee_bend": (3.45, "posterior_horn", 51.4, 53.0, 140),
    "upstairs": (5.71, "lateral_roof", 52.1, 11.0, 240),
    "downstairs": (3.77, "lateral_roof", 80.4, 55.0, 314),
}


def table_2() -> list[dict]:
    """Each activity's whole cycle on the typical hip: the seed's Table 2 columns."""
    from dea_engine import run

    rows = []
    for activity in ACTIVITIES:
        summary = run(typical_hip_request({"activity": activity, "body_weight_n": BODY_WEIGHT_N, "frames": "cycle"}))[
            "summary"
        ]
        rows.append({"activity": activity} | summary)
    return rows


if __name__ == "__main__":
    if "--write" in sys.argv:
        REQUEST_FILE.write_text(json.dumps(typical_hip_request(), indent=1) + "\n", encoding="utf-8")
        print(f"wrote {REQUEST_FILE}")
    else:
        print(
            f"{'activity':<15} {'peak MPa':>8} {'region':<15} {'area %':>6} {'cycle %':>7} {'force %BW':>9}"
            "   | seed: peak, region, area %, cycle %, force %BW"
        )
        for row in table_2():
            seed = SEED_TABLE_2[row["activity"]]
            print(
                f"{row['activity']:<15} {row['peak_pressure_mpa']:8.2f} {row['peak_region']:<15} "
                f"{row['contact_area_percent']:6.1f} {row['cycle_percent']:7.0f} {row['contact_force_percent_bw']:9.0f}"
                f"   | {seed[0]:.2f} {seed[1]} {seed[2]} {seed[3]} {seed[4]}"
            )
