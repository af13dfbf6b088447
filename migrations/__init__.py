"""The Alembic scripts, installed as ``service.migrations`` (see pyproject.toml)."""
