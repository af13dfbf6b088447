"""``/v1/geometry/preview``: the articular surface without solving, for a front-end
while a clinician digitises."""

from __future__ import annotations

from fastapi import APIRouter

from dea_engine.api import preview
from service.api.dependencies import ClientDep, SettingsDep
from service.api.errors import BODY_ERRORS
from service.api.schemas import Preview, PreviewRequest

router = APIRouter(prefix="/v1/geometry", tags=["geometry"])


@router.post("/preview", response_model=Preview, responses=BODY_ERRORS)
def preview_geometry(body: PreviewRequest, _client: ClientDep, settings: SettingsDep) -> Preview:
    """Build the articular surface without solving (for a front-end while a clinician
    digitises). Refused (422) above DEA_MAX_ELEMENTS, estimated before meshing."""
    return Preview(**preview(body.geometry, body.mesh.element_area_mm2, max_elements=settings.max_elements))
