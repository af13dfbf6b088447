"""``analysis: "hip_study"``: the grid, its checking, the best under bounds, the
refinement, and the complete results, each checked against hip_contact runs of the
same variants (a study is only ever its variants, solved as the engine solves them)."""

from __future__ import annotations

import copy
import json
from pathlib import Path

import numpy as np
import pytest

from dea_engine import run, validate
from dea_engine.errors import InputError
from dea_engine.hip.study import set_path
from dea_engine.schemas import REFINE_EVALUATIONS

ROOT = Path(__file__).resolve().parents[1]
PLAN = json.loads((ROOT / "examples" / "pao_plan.json").read_text())
DYSPLASTIC = json.loads((ROOT / "examples" / "dysplastic_hip_radiograph.json").read_text())


def peak_plan(**objective) -> dict:
    """The PAO plan on the peak frame of walking (fast: one frame a variant), 3 x 2."""
    plan = copy.deepcopy(PLAN)
    plan["base"]["loads"]["frames"] = "peak"
    plan["vary"] = [
        {"path": "geometry.correction.lateral_deg", "values": [0, 15, 30]},
        {"path": "geometry.correction.anterior_deg", "values": [0, 10]},
    ]
    plan["objective"] = objective or {
        "minimise": "peak_pressure_mpa",
        "subject_to": [{"metric": "lateral_ce_deg", "min": 25, "max": 40}],
    }
    return plan


def variant(plan: dict, values) -> dict:
    request = copy.deepcopy(plan["base"])
    for axis, value in zip(plan["vary"], values, strict=True):
        set_path(request, axis["path"], value, "vary")
    return request


def _strip_version(result: dict) -> str:
    return json.dumps(result, sort_keys=True)


def test_the_grid_is_the_product_first_axis_slowest_and_each_variant_is_its_hip_contact():
    plan = peak_plan()
    result = run(plan)
    assert [v["values"] for v in result["variants"]] == [
        [0, 0], [0, 10], [15, 0], [15, 10], [30, 0], [30, 10]
    ]  # fmt: skip
    assert result["axes"] == plan["vary"]
    for entry in result["variants"]:
        alone = run(variant(plan, entry["values"]))
        assert entry["summary"] == alone["summary"]
        assert entry["indices"] == alone["geometry"]["indices"]


def test_the_best_is_the_lowest_feasible_and_its_result_is_complete():
    plan = peak_plan()
    result = run(plan)
    feasible = []
    for k, entry in enumerate(result["variants"]):
        ce = entry["indices"]["lateral_ce_deg"]
        assert entry["feasible"] == (25 <= ce <= 40 and entry["status"] == "converged"), entry
        assert entry["feasible"] == (entry["violations"] == [])
        if entry["feasible"]:
            feasible.append((entry["summary"]["peak_pressure_mpa"], k))
    assert len(feasible) >= 2  # the bound excludes some: the test is about choosing
    value, k = min(feasible)
    assert result["best"] == {"variant": k, "values": result["variants"][k]["values"]}
    assert result["summary"]["best_value"] == value
    assert result["summary"]["feasible"] == len(feasible)
    best = run(variant(plan, result["best"]["values"]))
    assert _strip_version(result["best_result"]) == _strip_version(best)
    baseline = run(plan["base"])
    baseline["geometry"]["correction"] = result["baseline"]["geometry"]["correction"]  # the grid's [0, 0] twin
    assert result["baseline"]["summary"] == baseline["summary"]
    assert result["summary"]["baseline_value"] == baseline["summary"]["peak_pressure_mpa"]
    # Conservation on the complete results: the springs carry the load.
    for complete in (result["baseline"], result["best_result"]):
        for case in complete["cases"]:
            assert case["force_balance_error_n"] < 1e-6 * np.linalg.norm(case["force_n"])


def test_maximise_and_no_objective():
    result = run(peak_plan(maximise="contact_area_mm2"))
    areas = [v["summary"]["contact_area_mm2"] for v in result["variants"]]
    assert result["best"]["variant"] == int(np.argmax(areas))
    plain = peak_plan()
    del plain["objective"]
    result = run(plain)
    assert result["best"] is None and result["best_result"] is None and result["refined"] is None
    assert all(v["feasible"] for v in result["variants"])


def test_no_feasible_variant_gives_no_best():
    plan = peak_plan(minimise="peak_pressure_mpa", subject_to=[{"metric": "lateral_ce_deg", "min": 80}])
    result = run(plan)
    assert result["best"] is None and result["best_result"] is None
    assert all("lateral_ce_deg" in v["violations"][0] for v in result["variants"])


def test_a_baseline_off_the_grid_is_solved_on_its_own():
    plan = peak_plan()
    plan["base"]["geometry"]["correction"] = {"lateral_deg": 5}
    result = run(plan)
    assert result["baseline"]["geometry"]["correction"]["lateral_deg"] == 5
    assert result["baseline"]["summary"] == run(plan["base"])["summary"]


def test_progress_counts_variants_and_its_total_is_known_before():
    plan = peak_plan()
    seen = []
    run(plan, progress=lambda done, total: seen.append((done, total)))
    total = validate(plan)["cases"]
    assert total == 6  # the baseline is the grid's [0, 0]
    assert [d for d, _ in seen] == sorted(d for d, _ in seen) and seen[-1] == (total, total)
    assert {t for _, t in seen} == {total}


def test_refinement_searches_within_the_grid_bounds_and_reports_honestly():
    plan = copy.deepcopy(PLAN)
    plan["base"]["loads"]["frames"] = "peak"
    plan["objective"]["refine"] = True
    result = run(plan)
    best = result["variants"][result["best"]["variant"]]
    refined = result["refined"]
    assert 1 <= refined["evaluations"] <= REFINE_EVALUATIONS
    for value, axis in zip(refined["values"], plan["vary"], strict=True):
        assert min(axis["values"]) <= value <= max(axis["values"])
    if refined["improved"]:
        assert refined["feasible"] and refined["value"] < best["summary"]["peak_pressure_mpa"]
        alone = run(variant(plan, refined["values"]))
        assert _strip_version(result["refined_result"]) == _strip_version(alone)
        assert refined["summary"] == alone["summary"]
    else:
        assert result["refined_result"] is None
    # On this plan it does improve (measured: 25/0 on the grid, 1.742 MPa -> 27.9/0, 1.661 MPa).
    assert refined["improved"]


def test_the_refinement_s_budget_is_a_request_field():
    """Issue 26: ``objective.refine_evaluations`` (default 24) caps the search's solves;
    the progress total counts them and the result says where it stopped."""
    plan = copy.deepcopy(PLAN)
    plan["base"]["loads"]["frames"] = "peak"
    plan["objective"] |= {"refine": True, "refine_evaluations": 3}
    seen = []
    result = run(plan, progress=lambda done, total: seen.append((done, total)))
    grid = len(result["variants"])
    assert {t for _, t in seen} == {grid + 3} == {validate(plan)["cases"]}
    assert result["refined"]["evaluations"] == 3
    assert result["refined"]["search_message"] == "stopped at the cap of 3 solves (objective.refine_evaluations)"
    assert result["objective"]["refine_evaluations"] == 3
    default = copy.deepcopy(PLAN)
    default["objective"]["refine"] = True
    assert validate(default)["cases"] == len(result["variants"]) + REFINE_EVALUATIONS == grid + 24
    for bad in (0, 201, 2.5):
        plan["objective"]["refine_evaluations"] = bad
        with pytest.raises(InputError) as refused:
            validate(plan)
        assert refused.value.problems[0].field == "objective.refine_evaluations", bad


# ---------------------------------------------------------------- bad studies


def _refused(plan: dict) -> list:
    with pytest.raises(InputError) as error:
        validate(plan)
    with pytest.raises(InputError) as again:
        run(plan)
    assert [(p.field, p.message) for p in error.value.problems] == [(p.field, p.message) for p in again.value.problems]
    return error.value.problems


def test_a_bad_variant_is_refused_naming_its_axis_path_and_value_before_anything_is_solved():
    plan = peak_plan()
    plan["vary"][0]["values"] = [0, 15, 95]
    (problem,) = _refused(plan)
    assert problem.field == "vary[0].values[2]"
    assert "geometry.correction.lateral_deg = 95" in problem.message


def test_paths_that_name_no_number_are_refused():
    plan = peak_plan()
    plan["vary"][1]["path"] = "geometry.femoral_head.contour_mm.99.0"
    (problem,) = _refused(plan)
    assert problem.field == "vary[1].path" and "not a position" in problem.message
    plan["vary"][1]["path"] = "geometry.femoral_head"
    (problem,) = _refused(plan)
    assert problem.field == "vary[1].path" and "not a number" in problem.message


def test_a_variant_that_cannot_be_meshed_is_named():
    """The lateral edge moved down to the head centre's level: that variant's rim bounds
    no socket. Every variant is meshed before any is solved, and the bad one is named."""
    plan = peak_plan()
    centre = DYSPLASTIC["geometry"]["lateral_edge_mm"]
    plan["vary"] = [{"path": "geometry.lateral_edge_mm.1", "values": [centre[1], 86.0]}]
    plan["base"]["geometry"]["lateral_edge_mm"] = [112.0, centre[1]]
    problems = _refused(plan)
    assert problems[0].field.startswith("base.geometry")
    assert "variant 1" in problems[0].message and "lateral_edge_mm.1 = 86" in problems[0].message


def test_metrics_the_base_cannot_have_are_refused():
    (problem,) = _refused(peak_plan(minimise="peak_exposure_mpa_s"))
    assert problem.field == "objective.minimise" and "cycle" in problem.message
    plan = peak_plan(minimise="peak_pressure_mpa", subject_to=[{"metric": "overload_area_mm2", "max": 10}])
    (problem,) = _refused(plan)
    assert problem.field == "objective.subject_to[0].metric" and "threshold" in problem.message
    (problem,) = _refused(peak_plan(minimise="lateral_ce_deg"))
    assert problem.field == "objective.minimise"
    (problem,) = _refused(peak_plan(minimise="peak_pressure_mpa", maximise="contact_area_mm2"))
    assert problem.field == "objective"


def test_too_many_variants_are_refused_before_they_are_built():
    plan = peak_plan()
    plan["vary"] = [{"path": f"geometry.correction.{name}", "values": list(range(-8, 8))}
                    for name in ("lateral_deg", "anterior_deg", "anteversion_deg")]  # fmt: skip
    (problem,) = _refused(plan)
    assert problem.field == "vary" and "4096 variants" in problem.message


def test_a_service_bound_limits_the_meshing_a_study_asks_for():
    """With max_elements (a service's DEA_MAX_ELEMENTS), the distinct geometries together
    may not exceed it; corrections share one meshing."""
    plan = peak_plan()
    assert validate(plan, max_elements=10_000)["variants"] == 6  # one geometry, about 7,900 estimated
    plan["vary"].append({"path": "geometry.lateral_edge_mm.0", "values": [124.0, 124.5]})
    with pytest.raises(InputError) as error:
        validate(plan, max_elements=10_000)
    assert error.value.problems[0].field == "vary" and "3 distinct geometries" in error.value.problems[0].message


def test_copies_of_a_large_base_are_bounded_and_a_plan_makes_none():
    """A CT mesh of 20,480 faces (about 1.6 MB of JSON): 400 variants of its head radius
    would be 400 copies, refused; 400 corrections of it share the one parsed base."""
    import trimesh

    sphere = trimesh.creation.icosphere(subdivisions=5, radius=25.0)
    base = {
        "analysis": "hip_contact",
        "geometry": {"kind": "mesh", "vertices_mm": sphere.vertices.tolist(), "faces": sphere.faces.tolist(),
                     "head_center_mm": [0, 0, 0], "head_radius_mm": 24.0},
        "loads": {"cases": [{"label": "a", "force_n": [0, 1000, 0]}]},
    }  # fmt: skip
    copies = {"analysis": "hip_study", "base": base,
              "vary": [{"path": "geometry.head_radius_mm", "values": [20 + k / 100 for k in range(400)]}]}  # fmt: skip
    with pytest.raises(InputError) as error:
        validate(copies)
    assert error.value.problems[0].field == "vary" and "copy" in error.value.problems[0].message
    plan = copies | {"vary": [{"path": "geometry.correction.lateral_deg", "values": [k / 10 for k in range(400)]}]}
    from dea_engine.hip.study import checked_variants

    checked = checked_variants(plan)
    variants = checked.variants
    assert len(variants) == 400 and checked.elements == 20_480
    assert all(req.geometry.vertices_mm is variants[0][1].geometry.vertices_mm for _, req in variants)


# ---------------------------------------------------------------- a case whose optimum is known


def _tilted_load_study(bounds: list) -> dict:
    """A congruent 80° cap about superior under a load tilted 10° lateral: by symmetry,
    the peak is least when the socket's axis is turned onto the load, lateral_deg = 10
    (measured on the way: 1.5541, 1.5425, 1.5364, 1.5357, 1.5363, 1.5424 MPa at 0, 4, 8,
    10, 12, 16°). Its lateral CE is 80° + lateral_deg."""
    tilt = np.radians(10.0)
    base = {
        "analysis": "hip_contact",
        "geometry": {"kind": "spherical_cap", "radius_mm": 25.0, "axis": [0, 1, 0], "half_angle_deg": 80},
        "loads": {"cases": [{"label": "tilted", "force_n": [0.0, 2000 * np.cos(tilt), 2000 * np.sin(tilt)]}]},
    }
    return {
        "analysis": "hip_study",
        "base": base,
        "vary": [{"path": "geometry.correction.lateral_deg", "values": [0, 4, 8, 12, 16]}],
        "objective": {"minimise": "peak_pressure_mpa", "subject_to": bounds, "refine": True},
    }


def test_the_grid_and_the_refinement_find_the_known_optimum():
    result = run(_tilted_load_study([]))
    peaks = [v["summary"]["peak_pressure_mpa"] for v in result["variants"]]
    assert result["best"]["values"] in ([8.0], [12.0]) and peaks[result["best"]["variant"]] == min(peaks)
    refined = result["refined"]
    assert refined["improved"] and refined["value"] < min(peaks)
    assert abs(refined["values"][0] - 10.0) < 1.0  # the grid's best was 2° off; the search ends within 1°


def test_a_bound_moves_the_optimum_onto_it():
    """With lateral CE <= 85° the feasible corrections are those up to 5°: the grid's best
    is 4°, and the refinement goes to the bound."""
    result = run(_tilted_load_study([{"metric": "lateral_ce_deg", "max": 85}]))
    assert [v["feasible"] for v in result["variants"]] == [True, True, False, False, False]
    assert result["best"]["values"] == [4.0]
    assert result["refined"]["values"][0] == pytest.approx(5.0, abs=0.05)
    assert result["refined"]["indices"]["lateral_ce_deg"] <= 85.0 + 1e-9


def test_a_variant_without_an_equilibrium_is_a_row_and_the_best_skips_it():
    """Pulling the head out of the socket (a negative superior force) has no equilibrium."""
    plan = _tilted_load_study([])
    plan["vary"] = [{"path": "loads.cases.0.force_n.1", "values": [1500.0, -1500.0, 2500.0]}]
    plan["objective"]["refine"] = False
    result = run(plan)
    statuses = [v["status"] for v in result["variants"]]
    assert statuses == ["converged", "not_converged", "converged"]
    failed = result["variants"][1]
    assert not failed["feasible"] and "unstable" in failed["message"] and failed["violations"][0] == failed["message"]
    assert failed["summary"]["peak_pressure_mpa"] is None
    assert result["best"]["variant"] == 0  # the smaller load of the two that stand


def test_more_frames_than_a_study_may_have_are_refused():
    """400 whole cycles are 40,400 frames, within the 50,000; explicit cases can make more."""
    plan = _tilted_load_study([])
    plan["base"]["loads"]["cases"] = [{"label": f"c{k}", "force_n": [0, 1000 + k, 0]} for k in range(200)]
    plan["vary"] = [{"path": "geometry.correction.lateral_deg", "values": [k / 10 for k in range(300)]}]
    with pytest.raises(InputError) as error:
        validate(plan)
    assert error.value.problems[0].field == "vary" and "60000 frames to solve" in error.value.problems[0].message


def test_a_path_into_no_field_is_refused_at_the_path():
    plan = peak_plan()
    plan["vary"][0]["path"] = "geometry.correction_deg"
    (problem,) = _refused(plan)
    assert problem.field == "vary[0].path" and "unknown field" in problem.message


def test_an_axis_that_repeats_a_path_or_a_value_is_refused():
    """Two axes on one path made variants whose rows gave both values while the request
    had only the second; a value given twice made the same row twice. Both are refused
    at the field, before anything is built."""
    plan = peak_plan()
    plan["vary"] = [
        {"path": "geometry.correction.lateral_deg", "values": [0, 10]},
        {"path": "geometry.correction.lateral_deg", "values": [5]},
    ]
    (problem,) = _refused(plan)
    assert problem.field == "vary[1].path" and "already varied by vary[0]" in problem.message
    plan["vary"] = [{"path": "geometry.correction.lateral_deg", "values": [0, 5, 5.0, 10, 0]}]
    (problem,) = _refused(plan)
    assert problem.field == "vary[0].values" and problem.message.startswith("0, 5 given more than once")


@pytest.mark.parametrize("refine", [False, True])
def test_a_study_resumed_from_its_checkpoint_gives_the_result_of_a_run_from_the_start(refine):
    """Issue 22, finding 4: a study's retry resumes from the variants already solved.
    ``checkpoint`` sees the rows after each variant; a run resumed from the first k of
    them (after JSON, as the service stores them) solves only the rest, plus the
    baseline's and the best's complete results when their rows were resumed, and its
    result is the fresh run's, to the last bit. *Old*: no checkpoint, no resume."""
    plan = peak_plan()
    plan["objective"]["refine"] = refine
    saved: list[list[dict]] = []
    fresh = run(copy.deepcopy(plan), checkpoint=lambda rows: saved.append(json.loads(json.dumps(rows))))
    assert [len(rows) for rows in saved] == list(range(1, 7))
    for k in (0, 3, 6):
        solves: list[int] = []
        resumed = run(
            copy.deepcopy(plan), progress=lambda d, t, s=solves: s.append(d), resume=saved[k - 1] if k else None
        )
        assert _strip_version(resumed) == _strip_version(fresh), k
        solved, grid = len(solves) - 1, 6 - k  # progress is called after each solve, and once at the end
        assert grid <= solved <= grid + 2 + REFINE_EVALUATIONS * refine, (k, solves)
    # Rows of another grid are not taken: the run starts afresh.
    other = copy.deepcopy(saved[2])
    other[0]["values"] = [99.0, 99.0]
    solves = []
    assert _strip_version(run(copy.deepcopy(plan), progress=lambda d, t: solves.append(d), resume=other)) == (
        _strip_version(fresh)
    )
    assert len(solves) - 1 >= 6


def test_a_bound_on_an_index_no_axis_can_change_is_refused():
    """Issue 26: a correction turns the socket about the head's centre, so the head's
    coverage cannot change under it; a bound on it made every variant infeasible, silently.
    Decided: refused at the door, the bound named (a bound on what the axes can change
    passes)."""
    plan = copy.deepcopy(PLAN)
    plan["objective"]["subject_to"] = [
        {"metric": "lateral_ce_deg", "min": 25},
        {"metric": "head_coverage_percent", "min": 80},
        {"metric": "head_sphericity_mm", "max": 0.5},
    ]
    problems = _refused(plan)
    assert [p.field for p in problems] == ["objective.subject_to[1].metric", "objective.subject_to[2].metric"]
    assert "no axis of this study can change head_coverage_percent" in problems[0].message
    # Over the body weight alone, no coverage index or range of motion can change either.
    plan = copy.deepcopy(PLAN)
    plan["vary"] = [{"path": "loads.body_weight_n", "values": [600, 900]}]
    plan["objective"]["subject_to"] = [
        {"metric": "lateral_ce_deg", "min": 25},
        {"metric": "flexion_deg", "min": 90},
        {"metric": "peak_pressure_mpa", "max": 10},
    ]
    assert [p.field for p in _refused(plan)] == ["objective.subject_to[0].metric", "objective.subject_to[1].metric"]
    # The femur's shape changes the range of motion: that bound passes.
    plan["vary"] = [{"path": "femur.alpha_angle_deg", "values": [42, 60]}]
    plan["objective"]["subject_to"] = [{"metric": "flexion_deg", "min": 90}]
    assert validate(plan)["cases"] == 3  # the two variants and the base (which gives no alpha angle)


def test_each_variant_keeps_its_warnings():
    """Issue 26: the per-variant warnings were dropped from ``variants[]``."""
    plan = peak_plan()
    result = run(plan)
    baseline = next(v for v in result["variants"] if v["values"] == [0, 0])
    assert baseline["warnings"] == result["baseline"]["geometry"]["warnings"]
    assert any("femur is assumed" in w for w in baseline["warnings"])


def test_a_variant_as_a_request_of_its_own_solves_to_its_row():
    """Issue 26: ``api.study_variant`` (``POST /v1/jobs/{id}/variants/{k}``) gives variant
    k's hip_contact request; solved alone, it has that row's figures."""
    from dea_engine.api import study_variant

    plan = peak_plan()
    result = run(plan)
    for k in (0, 3, len(result["variants"]) - 1):
        alone = run(study_variant(plan, k))
        assert alone["summary"] == result["variants"][k]["summary"], k
        assert alone["geometry"]["indices"] == result["variants"][k]["indices"], k
    with pytest.raises(InputError) as outside:
        study_variant(plan, len(result["variants"]))
    assert outside.value.problems[0].field == "variant"
    with pytest.raises(InputError) as not_a_study:
        study_variant(plan["base"], 0)
    assert not_a_study.value.problems[0].field == "analysis"
