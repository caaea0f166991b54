"""Parametric sweeps and Monte Carlo runs of a model.

A sweep is a base model, a list of parameters addressed by their path in the model
(``layers.steel.section.material.fy``, ``loads.0.fy`` or ``loads[0].fy``), a sampling method
(``grid``, ``list``, ``lhs`` or ``random``) and named outputs (``peak_load``,
``deflection_at_peak``, ``max_slip``, ``slip_at_load:250e3``, any scalar of the run summary, ...).
Every run gives one row of a table; a run that fails (an invalid parameter value, an error) or
stops early is recorded with its reason and never stops the sweep.

The samples are drawn once, up front, from ``numpy.random.Generator(PCG64(seed))``, and the rows
are ordered by run index, so the table is the same whatever the backend (serial, a local process
pool, a Dask cluster) and the number of workers. The file format, the outputs and the backends are
described in ``docs/sweeps.md``.

Examples
--------
>>> from slipbeam.sweep import Sweep, run_sweep
>>> sweep = Sweep.from_dict({
...     "model": "examples/newmark.toml",
...     "sampling": {"method": "grid"},
...     "parameters": [{"path": "loads.0.fy", "values": [-50e3, -100e3]}],
...     "outputs": {"names": ["peak_load", "deflection_at_peak"]},
... })
>>> result = run_sweep(sweep, backend="serial")
>>> [round(row["deflection_at_peak"], 3) for row in result.rows]
[2.065, 4.13]
"""

from __future__ import annotations

import asyncio
import collections
import copy
import csv
import ctypes
import functools
import importlib
import io
import itertools
import json
import math
import multiprocessing
import os
import re
import secrets
import signal
import statistics
import sys
import threading
import time
from abc import ABC, abstractmethod
from collections.abc import Callable, Iterator, Mapping, Sequence
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path
from typing import Any, ClassVar

import click
import numpy as np

from slipbeam import _core
from slipbeam import outdir as _outdir
from slipbeam._files import read_input_text
from slipbeam.model import Model
from slipbeam.output import summary_document
from slipbeam.results import Results

__all__ = [
    "BACKENDS",
    "DEFAULT_OUTPUTS",
    "MAX_ATTEMPTS",
    "METHODS",
    "OUTPUTS",
    "PARAMETRISED_OUTPUTS",
    "SCHEDULER_TIMEOUT",
    "Distribution",
    "LogNormal",
    "Normal",
    "Parameter",
    "Point",
    "SchedulerError",
    "Sweep",
    "SweepError",
    "SweepInterrupted",
    "SweepResult",
    "Uniform",
    "format_path",
    "parse_path",
    "run_sweep",
    "summary_fields",
    "sweep_command",
]

#: Sampling methods.
METHODS = ("grid", "list", "lhs", "random")
#: Where the runs are executed.
BACKENDS = ("process", "serial", "dask")
#: Outputs without argument: name → meaning [unit].
OUTPUTS: dict[str, str] = {
    "peak_load": "largest total transverse load along the path: P_ref × max λ [N]",
    "final_load": "total transverse load at the last converged step: P_ref × λ_last [N]",
    "deflection_at_peak": "deflection at the reference point at the peak-load step [mm, downward +]",
    "final_deflection": "deflection at the reference point at the last converged step [mm]",
    "max_slip": "largest |slip| at the nodes over all converged steps [mm]",
    "max_uplift": "largest separation (gap > 0) at the nodes over all converged steps, ≥ 0 [mm]",
    "max_penetration": "largest penetration over all steps, ≥ 0: the contact check (21 samples "
    "per element) or a negative nodal gap [mm]",
    "completed": "true if the analysis reached its target",
    "stopped": "why the analysis stopped early (empty if it completed)",
    "n_steps": "number of converged steps",
}
#: Outputs with an argument after a colon (``slip_at_load:250e3``): name → meaning [unit].
PARAMETRISED_OUTPUTS: dict[str, str] = {
    "slip_at_load": "largest |slip| at the nodes when the load first reaches P [N] (interpolated) [mm]",
    "deflection_at_load": "reference-point deflection when the load first reaches P [N] [mm]",
    "load_at_deflection": "load when the reference-point deflection first reaches d [mm] [N]",
    "event_load": "load at the first event whose description contains the text, e.g. "
    '"event_load:steel yields" [N]',
}
#: Outputs when the sweep file names none.
DEFAULT_OUTPUTS = ("peak_load", "deflection_at_peak", "max_slip", "max_uplift", "max_penetration", "n_steps")
#: Columns of every row before the parameters and after them.
_LEAD_COLUMNS, _STATUS_COLUMNS = ("run",), ("status", "reason")
#: A typo guard: a grid that large is almost certainly a mistake.
MAX_RUNS = 1_000_000

EXIT_NONE_COMPLETED, EXIT_USAGE, EXIT_SWEEP, EXIT_IO, EXIT_INTERRUPTED = 1, 2, 3, 4, 130

Key = str | int
ProgressCallback = Callable[[int, int], object]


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


# --------------------------------------------------------------------------------------------
# distributions


class Distribution(ABC):
    """A continuous distribution of one parameter (see :class:`Normal`, :class:`LogNormal`,
    :class:`Uniform`).

    Subclasses give the inverse CDF :meth:`ppf` (used by Latin hypercube sampling), the
    :meth:`cdf`, direct sampling :meth:`draw` (used by random sampling) and :meth:`to_dict`
    (the sweep-file form).
    """

    kind: ClassVar[str] = ""

    @abstractmethod
    def ppf(self, u: np.ndarray) -> np.ndarray:
        """Inverse CDF at probabilities ``u`` in (0, 1)."""

    @abstractmethod
    def cdf(self, x: np.ndarray) -> np.ndarray:
        """CDF at ``x``."""

    @abstractmethod
    def draw(self, rng: np.random.Generator, n: int) -> np.ndarray:
        """``n`` independent samples drawn with ``rng``."""

    def median(self) -> float:
        """The median (the value used to check the parameter path against the model)."""
        return float(self.ppf(np.array([0.5]))[0])

    @abstractmethod
    def to_dict(self) -> dict[str, Any]:
        """The distribution as in the sweep file."""


@dataclass(frozen=True)
class Normal(Distribution):
    """Normal distribution ``{ type = "normal", mean, std }`` (std > 0)."""

    mean: float
    std: float
    kind: ClassVar[str] = "normal"

    def ppf(self, u: np.ndarray) -> np.ndarray:
        d = statistics.NormalDist(self.mean, self.std)
        return np.array([d.inv_cdf(float(p)) for p in np.ravel(u)]).reshape(np.shape(u))

    def cdf(self, x: np.ndarray) -> np.ndarray:
        d = statistics.NormalDist(self.mean, self.std)
        return np.array([d.cdf(float(v)) for v in np.ravel(x)]).reshape(np.shape(x))

    def draw(self, rng: np.random.Generator, n: int) -> np.ndarray:
        return rng.normal(self.mean, self.std, n)

    def to_dict(self) -> dict[str, Any]:
        return {"type": "normal", "mean": self.mean, "std": self.std}


@dataclass(frozen=True)
class LogNormal(Distribution):
    """Lognormal distribution: ln X is normal with mean ``mu`` and standard deviation ``sigma``.

    In a sweep file (:meth:`from_moments`) give exactly one of ``median`` and ``mean`` (> 0) and
    exactly one of ``cov`` (coefficient of variation of X, > 0) and ``sigma`` (standard deviation
    of ln X, > 0): σ = √(ln(1 + cov²)), μ = ln(median) or ln(mean) − σ²/2.
    """

    mu: float
    sigma: float
    given: tuple[tuple[str, float], ...] = ()
    kind: ClassVar[str] = "lognormal"

    @classmethod
    def from_moments(
        cls,
        *,
        median: float | None = None,
        mean: float | None = None,
        cov: float | None = None,
        sigma: float | None = None,
    ) -> LogNormal:
        """From the median or the mean of X, and the CoV of X or the σ of ln X."""
        if (median is None) == (mean is None) or (cov is None) == (sigma is None):
            raise ValueError("give one of median and mean, and one of cov and sigma")
        if sigma is not None:
            s = sigma
        else:
            c = float(cov)  # type: ignore[arg-type]
            # beyond 1e150 cov² would overflow: ln(1 + cov²) = 2 ln cov + ln(1 + cov⁻²)
            s = math.sqrt(math.log1p(c * c) if c < 1e150 else 2 * math.log(c) + math.log1p(c**-2))
        mu = math.log(median) if median is not None else math.log(mean) - s * s / 2  # type: ignore[arg-type]
        given = {"median": median, "mean": mean, "cov": cov, "sigma": sigma}
        return cls(mu, s, tuple((k, v) for k, v in given.items() if v is not None))

    def ppf(self, u: np.ndarray) -> np.ndarray:
        return np.exp(self.mu + self.sigma * Normal(0.0, 1.0).ppf(u))

    def cdf(self, x: np.ndarray) -> np.ndarray:
        return Normal(self.mu, self.sigma).cdf(np.log(np.asarray(x, dtype=float)))

    def draw(self, rng: np.random.Generator, n: int) -> np.ndarray:
        return rng.lognormal(self.mu, self.sigma, n)

    def median(self) -> float:
        return math.exp(self.mu)

    def to_dict(self) -> dict[str, Any]:
        given = dict(self.given) if self.given else {"median": math.exp(self.mu), "sigma": self.sigma}
        return {"type": "lognormal", **given}


@dataclass(frozen=True)
class Uniform(Distribution):
    """Uniform distribution ``{ type = "uniform", low, high }`` (low < high)."""

    low: float
    high: float
    kind: ClassVar[str] = "uniform"

    def ppf(self, u: np.ndarray) -> np.ndarray:
        return self.low + (self.high - self.low) * np.asarray(u, dtype=float)

    def cdf(self, x: np.ndarray) -> np.ndarray:
        return np.clip((np.asarray(x, dtype=float) - self.low) / (self.high - self.low), 0.0, 1.0)

    def draw(self, rng: np.random.Generator, n: int) -> np.ndarray:
        return rng.uniform(self.low, self.high, n)

    def to_dict(self) -> dict[str, Any]:
        return {"type": "uniform", "low": self.low, "high": self.high}


_DISTRIBUTION_KEYS = {
    "normal": ("type", "mean", "std"),
    "lognormal": ("type", "median", "mean", "cov", "sigma"),
    "uniform": ("type", "low", "high"),
}


def _parse_distribution(value: Any, where: str) -> Distribution:
    if isinstance(value, Distribution):
        return _check_distribution(value, where)
    table = _table(value, where, '{ type = "normal", mean = 240, std = 12 }')
    kind = table.get("type")
    if kind not in _DISTRIBUTION_KEYS:
        expected = ", ".join(f'"{k}"' for k in _DISTRIBUTION_KEYS)
        got = "nothing" if kind is None else _show(kind)
        raise SweepError(f"{where}.type", f"must be one of {expected}, got {got}")
    _known_keys(table, _DISTRIBUTION_KEYS[kind], where)

    def need(key: str, positive: bool = False) -> float:
        if key not in table:
            raise SweepError(f"{where}.{key}", f"required for a {kind} distribution")
        return _number(table, key, where, positive=positive)

    if kind == "normal":
        return _check_distribution(Normal(need("mean"), need("std", positive=True)), where)
    if kind == "uniform":
        low, high = need("low"), need("high")
        if not high > low:
            raise SweepError(f"{where}.high", f"must be > low = {_show(low)}, got {_show(high)}")
        return _check_distribution(Uniform(low, high), where)
    centre = [k for k in ("median", "mean") if k in table]
    spread = [k for k in ("cov", "sigma") if k in table]
    if len(centre) != 1:
        raise SweepError(where, "a lognormal distribution needs exactly one of `median` and `mean`")
    if len(spread) != 1:
        raise SweepError(where, "a lognormal distribution needs exactly one of `cov` and `sigma`")
    c = _number(table, centre[0], where, positive=True)
    s = _number(table, spread[0], where, positive=True)
    return _check_distribution(LogNormal.from_moments(**{centre[0]: c, spread[0]: s}), where)


def _check_distribution(dist: Distribution, where: str) -> Distribution:
    """Refuses a distribution that floating point cannot sample: parameters that are not finite
    numbers, a uniform width ``high − low`` that overflows, a lognormal whose ln X parameters
    overflow. (Samples that are not finite are refused when they are drawn, :meth:`Sweep._draw`.)"""
    if isinstance(dist, Normal):
        fields: dict[str, Any] = {"mean": dist.mean, "std": dist.std}
    elif isinstance(dist, Uniform):
        fields = {"low": dist.low, "high": dist.high}
    elif isinstance(dist, LogNormal):
        fields = {"mu": dist.mu, "sigma": dist.sigma}
    else:
        return dist  # a user's own Distribution: its samples are checked when drawn
    for key, value in fields.items():
        if not _is_number(value) or not math.isfinite(value):
            if isinstance(dist, LogNormal) and key == "mu" and dist.given:
                given = dict(dist.given)  # μ = ln(mean) − σ²/2 overflowed: name what was given
                spread = "sigma" if "sigma" in given else "cov"
                raise SweepError(
                    f"{where}.{spread}",
                    f"too large for a lognormal: μ = ln(mean) − σ²/2 with σ = {dist.sigma!r} is not a "
                    f"finite number, got {_show(given[spread])}",
                )
            raise SweepError(f"{where}.{key}", f"must be a finite number, got {_show(value)}")
    if isinstance(dist, Normal | LogNormal) and fields["std" if isinstance(dist, Normal) else "sigma"] <= 0:
        key = "std" if isinstance(dist, Normal) else "sigma"
        raise SweepError(f"{where}.{key}", f"must be > 0, got {_show(fields[key])}")
    if isinstance(dist, Uniform):
        if not dist.high > dist.low:
            raise SweepError(f"{where}.high", f"must be > low = {_show(dist.low)}, got {_show(dist.high)}")
        if not math.isfinite(dist.high - dist.low):
            raise SweepError(
                where,
                f"high − low must be finite, got {_show(dist.high)} − ({_show(dist.low)}) = "
                f"{dist.high - dist.low!r}: narrow the range",
            )
    return dist


# --------------------------------------------------------------------------------------------
# paths into the model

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


# --------------------------------------------------------------------------------------------
# parameters, outputs, the reference point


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


@dataclass(frozen=True)
class Point:
    """The reference point of the deflection outputs: position ``x`` [mm] and ``layer``."""

    x: float
    layer: str = "steel"


@dataclass(frozen=True)
class _Output:
    name: str  # column name, as given
    kind: str  # builtin, parametrised or summary name
    arg: float | str | None = None


def _parse_output(name: Any, where: str) -> _Output:
    if not isinstance(name, str) or not name.strip():
        raise SweepError(where, f'must be an output name such as "peak_load", got {_show(name)}')
    text = name.strip()
    if text in OUTPUTS:
        return _Output(text, text)
    summary = re.sub(r"\[(\d+)\]", r".\1", text)
    if summary.split(".")[0] in summary_fields():
        return _Output(text, "summary", summary)
    kind, colon, arg = text.partition(":")
    if colon and kind.strip() in PARAMETRISED_OUTPUTS:
        kind, arg = kind.strip(), arg.strip()
        if kind == "event_load":
            if not arg:
                raise SweepError(
                    where, 'event_load needs a text after the colon, e.g. "event_load:steel yields"'
                )
            return _Output(text, kind, arg)
        what = "a deflection [mm]" if kind == "load_at_deflection" else "a load [N]"
        try:
            value = float(arg)
        except ValueError:
            value = math.nan
        if not (math.isfinite(value) and value > 0):
            raise SweepError(
                where, f'{kind} needs {what} > 0 after the colon, e.g. "{kind}:250e3", got {arg!r}'
            )
        return _Output(text, kind, value)
    available = [*OUTPUTS, *(f"{k}:<value>" for k in PARAMETRISED_OUTPUTS)]
    available += [k for k in summary_fields() if k not in OUTPUTS]
    raise SweepError(
        where,
        f"unknown output {text!r}; available: {', '.join(available)} "
        "(entries of a list or table of the summary as name.0 or name.key)",
    )


#: A tiny elastic beam whose summary shows which fields :func:`summary_document` has.
_PROBE_MODEL: dict[str, Any] = {
    "beam": {"spans": [1000.0]},
    "layers": {
        "steel": {"h": 50.0, "section": {"type": "elastic", "E": 2e5, "A": 1e3, "I": 1e6}},
        "concrete": {"h": 25.0, "section": {"type": "elastic", "E": 3e4, "A": 1e4, "I": 1e6}},
    },
    "connection": {"shear": {"type": "linear", "k": 10.0}, "uplift": {"type": "linear", "k": 1e4}},
    "supports": [{"x": 0.0, "type": "pin"}, {"x": 1000.0, "type": "roller"}],
    "loads": [{"type": "point", "x": 500.0, "fy": -1.0}],
    "mesh": {"elements_per_span": 2},
}
#: Used if the probe cannot run.
_SUMMARY_FALLBACK = (
    "title", "completed", "stopped", "ended", "steps", "load_factor", "newton_iterations",
    "max_deflection_mm", "max_deflection_x_mm", "max_abs_slip_mm", "end_slips_mm", "gap_range_mm",
    "peak_load_factor", "max_penetration_mm",
)  # fmt: skip


@functools.cache
def summary_fields() -> tuple[str, ...]:
    """Names of the fields of :func:`slipbeam.output.summary_document` (``summary.json``) of a
    completed run; each is an output of a sweep, list and table entries as ``name.0`` /
    ``name.key``.

    Read from the summary of a tiny elastic model (run once per process), so it follows the
    summary as it grows.
    """
    try:
        return tuple(summary_document(Model.from_dict(_PROBE_MODEL).run()))
    except Exception:  # pragma: no cover - the probe is a valid model
        return _SUMMARY_FALLBACK


# --------------------------------------------------------------------------------------------
# the sweep


def _toml_loads(text: str) -> dict[str, Any]:
    for name in ("tomllib", "tomli"):
        try:
            module = importlib.import_module(name)
        except ModuleNotFoundError:
            continue
        result: dict[str, Any] = module.loads(text)
        return result
    raise SweepError("sweep", "reading TOML needs Python ≥ 3.11 or the tomli package (pip install tomli)")


def _read_document(path: Path, where: str) -> dict[str, Any]:
    """A TOML or JSON file as a dict (raises OSError if unreadable, not a regular file or above
    64 MiB, SweepError if malformed)."""
    try:
        text = read_input_text(path)
    except UnicodeDecodeError:
        raise SweepError(where, f"{path}: not a UTF-8 text file") from None
    if path.suffix.lower() == ".json":
        try:
            doc = json.loads(text)
        except json.JSONDecodeError as exc:
            raise SweepError(where, f"{path}: not valid JSON: {exc}") from None
    else:
        try:
            doc = _toml_loads(text)
        except ValueError as exc:  # tomllib.TOMLDecodeError
            if isinstance(exc, SweepError):
                raise
            raise SweepError(where, f"{path}: not valid TOML: {exc}") from None
    if not isinstance(doc, dict):
        raise SweepError(where, f"{path}: must be a table at the top level")
    return doc


def _model_error_text(exc: _core.ModelError) -> str:
    issues = getattr(exc, "issues", None) or [("", str(exc))]
    return "; ".join(f"{p}: {m}" if p else m for p, m in issues)


class Sweep:
    """A parametric sweep or Monte Carlo study of a model.

    Parameters
    ----------
    model : Model, dict, str or Path
        The base model: a :class:`slipbeam.Model`, a model dict, or a model file (TOML/JSON;
        relative to ``base_dir``). Parameters are applied to the model as written (a dict or the
        file's own tables), so defaults derived from other fields follow the varied values.
    parameters : sequence of Parameter or dict
        The varied inputs; dicts have the keys of a ``[[parameters]]`` table (``path``, ``name``,
        ``values`` or ``distribution``).
    method : {"grid", "list", "lhs", "random"}
        ``grid``: every combination of the parameters' values (the first parameter varies
        slowest); ``list``: the i-th values of all parameters together; ``lhs``: Latin
        hypercube samples of the distributions; ``random``: independent random samples.
    samples : int, optional
        Number of runs of ``lhs`` and ``random``.
    seed : int, optional
        Seed of ``numpy.random.default_rng``; drawn (and recorded in :meth:`to_dict`) if omitted.
    outputs : sequence of str, optional
        Output names (default :data:`DEFAULT_OUTPUTS`).
    point : Point or dict, optional
        Reference point of the deflection outputs (default: the analysis control point, else the
        point load with the largest |fy| on its layer, else the middle of the first span on the
        steel).
    base_dir : str or Path, optional
        Folder that a relative model path is relative to (default: the current folder).

    Raises
    ------
    SweepError
        If a field is invalid; the message names it (``sweep.parameters[1].distribution.std:
        must be > 0, got -1``). An invalid base model is reported under ``sweep.model``.
    OSError
        If the model file cannot be read.

    Examples
    --------
    >>> from slipbeam.sweep import Sweep
    >>> s = Sweep("examples/newmark.toml", [{"path": "loads.0.fy", "values": [-1e3, -2e3]},
    ...                                    {"path": "connection.shear.k", "values": [50, 100, 200]}])
    >>> s.n_runs
    6
    >>> s.samples()[1]
    {'run': 1, 'loads.0.fy': -1000.0, 'connection.shear.k': 100}
    """

    def __init__(
        self,
        model: Model | Mapping[str, Any] | str | Path,
        parameters: Sequence[Parameter | Mapping[str, Any]],
        *,
        method: str = "grid",
        samples: int | None = None,
        seed: int | None = None,
        outputs: Sequence[str] | None = None,
        point: Point | Mapping[str, Any] | None = None,
        base_dir: str | Path | None = None,
        title: str | None = None,
    ) -> None:
        self.title = title
        self.model_file: Path | None = None
        self._defaults: dict[str, Any] = {}
        self._model = self._load_model(model, Path(base_dir) if base_dir is not None else Path.cwd())
        if method not in METHODS:
            expected = ", ".join(f'"{m}"' for m in METHODS)
            raise SweepError("sweep.sampling.method", f"must be one of {expected}, got {_show(method)}")
        self.method = method
        self.n_samples = self._check_samples(samples)
        self.seed = self._check_seed(seed)
        if parameters is None:
            raise SweepError("sweep.parameters", "required: at least one [[parameters]] table with a path")
        if isinstance(parameters, str | bytes | Mapping) or not isinstance(parameters, Sequence):
            raise SweepError("sweep.parameters", "must be a list of [[parameters]] tables")
        if not parameters:
            raise SweepError("sweep.parameters", "give at least one parameter ([[parameters]] with a path)")
        self.parameters: tuple[Parameter, ...] = tuple(
            self._parse_parameter(p, f"sweep.parameters[{i}]") for i, p in enumerate(parameters)
        )
        self._check_parameters()
        self.point = self._parse_point(point)
        self.outputs: tuple[str, ...] = tuple(self._parse_outputs(outputs))
        self._values = self._draw()

    # ---- construction ------------------------------------------------------------------------

    @classmethod
    def from_dict(cls, doc: Mapping[str, Any], base_dir: str | Path | None = None) -> Sweep:
        """A sweep from the tables of a sweep file.

        Parameters
        ----------
        doc : dict
            ``model``, ``[sampling]``, ``[[parameters]]``, ``[outputs]`` and optional ``title``
            (see ``docs/sweeps.md``). ``model`` is a path or an inline model table.
        base_dir : str or Path, optional
            Folder a relative ``model`` path is relative to (default: the current folder).
        """
        doc = _table(doc, "sweep", "{ model = ..., sampling = ..., parameters = [...] }")
        _known_keys(doc, ("title", "model", "sampling", "parameters", "outputs"), "sweep")
        if "model" not in doc:
            raise SweepError("sweep.model", 'required: the model file, e.g. model = "pi4.toml"')
        sampling = _table(doc.get("sampling", {}), "sweep.sampling", '{ method = "grid" }')
        _known_keys(sampling, ("method", "samples", "seed"), "sweep.sampling")
        outputs = _table(doc.get("outputs", {}), "sweep.outputs", '{ names = ["peak_load"] }')
        _known_keys(outputs, ("names", "point"), "sweep.outputs")
        names = outputs.get("names")
        if names is not None and (isinstance(names, str) or not isinstance(names, Sequence)):
            raise SweepError(
                "sweep.outputs.names", f'must be a list of names like ["peak_load"], got {_show(names)}'
            )
        title = doc.get("title")
        if title is not None and not isinstance(title, str):
            raise SweepError("sweep.title", f"must be a text, got {_show(title)}")
        return cls(
            doc["model"],
            doc.get("parameters"),  # type: ignore[arg-type]
            method=sampling.get("method", "grid"),
            samples=sampling.get("samples"),
            seed=sampling.get("seed"),
            outputs=names,
            point=outputs.get("point"),
            base_dir=base_dir,
            title=title,
        )

    @classmethod
    def from_file(cls, path: str | Path) -> Sweep:
        """A sweep from a TOML (or ``.json``) sweep file; the model path is relative to it.

        Raises
        ------
        SweepError
            If the file is not valid TOML/JSON or a field is invalid.
        OSError
            If the sweep file or the model file cannot be read.
        """
        p = Path(path)
        doc = _read_document(p, "sweep")
        return cls.from_dict(doc, base_dir=p.resolve().parent)

    def _load_model(self, model: Any, base_dir: Path) -> dict[str, Any]:
        if isinstance(model, Model):
            try:
                model.check()
            except _core.ModelError as exc:
                raise SweepError("sweep.model", f"the model: {_model_error_text(exc)}") from None
            self._defaults = model.spec
            return model.spec
        if isinstance(model, Mapping):
            raw = copy.deepcopy(dict(model))
            label = "the inline model"
        elif isinstance(model, str | Path):
            path = Path(model)
            if path.suffix.lower() not in (".toml", ".json"):
                raise SweepError(
                    "sweep.model",
                    f"must name a model file ending in .toml or .json (relative to the sweep file), "
                    f"got {_show(model)}",
                )
            if not path.is_absolute():
                path = base_dir / path
            self.model_file = path.resolve()
            raw = _read_document(path, "sweep.model")  # OSError if unreadable
            label = str(model)
            try:  # the model's own reader: TOML/JSON-specific checks (duplicate keys, ...)
                Model.from_file(path)
            except _core.ModelError as exc:
                raise SweepError("sweep.model", f"{label}: {_model_error_text(exc)}") from None
        else:
            raise SweepError("sweep.model", f"must be a model file name or a model table, got {_show(model)}")
        try:
            base = Model.from_dict(raw)
            base.check()  # the values too (E > 0, ...), and mechanisms
            self._defaults = base.spec
        except _core.ModelError as exc:
            raise SweepError("sweep.model", f"{label}: {_model_error_text(exc)}") from None
        return raw

    def _check_samples(self, samples: Any) -> int | None:
        where = "sweep.sampling.samples"
        if self.method in ("grid", "list"):
            if samples is not None:
                raise SweepError(
                    where, f'only for "lhs" and "random" ("{self.method}" runs every value given)'
                )
            return None
        if samples is None:
            raise SweepError(where, f'required for method "{self.method}": the number of runs')
        if not isinstance(samples, int) or isinstance(samples, bool) or samples < 1:
            shown = repr(samples) if isinstance(samples, float) else _show(samples)
            raise SweepError(where, f"must be a whole number ≥ 1, got {shown}")
        if samples > MAX_RUNS:
            raise SweepError(where, f"must be ≤ {MAX_RUNS}, got {samples}")
        return samples

    @staticmethod
    def _check_seed(seed: Any) -> int:
        if seed is None:
            return secrets.randbits(63)
        if not isinstance(seed, int) or isinstance(seed, bool) or seed < 0:
            shown = repr(seed) if isinstance(seed, float) else _show(seed)
            raise SweepError("sweep.sampling.seed", f"must be a whole number ≥ 0, got {shown}")
        return seed

    def _parse_parameter(self, p: Parameter | Mapping[str, Any], where: str) -> Parameter:
        if isinstance(p, Parameter):
            given = {"path": p.path, "name": p.name, "values": p.values, "distribution": p.distribution}
            table: Mapping[str, Any] = {k: v for k, v in given.items() if v is not None}
        else:
            table = _table(p, where, '{ path = "layers.steel.section.material.fy", values = [235, 355] }')
        _known_keys(table, ("path", "name", "values", "distribution"), where)
        if "path" not in table:
            raise SweepError(f"{where}.path", 'required: where the value goes, e.g. "loads.0.fy"')
        path = table["path"]
        try:
            keys = parse_path(path)
        except ValueError as exc:
            raise SweepError(f"{where}.path", str(exc)) from None
        name = table.get("name", path)
        if not isinstance(name, str) or not name.strip():
            raise SweepError(f"{where}.name", f"must be a non-empty text, got {_show(name)}")
        values, dist = table.get("values"), table.get("distribution")
        if self.method in ("grid", "list"):
            if dist is not None:
                raise SweepError(
                    f"{where}.distribution",
                    f'method "{self.method}" takes `values`; distributions are for "lhs" and "random"',
                )
            if values is None:
                raise SweepError(f"{where}.values", f'required for method "{self.method}"')
            if isinstance(values, str | bytes | Mapping) or not isinstance(values, Sequence) or not values:
                raise SweepError(f"{where}.values", f"must be a non-empty list, got {_show(values)}")
            for j, v in enumerate(values):
                if v is None or (isinstance(v, float) and not math.isfinite(v)):
                    raise SweepError(f"{where}.values[{j}]", f"must be a finite value, got {_show(v)}")
                if isinstance(v, int) and not isinstance(v, bool) and abs(v) > 2**1023:
                    digits = len(str(abs(v)))
                    raise SweepError(
                        f"{where}.values[{j}]", f"must be a finite value, got an integer of {digits} digits"
                    )
            param = Parameter(path, name, values=tuple(values))
        else:
            if values is not None:
                raise SweepError(
                    f"{where}.values",
                    f'method "{self.method}" samples a `distribution`; `values` are for "grid" and "list"',
                )
            if dist is None:
                raise SweepError(f"{where}.distribution", f'required for method "{self.method}"')
            param = Parameter(path, name, distribution=_parse_distribution(dist, f"{where}.distribution"))
        self._check_against_model(param, keys, where)
        return param

    def _check_against_model(self, param: Parameter, keys: tuple[Key, ...], where: str) -> None:
        """Applies the parameter's values (or its median) alone to the base model: a path the
        model does not have is an error of the sweep; other rejected values fail their runs."""
        canon = format_path(keys)
        trials = list(param.values) if param.values is not None else [param.distribution.median()]  # type: ignore[union-attr]
        seen: set[str] = set()
        for value in trials:
            token = _show(value)
            if token in seen:
                continue
            seen.add(token)
            spec = copy.deepcopy(self._model)
            try:
                _set_path(spec, keys, value, self._defaults)
            except _PathError as exc:
                raise SweepError(f"{where}.path", str(exc)) from None
            try:
                Model.from_dict(spec)
            except _core.ModelError as exc:
                for p, m in getattr(exc, "issues", None) or []:
                    on_path = p == "" or canon == p or canon.startswith((p + ".", p + "["))
                    if on_path and "unknown field" in m:
                        raise SweepError(
                            f"{where}.path", f"{param.path} is not in the model: {p}: {m}"
                        ) from None
                    if param.distribution is not None and p == canon and "invalid type" in m:
                        raise SweepError(
                            f"{where}.distribution",
                            f"{p} does not take a number drawn from a distribution: {m}",
                        ) from None

    def _check_parameters(self) -> None:
        seen: dict[str, int] = {}
        for i, p in enumerate(self.parameters):
            canon = format_path(p.keys)
            for other, j in seen.items():
                if (
                    canon == other
                    or canon.startswith((other + ".", other + "["))
                    or other.startswith((canon + ".", canon + "["))
                ):
                    raise SweepError(
                        f"sweep.parameters[{i}].path",
                        f"{p.path} overlaps {self.parameters[j].path} of sweep.parameters[{j}]",
                    )
            seen[canon] = i
        names: dict[str, int] = {}
        for i, p in enumerate(self.parameters):
            if p.name in names:
                raise SweepError(
                    f"sweep.parameters[{i}].name",
                    f"{p.name!r} is already the name of sweep.parameters[{names[p.name]}]",
                )
            if p.name in (*_LEAD_COLUMNS, *_STATUS_COLUMNS):
                raise SweepError(f"sweep.parameters[{i}].name", f"{p.name!r} is reserved for a table column")
            names[p.name] = i
        if self.method == "list":
            n0 = len(self.parameters[0].values or ())
            for i, p in enumerate(self.parameters[1:], start=1):
                if len(p.values or ()) != n0:
                    raise SweepError(
                        f"sweep.parameters[{i}].values",
                        f'method "list" takes the i-th value of every parameter together: '
                        f"{len(p.values or ())} values here, {n0} in sweep.parameters[0]",
                    )
        if self.method == "grid":
            n = math.prod(len(p.values or ()) for p in self.parameters)
            if n > MAX_RUNS:
                raise SweepError("sweep.parameters", f"the grid has {n} combinations, more than {MAX_RUNS}")

    def _parse_point(self, point: Any) -> Point | None:
        where = "sweep.outputs.point"
        if point is None or isinstance(point, Point):
            table = None if point is None else {"x": point.x, "layer": point.layer}
        else:
            table = dict(_table(point, where, '{ x = 2500, layer = "steel" }'))
        if table is None:
            return None
        _known_keys(table, ("x", "layer"), where)
        if "x" not in table:
            raise SweepError(f"{where}.x", "required: the position of the reference point [mm]")
        x = _number(table, "x", where)
        length = sum(float(s) for s in _get_path(self._model, ("beam", "spans")) or [])
        if not 0 <= x <= length:
            raise SweepError(
                f"{where}.x", f"must lie on the beam (0 ≤ x ≤ {_show(length)} mm), got {_show(x)}"
            )
        layer = table.get("layer", "steel")
        if layer not in ("steel", "concrete"):
            raise SweepError(f"{where}.layer", f'must be "steel" or "concrete", got {_show(layer)}')
        return Point(x, layer)

    def _parse_outputs(self, outputs: Sequence[str] | None) -> list[str]:
        names = list(DEFAULT_OUTPUTS if outputs is None else outputs)
        if not names:
            raise SweepError("sweep.outputs.names", "give at least one output name")
        taken = {*_LEAD_COLUMNS, *_STATUS_COLUMNS, *(p.name for p in self.parameters)}
        parsed: list[str] = []
        for i, name in enumerate(names):
            where = f"sweep.outputs.names[{i}]"
            out = _parse_output(name, where)
            if out.name in parsed:
                raise SweepError(where, f"{out.name!r} is listed twice")
            if out.name in taken:
                raise SweepError(
                    where, f"{out.name!r} is already a column (a parameter name or run/status/reason)"
                )
            parsed.append(out.name)
        return parsed

    # ---- sampling -----------------------------------------------------------------------------

    def _draw(self) -> list[tuple[Any, ...]]:
        if self.method == "grid":
            return list(itertools.product(*(p.values or () for p in self.parameters)))
        if self.method == "list":
            return list(zip(*(p.values or () for p in self.parameters), strict=True))
        n = self.n_samples or 0
        rng = np.random.default_rng(self.seed)
        columns: list[np.ndarray] = []
        for k, p in enumerate(self.parameters):
            dist = p.distribution
            assert dist is not None
            where = f"sweep.parameters[{k}].distribution"
            try:
                with np.errstate(over="ignore", invalid="ignore", divide="ignore"):
                    if self.method == "random":
                        column = np.asarray(dist.draw(rng, n), dtype=float)
                    else:  # lhs: one sample per stratum [k/n, (k+1)/n) of each dimension
                        strata = rng.permutation(n)
                        u = (strata + rng.random(n)) / n
                        u = np.clip(u, np.nextafter(0.0, 1.0), np.nextafter(1.0, 0.0))
                        column = np.asarray(dist.ppf(u), dtype=float)
            except (OverflowError, ValueError, ArithmeticError) as exc:
                raise SweepError(where, f"cannot be sampled ({type(exc).__name__}: {exc})") from None
            bad = np.flatnonzero(~np.isfinite(column))
            if len(bad):
                raise SweepError(
                    where,
                    f"gives samples that are not finite numbers ({float(column[bad[0]])!r} for run {bad[0]}, "
                    f"{len(bad)} of {n}): the distribution is too wide for floating point",
                )
            columns.append(column)
        return [tuple(float(c[i]) for c in columns) for i in range(n)]

    @property
    def n_runs(self) -> int:
        """Number of runs."""
        return len(self._values)

    def samples(self) -> list[dict[str, Any]]:
        """The parameter values of every run: ``{"run": i, name: value, ...}``, by run index.

        Drawn once, when the sweep is made: calling this again gives the same values.
        """
        return [
            {"run": i, **{p.name: v for p, v in zip(self.parameters, values, strict=True)}}
            for i, values in enumerate(self._values)
        ]

    @property
    def model(self) -> dict[str, Any]:
        """The base model as a dict (a copy)."""
        return copy.deepcopy(self._model)

    def model_spec(self, run: int) -> dict[str, Any]:
        """The model dict of run ``run``: the base model with that run's parameter values."""
        spec = copy.deepcopy(self._model)
        for p, v in zip(self.parameters, self._values[run], strict=True):
            _set_path(spec, p.keys, copy.deepcopy(v), self._defaults)
        return spec

    def to_dict(self, inline_model: bool = False) -> dict[str, Any]:
        """The resolved sweep (seed included) as a sweep-file dict.

        Parameters
        ----------
        inline_model : bool
            Put the base model itself under ``model`` instead of its file name.
        """
        model: Any = self.model if inline_model or self.model_file is None else str(self.model_file)
        sampling: dict[str, Any] = {"method": self.method, "seed": self.seed}
        if self.n_samples is not None:
            sampling["samples"] = self.n_samples
        outputs: dict[str, Any] = {"names": list(self.outputs)}
        if self.point is not None:
            outputs["point"] = {"x": self.point.x, "layer": self.point.layer}
        doc: dict[str, Any] = {"title": self.title} if self.title else {}
        doc.update(
            model=model,
            sampling=sampling,
            parameters=[p.to_dict() for p in self.parameters],
            outputs=outputs,
        )
        return doc

    def _job(self) -> _Job:
        return _Job(
            base=self._model,
            defaults=self._defaults,
            keys=tuple(p.keys for p in self.parameters),
            outputs=tuple(_parse_output(n, "") for n in self.outputs),
            point=self.point,
        )

    def __repr__(self) -> str:
        names = ", ".join(p.name for p in self.parameters)
        return f"Sweep({self.method}, {self.n_runs} runs, parameters: {names})"


# --------------------------------------------------------------------------------------------
# one run (executed in the workers)


@dataclass(frozen=True)
class _Job:
    """What every worker needs: the base model, where the values go, what to compute."""

    base: dict[str, Any]
    defaults: dict[str, Any]
    keys: tuple[tuple[Key, ...], ...]
    outputs: tuple[_Output, ...]
    point: Point | None


RunOutcome = tuple[str, str | None, tuple[Any, ...]]


def _execute(job: _Job, values: tuple[Any, ...]) -> RunOutcome:
    """Runs one sample: ``(status, reason, output values)``; never raises for a bad run."""
    none = tuple(None for _ in job.outputs)
    spec = copy.deepcopy(job.base)
    try:
        for keys, value in zip(job.keys, values, strict=True):
            _set_path(spec, keys, copy.deepcopy(value), job.defaults)
        model = Model.from_dict(spec)
        results = model.run()
    except _PathError as exc:
        return "failed", str(exc), none
    except _core.ModelError as exc:
        return "failed", _model_error_text(exc), none
    except _core.InternalError as exc:
        return "failed", f"internal error (a bug in slipbeam): {exc}", none
    except Exception as exc:
        return "failed", f"{type(exc).__name__}: {exc}", none
    if getattr(results, "interrupted", False):
        raise KeyboardInterrupt
    try:
        values_out = _Evaluator(results, model.spec, job.point).evaluate(job.outputs)
    except Exception as exc:
        return "failed", f"computing the outputs: {type(exc).__name__}: {exc}", none
    if results.completed:
        return "completed", None, values_out
    return "stopped", results.stopped or "stopped early", values_out


def _reference_load(spec: Mapping[str, Any]) -> float:
    """|Σ fy of the point loads + Σ qy × loaded length of the uniform loads| [N]."""
    length = sum(float(s) for s in spec["beam"]["spans"])
    total = 0.0
    for load in spec.get("loads", []):
        if load.get("type") == "point":
            total += float(load.get("fy", 0.0))
        elif load.get("type") == "uniform":
            total += float(load.get("qy", 0.0)) * (
                float(load.get("to", length)) - float(load.get("from", 0.0))
            )
    return abs(total)


def _layer(name: Any) -> str:
    return "steel" if name in ("steel", "a") else "concrete"


def _reference_point(spec: Mapping[str, Any]) -> Point:
    """Where the deflection outputs are measured: the analysis control point (a controlled v),
    else the point load with the largest |fy| (on its layer), else mid-span of the first span on
    the steel."""
    analysis = spec.get("analysis") or {}
    control = analysis.get("control")
    if (
        analysis.get("type") in ("displacement_control", "arc_length")
        and control
        and control.get("dof", "v") == "v"
    ):
        return Point(float(control["x"]), _layer(control.get("layer", "concrete")))
    points = [ld for ld in spec.get("loads", []) if ld.get("type") == "point" and ld.get("fy")]
    if points:
        big = max(points, key=lambda ld: abs(float(ld["fy"])))
        return Point(float(big["x"]), _layer(big.get("layer", "concrete")))
    return Point(float(spec["beam"]["spans"][0]) / 2, "steel")


class _Evaluator:
    """The outputs of one run, with the path quantities computed once."""

    def __init__(self, r: Results, spec: Mapping[str, Any], point: Point | None) -> None:
        self.r = r
        self.spec = spec
        self.point = point or _reference_point(spec)
        self.pref = _reference_load(spec)

    @functools.cached_property
    def load(self) -> np.ndarray | None:
        """Total transverse load of every step [N], None without a transverse reference load."""
        return None if self.pref == 0 else self.pref * self.r.load_factor

    @functools.cached_property
    def deflection(self) -> np.ndarray:
        p = self.point
        return np.array([self.r.deflection(p.x, s, p.layer) for s in range(self.r.n_steps)])

    @functools.cached_property
    def slip(self) -> np.ndarray:
        return np.array([self.r.node_values("slip", s) for s in range(self.r.n_steps)])

    @functools.cached_property
    def gap(self) -> np.ndarray:
        return np.array([self.r.node_values("gap", s) for s in range(self.r.n_steps)])

    @functools.cached_property
    def summary(self) -> dict[str, Any]:
        return summary_document(self.r)

    @functools.cached_property
    def peak(self) -> int:
        return int(np.argmax(self.r.load_factor))

    def evaluate(self, outputs: Sequence[_Output]) -> tuple[Any, ...]:
        return tuple(_plain(self.value(o)) for o in outputs)

    def value(self, o: _Output) -> Any:
        r = self.r
        if o.kind == "completed":
            return r.completed
        if o.kind == "stopped":
            return r.stopped
        if o.kind == "n_steps":
            return r.n_steps
        if o.kind == "summary":
            return self._summary(str(o.arg))
        if r.n_steps == 0:
            return None
        if o.kind == "peak_load":
            return None if self.load is None else self.load[self.peak]
        if o.kind == "final_load":
            return None if self.load is None else self.load[-1]
        if o.kind == "deflection_at_peak":
            return self.deflection[self.peak]
        if o.kind == "final_deflection":
            return self.deflection[-1]
        if o.kind == "max_slip":
            return np.abs(self.slip).max()
        if o.kind == "max_uplift":
            return max(0.0, float(self.gap.max()))
        if o.kind == "max_penetration":
            return max(0.0, float(r.max_penetration.max()), float(-self.gap.min()))
        if o.kind == "slip_at_load":
            field = self._at(self.load, float(o.arg or 0), self.slip)
            return None if field is None else np.abs(field).max()
        if o.kind == "deflection_at_load":
            return self._at(self.load, float(o.arg or 0), self.deflection)
        if o.kind == "load_at_deflection":
            if self.load is None:
                return None
            return self._at(self.deflection, float(o.arg or 0), self.load)
        if o.kind == "event_load":
            text = str(o.arg).lower()
            lam = next((e["load_factor"] for e in r.events if text in e["what"].lower()), None)
            return None if lam is None or self.load is None else self.pref * lam
        raise AssertionError(f"unhandled output {o.kind}")  # pragma: no cover

    @staticmethod
    def _at(driver: np.ndarray | None, level: float, field: np.ndarray) -> Any:
        """``field`` where ``driver`` first reaches ``level``, linear between the converged
        steps and the unloaded state before the first step; None if it never does."""
        if driver is None:
            return None
        d = np.concatenate([[0.0], driver])
        f = np.concatenate([np.zeros_like(field[:1]), field])
        reached = np.nonzero(d >= level)[0]
        if not len(reached):
            return None
        j = int(reached[0])
        if j == 0:
            return f[0]
        t = (level - d[j - 1]) / (d[j] - d[j - 1])
        return f[j - 1] + t * (f[j] - f[j - 1])

    def _summary(self, name: str) -> Any:
        """A summary field by name, entries of lists and tables by ``.i`` / ``.key``; None if
        absent (a run without converged steps has few fields); tables and lists as JSON text."""
        value: Any = self.summary
        for part in name.split("."):
            if isinstance(value, list) and part.isdigit() and int(part) < len(value):
                value = value[int(part)]
            elif isinstance(value, dict) and part in value:
                value = value[part]
            else:
                return None
        if isinstance(value, dict | list):
            return json.dumps(value, ensure_ascii=False, allow_nan=False)
        return value


def _plain(value: Any) -> Any:
    """numpy scalars → Python scalars (bit-identical floats), NaN → None."""
    if isinstance(value, np.generic):
        value = value.item()
    if isinstance(value, float) and not math.isfinite(value):
        return None
    return value


# --------------------------------------------------------------------------------------------
# backends


class _Progress:
    """Counts finished runs and reports them to a callback or as stderr lines."""

    def __init__(self, total: int, progress: bool | ProgressCallback | None) -> None:
        self.total, self.done, self.failed = total, 0, 0
        self.callback: ProgressCallback | None = None
        if callable(progress):
            self.callback = progress
        elif progress:
            self.callback = self._line
        self._last = 0.0

    def __call__(self, outcome: RunOutcome) -> None:
        self.done += 1
        self.failed += outcome[0] != "completed"
        if self.callback is not None:
            self.callback(self.done, self.total)

    def _line(self, done: int, total: int) -> None:
        now = time.monotonic()
        if done == total or now - self._last >= 1.0:
            self._last = now
            print(
                f"sweep: {done}/{total} runs done, {self.failed} not completed", file=sys.stderr, flush=True
            )


@dataclass
class _State:
    """What the backends have done so far; still there when the sweep is interrupted."""

    outcomes: list[RunOutcome | None]
    worker_deaths: list[dict[str, Any]]
    address: str | None = None


def _mp_context(name: str | None) -> multiprocessing.context.BaseContext:
    """fork on Linux when no other thread is running (fast, and safe then); else forkserver or
    spawn (these re-import ``__main__``: scripts need ``if __name__ == "__main__":``)."""
    if name is not None:
        return multiprocessing.get_context(name)
    methods = multiprocessing.get_all_start_methods()
    if sys.platform.startswith("linux") and threading.active_count() == 1 and "fork" in methods:
        return multiprocessing.get_context("fork")
    return multiprocessing.get_context("forkserver" if "forkserver" in methods else "spawn")


def _run_serial(job: _Job, values: list[tuple[Any, ...]], notify: _Progress, state: _State) -> None:
    for i, v in enumerate(values):
        outcome = _execute(job, v)
        state.outcomes[i] = outcome
        notify(outcome)


# ---- the local process pool ----------------------------------------------------------------

#: How often a run is started before it is recorded as failed when the worker process running
#: it dies (the out-of-memory killer, a crash): a run lost once is run again in a new worker.
MAX_ATTEMPTS = 2
#: Seconds the workers get to exit once the runs are done, before they are terminated.
_STOP_GRACE = 5.0
_PR_SET_PDEATHSIG = 1  # <linux/prctl.h>


def _watch_parent(driver_pid: int) -> None:
    """Makes this worker die with the process that runs the sweep, even when that one is killed
    (SIGKILL, the out-of-memory killer): on Linux the kernel sends SIGKILL to the worker when its
    parent exits (``prctl(PR_SET_PDEATHSIG)``; with forkserver the parent is the fork server,
    which exits with the sweep's process); elsewhere, and also on Linux, a thread checks every
    second that the sweep's process is still there (the core lets other threads run)."""
    parent = os.getppid()
    # a worker of the fork server holds a copy of the end of the pipe whose closing tells the
    # fork server that the sweep's process is gone: without it the server outlives the sweep
    # (and its workers, whose parent it is, with it)
    server = getattr(sys.modules.get("multiprocessing.forkserver"), "_forkserver", None)
    fd = getattr(server, "_forkserver_alive_fd", None)
    if isinstance(fd, int):
        try:
            os.close(fd)
        except OSError:
            pass
        server._forkserver_alive_fd = None  # type: ignore[union-attr]
    if sys.platform.startswith("linux"):
        try:
            ctypes.CDLL(None, use_errno=True).prctl(_PR_SET_PDEATHSIG, int(signal.SIGKILL), 0, 0, 0)
        except (OSError, AttributeError):  # pragma: no cover - no libc prctl
            pass
    if not _outdir.process_alive(driver_pid):  # it died before prctl took effect
        os._exit(1)

    def poll() -> None:
        while True:
            time.sleep(1.0)
            if os.getppid() != parent or not _outdir.process_alive(driver_pid):
                os._exit(1)

    threading.Thread(target=poll, name="slipbeam-parent-watch", daemon=True).start()


def _worker_main(conn: Any, job: _Job, driver_pid: int) -> None:
    """A worker of the process pool: runs the samples it is sent, ``(run, values)``, one at a
    time, and sends back ``(run, outcome)``; stops on ``None`` or when the pipe closes."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # Ctrl-C is for the sweep's process: it stops us
    signal.signal(signal.SIGTERM, signal.SIG_DFL)  # not the handler a forked worker inherits
    if hasattr(signal, "pthread_sigmask"):
        signal.pthread_sigmask(signal.SIG_UNBLOCK, _outdir.INTERRUPTS)  # held while the pool started us
    _watch_parent(driver_pid)
    none = tuple(None for _ in job.outputs)
    while True:
        try:
            task = conn.recv()
        except (EOFError, OSError):
            return
        if task is None:
            return
        run, values = task
        try:
            outcome = _execute(job, values)
        except BaseException as exc:  # whatever it is, it is this run's failure
            outcome = ("failed", f"{type(exc).__name__}: {exc}", none)
        try:
            conn.send((run, outcome))
        except (EOFError, OSError):
            return
        except Exception as exc:  # an output that cannot be pickled
            conn.send((run, ("failed", f"sending the outputs: {type(exc).__name__}: {exc}", none)))


def _how_it_died(exitcode: int | None) -> str:
    """``killed by SIGKILL (signal 9, e.g. the out-of-memory killer)``, ``exited with code 1``."""
    if exitcode is None:
        return "stopped answering"
    if exitcode < 0:
        try:
            name = signal.Signals(-exitcode).name
        except ValueError:
            name = "an unknown signal"
        text = f"killed by {name} (signal {-exitcode}"
        return text + (", e.g. the out-of-memory killer)" if -exitcode == signal.SIGKILL else ")")
    return f"exited with code {exitcode}"


_TIMES = {1: "once", 2: "twice"}


def _lost_reason(hows: Sequence[str]) -> str:
    times = _TIMES.get(len(hows), f"{len(hows)} times")
    return f"the worker process running it died {times}: {'; '.join(dict.fromkeys(hows))}"


@dataclass
class _Worker:
    process: Any  # multiprocessing.process.BaseProcess
    conn: Any  # multiprocessing.connection.Connection
    run: int | None = None


class _Pool:
    """The local process pool: worker processes that each run one sample at a time, sent over
    a pipe. The pool knows which run each worker has, so a worker that dies (the out-of-memory
    killer, a crash) loses that run only: a new worker takes its place and the run is run again,
    up to :data:`MAX_ATTEMPTS` times; the other workers go on undisturbed. An interrupt
    terminates the workers at once."""

    def __init__(self, job: _Job, values: list[tuple[Any, ...]], state: _State, notify: _Progress, ctx: Any):
        self.job, self.values, self.state, self.notify, self.ctx = job, values, state, notify, ctx
        self.workers: list[_Worker] = []
        self.todo: collections.deque[int] = collections.deque(range(len(values)))
        self.lost: dict[int, list[str]] = {}
        self.none = tuple(None for _ in job.outputs)

    def start(self) -> _Worker:
        parent_end, child_end = self.ctx.Pipe()
        process = self.ctx.Process(
            target=_worker_main,
            args=(child_end, self.job, os.getpid()),
            name="slipbeam-sweep-worker",
            daemon=True,
        )
        with _outdir.signals_blocked():  # the worker is in the list before an interrupt can be raised
            try:
                process.start()
            finally:
                child_end.close()
            worker = _Worker(process, parent_end)
            self.workers.append(worker)
        return worker

    def give(self, worker: _Worker) -> None:
        """Sends the next run to ``worker`` (a worker found dead first is replaced, free)."""
        while self.todo:
            if worker.process.exitcode is not None:  # died while idle: no run lost
                worker = self._replace(worker)
                continue
            run = self.todo.popleft()
            worker.run = run
            try:
                worker.conn.send((run, self.values[run]))
            except (EOFError, OSError):
                pass  # it died: seen by wait() on its sentinel
            return

    def _replace(self, worker: _Worker) -> _Worker:
        worker.process.join(1.0)
        worker.conn.close()
        self.workers.remove(worker)
        return self.start()

    def died(self, worker: _Worker) -> None:
        run = worker.run
        worker.process.join(1.0)
        how = _how_it_died(worker.process.exitcode)
        worker.conn.close()
        self.workers.remove(worker)
        if run is not None:
            self.state.worker_deaths.append({"run": run, "how": how})
            hows = self.lost.setdefault(run, [])
            hows.append(how)
            if len(hows) >= MAX_ATTEMPTS:
                outcome: RunOutcome = ("failed", _lost_reason(hows), self.none)
                self.state.outcomes[run] = outcome
                self.notify(outcome)
            else:
                self.todo.appendleft(run)
        if self.todo:
            try:
                self.give(self.start())
            except OSError:  # cannot start a process now: go on with the others
                if not self.workers:
                    raise

    def run(self, n: int) -> None:
        wait = importlib.import_module("multiprocessing.connection").wait
        for _ in range(n):
            self.start()
        for w in list(self.workers):
            self.give(w)
        while True:
            busy = [w for w in self.workers if w.run is not None]
            if not busy:
                return
            ready = set(wait([w.conn for w in busy] + [w.process.sentinel for w in busy]))
            for w in busy:
                if w.conn in ready:
                    try:
                        run, outcome = w.conn.recv()
                    except (EOFError, OSError):  # it died while sending
                        self.died(w)
                        continue
                    w.run = None
                    self.state.outcomes[run] = outcome
                    self.notify(outcome)
                    self.give(w)
                elif w.process.sentinel in ready:
                    self.died(w)

    def stop(self, graceful: bool) -> None:
        """Ends every worker: asked to exit (``graceful``, after the last run), else terminated
        at once (an interrupt: their current runs are abandoned); SIGKILL for any that lingers."""
        with _outdir.signals_blocked():
            if graceful:
                for w in self.workers:
                    try:
                        w.conn.send(None)
                    except (EOFError, OSError):
                        pass
                deadline = time.monotonic() + _STOP_GRACE
                for w in self.workers:
                    w.process.join(max(0.0, deadline - time.monotonic()))
            for w in self.workers:
                if w.process.exitcode is None:
                    w.process.terminate()
            for w in self.workers:
                w.process.join(2.0)
                if w.process.exitcode is None:
                    w.process.kill()
                    w.process.join()
                w.conn.close()
            self.workers.clear()


def _run_process(
    job: _Job,
    values: list[tuple[Any, ...]],
    workers: int | None,
    notify: _Progress,
    mp_context: str | None,
    state: _State,
) -> None:
    if not values:
        return
    n = max(1, min(workers or os.cpu_count() or 1, len(values)))
    pool = _Pool(job, values, state, notify, _mp_context(mp_context))
    graceful = False
    try:
        pool.run(n)
        graceful = True
    finally:
        pool.stop(graceful)


# ---- Dask ------------------------------------------------------------------------------------


class SchedulerError(OSError):
    """The Dask scheduler cannot be reached, or what answers at its address is not one; the
    message names the address."""


#: Seconds to connect to a Dask scheduler given by its address and to hear its answer.
SCHEDULER_TIMEOUT = 10.0


def _first_line(exc: BaseException) -> str:
    text = str(exc).strip().splitlines()
    line = text[0] if text else ""
    line = line if len(line) <= 200 else line[:199] + "…"
    return f"{type(exc).__name__}: {line}" if line else type(exc).__name__


def _probe_scheduler(address: str, timeout: float) -> None:
    """Connects to ``address`` and asks it who it is, all within ``timeout`` seconds; raises
    :class:`SchedulerError` unless a Dask scheduler answers. (``distributed.Client`` alone waits
    forever for a server that accepts the connection and says nothing, and lets the errors of
    one that answers something else through: a 3 EiB allocation for an HTTP reply.)"""
    connect = importlib.import_module("distributed.comm").connect
    result: dict[str, Any] = {}

    async def ask() -> Any:
        comm = await connect(address, timeout=timeout)
        try:
            await comm.write({"op": "identity", "reply": True})
            return await comm.read()
        finally:
            comm.abort()

    budget = timeout + 2.0  # connect() gives up after `timeout`; its handshake never does

    def probe() -> None:
        try:
            result["identity"] = asyncio.run(asyncio.wait_for(ask(), budget))
        except asyncio.TimeoutError:
            result["silent"] = True
        except BaseException as exc:  # reported below, whatever it is
            result["error"] = exc

    thread = threading.Thread(target=probe, name="slipbeam-scheduler-probe", daemon=True)
    thread.start()
    thread.join(budget + 3.0)
    if thread.is_alive() or result.get("silent"):
        raise SchedulerError(
            f"{address} accepted the connection but did not answer within {budget:g} s: it is not "
            "a Dask scheduler (or a very busy one)"
        )
    exc = result.get("error")
    if isinstance(exc, OSError):
        raise SchedulerError(f"cannot reach the Dask scheduler {address}: {_first_line(exc)}")
    if exc is not None:
        raise SchedulerError(f"{address} answered, but it is not a Dask scheduler ({_first_line(exc)})")
    identity = result.get("identity")
    kind = identity.get("type") if isinstance(identity, dict) else None
    if kind != "Scheduler":
        got = f"a Dask {kind}" if isinstance(kind, str) else f"{type(identity).__name__} {identity!r:.80}"
        raise SchedulerError(f"{address} answered, but it is not a Dask scheduler (it is {got})")


def _run_dask(
    job: _Job,
    values: list[tuple[Any, ...]],
    scheduler: Any,
    workers: int | None,
    notify: _Progress,
    state: _State,
) -> None:
    try:
        distributed = importlib.import_module("distributed")
    except ModuleNotFoundError:
        raise ImportError(
            "the dask backend needs dask.distributed: pip install 'dask[distributed]'"
        ) from None
    owned: list[Any] = []  # what we opened and must close
    try:
        if scheduler is None:
            cluster = distributed.LocalCluster(
                n_workers=workers or os.cpu_count() or 1,
                threads_per_worker=1,
                processes=True,
                dashboard_address=None,
            )
            owned.append(cluster)
            client = distributed.Client(cluster)
            owned.insert(0, client)
        elif isinstance(scheduler, distributed.Client):
            client = scheduler
        elif isinstance(scheduler, str):
            _probe_scheduler(scheduler, SCHEDULER_TIMEOUT)
            try:
                client = distributed.Client(scheduler, timeout=f"{SCHEDULER_TIMEOUT}s")
            except (OSError, ValueError, MemoryError) as exc:
                raise SchedulerError(
                    f"cannot connect to the Dask scheduler {scheduler}: {_first_line(exc)}"
                ) from None
            owned.append(client)
        elif hasattr(scheduler, "scheduler_address"):  # a LocalCluster or another cluster object
            client = distributed.Client(scheduler)
            owned.append(client)
        else:
            raise TypeError(
                "scheduler must be an address (tcp://...), a distributed.Client or a cluster, "
                f"got {scheduler!r}"
            )
        state.address = str(client.scheduler.address)
        job_future = client.scatter(job, broadcast=True, hash=False)
        futures = client.map(_execute, [job_future] * len(values), values, pure=False)
        index = {f.key: i for i, f in enumerate(futures)}
        try:
            for fut in distributed.as_completed(futures):
                try:
                    outcome = fut.result()
                except Exception as exc:  # a worker died or the task could not run
                    none = tuple(None for _ in job.outputs)
                    outcome = ("failed", f"dask: {type(exc).__name__}: {exc}", none)
                state.outcomes[index[fut.key]] = outcome
                notify(outcome)
        except BaseException:
            client.cancel(futures)
            raise
    finally:
        for thing in owned:
            thing.close()


class SweepInterrupted(KeyboardInterrupt):
    """Raised by :func:`run_sweep` on Ctrl-C (and on SIGTERM in ``slipbeam sweep``); a
    ``KeyboardInterrupt``.

    Attributes
    ----------
    result : SweepResult
        Every run: those that finished, and the others with status ``not_run``;
        ``result.complete`` is False (unless the interrupt came after the last run), and
        :meth:`SweepResult.write` records it in ``sweep.json`` (``"complete": false``).
    """

    def __init__(self, result: SweepResult) -> None:
        super().__init__("the sweep was interrupted")
        self.result = result


#: ``reason`` of the runs an interrupt left without a result.
NOT_RUN = "not run: the sweep was interrupted"


def run_sweep(
    sweep: Sweep | str | Path,
    backend: str | None = None,
    workers: int | None = None,
    scheduler: Any = None,
    progress: bool | ProgressCallback | None = None,
    *,
    mp_context: str | None = None,
) -> SweepResult:
    """Runs every sample of a sweep.

    Parameters
    ----------
    sweep : Sweep, str or Path
        The sweep, or a sweep file.
    backend : {"process", "serial", "dask"}, optional
        ``process`` (default): a local pool of worker processes; ``serial``: in this process,
        one run after the other; ``dask``: a Dask cluster (``scheduler``), or a temporary
        ``distributed.LocalCluster`` when no scheduler is given. Giving ``scheduler`` implies
        ``dask``.
    workers : int, optional
        Processes of the pool or of the temporary local cluster (default: the CPU count; never
        more than the runs). Not for an existing Dask cluster.
    scheduler : str, distributed.Client or cluster, optional
        Scheduler address (``tcp://host:8786``), a connected client (left open) or a cluster
        object such as ``LocalCluster``. The workers need slipbeam installed.
    progress : bool or callable, optional
        ``True``: a line on stderr now and then; a callable: ``progress(done, total)`` after every
        run; ``None``/``False``: silent.
    mp_context : {"fork", "forkserver", "spawn"}, optional
        Start method of the process pool (default: fork on Linux when this process runs a single
        thread, else forkserver or spawn).

    Returns
    -------
    SweepResult
        One row per run, ordered by run index; identical whatever the backend and workers.

    Raises
    ------
    ValueError
        If the backend options contradict each other.
    ImportError
        If the dask backend is asked for and ``distributed`` is not installed.
    SchedulerError
        (an ``OSError``) If the Dask scheduler at the address given cannot be reached within
        :data:`SCHEDULER_TIMEOUT` seconds or what answers there is not a Dask scheduler.
    SweepInterrupted
        (a ``KeyboardInterrupt``) On Ctrl-C: pending runs are cancelled, the pool's workers are
        terminated; ``.result`` holds the runs that finished.
    """
    if not isinstance(sweep, Sweep):
        sweep = Sweep.from_file(sweep)
    if backend is None:
        backend = "dask" if scheduler is not None else "process"
    if backend not in BACKENDS:
        raise ValueError(f"backend must be one of {', '.join(BACKENDS)}, got {backend!r}")
    if scheduler is not None and backend != "dask":
        raise ValueError(f"a scheduler is for the dask backend, not {backend!r}")
    if workers is not None and (not isinstance(workers, int) or isinstance(workers, bool) or workers < 1):
        raise ValueError(f"workers must be a whole number ≥ 1, got {workers!r}")
    if workers is not None and scheduler is not None:
        raise ValueError("workers is set by the Dask cluster itself; give either workers or a scheduler")
    if workers is not None and backend == "serial":
        raise ValueError("the serial backend runs in this process: workers does not apply")
    job, values = sweep._job(), list(sweep._values)
    notify = _Progress(len(values), progress)
    state = _State([None] * len(values), [])
    interrupted = False
    start = time.perf_counter()
    try:
        if backend == "serial":
            _run_serial(job, values, notify, state)
        elif backend == "process":
            _run_process(job, values, workers, notify, mp_context, state)
        else:
            _run_dask(job, values, scheduler, workers, notify, state)
    except KeyboardInterrupt:
        interrupted = True
    elapsed = time.perf_counter() - start
    none = tuple(None for _ in sweep.outputs)
    rows = []
    for i, (vals, outcome) in enumerate(zip(values, state.outcomes, strict=True)):
        status, reason, outs = outcome if outcome is not None else ("not_run", NOT_RUN, none)
        row: dict[str, Any] = {"run": i}
        row.update({p.name: v for p, v in zip(sweep.parameters, vals, strict=True)})
        row.update(status=status, reason=reason)
        row.update(zip(sweep.outputs, outs, strict=True))
        rows.append(row)
    if backend == "process":
        n_workers: int | None = max(1, min(workers or os.cpu_count() or 1, len(values)))
    else:
        n_workers = workers if backend == "dask" else 1
    result = SweepResult(
        sweep,
        rows,
        backend,
        n_workers,
        state.address,
        elapsed,
        complete=all(o is not None for o in state.outcomes),
        worker_deaths=state.worker_deaths,
    )
    if interrupted:
        raise SweepInterrupted(result) from None
    return result


# --------------------------------------------------------------------------------------------
# results


def _column_kind(values: Sequence[Any]) -> str:
    present = [v for v in values if v is not None]
    if not present:
        return "float"
    if all(isinstance(v, bool) for v in present):
        return "bool"
    if all(isinstance(v, int) and not isinstance(v, bool) and -(2**63) <= v < 2**63 for v in present):
        return "int"
    if all(_is_number(v) for v in present):
        return "float"
    return "str"


def _declared_kind(name: str) -> str | None:
    """The type of a status or output column, whatever its values (None: infer, parameters)."""
    if name == "run":
        return "int"
    if name in _STATUS_COLUMNS:
        return "str"
    try:
        out = _parse_output(name, "")
    except SweepError:
        return None
    if out.kind == "summary":
        return None  # whatever the summary holds
    return {"completed": "bool", "stopped": "str", "n_steps": "int"}.get(out.kind, "float")


def _typed_columns(
    rows: Sequence[Mapping[str, Any]], names: Sequence[str], parameters: Sequence[str] = ()
) -> dict[str, tuple[str, list[Any]]]:
    """Columns with one type each: bool, int, float (ints promoted) or text (tables as JSON).

    Status and output columns have a fixed type; parameter columns (``parameters``) take the
    type of their values.
    """
    out: dict[str, tuple[str, list[Any]]] = {}
    for name in names:
        values = [row.get(name) for row in rows]
        kind = (None if name in parameters else _declared_kind(name)) or _column_kind(values)
        if kind == "float":
            values = [None if v is None else float(v) for v in values]
        elif kind == "str":
            values = [
                None if v is None else v if isinstance(v, str) else json.dumps(v, ensure_ascii=False)
                for v in values
            ]
        out[name] = (kind, values)
    return out


def _csv_cell(v: Any) -> str:
    if v is None:
        return ""
    if isinstance(v, bool):
        return "true" if v else "false"
    return str(v)  # repr of floats: round-trips exactly


class SweepResult:
    """The rows of a finished sweep.

    Attributes
    ----------
    sweep : Sweep
        What was run.
    rows : list of dict
        One dict per run, by run index: ``run``, the parameters (by name), ``status``
        (``completed``, ``stopped`` or ``failed``; ``not_run`` in an interrupted sweep),
        ``reason`` (why it stopped or failed, else None) and the outputs (None where a value
        does not exist, e.g. for a failed run).
    backend : str
        ``serial``, ``process`` or ``dask``.
    workers : int or None
        Processes used (None for an existing Dask cluster).
    scheduler : str or None
        Address of the Dask scheduler.
    wall_time : float
        Seconds for all runs.
    complete : bool
        False if the sweep was interrupted (:class:`SweepInterrupted`): the runs without a
        result have status ``not_run``.
    worker_deaths : list of dict
        Pool workers that died while running a run (``{"run": i, "how": "killed by SIGKILL
        (signal 9, …)"}``, in order): a run lost once was run again in a new worker, a run lost
        :data:`MAX_ATTEMPTS` times is recorded as failed.
    """

    def __init__(
        self,
        sweep: Sweep,
        rows: list[dict[str, Any]],
        backend: str,
        workers: int | None,
        scheduler: str | None,
        wall_time: float,
        *,
        complete: bool = True,
        worker_deaths: Sequence[Mapping[str, Any]] = (),
    ) -> None:
        self.sweep = sweep
        self.rows = rows
        self.backend = backend
        self.workers = workers
        self.scheduler = scheduler
        self.wall_time = wall_time
        self.complete = complete
        self.worker_deaths = [dict(d) for d in worker_deaths]

    @property
    def columns(self) -> list[str]:
        """Column names of :attr:`rows`."""
        return [
            *_LEAD_COLUMNS,
            *(p.name for p in self.sweep.parameters),
            *_STATUS_COLUMNS,
            *self.sweep.outputs,
        ]

    @property
    def failed_rows(self) -> list[dict[str, Any]]:
        """Runs that did not complete (failed or stopped early): run, parameters, status, reason."""
        keep = [*_LEAD_COLUMNS, *(p.name for p in self.sweep.parameters), *_STATUS_COLUMNS]
        return [{k: row[k] for k in keep} for row in self.rows if row["status"] != "completed"]

    @property
    def table(self) -> Any:
        """The runs as a ``pandas.DataFrame`` if pandas is installed, else :attr:`rows`."""
        return self._frame(self.rows, self.columns)

    @property
    def failed(self) -> Any:
        """The runs that did not complete, as a DataFrame if pandas is installed, else a list."""
        keep = [*_LEAD_COLUMNS, *(p.name for p in self.sweep.parameters), *_STATUS_COLUMNS]
        return self._frame(self.failed_rows, keep)

    @property
    def _parameter_names(self) -> list[str]:
        return [p.name for p in self.sweep.parameters]

    def _frame(self, rows: list[dict[str, Any]], names: list[str]) -> Any:
        try:
            pd = importlib.import_module("pandas")
        except ModuleNotFoundError:
            return rows
        cols = _typed_columns(rows, names, self._parameter_names)
        return pd.DataFrame({k: v for k, (_, v) in cols.items()}, columns=names)

    def counts(self) -> dict[str, int]:
        """Number of runs per status: ``completed``, ``stopped``, ``failed`` (and ``not_run``
        when the sweep was interrupted)."""
        c = {"completed": 0, "stopped": 0, "failed": 0}
        for row in self.rows:
            c[row["status"]] = c.get(row["status"], 0) + 1
        return c

    def column(self, name: str) -> np.ndarray:
        """One column as a numpy array (numbers as float with NaN for missing values)."""
        if name not in self.columns:
            raise KeyError(f"no column {name!r}: the columns are {', '.join(self.columns)}")
        kind, values = _typed_columns(self.rows, [name], self._parameter_names)[name]
        if kind in ("float", "int"):
            return np.array([math.nan if v is None else v for v in values], dtype=float)
        return np.array(values, dtype=object)

    def write(self, out_dir: str | Path, format: str = "auto", force: bool = False) -> Path:
        """Writes ``runs.parquet`` (or ``runs.csv``), ``failed.csv`` and ``sweep.json``.

        ``out_dir`` follows the rules of :mod:`slipbeam.outdir`: a new or empty folder is
        filled, a previous slipbeam output is replaced only with ``force``, anything else is
        refused; the files are written into a temporary folder beside ``out_dir`` that then takes
        its place in one switch, so an interrupted write never leaves a half-written folder.

        Parameters
        ----------
        out_dir : str or Path
            Target folder.
        format : {"auto", "parquet", "csv"}
            Table format of the runs; ``auto``: Parquet if pyarrow is installed, else CSV.
        force : bool
            Replace a previous slipbeam output (never a folder slipbeam did not write).

        Returns
        -------
        Path
            The output folder.

        Raises
        ------
        slipbeam.outdir.OutputFolderError
            When ``out_dir`` is refused (nothing is written then).
        """
        if format not in ("auto", "parquet", "csv"):
            raise ValueError(f"format must be auto, parquet or csv, got {format!r}")
        pa = pq = None
        if format in ("auto", "parquet"):
            try:
                pa = importlib.import_module("pyarrow")
                pq = importlib.import_module("pyarrow.parquet")
            except ModuleNotFoundError:
                if format == "parquet":
                    raise ValueError("format='parquet' needs pyarrow (pip install pyarrow)") from None
        with _outdir.writing(out_dir, "sweep", force) as tmp:
            if pa is not None and pq is not None:
                table_name = "runs.parquet"
                self._write_parquet(tmp / table_name, pa, pq)
            else:
                table_name = "runs.csv"
                _write_csv(tmp / table_name, self.rows, self.columns, self._parameter_names)
            keep = [*_LEAD_COLUMNS, *(p.name for p in self.sweep.parameters), *_STATUS_COLUMNS]
            _write_csv(tmp / "failed.csv", self.failed_rows, keep, self._parameter_names)
            doc = self.metadata()
            doc["files"] = {"runs": table_name, "failed": "failed.csv"}
            (tmp / "sweep.json").write_text(
                json.dumps(doc, indent=1, allow_nan=False, ensure_ascii=False) + "\n", encoding="utf-8"
            )
        return Path(out_dir).resolve()

    def _write_parquet(self, path: Path, pa: Any, pq: Any) -> None:
        types = {"bool": pa.bool_(), "int": pa.int64(), "float": pa.float64(), "str": pa.string()}
        cols = _typed_columns(self.rows, self.columns, self._parameter_names)
        arrays = [pa.array(values, type=types[kind]) for kind, values in cols.values()]
        table = pa.Table.from_arrays(arrays, names=list(cols))
        table = table.replace_schema_metadata(
            {"slipbeam.sweep": json.dumps(self.sweep.to_dict(), allow_nan=False)}
        )
        pq.write_table(table, path)

    def metadata(self) -> dict[str, Any]:
        """What ``sweep.json`` holds: the resolved sweep (model inline, seed), the model file,
        whether every run was run (``complete``), counts, the pool workers that died, backend,
        workers, scheduler, wall time and the slipbeam and numpy versions."""
        model_file = self.sweep.model_file
        return {
            "slipbeam_version": _core.__version__,
            "numpy_version": np.__version__,
            "sweep": self.sweep.to_dict(inline_model=True),
            "model_file": None if model_file is None else str(model_file),
            "complete": self.complete,
            "runs": len(self.rows),
            "counts": self.counts(),
            "worker_deaths": self.worker_deaths,
            "backend": self.backend,
            "workers": self.workers,
            "scheduler": self.scheduler,
            "wall_time_s": round(self.wall_time, 3),
            "columns": self.columns,
        }

    def __repr__(self) -> str:
        c = self.counts()
        not_run = f", {c['not_run']} not run (interrupted)" if c.get("not_run") else ""
        return (
            f"SweepResult({len(self.rows)} runs: {c['completed']} completed, {c['stopped']} stopped, "
            f"{c['failed']} failed{not_run}; {self.backend})"
        )


def _write_csv(
    path: Path, rows: Sequence[Mapping[str, Any]], names: Sequence[str], parameters: Sequence[str]
) -> None:
    cols = _typed_columns(rows, names, parameters)
    with path.open("w", newline="", encoding="utf-8") as f:
        w = csv.writer(f)
        w.writerow(names)
        for i in range(len(rows)):
            w.writerow([_csv_cell(cols[n][1][i]) for n in names])


# --------------------------------------------------------------------------------------------
# command line (registered in slipbeam.cli as `slipbeam sweep`)

SWEEP_EPILOG = """\b
Examples:
  slipbeam sweep examples/sweep_pi4.toml -o out/sweep_pi4
  slipbeam sweep examples/sweep_pi4.toml -o out/sweep_pi4 --workers 4
  slipbeam sweep examples/sweep_pi4.toml -o out/sweep_pi4 --scheduler tcp://10.0.0.5:8786
  slipbeam sweep examples/sweep_pi4.toml --dry-run        # print the samples only
Writes OUTPUT/runs.parquet (runs.csv without pyarrow), failed.csv and sweep.json.
Sweep file format, outputs and backends: docs/sweeps.md.
Exit codes: 0 done (failed runs are listed in failed.csv), 1 no run completed,
2 usage, 3 invalid sweep or model, 4 file or connection error, 130 interrupted.
"""


def _fail(message: str, hint: str, code: int) -> None:
    click.echo(f"error: {message}", err=True)
    click.echo(f"hint: {hint}", err=True)
    sys.exit(code)


@click.command("sweep", epilog=SWEEP_EPILOG)
@click.argument("sweep_file", metavar="SWEEP", type=click.Path(dir_okay=False))
@click.option("-o", "--output", "outdir", type=click.Path(), help="Folder for the tables (new or empty).")
@click.option("--force", is_flag=True, help="Replace a previous slipbeam output (never other files).")
@click.option(
    "--backend",
    type=click.Choice(BACKENDS),
    default=None,
    help="Where to run: a local process pool (default), serially, or Dask (implied by --scheduler).",
)
@click.option(
    "-j",
    "--workers",
    type=click.IntRange(min=1),
    default=None,
    help="Processes of the pool or of a temporary local Dask cluster [default: CPU count].",
)
@click.option("--scheduler", metavar="ADDRESS", default=None, help="Dask scheduler, e.g. tcp://host:8786.")
@click.option(
    "--format",
    "fmt",
    type=click.Choice(["auto", "parquet", "csv"]),
    default="auto",
    show_default=True,
    help="Table format of the runs (auto: Parquet if pyarrow is installed).",
)
@click.option("--dry-run", is_flag=True, help="Print the samples as CSV and run nothing.")
@click.option("-q", "--quiet", is_flag=True, help="Print nothing but errors (no progress bar).")
def sweep_command(
    sweep_file: str,
    outdir: str | None,
    force: bool,
    backend: str | None,
    workers: int | None,
    scheduler: str | None,
    fmt: str,
    dry_run: bool,
    quiet: bool,
) -> None:
    """Run the parametric sweep or Monte Carlo study described in SWEEP (.toml).

    Every sample of the parameters gives one run of the model and one row of
    OUTPUT/runs.parquet; runs that fail or stop early are recorded with their reason
    (and listed in failed.csv) without stopping the sweep.
    """
    try:
        sweep = Sweep.from_file(sweep_file)
    except SweepError as exc:
        hint = "docs/sweeps.md describes the sweep file; examples/sweep_pi4.toml is a complete one"
        if exc.field == "sweep.model":
            hint = "`slipbeam check MODEL` lists the model's problems"
        _fail(f"{sweep_file}: {exc}", hint, EXIT_SWEEP)
    except OSError as exc:
        where = exc.filename or sweep_file
        _fail(
            f"cannot read {where}: {exc.strerror or exc}", "check the file name and the model path", EXIT_IO
        )
    if dry_run:
        buf = io.StringIO()
        samples = sweep.samples()
        names = ["run", *(p.name for p in sweep.parameters)]
        w = csv.writer(buf)
        w.writerow(names)
        cols = _typed_columns(samples, names, names[1:])
        w.writerows([_csv_cell(cols[n][1][i]) for n in names] for i in range(len(samples)))
        click.echo(buf.getvalue(), nl=False)
        return
    if outdir is None:
        raise click.UsageError("give the output folder: -o/--output OUT (or --dry-run to see the samples)")
    try:
        _outdir.check(outdir, "sweep", force)
    except _outdir.OutputFolderError as exc:
        _fail(str(exc), "nothing was run or written", EXIT_IO)
    with _interrupt_signals() as received:
        try:
            result = _run_with_bar(sweep, backend, workers, scheduler, quiet)
        except SweepInterrupted as exc:
            _interrupted(exc.result, received, outdir, fmt, force, quiet)
        except KeyboardInterrupt:
            _fail(f"interrupted by {_signal_name(received)}", "nothing was written", EXIT_INTERRUPTED)
        except ValueError as exc:
            _fail(str(exc), "see `slipbeam sweep --help`", EXIT_USAGE)
        except ImportError as exc:
            _fail(str(exc), "or use --backend process", EXIT_USAGE)
        except SchedulerError as exc:
            _fail(str(exc), "check the address and that a Dask scheduler runs there", EXIT_IO)
        except (OSError, TimeoutError) as exc:
            if scheduler is not None:
                _fail(
                    f"cannot reach the Dask scheduler {scheduler}: {exc}",
                    "check the address and that it runs",
                    EXIT_IO,
                )
            _fail(
                f"cannot run the sweep: {exc.strerror or exc}",
                "the worker processes could not be started: try fewer --workers or --backend serial",
                EXIT_IO,
            )
        _note_worker_deaths(result, quiet)
        written = _write_result(result, outdir, fmt, force)
    c = result.counts()
    if not quiet:
        n = result.workers
        where = f"{result.backend}" + (f", {n} worker{'s' if n != 1 else ''}" if n else "")
        click.echo(
            f"{len(result.rows)} runs: {c['completed']} completed, {c['stopped']} stopped, "
            f"{c['failed']} failed ({result.wall_time:.1f} s, {where})"
        )
        files = ", ".join(sorted(p.name for p in written.iterdir() if not p.name.startswith(".")))
        click.echo(f"written to {written}: {files}")
        problems = result.failed_rows
        for row in problems[:5]:
            click.echo(f"run {row['run']} {row['status']}: {row['reason']}", err=True)
        if len(problems) > 5:
            click.echo(f"... and {len(problems) - 5} more in failed.csv", err=True)
    if c["completed"] == 0:
        _fail(
            "no run completed",
            "see failed.csv for the reasons; `slipbeam check` the model with one sample's values",
            EXIT_NONE_COMPLETED,
        )


@contextmanager
def _interrupt_signals() -> Iterator[list[str]]:
    """SIGTERM and SIGINT raise KeyboardInterrupt (main thread only), the name of the signal
    appended to the list yielded: SIGTERM stops a sweep as Ctrl-C does."""
    received: list[str] = []
    if threading.current_thread() is not threading.main_thread():
        yield received
        return

    def handler(signum: int, frame: object) -> None:
        received.append("SIGTERM" if signum == signal.SIGTERM else "Ctrl-C (SIGINT)")
        raise KeyboardInterrupt

    previous = {sig: signal.signal(sig, handler) for sig in (signal.SIGTERM, signal.SIGINT)}
    try:
        yield received
    finally:
        for sig, old in previous.items():
            if old is not None:
                signal.signal(sig, old)


def _signal_name(received: Sequence[str]) -> str:
    return received[0] if received else "Ctrl-C"


def _write_result(result: SweepResult, outdir: str, fmt: str, force: bool) -> Path:
    try:
        return result.write(outdir, fmt, force)
    except ValueError as exc:
        _fail(str(exc), "use --format csv", EXIT_USAGE)
    except _outdir.OutputFolderError as exc:
        _fail(str(exc), "the runs were not written", EXIT_IO)
    except OSError as exc:
        _fail(f"cannot write {outdir}: {exc.strerror or exc}", "choose a writable output folder", EXIT_IO)
    except KeyboardInterrupt:
        _fail(
            f"interrupted while writing {outdir}",
            "a previous output there is still complete",
            EXIT_INTERRUPTED,
        )
    raise AssertionError("unreachable: _fail exits")  # pragma: no cover


def _note_worker_deaths(result: SweepResult, quiet: bool) -> None:
    deaths = result.worker_deaths
    if not deaths or quiet:
        return
    first = deaths[0]
    more = f" and {len(deaths) - 1} more" if len(deaths) > 1 else ""
    click.echo(
        f"note: {len(deaths)} worker process{'es' if len(deaths) > 1 else ''} died while running "
        f"a run (run {first['run']}: {first['how']}{more}); a run lost once was run again in a new "
        f"worker, a run lost {_TIMES.get(MAX_ATTEMPTS, f'{MAX_ATTEMPTS} times')} is recorded as failed",
        err=True,
    )


def _interrupted(
    result: SweepResult, received: Sequence[str], outdir: str, fmt: str, force: bool, quiet: bool
) -> None:
    """Ctrl-C or SIGTERM during the runs: the finished runs are written, marked incomplete."""
    done = sum(row["status"] != "not_run" for row in result.rows)
    what = f"interrupted by {_signal_name(received)} after {done} of {len(result.rows)} runs"
    _note_worker_deaths(result, quiet)
    if done == 0:
        _fail(what, "nothing was written", EXIT_INTERRUPTED)
    written = _write_result(result, outdir, fmt, force)
    _fail(
        what,
        f'the finished runs are written to {written}, marked incomplete (sweep.json: "complete": '
        "false; the other runs have status not_run)",
        EXIT_INTERRUPTED,
    )


def _run_with_bar(
    sweep: Sweep, backend: str | None, workers: int | None, scheduler: str | None, quiet: bool
) -> SweepResult:
    if quiet:
        return run_sweep(sweep, backend, workers, scheduler)
    with click.progressbar(length=sweep.n_runs, label="sweep", file=sys.stderr) as bar:

        def progress(done: int, total: int) -> None:
            bar.update(done - bar.pos)

        return run_sweep(sweep, backend, workers, scheduler, progress)
