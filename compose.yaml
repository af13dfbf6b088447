# The service on PostgreSQL, its workers in their own containers. First a key (every /v1
# request needs one; until one exists they are all 401; the key is printed once):
#   docker compose run --rm api dea keys create planner
#   docker compose up -d --scale worker=3
# Not run here (no Docker engine on the development machines). The suite replays this
# file's commands and environments, over the image's ENV, as processes on the local
# PostgreSQL (tests/service/test_compose.py).
services:
  db:
    image: postgres:15
    environment:
      POSTGRES_USER: dea
      POSTGRES_PASSWORD: change-me
      POSTGRES_DB: dea
    volumes:
      - db-data:/var/lib/postgresql/data
    healthcheck:
      test: ["CMD", "pg_isready", "-U", "dea"]
      interval: 5s
      retries: 10

  api:
    build: .
    command: ["dea", "serve", "--workers", "0"]
    environment:
      DEA_DATABASE_URL: postgresql+psycopg://dea:change-me@db:5432/dea
    ports:
      - "8000:8000"
    depends_on:
      db:
        condition: service_healthy

  worker:
    build: .
    command: ["dea", "worker", "--concurrency", "2"]
    environment:
      DEA_DATABASE_URL: postgresql+psycopg://dea:change-me@db:5432/dea
    depends_on:
      api:
        condition: service_started

volumes:
  db-data:
