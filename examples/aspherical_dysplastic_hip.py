"""A dysplastic right hip whose femoral head is aspherical, and a PAO plan for it on the
``layer`` foundation.

The hip is ``dysplastic_hip_radiograph.py``'s (lateral CE 12°, the same digitised rim
and head contour, normal walking) with two surfaces of its own:

* **the head** is an ellipse in the frontal plane, long mediolaterally and short
  superiorly: semi-axes (R, R − 0.4, R + 0.4) mm along (anterior, superior, lateral), a
  head flattened on top by 0.4 mm. The shape is what the literature reports of
  dysplastic heads: "dysplastic hips showed an elliptical femoral head" (Steppacher et
  al. 2008, CORR 466:782, MR arthrography of 50 dysplastic hips), flattening of the head
  growing with the dysplasia (Mahieu et al. 2018, Acta Orthop Belg 84:239, CT shape
  models of 40 dysplastic hips). The 0.4 mm is ASSUMED (those studies give no
  millimetres that fit here); a CT's own head goes in ``geometry.head`` as a mesh.
* **the socket** lies on the sphere of its sourcil, digitised from 40° medial to the
  lateral edge (CE 12°) on a circle 0.5 mm larger than the head's and concentric with
  it (ASSUMED: just enough to hold the head's long axis, 0.1 mm to spare). Its Tönnis
  angle comes out 14.0° (dysplastic: above 10°).

``aspherical_pao_plan.json`` varies the lateral correction 0–50° by 5° and the anterior
0° and 10°, minimising the peak pressure at the walking cycle's peak (the single-leg
stance of the FE studies, Kitamura et al. 2022) on the ``layer`` foundation, bounded
only far away (lateral CE at most 65°): the optimum is the model's, not a bound's
(docs/two_surfaces.md).

    python examples/aspherical_dysplastic_hip.py --write   # rewrites both JSON files
"""

from __future__ import annotations

import copy
import json
import sys
from pathlib import Path

import numpy as np
from dysplastic_hip_radiograph import CE_ANGLE_DEG, dysplastic_hip_request

from dea_engine.hip.geometry import fit_circle

HERE = Path(__file__).resolve().parent
REQUEST_FILE = HERE / "aspherical_dysplastic_hip.json"
PLAN_FILE = HERE / "aspherical_pao_plan.json"

#: The head's semi-axes less its fitted radius (mm): anterior, superior, lateral.
HEAD_DEVIATIONS_MM = (0.0, -0.4, 0.4)
#: The socket's sphere over the head's (mm), and where its sourcil starts (deg, medial).
SOCKET_CLEARANCE_MM = 0.5
SOURCIL_MEDIAL_DEG = -40.0


def aspherical_hip_request() -> dict:
    """The hip_contact request of the module docstring, on the ``layer`` foundation."""
    request = dysplastic_hip_request()
    geometry = request["geometry"]
    centre, radius, _ = fit_circle(np.asarray(geometry["femoral_head"]["contour_mm"]), "contour")
    geometry["head"] = {"shape": "ellipsoid", "semi_axes_mm": [round(radius + d, 3) for d in HEAD_DEVIATIONS_MM]}
    angles = np.radians(np.linspace(SOURCIL_MEDIAL_DEG, CE_ANGLE_DEG, 9))
    socket = radius + SOCKET_CLEARANCE_MM
    geometry["sourcil_mm"] = np.round(
        np.column_stack([centre[0] + socket * np.sin(angles), centre[1] + socket * np.cos(angles)]), 3
    ).tolist()
    request["cartilage"] = {"model": "linear", "foundation": "layer"}
    return request


def aspherical_pao_plan() -> dict:
    """The hip_study of the module docstring."""
    base = copy.deepcopy(aspherical_hip_request())
    base["loads"] = {**base["loads"], "frames": "peak"}
    return {
        "analysis": "hip_study",
        "base": base,
        "vary": [
            {"path": "geometry.correction.lateral_deg", "values": list(range(0, 55, 5))},
            {"path": "geometry.correction.anterior_deg", "values": [0, 10]},
        ],
        "objective": {
            "minimise": "peak_pressure_mpa",
            "subject_to": [{"metric": "lateral_ce_deg", "max": 65}],
        },
    }


if __name__ == "__main__":
    if "--write" in sys.argv:
        REQUEST_FILE.write_text(json.dumps(aspherical_hip_request(), indent=1) + "\n")
        PLAN_FILE.write_text(json.dumps(aspherical_pao_plan(), indent=1) + "\n")
        print(f"wrote {REQUEST_FILE.name} and {PLAN_FILE.name}")
    else:
        print(json.dumps(aspherical_hip_request(), indent=1))
