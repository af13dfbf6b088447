"""schemathesis against a real `dea serve`, on SQLite and PostgreSQL, keyed and keyless.

Every phase (examples, coverage, fuzzing, stateful) and every check (``--checks all``,
``use_after_free`` included: a deleted job is 404 afterwards, whatever state it was
in; a job stopped and kept is ``POST /v1/jobs/{id}/cancel``). The spec fuzzed is the one
the server serves: the keyed one is the committed ``openapi/openapi.json`` (a test checks
that they are equal), the keyless one is the same without its security scheme. Settings,
and why a schema-valid body may still get a 422, are in tests/service/schemathesis.toml.

It prints, per configuration, the test cases generated, the failures and the seconds,
and exits 1 on any failure or server error (a traceback in the server's log).

Usage: ``python benchmarks/fuzz_service.py [--max-examples 120] [--seed 20261214]
[--only sqlite-keyed,...]``; 120 examples an operation make about 3,000 cases a
configuration, over 10,000 in all.
"""

from __future__ import annotations

import argparse
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import doc_writer
from bench_service import start_serve

from service.core.migrate import drop_service_tables

ROOT = Path(__file__).resolve().parents[1]
CONFIG = ROOT / "tests" / "service" / "schemathesis.toml"
POSTGRES_URL = os.environ.get("DEA_BENCH_POSTGRES_URL", "postgresql+psycopg://postgres@127.0.0.1:5432/test")
CONFIGURATIONS = ("sqlite-keyed", "sqlite-keyless", "postgresql-keyed", "postgresql-keyless")


def _database(kind: str, folder: str) -> str:
    if kind == "sqlite":
        return f"sqlite:///{folder}/fuzz.sqlite3"
    drop_service_tables(POSTGRES_URL)
    return POSTGRES_URL


#: schemathesis's phases: every one. The coverage phase (about 2,000 boundary cases) is
#: most of a short pass's time.
PHASES = "examples,coverage,fuzzing,stateful"


def fuzz(configuration: str, max_examples: int, seed: int, phases: str = PHASES) -> dict:
    """One configuration: {"cases": int, "failures": int, "seconds": float, "output": str, "log": str}."""
    database, mode = configuration.split("-")
    with tempfile.TemporaryDirectory() as folder:
        url = _database(database, folder)
        headers = []
        if mode == "keyed":
            key = subprocess.run(
                [sys.executable, "-m", "service.cli", "keys", "create", "fuzz", "--database-url", url],
                capture_output=True,
                text=True,
                check=True,
                cwd=folder,
            ).stdout.strip()
            headers = ["-H", f"Authorization: Bearer {key}"]
        auth = {"auth_mode": "keys"} if mode == "keyed" else {}
        # The fuzzer sends far more than a client would: no rate limit gets in its way, nor
        # the limit on requests without a valid key from one address (its checks send two
        # such requests an operation and phase: with the 22 operations of issue 26 they
        # passed the default 30 a minute; test_security.py tests that limit).
        server, base = start_serve(
            url, folder, workers=2, rate_limit_per_minute="1000000", auth_failures_per_minute="1000000", **auth
        )
        schemathesis = shutil.which("schemathesis") or str(Path(sys.executable).with_name("schemathesis"))
        started = time.monotonic()
        try:
            done = subprocess.run(
                [
                    schemathesis,
                    "--config-file",
                    str(CONFIG),
                    "run",
                    f"{base}/openapi.json",
                    "--checks",
                    "all",
                    "--phases",
                    phases,
                    "--max-examples",
                    str(max_examples),
                    "--seed",
                    str(seed),
                    "--workers",
                    "1",
                    *headers,
                ],
                capture_output=True,
                text=True,
                timeout=3600,
                cwd=folder,
            )
        finally:
            server.terminate()
            server.wait(30)
        log = (Path(folder) / "serve.log").read_text()
    output = done.stdout + done.stderr
    cases = re.search(r"(\d+) generated", output)
    failed = done.returncode != 0 or "Traceback" in log
    return {
        "cases": int(cases.group(1)) if cases else 0,
        "failed": failed,
        "seconds": time.monotonic() - started,
        "output": output,
        "log": log,
    }


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--max-examples", type=int, default=120)
    parser.add_argument("--seed", type=int, default=20261214)
    parser.add_argument("--only", default=",".join(CONFIGURATIONS))
    parser.add_argument("--write-docs", action="store_true", help=doc_writer.HELP)
    args = parser.parse_args()
    doc_writer.record(args.write_docs, __file__)
    total, status = 0, 0
    for configuration in args.only.split(","):
        report = fuzz(configuration, args.max_examples, args.seed)
        total += report["cases"]
        verdict = "FAILED" if report["failed"] else "passed"
        print(f"{configuration:<20} {report['cases']:>6} cases  {verdict}  {report['seconds']:6.0f} s", flush=True)
        if report["failed"]:
            status = 1
            print(report["output"][-8000:])
            print(report["log"][-3000:] if "Traceback" in report["log"] else "")
    print(f"total: {total} test cases")
    return status


if __name__ == "__main__":
    sys.exit(doc_writer.run(main))
