"""The report for the patient's file (issue 26): its pages rendered to PNG with poppler's
``pdftoppm`` and its text read with ``pdftotext``, as a person would look at it: the
heading, the maps before, best and refined on one scale, the table, the plan, the range
of motion, the assumptions and the error against FE."""

from __future__ import annotations

import copy
import json
import shutil
import subprocess
from pathlib import Path

import matplotlib.image
import numpy as np
import pytest

from dea_engine import InputError, outputs, run
from dea_engine.errors import NothingToDraw

ROOT = Path(__file__).resolve().parents[1]
POPPLER = shutil.which("pdftoppm") and shutil.which("pdftotext")


def _pages(pdf: bytes, folder: Path) -> list[np.ndarray]:
    assert POPPLER, "poppler-utils is not installed (apt install poppler-utils; .ci/run installs it)"
    assert pdf[:5] == b"%PDF-"
    (folder / "report.pdf").write_bytes(pdf)
    subprocess.run(["pdftoppm", "-r", "50", "-png", "report.pdf", "page"], cwd=folder, check=True, timeout=60)
    return [matplotlib.image.imread(p)[..., :3] for p in sorted(folder.glob("page-*.png"))]


def _text(pdf: bytes, folder: Path) -> str:
    (folder / "text.pdf").write_bytes(pdf)
    done = subprocess.run(["pdftotext", "-layout", "text.pdf", "-"], cwd=folder, capture_output=True, timeout=60)
    return " ".join(done.stdout.decode().split())  # one space between words, whatever the layout


def _coloured(page: np.ndarray) -> float:
    """The share of the page in strong colour (the maps' and the grid's), not ink or paper."""
    return float((page.max(axis=-1) - page.min(axis=-1) > 0.35).mean())


@pytest.fixture(scope="module")
def refined_plan() -> tuple[dict, dict]:
    plan = json.loads((ROOT / "examples" / "pao_plan.json").read_text())
    plan["base"]["loads"]["frames"] = "peak"
    plan["objective"]["refine"] = True
    return plan, run(plan)


def test_a_plan_s_report_shows_before_best_and_refined_on_one_scale(refined_plan, tmp_path):
    plan, study = refined_plan
    assert study["refined"]["improved"]
    pdf = outputs.render(study, "pdf", reference="PAO-0042", request=plan)
    pages = _pages(pdf, tmp_path)
    assert len(pages) == 4  # the maps, the grid, the table, the model
    assert all(page.std() > 0.05 for page in pages), "a blank page"
    height, width = pages[0].shape[:2]
    for left, bottom in ((0.07, 0.5), (0.51, 0.5), (0.07, 0.09)):  # the three maps' places on the page
        box = pages[0][
            int((1 - bottom - 0.36) * height) : int((1 - bottom) * height),
            int(left * width) : int((left + 0.38) * width),
        ]
        assert _coloured(box) > 0.15, (left, bottom, _coloured(box))
    assert _coloured(pages[1]) > 0.1  # the grid
    text = _text(pdf, tmp_path)
    members = [study["baseline"], study["best_result"], study["refined_result"]]
    top = max(m["summary"]["peak_pressure_mpa"] for m in members)
    for expected in (
        "Patient reference: PAO-0042",
        "right hip",
        "normal walking, body weight 750 N",
        f"DEA engine {study['engine_version']}",
        "before (baseline)",
        "best on the grid",
        "refined",
        f"one scale for every map, 0 to {top:.2f}",
        "peak pressure (MPa)",
        "lateral CE angle (°)",
        "internal rotation at 90° flexion (°)",
        "minimise peak pressure (MPa), subject to 25 ≤ lateral CE angle ≤ 40 °",
        f"The refinement reached {study['refined']['value']:.3f}",
        "No finite-element cross-check ran for this job",
        "Bergmann G",
        "The femur's posture over the activity is assumed",
        "Range of motion before the femoral neck meets the rim",
    ):
        assert expected in text, expected
    # The table's columns are the members' own figures.
    row = " ".join(f"{m['summary']['peak_pressure_mpa']:.2f}" for m in members)
    assert f"peak pressure (MPa) {row}" in text, text[:3000]
    ce = " ".join(f"{m['geometry']['indices']['lateral_ce_deg']:.2f}" for m in members)
    assert f"lateral CE angle (°) {ce}" in text


def test_a_cross_checked_hip_s_report_gives_its_error_against_fe(tmp_path):
    request = json.loads((ROOT / "examples" / "typical_hip_radiograph.json").read_text())
    request["loads"]["frames"] = "peak"
    request["mesh"] = {"element_area_mm2": 4.0}
    request["cross_check"] = {"method": "fe"}
    request["cartilage"] = {"model": "linear", "thickness_mm": 2.0}
    result = run(request)
    twin = result["cross_check"]
    pdf = outputs.render(result, "pdf", reference="HIP-7", request=request)
    pages = _pages(pdf, tmp_path)
    assert len(pages) == 3 and _coloured(pages[0]) > 0.1
    text = _text(pdf, tmp_path)
    assert f"DEA − FE peak {twin['peak_difference_percent']:+.1f} %" in text
    assert f"contact area {twin['area_difference_percent']:+.1f} %" in text
    assert "thickness (mm) 2" in text and "Young's modulus (MPa) 11.85 (default)" in text
    assert "Patient reference: HIP-7" in text


def test_a_report_is_refused_where_there_is_nothing_to_report(refined_plan):
    _, study = refined_plan
    with pytest.raises(InputError) as refused:
        outputs.render(study, "pdf", variant="best")
    assert refused.value.problems[0].field == "format"
    unconverged = copy.deepcopy(study["baseline"])
    for case in unconverged["cases"]:
        case["status"] = "not_converged"
    with pytest.raises(NothingToDraw, match="no case of this result converged"):
        outputs.render(unconverged, "pdf")
    stem = run(json.loads((ROOT / "examples" / "stem_interface_2d.json").read_text()))
    with pytest.raises(NothingToDraw):
        outputs.render(stem, "pdf")
