"""schemathesis against a live `dea serve` (benchmarks/fuzz_service.py's ``fuzz``): every
phase, stateful included, and every check, ``use_after_free`` included, with a fixed
seed. The whole suite runs a short pass on both databases and both modes (SQLite keyed,
PostgreSQL keyless); the quick suite a shorter one, without the coverage phase, on
SQLite keyed; the benchmark runs all four at over 10,000 cases.

``use_after_free`` failed (ST301) while DELETE of a queued or running job only cancelled
it and left it readable; DELETE now removes every job (tests/service/test_api.py), and
``POST /v1/jobs/{id}/cancel`` is the way to stop one and keep it.
"""

import json
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "benchmarks"))

from fuzz_service import fuzz  # noqa: E402

from service.cli import openapi_document  # noqa: E402


@pytest.mark.slow
@pytest.mark.soak  # 45-95 s each: the coverage phase's 2,000 boundary cases
@pytest.mark.parametrize("configuration", ["sqlite-keyed", "postgresql-keyless"])
def test_schemathesis_finds_no_server_error_and_no_spec_mismatch(configuration):
    report = fuzz(configuration, max_examples=2, seed=20261214)
    assert not report["failed"], report["output"][-6000:] + report["log"][-3000:]
    assert report["cases"] > 1000  # the coverage phase alone makes about 2,000


def test_a_short_fuzz_finds_no_server_error_and_no_spec_mismatch():
    """The quick suite's pass: every check, the phases without the coverage one (17 s, 130
    cases measured; the soak test above runs them all on both databases and modes)."""
    report = fuzz("sqlite-keyed", max_examples=6, seed=20261214, phases="examples,fuzzing,stateful")
    assert not report["failed"], report["output"][-6000:] + report["log"][-3000:]
    assert report["cases"] > 100


def test_the_keyed_server_serves_the_committed_spec():
    """The fuzzer reads the spec the server serves; in keys mode it is the committed one."""
    committed = json.loads((ROOT / "openapi" / "openapi.json").read_text())
    assert committed == json.loads(json.dumps(openapi_document()))
    assert committed["components"]["securitySchemes"]["HTTPBearer"]["scheme"] == "bearer"
