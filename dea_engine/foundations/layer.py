"""The ``layer`` foundation: the springs coupled as the bonded elastic layer they stand for
(``layer_compliance``), for linear cartilage on an articular surface."""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from .. import cost
from ..errors import InputError
from ..schemas import LinearCartilage, NonlinearCartilage
from ..solver import Solution, SolverOptions, SpringSystem, solve_linear_unilateral
from ..springs import GroupState
from .base import Foundation, Surface, with_gaps
from .layer_compliance import LayerCompliance, free_edge_excess, mesh_kernel_fit, solve_layer_contact, surface_laplacian
from .stepping import warm_started

FloatArray = NDArray[np.float64]


def _linear(cartilage: LinearCartilage | NonlinearCartilage, field: str = "cartilage") -> LinearCartilage:
    """The cartilage if it is linear with a Poisson's ratio inside the free edge's table;
    else ``InputError`` at its ``foundation`` or ``poisson_ratio``."""
    if not isinstance(cartilage, LinearCartilage):
        raise InputError.at(
            f"{field}.foundation", "'layer' couples the springs as a linear elastic layer: it needs model 'linear'"
        )
    try:
        free_edge_excess(np.zeros(1), cartilage.poisson_ratio)
    except ValueError as error:
        raise InputError.at(f"{field}.poisson_ratio", f"{error} (foundation 'layer')") from None
    return cartilage


#: The layer's conjugate gradients stop when a step changes the carried force by less
#: than ``solver.tolerance`` times this (``cg_tolerance``).
CG_TOLERANCE_FACTOR = 100.0


def cg_tolerance(tolerance: float) -> float:
    """The relative change of the pressures (area-weighted, over the load) that ends the
    layer's iteration, for the request's ``solver.tolerance`` (seed eq. 31's, which ends a
    Newton iteration): that times ``CG_TOLERANCE_FACTOR``. Newton converges quadratically,
    so its last step's 1e-6 leaves far less; conjugate gradients converge linearly, a
    step's change bounding what is left to within a small factor. On the typical cycle a
    change of 1e-4 (the default's) leaves every frame's peak within 2.3e-5 of a change of
    1e-6, a thousandth of the layer's distance from the continuum (about 1 %), in 480 steps
    instead of 820 (measured; ``tests/test_layer.py`` holds it). A tighter request
    tightens it alike."""
    return tolerance * CG_TOLERANCE_FACTOR


def layer_compliance(surface: Surface, cartilage: LinearCartilage | NonlinearCartilage) -> LayerCompliance:
    """The layer's compliance over the surface (its factorisations), or an ``InputError``
    naming the field when it cannot be made."""
    c = _linear(cartilage)
    try:
        return LayerCompliance(
            surface.vertices_mm,
            surface.faces,
            surface.areas_mm2,
            c.thickness_mm,
            c.youngs_modulus_mpa,
            c.poisson_ratio,
        )
    except ValueError as error:
        raise InputError.at("cartilage.foundation", str(error)) from None


def solve_layer_frames(
    system: SpringSystem,
    compliance: LayerCompliance,
    forces_n: FloatArray,
    options: SolverOptions,
    progress=None,
    gaps_mm: FloatArray | None = None,
) -> list[Solution]:
    """Each frame on the layer (``stepping.warm_started``, carrying the pressures; the
    first frame, and one after a frame without an equilibrium, from its Winkler springs'
    answer), stopped at ``cg_tolerance``. A frame is reported in the Winkler springs' terms: the layer's compression
    w as the strain −w/h, the contact pressure as the normal stress −p, and the
    relative force residual |R + Σ A p n| / |R| as its one residual. A frame that the
    springs find ``unstable`` is so on the layer (with their message). ``gaps_mm``
    (frames, n): each frame's own gaps."""

    def frame(k: int, force: FloatArray, start: FloatArray | None) -> tuple[Solution, FloatArray | None]:
        frame_system = system if gaps_mm is None else with_gaps(system, gaps_mm[k])
        group = frame_system.groups[0]
        springs = None  # the Winkler springs' answer to this frame, where it was needed
        if start is None:
            springs = solve_linear_unilateral(frame_system, force, options)
            start = np.zeros(len(group.areas_mm2)) if springs.states is None else -springs.states[0].normal_stress
        contact = None
        if springs is None or springs.status != "unstable":
            contact = solve_layer_contact(
                compliance,
                group.normal_rows,
                group.gaps_mm,
                force,
                start,
                cg_tolerance(options.tolerance),
                options.max_iterations,
            )
        if contact is not None and contact.status == "converged":
            p, w = contact.pressure_mpa, contact.deflection_mm
            state = GroupState(
                strain=-w / group.thickness_mm,
                engaged=p > 0.0,
                shear_active=np.zeros(len(p), dtype=bool),
                normal_stress=-p,
                shear_slip=None,
                shear_stress=None,
                energy=0.5 * float(np.sum(group.areas_mm2 * p * w)),
            )
            residual = float(np.linalg.norm(force + (group.areas_mm2 * p) @ group.normal_rows) / np.linalg.norm(force))
            return Solution("converged", None, contact.displacement_mm, (state,), contact.iterations, (residual,)), p
        # The layer presses along the springs' normals on the faces they reach, so it can
        # carry a load only where the springs can: a frame that no position of the head
        # lets the springs carry is unstable on the layer too, for their reason.
        if springs is None:
            springs = solve_linear_unilateral(frame_system, force, options)
        if springs.status == "unstable":
            return Solution("unstable", springs.message, None, None, springs.iterations), None
        assert contact is not None
        return Solution(contact.status, contact.message, None, None, contact.iterations), None

    return warm_started(forces_n, frame, progress, floor=0.0)


class Layer(Foundation):
    name = "layer"
    couples_elements = True

    def check_cartilage(self, cartilage, field: str = "cartilage") -> None:
        _linear(cartilage, field)

    def check(self, surface: Surface, cartilage) -> None:
        """The checks of ``layer_compliance`` without its factorisations."""
        c = _linear(cartilage)
        stiffness, weights = surface_laplacian(surface.vertices_mm, surface.faces)
        try:
            mesh_kernel_fit(stiffness, np.asarray(weights.sum(axis=0)).ravel(), c.thickness_mm, c.poisson_ratio)
        except ValueError as error:
            raise InputError.at("cartilage.foundation", str(error)) from None

    def estimate(self, elements: int, frames: int) -> cost.Estimate:
        return cost.layer(elements, frames)

    def solve_frames(self, system, surface, cartilage, forces_n, options, progress=None, gaps_mm=None):
        compliance = _kept_compliance(surface, cartilage)
        return solve_layer_frames(system, compliance, forces_n, options, progress, gaps_mm)


#: The last compliance made, with the faces and areas it was made on (held, so that
#: they cannot be another surface's by a reused id).
_last: dict = {}


def _kept_compliance(surface: Surface, cartilage) -> LayerCompliance:
    """``layer_compliance``, made once for the variants of a correction: a corrected
    socket is the same mesh turned (``hip.correction.corrected`` keeps its faces and
    areas, the same arrays), and the layer's compliance does not change when it turns
    (its Laplacian, areas and distances to the rim are a rotation's invariants; the
    turned mesh's differ by round-off). So a study's grid over the correction makes it
    once, not once a variant (about 70 ms each on the typical hip)."""
    key = (cartilage.thickness_mm, cartilage.youngs_modulus_mpa, cartilage.poisson_ratio)
    edges = _edge_lengths(surface)
    same = _last.get("faces") is surface.faces and _last.get("areas") is surface.areas_mm2 and _last["key"] == key
    # and turned, not bent: every edge as long as it was (a caller may move vertices itself)
    if same and np.allclose(edges, _last["edges"], rtol=1e-12, atol=0.0):
        return _last["compliance"]
    compliance = layer_compliance(surface, cartilage)
    _last.update(faces=surface.faces, areas=surface.areas_mm2, key=key, edges=edges, compliance=compliance)
    return compliance


def _edge_lengths(surface: Surface) -> FloatArray:
    """(n, 3) mm: each face's three edge lengths."""
    corners = surface.vertices_mm[surface.faces]
    return np.linalg.norm(corners - np.roll(corners, 1, axis=1), axis=2)


LAYER = Layer()
