"""Many machines: 3 `dea worker` processes of concurrency 2 share one PostgreSQL and drain
1,000 jobs, each claimed and finished exactly once."""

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
