"""dea_engine: Discrete Element Analysis of joint contact (Kawai's rigid-body-spring model).

Units everywhere: millimetres (mm), newtons (N), megapascals (MPa = N/mm²), radians for
rotations inside the engine and degrees at the contract's edge where a name says ``_deg``.

The one door for scripts is ``run(request) -> result``, speaking ``CONTRACT.md``; the
stages behind it are, in pipeline order: ``schemas`` (the request contract) ->
``kinematics`` (seed eq. 1–5, 20–22) -> ``laws`` and ``springs`` (eq. 10–19, 26–29) ->
``solver`` (eq. 23–31 with contact iteration) -> ``results``.
"""

from .api import run, validate
from .errors import FieldProblem, InputError
from .version import __version__

__all__ = ["FieldProblem", "InputError", "__version__", "run", "validate"]
