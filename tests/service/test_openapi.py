"""The committed OpenAPI document is the app's, and its operation ids read well."""

import json
from pathlib import Path

from service.cli import openapi_document

COMMITTED = Path(__file__).resolve().parents[2] / "openapi" / "openapi.json"


def test_committed_openapi_matches_the_app():
    committed = json.loads(COMMITTED.read_text())
    assert committed == json.loads(json.dumps(openapi_document())), (
        "openapi/openapi.json is stale: run `dea openapi` and commit it"
    )


def test_operation_ids_are_stable_and_readable():
    ids = {op["operationId"] for path in openapi_document()["paths"].values() for op in path.values()}
    assert {
        "jobs-submit",
        "jobs-get_job",
        "jobs-get_result",
        "jobs-list_jobs",
        "jobs-delete_job",
        "activities-list_activities",
        "geometry-preview_geometry",
        "health-readyz",
    } <= ids
