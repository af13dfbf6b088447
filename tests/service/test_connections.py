"""Slow and abundant clients against a real `dea serve` (issue 9, finding 7). Old: 3,000
connections trickling headers stayed open for ever; 20,400 half-open connections used up
the file descriptors, `/healthz` timed out, and asyncio logged a traceback for every
refused accept (160 MB in 35 s). Each test below fails there."""

import resource
import socket
import sys
import time
from pathlib import Path

import httpx
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "benchmarks"))


from tests.service.live import LiveServer


def _closed(sock: socket.socket) -> bool:
    """Whether the server has closed this connection (reads EOF or a reset)."""
    sock.setblocking(False)
    try:
        return sock.recv(1) == b""
    except BlockingIOError:
        return False
    except ConnectionError:
        return True


def _trickling(port: int, count: int) -> list[socket.socket]:
    sockets = []
    for _ in range(count):
        sock = socket.create_connection(("127.0.0.1", port))
        sock.sendall(b"GET /healthz HTTP/1.1\r\nHost: x\r\n")  # and never the blank line
        sockets.append(sock)
    return sockets


def test_header_deadline_body_deadline_and_connection_cap(tmp_path):
    server = LiveServer.start(
        tmp_path,
        f"sqlite:///{tmp_path / 'c.sqlite3'}",
        workers=0,
        auth_mode="keyless",
        header_timeout_seconds=1.5,
        body_timeout_seconds=1.5,
        max_connections=30,
    )
    base, port = server.base, server.port
    try:
        slow = _trickling(port, 20)
        time.sleep(0.3)
        assert not any(_closed(s) for s in slow)  # within their deadline: open
        assert httpx.get(f"{base}/healthz", timeout=5).status_code == 200
        time.sleep(2.0)
        assert all(_closed(s) for s in slow), "connections trickling headers outlived the header deadline"
        # Past the cap, a connection is closed as soon as it is accepted.
        held = _trickling(port, 40)
        time.sleep(0.5)
        assert sum(_closed(s) for s in held) >= 10
        time.sleep(2.0)  # the header deadline frees the rest
        assert httpx.get(f"{base}/healthz", timeout=5).status_code == 200
        # A body that does not come in: 408, within the body deadline.
        with socket.create_connection(("127.0.0.1", port)) as sock:
            sock.sendall(
                b"POST /v1/jobs HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\n"
                b'Content-Length: 1000\r\n\r\n{"analysis"'
            )
            sock.settimeout(10)
            started = time.monotonic()
            answer = sock.recv(4096)
            assert answer.startswith(b"HTTP/1.1 408"), answer[:200]
            assert time.monotonic() - started < 5
        for s in slow + held:
            s.close()
    finally:
        server.stop()


@pytest.mark.soak  # 18 s of a server at its file-descriptor limit
def test_running_out_of_file_descriptors_is_logged_once_per_interval(tmp_path):
    def few_descriptors():
        resource.setrlimit(resource.RLIMIT_NOFILE, (128, 128))

    server = LiveServer.start(
        tmp_path,
        f"sqlite:///{tmp_path / 'f.sqlite3'}",
        workers=0,
        auth_mode="keyless",
        header_timeout_seconds=60,
        preexec_fn=few_descriptors,
    )
    port, log = server.port, server.log_path
    sockets: list[socket.socket] = []
    try:
        for _ in range(400):  # more than the server's 128 descriptors
            try:
                sockets.append(socket.create_connection(("127.0.0.1", port), timeout=1))
            except OSError:
                break
        time.sleep(4.0)  # asyncio retries the accept every second
        lines = [line for line in log.read_text().splitlines() if "out of system resource" in line]
        assert 1 <= len(lines) <= 2, lines
        assert "Traceback" not in log.read_text()
        for s in sockets:
            s.close()
        sockets = []
        time.sleep(1.5)
        assert httpx.get(f"http://127.0.0.1:{port}/healthz", timeout=5).status_code == 200
    finally:
        for s in sockets:
            s.close()
        server.stop()
