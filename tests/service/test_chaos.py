"""A short chaos soak in the suite (benchmarks/chaos_soak.py): jobs through a real
`dea serve` while workers, compute processes and the API are SIGKILLed. It found two
defects that the one-fault tests had not (a compute process dead while idle poisoned its
worker; a worker or compute process whose supervisor died while it started never
stopped): each job must end exactly once with the engine's result, and no process may
outlive the service."""

import os
import re
import signal
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
#: The soak takes 36-310 s here; past this it has hung, and the test says so.
SOAK_TIMEOUT_SECONDS = 900


@pytest.mark.soak
@pytest.mark.parametrize("database", ["sqlite", "postgresql"])
def test_jobs_end_exactly_once_while_processes_are_killed(database):
    # 40 kills in all (the passing runs of 2026-12-22 made 29-57 before their jobs ended),
    # so that on a slow machine the chaos ends and the jobs left drain: with a kill a
    # second and no end, a machine on which a worker takes over a second to start
    # (numpy, the warm-up) gets almost nothing done, and CI once timed out there
    arguments = ["--jobs", "80", "--kill-every", "1", "--api-every", "8", "--kills", "40"]
    arguments += ["--database", database, "--seed", "7"]
    # its own session (process group), so that a soak that hangs goes with all it started:
    # its `dea serve`, the workers and their compute processes (none starts a session)
    soak = subprocess.Popen(
        [sys.executable, "chaos_soak.py", *arguments],
        cwd=ROOT / "benchmarks",
        stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT,
        text=True,
        start_new_session=True,
    )
    try:
        output, _ = soak.communicate(timeout=SOAK_TIMEOUT_SECONDS)
    except subprocess.TimeoutExpired:
        os.killpg(soak.pid, signal.SIGKILL)
        output, _ = soak.communicate()
        pytest.fail(f"the soak did not end within {SOAK_TIMEOUT_SECONDS} s:\n{output[-4000:]}{_serve_log(output)}")
    assert soak.returncode == 0, output[-8000:]
    assert "every job ended exactly once" in output and "left running after the service stopped: 0" in output


def _serve_log(output: str) -> str:
    """The end of the killed soak's `dea serve` log (its folder is the soak's first line)."""
    found = re.search(r"service folder (\S+)", output)
    log = Path(found.group(1)) / "serve.log" if found else None
    if log is None or not log.exists():
        return ""
    return "\n--- the end of serve.log ---\n" + log.read_text(errors="replace")[-6000:]
