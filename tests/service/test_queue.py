"""The durable queue on SQLite and PostgreSQL: atomic claims under concurrency, leases
fenced by attempt, retries that end ``failed``, cancellation under a running worker."""

import json
import multiprocessing
import threading
import time
import uuid

from sqlalchemy import select, update
from sqlalchemy.orm import undefer

from service.api.jobs import create
from service.core.db import make_engine, session_factory, transaction
from service.core.models import Job
from service.core.settings import Settings
from service.queue import leases
from service.queue.worker import JobWorker
from tests.service.conftest import fresh_settings

SMALL = {
    "analysis": "hip_contact",
    "geometry": {"kind": "spherical_cap", "radius_mm": 25.0, "axis": [0, 1, 0], "half_angle_deg": 90},
    "mesh": {"element_area_mm2": 8.0},
    "loads": {"cases": [{"label": "axial", "force_n": [0, 2000, 0]}]},
}


def _enqueue(settings, count: int, request=SMALL) -> list[str]:
    factory = session_factory(make_engine(settings.database_url))
    ids = []
    with transaction(factory) as session:
        for _ in range(count):
            job = create(session, request, settings, None)
            ids.append(job.id)
    return ids


def _job(settings, job_id) -> Job:
    """The job's row with its blobs loaded (they are deferred), detached from its session."""
    with session_factory(make_engine(settings.database_url))() as session:
        return session.scalar(select(Job).where(Job.id == job_id).options(undefer("*")))


def _claim_all(url: str, name: str, out, start) -> None:
    engine = make_engine(url)
    start.wait()  # every process is up before any claims: the claims really race
    claimed = []
    while (c := leases.claim(engine, name, 60.0)) is not None:
        claimed.append(c.job_id)
    out.put(claimed)


def test_concurrent_claims_take_each_job_once(settings):
    ids = _enqueue(settings, 120)
    context = multiprocessing.get_context("spawn")
    out = context.Queue()
    start = context.Barrier(6)
    processes = [
        context.Process(target=_claim_all, args=(settings.database_url, f"p{k}", out, start)) for k in range(6)
    ]
    for p in processes:
        p.start()
    claimed = [out.get(timeout=120) for _ in processes]
    for p in processes:
        p.join(30)
    everything = [job for batch in claimed for job in batch]
    assert sorted(everything) == sorted(ids)  # each job exactly once, none lost
    assert sum(1 for batch in claimed if batch) >= 2  # the claims really were concurrent


def test_expired_lease_is_claimed_again_and_the_old_worker_is_fenced(settings):
    """The lease is run out by the clock in the row, not by a 0.2 s sleep racing a loaded
    machine (issue 23: the held-claim check failed whenever the claims were 0.2 s apart)."""
    (job_id,) = _enqueue(settings, 1)
    engine = make_engine(settings.database_url)
    first = leases.claim(engine, "slow", lease_seconds=60.0)
    assert first is not None and first.attempt == 1
    assert leases.claim(engine, "other", 60.0) is None  # held
    with engine.begin() as connection:  # its worker went silent: the lease ran out a second ago
        connection.execute(update(Job).where(Job.id == job_id).values(lease_expires_at=time.time() - 1.0))
    second = leases.claim(engine, "fast", 60.0)
    assert second is not None and second.job_id == job_id and second.attempt == 2
    assert not leases.renew(engine, first, "slow", 60.0, 1, 1)  # fenced
    assert not leases.succeed(engine, first, "slow", b"stale", 1)
    assert leases.succeed(engine, second, "fast", b"fresh", 1)
    job = _job(settings, job_id)
    assert job.status == "succeeded" and job.result_gz == b"fresh" and job.attempts == 2


def test_failures_retry_with_backoff_then_end_failed(settings):
    (job_id,) = _enqueue(settings, 1)
    engine = make_engine(settings.database_url)
    for attempt in range(1, settings.max_attempts + 1):
        c = leases.claim(engine, "w", 60.0)
        assert c is not None and c.attempt == attempt
        status = leases.fail(engine, c, "w", f"boom {attempt}", backoff_seconds=0.05)
        assert status == ("failed" if attempt == settings.max_attempts else "queued")
        if status == "queued":
            assert leases.claim(engine, "w", 60.0) is None  # not due during the backoff
            time.sleep(0.05 * 2 ** (attempt - 1) + 0.05)
    job = _job(settings, job_id)
    assert job.status == "failed" and job.error == f"boom {settings.max_attempts}" and job.finished_at


def test_cancel_while_running_discards_the_result(settings):
    (job_id,) = _enqueue(settings, 1)
    engine = make_engine(settings.database_url)
    c = leases.claim(engine, "w", 60.0)
    factory = session_factory(engine)
    from service.api.jobs import cancel

    with transaction(factory) as session:
        cancel(session, job_id)
    assert not leases.renew(engine, c, "w", 60.0, 0, 1)
    assert not leases.succeed(engine, c, "w", b"late", 1)
    assert _job(settings, job_id).status == "cancelled"


def test_delete_while_running_writes_nothing_back(settings):
    """A running job deleted under its worker: every later write of the worker is fenced
    on the row, so nothing brings the job back, neither a renewal nor a late result."""
    (job_id,) = _enqueue(settings, 1)
    engine = make_engine(settings.database_url)
    c = leases.claim(engine, "w", 60.0)
    from service.api.jobs import delete_job

    with transaction(session_factory(engine)) as session:
        assert delete_job(session, job_id).status == "cancelled"
    assert not leases.renew(engine, c, "w", 60.0, 0, 1)
    assert not leases.succeed(engine, c, "w", b"late", 1)
    assert leases.fail(engine, c, "w", "late", 0.1) == ""
    with transaction(session_factory(engine)) as session:
        assert session.get(Job, job_id) is None


def test_worker_solves_what_the_engine_solves(settings):
    from dea_engine import run
    from service.core.store import unpack

    (job_id,) = _enqueue(settings, 1)
    assert JobWorker(settings, f"w-{uuid.uuid4().hex[:6]}").run_once()
    job = _job(settings, job_id)
    assert job.status == "succeeded"
    assert unpack(job.result_gz) == json.loads(json.dumps(run(SMALL)))  # the engine is deterministic


def test_settings_come_from_the_environment(monkeypatch):
    monkeypatch.setenv("DEA_LEASE_SECONDS", "7.5")
    monkeypatch.setenv("DEA_WORKERS", "3")
    settings = Settings()
    assert settings.lease_seconds == 7.5 and settings.workers == 3


def test_an_idle_worker_looks_less_often_and_at_once_again_after_a_job(tmp_path):
    """The real loop on a real (empty, then not) SQLite queue: the waits double from
    ``poll_seconds`` to ``idle_poll_max_seconds`` while nothing comes, and a job claimed
    brings them back to ``poll_seconds``."""
    settings = fresh_settings("sqlite", tmp_path, poll_seconds=0.02, idle_poll_max_seconds=0.1)
    waits: list[float] = []

    class Recorded(threading.Event):
        def wait(self, timeout=None):
            if threading.current_thread() is not threading.main_thread():  # the heartbeat's
                return super().wait(timeout)
            waits.append(timeout)
            if len(waits) == 5:
                _enqueue(settings, 1)  # work arrives while the worker is idle
            if len(waits) == 8:
                self.set()
            return self.is_set()

    JobWorker(settings).run_forever(Recorded())
    assert waits == [0.02, 0.04, 0.08, 0.1, 0.1, 0.02, 0.04, 0.08], waits


def test_a_worker_is_counted_live_only_once_its_compute_process_has_loaded_the_engine(tmp_path):
    """``/readyz``'s live workers are the recent heartbeats (a real SQLite file). The
    compute process's start is held until the test has looked: no heartbeat before it,
    one soon after. (Before, the heartbeat came first, and the first job sent to a
    service "ready" that way waited for the engine to load, 0.55 s in bench_cohort.)"""
    from service.core.metrics import live_workers

    settings = fresh_settings("sqlite", tmp_path, worker_heartbeat_seconds=0.05, poll_seconds=0.05)
    worker, loading, stop = JobWorker(settings), threading.Event(), threading.Event()
    started = worker.computer.warm_up

    def warm_up():
        assert loading.wait(10), "the test never let the compute process start"
        return started()

    worker.computer.warm_up = warm_up
    runner = threading.Thread(target=worker.run_forever, args=(stop,), daemon=True)
    runner.start()

    def live() -> int:
        with session_factory(make_engine(settings.database_url))() as session:
            return live_workers(session, settings)

    try:
        time.sleep(0.5)  # ten heartbeat periods
        assert live() == 0
        loading.set()
        deadline = time.monotonic() + 30
        while live() == 0 and time.monotonic() < deadline:
            time.sleep(0.05)
        assert live() == 1
    finally:
        loading.set()
        stop.set()
        runner.join(30)


def test_a_client_that_floods_the_queue_does_not_hold_every_worker_while_another_waits(settings):
    """Fair shares (issue 22, finding 4). Client A queues six jobs, then B one, then the
    keyless caller one. *Old*: the claims took A's in order, so B waited for all six.
    Now each claim takes the job of the client with the fewest running, oldest first."""
    factory = session_factory(make_engine(settings.database_url))

    def enqueue(client, count):
        with transaction(factory) as session:
            return [create(session, SMALL, settings, None, client_id=client).id for _ in range(count)]

    a = enqueue("a" * 32, 6)
    b = enqueue("b" * 32, 1)
    keyless = enqueue(None, 1)
    engine = make_engine(settings.database_url)
    order = [leases.claim(engine, f"w{k}", 60.0).job_id for k in range(4)]
    assert order == [a[0], b[0], keyless[0], a[1]]
    # A worker whose lease ran out holds no share: its job is due again, and A's count is 1.
    with transaction(factory) as session:
        session.execute(update(Job).where(Job.id == a[0]).values(lease_expires_at=time.time() - 1))
    assert leases.claim(engine, "w4", 60.0).job_id == a[0]
    # With the others done, the rest of A's jobs run in their order.
    with transaction(factory) as session:
        session.execute(update(Job).where(Job.id.in_(order)).values(status="succeeded"))
    assert [leases.claim(engine, f"x{k}", 60.0).job_id for k in range(4)] == a[2:]
    assert leases.claim(engine, "x5", 60.0) is None


def test_dea_serve_s_api_rings_its_idle_workers_doorbell_so_a_job_is_claimed_at_once(live_server):
    """A real ``dea serve`` whose one worker claims only every 5 s when idle: without the
    doorbell a job queued half a second after the worker last looked waits about 4.5 s
    to be claimed; with it, the API's ring has the worker claim it within a few
    ``LOOK_SECONDS``. A first job makes sure the worker is past its start and has just
    looked (after a job it looks once more at once, then waits 5 s)."""
    import httpx

    server = live_server(workers=1, poll_seconds=5, idle_poll_max_seconds=5)
    with httpx.Client(base_url=server.base, timeout=30) as client:

        def solved(request: dict) -> dict:
            job = client.post("/v1/jobs", json=request).json()
            deadline = time.monotonic() + 20
            while (out := client.get(f"/v1/jobs/{job['id']}").json())["status"] in ("queued", "running"):
                assert time.monotonic() < deadline, out
                time.sleep(0.01)
            assert out["status"] == "succeeded", out
            return out

        solved(SMALL)
        time.sleep(0.5)
        t0 = time.monotonic()
        out = solved(SMALL)
        waited = time.monotonic() - t0
    # the second job's whole round trip (claim, solve, store, polls), far inside the 4.5 s
    # it would wait unrung
    assert waited < 2.0, (waited, out)


def test_the_doorbell_wakes_a_waiting_worker_and_ringing_never_blocks_or_fails():
    """The pipes of ``service.core.doorbell`` on their own: a ring ends a wait at once and
    one wait takes every ring before it; a full pipe (its worker busy) and a gone one (its
    worker killed) drop the byte without blocking or raising; a closed API end silences
    the bell, so that a worker falls back to polling rather than spinning on it."""
    from service.core.doorbell import Bells, Doorbell

    context = multiprocessing.get_context("spawn")
    bells = Bells()
    reader, writer = context.Pipe(duplex=False)
    bells.attach(0, writer)
    doorbell = Doorbell(reader)
    t0 = time.monotonic()
    assert doorbell.wait(0.05) is False and time.monotonic() - t0 >= 0.04  # nothing rang: the whole wait
    for _ in range(3):
        bells.ring()
    t0 = time.monotonic()
    assert doorbell.wait(5.0) is True and time.monotonic() - t0 < 1.0
    assert doorbell.wait(0.01) is False  # the three rings were taken by one wait

    t0 = time.monotonic()
    for _ in range(100_000):  # more than a pipe holds: the rest are dropped, not waited for
        bells.ring()
    assert time.monotonic() - t0 < 30.0
    assert doorbell.wait(0.0) is True and doorbell.wait(0.0) is False

    gone_reader, gone_writer = context.Pipe(duplex=False)
    bells.attach(1, gone_writer)
    gone_reader.close()  # a worker that was killed
    bells.ring()  # BrokenPipeError, swallowed
    assert doorbell.wait(1.0) is True  # the live worker still heard it

    bells.close()  # the API has gone
    assert doorbell.wait(1.0) is False and doorbell.silent
