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

    interface = request["interfaces"][0]
    points = np.asarray(interface["points_mm"], dtype=np.float64)
    normals = np.asarray(interface["normals"], dtype=np.float64)
    areas = np.asarray(interface["areas_mm2"], dtype=np.float64)
    k_normal = float(interface["normal"]["stiffness_mpa_per_mm"])
    k_shear = float(interface.get("shear", {}).get("stiffness_mpa_per_mm", 0.0))
    stem = next(b for b in request["bodies"] if not b.get("fixed"))
    centre = np.asarray(stem["centroid_mm"], dtype=np.float64)
    case = request["loads"]["cases"][0]
    force, at = np.asarray(case["force_n"], dtype=np.float64), np.asarray(case["point_mm"], dtype=np.float64)
    arm = at - centre
    load = np.array([force[0], force[1], arm[0] * force[1] - arm[1] * force[0]])

    lateral, medial = _side(points, normals, True), _side(points, normals, False)
    if len(lateral) != len(medial) or len(lateral) + len(medial) != len(points):
        raise ValueError("the twin needs as many springs down the lateral side as up the medial one")
    lat_nodes, med_nodes = _wall_nodes(points[lateral]), _wall_nodes(points[medial])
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
    # With a side plate the cavity is meshed too, for the plate alone: it spans the
    # stem's place and ties the walls together.
    keep = ~cavity if plate_thickness_mm is None else np.ones_like(cavity)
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
    mesh = MeshTri(corners, cells)
    element = ElementVector(ElementTriP2())
    basis = Basis(mesh, element, intorder=4)
    lam, mu = lame_parameters(youngs_modulus_mpa, poisson_ratio)
    bone_basis = basis if in_bone.all() else Basis(mesh, element, intorder=4, elements=np.flatnonzero(in_bone))
    bone = thickness_mm * asm(linear_elasticity(lam, mu), bone_basis)  # plane strain, N/mm
    if plate_thickness_mm is not None:  # a thin plate in plane stress: λ* = 2λμ / (λ + 2μ)
        lam_p, mu_p = lame_parameters(plate_modulus_mpa, plate_poisson_ratio)
        bone = bone + plate_thickness_mm * asm(linear_elasticity(2 * lam_p * mu_p / (lam_p + 2 * mu_p), mu_p), basis)

    # Each spring's bone point: the midpoint node of its cavity edge
    def edge_dofs(column: int, count: int) -> NDArray[np.intp]:
        ends = renumber[index[:count, column]], renumber[index[1 : count + 1, column]]
        lookup = {tuple(sorted(pair)): f for f, pair in enumerate(mesh.facets.T.tolist())}
        facets = np.array([lookup[tuple(sorted(pair))] for pair in zip(*ends, strict=True)])
        return basis.facet_dofs[:, facets].T  # (count, 2): u_x, u_y at each midpoint

    bone_dofs = np.empty((len(points), 2), dtype=np.intp)
    bone_dofs[lateral] = edge_dofs(ACROSS_CORTEX + ACROSS_CAVITY, rows - 1)
    bone_dofs[medial] = edge_dofs(ACROSS_CORTEX, rows - 1)

    fixed = basis.get_dofs(lambda p: np.isclose(p[1], ys[-1])).all()
    free = np.setdiff1d(np.arange(basis.N), fixed)
    column = np.full(basis.N + 3, -1)
    column[free] = np.arange(len(free))
    stem_columns = len(free) + np.arange(3)
    size = len(free) + 3
    tangents = np.stack([-normals[:, 1], normals[:, 0]], axis=1)
    lever = points - centre  # the stem's motion at each spring: u + θ × r
    rigid = np.stack(
        [
            np.stack([np.ones(len(points)), np.zeros(len(points)), -lever[:, 1]], 1),
            np.stack([np.zeros(len(points)), np.ones(len(points)), lever[:, 0]], 1),
        ],
        axis=1,
    )  # (m, 2, 3)

    def spring_rows(direction: FloatArray) -> tuple[FloatArray, NDArray[np.intp]]:
        """(m, 5) coefficients and columns of d·(u_stem − u_bone) for each spring."""
        coefficients = np.concatenate([-direction, np.einsum("mi,mij->mj", direction, rigid)], axis=1)
        columns = np.concatenate([column[bone_dofs], np.tile(stem_columns, (len(points), 1))], axis=1)
        return coefficients, columns

    normal_rows, columns = spring_rows(normals)
    shear_rows, _ = spring_rows(tangents)
    base = sp.block_diag([bone[free][:, free], sp.csr_matrix((3, 3))], format="csr")  # the stem: springs only
    rhs = np.zeros(size)
    rhs[stem_columns] = load
    closed = np.ones(len(points), dtype=bool)
    slipping = np.zeros(len(points), dtype=bool)  # closed springs at their friction limit
    direction = np.ones(len(points))  # the sign of a slipping spring's slip
    passes = 0
    while True:
        passes += 1
        if passes > MAX_PASSES:
            raise RuntimeError(f"the stem twin's contact set did not settle in {MAX_PASSES} passes")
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
        if (
            np.array_equal(now, closed)
            and np.array_equal(now_slipping, slipping)
            and np.array_equal(now_direction, direction)
        ):
            break
        closed, slipping, direction = now, now_slipping, now_direction
    stress = np.where(closed, -k_normal * opening, 0.0)  # compressive, MPa
    spring_force = (stress * areas)[:, None] * normals  # on the stem, along n (away from the bone)
    shear = np.zeros(len(points))
    if k_shear > 0:
        limited = friction * stress * direction if friction is not None else 0.0  # μσ, along the slip
        shear = np.where(closed, np.where(slipping, limited, k_shear * slip), 0.0)
        spring_force -= (shear * areas)[:, None] * tangents
    total = np.array(
        [
            spring_force[:, 0].sum(),
            spring_force[:, 1].sum(),
            np.sum(lever[:, 0] * spring_force[:, 1] - lever[:, 1] * spring_force[:, 0]),
        ]
    )
    zones = {z["name"]: float(np.mean(stress[z["springs"]])) for z in interface.get("zones", [])}
    return StemTwin(
        stress, shear, zones, solution[stem_columns], float(np.linalg.norm(total[:2] + load[:2])), passes, len(free)
    )
