"""``/v1/activities``: the activity presets a hip request can name."""

from __future__ import annotations

from fastapi import APIRouter

from dea_engine.api import activities
from service.api.dependencies import ClientDep
from service.api.errors import ERRORS
from service.api.schemas import Activity

router = APIRouter(prefix="/v1/activities", tags=["activities"])


@router.get("", response_model=list[Activity], responses=ERRORS)
def list_activities(_client: ClientDep) -> list[dict]:
    """The activity presets, which of their numbers are measured and which assumed."""
    return activities()
