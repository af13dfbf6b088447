"""The pressure viewer in a real browser: Debian's Chromium driven by Playwright (through
``executable_path``: Playwright's own browser download does not work here), against a
live ``dea serve``. Every test fails on a console error, a page error, or a request to
any host but the service."""

from __future__ import annotations

import io
import json
import os
import shutil
import subprocess
import sys
import time
from urllib.parse import urlsplit

import httpx
import matplotlib.image
import numpy as np
import pytest

from tests.service.live import LiveServer
from tests.service.test_end_to_end import HIP, STUDY, wait_for

#: Walking's peak frame on 4 mm² elements with its finite-element twin (seconds).
TWIN = HIP | {
    "loads": HIP["loads"] | {"frames": "peak"},
    "mesh": {"element_area_mm2": 4.0},
    "cross_check": {"method": "fe"},
}
CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
#: Software WebGL (SwiftShader) in headless Chromium: no GPU here.
ARGS = ["--no-sandbox", "--use-gl=angle", "--use-angle=swiftshader", "--enable-unsafe-swiftshader"]


@pytest.fixture(scope="module")
def browser():
    from playwright.sync_api import sync_playwright

    assert CHROMIUM, "Chromium is not installed (apt install chromium; .ci/run installs it)"
    with sync_playwright() as playwright:
        launched = playwright.chromium.launch(executable_path=CHROMIUM, args=ARGS)
        yield launched
        launched.close()


@pytest.fixture(scope="module")
def keyless(tmp_path_factory):
    folder = tmp_path_factory.mktemp("viewer")
    server = LiveServer.start(folder, f"sqlite:///{folder / 'dea.sqlite3'}")
    twin = httpx.post(f"{server.base}/v1/jobs", json=TWIN).json()["id"]  # the oldest: the list test's order holds
    hip = wait_for(server.base, httpx.post(f"{server.base}/v1/jobs", json=HIP, headers={"Patient-Ref": "PAO-0042"})
                   .json()["id"])  # fmt: skip
    study = wait_for(server.base, httpx.post(f"{server.base}/v1/jobs", json=STUDY).json()["id"])
    wait_for(server.base, twin, timeout=120.0)
    server.twin = twin
    yield server, hip["id"], study["id"]
    server.stop()


class Watched:
    """A page whose console errors, page errors and requests are recorded."""

    def __init__(self, browser, base: str):
        self.context = browser.new_context(viewport={"width": 1400, "height": 1000})
        self.page = self.context.new_page()
        self.base = base
        self.errors: list[str] = []
        self.requests: list[tuple[str, dict]] = []
        self.page.on("console", lambda m: m.type == "error" and self.errors.append(m.text))
        self.page.on("pageerror", lambda e: self.errors.append(str(e)))
        self.page.on("request", lambda r: self.requests.append((r.url, r.headers)))

    def open(self, path: str) -> None:
        self.page.goto(self.base + path)
        self.page.wait_for_selector('body[data-ready="1"]', timeout=30_000)

    def check(self) -> None:
        assert self.errors == [], self.errors
        ours = urlsplit(self.base).netloc
        elsewhere = [url for url, _ in self.requests if urlsplit(url).netloc not in (ours, "")]
        assert elsewhere == [], f"requests to other hosts: {elsewhere}"
        self.context.close()


def _pixels(png: bytes) -> np.ndarray:
    return (matplotlib.image.imread(io.BytesIO(png), format="png")[..., :3] * 255).round().astype(int)


def test_one_job_draws_its_cycle_on_the_joint(browser, keyless, tmp_path):
    server, hip, _ = keyless
    watched = Watched(browser, server.base)
    watched.open(f"/viewer/?job={hip}")
    page = watched.page
    stage = page.locator(".stage").first
    toggle = page.locator(".toggle input").first
    assert not toggle.is_checked()  # the head's wireframe is off by default (issue 26): the surface alone
    picture = _pixels(stage.screenshot())
    assert (np.abs(picture - 255).sum(axis=-1) > 30).mean() > 0.15, "the canvas is (nearly) blank"
    # The peak frame is shown first; at the peak marker the surface has the colour bar's top colour.
    assert "normal walking 19% (frame 20 of 101)" in page.locator("#frame-label").inner_text()
    # Read from the framebuffer and the bar's canvas (what was drawn, not what HTML lies over it).
    at_peak = page.evaluate(
        "() => { const v = window.deaViewer.views[0]; const p = v.peakOnScreen(); return v.pixelAt(p.x, p.y); }"
    )
    top = int(page.locator(".colour-bar").first.get_attribute("data-top"))
    bar_top = page.evaluate(
        f"() => Array.from(document.querySelector('.colour-bar').getContext('2d').getImageData(10, {top}, 1, 1).data)"
    )[:3]
    assert np.abs(np.array(at_peak) - bar_top).max() <= 2, (at_peak, bar_top)
    assert bar_top == [122, 4, 3]  # turbo's top, as in the PNG maps
    # Region names and the facts beside the picture.
    labels = page.locator(".region-label").all_inner_texts()
    assert sorted(labels) == ["anterior horn", "lateral roof", "medial roof", "posterior horn"]
    facts = page.locator(".facts").inner_text()
    assert "PAO-0042" in facts and "normal walking" in facts and "750 N" in facts and "35.2°" in facts
    assert "_" not in facts.replace("PAO-0042", ""), facts  # names people read, no API names
    # The cycle plot has ticks on both value axes and on the cycle (issue 26).
    ticks = json.loads(page.locator("#cycle").get_attribute("data-ticks"))
    assert ticks["bottom"] == [0, 20, 40, 60, 80, 100] and ticks["right"] == [0, 20, 40, 60, 80, 100]
    assert len(ticks["left"]) >= 3 and ticks["left"][0] == 0
    # The slider moves the frame label, the plot's cursor and the picture.
    cursor = page.locator("#cycle").get_attribute("data-cursor-x")
    page.locator("#frame").fill("60")
    assert "(frame 61 of 101)" in page.locator("#frame-label").inner_text()
    assert page.locator("#cycle").get_attribute("data-cursor-x") != cursor
    assert np.abs(_pixels(stage.screenshot()) - picture).sum() > 0
    # Play advances the frames.
    page.locator("#play").click()
    time.sleep(0.5)
    page.locator("#play").click()
    assert "(frame 61 of 101)" not in page.locator("#frame-label").inner_text()
    watched.check()


def test_the_femoral_head_s_map_is_shown_beside_the_socket(browser, keyless):
    """Issue 25: the head's peak over the cases, seen from above, on its own colour bar:
    at its largest face the framebuffer has the bar's top colour; the range of motion is
    in the facts."""
    server, hip, _ = keyless
    watched = Watched(browser, server.base)
    watched.open(f"/viewer/?job={hip}")
    page = watched.page
    panel = page.locator("#femoral-head")
    assert "femoral head" in panel.inner_text()
    picture = _pixels(panel.locator(".stage").screenshot())
    assert (np.abs(picture - 255).sum(axis=-1) > 30).mean() > 0.1, "the head's canvas is (nearly) blank"
    at_peak = page.evaluate(
        "() => { const v = window.deaViewer.views.at(-1); const p = v.peakOnScreen(); return v.pixelAt(p.x, p.y); }"
    )
    assert np.abs(np.array(at_peak) - [122, 4, 3]).max() <= 2, at_peak
    facts = page.locator(".facts").inner_text()
    assert "IR at 90° flexion" in facts and "frames impinging" in facts
    watched.check()


def test_a_cross_checked_job_shows_the_fe_beside_the_dea_on_one_scale(browser, keyless):
    server, _, _ = keyless
    result = httpx.get(f"{server.base}/v1/jobs/{server.twin}/result").json()
    fe = result["cross_check"]
    watched = Watched(browser, server.base)
    watched.open(f"/viewer/?job={server.twin}")
    page = watched.page
    assert page.locator(".stage").count() == 4  # the DEA, the FE, their difference, and the femoral head
    bars = [_pixels(b.screenshot()) for b in page.locator(".colour-bar").all()]
    assert np.array_equal(bars[0], bars[1]), "the DEA and the FE share one colour scale"
    assert not np.array_equal(bars[1], bars[2]), "the difference has its own, signed, scale"
    vmax = max(result["summary"]["peak_pressure_mpa"], fe["peak_pressure_mpa"])
    assert page.evaluate("() => window.deaViewer.views.map((v) => v.vmax)")[:2] == pytest.approx([vmax, vmax], rel=1e-6)
    # At the FE's peak the FE panel shows the bar's top colour (its peak is the larger here).
    assert fe["peak_pressure_mpa"] > result["summary"]["peak_pressure_mpa"]
    assert not any(t.is_checked() for t in page.locator(".toggle input").all())  # wireframes off: surfaces alone
    at_peak = page.evaluate(
        "() => { const v = window.deaViewer.views[1]; const p = v.peakOnScreen(); return v.pixelAt(p.x, p.y); }"
    )
    assert np.abs(np.array(at_peak) - [122, 4, 3]).max() <= 2, at_peak
    assert "finite elements, normal walking 19%" in page.locator(".twin").inner_text()  # names people read
    figures = page.locator("#twin-figures").inner_text()
    assert f"DEA − FE: peak {fe['peak_difference_percent']:.1f} %" in figures, figures
    assert f"{fe['dofs']} unknowns" in figures
    watched.check()


def test_a_study_shows_its_grid_and_its_baseline_best_and_refined_together(browser, keyless):
    server, _, study = keyless
    result = httpx.get(f"{server.base}/v1/jobs/{study}/result").json()
    refined = result["refined"]
    assert refined["improved"] and result["refined_result"] is not None  # this plan's search improves
    watched = Watched(browser, server.base)
    watched.open(f"/viewer/?job={study}")
    page = watched.page
    assert page.locator("#variant").get_attribute("data-variant") == str(result["best"]["variant"])
    # baseline, best and refined side by side, and their femoral heads (issue 26: the refined is shown)
    assert page.locator(".stage").count() == 6
    bars = [_pixels(b.screenshot()) for b in page.locator(".colour-bar").all()]
    assert np.array_equal(bars[0], bars[1]) and np.array_equal(bars[1], bars[2]), "the members share one scale"
    assert np.array_equal(bars[3], bars[4]) and np.array_equal(bars[4], bars[5]), "so do their femoral heads"
    assert page.locator(".femoral-head").count() == 3
    figures = page.locator("#study-figures").inner_text()
    assert f"refined {refined['value']:.4g}" in figures and f"{refined['evaluations']} solves" in figures, figures
    # The refined point on the grid: between the cells its values fall between.
    cells = page.evaluate("() => document.getElementById('grid').cells")
    mark = page.evaluate("() => document.getElementById('grid').refined")
    xs, ys = (result["axes"][i]["values"] for i in (0, 1))
    by_values = {tuple(result["variants"][c["k"]]["values"][:2]): c for c in cells}
    below = max(v for v in xs if v <= refined["values"][0])
    above = min(v for v in xs if v >= refined["values"][0])
    left, right = (by_values[(v, ys[0])] for v in (below, above))
    assert left["x"] + left["w"] / 2 - 1e-6 <= mark["x"] <= right["x"] + right["w"] / 2 + 1e-6, (mark, left, right)
    # A click on another cell shows that variant's figures.
    grid = page.locator("#grid")
    cells = page.evaluate("() => document.getElementById('grid').cells")
    other = next(c for c in cells if c["k"] != result["best"]["variant"])
    grid.click(position={"x": other["x"] + other["w"] / 2, "y": other["y"] + other["h"] / 2})
    assert page.locator("#variant").get_attribute("data-variant") == str(other["k"])
    assert "infeasible" in page.locator("#variant").inner_text() or "feasible" in page.locator("#variant").inner_text()
    watched.check()


def test_a_three_axis_study_has_a_selector_for_its_third_axis(browser, keyless):
    """Issue 26: a grid of three axes showed one fixed slice; a selector now picks the
    third axis's value, and the grid's cells are then that slice's variants."""
    server, _, _ = keyless
    three = json.loads(json.dumps(STUDY))
    three["objective"]["refine"] = False
    three["vary"] = [*three["vary"], {"path": "geometry.correction.anteversion_deg", "values": [0, 10]}]
    job = wait_for(server.base, httpx.post(f"{server.base}/v1/jobs", json=three).json()["id"], timeout=120.0)
    result = httpx.get(f"{server.base}/v1/jobs/{job['id']}/result").json()
    watched = Watched(browser, server.base)
    watched.open(f"/viewer/?job={job['id']}")
    page = watched.page
    selector = page.locator("#slice-2")
    held = result["best"]["values"][2]
    assert selector.input_value() == f"{held:g}"
    assert "anteversion correction (°)" in page.locator("#slicers").inner_text()

    def slice_shown() -> set[float]:
        cells = page.evaluate("() => document.getElementById('grid').cells")
        return {result["variants"][c["k"]]["values"][2] for c in cells}

    assert slice_shown() == {held} and len(page.evaluate("() => document.getElementById('grid').cells")) == 6
    other = 10 if held == 0 else 0
    selector.select_option(str(other))
    assert slice_shown() == {other}
    watched.check()


def test_the_job_list_is_newest_first(browser, keyless):
    server, hip, study = keyless
    watched = Watched(browser, server.base)
    watched.open("/viewer/")
    rows = watched.page.locator("#jobs tr[data-job]")
    ids = [rows.nth(k).get_attribute("data-job") for k in range(rows.count())]
    # newest first: the fixture made the hip, then the study (other tests may add later jobs)
    assert ids.index(study) < ids.index(hip) < ids.index(server.twin)
    created = {j["id"]: j["created_at"] for j in httpx.get(f"{server.base}/v1/jobs").json()["items"]}
    assert [created[i] for i in ids] == sorted(created.values(), reverse=True)
    assert "succeeded" in watched.page.locator("#jobs").inner_text()
    watched.check()


def test_a_cohort_shows_its_statistics_and_every_member(browser, keyless):
    server, _, _ = keyless
    members = [
        {"id": f"reg-{k}", "request": HIP | {"loads": HIP["loads"] | {"body_weight_n": 600.0 + 100 * k}}}
        for k in range(3)
    ]
    cohort = {"analysis": "hip_cohort", "members": members, "statistics": ["peak_pressure_mpa", "lateral_ce_deg"]}
    job = wait_for(server.base, httpx.post(f"{server.base}/v1/jobs", json=cohort).json()["id"])
    assert job["status"] == "succeeded", job
    result = httpx.get(f"{server.base}/v1/jobs/{job['id']}/result").json()
    watched = Watched(browser, server.base)
    watched.open(f"/viewer/?job={job['id']}")
    page = watched.page
    assert page.locator("#cohort-counts").inner_text() == "3 members: 3 succeeded, 0 failed"
    statistics = page.locator("#cohort-statistics").inner_text()
    peak = result["statistics"]["peak_pressure_mpa"]
    assert "peak pressure (MPa)" in statistics and f"{peak['mean']:.3g}" in statistics, statistics
    rows = page.locator("#cohort-members tr")
    assert rows.count() == 4  # a heading and one row a member, in the request's order
    for k, member in enumerate(result["members"]):
        text = rows.nth(k + 1).inner_text()
        assert member["id"] in text and f"{member['summary']['peak_pressure_mpa']:.3g}" in text, text
    watched.check()


def test_the_page_is_served_with_a_strict_content_security_policy(keyless):
    server, _, _ = keyless
    for path in ("/viewer/", "/viewer/static/viewer.js", "/viewer/static/viewer.css"):
        response = httpx.get(server.base + path)
        assert response.status_code == 200, path
        policy = response.headers["content-security-policy"]
        assert "script-src 'self'" in policy and "default-src 'none'" in policy and "unsafe" not in policy
    assert httpx.get(server.base + "/viewer/static/../../app.py").status_code == 404
    assert httpx.get(server.base + "/viewer/static/nothing.js").status_code == 404
    page = httpx.get(server.base + "/viewer/").text
    assert "<script>" not in page and "style=" not in page  # no inline script or style


def test_keyed_mode_asks_for_a_key_and_keeps_it_out_of_urls(browser, tmp_path):
    url = f"sqlite:///{tmp_path / 'keyed.sqlite3'}"
    created = subprocess.run(
        [sys.executable, "-m", "service.cli", "keys", "create", "viewer"],
        env=os.environ | {"DEA_DATABASE_URL": url},
        capture_output=True,
        text=True,
        timeout=60,
        check=True,
    )
    key = next(line for line in created.stdout.splitlines() if line.startswith("dea_"))
    server = LiveServer.start(tmp_path, url, auth_mode="keys")
    try:
        job = httpx.post(
            f"{server.base}/v1/jobs", json=json.loads(json.dumps(HIP)), headers={"Authorization": f"Bearer {key}"}
        )
        assert job.status_code == 202
        watched = Watched(browser, server.base)
        page = watched.page
        page.goto(server.base + "/viewer/")
        page.wait_for_selector("#key-form")
        page.fill("#key", "dea_not-a-key")  # a wrong key is said to be refused (issue 26), and asked again
        page.click("#key-form button")
        page.wait_for_selector("#key-form >> text=the key was refused")
        watched.errors = [e for e in watched.errors if "401" not in e]  # the refused request, as the console says
        page.fill("#key", key)
        page.click("#key-form button")
        page.wait_for_selector("#jobs")
        assert page.locator("#jobs tr[data-job]").count() == 1
        assert page.evaluate("() => sessionStorage.getItem('dea-api-key')") == key
        assert page.evaluate("() => localStorage.length") == 0
        api = [(u, h) for u, h in watched.requests if "/v1/" in u]
        assert api and all(h.get("authorization") in (f"Bearer {key}", "Bearer dea_not-a-key") for _, h in api)
        assert all(key not in u for u, _ in watched.requests)
        watched.check()
    finally:
        server.stop()


def test_the_api_pages_carry_a_csp_that_forbids_framing_and_still_render(browser, keyless):
    """/docs and /redoc share the viewer's origin (issue 22, finding 5). *Old*: no
    Content-Security-Policy at all, so any site could frame them. Now each has one with
    ``frame-ancestors 'none'`` and its inline script allowed by hash only, and both pages
    still render in Chromium with nothing loaded from another host (ReDoc's CDN logo is
    what the policy blocks: the one console error allowed)."""
    server, _, _ = keyless
    for path, ready in (("/docs", ".opblock"), ("/redoc", "h1")):
        policy = httpx.get(server.base + path).headers["content-security-policy"]
        assert "frame-ancestors 'none'" in policy and "default-src 'none'" in policy, policy
        assert "'unsafe-inline'" not in policy.split("script-src", 1)[1].split(";", 1)[0], policy
        watched = Watched(browser, server.base)
        watched.page.goto(server.base + path)
        watched.page.wait_for_selector(ready, timeout=30_000)
        # ReDoc's logo: asked for, and refused by the policy (the console says so).
        blocked = [e for e in watched.errors if "cdn.redoc.ly" in e and "Content Security Policy" in e]
        watched.errors = [e for e in watched.errors if e not in blocked]
        if blocked:
            watched.requests = [(url, h) for url, h in watched.requests if "cdn.redoc.ly" not in url]
        if path == "/docs":
            assert watched.page.locator(".opblock").count() >= 10  # the operations were drawn
        watched.check()


class _Page:
    """A page of another origin (its own loopback port) that frames the viewer: what a
    planning front-end that embeds it serves."""

    def __init__(self, html: str = ""):
        import http.server
        import threading

        self.html = html  # what it serves, set before each visit
        holder = self

        class Handler(http.server.BaseHTTPRequestHandler):
            def do_GET(self):
                body = holder.html.encode()
                self.send_response(200)
                self.send_header("Content-Type", "text/html")
                self.send_header("Content-Length", str(len(body)))
                self.end_headers()
                self.wfile.write(body)

            def log_message(self, *_):
                pass

        self.server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), Handler)
        self.origin = f"http://127.0.0.1:{self.server.server_address[1]}"
        threading.Thread(target=self.server.serve_forever, daemon=True).start()

    def close(self) -> None:
        self.server.shutdown()
        self.server.server_close()


def _framing(viewer_url: str) -> str:
    return f'<!doctype html><title>planner</title><iframe id="v" src="{viewer_url}" width="1300" height="900"></iframe>'


def test_a_share_link_opens_with_no_prompt_and_embeds_where_the_setting_allows(browser, tmp_path):
    """Issue 26: a keyed service; the planning key shares a job; the link opens the viewer
    with no prompt, draws, says who shared it and until when, keeps the token out of every
    URL and out of storage; once revoked it says so, and asks for no key. A front-end at
    the origin named in DEA_FRAME_ANCESTORS frames it and it draws there."""
    from tests.service.test_shares import create_key_in

    url = f"sqlite:///{tmp_path / 'shared.sqlite3'}"
    key = create_key_in(url, "planning-frontend")
    page_holder = _Page()  # its origin first: the setting names it
    server = LiveServer.start(tmp_path, url, auth_mode="keys", frame_ancestors=json.dumps([page_holder.origin]))
    try:
        owner = {"Authorization": f"Bearer {key}"}
        job = httpx.post(f"{server.base}/v1/jobs", json=HIP, headers=owner).json()["id"]
        wait_for(server.base, job, headers=owner)
        share = httpx.post(f"{server.base}/v1/jobs/{job}/shares", json={"expires_in_s": 3600}, headers=owner).json()
        token = share["token"]
        watched = Watched(browser, server.base)
        watched.open(share["viewer_url"].removeprefix(server.base))
        page = watched.page
        assert page.locator("#key-form").count() == 0
        banner = page.locator("#shared").inner_text()
        assert "planning-frontend" in banner and share["expires_at"][:16].replace("T", " ") in banner, banner
        picture = _pixels(page.locator(".stage").first.screenshot())
        assert (np.abs(picture - 255).sum(axis=-1) > 30).mean() > 0.15, "the shared job's canvas is (nearly) blank"
        assert page.locator(".back").first.is_hidden()  # no "← jobs": a share reads one job
        assert page.evaluate("() => sessionStorage.length + localStorage.length") == 0
        api = [(u, h) for u, h in watched.requests if "/v1/" in u]
        assert api and all(h.get("authorization") == f"Bearer {token}" for _, h in api)
        assert all(token not in u for u, _ in watched.requests), "the token went into a URL"
        watched.check()
        # Framed by the allowed origin: the viewer draws inside the front-end's page.
        page_holder.html = _framing(share["viewer_url"])
        assert page_holder.origin != server.base
        framed = Watched(browser, server.base)
        framed.page.goto(page_holder.origin)
        inner = framed.page.frame_locator("#v")
        inner.locator('body[data-ready="1"]').wait_for(timeout=30_000)
        assert "planning-frontend" in inner.locator("#shared").inner_text()
        drawn = _pixels(inner.locator(".stage").first.screenshot())
        assert (np.abs(drawn - 255).sum(axis=-1) > 30).mean() > 0.15, "the framed viewer is (nearly) blank"
        framed.requests = [(u, h) for u, h in framed.requests if not u.startswith(page_holder.origin)]
        framed.check()
        # Revoked: the link says so and asks for no key.
        assert httpx.delete(f"{server.base}/v1/jobs/{job}/shares/{share['id']}", headers=owner).status_code == 204
        revoked = Watched(browser, server.base)
        revoked.open(share["viewer_url"].removeprefix(server.base))
        assert "expired or was revoked" in revoked.page.locator("#error").inner_text()
        assert revoked.page.locator("#key-form").count() == 0
        revoked.errors = [e for e in revoked.errors if "401" not in e]  # the refused request, as the console says
        revoked.check()
    finally:
        page_holder.close()
        server.stop()


def test_the_viewer_refuses_to_be_framed_by_default(browser, keyless):
    """Without DEA_FRAME_ANCESTORS no other origin may frame the viewer: Chromium blocks
    the frame by the page's frame-ancestors 'none' and says so."""
    server, hip, _ = keyless
    assert "frame-ancestors 'none'" in httpx.get(f"{server.base}/viewer/").headers["content-security-policy"]
    share = httpx.post(f"{server.base}/v1/jobs/{hip}/shares", json={}).json()  # keyless: this machine shares
    assert share["shared_by"] == "this machine (keyless mode)"
    holder = _Page(_framing(share["viewer_url"]))
    try:
        framed = Watched(browser, server.base)
        framed.page.goto(holder.origin)
        framed.page.wait_for_timeout(2000)
        assert any("frame-ancestors" in e for e in framed.errors), framed.errors
        viewer_frames = [f for f in framed.page.frames if "/viewer/" in f.url]
        assert all(f.evaluate("() => document.body?.dataset.ready ?? null") is None for f in viewer_frames)
        framed.context.close()
    finally:
        holder.close()
