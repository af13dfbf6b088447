# The DEA service: `dea serve` (API and 2 workers) on SQLite in /data, port 8000.
# For PostgreSQL and workers on other machines, set DEA_DATABASE_URL and run
# `dea worker` from the same image (see docs/service.md, Deployment).
#
# Build arguments (both optional):
#   BASE        the base image, python:3.11-slim by default; any Debian-like image with
#               python3 (3.11+) and its venv module, e.g. one made by debootstrap where
#               Docker Hub cannot be reached (tests/service/test_image.py does that).
#   WHEELHOUSE  a folder of the build context holding the project's wheel and every
#               dependency's (`pip wheel '.[service,fe]' -w FOLDER`): the image then builds
#               with no network at all (`docker build --network none`), as an air-gapped
#               hospital needs. Empty (the default): pip installs from PyPI.
ARG BASE=python:3.11-slim

FROM ${BASE} AS build
ARG WHEELHOUSE=
WORKDIR /src
COPY . ./
RUN python3 -m venv /opt/dea \
    && if [ -n "$WHEELHOUSE" ]; then \
         /opt/dea/bin/pip install --no-cache-dir --no-index --find-links "/src/$WHEELHOUSE" "dea-engine[service,fe]"; \
       else \
         /opt/dea/bin/pip install --no-cache-dir ".[service,fe]"; \
       fi

FROM ${BASE}
RUN groupadd --system --gid 10001 dea \
    && useradd --system --uid 10001 --gid dea --home-dir /app --shell /usr/sbin/nologin dea \
    && mkdir -p /data /app && chown 10001:10001 /data /app
# The migrations are inside the package (service.migrations): nothing else to copy.
COPY --from=build /opt/dea /opt/dea
ENV PATH="/opt/dea/bin:${PATH}" \
    PYTHONUNBUFFERED=1 \
    DEA_HOST=0.0.0.0 \
    DEA_PORT=8000 \
    DEA_WORKERS=2 \
    DEA_DATABASE_URL=sqlite:////data/dea.sqlite3
WORKDIR /app
USER 10001:10001
VOLUME ["/data"]
EXPOSE 8000
HEALTHCHECK --interval=30s --timeout=5s --start-period=20s --retries=3 \
    CMD ["python", "-c", "import urllib.request, sys; sys.exit(0 if urllib.request.urlopen('http://127.0.0.1:8000/healthz', timeout=4).status == 200 else 1)"]
CMD ["dea", "serve"]
