"""A hip_cohort in the service, on SQLite and PostgreSQL: its members are jobs that any
worker takes, it counts them as they finish and is made due by the last, failures are
kept with their message; cancel and delete take its members with it; over HTTP (a real
``dea serve`` and its 2 workers) it is refused at the door naming the member, and its
result, picture and summary view are served."""

from __future__ import annotations

import json
import time
import uuid

import httpx
import pytest
from sqlalchemy import func, select
from sqlalchemy.orm import undefer

from dea_engine import run
from service.api.jobs import cancel, create, delete_job, listing
from service.core.db import make_engine, session_factory, transaction
from service.core.models import COHORT_WAITING, Job
from service.core.store import unpack
from service.queue import leases
from service.queue.worker import JobWorker
from tests.service.conftest import assert_results_close


def hemisphere(force_n: float) -> dict:
    return {
        "analysis": "hip_contact",
        "geometry": {"kind": "spherical_cap", "radius_mm": 25.0, "axis": [0, 1, 0], "half_angle_deg": 90},
        "mesh": {"element_area_mm2": 8.0},
        "loads": {"cases": [{"label": "axial", "force_n": [0, force_n, 0]}]},
    }


def cohort_of(forces, statistics=("peak_pressure_mpa", "contact_area_mm2")) -> dict:
    return {
        "analysis": "hip_cohort",
        "members": [{"id": f"p{k:03d}", "request": hemisphere(f)} for k, f in enumerate(forces)],
        "statistics": list(statistics),
    }


def _create(settings, request) -> str:
    with transaction(session_factory(make_engine(settings.database_url))) as session:
        return create(session, request, settings, None).id


def _rows(settings, cohort_id) -> tuple[Job, list[Job]]:
    with session_factory(make_engine(settings.database_url))() as session:
        parent = session.scalar(select(Job).where(Job.id == cohort_id).options(undefer("*")))
        members = list(
            session.scalars(
                select(Job).where(Job.parent_id == cohort_id).order_by(Job.member_index).options(undefer("*"))
            )
        )
        session.expunge_all()
    return parent, members


def test_a_cohorts_members_are_jobs_any_worker_takes_and_the_last_makes_it_due(settings):
    request = cohort_of([1000.0, 1500.0, 2000.0, 2500.0])
    cohort_id = _create(settings, request)
    parent, members = _rows(settings, cohort_id)
    assert (parent.status, parent.available_at, parent.progress_done, parent.progress_total) == (
        "queued",
        COHORT_WAITING,
        0,
        4,
    )
    assert [m.member_index for m in members] == [0, 1, 2, 3] and {m.status for m in members} == {"queued"}
    assert [unpack(m.request_gz) for m in members] == [m["request"] for m in request["members"]]
    with session_factory(make_engine(settings.database_url))() as session:
        listed, _ = listing(session, None, 50, None)
    assert [j.id for j in listed] == [cohort_id]  # a cohort is one job to its client

    engine = make_engine(settings.database_url)
    first = leases.claim(engine, "other-machine", 30.0)
    assert first is not None and first.parent_id == cohort_id and first.analysis == "hip_contact"
    parent, _ = _rows(settings, cohort_id)
    assert parent.status == "running" and parent.lease_owner is None and parent.started_at is not None
    # that worker fails for good: its member is kept, failed, with its message, and counted
    assert leases.fail(engine, first, "other-machine", "the node lost power", 0.0, retry=False) == "failed"
    assert _rows(settings, cohort_id)[0].progress_done == 1

    worker = JobWorker(settings, f"w-{uuid.uuid4().hex[:6]}")
    try:
        taken = 0
        while worker.run_once():
            taken += 1
    finally:
        worker.computer.close()
    assert taken == 4  # the three members left, then the cohort itself
    parent, members = _rows(settings, cohort_id)
    assert (parent.status, parent.progress_done, parent.progress_total, parent.error) == ("succeeded", 4, 4, None)
    assert [m.status for m in members].count("succeeded") == 3
    result = unpack(parent.result_gz)
    failed = result["members"][members.index(next(m for m in members if m.status == "failed"))]
    assert failed["status"] == "failed" and failed["message"] == "the node lost power" and failed["summary"] is None
    assert result["summary"] == {"members": 4, "succeeded": 3, "failed": 1}
    # the others' figures are their requests' own, solved alone
    for member, entry in zip(request["members"], result["members"], strict=True):
        if entry["status"] == "succeeded":
            assert_results_close(entry["summary"], run(member["request"])["summary"])
    assert result["statistics"]["peak_pressure_mpa"]["n"] == 3


def test_cancelling_or_deleting_a_cohort_takes_its_members_with_it(settings):
    factory = session_factory(make_engine(settings.database_url))
    cancelled_id = _create(settings, cohort_of([1000.0, 1200.0, 1400.0]))
    with transaction(factory) as session:
        assert cancel(session, cancelled_id).status == "cancelled"
    parent, members = _rows(settings, cancelled_id)
    assert parent.status == "cancelled" and {m.status for m in members} == {"cancelled"}
    assert leases.claim(make_engine(settings.database_url), "w", 30.0) is None  # nothing left to take

    deleted_id = _create(settings, cohort_of([1000.0, 1200.0]))
    with transaction(factory) as session:
        delete_job(session, deleted_id)
    with factory() as session:
        left = session.scalar(select(func.count()).select_from(Job).where(Job.parent_id == deleted_id))
    assert left == 0 and _rows(settings, deleted_id)[0] is None


def _wait(client: httpx.Client, location: str, timeout: float = 120.0) -> tuple[dict, list[tuple[int, int]]]:
    seen = []
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        job = client.get(location).json()
        seen.append((job["progress"]["done"], job["progress"]["total"]))
        if job["status"] in ("succeeded", "failed", "cancelled"):
            return job, seen
        time.sleep(0.05)
    pytest.fail(f"the cohort did not finish in {timeout} s: {job}")


def test_over_http_a_cohort_is_checked_at_the_door_spread_over_the_workers_and_served(live_server, tmp_path):
    server = live_server(max_cohort_members=8, log_format="json")
    typical = json.loads(open("examples/typical_hip_radiograph.json").read())
    members = [
        {"id": f"reg-{k}", "request": {**typical, "loads": {**typical["loads"], "body_weight_n": 600.0 + 60.0 * k}}}
        for k in range(6)
    ]
    request = {"analysis": "hip_cohort", "members": members, "statistics": ["peak_pressure_mpa", "lateral_ce_deg"]}
    with httpx.Client(base_url=server.base, timeout=60) as client:
        # refused at the door, naming the member; nothing stored
        bad = json.loads(json.dumps(request))
        bad["members"][4]["request"]["loads"]["body_weight_n"] = -5
        answer = client.post("/v1/jobs", json=bad)
        assert answer.status_code == 422
        assert answer.json()["errors"] == [
            {
                "field": "members[4].request.loads.body_weight_n",
                "message": "member 'reg-4': Input should be greater than 0",
            }
        ]
        twice = json.loads(json.dumps(request))
        twice["members"][5]["id"] = "reg-0"
        assert client.post("/v1/jobs", json=twice).json()["errors"][0]["field"] == "members[5].id"
        empty = client.post("/v1/jobs", json={"analysis": "hip_cohort", "members": []})
        assert empty.status_code == 422 and empty.json()["errors"][0]["field"] == "members"
        crowd = {**request, "members": [{**members[0], "id": f"c{k}"} for k in range(9)]}
        over = client.post("/v1/jobs", json=crowd)
        assert over.status_code == 422
        assert over.json()["errors"] == [
            {
                "field": "members",
                "message": "9 members; this service takes at most 8 a cohort (DEA_MAX_COHORT_MEMBERS): "
                "send it as several cohorts",
            }
        ]
        assert client.get("/v1/jobs").json()["items"] == []

        submitted = client.post("/v1/jobs", json=request)
        assert submitted.status_code == 202, submitted.text
        assert submitted.json()["progress"] == {"done": 0, "total": 6}
        job, seen = _wait(client, submitted.headers["Location"])
        assert job["status"] == "succeeded" and job["analysis"] == "hip_cohort", job
        assert seen == sorted(seen) and seen[-1] == (6, 6)  # progress in members, never backwards
        result = client.get(f"{submitted.headers['Location']}/result").json()
        assert [m["id"] for m in result["members"]] == [m["id"] for m in members]
        engine = run(request)
        assert_results_close(result["statistics"], engine["statistics"])
        for name in ("peak_pressure_mpa", "lateral_ce_deg"):
            assert result["statistics"][name]["n"] == 6
        png = client.get(f"{submitted.headers['Location']}/result.png")
        assert png.status_code == 200 and png.content[:4] == b"\x89PNG"
        summary = client.get(f"{submitted.headers['Location']}/result", params={"view": "summary"})
        assert summary.status_code == 200 and summary.json() == result
        assert client.get(f"{submitted.headers['Location']}/result.pdf").status_code == 409
        listed = client.get("/v1/jobs").json()["items"]
        assert [j["id"] for j in listed] == [job["id"]]
    # both workers took members: the cohort spread over them
    entries = [json.loads(line) for line in server.log().splitlines() if line.startswith("{")]
    takers = {e["worker_id"] for e in entries if "claimed" in e["message"] and e.get("job_id") != job["id"]}
    assert len(takers) == 2, takers
