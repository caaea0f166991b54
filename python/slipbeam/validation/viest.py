"""Viest, Siess, Appleton & Newmark (1952): the four full-scale T-beams B21W, B21S, B24S and B24W
with channel connectors, through staged construction beside the constant-load approximation.

Data: ``data/viest1952.json`` (a verbatim copy of ``shared/data/experiments/viest1952.json``,
the public digitisation of Univ. Illinois Bulletin 405). Original units are kept there (in, kip,
psi, ksi); they are converted here at the boundary with the exact factors of
:mod:`slipbeam.units` (1 in = 25.4 mm, 1 kip = 4448.2216 N, 1 psi = 0.0068947573 MPa). Units of
the models: N, mm, MPa.

**The rule** (:class:`Rule`, :func:`spec`) was fixed before any comparison with the tests and is
the same for the four beams; the only per-beam values are the measured or tabulated ones of the
file (steel dimensions d, b_f, t_f, t_w; slab thickness; f_c and E_c; flange f_y and f_u; E of
the steel; top and bottom bar areas; connector positions; the push-out loads of the beam's
connector type). For what the file does not give:

* **Geometry.** Span 450 in between the support centrelines, the steel and the slab 4 in beyond
  each (overall 458 in); pin at the left support, roller at the right, both on the steel. The
  slab is a 72 in wide rectangle of the given thickness, no haunch.
* **Steel.** The idealised I-section of d, b_f, t_f, t_w with root radius 0 (the file's A and
  I_x, which include the rolled fillets, are 1.0 % and 1.2–1.3 % larger). **One** material for
  the whole section: the *flange* yield and tensile strengths (the flanges govern bending; the
  webs were 8–20 % stronger; web and flange materials are a later issue), E of the file,
  trilinear with the strain hardening of the Chapman rule: ε_sh = 10 ε_y, E_sh = E/50. Residual
  stresses (about 30 ksi at mid-depth of the 21 in beams) are not modelled.
* **Slab.** EN 1992-1-1 concrete law with f_cm = f_c (the measured cylinder strength) and
  E_cm = the given E_c, the program's defaults for the rest (tension softening, crack band),
  20 fibre layers. Bars: the top and bottom areas of the file (the number in brackets), their
  centres at the cover (1.0 in) plus half the bar diameter from the face; bilinear,
  E = 200 GPa, f_y = 40 ksi (intermediate grade of the time, not given), E_h = 0.01 E.
* **Connection.** One discrete connector at each of the file's positions (their distances from
  the left support), per connector a ``multilinear`` shear law through the push-out loads of the
  beam's specimen at 0.003, 0.006 and 0.020 in slip (a missing value is skipped), then the
  push-out ultimate load at 6 mm slip (not in the file: EN 1994-1-1's characteristic slip
  capacity of a ductile connector), constant beyond; no fracture. Uplift: a stiff bilateral
  linear spring, 10⁶ N/mm per connector (no separation, no penetration at the connectors; no
  contact elsewhere). No bond (the flanges were greased; B21W's bond was broken before the
  plotted test).
* **Dead load.** Steel: the file's A (the rolled section) × 77 kN/m³. Wet slab: 72 in × the slab
  thickness × 23.6 kN/m³ (150 lb/ft³, reinforced normal-weight concrete). Formwork: not
  included (not given). Both over the whole 458 in.
* **Load.** The test load as a point load on the slab at mid-span (the 14 in plate is not
  spread), under displacement control of the slab's deflection there, to a total deflection of
  1.2 in plus the hand value of the bare steel's dead-load deflection, in 0.5 mm steps.
* **Element.** Quadratic axial field, Gauss–Lobatto 5 points, elements of at most 150 mm.
  Euler–Bernoulli: no shear deformation (see :func:`shear_deflection`).

**Two approaches**, otherwise identical: ``"staged"``, stage 1 "steel and wet concrete" (the
dead load on the bare steel; the slab absent, a load only) then stage 2 "composite"
(``activate = ["slab", "connection"]``, the point load); and ``"constant"``, the old
approximation: no stages, the dead load as ``constant = true`` loads on the composite beam, then
the point load. The file says B21W and B24W were built unshored, B21S and B24S *shored* (shores
removed 20 and 46 days after casting): for those two the staged sequence is not the one they
were built by, and the constant-load one is nearer to it (the shore positions are not given).

**Readings** (:func:`readings`, the same for every beam and approach): the deflection is the
steel's at mid-span *minus its value at the end of the dead load* (the test measured the
applied load only); the test data are the Fig. 43 points (for B21W, test 5A/5B; its Fig. 53
points are drawn, not compared).

* initial stiffness: the least-squares secant K = Σ P w / Σ w² through the origin over the
  measured points marked elastic, and the same of the model's deflections at those loads;
* first yield: the applied load at which the model's steel first yields (the core's event)
  against the measured first-yield load (Table 21);
* the applied load at the largest measured deflection against the measured load there.

Run ``python -m slipbeam.validation.viest`` to write ``docs/validation-viest.md`` and
``docs/validation-viest/viest_curves.png`` (beside, not in, ``docs/validation/``, which
``slipbeam validate`` writes whole).
"""

from __future__ import annotations

import argparse
import json
import math
import re
import time
from dataclasses import asdict, dataclass
from functools import cache
from importlib import resources
from pathlib import Path
from typing import Any

import numpy as np

from slipbeam import units
from slipbeam.validation import connectors
from slipbeam.validation import suite as suite_
from slipbeam.validation.common import Run, i_beam_and_slab, run

#: The four beams.
BEAMS = ("B21W", "B21S", "B24S", "B24W")
#: The two approaches.
APPROACHES = ("staged", "constant")

# ----------------------------------------------------------------------------- units
#: One inch [mm], one kip [N], one psi and one ksi [MPa] (slipbeam.units).
INCH, KIP, PSI, KSI = units.inch, units.kip, units.psi, units.ksi
#: The slips of the push-out loads in the file [in], with their keys.
PUSHOUT_SLIPS_IN = (("0.003in", 0.003), ("0.006in", 0.006), ("0.020in", 0.020))


@dataclass(frozen=True)
class Rule:
    """The uniform modelling rule: every value the data leave open (see the module docstring)."""

    # geometry and loading
    overhang_in: float = 4.0
    steel_unit_weight_n_mm3: float = 77e-6
    concrete_unit_weight_n_mm3: float = 23.6e-6
    # steel beam
    fillet_r_mm: float = 0.0
    eps_sh_over_eps_y: float = 10.0
    esh_over_e: float = 1.0 / 50.0
    # slab
    concrete_layers: int = 20
    bar_e_mpa: float = 200_000.0
    bar_fy_ksi: float = 40.0
    bar_hardening: float = 0.01
    # shear connection: connectors.channel, the suite's rule for channels (the push-out ultimate
    # at connectors.ULTIMATE_SLIP = 6 mm, uplift connectors.STIFF_UPLIFT_K = 1e6 N/mm)
    # element, mesh and path
    element_length_mm: float = 150.0
    lobatto_points: int = 5
    beyond_in: float = 1.2
    step_mm: float = 0.5
    # the suite's run to failure (suite): each beam by the approach of its history, to 20 in of
    # deflection or its predicted failure (suite.run_end: the load fallen 10 % below its peak, or
    # the tension steel at f_u), with the line search
    failure_in: float = 20.0
    stop_at_load_drop: float = 0.1


#: The rule of the validation.
RULE = Rule()


@cache
def _data() -> dict[str, Any]:
    text = resources.files("slipbeam.validation").joinpath("data", "viest1952.json").read_text("utf-8")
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


def rebars(beam: str) -> list[dict[str, float]]:
    """The longitudinal bar layers of the slab: ``area`` [mm²] (the file's total in brackets),
    ``diameter`` [mm] (of its bar size) and ``from_top`` [mm] (cover + half the diameter from the
    top or the bottom face), top layer first."""
    b = _beam(beam)
    bars, hc = b["rebar_long"], b["slab_thickness_in"] * INCH
    cover = bars["cover_in"] * INCH
    out = []
    for face in ("top", "bottom"):
        text = bars[face]
        size = re.match(r"\s*([\d/.]+)\s*in bars", text)
        area = re.search(r"([\d.]+)\s*in2", text)
        if size is None or area is None:
            raise ValueError(f"cannot read the {face} bars of {beam}: {text!r}")
        dia = _fraction(size.group(1)) * INCH
        depth = cover + dia / 2.0
        out.append(
            {
                "area": float(area.group(1)) * INCH**2,
                "diameter": dia,
                "from_top": depth if face == "top" else hc - depth,
            }
        )
    return out


def geometry(beam: str, rule: Rule = RULE) -> dict[str, float]:
    """Lengths [mm]: ``span`` (support to support), ``length`` (overall), ``a`` (overhang),
    ``mid``, the supports ``x_left``, ``x_right``, the slab ``slab_width``, ``slab_depth`` and the
    steel ``d``, ``bf``, ``tf``, ``tw``."""
    b, c = _beam(beam), _data()["common"]
    s = b["steel"]
    span = c["span_in"] * INCH
    a = rule.overhang_in * INCH
    return {
        "span": span,
        "a": a,
        "length": span + 2.0 * a,
        "mid": a + span / 2.0,
        "x_left": a,
        "x_right": a + span,
        "slab_width": c["slab_width_in"] * INCH,
        "slab_depth": b["slab_thickness_in"] * INCH,
        "d": s["d_in"] * INCH,
        "bf": s["bf_in"] * INCH,
        "tf": s["tf_in"] * INCH,
        "tw": s["tw_in"] * INCH,
    }


def steel_section(beam: str) -> dict[str, float]:
    """Area [mm²] and second moment of area [mm⁴] of the idealised I (three plates, no fillets),
    by hand, beside the file's (rolled) ``A_file`` and ``I_file``."""
    g, s = geometry(beam), _beam(beam)["steel"]
    d, bf, tf, tw = g["d"], g["bf"], g["tf"], g["tw"]
    hw = d - 2.0 * tf
    return {
        "A": 2.0 * bf * tf + hw * tw,
        "I": (bf * d**3 - (bf - tw) * hw**3) / 12.0,
        "A_file": s["A_in2"] * INCH**2,
        "I_file": s["Ix_in4"] * INCH**4,
    }


def materials(beam: str) -> dict[str, float]:
    """The measured material values of a beam [MPa]: ``fc``, ``Ec``, ``Es`` and the flange ``fy``,
    ``fu``."""
    b = _beam(beam)
    return {
        "fc": b["fc_psi"] * PSI,
        "Ec": b["Ec_psi"] * PSI,
        "Es": b["E_steel_ksi"] * KSI,
        "fy": b["flange_fy_ksi"] * KSI,
        "fu": b["flange_fu_ksi"] * KSI,
    }


def dead_load(beam: str, rule: Rule = RULE) -> dict[str, float]:
    """Dead load per unit length [N/mm]: ``steel`` (the file's A × the steel's unit weight) and
    ``slab`` (the wet slab, width × thickness × the concrete's unit weight)."""
    g = geometry(beam, rule)
    return {
        "steel": rule.steel_unit_weight_n_mm3 * _beam(beam)["steel"]["A_in2"] * INCH**2,
        "slab": rule.concrete_unit_weight_n_mm3 * g["slab_width"] * g["slab_depth"],
    }


def dead_deflection_by_hand(beam: str, rule: Rule = RULE) -> float:
    """Mid-span deflection [mm] of the bare steel (idealised I, E of the file) under the whole
    dead load, simply supported over the span with the loaded overhangs:
    5 q L⁴/(384 E I) − (q a²/2) L²/(8 E I)."""
    g, q = geometry(beam, rule), sum(dead_load(beam, rule).values())
    ei = materials(beam)["Es"] * steel_section(beam)["I"]
    L, a = g["span"], g["a"]
    return 5.0 * q * L**4 / (384.0 * ei) - q * a * a / 2.0 * L**2 / (8.0 * ei)


def shear_deflection(beam: str, load: float) -> float:
    """Shear deflection [mm] of the steel web under a mid-span ``load`` [N], by hand,
    P L/(4 G A_w) with A_w = d t_w and G = E/2.6: what an Euler–Bernoulli model leaves out of the
    measured deflection (not a part of the rule)."""
    g = geometry(beam)
    shear_modulus = materials(beam)["Es"] / 2.6
    return load * g["span"] / (4.0 * shear_modulus * g["d"] * g["tw"])


def first_yield_by_hand(beam: str, approach: str, rule: Rule = RULE) -> dict[str, float]:
    """The applied load [N] at which the bottom fibre of the steel first yields, by hand: elastic,
    full interaction, the uncracked slab transformed by n = E_s/E_c, bars and fillets left out.
    The dead-load moment M_d = q L²/8 − q a²/2 stresses the bottom fibre by ``sigma_dead``
    [MPa]: on the bare steel (M_d d/(2 I_a)) for ``"staged"``, on the composite section
    (M_d y_b/I_c) for ``"constant"``; then P_y = (f_y − σ_d)·4 I_c/(L y_b)."""
    g, m = geometry(beam, rule), materials(beam)
    sec = steel_section(beam)
    n = m["Es"] / m["Ec"]
    hc, d = g["slab_depth"], g["d"]
    a_c = g["slab_width"] * hc / n
    i_c0 = g["slab_width"] * hc**3 / 12.0 / n
    z_c, z_a = hc / 2.0, hc + d / 2.0  # centroids below the slab top
    z = (a_c * z_c + sec["A"] * z_a) / (a_c + sec["A"])
    i_comp = i_c0 + a_c * (z - z_c) ** 2 + sec["I"] + sec["A"] * (z_a - z) ** 2
    y_b = hc + d - z
    q = sum(dead_load(beam, rule).values())
    m_d = q * g["span"] ** 2 / 8.0 - q * g["a"] ** 2 / 2.0
    sigma = m_d * d / 2.0 / sec["I"] if approach == "staged" else m_d * y_b / i_comp
    return {
        "sigma_dead": sigma,
        "load": (m["fy"] - sigma) * 4.0 * i_comp / (g["span"] * y_b),
        "I_composite": i_comp,
    }


def beam_derived_stiffness(beam: str) -> float:
    """The connector stiffness [N/mm] the bulletin derived from the beam test (the file's
    ``beam_derived_k_1e6_lb_in``, its first number), for comparison with the push-out law."""
    text = str(_beam(beam)["beam_derived_k_1e6_lb_in"])
    match = re.match(r"\s*([\d.]+)", text)
    if match is None:
        raise ValueError(f"cannot read the beam-derived stiffness of {beam}: {text!r}")
    return float(match.group(1)) * 1e6 * units.lbf / INCH


def pushout(beam: str) -> connectors.PushOut:
    """The push-out data of the beam's connector specimen, per connector in N and mm: the loads
    of the file at its slips (missing ones skipped) and the ultimate load."""
    p = _beam(beam)["pushout"]
    pts = tuple(
        (slip * INCH, p["load_per_connector_kip"][key] * KIP)
        for key, slip in PUSHOUT_SLIPS_IN
        if p["load_per_connector_kip"][key] is not None
    )
    return connectors.PushOut(p["ultimate_kip"] * KIP, pts)


def connector_points(beam: str) -> list[list[float]]:
    """The per-connector shear law [[slip mm, force N], ...] of :func:`connectors.channel`: the
    push-out loads, then the push-out ultimate at ``connectors.ULTIMATE_SLIP``."""
    points: list[list[float]] = connectors.channel(pushout(beam))["shear"]["points"]
    return points


def connector_positions(beam: str, rule: Rule = RULE) -> list[float]:
    """The connectors' x [mm] in the model (the file gives them from the left support)."""
    a = geometry(beam, rule)["a"]
    return [a + x * INCH for x in _beam(beam)["connectors"]["positions_from_left_support_in"]]


def target(beam: str, rule: Rule = RULE) -> float:
    """Total mid-span deflection [mm] the point load is taken to: ``rule.beyond_in`` plus the
    hand value of the bare steel's dead-load deflection (the same for both approaches)."""
    return rule.beyond_in * INCH + dead_deflection_by_hand(beam, rule)


def history_approach(beam: str) -> str:
    """The approach nearer the beam's history: ``"staged"`` if the file says unshored, else
    ``"constant"`` (the dead load on the composite beam)."""
    return "staged" if _beam(beam)["shoring"] == "unshored" else "constant"


def spec(beam: str, approach: str = "staged", rule: Rule = RULE, to_failure: bool = False) -> dict[str, Any]:
    """The model of one beam by one approach (``"staged"`` or ``"constant"``) as a dict for
    :meth:`slipbeam.Model.from_dict`; ``to_failure``: the suite's run (to ``rule.failure_in``
    of deflection or a load drop of ``rule.stop_at_load_drop``, with the line search)."""
    if approach not in APPROACHES:
        raise ValueError(f"unknown approach {approach!r}: expected one of {', '.join(APPROACHES)}")
    g, m, b = geometry(beam, rule), materials(beam), _beam(beam)
    mid = g["mid"]
    steel = {
        "type": "steel_trilinear",
        "E": m["Es"],
        "fy": m["fy"],
        "eps_sh": rule.eps_sh_over_eps_y * m["fy"] / m["Es"],
        "Esh": rule.esh_over_e * m["Es"],
        "fu": m["fu"],
    }
    concrete = {"type": "concrete_ec2", "fcm": m["fc"], "Ecm": m["Ec"]}
    bar = {
        "type": "steel_bilinear",
        "E": rule.bar_e_mpa,
        "fy": rule.bar_fy_ksi * KSI,
        "Eh": rule.bar_hardening * rule.bar_e_mpa,
    }
    q = dead_load(beam, rule)
    dead = [
        {"type": "uniform", "layer": "steel", "qy": -q["steel"]},
        {"type": "uniform", "layer": "concrete", "qy": -q["slab"]},
    ]
    point = {"type": "point", "x": mid, "layer": "concrete", "fy": -1.0}
    w_target = target(beam, rule)
    if to_failure:
        w_target += (rule.failure_in - rule.beyond_in) * INCH
    analysis: dict[str, Any] = {
        "type": "displacement_control",
        "control": {"x": mid, "layer": "concrete", "dof": "v"},
        "target": -w_target,
        "steps": math.ceil(w_target / rule.step_mm),
    }
    if to_failure:
        analysis["newton"] = {"stop_at_load_drop": rule.stop_at_load_drop, "line_search": True}
    title = (
        f"Viest et al. (1952) beam {beam} ({b['steel']['designation']}, {b['shoring']}), {approach}: "
        f"f_c = {m['fc']:.1f} MPa, E_c = {m['Ec']:.0f} MPa, flange f_y = {m['fy']:.1f} MPa for the whole "
        f"steel section, {len(connector_positions(beam, rule))} channel connectors (push-out law)"
    )
    model: dict[str, Any] = {
        "title": title,
        "beam": {"spans": [g["length"]]},
        "layers": i_beam_and_slab(
            g,
            rule.fillet_r_mm,
            rule.concrete_layers,
            steel,
            concrete,
            [{"area": r["area"], "from_top": r["from_top"], "material": bar} for r in rebars(beam)],
        ),
        "connection": {
            **connectors.channel(pushout(beam)),
            "studs": {
                "per_row": 1,
                "positions": connector_positions(beam, rule),
                "placement": "discrete",
            },
        },
        "supports": [
            {"x": g["x_left"], "layer": "steel", "type": "pin"},
            {"x": g["x_right"], "layer": "steel", "type": "roller"},
        ],
        "mesh": {"element_length": rule.element_length_mm},
        "element": {
            "axial": "quadratic",
            "integration": {"rule": "gauss_lobatto", "points": rule.lobatto_points},
        },
    }
    if approach == "staged":
        model["stages"] = [
            {"name": "steel and wet concrete", "loads": dead},
            {
                "name": "composite",
                "activate": ["slab", "connection"],
                "loads": [point],
                "analysis": analysis,
            },
        ]
    else:
        model["loads"] = [point] + [{**load, "constant": True} for load in dead]
        model["analysis"] = analysis
    return model


def measured(beam: str) -> dict[str, Any]:
    """The test results of one beam in SI: ``load`` [N] and ``deflection`` [mm] (the Fig. 43
    points, applied load only), ``elastic`` (their flags), ``first_yield`` [N], ``extra`` (other
    series drawn, not compared: label → (deflection, load)), ``ultimate`` [N] (the file's
    ``ultimate_test_kip``, its first number), ``ultimate_stopped`` (True when the text says the test
    was stopped, not failed: the load is then a lower bound of the ultimate), ``ultimate_note``
    (the file's words)."""
    b = _beam(beam)
    note = str(b["ultimate_test_kip"])
    number = re.match(r"\s*([\d.]+)", note)
    if number is None:
        raise ValueError(f"cannot read the ultimate load of {beam}: {note!r}")
    pts = [p for p in b["load_deflection"] if p["series"].startswith("Fig43")]
    extra: dict[str, tuple[np.ndarray, np.ndarray]] = {}
    others = [p for p in b["load_deflection"] if not p["series"].startswith("Fig43")]
    for series in dict.fromkeys(p["series"] for p in others):
        sel = [p for p in others if p["series"] == series]
        extra[series] = (
            np.array([p["defl_mid_in"] * INCH for p in sel]),
            np.array([p["P_kip"] * KIP for p in sel]),
        )
    return {
        "load": np.array([p["P_kip"] * KIP for p in pts]),
        "deflection": np.array([p["defl_mid_in"] * INCH for p in pts]),
        "elastic": np.array([bool(p["elastic"]) for p in pts]),
        "first_yield": b["first_yield_measured_kip"] * KIP,
        "extra": extra,
        "ultimate": float(number.group(1)) * KIP,
        "ultimate_stopped": "stopped" in note,
        "ultimate_note": note,
    }


def as_built(beam: str) -> str:
    """The approach nearer the beam's history by the file's ``shoring``: ``"staged"`` for an
    unshored beam, ``"constant"`` (the dead load on the composite beam) for a shored one."""
    return "constant" if _beam(beam)["shoring"].startswith("shored") else "staged"


def secant(load: np.ndarray, deflection: np.ndarray) -> float:
    """Least-squares secant stiffness through the origin [N/mm]: Σ P w / Σ w²."""
    return float(np.dot(load, deflection) / np.dot(deflection, deflection))


def curve(rn: Run, beam: str) -> tuple[np.ndarray, np.ndarray]:
    """(applied load [N], steel mid-span deflection [mm] minus its value at the end of the dead
    load) along the live-load path, from the dead-load state (0, 0)."""
    r, mid = rn.results, geometry(beam)["mid"]
    first = r.stage_end(0) if rn.spec.get("stages") else 0  # the dead-load state
    w = np.array([r.deflection(mid, s, layer="steel") for s in range(first, r.n_steps)])
    # the live load's λ counts from 0 after the dead-load state (stage 1 ends at its own λ = 1)
    return np.concatenate([[0.0], r.load_factor[first + 1 :]]), w - w[0]


def _rising(load: np.ndarray, w: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    k = int(np.argmax(load))
    return np.maximum.accumulate(load[: k + 1]), w[: k + 1]


def readings(rn: Run, beam: str) -> dict[str, Any]:
    """The predictions of a finished run read the way of the module docstring: ``stiffness``
    [N/mm], ``first_yield`` [N] (None if the steel never yields), ``first_yield_x`` [mm],
    ``load_at_max_deflection`` [N], ``stiffness_40kip`` [N/mm] (the secant over the measured points
    at or below 40 kip, a check of the stiffness reading made after the comparison),
    ``connectors_leave_first_branch`` [N] (the applied load at which the first connector passes the
    first point of its law, the core's event), ``dead_slip`` [mm] (largest connector slip at the
    end of the dead load), ``dead_steel_stress`` [MPa] (largest tensile steel stress there),
    ``dead_deflection`` [mm] (the steel's at mid-span at the end of
    the dead load), ``load``, ``deflection`` (:func:`curve`), ``seconds``, ``stopped``."""
    r, mid = rn.results, geometry(beam)["mid"]
    m = measured(beam)
    load, w = curve(rn, beam)
    lam, ww = _rising(load, w)
    el = m["elastic"]
    w_el = np.interp(m["load"][el], lam, ww, right=math.nan)
    first = r.stage_end(0) if rn.spec.get("stages") else 0
    ev = next((e for e in r.events if e["kind"] == "steel_yields" and e["step"] > first), None)
    w_max = float(m["deflection"].max())
    conn = next((e for e in r.events if e["kind"] == "connectors_yield_in_shear" and e["step"] > first), None)
    low = m["load"] <= 40.0 * KIP * (1.0 + 1e-9)
    return {
        "stiffness_40kip": secant(m["load"][low], np.interp(m["load"][low], lam, ww, right=math.nan)),
        "connectors_leave_first_branch": None if conn is None else float(conn["load_factor"]),
        "dead_slip": float(np.abs(r.connector_values("slip", first)).max()),
        "dead_steel_stress": float(r.fiber_values("steel", "stress", first).max()),
        "stiffness": secant(m["load"][el], w_el),
        "first_yield": None if ev is None else float(ev["load_factor"]),
        "first_yield_x": None if ev is None else float(ev["x"]),
        "load_at_max_deflection": float(np.interp(w_max, w, load, right=math.nan)),
        "dead_deflection": float(r.deflection(mid, first, layer="steel")),
        "load": load,
        "deflection": w,
        "seconds": rn.seconds,
        "stopped": r.stopped,
    }


def pct(pred: float | None, meas: float) -> float:
    if pred is None or not math.isfinite(pred):
        return math.nan
    return 100.0 * (pred - meas) / meas


def compare_beam(beam: str, rule: Rule = RULE) -> dict[str, Any]:
    """Both approaches of one beam against the test: ``beam``, ``measured``, and per approach its
    :func:`readings` with the percent errors ``err_stiffness``, ``err_first_yield``,
    ``err_load_at_max_deflection``."""
    m = measured(beam)
    el = m["elastic"]
    low = m["load"] <= 40.0 * KIP * (1.0 + 1e-9)
    meas = {
        "stiffness": secant(m["load"][el], m["deflection"][el]),
        "first_yield": m["first_yield"],
        "load_at_max_deflection": float(m["load"][np.argmax(m["deflection"])]),
        "max_deflection": float(m["deflection"].max()),
        "stiffness_40kip": secant(m["load"][low], m["deflection"][low]),
    }
    row: dict[str, Any] = {"beam": beam, "measured": meas, "data": m}
    for approach in APPROACHES:
        p = readings(run(f"{beam} {approach}", spec(beam, approach, rule)), beam)
        p["hand_first_yield"] = first_yield_by_hand(beam, approach, rule)
        for key in ("stiffness", "first_yield", "load_at_max_deflection", "stiffness_40kip"):
            p[f"err_{key}"] = pct(p[key], meas[key])
        row[approach] = p
    return row


def compare(rule: Rule = RULE, beams: tuple[str, ...] = BEAMS) -> list[dict[str, Any]]:
    """:func:`compare_beam` of every beam."""
    return [compare_beam(b, rule) for b in beams]


# ----------------------------------------------------------------------------- the suite
_US_LOAD = ("kip", KIP)
_US_K = ("kip/in", KIP / INCH)
_US_W = ("in", INCH)


def suite_beam(beam: str, rule: Rule = RULE) -> suite_.BeamResult:
    """One beam of the validation suite: the run to failure by the approach of its history
    (:func:`history_approach`), compared with the test: the initial stiffness, the first-yield
    load, the ultimate (a lower bound where the test was stopped) and the deflection at every
    measured load (on the model's rising branch; None past its peak)."""
    approach = history_approach(beam)
    rn = run(f"{beam} {approach}", spec(beam, approach, rule, to_failure=True), must_complete=False)
    p, m = readings(rn, beam), measured(beam)
    ok, why = suite_.run_end(rn.results, materials(beam)["fu"])
    el = m["elastic"]
    lam, ww = _rising(p["load"], p["deflection"])
    comps = [
        suite_.Comparison("stiffness", "", secant(m["load"][el], m["deflection"][el]), p["stiffness"], _US_K),
        suite_.Comparison("first_yield", "", m["first_yield"], p["first_yield"], _US_LOAD),
        suite_.Comparison(
            "ultimate",
            "",
            m["ultimate"],
            float(np.max(p["load"])),
            _US_LOAD,
            lower_bound=m["ultimate_stopped"],
        ),
    ]
    for load, w in zip(m["load"], m["deflection"], strict=True):
        at = float(np.interp(load, lam, ww)) if load <= lam[-1] else None
        comps.append(suite_.Comparison("deflection", f"P = {load / KIP:.1f} kip", float(w), at, _US_W))
    k = int(np.argmax(p["load"]))
    notes = [
        f"{approach} ({_beam(beam)['shoring']}); peak at {p['deflection'][k]:.0f} mm; "
        f"ultimate: {m['ultimate_note']}"
    ]
    return suite_.BeamResult(
        programme="viest",
        beam=beam,
        comparisons=comps,
        measured=suite_.Curve(m["deflection"], m["load"]),
        predicted=suite_.Curve(p["deflection"], p["load"]),
        completed=ok,
        stopped=why,
        seconds=rn.seconds,
        notes=notes,
    )


def suite(quick: bool = False) -> list[suite_.BeamResult]:
    """The four beams of the suite (:func:`suite_beam`); ``quick`` changes nothing here (the
    comparison of the two approaches is this module's own report, :func:`write`)."""
    return [suite_beam(b) for b in BEAMS]


def discussion(rows: list[suite_.BeamResult]) -> str:
    """What limits the agreement, from the suite's numbers (Markdown)."""
    by = {r.beam: r for r in rows}

    def err(beam: str, q: str) -> float:
        e = by[beam].get(q)[0].error
        return math.nan if e is None else 100.0 * e

    def peak_w(beam: str) -> float:
        r = by[beam]
        return float(r.predicted.deflection[int(np.argmax(r.predicted.load))])

    full = [b for b in BEAMS if b != "B21W" and b in by]
    stopped = [b for b in full if by[b].get("ultimate")[0].lower_bound]
    failed = [b for b in full if not by[b].get("ultimate")[0].lower_bound]
    parts = [
        "Each beam is run by the approach of its history (B21W and B24W unshored: staged; B21S "
        "and B24S shored: the dead load on the composite beam) to its predicted failure, a 10 % "
        "load drop after the peak. The two approaches side by side are in "
        "[the Viest study](validation-viest.md)."
    ]
    if "B21W" in by:
        parts.append(
            f"* **B21W** (partial connection) is predicted {err('B21W', 'stiffness'):+.1f} % stiff and "
            f"its ultimate {err('B21W', 'ultimate'):+.1f} %: the test ended when butt welds of the "
            "longitudinal slab bars fractured (the file's note), a failure the model has no means to "
            "show (bars are continuous and ductile in it); its push-out specimen kept its natural "
            "bond, so the push-out law is stiffer than the beam's connectors (see the Viest study)."
        )
    if failed:
        parts.append(
            "* **Ultimate of the beams that failed** ("
            + ", ".join(f"{b} {err(b, 'ultimate'):+.1f} %" for b in failed)
            + "): the model's peak is reached by crushing of the slab at large deflection ("
            + ", ".join(f"{peak_w(b):.0f} mm" for b in failed)
            + "), with the steel hardening by the rule's trilinear law; the deflection at the "
            "test's failure is not in the file, so whether the test failed at the same deflection "
            "cannot be checked."
        )
    if stopped:
        parts.append(
            "* **"
            + " and ".join(stopped)
            + "** were stopped before failure (the file: "
            + "; ".join(f"{b}: {measured(b)['ultimate_note']}" for b in stopped)
            + "): the measured load is a lower bound, which the model's peak exceeds by "
            + ", ".join(f"{err(b, 'ultimate'):+.1f} %" for b in stopped)
            + " (at "
            + ", ".join(f"{peak_w(b):.0f} mm" for b in stopped)
            + " of deflection)."
        )
    if full:
        parts.append(
            "* **First yield** is predicted early for the fully connected beams ("
            + ", ".join(f"{b} {err(b, 'first_yield'):+.1f} %" for b in full)
            + "): the model's first yield is the first fibre of the bottom flange, while the test's "
            "is read off the curve's departure from linearity; residual stresses (about 30 ksi at "
            "mid-depth of the 21 in beams) are not modelled."
        )
        parts.append(
            "* **Stiffness** ("
            + ", ".join(f"{b} {err(b, 'stiffness'):+.1f} %" for b in full)
            + "): the Euler–Bernoulli model leaves out the web's shear deflection, 7–8 % of the "
            "measured elastic deflection (the Viest study's check table), so it is expected to be "
            "a few per cent stiff; the digitisation (±0.006 in at 0.1–0.5 in) adds 1–6 % at the "
            "lowest points."
        )
    return "\n".join(parts)


def _f(v: float | None, fmt: str) -> str:
    return "—" if v is None or not math.isfinite(v) else format(v, fmt)


def table(rows: list[dict[str, Any]]) -> str:
    """The comparison as a Markdown table (kN, mm; errors in %, staged / constant)."""
    head = (
        "| beam | shoring | K test [kN/mm] | K staged | K const. | err % st./co. "
        "| P_y test [kN] | P_y staged | P_y const. | err % st./co. "
        "| w_max [mm] | P test [kN] | P staged | P const. | err % st./co. "
        "| w_dead st./co. [mm] |"
    )
    lines = [head, "|" + "---|" * 16]
    for row in rows:
        b, m, s, c = row["beam"], row["measured"], row["staged"], row["constant"]
        lines.append(
            f"| {b} | {_beam(b)['shoring'].split(';')[0]} "
            f"| {m['stiffness'] / 1e3:.2f} | {s['stiffness'] / 1e3:.2f} | {c['stiffness'] / 1e3:.2f} "
            f"| {_f(s['err_stiffness'], '+.1f')} / {_f(c['err_stiffness'], '+.1f')} "
            f"| {m['first_yield'] / 1e3:.0f} | {_f(s['first_yield'] and s['first_yield'] / 1e3, '.0f')} "
            f"| {_f(c['first_yield'] and c['first_yield'] / 1e3, '.0f')} "
            f"| {_f(s['err_first_yield'], '+.1f')} / {_f(c['err_first_yield'], '+.1f')} "
            f"| {m['max_deflection']:.1f} | {m['load_at_max_deflection'] / 1e3:.0f} "
            f"| {s['load_at_max_deflection'] / 1e3:.0f} | {c['load_at_max_deflection'] / 1e3:.0f} "
            f"| {_f(s['err_load_at_max_deflection'], '+.1f')} / "
            f"{_f(c['err_load_at_max_deflection'], '+.1f')} "
            f"| {s['dead_deflection']:.1f} / {c['dead_deflection']:.1f} |"
        )
    return "\n".join(lines)


def figure(rows: list[dict[str, Any]], path: str | Path) -> Path:
    """Load–deflection of both approaches with the measured points, one panel per beam."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(2, 2, figsize=(10, 8), constrained_layout=True)
    for ax, row in zip(axes.flat, rows, strict=False):
        b, d = row["beam"], row["data"]
        for approach, style in (("staged", "-"), ("constant", "--")):
            p = row[approach]
            ax.plot(p["deflection"], p["load"] / 1e3, style, label=approach)
            if p["first_yield"] is not None:
                lam, w = _rising(p["load"], p["deflection"])
                ax.plot(np.interp(p["first_yield"], lam, w), p["first_yield"] / 1e3, "kx")
        ax.plot(d["deflection"], d["load"] / 1e3, "ko", mfc="none", label="test (Fig. 43)")
        for series, (w, load) in d["extra"].items():
            ax.plot(w, load / 1e3, "k^", mfc="none", ms=5, label=f"test ({series.replace('_', ' ')})")
        ax.axhline(d["first_yield"] / 1e3, color="0.6", lw=0.8, ls=":", label="measured first yield")
        ax.set_title(f"{b} ({_beam(b)['shoring'].split(';')[0]})")
        ax.set_xlabel("mid-span deflection under the applied load [mm]")
        ax.set_ylabel("applied load [kN]")
        ax.set_xlim(0.0, 1.25 * INCH)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7, loc="lower right")
    out = Path(path)
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=120)
    plt.close(fig)
    return out


def report(
    rows: list[dict[str, Any]], seconds: float | None = None, mesh: dict[str, float] | None = None
) -> str:
    """The Markdown section: the rule, the tables, the figure and the findings (``mesh``: the
    changes of :func:`mesh_check`, if run)."""
    rule_lines = "\n".join(f"| `{k}` | {v} |" for k, v in asdict(RULE).items())
    doc = (__doc__ or "").split("**The rule**")[1].split("Run ``python")[0]
    doc = doc.replace("``", "`").replace(":class:`Rule`, :func:`spec`", "`Rule`, `spec`")
    doc = doc.replace(":func:`shear_deflection`", "below").replace(":func:`readings`, ", "")
    timing = f" The study took {seconds:.0f} s." if seconds is not None else ""
    return f"""# Validation: Viest et al. (1952), staged construction against the constant-load approximation

The four full-scale T-beams of Viest, Siess, Appleton & Newmark (1952, Univ. Illinois Bulletin 405)
with C4 channel connectors, from `python/slipbeam/validation/data/viest1952.json` (a copy of
`shared/data/experiments/viest1952.json`, the public digitisation), each by two approaches under
one rule. Written by `python -m slipbeam.validation.viest` (`slipbeam.validation.viest`).{timing}

## The rule

**The rule**{doc}
| rule value | |
|---|---|
{rule_lines}

## Results

K: initial secant stiffness (least squares through the origin over the measured elastic
points); P_y: load at the first yield of the steel (model: the core's first `steel_yields`
event; test: Table 21); P at w_max: the applied load at the largest measured deflection.
Errors are (model − test)/test, staged / constant. w_dead: the steel's mid-span deflection at the
end of the dead load (subtracted from the curves).

{table(rows)}

![Load–deflection, both approaches and the tests](validation-viest/viest_curves.png)

Crosses: the model's first yield; dotted line: the measured first-yield load.

Checks (st./co.: staged / constant): σ_dead, the largest tensile steel stress at the end of the
dead load, in the model and by hand (bottom fibre, M_d = q L²/8 − q a²/2 on the bare steel or on
the uncracked full-interaction composite section, n = E_s/E_c, no bars); P_y by hand, elastic with
full interaction from that state; the stiffness error over the measured points up to 40 kip only;
the applied load at which the first connector leaves the first branch of its law; the largest
connector slip under the constant dead load; the push-out law's initial secant over the connector
stiffness the bulletin derived from the beam (the file's `beam_derived_k`); the web's shear
deflection P L/(4 G A_w) (G = E/2.6, A_w = d t_w), which the model leaves out, as a percentage of
the measured elastic deflection.

{checks_table(rows)}

## Findings

{findings(rows, mesh)}
"""


def checks_table(rows: list[dict[str, Any]]) -> str:
    """The second table: the dead-load state, the first yield against the hand value, the
    stiffness over the points up to 40 kip, the connectors' first branch and their stiffness."""
    head = (
        "| beam | σ_dead model st./co. [MPa] | σ_dead hand st./co. | P_y model st./co. [kN] "
        "| P_y hand st./co. | K(≤40 kip) err % st./co. | connectors leave 1st branch st./co. [kN] "
        "| dead-load slip co. [mm] | k push-out / k beam | shear defl. % |"
    )
    lines = [head, "|" + "---|" * 10]
    for row in rows:
        b, s, c = row["beam"], row["staged"], row["constant"]
        hs, hc = s["hand_first_yield"], c["hand_first_yield"]
        k_push = connector_points(b)[0][1] / connector_points(b)[0][0]
        cs, cc = s["connectors_leave_first_branch"], c["connectors_leave_first_branch"]
        lines.append(
            f"| {b} | {s['dead_steel_stress']:.1f} / {c['dead_steel_stress']:.1f} "
            f"| {hs['sigma_dead']:.1f} / {hc['sigma_dead']:.1f} "
            f"| {_f(s['first_yield'] and s['first_yield'] / 1e3, '.0f')} / "
            f"{_f(c['first_yield'] and c['first_yield'] / 1e3, '.0f')} "
            f"| {hs['load'] / 1e3:.0f} / {hc['load'] / 1e3:.0f} "
            f"| {_f(s['err_stiffness_40kip'], '+.1f')} / {_f(c['err_stiffness_40kip'], '+.1f')} "
            f"| {_f(cs and cs / 1e3, '.0f')} / {_f(cc and cc / 1e3, '.0f')} "
            f"| {c['dead_slip']:.3f} | {k_push / beam_derived_stiffness(b):.2f} "
            f"| {100 * shear_deflection(b, 1.0) * row['measured']['stiffness']:.0f} |"
        )
    return "\n".join(lines)


def _rng(values: list[float], fmt: str = "+.1f") -> str:
    lo, hi = min(values), max(values)
    return f"{lo:{fmt}} to {hi:{fmt}}"


def findings(rows: list[dict[str, Any]], mesh: dict[str, float] | None = None) -> str:
    """The findings, with the numbers of ``rows`` (and of the mesh check, if given)."""
    by = {r["beam"]: r for r in rows}
    over = [b for b in ("B21S", "B24S", "B24W") if b in by]
    out = []
    if over:
        k_err = [by[b][a]["err_stiffness"] for b in over for a in APPROACHES]
        shear = [100 * shear_deflection(b, 1.0) * by[b]["measured"]["stiffness"] for b in over]
        slips = [by[b]["constant"]["dead_slip"] for b in over]
        ends = [connector_points(b)[0][0] for b in over]
        with_shear = [
            pct(
                1.0 / (1.0 / by[b][a]["stiffness"] + shear_deflection(b, 1.0)), by[b]["measured"]["stiffness"]
            )
            for b in over
            for a in APPROACHES
        ]
        out.append(
            f"1. **Stiffness of the fully connected beams** ({', '.join(over)}): the model is "
            f"{_rng(k_err)} % off the measured initial secant, both approaches alike (they differ "
            f"by under 1.5 %: under the constant dead load these beams' connectors slip only "
            f"{min(slips):.3f}–{max(slips):.3f} mm, on the first branch of their law, which ends at "
            f"{min(ends):.3f}–{max(ends):.3f} mm). The web's shear deflection, which the "
            f"Euler–Bernoulli model leaves out and the measured deflections include, is "
            f"{min(shear):.0f}–{max(shear):.0f} % of the measured elastic deflection, of the size of "
            f"the differences: added by hand to the model's, it would turn the errors into "
            f"{_rng(with_shear)} %. Over the points up to 40 kip only "
            f"(a check of the reading made after the comparison, second table) the errors are "
            + ", ".join(f"{b} {_f(by[b]['staged']['err_stiffness_40kip'], '+.1f')} %" for b in over)
            + " (staged); B24S's lowest point (29.4 kip) lies below the line through its others."
        )
    if "B21W" in by:
        w = by["B21W"]
        k_ratio = connector_points("B21W")[0][1] / connector_points("B21W")[0][0]
        k_ratio /= beam_derived_stiffness("B21W")
        others = [
            connector_points(b)[0][1] / connector_points(b)[0][0] / beam_derived_stiffness(b) for b in over
        ]
        out.append(
            f"2. **B21W, the partial-connection beam, is predicted too stiff**: "
            f"{w['staged']['err_stiffness']:+.1f} % staged, {w['constant']['err_stiffness']:+.1f} % "
            f"constant; the load at the largest measured deflection "
            f"{w['staged']['err_load_at_max_deflection']:+.1f} / "
            f"{w['constant']['err_load_at_max_deflection']:+.1f} %. Its push-out specimen (4C3W2) "
            f"kept its natural bond (the file's caveat), while the beam's bond had been broken by 11 "
            f"repetitions of 40 kip before the plotted test; the push-out law's initial secant is "
            f"{k_ratio:.1f} × the connector stiffness the bulletin derived from the beam itself "
            f"(for the other beams {min(others):.2f}–{max(others):.2f} ×). The push-out law of the "
            f"rule is too stiff for this beam; that is a finding about the data, not a parameter to "
            f"adjust. The constant-load approximation comes closer for the wrong reason: its dead "
            f"load pre-slips the connectors by {w['constant']['dead_slip']:.3f} mm, half of the law's "
            f"first branch, so they leave it at "
            f"{_f(w['constant']['connectors_leave_first_branch'] / 1e3, '.0f')} kN of applied load "
            f"instead of {_f(w['staged']['connectors_leave_first_branch'] / 1e3, '.0f')} kN; B21W was "
            f"built unshored, so the staged sequence is its history."
        )
    sig_s = [r["staged"]["dead_steel_stress"] for r in rows]
    sig_c = [r["constant"]["dead_steel_stress"] for r in rows]
    fy_ratio = [r["staged"]["dead_steel_stress"] / materials(r["beam"])["fy"] for r in rows]
    hand_err = [pct(r[a]["first_yield"], r[a]["hand_first_yield"]["load"]) for r in rows for a in APPROACHES]
    drop = [pct(r["staged"]["first_yield"], r["constant"]["first_yield"]) for r in rows]
    y_err = [by[b][a]["err_first_yield"] for b in over for a in APPROACHES]
    out.append(
        f"3. **First yield: the order of construction matters, as it should.** The dead load "
        f"stresses the bottom flange at mid-span by {min(sig_s):.0f}–{max(sig_s):.0f} MPa on the bare "
        f"steel (staged; {100 * min(fy_ratio):.0f}–{100 * max(fy_ratio):.0f} % of f_y) but by "
        f"{min(sig_c):.0f}–{max(sig_c):.0f} MPa on the composite section (constant), so the staged "
        f"beams yield {_rng([-d for d in drop], '.1f')} % earlier. The model's first-yield loads are "
        f"within {_rng(hand_err)} % of the elastic full-interaction hand value (second table), "
        f"which confirms the dead-load stress state of each approach. Against the test's "
        f"first-yield loads (Table 21) the model is low for the three fully connected beams "
        f"({_rng(y_err)} %), by both approaches: how Table 21 detected first yield is not in the "
        f"file (strain gauges or the departure of the curve from a line both lag the first fibre's "
        f"yield), and the residual stresses, not modelled, would lower the real first yield, not "
        f"raise it; so the reading says as much about the test's definition as about the model. "
        f"The measured points around the first yield lie close to the model's curves (figure)."
    )
    share = [dead_load(r["beam"])["steel"] / sum(dead_load(r["beam"]).values()) for r in rows]
    nearest = ", ".join(
        f"{r['beam']} ({as_built(r['beam'])}) {r[as_built(r['beam'])]['err_load_at_max_deflection']:+.1f} %"
        for r in rows
    )
    out.append(
        "4. **Shoring.** The file records B21W and B24W as unshored but B21S and B24S as shored "
        "(shores removed 20 and 46 days after casting; their positions are not given). For these two "
        "the staged (unshored) sequence is not their history; the constant-load approximation, the "
        "dead load on the composite beam, is nearer to it (it also puts the steel's own weight, "
        f"{100 * min(share):.0f}–{100 * max(share):.0f} % of the dead load, on the composite "
        "section). Taking for each beam the approach nearer its history (by the file's `shoring`), "
        f"the load at the largest measured deflection is off by {nearest}. Creep and shrinkage "
        "between casting and test, and the earlier elastic tests, are not modelled."
    )
    if mesh:
        out.append(
            "5. **Discretisation.** Elements of 50 mm and steps of 0.25 mm instead of the rule's 150 "
            "and 0.5 mm change the readings of B21W and B24W (both approaches) by at most "
            f"{max(abs(v) for v in mesh.values()):.2f} %."
        )
    return "\n".join(out)


def mesh_check(beams: tuple[str, ...] = ("B21W", "B24W")) -> dict[str, float]:
    """Change [%] of each reading with elements of 50 mm and steps of 0.25 mm (instead of the
    rule's), per beam, approach and reading."""
    from dataclasses import replace

    fine_rule = replace(RULE, element_length_mm=50.0, step_mm=0.25)
    out = {}
    for b in beams:
        for a in APPROACHES:
            base = readings(run(f"{b} {a}", spec(b, a)), b)
            fine = readings(run(f"{b} {a} fine", spec(b, a, fine_rule)), b)
            for key in ("stiffness", "first_yield", "load_at_max_deflection"):
                out[f"{b} {a} {key}"] = pct(fine[key], base[key])
    return out


def write(
    outdir: str | Path = "docs", beams: tuple[str, ...] = BEAMS
) -> tuple[Path, Path, list[dict[str, Any]]]:
    """Runs the study and writes ``outdir/validation-viest.md`` and
    ``outdir/validation-viest/viest_curves.png``; returns both paths and the rows."""
    t0 = time.perf_counter()
    rows = compare(beams=beams)
    mesh = mesh_check()
    seconds = time.perf_counter() - t0
    out = Path(outdir)
    png = figure(rows, out / "validation-viest" / "viest_curves.png")
    md = out / "validation-viest.md"
    md.write_text(report(rows, seconds, mesh), encoding="utf-8")
    return md, png, rows


def main(argv: list[str] | None = None) -> None:
    """Runs the study, prints the table and writes the report and the figure."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0] if __doc__ else None)
    parser.add_argument("--outdir", default="docs", help="folder of validation-viest.md (default docs)")
    parser.add_argument("--rule", action="store_true", help="print the rule's values")
    args = parser.parse_args(argv)
    if args.rule:
        for key, value in asdict(RULE).items():
            print(f"{key} = {value}")
    t0 = time.perf_counter()
    md, png, rows = write(args.outdir)
    print("Viest et al. (1952): predicted against measured (kN, mm; errors staged / constant)")
    print(table(rows))
    print(f"wrote {md} and {png} in {time.perf_counter() - t0:.1f} s")


if __name__ == "__main__":
    main()
