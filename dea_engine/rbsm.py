"""The ``"rbsm"`` analysis: a request's bodies and interfaces as a spring system.

Pipeline: request (dict) -> ``schemas.RbsmRequest`` -> ``build_model`` (arrays, checked,
each problem named by its JSON path) -> ``solver.solve`` per load case ->
``rbsm_results.rbsm_result``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from . import constants
from .errors import FieldProblem, InputError
from .foundations import foundation_of
from .kinematics import dofs_per_body
from .laws import CartilageLaw, cartilage_law, elastic_layer_moduli
from .model import InterfaceGeometry, RbsmModel
from .rbsm_results import rbsm_result
from .schemas import Interface, NormalSprings, RbsmRequest, ShearSprings, parse
from .solver import SolverOptions, SpringSystem, solve
from .springs import SpringGroup, make_group

FloatArray = NDArray[np.float64]
IntArray = NDArray[np.intp]

#: Below this length a normal is taken to be zero (it has no direction).
ZERO_NORMAL_LENGTH = 1e-12


def normal_law(spec: NormalSprings) -> tuple[CartilageLaw, float]:
    """The normal springs' law and thickness h (mm). A stiffness given directly is a
    linear law of modulus k on h = 1 mm, so that σ = k δ."""
    if spec.stiffness_mpa_per_mm is not None:
        return CartilageLaw("linear", spec.stiffness_mpa_per_mm), 1.0
    if spec.cartilage is None:
        e_prime, _ = elastic_layer_moduli(spec.youngs_modulus_mpa, spec.poisson_ratio)  # type: ignore[arg-type]
        return CartilageLaw("linear", e_prime), float(spec.thickness_mm)  # type: ignore[arg-type]
    return cartilage_law(spec.cartilage)


def shear_stiffness(spec: ShearSprings | None) -> float:
    """k_s per unit area, N/mm³ (seed eq. 13: G/h)."""
    if spec is None:
        return 0.0
    if spec.stiffness_mpa_per_mm is not None:
        return spec.stiffness_mpa_per_mm
    _, shear_modulus = elastic_layer_moduli(spec.youngs_modulus_mpa, spec.poisson_ratio)  # type: ignore[arg-type]
    return shear_modulus / spec.thickness_mm  # type: ignore[operator]


def _vectors(values: list[list[float]], dim: int, path: str, problems: list[FieldProblem]) -> FloatArray:
    bad = next((k for k, v in enumerate(values) if len(v) != dim), None)
    if bad is not None:
        problems.append(FieldProblem(f"{path}[{bad}]", f"expected {dim} components, got {len(values[bad])}"))
        return np.zeros((0, dim))
    return np.asarray(values, dtype=np.float64).reshape(len(values), dim)


def count_springs(request: object) -> int:
    """Springs a raw request asks for, counted before validation (to refuse huge ones cheaply)."""
    if not isinstance(request, dict) or not isinstance(request.get("interfaces"), list):
        return 0
    return sum(
        len(i.get("points_mm", ()))
        for i in request["interfaces"]
        if isinstance(i, dict) and isinstance(i.get("points_mm", ()), list)
    )


@dataclass(frozen=True, eq=False)
class _Bodies:
    """The bodies as ``build_model``'s steps need them.

    names : (b,) ; index : name -> position ; centroids_mm : (b, d)
    columns : per body, its free-DOF indices, or None when fixed ; dof_count : free DOFs
    """

    names: tuple[str, ...]
    index: dict[str, int]
    centroids_mm: FloatArray
    columns: tuple[IntArray | None, ...]
    dof_count: int


@dataclass(frozen=True, eq=False)
class _Loads:
    """The load cases as arrays: (cases, dof_count) generalised loads and what made them."""

    generalised: FloatArray
    labels: tuple[str, ...]
    points_mm: FloatArray
    bodies: IntArray
    forces_n: FloatArray
    moments_nmm: FloatArray


def build_model(request: dict) -> RbsmModel:
    """Check an rbsm request and turn it into arrays; raises ``InputError`` naming every
    problem found by its JSON path. The steps: bound the size, parse, bodies and their
    DOFs, each interface's springs, the load cases, the spring system."""
    if isinstance(request, dict) and "cross_check" in request:
        raise InputError.at(
            "cross_check",
            "only hip_contact requests have a finite-element twin (an rbsm model's interfaces are springs "
            "between rigid bodies, with no continuum to compare them with)",
        )
    springs = count_springs(request)
    if springs > constants.MAX_SPRINGS:
        raise InputError.at("interfaces", f"{springs} springs requested; at most {constants.MAX_SPRINGS} are allowed")
    req = parse(RbsmRequest, request)
    assert isinstance(req, RbsmRequest)
    problems: list[FieldProblem] = []
    bodies = _bodies(req, problems)
    zone_names: dict[str, str] = {}
    built = [_interface(i, face, req.dimension, bodies, zone_names, problems) for i, face in enumerate(req.interfaces)]
    loads = _load_cases(req, bodies, problems)
    if problems:
        raise InputError(problems)
    groups = tuple(b[0] for b in built if b is not None)  # every one is built: no problems
    interfaces = tuple(b[1] for b in built if b is not None)
    return RbsmModel(
        req.dimension,
        bodies.names,
        np.array([b.fixed for b in req.bodies]),
        bodies.centroids_mm,
        bodies.columns,
        interfaces,
        _system(req.dimension, bodies, groups, interfaces),
        loads.generalised,
        loads.labels,
        loads.points_mm,
        loads.bodies,
        loads.forces_n,
        loads.moments_nmm,
        SolverOptions(req.solver.tolerance, req.solver.max_iterations),
    )


def _bodies(req: RbsmRequest, problems: list[FieldProblem]) -> _Bodies:
    """Names (unique), centroids and free-DOF columns: 3 (2D) or 6 (3D) per free body."""
    dim, per_body = req.dimension, dofs_per_body(req.dimension)
    names = tuple(b.name for b in req.bodies)
    index: dict[str, int] = {}
    for k, name in enumerate(names):
        if name in index:
            problems.append(FieldProblem(f"bodies[{k}].name", f"duplicate body name {name!r}"))
        index.setdefault(name, k)
    centroids = np.zeros((len(names), dim))
    columns: list[IntArray | None] = []
    next_dof = 0
    for k, body in enumerate(req.bodies):
        if body.centroid_mm is not None:
            if len(body.centroid_mm) != dim:
                problems.append(FieldProblem(f"bodies[{k}].centroid_mm", f"expected {dim} components"))
            else:
                centroids[k] = body.centroid_mm
        elif not body.fixed:
            problems.append(FieldProblem(f"bodies[{k}].centroid_mm", "required for a free body (its DOFs sit there)"))
        if body.fixed:
            columns.append(None)
        else:
            columns.append(np.arange(next_dof, next_dof + per_body))
            next_dof += per_body
    free_count = next_dof // per_body
    if free_count == 0:
        problems.append(FieldProblem("bodies", "every body is fixed: nothing can move"))
    if free_count > constants.MAX_FREE_BODIES:
        problems.append(FieldProblem("bodies", f"{free_count} free bodies; at most {constants.MAX_FREE_BODIES}"))
    return _Bodies(names, index, centroids, tuple(columns), next_dof)


def _interface(
    i: int, face: Interface, dim: int, bodies: _Bodies, zone_names: dict[str, str], problems: list[FieldProblem]
) -> tuple[SpringGroup, InterfaceGeometry] | None:
    """One interface's springs and geometry, or None (with its problems added)."""
    path = f"interfaces[{i}]"
    count_before = len(problems)
    ends = _interface_ends(path, face, bodies, problems)
    points, normals, areas, gaps = _interface_arrays(path, face, dim, problems)
    zones = _zones(path, face, len(face.points_mm), zone_names, problems)
    cartilage = face.normal.cartilage
    if cartilage is not None and foundation_of(cartilage).couples_elements:
        problems.append(
            FieldProblem(
                f"{path}.normal.cartilage.foundation",
                f"foundation '{cartilage.foundation}' couples the elements of an articular surface (hip_contact); "
                "an rbsm interface's springs are independent: use 'winkler'",
            )
        )
    if len(problems) > count_before:
        return None
    law, thickness = normal_law(face.normal)
    group = make_group(
        points=points,
        normals=normals,
        areas_mm2=areas,
        gaps_mm=gaps,
        first_centroid=bodies.centroids_mm[ends[0]],
        second_centroid=bodies.centroids_mm[ends[1]],
        first_columns=bodies.columns[ends[0]],
        second_columns=bodies.columns[ends[1]],
        law=law,
        thickness_mm=thickness,
        behaviour=face.normal.behaviour,
        shear_stiffness=shear_stiffness(face.shear),
        shear_mode=face.shear.mode if face.shear else "in_contact",
    )
    geometry = InterfaceGeometry(
        face.name or f"interface {i}",
        ends[0],
        ends[1],
        points,
        normals,
        areas,
        zones,
        face.normal.stiffness_mpa_per_mm is None,
    )
    return group, geometry


def _interface_ends(path: str, face: Interface, bodies: _Bodies, problems: list[FieldProblem]) -> list[int]:
    """The two bodies' positions (-1 for an unknown name): different, not both fixed."""
    count_before = len(problems)
    ends = []
    for j, body_name in enumerate(face.bodies):
        if body_name not in bodies.index:
            problems.append(
                FieldProblem(f"{path}.bodies[{j}]", f"unknown body {body_name!r}; bodies are {list(bodies.names)}")
            )
        ends.append(bodies.index.get(body_name, -1))
    if len(problems) == count_before:
        if ends[0] == ends[1]:
            problems.append(FieldProblem(f"{path}.bodies", "an interface joins two different bodies"))
        elif bodies.columns[ends[0]] is None and bodies.columns[ends[1]] is None:
            problems.append(FieldProblem(f"{path}.bodies", "both bodies are fixed: these springs can do nothing"))
    return ends


def _interface_arrays(
    path: str, face: Interface, dim: int, problems: list[FieldProblem]
) -> tuple[FloatArray, FloatArray | None, FloatArray, FloatArray]:
    """Points (n, d) mm, unit normals (n, d), areas (n,) mm² > 0 and gaps (n,) mm, their
    lengths agreeing; a bilateral (bonded) spring has no gap."""
    n = len(face.points_mm)
    points = _vectors(face.points_mm, dim, f"{path}.points_mm", problems)
    for field_name, values in (("normals", face.normals), ("areas_mm2", face.areas_mm2), ("gaps_mm", face.gaps_mm)):
        if values is not None and len(values) != n:
            problems.append(FieldProblem(f"{path}.{field_name}", f"has {len(values)} entries but points_mm has {n}"))
    normals = _vectors(face.normals, dim, f"{path}.normals", problems) if len(face.normals) == n else None
    areas = np.asarray(face.areas_mm2, dtype=np.float64)
    gaps = np.zeros(n) if face.gaps_mm is None else np.asarray(face.gaps_mm, dtype=np.float64)
    if len(areas) == n and np.any(areas <= 0):
        k = int(np.argmax(areas <= 0))
        problems.append(FieldProblem(f"{path}.areas_mm2[{k}]", f"must be > 0, got {areas[k]:g}"))
    if normals is not None and len(normals) == n:
        lengths = np.linalg.norm(normals, axis=1)
        if np.any(lengths < ZERO_NORMAL_LENGTH):
            k = int(np.argmax(lengths < ZERO_NORMAL_LENGTH))
            problems.append(FieldProblem(f"{path}.normals[{k}]", "zero length: a normal needs a direction"))
        else:
            normals = normals / lengths[:, None]  # normals are directions; their length is ignored
    if face.normal.behaviour == "bilateral" and len(gaps) == n and np.any(gaps != 0):
        problems.append(FieldProblem(f"{path}.gaps_mm", "a bilateral spring is bonded: its gap must be 0"))
    return points, normals, areas, gaps


def _zones(
    path: str, face: Interface, n: int, zone_names: dict[str, str], problems: list[FieldProblem]
) -> tuple[tuple[str, IntArray], ...]:
    """The interface's named zones (springs that exist; names unique across interfaces)."""
    zones = []
    for z, zone in enumerate(face.zones):
        bad = [s for s in zone.springs if s >= n]
        if bad:
            problems.append(
                FieldProblem(f"{path}.zones[{z}].springs", f"spring {bad[0]} does not exist (the interface has {n})")
            )
        if zone.name in zone_names:
            problems.append(
                FieldProblem(
                    f"{path}.zones[{z}].name", f"zone {zone.name!r} is already defined at {zone_names[zone.name]}"
                )
            )
        zone_names.setdefault(zone.name, f"{path}.zones[{z}]")
        zones.append((zone.name, np.asarray(zone.springs, dtype=np.intp)))
    return tuple(zones)


def _load_cases(req: RbsmRequest, bodies: _Bodies, problems: list[FieldProblem]) -> _Loads:
    """Each case's force and moment on a free body, as a generalised load on its DOFs
    (seed eq. 9): the force, and its moment about the centroid plus the moment given."""
    dim, cases = req.dimension, req.loads.cases
    loads = np.zeros((len(cases), bodies.dof_count))
    points_at = np.zeros((len(cases), dim))
    forces = np.zeros((len(cases), dim))
    moments = np.zeros((len(cases), 1 if dim == 2 else 3))
    load_bodies = np.zeros(len(cases), dtype=np.intp)
    for c, case in enumerate(cases):
        path = f"loads.cases[{c}]"
        b = bodies.index.get(case.body)
        if b is None:
            problems.append(
                FieldProblem(f"{path}.body", f"unknown body {case.body!r}; bodies are {list(bodies.names)}")
            )
            continue
        if bodies.columns[b] is None:
            problems.append(
                FieldProblem(f"{path}.body", f"body {case.body!r} is fixed: a load on it goes straight to its support")
            )
            continue
        if len(case.force_n) != dim:
            problems.append(FieldProblem(f"{path}.force_n", f"expected {dim} components"))
            continue
        centroid = bodies.centroids_mm[b]
        point = centroid if case.point_mm is None else np.asarray(case.point_mm, dtype=np.float64)
        if point.shape != (dim,):
            problems.append(FieldProblem(f"{path}.point_mm", f"expected {dim} components"))
            continue
        moment = np.atleast_1d(np.asarray(case.moment_nmm, dtype=np.float64))
        if dim == 3 and isinstance(case.moment_nmm, float) and case.moment_nmm == 0.0:
            moment = np.zeros(3)
        if moment.shape != ((1,) if dim == 2 else (3,)):
            problems.append(FieldProblem(f"{path}.moment_nmm", "a number in 2D, a 3-vector in 3D"))
            continue
        force = np.asarray(case.force_n, dtype=np.float64)
        arm = point - centroid
        turning = (arm[0] * force[1] - arm[1] * force[0]) if dim == 2 else np.cross(arm, force)
        loads[c, bodies.columns[b]] = np.concatenate([force, np.atleast_1d(turning) + moment])
        points_at[c], forces[c], moments[c], load_bodies[c] = point, force, moment, b
    labels = tuple(case.label for case in cases)
    if len(set(labels)) != len(labels):
        problems.append(FieldProblem("loads.cases", "labels must be unique"))
    return _Loads(loads, labels, points_at, load_bodies, forces, moments)


def _system(
    dim: int, bodies: _Bodies, groups: tuple[SpringGroup, ...], interfaces: tuple[InterfaceGeometry, ...]
) -> SpringSystem:
    """The spring system over the free DOFs, with a name per DOF for messages and the
    model's size (mm) as the scale of rotations."""
    per_body = dofs_per_body(dim)
    rotation = np.tile(np.arange(per_body) >= dim, bodies.dof_count // per_body)
    axis_names = ("u_x", "u_y", "theta") if dim == 2 else ("u_x", "u_y", "u_z", "theta_x", "theta_y", "theta_z")
    labels = tuple(
        f"{bodies.names[k]} {a}" for k in range(len(bodies.names)) if bodies.columns[k] is not None for a in axis_names
    )
    all_points = np.concatenate([g.points_mm for g in interfaces] + [bodies.centroids_mm])
    extent = float(np.linalg.norm(all_points.max(axis=0) - all_points.min(axis=0)))
    return SpringSystem(groups, bodies.dof_count, rotation, extent if extent > 0 else 1.0, labels)


def run(request: dict, progress=None) -> dict:
    """Solve every load case of an rbsm request; the result per the contract.
    ``progress(done, total)`` is called after each case."""

    model = build_model(request)
    solutions = []
    for load in model.loads:
        solutions.append(solve(model.system, load, model.options))
        if progress is not None:
            progress(len(solutions), len(model.loads))
    return rbsm_result(model, solutions)
