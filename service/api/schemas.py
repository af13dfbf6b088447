"""API models (Pydantic), apart from the ORM models. The request bodies are the
contract's own models (``dea_engine.schemas``), so the engine, the command line and
the service accept exactly the same documents."""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import BaseModel, ConfigDict, Field

from dea_engine.result_schemas import CoverageIndices
from dea_engine.schemas import (
    ACTIVITY_NAMES,
    HipCohortRequest,
    HipGeometry,
    HipRequest,
    HipStudyRequest,
    MeshSettings,
    RbsmRequest,
)

ContractRequest = Annotated[
    RbsmRequest | HipRequest | HipStudyRequest | HipCohortRequest, Field(discriminator="analysis")
]

JobStatus = Literal["queued", "running", "succeeded", "failed", "cancelled"]

#: Printable ASCII, no space: what an Idempotency-Key may hold (no NUL, nothing the
#: database cannot store).
IDEMPOTENCY_KEY = r"^[!-~]{1,128}$"
#: A patient reference (header ``Patient-Ref``, query ``patient_ref``): no names, no NUL.
PATIENT_REF = r"^[A-Za-z0-9._-]{1,64}$"

EXAMPLE_REQUEST = {
    "analysis": "hip_contact",
    "geometry": {
        "kind": "spherical_cap",
        "center_mm": [0, 0, 0],
        "radius_mm": 25.0,
        "axis": [0, 1, 0],
        "half_angle_deg": 90,
    },
    "loads": {"cases": [{"label": "axial", "force_n": [0, 2000, 0]}]},
}


class Progress(BaseModel):
    done: int = Field(
        description="frames (load cases) solved; for a hip_study, variants solved; for a hip_cohort, members "
        "finished (succeeded or failed)"
    )
    total: int = Field(
        description="frames (load cases) in the job, a hip_study's variants (with its baseline and its "
        "refinement's solves at most), or a hip_cohort's members, known from its submission"
    )


class JobLinks(BaseModel):
    self: str
    result: str


class Estimate(BaseModel):
    """A job's cost as estimated at its submission (``dea_engine.cost``: models of runs
    measured on the project's 2-core machine, not bounds)."""

    solver_seconds: float = Field(description="seconds of one worker's solving")
    memory_mb: float = Field(description="the computing process's peak memory, MB")
    fe_memory_mb: float | None = Field(None, description="the finite-element cross-check's part of it, MB")


class JobOut(BaseModel):
    """A job's state. Times are ISO 8601, UTC."""

    model_config = ConfigDict(
        json_schema_extra={
            "examples": [
                {
                    "id": "3f2c0a9e5b7d4c1f8e6a2b9d0c4e7f1a",
                    "status": "queued",
                    "analysis": "hip_contact",
                    "created_at": "2026-12-14T17:00:00.000000Z",
                    "started_at": None,
                    "finished_at": None,
                    "attempts": 0,
                    "progress": {"done": 0, "total": 0},
                    "error": None,
                    "links": {
                        "self": "/v1/jobs/3f2c0a9e5b7d4c1f8e6a2b9d0c4e7f1a",
                        "result": "/v1/jobs/3f2c0a9e5b7d4c1f8e6a2b9d0c4e7f1a/result",
                    },
                }
            ]
        }
    )

    id: str
    status: JobStatus
    analysis: str
    created_at: str
    started_at: str | None
    finished_at: str | None
    attempts: int = Field(description="times a worker has taken the job")
    progress: Progress
    error: str | None = Field(description="why the last attempt failed, if it did")
    patient_ref: str | None = Field(None, description="the client's opaque reference (never a name)")
    estimate: Estimate | None = Field(None, description="its cost as estimated at submission (null before 0004)")
    links: JobLinks


class JobList(BaseModel):
    items: list[JobOut]
    next_cursor: str | None = Field(description="pass as `cursor` for the next page; null on the last")


class FieldError(BaseModel):
    field: str = Field(description="JSON path of the bad field, e.g. geometry.radius_mm")
    message: str


class Problem(BaseModel):
    """RFC 9457 problem details (``application/problem+json``)."""

    type: str = "about:blank"
    title: str
    status: int
    detail: str | None = None
    errors: list[FieldError] = []


class PreviewRequest(BaseModel):
    """What a front-end sends while a clinician digitises: the geometry (and mesh size)."""

    model_config = ConfigDict(
        extra="forbid",
        json_schema_extra={"examples": [{"geometry": EXAMPLE_REQUEST["geometry"], "mesh": {"element_area_mm2": 1.0}}]},
    )

    geometry: HipGeometry
    mesh: MeshSettings = Field(default_factory=MeshSettings)


class Preview(BaseModel):
    side: str
    head_center_mm: list[float]
    head_radius_mm: float
    fit_rms_mm: float | None
    ce_angle_deg: float | None
    articular_area_mm2: float
    elements: int
    region_areas_mm2: dict[str, float]
    indices: CoverageIndices = Field(description="coverage indices of the (corrected) socket")
    warnings: list[str]


class Health(BaseModel):
    status: Literal["ok"]


class Readiness(BaseModel):
    status: Literal["ready", "not_ready"]
    database: bool
    migrations_at_head: bool
    live_workers: int
    auth: Literal["keys", "keyless"] = Field(
        description="keys: every /v1 request needs an API key; keyless: none is needed (loopback only)"
    )


class ShareIn(BaseModel):
    """A read-only link to this job (CONTRACT.md, "Sharing and views")."""

    model_config = ConfigDict(extra="forbid", json_schema_extra={"examples": [{"expires_in_s": 604800}]})

    expires_in_s: int = Field(
        604800, ge=60, le=90 * 24 * 3600, description="the link's lifetime, seconds: a minute to 90 days (a week)"
    )


class ShareInfo(BaseModel):
    """A share as listed: never its token (it is shown once, when made)."""

    id: str
    job_id: str
    shared_by: str = Field(description="the name of the API key that made it")
    created_at: str
    expires_at: str
    revoked_at: str | None
    active: bool = Field(description="neither revoked nor expired")


class ShareOut(ShareInfo):
    """A new share: its token, shown this once, and the viewer's link with it."""

    token: str = Field(description="a bearer token that may only read this job (GET)")
    viewer_url: str = Field(description="the viewer on this job, the token in the fragment (never sent in a URL)")


class ShareList(BaseModel):
    items: list[ShareInfo]


class ShareSelf(BaseModel):
    """The share link a request carries: what it reads, who shared it and until when."""

    id: str
    job_id: str
    shared_by: str
    expires_at: str


class Posture(BaseModel):
    model_config = ConfigDict(extra="forbid")

    flexion_deg: float
    adduction_deg: float
    rotation_deg: float


class PostureKeyframes(BaseModel):
    """Each angle's keyframes: [cycle %, degrees] pairs, linearly interpolated."""

    model_config = ConfigDict(extra="forbid")

    flexion_deg: list[tuple[float, float]]
    adduction_deg: list[tuple[float, float]]
    rotation_deg: list[tuple[float, float]]


class Activity(BaseModel):
    """An activity preset (``loads.activity``): what is measured and what assumed."""

    model_config = ConfigDict(extra="forbid")

    name: Literal[ACTIVITY_NAMES]  # type: ignore[valid-type]
    description: str
    force_source: str = Field(description="the published data the forces are digitised from")
    force_is: str
    bergmann_code: str
    peak_force_percent_bw: float
    peak_cycle_percent: float
    frames: int
    posture_is: str
    posture_at_peak_deg: Posture
    posture_keyframes: PostureKeyframes = Field(description="the assumed typical posture over the cycle")
    cycle_duration_s: float
    cycle_duration_is: str
