"""A short chaos soak in the suite (benchmarks/chaos_soak.py): jobs through a real
`dea serve` while workers, compute processes and the API are SIGKILLed. It found two
defects that the one-fault tests had not (a compute process dead while idle poisoned its
worker; a worker or compute process whose supervisor died while it started never
stopped): each job must end exactly once with the engine's result, and no process may
outlive the service."""

import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]


@pytest.mark.soak
@pytest.mark.parametrize("database", ["sqlite", "postgresql"])
def test_jobs_end_exactly_once_while_processes_are_killed(database):
    done = subprocess.run(
        [
            sys.executable,
            "chaos_soak.py",
            "--jobs",
            "80",
            "--kill-every",
            "1",
            "--api-every",
            "8",
            "--database",
            database,
            "--seed",
            "7",
        ],
        cwd=ROOT / "benchmarks",
        capture_output=True,
        text=True,
        timeout=900,
    )
    assert done.returncode == 0, done.stdout[-4000:] + done.stderr[-4000:]
    assert "every job ended exactly once" in done.stdout and "left running after the service stopped: 0" in done.stdout
