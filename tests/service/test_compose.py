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
import pytest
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


def compose_problems(compose: dict) -> list[str]:
    """What in compose.yaml does not fit the image and the CLI (issue 23: the old test
    restated the file): each service's command parses as a ``dea`` command, each DEA_
    variable is a setting, the API's published port reaches the port the image listens
    on, the API waits for a healthy database, and every service shares the database URL."""
    import argparse

    from dea_engine.cli import build_parser
    from service.cli import add_service_commands
    from service.core.settings import Settings

    parser, commands = build_parser()
    add_service_commands(commands)
    parser.exit_on_error = False
    for sub in commands.choices.values():
        sub.exit_on_error = False
    problems = []
    services = compose["services"]
    for name, service in services.items():
        if name == "db":
            continue
        command = service["command"]
        try:
            if command[0] != "dea":
                raise argparse.ArgumentError(None, f"{command[0]} is not dea")
            parser.parse_args(command[1:])
        except (argparse.ArgumentError, SystemExit) as error:
            problems.append(f"{name}: {' '.join(command)} is not a dea command ({error})")
        problems += [
            f"{name}: {variable} is no setting (pydantic-settings would ignore it)"
            for variable in service.get("environment", {})
            if variable.startswith("DEA_") and variable[4:].lower() not in Settings.model_fields
        ]
    port = _instructions()["env"]["DEA_PORT"]
    published = [str(p).rsplit(":", 1)[-1] for p in services["api"].get("ports", [])]
    if published != [port]:
        problems.append(f"the API's published ports {published} do not reach the image's port {port}")
    if services["api"].get("depends_on", {}).get("db", {}).get("condition") != "service_healthy":
        problems.append("the API does not wait for a healthy database")
    urls = {s.get("environment", {}).get("DEA_DATABASE_URL") for n, s in services.items() if n != "db"}
    if len(urls) != 1:
        problems.append(f"the services name different databases: {sorted(map(str, urls))}")
    return problems


def test_compose_fits_the_image_and_the_cli():
    assert compose_problems(COMPOSE) == []


def test_the_compose_check_sees_a_wrong_edit():
    import copy

    wrong = copy.deepcopy(COMPOSE)
    wrong["services"]["worker"]["command"] = ["dea", "worker", "--concurency", "2"]
    wrong["services"]["api"]["environment"]["DEA_WORKER"] = "0"
    wrong["services"]["api"]["ports"] = ["8000:8080"]
    wrong["services"]["worker"]["environment"]["DEA_DATABASE_URL"] = "postgresql+psycopg://dea@db/other"
    found = " | ".join(compose_problems(wrong))
    for problem in ("worker: dea worker --concurency 2 is not a dea command", "DEA_WORKER is no setting",
                    "do not reach the image's port 8000", "different databases"):  # fmt: skip
        assert problem in found, found


@pytest.mark.soak  # 40 s: three workers draining on PostgreSQL; the file's relations are checked quickly above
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
