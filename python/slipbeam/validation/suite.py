"""The validation suite of real tests: what every programme's study returns, and the programmes.

Each programme module (``chapman``, ``viest``, ``slutter``, ``sheehan``, ``suwaed``) provides

* ``suite(quick: bool = False) -> list[BeamResult]``: every beam of the programme, modelled by
  its uniform rule (the connector laws by :mod:`slipbeam.validation.connectors`, one function per
  connector kind) and compared with the measurements; ``quick`` leaves out what is not the
  comparison itself (alternative approaches, mesh checks), never a beam;
* ``discussion(rows: list[BeamResult]) -> str``: Markdown, what limits the agreement, written
  from the numbers of ``rows``.

Units: values are SI (N, mm; stiffness N/mm; UDL levels as the programme gives them); a
comparison of a programme in US units carries the unit to show beside (``us``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np

#: The quantities compared, in the report's order, with their SI unit of display and scale.
QUANTITIES: dict[str, tuple[str, float]] = {
    "stiffness": ("kN/mm", 1e3),
    "first_yield": ("kN", 1e3),
    "ultimate": ("kN", 1e3),
    "deflection": ("mm", 1.0),
    "slip": ("mm", 1.0),
}


@dataclass
class Comparison:
    """One measured quantity of one beam against the model.

    ``quantity`` one of :data:`QUANTITIES`; ``level`` where it is read (e.g. ``"P = 40 kip"``,
    empty if once per beam); ``measured`` and ``predicted`` in N, mm or N/mm (``predicted`` None
    when the model did not reach that state: a finding, reported as such); ``us`` the US unit
    and its factor to SI (e.g. ``("kip", 4448.22)``) for programmes in US units; ``lower_bound``
    when the measured value is only a bound from below (a test stopped before failure): shown
    with its error, checked as predicted ≥ measured, left out of the error statistics."""

    quantity: str
    level: str
    measured: float
    predicted: float | None
    us: tuple[str, float] | None = None
    lower_bound: bool = False

    def __post_init__(self) -> None:
        if self.quantity not in QUANTITIES:
            raise ValueError(f"unknown quantity {self.quantity!r}: one of {', '.join(QUANTITIES)}")
        if not (math.isfinite(self.measured) and self.measured != 0.0):
            raise ValueError(f"{self.quantity}: the measured value must be finite and non-zero")

    @property
    def error(self) -> float | None:
        """(predicted − measured) / measured, None when not predicted."""
        if self.predicted is None:
            return None
        return (self.predicted - self.measured) / self.measured


@dataclass
class Curve:
    """A load–deflection curve: deflection [mm] and load [N] (or the programme's load measure,
    named by ``load_label``)."""

    deflection: np.ndarray
    load: np.ndarray
    load_label: str = "load [kN]"
    load_scale: float = 1e3


@dataclass
class BeamResult:
    """One beam of the suite: its comparisons, curves and how its run ended."""

    programme: str
    beam: str
    comparisons: list[Comparison]
    measured: Curve
    predicted: Curve
    completed: bool
    stopped: str
    seconds: float
    notes: list[str] = field(default_factory=list)

    def get(self, quantity: str) -> list[Comparison]:
        """The comparisons of one quantity."""
        return [c for c in self.comparisons if c.quantity == quantity]


@dataclass(frozen=True)
class Programme:
    """A test programme of the suite: its key (``--only``), title, module and data source."""

    key: str
    title: str
    module: str
    connectors: str


#: The five programmes, in the report's order.
PROGRAMMES: tuple[Programme, ...] = (
    Programme("chapman", "Chapman & Balakrishnan (1964)", "slipbeam.validation.chapman", "studs"),
    Programme("viest", "Viest, Siess, Appleton & Newmark (1952)", "slipbeam.validation.viest", "channels"),
    Programme("slutter", "Slutter & Driscoll (1963)", "slipbeam.validation.slutter", "studs; B5 channels"),
    Programme("sheehan", "Sheehan, Dai & Lam (2018)", "slipbeam.validation.sheehan", "studs in deck"),
    Programme("suwaed", "Suwaed & Karavasilis (2020)", "slipbeam.validation.suwaed", "friction bolts"),
)


def run_end(results: Any, fu: float | None = None) -> tuple[bool, str]:
    """How a run to failure ended: ``(True, why)`` when it reached its target, ended by its
    ``stop_at_load_drop`` (the load fallen below its peak: the predicted failure), or stopped
    with the steel layer at its tensile strength ``fu`` [MPa] at the last converged step (a steel
    law constant beyond f_u has no strength left there: the beam's capacity is exhausted, the
    predicted failure, and Newton cannot go on); ``(False, why)`` for any other stop (a defect).
    ``results``: a :class:`slipbeam.Results`."""
    if results.stopped is None:
        return True, str(results.ended)
    last = results.n_steps - 1
    if fu is not None and float(results.fiber_values("steel", "stress", last).max()) >= fu * (1.0 - 1e-9):
        return True, f"the tension steel at f_u = {fu:.0f} MPa: no strength left (then: {results.stopped})"
    return False, str(results.stopped)


def programme(key: str) -> Programme:
    """The programme of ``key``; ValueError naming the keys otherwise."""
    for p in PROGRAMMES:
        if p.key == key:
            return p
    raise ValueError(f"unknown programme {key!r}: expected one of {', '.join(p.key for p in PROGRAMMES)}")
