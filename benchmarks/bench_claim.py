"""A worker's claim with a deep queue: fair shares order the due jobs by their client's
running count (``service.queue.leases.claim``), which sorts every due job instead of reading the
oldest from the index. Queues ``--jobs`` small jobs (two clients and the keyless caller),
then times ``--claims`` claims one after another; prints the median and the worst (ms)
and this process's peak RSS.

Usage: ``python benchmarks/bench_claim.py [--jobs 2000] [--claims 200] [--database-url URL]``
(a temporary SQLite file unless a URL is given; a PostgreSQL database's tables are dropped).
"""

from __future__ import annotations

import argparse
import resource
import statistics
import tempfile
import time

import doc_writer
from bench_service import JOB

from service.api.jobs import create
from service.core.db import make_engine, session_factory, transaction
from service.core.migrate import drop_service_tables, upgrade
from service.core.settings import Settings
from service.queue import leases


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--jobs", type=int, default=2000)
    parser.add_argument("--claims", type=int, default=200)
    parser.add_argument("--database-url")
    parser.add_argument("--write-docs", action="store_true", help=doc_writer.HELP)
    args = parser.parse_args()
    doc_writer.record(args.write_docs, __file__)
    url = args.database_url or f"sqlite:///{tempfile.mkdtemp()}/claim.sqlite3"
    if not url.startswith("sqlite"):
        drop_service_tables(url)
    settings = Settings(database_url=url)
    upgrade(settings)
    clients = ("a" * 32, "b" * 32, None)
    with transaction(session_factory(make_engine(url))) as session:
        for k in range(args.jobs):
            create(session, JOB, settings, None, client_id=clients[k % 3], frames=1)
    engine = make_engine(url)
    times = []
    for k in range(args.claims):
        started = time.perf_counter()
        leases.claim(engine, f"w{k}", 60.0)
        times.append((time.perf_counter() - started) * 1000)
    peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    print(
        f"{url.split(':')[0]}: {args.claims} claims from {args.jobs} queued: median {statistics.median(times):.2f} ms, "
        f"worst {max(times):.2f} ms; peak RSS {peak:.0f} MB"
    )


if __name__ == "__main__":
    doc_writer.run(main)
