"""The one way the tests start the service's real processes: ``LiveServer.start`` runs
``python -m service.cli serve`` (or ``worker``, ``keys``...) with the given ``DEA_``
settings on a free loopback port, its output in a log file, and waits until it is
ready: every worker's heartbeat in ``/readyz`` (or, with no workers, ``/healthz``).
``stop`` ends it (SIGTERM to its process group, SIGKILL after a timeout) and leaves no
process behind. The ``live_server`` fixture (``conftest.py``) stops what it started."""

from __future__ import annotations

import ctypes
import os
import signal
import socket
import subprocess
import sys
import time
from dataclasses import dataclass
from pathlib import Path

import httpx
import pytest

#: prctl(2)'s option that signals a child when the process that started it dies.
PR_SET_PDEATHSIG = 1


def _dies_with_this_process(then=None):
    """A ``preexec_fn``: the server gets SIGTERM (and stops its workers) when the test
    process that started it dies, so a killed test run leaves no server behind to claim
    the next run's jobs from the same database (seen on 2026-12-21: two orphaned
    servers took jobs from a later run's ``test_gw`` databases); then ``then()``."""
    libc = ctypes.CDLL(None, use_errno=True)

    def preexec() -> None:
        libc.prctl(PR_SET_PDEATHSIG, signal.SIGTERM)
        if then is not None:
            then()

    return preexec


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@dataclass
class LiveServer:
    """A running ``dea`` process: its ``base`` URL, ``process`` (leader of its own
    process group), ``log_path`` and ``database_url``."""

    base: str
    port: int
    process: subprocess.Popen
    log_path: Path
    database_url: str

    @classmethod
    def start(
        cls,
        folder: Path,
        database_url: str,
        *,
        command: tuple[str, ...] = ("serve",),
        workers: int = 2,
        wait: bool = True,
        timeout: float = 60.0,
        preexec_fn=None,
        port: int | None = None,
        **settings: object,
    ) -> LiveServer:
        """Start ``dea COMMAND`` in ``folder``; ``settings`` become ``DEA_NAME=value``
        (``lease_seconds=2`` is ``DEA_LEASE_SECONDS=2``). Waits for ``workers`` live
        workers unless ``wait`` is False; fails the test, with the log, if it exits or
        is not ready within ``timeout`` seconds. ``port``: a free one unless given (a
        restart on the same address)."""
        port = port or free_port()
        env = {
            "DEA_DATABASE_URL": database_url,
            "DEA_PORT": str(port),
            "DEA_WORKERS": str(workers),
            **{f"DEA_{name.upper()}": str(value) for name, value in settings.items()},
        }
        log_path = Path(folder) / "serve.log"
        with open(log_path, "ab") as log:
            process = subprocess.Popen(
                [sys.executable, "-m", "service.cli", *command],
                env=os.environ | env,
                cwd=folder,
                stdout=log,
                stderr=subprocess.STDOUT,
                start_new_session=True,
                preexec_fn=_dies_with_this_process(preexec_fn),
            )
        server = cls(f"http://127.0.0.1:{port}", port, process, log_path, database_url)
        if wait:
            server.wait_ready(workers, timeout)
        return server

    def wait_ready(self, workers: int, timeout: float = 60.0) -> None:
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            try:
                if workers == 0:
                    if httpx.get(f"{self.base}/healthz", timeout=1).status_code == 200:
                        return
                elif httpx.get(f"{self.base}/readyz", timeout=1).json().get("live_workers", 0) >= workers:
                    return
            except (httpx.TransportError, ValueError):
                pass
            if self.process.poll() is not None:
                break
            time.sleep(0.1)
        self.stop()
        pytest.fail(f"dea at {self.base} did not become ready with {workers} workers: {self.log()[-3000:]}")

    def log(self) -> str:
        return self.log_path.read_text(errors="replace") if self.log_path.exists() else ""

    def stop(self, timeout: float = 30.0) -> None:
        """SIGTERM to the whole process group (the server, its workers and their compute
        processes), then SIGKILL to whatever is left after ``timeout`` seconds."""
        if self.process.poll() is None:
            try:
                os.killpg(self.process.pid, signal.SIGTERM)
            except ProcessLookupError:
                pass
            try:
                self.process.wait(timeout)
            except subprocess.TimeoutExpired:
                pass
        try:
            os.killpg(self.process.pid, signal.SIGKILL)  # stragglers of the group, if any
        except ProcessLookupError:
            pass
        self.process.wait(5)

    def kill(self) -> None:
        """SIGKILL to the whole group: no chance to clean up."""
        try:
            os.killpg(self.process.pid, signal.SIGKILL)
        except ProcessLookupError:
            pass
        self.process.wait(30)
