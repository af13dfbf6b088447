"""The seed's Table 1 method for the stem: the 2D stem–bone model as a plane-strain FE.

The rbsm model (``examples/stem_interface_2d.*``) makes both bodies rigid and lets only
its interface springs deform. The seed checked it against finite elements in which the
bone was a continuum and the interface gap elements had the springs' stiffness. This is
that twin:

* the bone: a plane-strain elastic continuum of quadratic triangles (scikit-fem),
  walls ``lateral_wall_mm`` and ``medial_wall_mm`` wide beside the stem, joined below
  its tip by a plug ``distal_mm`` long and fixed along its distal end. The
  out-of-plane thickness is the model's (each spring's area is its 1 mm of height
  times it);
* the stem: rigid, its three motions carrying the load at the head, as in the rbsm
  model. Titanium (110 GPa) against cortical bone (17 GPa) is 6.5 times as stiff; the
  stem's own deformation is what this twin leaves out;
* the interface: the rbsm model's own springs (points, normals, areas, k_d, k_s), each
  tied to the bone at the midpoint node of its cavity edge, compression-only (active
  set), shear only while closed (the rbsm ``in_contact`` mode).

So the two differ only by the bone's elasticity, and the twin becomes the rbsm model as
the bone stiffens (``tests/test_stem_fe.py``: the error falls as 1/E, 1e-6 of the peak
at E = 1e17 MPa). The bone's constants and shape are ASSUMED (the seed gives none):
E = 17 GPa, ν = 0.3, walls from a typical femur's outline (``LATERAL_WALL_MM``,
``MEDIAL_WALL_MM``), a 20 mm plug.

The side plate (seed sec. 4.1, Fig. 5a). In plane strain, the stem's taper is a wedge
between two walls that only the distal plug joins. Under walking's 2.9 kN down the
stem, the wedge opens them: a taper of 6/130 turns the load into tens of kN sideways.
A real femur's tube carries that as hoop stress, and a 2D section cannot. Left free,
the stem sinks until its tip carries everything: zones 5 and 6 then hold 238 and
234 MPa and the other zones nothing. The seed's FE had "a re-enforcing side plate", as
its DEA had cortical walls that "move as a single rigid body". The twin has one too: a
thin plate in plane stress bonded over the whole section, the stem's place included,
so that it ties the walls together across the cavity (``plate_thickness_mm``; ASSUMED
2 mm of steel). With it, the ten zones compare with the seed's Table 1
(``examples/stem_interface_2d.py --fe``).

Shear (k_s > 0) is modelled as in the rbsm model: elastic springs that act only while
their spring is closed. With the bone's own stiffness, that law makes this geometry's
contact set cycle, so the twin raises ``RuntimeError``. The seed's FE limited the shear
by Coulomb friction (μ = 0.05 at K_s = 1000, 0.11 at 2000), and so does the twin when
``friction`` is given: a closed spring sticks (τ = k_s × slip) while that stays within
μσ, and slips at τ = μσ otherwise, a shear row tied to the normal spring's opening (the
matrix is then not symmetric). The friction limit is continuous as a spring opens, and
the sets settle in a few passes. Units: mm, N, MPa.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp
from numpy.typing import NDArray
from scipy.sparse.linalg import splu

FloatArray = NDArray[np.float64]

#: Assumed bone (the seed gives none): cortical bone's modulus and Poisson's ratio.
BONE_MODULUS_MPA = 17_000.0
BONE_POISSON = 0.3
#: The bone's width beside the stem (mm): lateral (at the resection, at the tip) and
#: medial, ASSUMED from a typical adult femur's frontal section: about 55 mm across at
#: the resection level (the greater trochanter laterally, the calcar medially) and a
#: 28 mm diaphysis around the 12 mm stem tip. Linear in height between the two.
LATERAL_WALL_MM = (18.0, 8.0)
MEDIAL_WALL_MM = (8.0, 8.0)
DISTAL_MM = 20.0
#: The side plate (seed sec. 4.1, Fig. 5a: "the FEM with re-enforcing side plate"), ASSUMED
#: 2 mm of stainless steel: the seed gives neither. The zones hardly depend on it (within
#: 1.5 MPa from 0.5 to 50 mm: docs/continuum.md, "The stem"); None leaves it out.
PLATE_THICKNESS_MM = 2.0
PLATE_MODULUS_MPA = 200_000.0
PLATE_POISSON = 0.3
#: The contact set's passes before the twin gives up (``RuntimeError``).
MAX_PASSES = 50
#: Elements across each cortex and across the cavity (the plug below the tip).
ACROSS_CORTEX, ACROSS_CAVITY = 4, 6


@dataclass(frozen=True)
class StemTwin:
    """normal_stress_mpa : (m,) compressive stress of each interface spring, the rbsm
    order ; shear_stress_mpa : (m,) its shear stress, resisting the slip (0 without
    shear) ; zone_means_mpa : {zone name: mean of its springs' normal stresses} ; stem
    motion (u_x, u_y mm, θ rad) ; force_balance_error_n : |Σ spring forces on the stem −
    load| ; iterations : contact-set passes ; dofs : the bone's unknowns."""

    normal_stress_mpa: FloatArray
    shear_stress_mpa: FloatArray
    zone_means_mpa: dict[str, float]
    stem_motion: FloatArray
    force_balance_error_n: float
    iterations: int
    dofs: int


def _side(points: FloatArray, normals: FloatArray, lateral: bool) -> NDArray[np.intp]:
    """The springs of one side, proximal first (their indices into the interface)."""
    on_side = np.flatnonzero(normals[:, 0] < 0) if lateral else np.flatnonzero(normals[:, 0] > 0)
    return on_side[np.argsort(-points[on_side, 1])]


def _wall_nodes(points: FloatArray) -> FloatArray:
    """The interface's nodes (k + 1, 2) between its k springs (segment midpoints, in
    order): midway between neighbours, the two ends extrapolated."""
    inner = 0.5 * (points[1:] + points[:-1])
    return np.vstack([2 * points[0] - inner[0], inner, 2 * points[-1] - inner[-1]])


@dataclass(frozen=True)
class _Springs:
    """The rbsm stem request's one interface and its load case, read for the twin:
    points, normals (m, 2), areas (m,) mm², k_d and k_s (N/mm³), the stem's centroid
    (mm), its load (F_x, F_y N, M N·mm about the centroid), the zones, and the springs of
    each side (``_side``)."""

    points: FloatArray
    normals: FloatArray
    areas: FloatArray
    k_normal: float
    k_shear: float
    centre: FloatArray
    load: FloatArray
    zones: list
    lateral: NDArray[np.intp]
    medial: NDArray[np.intp]


def _springs_of(request: dict) -> _Springs:
    interface = request["interfaces"][0]
    points = np.asarray(interface["points_mm"], dtype=np.float64)
    normals = np.asarray(interface["normals"], dtype=np.float64)
    stem = next(b for b in request["bodies"] if not b.get("fixed"))
    centre = np.asarray(stem["centroid_mm"], dtype=np.float64)
    case = request["loads"]["cases"][0]
    force, at = np.asarray(case["force_n"], dtype=np.float64), np.asarray(case["point_mm"], dtype=np.float64)
    arm = at - centre
    lateral, medial = _side(points, normals, True), _side(points, normals, False)
    if len(lateral) != len(medial) or len(lateral) + len(medial) != len(points):
        raise ValueError("the twin needs as many springs down the lateral side as up the medial one")
    return _Springs(
        points,
        normals,
        np.asarray(interface["areas_mm2"], dtype=np.float64),
        float(interface["normal"]["stiffness_mpa_per_mm"]),
        float(interface.get("shear", {}).get("stiffness_mpa_per_mm", 0.0)),
        centre,
        np.array([force[0], force[1], arm[0] * force[1] - arm[1] * force[0]]),
        interface.get("zones", []),
        lateral,
        medial,
    )


@dataclass(frozen=True)
class _Section:
    """The bone's section as a mesh: ``corners`` (2, N) mm and ``cells`` (3, T), counter-
    clockwise; ``in_bone`` (T,) bone, or the plate's span over the stem's place;
    ``index`` (rows, columns) the grid's node numbers and ``renumber`` them to the mesh's;
    ``rows`` the node rows along the stem; ``bottom_y`` the fixed distal end (mm)."""

    corners: FloatArray
    cells: NDArray[np.intp]
    in_bone: NDArray[np.bool_]
    index: NDArray[np.intp]
    renumber: NDArray[np.intp]
    rows: int
    bottom_y: float


def _section(
    springs: _Springs,
    lateral_wall_mm: tuple[float, float],
    medial_wall_mm: tuple[float, float],
    distal_mm: float,
    plated: bool,
) -> _Section:
    """The walls beside the stem and the plug below its tip, as a structured grid of
    triangles whose cavity edges carry the springs (the cavity meshed too when
    ``plated``: the plate spans the stem's place and ties the walls together)."""
    lat_nodes, med_nodes = _wall_nodes(springs.points[springs.lateral]), _wall_nodes(springs.points[springs.medial])
    rows = len(lat_nodes)  # node rows along the stem, proximal first
    tip_y = min(lat_nodes[-1, 1], med_nodes[-1, 1])
    plug_rows = max(int(np.ceil(distal_mm / 1.0)), 1)
    # Node x per row across: medial cortex | cavity (the plug below the tip) | lateral cortex
    across = np.concatenate(
        [
            np.linspace(-1.0, 0.0, ACROSS_CORTEX + 1)[:-1],
            np.linspace(0.0, 1.0, ACROSS_CAVITY + 1),
            np.linspace(1.0, 2.0, ACROSS_CORTEX + 1)[1:],
        ]
    )
    ys = np.concatenate([lat_nodes[:, 1], tip_y - distal_mm * np.arange(1, plug_rows + 1) / plug_rows])
    x_med = np.concatenate([med_nodes[:, 0], np.full(plug_rows, med_nodes[-1, 0])])
    x_lat = np.concatenate([lat_nodes[:, 0], np.full(plug_rows, lat_nodes[-1, 0])])
    y_med = np.concatenate([med_nodes[:, 1], ys[rows:]])
    s = across[None, :]
    width = (x_lat - x_med)[:, None]
    along = np.clip(ys / tip_y, 0.0, 1.0)[:, None]  # 0 at the resection, 1 at the tip and below
    lateral_wall = lateral_wall_mm[0] + (lateral_wall_mm[1] - lateral_wall_mm[0]) * along
    medial_wall = medial_wall_mm[0] + (medial_wall_mm[1] - medial_wall_mm[0]) * along
    x = np.where(
        s < 0,
        x_med[:, None] + s * medial_wall,
        np.where(s > 1, x_lat[:, None] + (s - 1) * lateral_wall, x_med[:, None] + s * width),
    )
    # rows follow each wall's own heights (the medial and lateral nodes need not align)
    y = np.where(s <= 0.5, y_med[:, None], ys[:, None]) * np.ones_like(s)
    n_rows, n_cols = x.shape
    index = np.arange(n_rows * n_cols).reshape(n_rows, n_cols)
    a, b, c, d = index[:-1, :-1], index[:-1, 1:], index[1:, :-1], index[1:, 1:]
    cavity = np.zeros((n_rows - 1, n_cols - 1), dtype=bool)
    cavity[: rows - 1, ACROSS_CORTEX : ACROSS_CORTEX + ACROSS_CAVITY] = True  # the stem's place
    keep = np.ones_like(cavity) if plated else ~cavity
    triangles = np.concatenate([np.stack([a[keep], b[keep], d[keep]]), np.stack([a[keep], d[keep], c[keep]])], axis=1)
    in_bone = np.tile(~cavity[keep], 2)  # per triangle: bone (True) or the plate's span over the cavity
    used = np.unique(triangles)
    renumber = np.full(n_rows * n_cols, -1)
    renumber[used] = np.arange(len(used))
    corners = np.stack([x.ravel()[used], y.ravel()[used]])
    cells = renumber[triangles]
    e1, e2 = corners[:, cells[1]] - corners[:, cells[0]], corners[:, cells[2]] - corners[:, cells[0]]
    clockwise = e1[0] * e2[1] - e1[1] * e2[0] < 0  # rows run downward: turn those cells round
    cells[1:, clockwise] = cells[2:0:-1, clockwise]
    return _Section(corners, cells, in_bone, index, renumber, rows, float(ys[-1]))


def _bone_dofs(section: _Section, springs: _Springs, mesh, basis) -> NDArray[np.intp]:
    """(m, 2): each spring's bone point, the midpoint node of its cavity edge (u_x, u_y)."""

    def edge_dofs(column: int, count: int) -> NDArray[np.intp]:
        index, renumber = section.index, section.renumber
        ends = renumber[index[:count, column]], renumber[index[1 : count + 1, column]]
        lookup = {tuple(sorted(pair)): f for f, pair in enumerate(mesh.facets.T.tolist())}
        facets = np.array([lookup[tuple(sorted(pair))] for pair in zip(*ends, strict=True)])
        return basis.facet_dofs[:, facets].T

    dofs = np.empty((len(springs.points), 2), dtype=np.intp)
    dofs[springs.lateral] = edge_dofs(ACROSS_CORTEX + ACROSS_CAVITY, section.rows - 1)
    dofs[springs.medial] = edge_dofs(ACROSS_CORTEX, section.rows - 1)
    return dofs


def _settle_contact(
    base: sp.csr_matrix,
    rhs: FloatArray,
    rows: tuple[FloatArray, FloatArray],
    columns: NDArray[np.intp],
    springs: _Springs,
    friction: float | None,
) -> tuple[FloatArray, NDArray[np.bool_], NDArray[np.bool_], FloatArray, int]:
    """The active set: solve with the closed springs (sticking or slipping), update which
    are closed and which slip, until neither changes. ``rows``: each spring's (m, 5)
    coefficients of its opening and its slip. Returns the solution, closed, slipping,
    each slipping spring's slip sign, and the passes."""
    normal_rows, shear_rows = rows
    size = len(rhs)
    k_normal, k_shear, areas = springs.k_normal, springs.k_shear, springs.areas
    closed = np.ones(len(areas), dtype=bool)
    slipping = np.zeros(len(areas), dtype=bool)  # closed springs at their friction limit
    direction = np.ones(len(areas))  # the sign of a slipping spring's slip
    for passes in range(1, MAX_PASSES + 1):
        # (rows, columns' coefficients, weight): symmetric springs, and friction's τ = μσ,
        # whose shear row takes the normal spring's opening (not symmetric)
        terms = [(normal_rows, normal_rows, np.where(closed, k_normal * areas, 0.0))]
        if k_shear > 0:
            terms.append((shear_rows, shear_rows, np.where(closed & ~slipping, k_shear * areas, 0.0)))
        if friction is not None:
            terms.append((shear_rows, normal_rows, np.where(slipping, -friction * k_normal * direction * areas, 0.0)))
        blocks = [
            sp.coo_matrix(
                (
                    (w[:, None, None] * r[:, :, None] * c[:, None, :]).ravel(),
                    (np.repeat(columns, 5, axis=1).ravel(), np.tile(columns, (1, 5)).ravel()),
                ),
                shape=(size, size),
            )
            for r, c, w in terms
        ]
        solution = splu((base + sum(blocks)).tocsc()).solve(rhs)
        opening = np.einsum("mk,mk->m", normal_rows, solution[columns])
        slip = np.einsum("mk,mk->m", shear_rows, solution[columns])
        now = opening < 0.0  # the stem moves into the bone: the spring closes
        now_slipping = np.zeros_like(now)
        if friction is not None:  # the elastic shear would exceed μσ: the spring slips
            now_slipping = now & (k_shear * np.abs(slip) > friction * k_normal * -opening)
        now_direction = np.where(now_slipping, np.sign(slip), direction)
        settled = (
            np.array_equal(now, closed)
            and np.array_equal(now_slipping, slipping)
            and np.array_equal(now_direction, direction)
        )
        if settled:
            return solution, closed, slipping, direction, passes
        closed, slipping, direction = now, now_slipping, now_direction
    raise RuntimeError(f"the stem twin's contact set did not settle in {MAX_PASSES} passes")


def stem_twin(
    request: dict,
    youngs_modulus_mpa: float = BONE_MODULUS_MPA,
    poisson_ratio: float = BONE_POISSON,
    lateral_wall_mm: tuple[float, float] = LATERAL_WALL_MM,
    medial_wall_mm: tuple[float, float] = MEDIAL_WALL_MM,
    distal_mm: float = DISTAL_MM,
    thickness_mm: float = 10.0,
    plate_thickness_mm: float | None = PLATE_THICKNESS_MM,
    plate_modulus_mpa: float = PLATE_MODULUS_MPA,
    plate_poisson_ratio: float = PLATE_POISSON,
    friction: float | None = None,
) -> StemTwin:
    """Solve the twin of the rbsm stem request (``examples/stem_interface_2d.py``'s
    ``stem_request``: two bodies, the femur fixed, one interface whose springs run down
    the lateral side and up the medial one, one load case on the stem).

    plate_thickness_mm : the side plate (None: none) ; friction : μ of Coulomb's limit on
    the shear springs (None: elastic shear while closed, as the rbsm model has it)."""
    from skfem import Basis, ElementTriP2, ElementVector, MeshTri, asm
    from skfem.models.elasticity import lame_parameters, linear_elasticity

    springs = _springs_of(request)
    section = _section(springs, lateral_wall_mm, medial_wall_mm, distal_mm, plate_thickness_mm is not None)
    mesh = MeshTri(section.corners, section.cells)
    element = ElementVector(ElementTriP2())
    basis = Basis(mesh, element, intorder=4)
    lam, mu = lame_parameters(youngs_modulus_mpa, poisson_ratio)
    in_bone = section.in_bone
    bone_basis = basis if in_bone.all() else Basis(mesh, element, intorder=4, elements=np.flatnonzero(in_bone))
    bone = thickness_mm * asm(linear_elasticity(lam, mu), bone_basis)  # plane strain, N/mm
    if plate_thickness_mm is not None:  # a thin plate in plane stress: λ* = 2λμ / (λ + 2μ)
        lam_p, mu_p = lame_parameters(plate_modulus_mpa, plate_poisson_ratio)
        bone = bone + plate_thickness_mm * asm(linear_elasticity(2 * lam_p * mu_p / (lam_p + 2 * mu_p), mu_p), basis)

    fixed = basis.get_dofs(lambda p: np.isclose(p[1], section.bottom_y)).all()
    free = np.setdiff1d(np.arange(basis.N), fixed)
    column = np.full(basis.N + 3, -1)
    column[free] = np.arange(len(free))
    stem_columns = len(free) + np.arange(3)
    m = len(springs.points)
    tangents = np.stack([-springs.normals[:, 1], springs.normals[:, 0]], axis=1)
    lever = springs.points - springs.centre  # the stem's motion at each spring: u + θ × r
    rigid = np.stack(
        [np.stack([np.ones(m), np.zeros(m), -lever[:, 1]], 1), np.stack([np.zeros(m), np.ones(m), lever[:, 0]], 1)],
        axis=1,
    )  # (m, 2, 3)
    # each spring's d·(u_stem − u_bone): (m, 5) coefficients on its bone point and the stem
    columns = np.concatenate([column[_bone_dofs(section, springs, mesh, basis)], np.tile(stem_columns, (m, 1))], axis=1)
    normal_rows, shear_rows = (
        np.concatenate([-d, np.einsum("mi,mij->mj", d, rigid)], axis=1) for d in (springs.normals, tangents)
    )
    base = sp.block_diag([bone[free][:, free], sp.csr_matrix((3, 3))], format="csr")  # the stem: springs only
    rhs = np.zeros(len(free) + 3)
    rhs[stem_columns] = springs.load
    solution, closed, slipping, direction, passes = _settle_contact(
        base, rhs, (normal_rows, shear_rows), columns, springs, friction
    )
    opening = np.einsum("mk,mk->m", normal_rows, solution[columns])
    slip = np.einsum("mk,mk->m", shear_rows, solution[columns])
    stress = np.where(closed, -springs.k_normal * opening, 0.0)  # compressive, MPa
    spring_force = (stress * springs.areas)[:, None] * springs.normals  # on the stem, along n (away from the bone)
    shear = np.zeros(m)
    if springs.k_shear > 0:
        limited = friction * stress * direction if friction is not None else 0.0  # μσ, along the slip
        shear = np.where(closed, np.where(slipping, limited, springs.k_shear * slip), 0.0)
        spring_force -= (shear * springs.areas)[:, None] * tangents
    total = spring_force.sum(axis=0)
    zones = {z["name"]: float(np.mean(stress[z["springs"]])) for z in springs.zones}
    return StemTwin(
        stress,
        shear,
        zones,
        solution[stem_columns],
        float(np.linalg.norm(total + springs.load[:2])),
        passes,
        len(free),
    )
