"""The outputs of a run: their names (:data:`OUTPUTS`, :data:`PARAMETRISED_OUTPUTS`, the fields
of the run summary), how a name is read, and the reference :class:`Point` of the deflections.
"""

from __future__ import annotations

import functools
import math
import re
from dataclasses import dataclass
from typing import Any

from slipbeam.model import Model
from slipbeam.output import summary_document
from slipbeam.sweep.errors import SweepError, _show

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
