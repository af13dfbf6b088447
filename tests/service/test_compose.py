"""compose.yaml, replayed without Docker (no engine runs here): its services' commands and
environments, on top of the image's ENV from the Dockerfile, run as processes on this
machine against the local PostgreSQL, with `--scale worker=3` as the file's header says.

What is replaced, and only that: the database host (compose's ``db`` service is the
local PostgreSQL) and the API's port (a free one instead of 8000).
"""

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import httpx
import yaml
from sqlalchemy.engine import make_url

from tests.service.conftest import POSTGRES_URL, reset_postgres
from tests.service.live import free_port
from tests.service.test_container import _instructions

ROOT = Path(__file__).resolve().parents[2]
COMPOSE = yaml.safe_load((ROOT / "compose.yaml").read_text())
JOB = {
    "analysis": "hip_contact",
    "geometry": {"kind": "spherical_cap", "radius_mm": 25.0},
    "mesh": {"element_area_mm2": 8.0},
    "loads": {"cases": [{"label": "a", "force_n": [0, 1000, 0]}]},
}


def _environment(service: str, port: int) -> dict:
    """The image's ENV, then the service's environment, with the database moved here."""
    image = {k: v for k, v in _instructions()["env"].items() if k.startswith("DEA_")}
    env = image | COMPOSE["services"][service].get("environment", {})
    compose_url = make_url(env["DEA_DATABASE_URL"])
    assert compose_url.host == "db" and compose_url.database == COMPOSE["services"]["db"]["environment"]["POSTGRES_DB"]
    local = make_url(POSTGRES_URL)
    env["DEA_DATABASE_URL"] = compose_url.set(
        host=local.host, port=local.port, username=local.username, password=local.password, database=local.database
    ).render_as_string(hide_password=False)
    env["DEA_PORT"] = str(port)
    inherited = {k: v for k, v in os.environ.items() if k != "DEA_AUTH_MODE"}  # the image's default: keys
    return inherited | env


def _argv(service: str) -> list[str]:
    command = COMPOSE["services"][service]["command"]
    assert command[0] == "dea"
    return [str(Path(sys.executable).with_name("dea")), *command[1:]]


def test_compose_file_is_the_layout_the_docs_describe():
    services = COMPOSE["services"]
    assert set(services) == {"db", "api", "worker"}
    assert services["api"]["ports"] == [f"{_instructions()['env']['DEA_PORT']}:8000"]
    assert services["api"]["depends_on"]["db"]["condition"] == "service_healthy"
    assert "pg_isready" in services["db"]["healthcheck"]["test"]
    assert services["db"]["volumes"] == ["db-data:/var/lib/postgresql/data"]


def test_compose_services_run_as_written_and_drain_jobs_on_postgresql(tmp_path):
    reset_postgres(POSTGRES_URL)
    port = free_port()
    api_env = _environment("api", port)
    log = open(tmp_path / "compose.log", "w")

    # The image binds 0.0.0.0 in keys mode, the default: keyless is refused there, and say why.
    refused = subprocess.run(
        _argv("api"),
        env=api_env | {"DEA_AUTH_MODE": "keyless"},
        cwd=tmp_path,
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert refused.returncode != 0 and "refusing to serve on 0.0.0.0 without keys" in refused.stdout + refused.stderr
    # The deployment docs' first step: `docker compose run --rm api dea keys create planner`.
    key = subprocess.run(
        [_argv("api")[0], "keys", "create", "planner"], env=api_env, cwd=tmp_path, capture_output=True, text=True
    ).stdout.strip()
    assert key

    processes = [subprocess.Popen(_argv("api"), env=api_env, cwd=tmp_path, stdout=log, stderr=subprocess.STDOUT)]
    processes += [
        subprocess.Popen(
            _argv("worker"), env=_environment("worker", port), cwd=tmp_path, stdout=log, stderr=subprocess.STDOUT
        )
        for _ in range(3)  # docker compose up --scale worker=3
    ]
    base = f"http://127.0.0.1:{port}"
    headers = {"Authorization": f"Bearer {key}"}
    try:
        for _ in range(600):
            try:
                if httpx.get(f"{base}/readyz", timeout=2).json().get("live_workers") == 6:
                    break
            except (httpx.TransportError, ValueError):
                pass
            time.sleep(0.1)
        assert httpx.get(f"{base}/readyz", timeout=5).json()["live_workers"] == 6  # 3 processes x concurrency 2
        assert httpx.post(f"{base}/v1/jobs", json=JOB, timeout=30).status_code == 401  # keys are on
        ids = [httpx.post(f"{base}/v1/jobs", json=JOB, headers=headers, timeout=30).json()["id"] for _ in range(30)]
        deadline = time.monotonic() + 120
        statuses: list[str] = []
        while time.monotonic() < deadline:
            statuses = [httpx.get(f"{base}/v1/jobs/{j}", headers=headers, timeout=10).json()["status"] for j in ids]
            if all(s == "succeeded" for s in statuses):
                break
            time.sleep(0.2)
        assert statuses == ["succeeded"] * 30
    finally:
        for process in processes:
            process.send_signal(signal.SIGTERM)
        for process in processes:
            process.wait(60)
        log.close()
    assert "Traceback" not in (tmp_path / "compose.log").read_text()
