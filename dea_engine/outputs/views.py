"""Views of a contract result (CONTRACT.md, "Sharing and views"): ``summary`` is the
result without its per-element arrays, for a screen that lists figures.

A ``hip_contact`` result keeps everything but the socket's mesh (``mesh``), each case's
pressure per element (``cases[].pressure_mpa``), the finite-element twin's
(``cross_check.pressure_mpa``), the femoral head's mesh and maps (``femoral_head``) and
the lesion's faces (``lesion.faces``). A ``hip_study`` keeps its axes, objective,
variants, best, refined and summary, and of its baseline, best and refined results
(``baseline``, ``best_result``, ``refined_result``) the summary, the indices, the
correction and the range of motion. An ``rbsm`` result keeps its cases' bodies, zones
and balances, and of each interface's springs (``cases[].springs[]``) the name only.
"""

from __future__ import annotations

from ..errors import InputError

VIEWS = ("summary",)
#: A hip result's top-level fields that are per-element (or per-face) data.
HIP_ARRAYS = ("mesh", "femoral_head")
#: A study member's fields that its summary view keeps.
MEMBER_FIELDS = ("summary", "range_of_motion")


def view(result: dict, name: str) -> dict:
    """The ``name`` view of a contract result (a new dict; the result is not changed)."""
    if name not in VIEWS:
        raise InputError.at("view", f"{name!r} is not one of {list(VIEWS)}")
    analysis = result.get("analysis")
    if analysis == "hip_contact":
        return hip_summary(result)
    if analysis == "hip_study":
        return study_summary(result)
    if analysis == "hip_cohort":
        return dict(result)  # members' figures and statistics: no per-element arrays to leave out
    return rbsm_summary(result)


def hip_summary(result: dict) -> dict:
    """A hip_contact result without its per-element arrays (module docstring)."""
    out = {key: value for key, value in result.items() if key not in HIP_ARRAYS}
    out["cases"] = [{k: v for k, v in case.items() if k != "pressure_mpa"} for case in result["cases"]]
    if result.get("cross_check") is not None:
        out["cross_check"] = {k: v for k, v in result["cross_check"].items() if k != "pressure_mpa"}
    if result.get("lesion") is not None:
        out["lesion"] = {k: v for k, v in result["lesion"].items() if k != "faces"}
    return out


def rbsm_summary(result: dict) -> dict:
    """An rbsm result with each interface's per-spring arrays left out."""
    cases = [
        case
        if case.get("springs") is None
        else {**case, "springs": [{"interface": s["interface"]} for s in case["springs"]]}
        for case in result["cases"]
    ]
    return {**result, "cases": cases}


def member_summary(member: dict | None) -> dict | None:
    """A study member's summary, indices, correction and range of motion."""
    if member is None:
        return None
    geometry = member["geometry"]
    return {
        **{field: member.get(field) for field in MEMBER_FIELDS},
        "indices": geometry.get("indices"),
        "correction": geometry.get("correction"),
    }


def study_summary(result: dict) -> dict:
    """A hip_study result with its members reduced to ``member_summary``."""
    members = ("baseline", "best_result", "refined_result")
    out = {key: value for key, value in result.items() if key not in members}
    out |= {name: member_summary(result.get(name)) for name in members}
    return out
