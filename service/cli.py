"""The ``dea`` command: the engine's commands (``dea_engine.cli``: solve, validate,
activities) and the service's, added here under the same entry point:

    dea serve [--workers N] [--host H] [--port P] [--keyless]   the REST service and its workers
    dea worker [--concurrency N]   workers only (more machines on one PostgreSQL)
    dea migrate                    bring the database to the latest schema
    dea prune --older-than 30d     delete finished jobs older than that (retention)
    dea keys create|list|revoke [NAME] [--scope jobs|metrics]   API keys (shown once, stored hashed)
    dea openapi [-o FILE]          write the service's OpenAPI document

The layers run one way: the service imports the engine, never the reverse. This module
imports only the engine's command line at start; the service's modules (FastAPI,
SQLAlchemy) load with the command that needs them, so the engine's commands run
without the ``service`` extra.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from dea_engine.cli import EXIT_BAD_INPUT, build_parser, quiet_on_a_closed_pipe, run_command
from dea_engine.errors import InputError

#: The shell's code for a command ended by SIGINT (128 + 2).
EXIT_INTERRUPTED = 130

SERVICE_COMMANDS = ("serve", "worker", "migrate", "prune", "keys", "openapi")


def add_service_commands(commands: argparse._SubParsersAction) -> None:
    """The service's subcommands, beside the engine's."""
    serve = commands.add_parser("serve", help="run the REST service with its workers (DEA_* settings)")
    serve.add_argument("--workers", type=int, help="worker processes (default DEA_WORKERS, 2; 0: the API alone)")
    serve.add_argument("--host", help="address to bind (default DEA_HOST, 127.0.0.1)")
    serve.add_argument("--port", type=int, help="port (default DEA_PORT, 8000)")
    serve.add_argument("--database-url", help="SQLAlchemy URL (default DEA_DATABASE_URL)")
    serve.add_argument(
        "--keyless",
        action="store_true",
        help="no API keys: loopback only, on a database where no key was ever created (DEA_AUTH_MODE=keyless)",
    )
    worker = commands.add_parser("worker", help="run workers only, against DEA_DATABASE_URL")
    worker.add_argument("--concurrency", type=int, default=2, help="worker processes (default 2)")
    worker.add_argument("--database-url", help="SQLAlchemy URL (default DEA_DATABASE_URL)")
    migrate = commands.add_parser("migrate", help="upgrade the database to the latest schema")
    migrate.add_argument("--database-url", help="SQLAlchemy URL (default DEA_DATABASE_URL)")
    keys = commands.add_parser("keys", help="manage the service's API keys")
    keys.add_argument("action", choices=["create", "list", "revoke"])
    keys.add_argument("name", nargs="?", help="the client's name (create, revoke)")
    keys.add_argument(
        "--scope",
        choices=["jobs", "metrics"],
        default="jobs",
        help="create: jobs (the /v1 API, the default) or metrics (GET /metrics only, for a scraper)",
    )
    keys.add_argument("--database-url", help="SQLAlchemy URL (default DEA_DATABASE_URL)")
    prune = commands.add_parser("prune", help="delete finished jobs older than an age (retention)")
    prune.add_argument("--older-than", required=True, metavar="AGE", help="e.g. 30d, 12h, 90m, 3600s")
    prune.add_argument("--database-url", help="SQLAlchemy URL (default DEA_DATABASE_URL)")
    spec = commands.add_parser("openapi", help="write the service's OpenAPI document")
    spec.add_argument("-o", "--output", default="openapi/openapi.json")


def _keys_command(args: argparse.Namespace, settings) -> int:
    from service.api import auth
    from service.core.db import make_engine, session_factory, transaction
    from service.core.migrate import upgrade

    upgrade(settings)
    with transaction(session_factory(make_engine(settings.database_url))) as session:
        if args.action == "list":
            for key in auth.list_keys(session):
                state = "revoked" if key.revoked_at else "active"
                print(f"{key.name}\t{key.id}\t{key.scope}\t{state}")
            return 0
        if not args.name:
            raise InputError.at("name", f"`dea keys {args.action}` needs the client's name")
        if args.action == "create":
            if any(k.name == args.name for k in auth.list_keys(session)):
                raise InputError.at("name", f"a key named {args.name!r} exists; revoke it or choose another name")
            _record, key = auth.create_key(session, args.name, args.scope)
            print(key)
            print("(shown once: only its hash is stored)", file=sys.stderr)
            return 0
        if not auth.revoke_key(session, args.name):
            raise InputError.at("name", f"no active key named {args.name!r}")
        print(f"revoked {args.name}")
        return 0


def parse_age(text: str) -> float:
    """``30d`` / ``12h`` / ``90m`` / ``3600s`` -> seconds; raises ``InputError``."""
    units = {"d": 86400.0, "h": 3600.0, "m": 60.0, "s": 1.0}
    number, unit = text[:-1], text[-1:].lower()
    try:
        value = float(number) * units[unit]
    except (KeyError, ValueError):
        raise InputError.at("--older-than", f"{text!r}: give a number and a unit d, h, m or s (e.g. 30d)") from None
    if value < 0:
        raise InputError.at("--older-than", "an age cannot be negative")
    return value


def openapi_document() -> dict:
    """The service's OpenAPI document (what ``openapi/openapi.json`` holds): the default,
    keyed service's (a keyless one serves the same without its security scheme)."""
    from service.api.app import create_app
    from service.core.settings import Settings

    return create_app(Settings(database_url="sqlite://", auth_mode="keys")).openapi()


def _service_command(args: argparse.Namespace) -> int:
    try:
        from service import serve as processes
        from service.core.migrate import upgrade
        from service.core.settings import Settings
    except ImportError as exc:  # pragma: no cover - only without the service extra
        print(f"dea: the service needs its extra: pip install 'dea-engine[service]' ({exc})", file=sys.stderr)
        return 1
    overrides = {
        k: v
        for k, v in {
            "workers": getattr(args, "workers", None),
            "host": getattr(args, "host", None),
            "port": getattr(args, "port", None),
            "database_url": getattr(args, "database_url", None),
            "auth_mode": "keyless" if getattr(args, "keyless", False) else None,
        }.items()
        if v is not None
    }
    settings = Settings(**overrides)
    if args.command == "keys":
        return _keys_command(args, settings)
    if args.command == "prune":
        from service.api.jobs import prune
        from service.core.db import make_engine, session_factory, transaction

        seconds = parse_age(args.older_than)
        with transaction(session_factory(make_engine(settings.database_url))) as session:
            print(f"deleted {prune(session, seconds)} finished jobs older than {args.older_than}")
        return 0
    if args.command == "serve":
        processes.serve(settings)
    elif args.command == "worker":
        processes.workers(settings, args.concurrency)
    else:
        upgrade(settings)
        print("database at the latest schema")
    return 0


def main(argv: list[str] | None = None) -> int:
    """``dea``: the engine's commands and the service's; the exit status."""
    return quiet_on_a_closed_pipe(lambda: _main(argv))


def _main(argv: list[str] | None) -> int:
    parser, commands = build_parser()
    add_service_commands(commands)
    args = parser.parse_args(argv)
    if args.command not in SERVICE_COMMANDS:
        return run_command(args)
    if args.command == "openapi":
        target = Path(args.output)
        target.parent.mkdir(parents=True, exist_ok=True)
        target.write_text(json.dumps(openapi_document(), indent=2, sort_keys=True) + "\n", encoding="utf-8")
        print(f"wrote {target}")
        return 0
    import os

    from service.core.logs import configure

    configure("json" if os.environ.get("DEA_LOG_FORMAT") == "json" else "text")
    try:
        return _service_command(args)
    except InputError as exc:
        print(f"dea: bad input: {exc}", file=sys.stderr)
        return EXIT_BAD_INPUT
    except KeyboardInterrupt:
        # Ctrl-C before the server's own handler is in place (while it imports, migrates
        # or starts its workers): the workers are stopped by `serve`'s finally; no traceback.
        print("dea: interrupted", file=sys.stderr)
        return EXIT_INTERRUPTED


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
