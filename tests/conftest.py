"""The suite's processes and apps run keyless (``DEA_AUTH_MODE=keyless``, loopback only)
unless a test says otherwise: the service's default is ``keys``, and the tests of keys
set it, or create a key, which ends keyless mode for that database.

Under pytest-xdist (``-n 2`` or ``-n 3`` with ``--dist loadfile``: a test file to a
process) two things keep both cores busy and no more than busy:

- each process, and every server it starts, runs one BLAS and MKL thread (as the
  service's own workers do): two processes of two spinning threads each on two cores
  spent 7 % more CPU for the same tests (6 min 40 s against 6 min 13 s of user time for
  the quick suite here, one run each);
- the files that take longest go first (``LONGEST_FIRST``), so that neither process is
  handed a long file at the end while the other has nothing left. Its effect was within
  the noise here (the quick suite 244.2 s with it, 243.5 s without, one run each): it
  guards the order rather than speeding up today's.
"""

import os

import pytest

os.environ.setdefault("DEA_AUTH_MODE", "keyless")

#: Test files by the time they take, longest first. In `.ci/run` on 2026-12-21 (31 min 21 s,
#: 528 tests) the chaos soak (two passes of about five minutes) still ran alone at the end,
#: while the other process had nothing left: it goes first now, then the other soak files
#: (minutes each), then the rest by their seconds in that day's quick suite (``-n 3``,
#: ``benchmarks/suite_times.py``), the soak tests moved there in issue 23 added.
LONGEST_FIRST = (
    "tests/service/test_chaos.py",
    "tests/service/test_image.py",
    "tests/test_layer.py",  # its h = 20 mm FE alone takes about 4 minutes
    "tests/service/test_load.py",
    "tests/service/test_faults.py",  # 93 s quick, and about 60 s of soak
    "tests/test_continuum.py",  # 51 s quick, and about 110 s of soak
    "tests/service/test_fuzz.py",  # 21 s quick, and 45-95 s twice in soak
    "tests/service/test_end_to_end.py",  # 72
    "tests/service/test_bounds.py",  # 55 s of soak
    "tests/service/test_compose.py",  # 40 s of soak
    "tests/service/test_scale.py",
    "tests/service/test_operations.py",  # 43
    "tests/test_cli.py",  # 40
    "tests/service/test_viewer.py",  # 38
    "tests/service/test_queue.py",  # 38
    "tests/service/test_security.py",
)


def pytest_configure(config):
    if getattr(config.option, "numprocesses", None):  # the controller, before it starts the processes
        for name in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
            os.environ.setdefault(name, "1")


@pytest.hookimpl(trylast=True)
def pytest_collection_modifyitems(config, items):
    rank = {path: k for k, path in enumerate(LONGEST_FIRST)}
    items.sort(key=lambda item: rank.get(item.nodeid.split("::")[0], len(rank)))  # stable: the rest as collected
