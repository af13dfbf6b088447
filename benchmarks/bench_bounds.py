"""What one request can cost: the attacks of the security review against a real `dea serve`
(keyless on loopback, SQLite, 1 worker, default limits), and the largest jobs the default
limits admit.

It prints, for each attack, the status and the seconds to the answer (median of
``--repeat``), then the API process's peak RSS (VmHWM) over the whole run; and for the
largest admitted jobs, the compute process's peak RSS and time. The suite runs
``attack`` once (tests/service/test_bounds.py) and checks the statuses and the budget.

Usage: ``python benchmarks/bench_bounds.py [--repeat 3]``
"""

from __future__ import annotations

import argparse
import concurrent.futures
import json
import statistics
import subprocess
import sys
import tempfile
import time

import doc_writer
import httpx
from bench_service import process_rss_mb, start_serve

#: The API process must stay under this (issue 9: "say 600 MB").
API_BUDGET_MB = 600.0


def cap(element_area_mm2: float, cases: int = 1, half_angle_deg: float = 90.0) -> dict:
    return {
        "analysis": "hip_contact",
        "geometry": {"kind": "spherical_cap", "radius_mm": 25.0, "half_angle_deg": half_angle_deg},
        "mesh": {"element_area_mm2": element_area_mm2},
        "loads": {"cases": [{"label": f"c{k}", "force_n": [k, 2000, 0]} for k in range(cases)]},
    }


def faces_body(faces: int) -> bytes:
    """A mesh request of about ``faces`` faces (a strip), as JSON bytes, built without numpy."""
    vertices = [[float(k), float(k % 2), 0.0] for k in range(faces + 2)]
    request = {
        "analysis": "hip_contact",
        "geometry": {
            "kind": "mesh",
            "vertices_mm": vertices,
            "faces": [[k, k + 1, k + 2] for k in range(faces)],
            "head_center_mm": [0, 0, 0],
            "head_radius_mm": 25.0,
        },
        "loads": {"cases": [{"label": "a", "force_n": [0, 2000, 0]}]},
    }
    return json.dumps(request).encode()


#: How many times a request told "busy" (503, Retry-After) comes back, as a client should.
BUSY_RETRIES = 10


def _timed(call) -> tuple[int, float, httpx.Response, int]:
    """(status, seconds to the final answer, response, how many 503s came before it). A
    heavy request that waits past its turn is told to come back (503 with Retry-After:
    ``HEAVY_WAIT_SECONDS``, reached by 8 large PNGs at once on a machine at half speed);
    the client does, after the time it is told."""
    start, busy = time.perf_counter(), 0
    response = call()
    while response.status_code == 503 and "retry-after" in response.headers and busy < BUSY_RETRIES:
        busy += 1
        time.sleep(float(response.headers["retry-after"]))
        response = call()
    return response.status_code, time.perf_counter() - start, response, busy


def attack(base: str, repeat: int = 1) -> dict[str, dict]:
    """Each attack's statuses and answer times (s), by name: the refusals, the largest
    admitted requests one at a time (the time one holds the API) and 8 at once (what
    ``HeavyWork`` serialises). Returns {name: {"statuses", "seconds", "field", "busy"}}:
    the final statuses, and how many 503s (busy, come back) came before them."""
    report: dict[str, dict] = {}
    with httpx.Client(base_url=base, timeout=120) as client:

        def record(name: str, call, count: int = 1) -> None:
            with concurrent.futures.ThreadPoolExecutor(count) as pool:
                runs = list(pool.map(lambda _: _timed(call), range(count * repeat)))
            first = runs[0][2]
            errors = first.json().get("errors") if first.status_code >= 400 else None
            report[name] = {
                "statuses": [s for s, _, _, _ in runs],
                "seconds": [t for _, t, _, _ in runs],
                "field": errors[0]["field"] if errors else None,
                "busy": sum(b for _, _, _, b in runs),
            }

        huge = cap(0.003927, cases=1000, half_angle_deg=179)  # 48 KB: 2M elements x 1,000 cases
        record("huge job", lambda: client.post("/v1/jobs", json=huge))
        many = cap(1.0, cases=1000)  # 3,927 elements x 1,000 cases: over the result limit
        record("many frames", lambda: client.post("/v1/jobs", json=many))
        preview_huge = {"geometry": huge["geometry"], "mesh": huge["mesh"]}
        record("huge preview", lambda: client.post("/v1/geometry/preview", json=preview_huge))
        body = faces_body(700_000)  # the review's body was 30.5 MiB
        json_headers = {"content-type": "application/json"}
        record("huge body", lambda: client.post("/v1/jobs", content=body, headers=json_headers))
        largest = cap(2 * 3.14159265 * 625 / 99_000)  # just under DEA_MAX_ELEMENTS (100,000)
        preview_largest = {"geometry": largest["geometry"], "mesh": largest["mesh"]}
        body = faces_body(68_000)  # just under DEA_MAX_BODY_BYTES (3 MiB)
        for count, suffix in ((1, ""), (8, " x8")):
            record("largest preview" + suffix, lambda: client.post("/v1/geometry/preview", json=preview_largest), count)
            record("largest mesh" + suffix, lambda: client.post("/v1/jobs", content=body, headers=json_headers), count)
        drawable = client.post("/v1/jobs", json=cap(2 * 3.14159265 * 625 / 49_000)).json()["id"]
        too_big = client.post("/v1/jobs", json=cap(2 * 3.14159265 * 625 / 90_000)).json()["id"]
        for job in (drawable, too_big):
            while client.get(f"/v1/jobs/{job}").json()["status"] in ("queued", "running"):
                time.sleep(0.1)
        for count, suffix in ((1, ""), (8, " x8")):
            record("largest PNG" + suffix, lambda: client.get(f"/v1/jobs/{drawable}/result.png"), count)
            record("largest GLB" + suffix, lambda: client.get(f"/v1/jobs/{drawable}/result.glb"), count)
        record("PNG too large", lambda: client.get(f"/v1/jobs/{too_big}/result.png"))
        identity = {"accept-encoding": "identity"}
        record("large result, not gzip", lambda: client.get(f"/v1/jobs/{too_big}/result", headers=identity))
    return report


#: What each attack is, for the printed table.
DESCRIPTIONS = {
    "huge job": "cap of 2M elements x 1,000 cases (48 KB body)",
    "many frames": "3,927 elements x 1,000 cases",
    "huge preview": "preview of a 2M-element cap",
    "huge body": "a mesh of 700,000 faces (34 MiB body)",
    "largest preview": "preview of 99,000 elements",
    "largest mesh": "a mesh job of 68,000 faces (2.8 MiB body)",
    "largest PNG": "PNG of a 49,000-element result",
    "largest GLB": "GLB of a 49,000-element result",
    "PNG too large": "PNG of a 90,000-element result",
    "large result, not gzip": "result of 90,000 elements, unzipped as sent",
}


_LARGEST = """
import sys, time
import dea_engine
from service.core.store import pack
elements, cases, foundation = int(sys.argv[1]), int(sys.argv[2]), sys.argv[3]
request = {"analysis": "hip_contact", "geometry": {"kind": "spherical_cap", "radius_mm": 25.0},
           "mesh": {"element_area_mm2": 2 * 3.14159265 * 625 / elements},
           "cartilage": {"model": "linear", "foundation": foundation},
           "loads": {"cases": [{"label": f"c{k}", "force_n": [10 * k, 2000, 0]} for k in range(cases)]}}
start = time.perf_counter()
blob = pack(dea_engine.run(request))
# VmHWM, not ru_maxrss: the latter keeps the parent's peak across fork and exec.
peak = next(int(l.split()[1]) for l in open("/proc/self/status") if l.startswith("VmHWM:")) / 1024
print(time.perf_counter() - start, peak, len(blob) / 1e6)
"""


def largest_jobs() -> list[str]:
    """The compute cost of the largest jobs the default limits admit, on either
    foundation, each in a fresh process with one BLAS thread, as a worker's compute
    process runs it."""
    lines = []
    sizes = ((99_000, 20), (19_800, 101))
    for foundation, (elements, cases) in [(f, size) for f in ("winkler", "layer") for size in sizes]:
        out = subprocess.run(
            [sys.executable, "-c", _LARGEST, str(elements), str(cases), foundation],
            capture_output=True,
            text=True,
            check=True,
            env={"OPENBLAS_NUM_THREADS": "1", "PATH": "/usr/bin:/bin"},
        ).stdout.split()
        seconds, peak, blob = (float(v) for v in out)
        lines.append(
            f"  {foundation:<7} {elements:>6} elements x {cases:>3} frames: {seconds:6.2f} s, peak RSS {peak:4.0f} MB, "
            f"stored {blob:.1f} MB"
        )
    return lines


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--write-docs", action="store_true", help=doc_writer.HELP)
    args = parser.parse_args()
    doc_writer.record(args.write_docs, __file__)
    with tempfile.TemporaryDirectory() as folder:
        server, base = start_serve(f"sqlite:///{folder}/bounds.sqlite3", folder, workers=1)
        try:
            report = attack(base, args.repeat)
            peak = process_rss_mb(server.pid, "VmHWM")
        finally:
            server.terminate()
            server.wait(30)
    print("attack: statuses (field), median seconds to the answer")
    for name, row in report.items():
        statuses = ",".join(str(s) for s in sorted(set(row["statuses"])))
        field = f" ({row['field']})" if row["field"] else ""
        what = DESCRIPTIONS[name.removesuffix(" x8")] + (", 8 at once" if name.endswith(" x8") else "")
        busy = f" ({row['busy']} busy, came back)" if row["busy"] else ""
        print(f"  {what:<58} {statuses}{field:<28} {statistics.median(row['seconds']):6.2f} s{busy}")
    print(f"API process peak RSS (VmHWM): {peak:.0f} MB (budget {API_BUDGET_MB:.0f} MB)")
    print("largest admitted jobs (compute process):")
    print("\n".join(largest_jobs()))


if __name__ == "__main__":
    doc_writer.run(main)
