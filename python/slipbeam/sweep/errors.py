"""The error of an invalid sweep description, :class:`SweepError`, and the small checks that
raise it with the field path and a readable value.
"""

from __future__ import annotations

import json
import math
from collections.abc import Mapping, Sequence
from typing import Any

from slipbeam import _core


class SweepError(ValueError):
    """An invalid sweep description; the message starts with the field path.

    Attributes
    ----------
    field : str
        Where the problem is, e.g. ``sweep.parameters[1].distribution.std``.
    message : str
        What is wrong, e.g. ``must be > 0, got -1``.
    """

    def __init__(self, field: str, message: str) -> None:
        super().__init__(f"{field}: {message}")
        self.field = field
        self.message = message


# --------------------------------------------------------------------------------------------
# small validation helpers


def _show(value: Any) -> str:
    """A value as it reads in a message: ``-1`` for -1.0, ``"abc"`` for strings."""
    if isinstance(value, float) and value.is_integer() and abs(value) < 1e15:
        return str(int(value))
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int | float):
        return repr(value)
    try:
        return json.dumps(value, ensure_ascii=False)
    except (TypeError, ValueError):
        return repr(value)


def _is_number(value: Any) -> bool:
    return isinstance(value, int | float) and not isinstance(value, bool)


def _number(table: Mapping[str, Any], key: str, where: str, *, positive: bool = False) -> float:
    value = table[key]
    try:
        finite = _is_number(value) and math.isfinite(value)
    except OverflowError:  # an integer beyond floating point
        raise SweepError(
            f"{where}.{key}", f"must be a finite number, got an integer of {len(str(abs(value)))} digits"
        ) from None
    if not finite:
        raise SweepError(f"{where}.{key}", f"must be a finite number, got {_show(value)}")
    if positive and value <= 0:
        raise SweepError(f"{where}.{key}", f"must be > 0, got {_show(value)}")
    return float(value)


def _table(value: Any, where: str, example: str) -> Mapping[str, Any]:
    if not isinstance(value, Mapping):
        raise SweepError(where, f"must be a table like {example}, got {_show(value)}")
    return value


def _known_keys(table: Mapping[str, Any], allowed: Sequence[str], where: str) -> None:
    for key in table:
        if key not in allowed:
            expected = ", ".join(f"`{k}`" for k in allowed)
            raise SweepError(f"{where}.{key}", f"unknown field `{key}`, expected one of {expected}")


def _model_error_text(exc: _core.ModelError) -> str:
    issues = getattr(exc, "issues", None) or [("", str(exc))]
    return "; ".join(f"{p}: {m}" if p else m for p, m in issues)
