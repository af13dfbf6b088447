"""Build the service's container image here and run it, with no network in the build:
a Debian bookworm base made by debootstrap (Docker Hub cannot be reached from here) and
imported into Docker, a wheelhouse built on the host (`pip wheel '.[service,fe]'`), then
`docker build --network none`. Prints each step's seconds and the image's size.

Needs a Docker daemon (``DOCKER_HOST``; `.ci/run` starts one with the vfs driver and no
bridge: containers run with ``--network host`` on a loopback port) and, for the base,
root and debootstrap. tests/service/test_image.py uses these functions.

Usage: ``python benchmarks/image_build.py [--keep]``
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time
import uuid
from pathlib import Path

import doc_writer

ROOT = Path(__file__).resolve().parents[1]
BASE_IMAGE = "dea-base:bookworm"
#: What the build context leaves out (as .dockerignore, and more: nothing of this
#: machine's state goes into the image).
IGNORED = (
    ".git",
    ".venv",
    "var",
    "out",
    "build",
    "dist",
    "*.egg-info",
    "__pycache__",
    ".pytest_cache",
    ".ruff_cache",
    ".hypothesis",
    "*.sqlite3",
    "node_modules",
)


def docker(*args: str, timeout: float = 600, check: bool = True, input_: str | None = None) -> str:
    # The classic builder: BuildKit would fetch its frontend from Docker Hub.
    env = os.environ | {"DOCKER_BUILDKIT": "0"}
    done = subprocess.run(["docker", *args], capture_output=True, text=True, timeout=timeout, input=input_, env=env)
    if check and done.returncode != 0:
        raise RuntimeError(
            f"docker {' '.join(args)} failed ({done.returncode}): {done.stdout[-2000:]}{done.stderr[-3000:]}"
        )
    return done.stdout.strip()


def logs(container: str) -> str:
    """A container's output, both streams (the service logs to stderr)."""
    done = subprocess.run(["docker", "logs", container], capture_output=True, text=True, timeout=60)
    return done.stdout + done.stderr


def daemon_problem() -> str | None:
    """None when a Docker daemon answers; else why not, and how to start one."""
    if shutil.which("docker") is None:
        return "no docker client: apt-get install docker.io"
    done = subprocess.run(["docker", "version", "--format", "{{.Server.Version}}"], capture_output=True, text=True)
    if done.returncode != 0:
        return (
            "no Docker daemon answers (DOCKER_HOST): start one as .ci/run does, "
            "dockerd --storage-driver vfs --bridge=none --iptables=false"
        )
    return None


def ensure_base(timings: dict) -> str:
    """The bookworm base image (python3, python3-venv), made once by debootstrap."""
    if docker("images", "-q", BASE_IMAGE):
        return BASE_IMAGE
    started = time.monotonic()
    with tempfile.TemporaryDirectory(prefix="dea-base-") as folder:
        root = Path(folder) / "root"
        subprocess.run(
            [
                "debootstrap",
                "--variant=minbase",
                "--include=python3,python3-venv",
                "bookworm",
                str(root),
                "http://deb.debian.org/debian",
            ],
            check=True,
            capture_output=True,
            timeout=900,
        )
        tar = subprocess.Popen(["tar", "-C", str(root), "-c", "."], stdout=subprocess.PIPE)
        subprocess.run(
            ["docker", "import", "-", BASE_IMAGE], stdin=tar.stdout, check=True, capture_output=True, timeout=600
        )
        tar.wait(60)
    timings["base (debootstrap + import)"] = time.monotonic() - started
    return BASE_IMAGE


def build(tag: str, timings: dict) -> dict:
    """Build ``tag`` from a copy of the project with a wheelhouse, ``--network none``."""
    base = ensure_base(timings)
    with tempfile.TemporaryDirectory(prefix="dea-context-") as folder:
        context = Path(folder) / "context"
        shutil.copytree(ROOT, context, ignore=shutil.ignore_patterns(*IGNORED))
        started = time.monotonic()
        subprocess.run(
            [sys.executable, "-m", "pip", "wheel", "-q", ".[service,fe]", "-w", "wheelhouse"],
            cwd=context,
            check=True,
            capture_output=True,
            timeout=900,
        )
        shutil.rmtree(context / "build", ignore_errors=True)
        timings["wheelhouse (pip wheel)"] = time.monotonic() - started
        started = time.monotonic()
        docker(
            "build",
            "--network",
            "none",
            "--build-arg",
            f"BASE={base}",
            "--build-arg",
            "WHEELHOUSE=wheelhouse",
            "-t",
            tag,
            str(context),
            timeout=1800,
        )
        timings["docker build --network none"] = time.monotonic() - started
    size = int(docker("image", "inspect", "--format", "{{.Size}}", tag))
    return {"tag": tag, "base": base, "size_mb": size / 1e6, "timings_s": timings}


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--keep", action="store_true", help="keep the image (tagged dea:bench)")
    parser.add_argument("--write-docs", action="store_true", help=doc_writer.HELP)
    args = parser.parse_args()
    doc_writer.record(args.write_docs, __file__)
    problem = daemon_problem()
    if problem:
        print(problem, file=sys.stderr)
        return 1
    tag = "dea:bench" if args.keep else f"dea:bench-{uuid.uuid4().hex[:8]}"
    report = build(tag, {})
    if not args.keep:
        docker("rmi", "-f", tag, check=False)
    for step, seconds in report["timings_s"].items():
        print(f"{step:32s} {seconds:7.1f} s")
    print(f"image {report['tag']} on {report['base']}: {report['size_mb']:.0f} MB")
    print(json.dumps(report))
    return 0


if __name__ == "__main__":
    sys.exit(doc_writer.run(main))
