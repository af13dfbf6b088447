"""The seed paper's 2D stem–bone study (section 4.1, Table 1), as an rbsm request.

A non-cemented femoral stem and the femur are two 10 mm thick rigid bodies joined by
compression-only normal springs and shear springs every 1 mm along the interface;
k_d = 200,000 N/mm³ (per unit area), k_s = 0, 1000 or 2000; 3000 N at 15° inclined
laterally at the head centre; the distal femur fixed; the interface in ten zones.

The seed does not publish its geometry, so this one is ASSUMED, a generic straight
tapered stem (frame: x lateral, y superior, mm; origin on the stem axis at the
resection level):

* lateral interface  x = 12 + 6 y / 130   for −130 <= y <= 0 (a straight taper),
* medial interface   x = −(6 + 14 t²), t = max(0, 1 + y/50): a proximal medial flare
  (calcar) over the top 50 mm, parallel-sided below it,
* head centre (−38, 40): 38 mm medial offset, 40 mm above the resection.

Zones, Gruen-like around the stem: 1–5 lateral from proximal to distal, 6–10 medial
from distal to proximal (26 mm each). With only rigid bodies and springs the zone
stresses depend on k_s/k_d and the geometry, not on k_d itself.

    python examples/stem_interface_2d.py            # prints the comparison with Table 1
    python examples/stem_interface_2d.py --fe       # and the FE twin's (needs the [fe] extra)
    python examples/stem_interface_2d.py --write    # rewrites stem_interface_2d.json
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
REQUEST_FILE = HERE / "stem_interface_2d.json"

THICKNESS_MM = 10.0
STEM_LENGTH_MM = 130.0
HEAD_CENTRE_MM = (-38.0, 40.0)
LOAD_N = 3000.0
LOAD_ANGLE_DEG = 15.0
NORMAL_STIFFNESS = 200_000.0
ZONES_PER_SIDE = 5
MEDIAL_FLARE_MM = 50.0

#: Seed Table 1, FEM columns by K_s (MPa): K_s = 0 frictionless, then K_s = 1000 with
#: μ = 0.05 and K_s = 2000 with μ = 0.11 (``SEED_FEM_FRICTION``).
SEED_TABLE_1_FEM = {
    0: [9.91, 9.32, 2.71, 3.46, 4.25, 3.91, 4.64, 1.50, 8.74, 16.36],
    1000: [8.12, 7.51, 2.15, 2.72, 3.43, 2.99, 3.59, 1.12, 6.53, 13.86],
    2000: [6.87, 6.24, 1.76, 2.21, 2.84, 2.35, 2.86, 0.85, 5.02, 12.13],
}
SEED_FEM_FRICTION = {0: None, 1000: 0.05, 2000: 0.11}
#: Seed Table 1's measure of the two methods' difference, √Σ(σ_DEA − σ_FEM)² over the ten
#: zones, MPa, by k_s (the table calls it RMS; it is not divided by the ten zones).
SEED_TABLE_1_DIFFERENCE = {0: 8.14, 1000: 6.47, 2000: 5.41}

#: Seed Table 1, DEA columns: summed compressive stress per zone (MPa), by k_s.
SEED_TABLE_1_DEA = {
    0: [10.55, 9.84, 7.90, 3.94, 0.21, 4.77, 0.51, 0.0, 7.72, 17.32],
    1000: [8.18, 7.79, 6.44, 3.46, 0.33, 3.24, 0.18, 0.0, 6.49, 14.39],
    2000: [6.60, 6.43, 5.45, 3.13, 0.46, 2.24, 0.07, 0.0, 5.67, 12.42],
}


def _side(x_of_y, slope_of_y, medial: bool) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Springs at 1 mm steps of height along one side: points, normals (femur -> stem), areas."""
    edges = np.linspace(0.0, -STEM_LENGTH_MM, int(STEM_LENGTH_MM) + 1)
    y = 0.5 * (edges[:-1] + edges[1:])
    points = np.stack([x_of_y(y), y], axis=1)
    slope = slope_of_y(y)  # dx/dy
    # Bone lies outside the stem; the normal points from the bone into the stem.
    normals = np.stack([np.ones_like(y), -slope], axis=1) if medial else np.stack([-np.ones_like(y), slope], axis=1)
    normals /= np.linalg.norm(normals, axis=1, keepdims=True)
    segment = np.hypot(1.0, slope) * 1.0  # arc length of each 1 mm step in height
    return points, normals, segment * THICKNESS_MM


def stem_request(shear_stiffness: float = 0.0) -> dict:
    """The rbsm request of the stem study for one shear stiffness (N/mm³)."""
    lat = _side(
        lambda y: 12.0 + 6.0 * y / STEM_LENGTH_MM, lambda y: np.full_like(y, 6.0 / STEM_LENGTH_MM), medial=False
    )

    def flare(y: np.ndarray) -> np.ndarray:
        return np.clip(1.0 + y / MEDIAL_FLARE_MM, 0.0, None)

    med = _side(lambda y: -(6.0 + 14.0 * flare(y) ** 2), lambda y: -28.0 * flare(y) / MEDIAL_FLARE_MM, medial=True)
    # Medial springs listed distal -> proximal so that zones 6..10 run up the medial side.
    med = tuple(a[::-1] for a in med)
    points = np.concatenate([lat[0], med[0]])
    normals = np.concatenate([lat[1], med[1]])
    areas = np.concatenate([lat[2], med[2]])
    per_zone = int(STEM_LENGTH_MM) // ZONES_PER_SIDE
    zones = [
        {"name": str(z + 1), "springs": list(range(z * per_zone, (z + 1) * per_zone))}
        for z in range(2 * ZONES_PER_SIDE)
    ]
    angle = np.radians(LOAD_ANGLE_DEG)
    force = [LOAD_N * np.sin(angle), -LOAD_N * np.cos(angle)]  # on the head: down, tilted laterally
    return {
        "analysis": "rbsm",
        "dimension": 2,
        "bodies": [
            {"name": "femur", "fixed": True},
            {"name": "stem", "centroid_mm": [0.0, -STEM_LENGTH_MM / 2]},
        ],
        "interfaces": [
            {
                "name": "stem-bone",
                "bodies": ["femur", "stem"],
                "points_mm": np.round(points, 6).tolist(),
                "normals": np.round(normals, 9).tolist(),
                "areas_mm2": np.round(areas, 9).tolist(),
                "normal": {"behaviour": "compression_only", "stiffness_mpa_per_mm": NORMAL_STIFFNESS},
                "shear": {"stiffness_mpa_per_mm": shear_stiffness, "mode": "in_contact"},
                "zones": zones,
            }
        ],
        "loads": {
            "cases": [
                {
                    "label": f"single stance, k_s={shear_stiffness:g}",
                    "body": "stem",
                    "force_n": [round(f, 9) for f in force],
                    "point_mm": list(HEAD_CENTRE_MM),
                }
            ]
        },
    }


def zone_values(result: dict, key: str = "mean_normal_stress_mpa") -> list[float]:
    """One figure per zone, zones 1..10, from a result."""
    zones = result["cases"][0]["zones"]
    return [zones[str(z)][key] for z in range(1, 2 * ZONES_PER_SIDE + 1)]


def compare() -> list[str]:
    """Solve for k_s = 0, 1000, 2000 and lay our zone mean stresses beside the seed's
    Table 1 values (whose magnitudes are those of zone mean stresses: see docs)."""
    from dea_engine import run

    lines = ["zone  " + "  ".join(f"ours ks={k:<5} seed  " for k in SEED_TABLE_1_DEA)]
    ours = {k: zone_values(run(stem_request(k))) for k in SEED_TABLE_1_DEA}
    for z in range(2 * ZONES_PER_SIDE):
        lines.append(f"{z + 1:>4}  " + "  ".join(f"{ours[k][z]:12.2f} {SEED_TABLE_1_DEA[k][z]:6.2f}" for k in ours))
    return lines


def difference(a: list[float], b: list[float]) -> float:
    """Seed Table 1's measure of two columns' difference, √Σ (a_i − b_i)², MPa."""
    return float(np.sqrt(np.sum((np.asarray(a) - np.asarray(b)) ** 2)))


def compare_fe() -> list[str]:
    """Table 1 as the seed made it: for each shear column, this engine's rbsm zones
    beside its plane-strain FE twin's (``dea_engine.fe.stem``, with the side plate and
    the seed's friction), the seed's DEA and FEM columns, and each pair's difference."""
    from dea_engine import run
    from dea_engine.fe.stem import stem_twin

    lines = []
    for k in SEED_TABLE_1_DEA:
        request = stem_request(float(k))
        dea = zone_values(run(request))
        twin = stem_twin(request, friction=SEED_FEM_FRICTION[k])
        fe = [twin.zone_means_mpa[str(z)] for z in range(1, 2 * ZONES_PER_SIDE + 1)]
        seed_dea, seed_fe = SEED_TABLE_1_DEA[k], SEED_TABLE_1_FEM[k]
        friction = SEED_FEM_FRICTION[k]
        lines += ["", f"k_s = K_s = {k}, FE friction μ = {friction if friction is not None else 0}"]
        lines.append("zone   ours: DEA      FE    seed: DEA      FE")
        lines += [
            f"{z + 1:>4}  {dea[z]:10.2f} {fe[z]:7.2f}  {seed_dea[z]:10.2f} {seed_fe[z]:7.2f}" for z in range(len(dea))
        ]
        lines.append(
            f"√Σ(DEA − FE)²: ours {difference(dea, fe):.2f} MPa, the seed's {difference(seed_dea, seed_fe):.2f} MPa "
            f"(its Table 1 prints {SEED_TABLE_1_DIFFERENCE[k]}); the twin's force balance "
            f"{twin.force_balance_error_n:.1e} N, {twin.iterations} contact-set passes"
        )
    return lines


if __name__ == "__main__":
    if "--write" in sys.argv:
        REQUEST_FILE.write_text(json.dumps(stem_request(0.0), indent=1) + "\n", encoding="utf-8")
        print(f"wrote {REQUEST_FILE}")
    else:
        print("\n".join(compare()))
        if "--fe" in sys.argv:
            print("\n".join(compare_fe()))
