"""``/v1/jobs/{id}/result``: the contract result, and a hip result's PNG, GLB, viewer
frames and VTK file."""

from __future__ import annotations

from typing import Annotated, Literal

import orjson
from fastapi import APIRouter, Query, Request, Response
from fastapi.responses import StreamingResponse

from dea_engine.result_schemas import ContractResult, ContractSummaryView
from service.api import jobs
from service.api.dependencies import ClientDep, Database, DatabaseDep, SettingsDep
from service.api.errors import ERRORS
from service.api.problems import documented
from service.api.streaming import gunzipped, spooled, stored_result, stored_size
from service.core.settings import Settings
from service.core.store import unpack

router = APIRouter(prefix="/v1/jobs/{job_id}", tags=["jobs"])

NOT_READY = documented("the job has not succeeded: not finished, failed or cancelled")
NOT_DRAWN = documented(
    "the job has not succeeded, is not a hip_contact or hip_study result, has no case that converged "
    "(pictures), has more elements than DEA_MAX_PICTURE_ELEMENTS, or (compare=fe) has no converged "
    "finite-element cross-check"
)
#: A case label, as the contract's ``Name`` (1 to 200 characters).
CaseLabel = Annotated[str | None, Query(min_length=1, max_length=200, description="a case label (default: the peak)")]
#: Which complete result of a hip_study to draw.
StudyVariant = Annotated[
    Literal["baseline", "best", "refined"] | None,
    Query(
        description="a hip_study's baseline, best or refined variant. Without it, result.png of a study is "
        "its grid (the objective over the first two axes), and result.glb is the best's (the baseline's "
        "without one)"
    ),
]


def _binary(media_type: str, description: str) -> dict:
    return {"content": {media_type: {"schema": {"type": "string", "format": "binary"}}}, "description": description}


@router.get(
    "/result",
    responses=ERRORS
    | {
        200: {
            "model": ContractResult | ContractSummaryView,
            "description": "the contract result; with view=summary, the result without its per-element arrays",
        },
        409: NOT_READY,
    },
)
def get_result(
    job_id: str,
    request: Request,
    client_id: ClientDep,
    database: DatabaseDep,
    view: Annotated[
        Literal["summary"] | None,
        Query(
            description="summary: the result without its per-element arrays (a study: its axes, variants, best, "
            "refined, and the summaries and indices of its baseline, best and refined); a few tens of kB"
        ),
    ] = None,
) -> Response:
    """The contract result, gzip-encoded when the client accepts it. Read from the
    database and sent a piece at a time: it is never whole in the API's memory. With
    ``view=summary``, the result without its per-element arrays (``ContractSummaryView``),
    made from the stored result while the request holds a heavy-work slot."""
    if view is not None:
        return _view(database, request, job_id, client_id, view)
    with database.reading() as s:
        jobs.succeeded(s, job_id, client_id)
        size = stored_size(s, job_id)
    pieces = stored_result(database, job_id, size)
    if accepts_gzip(request.headers.get("accept-encoding", "")):
        headers = {"Content-Encoding": "gzip", "Vary": "Accept-Encoding", "Content-Length": str(size)}
        return StreamingResponse(pieces, media_type="application/json", headers=headers)
    return StreamingResponse(gunzipped(pieces), media_type="application/json", headers={"Vary": "Accept-Encoding"})


@router.get(
    "/result.png",
    response_class=Response,
    responses=ERRORS | {200: _binary("image/png", "pressure map"), 409: NOT_DRAWN},
)
def get_result_png(
    job_id: str,
    client_id: ClientDep,
    database: DatabaseDep,
    settings: SettingsDep,
    case: CaseLabel = None,
    variant: StudyVariant = None,
    compare: Annotated[
        Literal["fe"] | None,
        Query(description="fe: the DEA and its finite-element twin side by side, and their difference"),
    ] = None,
    scale_max_mpa: Annotated[
        float | None,
        Query(
            gt=0,
            le=1000,
            description="the colour scale's top (MPa), so that maps compare (before and after on one scale); "
            "a case's own peak by default. For a pressure map: a hip_contact result, or a study's variant",
        ),
    ] = None,
) -> Response:
    """A hip case's pressure map (the peak case unless ``case`` names one); a study's
    grid, or with ``variant`` the pressure map of its baseline, best or refined result;
    with ``compare=fe``, a cross-checked result's DEA and FE maps on one scale. With
    ``scale_max_mpa`` the map's colours run from 0 to that (an arrow on the colour bar
    when the map's peak is above it)."""
    return _rendered(
        database,
        settings,
        job_id,
        client_id,
        "png",
        case=case,
        variant=variant,
        compare=compare,
        scale_max_mpa=scale_max_mpa,
    )


@router.get(
    "/result.head.png",
    response_class=Response,
    responses=ERRORS | {200: _binary("image/png", "the femoral head's map"), 409: NOT_DRAWN},
)
def get_result_head_png(
    job_id: str, client_id: ClientDep, database: DatabaseDep, settings: SettingsDep, variant: StudyVariant = None
) -> Response:
    """The femoral head's map seen from above: its peak pressure over the cases and,
    over a cycle, its exposure, with a lesion's outline; for a study, its ``variant``'s
    (default: the best, else the baseline)."""
    return _rendered(database, settings, job_id, client_id, "head.png", variant=variant)


@router.get(
    "/result.glb",
    response_class=Response,
    responses=ERRORS | {200: _binary("model/gltf-binary", "3D model"), 409: NOT_DRAWN},
)
def get_result_glb(
    job_id: str,
    client_id: ClientDep,
    database: DatabaseDep,
    settings: SettingsDep,
    case: CaseLabel = None,
    variant: StudyVariant = None,
) -> Response:
    """The acetabulum with a case's pressure as vertex colours (binary glTF); for a
    study, its ``variant``'s (default: the best, else the baseline)."""
    return _rendered(database, settings, job_id, client_id, "glb", case=case, variant=variant)


@router.get(
    "/result.frames",
    response_class=Response,
    responses=ERRORS
    | {
        200: _binary(
            "application/octet-stream",
            'every frame\'s pressure for a viewer: b"DEAF", a uint32 (little-endian) header length H, H bytes '
            "of JSON header (the arrays' names, dtypes, shapes and offsets; labels, cycle percents, statuses, "
            "peaks, summary, indices), zero padding to 4 bytes, then the arrays (float32 vertices_mm, uint32 "
            "faces, uint8 regions, float32 pressure_mpa frames x elements with NaN where a frame has no "
            "equilibrium, float32 exposure_mpa_s when present), each at a multiple of 4 bytes. See "
            "dea_engine/outputs/exports.py",
        ),
        409: NOT_DRAWN,
    },
)
def get_result_frames(
    job_id: str, client_id: ClientDep, database: DatabaseDep, settings: SettingsDep, variant: StudyVariant = None
) -> Response:
    """Every frame's pressure map, compact (float32), for a viewer that animates the
    cycle; for a study, its ``variant``'s (default: the best, else the baseline)."""
    return _rendered(database, settings, job_id, client_id, "frames", variant=variant)


@router.get(
    "/result.pdf",
    response_class=Response,
    responses=ERRORS | {200: _binary("application/pdf", "the report for the patient's file"), 409: NOT_DRAWN},
)
def get_result_pdf(job_id: str, client_id: ClientDep, database: DatabaseDep, settings: SettingsDep) -> Response:
    """The job's report for the patient's file (A4 pages): the patient reference, side and
    activity; the maps (a study's before, best and refined on one colour scale); the
    figures and indices in a table; a study's objective and bounds; the range of motion;
    the model's assumptions and its error against FE where a cross-check ran; the engine
    version."""
    disposition = {"Content-Disposition": f'inline; filename="{job_id}.pdf"'}
    return _rendered(database, settings, job_id, client_id, "pdf", headers=disposition)


@router.get(
    "/result.vtp",
    response_class=Response,
    responses=ERRORS | {200: _binary("application/vnd.vtk+xml", "VTK XML PolyData"), 409: NOT_DRAWN},
)
def get_result_vtp(
    job_id: str, client_id: ClientDep, database: DatabaseDep, settings: SettingsDep, variant: StudyVariant = None
) -> Response:
    """The acetabular surface with one cell array per frame (``pressure_mpa_000`` ...),
    the regions, the exposure and the cycle percentages, as VTK XML PolyData for ParaView;
    for a study, its ``variant``'s (default: the best, else the baseline)."""
    disposition = {"Content-Disposition": f'attachment; filename="{job_id}.vtp"'}
    return _rendered(database, settings, job_id, client_id, "vtp", variant=variant, headers=disposition)


def _view(database: Database, request: Request, job_id: str, client_id: str | None, name: str) -> Response:
    """A view of the stored result (``dea_engine.outputs.views``): the whole result is
    parsed to make it, so it takes its turn with the other heavy work."""
    from dea_engine import outputs

    with database.reading() as s:
        blob = jobs.result_blob(s, job_id, client_id)
    with request.app.state.heavy_gate.held(request.scope):
        content = orjson.dumps(outputs.view(unpack(blob), name))
    return Response(content, media_type="application/json")


def _rendered(
    database: Database,
    settings: Settings,
    job_id: str,
    client_id: str | None,
    fmt: str,
    headers: dict[str, str] | None = None,
    **options: str | float | None,
) -> Response:
    """The stored hip result's ``fmt`` output (``dea_engine.outputs.render``, which says
    what can be drawn: ``NothingToDraw`` is a 409), if what it draws is small enough to
    draw here (``DEA_MAX_PICTURE_ELEMENTS``), spooled to the client. The result and the
    job's patient reference are read in a transaction of their own (drawing takes none)."""
    from dea_engine import outputs  # matplotlib and the exports: when first drawn

    with database.reading() as s:
        blob = jobs.result_blob(s, job_id, client_id)
        job = jobs.get(s, job_id, client_id)
        reference = job.patient_ref
        request = unpack(job.request_gz) if fmt == "pdf" else None  # what the report says was assumed
    result = unpack(blob)
    drawn = outputs.subject(result, fmt, variant=options.get("variant"), compare=options.get("compare"))
    elements = len(drawn["mesh"]["faces"]) if "mesh" in drawn else 0
    if elements > settings.max_picture_elements:
        raise jobs.Conflict(
            f"this result has {elements} elements; the service draws at most {settings.max_picture_elements} "
            "(DEA_MAX_PICTURE_ELEMENTS): fetch the result and draw it with `dea solve --png`"
        )
    if request is not None:
        options["request"] = request
    content = outputs.render(result, fmt, reference=reference, **options)
    return spooled(content, outputs.MEDIA_TYPES[fmt], headers)


def accepts_gzip(accept_encoding: str) -> bool:
    """Whether an Accept-Encoding header accepts gzip (``gzip;q=0`` refuses it; RFC 9110)."""
    for part in accept_encoding.lower().split(","):
        name, _, params = part.strip().partition(";")
        if name.strip() in ("gzip", "*"):
            q = params.strip().removeprefix("q=") if params.strip().startswith("q=") else "1"
            try:
                return float(q) > 0
            except ValueError:
                return False
    return False
