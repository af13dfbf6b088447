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

from .schemas import ACTIVITY_NAMES, Objective

Status = Literal["converged", "not_converged", "unstable"]
Region = Literal["lateral_roof", "anterior_horn", "medial_roof", "posterior_horn"]


class ResultModel(BaseModel):
    model_config = ConfigDict(extra="forbid", json_schema_serialization_defaults_required=True)


# ---------------------------------------------------------------- hip_contact


class CorrectionResult(ResultModel):
    lateral_deg: float
    anterior_deg: float
    anteversion_deg: float


class CoverageIndices(ResultModel):
    """Measured on the (corrected) socket's rim, degrees (``hip.indices``); null where
    the rim does not cross the index's plane (a warning says so)."""

    lateral_ce_deg: float | None = Field(description="frontal plane, from superior toward lateral (Wiberg)")
    anterior_coverage_deg: float | None = Field(description="sagittal plane, from superior toward anterior")
    posterior_coverage_deg: float | None = Field(description="sagittal plane, from superior toward posterior")
    anterior_sector_deg: float | None = Field(description="transverse plane, from medial toward anterior (AASA)")
    posterior_sector_deg: float | None = Field(description="transverse plane, from medial toward posterior (PASA)")
    inclination_deg: float | None = Field(description="opening axis against inferior (Murray, anatomic)")
    anteversion_deg: float | None = Field(description="atan2(n_x, n_z) of the opening axis n (Murray, anatomic)")
    head_coverage_percent: float = Field(description="articular area / 2 pi R^2 x 100")
    extrusion_index_percent: float | None = Field(
        None, description="AP projection: head width lateral to the rim's most lateral point / 2R x 100"
    )
    tonnis_angle_deg: float | None = Field(
        None, description="the sourcil's medial-to-lateral line against horizontal; null without geometry.sourcil_mm"
    )
    sourcil_roundness_index_percent: float | None = Field(
        None, description="Kitamura et al.'s SRI, (A/B) x 100 - 50; 0 for a spherical sourcil; null without one"
    )
    head_sphericity_mm: float = Field(0.0, description="the head surface's largest distance from its fitted sphere")
    flexion_deg: float | None = Field(None, description="range_of_motion.flexion_deg (null: no rim met within 180)")
    extension_deg: float | None = Field(None, description="range_of_motion.extension_deg")
    abduction_deg: float | None = Field(None, description="range_of_motion.abduction_deg")
    adduction_deg: float | None = Field(None, description="range_of_motion.adduction_deg")
    internal_rotation_90_flexion_deg: float | None = Field(
        None, description="range_of_motion.internal_rotation_90_flexion_deg"
    )
    external_rotation_deg: float | None = Field(None, description="range_of_motion.external_rotation_deg")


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
    correction: CorrectionResult | None = Field(None, description="the virtual osteotomy applied, if any")
    indices: CoverageIndices = Field(description="always present; an index the rim does not give is null")
    warnings: list[str]


class HipMesh(ResultModel):
    """The articular surface, joint frame relative to the head centre (mm)."""

    vertices_mm: list[list[float]]
    faces: list[list[int]]
    centroids_mm: list[list[float]]
    areas_mm2: list[float]
    regions: list[Region]
    exposure_mpa_s: list[float] | None = Field(
        None, description="per element, the pressure's integral over the cycle (activity cycles only)"
    )
    overload_mpa_s: list[float] | None = Field(
        None, description="per element, the integral of max(p - threshold, 0) (a cycle and a threshold)"
    )


class HipLoadsResult(ResultModel):
    activity: Literal[ACTIVITY_NAMES] | None = Field(  # type: ignore[valid-type]
        description="the activity the frames are of (null for explicit cases)"
    )
    body_weight_n: float | None
    posture_assumed: bool = Field(description="true when the posture is the engine's assumed one, not the client's")
    cycle_duration_s: float | None = Field(None, description="one cycle of the activity (s)")
    cycle_duration_assumed: bool = Field(False, description="true when it is the activity's assumed default")


class PostureResult(ResultModel):
    flexion: float
    adduction: float
    rotation: float


class HipCaseFigures(ResultModel):
    """One load case (frame), its figures: a case of the summary view (``view=summary``)."""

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
    edge_force_percent: float | None = Field(
        None, description="the share of the contact force on the elements that touch the rim, x 100"
    )
    warnings: list[str] = Field(default_factory=list, description="e.g. edge loading: the peak element touches the rim")
    impinges: bool = Field(
        False, description="this frame's posture brings the femoral neck within the alpha angle of the rim"
    )


class HipCase(HipCaseFigures):
    """One load case (frame). ``pressure_mpa`` has one value per ``mesh.faces``."""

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
    mean_pressure_mpa: float | None = Field(None, description="area-weighted over the contact, at the peak case")
    contact_area_mm2: float | None = Field(None, description="at the peak case")
    peak_exposure_mpa_s: float | None = Field(None, description="the largest element exposure over the cycle")
    mean_exposure_mpa_s: float | None = Field(None, description="area-weighted over the articular surface")
    peak_overload_mpa_s: float | None = Field(None, description="with metrics.threshold_mpa, over a cycle")
    overload_area_mm2: float | None = Field(None, description="elements ever above metrics.threshold_mpa")
    threshold_mpa: float | None = None
    edge_force_percent: float | None = Field(None, description="at the peak case")
    impinging_frames: int = Field(0, description="cases whose posture impinges (cases[i].impinges)")
    lesion_peak_pressure_mpa: float | None = Field(None, description="lesion.peak_pressure_mpa (null: no lesion)")
    lesion_exposure_mpa_s: float | None = Field(None, description="lesion.exposure_mpa_s")
    intact_ratio_percent: float | None = Field(None, description="lesion.intact_ratio_percent")
    warnings: list[str] = Field(
        default_factory=list,
        description="the peak case's warnings, frames with their peak at the rim, frames without an equilibrium",
    )


class FeRefinement(ResultModel):
    levels: int = Field(description="levels solved (the last is the result)")
    peak_change_percent: float | None = Field(
        description="100 (last − previous) / last of the FE peak: how far the last refinement moved it"
    )
    splits: list[int] = Field(description="times each DEA triangle was cut in four, per level")
    layers: list[int] = Field(description="quadratic elements through the thickness, per level")
    dofs: list[int]
    peak_pressure_mpa: list[float | None] = Field(
        description="the FE peak (per DEA element) at each level (null where it did not converge)"
    )


class CrossCheckFigures(ResultModel):
    """The finite-element twin's figures (a summary view's ``cross_check``)."""

    method: Literal["fe"]
    case: str
    status: Literal["converged", "not_converged"]
    message: str | None
    peak_pressure_mpa: float | None
    mean_pressure_mpa: float | None = Field(description="force over the FE contact area")
    contact_area_mm2: float | None
    contact_area_percent: float | None
    peak_difference_percent: float | None = Field(description="100 (DEA − FE) / FE; null if either failed")
    area_difference_percent: float | None = Field(description="100 (DEA − FE) / FE")
    dofs: int = Field(description="degrees of freedom of the last level")
    seconds: float
    refinement: FeRefinement
    element: str
    youngs_modulus_mpa: float
    poisson_ratio: float
    force_balance_error_n: float = Field(description="|Σ p_T n_T A_T − F| of the FE pressures")
    max_penetration_mm: float
    head_displacement_mm: list[float]
    tetrahedra: int
    linear_solver: Literal["pardiso", "superlu"]
    warnings: list[str]


class CrossCheckResult(CrossCheckFigures):
    """The finite-element twin of the DEA model on one case (``cross_check`` in the request)."""

    pressure_mpa: list[float] | None = Field(description="FE contact pressure per element of mesh.faces")


class ImpingementRegions(ResultModel):
    """The rim's region the femoral neck meets at the end of each motion (null: none)."""

    flexion_deg: Region | None
    extension_deg: Region | None
    abduction_deg: Region | None
    adduction_deg: Region | None
    internal_rotation_90_flexion_deg: Region | None
    external_rotation_deg: Region | None


class FemurResult(ResultModel):
    """The femur the range of motion is for (``femur`` in the request, values left out
    assumed: listed in ``assumed``)."""

    neck_shaft_angle_deg: float
    anteversion_deg: float
    alpha_angle_deg: float
    neck_axis: list[float] = Field(description="unit, from the head centre down the neck, neutral posture")
    assumed: list[Literal["neck_shaft_angle_deg", "anteversion_deg", "alpha_angle_deg"]]


class RangeOfMotion(ResultModel):
    """The impingement-free range of motion after the correction, degrees from the
    neutral posture: each motion's largest angle before a rim point comes within the
    alpha angle of the turned neck axis (bone on bone; the labrum left out); null where
    no rim is met within 180 degrees, or the surface has no rim (``hip.femur``)."""

    flexion_deg: float | None
    extension_deg: float | None
    abduction_deg: float | None
    adduction_deg: float | None
    internal_rotation_90_flexion_deg: float | None = Field(description="internal rotation with the hip flexed 90")
    external_rotation_deg: float | None
    impingement_region: ImpingementRegions
    femur: FemurResult


class FemoralHeadResult(ResultModel):
    """The femoral head's map: the head meshed in the femur frame (the joint frame at the
    neutral posture, relative to the head centre), each frame's socket pressure carried
    onto it through that frame's posture (``hip.head_map``)."""

    vertices_mm: list[list[float]]
    faces: list[list[int]]
    areas_mm2: list[float]
    peak_pressure_mpa: list[float] | None = Field(description="per face, the largest over the converged cases")
    exposure_mpa_s: list[float] | None = Field(description="per face, over a cycle of converged frames")


class LesionFigures(ResultModel):
    """A necrotic lesion's figures (a summary view's ``lesion``)."""

    area_mm2: float
    jic_type: Literal["A", "B", "C1", "C2"] = Field(
        description="JIC (Sugano 2002) on the AP projection at the neutral posture, against the weight-bearing portion"
    )
    peak_pressure_mpa: float | None = Field(description="the largest on a face mostly inside it, over the cases")
    exposure_mpa_s: float | None = Field(description="area-weighted over the lesion, over a cycle")
    intact_ratio_percent: float | None = Field(
        description="at the peak case: the head's contact area outside the lesion / its contact area x 100"
    )


class LesionResult(LesionFigures):
    """A necrotic lesion on the femoral head (``femur.lesion``), after any osteotomy
    (``hip.lesion``)."""

    faces: list[int] = Field(description="the femoral_head faces mostly inside the lesion")


class HipResult(ResultModel):
    """``analysis: "hip_contact"``: the articular surface, every case's pressure map, a summary."""

    analysis: Literal["hip_contact"]
    engine_version: str
    geometry: HipGeometryResult
    mesh: HipMesh
    loads: HipLoadsResult
    cases: list[HipCase]
    summary: HipSummary
    cross_check: CrossCheckResult | None = Field(None, description="with the request's cross_check")
    range_of_motion: RangeOfMotion | None = None
    femoral_head: FemoralHeadResult | None = None
    lesion: LesionResult | None = Field(None, description="with femur.lesion")


# ---------------------------------------------------------------- hip_study


class StudyAxis(ResultModel):
    path: str
    values: list[float]


class StudyVariant(ResultModel):
    """One variant of the grid, in grid order (first axis slowest)."""

    values: list[float] = Field(description="one value per axis")
    status: Literal["converged", "not_converged"] = Field(description="converged: every case of it converged")
    summary: HipSummary
    indices: CoverageIndices
    feasible: bool = Field(description="converged, with the objective's metric and every bound met")
    violations: list[str] = Field(description="why it is not feasible")
    message: str | None = Field(description="for a variant without an equilibrium in some case: which, and why")
    warnings: list[str] = Field(
        default_factory=list, description="the variant's geometry warnings (its summary carries the result's)"
    )


class StudyBest(ResultModel):
    variant: int = Field(description="index into variants")
    values: list[float]


class StudySummary(ResultModel):
    variants: int
    converged: int
    feasible: int
    best_value: float | None = Field(description="the objective's metric at the best variant")
    baseline_value: float | None = Field(description="the objective's metric at the baseline")


class StudyRefined(ResultModel):
    """What the bounded local search from the best variant found."""

    values: list[float]
    improved: bool = Field(description="true when it beats the grid's best (feasible)")
    value: float | None
    evaluations: int = Field(description="solves the search made")
    search_message: str
    status: Literal["converged", "not_converged"] | None = None
    summary: HipSummary | None = None
    indices: CoverageIndices | None = None
    feasible: bool | None = None


class HipStudyResult(ResultModel):
    """``analysis: "hip_study"``: every variant's summary and indices, the best under the
    bounds, and complete results of the baseline and the best (and the refined)."""

    analysis: Literal["hip_study"]
    engine_version: str
    axes: list[StudyAxis]
    objective: Objective | None = Field(description="the request's, echoed")
    variants: list[StudyVariant]
    best: StudyBest | None = Field(description="null without an objective or a feasible variant")
    summary: StudySummary
    refined: StudyRefined | None = Field(description="with objective.refine and a best variant")
    baseline: HipResult = Field(description="the base request as given")
    best_result: HipResult | None
    refined_result: HipResult | None = Field(description="when the refinement improved on the grid's best")


# ---------------------------------------------------------------- hip_cohort


class CohortMemberResult(ResultModel):
    """One member of a cohort, in the request's order."""

    id: str
    status: Literal["succeeded", "failed"]
    message: str | None = Field(description="why the member failed (null when it succeeded)")
    summary: HipSummary | None = Field(description="its hip result's (a study's: its refined or best variant's)")
    indices: CoverageIndices | None


class CohortStatistic(ResultModel):
    """One figure over the members that succeeded and have it (sd: sample, n − 1; the
    percentiles by linear interpolation). Null where undefined (n 0; sd of one)."""

    n: int
    mean: float | None
    sd: float | None
    median: float | None
    p5: float | None
    p95: float | None
    min: float | None
    max: float | None


class CohortSummary(ResultModel):
    members: int
    succeeded: int
    failed: int


class HipCohortResult(ResultModel):
    """``analysis: "hip_cohort"``: each member's figures (or why it failed) and the
    statistics of the figures the request named."""

    analysis: Literal["hip_cohort"]
    engine_version: str
    members: list[CohortMemberResult]
    statistics: dict[str, CohortStatistic] = Field(description="by figure name, in the request's order")
    summary: CohortSummary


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


Result = Annotated[HipResult | HipStudyResult | HipCohortResult | RbsmResult, Field(discriminator="analysis")]


class ContractResult(RootModel[Result]):
    """A result of any analysis (``analysis`` tells which)."""


# ---------------------------------------------------------------- views (``view=summary``)


class HipSummaryView(ResultModel):
    """A hip_contact result without its per-element arrays (``outputs.views``)."""

    analysis: Literal["hip_contact"]
    engine_version: str
    geometry: HipGeometryResult
    loads: HipLoadsResult
    cases: list[HipCaseFigures]
    summary: HipSummary
    cross_check: CrossCheckFigures | None = None
    range_of_motion: RangeOfMotion | None = None
    lesion: LesionFigures | None = None


class StudyMemberSummary(ResultModel):
    """A study member's figures: its summary, indices, correction and range of motion."""

    summary: HipSummary
    indices: CoverageIndices
    correction: CorrectionResult | None
    range_of_motion: RangeOfMotion | None


class HipStudySummaryView(ResultModel):
    """A hip_study result with its baseline, best and refined reduced to their figures."""

    analysis: Literal["hip_study"]
    engine_version: str
    axes: list[StudyAxis]
    objective: Objective | None
    variants: list[StudyVariant]
    best: StudyBest | None
    summary: StudySummary
    refined: StudyRefined | None
    baseline: StudyMemberSummary
    best_result: StudyMemberSummary | None
    refined_result: StudyMemberSummary | None


class InterfaceName(ResultModel):
    interface: str | None


class RbsmCaseFigures(RbsmCase):
    """An rbsm case with each interface named only (its springs' arrays left out)."""

    springs: list[InterfaceName] | None  # type: ignore[assignment]


class RbsmSummaryView(RbsmResult):
    cases: list[RbsmCaseFigures]  # type: ignore[assignment]


SummaryView = Annotated[
    HipSummaryView | HipStudySummaryView | HipCohortResult | RbsmSummaryView, Field(discriminator="analysis")
]


class ContractSummaryView(RootModel[SummaryView]):
    """``GET /v1/jobs/{id}/result?view=summary``: a result without its per-element arrays."""
