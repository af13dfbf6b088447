"""What an rbsm request becomes: its bodies and interfaces as arrays (``RbsmModel``), built
by ``rbsm.build_model`` and read by ``results.rbsm_result``. Below both, so that neither
needs the other's module for its types."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from .solver import SolverOptions, SpringSystem

FloatArray = NDArray[np.float64]
IntArray = NDArray[np.intp]


@dataclass(frozen=True, eq=False)
class InterfaceGeometry:
    """What the results need of an interface: (n, d) points and unit normals, (n,) areas."""

    name: str
    first: int
    second: int
    points_mm: FloatArray
    normals: FloatArray
    areas_mm2: FloatArray
    zones: tuple[tuple[str, IntArray], ...]
    strain_is_physical: bool  # False where a stiffness was given directly (h is nominal)


@dataclass(frozen=True, eq=False)
class RbsmModel:
    """A checked rbsm request as arrays.

    body_names : (b,) ; fixed : (b,) bool ; centroids_mm : (b, d)
    body_columns : per body, its free-DOF indices, or None when fixed
    loads : (cases, dof_count) generalised loads, N and N·mm ; load_labels : (cases,)
    """

    dimension: int
    body_names: tuple[str, ...]
    fixed: NDArray[np.bool_]
    centroids_mm: FloatArray
    body_columns: tuple[IntArray | None, ...]
    interfaces: tuple[InterfaceGeometry, ...]
    system: SpringSystem
    loads: FloatArray
    load_labels: tuple[str, ...]
    load_points_mm: FloatArray
    load_bodies: IntArray
    load_forces_n: FloatArray
    load_moments_nmm: FloatArray
    options: SolverOptions
