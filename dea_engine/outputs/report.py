"""The report for the patient's file (``result.pdf``, ``dea solve --pdf``): a hip result,
or a study's plan, as A4 pages drawn with matplotlib's PDF backend (text stays text, so
the report can be searched and read by a screen reader; no other dependency).

A ``hip_contact`` report: the patient reference, side, activity and engine version; the
peak case's pressure map and, over a cycle, the peak pressure and contact area; a table
of the figures and indices, the range of motion, the femoral head's lesion; the model's
assumptions and its error against the finite-element twin where one ran. A
``hip_study`` report: the same heading; the maps before (the baseline), at the best and
at the refined point on one colour scale; the grid; the table with those three columns;
the objective and its bounds. Every name is the one ``labels`` gives, with its unit.
"""

from __future__ import annotations

import io
import textwrap
from datetime import UTC, datetime

import numpy as np
from matplotlib.backends.backend_pdf import PdfPages
from matplotlib.figure import Figure

from ..schemas import INDEX_NAMES, SUMMARY_METRICS
from . import labels, pictures

A4 = (8.27, 11.69)  # inches
#: The table's rows: the summary's figures, then the geometry's indices (those a member has).
TABLE_ROWS = (*SUMMARY_METRICS, "impinging_frames", *INDEX_NAMES)
WRAP = 100  # characters a line of running text


def report_pdf(
    result: dict, request: dict | None = None, reference: str | None = None, when: datetime | None = None
) -> bytes:
    """The report of a hip_contact or hip_study result (module docstring). ``request``:
    the job's request, for the cartilage it assumed; ``reference``: the patient's
    reference; ``when``: the time printed as the report's date (now, UTC)."""
    when = when or datetime.now(UTC)
    buffer = io.BytesIO()
    metadata = {"Title": "DEA hip contact pressure report", "Creator": f"dea engine {result['engine_version']}"}
    with PdfPages(buffer, metadata=metadata) as pdf:
        if result["analysis"] == "hip_study":
            members = _members(result)
            pdf.savefig(_study_maps_page(result, members, reference, when))
            pdf.savefig(_grid_page(result, reference, when))
            pdf.savefig(_table_page(result, members, reference, when, objective=result.get("objective")))
            base = result["baseline"]
        else:
            members = [("result", result)]
            pdf.savefig(_hip_maps_page(result, reference, when))
            pdf.savefig(_table_page(result, members, reference, when))
            base = result
        pdf.savefig(_model_page(base, request, reference, when))
    return buffer.getvalue()


def _members(study: dict) -> list[tuple[str, dict]]:
    """(column, result) of the study's complete results: before, best, refined."""
    named = [("before (baseline)", study["baseline"])]
    if study.get("best_result") is not None:
        named.append(("best on the grid", study["best_result"]))
    if study.get("refined_result") is not None:
        named.append(("refined", study["refined_result"]))
    return named


def _page(reference: str | None, when: datetime, result: dict, title: str) -> Figure:
    """An A4 page with the report's heading: what, whom, when, and with what."""
    figure = Figure(figsize=A4)
    hip = result if result["analysis"] == "hip_contact" else result["baseline"]
    loads = hip["loads"]
    activity = labels.label(loads["activity"]) if loads.get("activity") else "explicit load cases"
    figure.text(0.06, 0.965, title, fontsize=15, weight="bold")
    lines = [
        f"Patient reference: {reference or 'none given'}    ·    {hip['geometry']['side']} hip    ·    {activity}"
        + (f", body weight {loads['body_weight_n']:g} N" if loads.get("body_weight_n") else ""),
        f"Report of {when:%Y-%m-%d %H:%M} UTC    ·    DEA engine {result['engine_version']}    ·    "
        "planning support, not a diagnosis",
    ]
    figure.text(0.06, 0.925, "\n".join(lines), fontsize=9, va="bottom", linespacing=1.6)
    return figure


def _hip_maps_page(result: dict, reference: str | None, when: datetime) -> Figure:
    figure = _page(reference, when, result, "Hip contact pressure")
    axes = figure.add_axes((0.1, 0.42, 0.8, 0.46))
    pictures.draw_pressure_map(figure, axes, result, reference=reference)
    cycle = [c for c in result["cases"] if c["status"] == "converged" and c.get("cycle_percent") is not None]
    if len(cycle) > 1:
        _cycle_axes(figure.add_axes((0.12, 0.07, 0.74, 0.26)), cycle)
    return figure


def _cycle_axes(axes, cases: list[dict]) -> None:
    """Peak pressure and contact area over the cycle, each with its ticks and unit."""
    percent = np.array([c["cycle_percent"] for c in cases])
    axes.plot(percent, [c["peak_pressure_mpa"] for c in cases], color="tab:red")
    axes.set_xlabel("cycle (%)")
    axes.set_ylabel(labels.titled("peak_pressure_mpa"), color="tab:red")
    twin = axes.twinx()
    twin.plot(percent, [c["contact_area_percent"] for c in cases], color="tab:blue")
    twin.set_ylabel(labels.titled("contact_area_percent"), color="tab:blue")
    axes.grid(alpha=0.3)
    axes.set_title("over the cycle", fontsize=9)


def _study_maps_page(study: dict, members: list[tuple[str, dict]], reference: str | None, when: datetime) -> Figure:
    """The maps of before, best and refined, two a row, on one colour scale."""
    figure = _page(reference, when, study, "Hip contact pressure: before and after")
    top = max(member["summary"]["peak_pressure_mpa"] or 0.0 for _, member in members) or 1e-12
    mesh = None
    for k, (name, member) in enumerate(members):
        row, column = divmod(k, 2)
        axes = figure.add_axes((0.07 + 0.44 * column, 0.5 - 0.41 * row, 0.38, 0.36))
        correction = member["geometry"].get("correction") or {}
        turned = ", ".join(f"{a.removesuffix('_deg')} {v:.1f}°" for a, v in correction.items())
        title = f"{name}: peak {member['summary']['peak_pressure_mpa']:.2f} MPa" + (f"\n{turned}" if turned else "")
        mesh = pictures.draw_pressure_map(figure, axes, member, vmax_mpa=top, title=title, colour_bar=False)
        axes.set_xlabel(axes.get_xlabel(), fontsize=6)
        axes.set_ylabel(axes.get_ylabel(), fontsize=6)
        axes.tick_params(labelsize=6)
        axes.title.set_fontsize(8)
        if k:
            axes.get_legend().remove()  # one legend, under the first map
    lines = [
        f"{labels.titled(key)}: " + " → ".join(_value(member, key) for _, member in members)
        for key in ("peak_pressure_mpa", "contact_area_percent", "lateral_ce_deg", "anterior_coverage_deg")
    ]
    where = (0.51, 0.41) if len(members) == 3 else (0.07, 0.41)
    figure.text(*where, "\n".join([" → ".join(name for name, _ in members), *lines]), fontsize=8, va="top",
                linespacing=1.7)  # fmt: skip
    bar = figure.colorbar(mesh, cax=figure.add_axes((0.9, 0.12, 0.02, 0.7)))
    bar.set_label(f"contact pressure (MPa): one scale for every map, 0 to {top:.2f}")
    return figure


def _grid_page(study: dict, reference: str | None, when: datetime) -> Figure:
    figure = _page(reference, when, study, "The plan's grid")
    pictures.draw_study(figure, figure.add_axes((0.1, 0.45, 0.72, 0.42)), study)
    return figure


def _value(member: dict, name: str) -> str:
    value = member["summary"].get(name)
    if name not in member["summary"]:
        value = (member["geometry"].get("indices") or {}).get(name)
    if value is None:
        return "n/a"
    return f"{value:d}" if isinstance(value, int) and not isinstance(value, bool) else f"{value:.2f}"


def _table_page(
    result: dict,
    members: list[tuple[str, dict]],
    reference: str | None,
    when: datetime,
    objective: dict | None = None,
) -> Figure:
    """The figures and indices, a column per member, and the study's objective."""
    figure = _page(reference, when, result, "Figures and indices")
    rows = [name for name in TABLE_ROWS if any(_value(member, name) != "n/a" for _, member in members)]
    cells = [[labels.titled(name), *(_value(member, name) for _, member in members)] for name in rows]
    axes = figure.add_axes((0.06, 0.2, 0.88, 0.68))
    axes.axis("off")
    columns = len(members)
    table = axes.table(
        cellText=cells,
        colLabels=["", *(name for name, _ in members)],
        colWidths=[0.46, *([0.54 / columns] * columns)],
        loc="upper left",
        cellLoc="right",
    )
    table.auto_set_font_size(False)
    table.set_fontsize(8)
    table.scale(1.0, 1.25)
    for (row, column), cell in table.get_celld().items():
        if column == 0:
            cell.set_text_props(ha="left")
            cell._loc = "left"
        if row == 0:
            cell.set_text_props(weight="bold")
    notes = []
    if objective is not None:
        goal = "minimise" if objective["minimise"] else "maximise"
        bounds = pictures.bounds_text(objective) or "no bounds"
        notes.append(f"The plan: {goal} {labels.titled(objective['minimise'] or objective['maximise'])}, "
                     f"subject to {bounds}.")  # fmt: skip
        notes.append(_refinement_note(result))
    figure.text(0.06, 0.06, _wrapped(notes), fontsize=8, va="bottom", linespacing=1.5)
    return figure


def _refinement_note(study: dict) -> str:
    refined = study.get("refined")
    if refined is None:
        return "No refinement was asked for: the best is the grid's."
    names = [labels.titled(a["path"]) for a in study["axes"]]
    at = ", ".join(f"{n} {v:.1f}" for n, v in zip(names, refined["values"], strict=True))
    if not refined["improved"]:
        return f"The refinement found nothing better than the grid's best ({refined['evaluations']} solves)."
    return (
        f"The refinement reached {refined['value']:.3f} at {at} "
        f"({refined['evaluations']} solves; {refined['search_message']})."
    )


def _wrapped(paragraphs: list[str]) -> str:
    return "\n".join(textwrap.fill(p, WRAP) for p in paragraphs if p)


def assumptions(result: dict, request: dict | None) -> list[str]:
    """What the model assumed rather than measured, in sentences (module docstring)."""
    from ..hip.loads import SOURCE

    if request is None:
        out = ["Cartilage: as the request gave it (not recorded with this result)."]
    else:
        out = [_cartilage_sentence((request.get("base", request)).get("cartilage") or {})]
    out.append("Bones are rigid bodies; the cartilage is a bed of springs normal to the socket (Kawai's RBSM, DEA).")
    loads = result["loads"]
    if loads.get("activity"):
        out.append(f"Loads: {labels.label(loads['activity'])} from {SOURCE}, scaled to the body weight.")
        if loads.get("posture_assumed"):
            out.append("The femur's posture over the activity is assumed (typical values), not measured.")
        if loads.get("cycle_duration_assumed"):
            out.append(f"The cycle's duration is assumed: {loads['cycle_duration_s']:g} s.")
    out += [f"Said by the model: {w}" for w in result["geometry"].get("warnings") or []]
    out += [f"Said of the result: {w}" for w in result["summary"].get("warnings") or []]
    return out


def _cartilage_sentence(given: dict) -> str:
    """The cartilage's law, foundation and constants, each said as given or as the
    engine's default (an assumed material constant)."""
    from ..schemas import LinearCartilage, NonlinearCartilage

    model = NonlinearCartilage if given.get("model") == "nonlinear" else LinearCartilage
    full = model.model_validate(given).model_dump()
    constants = [
        f"{labels.titled(name)} {value:g}" + ("" if name in given else " (default)")
        for name, value in full.items()
        if isinstance(value, float)
    ]
    return (
        f"Cartilage: {full['model']} springs on the '{full['foundation']}' foundation; "
        + ", ".join(constants)
        + ". A default is an assumed material constant: the seed paper's (docs/hip_contact.md)."
    )


def fe_error(result: dict) -> str:
    """The model's error against its finite-element twin, where one ran."""
    twin = result.get("cross_check")
    if twin is None:
        return "No finite-element cross-check ran for this job: its error against FE was not measured here."
    if twin["status"] != "converged" or twin["peak_difference_percent"] is None:
        return f"The finite-element cross-check did not converge: {twin.get('message')}"
    return (
        f"Against its finite-element twin on {labels.case_label(twin['case'])} ({twin['dofs']:,} unknowns): "
        f"DEA − FE peak {twin['peak_difference_percent']:+.1f} %, "
        f"contact area {twin['area_difference_percent']:+.1f} %."
    )


def _model_page(result: dict, request: dict | None, reference: str | None, when: datetime) -> Figure:
    figure = _page(reference, when, result, "The model: what it assumed, and its error")
    rom = result.get("range_of_motion") or {}
    regions = rom.get("impingement_region") or {}
    motion_names = [m for m in regions if rom.get(m) is not None]
    paragraphs = [fe_error(result), *assumptions(result, request)]
    if motion_names:
        paragraphs.append(
            "Range of motion before the femoral neck meets the rim: "
            + "; ".join(f"{labels.label(m)} {rom[m]:.1f}° ({labels.label(regions[m])})" for m in motion_names)
            + "."
        )
    if result.get("lesion") is not None:
        lesion = result["lesion"]
        paragraphs.append(
            f"Lesion: JIC type {lesion['jic_type']}, {lesion['area_mm2']:.0f} mm²; intact ratio "
            + ("n/a" if lesion["intact_ratio_percent"] is None else f"{lesion['intact_ratio_percent']:.1f} %")
            + "."
        )
    text = "\n\n".join(textwrap.fill(p, WRAP) for p in paragraphs)
    figure.text(0.06, 0.88, text, fontsize=8.5, va="top", linespacing=1.45)
    return figure
