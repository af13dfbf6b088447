"""The acetabulum's articular surface, its springs and its regions, from three kinds of input.

Frame: the joint frame, x anterior, y superior, z lateral (mm), origin at the head
centre. A left hip is described in the mirror image, so that lateral is +z for both
sides. On a radiograph, the first coordinate is lateral (z) and the second superior (y).

Kinds
-----
``spherical_cap``  every point of the head sphere within ``half_angle_deg`` of ``axis``.
``radiograph``     (seed sec. 4.2, after Genda et al.) The head is the least-squares
    circle of its contour, a sphere whose centre lies in the radiograph plane. Anterior
    edge points are back-projected onto the front of the sphere (x > 0), posterior ones
    onto the back (x < 0). The lateral edge (the lateral end of the sourcil) lies on
    the silhouette (x = 0): its direction from the centre is kept and its distance is
    the radius. The rim is the closed loop lateral edge -> anterior edge (lateral to
    inferior) -> the great-circle arc joining the two inferior ends -> posterior edge
    (inferior to lateral) -> lateral edge. Consecutive points are joined by
    great-circle arcs.
    **Which side of the rim is the socket.** A closed rim cuts the sphere in two. The
    articular surface is the part that contains the acetabular dome direction
    ``DOME = (0, 1, −1)/√2`` (superior and medial of the head centre, where every
    non-dislocated socket is deep). A rim that passes through the dome direction, or
    whose socket side also contains the opposite direction, is refused.
``mesh``           a CT/MRI surface, one spring per face at its centroid, along the face
    normal turned toward the head centre; its gap is the distance along that normal
    from the centroid to the head sphere (negative where the face lies inside it).

Fossa (optional): the acetabular fossa carries no cartilage. For a cap it is a cone
(``fossa.axis``, ``fossa.half_angle_deg``). On a radiograph it is a closed outline in the
radiograph plane, and an element is in the fossa when its AP projection (z, y) falls
inside that outline.

Regions (seed Fig. 8a) are labelled on the socket seen from its opening. The pole ``a``
is the socket's deepest direction: the cap's axis, or the area-weighted mean direction
of the articular surface. The quarter of the articular area closest to the pole is the
``medial_roof``. The rest is split by azimuth about ``a``: within ±60° of superior it is
the ``lateral_roof``, the remainder in front (x >= 0) the ``anterior_horn``, and behind
it the ``posterior_horn``.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

import numpy as np
import trimesh
from matplotlib.path import Path
from numpy.typing import NDArray
from scipy.optimize import least_squares

from ..errors import FieldProblem, InputError
from ..schemas import MeshGeometry, RadiographGeometry, SphericalCapGeometry
from . import sourcil
from .meshing import frame_from_axis, great_circle_resample, lattice_count, mesh_region, stereographic

FloatArray = NDArray[np.float64]
IntArray = NDArray[np.intp]

DOME = np.array([0.0, 1.0, -1.0]) / np.sqrt(2.0)
REGIONS = ("lateral_roof", "anterior_horn", "medial_roof", "posterior_horn")
MEDIAL_ROOF_AREA_FRACTION = 0.25
LATERAL_ROOF_HALF_SECTOR_DEG = 60.0
MIN_CONTOUR_POINTS = 5
#: A contour whose points spread less than this (smallest / largest singular value of
#: the centred points) is collinear: no circle can be fitted.
COLLINEAR_RATIO = 1e-3
#: The lateral edge should be digitised on the head's outline; farther off than this
#: fraction of the radius, a warning says so.
LATERAL_EDGE_WARNING = 0.15
#: Points this close to the head circle (relative) still count as on it.
ON_CIRCLE_TOLERANCE = 1e-9
#: Element sizes that would make more springs than this over the whole sphere are refused.
MAX_ELEMENTS = 2_000_000


def check_element_count(radius_mm: float, element_area_mm2: float) -> None:
    """Refuse an element size that would make millions of springs, before meshing."""
    estimate = 4.0 * np.pi * radius_mm**2 / element_area_mm2
    if estimate > MAX_ELEMENTS:
        raise InputError.at(
            "mesh.element_area_mm2",
            f"{element_area_mm2:g} mm² elements on a {radius_mm:g} mm head "
            f"would make about {estimate:.3g} springs; at most {MAX_ELEMENTS} are allowed",
        )


@dataclass(frozen=True, eq=False)
class Articulation:
    """The articular surface as springs, joint frame relative to the head centre.

    head_center_mm : (3,) where the head centre is in the input's own coordinates
    radius_mm : head radius
    vertices_mm : (v, 3) ; faces : (n, 3) ; centroids_mm : (n, 3) spring points
    normals : (n, 3) unit spring directions, from the acetabulum toward the head centre
    areas_mm2 : (n,) ; gaps_mm : (n,) initial gap (radial clearance, or mesh distance)
    regions : (n,) int index into REGIONS
    pole : (3,) the socket's deepest direction
    ce_angle_deg, fit_rms_mm : from a radiograph (None otherwise)
    sourcil_mm : (k, 3) the sourcil's points relative to the head centre, from a
        radiograph's ``sourcil_mm`` (None otherwise); the socket then lies on its sphere
    head_sphericity_mm : the request's own head's largest distance from its fitted
        sphere (``head.sphericity_mm``; 0 for the sphere)
    """

    side: str
    head_center_mm: FloatArray
    radius_mm: float
    vertices_mm: FloatArray
    faces: IntArray
    centroids_mm: FloatArray
    normals: FloatArray
    areas_mm2: FloatArray
    gaps_mm: FloatArray
    regions: IntArray
    pole: FloatArray
    ce_angle_deg: float | None
    fit_rms_mm: float | None
    warnings: tuple[str, ...]
    sourcil_mm: FloatArray | None = None
    head_sphericity_mm: float = 0.0

    @property
    def articular_area_mm2(self) -> float:
        return float(self.areas_mm2.sum())


# ---------------------------------------------------------------- regions


def label_regions(directions: FloatArray, areas: FloatArray, pole: FloatArray) -> IntArray:
    """(n,) region index (into REGIONS) for unit ``directions`` (n, 3), the rule above."""
    if len(directions) == 0:
        return np.zeros(0, dtype=np.intp)
    frame = frame_from_axis(pole)
    polar = np.arccos(np.clip(directions @ frame[2], -1.0, 1.0))
    order = np.argsort(polar)
    cumulative = np.cumsum(areas[order]) / areas.sum()
    inner = np.zeros(len(directions), dtype=bool)
    inner[order[cumulative <= MEDIAL_ROOF_AREA_FRACTION]] = True
    superior = np.array([0.0, 1.0, 0.0]) - frame[2][1] * frame[2]
    if np.linalg.norm(superior) < 1e-9:  # pole straight up: measure azimuth from lateral
        superior = np.array([0.0, 0.0, 1.0])
    superior /= np.linalg.norm(superior)
    across = np.cross(frame[2], superior)
    azimuth = np.degrees(np.arctan2(directions @ across, directions @ superior))
    labels = np.where(directions[:, 0] >= 0, REGIONS.index("anterior_horn"), REGIONS.index("posterior_horn"))
    labels = np.where(np.abs(azimuth) <= LATERAL_ROOF_HALF_SECTOR_DEG, REGIONS.index("lateral_roof"), labels)
    return np.where(inner, REGIONS.index("medial_roof"), labels).astype(np.intp)


def _unit(v: FloatArray) -> FloatArray:
    return np.asarray(v, dtype=np.float64) / np.linalg.norm(v)


def _finish(side, centre, radius, mesh, gaps, pole, ce, rms, warnings, path) -> Articulation:
    if len(mesh.faces) == 0:
        raise InputError.at(path, "the articular surface is empty: no element lies inside the rim")
    directions = mesh.centroids_mm / radius
    return Articulation(
        side,
        np.asarray(centre, dtype=np.float64),
        float(radius),
        mesh.vertices_mm,
        mesh.faces,
        mesh.centroids_mm,
        -directions,
        mesh.areas_mm2,
        gaps,
        label_regions(directions, mesh.areas_mm2, pole),
        pole,
        ce,
        rms,
        tuple(warnings),
    )


# ---------------------------------------------------------------- spherical cap


def cap_articulation(geometry: SphericalCapGeometry, element_area_mm2: float, path: str = "geometry") -> Articulation:
    """The cap as springs (radial, gap = radial clearance)."""
    if np.linalg.norm(geometry.axis) == 0:
        raise InputError.at(f"{path}.axis", "zero length: the axis needs a direction")
    axis = _unit(geometry.axis)
    radius = geometry.radius_mm
    check_element_count(radius, element_area_mm2)
    cos_alpha = np.cos(np.radians(geometry.half_angle_deg))
    fossa_axis = fossa_cos = None
    if geometry.fossa is not None:
        if np.linalg.norm(geometry.fossa.axis) == 0:
            raise InputError.at(f"{path}.fossa.axis", "zero length: the axis needs a direction")
        fossa_axis = _unit(geometry.fossa.axis)
        fossa_cos = np.cos(np.radians(geometry.fossa.half_angle_deg))

    def inside(d: FloatArray) -> NDArray[np.bool_]:
        keep = d @ axis >= cos_alpha - 1e-12
        if fossa_axis is not None:
            keep &= d @ fossa_axis < fossa_cos
        return keep

    spacing = np.sqrt(4.0 * np.pi / lattice_count(radius, element_area_mm2))
    loops = [_circle(axis, geometry.half_angle_deg, spacing)]
    if fossa_axis is not None:
        loops.append(_circle(fossa_axis, geometry.fossa.half_angle_deg, spacing))  # type: ignore[union-attr]
    # The projection is centred on the axis: its antipode is outside every cap (α < 180°).
    mesh = mesh_region(inside, axis, radius, element_area_mm2, loops)
    gaps = np.full(len(mesh.faces), geometry.radial_clearance_mm)
    return _finish(geometry.side, geometry.center_mm, radius, mesh, gaps, axis, None, None, [], path)


def _circle(axis: FloatArray, half_angle_deg: float, spacing_rad: float) -> FloatArray:
    """(k, 3) unit vectors around the cone of ``half_angle_deg`` about ``axis``."""
    frame = frame_from_axis(axis)
    alpha = np.radians(half_angle_deg)
    count = max(16, int(np.ceil(2 * np.pi * np.sin(alpha) / spacing_rad)))
    t = np.linspace(0.0, 2.0 * np.pi, count, endpoint=False)
    return np.sin(alpha) * (np.cos(t)[:, None] * frame[0] + np.sin(t)[:, None] * frame[1]) + np.cos(alpha) * frame[2]


# ---------------------------------------------------------------- radiograph


def fit_circle(
    points: FloatArray, path: str, minimum: int = MIN_CONTOUR_POINTS, what: str = "contour"
) -> tuple[FloatArray, float, float]:
    """Least-squares circle through (k, 2) points: centre (2,), radius, RMS residual (mm).
    ``minimum`` points at least; ``what`` they are, for the errors.

    An algebraic (Kåsa) fit starts a geometric least-squares fit (scipy) of the
    distances to the circle."""
    if len(points) < minimum:
        raise InputError.at(path, f"{len(points)} points; a circle fit needs at least {minimum}")
    unique = np.unique(points, axis=0)
    centred = unique - unique.mean(axis=0)
    singular = np.linalg.svd(centred, compute_uv=False)
    if len(unique) < 3 or singular[-1] <= COLLINEAR_RATIO * singular[0]:
        raise InputError.at(
            path, f"the {what} points are collinear (or repeat one another): they are not an arc, no circle fits them"
        )
    a = np.c_[2 * points, np.ones(len(points))]
    b = np.sum(points**2, axis=1)
    (cx, cy, c), *_ = np.linalg.lstsq(a, b, rcond=None)
    start = np.array([cx, cy, np.sqrt(max(c + cx**2 + cy**2, 1e-12))])
    fit = least_squares(lambda p: np.hypot(*(points - p[:2]).T) - p[2], start, method="lm")
    centre, radius = fit.x[:2], abs(float(fit.x[2]))
    rms = float(np.sqrt(np.mean((np.hypot(*(points - centre).T) - radius) ** 2)))
    return centre, radius, rms


def _radiograph_field(geometry: RadiographGeometry, name: str) -> tuple[FloatArray | None, str]:
    """A coordinate field in mm, whichever unit it came in, and its JSON name."""
    for unit in ("mm", "px"):
        value = getattr(geometry, f"{name}_{unit}", None)
        if value is not None:
            scale = geometry.pixel_spacing_mm if unit == "px" else 1.0
            return np.asarray(value, dtype=np.float64) * scale, f"{name}_{unit}"
    return None, name


def _head(geometry: RadiographGeometry, path: str) -> tuple[FloatArray, float, float | None]:
    head = geometry.femoral_head
    spacing = geometry.pixel_spacing_mm or 1.0
    for unit in ("mm", "px"):
        contour = getattr(head, f"contour_{unit}")
        if contour is not None:
            return fit_circle(np.asarray(contour, dtype=np.float64) * spacing, f"{path}.femoral_head.contour_{unit}")
        centre = getattr(head, f"center_{unit}")
        if centre is not None:
            return np.asarray(centre, dtype=np.float64) * spacing, getattr(head, f"radius_{unit}") * spacing, None
    raise AssertionError("the schema guarantees one way")  # pragma: no cover


def head_radius_mm(geometry: RadiographGeometry, path: str = "geometry") -> float:
    """The femoral head's radius (mm): given, or fitted to the contour."""
    return _head(geometry, path)[1]


def back_project(points: FloatArray, centre: FloatArray, radius: float, front: bool, path: str) -> FloatArray:
    """(k, 3) unit directions of radiograph points (k, 2) on the front (x > 0) or back."""
    dz, dy = (points - centre).T
    inside = radius**2 - dz**2 - dy**2
    outside = inside < -ON_CIRCLE_TOLERANCE * radius**2
    if np.any(outside):
        k = int(np.argmax(outside))
        distance = float(np.hypot(dz[k], dy[k]))
        raise InputError.at(
            f"{path}[{k}]",
            f"lies outside the head's circle ({distance:.2f} mm from the centre, "
            f"radius {radius:.2f} mm): it cannot be on the head",
        )
    x = np.sqrt(np.clip(inside, 0.0, None)) * (1.0 if front else -1.0)
    return np.stack([x, dy, dz], axis=1) / radius


def _segments_cross(polygon: FloatArray) -> int | None:
    """Index of a segment of the closed (k, 2) polygon that crosses a non-adjacent one."""
    a, b = polygon, np.roll(polygon, -1, axis=0)
    k = len(polygon)

    def orient(p, q, r):
        return np.sign(
            (q[..., 0] - p[..., 0]) * (r[..., 1] - p[..., 1]) - (q[..., 1] - p[..., 1]) * (r[..., 0] - p[..., 0])
        )

    i, j = np.triu_indices(k, 2)
    keep = ~((i == 0) & (j == k - 1))
    i, j = i[keep], j[keep]
    crosses = (orient(a[i], b[i], a[j]) * orient(a[i], b[i], b[j]) < 0) & (
        orient(a[j], b[j], a[i]) * orient(a[j], b[j], b[i]) < 0
    )
    return int(i[np.argmax(crosses)]) if np.any(crosses) else None


def points_in_polygon(points: FloatArray, polygon: FloatArray) -> NDArray[np.bool_]:
    """(m,) whether (m, 2) points lie inside the closed (k, 2) polygon (matplotlib's
    compiled even-odd test)."""
    return Path(polygon, closed=False).contains_points(points)


def radiograph_articulation(
    geometry: RadiographGeometry, element_area_mm2: float, path: str = "geometry"
) -> Articulation:
    """Rebuild the socket from an AP radiograph (rules in the module docstring)."""
    centre, radius, rms = _head(geometry, path)
    check_element_count(radius, element_area_mm2)
    warnings: list[str] = []
    lateral, lateral_name = _radiograph_field(geometry, "lateral_edge")
    anterior, anterior_name = _radiograph_field(geometry, "anterior_edge")
    posterior, posterior_name = _radiograph_field(geometry, "posterior_edge")
    fossa, fossa_name = _radiograph_field(geometry, "fossa_outline")
    assert lateral is not None and anterior is not None and posterior is not None
    offset = lateral - centre
    distance = float(np.hypot(*offset))
    if distance == 0:
        raise InputError.at(f"{path}.{lateral_name}", "is the head's centre: it must lie on the head's outline")
    if abs(distance - radius) > LATERAL_EDGE_WARNING * radius:
        warnings.append(
            f"{lateral_name} is {distance:.1f} mm from the head centre, radius {radius:.1f} mm: "
            "it was placed on the outline along its direction"
        )
    lateral_dir = np.array([0.0, offset[1], offset[0]]) / distance
    ce_angle = float(np.degrees(np.arctan2(offset[0], offset[1])))
    front = back_project(anterior, centre, radius, True, f"{path}.{anterior_name}")
    back = back_project(posterior, centre, radius, False, f"{path}.{posterior_name}")
    loop = np.concatenate([lateral_dir[None, :], front, back[::-1]])
    spacing = np.sqrt(4.0 * np.pi / lattice_count(radius, element_area_mm2))
    rim = great_circle_resample(loop, min(spacing, np.radians(2.0)))
    if np.any(rim @ DOME > 1 - 1e-9) or np.any(rim @ DOME < -1 + 1e-9):
        raise InputError.at(path, "the rim passes through the acetabular dome direction: it cannot bound a socket")
    plane = stereographic(rim, DOME)
    # Self-crossings show on a coarser resampling just as well, at a fraction of the pairs.
    crossing = _segments_cross(stereographic(great_circle_resample(loop, np.radians(6.0)), DOME))
    if crossing is not None:
        raise InputError.at(path, "the rim crosses itself: list each edge from its lateral end to its inferior end")
    dome_inside = bool(points_in_polygon(np.zeros((1, 2)), plane)[0])

    fossa_polygon = None
    if fossa is not None:
        fossa_polygon = fossa - centre  # (z, y) relative to the head centre
        if _segments_cross(fossa_polygon) is not None:
            raise InputError.at(f"{path}.{fossa_name}", "the fossa outline crosses itself")

    def inside(d: FloatArray) -> NDArray[np.bool_]:
        keep = points_in_polygon(stereographic(d, DOME), plane) == dome_inside
        if fossa_polygon is not None:
            keep &= ~points_in_polygon(radius * d[:, [2, 1]], fossa_polygon)
        return keep

    if bool(inside(-DOME[None, :])[0]):
        raise InputError.at(path, "the rim bounds nearly the whole sphere on the socket side: check the edges")
    mesh = mesh_region(inside, DOME, radius, element_area_mm2, [rim])
    pole = _unit(np.sum(mesh.centroids_mm * mesh.areas_mm2[:, None], axis=0)) if len(mesh.faces) else DOME
    gaps = np.zeros(len(mesh.faces))
    centre3 = np.array([0.0, centre[1], centre[0]])
    articulation = _finish(geometry.side, centre3, radius, mesh, gaps, pole, ce_angle, rms, warnings, path)
    points, name = _radiograph_field(geometry, "sourcil")
    if points is None:
        return articulation
    where = f"{path}.{name}"
    sourcil.check_order(points, where)
    circle = fit_circle(points, where, minimum=3, what="sourcil")
    return on_the_sourcil(articulation, sourcil.fitted(points, circle, centre, radius, where), where)


def on_the_sourcil(articulation: Articulation, fitted: sourcil.Sourcil, path: str) -> Articulation:
    """The radiograph's articulation with its socket on the sourcil's sphere
    (``hip.sourcil``): the same elements, regions and pole, their springs carried out
    to the socket's sphere with the gaps to the head's; ``InputError`` at ``path`` where
    that sphere cuts into the head."""
    vertices, points, directions, areas = sourcil.socket_springs(
        articulation.vertices_mm, articulation.centroids_mm, articulation.areas_mm2, articulation.radius_mm, fitted
    )
    gaps = gaps_along(points, directions, articulation.radius_mm)
    sourcil.check_gaps(gaps, points, path)
    offset = float(np.linalg.norm(fitted.center_mm))
    note = (
        f"the socket lies on the sourcil's sphere (radius {fitted.radius_mm:.2f} mm, its centre {offset:.2f} mm from "
        f"the head's; fit RMS {fitted.fit_rms_mm:.2f} mm): gaps {gaps.min():.2f}-{gaps.max():.2f} mm before loading"
    )
    return dataclasses.replace(
        articulation,
        vertices_mm=vertices,
        centroids_mm=points,
        normals=directions,
        areas_mm2=areas,
        gaps_mm=gaps,
        warnings=(*articulation.warnings, note),
        sourcil_mm=fitted.points_mm,
    )


# ---------------------------------------------------------------- CT / MRI mesh


def gaps_along(points: FloatArray, directions: FloatArray, radius: float) -> FloatArray:
    """(n,) distance (mm) from each point (n, 3; head centre at the origin) along its unit
    direction to the head sphere: the nearer root t of |c + t n| = R (t > 0 when the point
    is outside the head); inf where the line misses the sphere."""
    b = np.einsum("ij,ij->i", points, directions)
    c = np.einsum("ij,ij->i", points, points) - radius**2
    discriminant = b**2 - c
    hits = discriminant >= 0
    root = np.sqrt(np.where(hits, discriminant, 0.0))
    t_near = np.where(np.abs(-b - root) < np.abs(-b + root), -b - root, -b + root)
    return np.where(hits, t_near, np.inf)


def mesh_articulation(geometry: MeshGeometry, path: str = "geometry") -> Articulation:
    """One spring per face of a given surface, against the spherical head."""
    vertices = np.asarray(geometry.vertices_mm, dtype=np.float64)
    problems = []
    for k, face in enumerate(geometry.faces):
        if len(face) != 3:
            problems.append(FieldProblem(f"{path}.faces[{k}]", f"has {len(face)} vertices; faces must be triangles"))
        elif max(face) >= len(vertices):
            problems.append(
                FieldProblem(f"{path}.faces[{k}]", f"vertex {max(face)} does not exist ({len(vertices)} vertices)")
            )
        if len(problems) >= 10:
            break
    if problems:
        raise InputError(problems)
    faces = np.asarray(geometry.faces, dtype=np.intp)
    if len(faces) > MAX_ELEMENTS:
        raise InputError.at(f"{path}.faces", f"{len(faces)} faces; at most {MAX_ELEMENTS} are allowed")
    surface = trimesh.Trimesh(vertices, faces, process=False)
    areas = np.asarray(surface.area_faces)
    degenerate = areas <= 1e-12 * max(areas.max(), 1e-300)
    if np.any(degenerate):
        k = int(np.argmax(degenerate))
        raise InputError.at(f"{path}.faces[{k}]", "has zero area (its vertices are collinear or repeated)")
    head = np.asarray(geometry.head_center_mm, dtype=np.float64)
    radius = geometry.head_radius_mm
    centroids = np.asarray(surface.triangles_center) - head
    normals = np.asarray(surface.face_normals)
    toward_head = np.where(np.einsum("ij,ij->i", normals, -centroids)[:, None] >= 0, normals, -normals)
    gaps = gaps_along(centroids, toward_head, radius)
    warnings = []
    if not np.all(np.isfinite(gaps)):
        warnings.append(
            f"{int(np.sum(~np.isfinite(gaps)))} faces face away from the head (their normal misses it): "
            "they can never be in contact"
        )
    pole = _unit(np.sum(centroids * areas[:, None], axis=0))
    directions = centroids / np.linalg.norm(centroids, axis=1, keepdims=True)
    return Articulation(
        geometry.side,
        head,
        float(radius),
        vertices - head,
        faces,
        centroids,
        toward_head,
        areas,
        gaps,
        label_regions(directions, areas, pole),
        pole,
        None,
        None,
        tuple(warnings),
    )
