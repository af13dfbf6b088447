"""Results of the rbsm analysis per the contract: bodies, springs, zones, balance.

The force and moment balance reported here is computed independently of the solver:
from the springs' stresses, areas, points and directions (not from the ``B`` rows the
solver used), summed on every free body against the load it carries.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from . import constants
from .kinematics import cross, point_displacements, tangent_basis
from .model import InterfaceGeometry, RbsmModel
from .solver import Solution
from .springs import GroupState
from .version import __version__

FloatArray = NDArray[np.float64]


def _body_dofs(model: RbsmModel, u: FloatArray, body: int) -> FloatArray:
    cols = model.body_columns[body]
    per_body = 3 if model.dimension == 2 else 6
    return np.zeros(per_body) if cols is None else u[cols]


def spring_traction_vectors(model: RbsmModel, states: tuple[GroupState, ...]) -> list[FloatArray]:
    """Per interface, the force (n, d) in N that each spring exerts on the *first* body
    (the second body feels the opposite): ``ΔS (σ n + Σ τ_k t_k)``, tension positive."""
    out = []
    for face, state in zip(model.interfaces, states, strict=True):
        traction = state.normal_stress[:, None] * face.normals
        if state.shear_stress is not None:
            tangents = tangent_basis(face.normals)
            traction = traction + np.einsum("nt,ntd->nd", state.shear_stress, tangents)
        out.append(face.areas_mm2[:, None] * traction)
    return out


def balance_errors(model: RbsmModel, case: int, forces: list[FloatArray]) -> tuple[float, float]:
    """Largest force (N) and moment (N·mm) imbalance over the free bodies for one case."""
    dim = model.dimension
    worst_force = worst_moment = 0.0
    for body, cols in enumerate(model.body_columns):
        if cols is None:
            continue
        total_force = np.zeros(dim)
        total_moment = np.zeros(1 if dim == 2 else 3)
        for face, f in zip(model.interfaces, forces, strict=True):
            sign = 1.0 if face.first == body else (-1.0 if face.second == body else 0.0)
            if sign == 0.0:
                continue
            total_force += sign * f.sum(axis=0)
            total_moment += sign * cross(face.points_mm - model.centroids_mm[body], f).sum(axis=0)
        if model.load_bodies[case] == body:
            arm = model.load_points_mm[case] - model.centroids_mm[body]
            total_force += model.load_forces_n[case]
            total_moment += cross(arm[None, :], model.load_forces_n[case][None, :])[0] + model.load_moments_nmm[case]
        worst_force = max(worst_force, float(np.linalg.norm(total_force)))
        worst_moment = max(worst_moment, float(np.linalg.norm(total_moment)))
    return worst_force, worst_moment


def _case_result(model: RbsmModel, case: int, solution: Solution) -> dict:
    base = {
        "label": model.load_labels[case],
        "status": solution.status,
        "message": solution.message,
        "iterations": solution.iterations,
        "contact_changes": solution.contact_changes,
        "residuals": list(solution.residuals),
    }
    if solution.status != "converged" or solution.displacement is None or solution.states is None:
        return base | {
            "bodies": None,
            "springs": None,
            "zones": None,
            "force_balance_error_n": None,
            "moment_balance_error_nmm": None,
            "warnings": [],
        }
    u, states = solution.displacement, solution.states
    forces = spring_traction_vectors(model, states)
    springs, zones, warnings = [], {}, []
    for face, state, group in zip(model.interfaces, states, model.system.groups, strict=True):
        interface, face_zones = _interface_result(model, u, face, state)
        springs.append(interface)
        zones |= face_zones
        if (
            face.strain_is_physical
            and group.behaviour != "tension_only"
            and np.any(state.strain[state.engaged] < -constants.LARGE_STRAIN_WARNING)
        ):
            worst = float(-state.strain[state.engaged].min())
            warnings.append(
                f"{face.name}: compressive strain up to {worst:.0%}, beyond the "
                f"{constants.LARGE_STRAIN_WARNING:.0%} where cartilage laws are trusted"
            )
    force_error, moment_error = balance_errors(model, case, forces)
    return base | {
        "bodies": _bodies_result(model, u, forces),
        "springs": springs,
        "zones": zones,
        "force_balance_error_n": force_error,
        "moment_balance_error_nmm": moment_error,
        "warnings": warnings,
    }


def _bodies_result(model: RbsmModel, u: FloatArray, forces: list[FloatArray]) -> dict:
    """Each body's displacement and rotation; a fixed body's reaction, the sum of the
    spring forces on it (``forces``: each interface's (m, dim) tractions x areas)."""
    dim = model.dimension
    bodies = {}
    for b, name in enumerate(model.body_names):
        dofs = _body_dofs(model, u, b)
        entry: dict = {
            "displacement_mm": dofs[:dim].tolist(),
            "rotation_rad": float(dofs[2]) if dim == 2 else dofs[3:].tolist(),
        }
        entry["reaction_force_n"] = None  # a free body has none
        if model.body_columns[b] is None:
            reaction = np.zeros(dim)
            for face, f in zip(model.interfaces, forces, strict=True):
                reaction += f.sum(axis=0) * (1.0 if face.first == b else (-1.0 if face.second == b else 0.0))
            entry["reaction_force_n"] = reaction.tolist()
        bodies[name] = entry
    return bodies


def _interface_result(model: RbsmModel, u: FloatArray, face: InterfaceGeometry, state: GroupState) -> tuple[dict, dict]:
    """One interface's springs (stresses, states, slips) and its zones' figures."""
    dim = model.dimension
    relative = point_displacements(
        _body_dofs(model, u, face.second), face.points_mm, model.centroids_mm[face.second]
    ) - point_displacements(_body_dofs(model, u, face.first), face.points_mm, model.centroids_mm[face.first])
    tangential = relative - np.sum(relative * face.normals, axis=1, keepdims=True) * face.normals
    compression = 0.0 - state.normal_stress  # compression positive; no -0.0 in the JSON
    if state.shear_stress is None:
        shear = np.zeros((len(compression), dim))
    else:
        shear = np.einsum("nt,ntd->nd", state.shear_stress, tangent_basis(face.normals))
    if dim == 2:
        along = tangent_basis(face.normals)[:, 0, :]
        slip_out = np.sum(tangential * along, axis=1).tolist()
        shear_out = np.sum(shear * along, axis=1).tolist()
    else:
        slip_out, shear_out = tangential.tolist(), shear.tolist()
    carrying = state.engaged & (state.normal_stress != 0.0)
    springs = {
        "interface": face.name,
        "normal_stress_mpa": compression.tolist(),
        "shear_stress_mpa": shear_out,
        "state": np.where(carrying, "closed", "open").tolist(),
        "slip_mm": slip_out,
    }
    slip_size = np.linalg.norm(tangential, axis=1)
    zones = {}
    for name, members in face.zones:
        area = face.areas_mm2[members]
        zones[name] = {
            "interface": face.name,
            "mean_normal_stress_mpa": float(np.dot(area, compression[members]) / area.sum()),
            "sum_normal_stress_mpa": float(compression[members].sum()),
            "normal_force_n": float(np.dot(area, compression[members])),
            "max_slip_mm": float(slip_size[members].max()),
            "closed_fraction": float(np.mean(carrying[members])),
        }
    return springs, zones


def rbsm_result(model: RbsmModel, solutions: list[Solution]) -> dict:
    """The contract's rbsm result for all cases."""
    return {
        "analysis": "rbsm",
        "engine_version": __version__,
        "dimension": model.dimension,
        "cases": [_case_result(model, c, s) for c, s in enumerate(solutions)],
    }
