"""schemathesis against a live `dea serve` (with an API key) and the committed OpenAPI:
all checks but one, a fixed seed, a bounded number of examples. Its settings, and why a
schema-valid body may still get a 422, are in ``schemathesis.toml`` beside this file.

Excluded, by design: ``use_after_free``. DELETE of a queued or running job cancels it,
and the job stays readable as ``cancelled`` (the REST-service issue's contract: a
front-end shows what was cancelled). Only a finished job is deleted, and that one is
404 afterwards (tests/service/test_api.py::test_cancel_then_delete).
"""

import os
import shutil
import subprocess
import sys
import time
from pathlib import Path

import httpx

from tests.service.test_end_to_end import free_port

ROOT = Path(__file__).resolve().parents[2]


def test_schemathesis_finds_no_server_error_and_no_spec_mismatch(tmp_path):
    url = f"sqlite:///{tmp_path / 'dea.sqlite3'}"
    env = os.environ | {"DEA_DATABASE_URL": url}
    key = subprocess.run(
        [sys.executable, "-m", "dea_engine.cli", "keys", "create", "fuzz"],
        env=env,
        capture_output=True,
        text=True,
        timeout=120,
        cwd=tmp_path,
    ).stdout.strip()
    port = free_port()
    server = subprocess.Popen(
        [sys.executable, "-m", "dea_engine.cli", "serve"],
        env=env | {"DEA_PORT": str(port)},
        cwd=tmp_path,
        stdout=open(tmp_path / "serve.log", "w"),
        stderr=subprocess.STDOUT,
    )
    try:
        for _ in range(300):
            try:
                if httpx.get(f"http://127.0.0.1:{port}/healthz", timeout=1).status_code == 200:
                    break
            except httpx.TransportError:
                time.sleep(0.1)
        schemathesis = shutil.which("schemathesis") or str(Path(sys.executable).with_name("schemathesis"))
        done = subprocess.run(
            [
                schemathesis,
                "--config-file",
                str(Path(__file__).with_name("schemathesis.toml")),
                "run",
                str(ROOT / "openapi" / "openapi.json"),
                "--url",
                f"http://127.0.0.1:{port}",
                "--checks",
                "all",
                "--exclude-checks",
                "use_after_free",
                "--max-examples",
                "25",
                "--seed",
                "20261214",
                "-H",
                f"Authorization: Bearer {key}",
                "--report-dir",
                str(tmp_path / "report"),
            ],
            capture_output=True,
            text=True,
            timeout=900,
            cwd=tmp_path,
        )
        assert done.returncode == 0, done.stdout[-6000:] + done.stderr[-2000:]
        assert "Traceback" not in (tmp_path / "serve.log").read_text()
    finally:
        server.terminate()
        server.wait(30)
