"""The ``dea`` command: the contract's command-line door.

    dea solve REQUEST.json [-o RESULT.json] [--summary] [--png DIR] [--glb FILE] [--vtk FILE] [--case LABEL]
    dea validate REQUEST.json
    dea activities                 the activity presets: what is measured, what is assumed

(The service's commands, ``dea serve`` and the rest, are added by ``service.cli``, which
is the ``dea`` entry point: the engine does not import the service.)

stdin/stdout when no file or "-". For a ``mesh`` geometry the command line also takes
``"file": "socket.stl"`` (STL, PLY or OBJ, read with trimesh, relative to the request's
folder) in place of ``vertices_mm`` and ``faces``.

Exit status: 0 when the request was computed (each case's ``status`` says how it
ended), 2 for bad input (every bad field named on stderr, no traceback), 1 for an
internal failure.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path
from typing import TextIO

from .errors import InputError
from .version import __version__

EXIT_BAD_INPUT = 2


def _reject_constant(token: str) -> float:
    raise InputError.at("", f"{token} is not a number JSON allows (NaN and infinities are refused)")


def read_request(source: str) -> dict:
    """Read a JSON request from a path, or stdin for ``"-"``; raises ``InputError``."""
    where = "stdin" if source == "-" else source
    try:
        text = sys.stdin.read() if source == "-" else Path(source).read_text(encoding="utf-8")
    except OSError as exc:
        raise InputError.at("", f"cannot read {where}: {exc.strerror or exc}") from None
    except UnicodeDecodeError:
        raise InputError.at("", f"{where} is not UTF-8 text") from None
    try:
        return json.loads(text, parse_constant=_reject_constant)
    except json.JSONDecodeError as exc:
        raise InputError.at(
            "", f"{where} is not valid JSON: {exc.msg} at line {exc.lineno} column {exc.colno}"
        ) from None


def load_mesh_file(request: dict, base: Path) -> dict:
    """Replace ``geometry.file`` of a mesh request by the file's vertices and faces."""
    geometry = request.get("geometry") if isinstance(request, dict) else None
    if not (isinstance(geometry, dict) and geometry.get("kind") == "mesh" and "file" in geometry):
        return request
    import trimesh

    name = geometry["file"]
    path = Path(name) if Path(str(name)).is_absolute() else base / str(name)
    if path.suffix.lower() not in (".stl", ".ply", ".obj"):
        raise InputError.at("geometry.file", f"{name!r}: give an STL, PLY or OBJ file")
    try:
        surface = trimesh.load(path, force="mesh", process=False)
    except (OSError, ValueError) as exc:
        raise InputError.at("geometry.file", f"cannot read {name!r}: {exc}") from None
    rest = {k: v for k, v in geometry.items() if k != "file"}
    vertices = surface.vertices.tolist()
    faces = surface.faces.tolist()
    return request | {"geometry": rest | {"vertices_mm": vertices, "faces": faces}}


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
    without one)."""
    from .hip import pictures

    written: list[str] = []
    notes: list[str] = []
    if result["analysis"] == "hip_study":
        if png_dir is not None:
            Path(png_dir).mkdir(parents=True, exist_ok=True)
            target = Path(png_dir) / "study.png"
            target.write_bytes(pictures.study_png(result))
            written.append(str(target))
        # (member, its PNG folder, its GLB file): each member's maps, the GLB the best's
        drawn: list[tuple[dict | None, str | None, str | None]] = []
        if png_dir is not None:
            drawn += [(result[key], str(Path(png_dir) / which), None) for which, key in pictures.STUDY_MEMBERS.items()]
        if glb_file is not None:
            drawn.append((result["best_result"] or result["baseline"], None, glb_file))
        for member, folder, glb in drawn:
            if member is not None:
                files, not_drawn = write_pictures(member, folder, glb, case, every)
                written += files
                notes += not_drawn
        return written, notes
    if not any(c["status"] == "converged" for c in result["cases"]):
        where = " and ".join(name for name in (png_dir, glb_file) if name is not None)
        return [], [f"no pictures in {where}: no case of this result converged"]
    if png_dir is not None:
        folder = Path(png_dir)
        folder.mkdir(parents=True, exist_ok=True)
        converged = [c for c in result["cases"] if c["status"] == "converged"]
        cycle = [c for c in converged if c.get("cycle_percent") is not None]
        if case is not None:
            chosen = [case]
        elif every or len(cycle) < 2:
            chosen = [c["label"] for c in converged]
        else:
            chosen = [result["summary"]["peak_case"]]
        for label in chosen:
            target = folder / f"pressure_{_safe(label)}.png"
            target.write_bytes(pictures.pressure_map_png(result, label))
            written.append(str(target))
        if len(cycle) >= 2:
            target = folder / "cycle.png"
            target.write_bytes(pictures.cycle_png(result))
            written.append(str(target))
        if (result.get("cross_check") or {}).get("status") == "converged":
            target = folder / f"cross_check_{_safe(result['cross_check']['case'])}.png"
            target.write_bytes(pictures.cross_check_png(result))
            written.append(str(target))
    if glb_file is not None:
        Path(glb_file).write_bytes(pictures.pressure_glb(result, case))
        written.append(glb_file)
    return written, notes


def write_vtk(result: dict, target: str) -> str:
    """The VTK PolyData file of a hip result (a study's: its best, else its baseline)."""
    from .hip.exports import vtp_bytes

    member = (result["best_result"] or result["baseline"]) if result["analysis"] == "hip_study" else result
    Path(target).parent.mkdir(parents=True, exist_ok=True)
    Path(target).write_bytes(vtp_bytes(member))
    return target


def _write(result: dict, target: str | None, out: TextIO) -> None:
    text = json.dumps(result, allow_nan=False)
    if target is None or target == "-":
        out.write(text + "\n")
    else:  # into a folder that may not exist yet, as --png DIR does
        Path(target).parent.mkdir(parents=True, exist_ok=True)
        Path(target).write_text(text + "\n", encoding="utf-8")


def summary_lines(result: dict) -> list[str]:
    """A short human summary of a result."""
    lines = [f"{result['analysis']} (engine {result['engine_version']})"]
    if result["analysis"] == "hip_contact":
        return lines + hip_summary_lines(result)
    if result["analysis"] == "hip_study":
        return lines + study_summary_lines(result)
    for case in result["cases"]:
        lines.append(f"case {case['label']!r}: {case['status']} after {case['iterations']} iterations")
        if case["status"] != "converged":
            lines.append(f"  {case['message']}")
            continue
        lines.append(
            f"  force balance error {case['force_balance_error_n']:.3g} N, "
            f"moment balance error {case['moment_balance_error_nmm']:.3g} N·mm"
        )
        for name, body in (case.get("bodies") or {}).items():
            disp = ", ".join(f"{v:.4g}" for v in body["displacement_mm"])
            lines.append(f"  body {name}: displacement [{disp}] mm, rotation {body['rotation_rad']} rad")
        zones = case.get("zones") or {}
        if zones:
            lines.append("  zone   mean σn (MPa)   sum σn (MPa)   max slip (mm)")
            for name, zone in zones.items():
                lines.append(
                    f"  {name:>5}  {zone['mean_normal_stress_mpa']:13.3f}  {zone['sum_normal_stress_mpa']:13.2f}"
                    f"  {zone['max_slip_mm']:14.3e}"
                )
        for warning in case.get("warnings", []):
            lines.append(f"  warning: {warning}")
    return lines


def hip_summary_lines(result: dict) -> list[str]:
    g = result["geometry"]
    lines = [
        f"head radius {g['head_radius_mm']:.2f} mm, articular area {g['articular_area_mm2']:.0f} mm², "
        f"{g['elements']} elements" + (f", CE angle {g['ce_angle_deg']:.1f}°" if g["ce_angle_deg"] is not None else "")
    ]
    lines += [f"warning: {w}" for w in g["warnings"]]
    shown = result["cases"] if len(result["cases"]) <= 12 else []
    for case in shown:
        if case["status"] != "converged":
            lines.append(f"case {case['label']!r}: {case['status']}: {case['message']}")
            continue
        lines.append(
            f"case {case['label']!r}: peak {case['peak_pressure_mpa']:.3f} MPa ({case['peak_region']}), "
            f"contact {case['contact_area_percent']:.1f} %, mean {case['mean_pressure_mpa']:.3f} MPa, "
            f"balance error {case['force_balance_error_n']:.2g} N, {case['iterations']} iterations"
        )
    s = result["summary"]
    if s["peak_pressure_mpa"] is not None:
        cycle = f" at {s['cycle_percent']:g} % of the cycle" if s["cycle_percent"] is not None else ""
        force = f", contact force {s['contact_force_percent_bw']:.0f} %BW" if s["contact_force_percent_bw"] else ""
        lines.append(
            f"summary: peak {s['peak_pressure_mpa']:.3f} MPa ({s['peak_region']}) in {s['peak_case']!r}"
            f"{cycle}, contact area {s['contact_area_percent']:.1f} %{force}; "
            f"{s['cases_converged']} of {s['cases']} cases converged"
        )
    else:
        lines.append(f"summary: no case converged ({s['cases']} cases)")
    if s.get("peak_exposure_mpa_s") is not None:
        lines.append(
            f"exposure over the {result['loads']['cycle_duration_s']:g} s cycle: peak {s['peak_exposure_mpa_s']:.3f}, "
            f"mean {s['mean_exposure_mpa_s']:.3f} MPa·s"
            + (" (the duration is ASSUMED)" if result["loads"].get("cycle_duration_assumed") else "")
        )
    if s.get("threshold_mpa") is not None:
        overload = "" if s["peak_overload_mpa_s"] is None else f"peak overload {s['peak_overload_mpa_s']:.3f} MPa·s, "
        lines.append(f"above {s['threshold_mpa']:g} MPa: {overload}{s['overload_area_mm2']:.0f} mm² ever above")
    indices = g.get("indices") or {}
    if indices:
        shown_indices = [
            ("CE", "lateral_ce_deg"),
            ("anterior coverage", "anterior_coverage_deg"),
            ("AASA", "anterior_sector_deg"),
            ("PASA", "posterior_sector_deg"),
            ("inclination", "inclination_deg"),
            ("anteversion", "anteversion_deg"),
        ]
        text = ", ".join(f"{name} {_deg(indices[key])}" for name, key in shown_indices)
        lines.append(f"indices: {text}, head coverage {indices['head_coverage_percent']:.1f} %")
    if g.get("correction"):
        c = g["correction"]
        lines.append(
            f"correction: lateral {c['lateral_deg']:g}°, anterior {c['anterior_deg']:g}°, "
            f"anteversion {c['anteversion_deg']:g}°"
        )
    if result["loads"]["posture_assumed"]:
        lines.append("note: the hip posture is the engine's ASSUMED typical posture (see `dea activities`)")
    return lines + cross_check_lines(result.get("cross_check"))


def cross_check_lines(fe: dict | None) -> list[str]:
    """The finite-element twin, against the DEA."""
    if fe is None:
        return []
    if fe["status"] != "converged":
        return [f"FE twin on {fe['case']!r}: {fe['status']}: {fe['message']} (the DEA result stands)"]
    refinement = fe["refinement"]
    moved = refinement["peak_change_percent"]
    return [
        f"FE twin on {fe['case']!r}: peak {fe['peak_pressure_mpa']:.3f} MPa, "
        f"contact {fe['contact_area_percent']:.1f} %; "
        f"DEA − FE: peak {fe['peak_difference_percent']:+.1f} %, area {fe['area_difference_percent']:+.1f} %",
        f"FE twin: {fe['dofs']} unknowns, {fe['seconds']:.1f} s"
        + ("" if moved is None else f"; its peak moved {moved:+.1f} % on the last of {refinement['levels']} levels"),
        *(f"warning: {w}" for w in fe["warnings"]),
    ]


def _deg(value: float | None) -> str:
    return "n/a" if value is None else f"{value:.1f}°"


def _figure(entry: dict, name: str) -> float | None:
    return entry["summary"].get(name, entry["indices"].get(name))


def study_summary_lines(result: dict) -> list[str]:
    """The variants as a table (values, status, the objective and the bounded figures,
    feasible), then the best, the baseline and the refinement."""
    objective = result["objective"]
    metric = (objective["minimise"] or objective["maximise"]) if objective else "peak_pressure_mpa"
    bounded = [b["metric"] for b in objective["subject_to"]] if objective else []
    columns = [metric, *(m for m in dict.fromkeys(bounded) if m != metric)]
    names = [a["path"].rsplit(".", 1)[-1] for a in result["axes"]]
    lines = ["  ".join(f"{n:>14}" for n in names) + "  " + "  ".join(f"{c:>22}" for c in columns) + "  feasible"]
    best = result["best"]["variant"] if result["best"] else None
    for k, v in enumerate(result["variants"]):
        figures = "  ".join(f"{'n/a' if _figure(v, c) is None else format(_figure(v, c), '.4g'):>22}" for c in columns)
        mark = "yes" if v["feasible"] else "no"
        lines.append(
            "  ".join(f"{x:>14g}" for x in v["values"])
            + "  "
            + figures
            + f"  {mark}"
            + ("  <- best" if k == best else "")
            + ("" if v["status"] == "converged" else f"  ({v['status']})")
        )
    s = result["summary"]
    lines.append(f"{s['variants']} variants, {s['converged']} converged, {s['feasible']} feasible")
    if result["best"] is not None:
        values = ", ".join(f"{n} = {x:g}" for n, x in zip(names, result["best"]["values"], strict=True))
        lines.append(f"best: {values}: {metric} {s['best_value']:.4g} (baseline {s['baseline_value']:.4g})")
    elif objective is not None:
        lines.append("best: none (no variant is feasible)")
    refined = result["refined"]
    if refined is not None:
        values = ", ".join(f"{n} = {x:.3g}" for n, x in zip(names, refined["values"], strict=True))
        found = f"{metric} {refined['value']:.4g}" if refined["value"] is not None else "nothing feasible"
        verdict = "better than the grid's best" if refined["improved"] else "no better than the grid's best"
        lines.append(f"refined ({refined['evaluations']} solves): {values}: {found}, {verdict}")
    return lines


def activities_lines() -> list[str]:
    from .hip.loads import SOURCE, describe_activities

    lines = [
        f"Forces MEASURED: {SOURCE}.",
        "Postures ASSUMED: typical adult kinematics written for this engine, not measured on that patient;",
        "send your patient's posture as loads.posture or loads.posture_curve.",
        "",
    ]
    lines.append(
        f"{'name':<15} {'peak force':>10} {'at':>5}  assumed posture at the peak (flexion, adduction, rotation)"
    )
    for a in describe_activities():
        p = a["posture_at_peak_deg"]
        lines.append(
            f"{a['name']:<15} {a['peak_force_percent_bw']:>7.1f}%BW {a['peak_cycle_percent']:>4.0f}%  "
            f"{p['flexion_deg']:5.1f}°, {p['adduction_deg']:4.1f}°, {p['rotation_deg']:4.1f}°  "
            f"({a['description']})"
        )
    return lines


def build_parser() -> tuple[argparse.ArgumentParser, argparse._SubParsersAction]:
    """The engine's commands (solve, validate, activities), and the subcommand table to
    which ``service.cli`` adds the service's."""
    parser = argparse.ArgumentParser(prog="dea", description="Discrete Element Analysis of joint contact")
    parser.add_argument("--version", action="version", version=f"dea {__version__}")
    commands = parser.add_subparsers(dest="command", required=True)
    solve = commands.add_parser("solve", help="solve a request, write its result JSON")
    solve.add_argument("request", nargs="?", default="-", help="request JSON file (default: stdin)")
    solve.add_argument("-o", "--output", help="result JSON file (default: stdout)")
    solve.add_argument(
        "--summary",
        action="store_true",
        help="print a short summary (to stdout, or to stderr when the result goes to stdout)",
    )
    solve.add_argument("--png", metavar="DIR", help="hip: write pressure maps (and the cycle plot) as PNGs")
    solve.add_argument("--png-all", action="store_true", help="hip: a pressure map for every frame of a cycle")
    solve.add_argument("--glb", metavar="FILE", help="hip: write the acetabulum with pressure colours as GLB")
    solve.add_argument("--case", metavar="LABEL", help="hip: the case to draw (default: the peak case)")
    solve.add_argument(
        "--vtk", metavar="FILE", help="hip: write the surface with every frame's pressure as VTK PolyData (.vtp)"
    )
    check = commands.add_parser("validate", help="check a request without solving it")
    check.add_argument("request", nargs="?", default="-")
    for command in (solve, check):
        command.add_argument(
            "--fe-memory-mb",
            type=float,
            metavar="MB",
            help="the memory a finite-element cross-check may be estimated to need (default: this process's "
            "limit, else the machine's available memory)",
        )
    listing = commands.add_parser("activities", help="list the activity presets and their sources")
    listing.add_argument("--json", action="store_true", help="as JSON")
    return parser, commands


def main(argv: list[str] | None = None) -> int:
    """``python -m dea_engine.cli``: the engine's commands only (``dea`` is ``service.cli``)."""
    parser, _commands = build_parser()
    return run_command(parser.parse_args(argv))


def run_command(args: argparse.Namespace) -> int:
    """Run an engine command (solve, validate, activities); the exit status."""
    if args.command == "activities":
        from .hip.loads import describe_activities

        print(json.dumps(describe_activities(), indent=1) if args.json else "\n".join(activities_lines()))
        return 0
    from .api import run, validate  # the engine loads with the command that needs it

    try:
        request = read_request(args.request)
        base = Path.cwd() if args.request == "-" else Path(args.request).resolve().parent
        request = load_mesh_file(request, base)
        if args.command == "validate":
            print(json.dumps({"valid": True} | validate(request, fe_memory_limit_mb=args.fe_memory_mb)))
            return 0
        result = run(request, fe_memory_limit_mb=args.fe_memory_mb)
    except InputError as exc:
        return bad_input(exc)
    # The result first: a picture that cannot be drawn (a --case no case has) loses nothing.
    _write(result, args.output, sys.stdout)
    stream = sys.stderr if args.output in (None, "-") else sys.stdout
    if args.summary:
        print("\n".join(summary_lines(result)), file=stream)
    written: list[str] = []
    notes: list[str] = []
    try:
        if args.png or args.glb or args.vtk:
            if result["analysis"] not in ("hip_contact", "hip_study"):
                raise InputError.at("", "--png, --glb and --vtk draw hip_contact and hip_study results only")
            if args.png or args.glb:
                written, notes = write_pictures(result, args.png, args.glb, args.case, args.png_all)
            if args.vtk:
                written.append(write_vtk(result, args.vtk))
    except InputError as exc:
        return bad_input(exc)
    for name in written:
        print(f"wrote {name}", file=stream)
    for note in notes:
        print(note, file=stream)
    return 0


def bad_input(exc: InputError) -> int:
    """Every problem on stderr, a field to a line; the exit status for bad input."""
    print("dea: bad input:", file=sys.stderr)
    for problem in exc.problems:
        print(f"  {problem}", file=sys.stderr)
    return EXIT_BAD_INPUT


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
