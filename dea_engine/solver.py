"""Equilibrium of rigid bodies on springs: Newton–Raphson with contact-area iteration.

Solves ``g(u) = ∂V/∂u − R = 0`` (seed eq. 23) for the free DOFs ``u`` by Newton–Raphson
with the closed-form tangent (eq. 26–30), where the contact area is iterated as the seed
describes: at each iterate the springs in contact are those closed at that
displacement, so springs that open are dropped and springs that close are taken back.
Because every law is monotone and unilateral springs carry no force when open, the total
energy ``Π(u) = V(u) − Rᵀu`` is convex and continuously differentiable, and its minimum
is the equilibrium. That gives the solver three safeguards the seed does not spell out:

* a back-tracking (Armijo) line search on ``Π`` so that no step makes things worse (it
  also keeps the ``exact`` and ``log`` laws inside their domain ε > −1);
* directions that no engaged spring resists (a sphere spinning in a congruent socket,
  or a body not yet in contact across an initial gap) are found from the eigenvalues of
  the scaled tangent. Where the load has no component along them they are left
  untouched (the minimum-norm solution); where it has, the bodies travel along them
  until springs engage, found by a one-dimensional root search on ``dΠ/dt``;
* if no spring ever engages along such a direction the energy is unbounded below: the
  springs cannot carry the load (a mechanism, or a load pulling the bodies apart), and
  the result is ``unstable``.

Convergence: the contact set is unchanged by the last step, the seed's rule (eq. 31)
holds for the Newton step at the current iterate, ``‖Δu‖ / ‖u‖ < tolerance``, and the
force residual ``‖g‖`` is below ``tolerance × ‖R‖``. Rotations enter the norms
multiplied by the model's length scale, so every norm is in mm (or N).
"""

from __future__ import annotations

import weakref
from dataclasses import dataclass, field
from typing import Literal

import numpy as np
from numpy.typing import NDArray
from scipy.optimize import brentq

from . import constants
from .springs import GroupState, SpringGroup, group_force, group_state, group_tangent

FloatArray = NDArray[np.float64]
Status = Literal["converged", "not_converged", "unstable"]


@dataclass(frozen=True, eq=False)
class SpringSystem:
    """All springs of a model over its free DOFs.

    groups : the interfaces' spring groups
    dof_count : number of free DOFs (3 or 6 per free body)
    rotation_dofs : (dof_count,) bool, True where the DOF is a rotation (rad)
    length_scale_mm : the model's size, mm; rotations are scaled by it in every norm
    dof_labels : a name per DOF for messages, e.g. ``"block u_x"``
    """

    groups: tuple[SpringGroup, ...]
    dof_count: int
    rotation_dofs: NDArray[np.bool_]
    length_scale_mm: float
    dof_labels: tuple[str, ...] = ()

    def __post_init__(self) -> None:
        if np.shape(self.rotation_dofs) != (self.dof_count,):
            raise ValueError(f"rotation_dofs must have shape ({self.dof_count},), got {np.shape(self.rotation_dofs)}")
        if self.dof_labels and len(self.dof_labels) != self.dof_count:
            raise ValueError(f"dof_labels has {len(self.dof_labels)} names for {self.dof_count} DOFs")
        for k, g in enumerate(self.groups):
            if g.columns.size and (g.columns.min() < 0 or g.columns.max() >= self.dof_count):
                raise ValueError(f"group {k} has columns outside 0..{self.dof_count - 1}: {g.columns.tolist()}")
        if not (np.isfinite(self.length_scale_mm) and self.length_scale_mm > 0):
            raise ValueError(f"length_scale_mm must be finite and > 0, got {self.length_scale_mm}")

    @property
    def dof_scale(self) -> FloatArray:
        """``u = S v``: v is in mm for every DOF (rotations times the length scale)."""
        return np.where(self.rotation_dofs, 1.0 / self.length_scale_mm, 1.0)

    @property
    def has_preload(self) -> bool:
        """True when some spring is compressed or stretched at u = 0 (a negative gap)."""
        return any(bool(np.any(g.gaps_mm < 0)) for g in self.groups)

    @property
    def tangent_is_constant(self) -> bool:
        """True when the tangent depends on the contact set only (every law linear)."""
        return all(g.law.is_linear for g in self.groups)

    @property
    def has_shear(self) -> bool:
        return any(g.tangent_rows is not None for g in self.groups)


@dataclass(frozen=True)
class SolverOptions:
    """tolerance : eq. 31 and relative force residual; max_iterations : Newton steps."""

    tolerance: float = constants.DEFAULT_TOLERANCE
    max_iterations: int = constants.DEFAULT_MAX_ITERATIONS


@dataclass(frozen=True, eq=False)
class Solution:
    """What the solver did.

    status : converged | not_converged | unstable
    message : why, when not converged (None otherwise)
    displacement : (dof_count,) mm and rad, or None unless converged
    states : each group's state at the solution (None unless converged)
    iterations : Newton steps taken (travel steps across gaps included)
    residuals : relative force residual ‖g‖/‖R‖ at each iterate
    step_ratios : the eq. 31 ratio ‖Δu‖/‖u‖ of each Newton step
    contact_changes : how many iterates changed the contact set
    """

    status: Status
    message: str | None
    displacement: FloatArray | None
    states: tuple[GroupState, ...] | None
    iterations: int
    residuals: tuple[float, ...] = field(default=())
    step_ratios: tuple[float, ...] = field(default=())
    contact_changes: int = 0


@dataclass(frozen=True, eq=False)
class _Iterate:
    u: FloatArray
    states: tuple[GroupState, ...]
    force: FloatArray  # internal ∂V/∂u

    def energy(self, load: FloatArray) -> float:
        return sum(s.energy for s in self.states) - float(load @ self.u)


def evaluate(
    system: SpringSystem,
    u: FloatArray,
    shear_masks: tuple[NDArray[np.bool_], ...] | None = None,
    with_force: bool = True,
) -> _Iterate:
    """Every group's state and (unless ``with_force`` is False: a line-search trial only
    needs the energy) the internal force at ``u`` (dof_count,)."""
    states = tuple(
        group_state(g, u, None if shear_masks is None else shear_masks[k]) for k, g in enumerate(system.groups)
    )
    if not with_force:
        return _Iterate(u, states, np.zeros(system.dof_count))
    return _Iterate(u, states, internal_force(system, states))


def internal_force(system: SpringSystem, states: tuple[GroupState, ...]) -> FloatArray:
    """The internal force ∂V/∂u (eq. 23), (dof_count,) N and N·mm: every group's spring
    forces gathered onto its bodies' DOFs. The one place forces are assembled."""
    force = np.zeros(system.dof_count)
    for g, state in zip(system.groups, states, strict=True):
        force[g.columns] += group_force(g, state)  # a group's columns are distinct
    return force


def tangent_stiffness(system: SpringSystem, it: _Iterate) -> FloatArray:
    """The assembled tangent ``K(u)``, eq. 27: (dof_count, dof_count)."""
    stiffness = np.zeros((system.dof_count, system.dof_count))
    for g, s in zip(system.groups, it.states, strict=True):
        stiffness[np.ix_(g.columns, g.columns)] += group_tangent(g, s)
    return stiffness


def _checked_vector(name: str, value: object, system: SpringSystem) -> FloatArray:
    """``value`` as a finite (dof_count,) float array, or a ValueError that says what it
    is and what was expected (a researcher scripting the engine sees this, not a
    broadcasting error three calls down)."""
    array = np.asarray(value, dtype=np.float64)
    if array.shape != (system.dof_count,):
        raise ValueError(
            f"{name} must have shape ({system.dof_count},), one entry per free DOF; got shape {array.shape}"
        )
    if not np.all(np.isfinite(array)):
        bad = int(np.argmax(~np.isfinite(array)))
        label = system.dof_labels[bad] if system.dof_labels else f"DOF {bad}"
        raise ValueError(f"{name}[{bad}] ({label}) is {array[bad]}: every entry must be finite")
    return array


def _contact_key(it: _Iterate) -> tuple[bytes, ...]:
    return tuple(np.packbits(s.engaged).tobytes() + np.packbits(s.shear_active).tobytes() for s in it.states)


#: Why a solve ended without an equilibrium (its ``message``).
CAPPED = (
    "no equilibrium within {cap} iterations (relative force residual {r:.3g}, last step ratio {ratio:.3g}, "
    "tolerance {tol:g})"
)
UNCARRIED = (
    "the springs cannot carry the load: along {direction} no spring resists it (a mechanism, or a load that "
    "pulls the bodies apart)"
)
NO_DESCENT = (
    "the line search found no decrease of the energy along the Newton step (relative force residual {r:.3g}, "
    "tolerance {tol:g}): the equilibrium is not reachable from here at this tolerance"
)


def solve(
    system: SpringSystem,
    load: FloatArray,
    options: SolverOptions | None = None,
    start: FloatArray | None = None,
) -> Solution:
    """Find the equilibrium displacement under ``load``.

    Parameters
    ----------
    system : the springs
    load : (dof_count,) generalised load R (eq. 9): N on translations, N·mm on rotations
    options : tolerance and iteration cap
    start : (dof_count,) initial guess, e.g. the previous frame of a cycle; zero by
        default, where touching springs (zero gap) count as engaged, which is the seed's
        "much larger area assumed to initiate the calculation".

    Raises ValueError when ``load`` or ``start`` is not a finite (dof_count,) array.
    """
    options = options or SolverOptions()
    tol = options.tolerance
    scale = system.dof_scale
    load = _checked_vector("load", load, system)
    u = np.zeros(system.dof_count) if start is None else _checked_vector("start", start, system).copy()
    it = evaluate(system, u)
    force_scale = _force_scale(system, load, it, start is not None)

    residuals: list[float] = []
    ratios: list[float] = []
    changes = 0

    def ended(status: Status, message: str) -> Solution:
        """A solve that ends without an equilibrium: its history, no figures."""
        return Solution(status, message, None, None, iterations, tuple(residuals), tuple(ratios), changes)

    previous_key = None
    iterations = 0
    while True:
        residual_vector = scale * (it.force - load)
        residual = float(np.linalg.norm(residual_vector)) / force_scale
        residuals.append(residual)
        key = _contact_key(it)
        if previous_key is not None and key != previous_key:
            changes += 1
        if previous_key is None or key != previous_key or not system.tangent_is_constant:
            # With linear laws the tangent changes only with the contact set: reuse it.
            stiffness = scale[:, None] * tangent_stiffness(system, it) * scale[None, :]
            eigenvalues, eigenvectors = np.linalg.eigh(stiffness)
        newton_step, unresisted, unresisted_load = _split(eigenvalues, eigenvectors, residual_vector, force_scale)
        size = float(np.linalg.norm(it.u / scale))
        step_ratio = float(np.linalg.norm(newton_step)) / size if size > 0 else np.inf
        settled = previous_key is None or key == previous_key
        if settled and _converged(residual, unresisted_load, step_ratio, tol):
            return Solution("converged", None, it.u, it.states, iterations, tuple(residuals), tuple(ratios), changes)
        if iterations >= options.max_iterations:
            ratio = ratios[-1] if ratios else float("nan")
            return ended("not_converged", CAPPED.format(cap=options.max_iterations, r=residual, ratio=ratio, tol=tol))
        iterations += 1
        previous_key = key
        if unresisted_load > tol:
            direction = scale * unresisted
            travelled = _travel_until_resisted(system, it, load, direction)
            if travelled is None:
                return ended("unstable", UNCARRIED.format(direction=_describe_direction(system, direction)))
            it = travelled
            continue
        searched = _line_search(system, it, load, scale * newton_step)
        if searched is None:  # the same step would be tried again and again: say so now
            return ended("not_converged", NO_DESCENT.format(r=residual, tol=tol))
        it, ratio = searched
        ratios.append(ratio)


def _converged(residual: float, unresisted_load: float, step_ratio: float, tol: float) -> bool:
    """Seed eq. 30–31 on a settled contact set: the relative force residual and the load
    no spring resists within ``tol``, and the Newton step's ratio ‖Δu‖/‖u‖ too (or
    nothing left to do: a zero residual)."""
    return unresisted_load <= tol and residual <= tol and (step_ratio < tol or residual == 0.0)


def _force_scale(system: SpringSystem, load: FloatArray, it: _Iterate, started: bool) -> float:
    """The scale of the relative residual: ‖R‖ (scaled dofs), or the preload's force at
    zero displacement where that is larger; 1 N with neither (the residual absolute)."""
    scale = system.dof_scale
    force_scale = float(np.linalg.norm(scale * load))
    if system.has_preload:
        preload = evaluate(system, np.zeros(system.dof_count)).force if started else it.force
        force_scale = max(force_scale, float(np.linalg.norm(scale * preload)))
    return force_scale if force_scale > 0.0 else 1.0


def _split(
    eigenvalues: FloatArray, eigenvectors: FloatArray, residual: FloatArray, force_scale: float
) -> tuple[FloatArray, FloatArray, float]:
    """The residual g on the tangent's eigenvectors (eq. 24, scaled dofs): the Newton step
    −K⁺g on the modes the springs resist (eigenvalue above ``NULL_STIFFNESS_RATIO`` of
    the largest), and on the others the unresisted part of −g and its size relative to
    ``force_scale``. Returns (newton step, unresisted direction, unresisted load)."""
    top = max(float(eigenvalues[-1]), 0.0)
    resisted = eigenvalues > constants.NULL_STIFFNESS_RATIO * top if top > 0 else eigenvalues > np.inf
    coefficients = eigenvectors.T @ residual
    unresisted_load = float(np.linalg.norm(coefficients[~resisted])) / force_scale
    newton_step = -(eigenvectors[:, resisted] @ (coefficients[resisted] / eigenvalues[resisted]))
    unresisted = -(eigenvectors[:, ~resisted] @ coefficients[~resisted])
    return newton_step, unresisted, unresisted_load


def _line_search(
    system: SpringSystem, it: _Iterate, load: FloatArray, step: FloatArray
) -> tuple[_Iterate, float] | None:
    """Armijo back-tracking on Π along the Newton ``step``; returns the new iterate and
    the eq. 31 ratio of the step taken, or None when no step length decreases Π. The
    shear masks are held fixed meanwhile."""
    masks = tuple(s.shear_active for s in it.states)
    energy = it.energy(load)
    slope = float((it.force - load) @ step)
    alpha = 1.0
    scale = system.dof_scale
    for _ in range(constants.MAX_LINE_SEARCH_HALVINGS):
        trial = evaluate(system, it.u + alpha * step, masks, with_force=False)
        trial_energy = trial.energy(load)
        if np.isfinite(trial_energy) and trial_energy <= energy + constants.ARMIJO_C * alpha * min(slope, 0.0):
            break
        alpha *= 0.5
    else:
        return None
    if system.has_shear:
        new = evaluate(system, trial.u)  # shear masks from the new position's contact
    else:  # without shear the trial's states are the new position's: add their force
        new = _Iterate(trial.u, trial.states, internal_force(system, trial.states))
    size = float(np.linalg.norm(new.u / scale))
    ratio = float(np.linalg.norm(alpha * step / scale)) / size if size > 0 else 0.0
    return new, ratio


def _travel_until_resisted(
    system: SpringSystem, it: _Iterate, load: FloatArray, direction: FloatArray
) -> _Iterate | None:
    """Move from ``it`` along ``direction`` (which no engaged spring resists) to where the
    energy stops falling; None when it never does (no spring engages within
    ``UNRESTRAINED_TRAVEL_FACTOR`` model sizes)."""

    def slope(t: float) -> float:
        value = float((evaluate(system, it.u + t * direction).force - load) @ direction)
        # Past a barrier law's domain (ε <= −1) the energy is +inf: the slope is "up".
        return value if np.isfinite(value) else np.finfo(np.float64).max

    # The first spring to engage along the direction: before it, the slope is constant.
    first = np.inf
    for g, s in zip(system.groups, it.states, strict=True):
        rate = (g.normal_rows @ direction[g.columns]) / g.thickness_mm
        with np.errstate(divide="ignore", invalid="ignore"):
            if g.behaviour == "compression_only":
                t = np.where((~s.engaged) & (rate < 0), s.strain / -rate, np.inf)
            elif g.behaviour == "tension_only":
                t = np.where((~s.engaged) & (rate > 0), -s.strain / rate, np.inf)
            else:
                continue
        if t.size:
            first = min(first, float(np.min(t)))
    length = float(np.linalg.norm(direction / system.dof_scale))
    limit = constants.UNRESTRAINED_TRAVEL_FACTOR * system.length_scale_mm / length
    if not first < limit:
        return None
    low, high = first, max(2.0 * first, first + limit * 1e-9)
    while slope(high) < 0.0:
        low, high = high, 2.0 * high
        if high > limit:
            return None
    t = brentq(slope, low, high, xtol=1e-12 * high, rtol=1e-10)
    return evaluate(system, it.u + t * direction)


def _describe_direction(system: SpringSystem, direction: FloatArray) -> str:
    """Name the dominant DOF of a direction, e.g. ``"block u_x"``."""
    v = direction / system.dof_scale
    k = int(np.argmax(np.abs(v)))
    if system.dof_labels:
        return system.dof_labels[k]
    return f"free DOF {k} ({'a rotation' if system.rotation_dofs[k] else 'a translation'})"


#: The fast path gives up (and the general solver takes over) after this many contact sets.
FAST_PATH_MAX_SETS = 25

#: ``solve_linear_unilateral_many`` works on at most this many (load, spring) values at a
#: time: its (k, n) arrays, 2 MB each, then stay in a core's cache (measured: 7.5 ms for
#: the typical cycle's 90 frames against 9.1 ms as one block of 2.7 MB arrays).
FAST_PATH_BATCH_VALUES = 250_000


def fast_path_applies(system: SpringSystem) -> bool:
    """True for the hip's kind of system: one group of linear compression-only springs
    without shear, over all the DOFs, with finite gaps."""
    if len(system.groups) != 1:
        return False
    group = system.groups[0]
    return bool(
        system.tangent_is_constant
        and not system.has_shear
        and group.behaviour == "compression_only"
        and np.array_equal(group.columns, np.arange(system.dof_count))
        and np.all(np.isfinite(group.gaps_mm))
    )


def solve_linear_unilateral(
    system: SpringSystem,
    load: FloatArray,
    options: SolverOptions | None = None,
    start: FloatArray | None = None,
) -> Solution:
    """The fast path for one group of linear compression-only springs without shear (the
    hip): the classic active-set iteration, exact for a piecewise-linear system.

    With the contact set S fixed, equilibrium is linear, K_S u = R − Σ_S c_i g_i n_i with
    c_i = ΔS_i k (eq. 26–28), so each set is solved directly. The set is then updated
    from the new displacement. When it comes back unchanged, u is the equilibrium: every
    engaged spring is closed and every other one open, and the next Newton step (eq. 31)
    is zero. Anything unusual hands over to ``solve``, which has the safeguards: a
    tangent that is singular in the scaled sense, a set that has not settled after
    ``FAST_PATH_MAX_SETS`` tries, or a system this path does not cover.
    ``tests/test_solver_fast_path.py`` checks it against ``solve``.
    """
    options = options or SolverOptions()
    load = _checked_vector("load", load, system)
    if start is not None:
        start = _checked_vector("start", start, system)
    if fast_path_applies(system):
        (solution,) = solve_linear_unilateral_many(
            system, load[None, :], options, None if start is None else start[None, :]
        )
        if solution is not None:
            return solution
    return solve(system, load, options, start)


def solve_linear_unilateral_many(
    system: SpringSystem,
    loads: FloatArray,
    options: SolverOptions | None = None,
    starts: FloatArray | None = None,
    gaps_mm: FloatArray | None = None,
) -> list[Solution | None]:
    """``solve_linear_unilateral``'s active-set iteration for k loads at once, each with
    its own contact set: loads (k, dof_count) N, starts (k, dof_count) mm or None (all
    from u = 0). The k sets are iterated side by side as (k, n) arrays, so a cycle costs
    a few dozen numpy calls instead of a few dozen per frame. ``gaps_mm`` (k, n), finite:
    each load's own gaps (a head turned with each frame's posture) in place of the
    group's; the gap part of eq. 26–28 is then (S_k ∘ g_k) @ (c n) per load.

    Returns one entry per load: its ``Solution`` where the fast path decided, None where
    it could not (a singular tangent, a set not settled, a residual above tolerance) and
    the caller must hand the load to ``solve``. Only for ``fast_path_applies`` systems.
    """
    options = options or SolverOptions()
    loads = np.atleast_2d(np.asarray(loads, dtype=np.float64))
    group = system.groups[0]
    n = group.normal_rows.shape[0]
    chunk = max(1, FAST_PATH_BATCH_VALUES // max(n, 1))
    if gaps_mm is not None:
        gaps_mm = np.asarray(gaps_mm, dtype=np.float64)
        if gaps_mm.shape != (len(loads), n) or not np.all(np.isfinite(gaps_mm)):
            raise ValueError(f"gaps_mm must be finite, one row of {n} per load: got shape {gaps_mm.shape}")
    out: list[Solution | None] = []
    for first in range(0, len(loads), chunk):
        part = slice(first, first + chunk)
        out += _fast_path_chunk(
            system,
            loads[part],
            options,
            None if starts is None else starts[part],
            None if gaps_mm is None else gaps_mm[part],
        )
    return out


#: Per spring group, what the fast path multiplies by the engaged springs' stiffnesses
#: (``_fast_path_products``), made once a group.
_PRODUCTS: weakref.WeakKeyDictionary[SpringGroup, FloatArray] = weakref.WeakKeyDictionary()


def _fast_path_products(group: SpringGroup) -> FloatArray:
    """Per spring, its c_i n nᵀ (m² columns) beside its c_i g_i n (m columns), with
    c_i = ΔS_i E'/h in N/mm: (n, m² + m). The engaged springs' mask (k, n), as 0 and 1,
    times it gives each load's K_S and Σ_S c_i g_i n_i (eq. 26–28)."""
    if group not in _PRODUCTS:
        rows = group.normal_rows
        n, m = rows.shape
        stiffness = group.areas_mm2 * group.law.modulus_mpa / group.thickness_mm
        outer = (rows[:, :, None] * rows[:, None, :]).reshape(n, m * m)
        _PRODUCTS[group] = stiffness[:, None] * np.concatenate([outer, rows * group.gaps_mm[:, None]], axis=1)
    return _PRODUCTS[group]


def _fast_path_chunk(
    system: SpringSystem,
    loads: FloatArray,
    options: SolverOptions,
    starts: FloatArray | None,
    load_gaps: FloatArray | None = None,
) -> list[Solution | None]:
    """``solve_linear_unilateral_many`` on loads (k, m) whose (k, n) arrays fit in the
    cache (``FAST_PATH_BATCH_VALUES``). The contact sets are kept as 0.0 and 1.0, so that
    they multiply without a copy, and the gaps are added in place. ``load_gaps`` (k, n):
    each load's own gaps instead of the group's."""
    group = system.groups[0]
    rows_t = group.normal_rows.T  # (m, n), contiguous
    m = rows_t.shape[0]
    products = _fast_path_products(group)
    if load_gaps is None:
        gaps = group.gaps_mm if np.any(group.gaps_mm) else None
    else:  # the stiffness-weighted directions c_i n_i, which each load's S_k ∘ g_k multiplies
        products = products[:, : m * m]
        weighted_rows = (group.areas_mm2 * group.law.modulus_mpa / group.thickness_mm)[:, None] * group.normal_rows
    scale = system.dof_scale
    k = len(loads)
    u = np.zeros((k, m)) if starts is None else np.array(starts, dtype=np.float64)
    pending = np.arange(k)

    def gaps_of(which: NDArray[np.int64]) -> FloatArray | None:
        return gaps if load_gaps is None else load_gaps[which]

    engaged = _engaged(u @ rows_t, gaps_of(pending))  # (k, n), 1.0 where the spring is closed
    solutions: list[Solution | None] = [None] * k
    for attempt in range(1, FAST_PATH_MAX_SETS + 1):
        assembled = engaged @ products  # (p, m² + m), or (p, m²) with each load's gaps
        if load_gaps is not None:
            assembled = np.concatenate([assembled, (engaged * load_gaps[pending]) @ weighted_rows], axis=1)
        tangent = assembled[:, : m * m].reshape(-1, m, m)
        eigenvalues = np.linalg.eigvalsh(scale[:, None] * tangent * scale[None, :])
        # An unresisted direction: the general solver knows what to do.
        regular = (eigenvalues[:, 0] > constants.NULL_STIFFNESS_RATIO * np.maximum(eigenvalues[:, -1], 0.0)) & (
            eigenvalues[:, -1] > 0
        )
        if not regular.all():
            pending, engaged, tangent, assembled = (a[regular] for a in (pending, engaged, tangent, assembled))
            if not len(pending):
                break
        u[pending] = np.linalg.solve(tangent, (loads[pending] - assembled[:, m * m :])[:, :, None])[:, :, 0]
        opening = u[pending] @ rows_t  # (p, n) mm, ε h without the gaps
        now = _engaged(opening, gaps_of(pending))
        settled = np.all(now == engaged, axis=1)
        if settled.any():
            _settle(system, loads, u, opening[settled], now[settled], pending[settled], attempt, options, solutions)
            pending, now = pending[~settled], now[~settled]
        engaged = now
        if not len(pending) or attempt >= options.max_iterations:
            break
    return solutions


def _engaged(opening: FloatArray, gaps: FloatArray | None) -> FloatArray:
    """1.0 where a spring is closed (n·u + g ≤ 0), else 0.0; adds the gaps to ``opening``
    in place (None: every gap is zero)."""
    if gaps is not None:
        opening += gaps
    return np.less_equal(opening, 0.0).astype(np.float64)


def _settle(system, loads, u, opening, engaged, which, attempt, options, solutions) -> None:
    """Fill ``solutions[which]`` for loads whose contact set came back unchanged: their
    states (as ``group_state`` makes them) and the force residual, accepted when it is
    within ``options.tolerance`` (and left None for the general solver otherwise).
    opening (s, n) mm, ε h with the gaps, a copy that becomes the strain; engaged (s, n)."""
    group = system.groups[0]
    scale = system.dof_scale
    strain = opening
    strain /= group.thickness_mm
    stress = group.law.stress(strain)
    stress *= engaged  # open springs carry nothing
    carried = stress * group.areas_mm2  # N
    internal = carried @ group.normal_rows  # (s, m), eq. 23
    # The law is linear (``fast_path_applies``), so each spring's energy is ½ σ ε h ΔS.
    energy = 0.5 * group.thickness_mm * np.einsum("ij,ij->i", carried, strain)
    force_scale = np.linalg.norm(scale * loads[which], axis=1)
    residual = np.linalg.norm(scale * (internal - loads[which]), axis=1) / np.where(force_scale > 0, force_scale, 1.0)
    closed = engaged.astype(bool)
    shear_active = closed if group.shear_mode == "in_contact" else np.ones_like(closed)
    for j, index in enumerate(which.tolist()):  # one Solution per settled load
        if residual[j] <= options.tolerance:
            state = GroupState(strain[j], closed[j], shear_active[j], stress[j], None, None, float(energy[j]))
            solutions[index] = Solution(
                "converged", None, u[index].copy(), (state,), attempt, (float(residual[j]),), (0.0,), attempt - 1
            )
