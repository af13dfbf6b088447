"""Settings, read once per process from ``DEA_`` environment variables (pydantic-settings)."""

from __future__ import annotations

from functools import lru_cache
from pathlib import Path
from typing import Literal

from pydantic import Field
from pydantic_settings import BaseSettings, SettingsConfigDict

ROOT = Path(__file__).resolve().parents[1]


class Settings(BaseSettings):
    """Every field is ``DEA_<NAME>`` in the environment, e.g. ``DEA_DATABASE_URL``."""

    model_config = SettingsConfigDict(env_prefix="DEA_", extra="ignore")

    database_url: str = Field(
        "sqlite:///var/dea.sqlite3", description="SQLAlchemy URL: sqlite:///FILE or postgresql+psycopg://user@host/db"
    )
    host: str = "127.0.0.1"
    port: int = Field(8000, ge=1, le=65535)
    workers: int = Field(2, ge=0, le=64, description="worker processes `dea serve` starts (0: the API alone)")
    max_body_bytes: int = Field(32 * 1024 * 1024, ge=1024, description="largest request body accepted")
    lease_seconds: float = Field(
        30.0, gt=0, description="a claimed job is claimed again this long after its worker's last renewal"
    )
    max_attempts: int = Field(3, ge=1, description="attempts before a job that keeps failing ends `failed`")
    retry_backoff_seconds: float = Field(1.0, ge=0, description="wait before a retry, doubled each attempt")
    poll_seconds: float = Field(0.02, gt=0, le=5, description="how often an idle worker looks for work")
    worker_heartbeat_seconds: float = Field(2.0, gt=0)
    job_timeout_seconds: float | None = Field(
        600.0, gt=0, description="a job's attempt is stopped after this long and counts as failed (None: no limit)"
    )
    job_memory_mb: int | None = Field(
        None,
        ge=256,
        description="address-space cap of a worker's compute "
        "process; a job over it fails with MemoryError (None: no cap)",
    )
    migrations_dir: Path = Field(ROOT / "migrations", description="the Alembic scripts")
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


@lru_cache
def get_settings() -> Settings:
    return Settings()
