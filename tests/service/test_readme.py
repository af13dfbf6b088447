"""The README's front door, as written (issue 10): its shell blocks and its `.venv/bin`
commands run, pasted into a fresh bash, against a live `dea serve --keyless`, from a
folder that holds only the project's examples and its virtual environment. The blocks
name 127.0.0.1:8000; here that is the test server's free port."""

import json
import re
import shlex
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
README = (ROOT / "README.md").read_text()
VENV = Path(sys.prefix) if sys.prefix != sys.base_prefix else None  # the virtual environment running the suite


def _blocks() -> list[str]:
    return re.findall(r"```sh\n(.*?)```", README, re.S)


def _inline_commands() -> list[str]:
    """Each inline `.venv/bin/dea solve ...` or `.venv/bin/python examples/...` command."""
    spans = re.findall(r"`(\.venv/bin/[^`]+)`", README)
    return [s for s in spans if s.startswith((".venv/bin/dea solve", ".venv/bin/python examples/"))]


def test_the_quick_start_is_two_commands_and_ci_runs_the_second():
    quick = _blocks()[0]
    commands = [line for line in quick.splitlines() if line.strip() and not line.startswith("#")]
    assert len(commands) == 2, commands
    assert commands[0].endswith(".venv/bin/dea serve --keyless")
    assert commands[1] in (ROOT / ".ci" / "run").read_text()  # CI runs what the README says


@pytest.fixture
def folder(tmp_path) -> Path:
    """A fresh folder with the project's examples and the virtual environment in it."""
    assert VENV is not None, "the suite runs in the project's virtual environment"
    (tmp_path / "examples").symlink_to(ROOT / "examples")
    (tmp_path / ".venv").symlink_to(VENV)
    return tmp_path


def _bash(script: str, cwd: Path) -> subprocess.CompletedProcess:
    return subprocess.run(
        ["bash", "-euo", "pipefail", "-c", script], cwd=cwd, capture_output=True, text=True, timeout=300
    )


def test_the_readmes_curl_blocks_work_as_pasted(folder, live_server):
    server = live_server(command=("serve", "--keyless"))
    blocks = [b for b in _blocks() if "curl" in b]
    assert len(blocks) >= 2  # submit, wait and fetch; the preview
    outputs = []
    for block in blocks:
        done = _bash(block.replace("127.0.0.1:8000", f"127.0.0.1:{server.port}"), folder)
        assert done.returncode == 0, f"{block}\n--- stdout\n{done.stdout}\n--- stderr\n{done.stderr}"
        outputs.append(done.stdout)
    submitted = outputs[0]
    assert '"status":"succeeded"' in submitted.replace(" ", "")
    summary = re.search(r"\{'peak_pressure_mpa': ([0-9.]+), 'peak_case': '([^']+)'", submitted)
    assert summary, submitted
    stated = re.search(r"\{'peak_pressure_mpa': ([0-9.]+)\.\.\., 'peak_case': '([^']+)'", README)
    assert summary.group(1).startswith(stated.group(1)) and summary.group(2) == stated.group(2)
    assert (folder / "out" / "map.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"  # under out/, never the root
    assert not (folder / "map.png").exists()
    assert (folder / "out" / "report.pdf").read_bytes()[:5] == b"%PDF-"  # the report, as the README says
    preview = outputs[1].strip()
    assert f"It prints `{preview}`" in README  # what the README says it prints
    assert "Traceback" not in server.log()


def test_the_readmes_command_block_works_as_pasted(folder):
    """The block of `dea` commands, pasted with its `. .venv/bin/activate`."""
    (block,) = [b for b in _blocks() if b.startswith(". .venv/bin/activate")]
    done = _bash(block, folder)
    assert done.returncode == 0, f"{block}\n{done.stdout[-2000:]}\n{done.stderr[-3000:]}"
    assert "Traceback" not in done.stderr
    assert json.loads((folder / "out" / "stem.json").read_text())["analysis"] == "rbsm"
    assert json.loads((folder / "out" / "hip.json").read_text())["summary"]["cases"] == 101
    assert (folder / "out" / "hip.glb").read_bytes()[:4] == b"glTF"
    assert len(done.stdout) < 20_000  # summaries and descriptions, not a result dumped to the terminal


@pytest.mark.parametrize("command", _inline_commands())
def test_the_readmes_commands_work_as_pasted(folder, command):
    done = _bash(command, folder)
    assert done.returncode == 0, f"{command}\n{done.stdout[-2000:]}\n{done.stderr[-3000:]}"
    for word in shlex.split(command):
        if word.startswith("out/") and word.endswith((".json", ".glb")):
            assert (folder / word).stat().st_size > 0, word


def test_the_readme_is_a_front_door_and_nothing_reads_the_team_s_shared_folder():
    """Issue 23: the README is at most 150 lines (the rest lives in docs/, CHANGELOG.md
    and CONTRIBUTING.md, each linked from it), and no file in the repository refers to
    the team's shared folder beside the project, which a clone does not have."""
    lines = README.splitlines()
    assert len(lines) <= 150, len(lines)
    for linked in ("docs/service.md", "docs/usage.md", "docs/benchmarks.md", "docs/architecture.md",
                   "CHANGELOG.md", "CONTRIBUTING.md"):  # fmt: skip
        assert f"({linked})" in README and (ROOT / linked).exists(), linked
    tracked = subprocess.run(["git", "ls-files"], cwd=ROOT, capture_output=True, text=True, check=True).stdout.split()
    shared = "../" + "shared"  # not spelled whole here, or this file would name it
    naming = [p for p in tracked if (ROOT / p).is_file() and shared in (ROOT / p).read_text(errors="ignore")]
    assert naming == [], naming
