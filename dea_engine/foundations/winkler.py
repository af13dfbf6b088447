"""The ``winkler`` foundation: independent springs, k = E'/h (seed eq. 10, 13), each frame
solved by Newton–Raphson with the contact area (``dea_engine.solver``, seed eq. 23–31)."""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from .. import cost
from ..solver import (
    Solution,
    SolverOptions,
    SpringSystem,
    fast_path_applies,
    solve,
    solve_linear_unilateral,
    solve_linear_unilateral_many,
)
from .base import Foundation, with_gaps
from .stepping import warm_started

FloatArray = NDArray[np.float64]

#: In a cycle of linear springs, every ``COARSE_STRIDE``-th frame (and the last) is solved
#: first, in order, each from its predecessors; the frames between start from those
#: displacements interpolated and are solved all at once (``solve_linear_unilateral_many``).
COARSE_STRIDE = 10


def solve_in_order(
    system: SpringSystem, forces_n: FloatArray, options: SolverOptions, progress=None, gaps_mm=None
) -> list[Solution]:
    """Solve each frame after the other (``stepping.warm_started``), carrying the head's
    displacement from frame to frame; ``gaps_mm`` (frames, n): each frame's own gaps."""

    def frame(k: int, force: FloatArray, start: FloatArray | None) -> tuple[Solution, FloatArray | None]:
        frame_system = system if gaps_mm is None else with_gaps(system, gaps_mm[k])
        solution = solve_linear_unilateral(frame_system, force, options, start)
        return solution, solution.displacement if solution.status == "converged" else None

    return warm_started(forces_n, frame, progress)


def solve_frames(
    system: SpringSystem, forces_n: FloatArray, options: SolverOptions, progress=None, gaps_mm=None
) -> list[Solution]:
    """Each frame's equilibrium, in frame order: the coarse frames (``COARSE_STRIDE``)
    solved in order as ``solve_in_order`` does, and the rest side by side from the
    coarse ones interpolated. A frame the side-by-side iteration cannot decide goes to
    the general ``solve``. ``progress(done, total)`` counts frames. ``gaps_mm`` (frames,
    n): each frame's own gaps (a head that is not the sphere), finite for the side by
    side; a spring that misses the head (an infinite gap) sends every frame in order."""
    count = len(forces_n)
    own_gaps = gaps_mm is not None
    if count <= 2 or not fast_path_applies(system) or (own_gaps and not np.all(np.isfinite(gaps_mm))):
        return solve_in_order(system, forces_n, options, progress, gaps_mm)
    coarse = np.unique(np.append(np.arange(0, count, COARSE_STRIDE), count - 1))
    fine = np.setdiff1d(np.arange(count), coarse)
    solutions: list[Solution | None] = [None] * count
    coarse_progress = None if progress is None else (lambda done, _: progress(done, count))
    coarse_gaps = gaps_mm[coarse] if own_gaps else None
    for k, solution in zip(
        coarse, solve_in_order(system, forces_n[coarse], options, coarse_progress, coarse_gaps), strict=True
    ):
        solutions[k] = solution
    known = [k for k in coarse if solutions[k].status == "converged"]
    starts = None
    if known:
        displacements = np.array([solutions[k].displacement for k in known])
        starts = np.stack([np.interp(fine, known, column) for column in displacements.T], axis=1)
    fine_gaps = gaps_mm[fine] if own_gaps else None
    for j, (k, solution) in enumerate(
        zip(fine, solve_linear_unilateral_many(system, forces_n[fine], options, starts, fine_gaps), strict=True)
    ):
        if solution is None:  # the side-by-side iteration could not decide: the general solver
            frame_system = with_gaps(system, gaps_mm[k]) if own_gaps else system
            solution = solve(frame_system, forces_n[k], options, None if starts is None else starts[j])
        solutions[k] = solution
    if progress is not None:
        progress(count, count)
    return solutions  # type: ignore[return-value]


class Winkler(Foundation):
    name = "winkler"
    couples_elements = False

    def estimate(self, elements: int, frames: int) -> cost.Estimate:
        return cost.winkler(elements, frames)

    def solve_frames(self, system, surface, cartilage, forces_n, options, progress=None, gaps_mm=None):
        return solve_frames(system, forces_n, options, progress, gaps_mm)


WINKLER = Winkler()
