"""The foundation: how the cartilage's springs carry a frame's load.

One interface (``Foundation``, ``base.py``), two implementations, chosen by the
contract's ``cartilage.foundation``:

- ``winkler`` (``winkler.py``): independent springs, k = E'/h (seed eq. 10, 13), each
  frame by Newton–Raphson with the contact area (``dea_engine.solver``, eq. 23–31).
- ``layer`` (``layer.py``): the springs coupled as the bonded elastic layer they stand
  for (``layer_compliance.py``); linear cartilage on an articular surface only.

Both step through a cycle's frames the same way (``stepping.warm_started``). A new
foundation is a ``Foundation`` here and a name in ``schemas.Foundation``.
"""

from __future__ import annotations

from ..schemas import LinearCartilage, NonlinearCartilage
from .base import Foundation, Surface
from .layer import LAYER
from .winkler import WINKLER

#: The contract's ``cartilage.foundation`` -> its implementation.
FOUNDATIONS: dict[str, Foundation] = {f.name: f for f in (WINKLER, LAYER)}


def foundation_of(cartilage: LinearCartilage | NonlinearCartilage) -> Foundation:
    """The foundation a cartilage names."""
    return FOUNDATIONS[cartilage.foundation]


__all__ = ["FOUNDATIONS", "Foundation", "Surface", "foundation_of"]
