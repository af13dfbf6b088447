"""dea_engine: Discrete Element Analysis of joint contact (Kawai's rigid-body-spring model).

Units everywhere: millimetres (mm), newtons (N), megapascals (MPa = N/mm²), radians for
rotations inside the engine and degrees at the contract's edge where a name says ``_deg``.

The one door for scripts is ``run(request) -> result``, speaking ``CONTRACT.md``; the
stages behind it are, in pipeline order: ``schemas`` (the request contract) ->
``kinematics`` (seed eq. 1–5, 20–22) -> ``laws`` and ``springs`` (eq. 10–19, 26–29) ->
``solver`` (eq. 23–31 with contact iteration) -> ``results``.

The public modules, which the service and scripts may import, are ``PUBLIC_MODULES``;
everything else is the engine's inside and may change (``tests/test_layers.py`` holds
the service to this).
"""

from typing import TYPE_CHECKING

from .errors import FieldProblem, InputError
from .version import __version__

if TYPE_CHECKING:
    from .api import meshing_estimate, run, validate

#: What the engine offers outside itself: the doors (``api``: run, validate, preview,
#: activities; ``cli``), the contract (``schemas``, ``result_schemas``, ``errors``), the
#: outputs wing (``outputs``: render) and the cost model (``cost``).
PUBLIC_MODULES = (
    "dea_engine",
    "dea_engine.api",
    "dea_engine.cli",
    "dea_engine.cost",
    "dea_engine.errors",
    "dea_engine.outputs",
    "dea_engine.result_schemas",
    "dea_engine.schemas",
)

__all__ = ["FieldProblem", "InputError", "__version__", "meshing_estimate", "run", "validate"]


def __getattr__(name: str):
    """``run`` and ``validate`` load the engine (numpy, scipy, trimesh: about a second)
    when first used, not on ``import dea_engine``: the ``dea`` command, and every worker
    process spawned from it, starts without paying for what it may not need (PEP 562)."""
    if name in ("run", "validate", "meshing_estimate"):
        from . import api

        return getattr(api, name)
    raise AttributeError(f"module 'dea_engine' has no attribute {name!r}")
