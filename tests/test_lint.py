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
