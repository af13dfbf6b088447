"""Hypothesis on the engine's request parser: whatever JSON arrives, `validate` and `run`
either work or raise InputError naming fields; never another exception."""

import copy
import json
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from dea_engine import InputError, run, validate
from tests.helpers import nodes

ROOT = Path(__file__).resolve().parents[1]
SEEDS = [
    {
        "analysis": "hip_contact",
        "geometry": {"kind": "spherical_cap", "radius_mm": 25.0, "half_angle_deg": 80},
        "mesh": {"element_area_mm2": 20.0},
        "loads": {"cases": [{"label": "a", "force_n": [0, 1000, 0]}]},
    },
    {
        **json.loads((ROOT / "examples" / "typical_hip_radiograph.json").read_text()),
        "mesh": {"element_area_mm2": 20.0},
        "loads": {"activity": "knee_bend", "body_weight_n": 700},
    },
    {
        "analysis": "rbsm",
        "dimension": 2,
        "bodies": [{"name": "bed", "fixed": True}, {"name": "b", "centroid_mm": [0, 5]}],
        "interfaces": [
            {
                "bodies": ["bed", "b"],
                "points_mm": [[-1, 0], [1, 0]],
                "normals": [[0, 1], [0, 1]],
                "areas_mm2": [1, 1],
                "normal": {"stiffness_mpa_per_mm": 10},
            }
        ],
        "loads": {"cases": [{"label": "p", "body": "b", "force_n": [0, -10]}]},
    },
]

json_values = st.recursive(
    st.none()
    | st.booleans()
    | st.integers(-(10**12), 10**12)
    | st.floats(allow_nan=True, allow_infinity=True)
    | st.text(max_size=8),
    lambda children: st.lists(children, max_size=4) | st.dictionaries(st.text(max_size=8), children, max_size=4),
    max_leaves=12,
)


@st.composite
def mutated_requests(draw):
    """A valid request with one of its values (anywhere in it) replaced by arbitrary JSON."""
    request = copy.deepcopy(draw(st.sampled_from(SEEDS)))
    paths = [p for p, _ in nodes(request) if p]
    path = draw(st.sampled_from(paths))
    target = request
    for key in path[:-1]:
        target = target[key]
    if draw(st.booleans()) and isinstance(target, dict):
        del target[path[-1]]
    else:
        target[path[-1]] = draw(json_values)
    return request


@settings(max_examples=300, deadline=None, derandomize=True, suppress_health_check=[HealthCheck.too_slow])
@given(mutated_requests())
def test_any_request_is_solved_or_refused_with_named_fields(request):
    try:
        validate(request)
    except InputError as exc:
        assert exc.problems and all(isinstance(p.field, str) and p.message for p in exc.problems)
        return
    result = run(request)  # valid: it must solve (converged or not) without raising
    assert result["cases"]


@settings(max_examples=100, deadline=None, derandomize=True)
@given(json_values)
def test_not_even_a_request(value):
    """Any JSON value that is not a request is refused, naming where: the body (not an
    object) or its ``analysis``. It was a test that passed whatever ``validate`` did with
    a non-object (issue 23): now a validate that accepted one fails it."""
    with pytest.raises(InputError) as refused:
        validate(value)
    problems = refused.value.problems
    if not isinstance(value, dict):
        assert [(p.field, "a request is a JSON object" in p.message) for p in problems] == [("", True)]
    elif value.get("analysis") not in ("rbsm", "hip_contact", "hip_study"):
        assert [(p.field, "unknown analysis" in p.message) for p in problems] == [("analysis", True)]
    else:  # a known analysis with random fields: refused at them
        assert problems and all(p.field and p.message for p in problems)
