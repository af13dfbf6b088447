"""Processes: ``dea serve`` (migrate, N workers, the API) and ``dea worker`` (workers only).

Workers are separate processes started with ``spawn`` (a fresh interpreter: no state
copied from the API process) with one BLAS thread each, so that N workers use N cores.
``dea serve`` supervises its workers: one that dies is started again.
"""

from __future__ import annotations

import logging
import multiprocessing
import os
import signal
import threading
import time
from contextlib import asynccontextmanager, contextmanager

from sqlalchemy import func, select

from service.core.doorbell import Bells, Doorbell
from service.core.models import ApiKey
from service.core.settings import Settings

log = logging.getLogger("dea.serve")
ONE_THREAD = {"OPENBLAS_NUM_THREADS": "1", "OMP_NUM_THREADS": "1", "MKL_NUM_THREADS": "1"}


def _worker_process(settings_json: str, name: str, parent: int, doorbell=None) -> None:  # runs in the child
    from service.core.logs import configure
    from service.queue.worker import JobWorker

    settings = Settings.model_validate_json(settings_json)
    configure(settings.log_format)
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # the parent stops us with SIGTERM
    stopping = threading.Event()
    signal.signal(signal.SIGTERM, lambda *_: stopping.set())

    def watch_parent() -> None:
        # A worker must not outlive the process that supervises it (killed without a
        # chance to stop us): when we are re-parented, stop. ``parent`` is the
        # supervisor's pid as it started us, not our parent now: a supervisor that died
        # while we were starting would otherwise be "init", and we would never stop
        # (found by benchmarks/chaos_soak.py: orphaned workers went on claiming jobs).
        while os.getppid() == parent and not stopping.wait(1.0):
            pass
        stopping.set()

    threading.Thread(target=watch_parent, daemon=True, name="parent-watch").start()
    JobWorker(settings, name, None if doorbell is None else Doorbell(doorbell)).run_forever(stopping)
    end_worker_process()


def end_worker_process(grace_seconds: float = 10.0) -> None:
    """Arm a watchdog as a worker process's work ends: the interpreter then exits as usual
    (its exit hooks release what multiprocessing registered), and if those hooks have
    not let it go within ``grace_seconds``, the watchdog ends it with ``os._exit``.
    concurrent.futures joins its executor's manager thread at exit, and that thread
    blocks for ever reading a result that a compute process SIGKILLed mid-send left
    half-written (the worker holds both ends of that pipe, so no EOF comes). Found by
    benchmarks/chaos_soak.py in CI: a stopped worker, orphaned, never exited."""
    watchdog = threading.Timer(grace_seconds, os._exit, args=(0,))
    watchdog.daemon = True  # it must not hold the exit it guards
    watchdog.start()


@contextmanager
def _interrupts_ignored():
    """SIGINT ignored while a worker is started from the main thread: an ignored signal
    stays ignored through fork and exec (a blocked one does not: the spawn unblocks
    every signal), so a Ctrl-C (sent to the whole process group) that comes while the
    child is still importing is no KeyboardInterrupt traceback there. The worker ignores
    SIGINT anyway (the supervisor stops it with SIGTERM). A restart, from the supervisor's
    thread, cannot change a signal's handler: it starts as before."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    previous = signal.signal(signal.SIGINT, signal.SIG_IGN)
    try:
        yield
    finally:
        signal.signal(signal.SIGINT, previous)


@contextmanager
def _one_blas_thread():
    saved = {k: os.environ.get(k) for k in ONE_THREAD}
    os.environ.update(ONE_THREAD)
    try:
        yield
    finally:
        for key, value in saved.items():
            if value is None:
                os.environ.pop(key, None)
            else:
                os.environ[key] = value


class WorkerPool:
    """N worker processes, restarted if they die, stopped together with SIGTERM.

    Stopping is by signal, not by a shared ``multiprocessing.Event``: that event's
    ``set`` waits for every process sleeping on it to wake, and a child that died while
    waiting never does, so ``set`` would hang for ever."""

    def __init__(self, settings: Settings, count: int, prefix: str, doorbell: bool = False):
        self.context = multiprocessing.get_context("spawn")
        self.settings_json = settings.model_dump_json()
        self.prefix = prefix
        # ``doorbell``: a pipe to each worker, which ``ring`` (the API) uses when it queues work
        self.bells = Bells() if doorbell else None
        self.closing = threading.Event()
        self.processes = [self._start(k) for k in range(count)]

    def ring(self) -> None:
        """Wake the idle workers: there is work (``service.core.doorbell``)."""
        if self.bells is not None:
            self.bells.ring()

    def _start(self, k: int):
        name = f"{self.prefix}:{os.getpid()}:{k}"
        reader, writer = self.context.Pipe(duplex=False) if self.bells is not None else (None, None)
        with _one_blas_thread(), _interrupts_ignored():
            process = self.context.Process(
                target=_worker_process,
                args=(self.settings_json, name, os.getpid(), reader),
                name=f"dea-worker-{k}",
                daemon=False,
            )
            process.start()
        if reader is not None and writer is not None and self.bells is not None:
            reader.close()  # the child has its own copy now
            self.bells.attach(k, writer)
        return process

    def supervise(self, every_seconds: float = 1.0) -> None:
        """Restart any worker that died (in a background thread)."""

        def watch():
            while not self.closing.wait(every_seconds):
                for k, process in enumerate(self.processes):
                    if not process.is_alive() and not self.closing.is_set():
                        log.warning(
                            "worker %d (pid %s) died with %s; starting it again", k, process.pid, process.exitcode
                        )
                        self.processes[k] = self._start(k)

        threading.Thread(target=watch, daemon=True, name="supervisor").start()

    def close(self, timeout: float = 10.0) -> None:
        """SIGTERM every worker (it stops after its current step), wait, then SIGKILL."""
        if self.closing.is_set():
            return
        self.closing.set()
        for process in self.processes:
            if process.is_alive():
                process.terminate()
        deadline = time.monotonic() + timeout
        for process in self.processes:
            process.join(max(0.0, deadline - time.monotonic()))
            if process.is_alive():
                log.warning("worker pid %s did not stop in %.0f s: killing it", process.pid, timeout)
                process.kill()
                process.join(2.0)
        if self.bells is not None:
            self.bells.close()


def serve(settings: Settings) -> None:
    """Migrate, start ``settings.workers`` workers, and run the API until interrupted."""
    import uvicorn

    from service.api.app import create_app
    from service.api.connections import raise_open_file_limit, uvicorn_config
    from service.core.migrate import upgrade

    upgrade(settings)
    check_binding(settings)
    pool = WorkerPool(settings, settings.workers, "serve", doorbell=True)
    pool.supervise()
    app = create_app(settings)
    app.state.doorbell = pool  # the API rings its own workers when it queues work (service.core.doorbell)
    inner = app.router.lifespan_context

    @asynccontextmanager
    async def lifespan(application):
        # Uvicorn re-raises SIGTERM after its graceful shutdown, so the `finally` below
        # does not run then: the workers are stopped here, as the app shuts down.
        async with inner(application) as state:
            yield state
        pool.close()

    app.router.lifespan_context = lifespan
    try:
        log.info(
            "serving on http://%s:%d with %d workers, database %s",
            settings.host,
            settings.port,
            settings.workers,
            _redacted(settings.database_url),
        )
        raise_open_file_limit()
        uvicorn.Server(uvicorn_config(app, settings)).run()
    finally:
        pool.close()


class RefusedToStart(SystemExit):
    pass


def check_binding(settings: Settings) -> None:
    """Who may call, said at start. Keyless mode is explicit (``DEA_AUTH_MODE=keyless``),
    loopback only, and only on a database where no key was ever created: otherwise
    ``dea serve`` refuses to start. In keys mode with no active key it starts, and every
    ``/v1`` request is 401 until an operator creates one."""
    from service.api.auth import LOOPBACK_HOSTS, any_key_ever
    from service.core.db import make_engine, session_factory

    engine = make_engine(settings.database_url)
    try:
        with session_factory(engine)() as session:
            ever = any_key_ever(session)
            active = session.scalar(select(func.count()).select_from(ApiKey).where(ApiKey.revoked_at.is_(None)))
    finally:
        engine.dispose()
    if settings.auth_mode == "keys":
        if active:
            log.info("API keys are configured: every /v1 request needs one")
        else:
            log.warning(
                "no API key is active: every /v1 request will be refused (401) until one is created with "
                "`dea keys create NAME`; for a keyless service on this machine only, set DEA_AUTH_MODE=keyless"
            )
        return
    if settings.host not in LOOPBACK_HOSTS:
        raise RefusedToStart(
            f"dea: refusing to serve on {settings.host} without keys (DEA_AUTH_MODE=keyless): anyone who can "
            "reach it could read every job. Bind 127.0.0.1, or use keys: `dea keys create NAME`."
        )
    if ever:
        raise RefusedToStart(
            "dea: refusing keyless mode (DEA_AUTH_MODE=keyless): API keys were created in this database, "
            "so its service needs keys. Unset DEA_AUTH_MODE."
        )
    log.warning("keyless mode (DEA_AUTH_MODE=keyless): no key needed, serving loopback (%s) only", settings.host)


def workers(settings: Settings, concurrency: int) -> None:
    """Run ``concurrency`` workers against the database until SIGTERM or Ctrl-C."""
    pool = WorkerPool(settings, concurrency, "worker")
    pool.supervise()
    stop = threading.Event()
    signal.signal(signal.SIGTERM, lambda *_: stop.set())
    try:
        while not stop.wait(0.5):
            pass
    except KeyboardInterrupt:
        pass
    finally:
        pool.close()


def _redacted(url: str) -> str:
    from sqlalchemy.engine import make_url

    return make_url(url).render_as_string(hide_password=True)
