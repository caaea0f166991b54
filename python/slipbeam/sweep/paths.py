"""Paths into the model (``loads.0.fy``, ``loads[0].fy``): parsing and formatting them, setting
and reading the value at one, and the :class:`Parameter` that varies the value at a path.
"""

from __future__ import annotations

import copy
import re
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

from slipbeam.sweep.distributions import Distribution

Key = str | int


_SEGMENT = re.compile(r"(?P<key>[A-Za-z_][A-Za-z0-9_]*|\d+)(?P<idx>(?:\[\d+\])*)")


def parse_path(text: str) -> tuple[Key, ...]:
    """Splits a parameter path into keys and list indices.

    ``"loads.0.fy"`` and ``"loads[0].fy"`` both give ``("loads", 0, "fy")``.

    Raises
    ------
    ValueError
        If the path is empty or malformed.
    """
    if not isinstance(text, str) or not text.strip():
        raise ValueError('must be a non-empty text such as "layers.steel.section.material.fy"')
    keys: list[Key] = []
    for segment in text.strip().split("."):
        m = _SEGMENT.fullmatch(segment)
        if m is None:
            raise ValueError(
                f"{text!r} is not a path: use keys separated by dots and list indices as "
                f'numbers ("loads.0.fy" or "loads[0].fy"); bad part {segment!r}'
            )
        key = m["key"]
        keys.append(int(key) if key.isdigit() else key)
        keys += [int(i) for i in re.findall(r"\d+", m["idx"])]
    if isinstance(keys[0], int):
        raise ValueError(f"{text!r} starts with a list index: the model is a table")
    return tuple(keys)


def format_path(keys: Sequence[Key]) -> str:
    """The path in the model's own notation: ``loads[0].fy``."""
    out = ""
    for k in keys:
        out += f"[{k}]" if isinstance(k, int) else (f".{k}" if out else k)
    return out


class _PathError(Exception):
    pass


def _set_path(
    spec: dict[str, Any], keys: Sequence[Key], value: Any, defaults: Mapping[str, Any] | None = None
) -> None:
    """Sets ``spec[k0][k1]... = value``.

    A table missing on the way is taken from ``defaults`` (the normalised model, defaults filled
    in) when it is there, else created empty; list entries are never created.
    """
    node: Any = spec
    for depth, key in enumerate(keys):
        here = format_path(keys[:depth]) or "the model"
        last = depth == len(keys) - 1
        if isinstance(key, int):
            if not isinstance(node, list):
                raise _PathError(f"{here} is not a list, so it has no index {key}")
            if not 0 <= key < len(node):
                n = len(node)
                raise _PathError(f"{here} has {n} {'entry' if n == 1 else 'entries'}: no index {key}")
            if last:
                node[key] = value
            else:
                node = node[key]
            continue
        if not isinstance(node, dict):
            raise _PathError(f"{here} is not a table, so it has no field `{key}`")
        if last:
            node[key] = value
        elif key in node:
            node = node[key]
        else:
            default = _get_path(defaults, keys[: depth + 1])
            if isinstance(default, dict | list):
                node[key] = copy.deepcopy(default)
            elif isinstance(keys[depth + 1], int):
                raise _PathError(f"{format_path(keys[: depth + 1])} is not in the model (a list is needed)")
            else:
                node[key] = {}
            node = node[key]


def _get_path(spec: Any, keys: Sequence[Key]) -> Any:
    node = spec
    for key in keys:
        if isinstance(key, int) and isinstance(node, list) and 0 <= key < len(node):
            node = node[key]
        elif isinstance(key, str) and isinstance(node, dict) and key in node:
            node = node[key]
        else:
            return None
    return node


@dataclass(frozen=True)
class Parameter:
    """One varied input.

    Parameters
    ----------
    path : str
        Where it is in the model: ``layers.steel.section.material.fy``; list entries by index
        (``loads.0.fy`` or ``loads[0].fy``). Missing tables on the way are created.
    name : str
        Column name in the tables (default: the path as given).
    values : tuple, optional
        The values, for ``grid`` and ``list`` sampling (numbers, text, booleans or tables).
    distribution : Distribution, optional
        For ``lhs`` and ``random`` sampling.
    """

    path: str
    name: str
    values: tuple[Any, ...] | None = None
    distribution: Distribution | None = None

    @property
    def keys(self) -> tuple[Key, ...]:
        """The path split into keys and list indices."""
        return parse_path(self.path)

    def to_dict(self) -> dict[str, Any]:
        """The parameter as in the sweep file."""
        doc: dict[str, Any] = {"path": self.path}
        if self.name != self.path:
            doc["name"] = self.name
        if self.values is not None:
            doc["values"] = list(self.values)
        if self.distribution is not None:
            doc["distribution"] = self.distribution.to_dict()
        return doc
