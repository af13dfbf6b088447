"""Every cost bounded before it is paid (issue 9, findings 2 and 3): the security review's
attacks against a real `dea serve` (benchmarks/bench_bounds.py's ``attack``), with the
default limits. On the old code the 48 KB body was accepted and its computation grew
without bound, the 2M-element preview took 0.9 GB of the API process, the 30 MiB mesh
2.45 GB before its 422, and a PNG of a 2M-element result 3.3 GB: each assertion below
fails there. A heavy request that waits past its turn is told to come back (503 with
Retry-After) and does, as a client should (in CI on 2026-12-21, on a machine at half
speed, one of 8 PNGs at once was): its final status is what is checked."""

import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "benchmarks"))

from bench_bounds import API_BUDGET_MB, attack
from bench_service import process_rss_mb

from tests.service.live import LiveServer


@pytest.mark.slow
@pytest.mark.soak  # 55 s: the largest requests of each kind against a live API
def test_no_request_takes_the_api_past_its_memory_budget(tmp_path):
    server = LiveServer.start(tmp_path, f"sqlite:///{tmp_path / 'b.sqlite3'}", workers=1, auth_mode="keyless")
    try:
        report = attack(server.base)
        peak = process_rss_mb(server.process.pid, "VmHWM")
    finally:
        server.stop()
    for name, field in (("huge job", "mesh.element_area_mm2"), ("many frames", "loads")):
        assert report[name]["statuses"] == [422] and report[name]["field"] == field, name
    assert report["huge preview"]["statuses"] == [422] and report["huge preview"]["field"] == "mesh.element_area_mm2"
    assert report["huge body"]["statuses"] == [413]
    for name in ("largest preview", "largest PNG", "largest GLB", "large result, not gzip"):
        for suffix in ("", " x8") if name.startswith("largest") else ("",):
            assert set(report[name + suffix]["statuses"]) == {200}, name + suffix
    assert set(report["largest mesh"]["statuses"]) == set(report["largest mesh x8"]["statuses"]) == {202}
    assert report["PNG too large"]["statuses"] == [409]
    assert peak < API_BUDGET_MB, f"the API process peaked at {peak:.0f} MB"
