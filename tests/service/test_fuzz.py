"""schemathesis against a live `dea serve` (with an API key) and the committed OpenAPI:
every check but two, a fixed seed, a bounded number of examples.

Excluded, by design:
* ``positive_data_acceptance``: a schema-valid request may still be refused with 422.
  The engine checks what a schema cannot say: lengths that agree, a rim that closes,
  a cursor that this service gave out.
* ``allow_header_conformance``: Starlette answers a method a path does not have with
  405, and its ``Allow`` lists only the methods of the route it matched, not of every
  route on that path.
* ``use_after_free``: DELETE of a queued or running job cancels it, and the job stays
  readable, ``cancelled``. Only a finished job is deleted. That is the API's contract.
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
                "run",
                str(ROOT / "openapi" / "openapi.json"),
                "--url",
                f"http://127.0.0.1:{port}",
                "--checks",
                "all",
                "--exclude-checks",
                "positive_data_acceptance,allow_header_conformance,use_after_free",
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
