"""Stepping through a cycle's frames, each started from the frames before it.

Loads of a cycle change smoothly, so a frame started from its predecessors' answer
usually has its contact set at once. Both foundations step this way; only what they
carry from frame to frame differs (the head's displacement on Winkler's springs, the
contact pressure on the layer).
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
from numpy.typing import NDArray

from ..solver import Solution

FloatArray = NDArray[np.float64]

#: ``solve_frame(k, force (3,) N, start or None) -> (solution, carried)``: ``carried`` is
#: what the next frame extrapolates from (None when the frame has no equilibrium).
FrameSolve = Callable[[int, FloatArray, FloatArray | None], tuple[Solution, FloatArray | None]]


def warm_started(
    forces_n: FloatArray, solve_frame: FrameSolve, progress=None, floor: float | None = None
) -> list[Solution]:
    """Solve each frame of ``forces_n`` (frames, 3) in order. A frame starts from the last
    two converged frames' ``carried`` values extrapolated linearly, 2·last − before
    (clipped below at ``floor`` where given: a pressure is never negative), or from the
    last one alone, or from nothing (``None``) at the start and after a frame without an
    equilibrium. ``progress(done, total)`` is called after each frame."""
    solutions: list[Solution] = []
    last = before = None
    for k, force in enumerate(forces_n):
        if last is None or before is None:
            start = last
        else:
            start = 2.0 * last - before
            if floor is not None:
                start = np.maximum(start, floor)
        solution, carried = solve_frame(k, force, start)
        if carried is None:
            before = last = None
        else:
            before, last = last, carried
        solutions.append(solution)
        if progress is not None:
            progress(len(solutions), len(forces_n))
    return solutions
