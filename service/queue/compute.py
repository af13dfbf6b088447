"""The computation, in a child process of the worker, so that a job can be stopped.

A worker hands each job to its compute process: a single-process pool (spawn, one BLAS
thread, inherited from the worker). The worker then waits, and kills the child when the
job exceeds ``DEA_JOB_TIMEOUT_SECONDS``, when its lease is lost, or when it is
cancelled. A computation that runs out of memory, or crashes the interpreter, kills
only the child. In each of these cases the pool is rebuilt before the next job and
the worker goes on. ``DEA_JOB_MEMORY_MB`` caps the child's address space, so that a
job too large for the machine fails with ``MemoryError`` instead of starving the
others. The child returns the packed result (bytes), so little crosses between the
two processes.
"""

from __future__ import annotations

import json
import multiprocessing
import os
import resource
import shutil
import tempfile
import threading
import time
import traceback
from collections.abc import Callable
from concurrent.futures import ProcessPoolExecutor
from concurrent.futures import TimeoutError as FutureTimeout
from concurrent.futures.process import BrokenProcessPool
from pathlib import Path

_progress = None  # in the child: the shared (done, total) counters


class JobTimeout(Exception):
    """The job ran longer than its time limit."""


class ComputeDied(Exception):
    """The compute process died (out of memory, a crash) before it answered."""


class Stopped(Exception):
    """The worker asked the computation to stop (lease lost, job cancelled)."""


def _initialise(progress, memory_mb: int | None, parent: int) -> None:
    global _progress
    _progress = progress

    def watch_parent() -> None:
        # A worker killed with SIGKILL cannot stop its compute process: it stops itself.
        # ``parent`` is the worker's pid as it started us: a worker killed while we were
        # starting must stop us too (our parent would already be "init").
        while os.getppid() == parent:
            time.sleep(1.0)
        os._exit(1)

    threading.Thread(target=watch_parent, daemon=True, name="parent-watch").start()
    if memory_mb:
        limit = memory_mb * 1024 * 1024
        resource.setrlimit(resource.RLIMIT_AS, (limit, limit))
    import dea_engine.api  # noqa: F401 - the engine (numpy, scipy, trimesh) loaded once, not per job


#: How often a study's rows are written for its worker to keep (s): what a retry may
#: have to solve again, at most, beyond them.
CHECKPOINT_SECONDS = 0.5

#: A job whose computation ran out of the memory its process may use.
OUT_OF_MEMORY = (
    "the computation ran out of memory: it needs more than a job may use here (DEA_JOB_MEMORY_MB); "
    "larger elements, fewer frames or a thinner cross-check"
)


def _solve(
    request_gz: bytes,
    resume_gz: bytes | None = None,
    checkpoint_path: str | None = None,
    member: bool = False,
    outcomes: list[dict] | None = None,
) -> tuple[str, object, int, str | None]:
    """In the child: ("ok", result_gz, progress units, outcome) | ("bad_input", message, 0,
    None) | ("error", message, 0, None). A study resumes from the rows in ``resume_gz``
    and writes its rows, as it solves them, to ``checkpoint_path`` (whole, then renamed:
    the worker never reads half a file). A cohort's ``member`` gives what it gives its
    cohort (``member_outcome``, JSON) instead of a packed result; a cohort
    given its members' ``outcomes`` makes its result from them (``cohort_result``) and
    solves nothing."""
    if outcomes is not None:
        return _assemble(request_gz, outcomes)
    kind, payload, units, result = _computed(request_gz, resume_gz, checkpoint_path, member=member)
    if kind != "ok" or not member:
        return kind, payload, units, None
    # A member keeps its outcome alone: packing a typical cycle's whole result took 100 ms,
    # as long as solving it (95 ms), for maps that nobody reads through its cohort.
    return kind, None, units, json.dumps(result)


def _assemble(request_gz: bytes, members: list[dict]) -> tuple[str, object, int, str | None]:
    """A cohort's result from its members' rows, in order (``status``, ``error``,
    ``outcome_json``): a member that succeeded gives its outcome, one that failed its
    error (``_solve``)."""
    from dea_engine.api import cohort_failed, cohort_result
    from service.core.store import pack, unpack

    outcomes = [
        json.loads(row["outcome_json"])
        if row["status"] == "succeeded" and row["outcome_json"]
        else cohort_failed(row["error"] or f"the member's job ended {row['status']}")
        for row in members
    ]
    try:
        return "ok", pack(cohort_result(unpack(request_gz), outcomes)), len(outcomes), None
    except Exception as exc:
        traceback.print_exc()
        return "error", f"the cohort's result could not be made ({exc or 'no message'})", 0, None


def _computed(
    request_gz: bytes, resume_gz: bytes | None, checkpoint_path: str | None, member: bool = False
) -> tuple[str, object, int, dict | None]:
    """``_solve``'s computation: (kind, payload, units) and the result itself when it is
    "ok"; the payload is the packed result. A cohort's ``member`` is solved for its
    outcome alone (``member_outcome``): that is the "result", and there is no payload."""
    from dea_engine import InputError, run
    from dea_engine.api import member_outcome
    from service.core.store import pack, unpack

    def report(done: int, total: int) -> None:
        _progress[0], _progress[1] = done, total

    written = [0.0]  # when the rows were last written

    def checkpoint(rows: list[dict]) -> None:
        # At most every CHECKPOINT_SECONDS: the worker reads it once a lease renewal, and
        # a study of 400 quick variants would otherwise pack its growing rows 400 times.
        if checkpoint_path is not None and time.monotonic() - written[0] >= CHECKPOINT_SECONDS:
            partial = checkpoint_path + ".part"
            Path(partial).write_bytes(pack({"variants": rows}))
            os.replace(partial, checkpoint_path)
            written[0] = time.monotonic()

    resume = None if resume_gz is None else unpack(resume_gz)["variants"]
    try:
        if member:
            result = member_outcome(unpack(request_gz), progress=report)
            return "ok", None, int(_progress[1]) or 1, result
        # arrays: the result's per-element fields packed straight from numpy (``store.pack``)
        result = run(unpack(request_gz), progress=report, resume=resume, checkpoint=checkpoint, arrays=True)
        # Progress units done: what the analysis last reported as its total (a hip's frames
        # and cross-check levels, a study's variants), else its cases.
        units = int(_progress[1]) or len(result.get("cases", ()))
        return "ok", pack(result), units, result
    except InputError as exc:
        return "bad_input", str(exc), 0, None
    except MemoryError:
        return "error", OUT_OF_MEMORY, 0, None
    except Exception as exc:
        # A solver's own failure is told in words, not by its exception's class; the
        # traceback goes to the service's log (this process's stderr).
        traceback.print_exc()
        if "pardiso" in type(exc).__name__.lower() and "-2" in str(exc):  # PARDISO's "not enough memory"
            return "error", OUT_OF_MEMORY, 0, None
        return (
            "error",
            f"the computation failed in the engine ({exc or 'no message'}); the service's log has the details",
            0,
            None,
        )


class Computer:
    """A worker's compute process; ``solve`` blocks until done, timed out, stopped or dead."""

    def __init__(self, memory_mb: int | None = None):
        self.context = multiprocessing.get_context("spawn")
        self.progress = self.context.Array("q", 2, lock=False)
        self.memory_mb = memory_mb
        self._pool: ProcessPoolExecutor | None = None
        self._retired: list[threading.Thread] = []  # the manager threads of killed pools, still ending
        # Where the child writes a study's rows as it solves them (``latest_checkpoint``).
        self.checkpoint_path = Path(tempfile.mkdtemp(prefix="dea-checkpoint-")) / "rows.json.gz"
        self._checkpoint_seen: tuple[int, int] | None = None

    def _ensure(self) -> ProcessPoolExecutor:
        """The pool, its child started and its imports done (a second), so that no job's
        time limit pays for them."""
        if self._pool is None:
            self._pool = ProcessPoolExecutor(
                1,
                mp_context=self.context,
                initializer=_initialise,
                initargs=(self.progress, self.memory_mb, os.getpid()),
            )
            self._pool.submit(int).result()
        return self._pool

    def warm_up(self) -> bool:
        """Start the child now, not with the first job; False when it died while it
        started (stopped with the rest of the service as it loaded the engine, or it
        cannot start at all): the first job then starts one, or fails saying why."""
        try:
            self._ensure()
        except BrokenProcessPool:
            self.kill()
            return False
        return True

    def kill(self) -> None:
        """Kill the child (if any) and drop the pool; the next job starts a new one."""
        pool, self._pool = self._pool, None
        if pool is None:
            return
        for process in list(getattr(pool, "_processes", {}).values()):
            if process.is_alive():
                process.kill()
        manager = getattr(pool, "_executor_manager_thread", None)
        pool.shutdown(wait=False, cancel_futures=True)
        self._retired = [thread for thread in self._retired if thread.is_alive()]
        if manager is not None:
            self._retired.append(manager)

    def close(self, timeout_seconds: float = 5.0) -> None:
        """Kill the child, then wait (at most ``timeout_seconds``) for the pools' manager
        threads to end, as the worker stops. A manager thread ends by closing its wake-up
        pipe, and concurrent.futures' exit hook writes to that pipe: on Python 3.11 the
        two race, and an exit in between printed ``OSError: [Errno 9] Bad file
        descriptor`` with a traceback (seen once in CI, on ``docker restart``). Waiting
        here takes the exit out of the race. A manager thread that never ends (a result
        half-written by a child killed mid-send) is left to ``end_worker_process``."""
        self.kill()
        shutil.rmtree(self.checkpoint_path.parent, ignore_errors=True)
        deadline = time.monotonic() + timeout_seconds
        for thread in self._retired:
            thread.join(max(0.0, deadline - time.monotonic()))
        self._retired = [thread for thread in self._retired if thread.is_alive()]

    def latest_checkpoint(self) -> bytes | None:
        """The rows the running study has written since this was last asked (gzip JSON),
        or None if there are none new."""
        try:
            status = self.checkpoint_path.stat()
            seen = (status.st_mtime_ns, status.st_size)
            if seen == self._checkpoint_seen:
                return None
            data = self.checkpoint_path.read_bytes()
        except FileNotFoundError:
            return None
        self._checkpoint_seen = seen
        return data

    def forget_checkpoint(self) -> None:
        """Offer the rows again at the next ``latest_checkpoint`` (they were not stored)."""
        self._checkpoint_seen = None

    def solve(
        self,
        request_gz: bytes,
        timeout_seconds: float | None,
        should_stop: Callable[[], bool],
        resume_gz: bytes | None = None,
        *,
        member: bool = False,
        outcomes: list[dict] | None = None,
    ) -> tuple[str, object, int, str | None]:
        """Run one job in the child: its outcome, or ``JobTimeout``, ``Stopped``,
        ``ComputeDied``. A study resumes from ``resume_gz`` (an earlier attempt's rows); a
        cohort ``member`` also gives its outcome for its cohort, and a cohort given its
        members' ``outcomes`` makes its result (``_solve``)."""
        self.progress[0] = self.progress[1] = 0
        self.checkpoint_path.unlink(missing_ok=True)
        self._checkpoint_seen = None
        job = (request_gz, resume_gz, str(self.checkpoint_path), member, outcomes)
        try:
            pool = self._ensure()
        except BrokenProcessPool:  # the child cannot even start (e.g. DEA_JOB_MEMORY_MB too small)
            self.kill()
            raise ComputeDied("the computation's process could not start (DEA_JOB_MEMORY_MB too small?)") from None
        try:
            future = pool.submit(_solve, *job)
        except BrokenProcessPool:
            # The child died while idle (killed, or out of memory on the host): a new one
            # takes this job. (Found by benchmarks/chaos_soak.py: the broken pool used to
            # escape, and the worker claimed and dropped every job after it.)
            self.kill()
            try:
                future = self._ensure().submit(_solve, *job)
            except BrokenProcessPool:
                self.kill()
                raise ComputeDied("the computation's process could not start again") from None
        deadline = None if timeout_seconds is None else time.monotonic() + timeout_seconds
        while True:
            try:
                return future.result(timeout=0.05)
            except FutureTimeout:
                if should_stop():
                    self.kill()
                    raise Stopped from None
                if deadline is not None and time.monotonic() > deadline:
                    self.kill()
                    raise JobTimeout(
                        f"exceeded the time limit of {timeout_seconds:g} s (DEA_JOB_TIMEOUT_SECONDS)"
                    ) from None
            except BrokenProcessPool:
                self.kill()
                raise ComputeDied(
                    "the computation's process died before it finished (out of memory, or a crash)"
                ) from None

    def done_total(self) -> tuple[int, int]:
        return int(self.progress[0]), int(self.progress[1])
