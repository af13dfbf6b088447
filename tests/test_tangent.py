"""Taylor test of the assembled tangent stiffness K(u) (seed eq. 26–29) against the
internal force g(u) (eq. 23), for every law, with shear springs, in 2D and 3D."""

import numpy as np
import pytest

from dea_engine.laws import LAW_NAMES, CartilageLaw
from dea_engine.solver import SpringSystem, evaluate, tangent_stiffness
from dea_engine.springs import make_group
from tests.helpers import is_second_order, taylor_errors


def _system(law: CartilageLaw, dimension: int) -> SpringSystem:
    rng = np.random.default_rng(7)
    n = 60
    points = rng.uniform(-20, 20, size=(n, dimension))
    points[:, -1] = rng.uniform(-1, 1, n)
    normals = rng.normal(size=(n, dimension)) * 0.2
    normals[:, -1] = 1.0
    normals /= np.linalg.norm(normals, axis=1, keepdims=True)
    per = 3 if dimension == 2 else 6
    group = make_group(
        points=points,
        normals=normals,
        areas_mm2=rng.uniform(0.5, 2, n),
        gaps_mm=np.zeros(n),
        first_centroid=np.zeros(dimension),
        second_centroid=np.r_[np.zeros(dimension - 1), 3.0],
        first_columns=None,
        second_columns=np.arange(per),
        law=law,
        thickness_mm=2.0,
        behaviour="bilateral",
        shear_stiffness=0.7,
        shear_mode="always",
    )
    return SpringSystem((group,), per, np.arange(per) >= dimension, 40.0)


@pytest.mark.parametrize("dimension", [2, 3])
@pytest.mark.parametrize("name", LAW_NAMES)
def test_tangent_passes_taylor_and_its_wrong_sign_twin_fails(name, dimension):
    system = _system(CartilageLaw(name, 0.8, 0.4), dimension)
    rng = np.random.default_rng(3)
    per = system.dof_count
    u = np.r_[np.zeros(dimension - 1), -0.4, np.zeros(per - dimension)]  # pressed in: strain ~ -0.2
    u[dimension:] = rng.normal(size=per - dimension) * 0.003
    du = rng.normal(size=per) * np.where(system.rotation_dofs, 0.002, 0.05)

    def force(x):
        return evaluate(system, x).force

    stiffness = tangent_stiffness(system, evaluate(system, u))
    assert is_second_order(taylor_errors(force, lambda d: stiffness @ d, u, du))

    # The twin: translation-rotation coupling with the wrong sign (a slip in r x e).
    twin = stiffness.copy()
    twin[:dimension, dimension:] *= -1
    twin[dimension:, :dimension] *= -1
    assert not is_second_order(taylor_errors(force, lambda d: twin @ d, u, du))


def test_tangent_is_symmetric():
    system = _system(CartilageLaw("exact", 0.8, 0.4), 3)
    u = np.array([0.0, 0.0, -0.3, 0.001, -0.002, 0.0005])
    k = tangent_stiffness(system, evaluate(system, u))
    np.testing.assert_allclose(k, k.T, rtol=1e-12, atol=1e-12 * np.abs(k).max())
