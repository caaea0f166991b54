"""Chapman & Balakrishnan (1964): the six simply supported composite beams A1–A6.

Each beam is modelled from the published data in ``data/chapman1964.json`` by **one uniform
rule**: the same material laws, the same stud law and the same mesh and path control for all six
beams; the only per-beam values are the measured ones of the json (f_c, f_y of the flange, E_c,
E_s, the stud pair spacing, the slab reinforcement). Units: N, mm, MPa (the json keeps the original
in, kip, ksi, long tons and tsi; they are converted here).

The tests
---------
Span 216 in (5486.4 mm) between the supports, overall length 240 in; slab 48 × 6 in on a
12 × 6 in British Standard Beam; 3/4 in × 4 in headed studs welded in pairs; one central load
through a 9 × 7.5 in plate. Measured: mid-span deflection at W = 5 and 20 tons, the maximum load,
the slab end slip at the maximum load and the load at which end slip was first recorded.

The rule (data = taken from the json; **[assumed]** = a value the data leave open)
----------------------------------------------------------------------------------
Geometry and loading

* One beam line of 240 in with a pin and a roller on the steel 12 in from each end (so the studs
  beyond the supports act). **[assumed]**: the supports are symmetric about mid-span (the json gives
  the span and the overall length only).
* The load is a uniform load on the slab over 9 in centred at mid-span (the thesis spread the jack
  load over the 9 in plate length), 1 N in total, so the load factor is the jack load in N.
* Self-weight as constant (dead) loads over the whole length, applied before the jack load: the
  slab at **[assumed]** 24 kN/m³ (4.46 N/mm) and the steel at 77 kN/m³ over the modelled
  section (0.62 N/mm). Its mid-span moment (≈ 19 kN·m) is that of a central load of ≈ 14 kN
  (1.4 t) that the jack did not have to supply. **[assumed]**: the composite beam carried it
  (propped construction; the plastic capacity does not depend on it), and the deflection and
  slip readings were zeroed under it, so the predicted ones are measured from the dead-load
  state.

Steel beam

* Idealised I of the json: d = 12, b_f = 6, t_f = 0.66, t_w = 0.42 in, no root fillets (r = 0),
  E = E_s of the json. **[assumed]**: the flange f_y of the json for the whole section (the web
  yield stress was not reported); ``steel_trilinear`` with a yield plateau to ε_sh = 10 ε_y, strain
  hardening E_sh = E/50 up to f_u = 28 tsi (432 MPa, the minimum tensile strength of BS 15 mild
  steel). The idealised section has A = 12.40 in², 4 % less than the nominal 12.94 in² of the
  44 lb/ft 12 × 6 in BSB.

Slab

* 48 × 6 in rectangle, 20 fibre layers, EN 1992-1-1 §3.1.5 concrete (``concrete_ec2``) with
  f_cm = f_c and E_cm = E_c of the json; ε_c1, ε_cu1 = 3.5 ‰ and f_ctm from EN 1992-1-1 Table 3.1,
  linear tension softening to 10 ε_cr, residual 0.2 f_cm after crushing (program defaults).
  **[assumed]**: f_c of the json is a cylinder strength (the digitisation calls it f'_c); the cube
  interpretation (f_cyl ≈ 0.8 f_cube) is a sensitivity of :func:`sensitivity`.
* Reinforcement: the json's bar diameter and spacing, top and bottom, smeared over the 48 in width
  (area = width / spacing × bar area). **[assumed]**: bar centres 1.25 in from each face; mild
  steel bars, bilinear, f_y = 250 MPa, E = 200 GPa, E_h = 0.01 E.

Shear connection

* Pairs (2 per row) at the json's pair spacing, smeared along the whole 240 in (this reproduces
  the json's stud numbers within 1.1 %).
* Shear: Ollgaard et al. (1971), D = D_u (1 − e^{−β s})^α with the defaults β = 0.709 /mm,
  α = 0.4, linear start to s_0 = 0.03 mm (calibrated on 3/4 in studs, as here);
  D_u = the mean push-out ultimate of the json (PA1–PA3: 12.5 tons = 124.5 kN per stud).
  **[assumed]**: the push-out strength applies unchanged to every beam (the push-out concrete
  strength is not given, so no scaling by √(f_c E_c)); no chemical bond (the tests did not prevent
  it; it stiffens the tests' elastic response).
* Uplift: tension only (``[contact]``: augmented Lagrangian non-penetration at the nodes),
  ``tension_plastic`` with **[assumed]** k_v = 50 kN/mm per stud and V_u = the ACI 318 pull-out
  strength 1.4 · 8 A_brg f_c with an **[assumed]** head diameter of 1.25 in.

Element, mesh, path

* Two-layer element with the locking-free quadratic axial field, 5 Gauss–Lobatto points,
  co-rotational kinematics (the program's ``auto``); target element length 100 mm (the 9 in load
  length in two elements). The mesh study of :func:`mesh_study` shows the peak load converged
  within 1.5 % (100 against 25 mm elements).
* Displacement control of the mid-span slab deflection in 0.5 mm increments to 200 mm, stopping
  when the load has fallen 10 % below its peak. The predicted ultimate is the peak load of the
  path.

Reported quantities
-------------------
**[assumed]** for the comparison of the first end slip: the test's dial gauges resolved 1e-4 in
(0.0025 mm), so the predicted "first end slip" load is where the end slip exceeds that.

Deflections are of the steel at mid-span (under the load), interpolated on the rising branch at
the loads of 5 and 20 tons. The end slip is the slip at the slab end (x = 0, 12 in outside the
support, where the test measured it), also given at the support. The element is Euler–Bernoulli
in both layers: the steel's shear deformation, about 10 % of the 5 t deflection in the thesis's
full-interaction calculation (75 of 711 × 10⁻⁴ in for A1), is not in the model.

What the rule gives (``python -m slipbeam.validation.chapman`` prints the numbers)
---------------------------------------------------------------------------------
The deflections at 5 and 20 tons agree within about 10 %. The ultimate loads are
**under-predicted** by 14–35 %: the model's peak comes when the slab crushes at mid-span (top
fibre ≈ 3 ‰, deflection 21–30 mm), before the steel strain-hardens, so f_u, E_sh and ε_sh do not
matter. :func:`rigid_plastic_load` checks the peaks by hand (EN 1994-1-1 stress blocks, the
self-weight deducted): they are 0.91–1.02 times the rigid-plastic jack load P_pl, while the tests
reached 1.19–1.45 P_pl. :func:`ductility_study` reruns the beams with a concrete that never
softens: A1–A4 reach their test loads only at top-fibre strains of 0.7–1.7 %, far beyond
unconfined concrete, and A5, A6 not at all by 120 mm (they have the fewest studs: connection
degrees 1.42 and 1.01). A softening law more ductile
than EN 1992-1-1's localises in one element (the slab kinks and lifts off the steel next to the
load) and gives mesh-dependent peaks, so no such law is part of the rule.

Run ``python -m slipbeam.validation.chapman`` for the table; ``--mesh`` adds the mesh study and
``--sensitivity`` the sensitivity of the ultimate load to the open assumptions.
"""

from __future__ import annotations

import argparse
import json
import math
import re
import time
from dataclasses import asdict, dataclass, replace
from functools import cache
from importlib import resources
from typing import Any

import numpy as np

from slipbeam import _core, studs
from slipbeam.model import Model
from slipbeam.results import Results
from slipbeam.validation.common import Figure, Section

#: The six beams.
BEAMS = ("A1", "A2", "A3", "A4", "A5", "A6")

# ----------------------------------------------------------------------------- units (exact)
#: One inch [mm].
INCH = 25.4
#: One pound-force [N].
LBF = 4.4482216152605
#: One kip per square inch [MPa].
KSI = 1000.0 * LBF / INCH**2
#: One long ton-force, 2240 lbf [N] (9.964 kN).
TON = 2240.0 * LBF
#: One long ton per square inch [MPa] (15.444 MPa).
TSI = TON / INCH**2

#: The load levels of the measured deflections [N].
LOAD_5T = 5.0 * TON
LOAD_20T = 20.0 * TON


@dataclass(frozen=True)
class Rule:
    """The uniform modelling rule: every value the data leave open (see the module docstring).

    The defaults are the rule of the validation; :func:`sensitivity` varies them one at a time.
    """

    # geometry and loading
    support_offset_in: float = 12.0
    load_length_in: float = 9.0
    point_load: bool = False
    self_weight: bool = True
    concrete_unit_weight_n_mm3: float = 24e-6
    steel_unit_weight_n_mm3: float = 77e-6
    # steel beam
    fillet_r_mm: float = 0.0
    eps_sh_over_eps_y: float = 10.0
    esh_over_e: float = 1.0 / 50.0
    fu_mpa: float = 28.0 * TSI
    # slab
    fc_factor: float = 1.0
    concrete_layers: int = 20
    eps_c1: float | None = None
    eps_cu1: float | None = None
    concrete_residual: float = 0.2
    bar_cover_in: float = 1.25
    bar_fy_mpa: float = 250.0
    bar_e_mpa: float = 200_000.0
    bar_hardening: float = 0.01
    include_rebar: bool = True
    # shear connection
    du_n: float | None = None
    beta: float = 18.0 / 25.4
    alpha: float = 0.4
    s0_mm: float = 0.03
    kv_n_per_mm: float = 50_000.0
    head_diameter_in: float = 1.25
    placement: str = "smeared"
    contact: bool = True
    # element, mesh and path
    element_length_mm: float = 100.0
    lobatto_points: int = 5
    step_mm: float = 0.5
    target_mm: float = 200.0
    stop_at_load_drop: float = 0.1


#: The rule of the validation.
RULE = Rule()


@cache
def _data() -> dict[str, Any]:
    text = resources.files("slipbeam.validation").joinpath("data", "chapman1964.json").read_text("utf-8")
    data: dict[str, Any] = json.loads(text)
    return data


def _beam(beam: str) -> dict[str, Any]:
    if beam not in BEAMS:
        raise KeyError(f"unknown beam {beam!r}: expected one of {', '.join(BEAMS)}")
    b: dict[str, Any] = _data()["beams"][beam]
    return b


def _fraction(text: str) -> float:
    num, _, den = text.partition("/")
    return float(num) / float(den) if den else float(num)


def rebar_layer_area(beam: str) -> float:
    """Area of one layer of longitudinal bars [mm²]: the json's bar diameter and spacing smeared
    over the slab width (width / spacing bars)."""
    text = _beam(beam)["rebar"]
    m = re.match(r"\s*([\d/.]+)\s*in bars at\s*([\d.]+)\s*in", text)
    if m is None:
        raise ValueError(f"cannot read the reinforcement of {beam}: {text!r}")
    bar = _fraction(m.group(1)) * INCH
    spacing = float(m.group(2)) * INCH
    width = _data()["common"]["slab"]["width_mm"]
    return width / spacing * math.pi / 4.0 * bar**2


def materials(beam: str, rule: Rule = RULE) -> dict[str, float]:
    """The measured material values of a beam in SI (f_c as modelled, i.e. × ``rule.fc_factor``)."""
    b = _beam(beam)
    return {
        "fc": b["fc_ksi"] * KSI * rule.fc_factor,
        "Ec": b["Ec_1e6psi"] * 1e3 * KSI,
        "Es": b["Es_tsi"] * TSI,
        "fy": b["fy_flange_ksi"] * KSI,
        "pair_spacing": b["pair_spacing_in"] * INCH,
    }


def stud_strength(rule: Rule = RULE) -> float:
    """D_u per stud [N]: the rule's value, or the mean push-out ultimate of the json."""
    if rule.du_n is not None:
        return rule.du_n
    tons = _data()["common"]["studs"]["pushout_ultimate_per_stud_tons"].values()
    return float(np.mean(list(tons))) * TON


def geometry() -> dict[str, float]:
    """Overall length, support positions, mid-span and the cross-section dimensions [mm]."""
    c = _data()["common"]
    length = c["overall_length_in"] * INCH
    span = c["span_mm"]
    return {
        "length": length,
        "span": span,
        "mid": length / 2.0,
        "slab_width": c["slab"]["width_mm"],
        "slab_depth": c["slab"]["thickness_mm"],
        "d": c["steel"]["d_in"] * INCH,
        "bf": c["steel"]["bf_in"] * INCH,
        "tf": c["steel"]["tf_in"] * INCH,
        "tw": c["steel"]["tw_in"] * INCH,
    }


def self_weight(rule: Rule = RULE) -> tuple[float, float]:
    """Self-weight per unit length [N/mm] of the slab and of the steel (the idealised section of
    :func:`geometry`), from the rule's unit weights [N/mm³]."""
    g = geometry()
    steel_area = 2 * g["bf"] * g["tf"] + (g["d"] - 2 * g["tf"]) * g["tw"]
    return (
        rule.concrete_unit_weight_n_mm3 * g["slab_width"] * g["slab_depth"],
        rule.steel_unit_weight_n_mm3 * steel_area,
    )


def spec(beam: str, rule: Rule = RULE) -> dict[str, Any]:
    """The model of one beam as a dict for :meth:`slipbeam.Model.from_dict`.

    Parameters
    ----------
    beam : str
        ``"A1"`` … ``"A6"``.
    rule : Rule
        The modelling rule (default: the rule of the validation, :data:`RULE`).

    Returns
    -------
    dict
        The model; its ``title`` names the measured and the assumed values.
    """
    g = geometry()
    m = materials(beam, rule)
    length, mid = g["length"], g["mid"]
    offset = rule.support_offset_in * INCH
    eps_y = m["fy"] / m["Es"]
    steel = {
        "type": "steel_trilinear",
        "E": m["Es"],
        "fy": m["fy"],
        "eps_sh": rule.eps_sh_over_eps_y * eps_y,
        "Esh": rule.esh_over_e * m["Es"],
        "fu": rule.fu_mpa,
    }
    concrete: dict[str, Any] = {
        "type": "concrete_ec2",
        "fcm": m["fc"],
        "Ecm": m["Ec"],
        "tension": "softening",
        "residual": rule.concrete_residual,
    }
    if rule.eps_c1 is not None:
        concrete["eps_c1"] = rule.eps_c1
    if rule.eps_cu1 is not None:
        concrete["eps_cu1"] = rule.eps_cu1
    bar = {
        "type": "steel_bilinear",
        "E": rule.bar_e_mpa,
        "fy": rule.bar_fy_mpa,
        "Eh": rule.bar_hardening * rule.bar_e_mpa,
    }
    cover = rule.bar_cover_in * INCH
    area = rebar_layer_area(beam)
    rebars = (
        [
            {"area": area, "from_top": cover, "material": bar},
            {"area": area, "from_top": g["slab_depth"] - cover, "material": bar},
        ]
        if rule.include_rebar
        else []
    )
    d_stud = 0.75 * INCH
    vu = studs.aci_pullout(d_stud, rule.head_diameter_in * INCH, m["fc"])
    studs_spec: dict[str, Any] = {"per_row": 2, "placement": rule.placement}
    if rule.placement == "smeared":
        studs_spec["spacing"] = m["pair_spacing"]
    else:
        pairs = _beam(beam)["studs"] // 2
        e = m["pair_spacing"]
        studs_spec["positions"] = [mid + (i - (pairs - 1) / 2.0) * e for i in range(pairs)]
    half = rule.load_length_in * INCH / 2.0
    load: dict[str, Any] = (
        {"type": "point", "x": mid, "layer": "concrete", "fy": -1.0}
        if rule.point_load
        else {
            "type": "uniform",
            "from": mid - half,
            "to": mid + half,
            "layer": "concrete",
            "qy": -1.0 / (2 * half),
        }
    )
    title = (
        f"Chapman & Balakrishnan (1964) beam {beam}: measured f_c = {m['fc'] / rule.fc_factor:.1f} MPa "
        f"(modelled {m['fc']:.1f}), E_c = {m['Ec']:.0f} MPa, f_y = {m['fy']:.1f} MPa (flange), "
        f"E_s = {m['Es']:.0f} MPa, stud pairs at {m['pair_spacing']:.1f} mm, rebar {_beam(beam)['rebar']}; "
        f"ASSUMED: f_c = cylinder strength, f_y of the flange for the whole section, "
        f"ε_sh = {rule.eps_sh_over_eps_y:g} ε_y, E_sh = E/{1 / rule.esh_over_e:.0f}, "
        f"f_u = {rule.fu_mpa:.0f} MPa, "
        f"bars f_y = {rule.bar_fy_mpa:.0f} MPa at {rule.bar_cover_in} in cover, "
        f"Ollgaard studs D_u = {stud_strength(rule) / 1e3:.1f} kN (push-out mean), "
        f"k_v = {rule.kv_n_per_mm / 1e3:.0f} kN/mm, V_u = {vu / 1e3:.0f} kN (ACI pull-out, d_h = "
        f"{rule.head_diameter_in} in), symmetric supports {rule.support_offset_in} in from the ends"
        + (
            f", self-weight as dead load (slab {rule.concrete_unit_weight_n_mm3 * 1e6:g} kN/m³)"
            if rule.self_weight
            else ", no self-weight"
        )
    )
    loads = [load]
    if rule.self_weight:
        slab_q, steel_q = self_weight(rule)
        loads += [
            {"type": "uniform", "layer": "concrete", "qy": -slab_q, "constant": True},
            {"type": "uniform", "layer": "steel", "qy": -steel_q, "constant": True},
        ]
    model: dict[str, Any] = {
        "title": title,
        "beam": {"spans": [length]},
        "layers": {
            "steel": {
                "section": {
                    "type": "i_section",
                    "h": g["d"],
                    "b": g["bf"],
                    "tw": g["tw"],
                    "tf": g["tf"],
                    "r": rule.fillet_r_mm,
                    "material": steel,
                }
            },
            "concrete": {
                "section": {
                    "type": "rectangle",
                    "width": g["slab_width"],
                    "depth": g["slab_depth"],
                    "layers": rule.concrete_layers,
                    "material": concrete,
                    "rebars": rebars,
                }
            },
        },
        "connection": {
            "shear": {
                "type": "ollgaard",
                "du": stud_strength(rule),
                "beta": rule.beta,
                "alpha": rule.alpha,
                "s0": rule.s0_mm,
            },
            "uplift": {"type": "tension_plastic", "k": rule.kv_n_per_mm, "vu": vu},
            "studs": studs_spec,
        },
        "supports": [
            {"x": offset, "layer": "steel", "type": "pin"},
            {"x": length - offset, "layer": "steel", "type": "roller"},
        ],
        "loads": loads,
        "mesh": {"element_length": rule.element_length_mm},
        "element": {
            "axial": "quadratic",
            "integration": {"rule": "gauss_lobatto", "points": rule.lobatto_points},
        },
        "analysis": {
            "type": "displacement_control",
            "control": {"x": mid, "layer": "concrete", "dof": "v"},
            "target": -rule.target_mm,
            "steps": round(rule.target_mm / rule.step_mm),
            "newton": {"stop_at_load_drop": rule.stop_at_load_drop},
        },
    }
    if rule.contact:
        model["contact"] = {"method": "augmented_lagrangian", "tolerance": 1e-3}
    return model


def measured(beam: str) -> dict[str, float | None]:
    """The test results of one beam in SI.

    Returns
    -------
    dict
        ``ultimate`` [N], ``deflection_5t`` and ``deflection_20t`` [mm] (mid-span, at W = 5 and
        20 tons), ``end_slip_ultimate`` [mm] (slab end slip at the maximum load),
        ``first_end_slip_load`` [N] or None (no end slip recorded).
    """
    b = _beam(beam)
    first = b["first_end_slip_tons"]
    return {
        "ultimate": b["ultimate_tons"] * TON,
        "deflection_5t": b["defl_5t_1e-4in"] * 1e-4 * INCH,
        "deflection_20t": b["defl_20t_1e-3in"] * 1e-3 * INCH,
        "end_slip_ultimate": b["end_slip_ult_in"] * INCH,
        "first_end_slip_load": None if first is None else first * TON,
    }


def _rising_interp(load: np.ndarray, value: np.ndarray, target: float) -> float:
    """``value`` where the rising branch of ``load`` (up to its first maximum) reaches ``target``."""
    k = int(np.argmax(load))
    lam = np.maximum.accumulate(load[: k + 1])
    if target > lam[-1]:
        return math.nan
    return float(np.interp(target, lam, value[: k + 1]))


def predict(beam: str, rule: Rule = RULE) -> dict[str, Any]:
    """Runs the model of one beam and returns its predictions in SI.

    Parameters
    ----------
    beam : str
        ``"A1"`` … ``"A6"``.
    rule : Rule
        The modelling rule (default :data:`RULE`).

    Returns
    -------
    dict
        ``ultimate`` [N] (peak load of the path), ``deflection_at_peak`` [mm],
        ``deflection_5t``, ``deflection_20t`` [mm] (steel, mid-span, on the rising branch),
        ``end_slip_ultimate`` [mm] (|slip| at the slab end x = 0 at the peak),
        ``support_slip_ultimate`` [mm] (|slip| at the support), ``first_end_slip_load`` [N]
        (load at which the end slip first exceeds 0.0025 mm = 1e-4 in, the resolution assumed
        for the test's dial gauges), ``max_penetration`` [mm] (largest over the path up to the
        peak, sampled between the nodes too), ``load`` [N] and ``deflection`` [mm] (the
        load–deflection path from 0), ``peak_is_last_step`` (True if the path never passed its
        peak), ``drop_after_peak`` (how far the load fell after the peak before the path ended, as
        a fraction of the peak), ``stopped`` (why the analysis ended early, or None), ``ended``, ``steps``,
        ``seconds`` (run time) and ``notes`` (values the program derived).
    """
    g = geometry()
    mid = g["mid"]
    t0 = time.perf_counter()
    r: Results = Model.from_dict(spec(beam, rule)).run()
    seconds = time.perf_counter() - t0
    if r.n_steps == 0:
        raise RuntimeError(f"{beam}: no converged step: {r.stopped}")
    w = np.array([r.deflection(mid, s, layer="steel") for s in range(r.n_steps)])
    i_sup = int(np.argmin(np.abs(r.x - rule.support_offset_in * INCH)))
    slip = np.array([r.node_values("slip", s) for s in range(r.n_steps)])
    if rule.self_weight:
        # step 1 is the dead-load state (load factor 0): the readings are zeroed there
        load, defl = r.load_factor.copy(), w - w[0]
        slip = slip - slip[0]
    else:
        load, defl = np.concatenate([[0.0], r.load_factor]), np.concatenate([[0.0], w])
    # the jack-load steps (after the dead-load state) and the peak among them
    first = 1 if rule.self_weight else 0
    k = first + int(np.argmax(r.load_factor[first:]))
    at_peak = k + 1 - first  # index of the peak in `load` and `defl`
    end_slip = np.abs(slip[:, 0])
    slipped = np.nonzero(end_slip[first:] > 1e-4 * INCH)[0] + first
    return {
        "ultimate": float(r.load_factor[k]),
        "deflection_at_peak": float(defl[at_peak]),
        "deflection_5t": _rising_interp(load, defl, LOAD_5T),
        "deflection_20t": _rising_interp(load, defl, LOAD_20T),
        "end_slip_ultimate": float(end_slip[k]),
        "support_slip_ultimate": float(abs(slip[k, i_sup])),
        "first_end_slip_load": float(r.load_factor[slipped[0]]) if slipped.size else None,
        "max_penetration": float(np.max(r.max_penetration[: k + 1])),
        "max_penetration_path": float(np.max(r.max_penetration)),
        "load": load,
        "deflection": defl,
        "peak_is_last_step": k == r.n_steps - 1,
        "drop_after_peak": float(1.0 - r.load_factor[-1] / r.load_factor[k]),
        "stopped": r.stopped,
        "ended": r.ended,
        "steps": r.n_steps,
        "seconds": seconds,
        "notes": list(r.notes),
    }


def _pct(pred: float | None, meas: float | None) -> float:
    if pred is None or meas is None or not math.isfinite(pred) or meas == 0.0:
        return math.nan
    return 100.0 * (pred - meas) / meas


def compare(rule: Rule = RULE, beams: tuple[str, ...] = BEAMS) -> list[dict[str, Any]]:
    """Predicted against measured for every beam: one dict per beam with ``beam``,
    ``predicted`` (:func:`predict`), ``measured`` (:func:`measured`) and ``error_ultimate`` [%]."""
    rows = []
    for b in beams:
        p, m = predict(b, rule), measured(b)
        rows.append(
            {"beam": b, "predicted": p, "measured": m, "error_ultimate": _pct(p["ultimate"], m["ultimate"])}
        )
    return rows


def mean_absolute_error(rows: list[dict[str, Any]]) -> float:
    """Mean absolute error of the ultimate load over ``rows`` of :func:`compare` [%]."""
    return float(np.mean([abs(r["error_ultimate"]) for r in rows]))


def mesh_study(
    lengths: tuple[float, ...] = (200.0, 100.0, 50.0, 25.0), beams: tuple[str, ...] = BEAMS
) -> dict[str, list[float]]:
    """Peak load [N] of every beam for the target element lengths ``lengths`` [mm]."""
    return {b: [predict(b, replace(RULE, element_length_mm=h))["ultimate"] for h in lengths] for b in beams}


def rigid_plastic_load(beam: str, rule: Rule = RULE) -> dict[str, float]:
    """The central load of the rigid-plastic mechanism at mid-span, by hand (EN 1994-1-1
    §6.2.1.2 stress blocks), an independent check on the model's peak.

    Stress blocks over the section of :func:`spec`: the slab concrete 0.85 f_c in compression
    above the plastic neutral axis (no tension), the bars of the rule ±f_y,bar, the idealised
    steel I ±f_y (no fillets). The neutral axis depth z below the slab top balances the axial
    forces (bisection); M_pl is the moment of the blocks. Connection degree η = (studs between a
    slab end and mid-span) × D_u / (slab compression force); for η < 1 the linear interpolation
    M = M_pl,a + η (M_pl − M_pl,a) of EN 1994-1-1 §6.2.1.3(5), with M_pl,a = f_y W_pl,a of the
    steel. With the rule's self-weight q (slab and steel, over the whole length, overhangs a
    beyond the supports) the mechanism gives the central (jack) load
    P_pl = 4 (M − q L²/8 + q a²/2) / L, with L the span between the supports (216 in); without
    it, P_pl = 4 M / L.

    Returns
    -------
    dict
        ``load`` [N] (the jack load), ``moment`` [N·mm], ``neutral_axis`` [mm below the slab top],
        ``eta`` (η, not capped), ``slab_force`` [N] and ``dead_moment`` [N·mm] (of the
        self-weight at mid-span).
    """
    g = geometry()
    m = materials(beam, rule)
    hc, d, bf, tf, tw = g["slab_depth"], g["d"], g["bf"], g["tf"], g["tw"]
    fc, fy = 0.85 * m["fc"], m["fy"]
    area = rebar_layer_area(beam) if rule.include_rebar else 0.0
    cover = rule.bar_cover_in * INCH
    bars = [(cover, area), (hc - cover, area)]
    # steel plates (top depth, bottom depth, width) below the slab top
    plates = [(hc, hc + tf, bf), (hc + tf, hc + d - tf, tw), (hc + d - tf, hc + d, bf)]

    def blocks(z: float) -> tuple[float, float, float]:
        """(net compression [N], moment about the slab top [N·mm], slab force [N]) for the
        neutral axis at depth z."""
        xc = min(z, hc)
        slab = fc * g["slab_width"] * xc
        net, mom = slab, slab * xc / 2.0
        for y, a in bars:
            f = rule.bar_fy_mpa * a * (1.0 if y < z else -1.0)
            net, mom = net + f, mom + f * y
            slab += f if y < z else 0.0
        for top, bot, w in plates:
            above = min(max(z, top), bot)  # the part above z is in compression
            c, t = fy * w * (above - top), fy * w * (bot - above)
            net += c - t
            mom += c * (top + above) / 2.0 - t * (above + bot) / 2.0
        return net, mom, slab

    lo, hi = 0.0, hc + d
    for _ in range(200):
        z = 0.5 * (lo + hi)
        if blocks(z)[0] > 0.0:
            hi = z
        else:
            lo = z
    z = 0.5 * (lo + hi)
    net, mom, slab = blocks(z)
    # moment of the couple: compression above z, tension below (net ≈ 0, so any point will do)
    m_pl = -mom + net * z
    pairs_half = _beam(beam)["studs"] / 2.0
    eta = pairs_half * stud_strength(rule) / slab
    if eta < 1.0:
        w_pl = bf * tf * (d - tf) + tw * (d - 2.0 * tf) ** 2 / 4.0
        m_pl = fy * w_pl + eta * (m_pl - fy * w_pl)
    q = sum(self_weight(rule)) if rule.self_weight else 0.0
    a = rule.support_offset_in * INCH
    m_dead = q * g["span"] ** 2 / 8.0 - q * a * a / 2.0
    return {
        "load": 4.0 * (m_pl - m_dead) / g["span"],
        "moment": m_pl,
        "neutral_axis": z,
        "eta": eta,
        "slab_force": slab,
        "dead_moment": m_dead,
    }


#: Top-fibre strains of the concrete-ductility study (:func:`ductility_study`).
DUCTILITY_STRAINS = (3.5e-3, 5e-3, 7e-3, 10e-3)
#: Deflection to which the ductility study runs [mm].
DUCTILITY_TARGET_MM = 120.0


def non_softening_spec(
    beam: str, rule: Rule = RULE, target_mm: float = DUCTILITY_TARGET_MM
) -> dict[str, Any]:
    """:func:`spec` with a slab concrete that never softens: the EN 1992-1-1 curve up to f_cm at
    ε_c1 = 0.7 f_cm^0.31 ‰ (≤ 2.8 ‰, Table 3.1), then constant (ε_cu1 = ε_c1), and the path to
    ``target_mm`` without the load-drop stop. Not a rule of the validation: a probe of how much
    concrete ductility the tests' maximum loads imply."""
    model = spec(beam, replace(rule, target_mm=target_mm))
    concrete = model["layers"]["concrete"]["section"]["material"]
    eps_c1 = _core.ec2_table_3_1(concrete["fcm"])["eps_c1"]  # the core's EC2 Table 3.1
    concrete["eps_c1"] = eps_c1
    concrete["eps_cu1"] = eps_c1
    model["analysis"]["newton"] = {}
    return model


def ductility_study(
    beams: tuple[str, ...] = BEAMS, strains: tuple[float, ...] = DUCTILITY_STRAINS
) -> dict[str, dict[str, Any]]:
    """Load [N] and mid-span deflection [mm] when the most compressed concrete fibre of the slab
    first reaches each of ``strains`` (magnitudes), with the non-softening concrete of
    :func:`non_softening_spec`; None where the path to 120 mm never reaches it.

    Per beam: ``loads``, ``deflections`` (one per strain), ``test_load_at`` (the deflection [mm]
    and top-fibre strain where the path first reaches the test's maximum load, or None),
    ``end_load`` [N] (at 120 mm), ``completed`` and ``stopped``."""
    out: dict[str, dict[str, Any]] = {}
    for b in beams:
        model = non_softening_spec(b)
        r = Model.from_dict(model).run()
        mask = r.fiber_layout("concrete")["concrete"]
        top = np.array([-r.fiber_values("concrete", "strain", s)[:, mask].min() for s in range(r.n_steps)])
        mid = model["analysis"]["control"]["x"]
        # deflections from the dead-load state (step 1) when there is self-weight
        w0 = r.deflection(mid, 0, layer="steel") if RULE.self_weight else 0.0
        row: dict[str, Any] = {"completed": r.completed, "stopped": r.stopped, "loads": [], "deflections": []}
        for eps in strains:
            hit = np.nonzero(top >= eps)[0]
            row["loads"].append(float(r.load_factor[hit[0]]) if hit.size else None)
            w = float(r.deflection(mid, int(hit[0]), layer="steel")) - w0 if hit.size else None
            row["deflections"].append(w)
        reach = np.nonzero(r.load_factor >= measured(b)["ultimate"])[0]
        row["test_load_at"] = (
            {
                "deflection": float(r.deflection(mid, int(reach[0]), layer="steel")) - w0,
                "strain": float(top[reach[0]]),
            }
            if reach.size
            else None
        )
        row["end_load"] = float(r.load_factor[-1])
        out[b] = row
    return out


#: One-at-a-time variations of the open assumptions: (label, changes to :data:`RULE`).
VARIATIONS: tuple[tuple[str, dict[str, Any]], ...] = (
    ("f_u = 30 tsi (463 MPa)", {"fu_mpa": 30.0 * TSI}),
    ("E_sh = E/30", {"esh_over_e": 1.0 / 30.0}),
    ("E_sh = E/100", {"esh_over_e": 1.0 / 100.0}),
    ("eps_sh = 12 eps_y", {"eps_sh_over_eps_y": 12.0}),
    ("eps_sh = 8 eps_y", {"eps_sh_over_eps_y": 8.0}),
    ("f_c = cube strength (f_cyl = 0.8 f_c)", {"fc_factor": 0.8}),
    ("k_v = 5 kN/mm per stud", {"kv_n_per_mm": 5_000.0}),
    ("k_v = 500 kN/mm per stud", {"kv_n_per_mm": 500_000.0}),
    ("Ollgaard beta = 0.3 /mm (softer studs)", {"beta": 0.3}),
    ("Ollgaard beta = 1.5 /mm (stiffer studs)", {"beta": 1.5}),
    ("D_u = 0.8 x push-out", {"du_n": 0.8 * 12.5 * TON}),
    ("discrete stud pairs (json count)", {"placement": "discrete"}),
    ("point load instead of 9 in", {"point_load": True}),
    ("no slab reinforcement", {"include_rebar": False}),
    ("bars f_y = 300 MPa", {"bar_fy_mpa": 300.0}),
    ("fillets r = 0.79 in (A = 12.94 in2)", {"fillet_r_mm": 0.79 * INCH}),
    ("concrete eps_c1 = 2.5 permille", {"eps_c1": 2.5e-3}),
    ("no self-weight", {"self_weight": False}),
)


def sensitivity(beams: tuple[str, ...] = BEAMS) -> list[tuple[str, list[float]]]:
    """Change of the predicted ultimate load [%] against :data:`RULE` for each of
    :data:`VARIATIONS`, one list per variation (one value per beam)."""
    base = {b: predict(b)["ultimate"] for b in beams}
    out = []
    for label, changes in VARIATIONS:
        rule = replace(RULE, **changes)
        out.append((label, [_pct(predict(b, rule)["ultimate"], base[b]) for b in beams]))
    return out


def _fmt(v: float | None, spec_: str) -> str:
    return "—" if v is None or not math.isfinite(v) else format(v, spec_)


def table(rows: list[dict[str, Any]]) -> str:
    """The comparison of :func:`compare` as a text table (loads in kN, lengths in mm)."""
    head = (
        f"{'beam':4} | {'P_u pred':>8} {'test':>6} {'err%':>6} | {'w5t pred':>8} {'test':>5} {'err%':>5} | "
        f"{'w20t pred':>9} {'test':>5} {'err%':>5} | {'slip_end':>8} {'slip_sup':>8} {'test':>6} | "
        f"{'1st slip':>8} {'test':>5} | {'w_peak':>6} {'pen':>7} {'time s':>6}"
    )
    lines = [head, "-" * len(head)]
    for row in rows:
        p, m = row["predicted"], row["measured"]
        first_test = m["first_end_slip_load"]
        lines.append(
            f"{row['beam']:4} | {p['ultimate'] / 1e3:8.1f} {m['ultimate'] / 1e3:6.1f} "
            f"{row['error_ultimate']:+6.1f} | "
            f"{_fmt(p['deflection_5t'], '8.2f')} {m['deflection_5t']:5.2f} "
            f"{_fmt(_pct(p['deflection_5t'], m['deflection_5t']), '+5.1f')} | "
            f"{_fmt(p['deflection_20t'], '9.2f')} {m['deflection_20t']:5.2f} "
            f"{_fmt(_pct(p['deflection_20t'], m['deflection_20t']), '+5.1f')} | "
            f"{p['end_slip_ultimate']:8.3f} {p['support_slip_ultimate']:8.3f} "
            f"{m['end_slip_ultimate']:6.3f} | "
            f"{_fmt(None if p['first_end_slip_load'] is None else p['first_end_slip_load'] / 1e3, '8.1f')} "
            f"{_fmt(None if first_test is None else first_test / 1e3, '5.1f')} | "
            f"{p['deflection_at_peak']:6.1f} {p['max_penetration']:7.4f} {p['seconds']:6.2f}"
        )
    lines.append(f"mean absolute error of the ultimate load: {mean_absolute_error(rows):.1f} %")
    for row in rows:
        p = row["predicted"]
        if p["peak_is_last_step"]:
            lines.append(f"{row['beam']}: the path never passed its peak: {p['stopped'] or p['ended']}")
        elif p["stopped"]:
            lines.append(
                f"{row['beam']}: ended {100 * p['drop_after_peak']:.1f} % below the peak, "
                f"{p['steps']} steps: {p['stopped']}"
            )
    return "\n".join(lines)


@dataclass
class Study:
    """The whole Chapman study: :func:`compare` rows, the rigid-plastic loads by hand
    (:func:`rigid_plastic_load`) and the concrete-ductility probe (:func:`ductility_study`)."""

    rows: list[dict[str, Any]]
    plastic: dict[str, dict[str, float]]
    ductility: dict[str, dict[str, Any]]


def compute() -> Study:
    """Runs the six beams by the rule (:func:`compare`, a few seconds) and the ductility probe
    (about half a minute)."""
    return Study(compare(), {b: rigid_plastic_load(b) for b in BEAMS}, ductility_study())


def _plastic_table(study: Study) -> str:
    head = (
        "| beam | P_pl by hand [kN] | connection degree η | test / P_pl | model peak / P_pl |\n"
        "|---|---|---|---|---|\n"
    )
    lines = []
    for r in study.rows:
        pl = study.plastic[r["beam"]]
        lines.append(
            f"| {r['beam']} | {pl['load'] / 1e3:.1f} | {pl['eta']:.2f} | "
            f"{r['measured']['ultimate'] / pl['load']:.2f} | {r['predicted']['ultimate'] / pl['load']:.2f} |"
        )
    return head + "\n".join(lines) + "\n"


def _ductility_table(study: Study) -> str:
    strains = " | ".join(f"ε = {1e3 * e:g} ‰" for e in DUCTILITY_STRAINS)
    head = (
        f"| beam | {strains} | test load reached at w [mm], top strain [‰] | load at "
        f"{DUCTILITY_TARGET_MM:.0f} mm [kN] |\n|---|" + "---|" * (len(DUCTILITY_STRAINS) + 2) + "\n"
    )
    lines = []
    for r in study.rows:
        d = study.ductility[r["beam"]]
        test = r["measured"]["ultimate"]
        cells = [
            "not reached" if p is None else f"{p / 1e3:.0f} kN ({_pct(p, test):+.0f} %), w = {w:.0f} mm"
            for p, w in zip(d["loads"], d["deflections"], strict=True)
        ]
        at = d["test_load_at"]
        reach = (
            f"not reached by {DUCTILITY_TARGET_MM:.0f} mm"
            if at is None
            else f"{at['deflection']:.0f} mm, {1e3 * at['strain']:.1f} ‰"
        )
        lines.append(f"| {r['beam']} | " + " | ".join(cells) + f" | {reach} | {d['end_load'] / 1e3:.0f} |")
    return head + "\n".join(lines) + "\n"


def section(study: Study) -> Section:
    """The report section: predicted against measured for A1–A6, the rigid-plastic check, the
    concrete-ductility probe and the rule's assumptions."""
    rows = study.rows
    mae = mean_absolute_error(rows)

    def draw_curves(ax: Any) -> None:
        for k, row in enumerate(rows):
            p, m = row["predicted"], row["measured"]
            colour = f"C{k}"
            ax.plot(p["deflection"], p["load"] / 1e3, color=colour, label=f"{row['beam']} model")
            ax.axhline(m["ultimate"] / 1e3, color=colour, ls=":", lw=0.8)
            ax.plot(
                [m["deflection_5t"], m["deflection_20t"]],
                [LOAD_5T / 1e3, LOAD_20T / 1e3],
                "o",
                color=colour,
                ms=4,
            )
        ax.set_xlabel("mid-span deflection of the steel [mm]")
        ax.set_ylabel("central load W [kN]")
        ax.legend(ncol=2, fontsize=8)

    def draw_ultimate(ax: Any) -> None:
        x = np.arange(len(rows))
        ax.bar(x - 0.2, [r["measured"]["ultimate"] / 1e3 for r in rows], 0.4, label="test")
        ax.bar(x + 0.2, [r["predicted"]["ultimate"] / 1e3 for r in rows], 0.4, label="model (peak)")
        ax.set_xticks(x, [r["beam"] for r in rows])
        ax.set_xlabel("beam")
        ax.set_ylabel("ultimate load [kN]")
        ax.legend()

    lines = []
    for row in rows:
        p, m = row["predicted"], row["measured"]
        lines.append(
            "| "
            + " | ".join(
                [
                    row["beam"],
                    f"{p['ultimate'] / 1e3:.1f}",
                    f"{m['ultimate'] / 1e3:.1f}",
                    f"{row['error_ultimate']:+.1f}",
                    f"{p['deflection_5t']:.2f} / {m['deflection_5t']:.2f}",
                    f"{_pct(p['deflection_5t'], m['deflection_5t']):+.1f}",
                    f"{p['deflection_20t']:.2f} / {m['deflection_20t']:.2f}",
                    f"{_pct(p['deflection_20t'], m['deflection_20t']):+.1f}",
                    f"{p['end_slip_ultimate']:.3f} / {m['end_slip_ultimate']:.3f}",
                    f"{p['deflection_at_peak']:.1f}",
                    f"{p['max_penetration']:.4f}",
                ]
            )
            + " |"
        )
    within = [r["beam"] for r in rows if abs(r["error_ultimate"]) <= 15.0]
    errors = [abs(r["error_ultimate"]) for r in rows]
    err_lo, err_hi = min(errors), max(errors)
    low = "under-predicted" if all(r["error_ultimate"] < 0 for r in rows) else "off"
    stopped = [r["predicted"] for r in rows if r["predicted"]["stopped"]]
    ended = (
        f"{len(stopped)} of the runs end with a Newton failure "
        f"{100 * min(p['drop_after_peak'] for p in stopped):.1f}–"
        f"{100 * max(p['drop_after_peak'] for p in stopped):.1f} % below their peak (a snap-back: arc "
        "length shows the load falling back)"
        if stopped
        else "Every run passes its peak"
    )
    plastic = [study.plastic[r["beam"]]["load"] for r in rows]
    to_test = [r["measured"]["ultimate"] / p for r, p in zip(rows, plastic, strict=True)]
    to_model = [r["predicted"]["ultimate"] / p for r, p in zip(rows, plastic, strict=True)]
    pl_lo, pl_hi = min(plastic) / 1e3, max(plastic) / 1e3
    test_lo, test_hi, mod_lo, mod_hi = min(to_test), max(to_test), min(to_model), max(to_model)
    plastic_table, ductility_table = _plastic_table(study), _ductility_table(study)
    target, g_span = DUCTILITY_TARGET_MM, geometry()["span"]
    never = [b for b, d in study.ductility.items() if d["test_load_at"] is None]
    outside_text = ", ".join(r["beam"] for r in rows if abs(r["error_ultimate"]) > 15.0) or "any beam"
    needed = [d["test_load_at"]["strain"] for d in study.ductility.values() if d["test_load_at"] is not None]
    ductility_text = (
        f"Even without softening, {', '.join(never)} never reach the test load by "
        f"{DUCTILITY_TARGET_MM:.0f} mm (L/{g_span / DUCTILITY_TARGET_MM:.0f})"
        if never
        else "Without softening every beam reaches its test load"
    ) + (
        f"; the others reach it only at top-fibre strains of {1e3 * min(needed):.1f}–"
        f"{1e3 * max(needed):.1f} ‰, {min(needed) / 3.5e-3:.1f}–{max(needed) / 3.5e-3:.1f} times ε_cu1."
        if needed
        else "."
    )
    doc = __doc__ or ""
    rule = doc[doc.index("The rule (data") : doc.index("Reported quantities")].strip()
    rule = "\n".join(line for line in rule.splitlines()[2:])
    header_md = (
        "| beam | ultimate model [kN] | test [kN] | error [%] | w at 5 t model / test [mm] | error [%] "
        "| w at 20 t model / test [mm] | error [%] | end slip at ultimate model / test [mm] "
        "| model deflection at its peak [mm] | max penetration [mm] |\n"
        "|---|---|---|---|---|---|---|---|---|---|---|\n"
    )
    body = (
        "Six simply supported beams (span 5486 mm, slab 1219 × 152 mm on a 12 × 6 in British Standard Beam,\n"
        "3/4 in studs in pairs, central load), from the published data\n"
        "(`python/slipbeam/validation/data/chapman1964.json`: Chapman & Balakrishnan 1964, Balakrishnan\n"
        "1963) by one uniform rule with no per-beam tuning.\n\n" + header_md
    )
    body += (
        "\n".join(lines)
        + f"""

Mean absolute error of the ultimate load: **{mae:.1f} %**; within 15 % of the test:
{", ".join(within) if within else "none"} of A1–A6.

{{fig:chapman_curves}}

{{fig:chapman_ultimate}}

**What limits the agreement.** The service deflections agree within 10 % (the model has no shear
deformation of the steel, about a tenth of the 5 t deflection by the thesis). The ultimate loads
are {low} by {err_lo:.0f}–{err_hi:.0f} %: in the model the slab crushes at mid-span (EN 1992-1-1 law,
ε_cu1 = 3.5 ‰) before the steel strain-hardens, so f_u, E_sh and ε_sh hardly matter and the peak is
the rigid-plastic load of the section. The hand check below (EN 1994-1-1 stress blocks, 0.85 f_c,
flange f_y over the whole idealised I, the bars at f_y, the self-weight's moment deducted;
independent of the program) gives jack loads P_pl = {pl_lo:.0f}–{pl_hi:.0f} kN: the model's peaks
are {mod_lo:.2f}–{mod_hi:.2f} P_pl (below 1 where slip and the crushing limit cut the plastic
redistribution), while the tests reached {test_lo:.2f}–{test_hi:.2f} P_pl.

{plastic_table}
To reach the tests' loads the slab concrete must hold its strength far beyond 3.5 ‰. The probe
below reruns every beam with a concrete that never softens (the EN 1992-1-1 curve to f_cm at ε_c1,
then constant; not a rule of the validation) to {target:.0f} mm and reads the load when the most
compressed concrete fibre first reaches each strain:

{ductility_table}
{ductility_text} Confinement by the loading plate and the wide slab, strain hardening of the
steel and stud strengths above the push-out values can explain such reserves, but the data give
none of them, so the rule keeps the standard laws: with them the 15 % bound is not met by
{outside_text}, and no uniform, documented assumption short of tuning closes the gap. A more ductile
softening law is not a fix either: the crushing localises in one element and the peak becomes
mesh-dependent. The self-weight (modelled) takes about 14 kN of the jack load's capacity; without
it the errors would be about 3 % smaller (the sensitivity study). Not modelled: chemical bond
(the tests slipped later than the model) and root fillets (+4 % steel area).
{ended}; the ultimate is the largest load of the converged path.

The rule and its assumptions, the same for all six beams (marked **[assumed]** where the data
leave a value open):

{rule}
"""
    )
    figures = [
        Figure(
            "chapman_curves",
            "Chapman & Balakrishnan A1–A6: model load–deflection paths (lines), measured deflections at "
            "5 and 20 t (dots) and measured ultimate loads (dotted lines).",
            draw_curves,
        ),
        Figure(
            "chapman_ultimate",
            "Chapman & Balakrishnan A1–A6: measured ultimate load and the model's peak load.",
            draw_ultimate,
        ),
    ]
    table_rows = [
        [
            r["beam"],
            r["predicted"]["ultimate"],
            r["measured"]["ultimate"],
            r["error_ultimate"],
            r["predicted"]["deflection_5t"],
            r["measured"]["deflection_5t"],
            r["predicted"]["deflection_20t"],
            r["measured"]["deflection_20t"],
            r["predicted"]["end_slip_ultimate"],
            r["measured"]["end_slip_ultimate"],
        ]
        for r in rows
    ]
    header = [
        "beam",
        "ultimate_model_N",
        "ultimate_test_N",
        "error_pct",
        "w5t_model_mm",
        "w5t_test_mm",
        "w20t_model_mm",
        "w20t_test_mm",
        "end_slip_model_mm",
        "end_slip_test_mm",
    ]
    numbers = {
        "mean_absolute_error_pct": mae,
        "rigid_plastic_by_hand": study.plastic,
        "non_softening_concrete_probe": {
            "strains": list(DUCTILITY_STRAINS),
            "target_mm": DUCTILITY_TARGET_MM,
            "beams": study.ductility,
        },
        "beams": {
            r["beam"]: {k: v for k, v in r["predicted"].items() if k not in ("load", "deflection")}
            | {
                "measured": r["measured"],
                "error_ultimate_pct": r["error_ultimate"],
            }
            for r in rows
        },
    }
    return Section(
        "Chapman & Balakrishnan (1964) beams A1–A6",
        body,
        figures,
        {"chapman": (header, table_rows)},
        numbers,
    )


def main(argv: list[str] | None = None) -> None:
    """Prints the comparison table; ``--mesh`` and ``--sensitivity`` add the studies."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0] if __doc__ else None)
    parser.add_argument("--mesh", action="store_true", help="mesh study of the peak load")
    parser.add_argument("--sensitivity", action="store_true", help="sensitivity to the open assumptions")
    parser.add_argument("--rule", action="store_true", help="print the rule's values")
    args = parser.parse_args(argv)
    if args.rule:
        for key, value in asdict(RULE).items():
            print(f"{key} = {value}")
    print("Chapman & Balakrishnan (1964) A1–A6: predicted against measured (kN, mm)")
    print(table(compare()))
    if args.mesh:
        lengths = (200.0, 100.0, 50.0, 25.0)
        print(
            "\nmesh study: peak load [kN] for target element lengths " + ", ".join(f"{h:g}" for h in lengths)
        )
        for b, loads in mesh_study(lengths).items():
            ref = loads[-1]
            print(f"{b}: " + "  ".join(f"{p / 1e3:7.1f} ({_pct(p, ref):+.1f}%)" for p in loads))
    if args.sensitivity:
        print("\nsensitivity of the ultimate load [% change against the rule]")
        print(f"{'variation':42} " + " ".join(f"{b:>6}" for b in BEAMS))
        for label, changes in sensitivity():
            print(f"{label:42} " + " ".join(_fmt(c, "+6.1f") for c in changes))


if __name__ == "__main__":
    main()
