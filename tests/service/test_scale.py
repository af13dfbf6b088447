"""Many machines: 3 `dea worker` processes of concurrency 2 share one PostgreSQL and drain
1,000 jobs, each claimed and finished exactly once."""

import itertools
import time

import pytest
from sqlalchemy import create_engine, func, select, text

from service.api.jobs import create
from service.core.db import make_engine, session_factory, transaction
from service.core.migrate import upgrade
from service.core.models import Job
from service.core.settings import Settings
from tests.service.conftest import POSTGRES_URL, reset_postgres

SMALL = {
    "analysis": "hip_contact",
    "geometry": {"kind": "spherical_cap", "radius_mm": 25.0},
    "mesh": {"element_area_mm2": 8.0},
    "loads": {"cases": [{"label": "a", "force_n": [0, 1000, 0]}]},
}


@pytest.mark.soak
def test_three_worker_processes_drain_a_thousand_jobs_once_each(live_server):
    reset_postgres(POSTGRES_URL)
    settings = Settings(database_url=POSTGRES_URL)
    upgrade(settings)
    with transaction(session_factory(make_engine(POSTGRES_URL))) as session:
        for _ in range(1000):
            create(session, SMALL, settings, None)
    workers = [live_server(POSTGRES_URL, command=("worker", "--concurrency", "2"), wait=False) for _ in range(3)]
    engine = create_engine(POSTGRES_URL)
    try:
        deadline = time.monotonic() + 300
        while time.monotonic() < deadline:
            with engine.connect() as connection:
                left = connection.execute(
                    select(func.count()).select_from(Job).where(Job.status.in_(("queued", "running")))
                ).scalar_one()
            if left == 0:
                break
            time.sleep(0.5)
        with engine.connect() as connection:
            rows = connection.execute(select(Job.status, Job.attempts, Job.lease_owner)).all()
            owners = connection.execute(text("SELECT count(DISTINCT host || pid) FROM workers")).scalar_one()
    finally:
        for w in workers:
            w.stop(60)
        engine.dispose()
    assert len(rows) == 1000
    assert {(status, attempts) for status, attempts, _ in rows} == {("succeeded", 1)}  # each claimed once
    assert owners == 6  # 3 processes x concurrency 2 took part


@pytest.mark.soak
def test_a_cohort_of_200_spreads_over_three_worker_processes_and_survives_one_killed(live_server):
    """200 typical hips in one cohort, 3 `dea worker` processes of 2 on one PostgreSQL;
    one process is killed (SIGKILL, its workers and their computations with it) once about
    a quarter of the members are done. Its members are claimed again after their leases,
    and the cohort's result holds every member once, each with its own figures."""
    import json
    from pathlib import Path

    from service.core.store import unpack

    reset_postgres(POSTGRES_URL)
    settings = Settings(database_url=POSTGRES_URL)
    upgrade(settings)
    typical = json.loads((Path(__file__).resolve().parents[2] / "examples" / "typical_hip_radiograph.json").read_text())
    members = [
        {"id": f"reg{k:03d}", "request": {**typical, "loads": {**typical["loads"], "body_weight_n": 500.0 + 2.0 * k}}}
        for k in range(200)
    ]
    request = {"analysis": "hip_cohort", "members": members, "statistics": ["peak_pressure_mpa"]}
    with transaction(session_factory(make_engine(POSTGRES_URL))) as session:
        cohort_id = create(session, request, settings, None).id
    workers = [
        live_server(POSTGRES_URL, command=("worker", "--concurrency", "2"), wait=False, lease_seconds=3)
        for _ in range(3)
    ]
    engine = create_engine(POSTGRES_URL)
    killed_at = None
    try:
        deadline = time.monotonic() + 600
        while time.monotonic() < deadline:
            with engine.connect() as connection:
                status, done = connection.execute(
                    select(Job.status, Job.progress_done).where(Job.id == cohort_id)
                ).one()
            if killed_at is None and done >= 50:
                workers[0].kill()
                killed_at = done
            if status == "succeeded":
                break
            time.sleep(0.2)
        with engine.connect() as connection:
            parent = connection.execute(
                select(Job.status, Job.progress_done, Job.progress_total, Job.result_gz).where(Job.id == cohort_id)
            ).one()
            rows = connection.execute(
                select(Job.member_index, Job.status, Job.attempts).where(Job.parent_id == cohort_id)
            ).all()
    finally:
        for w in workers[1:]:
            w.stop(60)
        engine.dispose()
    assert killed_at is not None and killed_at < 200, "the worker was not killed midway"
    assert parent.status == "succeeded" and (parent.progress_done, parent.progress_total) == (200, 200)
    assert sorted(r.member_index for r in rows) == list(range(200)) and {r.status for r in rows} == {"succeeded"}
    result = unpack(parent.result_gz)
    assert [m["id"] for m in result["members"]] == [m["id"] for m in members]  # every member once, in order
    assert result["summary"] == {"members": 200, "succeeded": 200, "failed": 0}
    peaks = [m["summary"]["peak_pressure_mpa"] for m in result["members"]]
    # each member its own: the peak grows with the body weight, member after member
    assert all(b > a for a, b in itertools.pairwise(peaks))
    retried = sum(r.attempts > 1 for r in rows)
    print(f"killed at {killed_at} members done; {retried} members claimed again after the kill")
