"""``analysis: "hip_cohort"`` through the Python door and the command line: members solved
on their own, statistics against closed forms, failures kept, bad input refused before
anything is solved, each problem naming the member."""

from __future__ import annotations

import copy
import json
import math
import subprocess
import sys

import numpy as np
import pytest

from dea_engine import InputError, constants, run, validate
from dea_engine.hip import cohort
from dea_engine.outputs import render, view
from dea_engine.result_schemas import ContractResult, ContractSummaryView

R = 25.0  # mm


def hemisphere(force_n: float) -> dict:
    """A congruent hemisphere pressed along its axis: linear springs, p = p0 cos θ with
    p0 = 3F / (2π R²) (seed eq. 10; ``tests/test_closed_forms.py``)."""
    return {
        "analysis": "hip_contact",
        "geometry": {"kind": "spherical_cap", "radius_mm": R, "axis": [0, 1, 0], "half_angle_deg": 90},
        "mesh": {"element_area_mm2": 8.0},
        "loads": {"cases": [{"label": "axial", "force_n": [0, force_n, 0]}]},
    }


FORCES = (800.0, 1000.0, 1500.0, 2000.0, 2600.0)


def loaded_cohort(statistics=("peak_pressure_mpa", "contact_area_mm2", "lesion_peak_pressure_mpa")) -> dict:
    return {
        "analysis": "hip_cohort",
        "members": [{"id": f"h{k:02d}", "request": hemisphere(f)} for k, f in enumerate(FORCES)],
        "statistics": list(statistics),
    }


@pytest.fixture(scope="module")
def solved() -> dict:
    return run(loaded_cohort())


def test_the_statistics_are_the_closed_forms_of_a_known_sample():
    s = cohort.statistics_of([1.0, 2.0, 3.0, 4.0])
    assert s["n"] == 4 and s["mean"] == 2.5 and s["median"] == 2.5 and s["min"] == 1.0 and s["max"] == 4.0
    assert s["sd"] == pytest.approx(math.sqrt(5.0 / 3.0), rel=1e-15)  # sample sd: Σ(x - 2.5)² / 3
    # linear interpolation between order statistics: x(1) + 0.05·3·(x(2) - x(1)), symmetric at 95 %
    assert s["p5"] == pytest.approx(1.15, rel=1e-15) and s["p95"] == pytest.approx(3.85, rel=1e-15)
    assert cohort.statistics_of([7.0]) == {"n": 1, "mean": 7.0, "sd": None} | dict.fromkeys(
        ("median", "p5", "p95", "min", "max"), 7.0
    )
    assert cohort.statistics_of([]) == {"n": 0} | dict.fromkeys(("mean", "sd", "median", "p5", "p95", "min", "max"))


def test_each_member_is_its_own_request_and_linear_springs_scale_with_the_load(solved):
    members = solved["members"]
    assert [m["id"] for m in members] == [f"h{k:02d}" for k in range(len(FORCES))]
    assert all(m["status"] == "succeeded" and m["message"] is None for m in members)
    # each member's figures are its own request's, solved alone
    alone = run(hemisphere(FORCES[2]))
    assert members[2]["summary"] == alone["summary"] and members[2]["indices"] == alone["geometry"]["indices"]
    # conservation: the springs carry each member's load
    case = alone["cases"][0]
    assert case["force_balance_error_n"] < 1e-9 * FORCES[2]
    # the congruent hemisphere: p0 = 3F / (2π R²) within the mesh's faceting, and exactly linear in F
    peaks = np.array([m["summary"]["peak_pressure_mpa"] for m in members])
    closed = 3.0 * np.array(FORCES) / (2.0 * math.pi * R**2)
    assert peaks == pytest.approx(closed, rel=2e-3)
    assert peaks / peaks[0] == pytest.approx(np.array(FORCES) / FORCES[0], rel=1e-9)
    stats = solved["statistics"]["peak_pressure_mpa"]
    assert stats["n"] == len(FORCES)
    assert stats["mean"] == pytest.approx(peaks.mean(), rel=1e-14)
    assert stats["sd"] == pytest.approx(peaks.std(ddof=1), rel=1e-12)
    assert stats["median"] == peaks[2] and stats["min"] == peaks[0] and stats["max"] == peaks[-1]
    # the whole hemisphere is in contact whatever the load: its area has no spread
    area = solved["statistics"]["contact_area_mm2"]
    assert area["sd"] == pytest.approx(0.0, abs=1e-9) and area["mean"] == pytest.approx(2 * math.pi * R**2, rel=1e-2)
    # a figure no member has (no member has a lesion) counts no member
    assert solved["statistics"]["lesion_peak_pressure_mpa"] == cohort.statistics_of([])
    assert solved["summary"] == {"members": 5, "succeeded": 5, "failed": 0}


def test_the_result_is_the_contract_and_is_drawn(solved):
    ContractResult.model_validate(solved)
    ContractSummaryView.model_validate(view(solved, "summary"))
    png = render(solved, "png")
    assert png[:8] == b"\x89PNG\r\n\x1a\n" and len(png) > 20_000
    from dea_engine.errors import NothingToDraw

    for fmt in ("glb", "pdf", "frames"):
        with pytest.raises(NothingToDraw):
            render(solved, fmt)


def test_a_member_whose_computation_fails_is_kept_with_its_message():
    request = loaded_cohort()

    def solve(member: dict) -> dict:
        if member["loads"]["cases"][0]["force_n"][1] == FORCES[1]:
            raise RuntimeError("the factorisation broke")
        return cohort.outcome(run(member))

    result = cohort.run(request, validate, solve)
    failed = result["members"][1]
    assert failed == {
        "id": "h01",
        "status": "failed",
        "message": "the computation failed in the engine (the factorisation broke)",
        "summary": None,
        "indices": None,
    }
    assert result["statistics"]["peak_pressure_mpa"]["n"] == len(FORCES) - 1
    assert result["summary"] == {"members": 5, "succeeded": 4, "failed": 1}
    ContractResult.model_validate(result)


def test_a_study_member_counts_its_best_variant_and_one_without_a_best_fails():
    study = {
        "analysis": "hip_study",
        "base": hemisphere(1000.0),
        "vary": [{"path": "loads.cases.0.force_n.1", "values": [900.0, 1200.0]}],
        "objective": {"minimise": "peak_pressure_mpa"},
    }
    impossible = copy.deepcopy(study)
    impossible["objective"]["subject_to"] = [{"metric": "peak_pressure_mpa", "max": 0.01}]
    request = {
        "analysis": "hip_cohort",
        "members": [{"id": "s1", "request": study}, {"id": "s2", "request": impossible}],
    }
    result = run(request)
    best = run(hemisphere(900.0))
    assert result["members"][0]["summary"]["peak_pressure_mpa"] == best["summary"]["peak_pressure_mpa"]
    assert result["members"][1]["status"] == "failed" and "no best" in result["members"][1]["message"]
    assert result["statistics"]["peak_pressure_mpa"]["n"] == 1


def _refused(request: dict) -> list[tuple[str, str]]:
    with pytest.raises(InputError) as caught:
        cohort.run(request, validate, lambda member: pytest.fail("a member was solved before the cohort was checked"))
    return [(p.field, p.message) for p in caught.value.problems]


def test_bad_cohorts_are_refused_before_anything_is_solved_naming_the_member():
    request = loaded_cohort()
    request["members"][3]["request"]["mesh"]["element_area_mm2"] = -1
    request["members"][1]["request"]["loads"] = {"cases": []}
    problems = _refused(request)
    assert [field for field, _ in problems] == [
        "members[1].request.loads.cases",
        "members[3].request.mesh.element_area_mm2",
    ]
    assert problems[0][1].startswith("member 'h01': ") and problems[1][1].startswith("member 'h03': ")

    assert _refused({"analysis": "hip_cohort", "members": []}) == [
        ("members", "List should have at least 1 item after validation, not 0")
    ]
    many = {"analysis": "hip_cohort", "members": [{"id": f"m{k}", "request": hemisphere(1e3)} for k in range(1001)]}
    (field, message), *_ = _refused(many)
    assert field == "members" and str(constants.MAX_COHORT_MEMBERS) in message

    twice = loaded_cohort()
    twice["members"][4]["id"] = "h01"
    assert _refused(twice) == [("members[4].id", "member id 'h01' is given twice (members[1] and here)")]

    for member, field in (
        ({"analysis": "rbsm"}, "members[0].request.analysis"),
        (loaded_cohort(), "members[0].request.analysis"),
    ):
        nested = {"analysis": "hip_cohort", "members": [{"id": "x", "request": member}]}
        ((where, message),) = _refused(nested)
        assert where == field and message.startswith("member 'x': ") and "hip_contact" in message

    bad_id = loaded_cohort()
    bad_id["members"][0]["id"] = "Jane Doe"  # a name with a space: not a pseudonymous id
    assert [f for f, _ in _refused(bad_id)] == ["members[0].id"]

    unknown = loaded_cohort(statistics=("peak_pressure_mpa", "happiness"))
    assert [f for f, _ in _refused(unknown)] == ["statistics[1]"]
    repeated = loaded_cohort(statistics=("peak_pressure_mpa", "peak_pressure_mpa"))
    assert _refused(repeated) == [("statistics", "peak_pressure_mpa named more than once")]


def test_a_member_that_meshes_wrong_is_refused_at_its_field_before_anything_runs():
    """A problem only the member's check finds (not its schema): the element bound."""
    request = loaded_cohort()
    request["members"][2]["request"]["mesh"]["element_area_mm2"] = 0.001  # ~4 million elements
    with pytest.raises(InputError) as caught:
        validate(request, max_elements=100_000)
    ((problem),) = caught.value.problems
    assert problem.field.startswith("members[2].request") and problem.message.startswith("member 'h02': ")


def test_the_command_line_solves_a_cohort_and_draws_it(tmp_path):
    source = tmp_path / "cohort.json"
    source.write_text(json.dumps(loaded_cohort()))
    out = tmp_path / "result.json"
    done = subprocess.run(
        [
            sys.executable,
            "-m",
            "dea_engine.cli",
            "solve",
            str(source),
            "-o",
            str(out),
            "--summary",
            "--png",
            str(tmp_path),
        ],
        capture_output=True,
        text=True,
        check=False,
    )
    assert done.returncode == 0, done.stderr
    assert "5 members: 5 succeeded, 0 failed" in done.stdout
    assert "peak pressure (MPa): n 5" in done.stdout
    assert (tmp_path / "cohort.png").read_bytes()[:4] == b"\x89PNG"
    assert json.loads(out.read_text())["statistics"] == run(loaded_cohort())["statistics"]


def test_a_member_solved_for_its_outcome_alone_gives_what_its_whole_result_gives():
    """``member_outcome`` leaves out the femoral head's map where no lesion needs it (a
    third of a typical cycle's time here): the outcome must be the whole result's, bit
    for bit, on the typical hip, on a hip with a lesion (whose figures need the map) and
    on a study member."""
    from pathlib import Path

    from dea_engine.api import cohort_outcome, member_outcome

    examples = Path(__file__).resolve().parents[1] / "examples"
    typical = json.loads((examples / "typical_hip_radiograph.json").read_text())
    necrotic = json.loads((examples / "osteonecrosis_tro_plan.json").read_text())["base"]
    study = {
        "analysis": "hip_study",
        "base": hemisphere(1000.0),
        "vary": [{"path": "loads.cases.0.force_n.1", "values": [900.0, 1200.0]}],
        "objective": {"minimise": "peak_pressure_mpa"},
    }
    for request in (typical, necrotic, study):
        whole = cohort_outcome(run(request, arrays=True))
        assert member_outcome(request) == whole
    lesioned = member_outcome(necrotic)["summary"]
    assert lesioned["lesion_peak_pressure_mpa"] > 0 and lesioned["intact_ratio_percent"] is not None
