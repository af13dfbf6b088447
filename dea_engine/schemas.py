"""The request contract (``CONTRACT.md``, v1) as Pydantic models.

These models check a request's structure (field names, types, finite numbers, signs);
the analyses check what needs the numbers together (lengths that agree, bodies that
exist, normals that are not zero) when they turn the request into arrays. Both report
bad input as ``InputError`` with the JSON path of each bad field. The service validates
its request bodies with these same models, so the contract has one definition.

Units: mm, N, MPa, degrees (radians only where a name says ``_rad``).
"""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import BaseModel, ConfigDict, Field, ValidationError, model_validator

from . import constants
from .errors import FieldProblem, InputError, json_path

Positive = Annotated[float, Field(gt=0)]
NonNegative = Annotated[float, Field(ge=0)]
Vector = list[float]
Name = Annotated[str, Field(min_length=1, max_length=200)]


class ContractModel(BaseModel):
    """Unknown fields are refused, numbers must be finite, and models are immutable."""

    model_config = ConfigDict(extra="forbid", allow_inf_nan=False, frozen=True)


# ---------------------------------------------------------------- cartilage and springs


class LinearCartilage(ContractModel):
    """Linear elastic layer: ``k = E'/h``, ``E' = (1−ν)E/((1+ν)(1−2ν))`` (seed eq. 10, 13)."""

    model: Literal["linear"] = "linear"
    youngs_modulus_mpa: Positive = 11.85
    poisson_ratio: Annotated[float, Field(ge=0, lt=0.5)] = 0.45
    thickness_mm: Positive = 2.66


class NonlinearCartilage(ContractModel):
    """Volokh/Ateshian law, exact (eq. 15) or cubic (eq. 16–18), or the Bei–Fregly log
    law ``p = −H_A0 ln(1 − e)``; ``aggregate_modulus_mpa`` is the small-strain modulus of each."""

    model: Literal["nonlinear"]
    aggregate_modulus_mpa: Positive = 0.6
    beta: NonNegative = 0.3
    law: Literal["exact", "cubic", "log"] = "exact"
    thickness_mm: Positive = 2.66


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
    areas_mm2: list[float]
    gaps_mm: list[float] | None = None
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
    moment_nmm: float | Vector = 0.0


class RbsmLoads(ContractModel):
    cases: Annotated[list[RbsmLoadCase], Field(min_length=1, max_length=constants.MAX_CASES)]


class RbsmRequest(ContractModel):
    """``analysis: "rbsm"``: the general rigid-body-spring model of seed section 2."""

    analysis: Literal["rbsm"]
    dimension: Literal[2, 3]
    bodies: Annotated[list[Body], Field(min_length=2)]
    interfaces: Annotated[list[Interface], Field(min_length=1)]
    loads: RbsmLoads
    solver: SolverSettings = SolverSettings()


def problems_from_validation(error: ValidationError, prefix: tuple[str | int, ...] = ()) -> InputError:
    """Turn Pydantic's errors into an ``InputError`` of JSON paths and plain reasons."""
    problems = []
    for item in error.errors(include_url=False):
        loc = tuple(part for part in item["loc"] if not (isinstance(part, str) and part.startswith("function-")))
        message = item["msg"].removeprefix("Value error, ")
        if item["type"] == "extra_forbidden":
            message = "unknown field (not part of the contract)"
        problems.append(FieldProblem(json_path(prefix + loc), message))
    return InputError(problems)


def parse(model: type[ContractModel], data: object) -> ContractModel:
    """Validate ``data`` against ``model``, raising ``InputError`` on bad input."""
    try:
        return model.model_validate(data)
    except ValidationError as exc:
        raise problems_from_validation(exc) from None
