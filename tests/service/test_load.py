"""The bounded load test (benchmarks/load_test.py) in the suite: 2,000 jobs from 20
concurrent clients against a real `dea serve` with its 2 workers, while 4 more clients
read job statuses and results. Every job succeeds exactly once, no answer is a 5xx, and
no process's memory grows in the second half of the run. The figures it prints (with
``pytest -s``, or on a failure) are the ones in docs/operations.md."""

import sys
from pathlib import Path

import pytest

from tests.service.conftest import POSTGRES_URL, reset_postgres

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "benchmarks"))
from load_test import run_load


@pytest.mark.soak
@pytest.mark.parametrize("kind", ["sqlite", "postgresql"])
def test_2000_jobs_from_20_clients_each_succeed_once_with_no_5xx_and_flat_memory(kind, tmp_path):
    url = None
    if kind == "postgresql":
        reset_postgres(POSTGRES_URL)
        url = POSTGRES_URL
    report = run_load(jobs=2000, clients=20, readers=4, database_url=url, deadline_seconds=600, folder=str(tmp_path))
    print("\n".join(report.lines()))
    assert report.server_errors == [], report.server_errors[:10]
    assert len(report.submit_ms) == 2000 and report.read_ms  # everything was sent, reads went on
    assert report.succeeded_once == 2000
    assert report.memory_flat(), report.growth_mb()
    assert "Traceback" not in (tmp_path / "serve.log").read_text()
