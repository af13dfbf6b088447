"""Pictures of hip results, and the hip doors of the command line."""

import io
import json
import subprocess
import sys
from pathlib import Path

import matplotlib.image
import numpy as np
import pytest
import trimesh

from dea_engine import InputError, outputs, run
from dea_engine.errors import NothingToDraw
from dea_engine.outputs import pictures

ROOT = Path(__file__).resolve().parents[1]
CAP = {"kind": "spherical_cap", "radius_mm": 25.0, "axis": [-0.28, 0.62, -0.74], "half_angle_deg": 85.0}


@pytest.fixture(scope="module")
def cycle_result():
    return run(
        {
            "analysis": "hip_contact",
            "geometry": CAP,
            "mesh": {"element_area_mm2": 3.0},
            "loads": {"activity": "normal_walking", "body_weight_n": 700.0, "frames": "cycle"},
        }
    )


def _image(png: bytes) -> np.ndarray:
    assert png[:8] == b"\x89PNG\r\n\x1a\n"
    return matplotlib.image.imread(io.BytesIO(png), format="png")


def test_pressure_map_and_cycle_png(cycle_result):
    image = _image(pictures.pressure_map_png(cycle_result))
    assert image.shape[0] > 400 and image.shape[1] > 500
    assert np.std(image[..., :3]) > 0.1  # not blank: the map and its colour scale are drawn
    cycle = _image(pictures.cycle_png(cycle_result))
    assert np.std(cycle[..., :3]) > 0.05  # the curves and their axes, not a blank canvas
    label = cycle_result["cases"][3]["label"]
    other = _image(pictures.pressure_map_png(cycle_result, label))
    # Another case is another map (the pressures differ; it only decoded, before).
    assert other.shape == image.shape and not np.array_equal(other, image)
    with pytest.raises(InputError):
        pictures.pressure_map_png(cycle_result, "no such case")


def test_glb_carries_pressure_as_vertex_colours(cycle_result):
    scene = trimesh.load(io.BytesIO(pictures.pressure_glb(cycle_result)), file_type="glb")
    mesh = next(iter(scene.geometry.values()))
    assert len(mesh.faces) == len(cycle_result["mesh"]["faces"])
    colours = mesh.visual.vertex_colors
    assert colours.shape == (len(mesh.vertices), 4) and len(np.unique(colours[:, :3], axis=0)) > 20


def test_cycle_plot_needs_a_cycle():
    result = run(
        {
            "analysis": "hip_contact",
            "geometry": CAP,
            "mesh": {"element_area_mm2": 3.0},
            "loads": {"cases": [{"label": "a", "force_n": [0, 1000, 0]}]},
        }
    )
    with pytest.raises(InputError):
        pictures.cycle_png(result)


def dea(*args, cwd=ROOT):
    return subprocess.run(
        [sys.executable, "-m", "dea_engine.cli", *args], capture_output=True, text=True, cwd=cwd, timeout=300
    )


def test_cli_solve_with_pictures(tmp_path):
    done = dea(
        "solve",
        "examples/typical_hip_radiograph.json",
        "-o",
        str(tmp_path / "r.json"),
        "--summary",
        "--png",
        str(tmp_path / "png"),
        "--glb",
        str(tmp_path / "hip.glb"),
    )
    assert done.returncode == 0, done.stderr
    assert "(lateral roof)" in done.stdout and "lateral_roof" not in done.stdout and "ASSUMED" in done.stdout
    assert (tmp_path / "png" / "cycle.png").stat().st_size > 10_000
    assert len(list((tmp_path / "png").glob("pressure_*.png"))) == 1  # the peak frame of a cycle
    assert (tmp_path / "hip.glb").stat().st_size > 10_000
    assert json.loads((tmp_path / "r.json").read_text())["summary"]["peak_region"] == "lateral_roof"


def test_cli_keeps_the_result_when_it_cannot_draw_it(tmp_path):
    """A load the socket cannot carry: nothing converged, so there is nothing to draw.
    The result is written and the command says why no picture was (it once exited 2,
    "bad input", and wrote nothing). A --case that no case has is bad input, and the
    result is still written."""
    request = tmp_path / "sideways.json"
    request.write_text(
        json.dumps(
            {
                "analysis": "hip_contact",
                "geometry": {"kind": "spherical_cap", "radius_mm": 25.0, "half_angle_deg": 60.0},
                "mesh": {"element_area_mm2": 4.0},
                "loads": {"cases": [{"label": "sideways", "force_n": [2000.0, 0.0, 0.0]}]},
            }
        )
    )
    out = tmp_path / "res.json"
    maps, glb = tmp_path / "maps", tmp_path / "hip.glb"

    def solve(*args):
        command = [sys.executable, "-m", "dea_engine.cli", "solve", str(request), "-o", str(out), *args]
        return subprocess.run(command, capture_output=True, text=True, cwd=ROOT, timeout=120)

    done = solve("--png", str(maps), "--glb", str(glb))
    assert done.returncode == 0, done.stderr
    assert json.loads(out.read_text())["cases"][0]["status"] == "unstable"
    assert f"no pictures in {maps} and {glb}: no case of this result converged" in done.stdout
    assert not glb.exists() and not any(maps.glob("*.png"))
    out.unlink()
    request.write_text(
        json.dumps(json.loads(request.read_text()) | {"loads": {"cases": [{"label": "up", "force_n": [0, 2000.0, 0]}]}})
    )
    done = solve("--png", str(maps), "--case", "nope")
    assert done.returncode == 2 and "no converged case labelled 'nope'" in done.stderr, done.stderr
    assert json.loads(out.read_text())["cases"][0]["status"] == "converged"


def test_cli_reads_a_mesh_file(tmp_path):
    """An STL socket (a hemisphere of radius 25.1 around a 25 mm head) through geometry.file."""
    sphere = trimesh.creation.icosphere(subdivisions=4, radius=25.1)
    keep = sphere.triangles_center[:, 1] > 0
    socket = trimesh.Trimesh(sphere.vertices, sphere.faces[keep])
    socket.export(tmp_path / "socket.stl")
    request = {
        "analysis": "hip_contact",
        "geometry": {"kind": "mesh", "file": "socket.stl", "head_center_mm": [0, 0, 0], "head_radius_mm": 25.0},
        "loads": {"cases": [{"label": "up", "force_n": [0, 1500, 0]}]},
    }
    (tmp_path / "req.json").write_text(json.dumps(request))
    done = dea("solve", "req.json", cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    case = json.loads(done.stdout)["cases"][0]
    assert case["status"] == "converged" and case["force_balance_error_n"] < 1e-6 * 1500
    assert 0 < case["contact_area_percent"] < 100  # the 0.1 mm clearance: partial contact
    (tmp_path / "bad.json").write_text(json.dumps(request | {"geometry": request["geometry"] | {"file": "x.txt"}}))
    bad = dea("solve", "bad.json", cwd=tmp_path)
    assert bad.returncode == 2 and "geometry.file" in bad.stderr


def test_cli_activities_say_measured_and_assumed():
    done = dea("activities")
    assert done.returncode == 0
    assert "MEASURED" in done.stdout and "ASSUMED" in done.stdout and "sitting_down" in done.stdout
    listed = json.loads(dea("activities", "--json").stdout)
    assert len(listed) == 8


def _study(refine: bool = False) -> dict:
    plan = json.loads((ROOT / "examples" / "pao_plan.json").read_text())
    plan["base"]["loads"]["frames"] = "peak"
    plan["objective"]["refine"] = refine
    return plan


def test_study_grid_marks_the_best_and_the_infeasible():
    """The heat map: a gold star at the best cell, white crosses on the infeasible ones;
    over one axis, a line. Without a best, the 'best' maps are refused by name."""
    study = run(_study())
    image = _image(pictures.study_png(study))
    gold = (image[..., 0] > 0.9) & (image[..., 1] > 0.75) & (image[..., 2] < 0.2)
    assert gold.sum() > 50  # the star (and its legend entry)
    one_axis = json.loads(json.dumps(study))
    one_axis["axes"] = one_axis["axes"][:1]
    one_axis["variants"] = [v | {"values": v["values"][:1]} for v in one_axis["variants"] if v["values"][1] == 10]
    one_axis["best"] = {"variant": 5, "values": [25.0]}
    _image(pictures.study_png(one_axis))
    assert outputs.study_member(study, "baseline") is study["baseline"]
    with pytest.raises(NothingToDraw, match="not refined"):  # the study's state, not the caller's mistake
        outputs.study_member(study, "refined")
    with pytest.raises(InputError) as error:
        outputs.study_member(study, "worst")
    assert error.value.problems[0].field == "variant"


def test_before_and_after_on_one_colour_scale_and_the_refined_point_marked():
    """Issue 26: ``scale_max_mpa`` puts two maps on one scale (their colour bars are then
    the same pixels; on their own peaks they differ); the study grid marks the refined
    point when the search improved, in the viewer's colours; the scale is refused where
    there is no pressure map to scale."""
    study = run(_study(refine=True))
    assert study["refined"]["improved"]
    top = max(study[m]["summary"]["peak_pressure_mpa"] for m in ("baseline", "best_result", "refined_result"))

    def bar(png: bytes) -> np.ndarray:
        image = _image(png)
        return image[:, int(0.82 * image.shape[1]) :, :3]  # the colour bar and its ticks

    own = [bar(outputs.render(study, "png", variant=v)) for v in ("baseline", "refined")]
    shared = [bar(outputs.render(study, "png", variant=v, scale_max_mpa=top)) for v in ("baseline", "refined")]
    assert not np.array_equal(*own) and np.array_equal(*shared)
    # Below a map's peak the scale saturates, and its bar says so (an arrow: another bar).
    assert not np.array_equal(shared[0], bar(outputs.render(study, "png", variant="baseline", scale_max_mpa=1.0)))
    unrefined = json.loads(json.dumps(study))
    unrefined["refined"]["improved"] = False
    assert not np.array_equal(_image(pictures.study_png(study)), _image(pictures.study_png(unrefined)))
    assert np.allclose(pictures.grid_colours()(0.0), matplotlib.colormaps["turbo"](0.05))
    for options in ({}, {"variant": "best", "compare": "fe"}):
        with pytest.raises(InputError) as refused:
            outputs.render(study, "png", scale_max_mpa=2.0, **options)
        assert refused.value.problems[0].field == "scale_max_mpa"
    for bad in (0.0, -1.0, float("nan"), float("inf")):
        with pytest.raises(InputError, match="positive number"):
            outputs.render(study, "png", variant="best", scale_max_mpa=bad)


def test_cli_solves_a_study_prints_its_table_and_draws_its_members(tmp_path):
    (tmp_path / "plan.json").write_text(json.dumps(_study(refine=True)))
    done = dea("solve", str(tmp_path / "plan.json"), "-o", str(tmp_path / "r.json"), "--summary",
               "--png", str(tmp_path / "png"), "--glb", str(tmp_path / "best.glb"))  # fmt: skip
    assert done.returncode == 0, done.stderr
    result = json.loads((tmp_path / "r.json").read_text())
    lines = done.stdout.splitlines()
    assert sum("<- best" in line for line in lines) == 1
    best_line = next(line for line in lines if "<- best" in line)
    assert best_line.split()[:2] == [f"{v:g}" for v in result["best"]["values"]]
    assert "28 variants, 28 converged" in done.stdout and "refined (" in done.stdout
    assert (tmp_path / "png" / "study.png").stat().st_size > 10_000
    for member in ("baseline", "best", "refined"):
        assert len(list((tmp_path / "png" / member).glob("pressure_*.png"))) == 1, member
    assert (tmp_path / "best.glb").read_bytes()[:4] == b"glTF"


def test_maps_explain_themselves(cycle_result):
    """No contact is grey, not the colour of low pressure; the title says side, activity
    and patient reference; file names carry no stray characters."""
    from dea_engine.outputs.files import _safe

    peak = next(c for c in cycle_result["cases"] if c["label"] == cycle_result["summary"]["peak_case"])
    assert 0 < peak["contact_area_percent"] < 100  # partly in contact: both kinds of element drawn
    image = _image(pictures.pressure_map_png(cycle_result))[..., :3]
    grey = np.all(np.abs(image - 200 / 255) < 2 / 255, axis=-1)
    assert grey.sum() > 1000
    low = np.array(matplotlib.colormaps[pictures.COLORMAP](0.0)[:3])
    assert np.all(np.abs(low - 200 / 255) > 0.1)  # the scale's bottom is far from that grey
    title = pictures.map_title(cycle_result, peak, "PAO-0042")
    assert title.startswith(f"right hip · normal walking {peak['cycle_percent']:g}% · patient PAO-0042\ncontact ")
    assert _safe("normal_walking 19%") == "normal_walking_19pct"
    assert _safe("a / b  (c)") == "a_b_c" and _safe("%%") == "pctpct" and _safe("///") == "case"
