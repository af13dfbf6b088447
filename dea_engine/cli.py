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
import os
import signal
import sys
from collections.abc import Callable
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


def _write(result: dict, target: str | None, out: TextIO) -> None:
    """The result as JSON (``api.dumps``: its numpy arrays written directly)."""
    from .api import dumps

    text = dumps(result).decode()
    if target is None or target == "-":
        out.write(text + "\n")
    else:  # into a folder that may not exist yet, as --png DIR does
        Path(target).parent.mkdir(parents=True, exist_ok=True)
        Path(target).write_text(text + "\n", encoding="utf-8")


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
    solve.add_argument(
        "--view",
        choices=["summary"],
        help="write this view of the result instead (summary: without its per-element arrays)",
    )
    solve.add_argument("--png", metavar="DIR", help="hip: write pressure maps (and the cycle plot) as PNGs")
    solve.add_argument("--png-all", action="store_true", help="hip: a pressure map for every frame of a cycle")
    solve.add_argument("--glb", metavar="FILE", help="hip: write the acetabulum with pressure colours as GLB")
    solve.add_argument("--case", metavar="LABEL", help="hip: the case to draw (default: the peak case)")
    solve.add_argument("--pdf", metavar="FILE", help="hip: write the report for the patient's file (PDF)")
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
    return quiet_on_a_closed_pipe(lambda: run_command(parser.parse_args(argv)))


def quiet_on_a_closed_pipe(command: Callable[[], int]) -> int:
    """``command``'s exit status; when its reader stops reading (``dea activities | head``)
    128 + SIGPIPE, as a shell reports a command a pipe ended, and no traceback: standard
    output goes to /dev/null, so that the interpreter's last flush cannot fail again."""
    try:
        status = command()
        sys.stdout.flush()
        return status
    except BrokenPipeError:
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 128 + signal.SIGPIPE


def run_command(args: argparse.Namespace) -> int:
    """Run an engine command (solve, validate, activities); the exit status."""
    if args.command == "activities":
        from .hip.loads import describe_activities
        from .outputs.summaries import activities_lines

        print(json.dumps(describe_activities(), indent=1) if args.json else "\n".join(activities_lines()))
        return 0
    from .api import run, validate  # the engine loads with the command that needs it
    from .outputs.summaries import summary_lines

    try:
        request = read_request(args.request)
        base = Path.cwd() if args.request == "-" else Path(args.request).resolve().parent
        request = load_mesh_file(request, base)
        if args.command == "validate":
            print(json.dumps({"valid": True} | validate(request, fe_memory_limit_mb=args.fe_memory_mb)))
            return 0
        result = run(request, fe_memory_limit_mb=args.fe_memory_mb, arrays=True)
    except InputError as exc:
        return bad_input(exc)
    # The result first: a picture that cannot be drawn (a --case no case has) loses nothing.
    if args.view:
        from .outputs.views import view

        _write(view(result, args.view), args.output, sys.stdout)
    else:
        _write(result, args.output, sys.stdout)
    stream = sys.stderr if args.output in (None, "-") else sys.stdout
    if args.summary:
        print("\n".join(summary_lines(result)), file=stream)
    try:
        written, notes = _write_files(args, result, request)
    except InputError as exc:
        return bad_input(exc)
    for name in written:
        print(f"wrote {name}", file=stream)
    for note in notes:
        print(note, file=stream)
    return 0


def _write_files(args: argparse.Namespace, result: dict, request: dict) -> tuple[list[str], list[str]]:
    """The pictures, VTK file and report the command asked for: (files written, notes)."""
    from .hip.results import as_lists
    from .outputs.files import write_pictures, write_report, write_vtk

    written: list[str] = []
    notes: list[str] = []
    if not (args.png or args.glb or args.vtk or args.pdf):
        return written, notes
    result = as_lists(result)  # the outputs read the contract's list form
    if result["analysis"] == "hip_cohort":
        if args.glb or args.vtk or args.pdf:
            raise InputError.at("", "a cohort is drawn with --png (its statistics' distributions) only")
        return write_pictures(result, args.png, None, None, False)
    if result["analysis"] not in ("hip_contact", "hip_study"):
        raise InputError.at("", "--png, --glb, --vtk and --pdf draw hip_contact and hip_study results only")
    if args.png or args.glb:
        written, notes = write_pictures(result, args.png, args.glb, args.case, args.png_all)
    if args.vtk:
        written.append(write_vtk(result, args.vtk))
    if args.pdf:
        written.append(write_report(result, request, args.pdf))
    return written, notes


def bad_input(exc: InputError) -> int:
    """Every problem on stderr, a field to a line; the exit status for bad input."""
    print("dea: bad input:", file=sys.stderr)
    for problem in exc.problems:
        print(f"  {problem}", file=sys.stderr)
    return EXIT_BAD_INPUT


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
