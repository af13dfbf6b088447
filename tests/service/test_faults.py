"""Faults survived with real processes on SQLite and PostgreSQL: a worker killed with
SIGKILL in the middle of a job, the whole service killed and started again, a job over
its time or memory limit, and the PostgreSQL server going away and coming back."""

import contextlib
import os
import signal
import subprocess
import time
from pathlib import Path

import httpx
import pytest
from sqlalchemy import create_engine, text
from sqlalchemy.engine import make_url

from tests.service.conftest import POSTGRES_URL, reset_postgres
from tests.service.live import LiveServer
from tests.service.tcp_proxy import ProxyProcess

#: About 400,000 elements: a job of a second or two, long enough to be caught running.
SLOW = {
    "analysis": "hip_contact",
    "geometry": {"kind": "spherical_cap", "radius_mm": 25.0, "axis": [0, 1, 0], "half_angle_deg": 90},
    "mesh": {"element_area_mm2": 0.01},
    "loads": {"cases": [{"label": "axial", "force_n": [0, 2000, 0]}]},
}
QUICK = {**SLOW, "mesh": {"element_area_mm2": 4.0}}
#: SLOW is over the service's default limits (DEA_MAX_ELEMENTS 100,000, a 1 GB compute
#: process): these tests raise them, as an operator of a larger machine would.
ROOMY = {"max_elements": 500_000, "job_memory_mb": 4096}


def _database(kind: str, tmp_path: Path) -> str:
    if kind == "sqlite":
        return f"sqlite:///{tmp_path / 'dea.sqlite3'}"
    reset_postgres(POSTGRES_URL)
    return POSTGRES_URL


def _start(live_server, url: str, lease: float, port: int | None = None) -> LiveServer:
    """`dea serve` through the ``live_server`` fixture: stopped at the end whatever happens."""
    return live_server(url, port=port, lease_seconds=lease, worker_heartbeat_seconds=0.5, **ROOMY)


def _owner_pid(url: str, job_id: str) -> int:
    engine = create_engine(url)
    try:
        with engine.connect() as connection:
            return connection.execute(
                text("SELECT w.pid FROM jobs j JOIN workers w ON w.id = j.lease_owner WHERE j.id = :id"), {"id": job_id}
            ).scalar_one()
    finally:
        engine.dispose()


def _computing(worker_pid: int) -> list[int]:
    """The compute processes of a worker (its children)."""
    done = subprocess.run(["pgrep", "-P", str(worker_pid)], capture_output=True, text=True)
    return [int(pid) for pid in done.stdout.split()]


def _wait(base: str, job_id: str, wanted: set[str], timeout: float = 120.0) -> dict:
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        job = httpx.get(f"{base}/v1/jobs/{job_id}", timeout=5).json()
        if job["status"] in wanted:
            return job
        time.sleep(0.01)
    raise AssertionError(f"job {job_id} never reached {wanted}: {job}")


# PostgreSQL's run is a soak (11 s): its lease and reclaim are also under test_queue.py and the chaos soak.
@pytest.mark.parametrize("kind", ["sqlite", pytest.param("postgresql", marks=pytest.mark.soak)])
def test_worker_killed_mid_job_is_replaced_and_the_job_finishes_once(kind, tmp_path, live_server):
    url = _database(kind, tmp_path)
    server = _start(live_server, url, lease=2.0)
    base = server.base
    job_id = httpx.post(f"{base}/v1/jobs", json=SLOW, timeout=60).json()["id"]
    _wait(base, job_id, {"running"})
    victim = _owner_pid(url, job_id)
    computing = _computing(victim)
    os.kill(victim, signal.SIGSTOP)  # hold it mid-job...
    os.kill(victim, signal.SIGKILL)  # ...and kill it there
    job = _wait(base, job_id, {"succeeded", "failed"})
    assert job["status"] == "succeeded" and job["attempts"] == 2  # claimed again after the lease, once
    result = httpx.get(f"{base}/v1/jobs/{job_id}/result", timeout=60).json()
    assert len(result["cases"][0]["pressure_mpa"]) == result["geometry"]["elements"] > 300_000  # whole
    assert result["cases"][0]["force_balance_error_n"] < 1e-6 * 2000
    for _ in range(100):  # `dea serve` restarted the dead worker
        if httpx.get(f"{base}/readyz").json()["live_workers"] >= 2 and not Path(f"/proc/{victim}").exists():
            break
        time.sleep(0.1)
    log = (tmp_path / "serve.log").read_text()
    assert "died" in log and "starting it again" in log
    for _ in range(50):  # the dead worker's compute process stops by itself, too
        if not any(Path(f"/proc/{pid}").exists() for pid in computing):
            break
        time.sleep(0.1)
    assert computing and not any(Path(f"/proc/{pid}").exists() for pid in computing)


# A soak on both databases (20-26 s each: the lease and a restart); a worker killed mid-job
# (below) stays in the quick suite.
@pytest.mark.soak
@pytest.mark.parametrize("kind", ["sqlite", "postgresql"])
def test_everything_killed_and_restarted_finishes_every_job(kind, tmp_path, live_server):
    url = _database(kind, tmp_path)
    server = _start(live_server, url, lease=2.0)
    base = server.base
    ids = [httpx.post(f"{base}/v1/jobs", json=SLOW, timeout=60).json()["id"] for _ in range(2)]
    _wait(base, ids[0], {"running"})
    # Held (SIGSTOP) so that it is surely still running when everything dies, however
    # long the 20 queued jobs take to submit on a loaded machine.
    held = _computing(_owner_pid(url, ids[0]))
    assert held, "the worker has no compute process"
    for pid in held:
        os.kill(pid, signal.SIGSTOP)
    ids += [httpx.post(f"{base}/v1/jobs", json=QUICK, timeout=60).json()["id"] for _ in range(20)]
    server.kill()  # the API and every worker, with no chance to clean up
    for pid in held:  # a compute process outside the group would stay stopped for ever
        with contextlib.suppress(ProcessLookupError):
            os.kill(pid, signal.SIGKILL)
    time.sleep(0.5)
    server = _start(live_server, url, lease=2.0, port=server.port)
    jobs = [_wait(base, job_id, {"succeeded", "failed", "cancelled"}) for job_id in ids]
    assert [j["status"] for j in jobs] == ["succeeded"] * len(ids)
    assert jobs[0]["attempts"] == 2  # the one that was running when everything died


@pytest.mark.parametrize("kind", ["sqlite", "postgresql"])
def test_a_running_job_deleted_stops_its_computation_and_comes_back_never(kind, tmp_path, live_server):
    """DELETE under a real worker: the job is 404 at once, the worker kills its compute
    process at its next renewal and writes nothing, and goes on with the next job. The
    compute process is held (SIGSTOP) so that the job is surely still running."""
    url = _database(kind, tmp_path)
    server = _start(live_server, url, lease=2.0)
    base = server.base
    doomed = httpx.post(f"{base}/v1/jobs", json=SLOW, timeout=60).json()["id"]
    _wait(base, doomed, {"running"})
    computing = _computing(_owner_pid(url, doomed))
    assert computing, "the worker has no compute process"
    for pid in computing:
        os.kill(pid, signal.SIGSTOP)
    ended = httpx.delete(f"{base}/v1/jobs/{doomed}", timeout=30)
    assert ended.status_code == 200 and ended.json()["status"] == "cancelled"
    assert httpx.get(f"{base}/v1/jobs/{doomed}", timeout=5).status_code == 404
    stopped = f"job {doomed}: lease lost or job cancelled at attempt 1; stopped, nothing written"
    deadline = time.monotonic() + 30
    while stopped not in (tmp_path / "serve.log").read_text():
        assert time.monotonic() < deadline, "the worker never stopped the deleted job"
        time.sleep(0.1)
    deadline = time.monotonic() + 10
    while any(Path(f"/proc/{pid}").exists() for pid in computing):  # killed, not left stopped
        assert time.monotonic() < deadline, "the held compute process was left behind"
        time.sleep(0.1)
    after = [httpx.post(f"{base}/v1/jobs", json=QUICK, timeout=60).json()["id"] for _ in range(3)]
    assert [_wait(base, job_id, {"succeeded", "failed"})["status"] for job_id in after] == ["succeeded"] * 3
    engine = create_engine(url)
    try:
        with engine.connect() as connection:
            left = set(connection.execute(text("SELECT id FROM jobs")).scalars())
    finally:
        engine.dispose()
    assert left == set(after)  # nothing of the deleted job came back


def _enqueue(settings, request) -> str:
    from service.api.jobs import create
    from service.core.db import make_engine, session_factory, transaction

    with transaction(session_factory(make_engine(settings.database_url))) as session:
        job = create(session, request, settings, None)
        return job.id


def _job(settings, job_id):
    from service.core.db import make_engine, session_factory
    from service.core.models import Job

    with session_factory(make_engine(settings.database_url))() as session:
        return session.get(Job, job_id)


def test_a_computation_that_raises_fails_after_its_retries_and_the_worker_goes_on(backend, tmp_path):
    """A stored request the compute process cannot read (corrupted at rest): the
    computation raises, each attempt fails, the job ends failed with the reason, and the
    next job succeeds on the same worker."""
    from sqlalchemy import update

    from service.core.db import make_engine
    from service.core.models import Job
    from service.queue.worker import JobWorker
    from tests.service.conftest import fresh_settings

    settings = fresh_settings(backend, tmp_path, retry_backoff_seconds=0.0, **ROOMY)
    broken, quick = _enqueue(settings, QUICK), _enqueue(settings, QUICK)
    engine = make_engine(settings.database_url)
    with engine.begin() as connection:
        connection.execute(update(Job).where(Job.id == broken).values(request_gz=b"not gzip at all"))
    engine.dispose()
    worker = JobWorker(settings, "w")
    try:
        while worker.run_once():
            pass
        job = _job(settings, broken)
        assert job.status == "failed" and job.attempts == settings.max_attempts == 3
        assert job.error.startswith("the computation failed in the engine (Not a gzipped file"), job.error
        assert "BadGzipFile" not in job.error  # told in words, not by its exception's class
        assert _job(settings, quick).status == "succeeded"
    finally:
        worker.computer.kill()


# PostgreSQL's run is a soak (10-16 s); SQLite's stays in the quick suite.
@pytest.mark.parametrize("backend", ["sqlite", pytest.param("postgresql", marks=pytest.mark.soak)], indirect=True)
def test_time_limit_fails_the_job_after_its_retries_and_the_worker_goes_on(backend, tmp_path):
    from service.queue.worker import JobWorker
    from tests.service.conftest import fresh_settings

    settings = fresh_settings(backend, tmp_path, retry_backoff_seconds=0.0, **ROOMY)
    slow, quick = _enqueue(settings, SLOW), _enqueue(settings, QUICK)
    # Queued under a roomier limit (the door refuses what its estimate says cannot fit the
    # 0.3 s): a job that outruns its limit all the same, as on a slower machine.
    settings = settings.model_copy(update={"job_timeout_seconds": 0.3})
    worker = JobWorker(settings, "w")
    try:
        while worker.run_once():  # drain the queue: the retries and the other job
            pass
        job = _job(settings, slow)
        assert job.status == "failed" and job.attempts == settings.max_attempts
        assert "exceeded the time limit of 0.3 s" in job.error
        assert _job(settings, quick).status == "succeeded"  # the compute process was rebuilt: it ran
    finally:
        worker.computer.kill()


def test_a_compute_process_killed_while_idle_is_replaced_for_the_next_job(backend, tmp_path):
    """Found by benchmarks/chaos_soak.py: a compute process that died between jobs left
    its pool broken, `submit` raised out of the worker's loop, and the worker then
    claimed every job and dropped it until its lease expired (7 and 9 attempts seen).
    Now the next job gets a new compute process and succeeds at its first attempt."""
    from service.queue.worker import JobWorker
    from tests.service.conftest import fresh_settings

    settings = fresh_settings(backend, tmp_path, retry_backoff_seconds=0.0)
    worker = JobWorker(settings, "w")
    try:
        worker.computer.warm_up()
        (child,) = worker.computer._pool._processes.values()
        os.kill(child.pid, signal.SIGKILL)
        child.join(10)
        time.sleep(0.5)  # the pool's manager thread marks it broken
        quick = _enqueue(settings, QUICK)
        assert worker.run_once()
        job = _job(settings, quick)
        assert job.status == "succeeded" and job.attempts == 1, (job.status, job.attempts, job.error)
    finally:
        worker.computer.kill()


def test_a_stopped_worker_waits_for_its_compute_pools_to_end_before_it_exits(tmp_path):
    """Found by the image test in CI, on `docker restart`: a worker that stopped printed
    `OSError: [Errno 9] Bad file descriptor` and a traceback at exit. Its killed pool's
    manager thread was still ending, closing its wake-up pipe, as the interpreter's exit
    hook wrote to that pipe (Python 3.11). A stopped worker now waits for every pool it
    killed to end, the last one included, before it returns."""
    import threading

    from service.queue.worker import JobWorker
    from tests.service.conftest import fresh_settings

    settings = fresh_settings("sqlite", tmp_path, retry_backoff_seconds=0.0)
    worker = JobWorker(settings, "w")
    try:
        for stopped_mid_job in (True, False):
            job_id = _enqueue(settings, QUICK)
            assert worker.run_once() and _job(settings, job_id).status == "succeeded"
            manager = worker.computer._pool._executor_manager_thread
            if stopped_mid_job:  # a stop mid-job kills the pool first, then the loop ends
                worker.computer.kill()
                worker.computer.close()
            else:  # a stop between jobs: what a SIGTERM to an idle worker leads to
                stop = threading.Event()
                stop.set()
                worker.run_forever(stop)
            assert not manager.is_alive(), f"stopped mid-job: {stopped_mid_job}"
    finally:
        worker.computer.kill()


def test_out_of_memory_fails_the_job_and_the_worker_goes_on(backend, tmp_path):
    from service.queue.worker import JobWorker
    from tests.service.conftest import fresh_settings

    # 500 MB of address space: the small job fits, the 400,000-element one does not.
    settings = fresh_settings(
        backend, tmp_path, **ROOMY | {"job_memory_mb": 500}, retry_backoff_seconds=0.0, max_attempts=2
    )
    big, small = _enqueue(settings, SLOW), _enqueue(settings, QUICK)
    worker = JobWorker(settings, "w")
    try:
        while worker.run_once():
            pass
        job = _job(settings, big)
        assert job.status == "failed" and job.attempts == settings.max_attempts
        assert "ran out of memory" in job.error or "process died" in job.error, job.error
        assert "MemoryError" not in job.error  # told in words, not by its exception's class
        assert _job(settings, small).status == "succeeded"
    finally:
        worker.computer.kill()


def test_a_compute_process_that_dies_while_it_starts_does_not_kill_its_worker(tmp_path):
    """Found by the JSON-log test (1 run in about 50): a worker stopped while its compute
    process was still loading the engine died with a BrokenProcessPool traceback, and a
    compute process that cannot start at all (DEA_JOB_MEMORY_MB at its least, 256 MB,
    is under the ~350 MB of address space the engine's imports take) crashed its worker
    at every start. Now the worker goes on, and the job fails saying why."""
    import threading

    from service.queue.worker import JobWorker
    from tests.service.conftest import fresh_settings

    settings = fresh_settings("sqlite", tmp_path, job_memory_mb=256, retry_backoff_seconds=0.0, max_attempts=1)
    job_id = _enqueue(settings, QUICK)
    worker = JobWorker(settings, "w")
    stop = threading.Event()
    crashed: list[BaseException] = []

    def work():
        try:
            worker.run_forever(stop)
        except BaseException as exc:  # what the old code did
            crashed.append(exc)

    thread = threading.Thread(target=work)
    thread.start()
    try:
        deadline = time.monotonic() + 60
        while _job(settings, job_id).status in ("queued", "running") and not crashed:
            assert time.monotonic() < deadline, "the job never ended"
            time.sleep(0.1)
        assert not crashed, crashed
        job = _job(settings, job_id)
        assert job.status == "failed" and "could not start" in job.error, job.error
        assert thread.is_alive()  # the worker goes on
    finally:
        stop.set()
        thread.join(30)
        worker.computer.kill()


@pytest.mark.soak  # 25 s of a database proxy going down and coming back
def test_postgresql_going_away_gives_503s_and_everything_recovers_by_itself(tmp_path, live_server):
    """The database server unreachable for a few seconds, while a job computes: requests
    answer 503 problems and write nothing, the worker keeps its finished result and stores
    it when the server is back, and every job then finishes once, with no restart."""
    reset_postgres(POSTGRES_URL)
    proxy = ProxyProcess(make_url(POSTGRES_URL).port or 5432)
    url = make_url(POSTGRES_URL).set(port=proxy.port).render_as_string(hide_password=False)
    server = _start(live_server, url, lease=30.0)
    base = server.base  # a lease that outlasts the outage
    try:
        slow = httpx.post(f"{base}/v1/jobs", json=SLOW, timeout=60).json()["id"]
        quick = [httpx.post(f"{base}/v1/jobs", json=QUICK, timeout=60).json()["id"] for _ in range(5)]
        _wait(base, slow, {"running"})
        proxy.cut()
        refused = [
            httpx.get(f"{base}/v1/jobs/{slow}", timeout=60),
            httpx.post(f"{base}/v1/jobs", json=QUICK, timeout=60),
            httpx.get(f"{base}/v1/jobs", timeout=60),
        ]
        for response in refused:
            assert response.status_code == 503, response.text
            assert response.headers["content-type"] == "application/problem+json"
            assert response.headers["retry-after"] == "2"
            assert response.json()["title"] == "Database unavailable"
        assert httpx.get(f"{base}/readyz", timeout=60).status_code == 503
        # The outage lasts until the slow job has finished computing and its worker has
        # found the database away (however long the job takes on this machine).
        waiting = f"job {slow}: the database did not take the outcome (OperationalError"
        deadline = time.monotonic() + 120
        while waiting not in (tmp_path / "serve.log").read_text() and time.monotonic() < deadline:
            time.sleep(0.2)
        time.sleep(1.0)  # and it tries again at least once more while the database is away
        proxy.restore()

        jobs = [_wait(base, job_id, {"succeeded", "failed", "cancelled"}) for job_id in [slow, *quick]]
        assert [j["status"] for j in jobs] == ["succeeded"] * 6
        assert jobs[0]["attempts"] == 1  # computed once: the result waited for the database
        listed = httpx.get(f"{base}/v1/jobs", params={"limit": 100}, timeout=60).json()
        assert len(listed["items"]) == 6  # the POST refused during the outage wrote nothing
        result = httpx.get(f"{base}/v1/jobs/{slow}/result", timeout=60).json()
        assert len(result["cases"][0]["pressure_mpa"]) == result["geometry"]["elements"] > 300_000
        assert result["cases"][0]["force_balance_error_n"] < 1e-6 * 2000
        log = (tmp_path / "serve.log").read_text()
        assert waiting in log
        assert "died" not in log  # no process had to be restarted
        for _ in range(100):  # both workers' heartbeats are back
            ready = httpx.get(f"{base}/readyz", timeout=10).json()
            if ready["live_workers"] == 2:
                break
            time.sleep(0.1)
        assert ready == {
            "status": "ready",
            "database": True,
            "migrations_at_head": True,
            "live_workers": 2,
            "auth": "keyless",
        }
    finally:
        server.stop()  # before the proxy goes: the server's workers are its clients
        proxy.close()


def _a_dead_pid() -> int:
    done = subprocess.Popen(["true"])
    done.wait()
    return done.pid


def test_a_worker_whose_supervisor_died_while_it_started_stops(tmp_path):
    """Found by benchmarks/chaos_soak.py: a worker whose `dea serve` died while the
    worker was starting took "init" for its supervisor and never stopped (orphans were
    seen claiming jobs for 49 minutes). Given a supervisor that is already gone, it stops."""
    import multiprocessing

    from service.serve import _worker_process
    from tests.service.conftest import fresh_settings

    settings = fresh_settings("sqlite", tmp_path)
    worker = multiprocessing.get_context("spawn").Process(
        target=_worker_process, args=(settings.model_dump_json(), "orphan", _a_dead_pid())
    )
    worker.start()
    worker.join(30)
    assert worker.exitcode is not None, "the orphaned worker is still running"
    if worker.is_alive():
        worker.kill()


def _initialise_then_wait(progress, parent: int) -> None:  # runs in the child
    from service.queue.compute import _initialise

    try:
        _initialise(progress, None, parent)
    except Exception:
        os._exit(3)  # not the watch's exit code (1)
    time.sleep(60)  # as an idle compute process waits for work: only the watch ends it


def test_a_compute_process_whose_worker_died_while_it_started_stops():
    """The same race one level down: a compute process (its pool's initializer) given a
    worker that is already gone stops itself."""
    import multiprocessing

    context = multiprocessing.get_context("spawn")
    progress = context.Array("q", 2, lock=False)
    child = context.Process(target=_initialise_then_wait, args=(progress, _a_dead_pid()))
    child.start()
    child.join(30)
    try:
        assert child.exitcode == 1, f"the orphaned compute process is still running ({child.exitcode})"
    finally:
        if child.is_alive():
            child.kill()


def _hangs_at_exit(end: bool) -> None:  # runs in a spawned child
    import threading

    # As concurrent.futures does at exit: join a manager thread, here one that never ends
    # (in CI, one blocked reading a result that a SIGKILLed compute process half wrote).
    threading._register_atexit(lambda: time.sleep(3600))
    if end:
        from service.serve import end_worker_process

        end_worker_process(grace_seconds=1.0)


def test_a_stopped_worker_exits_whatever_its_exit_hooks_wait_for():
    """Found by the chaos soak in CI: an orphaned worker, stopped, hung for ever in the
    interpreter's exit. A worker's end now arms a watchdog that ends it if its exit hangs."""
    import multiprocessing

    context = multiprocessing.get_context("spawn")
    plain = context.Process(target=_hangs_at_exit, args=(False,))
    plain.start()
    plain.join(5)
    assert plain.is_alive(), "the exit hook should hold a process that returns normally"
    plain.kill()
    plain.join(10)
    ended = context.Process(target=_hangs_at_exit, args=(True,))
    ended.start()
    ended.join(30)
    assert not ended.is_alive() and ended.exitcode == 0
