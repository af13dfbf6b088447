"""The suites' times on a fresh clone: the quick suite (``-m 'not soak'``, the 5-minute
target of issue 23) and, with ``--ci``, the whole of ``.ci/run`` (the 30-minute one).

Clones the committed ``HEAD`` of this repository into a temporary folder, installs it
into a new virtual environment as the README's test command does (the install is timed
apart), then runs the suite and prints its wall time, pytest's own count line, and the
slowest tests. Nothing of this checkout is used but its commits.

Usage: ``python benchmarks/suite_times.py [--ci] [--processes 3] [--write-docs]``
"""

from __future__ import annotations

import argparse
import re
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import doc_writer

ROOT = Path(__file__).resolve().parents[1]


def run(command: list[str] | str, cwd: Path, timeout: float) -> tuple[float, str, int]:
    started = time.perf_counter()
    done = subprocess.run(
        command, cwd=cwd, shell=isinstance(command, str), capture_output=True, text=True, timeout=timeout
    )
    return time.perf_counter() - started, done.stdout + done.stderr, done.returncode


def _counts(out: str) -> str:
    """pytest's last count line, e.g. '483 passed, 16 deselected in 298.1s'."""
    lines = re.findall(r"^=* ?(\d+ (?:passed|failed).* in [\d.]+s)", out, re.M)
    return lines[-1] if lines else "no count line"


def _slowest(out: str, tests: int = 10, files: int = 8) -> str:
    """The slowest tests and the test files' totals (setup, call and teardown), from
    ``--durations=0``: what decides the wall time, a file being one process's unit."""
    rows = [
        (float(s), what, node) for s, what, node in re.findall(r"^([\d.]+)s (call|setup|teardown)\s+(\S+)", out, re.M)
    ]
    per_file: dict[str, float] = {}
    for seconds, _, node in rows:
        per_file[node.split("::")[0]] = per_file.get(node.split("::")[0], 0.0) + seconds
    lines = [f"  test seconds in all: {sum(r[0] for r in rows):.0f} s; slowest tests:"]
    lines += [f"    {s:6.1f} s {what:<8} {node}" for s, what, node in sorted(rows, reverse=True)[:tests]]
    lines.append("  slowest files (their tests' seconds added):")
    lines += [f"    {s:6.1f} s {name}" for name, s in sorted(per_file.items(), key=lambda x: -x[1])[:files]]
    return "\n".join(lines)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--ci", action="store_true", help="also time .ci/run (about 20-30 minutes)")
    parser.add_argument("--processes", type=int, default=3, help="pytest-xdist processes for the quick suite")
    parser.add_argument("--write-docs", action="store_true", help=doc_writer.HELP)
    args = parser.parse_args()
    doc_writer.record(args.write_docs, __file__)
    commit = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=ROOT, capture_output=True, text=True).stdout
    with tempfile.TemporaryDirectory(prefix="dea-suite-") as folder:
        clone = Path(folder) / "clone"
        subprocess.run(["git", "clone", "-q", str(ROOT), str(clone)], check=True)
        seconds, out, code = run(
            f"{sys.executable} -m venv .venv && .venv/bin/pip install -q -e '.[test]'", clone, 1800
        )
        if code != 0:
            raise SystemExit(f"the install failed:\n{out[-3000:]}")
        print(f"fresh clone of {commit.strip()}: install {seconds:.0f} s")
        quick = [
            ".venv/bin/python", "-m", "pytest", "-m", "not soak", "-n", str(args.processes),
            "--dist", "loadfile", "-q", "--durations=0",
        ]  # fmt: skip
        seconds, out, code = run(quick, clone, 3600)
        print(f"quick suite (-m 'not soak', -n {args.processes}): {seconds:.0f} s wall, exit {code}: {_counts(out)}")
        print(_slowest(out))
        if code != 0:
            raise SystemExit(f"the quick suite failed:\n{out[-5000:]}")
        if args.ci:
            seconds, out, code = run(["bash", ".ci/run"], clone, 3600)
            print(f".ci/run: {seconds / 60:.1f} min wall, exit {code}: {_counts(out)}")
            if code != 0:
                raise SystemExit(f".ci/run failed:\n{out[-5000:]}")


if __name__ == "__main__":
    doc_writer.run(main)
