"""Suwaed & Karavasilis (2017 thesis, 2020 JCSR): the full-scale precast composite beam with
demountable friction-based bolted shear connectors (FBSC), its first (virgin) loading cycle.

Data: ``data/suwaed2020.json`` (a verbatim copy of ``shared/data/experiments/suwaed2020.json``,
the public digitisation of the thesis, Sections 4.6, 6 and 7). The file is in SI (mm, kN, kN·m,
MPa, GPa); it is converted here at the boundary with :mod:`slipbeam.units` (1 kN = 10³ N,
1 kN·m = 10⁶ N·mm, 1 GPa = 10³ MPa). Units of the model: N, mm, MPa.

The beam: a UB457x191x89 S355 under a precast slab 1250 × 150 mm (two panels of 4.05 m and a
0.9 m cast-in-place stitch at mid-span), 30 pretensioned M16 grade 8.8 bolts in 15 rows of two
at 600 mm, fully propped (the props removed with the spreader beam in place), span 8500 mm,
two point loads P/2 at 2750 and 5750 mm from the left support.

**The rule** (:class:`Rule`, :func:`spec`) was fixed before any comparison with the test; the
only values of the beam are the file's (dimensions, measured strengths and moduli, the bolt
layout, the push-out law, the loading arrangement). For what the file does not give:

* **Geometry.** The model is the slab's length, 9000 mm, pin and roller on the steel 250 mm
  inside the slab ends (span 8500 mm), the two jack loads P/2 on the slab at 250 + 2750 and
  250 + 5750 mm, the reading at mid-span (x = 4500 mm). The steel beam is 9173 mm long: its
  86.5 mm beyond each slab end (0.08 kN of steel each, unloaded, outside the supports) is not
  modelled.
* **Steel.** The catalogue section ``UB457x191x89`` (BS 4-1, the Blue Book: h = 463.4,
  b = 191.9, t_w = 10.5, t_f = 17.7, r = 10.2 mm, the file's dimensions; A = 11 400 mm², the
  file's) in fibres with its root fillets. One material for the whole section: the measured
  f_y = 355 MPa and f_u = 457 MPa, E = 210.1 GPa, trilinear with the strain hardening of the
  Chapman and Viest rules, ε_sh = 10 ε_y, E_sh = E/50. Residual stresses are not modelled.
* **Slab.** EN 1992-1-1 concrete law (the program's ``concrete_ec2``: tension softening, crack
  band) with f_cm = 52 MPa, the file's cylinder **estimate** (the thesis reports 100 mm cubes,
  f_cu = 66 MPa for the panels; no cylinder was tested) and E_cm = 31 GPa (given); f_ct the
  law's default from f_cm (EC2 Table 3.1: f_ctm = 0.3 (f_cm − 8)^{2/3} = 3.7 MPa; the file's
  4.5 MPa of the panels and 3.7 MPa of the stitch are of a test the file does not name). 20
  fibre layers. **The stitch is not modelled separately**: one concrete for the whole slab (the
  model has one section along the beam); the stitch's cubes were 61 against 66 MPa, 8 % weaker,
  over 0.9 m of the constant-moment zone — the full study runs the slab at f_cm × 61/66 as a
  sensitivity, not as the rule. **Bars** (the count is the file's inference: 6 bars per layer):
  6 Ø12 at the bottom and 6 Ø10 at the top, longitudinal; their centres at a cover of 25 mm
  (not given; the longitudinal bars taken as the outer layer) plus half the diameter from the
  face; B500, bilinear with f_y = 500 MPa (the characteristic value f_yk, the file's
  assumption; no bar was tested), E = 200 GPa, E_h = 0.01 E. The transverse bars are not in a
  beam model.
* **Connection.** The shared friction-bolt rule (:func:`slipbeam.validation.connectors.
  friction_bolt`) with the push-out data of the file (:func:`pushout`): the friction (slip)
  load P_f = 72 kN, the fitted curve's (eq. 6.1's) value at S = 0, its constant term; the
  initial-stiffness range 230–900 kN/mm (its geometric mean, 455 kN/mm, is the rule's); the
  bearing curve eq. 6.1, P = −1.04·10⁻² S⁴ + 0.388 S³ − 4.93 S² + 29.5 S + 72 [kN, mm], from
  S = 1 mm (where the fit is valid); the mean slip capacity 15.7 mm (constant beyond, no
  fracture); the stiff bilateral uplift spring of the rule. Two bolts per row (``per_row`` 2),
  the rows discrete at the file's positions (50, 650, …, 8450 mm from the left support). No
  bond and no friction at the interface other than the bolts'.
* **Dead load** (propped construction: the whole of it on the composite beam, as ``constant``
  loads applied before the jack load). The self weight over the model's length: the steel,
  A × 77 kN/m³ (0.878 N/mm), and the slab, 1250 × 150 mm × 25 kN/m³ (EN 1991-1-1 Table A.1,
  reinforced normal-weight concrete; 4.688 N/mm). The spreader beam (its weight is not given)
  as two point loads W_s/2 at the load points, W_s chosen so that the mid-span moment at P = 0
  is the file's 57 kN·m (``M_total = 57 + 1.375 P``): M = q L²/8 − q a²/2 + 1.375 m · W_s with
  a = 250 mm the overhang, which gives W_s = 5.03 kN (:func:`dead_load`).
* **Load.** The jack load P under displacement control of the slab's deflection at mid-span,
  to 135 mm (the cycle-1 peak deflection, Table 7.1) plus the hand value of the dead-load
  deflection without interaction (:func:`target`; an upper bound, so the jack-only deflection
  passes 135 mm), in 0.5 mm steps.
* **Element.** Quadratic axial field, Gauss–Lobatto 5 points, elements of at most 150 mm.
  Euler–Bernoulli: no shear deformation (:func:`shear_deflection`).

**Readings** (:func:`readings`): the deflection is the steel's at mid-span *minus its value at
the end of the dead load* (the file's jack-only deflection, the thesis's plotted one minus its
self-weight deflection δ₀ = 2.07 mm; the LVDT was referenced to the rig's column, so support
settlements are in the measurement and not in the model).

* stiffness: the least-squares secant K = Σ P w / Σ w² through the origin over the measured
  points marked elastic (P = 50–445 kN, M_total ≤ 0.5 × 1348 kN·m) and the same of the model's
  deflections at those loads;
* deflection: the model's at every measured load level of the cycle-1 curve (50–800 kN);
* ultimate: the model's largest load up to a jack-only deflection of 135 mm against the
  cycle-1 peak, 838 kN (only cycle 1 is virgin loading; the later cycles, to 939 kN, are not
  compared). The test was unloaded there, not failed: 838 kN is a **lower bound** of its
  ultimate (the suite checks predicted ≥ measured and leaves it out of the error statistics);
* end slip: the slip at the slab ends (x = 0 and 9000 mm; the larger, from its value at the end
  of the dead load, assuming the gauges were zeroed with the beam under its dead load) at the
  moments the thesis states it, ``M_total`` = 57 + 1.375 P kN·m (the moment *including* the dead
  load: the file's text points pair 1.7 mm at 860 kN·m with P = 584 kN, 3.3 mm at 1023 kN·m
  with 702.5 kN and 6.2 mm at 1180 kN·m with 816.7 kN): 1 mm at 800, 1.7 mm at 860, 3.3 mm at
  1023, 6.2 mm at 1180 kN·m. "No end slip to ~500 kN·m" and "< 2 mm to ~900 kN·m" are bounds,
  reported in the notes, not compared.

Run ``python -m slipbeam.validation.suwaed`` for the table and the discussion.
"""

from __future__ import annotations

import argparse
import itertools
import json
import math
import re
import time
from dataclasses import asdict, dataclass, replace
from functools import cache
from importlib import resources
from typing import Any

import numpy as np

from slipbeam import sections, units
from slipbeam.validation import connectors
from slipbeam.validation.common import Run, run
from slipbeam.validation.suite import BeamResult, Comparison, Curve

#: The programme's key in the suite and its one beam.
PROGRAMME = "suwaed"
BEAMS = ("FBSC-beam",)

# ----------------------------------------------------------------------------- units
#: One kN [N], one kN·m [N·mm], one GPa [MPa] (slipbeam.units).
KN, KNM, GPA = units.kN, units.kNm, units.GPa


@dataclass(frozen=True)
class Rule:
    """The uniform modelling rule: every value the data leave open (see the module docstring)."""

    # steel beam (the catalogue row of the file's designation)
    section: str = "UB457x191x89"
    eps_sh_over_eps_y: float = 10.0
    esh_over_e: float = 1.0 / 50.0
    steel_unit_weight_n_mm3: float = 77e-6
    # slab
    concrete_unit_weight_n_mm3: float = 25e-6
    concrete_layers: int = 20
    bar_cover_mm: float = 25.0
    bar_e_mpa: float = 200_000.0
    bar_fy_mpa: float = 500.0
    bar_hardening: float = 0.01
    # f_cm as a multiple of the file's estimate (1: the rule; the stitch's sensitivity 61/66)
    fc_factor: float = 1.0
    # element, mesh and path
    element_length_mm: float = 150.0
    lobatto_points: int = 5
    step_mm: float = 0.5


#: The rule of the validation.
RULE = Rule()


@cache
def _data() -> dict[str, Any]:
    text = resources.files("slipbeam.validation").joinpath("data", "suwaed2020.json").read_text("utf-8")
    data: dict[str, Any] = json.loads(text)
    return data


def _common() -> dict[str, Any]:
    c: dict[str, Any] = _data()["common"]
    return c


def _beam(beam: str = BEAMS[0]) -> dict[str, Any]:
    if beam not in BEAMS:
        raise KeyError(f"unknown beam {beam!r}: expected one of {', '.join(BEAMS)}")
    b: dict[str, Any] = _data()["beams"][beam]
    return b


def _number(pattern: str, text: str, what: str) -> list[float]:
    match = re.search(pattern, text)
    if match is None:
        raise ValueError(f"cannot read {what} from {text!r}")
    return [float(g) for g in match.groups()]


# ----------------------------------------------------------------------------- geometry, loads
def geometry() -> dict[str, Any]:
    """Lengths [mm]: ``length`` (the model's, the slab's), ``span``, ``a`` (overhang, support
    to slab end), ``x_left``, ``x_right`` (supports), ``mid``, ``loads`` (the two load points),
    ``shear_span`` (support to load point), ``rows`` (the bolt rows' x in the model),
    ``per_row``, ``slab_width``, ``slab_depth``."""
    c = _common()
    span, length = float(c["span_mm"]), float(c["slab_length_mm"])
    a = (length - span) / 2.0
    inside = _number(r"(\d+(?:\.\d+)?) mm inside slab ends", c["support"], "the supports")[0]
    if not math.isclose(inside, a):
        raise ValueError(f"supports {inside} mm inside the slab ends, but (slab − span)/2 = {a}")
    at = _number(r"at (\d+) and (\d+) mm from left support", c["load"], "the load points")
    layout = c["connectors"]["layout"]
    n_rows, per_row = _number(r"(\d+) rows of (\d+) bolts", layout, "the bolt rows")
    first, second, last = _number(r"from left support (\d+), (\d+), \.\.\., (\d+) mm", layout, "the rows")
    pitch = second - first
    rows = [a + first + pitch * k for k in range(round((last - first) / pitch) + 1)]
    if len(rows) != round(n_rows) or rows[-1] != a + last:
        raise ValueError(f"the bolt layout {layout!r} does not give {n_rows:.0f} rows")
    return {
        "length": length,
        "span": span,
        "a": a,
        "x_left": a,
        "x_right": a + span,
        "mid": a + span / 2.0,
        "loads": [a + at[0], a + at[1]],
        "shear_span": at[0],
        "rows": rows,
        "per_row": round(per_row),
        "slab_width": float(c["slab"]["width_mm"]),
        "slab_depth": float(c["slab"]["thickness_mm"]),
    }


def materials(rule: Rule = RULE) -> dict[str, float]:
    """Material values [MPa]: the steel's measured ``fy``, ``fu``, ``Es``; the slab's ``fc``
    (the file's cylinder estimate × ``rule.fc_factor``) and ``Ec`` (given)."""
    c = _common()
    s, panels = c["steel"], c["slab"]["panels"]
    return {
        "fy": float(s["fy_MPa"]),
        "fu": float(s["fu_MPa"]),
        "Es": float(s["Es_GPa"]) * GPA,
        "fc": float(panels["fc_cyl_estimate_MPa"]) * rule.fc_factor,
        "Ec": float(panels["Ec_GPa"]) * GPA,
    }


def stitch_factor() -> float:
    """The stitch's cube strength over the panels' (61/66): the factor of the stitch's
    sensitivity run (not the rule)."""
    slab = _common()["slab"]
    return float(slab["stitch"]["fcu_MPa"]) / float(slab["panels"]["fcu_cube100_MPa"])


def rebars(rule: Rule = RULE) -> list[dict[str, float]]:
    """The longitudinal bar layers of the slab, top first: ``area`` [mm²] (the inferred count ×
    π d²/4), ``diameter`` [mm], ``from_top`` [mm] (cover + d/2 from its face)."""
    text = _common()["slab"]["rebar"]
    bottom = _number(r"bottom (\d+) mm @ \d+ long", text, "the bottom bars")[0]
    top = _number(r"top same but (\d+) mm long", text, "the top bars")[0]
    n_bottom, n_top = _number(r"(\d+)\+(\d+) long\. bars", text, "the bar count")
    hc = geometry()["slab_depth"]
    out = []
    for dia, count, face in ((top, n_top, "top"), (bottom, n_bottom, "bottom")):
        depth = rule.bar_cover_mm + dia / 2.0
        out.append(
            {
                "area": count * math.pi * dia * dia / 4.0,
                "diameter": dia,
                "from_top": depth if face == "top" else hc - depth,
            }
        )
    return out


def moment_relation() -> tuple[float, float]:
    """The file's ``M_total = M_0 + c P``: M_0 [N·mm] (the dead load's mid-span moment) and c
    [mm] (the jack's lever: P/2 at the shear span a_P gives c = a_P/2)."""
    m0, c = _number(r"M_total = ([\d.]+) \+ ([\d.]+) P", _common()["construction"], "M_total")
    return m0 * KNM, c * units.m


def dead_load(rule: Rule = RULE) -> dict[str, float]:
    """The dead load: ``steel`` and ``slab`` per unit length [N/mm] (self weight: the file's
    A × the steel's unit weight; width × thickness × the concrete's), ``spreader`` [N] (W_s,
    the total of its two point loads at the load points) such that the mid-span moment is the
    file's M_0: q L²/8 − q a²/2 + (a_P/2) W_s = M_0, and ``moment_self`` [N·mm], the self
    weight's part."""
    g = geometry()
    steel = rule.steel_unit_weight_n_mm3 * float(_common()["steel"]["A_mm2_author"])
    slab = rule.concrete_unit_weight_n_mm3 * g["slab_width"] * g["slab_depth"]
    q, span, a = steel + slab, g["span"], g["a"]
    m_self = q * span**2 / 8.0 - q * a * a / 2.0
    m0, _ = moment_relation()
    spreader = (m0 - m_self) / (g["shear_span"] / 2.0)
    if not spreader > 0.0:
        raise ValueError(f"the self weight's moment {m_self / KNM:.1f} kN·m exceeds M_0")
    return {"steel": steel, "slab": slab, "spreader": spreader, "moment_self": m_self}


# ----------------------------------------------------------------------------- hand values
def steel_section() -> dict[str, float]:
    """The steel section by hand [mm², mm⁴]: three plates and four root fillets (each of area
    (1 − π/4) r², its centroid 0.2234 r = r (10 − 3π)/(12 − 3π) from the flange's inner face),
    beside the file's ``A_file``."""
    s = _common()["steel"]
    h, b, tw, tf, r = (float(s[k]) for k in ("h_mm", "b_mm", "tw_mm", "tf_mm", "root_radius_mm_handbook"))
    hw = h - 2.0 * tf
    a_fillet = (1.0 - math.pi / 4.0) * r * r
    y_fillet = h / 2.0 - tf - r * (10.0 - 3.0 * math.pi) / (12.0 - 3.0 * math.pi)
    return {
        "A": 2.0 * b * tf + hw * tw + 4.0 * a_fillet,
        "I": (b * h**3 - (b - tw) * hw**3) / 12.0 + 4.0 * a_fillet * y_fillet**2,
        "h": h,
        "tw": tw,
        "A_file": float(s["A_mm2_author"]),
    }


def composite_section(ec: float | None = None, rule: Rule = RULE) -> dict[str, float]:
    """Elastic section properties by hand with the concrete modulus ``ec`` (default E_cm):
    ``EI_full`` (full interaction, the uncracked slab and its bars transformed) and ``EI_none``
    (no interaction, EI_a + EI_c, each about its own centroid) [N·mm²], ``EA_a``, ``EA_c`` [N]
    and ``d`` [mm] (between the two centroids). The bars are added to the concrete (the
    concrete they displace is not subtracted, as in the model)."""
    m, g, st = materials(rule), geometry(), steel_section()
    ec = m["Ec"] if ec is None else ec
    hc, bc = g["slab_depth"], g["slab_width"]
    ea_c = ec * bc * hc + sum(rule.bar_e_mpa * r["area"] for r in rebars(rule))
    es_c = ec * bc * hc * hc / 2.0 + sum(rule.bar_e_mpa * r["area"] * r["from_top"] for r in rebars(rule))
    z_c = es_c / ea_c  # slab's elastic centroid below the slab's top
    ei_c = ec * bc * hc**3 / 12.0 + ec * bc * hc * (hc / 2.0 - z_c) ** 2
    ei_c += sum(rule.bar_e_mpa * r["area"] * (r["from_top"] - z_c) ** 2 for r in rebars(rule))
    ea_a, ei_a = m["Es"] * st["A"], m["Es"] * st["I"]
    d = hc + st["h"] / 2.0 - z_c
    ei_none = ei_a + ei_c
    ea_bar = 1.0 / (1.0 / ea_a + 1.0 / ea_c)
    return {"EI_full": ei_none + ea_bar * d * d, "EI_none": ei_none, "EA_a": ea_a, "EA_c": ea_c, "d": d}


def two_point_deflection(load: float, ei: float) -> float:
    """Mid-span deflection [mm] of a simply supported beam of flexural rigidity ``ei`` under two
    loads ``load``/2 at the shear span a from each support: (P/2) a (3 L² − 4 a²)/(24 EI)."""
    g = geometry()
    span, a = g["span"], g["shear_span"]
    return load / 2.0 * a * (3.0 * span**2 - 4.0 * a * a) / (24.0 * ei)


def elastic_bounds(load: float, rule: Rule = RULE) -> dict[str, float]:
    """The mid-span deflection [mm] under the jack load ``load`` [N] with full interaction
    (``full``, a lower bound of any partial interaction) and with none (``none``, an upper
    bound), E_c = E_cm, by hand."""
    s = composite_section(rule=rule)
    return {
        "full": two_point_deflection(load, s["EI_full"]),
        "none": two_point_deflection(load, s["EI_none"]),
    }


def shear_deflection(load: float) -> float:
    """The steel web's shear deflection [mm] at mid-span under the jack load ``load`` [N], by
    hand: (P/2) a/(G A_w), A_w = h t_w, G = E/2.6 — what the Euler–Bernoulli model leaves out of
    the measured deflection (not a part of the rule)."""
    st, g = steel_section(), geometry()
    shear_modulus = materials()["Es"] / 2.6
    return load / 2.0 * g["shear_span"] / (shear_modulus * st["h"] * st["tw"])


def dead_deflection_bound(rule: Rule = RULE) -> float:
    """Mid-span deflection [mm] of the dead load without interaction (EI_none; an upper bound
    of the model's), by hand: the self weight 5 q L⁴/(384 EI) − (q a²/2) L²/(8 EI) (the loaded
    overhangs) and the spreader's two points."""
    g, q = geometry(), dead_load(rule)
    ei = composite_section(rule=rule)["EI_none"]
    qq, span, a = q["steel"] + q["slab"], g["span"], g["a"]
    w = 5.0 * qq * span**4 / (384.0 * ei) - qq * a * a / 2.0 * span**2 / (8.0 * ei)
    return w + two_point_deflection(q["spreader"], ei)


def pushout() -> connectors.FrictionPushOut:
    """The bolts' push-out law from the file (per bolt, N and mm): the fitted curve eq. 6.1
    (its coefficients, highest power first), valid from its stated slip, its value at S = 0 (the
    constant term) as the friction load, the range of the initial stiffness, the mean slip
    capacity."""
    c = _common()["connectors"]
    text = c["load_slip_eq_6_1"]
    body = text.split("=", 1)[1].split("(", 1)[0].replace(" ", "")
    terms: dict[int, float] = {}
    for coef, power in re.findall(r"([+-]?\d+(?:\.\d+)?(?:e[+-]?\d+)?)(S(?:\^\d+)?)?", body):
        if not coef:
            continue
        p = 0 if not power else (int(power[2:]) if "^" in power else 1)
        terms[p] = terms.get(p, 0.0) + float(coef) * KN
    curve = tuple(terms.get(p, 0.0) for p in range(max(terms), -1, -1))
    lo, hi = _number(r"(\d+)-(\d+)", c["stiffness_kN_per_mm"]["phase1_initial"], "the initial stiffness")
    return connectors.FrictionPushOut(
        friction=terms[0],
        k_initial=(lo * KN, hi * KN),
        curve=curve,
        curve_from=_number(r"S >= ([\d.]+) mm", text, "the curve's range")[0],
        slip_capacity=float(c["slip_capacity_mean_mm"]),
    )


def target(rule: Rule = RULE) -> float:
    """Total mid-span deflection [mm] the jack load is taken to: the cycle-1 peak deflection plus
    the hand upper bound of the dead-load deflection (:func:`dead_deflection_bound`)."""
    return float(_beam()["cycle_peaks_table7_1"][0]["dmax_mm"]) + dead_deflection_bound(rule)


def spec(beam: str = BEAMS[0], rule: Rule = RULE) -> dict[str, Any]:
    """The model of the beam by the rule, as a dict for :meth:`slipbeam.Model.from_dict`."""
    _beam(beam)
    g, m, q = geometry(), materials(rule), dead_load(rule)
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
        "fy": rule.bar_fy_mpa,
        "Eh": rule.bar_hardening * rule.bar_e_mpa,
    }
    jack = [{"type": "point", "x": x, "layer": "concrete", "fy": -0.5} for x in g["loads"]]
    dead = [
        {"type": "uniform", "layer": "steel", "qy": -q["steel"], "constant": True},
        {"type": "uniform", "layer": "concrete", "qy": -q["slab"], "constant": True},
    ] + [
        {"type": "point", "x": x, "layer": "concrete", "fy": -q["spreader"] / 2.0, "constant": True}
        for x in g["loads"]
    ]
    w_target = target(rule)
    law = connectors.friction_bolt(pushout())
    title = (
        f"Suwaed & Karavasilis (2020) {beam} ({_common()['steel']['designation']}, propped): "
        f"f_cm = {m['fc']:.1f} MPa (estimated), E_cm = {m['Ec']:.0f} MPa, f_y = {m['fy']:.0f} MPa, "
        f"{len(g['rows'])} rows of {g['per_row']} friction bolts (push-out law)"
    )
    return {
        "title": title,
        "beam": {"spans": [g["length"]]},
        "layers": {
            "steel": {"section": sections.get(rule.section).to_spec(steel)},
            "concrete": {
                "section": {
                    "type": "rectangle",
                    "width": g["slab_width"],
                    "depth": g["slab_depth"],
                    "layers": rule.concrete_layers,
                    "material": concrete,
                    "rebars": [
                        {"area": r["area"], "from_top": r["from_top"], "material": bar} for r in rebars(rule)
                    ],
                }
            },
        },
        "connection": {
            **law,
            "studs": {"per_row": g["per_row"], "positions": g["rows"], "placement": "discrete"},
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
        "loads": jack + dead,
        "analysis": {
            "type": "displacement_control",
            "control": {"x": g["mid"], "layer": "concrete", "dof": "v"},
            "target": -w_target,
            "steps": math.ceil(w_target / rule.step_mm),
        },
    }


# ----------------------------------------------------------------------------- measurements
def slip_statements() -> dict[str, Any]:
    """The thesis's end-slip statements (the file's ``end_slip`` text): ``at`` [(M_total [N·mm],
    slip [mm]), ...] (the stated values), ``none_below`` [N·mm] (no end slip up to there) and
    ``below_2mm_to`` [N·mm] (under 2 mm up to there)."""
    text = _beam()["end_slip"]
    at = [(float(m) * KNM, float(s)) for s, m in re.findall(r"([\d.]+) mm at ~?(\d+) kN\.m", text)]
    return {
        "at": at,
        "none_below": _number(r"no end slip to ~(\d+) kN\.m", text, "the no-slip range")[0] * KNM,
        "below_2mm_to": _number(r"< 2 mm to ~(\d+) kN\.m", text, "the 2 mm bound")[0] * KNM,
    }


def load_of_moment(m_total: float) -> float:
    """The jack load P [N] at which M_total = M_0 + c P is ``m_total`` [N·mm]."""
    m0, c = moment_relation()
    return (m_total - m0) / c


def measured(beam: str = BEAMS[0]) -> dict[str, Any]:
    """The test in SI: ``load`` [N] and ``deflection`` [mm] (jack only) of the cycle-1 curve,
    ``elastic`` (the file's flags), ``as_plotted`` [mm], ``delta0`` [mm] (the self-weight
    deflection the digitiser subtracted), ``peak_load`` [N] and ``peak_deflection`` [mm] of
    cycle 1 (Table 7.1), ``text_points`` (load [N], jack-only deflection [mm]) and the slip
    statements (:func:`slip_statements`)."""
    b = _beam(beam)
    pts = b["load_deflection_cycle1"]
    delta0 = _number(r"delta0 = ([\d.]+) mm", _data()["field_notes"]["defl_jack_only_mm"], "delta0")[0]
    peak = b["cycle_peaks_table7_1"][0]
    return {
        "load": np.array([p["P_kN"] * KN for p in pts]),
        "deflection": np.array([p["defl_jack_only_mm"] for p in pts]),
        "as_plotted": np.array([p["defl_as_plotted_mm"] for p in pts]),
        "elastic": np.array([bool(p["elastic"]) for p in pts]),
        "delta0": delta0,
        "peak_load": peak["Pmax_kN"] * KN,
        "peak_deflection": float(peak["dmax_mm"]),
        "text_points": [(p["P_kN"] * KN, p["defl_jack_only_mm"]) for p in b["text_points"]],
        "slip": slip_statements(),
    }


def secant(load: np.ndarray, deflection: np.ndarray) -> float:
    """Least-squares secant stiffness through the origin [N/mm]: Σ P w / Σ w²."""
    return float(np.dot(load, deflection) / np.dot(deflection, deflection))


# ----------------------------------------------------------------------------- readings
def _rising(load: np.ndarray, *values: np.ndarray) -> tuple[np.ndarray, ...]:
    """The path up to its largest load, the load made non-decreasing (for interpolation)."""
    k = int(np.argmax(load))
    return (np.maximum.accumulate(load[: k + 1]), *(v[: k + 1] for v in values))


def _interp(x: float, xs: np.ndarray, ys: np.ndarray) -> float | None:
    """ys at x on the rising path, None beyond its end."""
    if x > xs[-1] * (1.0 + 1e-12):
        return None
    return float(np.interp(x, xs, ys))


def readings(rn: Run, beam: str = BEAMS[0]) -> dict[str, Any]:
    """The predictions of a finished run, read the way of the module docstring: ``load`` [N] and
    ``deflection`` [mm] (jack only) along the path; ``stiffness`` [N/mm]; ``deflections`` [mm or
    None] at the measured loads; ``ultimate`` [N] (largest load up to the cycle-1 peak deflection)
    and ``ultimate_deflection``; ``slips`` [mm or None] at the stated moments and ``slip_none``
    (at the no-slip bound), ``slip_900`` (at the 2 mm bound); the dead-load state
    (``dead_deflection`` [mm], ``dead_moment`` [N·mm] at mid-span by statics, ``dead_slip`` [mm]
    at the slab ends); the first events after the dead load (``friction_end``: a bolt row leaves
    its friction phase; ``first_yield``; ``crushing``; each (load [N], x [mm]) or None);
    the connection at the step of ``ultimate``: ``peak_bolt_slip`` [mm], ``peak_bolt_force``
    [N per bolt] (the largest), ``peak_slab_force`` [N] (the slab's compression at mid-span);
    ``seconds``."""
    r, g, m = rn.results, geometry(), measured(beam)
    n = r.n_steps
    w_all = np.array([r.deflection(g["mid"], s, layer="steel") for s in range(n)])
    load, w = r.load_factor.copy(), w_all - w_all[0]
    ends = np.array([[r.value_at("slip", x, s) for x in (0.0, g["length"])] for s in range(n)])
    slip = np.abs(ends - ends[0]).max(axis=1)
    lam, ww, ss = _rising(load, w, slip)
    at_el = [_interp(p, lam, ww) for p in m["load"][m["elastic"]]]
    w_el = np.array([math.nan if v is None else v for v in at_el])
    cap = m["peak_deflection"]
    inside = w <= cap
    ultimate = float(load[inside].max())
    beyond = np.nonzero(~inside)[0]
    if beyond.size:  # the path passes the peak deflection: the load there, interpolated
        k = int(beyond[0])
        ultimate = max(ultimate, float(np.interp(cap, w[k - 1 : k + 1], load[k - 1 : k + 1])))
    k_ult = int(np.argmax(np.where(inside, load, -np.inf)))

    def event(kind: str) -> tuple[float, float] | None:
        e = next((e for e in r.events if e["kind"] == kind and e["step"] > 0), None)
        return None if e is None else (float(e["load_factor"]), float(e["x"]))

    moment = r.moment_diagram(0)
    sl = m["slip"]
    slips_peak = np.abs(r.connector_values("slip", k_ult))
    return {
        "load": load,
        "deflection": w,
        "end_slip": slip,
        "stiffness": secant(m["load"][m["elastic"]], w_el),
        "deflections": [_interp(p, lam, ww) for p in m["load"]],
        "ultimate": ultimate,
        "ultimate_deflection": float(w[k_ult]),
        "slips": [_interp(load_of_moment(mt), lam, ss) for mt, _ in sl["at"]],
        "slip_none": _interp(load_of_moment(sl["none_below"]), lam, ss),
        "slip_900": _interp(load_of_moment(sl["below_2mm_to"]), lam, ss),
        "peak_bolt_slip": float(slips_peak.max()),
        "peak_bolt_force": float(np.abs(r.connector_values("shear", k_ult)).max()),
        "peak_slab_force": float(-r.value_at("N_b", g["mid"], k_ult)),
        "dead_deflection": float(w_all[0]),
        "dead_moment": float(np.interp(g["mid"], moment["x"], moment["M"])),
        "dead_slip": float(np.abs(ends[0]).max()),
        "friction_end": event("connectors_yield_in_shear"),
        "first_yield": event("steel_yields"),
        "crushing": event("concrete_crushes"),
        "seconds": rn.seconds,
        "completed": r.completed,
        "stopped": r.stopped or "",
    }


def _kn(v: float) -> str:
    return f"{v / KN:.0f} kN"


def _m_total(p: float) -> float:
    m0, c = moment_relation()
    return (m0 + c * p) / KNM


def _event_note(name: str, ev: tuple[float, float] | None) -> str:
    if ev is None:
        return f"{name}: not reached up to the cycle-1 peak deflection"
    return f"{name}: P = {_kn(ev[0])} (M_total = {_m_total(ev[0]):.0f} kN·m), x = {ev[1]:.0f} mm"


def _ultimate_of(rule: Rule) -> tuple[float, float]:
    """(ultimate [N], stiffness [N/mm]) of a variant of the rule (the full study's checks)."""
    p = readings(run("suwaed (a check of the rule)", spec(rule=rule)))
    return p["ultimate"], p["stiffness"]


def suite(quick: bool = False) -> list[BeamResult]:
    """The beam by the rule against the test (:class:`slipbeam.validation.suite.BeamResult`).
    Without ``quick``, also the mesh check (elements of 75 mm, steps of 0.25 mm) and the stitch's
    sensitivity (f_cm × 61/66), in the notes."""
    beam = BEAMS[0]
    m = measured(beam)
    p = readings(run(f"suwaed {beam}", spec(beam)), beam)
    el = m["elastic"]
    comps = [
        Comparison(
            "stiffness",
            f"P = {m['load'][el].min() / KN:.0f}–{m['load'][el].max() / KN:.0f} kN (elastic points)",
            secant(m["load"][el], m["deflection"][el]),
            p["stiffness"],
        )
    ]
    comps += [
        Comparison("deflection", f"P = {load / KN:.0f} kN", float(wm), wp)
        for load, wm, wp in zip(m["load"], m["deflection"], p["deflections"], strict=True)
    ]
    # the test was unloaded at the cycle-1 peak and went on to 939 kN in later cycles: its load
    # there is a lower bound of the ultimate, against the model's largest load over that range
    comps.append(
        Comparison(
            "ultimate",
            f"cycle-1 peak (w ≤ {m['peak_deflection']:.0f} mm; not a failure)",
            m["peak_load"],
            p["ultimate"],
            lower_bound=True,
        )
    )
    comps += [
        Comparison("slip", f"M_total = {mt / KNM:.0f} kN·m (P = {_kn(load_of_moment(mt))})", s, sp)
        for (mt, s), sp in zip(m["slip"]["at"], p["slips"], strict=True)
    ]
    fe, q = p["friction_end"], dead_load()
    notes = [
        f"dead load: self weight {q['steel'] + q['slab']:.3f} N/mm and "
        f"spreader W_s = {q['spreader'] / KN:.2f} kN "
        f"(chosen for M_0 = 57 kN·m; the model's mid-span moment by statics "
        f"{p['dead_moment'] / KNM:.1f} kN·m); mid-span deflection {p['dead_deflection']:.2f} mm "
        f"(the thesis's δ₀ = {m['delta0']:.2f} mm), end slip {p['dead_slip']:.3f} mm",
        _event_note("friction: a bolt row first leaves its friction phase", fe),
        f"no-slip bound: the model's end slip at M_total = {m['slip']['none_below'] / KNM:.0f} kN·m is "
        f"{_fmt(p['slip_none'], '.2f')} mm (test: no end slip); at "
        f"{m['slip']['below_2mm_to'] / KNM:.0f} kN·m {_fmt(p['slip_900'], '.2f')} mm (test: < 2 mm)",
        _event_note("yield: the steel first yields", p["first_yield"]),
        _event_note("crushing: the concrete first crushes", p["crushing"]),
        f"connection at peak: at the model's largest load the bolts have slipped up to "
        f"{p['peak_bolt_slip']:.1f} mm and carry up to {_kn(p['peak_bolt_force'])} each (of "
        f"{_kn(pushout().force(pushout().slip_capacity))} at the slip capacity "
        f"{pushout().slip_capacity:g} mm); the slab's compression at mid-span is {_kn(p['peak_slab_force'])}",
        f"peak: the model's largest load up to {m['peak_deflection']:.0f} mm is {_kn(p['ultimate'])} "
        f"at {p['ultimate_deflection']:.1f} mm (test: {_kn(m['peak_load'])} at "
        f"{m['peak_deflection']:.0f} mm)",
    ]
    if not quick:
        fine_u, fine_k = _ultimate_of(replace(RULE, element_length_mm=75.0, step_mm=0.25))
        notes.append(
            f"mesh: elements of 75 mm and steps of 0.25 mm change the stiffness by "
            f"{100 * (fine_k / p['stiffness'] - 1):+.2f} % and the ultimate by "
            f"{100 * (fine_u / p['ultimate'] - 1):+.2f} %"
        )
        st_u, st_k = _ultimate_of(replace(RULE, fc_factor=stitch_factor()))
        notes.append(
            f"stitch: the whole slab at the stitch's strength (f_cm × {stitch_factor():.3f} = "
            f"{materials(replace(RULE, fc_factor=stitch_factor()))['fc']:.1f} MPa; not the rule) changes the "
            f"ultimate by {100 * (st_u / p['ultimate'] - 1):+.2f} % and the stiffness by "
            f"{100 * (st_k / p['stiffness'] - 1):+.2f} %"
        )
    measured_curve = Curve(
        np.concatenate([[0.0], m["deflection"], [m["peak_deflection"]]]),
        np.concatenate([[0.0], m["load"], [m["peak_load"]]]),
    )
    return [
        BeamResult(
            programme=PROGRAMME,
            beam=beam,
            comparisons=comps,
            measured=measured_curve,
            predicted=Curve(p["deflection"], p["load"]),
            completed=bool(p["completed"]),
            stopped=p["stopped"],
            seconds=float(p["seconds"]),
            notes=notes,
        )
    ]


# ----------------------------------------------------------------------------- discussion
def _fmt(v: float | None, spec_: str) -> str:
    return "—" if v is None or not math.isfinite(v) else format(v, spec_)


def _pct(c: Comparison) -> str:
    e = c.error
    return "not reached" if e is None else f"{100 * e:+.1f} %"


def _note(row: BeamResult, key: str) -> str:
    return next((n.split(": ", 1)[1] for n in row.notes if n.startswith(key + ":")), "")


def table(rows: list[BeamResult]) -> str:
    """The comparisons as a Markdown table (kN, mm, kN/mm)."""
    lines = ["| quantity | where | measured | predicted | error |", "|---|---|---|---|---|"]
    scale = {"stiffness": (1e3, "kN/mm", ".2f"), "ultimate": (1e3, "kN", ".0f")}
    for row in rows:
        for c in row.comparisons:
            f, unit, fmt = scale.get(c.quantity, (1.0, "mm", ".2f"))
            pred = "—" if c.predicted is None else format(c.predicted / f, fmt)
            lines.append(f"| {c.quantity} | {c.level} | {c.measured / f:{fmt}} {unit} | {pred} | {_pct(c)} |")
    return "\n".join(lines)


def _upper(text: str) -> str:
    return text[:1].upper() + text[1:]


def _load_at(curve: Curve, w: float) -> float:
    """The predicted load [N] at the jack-only deflection ``w`` [mm] (first passage)."""
    k = int(np.argmax(curve.deflection >= w)) if (curve.deflection >= w).any() else len(curve.deflection) - 1
    if k == 0:
        return float(curve.load[0])
    return float(np.interp(w, curve.deflection[k - 1 : k + 1], curve.load[k - 1 : k + 1]))


def discussion(rows: list[BeamResult]) -> str:
    """What limits the agreement, Markdown, from the numbers of ``rows`` (and the hand values of
    this module, which need no run)."""
    out = []
    for row in rows:
        (k,) = row.get("stiffness")
        defl, (ult,), slips = row.get("deflection"), row.get("ultimate"), row.get("slip")
        m = measured(row.beam)
        el = m["elastic"]
        top = float(m["load"][el][-1])
        k_full, k_none = (top / elastic_bounds(top)[key] for key in ("full", "none"))
        k_full_shear = 1.0 / (1.0 / k_full + shear_deflection(1.0))
        first = defl[0]
        first_load = float(m["load"][0])
        k_first_meas = first_load / first.measured
        k_first_pred = math.nan if first.predicted is None else first_load / first.predicted
        first_shear = (
            None
            if first.predicted is None
            else 100.0 * ((first.predicted + shear_deflection(first_load)) / first.measured - 1.0)
        )
        shear_share = shear_deflection(1.0) * k.measured
        with_shear = None if k.predicted is None else 1.0 / (1.0 / k.predicted + shear_deflection(1.0))
        with_shear_err = None if with_shear is None else 100.0 * (with_shear / k.measured - 1.0)
        el_err = [
            (c.level, 100 * c.error) for c, e in zip(defl, el, strict=True) if e and c.error is not None
        ]
        pl = [(c.level, c.error) for c, e in zip(defl, el, strict=True) if not e]
        reached = [(lv, 100 * e) for lv, e in pl if e is not None]
        missing = [lv for lv, e in pl if e is None]
        slip_err = [(c, c.error) for c in slips]
        s_reached = [(c, 100 * e) for c, e in slip_err if e is not None]
        s_missing = [c.level.split(" (")[0] for c, e in slip_err if e is None]
        falling = all(abs(a[1]) > abs(b[1]) for a, b in itertools.pairwise(s_reached))
        po = pushout()
        s_f = po.friction / math.sqrt(po.k_initial[0] * po.k_initial[1])
        w_cap = m["peak_deflection"]
        rise = (
            ult.predicted - _load_at(row.predicted, w_cap - 10.0) if ult.predicted is not None else math.nan
        )
        out.append(
            f"**{row.beam}** (one beam, bolted friction connectors, propped; the run "
            f"{'completed' if row.completed else 'stopped: ' + row.stopped} in {row.seconds:.1f} s).\n"
        )
        out.append(
            f"1. **Elastic stiffness: the secant agrees by compensation.** The model's least-squares "
            f"secant over the elastic points (50–445 kN) is {_fmt(k.predicted and k.predicted / 1e3, '.2f')} "
            f"kN/mm against the measured {k.measured / 1e3:.2f} kN/mm ({_pct(k)}), but the deflections "
            f"at the elastic levels run from {el_err[0][1]:+.1f} % ({el_err[0][0]}) to "
            f"{el_err[-1][1]:+.1f} % ({el_err[-1][0]}): the model is stiff at low load and softens "
            f"once its bolts leave their friction phase ({_note(row, 'friction')}), while the test "
            f"stays nearly linear (its secant is {k_first_meas / 1e3:.2f} kN/mm at "
            f"{first_load / KN:.0f} kN). At {first_load / KN:.0f} kN the model's "
            f"{k_first_pred / 1e3:.2f} kN/mm is close to full interaction (by hand, E_c = E_cm, bars "
            f"included: {k_full / 1e3:.2f} kN/mm; no interaction {k_none / 1e3:.2f} kN/mm), as a "
            f"friction phase of 455 kN/mm per bolt should be. The web's shear deflection "
            f"(P/2) a/(G h t_w), which the Euler–Bernoulli model leaves out, is "
            f"{100 * shear_share:.0f} % of the measured elastic deflection; added by hand it moves the "
            f"{first_load / KN:.0f} kN error to {_fmt(first_shear, '+.1f')} % and the secant's to "
            f"{_fmt(with_shear_err, '+.1f')} %, and full interaction with shear gives "
            f"{k_full_shear / 1e3:.2f} kN/mm, still {100 * (k_full_shear / k_first_meas - 1):+.0f} % "
            f"above the test's initial secant. With no end slip measured below ~500 kN·m, that "
            f"remainder is unlikely to be the connection's: the LVDT was "
            f"referenced to the rig's column, so the "
            f"support settlements and the bearings' deformation (no bearing stiffeners) are in the "
            f"measured deflection, and E_c (31 GPa, given) and the digitisation (±0.35 mm, "
            f"δ₀ = {m['delta0']:.2f} mm subtracted) are uncertain; none of these was measured "
            f"separately, so the model cannot be expected to match the low-load points closer."
        )
        slip_text = ", ".join(
            f"{c.level.split(' (')[0]}: {_fmt(c.predicted, '.2f')} mm against "
            f"{c.measured:.1f} mm ({e:+.0f} %)"
            for c, e in s_reached
        )
        out.append(
            f"2. **Friction phase and end slip.** The rule's friction load is the constant term of the "
            f"push-out fit eq. 6.1 ({po.friction / KN:.0f} kN per bolt), a curve fitted from "
            f"{po.curve_from:g} mm, not a measured slip load; {_note(row, 'no-slip bound')}. "
            f"The test's ends did not slip to ~500 kN·m, so in the beam the bolts (preload 88–106 kN) "
            f"resisted more than {po.friction / KN:.0f} kN before slipping. Past it the law's second "
            f"branch ({po.friction / KN:.0f} kN at {s_f:.3f} mm to {po.force(po.curve_from) / KN:.1f} kN "
            f"at {po.curve_from:g} mm) lets the model's ends slip early and more: {slip_text}"
            + (f"; {', '.join(s_missing)}: beyond the model's largest moment" if s_missing else "")
            + (
                ". The relative differences fall as the slip grows into the bearing phase, which the "
                "push-out curve describes"
                if falling and len(s_reached) > 1
                else ""
            )
            + ". Whether the gauges were zeroed before or after the props were removed is not said; "
            "the model's end slip under the dead load alone is in the dead-load note (item 5)."
        )
        out.append(
            "3. **Beyond the elastic range.** The deflection errors from 500 kN are "
            + ", ".join(f"{lv}: {e:+.1f} %" for lv, e in reached)
            + (f"; {', '.join(missing)}: not reached (the model's curve stays below)" if missing else "")
            + f". {_upper(_note(row, 'yield'))}; {_note(row, 'crushing')}. The model is stiffer than "
            f"the test up to about 700 kN and softer beyond: its load flattens as the bolts' bearing "
            f"curve does. {_upper(_note(row, 'connection at peak'))}: the connection, not the "
            f"concrete, limits the slab force (the stitch's weaker concrete changes little, item 5). "
            f"The test carried more with less end slip, so its interface transferred more shear than "
            f"the push-out law gives at the same slip; a part that the model leaves out is the "
            f"friction of the slab on the flange under the jack loads and the reactions (the load "
            f"passes the interface in compression there; no friction at the interface is modelled). "
            f"The steel's f_y and f_u are measured (f_u/f_y = {materials()['fu'] / materials()['fy']:.2f}), "
            f"its hardening (ε_sh = 10 ε_y, E_sh = E/50) is the rule's default."
        )
        out.append(
            f"4. **Ultimate (cycle-1 peak, a lower bound).** {_upper(_note(row, 'peak'))}: {_pct(ult)}. "
            f"The test's value is the top of the first cycle, not a failure (the later cycles reached "
            f"939 kN), so it bounds the ultimate from below, and the model stays under it; "
            f"the model's load still rises there, by {rise / KN:.1f} kN over the last 10 mm, so the "
            f"comparison is one of the resistance at the same deflection, with the limits of item 3. "
            f"Table 7.1's {w_cap:.0f} mm may include the self-weight deflection "
            f"({m['delta0']:.2f} mm) or not; at that slope it changes the model's load by about "
            f"{rise / 10.0 * m['delta0'] / KN:.1f} kN."
        )
        extra = [_upper(f"{key}: {_note(row, key)}") for key in ("mesh", "stitch") if _note(row, key)]
        out.append(
            f"5. **Dead load and discretisation.** {_upper(_note(row, 'dead load'))}."
            + (
                " " + ". ".join(extra) + "."
                if extra
                else " (The mesh and stitch checks run in the full mode.)"
            )
        )
    return "\n".join(out)


def main(argv: list[str] | None = None) -> None:
    """Runs the comparison and prints the table, the notes and the discussion."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0] if __doc__ else None)
    parser.add_argument("--quick", action="store_true", help="leave out the mesh and stitch checks")
    parser.add_argument("--rule", action="store_true", help="print the rule's values")
    args = parser.parse_args(argv)
    if args.rule:
        for key, value in asdict(RULE).items():
            print(f"{key} = {value}")
    t0 = time.perf_counter()
    rows = suite(quick=args.quick)
    print("Suwaed & Karavasilis (2020): predicted against measured")
    print(table(rows))
    for row in rows:
        for note in row.notes:
            print(f"- {note}")
    print()
    print(discussion(rows))
    print(f"\n({time.perf_counter() - t0:.1f} s)")


if __name__ == "__main__":
    main()
