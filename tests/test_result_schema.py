"""Every result the engine makes is what the published result models say (the OpenAPI
document's, from which clients are generated): each analysis, geometry kind and case
status, checked field by field in both directions."""

import json
from pathlib import Path

import pytest
import trimesh
from pydantic import BaseModel

from dea_engine import run
from dea_engine.result_schemas import ContractResult
from tests.helpers import footing_2d, plate_3d

ROOT = Path(__file__).resolve().parents[1]


def _mesh_request() -> dict:
    sphere = trimesh.creation.icosphere(subdivisions=3, radius=25.0)
    keep = sphere.triangles_center[:, 1] > 5.0  # the upper cap
    socket = trimesh.Trimesh(sphere.vertices, sphere.faces[keep])
    socket.remove_unreferenced_vertices()
    return {
        "analysis": "hip_contact",
        "geometry": {
            "kind": "mesh",
            "vertices_mm": socket.vertices.tolist(),
            "faces": socket.faces.tolist(),
            "head_center_mm": [0, 0, 0],
            "head_radius_mm": 25.0,
        },
        "loads": {"cases": [{"label": "axial", "force_n": [0, 1500, 0]}]},
    }


REQUESTS = {
    "radiograph cycle": json.loads((ROOT / "examples" / "typical_hip_radiograph.json").read_text()),
    "cap, unstable and converged": {
        "analysis": "hip_contact",
        "geometry": {"kind": "spherical_cap", "radius_mm": 25.0, "half_angle_deg": 30},
        "loads": {"cases": [{"label": "out", "force_n": [0, -1000, 0]}, {"label": "in", "force_n": [0, 1000, 0]}]},
    },
    "mesh": _mesh_request(),
    "mesh, cross-checked with finite elements": _mesh_request() | {"cross_check": {"method": "fe"}},
    "rbsm 2D with shear": footing_2d(8, shear=10.0),
    "rbsm 3D": plate_3d(3, 2),
    "stem, zones": json.loads((ROOT / "examples" / "stem_interface_2d.json").read_text()),
    "radiograph cycle, corrected, with a threshold": json.loads(
        (ROOT / "examples" / "dysplastic_hip_radiograph.json").read_text()
    )
    | {"metrics": {"threshold_mpa": 2.0}},
    "study, refined": json.loads((ROOT / "examples" / "pao_plan.json").read_text())
    | {
        "vary": [
            {"path": "geometry.correction.lateral_deg", "values": [10, 25]},
            {"path": "geometry.correction.anterior_deg", "values": [0, 10]},
        ],
        "objective": {
            "minimise": "peak_exposure_mpa_s",
            "subject_to": [{"metric": "lateral_ce_deg", "min": 25}],
            "refine": True,
        },
    },
}
REQUESTS["radiograph cycle, corrected, with a threshold"]["geometry"]["correction"] = {"lateral_deg": 15}


def _undeclared(value, path: str = "") -> list[str]:
    """Paths of fields that a model holds only as extras (the models allow extras, for
    clients of later versions; the engine's own fields must all be declared)."""
    if isinstance(value, BaseModel):
        found = [f"{path}.{k}" for k in value.__pydantic_extra__ or {}]
        return found + [p for k in type(value).model_fields for p in _undeclared(getattr(value, k), f"{path}.{k}")]
    if isinstance(value, list):
        return [p for k, v in enumerate(value) for p in _undeclared(v, f"{path}[{k}]")]
    if isinstance(value, dict):
        return [p for k, v in value.items() for p in _undeclared(v, f"{path}.{k}")]
    return []


@pytest.mark.parametrize("name", REQUESTS)
def test_results_are_what_the_published_models_say(name):
    result = json.loads(json.dumps(run(REQUESTS[name])))
    typed = ContractResult.model_validate(result)
    # Nothing the engine wrote is left out of the models (they are closed: an undeclared
    # field is refused), and every field they declare is in the result: the published
    # schema marks them all required (issue 26), so a client may rely on each.
    assert typed.model_dump(mode="json") == result
    assert _undeclared(typed.root) == [], "fields the models do not declare"
    if name.startswith("study"):
        assert result["refined"]["improved"] in (True, False) and result["best"] is not None
        return
    statuses = {c["status"] for c in result["cases"]}
    if name.startswith("cap"):
        assert statuses == {"unstable", "converged"}
