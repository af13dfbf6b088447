"""A spec that types strictly (issue 26): a TypeScript client generated from the committed
``openapi/openapi.json`` with openapi-typescript (npm, pinned in
``clients/typescript/package-lock.json``) compiles, under ``tsc --strict``, a program that
reads the typed result (always-present fields as required, activities as their names);
and a program with a misspelt field and an activity that is no preset must not compile."""

from __future__ import annotations

import shutil
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
CLIENT = ROOT / "clients" / "typescript"
TSC = ["--strict", "--noEmit", "--target", "es2020", "--module", "esnext", "--moduleResolution", "bundler"]


@pytest.fixture(scope="module")
def generated(tmp_path_factory) -> Path:
    """A folder with the pinned tools (npm ci) and the types generated from the spec."""
    npm = shutil.which("npm")
    assert npm, "npm is not installed (Node.js 18 or later; the machine's, from Debian or nodejs.org)"
    folder = tmp_path_factory.mktemp("typescript")
    for name in ("package.json", "package-lock.json", "reads_result.ts", "misspelt.ts"):
        shutil.copy(CLIENT / name, folder / name)
    installed = subprocess.run(
        [npm, "ci", "--no-audit", "--no-fund"], cwd=folder, capture_output=True, text=True, timeout=600
    )
    assert installed.returncode == 0, installed.stderr[-2000:]
    made = subprocess.run(
        [str(folder / "node_modules/.bin/openapi-typescript"), str(ROOT / "openapi/openapi.json"), "-o", "api.d.ts"],
        cwd=folder,
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert made.returncode == 0, made.stderr[-2000:]
    return folder


def _tsc(folder: Path, program: str) -> subprocess.CompletedProcess:
    return subprocess.run(
        [str(folder / "node_modules/.bin/tsc"), *TSC, program], cwd=folder, capture_output=True, text=True, timeout=300
    )


def test_a_generated_typescript_client_reads_the_typed_result_under_strict(generated):
    compiled = _tsc(generated, "reads_result.ts")
    assert compiled.returncode == 0, compiled.stdout[-3000:]
    types = (generated / "api.d.ts").read_text()
    # Results are closed: the result models carry no catch-all index signature.
    block = types[types.index("        HipSummary: {") :]
    block = block[: block.index("\n        };")]
    assert "[key: string]" not in block and "peak_pressure_mpa: number | null;" in block


def test_a_misspelt_field_and_an_unknown_activity_do_not_compile(generated):
    compiled = _tsc(generated, "misspelt.ts")
    assert compiled.returncode != 0
    assert "error TS2551: Property 'peak_presure_mpa' does not exist" in compiled.stdout, compiled.stdout
    assert "error TS2322: Type '\"jogging\"' is not assignable" in compiled.stdout, compiled.stdout
