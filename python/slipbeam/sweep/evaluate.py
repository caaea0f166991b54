"""One run of a sweep, as the workers execute it: the :class:`_Job` they are given, the run
itself (:func:`_execute`) and the evaluation of its outputs at the reference point.
"""

from __future__ import annotations

import copy
import functools
import json
import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from slipbeam import _core
from slipbeam.model import Model
from slipbeam.output import summary_document
from slipbeam.results import Results
from slipbeam.sweep.errors import _model_error_text
from slipbeam.sweep.outputs import Point, _Output
from slipbeam.sweep.paths import Key, _PathError, _set_path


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
        analysis.get("type") in ("displacement_control", "arc_length", "dissipation_control")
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
            lam = next(
                (e["load_factor"] for e in r.events if text == e["kind"] or text in e["what"].lower()), None
            )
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
