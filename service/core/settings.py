"""Settings, read once per process from ``DEA_`` environment variables (pydantic-settings)."""

from __future__ import annotations

import re
from functools import lru_cache
from pathlib import Path
from typing import Literal

from pydantic import Field, field_validator
from pydantic_settings import BaseSettings, SettingsConfigDict

from service import migrations

ROOT = Path(__file__).resolve().parents[2]


class Settings(BaseSettings):
    """Every field is ``DEA_<NAME>`` in the environment, e.g. ``DEA_DATABASE_URL``."""

    model_config = SettingsConfigDict(env_prefix="DEA_", extra="ignore")

    database_url: str = Field(
        "sqlite:///var/dea.sqlite3", description="SQLAlchemy URL: sqlite:///FILE or postgresql+psycopg://user@host/db"
    )
    host: str = "127.0.0.1"
    port: int = Field(8000, ge=1, le=65535)
    workers: int = Field(2, ge=0, le=64, description="worker processes `dea serve` starts (0: the API alone)")
    max_body_bytes: int = Field(
        3 * 1024 * 1024,
        ge=1024,
        description="largest request body accepted: a CT mesh of about 70,000 faces (clinical acetabular "
        "surfaces have a few thousand), whose parse and checks take the API about 0.9 s",
    )
    lease_seconds: float = Field(
        30.0, gt=0, description="a claimed job is claimed again this long after its worker's last renewal"
    )
    max_attempts: int = Field(3, ge=1, description="attempts before a job that keeps failing ends `failed`")
    retry_backoff_seconds: float = Field(1.0, ge=0, description="wait before a retry, doubled each attempt")
    poll_seconds: float = Field(
        0.02, gt=0, le=5, description="how soon a worker looks for work again after a job, or after finding none"
    )
    idle_poll_max_seconds: float = Field(
        0.25,
        gt=0,
        le=5,
        description="a worker that keeps finding no work doubles its wait from poll_seconds up to this: at 20 ms "
        "an idle worker took 5 % of a core (measured here), at 250 ms about 1 %; a job submitted to "
        "an idle service waits at most this long to be claimed by a `dea worker` (`dea serve`'s own workers "
        "are woken by its API at once)",
    )
    worker_heartbeat_seconds: float = Field(2.0, gt=0)
    job_timeout_seconds: float | None = Field(
        600.0, gt=0, description="a job's attempt is stopped after this long and counts as failed (None: no limit)"
    )
    job_memory_mb: int | None = Field(
        3072,
        ge=256,
        description="address-space cap of a worker's compute process; a job over it fails with "
        "MemoryError (None: no cap). The largest DEA jobs the default limits below admit (100,000 elements x "
        "20 frames; 20,000 x 100) peaked at 364 and 291 MB (benchmarks/bench_bounds.py); a finite-element "
        "cross-check reserves far more: 1.7 GB of address space for the typical hip's (3,716 elements), "
        "5.1 GB for 5,900, whose layer is two elements thick (benchmarks/bench_fe.py)",
    )
    migrations_dir: Path = Field(
        default_factory=lambda: Path(migrations.__file__).parent,
        description="the Alembic scripts: by default the package's own (migrations/ in the repository)",
    )
    database_timeout_seconds: float = Field(
        30.0,
        gt=0,
        description="a statement waits this long for a lock or "
        "a connection; then the API answers 503 and workers retry",
    )
    api_threads: int = Field(
        8,
        ge=1,
        le=256,
        description="requests the API process works on at once; the rest wait their turn (each thread "
        "contends for one interpreter lock, and each grows its own malloc arena)",
    )
    # ---- what one request may cost, checked from the request's numbers before any work
    max_elements: int = Field(
        100_000,
        ge=1,
        description="springs (elements) a job or a preview may have, estimated before meshing "
        "(the typical hip has 3,716)",
    )
    max_fe_elements: int = Field(
        6_000,
        ge=1,
        description="elements a hip_contact request with a finite-element cross_check may have (its "
        "refined layer has about 73 unknowns an element: 270,981 for the typical hip's 3,716)",
    )
    max_fe_unknowns: int = Field(
        350_000,
        ge=1,
        description="unknowns a finite-element cross_check's refined level may have, counted from the mesh "
        "before it runs (the typical hip's is 270,981). Measured: 6.4-7.1 KB of address space an unknown "
        "(1.73 GB for 270,981, 5.1 GB for 713,715), so the default fits DEA_JOB_MEMORY_MB's 3,072",
    )
    max_result_values: int = Field(
        2_000_000,
        ge=1,
        description="elements x frames a job may have: its result's size (the typical hip's 101-frame "
        "cycle is 375,316)",
    )
    max_cohort_members: int = Field(
        500,
        ge=1,
        le=1000,
        description="members a hip_cohort may have (the engine's own limit is 1,000). Each member is checked "
        "at the door as a request of its own, about 17 ms a typical hip here: 500 take about 9 s",
    )
    max_picture_elements: int = Field(
        50_000, ge=1, description="elements a result may have for its PNG or GLB to be drawn by the API"
    )
    heavy_check_elements: int = Field(
        20_000,
        ge=0,
        description="a submission estimated (from its numbers, before meshing) to mesh more elements than this "
        "is checked while it holds a heavy-work slot (DEA_HEAVY_REQUESTS): meshing 99,000 elements takes the "
        "API about a second of its interpreter. The typical hip meshes 3,716",
    )
    heavy_requests: int = Field(
        1,
        ge=1,
        le=64,
        description="requests that mesh, draw or parse a large body, at once in an API process; "
        "the others wait their turn (this bounds the API's memory)",
    )
    # ---- connections
    header_timeout_seconds: float = Field(
        10.0, gt=0, description="a connection whose request headers have not all come in this long is closed"
    )
    body_timeout_seconds: float = Field(
        30.0, gt=0, description="a request whose body has not all come in this long after its headers gets 408"
    )
    write_timeout_seconds: float = Field(
        30.0,
        gt=0,
        description="a client that reads nothing of its answer for this long (the API's write buffer for it "
        "stays full) has its connection closed",
    )
    max_connections: int = Field(
        1000, ge=1, description="open connections to an API process; further ones are closed at once"
    )
    max_connections_per_address: int = Field(
        200,
        ge=1,
        description="open connections to an API process from one client address; further ones are closed at "
        "once, so one address cannot take DEA_MAX_CONNECTIONS from everyone",
    )
    max_downloads_per_key: int = Field(
        4,
        ge=1,
        description="results, pictures and exports (/v1/jobs/{id}/result*) being sent at once to one API key; "
        "one more is 429 with Retry-After",
    )
    max_downloads_per_address: int = Field(
        8,
        ge=1,
        description="results, pictures and exports being sent at once to one client address; one more is 429",
    )
    # ---- who may call
    auth_mode: Literal["keys", "keyless"] = Field(
        "keys",
        description="keys: every /v1 request needs an active API key (none active: every request is 401). "
        "keyless: no key needed, loopback only, and only while no key was ever created in the database",
    )
    auth_failures_per_minute: int = Field(
        30, ge=1, description="requests with a missing or invalid key a minute from one address, then 429"
    )
    log_format: Literal["text", "json"] = Field("text", description="json: one JSON object a line, with job ids")
    rate_limit_per_minute: int = Field(
        6000,
        ge=1,
        description="requests a minute for each API key (a client polling a job 10 times a second makes 600)",
    )
    cors_origins: list[str] = Field(
        default_factory=list,
        description="front-end origins allowed by CORS, as JSON: DEA_CORS_ORIGINS='[\"https://planner.example\"]'",
    )

    frame_ancestors: list[str] = Field(
        default_factory=list,
        description="origins that may embed the viewer in a frame (its Content-Security-Policy's "
        "frame-ancestors), as JSON: DEA_FRAME_ANCESTORS='[\"https://planner.example\"]'; empty (the default): "
        "no page may frame it",
    )

    @field_validator("frame_ancestors")
    @classmethod
    def _origins_only(cls, origins: list[str]) -> list[str]:
        """Each an origin (scheme, host, optional port) or ``'self'``: a path, a wildcard or
        a quote would widen or break the policy."""
        for origin in origins:
            if origin != "'self'" and not ORIGIN.fullmatch(origin):
                raise ValueError(f"{origin!r} is not an origin such as https://planner.example or 'self'")
        return origins


#: An origin as a frame-ancestors source: http(s), a host name or address, a port.
ORIGIN = re.compile(r"https?://[A-Za-z0-9.-]+(:[0-9]{1,5})?")


@lru_cache
def get_settings() -> Settings:
    return Settings()
