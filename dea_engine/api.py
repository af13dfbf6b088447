"""``run`` and ``validate``: the contract's Python door, dispatching on ``analysis``."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import orjson

from . import cost, rbsm
from .errors import InputError
from .hip import analysis as hip
from .hip import cohort, study

#: ``progress(done, total)`` is called as load cases (frames) are solved.
Progress = Callable[[int, int], None]

ANALYSES: dict[str, tuple[Callable[..., dict], Callable[[dict], Any]]] = {
    "rbsm": (rbsm.run, rbsm.build_model),
    "hip_contact": (hip.run, hip.validate),
    "hip_study": (study.run, study.validate),
    "hip_cohort": (cohort.run, cohort.parse_cohort),
}


def _analysis(request: object) -> str:
    if not isinstance(request, dict):
        raise InputError.at("", f"a request is a JSON object, got {type(request).__name__}")
    name = request.get("analysis")
    if not isinstance(name, str) or name not in ANALYSES:
        raise InputError.at("analysis", f"unknown analysis {name!r}; this engine runs {sorted(ANALYSES)}")
    return name


def run(
    request: dict,
    progress: Progress | None = None,
    *,
    fe_memory_limit_mb: float | None = None,
    resume: list[dict] | None = None,
    checkpoint: Callable[[list[dict]], None] | None = None,
    arrays: bool = False,
) -> dict:
    """Solve a contract request; returns the contract result. Raises ``InputError``.
    ``arrays``: a hip_contact's, and a hip_study's complete results', per-element fields
    (``mesh``, each case's ``pressure_mpa``, ``femoral_head``, the cross-check's
    pressures) as numpy arrays (float64; int64 for indices) instead of lists: the same
    numbers (``tolist()`` of each gives the list form bit for bit), without making
    hundreds of thousands of Python floats; serialise with ``dumps``. A cohort's result
    and an rbsm result have no per-element arrays of this kind and are the same either way.
    ``progress(done, total)``, when given, is called after each load case (frame). A
    hip_contact finite-element cross-check whose estimated memory (``validate``'s
    ``estimate.fe_memory_mb``) is over ``fe_memory_limit_mb`` (default: what this process
    may use, its address-space limit or else the machine's available memory) is refused before
    anything is solved; raise the bound to run it anyway. A hip_study calls
    ``checkpoint(rows)`` after each variant of its grid, and takes ``resume`` (such rows
    from an earlier run of the same request) instead of solving them again: the result
    is the same (``study.run``); the other analyses ignore both."""
    name = _analysis(request)
    if name == "hip_contact":
        return hip.run(request, progress, fe_memory_limit_mb, arrays=arrays)
    if name == "hip_study":
        return study.run(request, progress, resume, checkpoint, arrays=arrays)
    if name == "hip_cohort":
        check = _member_check(None, fe_memory_limit_mb)
        return cohort.run(
            request, check, lambda member: member_outcome(member, fe_memory_limit_mb=fe_memory_limit_mb), progress
        )
    return ANALYSES[name][0](request, progress)


def dumps(result: dict) -> bytes:
    """A result as JSON bytes (orjson), lists or numpy arrays alike (``run(...,
    arrays=True)``): the same bytes for both forms. Non-finite numbers are written as
    null, as ``json`` would refuse them."""
    return orjson.dumps(result, option=orjson.OPT_SERIALIZE_NUMPY)


def _member_check(max_elements: int | None, fe_memory_limit_mb: float | None) -> Callable[[dict], dict]:
    """A cohort member's check: ``validate`` of its request, with the cohort's bounds."""

    def check(member: dict) -> dict:
        if _analysis(member) not in cohort.MEMBER_ANALYSES:
            raise InputError.at("analysis", f"a cohort's member is one of {list(cohort.MEMBER_ANALYSES)}")
        return validate(member, max_elements, fe_memory_limit_mb=fe_memory_limit_mb)

    return check


def cohort_outcome(result: dict) -> dict:
    """What a cohort member's result gives its cohort (``hip.cohort.outcome``): its
    status, message, summary and indices. A service computes it where the member was
    solved and keeps it, so that the cohort's result never reads the members' results."""
    return cohort.outcome(result)


def member_outcome(request: dict, progress: Progress | None = None, fe_memory_limit_mb: float | None = None) -> dict:
    """A cohort member's request solved for its outcome alone: ``cohort_outcome(run(request,
    arrays=True))``, without the femoral head's map of a hip_contact with no lesion (the
    outcome, its summary and indices, never reads it; leaving it out took a typical
    member from 73 to 49 ms here). Raises ``InputError``, as ``run``."""
    if _analysis(request) == "hip_contact":
        return cohort.outcome(hip.run(request, progress, fe_memory_limit_mb, arrays=True, with_head_map=False))
    return cohort.outcome(run(request, progress, fe_memory_limit_mb=fe_memory_limit_mb, arrays=True))


def cohort_failed(message: str) -> dict:
    """A cohort member without a result, and why (``hip.cohort.failed``)."""
    return cohort.failed(message)


def cohort_result(request: dict, outcomes: list[dict]) -> dict:
    """A hip_cohort's result from its members' outcomes (``cohort_outcome`` or
    ``cohort_failed``, in the request's order): what a service assembles once every
    member has been solved, on whichever worker."""
    return cohort.cohort_result(request, outcomes)


def cohort_members(request: dict) -> list[tuple[str, dict]]:
    """A hip_cohort's (member id, request) pairs, in order: a service's units of work."""
    return cohort.member_documents(request)


def study_variant(request: dict, index: int) -> dict:
    """A hip_study request's variant ``index`` (grid order, as the result's ``variants``) as
    a hip_contact request of its own: run it for that variant's complete result (its
    frames, pictures, report), which the study's result keeps only for its baseline, best
    and refined. ``InputError`` at ``variant`` for an index outside the grid."""
    if _analysis(request) != "hip_study":
        raise InputError.at("analysis", "variants are a hip_study's")
    return study.variant_document(request, index)


def validate(request: dict, max_elements: int | None = None, *, fe_memory_limit_mb: float | None = None) -> dict:
    """Check a request without solving it; returns a short description of what it holds
    (its ``elements`` or ``springs``, its ``cases``, and its ``estimate``: solver seconds
    and peak memory in MB, ``dea_engine.cost``'s models of this machine's measured runs).
    With ``max_elements``, a request that would make more elements (springs) is refused
    before it is meshed or turned into arrays: a service's bound on what one request may
    cost. A cross-check over ``fe_memory_limit_mb`` is refused as ``run`` refuses it."""
    name = _analysis(request)
    if name == "hip_contact":
        return hip.validate(request, max_elements, fe_memory_limit_mb)
    if name == "hip_study":
        return study.validate(request, max_elements)
    if name == "hip_cohort":
        return cohort.validate(request, _member_check(max_elements, fe_memory_limit_mb))
    if max_elements is not None and (springs := rbsm.count_springs(request)) > max_elements:
        raise InputError.at("interfaces", f"{springs} springs; at most {max_elements} are allowed here")
    model = ANALYSES[name][1](request)
    if name == "rbsm":
        return {
            "analysis": name,
            "dimension": model.dimension,
            "bodies": len(model.body_names),
            "free_dofs": model.system.dof_count,
            "springs": sum(g.size for g in model.system.groups),
            "cases": len(model.load_labels),
            # Winkler's per-spring figures: an rbsm model's springs are solved alike.
            "estimate": cost.winkler(sum(g.size for g in model.system.groups), len(model.load_labels)).as_dict(),
        }
    return {"analysis": name}


def meshing_estimate(request: dict) -> int:
    """Elements (springs) that ``validate(request)`` will mesh or build, from the request's
    numbers alone and in microseconds: what a service weighs before it lets a check run
    (an upper bound for a study whose geometry varies). 0 for a request that does not
    parse: ``validate`` refuses it before it meshes anything."""
    try:
        name = _analysis(request)
        if name == "hip_contact":
            return hip.meshing_estimate(request)
        if name == "hip_study":
            return study.meshing_estimate(request)
        if name == "hip_cohort":
            members = request.get("members")
            members = members if isinstance(members, list) else []
            return sum(meshing_estimate(m["request"]) for m in members if isinstance(m, dict) and "request" in m)
        return rbsm.count_springs(request)
    except InputError:
        return 0


def preview(geometry, element_area_mm2: float, max_elements: int | None = None) -> dict:
    """A hip geometry's articular surface described without solving (side, fitted head,
    CE angle, areas, element count, warnings; ``hip.analysis.preview``): what a front-end
    shows while a clinician digitises. ``geometry``: a contract ``HipGeometry`` model."""
    return hip.preview(geometry, element_area_mm2, max_elements)


def activities() -> list[dict]:
    """The activity presets a hip request can name, which of their numbers are measured
    (with their source) and which assumed (``hip.loads.describe_activities``)."""
    from .hip.loads import describe_activities

    return describe_activities()
