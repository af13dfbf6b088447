"""A typical dysplastic right hip, digitised on an AP radiograph, and a PAO plan for it.

The hip is ASSUMED (a generic dysplastic hip, not a patient), built as the typical hip
of ``typical_hip_radiograph.py`` is (same head, same digitising, same loads) but with
the shallow, anteriorly deficient socket of developmental dysplasia:

* lateral centre-edge (CE) angle 12° (dysplastic: below 20°; Wiberg's CE);
* acetabular sector angles (CT, at the level of the head centre): anterior 50°,
  posterior 92°. Anda et al. (1991, J Comput Assist Tomogr 15:115–120) found both
  lower in adult dysplastic hips than in normal ones (normal: 63 ± 6° and 105 ± 8°,
  the typical hip's), the anterior most; the two values here are round numbers in
  that direction, chosen for this example, not a cohort's means.

``pao_plan.json`` is a periacetabular osteotomy planned on it: a ``hip_study`` over
lateral × anterior correction (0–30° by 5°, 0–15° by 5°), minimising the peak
pressure of the normal-walking cycle under a lateral CE of 25–40° (the normal range),
an anterior coverage of at most 65° (more risks anterior over-coverage and
impingement; the typical normal hip has 58.8°) and a posterior sector angle (PASA) of
at least 90°: an anterior rotation takes posterior cover away, and Anda et al. (1991)
read a PASA of 90° or less as posterior undercoverage (normal 105 ± 8°; Mechlenburg et
al. 2019, Acta Radiol 60:895, measured 94 ± 7° in 170 asymptomatic hips).

``pao_rom_plan.json`` plans the same osteotomy with no coverage bound at all: over lateral
× anterior correction (0–50° by 10°, 0–30° by 10°) it keeps only an impingement-free
internal rotation of at least 25° with the hip flexed 90° (``hip.femur``; the femur
assumed: neck-shaft 130°, anteversion 15°, alpha 42°). 25° is this example's choice,
below the clinical 29.6–37.9° of Kouyoumdjian et al. 2012 (OTSR 98:17), not a published
threshold. The range of motion, not a CE bound, then stops the correction (docs/femur.md).

    python examples/dysplastic_hip_radiograph.py --write   # rewrites the three JSON files
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

from typical_hip_radiograph import radiograph_request

HERE = Path(__file__).resolve().parent
REQUEST_FILE = HERE / "dysplastic_hip_radiograph.json"
PLAN_FILE = HERE / "pao_plan.json"
ROM_PLAN_FILE = HERE / "pao_rom_plan.json"

CE_ANGLE_DEG = 12.0
ANTERIOR_SECTOR_DEG = 50.0
POSTERIOR_SECTOR_DEG = 92.0
#: The edges stop this far (rim arc) short of where they meet on the silhouette.
GAP_AT_NOTCH_DEG = 8.0


def dysplastic_hip_request(loads: dict | None = None) -> dict:
    """The radiograph request; ``loads`` defaults to normal walking, whole cycle."""
    return radiograph_request(
        loads, CE_ANGLE_DEG, ANTERIOR_SECTOR_DEG, POSTERIOR_SECTOR_DEG, GAP_AT_NOTCH_DEG, exact_meeting=True
    )


def pao_plan() -> dict:
    """The hip_study of the module docstring."""
    return {
        "analysis": "hip_study",
        "base": dysplastic_hip_request(),
        "vary": [
            {"path": "geometry.correction.lateral_deg", "values": [0, 5, 10, 15, 20, 25, 30]},
            {"path": "geometry.correction.anterior_deg", "values": [0, 5, 10, 15]},
        ],
        "objective": {
            "minimise": "peak_pressure_mpa",
            "subject_to": [
                {"metric": "lateral_ce_deg", "min": 25, "max": 40},
                {"metric": "anterior_coverage_deg", "max": 65},
                {"metric": "posterior_sector_deg", "min": 90},
            ],
        },
    }


def pao_rom_plan() -> dict:
    """The hip_study bounded by the range of motion alone (module docstring)."""
    return {
        "analysis": "hip_study",
        "base": dysplastic_hip_request(),
        "vary": [
            {"path": "geometry.correction.lateral_deg", "values": [0, 10, 20, 30, 40, 50]},
            {"path": "geometry.correction.anterior_deg", "values": [0, 10, 20, 30]},
        ],
        "objective": {
            "minimise": "peak_pressure_mpa",
            "subject_to": [{"metric": "internal_rotation_90_flexion_deg", "min": 25}],
        },
    }


if __name__ == "__main__":
    if "--write" in sys.argv:
        REQUEST_FILE.write_text(json.dumps(dysplastic_hip_request(), indent=1) + "\n", encoding="utf-8")
        PLAN_FILE.write_text(json.dumps(pao_plan(), indent=1) + "\n", encoding="utf-8")
        ROM_PLAN_FILE.write_text(json.dumps(pao_rom_plan(), indent=1) + "\n", encoding="utf-8")
        print(f"wrote {REQUEST_FILE}, {PLAN_FILE} and {ROM_PLAN_FILE}")
