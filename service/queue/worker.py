"""Worker processes: claim a job, solve it under a renewed lease, store the result.

A worker is one process (started with ``spawn``, one BLAS thread) that loops: claim
(``service.queue.leases``), solve with ``dea_engine.run`` in its compute process
(``service.queue.compute``: killed on a time limit, a lost lease or a cancellation), and
store the compressed result, or record the failure. While it solves, a thread renews
the lease every third of ``DEA_LEASE_SECONDS`` (at least every second) and reports the
frames done. If a renewal finds the lease gone (expired and taken by another worker, or
the job cancelled), the computation is killed and nothing is written. Another thread
keeps the worker's heartbeat row, which ``/readyz`` counts.
"""

from __future__ import annotations

import logging
import os
import socket
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import TypeVar

from sqlalchemy import Engine, select
from sqlalchemy.dialects import postgresql, sqlite
from sqlalchemy.exc import DBAPIError

from service.core.db import is_sqlite, make_engine
from service.core.doorbell import Doorbell
from service.core.models import Job, Worker
from service.core.settings import Settings
from service.core.store import unpack
from service.queue import leases
from service.queue.compute import ComputeDied, Computer, JobTimeout, Stopped

log = logging.getLogger("dea.worker")
T = TypeVar("T")

#: How long a worker keeps trying to store a finished job's outcome while the database
#: is unreachable or locked, before it leaves the job to be claimed again.
STORE_RETRY_SECONDS = 60.0


def _reason(exc: DBAPIError) -> str:
    """One line for the log: the driver's error class and first line, not a traceback."""
    original = exc.orig if exc.orig is not None else exc
    return f"{type(original).__name__}: {str(original).strip().splitlines()[0] if str(original).strip() else ''}"


@dataclass
class _Lease:
    """What the lease thread and the waiting worker share about the job in hand."""

    lost: bool = False
    finished: threading.Event = field(default_factory=threading.Event)


def heartbeat(engine: Engine, worker_id: str, started: float) -> None:
    """Insert or refresh this worker's row."""
    now = time.time()
    values = {
        "id": worker_id,
        "host": socket.gethostname(),
        "pid": os.getpid(),
        "started_at": started,
        "last_seen": now,
    }
    dialect = sqlite if is_sqlite(str(engine.url)) else postgresql
    statement = (
        dialect.insert(Worker).values(**values).on_conflict_do_update(index_elements=["id"], set_={"last_seen": now})
    )
    with engine.begin() as connection:
        connection.execute(statement)


def members_of(engine: Engine, cohort_id: str) -> list[dict]:
    """A cohort's members as its result needs them, in order: each one's ``status``,
    ``error`` and ``outcome_json`` (small: never a member's result)."""
    statement = (
        select(Job.member_index, Job.status, Job.error, Job.outcome_json)
        .where(Job.parent_id == cohort_id)
        .order_by(Job.member_index)
    )
    with engine.connect() as connection:
        rows = connection.execute(statement).all()
    return [{"status": row.status, "error": row.error, "outcome_json": row.outcome_json} for row in rows]


def idle_wait(last: float, settings: Settings) -> float:
    """The wait after ``last`` seconds found no work either: doubled, from
    ``poll_seconds`` up to ``idle_poll_max_seconds`` (never below ``poll_seconds``)."""
    return max(settings.poll_seconds, min(2.0 * last, settings.idle_poll_max_seconds))


class JobWorker:
    """One worker: ``run_forever`` until ``stop`` is set, or ``run_once`` for one job."""

    def __init__(self, settings: Settings, name: str | None = None, doorbell: Doorbell | None = None):
        self.settings = settings
        self.engine = make_engine(settings.database_url, timeout_seconds=settings.database_timeout_seconds)
        self.id = name or f"{socket.gethostname()}:{os.getpid()}"
        self.started = time.time()
        self.computer = Computer(settings.job_memory_mb)
        self.doorbell = doorbell  # ``dea serve``'s: rung when its API queues work

    def run_forever(self, stop: threading.Event) -> None:
        # The first heartbeat (what ``/readyz`` counts) waits for the compute process to
        # load the engine (about a second): a worker counted live takes a job at once.
        if not self.computer.warm_up() and not stop.is_set():
            log.warning("worker %s: its compute process died while it started; the next job starts one", self.id)
        threading.Thread(target=self._beat, args=(stop,), daemon=True, name="heartbeat").start()
        log.info("worker %s started", self.id)
        wait = self.settings.poll_seconds
        while not stop.is_set():
            try:
                if self.run_once():
                    wait = self.settings.poll_seconds
                else:
                    self._idle(stop, wait)
                    wait = idle_wait(wait, self.settings)
            except DBAPIError as exc:  # the database is away or locked: wait, go on
                log.warning("worker %s: database unavailable (%s); waiting", self.id, _reason(exc))
                stop.wait(1.0)
            except Exception:
                log.exception("worker %s: error outside a job", self.id)
                stop.wait(1.0)
        self.computer.close()
        log.info("worker %s stopped", self.id)

    def _idle(self, stop: threading.Event, seconds: float) -> None:
        """Wait ``seconds`` before the next claim, or until ``stop``; with a doorbell,
        only until it rings (a stop then waits at most ``seconds``, 250 ms by default)."""
        if self.doorbell is None or self.doorbell.silent:
            stop.wait(seconds)
        else:
            self.doorbell.wait(seconds)

    def _beat(self, stop: threading.Event) -> None:
        while not stop.is_set():
            try:
                heartbeat(self.engine, self.id, self.started)
            except DBAPIError as exc:
                log.warning("worker %s: heartbeat failed: database unavailable (%s)", self.id, _reason(exc))
            except Exception:
                log.warning("worker %s: heartbeat failed", self.id, exc_info=True)
            stop.wait(self.settings.worker_heartbeat_seconds)

    def run_once(self) -> bool:
        """Claim and finish one job; False when none was due."""
        claim = leases.claim(self.engine, self.id, self.settings.lease_seconds)
        if claim is None:
            return False
        if claim.attempt > claim.max_attempts:  # its workers kept dying: give up on it
            leases.fail(
                self.engine,
                claim,
                self.id,
                f"abandoned after {claim.max_attempts} attempts whose workers stopped without finishing",
                0.0,
                retry=False,
            )
            log.error("job %s abandoned", claim.job_id, extra=self._fields(claim, "failed"))
            return True
        log.info("job %s claimed, attempt %d", claim.job_id, claim.attempt, extra=self._fields(claim, "running"))
        if claim.checkpoint_gz is not None:
            log.info(
                "job %s resumes from %d variants an earlier attempt solved",
                claim.job_id,
                len(unpack(claim.checkpoint_gz)["variants"]),
                extra=self._fields(claim, "running"),
            )
        lease = _Lease()
        keeper = threading.Thread(target=self._keep_lease, args=(claim, lease), daemon=True, name="lease")
        keeper.start()
        try:
            kind, payload, frames, outcome = self.computer.solve(
                claim.request_gz,
                self.settings.job_timeout_seconds,
                lambda: lease.lost,
                claim.checkpoint_gz,
                member=claim.parent_id is not None,
                outcomes=members_of(self.engine, claim.job_id) if claim.analysis == "hip_cohort" else None,
            )
        except Stopped:
            log.warning(
                "job %s: lease lost or job cancelled at attempt %d; stopped, nothing written",
                claim.job_id,
                claim.attempt,
                extra=self._fields(claim, "stopped"),
            )
            return True
        except (JobTimeout, ComputeDied) as exc:
            kind, payload, frames, outcome = "error", str(exc), 0, None
        finally:
            lease.finished.set()
            keeper.join()
        if kind == "ok":
            if self._until_stored(claim, lambda: leases.succeed(self.engine, claim, self.id, payload, frames, outcome)):
                log.info("job %s succeeded (%d frames)", claim.job_id, frames, extra=self._fields(claim, "succeeded"))
            else:
                log.warning(
                    "job %s: lease lost before the result was stored; discarded",
                    claim.job_id,
                    extra=self._fields(claim, "discarded"),
                )
        elif kind == "bad_input":  # refused at the door normally; if not, retrying cannot help
            bad = f"bad input: {payload}"
            self._until_stored(claim, lambda: leases.fail(self.engine, claim, self.id, bad, 0.0, retry=False))
        else:
            self._keep_checkpoint(claim)  # the rows solved since the last renewal: the retry starts from them
            backoff = self.settings.retry_backoff_seconds
            status = self._until_stored(claim, lambda: leases.fail(self.engine, claim, self.id, str(payload), backoff))
            log.error(
                "job %s attempt %d failed (%s): now %s",
                claim.job_id,
                claim.attempt,
                payload,
                status or "(lease lost)",
                extra=self._fields(claim, status or "lost"),
            )
        return True

    def _until_stored(self, claim: leases.Claim, write: Callable[[], T]) -> T:
        """``write()``, tried again while the database is away, for up to
        ``STORE_RETRY_SECONDS``: a finished computation is not thrown away for an outage.
        Safe to repeat, as every write is fenced by owner and attempt: if a commit went
        through but its answer was lost, the repeat finds the job no longer running and
        changes nothing (it reports the lease lost, and the stored outcome stands). If
        the database stays away, the error propagates, and the job is claimed again
        after its lease."""
        deadline = time.monotonic() + STORE_RETRY_SECONDS
        pause = 0.25
        while True:
            try:
                return write()
            except DBAPIError as exc:
                if time.monotonic() + pause > deadline:
                    raise
                log.warning(
                    "job %s: the database did not take the outcome (%s); trying again in %.2g s",
                    claim.job_id,
                    _reason(exc),
                    pause,
                    extra=self._fields(claim, "storing"),
                )
                time.sleep(pause)
                pause = min(2 * pause, 4.0)

    def _fields(self, claim: leases.Claim, status: str) -> dict:
        return {"job_id": claim.job_id, "worker_id": self.id, "attempt": claim.attempt, "status": status}

    def _keep_checkpoint(self, claim: leases.Claim) -> None:
        """Store the study's rows written since the last time, if any (fenced)."""
        rows = self.computer.latest_checkpoint()
        if rows is None:
            return
        try:
            leases.save_checkpoint(self.engine, claim, self.id, rows)
        except DBAPIError as exc:  # the next renewal, or the next attempt, tries again
            self.computer.forget_checkpoint()
            log.warning("job %s: its checkpoint was not stored (%s)", claim.job_id, _reason(exc))

    def _keep_lease(self, claim: leases.Claim, lease: _Lease) -> None:
        # Renew well inside the lease, and at least every second so that progress shows.
        interval = min(self.settings.lease_seconds / 3.0, 1.0)
        while not lease.finished.wait(interval):
            try:
                done, total = self.computer.done_total()
                if not leases.renew(self.engine, claim, self.id, self.settings.lease_seconds, done, total):
                    lease.lost = True
                    return
                self._keep_checkpoint(claim)
            except DBAPIError as exc:
                log.warning("job %s: lease renewal failed (%s); will retry", claim.job_id, _reason(exc))
            except Exception:
                log.warning("job %s: lease renewal failed; will retry", claim.job_id, exc_info=True)
