"""Every job's cost estimated at the door and reported on it (issue 22, finding 3).
*Old*: the issue's 2 KB study (the typical hip on the layer, a 20 x 20 grid) was
accepted and ran 15 minutes an attempt against the 600 s limit, three times; a thick
layer's twin of 338,715 unknowns (under DEA_MAX_FE_UNKNOWNS) was accepted and failed
with MemoryError; and a job carried no estimate."""

import copy
import json
from pathlib import Path

import pytest
from fastapi.testclient import TestClient

from service.api.app import create_app
from tests.service.conftest import fresh_settings

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"


@pytest.fixture
def client(backend, tmp_path):
    settings = fresh_settings(backend, tmp_path, auth_mode="keyless")
    with TestClient(create_app(settings)) as c:
        yield c


def test_a_job_carries_its_estimate(client):
    job = client.post("/v1/jobs", json=json.loads((EXAMPLES / "typical_hip_radiograph.json").read_text())).json()
    estimate = client.get(f"/v1/jobs/{job['id']}").json()["estimate"]
    assert job["estimate"] == estimate
    assert 0 < estimate["solver_seconds"] < 5 and 150 <= estimate["memory_mb"] < 600
    assert estimate["fe_memory_mb"] is None


def test_a_study_that_cannot_finish_in_a_job_s_time_is_refused_at_the_field_that_drives_it(client):
    study = json.loads((EXAMPLES / "pao_plan.json").read_text())
    study["base"]["cartilage"]["foundation"] = "layer"
    study["vary"] = [
        {"path": "geometry.correction.lateral_deg", "values": list(range(20))},
        {"path": "geometry.correction.anterior_deg", "values": list(range(20))},
    ]
    answer = client.post("/v1/jobs", json=study)
    assert answer.status_code == 422, answer.text
    problem = answer.json()["errors"][0]
    assert problem["field"] == "vary" and "DEA_JOB_TIMEOUT_SECONDS" in problem["message"], problem
    assert client.get("/v1/jobs").json()["items"] == []  # nothing stored


def test_a_twin_that_cannot_fit_the_job_s_memory_is_refused_at_its_layers(client):
    request = copy.deepcopy(json.loads((EXAMPLES / "typical_hip_radiograph.json").read_text()))
    request["mesh"]["element_area_mm2"] = 4.0
    request["cartilage"]["thickness_mm"] = 12.0
    request["loads"]["frames"] = "peak"
    request["cross_check"] = {"method": "fe", "layers": 6}  # 338,715 unknowns: DEA_MAX_FE_UNKNOWNS admits them
    answer = client.post("/v1/jobs", json=request)
    assert answer.status_code == 422, answer.text
    problem = answer.json()["errors"][0]
    assert problem["field"] == "cross_check.layers" and "3,072 MB may be used here" in problem["message"], problem
    request["cross_check"]["layers"] = 1  # a thin twin of the same surface fits
    fits = client.post("/v1/jobs", json=request)
    assert fits.status_code == 202, fits.text
    assert fits.json()["estimate"]["fe_memory_mb"] < 3072


def test_dea_max_fe_unknowns_still_bounds_a_twin_that_fits_the_memory(backend, tmp_path):
    """A twin the memory estimate admits (the typical hip's, about 1.8 GB) is still
    refused above DEA_MAX_FE_UNKNOWNS, an operator's explicit bound: here 200,000 against
    its 270,981, named in the message."""
    settings = fresh_settings(backend, tmp_path, auth_mode="keyless", max_fe_unknowns=200_000)
    request = json.loads((EXAMPLES / "typical_hip_radiograph.json").read_text())
    request["loads"]["frames"] = "peak"
    request["cross_check"] = {"method": "fe"}
    with TestClient(create_app(settings)) as client:
        answer = client.post("/v1/jobs", json=request)
    assert answer.status_code == 422, answer.text
    problem = answer.json()["errors"][0]
    assert problem["field"] == "cross_check" and "270981 unknowns" in problem["message"], problem
    assert "DEA_MAX_FE_UNKNOWNS" in problem["message"]
