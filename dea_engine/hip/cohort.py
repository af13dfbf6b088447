"""``analysis: "hip_cohort"``: many hips at once, each member its own unit of work, and
the cohort's statistics (CONTRACT.md, "analysis hip_cohort").

The seed: a radiograph-based joint model combined with measured joint loading data "is
ideal for population based studies as well as for analyzing individual patient". A
registry or a trial sends its hips as one request; each member is a whole
``hip_contact`` or ``hip_study`` request. Every member is checked before anything is
solved (a bad one refuses the cohort, naming the member's id and field); then each is
solved on its own: here one after another (``run``), in the service by whichever worker
takes it. A member whose computation fails is kept, with its message, and left out of
the statistics. The pieces the service needs to spread a cohort are ``outcome`` (what a
member's result contributes) and ``cohort_result`` (the statistics of the outcomes).
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from ..errors import FieldProblem, InputError
from ..schemas import HipCohortRequest, at_member, name_members, parse
from ..version import __version__

#: ``progress(done, total)``: members done of the cohort's.
Progress = Callable[[int, int], None]
#: A member's request checked: its ``validate`` description (``dea_engine.api.validate``).
Check = Callable[[dict], dict]
#: A member's request solved: its outcome (``outcome`` of its contract result; what
#: ``dea_engine.api.member_outcome`` gives).
Solve = Callable[[dict], dict]

#: What a member may be.
MEMBER_ANALYSES = ("hip_contact", "hip_study")
STATISTICS = ("n", "mean", "sd", "median", "p5", "p95", "min", "max")


def parse_cohort(request: dict) -> HipCohortRequest:
    """The cohort request parsed, or ``InputError``: each problem inside a member names
    the member's id; a member id given twice, and a statistic named twice, are refused."""
    try:
        cohort = parse(HipCohortRequest, request)
    except InputError as error:
        raise name_members(error, request) from None
    first: dict[str, int] = {}
    for k, member in enumerate(cohort.members):
        if member.id in first:
            raise InputError.at(
                f"members[{k}].id", f"member id {member.id!r} is given twice (members[{first[member.id]}] and here)"
            )
        first[member.id] = k
    repeated = sorted({name for name in cohort.statistics if cohort.statistics.count(name) > 1})
    if repeated:
        raise InputError.at("statistics", f"{', '.join(repeated)} named more than once")
    return cohort


def member_documents(request: dict) -> list[tuple[str, dict]]:
    """(id, request) of each member, the request as the caller wrote it (its own defaults
    are its own analysis's): what is solved, and what a service queues."""
    return [(member["id"], member["request"]) for member in request["members"]]


def validate(request: dict, check: Check) -> dict:
    """Check a cohort and every member (``check``, the engine's ``validate`` of one
    request, with whatever bounds its caller sets) before anything is solved: an
    ``InputError`` holding every member's problems, each at ``members[k].request....``
    and naming the member; else the cohort's description, with each member's own
    (``member_checks``) and its ``estimate``: the members' solver seconds summed, the
    largest member's memory (members are solved one at a time on a worker)."""
    cohort = parse_cohort(request)
    problems: list[FieldProblem] = []
    described = []
    for k, (member_id, document) in enumerate(member_documents(request)):
        try:
            described.append(check(document))
        except InputError as error:
            problems += [at_member(k, member_id, problem) for problem in error.problems]
    if problems:
        raise InputError(problems)
    return {
        "analysis": "hip_cohort",
        "members": len(cohort.members),
        "cases": len(cohort.members),  # the progress units: members
        "elements": max(d.get("elements", 0) for d in described),
        "estimate": {
            "solver_seconds": round(sum(d["estimate"]["solver_seconds"] for d in described), 3),
            "memory_mb": max(d["estimate"]["memory_mb"] for d in described),
            "fe_memory_mb": max((d["estimate"].get("fe_memory_mb") or 0.0 for d in described), default=0.0) or None,
        },
        "member_checks": described,
    }


def outcome(result: dict) -> dict:
    """What a member's contract result gives the cohort: ``status`` (succeeded | failed),
    ``message`` (why it failed), its ``summary`` and ``indices``. A hip_contact's are its
    own; a hip_study's are its refined result's when the refinement improved on the grid,
    else its best variant's; a study with no best (no variant converged and met its
    bounds) is a failed member, for want of a figure to count."""
    if result["analysis"] == "hip_study":
        chosen = result.get("refined_result") or result.get("best_result")
        if chosen is None:
            return failed("no variant of the study converged and met its bounds: it has no best to count")
        result = chosen
    return {
        "status": "succeeded",
        "message": None,
        "summary": result["summary"],
        "indices": result["geometry"]["indices"],
    }


def failed(message: str) -> dict:
    """A member that has no result, and why."""
    return {"status": "failed", "message": message, "summary": None, "indices": None}


def figure(member: dict, metric: str) -> float | None:
    """A member's figure ``metric`` (a summary metric or an index), None where it has none."""
    for part in ("summary", "indices"):
        value = (member.get(part) or {}).get(metric)
        if value is not None:
            return float(value)
    return None


def statistics_of(values: list[float]) -> dict:
    """n, mean, sample standard deviation, median, 5th and 95th percentiles (numpy's
    linear interpolation), min and max of ``values``; each null where it is undefined (no
    value; the standard deviation of one)."""
    n = len(values)
    if n == 0:
        return {"n": 0} | dict.fromkeys(STATISTICS[1:])
    x = np.asarray(values, dtype=np.float64)
    p5, median, p95 = np.percentile(x, [5.0, 50.0, 95.0])
    return {
        "n": n,
        "mean": float(x.mean()),
        "sd": float(x.std(ddof=1)) if n > 1 else None,
        "median": float(median),
        "p5": float(p5),
        "p95": float(p95),
        "min": float(x.min()),
        "max": float(x.max()),
    }


def cohort_result(request: dict, outcomes: list[dict]) -> dict:
    """The cohort's contract result from its members' ``outcome``s (or ``failed``s), in
    the request's order: ``members`` (id, status, message, summary, indices), the
    ``statistics`` of each figure the request names over the members that succeeded,
    and a ``summary`` of how many did."""
    cohort = parse_cohort(request)
    if len(outcomes) != len(cohort.members):
        raise ValueError(f"{len(outcomes)} outcomes for a cohort of {len(cohort.members)} members")
    members = [{"id": member.id, **one} for member, one in zip(cohort.members, outcomes, strict=True)]
    succeeded = [m for m in members if m["status"] == "succeeded"]
    statistics = {}
    for metric in cohort.statistics:
        values = [figure(m, metric) for m in succeeded]
        statistics[metric] = statistics_of([v for v in values if v is not None])
    return {
        "analysis": "hip_cohort",
        "engine_version": __version__,
        "members": members,
        "statistics": statistics,
        "summary": {"members": len(members), "succeeded": len(succeeded), "failed": len(members) - len(succeeded)},
    }


def run(request: dict, check: Check, solve: Solve, progress: Progress | None = None) -> dict:
    """Solve a cohort here, one member after another: every member checked first
    (``validate``: a bad member refuses the cohort before anything is solved), then each
    solved (``solve``); a member whose computation fails is kept with its message.
    ``progress(done, total)`` counts members."""
    validate(request, check)
    documents = member_documents(request)
    outcomes = []
    for k, (_member_id, document) in enumerate(documents):
        outcomes.append(solved(document, solve))
        if progress is not None:
            progress(k + 1, len(documents))
    return cohort_result(request, outcomes)


def solved(document: dict, solve: Solve) -> dict:
    """One member's outcome (``solve``'s), or ``failed`` with the reason its computation
    gave (out of memory; an engine failure, said in words)."""
    try:
        return solve(document)
    except InputError as error:  # checked already: only what solving found
        return failed(f"bad input: {error}")
    except MemoryError:
        return failed("the computation ran out of memory")
    except Exception as error:  # a member's failure is the member's, not the cohort's
        return failed(f"the computation failed in the engine ({error or type(error).__name__})")
