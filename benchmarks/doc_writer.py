"""Benchmarks write their own figures into ``docs/benchmarks.md`` (issue 23, item 5).

A script run with ``--write-docs`` prints as always, and when it ends without an error
its printed output replaces its own section of the page, between
``<!-- written by benchmarks/NAME.py -->`` and ``<!-- end of NAME -->``, headed by the
command, the date and the machine. Nothing is copied by hand, so a figure on the page
is what the script printed.

    parser.add_argument("--write-docs", action="store_true", help=doc_writer.HELP)
    args = parser.parse_args()
    doc_writer.record(args.write_docs, __file__)
    ...

    if __name__ == "__main__":
        doc_writer.run(main)
"""

from __future__ import annotations

import datetime
import io
import os
import platform
import re
import sys
from pathlib import Path

DOCS = Path(__file__).resolve().parents[1] / "docs" / "benchmarks.md"
#: Environment settings that change a benchmark's figures (BLAS threads), named in its command.
THREAD_SETTINGS = ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS")
HELP = "also write the printed figures into docs/benchmarks.md, with the date and the machine"


def machine() -> str:
    """'2 cores (CPU model), 24 GiB, Linux 6.1, Python 3.11.2' for this machine."""
    model = ""
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                model = f" ({line.split(':', 1)[1].strip()})"
                break
        lines = Path("/proc/meminfo").read_text().splitlines()
        kib = next(int(x.split()[1]) for x in lines if x.startswith("MemTotal"))
        memory = f", {kib / 2**20:.0f} GiB"
    except (OSError, StopIteration, ValueError):  # pragma: no cover - not Linux
        memory = ""
    cores = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count()
    return f"{cores} cores{model}{memory}, {platform.system()} {platform.release()}, Python {platform.python_version()}"


def markers(name: str) -> tuple[str, str]:
    return f"<!-- written by benchmarks/{name}.py -->", f"<!-- end of {name} -->"


def section(name: str, command: str, output: str, when: datetime.datetime, where: str) -> str:
    """The section's text, markers included."""
    start, end = markers(name)
    stamp = when.strftime("%Y-%m-%d %H:%M UTC")
    return f"{start}\n`{command}` on {stamp}, {where}:\n\n```text\n{output.rstrip()}\n```\n{end}"


def replace_section(page: str, name: str, text: str) -> str:
    """``page`` with ``name``'s section replaced by ``text`` (appended at the end of the
    page when it has none yet)."""
    start, end = markers(name)
    pattern = re.compile(re.escape(start) + r".*?" + re.escape(end), re.DOTALL)
    if pattern.search(page):
        return pattern.sub(lambda _: text, page, count=1)
    return page.rstrip("\n") + "\n\n" + text + "\n"


class _Tee(io.TextIOBase):
    def __init__(self, stream):
        self.stream, self.copy = stream, io.StringIO()

    def write(self, text: str) -> int:
        self.copy.write(text)
        return self.stream.write(text)

    def flush(self) -> None:
        self.stream.flush()


_recording: dict = {}


def record(enabled: bool, script: str, docs: Path = DOCS) -> None:
    """From now on, keep what this process prints (when ``enabled``); ``run`` writes it
    into the script's section of ``docs`` when ``main`` succeeds."""
    if not enabled:
        return
    name = Path(script).stem
    args = [a for a in sys.argv[1:] if a != "--write-docs"]
    # the settings that change a figure, as the command would be typed to repeat it
    env = [f"{k}={os.environ[k]}" for k in THREAD_SETTINGS if k in os.environ]
    command = " ".join([*env, "python", f"benchmarks/{name}.py", *args])
    tee = _Tee(sys.stdout)
    sys.stdout = tee
    _recording.update(name=name, command=command, tee=tee, docs=docs)


def run(main):
    """``main()``; when it returns (or exits) with 0 or None, what it printed is written
    into its section (if ``record`` was enabled). A run that raises or fails writes
    nothing. Returns ``main``'s own return value."""
    try:
        code = main()
    except SystemExit as stop:
        _finish(stop.code in (None, 0))
        raise
    except BaseException:
        _finish(False)
        raise
    _finish(code in (None, 0))
    return code


def _finish(succeeded: bool) -> None:
    if not _recording:
        return
    tee, docs, name, command = (_recording[k] for k in ("tee", "docs", "name", "command"))
    sys.stdout = tee.stream
    _recording.clear()
    if not succeeded:
        print(f"not written into {docs}: the run failed", file=sys.stderr)
        return
    text = section(name, command, tee.copy.getvalue(), datetime.datetime.now(datetime.UTC), machine())
    docs.write_text(replace_section(docs.read_text(encoding="utf-8"), name, text), encoding="utf-8")
    print(f"wrote {name}'s figures into {docs}")
