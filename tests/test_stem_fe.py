"""The stem's plane-strain twin (issue 13, item 4, in progress; dea_engine/fe/stem.py).

The twin differs from the rbsm model only by the bone's elasticity, so as the bone
stiffens it must become the rbsm model, spring by spring, with and without shear, and
its error must fall as 1/E. Its force balance holds to round-off. Whether its zones
compare with the seed's FE depends on a bone geometry the seed does not give (docs).
"""

import sys
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "examples"))

import stem_interface_2d  # noqa: E402

from dea_engine import run  # noqa: E402
from dea_engine.fe.stem import stem_twin  # noqa: E402


@pytest.mark.parametrize("shear", [0.0, 1000.0])
def test_as_the_bone_stiffens_the_twin_becomes_the_rbsm_model(shear):
    request = stem_interface_2d.stem_request(shear)
    springs = np.asarray(run(request)["cases"][0]["springs"][0]["normal_stress_mpa"])
    errors = []
    for modulus in (1e13, 1e15, 1e17):  # MPa: the walls' bending vanishes as 1/E
        twin = stem_twin(request, youngs_modulus_mpa=modulus)
        assert twin.force_balance_error_n < 1e-6 * 3000.0
        errors.append(np.abs(twin.normal_stress_mpa - springs).max())
    assert errors[-1] < 1e-5 * springs.max(), errors  # measured 1e-6 of the peak
    np.testing.assert_allclose(errors[0] / errors[1], 100.0, rtol=0.05)  # the order: 1/E
