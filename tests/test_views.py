"""The summary view (issue 26, CONTRACT.md "Sharing and views"): a result without its
per-element arrays, everything else exactly as in the result, typed by its own models,
and small: the bundled PAO plan's under 300 KB."""

from __future__ import annotations

import copy
import json
from pathlib import Path

import pytest

from dea_engine import InputError, run
from dea_engine.outputs.views import view
from dea_engine.result_schemas import ContractSummaryView

ROOT = Path(__file__).resolve().parents[1]


def _numeric_lists(value, path="") -> list[tuple[str, int]]:
    """Every list of numbers (or of lists of numbers) longer than 8, by its path."""
    if isinstance(value, dict):
        return [found for key, item in value.items() for found in _numeric_lists(item, f"{path}.{key}")]
    if isinstance(value, list):
        if value and all(isinstance(item, dict) for item in value):
            return [found for item in value for found in _numeric_lists(item, f"{path}[]")]
        return [(path, len(value))] if len(value) > 8 else []
    return []


@pytest.fixture(scope="module")
def lesioned_twin() -> dict:
    """Walking's peak on 4 mm² elements with its FE twin and a lesion: every array kind."""
    request = json.loads((ROOT / "examples" / "typical_hip_radiograph.json").read_text())
    request["loads"]["frames"] = "peak"
    request["mesh"] = {"element_area_mm2": 4.0}
    request["cross_check"] = {"method": "fe"}
    request["femur"] = {"lesion": {"center": [0.0, 23.9, 7.3], "half_angle_deg": 25.0}}
    return run(request)


def test_a_hip_result_s_summary_is_the_result_without_its_arrays(lesioned_twin):
    result = lesioned_twin
    before = copy.deepcopy(result)
    summary = view(result, "summary")
    assert result == before  # the result is left as it was
    assert _numeric_lists(summary) == []
    assert sorted(path for path, _ in _numeric_lists(result)) == [
        ".cases[].pressure_mpa",
        ".cross_check.pressure_mpa",
        ".femoral_head.areas_mm2",
        ".femoral_head.faces",
        ".femoral_head.peak_pressure_mpa",
        ".femoral_head.vertices_mm",
        ".lesion.faces",
        ".mesh.areas_mm2",
        ".mesh.centroids_mm",
        ".mesh.faces",
        ".mesh.regions",
        ".mesh.vertices_mm",
    ]
    # Everything else as it is in the result.
    assert set(result) - set(summary) == {"mesh", "femoral_head"}
    for key in summary:
        if key not in ("cases", "cross_check", "lesion"):
            assert summary[key] == result[key], key
    for full, short in zip(result["cases"], summary["cases"], strict=True):
        assert {k: v for k, v in full.items() if k != "pressure_mpa"} == short
    assert {k: v for k, v in result["cross_check"].items() if k != "pressure_mpa"} == summary["cross_check"]
    assert {k: v for k, v in result["lesion"].items() if k != "faces"} == summary["lesion"]
    ContractSummaryView.model_validate(summary)


def test_the_bundled_plan_s_summary_is_under_300_kb_and_keeps_every_figure():
    result = run(json.loads((ROOT / "examples" / "pao_plan.json").read_text()))
    summary = view(result, "summary")
    size = len(json.dumps(summary).encode())
    assert size < 300_000, size
    assert len(json.dumps(result).encode()) > 30 * size  # the members' arrays were the bulk
    for key in ("axes", "objective", "variants", "best", "summary", "refined"):
        assert summary[key] == result[key], key
    for name in ("baseline", "best_result", "refined_result"):
        member = result[name]
        if member is None:
            assert summary[name] is None
            continue
        assert summary[name] == {
            "summary": member["summary"],
            "range_of_motion": member["range_of_motion"],
            "indices": member["geometry"]["indices"],
            "correction": member["geometry"]["correction"],
        }
    assert _numeric_lists(summary) == []
    ContractSummaryView.model_validate(summary)


def test_an_rbsm_result_s_summary_names_its_interfaces_only():
    result = run(json.loads((ROOT / "examples" / "stem_interface_2d.json").read_text()))
    summary = view(result, "summary")
    assert _numeric_lists(summary) == []
    assert [s["interface"] for s in summary["cases"][0]["springs"]] == [
        s["interface"] for s in result["cases"][0]["springs"]
    ]
    assert summary["cases"][0]["zones"] == result["cases"][0]["zones"]
    ContractSummaryView.model_validate(summary)


def test_an_unknown_view_is_refused_naming_the_field():
    with pytest.raises(InputError, match="'full' is not one of"):
        view({"analysis": "hip_contact"}, "full")
