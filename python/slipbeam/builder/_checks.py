"""Argument types of the builder and their checks.

The helpers and :class:`~slipbeam.builder.Beam` store their arguments through :class:`_Table`,
which converts each value (numpy scalars and arrays to Python values) and raises
:class:`BuilderTypeError`, naming the field, on a wrong type; values are checked by the core.
"""

from __future__ import annotations

import numbers
from collections.abc import Callable, Mapping
from typing import Any, Literal, TypeAlias

from slipbeam._core import ModelError

#: A table of the model file (a material, section, law, stud layout ...), as a dict.
Spec: TypeAlias = dict[str, Any]
#: Layer names (``layer`` of loads and of the controlled DOF).
LayerName: TypeAlias = Literal["steel", "concrete"]
#: Layer of a support: a layer, its alias (``a`` = steel, ``b`` / ``slab`` = concrete), or both.
SupportLayer: TypeAlias = Literal["steel", "concrete", "both", "a", "b", "slab"]
#: Degrees of freedom of a node of one layer.
Dof: TypeAlias = Literal["u", "v", "theta"]
#: Kinematics of the whole model.
Kinematics: TypeAlias = Literal["auto", "linear", "corotational"]


class BuilderTypeError(ModelError, TypeError):
    """A builder argument has the wrong type.

    It is both a :class:`TypeError` and a :class:`slipbeam.ModelError`, so code that handles
    invalid models catches it too; ``issues`` holds one ``(where, message)`` pair, where ``where``
    is the model-file path (``supports[1].x``) or the helper's argument (``steel_bilinear(fy=...)``).

    Examples
    --------
    >>> from slipbeam.builder import Beam
    >>> Beam(spans=["5000"])
    Traceback (most recent call last):
    ...
    slipbeam.builder.BuilderTypeError: beam.spans[0]: must be a number, got '5000' (str)
    """

    def __init__(self, where: str, message: str) -> None:
        super().__init__(f"{where}: {message}")
        self.issues = [(where, message)]

    def __reduce__(self) -> tuple[type[BuilderTypeError], tuple[str, str]]:
        return type(self), self.issues[0]  # picklable (e.g. raised in a worker process)


# Its public name, as before the package split: tracebacks and pickles say slipbeam.builder.BuilderTypeError.
BuilderTypeError.__module__ = "slipbeam.builder"


# --- conversion and type checks of arguments ---------------------------------------------------


def _show(value: object) -> str:
    return f"{value!r} ({type(value).__name__})"


def _num(value: Any, where: str) -> float:
    """A real number as a Python float (numpy scalars accepted; bool and str are not numbers)."""
    if isinstance(value, numbers.Real) and not isinstance(value, bool):
        return float(value)
    raise BuilderTypeError(where, f"must be a number, got {_show(value)}")


def _int(value: Any, where: str) -> int:
    """A whole number as a Python int (numpy integers accepted; not floats, not bool)."""
    if isinstance(value, numbers.Integral) and not isinstance(value, bool):
        return int(value)
    raise BuilderTypeError(where, f"must be a whole number, got {_show(value)}")


def _bool(value: Any, where: str) -> bool:
    """True or False (numpy booleans accepted; not 0/1, not text)."""
    if isinstance(value, bool) or type(value).__name__ == "bool_":
        return bool(value)
    raise BuilderTypeError(where, f"must be True or False, got {_show(value)}")


def _str(value: Any, where: str) -> str:
    if isinstance(value, str):
        return value
    raise BuilderTypeError(where, f"must be a string, got {_show(value)}")


def _list(values: Any, where: str, what: str) -> list[Any]:
    """A list, tuple or numpy array as a list (a string or a scalar is refused)."""
    if hasattr(values, "tolist") and not isinstance(values, list | tuple):
        values = values.tolist()
    if isinstance(values, list | tuple):
        return list(values)
    raise BuilderTypeError(where, f"must be a list of {what}, got {_show(values)}")


def _nums(values: Any, where: str) -> list[float]:
    return [_num(v, f"{where}[{i}]") for i, v in enumerate(_list(values, where, "numbers"))]


def _strs(values: Any, where: str) -> list[str]:
    return [_str(v, f"{where}[{i}]") for i, v in enumerate(_list(values, where, "strings"))]


def _points(values: Any, where: str) -> list[list[float]]:
    rows = _list(values, where, "[x, y] pairs")
    return [_nums(p, f"{where}[{i}]") for i, p in enumerate(rows)]


def _plain(obj: Any, where: str) -> Any:
    """A deep copy of nested dicts/lists made of JSON values (numpy values become Python values)."""
    if obj is None or isinstance(obj, bool | str):
        return obj
    if isinstance(obj, numbers.Integral):
        return int(obj)
    if isinstance(obj, numbers.Real):
        return float(obj)
    if isinstance(obj, Mapping):
        out: Spec = {}
        for k, v in obj.items():
            if not isinstance(k, str):
                raise BuilderTypeError(where or "(root)", f"keys must be strings, got {_show(k)}")
            out[k] = _plain(v, f"{where}.{k}" if where else k)
        return out
    if hasattr(obj, "tolist") or isinstance(obj, list | tuple):
        items = obj.tolist() if hasattr(obj, "tolist") else obj
        if not isinstance(items, list | tuple):
            return _plain(items, where)
        return [_plain(v, f"{where}[{i}]") for i, v in enumerate(items)]
    raise BuilderTypeError(where or "(root)", f"cannot be written to a model file: {_show(obj)}")


def _table(value: Any, where: str, hint: str = "") -> Spec:
    """A model-file table given as a mapping (e.g. the result of a helper), copied."""
    if isinstance(value, Mapping):
        out: Spec = _plain(value, where)
        return out
    message = f"must be a table (a dict), got {_show(value)}"
    raise BuilderTypeError(where, f"{message}; {hint}" if hint else message)


def _tables(values: Any, where: str) -> list[Spec]:
    return [_table(v, f"{where}[{i}]") for i, v in enumerate(_list(values, where, "tables"))]


_Conv: TypeAlias = Callable[[Any, str], Any]


class _Table:
    """Collects the keys given for one table, converted and type-checked; ``None`` = left out."""

    def __init__(self, where: str, *, call: bool = False, kind: str | None = None) -> None:
        self._where = where
        self._call = call
        self.spec: Spec = {} if kind is None else {"type": kind}

    def at(self, key: str) -> str:
        """Where a key is: ``helper(key=...)`` for a helper, ``path.key`` for a :class:`Beam` table."""
        if self._call:
            return f"{self._where}({key}=...)"
        return f"{self._where}.{key}" if self._where else key

    def need(self, key: str, value: Any, conv: _Conv) -> _Table:
        """A required key (``None`` is a type error)."""
        self.spec[key] = conv(value, self.at(key))
        return self

    def add(self, key: str, value: Any, conv: _Conv) -> _Table:
        """An optional key, left out when ``None`` (the core's default applies)."""
        if value is not None:
            self.spec[key] = conv(value, self.at(key))
        return self
