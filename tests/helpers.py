"""Builders of test requests, the Taylor check of a derivative and a walk through a
JSON-like document."""

from __future__ import annotations

from collections.abc import Callable, Iterator
from typing import Any

import numpy as np


def footing_2d(
    n: int,
    *,
    length: float = 100.0,
    width: float = 10.0,
    force: float = 1000.0,
    eccentricity: float = 0.0,
    stiffness: float = 1000.0,
    behaviour: str = "compression_only",
    shear: float | None = None,
    gaps: list[float] | None = None,
    horizontal: float = 0.0,
    max_iterations: int = 100,
) -> dict:
    """A rigid footing of ``length`` x ``width`` (mm) on ``n`` springs at midpoints of equal
    segments, pressed by ``force`` (N) at ``eccentricity`` (mm) on the interface plane."""
    pitch = length / n
    x = -length / 2 + pitch * (np.arange(n) + 0.5)
    face = {
        "bodies": ["bed", "block"],
        "points_mm": [[float(v), 0.0] for v in x],
        "normals": [[0.0, 1.0]] * n,
        "areas_mm2": [pitch * width] * n,
        "normal": {"behaviour": behaviour, "stiffness_mpa_per_mm": stiffness},
    }
    if shear is not None:
        face["shear"] = {"stiffness_mpa_per_mm": shear}
    if gaps is not None:
        face["gaps_mm"] = gaps
    return {
        "analysis": "rbsm",
        "dimension": 2,
        "bodies": [{"name": "bed", "fixed": True}, {"name": "block", "centroid_mm": [0.0, 5.0]}],
        "interfaces": [face],
        "loads": {
            "cases": [
                {"label": "load", "body": "block", "force_n": [horizontal, -force], "point_mm": [eccentricity, 0.0]}
            ]
        },
        "solver": {"max_iterations": max_iterations},
    }


def plate_3d(
    nx: int,
    ny: int,
    *,
    size: tuple[float, float] = (100.0, 60.0),
    force: float = 5000.0,
    eccentricity: tuple[float, float] = (0.0, 0.0),
    stiffness: float = 500.0,
    normal: dict | None = None,
) -> dict:
    """A rigid plate ``size`` (mm, x by y) on an nx x ny grid of springs normal to z."""
    a, b = size
    x = -a / 2 + a / nx * (np.arange(nx) + 0.5)
    y = -b / 2 + b / ny * (np.arange(ny) + 0.5)
    grid_x, grid_y = np.meshgrid(x, y, indexing="ij")
    points = np.stack([grid_x.ravel(), grid_y.ravel(), np.zeros(nx * ny)], axis=1)
    return {
        "analysis": "rbsm",
        "dimension": 3,
        "bodies": [{"name": "bed", "fixed": True}, {"name": "plate", "centroid_mm": [0.0, 0.0, 4.0]}],
        "interfaces": [
            {
                "bodies": ["bed", "plate"],
                "points_mm": points.tolist(),
                "normals": [[0.0, 0.0, 1.0]] * (nx * ny),
                "areas_mm2": [a * b / (nx * ny)] * (nx * ny),
                "normal": normal or {"behaviour": "compression_only", "stiffness_mpa_per_mm": stiffness},
            }
        ],
        "loads": {
            "cases": [
                {
                    "label": "load",
                    "body": "plate",
                    "force_n": [0.0, 0.0, -force],
                    "point_mm": [eccentricity[0], eccentricity[1], 0.0],
                }
            ]
        },
    }


def taylor_errors(
    f: Callable[[np.ndarray], np.ndarray],
    jacobian_times: Callable[[np.ndarray], np.ndarray],
    x: np.ndarray,
    dx: np.ndarray,
    steps: tuple[float, ...] = (1e-1, 5e-2, 2.5e-2, 1.25e-2, 6.25e-3),
) -> np.ndarray:
    """‖f(x + h dx) − f(x) − h J dx‖ for each h in ``steps``."""
    f0 = f(x)
    jdx = jacobian_times(dx)
    return np.array([np.linalg.norm(f(x + h * dx) - f0 - h * jdx) for h in steps])


def is_second_order(errors: np.ndarray, steps_ratio: float = 2.0, minimum_order: float = 1.8) -> bool:
    """True when the Taylor remainder falls as O(h²) over every halving of h (or is at
    round-off already). A Jacobian with a wrong term leaves an O(h) remainder: False."""
    if np.all(errors < 1e-12):
        return True
    orders = np.log(errors[:-1] / errors[1:]) / np.log(steps_ratio)
    return bool(np.all(orders > minimum_order))


def refused_before_running(request: dict):
    """The first problem both ``validate`` and ``run`` refuse ``request`` with (the same
    one at both doors: bad input is refused before anything runs)."""
    import pytest

    from dea_engine import run, validate
    from dea_engine.errors import InputError

    problems = []
    for call in (validate, run):
        with pytest.raises(InputError) as caught:
            call(request)
        problems.append(caught.value.problems[0])
    assert problems[0] == problems[1], problems
    return problems[0]


def nodes(document: Any, path: tuple = ()) -> Iterator[tuple[tuple, Any]]:
    """(path, value) of ``document`` and of everything inside it, depth first: the keys
    of its dicts and the indices of its lists, () for the document itself."""
    yield path, document
    if isinstance(document, dict):
        for key, child in document.items():
            yield from nodes(child, (*path, key))
    elif isinstance(document, list):
        for k, child in enumerate(document):
            yield from nodes(child, (*path, k))
