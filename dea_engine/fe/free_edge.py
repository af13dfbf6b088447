"""The bonded layer's free edge, solved once: the table the ``layer`` foundation reads.

A layer of thickness h bonded to rigid bone on one face, pressed uniformly by p on the
other, ends in a free edge (the acetabular rim, the notch). Far from the edge it is in
confined compression, w = p h/E' (Winkler's springs). Near it the nearly incompressible
material escapes sideways and the surface sinks further. This module solves that plane
strain problem with quadratic triangles (scikit-fem), on x ∈ [0, 24 h] (free at
x = 0, no lateral motion at 24 h), graded toward the edge, and tabulates the excess
compliance

    f(s; ν) = w(s h) / (p h / E') − 1,      s = distance from the edge / h,

for the Poisson's ratios in ``POISSON_RATIOS``, into
``dea_engine/data/free_edge_compliance.csv``. The layer foundation interpolates it
(``dea_engine.foundations.layer_compliance.free_edge_excess``) and needs no finite elements at run time.
At ν = 0.45: f = 2.56 at the edge, 1.40 at s = 0.5, 0.34 at s = 2, below 0.001 past
s = 10. Converged: halving the elements moves f(0) by 0.3 %.

    python -m dea_engine.fe.free_edge --write     # rewrites the table
"""

from __future__ import annotations

import argparse
import csv
from pathlib import Path

import numpy as np

from ..foundations.layer_compliance import FREE_EDGE_TABLE

#: The table's Poisson's ratios: dense toward 0.5, where the edge effect grows fast.
POISSON_RATIOS = (0.0, 0.1, 0.2, 0.3, 0.35, 0.4, 0.42, 0.44, 0.45, 0.46, 0.47, 0.48, 0.49, 0.495)
#: The table's distances from the edge, in thicknesses.
DISTANCES = np.concatenate([np.linspace(0.0, 2.0, 41), np.linspace(2.25, 6.0, 16), np.linspace(7.0, 12.0, 6)])
LENGTH = 24.0  # the strip's length, in thicknesses: the far end is confined compression


def edge_profile(poisson_ratio: float, along: int = 240, through: int = 24) -> tuple[np.ndarray, np.ndarray]:
    """(s, f) on the loaded face's vertices: distance/h and the excess compliance."""
    from skfem import Basis, ElementTriP2, ElementVector, FacetBasis, LinearForm, MeshTri, asm, condense, solve
    from skfem.models.elasticity import lame_parameters, linear_elasticity

    x = LENGTH * np.linspace(0.0, 1.0, along + 1) ** 2  # graded toward the edge at x = 0
    mesh = MeshTri.init_tensor(x, np.linspace(0.0, 1.0, through + 1))  # h = 1, E = 1, p = 1
    basis = Basis(mesh, ElementVector(ElementTriP2()), intorder=4)
    lam, mu = lame_parameters(1.0, poisson_ratio)
    stiffness = asm(linear_elasticity(lam, mu), basis)
    loaded = mesh.facets_satisfying(lambda p: np.isclose(p[1], 0.0))

    @LinearForm
    def push(v, w):  # p = 1 toward the bone (+y)
        return v[1]

    load = asm(push, FacetBasis(mesh, basis.elem, facets=loaded, intorder=4))
    fixed = np.concatenate(
        [
            basis.get_dofs(lambda p: np.isclose(p[1], 1.0)).all(),  # bonded to bone
            basis.get_dofs(lambda p: np.isclose(p[0], LENGTH)).all("u^1"),  # confined far away
        ]
    )
    u = solve(*condense(stiffness, load, D=fixed))
    e_prime = (1 - poisson_ratio) / ((1 + poisson_ratio) * (1 - 2 * poisson_ratio))
    on_face = np.isclose(mesh.p[1], 0.0)
    order = np.argsort(mesh.p[0, on_face])
    w = u[basis.nodal_dofs[1]][on_face][order]
    return mesh.p[0, on_face][order], w * e_prime - 1.0


def table() -> list[tuple[float, float, float]]:
    rows = []
    for nu in POISSON_RATIOS:
        s, f = edge_profile(nu)
        rows += [(nu, float(d), float(np.interp(d, s, f))) for d in DISTANCES]
    return rows


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--write", action="store_true", help=f"rewrite {FREE_EDGE_TABLE.name}")
    args = parser.parse_args()
    rows = table()
    if not args.write:
        for nu, s, f in rows:
            if s in (0.0, 0.5, 2.0):
                print(f"nu {nu:g}: f({s:g}) = {f:.4f}")
        return
    with Path(FREE_EDGE_TABLE).open("w", newline="") as out:
        out.write(
            "# the bonded layer's excess compliance near a free edge: python -m dea_engine.fe.free_edge --write\n"
        )
        writer = csv.writer(out)
        writer.writerow(["poisson_ratio", "distance_over_thickness", "excess_compliance"])
        writer.writerows([(f"{nu:g}", f"{s:.4f}", f"{f:.6f}") for nu, s, f in rows])
    print(f"wrote {FREE_EDGE_TABLE}")


if __name__ == "__main__":
    main()
