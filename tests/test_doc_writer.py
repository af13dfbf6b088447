"""The benchmarks write docs/benchmarks.md themselves (issue 23, item 5): a script's
section is replaced and nothing else on the page moves; a failed run writes nothing;
every written section names a script that exists."""

import datetime
import re
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "benchmarks"))

import doc_writer  # noqa: E402


def test_a_section_is_replaced_and_the_rest_of_the_page_kept():
    when = datetime.datetime(2026, 12, 21, 3, 4, tzinfo=datetime.UTC)
    first = doc_writer.section("bench_x", "python benchmarks/bench_x.py", "a 1 ms\n", when, "2 cores")
    page = doc_writer.replace_section("# Page\n\nprose before\n", "bench_x", first)
    assert page.startswith("# Page\n\nprose before\n") and "a 1 ms" in page
    page += "\nprose after\n"
    second = doc_writer.section("bench_x", "python benchmarks/bench_x.py", "a 2 ms\n", when, "2 cores")
    again = doc_writer.replace_section(page, "bench_x", second)
    assert "a 2 ms" in again and "a 1 ms" not in again
    assert again.startswith("# Page\n\nprose before\n") and again.endswith("\nprose after\n")
    assert "on 2026-12-21 03:04 UTC, 2 cores:" in again


def _script(tmp_path: Path, body: str) -> Path:
    script = tmp_path / "bench_probe.py"
    script.write_text(
        "import sys\n"
        f"sys.path.insert(0, {str(ROOT / 'benchmarks')!r})\n"
        "from pathlib import Path\nimport doc_writer\n"
        f"doc_writer.record('--write-docs' in sys.argv, __file__, Path({str(tmp_path / 'page.md')!r}))\n"
        "def main():\n" + "".join(f"    {line}\n" for line in body.splitlines()) + "doc_writer.run(main)\n"
    )
    (tmp_path / "page.md").write_text("# Benchmarks\n")
    return script


def test_a_run_writes_what_it_printed_and_a_failed_run_nothing(tmp_path):
    script = _script(tmp_path, "print('median 1.5 ms')\n")
    done = subprocess.run([sys.executable, str(script), "--write-docs"], capture_output=True, text=True, timeout=60)
    assert done.returncode == 0, done.stderr
    page = (tmp_path / "page.md").read_text()
    assert "median 1.5 ms" in page and "python benchmarks/bench_probe.py` on " in page
    assert doc_writer.machine() in page

    for failure in ("1 / 0", "raise SystemExit('the suite failed')", "return 1"):
        failing = _script(tmp_path, f"print('median 9 ms')\n{failure}\n")
        args = [sys.executable, str(failing), "--write-docs"]
        done = subprocess.run(args, capture_output=True, text=True, timeout=60)
        assert "not written" in done.stderr, (failure, done.stderr)
        assert "median 9 ms" not in (tmp_path / "page.md").read_text(), failure


def test_every_written_section_is_a_script_s_and_closed():
    page = (ROOT / "docs" / "benchmarks.md").read_text(encoding="utf-8")
    names = re.findall(r"<!-- written by benchmarks/(\w+)\.py -->", page)
    assert names, "docs/benchmarks.md has no section written by a benchmark"
    for name in names:
        assert (ROOT / "benchmarks" / f"{name}.py").exists(), name
        assert page.count(f"<!-- end of {name} -->") == 1, name
        source = (ROOT / "benchmarks" / f"{name}.py").read_text()
        assert "--write-docs" in source and "doc_writer.run(main)" in source, name
