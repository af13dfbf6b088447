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
            "--dist", "loadfile", "-q", "--durations=8",
        ]  # fmt: skip
        seconds, out, code = run(quick, clone, 3600)
        counts = re.findall(r"^=+ (.+) in [\d.]+s.*=+$", out, re.M)
        print(f"quick suite (-m 'not soak', -n {args.processes}): {seconds:.0f} s wall, exit {code}: {counts[-1:]}")
        slowest = re.search(r"slowest \d+ durations =+\n(.*?)\n\n", out, re.S)
        if slowest:
            print("  slowest:\n" + "\n".join("    " + line for line in slowest.group(1).splitlines()))
        if code != 0:
            raise SystemExit(f"the quick suite failed:\n{out[-5000:]}")
        if args.ci:
            seconds, out, code = run(["bash", ".ci/run"], clone, 3600)
            counts = re.findall(r"^=+ (.+) in [\d.]+s.*=+$", out, re.M)
            print(f".ci/run: {seconds / 60:.1f} min wall, exit {code}: {counts[-1:]}")
            if code != 0:
                raise SystemExit(f".ci/run failed:\n{out[-5000:]}")


if __name__ == "__main__":
    doc_writer.run(main)
