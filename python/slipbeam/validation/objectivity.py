"""Mesh objectivity of the regularised concrete (issue 17): the models of the study
``studies/objectivity.toml`` and of ``tests/test_mesh_objectivity.py``, and what is read from a run.

Two beams, each with 8, 16, 32, 64 and 128 elements per span and otherwise the same model:

* Chapman & Balakrishnan's A3 by the rule of the validation (:mod:`slipbeam.validation.chapman`),
  a beam whose slab crushes, to 200 mm (the rule's target, past every mesh's peak) without the
  rule's stop at a load drop; with the crack band (the default) and, for the contrast, with the
  law unregularised (``regularisation = "none"``);
* the paper's two-span CTB1 (``examples/ctb1.toml``) with the crack band in compression (the paper's
  own model keeps the law unregularised) and, in tension, the tension stiffening of its reinforced
  slab, or, for the contrast, the crack band of plain concrete; to 60 mm under
  ``dissipation_control`` from the start, with the program's default (locking-free) element.

What a run gives (:func:`reading`): the largest load on the way, the work done to the end (the area
under the load–deflection curve: the energy dissipated plus the small elastic energy left) and
whether it reached its target. Loads are the total (jack plus self-weight for A3), deflections
those of the controlled point. Units: N, mm.
"""

from __future__ import annotations

import sys
from dataclasses import replace
from typing import Any

import numpy as np

from slipbeam import _examples
from slipbeam.validation import chapman
from slipbeam.validation.common import Run

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover
    import tomli as tomllib

#: Elements per span of the study.
MESHES = (8, 16, 32, 64, 128)
#: The drop below its running maximum at which the load has passed its first peak (A3: every mesh
#: falls 8–10 % within a few mm once its slab crushes, where the steel's hardening makes it rise
#: again later).
FIRST_PEAK_DROP = 0.05
#: Targets [mm].
A3_TARGET_MM = 200.0
CTB1_TARGET_MM = 60.0


def a3(elements: int, regularisation: str = "crack_band", target_mm: float = A3_TARGET_MM) -> dict[str, Any]:
    """A3 by the rule of the validation with ``elements`` elements over the beam (one span with its
    overhangs) and the slab law ``regularisation``, to ``target_mm`` without the load-drop stop."""
    rule = replace(
        chapman.RULE, concrete_regularisation=regularisation, target_mm=target_mm, stop_at_load_drop=0.99
    )
    model = chapman.spec("A3", rule)
    model["mesh"] = {"elements_per_span": elements}
    return model


def ctb1(elements: int, tension: str = "stiffening", target_mm: float = CTB1_TARGET_MM) -> dict[str, Any]:
    """The paper's CTB1 with ``elements`` elements per span, the crack band in compression and
    the slab's tension law ``tension``, under dissipation control (Δτ = 2e5 N·mm) from the start
    to ``target_mm``, with the program's default (locking-free) element.

    ``tension = "stiffening"`` (the model of a reinforced slab): the mean tensile stress of the
    concrete between the cracks falls linearly to zero at the rebars' yield strain, 430/200 000;
    ``"softening"``: the crack band of plain concrete in tension too (G_F over each element)."""
    text = _examples.text("ctb1.toml")
    model = tomllib.loads(text)
    model["mesh"] = {"elements_per_span": elements}
    # the paper's element (linear axial) locks on coarse meshes: 8 elements per span peak about
    # 5 % above the finest mesh with it, whatever the concrete (docs/validation.md)
    model["element"].pop("axial")
    model["layers"]["concrete"]["section"]["material"]["tension"] = tension
    model["analysis"] = {
        "type": "dissipation_control",
        "control": model["analysis"]["control"],
        "target": -target_mm,
        "steps": int(target_mm / 0.5),
        "dissipation": 2e5,
        "max_steps": 3000,
    }
    model["layers"]["concrete"]["section"]["material"]["regularisation"] = "crack_band"
    return model


def ctb1_critical_length() -> float:
    """The element length L* [mm] above which an element of CTB1's slab in uniform tension, with the
    crack band of plain concrete in tension, softens as a whole: its tension stiffness
    E_s A_s − A_c f_ct/(ε_tu − ε_cr) turns negative (ε_tu = 2 G_F/(f_ct L), ε_cr = f_ct/E_cm, the
    default G_F = 73 f_cm^0.18 N/m of fib MC2010). Solving for L with ρ = A_s/A_c (A_c = b·h,
    the gross slab; E_s ρ = Σ E_s A_s / A_c): L* = 2 G_F / (f_ct (ε_cr + f_ct/(E_s ρ))). The values are
    the model's."""
    text = _examples.text("ctb1.toml")
    slab = tomllib.loads(text)["layers"]["concrete"]["section"]
    concrete = slab["material"]
    fct, ecm = concrete["fct"], concrete["Ecm"]
    gf = 73.0 * concrete["fcm"] ** 0.18 * 1e-3
    stiffness = sum(bar["area"] * bar["material"]["E"] for bar in slab["rebars"])
    es_rho = stiffness / (slab["width"] * slab["depth"])
    return float(2.0 * gf / (fct * (fct / ecm + fct / es_rho)))


def work_to(reading: dict[str, Any], deflection: float) -> float:
    """Work [N·mm] along the path of a :func:`reading` up to ``deflection`` [mm] (the trapezoidal
    area under the load–deflection curve, the last segment cut where the path first reaches
    ``deflection``)."""
    w, p = reading["deflection"], reading["load"]
    total = 0.0
    for k in range(1, len(w)):
        if w[k] >= deflection:
            pe = p[k - 1] + (p[k] - p[k - 1]) * (deflection - w[k - 1]) / (w[k] - w[k - 1])
            return total + 0.5 * (p[k - 1] + pe) * (deflection - w[k - 1])
        total += 0.5 * (p[k - 1] + p[k]) * (w[k] - w[k - 1])
    raise ValueError(f"the path ends at {w[-1]:.1f} mm, before {deflection:.1f} mm")


def reading(rn: Run) -> dict[str, Any]:
    """``peak`` (largest load [N]), ``first_peak`` (the largest load before the load first falls
    :data:`FIRST_PEAK_DROP` below its running maximum [N]: where the beam first softens, the
    crushing of A3's slab) and ``first_peak_at`` (its deflection [mm]), ``work`` (to the end of
    the path [N·mm]), ``reached`` (the deflection at the end [mm]), ``completed`` (the target was
    reached), ``ended`` (why the run ended), ``why`` (its first clause, for tables),
    ``deflection`` and ``load`` (the path from 0, [mm] and [N])."""
    r = rn.results
    x, _ = r.control_point()
    w = np.concatenate([[0.0], [r.deflection(x, s) for s in range(r.n_steps)]])
    p = np.concatenate([[0.0], r.total_load()])
    below = np.nonzero(p < (1.0 - FIRST_PEAK_DROP) * np.maximum.accumulate(p))[0]
    first = int(np.argmax(p[: below[0] if len(below) else len(p)]))
    return {
        "peak": float(p.max()),
        "first_peak": float(p[first]),
        "first_peak_at": float(w[first]),
        "work": float(np.sum(0.5 * (p[1:] + p[:-1]) * np.diff(w))),
        "reached": float(w[-1]),
        "completed": bool(r.completed),
        "ended": r.ended,
        "why": r.ended.split(" (")[0].split(": neither")[0],
        "deflection": w,
        "load": p,
    }
