"""Springs between rigid bodies: their state, energy, forces and tangent stiffness.

Springs come in groups, one group per interface (two bodies, one law, one behaviour), so
that every computation is a batch over a group's arrays; the only Python loop is over
the few interfaces of a model. For spring ``i`` of a group joining body A (first) to
body B (second), with normal ``n_i`` pointing from A to B:

* normal relative displacement ``δ_i = n_iᵀ B_i u`` (eq. 20–22), opening when positive;
* strain ``ε_i = (δ_i + g_i) / h`` for compression-only springs with initial gap
  ``g_i`` (the spring engages once the gap has closed, ε ≤ 0), ``ε_i = (δ_i − g_i) / h``
  for tension-only springs with slack ``g_i`` (engaged when ε ≥ 0), ``ε_i = δ_i / h``
  for bilateral springs (always engaged). A negative gap is an interference fit;
* normal force ``ΔS_i σ(ε_i)`` along ``n_i`` and energy ``ΔS_i h w(ε_i)`` (eq. 19 with
  the thickness restored, see ``laws``);
* shear ``τ_i = k_s δ_s`` on the tangential relative displacement (eq. 5, 12), acting
  while the normal spring is engaged (``shear_mode="in_contact"``: friction-free
  separation breaks the shear spring too) or always (``"always"``).

The tangent stiffness is eq. 26–29 with ``c_i = ΔS_i σ'(ε_i) / h`` over engaged springs
plus ``ΔS_i k_s`` on the tangent rows of active shear springs.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

import numpy as np
from numpy.typing import NDArray

from .kinematics import displacement_rows, tangent_basis
from .laws import CartilageLaw

FloatArray = NDArray[np.float64]
IntArray = NDArray[np.intp]
BoolArray = NDArray[np.bool_]

Behaviour = Literal["compression_only", "tension_only", "bilateral"]
ShearMode = Literal["in_contact", "always"]


@dataclass(frozen=True, eq=False)
class SpringGroup:
    """The springs of one interface, as flat arrays (n springs, m local DOF columns).

    Attributes
    ----------
    columns : (m,) int, indices of the local columns in the model's free DOF vector
    normal_rows : (n, m) float, ``n_iᵀ B_i`` restricted to free DOFs (eq. 22); stored
        column-major, so that its transpose is contiguous for the BLAS products
    tangent_rows : (n, t, m) float or None (t = 1 in 2D, 2 in 3D); None without shear
    areas_mm2 : (n,) float, mm², tributary area ΔS_i
    gaps_mm : (n,) float, mm, initial gap (slack for tension-only springs)
    thickness_mm : float, mm, the spring's length h (1 when a stiffness is given directly)
    law : CartilageLaw, σ(ε) of the normal springs
    behaviour : compression_only | tension_only | bilateral
    shear_stiffness : float, N/mm³ per unit area
    shear_mode : in_contact | always
    """

    columns: IntArray
    normal_rows: FloatArray
    tangent_rows: FloatArray | None
    areas_mm2: FloatArray
    gaps_mm: FloatArray
    thickness_mm: float
    law: CartilageLaw
    behaviour: Behaviour
    shear_stiffness: float
    shear_mode: ShearMode

    @property
    def size(self) -> int:
        return len(self.areas_mm2)


def make_group(
    *,
    points: FloatArray,
    normals: FloatArray,
    areas_mm2: FloatArray,
    gaps_mm: FloatArray,
    first_centroid: FloatArray,
    second_centroid: FloatArray,
    first_columns: IntArray | None,
    second_columns: IntArray | None,
    law: CartilageLaw,
    thickness_mm: float,
    behaviour: Behaviour,
    shear_stiffness: float = 0.0,
    shear_mode: ShearMode = "in_contact",
) -> SpringGroup:
    """Build a group's rows from its geometry.

    Parameters
    ----------
    points : (n, d) float, mm; normals : (n, d) float, unit, from first body to second
    first_columns, second_columns : (k,) int free-DOF indices of each body, or None when
        that body is fixed (its columns are dropped: it does not move).
    """
    blocks: list[FloatArray] = []
    tangent_blocks: list[FloatArray] = []
    columns: list[IntArray] = []
    tangents = tangent_basis(normals) if shear_stiffness > 0 else None
    for sign, centroid, cols in ((-1.0, first_centroid, first_columns), (1.0, second_centroid, second_columns)):
        if cols is None:
            continue
        blocks.append(sign * displacement_rows(points, normals, centroid))
        if tangents is not None:
            per_tangent = [
                sign * displacement_rows(points, tangents[:, k, :], centroid) for k in range(tangents.shape[1])
            ]
            tangent_blocks.append(np.stack(per_tangent, axis=1))
        columns.append(np.asarray(cols, dtype=np.intp))
    return SpringGroup(
        columns=np.concatenate(columns),
        normal_rows=np.asfortranarray(np.concatenate(blocks, axis=1)),
        tangent_rows=None if tangents is None else np.concatenate(tangent_blocks, axis=2),
        areas_mm2=np.asarray(areas_mm2, dtype=np.float64),
        gaps_mm=np.asarray(gaps_mm, dtype=np.float64),
        thickness_mm=float(thickness_mm),
        law=law,
        behaviour=behaviour,
        shear_stiffness=float(shear_stiffness),
        shear_mode=shear_mode,
    )


@dataclass(frozen=True, eq=False)
class GroupState:
    """A group's springs at one displacement: strain, which are engaged, stresses.

    strain : (n,) dimensionless; engaged : (n,) bool (normal spring carries load);
    shear_active : (n,) bool; normal_stress : (n,) MPa, tension positive (σ);
    shear_slip : (n, t) mm or None; shear_stress : (n, t) MPa or None.
    """

    strain: FloatArray
    engaged: BoolArray
    shear_active: BoolArray
    normal_stress: FloatArray
    shear_slip: FloatArray | None
    shear_stress: FloatArray | None
    energy: float


def group_strain(group: SpringGroup, u_local: FloatArray) -> tuple[FloatArray, BoolArray]:
    """Strain ``ε`` (n,) and engaged mask (n,) of a group's normal springs (eq. 22)."""
    opening = group.normal_rows @ u_local
    h = group.thickness_mm
    if group.behaviour == "compression_only":
        strain = (opening + group.gaps_mm) / h
        return strain, strain <= 0.0
    if group.behaviour == "tension_only":
        strain = (opening - group.gaps_mm) / h
        return strain, strain >= 0.0
    strain = opening / h
    return strain, np.ones(len(strain), dtype=bool)


def group_state(group: SpringGroup, u: FloatArray, shear_active: BoolArray | None = None) -> GroupState:
    """Evaluate a group at the free-DOF displacement ``u`` (mm, rad).

    ``shear_active`` holds the shear springs' mask fixed (the solver keeps it fixed during
    a line search so that the energy it searches is continuous); by default it follows
    the normal springs' state (``in_contact``) or is all True (``always``).
    """
    u_local = u[group.columns]
    strain, engaged = group_strain(group, u_local)
    if group.law.has_barrier or not np.all(np.isfinite(group.gaps_mm)):
        with np.errstate(invalid="ignore", over="ignore"):
            stress = np.where(engaged, group.law.stress(strain), 0.0)
            energy_density = np.where(engaged, group.law.energy_density(strain), 0.0)
    else:
        stress = np.where(engaged, group.law.stress(strain), 0.0)
        energy_density = np.where(engaged, group.law.energy_density(strain), 0.0)
    energy = float(np.dot(group.areas_mm2, energy_density)) * group.thickness_mm
    if shear_active is None:
        shear_active = engaged if group.shear_mode == "in_contact" else np.ones_like(engaged)
    slip = shear = None
    if group.tangent_rows is not None:
        slip = group.tangent_rows @ u_local
        shear = np.where(shear_active[:, None], group.shear_stiffness * slip, 0.0)
        energy += 0.5 * float(np.sum(group.areas_mm2[:, None] * shear * slip))
    return GroupState(strain, engaged, shear_active, stress, slip, shear, energy)


def group_force(group: SpringGroup, state: GroupState) -> FloatArray:
    """Internal force ∂V/∂u on the group's local columns (eq. 23 without −R): (m,) N, N·mm."""
    with np.errstate(invalid="ignore"):  # a barrier law past its domain gives ±inf, not a warning
        force = group.normal_rows.T @ (group.areas_mm2 * state.normal_stress)  # (m, n) contiguous
    if group.tangent_rows is not None and state.shear_stress is not None:
        force += np.einsum("ntm,nt->m", group.tangent_rows, group.areas_mm2[:, None] * state.shear_stress)
    return force


def group_tangent(group: SpringGroup, state: GroupState) -> FloatArray:
    """Tangent stiffness on the local columns, eq. 26–29: (m, m), N/mm (and N·mm/rad)."""
    with np.errstate(invalid="ignore", over="ignore"):
        c = np.where(state.engaged, group.areas_mm2 * group.law.tangent(state.strain) / group.thickness_mm, 0.0)
    rows_t = group.normal_rows.T  # (m, n), contiguous: the fast layout for this product
    stiffness = (rows_t * c) @ rows_t.T
    if group.tangent_rows is not None:
        cs = np.where(state.shear_active, group.areas_mm2 * group.shear_stiffness, 0.0)
        t_rows = group.tangent_rows
        stiffness += np.einsum("ntm,n,ntk->mk", t_rows, cs, t_rows, optimize=True)
    return stiffness
