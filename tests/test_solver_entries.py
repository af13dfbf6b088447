"""The solver's public entries check their arrays and say what is wrong (issue 10): a
researcher scripting the engine gets the expected shape and the DOF's name, not a
numpy broadcasting error from deep inside."""

import numpy as np
import pytest

from dea_engine.laws import LAW_NAMES, LAWS, CartilageLaw
from dea_engine.schemas import NonlinearCartilage
from dea_engine.solver import SpringSystem, solve, solve_linear_unilateral
from dea_engine.springs import make_group


def _block(law: CartilageLaw | None = None) -> SpringSystem:
    """A free 3D block on four compression-only springs (6 DOFs)."""
    points = np.array([[-1.0, 0, -1], [1, 0, -1], [1, 0, 1], [-1, 0, 1]])
    group = make_group(
        points=points,
        normals=np.tile([0.0, 1.0, 0.0], (4, 1)),
        areas_mm2=np.ones(4),
        gaps_mm=np.zeros(4),
        first_centroid=np.zeros(3),
        second_centroid=np.array([0.0, 1.0, 0.0]),
        first_columns=None,
        second_columns=np.arange(6),
        law=law or CartilageLaw("linear", 10.0),
        thickness_mm=1.0,
        behaviour="compression_only",
        shear_stiffness=0.0,
        shear_mode="in_contact",
    )
    labels = tuple(f"block {a}" for a in ("u_x", "u_y", "u_z", "theta_x", "theta_y", "theta_z"))
    return SpringSystem((group,), 6, np.arange(6) >= 3, 2.0, labels)


@pytest.mark.parametrize("entry", [solve, solve_linear_unilateral])
def test_a_load_of_the_wrong_shape_is_named(entry):
    with pytest.raises(ValueError, match=r"load must have shape \(6,\), one entry per free DOF; got shape \(3,\)"):
        entry(_block(), np.array([0.0, -100.0, 0.0]))


@pytest.mark.parametrize("entry", [solve, solve_linear_unilateral])
def test_a_start_that_is_not_finite_names_its_dof(entry):
    start = np.zeros(6)
    start[4] = np.nan
    with pytest.raises(ValueError, match=r"start\[4\] \(block theta_y\) is nan"):
        entry(_block(), np.array([0.0, -100.0, 0.0, 0.0, 0.0, 0.0]), start=start)


def test_a_system_with_columns_outside_its_dofs_is_refused():
    group = _block().groups[0]
    with pytest.raises(ValueError, match=r"group 0 has columns outside 0\.\.2"):
        SpringSystem((group,), 3, np.zeros(3, dtype=bool), 2.0)


def test_the_checked_entries_still_solve():
    solution = solve_linear_unilateral(_block(), np.array([0.0, -100.0, 0.0, 0.0, 0.0, 0.0]))
    # 4 springs of k = 10 N/mm each carry 100 N: 2.5 mm down, no rotation
    assert solution.status == "converged"
    assert solution.displacement == pytest.approx([0, -2.5, 0, 0, 0, 0], abs=1e-12)


def test_every_law_of_the_contract_is_in_the_registry_and_no_other():
    contract = NonlinearCartilage.model_fields["law"].annotation.__args__
    assert set(contract) | {"linear"} == set(LAW_NAMES) == set(LAWS)
    assert [name for name in LAWS if LAWS[name].linear] == ["linear"]
    assert {name for name in LAWS if LAWS[name].barrier} == {"exact", "log"}
