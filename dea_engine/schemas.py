"""The request contract (``CONTRACT.md``, v1) as Pydantic models.

These models check a request's structure (field names, types, finite numbers, signs);
the analyses check what needs the numbers together (lengths that agree, bodies that
exist, normals that are not zero) when they turn the request into arrays. Both report
bad input as ``InputError`` with the JSON path of each bad field. The service validates
its request bodies with these same models, so the contract has one definition.

Units: mm, N, MPa, degrees (radians only where a name says ``_rad``).
"""

from __future__ import annotations

import itertools
import re
from typing import Annotated, Literal

from pydantic import BaseModel, ConfigDict, Discriminator, Field, Tag, ValidationError, model_validator

from . import constants
from .errors import FieldProblem, InputError, json_path

#: No length (mm), force (N) or stress (MPa) of a joint comes near 1e9; the bound keeps
#: every product finite, so that absurd input is a 422 naming its field, not an overflow.
LIMIT = 1e9
Number = Annotated[float, Field(ge=-LIMIT, le=LIMIT)]
Positive = Annotated[float, Field(gt=0, le=LIMIT)]
NonNegative = Annotated[float, Field(ge=0, le=LIMIT)]
Radius = Annotated[float, Field(ge=1.0, le=1000.0, description="mm")]
Vector = list[Number]
Name = Annotated[str, Field(min_length=1, max_length=200)]


class ContractModel(BaseModel):
    """Unknown fields are refused, numbers must be finite, and models are immutable."""

    # Strict: a boolean is not a number and a string is not a list (integers still count as
    # floats); JSON's own types, nothing coerced.
    model_config = ConfigDict(extra="forbid", allow_inf_nan=False, frozen=True, strict=True)


# ---------------------------------------------------------------- cartilage and springs


#: ``winkler``: independent springs, k = E'/h (seed eq. 10, 13). ``layer``: the springs
#: coupled as the bonded elastic layer they stand for, linear cartilage in hip_contact
#: only. Each name is an implementation in ``dea_engine.foundations`` (which checks what
#: its cartilage may be).
Foundation = Literal["winkler", "layer"]


class LinearCartilage(ContractModel):
    """Linear elastic layer: ``k = E'/h``, ``E' = (1−ν)E/((1+ν)(1−2ν))`` (seed eq. 10, 13)."""

    model: Literal["linear"] = "linear"
    youngs_modulus_mpa: Positive = 11.85
    poisson_ratio: Annotated[float, Field(ge=0, lt=0.5)] = 0.45
    thickness_mm: Positive = 2.66
    foundation: Foundation = "winkler"


class NonlinearCartilage(ContractModel):
    """Volokh/Ateshian law, exact (eq. 15) or cubic (eq. 16–18), or the Bei–Fregly log
    law ``p = −H_A0 ln(1 − e)``; ``aggregate_modulus_mpa`` is the small-strain modulus of each."""

    model: Literal["nonlinear"]
    aggregate_modulus_mpa: Positive = 0.6
    beta: NonNegative = 0.3
    law: Literal["exact", "cubic", "log"] = "exact"
    thickness_mm: Positive = 2.66
    foundation: Foundation = "winkler"


Cartilage = Annotated[LinearCartilage | NonlinearCartilage, Field(discriminator="model")]


class NormalSprings(ContractModel):
    """The normal springs of an interface: a behaviour and one way to give the stiffness:
    ``stiffness_mpa_per_mm`` (N/mm³, per unit area), or the elastic constants of the
    layer (k_d = E'/h), or a ``cartilage`` law (linear or non-linear)."""

    behaviour: Literal["compression_only", "tension_only", "bilateral"] = "compression_only"
    stiffness_mpa_per_mm: Positive | None = None
    youngs_modulus_mpa: Positive | None = None
    poisson_ratio: Annotated[float, Field(ge=0, lt=0.5)] | None = None
    thickness_mm: Positive | None = None
    cartilage: Cartilage | None = None

    @model_validator(mode="after")
    def _one_stiffness(self) -> NormalSprings:
        elastic = (self.youngs_modulus_mpa, self.poisson_ratio, self.thickness_mm)
        ways = [self.stiffness_mpa_per_mm is not None, any(v is not None for v in elastic), self.cartilage is not None]
        if sum(ways) != 1:
            raise ValueError(
                "give exactly one of: stiffness_mpa_per_mm; youngs_modulus_mpa with "
                "poisson_ratio and thickness_mm; cartilage"
            )
        if ways[1] and any(v is None for v in elastic):
            raise ValueError("youngs_modulus_mpa, poisson_ratio and thickness_mm go together")
        return self


class ShearSprings(ContractModel):
    """Shear springs in the tangent plane: ``stiffness_mpa_per_mm`` (N/mm³) or the elastic
    constants (k_s = G/h, G = E/(2(1+ν)), seed eq. 13). ``mode``: ``in_contact`` (a shear
    spring acts only while its normal spring is engaged) or ``always`` (bonded)."""

    stiffness_mpa_per_mm: NonNegative | None = None
    youngs_modulus_mpa: Positive | None = None
    poisson_ratio: Annotated[float, Field(ge=0, lt=0.5)] | None = None
    thickness_mm: Positive | None = None
    mode: Literal["in_contact", "always"] = "in_contact"

    @model_validator(mode="after")
    def _one_stiffness(self) -> ShearSprings:
        elastic = (self.youngs_modulus_mpa, self.poisson_ratio, self.thickness_mm)
        given_elastic = any(v is not None for v in elastic)
        if (self.stiffness_mpa_per_mm is not None) == given_elastic:
            raise ValueError(
                "give exactly one of: stiffness_mpa_per_mm; youngs_modulus_mpa with poisson_ratio and thickness_mm"
            )
        if given_elastic and any(v is None for v in elastic):
            raise ValueError("youngs_modulus_mpa, poisson_ratio and thickness_mm go together")
        return self


class Zone(ContractModel):
    """A named subset of an interface's springs (indices into its ``points_mm``)."""

    name: Name
    springs: Annotated[list[Annotated[int, Field(ge=0)]], Field(min_length=1)]


class SolverSettings(ContractModel):
    """Stopping rule (seed eq. 31) and iteration cap."""

    tolerance: Annotated[float, Field(gt=0, lt=1)] = constants.DEFAULT_TOLERANCE
    max_iterations: Annotated[int, Field(ge=1, le=10_000)] = constants.DEFAULT_MAX_ITERATIONS


# ---------------------------------------------------------------- analysis "rbsm"


class Body(ContractModel):
    """A rigid body. A free one needs its centroid (its DOFs sit there, seed eq. 1)."""

    name: Name
    fixed: bool = False
    centroid_mm: Vector | None = None


class Interface(ContractModel):
    """Springs joining two bodies; normals point from the first body to the second."""

    name: Name | None = None
    bodies: Annotated[list[Name], Field(min_length=2, max_length=2)]
    points_mm: Annotated[list[Vector], Field(min_length=1)]
    normals: list[Vector]
    areas_mm2: list[Number]
    gaps_mm: list[Number] | None = None
    normal: NormalSprings
    shear: ShearSprings | None = None
    zones: list[Zone] = []


class RbsmLoadCase(ContractModel):
    """A force (and moment) on one free body; the force acts at ``point_mm`` (default:
    the body's centroid). ``moment_nmm`` is a number in 2D, a vector in 3D."""

    label: Name
    body: Name
    force_n: Vector
    point_mm: Vector | None = None
    moment_nmm: Number | Vector = 0.0


class RbsmLoads(ContractModel):
    cases: Annotated[list[RbsmLoadCase], Field(min_length=1, max_length=constants.MAX_CASES)]


class RbsmRequest(ContractModel):
    """``analysis: "rbsm"``: the general rigid-body-spring model of seed section 2."""

    analysis: Literal["rbsm"]
    dimension: Literal[2, 3]
    bodies: Annotated[list[Body], Field(min_length=2)]
    interfaces: Annotated[list[Interface], Field(min_length=1)]
    loads: RbsmLoads
    solver: SolverSettings = Field(default_factory=SolverSettings)


#: Union fields whose discriminator tag Pydantic puts into an error's location; the tag
#: is not a field of the request, so it is left out of the JSON path.
_TAGGED_UNIONS = {
    "geometry": {"spherical_cap", "radiograph", "mesh"},
    "cartilage": {"linear", "nonlinear"},
}
_HIP_TAGGED_UNIONS = _TAGGED_UNIONS | {
    "loads": {"cases", "activity"},
    "head": {"sphere", "ellipsoid", "mesh", "outline"},
    "lesion": {"cap", "outline"},
}

_COHORT_TAGGED_UNIONS = _HIP_TAGGED_UNIONS | {"request": {"hip_contact", "hip_study"}}


def _request_path(loc: tuple[str | int, ...], unions: dict[str, set[str]]) -> tuple[str | int, ...]:
    out: list[str | int] = []
    tags: set[str] = set()  # the tags that may follow the part just kept
    for part in loc:
        if isinstance(part, str) and (part.startswith("function-") or part in tags):
            tags = set()
            continue
        out.append(part)
        tags = unions.get(part, set()) if isinstance(part, str) else set()
    return tuple(out)


def field_path(loc: tuple[str | int, ...]) -> str:
    """The JSON path of a Pydantic error location in a contract request. A leading
    analysis tag (from a union of request kinds, as the service's body) is dropped too."""
    if loc and loc[0] in ("rbsm", "hip_contact", "hip_study", "hip_cohort"):
        unions = {"rbsm": _TAGGED_UNIONS, "hip_cohort": _COHORT_TAGGED_UNIONS}.get(loc[0], _HIP_TAGGED_UNIONS)
        return json_path(_request_path(loc[1:], unions))
    return json_path(_request_path(loc, _TAGGED_UNIONS))


def describe_error(item: dict, path: str) -> FieldProblem:
    """One Pydantic error as a field problem: a missing or unknown union tag is named by
    its discriminator field (``analysis``, ``geometry.kind``), an extra field says so."""
    message = str(item["msg"]).removeprefix("Value error, ")
    if item["type"] in ("union_tag_invalid", "union_tag_not_found"):
        tag = str(item.get("ctx", {}).get("discriminator", "")).strip("'")
        if tag and not tag.startswith("_"):
            path = f"{path}.{tag}" if path else tag
        if item["type"] == "union_tag_invalid":
            message = f"{item.get('ctx', {}).get('tag')!r} is not one of {item.get('ctx', {}).get('expected_tags')}"
        else:
            message = "required"
    elif item["type"] == "extra_forbidden":
        message = "unknown field (not part of the contract)"
    return FieldProblem(path, message)


def problems_from_validation(error: ValidationError, unions: dict[str, set[str]] | None = None) -> InputError:
    """Turn Pydantic's errors into an ``InputError`` of JSON paths and plain reasons."""
    problems = []
    for item in error.errors(include_url=False):
        loc = _request_path(tuple(item["loc"]), _TAGGED_UNIONS if unions is None else unions)
        problems.append(describe_error(item, json_path(loc)))
    return InputError(problems)


def parse(model: type[ContractModel], data: object) -> ContractModel:
    """Validate ``data`` against ``model``, raising ``InputError`` on bad input."""
    try:
        return model.model_validate(data)
    except ValidationError as exc:
        unions = _HIP_TAGGED_UNIONS if model.__name__ in ("HipRequest", "HipStudyRequest") else _TAGGED_UNIONS
        if model.__name__ == "HipCohortRequest":
            unions = _COHORT_TAGGED_UNIONS
        raise problems_from_validation(exc, unions) from None


# ---------------------------------------------------------------- analysis "hip_contact"

Point2 = Annotated[list[Number], Field(min_length=2, max_length=2)]
Point3 = Annotated[list[Number], Field(min_length=3, max_length=3)]
Side = Literal["right", "left"]


class Cone(ContractModel):
    """A cone of directions around ``axis`` (from the head centre), ``half_angle_deg`` wide."""

    axis: Point3
    half_angle_deg: Annotated[float, Field(ge=1, le=179)]


class Correction(ContractModel):
    """A virtual osteotomy: the socket turned rigidly about the head centre (degrees).
    Its points p become ``R_y(anteversion) · R_z(−anterior) · R_x(lateral) · p`` in the
    joint frame (``hip.correction``). Each angle left out is 0."""

    lateral_deg: Annotated[float, Field(ge=-90, le=90)] = 0.0
    anterior_deg: Annotated[float, Field(ge=-90, le=90)] = 0.0
    anteversion_deg: Annotated[float, Field(ge=-90, le=90)] = 0.0


class SphereHead(ContractModel):
    """The head is the sphere of the geometry's centre and radius (as without ``head``)."""

    shape: Literal["sphere"]


class EllipsoidHead(ContractModel):
    """An ellipsoidal head about the head centre: semi-axes (mm) along x, y, z of the
    joint frame at the neutral posture; it turns with the femur's posture in each frame.
    Each semi-axis is within the cartilage thickness of the head radius."""

    shape: Literal["ellipsoid"]
    semi_axes_mm: Annotated[list[Radius], Field(min_length=3, max_length=3)]


class MeshHead(ContractModel):
    """A head surface from CT or MRI: triangles in the geometry's own coordinates (those of
    its head centre) at the neutral posture, wound anticlockwise seen from outside the
    head (normals out), closed or open away from the socket; it turns with the femur's
    posture about the head centre in each frame (``dea_engine.hip.head_mesh``)."""

    shape: Literal["mesh"]
    vertices_mm: Annotated[list[Point3], Field(min_length=4)]
    faces: Annotated[list[list[Annotated[int, Field(ge=0)]]], Field(min_length=4)]


class OutlineHead(ContractModel):
    """A radiograph's head from its own digitised outline (``femoral_head.contour``)
    rather than the outline's fitted circle: the 3D surface made from it is
    ``dea_engine.hip.head_outline``'s (docs/two_surfaces.md)."""

    shape: Literal["outline"]


#: The femoral head's own shape (the contract's ``geometry.head``; left out: the sphere).
Head = Annotated[SphereHead | EllipsoidHead | MeshHead | OutlineHead, Field(discriminator="shape")]


class SphericalCapGeometry(ContractModel):
    """The articular surface is every point of the head sphere within ``half_angle_deg`` of
    ``axis`` (centre -> the socket's pole). ``radial_clearance_mm``: the socket's radius
    exceeds the head's by this much (an incongruent joint). ``fossa``: a cone excluded."""

    kind: Literal["spherical_cap"]
    side: Side = "right"
    center_mm: Point3 = [0.0, 0.0, 0.0]
    radius_mm: Radius
    axis: Point3 = [0.0, 1.0, 0.0]
    half_angle_deg: Annotated[float, Field(ge=1, le=179)] = 90.0
    radial_clearance_mm: Annotated[float, Field(ge=0, le=100.0)] = 0.0
    fossa: Cone | None = None
    correction: Correction | None = None
    head: Head | None = None


class FemoralHead(ContractModel):
    """The head on the radiograph: a contour to fit (>= 5 points) or a centre and radius;
    in mm, or in pixels (``_px``) with the geometry's ``pixel_spacing_mm``."""

    contour_mm: list[Point2] | None = None
    contour_px: list[Point2] | None = None
    center_mm: Point2 | None = None
    radius_mm: Radius | None = None
    center_px: Point2 | None = None
    radius_px: Positive | None = None

    @model_validator(mode="after")
    def _one_way(self) -> FemoralHead:
        ways = [
            self.contour_mm is not None,
            self.contour_px is not None,
            self.center_mm is not None or self.radius_mm is not None,
            self.center_px is not None or self.radius_px is not None,
        ]
        if sum(ways) != 1:
            raise ValueError(
                "give exactly one of: contour_mm, contour_px, center_mm with radius_mm, center_px with radius_px"
            )
        if ways[2] and (self.center_mm is None or self.radius_mm is None):
            raise ValueError("center_mm and radius_mm go together")
        if ways[3] and (self.center_px is None or self.radius_px is None):
            raise ValueError("center_px and radius_px go together")
        return self


class RadiographGeometry(ContractModel):
    """What is digitised on an AP radiograph, (lateral, superior) coordinates."""

    kind: Literal["radiograph"]
    side: Side
    pixel_spacing_mm: Positive | None = None
    femoral_head: FemoralHead
    lateral_edge_mm: Point2 | None = None
    lateral_edge_px: Point2 | None = None
    anterior_edge_mm: Annotated[list[Point2], Field(min_length=1)] | None = None
    anterior_edge_px: Annotated[list[Point2], Field(min_length=1)] | None = None
    posterior_edge_mm: Annotated[list[Point2], Field(min_length=1)] | None = None
    posterior_edge_px: Annotated[list[Point2], Field(min_length=1)] | None = None
    fossa_outline_mm: Annotated[list[Point2], Field(min_length=3)] | None = None
    fossa_outline_px: Annotated[list[Point2], Field(min_length=3)] | None = None
    sourcil_mm: Annotated[list[Point2], Field(min_length=3)] | None = Field(
        None, description="the sourcil from its medial to its lateral end: the socket lies on its circle's sphere"
    )
    sourcil_px: Annotated[list[Point2], Field(min_length=3)] | None = None
    correction: Correction | None = None
    head: Head | None = None

    @model_validator(mode="after")
    def _units_agree(self) -> RadiographGeometry:
        head = self.femoral_head
        px = [
            name
            for name in ("lateral_edge_px", "anterior_edge_px", "posterior_edge_px", "fossa_outline_px", "sourcil_px")
            if getattr(self, name) is not None
        ]
        px += [f"femoral_head.{n}" for n in ("contour_px", "center_px") if getattr(head, n) is not None]
        mm = [
            name
            for name in ("lateral_edge_mm", "anterior_edge_mm", "posterior_edge_mm", "fossa_outline_mm", "sourcil_mm")
            if getattr(self, name) is not None
        ]
        mm += [f"femoral_head.{n}" for n in ("contour_mm", "center_mm") if getattr(head, n) is not None]
        if px and mm:
            raise ValueError(f"coordinates mix mm ({', '.join(mm)}) and pixels ({', '.join(px)})")
        if px and self.pixel_spacing_mm is None:
            raise ValueError("pixel coordinates (_px) need pixel_spacing_mm")
        if mm and self.pixel_spacing_mm is not None:
            raise ValueError("pixel_spacing_mm is given but the coordinates are in mm")
        unit = "px" if px else "mm"
        for edge in ("lateral_edge", "anterior_edge", "posterior_edge"):
            if getattr(self, f"{edge}_{unit}") is None:
                raise ValueError(f"{edge}_{unit} is required")
        return self


class MeshGeometry(ContractModel):
    """An acetabular surface from CT or MRI against a spherical head (one spring per face)."""

    kind: Literal["mesh"]
    side: Side = "right"
    vertices_mm: Annotated[list[Point3], Field(min_length=3)]
    faces: Annotated[list[list[Annotated[int, Field(ge=0)]]], Field(min_length=1)]
    head_center_mm: Point3
    head_radius_mm: Radius
    correction: Correction | None = None
    head: Head | None = None


HipGeometry = Annotated[SphericalCapGeometry | RadiographGeometry | MeshGeometry, Field(discriminator="kind")]


class MeshSettings(ContractModel):
    """Target element area (the seed used about 4,000 elements of ~1 mm² on the acetabulum)."""

    element_area_mm2: Annotated[float, Field(gt=0, le=LIMIT)] = 1.0


class HipLoadCase(ContractModel):
    """The force the femoral head exerts on the acetabulum, joint frame (N)."""

    label: Name
    force_n: Point3


class HipCases(ContractModel):
    cases: Annotated[list[HipLoadCase], Field(min_length=1, max_length=constants.MAX_CASES)]


class Posture(ContractModel):
    """Hip posture, degrees: flexion (knee forward), adduction (knee to the midline),
    internal rotation (about the femur's axis)."""

    flexion_deg: Annotated[float, Field(ge=-90, le=150)] = 0.0
    adduction_deg: Annotated[float, Field(ge=-90, le=90)] = 0.0
    rotation_deg: Annotated[float, Field(ge=-90, le=90)] = 0.0


class PostureKeyframe(Posture):
    cycle_percent: Annotated[float, Field(ge=0, le=100)]


ACTIVITY_NAMES = (
    "slow_walking",
    "normal_walking",
    "fast_walking",
    "upstairs",
    "downstairs",
    "standing_up",
    "sitting_down",
    "knee_bend",
)


class ActivityLoads(ContractModel):
    """An activity of Bergmann et al. (2001) scaled by body weight. The posture is the
    client's (constant ``posture`` or a ``posture_curve`` over the cycle) or, when neither
    is given, the engine's assumed typical posture for the activity."""

    activity: Literal[ACTIVITY_NAMES]  # type: ignore[valid-type]
    body_weight_n: Annotated[float, Field(gt=0, le=5000)]
    frames: Literal["peak", "cycle"] = "peak"
    posture: Posture | None = None
    posture_curve: Annotated[list[PostureKeyframe], Field(min_length=2)] | None = None
    cycle_duration_s: Annotated[float, Field(gt=0, le=600)] | None = Field(
        None, description="s, one cycle; default: the activity's assumed duration (GET /v1/activities)"
    )

    @model_validator(mode="after")
    def _one_posture(self) -> ActivityLoads:
        if self.posture is not None and self.posture_curve is not None:
            raise ValueError("give posture or posture_curve, not both")
        if self.posture_curve is not None:
            pct = [k.cycle_percent for k in self.posture_curve]
            if any(b <= a for a, b in itertools.pairwise(pct)):
                raise ValueError("posture_curve: cycle_percent must increase")
        return self


def _loads_kind(value: object) -> str:
    """Which loads model: a dict when validating, a model instance when serialising."""
    has_cases = "cases" in value if isinstance(value, dict) else hasattr(value, "cases")
    return "cases" if has_cases else "activity"


HipLoads = Annotated[
    Annotated[HipCases, Tag("cases")] | Annotated[ActivityLoads, Tag("activity")],
    Discriminator(_loads_kind),
]


class Metrics(ContractModel):
    """Optional exposure settings: ``threshold_mpa`` gives the overload, the time integral
    of the pressure above it (MPa·s), and the area ever above it."""

    threshold_mpa: Positive | None = None


class CrossCheck(ContractModel):
    """The finite-element twin of the DEA model on one case (docs/continuum.md): ``case``
    is ``"peak"`` (the summary's peak case) or a case label. Seconds of work, not
    milliseconds: the typical hip's takes about 20 s. ``layers``: quadratic elements
    through the thickness, on both refinement levels; by default as many as keep each
    no thicker than two median surface edges (one on the typical hip). More resolve a
    layer thicker than the contact is wide, where a warning asks for them."""

    method: Literal["fe"]
    case: Name = "peak"
    layers: Annotated[int, Field(ge=1, le=constants.MAX_FE_LAYERS)] | None = None


class CapLesion(ContractModel):
    """A necrotic region on the head: every head point within ``half_angle_deg`` of
    ``center`` (a point on the head, mm from the head centre, femur frame = joint frame
    at the neutral posture, before any osteotomy)."""

    center: Point3
    half_angle_deg: Annotated[float, Field(gt=0, le=90)]


class OutlineLesion(ContractModel):
    """A necrotic region on the head inside a closed loop of points on it (mm from the
    head centre, femur frame at neutral, before any osteotomy; the loop's first point is
    not repeated at its end). The region is the side of the loop that holds the loop's
    mean direction; it must lie within a hemisphere."""

    outline_mm: Annotated[list[Point3], Field(min_length=3, max_length=1000)]


class Osteotomy(ContractModel):
    """A femoral osteotomy, degrees: the head and neck turned about the head centre
    relative to the shaft. ``rotation_deg`` about the neck axis (a transtrochanteric
    rotational osteotomy, TRO; + anterior rotation: the head's top turns forward, its
    posterior part up under the roof), ``varus_deg`` about the anterior axis (+ varus: the
    neck-shaft angle falls by as much, the head's lateral part turns up under the roof)."""

    rotation_deg: Annotated[float, Field(ge=-180, le=180)] = 0.0
    varus_deg: Annotated[float, Field(ge=-180, le=180)] = 0.0


def _lesion_kind(value: object) -> str:
    has_outline = "outline_mm" in value if isinstance(value, dict) else hasattr(value, "outline_mm")
    return "outline" if has_outline else "cap"


Lesion = Annotated[
    Annotated[CapLesion, Tag("cap")] | Annotated[OutlineLesion, Tag("outline")],
    Discriminator(_lesion_kind),
]


class Femur(ContractModel):
    """The proximal femur (CONTRACT.md, "Femur additions"), degrees. At the neutral
    posture the neck axis runs from the head centre down the neck: the distal direction
    turned laterally by 180 − ``neck_shaft_angle_deg`` and about the vertical so the head
    is anterior to the neck by ``anteversion_deg``; the bone leaves the head within
    ``alpha_angle_deg`` of it (Nötzli's alpha angle: about 42 normal, above 55 a cam).
    Each left out is assumed (130, 15, 42), and the result says so. On a radiograph the
    neck-shaft angle may instead come from two digitised axes, each two points (lateral,
    superior) in mm or pixels: ``neck_axis_mm`` from the head's end to the neck's base,
    ``shaft_axis_mm`` from proximal to distal (the projected angle, taken as the true one:
    docs/femur.md)."""

    neck_shaft_angle_deg: Annotated[float, Field(ge=90, le=170)] | None = None
    anteversion_deg: Annotated[float, Field(ge=-45, le=75)] | None = None
    alpha_angle_deg: Annotated[float, Field(ge=20, le=100)] | None = None
    neck_axis_mm: Annotated[list[Point2], Field(min_length=2, max_length=2)] | None = None
    shaft_axis_mm: Annotated[list[Point2], Field(min_length=2, max_length=2)] | None = None
    neck_axis_px: Annotated[list[Point2], Field(min_length=2, max_length=2)] | None = None
    shaft_axis_px: Annotated[list[Point2], Field(min_length=2, max_length=2)] | None = None
    lesion: Lesion | None = None
    osteotomy: Osteotomy | None = None

    @model_validator(mode="after")
    def _one_neck_shaft_angle(self) -> Femur:
        axes = [n for n in ("neck_axis_mm", "shaft_axis_mm", "neck_axis_px", "shaft_axis_px") if getattr(self, n)]
        if axes and self.neck_shaft_angle_deg is not None:
            raise ValueError(f"give neck_shaft_angle_deg or the digitised axes ({', '.join(axes)}), not both")
        units = {name.rsplit("_", 1)[1] for name in axes}
        if len(units) > 1:
            raise ValueError("the neck and shaft axes mix mm and pixels (_px)")
        if axes and len(axes) != 2:
            unit = units.pop()
            raise ValueError(f"neck_axis_{unit} and shaft_axis_{unit} go together")
        return self


class HipRequest(ContractModel):
    """``analysis: "hip_contact"`` (seed section 4.2)."""

    analysis: Literal["hip_contact"]
    geometry: HipGeometry
    cartilage: Cartilage = Field(default_factory=LinearCartilage)
    mesh: MeshSettings = Field(default_factory=MeshSettings)
    loads: HipLoads
    solver: SolverSettings = Field(default_factory=SolverSettings)
    metrics: Metrics = Field(default_factory=Metrics)
    cross_check: CrossCheck | None = None
    femur: Femur | None = None


# ---------------------------------------------------------------- analysis "hip_study"

#: What a study may optimise or bound: a hip result's ``summary`` figures and its
#: ``geometry.indices`` (CONTRACT.md, "Planning additions").
SUMMARY_METRICS = (
    "peak_pressure_mpa",
    "mean_pressure_mpa",
    "contact_area_mm2",
    "contact_area_percent",
    "peak_exposure_mpa_s",
    "mean_exposure_mpa_s",
    "peak_overload_mpa_s",
    "overload_area_mm2",
    "edge_force_percent",
    "lesion_peak_pressure_mpa",
    "lesion_exposure_mpa_s",
    "intact_ratio_percent",
)
INDEX_NAMES = (
    "lateral_ce_deg",
    "anterior_coverage_deg",
    "posterior_coverage_deg",
    "anterior_sector_deg",
    "posterior_sector_deg",
    "inclination_deg",
    "anteversion_deg",
    "head_coverage_percent",
    "extrusion_index_percent",
    "tonnis_angle_deg",
    "sourcil_roundness_index_percent",
    "head_sphericity_mm",
    "flexion_deg",
    "extension_deg",
    "abduction_deg",
    "adduction_deg",
    "internal_rotation_90_flexion_deg",
    "external_rotation_deg",
)
SummaryMetric = Literal[SUMMARY_METRICS]  # type: ignore[valid-type]
BoundMetric = Literal[SUMMARY_METRICS + INDEX_NAMES]  # type: ignore[valid-type]


class VaryAxis(ContractModel):
    """One axis of a study's grid: a dotted path into ``base`` (list positions as
    numbers, e.g. ``geometry.correction.lateral_deg``) and the values it takes."""

    path: Annotated[str, Field(min_length=1, max_length=200, pattern=r"^[A-Za-z0-9_]+(\.[A-Za-z0-9_]+)*$")]
    values: Annotated[list[Number], Field(min_length=1, max_length=constants.MAX_VARIANTS)]


class Bound(ContractModel):
    """``min <= metric <= max`` (either may be left out)."""

    metric: BoundMetric
    min: Number | None = None
    max: Number | None = None

    @model_validator(mode="after")
    def _a_bound(self) -> Bound:
        if self.min is None and self.max is None:
            raise ValueError("give min, max or both")
        if self.min is not None and self.max is not None and self.min > self.max:
            raise ValueError(f"min ({self.min:g}) is above max ({self.max:g})")
        return self


#: A refinement's budget in solves when the request does not give one.
REFINE_EVALUATIONS = 24


class Objective(ContractModel):
    """``minimise`` or ``maximise`` one summary metric, ``subject_to`` bounds. ``refine``:
    after the grid, a bounded local search (scipy) from the best variant, of at most
    ``refine_evaluations`` solves."""

    minimise: SummaryMetric | None = None
    maximise: SummaryMetric | None = None
    subject_to: Annotated[list[Bound], Field(max_length=20)] = []
    refine: bool = False
    refine_evaluations: int = Field(
        REFINE_EVALUATIONS,
        ge=1,
        le=200,
        description="with refine: the local search's budget, in solves (each one hip_contact request); "
        "the job's progress and its cost estimate count them",
    )

    @model_validator(mode="after")
    def _one_goal(self) -> Objective:
        if (self.minimise is None) == (self.maximise is None):
            raise ValueError("give exactly one of: minimise, maximise")
        return self

    @property
    def metric(self) -> str:
        return self.minimise or self.maximise  # type: ignore[return-value]


class HipStudyRequest(ContractModel):
    """``analysis: "hip_study"``: a grid of variants of a ``hip_contact`` request."""

    analysis: Literal["hip_study"]
    base: HipRequest
    vary: Annotated[list[VaryAxis], Field(min_length=1, max_length=4)]
    objective: Objective | None = None


# ---------------------------------------------------------------- analysis "hip_cohort"

#: What a cohort's statistics may be taken of: a hip result's summary figures and indices.
COHORT_METRICS = SUMMARY_METRICS + INDEX_NAMES
CohortMetric = Literal[COHORT_METRICS]  # type: ignore[valid-type]
#: The statistics a cohort request that names none gets.
DEFAULT_COHORT_STATISTICS = ("peak_pressure_mpa", "contact_area_percent", "peak_exposure_mpa_s", "lateral_ce_deg")
MemberRequest = Annotated[HipRequest | HipStudyRequest, Field(discriminator="analysis")]


class CohortMember(ContractModel):
    """One hip of a cohort: its ``id`` (the registry's or the trial's pseudonymous
    reference, unique in the cohort) and its whole ``hip_contact`` or ``hip_study``
    request, solved as a unit of work of its own."""

    id: Annotated[str, Field(min_length=1, max_length=64, pattern=r"^[A-Za-z0-9_.:-]+$")]
    request: MemberRequest


class HipCohortRequest(ContractModel):
    """``analysis: "hip_cohort"``: many hips at once, each member solved on its own (on any
    worker of a service), and the cohort's ``statistics`` of the named figures (each a
    summary metric or an index; a study member's are its best variant's)."""

    analysis: Literal["hip_cohort"]
    members: Annotated[list[CohortMember], Field(min_length=1, max_length=constants.MAX_COHORT_MEMBERS)]
    statistics: Annotated[list[CohortMetric], Field(min_length=1, max_length=len(COHORT_METRICS))] = list(
        DEFAULT_COHORT_STATISTICS
    )


def at_member(k: int, member_id: str, problem: FieldProblem) -> FieldProblem:
    """A cohort member request's problem as the cohort's: its field under
    ``members[k].request``, its message naming the member."""
    field = f"members[{k}].request" + (f".{problem.field}" if problem.field else "")
    return FieldProblem(field, f"member {member_id!r}: {problem.message}")


_MEMBER = re.compile(r"^members\[(\d+)\]")


def name_members(error: InputError, data: object) -> InputError:
    """``error`` with each problem inside a cohort member (``members[k]....``) saying the
    member's id first ("member 'p004': ..."), when ``data`` gives it one: a registry
    finds its hip by its id, not by its place in the list."""
    members = data.get("members") if isinstance(data, dict) else None
    members = members if isinstance(members, list) else []
    problems = []
    for problem in error.problems:
        match = _MEMBER.match(problem.field)
        k = int(match.group(1)) if match else len(members)
        member_id = members[k].get("id") if k < len(members) and isinstance(members[k], dict) else None
        if isinstance(member_id, str) and not problem.message.startswith("member "):
            problem = FieldProblem(problem.field, f"member {member_id[:64]!r}: {problem.message}")
        problems.append(problem)
    return InputError(problems)
