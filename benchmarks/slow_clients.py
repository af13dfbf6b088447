"""Issue 22's reproducers against a real `dea serve` (keyless on loopback, no workers):

* ``slow_readers``: a large succeeded job is stored, then ``readers`` connections ask
  for it (``/result`` gzip-encoded and decompressed, ``/result.frames``...) and never
  read. It prints the API process's RSS before, while they hang and after they close.
  On the old code 40 readers of a 52 MB result took the API from 365 to 1,381 MB.
* ``heavy_submissions``: ``count`` concurrent submissions that each mesh a 99,000-element
  cap, and ``/healthz``'s latency meanwhile (old: 6.7-8.9 s, every 202 after 8-10 s).
* ``admissions``: a thick layer's FE twin under DEA_MAX_FE_UNKNOWNS and the issue's
  20 x 20 layer study, at the door (old: both accepted, and failed after three attempts).
The fourth reproducer, a study resumed after its worker is killed, is
``tests/service/test_study_resume.py`` (it kills a real worker).

Usage: ``python benchmarks/slow_clients.py [--readers 40] [--megabytes 52] [--postgres URL]``
(SQLite in a temporary folder unless ``--postgres``). Prints medians and peaks in MB.
"""

from __future__ import annotations

import argparse
import concurrent.futures
import gzip
import json
import os
import socket
import statistics
import tempfile
import time
import uuid

import doc_writer
import httpx
from bench_service import process_rss_mb, start_serve
from sqlalchemy import create_engine
from sqlalchemy.orm import Session


def store_large_result(database_url: str, megabytes: float, client_id: str | None = None) -> str:
    """A succeeded job whose stored result is a gzip blob of about ``megabytes`` MB (random
    hex, which deflates to about half: the blob is what a reader is sent gzip-encoded);
    its id. The database must be migrated (the server has started)."""
    from service.core.models import Job

    hex_text = os.urandom(int(megabytes * 1024 * 1024)).hex()
    blob = gzip.compress(b'{"analysis": "rbsm", "padding": "' + hex_text.encode() + b'"}', 1)
    now = time.time()
    job_id = uuid.uuid4().hex
    job = Job(
        id=job_id,
        status="succeeded",
        analysis="rbsm",
        request_gz=gzip.compress(b"{}"),
        created_at=now,
        available_at=now,
        finished_at=now,
        attempts=1,
        max_attempts=3,
        progress_done=1,
        progress_total=1,
        result_gz=blob,
        client_id=client_id,
    )
    engine = create_engine(database_url)
    with Session(engine) as session, session.begin():
        session.add(job)
    engine.dispose()
    return job_id


def non_reader(port: int, path: str, source: str = "127.0.0.1", gzip_ok: bool = True, key: str | None = None):
    """A connection from ``source`` that asks for ``path`` and reads nothing (its receive
    buffer kept small, so that the server's side fills at once)."""
    sock = socket.socket()
    sock.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 4096)
    sock.bind((source, 0))
    sock.connect(("127.0.0.1", port))
    headers = f"GET {path} HTTP/1.1\r\nHost: x\r\n"
    if gzip_ok:
        headers += "Accept-Encoding: gzip\r\n"
    if key:
        headers += f"Authorization: Bearer {key}\r\n"
    sock.sendall((headers + "\r\n").encode())
    return sock


def status_of(sock: socket.socket, timeout: float = 10.0) -> int:
    """The HTTP status a connection's answer starts with (0 if none came)."""
    sock.settimeout(timeout)
    try:
        head = sock.recv(64)
    except (TimeoutError, ConnectionError):
        return 0
    return int(head.split()[1]) if head.startswith(b"HTTP/1.1 ") else 0


def closed_by_server(sock: socket.socket, timeout: float = 15.0) -> bool:
    """Whether the server closed this connection before its answer was all sent: read
    what is buffered until EOF or a reset (True), or until ``timeout`` passes (False)."""
    sock.settimeout(timeout)
    deadline = time.monotonic() + timeout
    try:
        while time.monotonic() < deadline:
            if not sock.recv(1 << 20):
                return True
    except ConnectionError:
        return True
    except TimeoutError:
        return False
    return False


def slow_readers(base: str, pid: int, job_id: str, readers: int, settle_seconds: float = 3.0) -> dict:
    """RSS of the API (MB) before, while ``readers`` non-readers of each kind hang, and after."""
    port = int(base.rsplit(":", 1)[1])
    httpx.get(f"{base}/v1/jobs/{job_id}", timeout=10).raise_for_status()
    before = process_rss_mb(pid)
    kinds = {"gzip": dict(gzip_ok=True), "identity": dict(gzip_ok=False)}
    report = {"before_mb": before}
    for name, options in kinds.items():
        socks = [non_reader(port, f"/v1/jobs/{job_id}/result", **options) for _ in range(readers)]
        time.sleep(settle_seconds)
        report[f"{name}_while_mb"] = process_rss_mb(pid)
        report[f"{name}_statuses"] = sorted({status_of(s) for s in socks})
        for s in socks:
            s.close()
        time.sleep(1.0)
        report[f"{name}_after_mb"] = process_rss_mb(pid)
    return report


def cap_body(element_area_mm2: float = 0.04, cases: int = 20) -> dict:
    """A 90° cap of radius 25 mm (a hemisphere, 3,927 mm²): 0.04 mm² elements make about 98,000."""
    return {
        "analysis": "hip_contact",
        "geometry": {"kind": "spherical_cap", "radius_mm": 25.0, "half_angle_deg": 90.0},
        "mesh": {"element_area_mm2": element_area_mm2},
        "loads": {"cases": [{"label": f"c{k}", "force_n": [k, 2000, 0]} for k in range(cases)]},
    }


def heavy_submissions(base: str, count: int = 8) -> dict:
    """``count`` concurrent heavy submissions; their statuses and seconds, and /healthz's
    latency (median and worst of those sampled while they run)."""
    body = cap_body()

    def submit() -> tuple[int, float]:
        started = time.monotonic()
        status = httpx.post(f"{base}/v1/jobs", json=body, timeout=120).status_code
        return status, time.monotonic() - started

    latencies = []
    with concurrent.futures.ThreadPoolExecutor(count) as pool:
        futures = [pool.submit(submit) for _ in range(count)]
        time.sleep(0.2)
        while not all(f.done() for f in futures):
            started = time.monotonic()
            httpx.get(f"{base}/healthz", timeout=60)
            latencies.append(time.monotonic() - started)
            time.sleep(0.1)
        results = [f.result() for f in futures]
    return {
        "statuses": sorted(status for status, _ in results),
        "submit_seconds_max": max(seconds for _, seconds in results),
        "healthz_median_s": statistics.median(latencies) if latencies else None,
        "healthz_max_s": max(latencies) if latencies else None,
    }


def thick_twin() -> dict:
    """The typical hip with a 12 mm layer cross-checked in 6 element layers: 338,715
    unknowns, under DEA_MAX_FE_UNKNOWNS (350,000), but about 4.8 GB by its fill (the
    issue's thick-layer twins failed with MemoryError after three attempts)."""
    from pathlib import Path

    request = json.loads((Path(__file__).resolve().parents[1] / "examples" / "typical_hip_radiograph.json").read_text())
    request["mesh"]["element_area_mm2"] = 4.0
    request["cartilage"]["thickness_mm"] = 12.0
    request["loads"]["frames"] = "peak"
    request["cross_check"] = {"method": "fe", "layers": 6}
    return request


def long_study() -> dict:
    """The issue's 2 KB study: the PAO plan on the layer over a 20 x 20 grid (about 15
    minutes an attempt against the 600 s limit, on the code before)."""
    from pathlib import Path

    study = json.loads((Path(__file__).resolve().parents[1] / "examples" / "pao_plan.json").read_text())
    study["base"]["cartilage"]["foundation"] = "layer"
    study["vary"] = [
        {"path": "geometry.correction.lateral_deg", "values": list(range(20))},
        {"path": "geometry.correction.anterior_deg", "values": list(range(20))},
    ]
    return study


def admissions(base: str) -> dict:
    """The door's answer to the thick twin and the long study: status, field, seconds."""
    report = {}
    for name, body in (("thick twin", thick_twin()), ("20 x 20 layer study", long_study())):
        started = time.monotonic()
        answer = httpx.post(f"{base}/v1/jobs", json=body, timeout=60)
        errors = answer.json().get("errors") or [{}]
        report[name] = (answer.status_code, errors[0].get("field"), round(time.monotonic() - started, 2))
    return report


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--readers", type=int, default=40)
    parser.add_argument("--megabytes", type=float, default=52.0, help="size of the stored (gzip) result")
    parser.add_argument("--postgres", help="a PostgreSQL URL instead of a temporary SQLite file")
    parser.add_argument("--write-docs", action="store_true", help=doc_writer.HELP)
    args = parser.parse_args()
    doc_writer.record(args.write_docs, __file__)
    with tempfile.TemporaryDirectory() as folder:
        url = args.postgres or f"sqlite:///{folder}/slow.sqlite3"
        server, base = start_serve(url, folder, workers=0, max_downloads_per_address=str(2 * args.readers))
        try:
            job_id = store_large_result(url, args.megabytes)
            report = slow_readers(base, server.pid, job_id, args.readers)
            print(f"{args.readers} non-readers of a {args.megabytes:g} MB result ({url.split(':')[0]}):")
            for name, value in report.items():
                print(f"  {name:22s} {value}")
            heavy = heavy_submissions(base)
            print("8 concurrent submissions of a 99,000-element cap:")
            for name, value in heavy.items():
                print(f"  {name:22s} {value}")
            print("admission (status, field, seconds):")
            for name, value in admissions(base).items():
                print(f"  {name:22s} {value}")
            print(f"API peak RSS (VmHWM) {process_rss_mb(server.pid, 'VmHWM'):.0f} MB")
        finally:
            server.terminate()
            server.wait(30)


if __name__ == "__main__":
    doc_writer.run(main)
