"""The one error a caller sees for bad input: every problem with its JSON path."""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass


@dataclass(frozen=True)
class FieldProblem:
    """One problem with a request: ``field`` is a JSON path such as ``interfaces[0].areas_mm2[3]``."""

    field: str
    message: str

    def __str__(self) -> str:
        return f"{self.field}: {self.message}" if self.field else self.message


class InputError(ValueError):
    """A request that cannot be computed; ``problems`` names each bad field and why."""

    def __init__(self, problems: Iterable[FieldProblem]):
        self.problems: tuple[FieldProblem, ...] = tuple(problems)
        super().__init__("; ".join(str(p) for p in self.problems))

    @classmethod
    def at(cls, field: str, message: str) -> InputError:
        return cls([FieldProblem(field, message)])

    def as_dicts(self) -> list[dict[str, str]]:
        return [{"field": p.field, "message": p.message} for p in self.problems]


def json_path(parts: Sequence[str | int]) -> str:
    """``("interfaces", 0, "areas_mm2", 3)`` -> ``"interfaces[0].areas_mm2[3]"``."""
    out = ""
    for part in parts:
        if isinstance(part, int):
            out += f"[{part}]"
        else:
            out += f".{part}" if out else str(part)
    return out


class NothingToDraw(Exception):
    """A result that has no picture or export of the kind asked for: not a hip result, no
    case that converged, a study member it does not have, no converged cross-check. The
    result's state, not the caller's mistake (the service answers 409)."""
