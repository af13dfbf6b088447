"""The outputs wing: every picture, export and text summary of a contract result, behind
one door, ``render(result, fmt, ...)``, which also owns the rules of what can be drawn.

``fmt`` is one of ``FORMATS``: ``png`` (a hip case's pressure map; a study's grid without
a ``variant``; with ``compare="fe"`` the DEA beside its finite-element twin), ``glb``
(the acetabulum with a case's pressure as vertex colours, the femoral head's map beside
it), ``cycle.png`` (a cycle's plot), ``head.png`` (the femoral head's map seen from
above), ``frames`` (every frame's pressure, compact, for a viewer), ``vtp`` (VTK XML
PolyData) and ``pdf`` (the report for the patient's file, ``report``). A result with
nothing of that kind raises ``NothingToDraw`` (the service: 409); a ``case`` the result
does not have is an ``InputError`` at ``case``. The command line (``dea solve --png``)
and the service's routes are thin callers of this module; ``summaries`` holds the text
summaries, ``files`` the command line's files, and ``view(result, "summary")``
(``views``) the result without its per-element arrays.

The model is trimesh's ``exchange/export.py``: a table of formats, one entry point.
"""

from __future__ import annotations

from collections.abc import Callable

from ..errors import InputError, NothingToDraw
from .views import VIEWS, view

__all__ = ["FORMATS", "MEDIA_TYPES", "VIEWS", "render", "subject", "view"]

#: A study's complete hip results, by the name a caller gives them (``variant=``).
STUDY_MEMBERS = {"baseline": "baseline", "best": "best_result", "refined": "refined_result"}

MEDIA_TYPES = {
    "png": "image/png",
    "cycle.png": "image/png",
    "head.png": "image/png",
    "glb": "model/gltf-binary",
    "frames": "application/octet-stream",
    "vtp": "application/vnd.vtk+xml",
    "pdf": "application/pdf",
}
FORMATS = tuple(MEDIA_TYPES)


def render(
    result: dict,
    fmt: str,
    *,
    case: str | None = None,
    variant: str | None = None,
    compare: str | None = None,
    reference: str | None = None,
    scale_max_mpa: float | None = None,
    request: dict | None = None,
) -> bytes:
    """The ``fmt`` output of a contract result (bytes). ``case``: a case label (default:
    the peak); ``variant``: a study's ``baseline``, ``best`` or ``refined`` (default: the
    grid for ``png``, else the best, else the baseline); ``compare="fe"``: the DEA and its
    finite-element twin; ``reference``: the patient's reference, printed on maps;
    ``scale_max_mpa``: a pressure map's colour scale from 0 to this, not to its own peak,
    so that two maps compare (``png`` of one case only); ``request``: the request the
    result answers, for the report (``pdf``) to say what it assumed. ``NothingToDraw``
    when the result has nothing of that kind."""
    if fmt not in MEDIA_TYPES:
        raise InputError.at("format", f"{fmt!r} is not one of {list(FORMATS)}")
    if scale_max_mpa is not None:
        grid = result.get("analysis") == "hip_cohort" or (result.get("analysis") == "hip_study" and variant is None)
        if fmt != "png" or compare is not None or grid:
            raise InputError.at(
                "scale_max_mpa",
                "fixes a pressure map's colour scale: result.png of a hip_contact result, or of a study's "
                "variant, without compare",
            )
        if not 0.0 < scale_max_mpa < float("inf"):
            raise InputError.at("scale_max_mpa", f"must be a positive number of MPa, not {scale_max_mpa}")
    drawn = subject(result, fmt, variant=variant, compare=compare)
    if scale_max_mpa is not None:
        from . import pictures

        return pictures.pressure_map_png(drawn, case, vmax_mpa=scale_max_mpa, reference=reference)
    if fmt == "pdf":
        if variant is not None or case is not None or compare is not None:
            raise InputError.at(
                "format", "the report (pdf) is of the whole result: it takes no case, variant or compare"
            )
        from .report import report_pdf

        return report_pdf(drawn, request=request, reference=reference)
    return _RENDERERS[fmt](drawn, case, compare, reference)


def subject(result: dict, fmt: str, *, variant: str | None = None, compare: str | None = None) -> dict:
    """The result that ``render`` draws for these arguments: the hip result itself, a
    study's member, or the study (its grid); ``NothingToDraw`` as ``render`` raises it."""
    if result.get("analysis") == "hip_cohort":
        return _cohort(result, fmt, variant, compare)
    if result.get("analysis") not in ("hip_contact", "hip_study"):
        raise NothingToDraw("pictures are drawn for hip_contact, hip_study and hip_cohort results only")
    if variant is not None and result["analysis"] != "hip_study":
        raise NothingToDraw("variant= names a member of a hip_study; this is a hip_contact result")
    if result["analysis"] == "hip_study":
        if fmt == "png" and variant is None and compare is None:
            return result  # the grid: one marker a variant, no mesh
        if fmt == "pdf" and variant is None:
            _converged(result["baseline"])
            return result  # the report: the plan whole
        result = study_member(result, variant or default_variant(result))
    if compare == "fe":
        if fmt != "png":
            raise InputError.at("compare", "compare=fe is drawn as a PNG")
        if (result.get("cross_check") or {}).get("status") != "converged":
            raise NothingToDraw(
                "compare=fe draws a result's finite-element cross-check; this one has none that converged "
                '(a hip_contact request with "cross_check": {"method": "fe"} makes one)'
            )
    elif fmt in ("png", "glb", "cycle.png", "head.png", "pdf"):
        _converged(result)
    if fmt == "head.png" and (result.get("femoral_head") or {}).get("peak_pressure_mpa") is None:
        raise NothingToDraw("this result has no femoral head map (results of engine 0.1 before issue 25 have none)")
    return result


def _cohort(result: dict, fmt: str, variant: str | None, compare: str | None) -> dict:
    """A cohort is drawn as its statistics' distributions, a PNG: nothing else."""
    if fmt != "png" or variant is not None or compare is not None:
        raise NothingToDraw(
            "a cohort is drawn as its statistics' distributions (png, no variant or compare); "
            "each member's maps are its own request's"
        )
    return result


def _converged(result: dict) -> None:
    """``NothingToDraw`` unless some case of this hip result converged."""
    if not any(c["status"] == "converged" for c in result["cases"]):
        raise NothingToDraw("no case of this result converged: there is no pressure map to draw")


def default_variant(study: dict) -> str:
    """The member drawn when none is named: the best, else the baseline."""
    return "best" if study["best_result"] else "baseline"


def study_member(result: dict, variant: str) -> dict:
    """The complete hip_contact result of a study's ``baseline``, ``best`` or ``refined``:
    ``InputError`` at ``variant`` for another name, ``NothingToDraw`` for a member this
    study does not have."""
    if variant not in STUDY_MEMBERS:
        raise InputError.at("variant", f"{variant!r} is not one of {sorted(STUDY_MEMBERS)}")
    member = result.get(STUDY_MEMBERS[variant])
    if member is None:
        raise NothingToDraw(
            {
                "best": "the study has no best variant (no objective, or no feasible variant)",
                "refined": "the study was not refined, or its refinement found nothing better than the grid's best",
            }.get(variant, f"the study has no {variant} result")
        )
    return member


def _png(result: dict, case: str | None, compare: str | None, reference: str | None) -> bytes:
    from . import pictures  # matplotlib loads with the first picture, not with the engine

    if compare == "fe":
        return pictures.cross_check_png(result, reference=reference)
    if result["analysis"] == "hip_study":
        return pictures.study_png(result)
    if result["analysis"] == "hip_cohort":
        return pictures.cohort_png(result, reference=reference)
    return pictures.pressure_map_png(result, case, reference=reference)


def _glb(result: dict, case: str | None, _compare, _reference) -> bytes:
    from . import pictures

    return pictures.pressure_glb(result, case)


def _cycle(result: dict, _case, _compare, _reference) -> bytes:
    from . import pictures

    return pictures.cycle_png(result)


def _head(result: dict, _case, _compare, reference: str | None) -> bytes:
    from . import pictures

    return pictures.femoral_head_png(result, reference=reference)


def _frames(result: dict, _case, _compare, _reference) -> bytes:
    from .exports import frames_binary

    return frames_binary(result)


def _vtp(result: dict, _case, _compare, _reference) -> bytes:
    from .exports import vtp_bytes

    return vtp_bytes(result)


_RENDERERS: dict[str, Callable[[dict, str | None, str | None, str | None], bytes]] = {
    "png": _png,
    "cycle.png": _cycle,
    "head.png": _head,
    "glb": _glb,
    "frames": _frames,
    "vtp": _vtp,
}
