"""The interface every foundation implements (``dea_engine.foundations``)."""

from __future__ import annotations

from abc import ABC, abstractmethod
from dataclasses import replace
from typing import ClassVar, Protocol

import numpy as np
from numpy.typing import NDArray

from ..cost import Estimate
from ..schemas import LinearCartilage, NonlinearCartilage
from ..solver import Solution, SolverOptions, SpringSystem

FloatArray = NDArray[np.float64]
IntArray = NDArray[np.int64]


class Surface(Protocol):
    """The articular surface the springs stand on: its mesh, one spring per face."""

    vertices_mm: FloatArray  # (V, 3) mm
    faces: IntArray  # (n, 3) vertex indices
    areas_mm2: FloatArray  # (n,) mm²


def with_gaps(system: SpringSystem, gaps_mm: FloatArray) -> SpringSystem:
    """``system`` with its one group's gaps replaced (one frame's, mm)."""
    return replace(system, groups=(replace(system.groups[0], gaps_mm=gaps_mm),))


class Foundation(ABC):
    """How the cartilage's springs carry a frame's load.

    ``name`` is the contract's ``cartilage.foundation``. ``couples_elements``: the
    elements' springs act on each other through a surface they share, so the
    foundation is for an articulation (hip_contact), not for an rbsm interface's
    independent springs."""

    name: ClassVar[str]
    couples_elements: ClassVar[bool]

    def check_cartilage(self, cartilage: LinearCartilage | NonlinearCartilage, field: str = "cartilage") -> None:
        """``InputError`` under ``field`` when this cartilage cannot stand on this
        foundation (by default every cartilage can)."""
        return None

    def check(self, surface: Surface, cartilage: LinearCartilage | NonlinearCartilage) -> None:
        """Everything ``solve_frames`` would refuse on this surface, without solving."""
        self.check_cartilage(cartilage)

    @abstractmethod
    def estimate(self, elements: int, frames: int) -> Estimate:
        """The solver's seconds and memory for ``elements`` springs over ``frames``."""

    @abstractmethod
    def solve_frames(
        self,
        system: SpringSystem,
        surface: Surface,
        cartilage: LinearCartilage | NonlinearCartilage,
        forces_n: FloatArray,
        options: SolverOptions,
        progress=None,
        gaps_mm: FloatArray | None = None,
    ) -> list[Solution]:
        """Each frame's equilibrium under ``forces_n`` (frames, 3) N, in frame order, on the
        springs of ``system`` (one group, one spring per face of ``surface``).
        ``progress(done, total)`` counts frames. ``gaps_mm`` (frames, n): each frame's own
        gaps (a head that is not a sphere turns with the posture), instead of the group's."""
