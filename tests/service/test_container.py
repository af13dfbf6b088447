"""The Dockerfile: hadolint-clean, and its command works from a fresh virtual environment.

The image itself is built and run in ``test_image.py`` (a soak test: it takes minutes).
Here, in seconds, the image's recipe is replayed: the project is built as a wheel and
installed into a new venv, as the build stage does. The Dockerfile's
own ENV, CMD and HEALTHCHECK, parsed from it, are run on loopback from an empty folder
outside the repository: the wheel is the whole product (issue 10: its migrations ship
inside it, as ``service.migrations``; the image used to copy them beside it and point
``DEA_MIGRATIONS_DIR`` at them).
"""

import json
import os
import re
import shutil
import socket
import subprocess
import sys
import time
from pathlib import Path

import httpx
import pytest

ROOT = Path(__file__).resolve().parents[2]
DOCKERFILE = ROOT / "Dockerfile"


def test_hadolint_passes():
    hadolint = shutil.which("hadolint") or str(Path(sys.executable).with_name("hadolint"))
    done = subprocess.run([hadolint, str(DOCKERFILE)], capture_output=True, text=True, timeout=60)
    assert done.returncode == 0, done.stdout + done.stderr


def _instructions() -> dict:
    text = DOCKERFILE.read_text().replace("\\\n", " ")
    final = text.split("\nFROM ")[-1]  # the runtime stage
    env = dict(re.findall(r'(\w+)=("[^"]*"|\S+)', re.search(r"^ENV (.+)$", final, re.M).group(1)))
    env = {k: v.strip('"') for k, v in env.items()}
    cmd = json.loads(re.search(r"^CMD (\[.+\])$", final, re.M).group(1))
    health = json.loads(re.search(r"HEALTHCHECK .*?CMD (\[.+\])$", final, re.M).group(1))
    return {"env": env, "cmd": cmd, "health": health, "user": re.search(r"^USER (\S+)$", final, re.M).group(1)}


def test_dockerfile_is_what_the_issue_asks():
    text = DOCKERFILE.read_text()
    parts = _instructions()
    assert "\nARG BASE=python:3.11-slim\n" in text  # the default base; debootstrap's where Docker Hub is away
    assert text.count("\nFROM ${BASE}") == 2 and "AS build" in text  # multi-stage
    assert "ARG WHEELHOUSE=" in text and "--no-index" in text  # builds offline from a wheelhouse
    assert parts["user"] != "0" and not parts["user"].startswith("root")
    assert 'VOLUME ["/data"]' in text and parts["cmd"] == ["dea", "serve"]
    assert parts["env"]["DEA_HOST"] == "0.0.0.0" and parts["env"]["DEA_DATABASE_URL"].startswith("sqlite:////data/")


@pytest.mark.soak  # 30 s: a wheel built and installed whole; test_image.py does it again inside the image
def test_the_images_command_runs_from_a_fresh_virtualenv(tmp_path):
    venv = tmp_path / "venv"
    subprocess.run([sys.executable, "-m", "venv", str(venv)], check=True, timeout=120)
    build = tmp_path / "src"
    shutil.copytree(
        ROOT,
        build,
        ignore=shutil.ignore_patterns(
            ".venv", ".git", "var", "out", "__pycache__", ".pytest_cache", ".hypothesis", ".ruff_cache"
        ),
    )
    pip = str(venv / "bin" / "pip")
    wheel = subprocess.run(
        [pip, "wheel", "-q", "--no-deps", "-w", str(tmp_path / "dist"), str(build)],
        capture_output=True,
        text=True,
        timeout=900,
    )
    assert wheel.returncode == 0, wheel.stdout + wheel.stderr
    (built,) = (tmp_path / "dist").glob("dea_engine-*.whl")
    shutil.rmtree(build)  # no repository beside the installed wheel
    install = subprocess.run([pip, "install", "-q", f"{built}[service]"], capture_output=True, text=True, timeout=900)
    assert install.returncode == 0, install.stdout + install.stderr
    app_dir = tmp_path / "app"
    app_dir.mkdir()
    parts = _instructions()
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    image_env = {k: v for k, v in parts["env"].items() if k != "PATH"}
    assert parts["env"]["PATH"].startswith("/opt/dea/bin")  # the image's venv, which ours stands in for
    env = (
        {"PATH": f"{venv / 'bin'}{os.pathsep}{os.environ['PATH']}", "HOME": str(tmp_path)}
        | image_env
        | {
            "DEA_HOST": "127.0.0.1",  # loopback only on this machine
            "DEA_PORT": str(port),
            "DEA_DATABASE_URL": f"sqlite:///{tmp_path / 'data' / 'dea.sqlite3'}",
        }
    )
    # The image's default is keys mode: the deployment's first step is a key.
    created = subprocess.run(
        [str(venv / "bin" / "dea"), "keys", "create", "planner"], env=env, cwd=app_dir, capture_output=True, text=True
    )
    assert created.returncode == 0, created.stderr
    auth = {"Authorization": f"Bearer {created.stdout.strip()}"}
    server = subprocess.Popen(parts["cmd"], env=env, cwd=app_dir, stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
    try:
        base = f"http://127.0.0.1:{port}"
        for _ in range(300):
            try:
                if httpx.get(f"{base}/readyz", timeout=1).status_code == 200:
                    break
            except httpx.TransportError:
                pass
            assert server.poll() is None, server.stdout.read().decode()
            time.sleep(0.2)
        probe = [str(venv / "bin" / "python"), *parts["health"][1:]]
        probe[-1] = probe[-1].replace("8000", str(port))
        assert subprocess.run(probe, timeout=30).returncode == 0  # the HEALTHCHECK's own command
        job = httpx.post(
            f"{base}/v1/jobs",
            json={
                "analysis": "hip_contact",
                "geometry": {"kind": "spherical_cap", "radius_mm": 25.0},
                "mesh": {"element_area_mm2": 4.0},
                "loads": {"cases": [{"label": "a", "force_n": [0, 1000, 0]}]},
            },
            headers=auth,
        ).json()
        for _ in range(500):
            if httpx.get(f"{base}/v1/jobs/{job['id']}", headers=auth).json()["status"] == "succeeded":
                break
            time.sleep(0.02)
        result = httpx.get(f"{base}/v1/jobs/{job['id']}/result", headers=auth).json()
        assert result["cases"][0]["status"] == "converged"
        assert httpx.get(f"{base}/v1/jobs").status_code == 401  # the image's default mode: keys
        assert (tmp_path / "data" / "dea.sqlite3").exists()  # the volume's database
    finally:
        server.terminate()
        server.wait(30)
