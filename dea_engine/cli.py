"""The ``dea`` command: the contract's command-line door.

    dea solve REQUEST.json [-o RESULT.json] [--summary]   (stdin/stdout when no file or "-")
    dea validate REQUEST.json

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

from . import __version__
from .api import run, validate
from .errors import InputError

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


def _write(result: dict, target: str | None, out: TextIO) -> None:
    text = json.dumps(result, allow_nan=False)
    if target is None or target == "-":
        out.write(text + "\n")
    else:
        Path(target).write_text(text + "\n", encoding="utf-8")


def summary_lines(result: dict) -> list[str]:
    """A short human summary of a result."""
    lines = [f"{result['analysis']} (engine {result['engine_version']})"]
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


def _parser() -> argparse.ArgumentParser:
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
    check = commands.add_parser("validate", help="check a request without solving it")
    check.add_argument("request", nargs="?", default="-")
    return parser


def main(argv: list[str] | None = None) -> int:
    args = _parser().parse_args(argv)
    try:
        request = read_request(args.request)
        if args.command == "validate":
            print(json.dumps({"valid": True} | validate(request)))
            return 0
        result = run(request)
    except InputError as exc:
        print("dea: bad input:", file=sys.stderr)
        for problem in exc.problems:
            print(f"  {problem}", file=sys.stderr)
        return EXIT_BAD_INPUT
    _write(result, args.output, sys.stdout)
    if args.summary:
        stream = sys.stderr if args.output in (None, "-") else sys.stdout
        print("\n".join(summary_lines(result)), file=stream)
    return 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
