"""The shipped examples: their files match their generators, and their numbers hold."""

import importlib.util
import json
from pathlib import Path

import numpy as np
import pytest

from dea_engine import run

EXAMPLES = Path(__file__).resolve().parents[1] / "examples"


def _module(name):
    spec = importlib.util.spec_from_file_location(name, EXAMPLES / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


@pytest.fixture(scope="module")
def stem():
    return _module("stem_interface_2d")


@pytest.fixture(scope="module")
def stem_results(stem):
    return {k: run(stem.stem_request(k)) for k in (0.0, 1000.0, 2000.0)}


def test_stem_json_is_what_the_script_writes(stem):
    assert json.loads(stem.REQUEST_FILE.read_text()) == json.loads(json.dumps(stem.stem_request(0.0)))


def test_stem_balances_3000_n(stem_results):
    for result in stem_results.values():
        case = result["cases"][0]
        assert case["status"] == "converged"
        assert case["force_balance_error_n"] < 1e-9 * 3000
        assert case["moment_balance_error_nmm"] < 1e-9 * 3000 * 130


def test_stem_zones_load_like_the_seeds_table_1(stem, stem_results):
    """What docs/stem_interface_2d.md claims: the same zones carry load (10, then 1 and 2
    highest), the same zones separate (5 and 8 below 0.5 MPa), and shear relieves the
    normal stresses in the loaded zones as k_s grows."""
    means = {k: np.array(stem.zone_values(r)) for k, r in stem_results.items()}
    ours = means[0.0]
    assert list(np.argsort(ours)[::-1][:3] + 1) == [10, 1, 2]
    assert ours[4] < 0.5 and ours[7] < 0.5
    seed = np.array(stem.SEED_TABLE_1_DEA[0])
    loaded = seed > 2.0
    assert np.all(ours[loaded] > 2.0)
    for zone in (0, 1, 2, 3, 5, 8, 9):
        assert means[0.0][zone] > means[1000.0][zone] > means[2000.0][zone]
    assert np.max(np.abs(ours - seed)) < 3.5  # MPa; measured 3.45 (zone 9) on this geometry


def test_stem_shear_springs_carry_part_of_the_load(stem_results):
    springs = stem_results[1000.0]["cases"][0]["springs"][0]
    assert np.max(np.abs(springs["shear_stress_mpa"])) > 0
    zero = stem_results[0.0]["cases"][0]["springs"][0]
    assert np.all(np.array(zero["shear_stress_mpa"]) == 0)
