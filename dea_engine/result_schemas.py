"""The result contract (``CONTRACT.md``, v1) as Pydantic models: what ``run`` returns.

The engine builds its results as plain dicts (fast: no model per case); these models
describe them for the OpenAPI document, so that generated clients get typed results,
and the tests check every result the engine makes against them. Fields may be added
(extra fields are allowed, as the contract promises additions); none is renamed.

Units: mm, N, MPa, degrees (radians where a name says ``_rad``). A figure that a case
without an equilibrium cannot have is null (its ``status`` and ``message`` say why).
"""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import BaseModel, ConfigDict, Field, RootModel

Status = Literal["converged", "not_converged", "unstable"]
Region = Literal["lateral_roof", "anterior_horn", "medial_roof", "posterior_horn"]


class ResultModel(BaseModel):
    model_config = ConfigDict(extra="allow")


# ---------------------------------------------------------------- hip_contact


class HipGeometryResult(ResultModel):
    side: Literal["right", "left"]
    head_center_mm: list[float] = Field(description="the head centre in the input's coordinates")
    head_radius_mm: float
    articular_area_mm2: float
    elements: int
    ce_angle_deg: float | None = Field(description="Wiberg's CE angle, from a radiograph")
    fit_rms_mm: float | None = Field(description="RMS residual of the head contour's circle fit")
    pole: list[float] = Field(description="unit vector: the socket's deepest direction")
    region_areas_mm2: dict[str, float]
    warnings: list[str]


class HipMesh(ResultModel):
    """The articular surface, joint frame relative to the head centre (mm)."""

    vertices_mm: list[list[float]]
    faces: list[list[int]]
    centroids_mm: list[list[float]]
    areas_mm2: list[float]
    regions: list[Region]


class HipLoadsResult(ResultModel):
    activity: str | None
    body_weight_n: float | None
    posture_assumed: bool = Field(description="true when the posture is the engine's assumed one, not the client's")


class PostureResult(ResultModel):
    flexion: float
    adduction: float
    rotation: float


class HipCase(ResultModel):
    """One load case (frame). ``pressure_mpa`` has one value per ``mesh.faces``."""

    label: str
    status: Status
    message: str | None
    force_n: list[float]
    iterations: int
    cycle_percent: float | None
    contact_force_percent_bw: float | None
    posture_deg: PostureResult | None = None
    peak_pressure_mpa: float | None
    peak_location_mm: list[float] | None
    peak_region: Region | None
    mean_pressure_mpa: float | None
    contact_area_mm2: float | None
    contact_area_percent: float | None
    center_of_pressure_mm: list[float] | None
    head_displacement_mm: list[float] | None
    force_balance_error_n: float | None
    pressure_mpa: list[float] | None


class HipSummary(ResultModel):
    peak_pressure_mpa: float | None
    peak_case: str | None
    peak_region: Region | None
    cycle_percent: float | None
    contact_area_percent: float | None
    contact_force_percent_bw: float | None
    cases_converged: int
    cases: int


class HipResult(ResultModel):
    """``analysis: "hip_contact"``: the articular surface, every case's pressure map, a summary."""

    analysis: Literal["hip_contact"]
    engine_version: str
    geometry: HipGeometryResult
    mesh: HipMesh
    loads: HipLoadsResult
    cases: list[HipCase]
    summary: HipSummary


# ---------------------------------------------------------------- rbsm


class BodyResult(ResultModel):
    displacement_mm: list[float]
    rotation_rad: float | list[float] = Field(description="a number in 2D, a vector in 3D")
    reaction_force_n: list[float] | None = Field(None, description="fixed bodies only")


class SpringsResult(ResultModel):
    """One interface's springs, in its ``points_mm`` order. Shear and slip are numbers in
    2D, vectors in 3D."""

    interface: str | None
    normal_stress_mpa: list[float] = Field(description="compression positive")
    shear_stress_mpa: list[float] | list[list[float]]
    state: list[Literal["closed", "open"]]
    slip_mm: list[float] | list[list[float]] = Field(description="tangential relative displacement (micromotion)")


class ZoneResult(ResultModel):
    interface: str | None
    mean_normal_stress_mpa: float
    sum_normal_stress_mpa: float
    normal_force_n: float
    max_slip_mm: float
    closed_fraction: float


class RbsmCase(ResultModel):
    label: str
    status: Status
    message: str | None
    iterations: int
    contact_changes: int
    residuals: list[float]
    bodies: dict[str, BodyResult] | None
    springs: list[SpringsResult] | None
    zones: dict[str, ZoneResult] | None
    force_balance_error_n: float | None
    moment_balance_error_nmm: float | None
    warnings: list[str]


class RbsmResult(ResultModel):
    """``analysis: "rbsm"``: per case, the bodies' displacements and the springs' stresses."""

    analysis: Literal["rbsm"]
    engine_version: str
    dimension: Literal[2, 3]
    cases: list[RbsmCase]


Result = Annotated[HipResult | RbsmResult, Field(discriminator="analysis")]


class ContractResult(RootModel[Result]):
    """A result of either analysis (``analysis`` tells which)."""
