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
    return _instructions_of(DOCKERFILE.read_text())


def _instructions_of(text: str) -> dict:
    text = text.replace("\\\n", " ")
    final = text.split("\nFROM ")[-1]  # the runtime stage
    env = dict(re.findall(r'(\w+)=("[^"]*"|\S+)', re.search(r"^ENV (.+)$", final, re.M).group(1)))
    env = {k: v.strip('"') for k, v in env.items()}
    cmd = json.loads(re.search(r"^CMD (\[.+\])$", final, re.M).group(1))
    health = json.loads(re.search(r"HEALTHCHECK .*?CMD (\[.+\])$", final, re.M).group(1))
    return {"env": env, "cmd": cmd, "health": health, "user": re.search(r"^USER (\S+)$", final, re.M).group(1)}


def _volumes(text: str) -> list[str]:
    return json.loads(re.search(r"^VOLUME (\[.+\])$", text, re.M).group(1))


def dockerfile_problems(text: str) -> list[str]:
    """What in the runtime stage does not fit together (issue 23: the old test restated
    the file's values; these are relations that a wrong edit breaks): every DEA_ name
    a setting, the SQLite file inside a volume the image's user owns, the port the
    service listens on exposed and health-checked, the command a console script of the
    package, the user not root, and the image built offline in two stages."""
    from service.core.settings import Settings

    parts = _instructions_of(text)
    final = text.replace("\\\n", " ").split("\nFROM ")[-1]
    problems = [
        f"ENV {name} is no setting (pydantic-settings would ignore it)"
        for name in parts["env"]
        if name.startswith("DEA_") and name[4:].lower() not in Settings.model_fields
    ]
    database = parts["env"].get("DEA_DATABASE_URL", "")
    volumes = _volumes(final)
    if not any(database.startswith(f"sqlite:///{v.rstrip('/')}/") for v in volumes):
        problems.append(f"the database {database} is not inside a volume {volumes}")
    user = parts["user"].split(":")[0]
    if user in ("0", "root"):
        problems.append("the service runs as root")
    if not any(re.search(rf"chown [^\n]*{re.escape(user)}[^\n]* {re.escape(v)}\b", final) for v in volumes):
        problems.append(f"user {user} does not own the volume {volumes}")
    port = parts["env"].get("DEA_PORT")
    if f"\nEXPOSE {port}\n" not in final + "\n":
        problems.append(f"DEA_PORT {port} is not exposed")
    if f"127.0.0.1:{port}/healthz" not in " ".join(parts["health"]):
        problems.append(f"the health check does not ask port {port}")
    import tomllib

    scripts = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]["scripts"]
    if parts["cmd"][0] not in scripts:
        problems.append(f"CMD {parts['cmd'][0]} is not a console script of the package")
    if text.count("\nFROM ${BASE}") != 2 or "--no-index" not in text:
        problems.append("not two stages built offline from a wheelhouse")
    return problems


def test_the_dockerfile_fits_together():
    assert dockerfile_problems(DOCKERFILE.read_text()) == []


@pytest.mark.parametrize(
    "edit, problem",
    [
        (("DEA_DATABASE_URL=", "DEA_DATABSE_URL="), "ENV DEA_DATABSE_URL is no setting"),
        (("sqlite:////data/", "sqlite:////tmp/"), "is not inside a volume"),
        (("EXPOSE 8000", "EXPOSE 8080"), "DEA_PORT 8000 is not exposed"),
        (("USER 10001:10001", "USER root"), "runs as root"),
        (('CMD ["dea", "serve"]', 'CMD ["dea-serve"]'), "not a console script"),
    ],
)
def test_the_dockerfile_check_sees_a_wrong_edit(edit, problem):
    text = DOCKERFILE.read_text()
    assert edit[0] in text
    found = dockerfile_problems(text.replace(edit[0], edit[1]))
    assert any(problem in p for p in found), found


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
