"""``run(request, arrays=True)``: every per-element field a numpy array (float64, int64
for indices), the same numbers as the list form bit for bit, and the JSON doors (the
command line, the service's store) write the same bytes from either."""

from __future__ import annotations

import copy
import json
from pathlib import Path

import numpy as np
import orjson

from dea_engine import api, run
from dea_engine.hip.results import as_lists
from tests.helpers import nodes

ROOT = Path(__file__).resolve().parents[1]
TYPICAL = json.loads((ROOT / "examples" / "typical_hip_radiograph.json").read_text())

#: (path to a field, its dtype kind) of a hip result's per-element fields.
PER_ELEMENT = (
    (("mesh", "vertices_mm"), "f"),
    (("mesh", "faces"), "i"),
    (("mesh", "centroids_mm"), "f"),
    (("mesh", "areas_mm2"), "f"),
    (("mesh", "exposure_mpa_s"), "f"),
    (("femoral_head", "vertices_mm"), "f"),
    (("femoral_head", "faces"), "i"),
    (("femoral_head", "areas_mm2"), "f"),
    (("femoral_head", "peak_pressure_mpa"), "f"),
    (("femoral_head", "exposure_mpa_s"), "f"),
)


def _at(document: dict, path: tuple[str, ...]):
    for part in path:
        document = document[part]
    return document


def _assert_arrays(result: dict) -> None:
    for path, kind in PER_ELEMENT:
        value = _at(result, path)
        assert isinstance(value, np.ndarray), path
        assert value.dtype == (np.float64 if kind == "f" else np.int64), (path, value.dtype)
    pressures = [c["pressure_mpa"] for c in result["cases"] if c["status"] == "converged"]
    assert pressures and all(isinstance(p, np.ndarray) and p.dtype == np.float64 for p in pressures)
    assert all(p.shape == (len(result["mesh"]["areas_mm2"]),) for p in pressures)


def test_a_hip_cycle_in_arrays_is_the_list_form_bit_for_bit():
    listed, arrayed = run(TYPICAL), run(TYPICAL, arrays=True)
    _assert_arrays(arrayed)
    assert as_lists(arrayed) == listed  # every float the same Python float
    assert api.dumps(arrayed) == api.dumps(listed) == orjson.dumps(listed)  # the same JSON bytes
    # the springs still carry each frame's load
    assert all(c["force_balance_error_n"] < 1e-6 * np.linalg.norm(c["force_n"]) for c in arrayed["cases"])


def test_changing_a_result_in_place_leaves_the_next_one_as_it_was():
    """A caller may write into its result (a researcher rescaling a map in place): no
    per-element field, array or list, is shared with what the engine keeps for the next
    result (the head's mesh is the same for every hip and is kept once)."""
    before = api.dumps(run(TYPICAL))  # bytes: nothing the engine keeps can change them
    for arrays in (True, False):
        mine = run(TYPICAL, arrays=arrays)
        for path, _ in PER_ELEMENT:
            value = _at(mine, path)
            if arrays:
                assert value.flags.writeable, path
                value[...] = 7
            elif isinstance(value[0], list):  # rows: change the row itself, not the outer list
                value[0][0] = 7
            else:
                value[0] = 7
        assert api.dumps(run(TYPICAL)) == before


def test_no_two_fields_of_a_studys_arrays_share_memory():
    """A study's ``baseline`` and ``best_result`` are solved on one mesh (a correction
    turns it and keeps its faces and areas; femoral osteotomies share one solve and its
    head map): each result's arrays are its own, so that writing into one changes nothing
    else in the document."""
    for name in ("pao_plan.json", "osteonecrosis_tro_plan.json"):
        study = run(json.loads((ROOT / "examples" / name).read_text()), arrays=True)
        fields = [(path, value) for path, value in nodes(study) if isinstance(value, np.ndarray)]
        assert len(fields) > 200, name
        for k, (first, a) in enumerate(fields):
            for second, b in fields[k + 1 :]:
                assert not np.shares_memory(a, b), (name, first, second)


def test_a_studys_complete_results_come_in_arrays_and_its_rows_are_unchanged():
    plan = json.loads((ROOT / "examples" / "pao_plan.json").read_text())
    plan["vary"] = [{"path": "geometry.correction.lateral_deg", "values": [0.0, 15.0]}]
    listed, arrayed = run(plan), run(plan, arrays=True)
    for name in ("baseline", "best_result"):
        _assert_arrays(arrayed[name])
    assert as_lists(arrayed) == listed
    assert api.dumps(arrayed) == api.dumps(listed)


def test_a_cross_checked_hips_twin_pressures_are_an_array_too():
    request = copy.deepcopy(TYPICAL)
    request["loads"]["frames"] = "peak"
    request["mesh"] = {"element_area_mm2": 8.0}
    request["cross_check"] = {"method": "fe"}
    listed, arrayed = run(request), run(request, arrays=True)
    twin = arrayed["cross_check"]
    assert isinstance(twin["pressure_mpa"], np.ndarray) and twin["pressure_mpa"].dtype == np.float64
    for result in (listed, arrayed):
        result["cross_check"].pop("seconds")  # the twin's wall time: the one figure two runs do not share
    assert as_lists(arrayed) == listed


def test_the_command_line_writes_the_same_json_as_the_list_form(tmp_path):
    import subprocess
    import sys

    source = tmp_path / "hip.json"
    source.write_text(json.dumps(TYPICAL))
    out = tmp_path / "result.json"
    done = subprocess.run(
        [sys.executable, "-m", "dea_engine.cli", "solve", str(source), "-o", str(out), "--png", str(tmp_path)],
        capture_output=True,
        text=True,
        check=False,
    )
    assert done.returncode == 0, done.stderr
    assert out.read_bytes() == orjson.dumps(run(TYPICAL)) + b"\n"
    assert (tmp_path / "cycle.png").exists()  # the pictures drawn from the same result


def test_the_services_store_packs_arrays_as_their_lists():
    from service.core.store import pack, unpack

    arrayed = run(TYPICAL, arrays=True)
    assert pack(arrayed) == pack(run(TYPICAL))
    assert unpack(pack(arrayed)) == run(TYPICAL)
