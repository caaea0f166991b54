"""Shared pieces of the validation studies: the packaged models, load–deflection curves and the
containers a study hands to the report."""

from __future__ import annotations

import copy
import time
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from slipbeam import _examples
from slipbeam.model import Model
from slipbeam.results import Results


def packaged_model(name: str) -> dict[str, Any]:
    """The spec of the installed example ``examples/<name>.toml`` (``pi4``, ``ctb1``), which the
    validation studies read."""
    text = _examples.text(f"{name}.toml")
    return Model.from_toml(text).to_dict()


def i_beam_and_slab(
    g: dict[str, float],
    fillet_r: float,
    concrete_layers: int,
    steel: dict[str, Any],
    concrete: dict[str, Any],
    rebars: list[dict[str, Any]],
) -> dict[str, Any]:
    """The ``layers`` table of a test beam: an I-section of the dimensions ``g`` (``d``, ``bf``,
    ``tw``, ``tf`` [mm]) and fillet radius ``fillet_r`` in ``steel``, under a rectangular slab
    (``slab_width`` × ``slab_depth``) of ``concrete`` in ``concrete_layers`` fibre layers with
    ``rebars``."""
    return {
        "steel": {
            "section": {
                "type": "i_section",
                "h": g["d"],
                "b": g["bf"],
                "tw": g["tw"],
                "tf": g["tf"],
                "r": fillet_r,
                "material": steel,
            }
        },
        "concrete": {
            "section": {
                "type": "rectangle",
                "width": g["slab_width"],
                "depth": g["slab_depth"],
                "layers": concrete_layers,
                "material": concrete,
                "rebars": rebars,
            }
        },
    }


def variant(spec: dict[str, Any], **changes: Any) -> dict[str, Any]:
    """A deep copy of ``spec`` with dotted-path changes, e.g.
    ``variant(s, **{"mesh.elements_per_span": 4})``."""
    out = copy.deepcopy(spec)
    for path, value in changes.items():
        node = out
        *parents, last = path.split(".")
        for key in parents:
            node = node.setdefault(key, {})
        node[last] = value
    return out


@dataclass
class Run:
    """A finished analysis with its wall time [s] and the model it ran (``spec``)."""

    label: str
    results: Results
    seconds: float
    spec: dict[str, Any] = field(default_factory=dict)

    @property
    def iterations(self) -> int:
        """Newton iterations of the whole path."""
        return int(self.results.iterations.sum())


def run(label: str, spec: dict[str, Any], must_complete: bool = True) -> Run:
    """Runs ``spec``; raises ``RuntimeError`` if it stops before its target (with
    ``must_complete``, a validation run must finish) or has no converged step at all."""
    t0 = time.perf_counter()
    r = Model.from_dict(spec).run()
    seconds = time.perf_counter() - t0
    if (must_complete and not r.completed) or r.n_steps == 0:
        raise RuntimeError(f"{label}: the analysis stopped early: {r.stopped}")
    return Run(label, r, seconds, spec)


def load_deflection(r: Results, x: float) -> tuple[np.ndarray, np.ndarray]:
    """(downward deflection of the steel at ``x`` [mm], load factor) along the path, starting at 0."""
    i = int(np.argmin(np.abs(r.x - x)))
    w = np.array([-r.node_values("v_a", s)[i] for s in range(r.n_steps)])
    return np.concatenate([[0.0], w]), np.concatenate([[0.0], r.load_factor])


def load_at(r: Results, x: float, w: np.ndarray) -> np.ndarray:
    """Load at the deflections ``w`` [mm] under ``x``, linearly interpolated on the path."""
    dw, p = load_deflection(r, x)
    return np.interp(w, dw, p)


def nodal_penetration(r: Results) -> float:
    """Largest penetration at the contact points over all steps [mm] (what the augmented
    Lagrangian enforces); 0 without contact."""
    worst = 0.0
    for s in range(r.n_steps):
        g = r.contact_values("gap", s)
        if g.size:
            worst = max(worst, float(-g.min()))
    return worst


@dataclass
class Figure:
    """A figure of the report: file stem, caption (what it shows, one line) and the drawing
    function, called with a matplotlib Axes."""

    name: str
    caption: str
    draw: Any


@dataclass
class Section:
    """One study of the report: heading, Markdown body (may reference figures by name as
    ``{fig:name}``), figures, tables for CSV (name → (header, rows)) and key numbers for JSON."""

    title: str
    body: str
    figures: list[Figure] = field(default_factory=list)
    tables: dict[str, tuple[list[str], list[list[Any]]]] = field(default_factory=dict)
    numbers: dict[str, Any] = field(default_factory=dict)
