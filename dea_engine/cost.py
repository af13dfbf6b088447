"""What a request will cost before it runs: solver seconds and peak memory, from its counts.

A service refuses at the door what cannot fit its job's time and memory limits, and a
script is refused before a finite-element twin that cannot fit its machine starts (it
ran 25 minutes into 9 GB and ended in an out-of-memory error of the solver, issue 22).
Every figure here is a model fitted to runs measured on the project's 2-core machine
(one BLAS thread, 2026-12-20), not a bound: a loaded machine runs slower. Each constant
says what it was fitted to.

* **The DEA** (Winkler springs or the ``layer``): seconds = elements x (a set-up cost +
  frames x a frame's cost); the layer's frame grows with the elements (its compliance's
  triangular solves). Memory: the process, the result's values, the layer's resolvents.
* **The FE twin**: its memory is that of its sparse Cholesky factor, which follows the
  factor's fill, not the unknowns (a thick layer of 339,000 unknowns fills 273 million
  entries, a thin one of 381,000 only 63 million). The fill is modelled from the
  refined level's unknowns N and element layers L through the thickness,
  ``nnz = 2.29 N^1.243 (2L + 1)^1.135`` (fitted to PARDISO's symbolic analysis of ten
  twins, N 78,000-452,000, L 1-6: within -9.6 % to +15 %; scaled by 1.15 here so that it
  does not fall short), and PARDISO's peak memory from it, ``8.89 MB a million entries +
  630 MB a million unknowns`` (within 5 % of the same ten analyses).
"""

from __future__ import annotations

import resource
from dataclasses import dataclass
from pathlib import Path

#: The engine's process before any request: Python, numpy, scipy, trimesh (MB, measured
#: as a compute process's resident size).
BASE_MB = 150.0
#: A result's values (elements x frames) as Python floats in the contract's lists and their
#: JSON: 99,000 x 20 peaked at 362 MB, 19,800 x 101 at 292 MB (benchmarks/bench_bounds.py).
MB_PER_RESULT_VALUE = 1.1e-4
#: The layer's resolvents and kernel: 99,000 elements x 20 frames peaked at 1,170 MB.
LAYER_MB_PER_ELEMENT = 0.0105

#: Winkler: the typical hip (3,716 elements) meshes and sets up in 49 ms and solves its
#: 101 frames in 22 ms more; 7,294 elements in 79 and 95 ms (2026-12-20, a loaded hour).
WINKLER_SETUP_S_PER_ELEMENT = 1.5e-5
WINKLER_S_PER_ELEMENT_FRAME = 1.5e-7
#: The layer: set-up 195 ms for 3,716 elements and 430 ms for 7,294; a frame 34 ms and
#: 125 ms: a frame's cost per element grows about as the elements to the power 0.9.
LAYER_SETUP_S_PER_ELEMENT = 6.0e-5
LAYER_S_PER_ELEMENT_FRAME = 9.1e-6
LAYER_FRAME_GROWTH = 0.9
LAYER_REFERENCE_ELEMENTS = 3716

#: The FE factor's fill model (see the module's docstring).
FILL_COEFFICIENT, FILL_UNKNOWNS_POWER, FILL_LAYERS_POWER, FILL_MARGIN = 2.29, 1.243, 1.135, 1.15
PARDISO_MB_PER_MILLION_ENTRIES, PARDISO_MB_PER_MILLION_UNKNOWNS = 8.89, 630.0
#: The twin's process besides its factor (Python, the MKL libraries' address space, the
#: assembly's matrices): from the typical hip's twin, 1.73 GB of address space with a
#: factor of 530 MB, and 5,900 elements two layers thick, 5.1 GB (bench_fe.py).
FE_BASE_MB, FE_MB_PER_UNKNOWN = 600.0, 0.0022
#: The twin's seconds per factor entry (two levels, a few contact sets each): the typical
#: hip's 43 million entries took 13-17 s.
FE_SECONDS_PER_ENTRY = 4.0e-7


@dataclass(frozen=True)
class Estimate:
    """A request's cost: ``solver_seconds`` (s), ``memory_mb`` (the computing process's
    peak, MB) and, for a finite-element cross-check, ``fe_memory_mb`` (its part of it)."""

    solver_seconds: float
    memory_mb: float
    fe_memory_mb: float | None = None

    def as_dict(self) -> dict:
        return {
            "solver_seconds": round(self.solver_seconds, 3),
            "memory_mb": round(self.memory_mb, 1),
            "fe_memory_mb": None if self.fe_memory_mb is None else round(self.fe_memory_mb, 1),
        }


def winkler(elements: int, frames: int) -> Estimate:
    """``elements`` independent springs solved over ``frames`` (the ``winkler`` foundation,
    and an rbsm model's springs)."""
    seconds = elements * (WINKLER_SETUP_S_PER_ELEMENT + frames * WINKLER_S_PER_ELEMENT_FRAME)
    return Estimate(seconds, BASE_MB + MB_PER_RESULT_VALUE * elements * frames)


def layer(elements: int, frames: int) -> Estimate:
    """One articulation of ``elements`` on the ``layer`` foundation, over ``frames``: its
    compliance made once, and a few sparse solves a frame that grow with the mesh."""
    growth = (max(elements, 1) / LAYER_REFERENCE_ELEMENTS) ** LAYER_FRAME_GROWTH
    seconds = elements * (LAYER_SETUP_S_PER_ELEMENT + frames * LAYER_S_PER_ELEMENT_FRAME * growth)
    memory = BASE_MB + MB_PER_RESULT_VALUE * elements * frames + LAYER_MB_PER_ELEMENT * elements
    return Estimate(seconds, memory)


def fe_factor_entries(unknowns: int, layers: int) -> float:
    """The twin's refined level's Cholesky factor: its entries (the fill), modelled."""
    return (
        FILL_MARGIN
        * FILL_COEFFICIENT
        * float(unknowns) ** FILL_UNKNOWNS_POWER
        * float(2 * layers + 1) ** FILL_LAYERS_POWER
    )


def fe_memory_mb(unknowns: int, layers: int) -> float:
    """The twin's process's peak address space (MB): its factor, and the rest."""
    entries = fe_factor_entries(unknowns, layers)
    factor = PARDISO_MB_PER_MILLION_ENTRIES * entries / 1e6 + PARDISO_MB_PER_MILLION_UNKNOWNS * unknowns / 1e6
    return FE_BASE_MB + FE_MB_PER_UNKNOWN * unknowns + factor


def with_fe(dea_part: Estimate, unknowns: int, layers: int) -> Estimate:
    """A hip request's estimate with its cross-check: the twin runs after the DEA, in the
    same process, so the peak is the larger of the two."""
    fe_mb = fe_memory_mb(unknowns, layers)
    seconds = dea_part.solver_seconds + FE_SECONDS_PER_ENTRY * fe_factor_entries(unknowns, layers)
    return Estimate(seconds, max(dea_part.memory_mb, fe_mb), fe_mb)


def memory_limit_mb() -> float:
    """What this process may use (MB): its address-space limit where one is set (a
    service's compute process, ``DEA_JOB_MEMORY_MB``), else the machine's memory that is
    available now (``MemAvailable``: free, and the caches the kernel would give back)."""
    soft, _ = resource.getrlimit(resource.RLIMIT_AS)
    if soft != resource.RLIM_INFINITY:
        return soft / 2**20
    try:
        for line in Path("/proc/meminfo").read_text().splitlines():
            if line.startswith("MemAvailable:"):
                return int(line.split()[1]) / 1024
    except OSError:  # pragma: no cover - not Linux: no bound but the caller's
        pass
    return float("inf")
