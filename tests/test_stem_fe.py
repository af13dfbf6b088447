"""The stem's plane-strain twin (issue 13, item 4; dea_engine/fe/stem.py).

The twin differs from the rbsm model only by the bone's elasticity, so as the bone
stiffens it must become the rbsm model, spring by spring, with and without shear, and
its error must fall as 1/E. Its force balance holds to round-off. With the seed's side
plate its zones differ from the rbsm model's where the seed's FE differed from its DEA.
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


def _zones(twin) -> np.ndarray:
    return np.array([twin.zone_means_mpa[str(z)] for z in range(1, 11)])


def test_the_side_plate_ties_the_walls_and_the_zones_hardly_depend_on_it():
    """Without the seed's side plate the taper wedges the free walls apart and the tip
    carries everything; with it the load spreads over all ten zones, and a plate 20
    times as thick moves no zone by 1 MPa (the plate's thickness is assumed)."""
    request = stem_interface_2d.stem_request(0.0)
    free = _zones(stem_twin(request, plate_thickness_mm=None))
    assert free[4] > 100 and free[5] > 100 and np.all(np.delete(free, [4, 5, 9]) < 0.5), free
    thin, thick = (stem_twin(request, plate_thickness_mm=t) for t in (0.5, 10.0))
    for twin in (thin, thick):
        assert twin.force_balance_error_n < 1e-6 * 3000.0
        assert np.all(twin.normal_stress_mpa >= 0.0)
    assert np.all(_zones(thin) > 1.0), _zones(thin)
    assert np.abs(_zones(thin) - _zones(thick)).max() < 1.0, (_zones(thin), _zones(thick))


def test_the_frictionless_zones_differ_from_the_rbsm_where_the_seeds_did():
    """Seed sec. 4.1 on its Table 1: the largest stresses in zones 1 and 10 by both
    methods; the FE loads zones 5, 7 and 8, which the DEA leaves nearly unloaded; the
    DEA over-estimates zone 3. This twin on the assumed geometry shows the same."""
    request = stem_interface_2d.stem_request(0.0)
    dea = np.array(stem_interface_2d.zone_values(run(request)))
    fe = _zones(stem_twin(request))
    for stresses in (dea, fe):
        assert set(np.argsort(stresses)[-2:]) == {0, 9}, stresses  # zones 1 and 10
    assert np.all(fe[[4, 6, 7]] > dea[[4, 6, 7]] + 2.0) and np.all(dea[[4, 6, 7]] < 1.5)
    assert dea[2] > 1.5 * fe[2]
    # The seed's difference measure, read off its own columns: √Σ d², which its table calls RMS.
    seed = stem_interface_2d.difference(stem_interface_2d.SEED_TABLE_1_DEA[0], stem_interface_2d.SEED_TABLE_1_FEM[0])
    assert seed == pytest.approx(stem_interface_2d.SEED_TABLE_1_DIFFERENCE[0], abs=0.01)


def test_shear_while_closed_makes_the_elastic_bones_contact_set_cycle_and_says_so(monkeypatch):
    """The rbsm model's shear law (elastic while closed) on the elastic bone: the set
    falls into a cycle of three by its seventh pass (measured), so twelve passes show it."""
    from dea_engine.fe import stem

    monkeypatch.setattr(stem, "MAX_PASSES", 12)
    with pytest.raises(RuntimeError, match="did not settle in 12 passes"):
        stem_twin(stem_interface_2d.stem_request(1000.0))


@pytest.mark.soak  # 12 s of FE passes; the frictionless twin stays in the quick suite
def test_with_the_seeds_friction_the_shear_columns_settle_within_coulombs_limit():
    """The seed's FE limited the shear by friction (μ 0.05 at K_s 1000, 0.11 at 2000).
    With it the twin settles, every closed spring within |τ| ≤ μσ (at the seed's μ
    every one slips; at μ = 2 some stick and some slip), the load balanced. DEA and FE
    then differ less as the shear rises, as in the seed's Table 1 (8.14, 6.47, 5.41 MPa)."""

    def within_coulomb(twin, mu) -> tuple[int, int]:
        """(closed springs, springs slipping at the limit), after checking |τ| ≤ μσ."""
        sigma, tau = twin.normal_stress_mpa, np.abs(twin.shear_stress_mpa)
        closed = sigma > 0
        assert np.all(tau[closed] <= mu * sigma[closed] * (1 + 1e-9) + 1e-12)
        assert np.all(tau[~closed] == 0.0)
        return int(closed.sum()), int((np.isclose(tau, mu * sigma, rtol=1e-9) & closed).sum())

    differences = []
    for k_s in (0, 1000, 2000):
        request = stem_interface_2d.stem_request(float(k_s))
        mu = stem_interface_2d.SEED_FEM_FRICTION[k_s]
        twin = stem_twin(request, friction=mu)
        assert twin.force_balance_error_n < 1e-6 * 3000.0
        if mu is not None:
            closed, slipping = within_coulomb(twin, mu)
            assert slipping == closed > 200, (closed, slipping)
        dea = stem_interface_2d.zone_values(run(request))
        differences.append(stem_interface_2d.difference(dea, list(_zones(twin))))
    sticky = stem_twin(stem_interface_2d.stem_request(1000.0), friction=2.0)
    assert sticky.force_balance_error_n < 1e-6 * 3000.0
    closed, slipping = within_coulomb(sticky, 2.0)
    assert 0 < slipping < closed, (closed, slipping)  # measured 101 of 150
    assert differences[0] > differences[1] > differences[2], differences
    seed = [stem_interface_2d.SEED_TABLE_1_DIFFERENCE[k] for k in (0, 1000, 2000)]
    assert seed[0] > seed[1] > seed[2]
