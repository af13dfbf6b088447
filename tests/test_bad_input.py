"""Bad input: a clear error naming the field (JSON path) and the reason; nothing repaired."""

import copy

import pytest

from dea_engine import InputError, run, validate
from tests.helpers import footing_2d

GOOD = footing_2d(4)


def _problems(mutate):
    request = copy.deepcopy(GOOD)
    mutate(request)
    with pytest.raises(InputError) as info:
        run(request)
    with pytest.raises(InputError):
        validate(request)
    return {p.field: p.message for p in info.value.problems}


def _set(path, value):
    def mutate(request):
        target = request
        for key in path[:-1]:
            target = target[key]
        target[path[-1]] = value

    return mutate


@pytest.mark.parametrize(
    ("path", "value", "field", "words"),
    [
        (("interfaces", 0, "areas_mm2", 2), float("nan"), "interfaces[0].areas_mm2[2]", "finite"),
        (("interfaces", 0, "points_mm", 1), [0.0, float("inf")], "interfaces[0].points_mm[1][1]", "finite"),
        (("loads", "cases", 0, "force_n"), [0.0, float("-inf")], "loads.cases[0].force_n[1]", "finite"),
        (("interfaces", 0, "areas_mm2", 0), -1.0, "interfaces[0].areas_mm2[0]", "> 0"),
        (("interfaces", 0, "areas_mm2", 0), 0.0, "interfaces[0].areas_mm2[0]", "> 0"),
        (("interfaces", 0, "normals", 3), [0.0, 0.0], "interfaces[0].normals[3]", "zero length"),
        (("interfaces", 0, "normals", 3), [0.0, 1.0, 0.0], "interfaces[0].normals[3]", "2 components"),
        (
            ("interfaces", 0, "normal", "stiffness_mpa_per_mm"),
            -5.0,
            "interfaces[0].normal.stiffness_mpa_per_mm",
            "greater than 0",
        ),
        (("interfaces", 0, "bodies", 1), "blok", "interfaces[0].bodies[1]", "unknown body 'blok'"),
        (("loads", "cases", 0, "body"), "ghost", "loads.cases[0].body", "unknown body"),
        (("loads", "cases", 0, "body"), "bed", "loads.cases[0].body", "fixed"),
        (("interfaces", 0, "colour"), "red", "interfaces[0].colour", "unknown field"),
        (("dimension",), 4, "dimension", "2 or 3"),
        (("bodies", 1, "centroid_mm"), None, "bodies[1].centroid_mm", "required for a free body"),
        (("interfaces", 0, "normal", "behaviour"), "sticky", "interfaces[0].normal.behaviour", "compression_only"),
        (("solver", "tolerance"), 0.0, "solver.tolerance", "greater than 0"),
    ],
)
def test_bad_field_is_named(path, value, field, words):
    problems = _problems(_set(path, value))
    assert field in problems, problems
    assert words in problems[field]


def test_lengths_that_disagree():
    problems = _problems(lambda r: r["interfaces"][0]["areas_mm2"].pop())
    assert "has 3 entries but points_mm has 4" in problems["interfaces[0].areas_mm2"]


def test_zone_with_a_spring_that_does_not_exist():
    problems = _problems(_set(("interfaces", 0, "zones"), [{"name": "z", "springs": [0, 9]}]))
    assert "spring 9 does not exist" in problems["interfaces[0].zones[0].springs"]


def test_two_ways_of_giving_a_stiffness_are_refused():
    problems = _problems(_set(("interfaces", 0, "normal", "thickness_mm"), 2.0))
    assert "exactly one of" in problems["interfaces[0].normal"]


def test_gap_on_a_bilateral_spring_is_refused():
    def mutate(r):
        r["interfaces"][0]["normal"]["behaviour"] = "bilateral"
        r["interfaces"][0]["gaps_mm"] = [0.1, 0, 0, 0]

    assert "bonded" in _problems(mutate)["interfaces[0].gaps_mm"]


def test_every_problem_is_reported_at_once():
    def mutate(r):
        r["interfaces"][0]["areas_mm2"][0] = -1.0
        r["loads"]["cases"][0]["body"] = "ghost"

    assert len(_problems(mutate)) == 2


def test_request_too_large_is_refused_before_parsing():
    def mutate(r):
        r["interfaces"][0]["points_mm"] = [[0.0, 0.0]] * 2_000_001  # one shared list: cheap

    problems = _problems(mutate)
    assert "at most 2000000" in problems["interfaces"]


def test_not_an_object_and_unknown_analysis():
    for request, field in (([], ""), ({"analysis": "fem"}, "analysis")):
        with pytest.raises(InputError) as info:
            run(request)
        assert info.value.problems[0].field == field


def test_nothing_is_silently_repaired():
    """A good request is not modified by run()."""
    request = copy.deepcopy(GOOD)
    run(request)
    assert request == GOOD
