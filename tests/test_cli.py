"""The dea command: the contract on files and pipes; exit 2 and no traceback on bad input."""

import json
import subprocess
import sys
from pathlib import Path

from tests.helpers import footing_2d

ROOT = Path(__file__).resolve().parents[1]


def dea(*args, stdin=None):
    return subprocess.run(
        [sys.executable, "-m", "dea_engine.cli", *args],
        input=stdin,
        capture_output=True,
        text=True,
        cwd=ROOT,
        timeout=120,
    )


def test_solve_file_to_file_and_summary(tmp_path):
    request = tmp_path / "req.json"
    request.write_text(json.dumps(footing_2d(10, eccentricity=30.0)))
    out = tmp_path / "res.json"
    done = dea("solve", str(request), "-o", str(out), "--summary")
    assert done.returncode == 0, done.stderr
    result = json.loads(out.read_text())
    assert result["cases"][0]["status"] == "converged"
    assert "converged after" in done.stdout and "force balance error" in done.stdout


def test_solve_writes_into_a_folder_that_does_not_exist_yet(tmp_path):
    """Found pasting the README: `-o out/stem.json` with no `out/` was a FileNotFoundError
    traceback (`--png DIR` made its folder; `-o` did not)."""
    request = tmp_path / "req.json"
    request.write_text(json.dumps(footing_2d(6)))
    out = tmp_path / "new" / "deeper" / "res.json"
    done = dea("solve", str(request), "-o", str(out))
    assert done.returncode == 0 and "Traceback" not in done.stderr, done.stderr
    assert json.loads(out.read_text())["analysis"] == "rbsm"


def test_solve_stdin_to_stdout():
    done = dea("solve", stdin=json.dumps(footing_2d(6)))
    assert done.returncode == 0, done.stderr
    assert json.loads(done.stdout)["analysis"] == "rbsm"


def test_solve_writes_the_summary_view():
    """``--view summary`` writes what ``GET .../result?view=summary`` serves (issue 26)."""
    from dea_engine import run
    from dea_engine.outputs.views import view

    request = footing_2d(6)
    done = dea("solve", "--view", "summary", stdin=json.dumps(request))
    assert done.returncode == 0, done.stderr
    written = json.loads(done.stdout)
    assert written == json.loads(json.dumps(view(run(request), "summary")))
    assert "normal_stress_mpa" not in done.stdout and written["cases"][0]["springs"]


def test_validate():
    done = dea("validate", stdin=json.dumps(footing_2d(6)))
    assert done.returncode == 0
    described = json.loads(done.stdout)
    estimate = described.pop("estimate")
    assert described == {
        "valid": True,
        "analysis": "rbsm",
        "dimension": 2,
        "bodies": 2,
        "free_dofs": 3,
        "springs": 6,
        "cases": 1,
    }
    # Six springs and one case: the process's base memory, and next to no solving.
    assert estimate["memory_mb"] >= 150 and 0 <= estimate["solver_seconds"] < 0.01 and estimate["fe_memory_mb"] is None


def test_bad_input_exits_2_with_the_field_and_no_traceback(tmp_path):
    request = footing_2d(6)
    request["interfaces"][0]["areas_mm2"][1] = -2.0
    for args, stdin in ((("solve",), json.dumps(request)), (("validate",), json.dumps(request))):
        done = dea(*args, stdin=stdin)
        assert done.returncode == 2
        assert "interfaces[0].areas_mm2[1]" in done.stderr and "Traceback" not in done.stderr
        assert done.stdout == ""


def test_nan_in_json_and_broken_json_and_missing_file(tmp_path):
    text = json.dumps(footing_2d(6)).replace("[0.0, -1000.0]", "[0.0, NaN]")
    assert "NaN" in text
    for args, stdin, words in (
        (("solve",), text, "NaN"),
        (("solve",), "{not json", "not valid JSON"),
        (("solve", str(tmp_path / "missing.json")), None, "cannot read"),
    ):
        done = dea(*args, stdin=stdin)
        assert done.returncode == 2, done.stderr
        assert words in done.stderr and "Traceback" not in done.stderr


def test_solve_with_a_finite_element_cross_check_summarises_both(tmp_path):
    request = json.loads((ROOT / "examples" / "typical_hip_radiograph.json").read_text())
    request["loads"]["frames"] = "peak"
    request["mesh"] = {"element_area_mm2": 6.0}
    request["cross_check"] = {"method": "fe"}
    path = tmp_path / "req.json"
    path.write_text(json.dumps(request))
    done = dea("solve", str(path), "-o", str(tmp_path / "res.json"), "--summary", "--png", str(tmp_path / "maps"))
    assert done.returncode == 0, done.stderr
    fe = json.loads((tmp_path / "res.json").read_text())["cross_check"]
    picture = (tmp_path / "maps" / "cross_check_normal_walking_19pct.png").read_bytes()
    assert picture.startswith(b"\x89PNG")
    assert f"FE twin on 'normal_walking 19%': peak {fe['peak_pressure_mpa']:.3f} MPa" in done.stdout
    assert f"DEA − FE: peak {fe['peak_difference_percent']:+.1f} %" in done.stdout


def test_a_reader_that_stops_reading_ends_dea_quietly():
    """``dea activities | head``: the reader closes the pipe before ``dea`` writes. Both
    doors end with 141 (128 + SIGPIPE, as a shell reports a pipe's end) and nothing on
    standard error; before, a BrokenPipeError's traceback."""
    for module in ("service.cli", "dea_engine.cli"):
        dea = subprocess.Popen(
            [sys.executable, "-m", module, "activities"], stdout=subprocess.PIPE, stderr=subprocess.PIPE, cwd=ROOT
        )
        dea.stdout.close()  # before the engine has even loaded: every write fails
        errors = dea.stderr.read().decode()
        dea.stderr.close()
        assert dea.wait(timeout=60) == 141 and errors == "", (module, dea.returncode, errors[-2000:])
