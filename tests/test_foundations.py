"""The foundation as one interface (issue 23, item 3): every name the contract allows has
one implementation, and both step through a cycle the same way."""

from typing import get_args

import numpy as np
import pytest

from dea_engine.errors import InputError
from dea_engine.foundations import FOUNDATIONS, Foundation
from dea_engine.foundations.stepping import warm_started
from dea_engine.schemas import Foundation as FoundationName
from dea_engine.schemas import LinearCartilage, NonlinearCartilage
from dea_engine.solver import Solution


def test_every_name_in_the_contract_has_one_implementation():
    assert set(FOUNDATIONS) == set(get_args(FoundationName))
    for name, foundation in FOUNDATIONS.items():
        assert isinstance(foundation, Foundation) and foundation.name == name


def _recording(fail_at=()):
    """A frame solve that records the start it was given and carries its force."""
    starts = []

    def frame(k, force, start):
        starts.append(None if start is None else np.array(start))
        if len(starts) - 1 in fail_at:
            return Solution("not_converged", "no", None, None, 1), None
        return Solution("converged", None, force, None, 1), force

    return frame, starts


def test_a_frame_starts_from_the_last_two_extrapolated_and_afresh_after_a_failure():
    forces = np.array([[1.0, 0, 0], [2.0, 0, 0], [4.0, 0, 0], [5.0, 0, 0], [6.0, 0, 0], [8.0, 0, 0]])
    frame, starts = _recording(fail_at={3})
    done = []
    solutions = warm_started(forces, frame, lambda k, n: done.append((k, n)))
    assert [s.status for s in solutions] == ["converged"] * 3 + ["not_converged"] + ["converged"] * 2
    assert starts[0] is None  # nothing before the first
    np.testing.assert_array_equal(starts[1], forces[0])  # the last one alone
    np.testing.assert_array_equal(starts[2], 2 * forces[1] - forces[0])  # 2·last − before
    np.testing.assert_array_equal(starts[3], 2 * forces[2] - forces[1])
    assert starts[4] is None  # after a frame without an equilibrium: afresh
    np.testing.assert_array_equal(starts[5], forces[4])
    assert done == [(k, 6) for k in range(1, 7)]


def test_a_floor_clips_the_extrapolation():
    forces = np.array([[3.0, 1, 0], [1.0, 2, 0], [0.0, 0, 0]])
    frame, starts = _recording()
    warm_started(forces, frame, floor=0.0)
    np.testing.assert_array_equal(starts[2], [0.0, 3.0, 0.0])  # 2·1 − 3 = −1, clipped


def test_only_the_layer_couples_the_elements_and_it_needs_linear_cartilage():
    assert [n for n, f in FOUNDATIONS.items() if f.couples_elements] == ["layer"]
    FOUNDATIONS["winkler"].check_cartilage(NonlinearCartilage(model="nonlinear"))
    FOUNDATIONS["layer"].check_cartilage(LinearCartilage(foundation="layer"))
    with pytest.raises(InputError) as caught:
        nonlinear = NonlinearCartilage(model="nonlinear", foundation="layer")
        FOUNDATIONS["layer"].check_cartilage(nonlinear, "base.cartilage")
    assert caught.value.problems[0].field == "base.cartilage.foundation"
