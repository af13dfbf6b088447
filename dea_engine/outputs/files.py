"""The command line's outputs as files: ``dea solve --png DIR --glb FILE --vtk FILE``.
What is drawn, and what cannot be, is ``render``'s and ``subject``'s (``dea_engine.outputs``)."""

from __future__ import annotations

from pathlib import Path

from ..errors import NothingToDraw
from . import STUDY_MEMBERS, default_variant, render, study_member, subject


def _safe(label: str) -> str:
    """A file-name part for a case label: "normal_walking 19%" -> "normal_walking_19pct"
    (letters, digits, "-", "." and single "_" between words; nothing stray at the ends)."""
    text = label.replace("%", "pct")
    text = "".join(ch if ch.isalnum() or ch in "-." else "_" for ch in text)
    return "_".join(part for part in text.split("_") if part) or "case"


def write_pictures(
    result: dict, png_dir: str | None, glb_file: str | None, case: str | None, every: bool
) -> tuple[list[str], list[str]]:
    """Write the hip pictures asked for; returns the files written and notes on those
    not drawn (a result with no converged case has no pressure to draw). For a study:
    its grid (``study.png``), and the baseline's and the best's pictures (and the
    refined one's) in folders of those names; the GLB is the best's (the baseline's
    without one). For a cohort: ``cohort.png``, its statistics' distributions."""
    if result["analysis"] == "hip_study":
        return _write_study_pictures(result, png_dir, glb_file, case, every)
    if result["analysis"] == "hip_cohort":  # its statistics' distributions, cohort.png
        if png_dir is None:
            return [], []
        Path(png_dir).mkdir(parents=True, exist_ok=True)
        target = Path(png_dir) / "cohort.png"
        target.write_bytes(render(result, "png"))
        return [str(target)], []
    try:
        subject(result, "png")
    except NothingToDraw as exc:
        where = " and ".join(name for name in (png_dir, glb_file) if name is not None)
        return [], [f"no pictures in {where}: {exc}"]
    written = [] if png_dir is None else _write_maps(result, Path(png_dir), case, every)
    if glb_file is not None:
        Path(glb_file).write_bytes(render(result, "glb", case=case))
        written.append(glb_file)
    return written, []


def _write_study_pictures(
    result: dict, png_dir: str | None, glb_file: str | None, case: str | None, every: bool
) -> tuple[list[str], list[str]]:
    written: list[str] = []
    notes: list[str] = []
    # (member, its PNG folder, its GLB file): each member's maps, the GLB the best's
    drawn: list[tuple[dict | None, str | None, str | None]] = []
    if png_dir is not None:
        Path(png_dir).mkdir(parents=True, exist_ok=True)
        target = Path(png_dir) / "study.png"
        target.write_bytes(render(result, "png"))
        written.append(str(target))
        drawn += [(result[key], str(Path(png_dir) / which), None) for which, key in STUDY_MEMBERS.items()]
    if glb_file is not None:
        drawn.append((study_member(result, default_variant(result)), None, glb_file))
    for member, folder, glb in drawn:
        if member is not None:
            files, not_drawn = write_pictures(member, folder, glb, case, every)
            written += files
            notes += not_drawn
    return written, notes


def _write_maps(result: dict, folder: Path, case: str | None, every: bool) -> list[str]:
    """A hip result's PNGs: the case asked for (else every converged case, or the peak's
    alone in a cycle), the cycle's curves, the femoral head's map, and the cross-check's
    comparison."""
    folder.mkdir(parents=True, exist_ok=True)
    converged = [c for c in result["cases"] if c["status"] == "converged"]
    cycle = [c for c in converged if c.get("cycle_percent") is not None]
    if case is not None:
        chosen = [case]
    elif every or len(cycle) < 2:
        chosen = [c["label"] for c in converged]
    else:
        chosen = [result["summary"]["peak_case"]]
    pictures = [(f"pressure_{_safe(label)}.png", {"fmt": "png", "case": label}) for label in chosen]
    if len(cycle) >= 2:
        pictures.append(("cycle.png", {"fmt": "cycle.png"}))
    if (result.get("femoral_head") or {}).get("peak_pressure_mpa") is not None:
        pictures.append(("femoral_head.png", {"fmt": "head.png"}))
    if (result.get("cross_check") or {}).get("status") == "converged":
        pictures.append((f"cross_check_{_safe(result['cross_check']['case'])}.png", {"fmt": "png", "compare": "fe"}))
    written = []
    for name, how in pictures:
        target = folder / name
        target.write_bytes(render(result, **how))
        written.append(str(target))
    return written


def write_vtk(result: dict, target: str) -> str:
    """The VTK PolyData file of a hip result (a study's: its best, else its baseline)."""
    Path(target).parent.mkdir(parents=True, exist_ok=True)
    Path(target).write_bytes(render(result, "vtp"))
    return target


def write_report(result: dict, request: dict, target: str) -> str:
    """The report (PDF) of a hip result or study, for the patient's file."""
    Path(target).parent.mkdir(parents=True, exist_ok=True)
    Path(target).write_bytes(render(result, "pdf", request=request))
    return target
