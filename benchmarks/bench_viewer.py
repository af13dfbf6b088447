"""Viewer benchmark, in headless Chromium (Debian's, through Playwright; software WebGL)
against a live ``dea serve`` (SQLite, 2 workers) holding the typical hip's 101-frame
cycle and the PAO plan:

* first paint: from navigation to the drawn job (the page, the bundle, the job, the
  frames payload, the surface built and drawn), median of ``--repeat`` loads;
* frame stepping: all 101 frames recoloured and drawn in a loop in the page, frames a second;
* the frames payload's size and fetch time.

It also writes the README's and docs' screenshots: ``docs/img/viewer_job.png`` and
``docs/img/viewer_study.png``.

Usage: ``python benchmarks/bench_viewer.py [--repeat 5]``
"""

from __future__ import annotations

import argparse
import copy
import json
import shutil
import statistics
import sys
import tempfile
import time
from pathlib import Path

import doc_writer
import httpx

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
ARGS = ["--no-sandbox", "--use-gl=angle", "--use-angle=swiftshader", "--enable-unsafe-swiftshader"]


def _wait(base: str, job_id: str) -> None:
    while httpx.get(f"{base}/v1/jobs/{job_id}").json()["status"] in ("queued", "running"):
        time.sleep(0.05)


def main() -> None:
    from bench_service import start_serve
    from playwright.sync_api import sync_playwright

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=5)
    parser.add_argument("--write-docs", action="store_true", help=doc_writer.HELP)
    args = parser.parse_args()
    doc_writer.record(args.write_docs, __file__)
    hip = json.loads((ROOT / "examples" / "typical_hip_radiograph.json").read_text())
    plan = json.loads((ROOT / "examples" / "pao_plan.json").read_text())
    folder = tempfile.mkdtemp(prefix="dea-bench-viewer-")
    server, base = start_serve(f"sqlite:///{folder}/dea.sqlite3", folder, workers=2)
    try:
        job = httpx.post(f"{base}/v1/jobs", json=hip, headers={"Patient-Ref": "EXAMPLE-1"}).json()["id"]
        study = httpx.post(f"{base}/v1/jobs", json=copy.deepcopy(plan)).json()["id"]
        _wait(base, job)
        _wait(base, study)
        t0 = time.perf_counter()
        frames = httpx.get(f"{base}/v1/jobs/{job}/result.frames")
        fetch = time.perf_counter() - t0
        print(f"frames payload: {len(frames.content) / 1e6:.2f} MB, fetched in {fetch * 1e3:.0f} ms")
        with sync_playwright() as playwright:
            browser = playwright.chromium.launch(executable_path=shutil.which("chromium"), args=ARGS)
            page = browser.new_page(viewport={"width": 1400, "height": 1000})
            paints = []
            for _ in range(args.repeat):
                t0 = time.perf_counter()
                page.goto(f"{base}/viewer/?job={job}")
                page.wait_for_selector('body[data-ready="1"]', timeout=60_000)
                paints.append(time.perf_counter() - t0)
            rate = page.evaluate(
                """() => { const v = window.deaViewer.views[0]; const n = v.header.labels.length;
                           const t0 = performance.now();
                           for (let round = 0; round < 3; round += 1) for (let k = 0; k < n; k += 1) v.setFrame(k);
                           v.renderer.getContext().finish();
                           return (3 * n) / ((performance.now() - t0) / 1000); }"""
            )
            page.locator("#frame").fill("19")
            page.screenshot(path=str(ROOT / "docs" / "img" / "viewer_job.png"), full_page=True)
            page.goto(f"{base}/viewer/?job={study}")
            page.wait_for_selector('body[data-ready="1"]', timeout=60_000)
            page.screenshot(path=str(ROOT / "docs" / "img" / "viewer_study.png"), full_page=True)
            browser.close()
        print(
            f"first paint of the 101-frame job: median {statistics.median(paints):.2f} s "
            f"(min {min(paints):.2f}, max {max(paints):.2f}; {len(paints)} loads)"
        )
        print(f"frame stepping: {rate:.0f} frames/s (3 x 101 frames recoloured and drawn)")
        print("wrote docs/img/viewer_job.png and docs/img/viewer_study.png")
    finally:
        server.terminate()
        server.wait(30)
        shutil.rmtree(folder, ignore_errors=True)


if __name__ == "__main__":
    sys.path.insert(0, str(Path(__file__).resolve().parent))
    doc_writer.run(main)
