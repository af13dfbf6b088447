"""ruff is part of the suite: lint failures fail the run."""

import shutil
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def test_ruff_is_clean():
    ruff = shutil.which("ruff") or str(Path(sys.executable).with_name("ruff"))
    done = subprocess.run([ruff, "check", "."], cwd=ROOT, capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stdout + done.stderr


def test_every_package_is_in_the_wheel():
    """pyproject.toml lists the packages by name: one left out is missing from the wheel
    and the image (found when dea_engine.fe was: the image's API failed with a 500)."""
    import tomllib

    listed = set(tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["setuptools"]["packages"])
    found = {
        ".".join(init.parent.relative_to(ROOT).parts)
        for top in ("dea_engine", "service")
        for init in (ROOT / top).rglob("__init__.py")
    } | {"service.migrations"}  # the migrations/ folder, mapped into the service package
    assert found == listed, f"in the tree, not listed: {found - listed}; listed, not in the tree: {listed - found}"


#: Functions a reader can hold (issue 23, item 4): at most this many lines (the
#: signature and docstring included) and this cyclomatic complexity (radon's count).
MAX_FUNCTION_LINES = 80
MAX_COMPLEXITY = 20


def oversized(source: str) -> list[str]:
    """The functions of ``source`` over either bound, as 'name: what'."""
    import ast

    from radon.complexity import cc_visit

    found = []
    for node in ast.walk(ast.parse(source)):
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
            lines = node.end_lineno - node.lineno + 1
            if lines > MAX_FUNCTION_LINES:
                found.append(f"{node.name}: {lines} lines")
    for block in cc_visit(source):
        if block.complexity > MAX_COMPLEXITY:
            found.append(f"{block.name}: complexity {block.complexity}")
    return found


def test_every_function_is_one_a_reader_can_hold():
    found = [
        f"{path.relative_to(ROOT)}: {item}"
        for top in ("dea_engine", "service")
        for path in sorted((ROOT / top).rglob("*.py"))
        for item in oversized(path.read_text(encoding="utf-8"))
    ]
    assert found == [], found


def test_the_size_check_sees_a_long_and_a_branching_function():
    long_one = "def f():\n" + "    x = 1\n" * 90
    branching = "def g(x):\n" + "".join(f"    if x == {k}:\n        return {k}\n" for k in range(25))
    assert oversized(long_one) == ["f: 91 lines"]
    assert oversized(branching) == ["g: complexity 26"]
