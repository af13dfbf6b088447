"""What a request will cost, estimated before it runs (issue 22, finding 3;
``dea_engine.cost``). *Old*: no estimate at all; through the engine's own door a twin
that could not fit ran until the solver ran out of memory (25 minutes and 9 GB for one),
and in the service three admitted thick-layer twins failed with MemoryError after three
attempts each."""

import copy
import json
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
import scipy.sparse as sp

from dea_engine import InputError, cost, run, validate
from dea_engine.hip import analysis, cross_check
from dea_engine.schemas import HipRequest, parse

EXAMPLES = Path(__file__).resolve().parents[1] / "examples"
TYPICAL = json.loads((EXAMPLES / "typical_hip_radiograph.json").read_text())


def hip(area: float = 1.0, thickness: float = 2.66, layers: int | None = None, frames: str = "peak") -> dict:
    request = copy.deepcopy(TYPICAL)
    request["mesh"]["element_area_mm2"] = area
    request["cartilage"]["thickness_mm"] = thickness
    request["loads"]["frames"] = frames
    request["cross_check"] = {"method": "fe"} | ({} if layers is None else {"layers": layers})
    return request


def test_the_twin_s_memory_follows_the_factor_s_fill_not_its_unknowns():
    """A thick layer of fewer unknowns fills more than a thin one of more (measured by
    PARDISO: 339,000 unknowns 6 layers thick, 273 million entries; 381,000 one layer
    thick, 63 million): the model says so, and the unknowns alone could not."""
    thick, thin = cost.fe_memory_mb(338_715, 6), cost.fe_memory_mb(381_429, 1)
    assert thick > 2 * thin
    for unknowns, layers, measured in ((338_715, 6, 273.04e6), (381_429, 1, 63.41e6), (78_165, 1, 9.42e6)):
        modelled = cost.fe_factor_entries(unknowns, layers)
        assert measured <= modelled <= 1.4 * measured, (unknowns, layers, modelled / measured)


def test_the_fill_model_covers_pardiso_s_own_analysis_of_a_twin():
    """Against the solver's symbolic factorisation (phase 11) of a real twin's refined
    level, assembled here: the model's factor memory is not below what PARDISO reports,
    and not more than 1.6 times it."""
    pypardiso = pytest.importorskip("pypardiso", reason="PARDISO is the x86-64 solver; elsewhere SuperLU")
    from dea_engine.fe.elastic import _sorted_csr, assemble
    from dea_engine.fe.extrusion import extrude

    req = parse(HipRequest, hip(area=4.0, thickness=2.66))
    articulation = analysis.articulation_for(req)
    layers = cross_check.layers_for(articulation, 2.66)
    unknowns = max(cross_check.level_unknowns(articulation, 2.66))
    layer = extrude(articulation.vertices_mm, articulation.faces, -articulation.normals, 2.66, layers, 1)
    model = assemble(layer, 10.0, 0.45)
    ones = model.trace.tocsr(copy=True)
    ones.data[:] = 1.0
    coupling = sp.triu(ones.T @ ones).tocsr()  # every face in contact: the fullest pattern
    coupling.data[:] = 1e-6
    upper = _sorted_csr(model.stiffness + coupling)
    solver = pypardiso.PyPardisoSolver(mtype=2)
    solver._check_A(upper)
    solver.set_phase(11)
    solver._call_pardiso(upper, np.zeros((upper.shape[0], 1)))
    reported = solver.get_iparms()
    solver.free_memory(everything=True)
    entries, peak_mb = reported[18], max(reported[15], reported[16] + reported[17]) / 1024
    modelled_entries = cost.fe_factor_entries(unknowns, layers)
    modelled_mb = cost.fe_memory_mb(unknowns, layers) - cost.FE_BASE_MB - cost.FE_MB_PER_UNKNOWN * unknowns
    assert entries <= modelled_entries <= 1.6 * entries, (entries, modelled_entries)
    assert peak_mb <= modelled_mb <= 1.6 * peak_mb, (peak_mb, modelled_mb)


def test_validate_and_run_refuse_a_twin_that_cannot_fit_before_anything_is_solved():
    """The same estimate at both doors: a 12 mm layer in 6 element layers (338,715
    unknowns: under the service's 350,000, the old bound) needs about 4 GB; with 3 GB
    allowed, ``validate`` and ``run`` both refuse it at ``cross_check.layers`` with the
    same message, ``run`` in well under a second of solving (nothing is assembled)."""
    request = hip(area=4.0, thickness=12.0, layers=6)
    described = validate(copy.deepcopy(request), fe_memory_limit_mb=1e9)
    assert described["fe_unknowns"] == 338_715 and described["estimate"]["fe_memory_mb"] > 3072
    with pytest.raises(InputError) as at_validate:
        validate(request, fe_memory_limit_mb=3072)
    started = time.perf_counter()
    with pytest.raises(InputError) as at_run:
        run(request, fe_memory_limit_mb=3072)
    assert time.perf_counter() - started < 10  # meshing only; the old code assembled and factorised
    assert at_validate.value.problems[0].field == at_run.value.problems[0].field == "cross_check.layers"
    assert at_validate.value.problems[0].message == at_run.value.problems[0].message
    assert "MB" in at_run.value.problems[0].message and "fe_memory_limit_mb" in at_run.value.problems[0].message


def test_by_default_run_refuses_what_the_process_may_not_use():
    """``run`` with no bound given takes this process's address-space limit (as a
    service's compute process has, DEA_JOB_MEMORY_MB), else the machine's available memory."""
    script = (
        "import json, resource, sys\n"
        "resource.setrlimit(resource.RLIMIT_AS, (3 * 2**30, resource.RLIM_INFINITY))\n"
        "from dea_engine import InputError, run\n"
        "try:\n"
        "    run(json.loads(sys.argv[1]))\n"
        "except InputError as exc:\n"
        "    print(exc.problems[0].field, exc.problems[0].message)\n"
    )
    done = subprocess.run(
        [sys.executable, "-c", script, json.dumps(hip(area=4.0, thickness=12.0, layers=6))],
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert done.returncode == 0, done.stderr[-2000:]
    assert done.stdout.startswith("cross_check.layers") and "3,072 MB may be used here" in done.stdout, done.stdout
    assert cost.memory_limit_mb() > 3072  # this process: the machine's available memory (of 24 GB here)


def test_every_analysis_reports_an_estimate_that_grows_with_its_work():
    typical = validate(copy.deepcopy(TYPICAL))["estimate"]
    layer = validate({**copy.deepcopy(TYPICAL), "cartilage": {**TYPICAL["cartilage"], "foundation": "layer"}})
    finer = validate({**copy.deepcopy(TYPICAL), "mesh": {"element_area_mm2": 0.5}})["estimate"]
    assert 0 < typical["solver_seconds"] < layer["estimate"]["solver_seconds"]
    assert typical["solver_seconds"] < finer["solver_seconds"] and typical["memory_mb"] < finer["memory_mb"]
    assert typical["fe_memory_mb"] is None
    study = validate(json.loads((EXAMPLES / "pao_plan.json").read_text()))
    # Each of its solves (variants, baseline, refinement) at least one frame of its largest variant.
    assert study["estimate"]["solver_seconds"] > study["cases"] * cost.winkler(study["elements"], 1).solver_seconds
    stem = validate(json.loads((EXAMPLES / "stem_interface_2d.json").read_text()))
    assert stem["estimate"]["solver_seconds"] > 0


def test_the_command_line_takes_the_same_bound(tmp_path):
    """``dea validate`` and ``dea solve`` refuse the twin under ``--fe-memory-mb`` as
    ``run`` does (exit 2, the field named), and report the estimate without it."""
    path = tmp_path / "thick.json"
    path.write_text(json.dumps(hip(area=4.0, thickness=12.0, layers=6)))
    command = [sys.executable, "-m", "dea_engine.cli"]
    for verb in ("validate", "solve"):
        refused = subprocess.run([*command, verb, str(path), "--fe-memory-mb", "3000"], capture_output=True, text=True)
        assert refused.returncode == 2 and "cross_check.layers" in refused.stderr, refused.stderr[-1000:]
        assert "3,000 MB may be used here" in refused.stderr
    described = subprocess.run([*command, "validate", str(path)], capture_output=True, text=True, check=True)
    assert json.loads(described.stdout)["estimate"]["fe_memory_mb"] > 3000
