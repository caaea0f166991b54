"""Slutter & Driscoll (1963): the ten simply supported 12WF27 beams B3-S1 … B12 of Lehigh AISC
project 279 with stud and channel connectors, first loading to the cycle load (elastic range).

Data: ``data/slutter1963.json`` (a verbatim copy of ``shared/data/experiments/slutter1963.json``,
the public digitisation of Fritz Lab Reports 279.2, 279.6 and 279.15). Original units are kept
there (in, kip, psi, ksi); they are converted here at the boundary with the exact factors of
:mod:`slipbeam.units` (1 in = 25.4 mm, 1 kip = 4448.2216152605 N, 1 psi = 0.0068947573 MPa).
Units of the models: N, mm, MPa.

What the file measures: for each beam the first-loading load–deflection points up to the cycle
load (mid-span deflection under the total jack load P; digitised to ±0.005 in, ±0.2 kip, B10–B12
±0.01–0.015 in, ±0.3 kip) and the push-out backbones P1–P4 and P8 (load per connector against
slip). No ultimate loads and no slips: the comparisons are the elastic stiffness and the
deflection at every measured load level.

**The rule** (:class:`Rule`, :func:`spec`, :func:`connector_law`) was fixed before any
comparison with the tests and is the same for the ten beams; the only per-beam values are those
of the file (f_c; flange and web f_y; the connector type, positions and number per position; the
push-out specimens named in ``connector_strength_source``; the load arrangement; the cycle load;
the slab reinforcement's depth). For what the file does not give:

* **Geometry.** Span 180 in between the support centrelines, the steel and the slab 3 in beyond
  each (the file's overhang; overall 186 in); pin at the left support, roller at the right, both
  on the steel. The slab is a 48 in × 4 in rectangle, no haunch.
* **Steel.** The idealised I-section of d, b_f, t_f, t_w (12WF27: 11.95, 6.497, 0.400,
  0.240 in) with root radius 0 (the file's A = 7.97 in² and I_x = 204.1 in⁴, which include the
  rolled fillets, are 1.2 % and 1.5 % larger). The flanges and the web each get their own
  measured yield strength (``flange_material``, ``web_material``); E = 30 000 ksi (the
  authors'); trilinear with the strain hardening of the Chapman and Viest rules,
  ε_sh = 10 ε_y, E_sh = E/50, and f_u = 60 ksi (not in the file: the minimum tensile strength of
  ASTM A7, the structural steel of the time; it is not reached below the cycle load).
* **Slab.** EN 1992-1-1 concrete law with f_cm = f_c (the measured cylinder strength) and the
  program's defaults for the rest: E_c was not measured (the authors used n = 10, i.e.
  3000 ksi), so E_cm is EC2's 22 (f_cm/10)^0.3 GPa (28.9 GPa at 3600 psi, 28.2 GPa at 3300 psi,
  1.40 and 1.36 × the authors' modulus), tension softening with the crack band; 20 fibre layers.
  Bars: the longitudinal wires of the 6 × 6 in mesh of 1/4 in rods, the file's assumed area
  (0.393 in², eight rods), their centres at mid-depth or at the stated depth below the top face
  (read from ``slab_reinforcement``; the 5/8 in transverse bars do not act along the beam);
  bilinear, E = 200 GPa, f_y = 65 ksi (welded wire fabric, ASTM A185's minimum; not given),
  E_h = 0.01 E.
* **Connection** (:func:`connector_law`, one function for every beam, by connector kind). One
  discrete connector row at each of the file's positions (their distances from the left
  support; the first and last on the support centrelines, the file's assumption for B3–B9),
  ``per_position`` connectors per row. The push-out data of a beam are the specimens its
  ``connector_strength_source`` names (text in brackets, e.g. the rejected P7 and P9, left out):
  one specimen gives its backbone and ultimate; **two specimens** (P1 and P4 for the L-studs)
  give the mean of their two laws, each read as the program reads a measured backbone (linear
  from the origin to its first point, constant beyond its last), at the union of their slips,
  and the mean of their ultimates (:func:`pushout`). Studs (1/2 in L-studs, 1/2 and 3/4 in
  headed studs): ``connectors.stud`` with the tensile strength ``connectors.stud_tension`` —
  an L-stud's shank π d²/4 f_u (f_u the mean of the file's range for its bar stock), a headed
  stud's ACI pull-out with the head diameter of AWS D1.1's standard studs (1 in for a 1/2 in
  stud, 1.25 in for a 3/4 in one; not given) and the beam's f_c. Channels (B5):
  ``connectors.channel``. Non-penetration by node contact (augmented Lagrangian, tolerance
  1e-3 mm). No bond: natural bond was present in the tests (first slip recorded at 10–50 kip),
  not modelled.
* **Load.** The jack load P split into the file's equal loads (two P/2 at 81 and 99 in, or five
  P/5 at 30 … 150 in from the left support) as point loads on the slab, or on the steel for a
  beam whose loads hung from the steel (B4, through web holes of unknown size, not modelled);
  load control from zero to 1.05 × the cycle load in increments of 1 kip. No dead load: the
  construction (shored or not) is not stated and the test's readings are of the jack load from
  zero; below the cycle load the response is nearly linear, so the dead load's state changes
  the increment little.
* **Element.** Quadratic axial field, Gauss–Lobatto 5 points, elements of at most 100 mm.
  Euler–Bernoulli: no shear deformation (see :func:`shear_deflection`: the authors' 0.052 in
  of their 0.324 in at 40 kip).

**Readings** (:func:`readings`, the same for every beam): the deflection is the steel's at
mid-span, read on the model's path at each measured first-loading load; the stiffness is the
least-squares secant K = Σ P w / Σ w² through the origin over the measured points, and the same
of the model's deflections at those loads.

Run ``python -m slipbeam.validation.slutter`` for the table.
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

from slipbeam import units
from slipbeam.validation import connectors
from slipbeam.validation.common import Run, i_beam_and_slab, run
from slipbeam.validation.suite import BeamResult, Comparison, Curve

#: The ten beams, in the file's order.
BEAMS = ("B3-S1", "B4-S1", "B5-S1", "B6-S1", "B7-S1", "B8-S1", "B9-S1", "B10", "B11", "B12")
#: The programme's key in the suite.
PROGRAMME = "slutter"

# ----------------------------------------------------------------------------- units
#: One inch [mm], one kip [N], one psi and one ksi [MPa] (slipbeam.units).
INCH, KIP, PSI, KSI = units.inch, units.kip, units.psi, units.ksi
#: The US units shown beside the SI values of the comparisons.
US_LOAD = ("kip", KIP)
US_LENGTH = ("in", INCH)
US_STIFFNESS = ("kip/in", KIP / INCH)


@dataclass(frozen=True)
class Rule:
    """The uniform modelling rule: every value the data leave open (see the module docstring)."""

    # steel beam
    fillet_r_mm: float = 0.0
    steel_fu_ksi: float = 60.0
    eps_sh_over_eps_y: float = 10.0
    esh_over_e: float = 1.0 / 50.0
    # slab
    concrete_layers: int = 20
    bar_e_mpa: float = 200_000.0
    bar_fy_ksi: float = 65.0
    bar_hardening: float = 0.01
    # shear connection: head diameters of headed studs [in] by shank diameter [in]
    head_diameter_in: tuple[tuple[float, float], ...] = ((0.5, 1.0), (0.75, 1.25))
    contact_tolerance_mm: float = 1e-3
    # load path
    beyond_cycle: float = 0.05
    load_step_kip: float = 1.0
    # element and mesh
    element_length_mm: float = 100.0
    lobatto_points: int = 5
    # the shear deflection reported beside the model (not a part of the model): G = E / 2.6
    e_over_g: float = 2.6


#: The rule of the validation.
RULE = Rule()


@cache
def _data() -> dict[str, Any]:
    text = resources.files("slipbeam.validation").joinpath("data", "slutter1963.json").read_text("utf-8")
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


# ----------------------------------------------------------------------------- geometry, materials
def geometry(beam: str) -> dict[str, float]:
    """Lengths [mm]: ``span`` (support to support), ``a`` (overhang), ``length`` (overall),
    ``mid``, the supports ``x_left``, ``x_right``, the slab ``slab_width``, ``slab_depth`` and the
    steel ``d``, ``bf``, ``tf``, ``tw`` (the same for every beam; ``beam`` is checked)."""
    _beam(beam)
    c = _data()["common"]
    s = c["steel"]
    span, a = c["span_in"] * INCH, c["overhang_in"] * INCH
    return {
        "span": span,
        "a": a,
        "length": span + 2.0 * a,
        "mid": a + span / 2.0,
        "x_left": a,
        "x_right": a + span,
        "slab_width": c["slab"]["width_in"] * INCH,
        "slab_depth": c["slab"]["thickness_in"] * INCH,
        "d": s["d_in"] * INCH,
        "bf": s["bf_in"] * INCH,
        "tf": s["tf_in"] * INCH,
        "tw": s["tw_in"] * INCH,
    }


def steel_section(beam: str) -> dict[str, float]:
    """Area [mm²] and second moment of area [mm⁴] of the idealised I (three plates, no fillets),
    beside the file's (rolled) ``A_file`` and ``I_file``."""
    g, s = geometry(beam), _data()["common"]["steel"]
    d, bf, tf, tw = g["d"], g["bf"], g["tf"], g["tw"]
    hw = d - 2.0 * tf
    return {
        "A": 2.0 * bf * tf + hw * tw,
        "I": (bf * d**3 - (bf - tw) * hw**3) / 12.0,
        "A_file": s["A_in2"] * INCH**2,
        "I_file": s["Ix_in4"] * INCH**4,
    }


def materials(beam: str, rule: Rule = RULE) -> dict[str, float]:
    """The material values of a beam [MPa]: the measured ``fc``, flange ``fy_flange`` and web
    ``fy_web``; the authors' ``Es``; the rule's ``fu``; and ``Ecm``, EC2's secant modulus
    22 000 (f_cm/10)^0.3 at f_cm = f_c (the program's default, computed here for the report)."""
    b = _beam(beam)
    fc = b["fc_psi"] * PSI
    return {
        "fc": fc,
        "Ecm": 22_000.0 * (fc / 10.0) ** 0.3,
        "Es": _data()["common"]["E_steel_authors_ksi"] * KSI,
        "fy_flange": b["flange_fy_ksi"] * KSI,
        "fy_web": b["web_fy_ksi"] * KSI,
        "fu": rule.steel_fu_ksi * KSI,
    }


def rebars(beam: str) -> list[dict[str, float]]:
    """The longitudinal bars of the slab: one layer, ``area`` [mm²] (the file's assumed area)
    and ``from_top`` [mm] (at mid-depth, or at the depth below the top face that
    ``slab_reinforcement`` states)."""
    text = _beam(beam)["slab_reinforcement"]
    hc = geometry(beam)["slab_depth"]
    if "mid-depth" in text:
        depth = hc / 2.0
    else:
        m = re.search(r"([\d.]+)\s*in below slab top", text)
        if m is None:
            raise ValueError(f"cannot read the depth of the bars of {beam}: {text!r}")
        depth = float(m.group(1)) * INCH
    return [{"area": _data()["common"]["slab"]["long_area_in2_assumed"] * INCH**2, "from_top": depth}]


# ----------------------------------------------------------------------------- connection
def stud_ultimate_strengths() -> dict[float, float]:
    """Tensile strength f_u [MPa] of the stud bar stock by shank diameter [in]: the mean of the
    file's range (``common.stud_material``)."""
    out = {}
    for part in _data()["common"]["stud_material"].split(";"):
        d = re.match(r"\s*([\d/]+)\s*in", part)
        fu = re.search(r"ultimate\s*([\d.]+)\s*-\s*([\d.]+)", part)
        if d is None or fu is None:
            raise ValueError(f"cannot read the stud material {part!r}")
        out[_fraction(d.group(1))] = 0.5 * (float(fu.group(1)) + float(fu.group(2))) * KSI
    return out


def connector_kind(connector_type: str) -> tuple[str, float | None]:
    """(kind, shank diameter [in]) of a connector description: ``"channel"`` (diameter None),
    ``"l_stud"`` or ``"headed_stud"``."""
    text = connector_type.lower()
    if "channel" in text:
        return "channel", None
    m = re.match(r"\s*([\d/.]+)\s*in\b", text)
    if m is None:
        raise ValueError(f"cannot read the stud diameter of {connector_type!r}")
    if "l-stud" in text:
        return "l_stud", _fraction(m.group(1))
    if "headed stud" in text:
        return "headed_stud", _fraction(m.group(1))
    raise ValueError(f"unknown connector kind {connector_type!r}")


def specimens(source: str) -> tuple[str, ...]:
    """The push-out specimens a ``connector_strength_source`` names (``P1`` …), text in brackets
    (the rejected specimens) left out, each once, in order."""
    text = re.sub(r"\([^)]*\)", " ", source)
    keys = tuple(dict.fromkeys(re.findall(r"\bP\d+\b", text)))
    if not keys:
        raise ValueError(f"no push-out specimen in {source!r}")
    return keys


def specimen(key: str) -> tuple[float, list[tuple[float, float]]]:
    """The push-out specimen ``key``: (ultimate per connector [N], backbone [(slip mm, force N)])."""
    p = _data()["common"]["pushout_programme"][key]
    if "envelope_slip_in_load_kip" not in p:
        raise ValueError(f"push-out {key} has no backbone in the file (only its ultimate)")
    return p["qu"] * KIP, [(s * INCH, f * KIP) for s, f in p["envelope_slip_in_load_kip"]]


def read_backbone(points: list[tuple[float, float]], s: float) -> float:
    """A measured backbone as the program reads it: linear from the origin to the first point,
    through the points, constant beyond the last."""
    xs = [0.0] + [p[0] for p in points]
    ys = [0.0] + [p[1] for p in points]
    return float(np.interp(s, xs, ys))


def pushout(keys: tuple[str, ...]) -> connectors.PushOut:
    """The push-out data of a connector from its specimens ``keys``: one specimen, its own
    backbone and ultimate; several, at the union of their slips the mean of their laws (each by
    :func:`read_backbone`), and the mean of their ultimates."""
    data = [specimen(k) for k in keys]
    slips = sorted({s for _, pts in data for s, _ in pts})
    points = tuple((s, sum(read_backbone(pts, s) for _, pts in data) / len(data)) for s in slips)
    return connectors.PushOut(ultimate=sum(qu for qu, _ in data) / len(data), points=points)


def connector_law(connector_type: str, source: str, fc: float, rule: Rule = RULE) -> dict[str, Any]:
    """The rule of the connection: the shear and uplift laws of one connector (the
    ``connection`` table's ``shear`` and ``uplift``) from its description ``connector_type``,
    the push-out ``source`` and the slab's f_c [MPa] (used by a headed stud's pull-out only).
    No beam name: beams with the same inputs get the same law."""
    kind, d_in = connector_kind(connector_type)
    p = pushout(specimens(source))
    if kind == "channel":
        return connectors.channel(p)
    assert d_in is not None
    fu = stud_ultimate_strengths()[d_in]
    head = None
    if kind == "headed_stud":
        head = dict(rule.head_diameter_in)[d_in] * INCH
    return connectors.stud(p, connectors.stud_tension(d_in * INCH, fu, fc, head))


def connection(beam: str, rule: Rule = RULE) -> dict[str, Any]:
    """The ``connection`` table of a beam: :func:`connector_law` and the discrete rows."""
    b, g = _beam(beam), geometry(beam)
    c = b["connectors"]
    law = connector_law(c["type"], b["connector_strength_source"], materials(beam, rule)["fc"], rule)
    return {
        **law,
        "studs": {
            "per_row": int(c["per_position"]),
            "positions": [g["a"] + x * INCH for x in c["positions_from_left_support_in"]],
            "placement": "discrete",
        },
    }


# ----------------------------------------------------------------------------- load
def load_points(beam: str) -> dict[str, Any]:
    """The load arrangement read from the file's ``load``: ``x`` [mm, model coordinates] of the
    equal loads, ``share`` (each one's part of P), ``layer`` (``"steel"`` for loads hung from the
    steel, else ``"concrete"``)."""
    text = _beam(beam)["load"]
    n = re.search(r"P/(\d+)", text)
    at = re.search(r"\bat\s+([\d.,\s]+(?:and\s+[\d.]+)?)\s*in\b", text)
    if n is None or at is None:
        raise ValueError(f"cannot read the load of {beam}: {text!r}")
    xs = [float(v) for v in re.findall(r"[\d.]+", at.group(1))]
    if len(xs) != int(n.group(1)):
        raise ValueError(f"{beam}: {len(xs)} load positions for P/{n.group(1)}: {text!r}")
    a = geometry(beam)["a"]
    return {
        "x": [a + x * INCH for x in xs],
        "share": 1.0 / len(xs),
        "layer": "steel" if "hung from steel" in text else "concrete",
    }


def target_load(beam: str, rule: Rule = RULE) -> float:
    """The load control's end [N]: (1 + ``rule.beyond_cycle``) × the cycle load."""
    return (1.0 + rule.beyond_cycle) * _beam(beam)["cycle_load_kip"] * KIP


def spec(beam: str, rule: Rule = RULE) -> dict[str, Any]:
    """The model of one beam as a dict for :meth:`slipbeam.Model.from_dict`."""
    g, m, b = geometry(beam), materials(beam, rule), _beam(beam)

    def steel(fy: float) -> dict[str, Any]:
        return {
            "type": "steel_trilinear",
            "E": m["Es"],
            "fy": fy,
            "eps_sh": rule.eps_sh_over_eps_y * fy / m["Es"],
            "Esh": rule.esh_over_e * m["Es"],
            "fu": m["fu"],
        }

    concrete = {"type": "concrete_ec2", "fcm": m["fc"]}
    bar = {
        "type": "steel_bilinear",
        "E": rule.bar_e_mpa,
        "fy": rule.bar_fy_ksi * KSI,
        "Eh": rule.bar_hardening * rule.bar_e_mpa,
    }
    layers = i_beam_and_slab(
        g,
        rule.fillet_r_mm,
        rule.concrete_layers,
        steel(m["fy_flange"]),
        concrete,
        [{**r, "material": bar} for r in rebars(beam)],
    )
    section = layers["steel"]["section"]
    section["flange_material"] = steel(m["fy_flange"])
    section["web_material"] = steel(m["fy_web"])
    lp = load_points(beam)
    p_end = target_load(beam, rule)
    title = (
        f"Slutter & Driscoll (1963) beam {beam} (12WF27, 48 x 4 in slab, span 180 in): "
        f"f_c = {m['fc']:.1f} MPa (E_cm by EC2), "
        f"flange/web f_y = {m['fy_flange']:.1f}/{m['fy_web']:.1f} MPa, "
        f"{b['connectors']['type']} x {b['connectors']['per_position']} at "
        f"{len(b['connectors']['positions_from_left_support_in'])} positions "
        f"(push-out {'+'.join(specimens(b['connector_strength_source']))}), {b['load']}"
    )
    return {
        "title": title,
        "beam": {"spans": [g["length"]]},
        "layers": layers,
        "connection": connection(beam, rule),
        "contact": {
            "method": "augmented_lagrangian",
            "tolerance": rule.contact_tolerance_mm,
            "points": "nodes",
        },
        "supports": [
            {"x": g["x_left"], "layer": "steel", "type": "pin"},
            {"x": g["x_right"], "layer": "steel", "type": "roller"},
        ],
        "loads": [{"type": "point", "x": x, "layer": lp["layer"], "fy": -lp["share"]} for x in lp["x"]],
        "mesh": {"element_length": rule.element_length_mm},
        "element": {
            "axial": "quadratic",
            "integration": {"rule": "gauss_lobatto", "points": rule.lobatto_points},
        },
        "analysis": {
            "type": "load_control",
            "target": p_end,
            "steps": math.ceil(p_end / (rule.load_step_kip * KIP)),
        },
    }


# ----------------------------------------------------------------------------- measurements, hand values
def measured(beam: str) -> dict[str, Any]:
    """The first-loading points of one beam in SI: ``load`` [N], ``deflection`` [mm] (mid-span),
    and ``cycle_load`` and ``first_slip`` [N] (None if not recorded)."""
    b = _beam(beam)
    pts = [p for p in b["load_deflection_first_loading"] if p["branch"] == "first_loading"]
    first_slip = b["first_slip_kip"]
    return {
        "load": np.array([p["P_total_kip"] * KIP for p in pts]),
        "deflection": np.array([p["defl_cl_in"] * INCH for p in pts]),
        "cycle_load": b["cycle_load_kip"] * KIP,
        "first_slip": None if first_slip is None else first_slip * KIP,
    }


def reading_tolerance(beam: str) -> float:
    """The digitiser's stated deflection uncertainty of a beam's points [mm] (the file's
    ``field_notes``: ±0.005 in, B10–B12 ±0.01 in, B10 ±0.015 in)."""
    note = _data()["field_notes"]["load_deflection_first_loading"]
    m = re.search(r"\+/-([\d.]+) in, \+/-[\d.]+ kip \(B10-B12 \+/-([\d.]+) in, B10 \+/-([\d.]+)", note)
    if m is None:
        raise ValueError(f"cannot read the digitiser's tolerance: {note!r}")
    base, late, b10 = (float(v) * INCH for v in m.groups())
    _beam(beam)
    return b10 if beam == "B10" else late if beam in ("B11", "B12") else base


def secant(load: np.ndarray, deflection: np.ndarray) -> float:
    """Least-squares secant stiffness through the origin [N/mm]: Σ P w / Σ w²."""
    return float(np.dot(load, deflection) / np.dot(deflection, deflection))


def influence(beam: str) -> dict[str, float]:
    """Mid-span deflection per unit jack load of the simply supported span, by hand, for the
    beam's loads (each a share of P at a from the left support): ``bending`` [mm⁻¹·N⁻¹ × EI, i.e.
    mm³] Σ share·a_<(3L² − 4a_<²)/48 with a_< the distance to the nearer support, and ``shear``
    [mm × GA_w per N] Σ share·a_<·L/2/L = Σ share·a_</2."""
    g, lp = geometry(beam), load_points(beam)
    span = g["span"]
    bending = shear = 0.0
    for x in lp["x"]:
        a = min(x - g["x_left"], g["x_right"] - x)
        bending += lp["share"] * a * (3.0 * span**2 - 4.0 * a**2) / 48.0
        shear += lp["share"] * a / 2.0
    return {"bending": bending, "shear": shear}


def shear_deflection(beam: str, load: float, rule: Rule = RULE) -> float:
    """Shear deflection [mm] of the steel web at mid-span under the jack load ``load`` [N], by
    hand: Σ F_i a_i (L − x₀)/L / (G A_w) (a_i ≤ x₀ = L/2), with A_w = (d − 2 t_f) t_w and
    G = E/2.6 — the authors' 0.052 in at 40 kip (two loads) and at 60 kip (five loads). What
    the Euler–Bernoulli model leaves out of the measured deflection (not a part of the model)."""
    g, m = geometry(beam), materials(beam, rule)
    ga = m["Es"] / rule.e_over_g * (g["d"] - 2.0 * g["tf"]) * g["tw"]
    return load * influence(beam)["shear"] / ga


def elastic_bounds(beam: str, rule: Rule = RULE, ec: float | None = None) -> dict[str, float]:
    """The elastic stiffness [N/mm] (jack load over mid-span deflection, bending only) of the
    beam with full interaction (``full``: the transformed section, the concrete at the EC2 law's
    initial modulus 1.05 E_cm, the bars at their E) and with no interaction (``none``: the steel
    and the slab bending apart, the slab at E_cm), by hand; ``ec`` [MPa]: another concrete
    modulus for both (e.g. the authors' E_s/10)."""
    g, m, sec = geometry(beam), materials(beam, rule), steel_section(beam)
    hc, b = g["slab_depth"], g["slab_width"]
    bars = rebars(beam)

    def slab_parts(ec: float) -> list[tuple[float, float, float]]:
        # (EA, E I_own, depth of centroid below the slab top)
        parts = [(ec * b * hc, ec * b * hc**3 / 12.0, hc / 2.0)]
        return parts + [(rule.bar_e_mpa * r["area"], 0.0, r["from_top"]) for r in bars]

    steel_part = (m["Es"] * sec["A"], m["Es"] * sec["I"], hc + g["d"] / 2.0)

    def ei(parts: list[tuple[float, float, float]]) -> float:
        ea = sum(p[0] for p in parts)
        z = sum(p[0] * p[2] for p in parts) / ea
        return sum(p[1] + p[0] * (p[2] - z) ** 2 for p in parts)

    ei_full = ei([*slab_parts(1.05 * m["Ecm"] if ec is None else ec), steel_part])
    ei_none = ei(slab_parts(m["Ecm"] if ec is None else ec)) + steel_part[1]
    f = influence(beam)["bending"]
    return {"full": ei_full / f, "none": ei_none / f}


# ----------------------------------------------------------------------------- readings
def curve(rn: Run, beam: str) -> tuple[np.ndarray, np.ndarray]:
    """(jack load [N], steel mid-span deflection [mm]) along the path, from (0, 0)."""
    r, mid = rn.results, geometry(beam)["mid"]
    w = np.array([r.deflection(mid, s, layer="steel") for s in range(r.n_steps)])
    return np.concatenate([[0.0], r.load_factor]), np.concatenate([[0.0], w])


def readings(rn: Run, beam: str) -> dict[str, Any]:
    """The predictions of a finished run, read the way of the module docstring: ``deflection``
    [mm] at each measured load (nan beyond the path), ``stiffness`` [N/mm], ``first_yield`` [N]
    (the steel's first yield, None below the path's end), ``connectors_leave_first_branch`` [N]
    (the load at which the first connector passes the first point of its law, None if none),
    ``path`` (load, deflection), ``seconds``, ``completed``, ``stopped``."""
    r, m = rn.results, measured(beam)
    load, w = curve(rn, beam)
    w_at = np.interp(m["load"], load, w, right=math.nan)
    ev = next((e for e in r.events if e["kind"] == "steel_yields"), None)
    conn = next((e for e in r.events if e["kind"] == "connectors_yield_in_shear"), None)
    return {
        "deflection": w_at,
        "stiffness": secant(m["load"], w_at),
        "first_yield": None if ev is None else float(ev["load_factor"]),
        "connectors_leave_first_branch": None if conn is None else float(conn["load_factor"]),
        "path": (load, w),
        "seconds": rn.seconds,
        "completed": r.completed,
        "stopped": r.stopped,
    }


def _finite(v: float) -> float | None:
    return float(v) if math.isfinite(v) else None


def _kip(v: float | None) -> str:
    return "—" if v is None else f"{v / KIP:.1f} kip"


def compare_beam(beam: str, rule: Rule = RULE, mesh_check: bool = False) -> BeamResult:
    """One beam by the rule against its test, as a :class:`BeamResult` (``mesh_check``: also
    with elements of half the rule's length, the change of the stiffness in the notes)."""
    m = measured(beam)
    rn = run(beam, spec(beam, rule))
    p = readings(rn, beam)
    comps = [
        Comparison("stiffness", "", secant(m["load"], m["deflection"]), _finite(p["stiffness"]), US_STIFFNESS)
    ]
    for load, w_m, w_p in zip(m["load"], m["deflection"], p["deflection"], strict=True):
        comps.append(
            Comparison("deflection", f"P = {load / KIP:.1f} kip", float(w_m), _finite(w_p), US_LENGTH)
        )
    bounds = elastic_bounds(beam, rule)
    top = int(np.argmax(m["load"]))
    share = shear_deflection(beam, float(m["load"][top]), rule) / float(m["deflection"][top])
    b = _beam(beam)
    notes = [
        f"stiffness by hand: full interaction {bounds['full'] / 1e3:.2f} kN/mm, no interaction "
        f"{bounds['none'] / 1e3:.2f} kN/mm; model/full = {p['stiffness'] / bounds['full']:.3f}",
        f"web shear deflection (not modelled) at {m['load'][top] / KIP:.1f} kip: "
        f"{100.0 * share:.1f} % of the measured deflection",
        f"first slip measured at {_kip(m['first_slip'])}; the model's first connector leaves the first "
        f"branch of its law at {_kip(p['connectors_leave_first_branch'])}; steel first yields at "
        f"{_kip(p['first_yield'])}",
    ]
    if "excluded_by_digitiser" in b:
        notes.append(f"flagged by the digitiser: {b['excluded_by_digitiser']}")
    if mesh_check:
        fine = readings(
            run(f"{beam} fine", spec(beam, replace(rule, element_length_mm=rule.element_length_mm / 2))), beam
        )
        notes.append(
            f"mesh: elements of {rule.element_length_mm / 2:.0f} mm change the stiffness by "
            f"{100.0 * (fine['stiffness'] / p['stiffness'] - 1.0):+.3f} %"
        )
    load, w = p["path"]
    return BeamResult(
        programme=PROGRAMME,
        beam=beam,
        comparisons=comps,
        measured=Curve(m["deflection"], m["load"]),
        predicted=Curve(w, load),
        completed=bool(p["completed"]),
        stopped=str(p["stopped"] or ""),
        seconds=float(p["seconds"]),
        notes=notes,
    )


def suite(quick: bool = False) -> list[BeamResult]:
    """Every beam of the programme by the rule (``quick``: without the mesh check)."""
    return [compare_beam(b, RULE, mesh_check=not quick) for b in BEAMS]


# ----------------------------------------------------------------------------- report
def _stiffness_error(row: BeamResult) -> float:
    e = row.get("stiffness")[0].error
    return math.nan if e is None else 100.0 * e


def _range(values: list[float], fmt: str = "+.1f") -> str:
    return f"{min(values):{fmt}} to {max(values):{fmt}}"


def _first_slip_groups(rows: list[BeamResult]) -> dict[str, list[str]]:
    """The beams by their measured first-slip load: ``early`` (≤ 30 kip), ``late`` (≥ 40 kip),
    ``unknown`` (not recorded)."""
    out: dict[str, list[str]] = {"early": [], "late": [], "unknown": []}
    for r in rows:
        fs = measured(r.beam)["first_slip"]
        key = "unknown" if fs is None else ("early" if fs <= 30.0 * KIP * (1 + 1e-9) else "late")
        out[key].append(r.beam)
    return out


def _with_shear_error(row: BeamResult) -> float:
    """The stiffness error [%] with the hand shear deflection added to the model's flexibility."""
    c = row.get("stiffness")[0]
    if c.predicted is None:
        return math.nan
    k_s = 1.0 / (1.0 / c.predicted + shear_deflection(row.beam, 1.0))
    return 100.0 * (k_s - c.measured) / c.measured


def discussion(rows: list[BeamResult]) -> str:
    """What limits the agreement, in Markdown, with the numbers of ``rows``."""
    by = {r.beam: r for r in rows}
    err = {r.beam: _stiffness_error(r) for r in rows if math.isfinite(_stiffness_error(r))}
    shear_err = {b: _with_shear_error(by[b]) for b in err}
    out: list[str] = []
    if not err:
        return "No beam of the programme reached its measured loads."
    mae = float(np.mean(np.abs(list(err.values()))))
    worst = max(err, key=lambda b: abs(err[b]))
    out.append(
        f"**Stiffness.** The model's least-squares secant over the first-loading points is "
        f"{_range(list(err.values()))} % off the measured one (mean absolute error {mae:.1f} %, worst "
        f"{worst} {err[worst]:+.1f} %): " + ", ".join(f"{b} {v:+.1f} %" for b, v in err.items()) + ". "
        f"The model is stiffer than the test for {sum(v > 0 for v in err.values())} of {len(err)} beams."
    )
    shares = []
    for r in rows:
        m = measured(r.beam)
        top = int(np.argmax(m["load"]))
        shares.append(100.0 * shear_deflection(r.beam, float(m["load"][top])) / float(m["deflection"][top]))
    out.append(
        f"**Shear deformation** (left out of the model, in the measurements). The Euler–Bernoulli "
        f"model has no shear deformation; the web's shear deflection by hand (A_w = (d − 2t_f) t_w, "
        f"G = E/2.6, which gives the authors' 0.052 in at the cycle load) is "
        f"{_range(shares, '.1f')} % of the measured deflection at the cycle load. Added by hand to "
        f"the model's flexibility (not a part of the rule, not in the curves), it turns the "
        f"stiffness errors into {_range(list(shear_err.values()))} % (mean absolute "
        f"{float(np.mean(np.abs(list(shear_err.values())))):.1f} %)."
    )
    groups = _first_slip_groups(rows)
    early = [b for b in groups["early"] if b in err]
    late = [b for b in groups["late"] if b in err]
    if early and late:
        text = (
            "**Natural bond** (not modelled). The bond between slab and flange was not broken "
            "before the tests; the file gives the load at which slip was first recorded. The error "
            "follows it: the beams whose first slip came at 30 kip or earlier ("
            + ", ".join(f"{b} at {measured(b)['first_slip'] / KIP:.0f} kip" for b in early)
            + f") are predicted {_range([err[b] for b in early])} % too stiff "
            f"({_range([shear_err[b] for b in early])} % with the shear deflection), those whose "
            f"first slip came at 40 kip or later ({', '.join(late)}) {_range([err[b] for b in late])} % "
            f"({_range([shear_err[b] for b in late])} % with the shear deflection)."
        )
        if max(shear_err[b] for b in late) < min(shear_err[b] for b in early):
            text += (
                " With the shear deflection counted, the beams that kept their bond longest are "
                "stiffer than the model, which follows the push-out law from the first load, and "
                "those that lost it early are nearer to it."
            )
        k10, k11 = (
            (by[b].get("stiffness")[0] for b in ("B10", "B11"))
            if "B10" in by and "B11" in by
            else (None, None)
        )
        if k10 is not None and k11 is not None and k11.predicted is not None:
            text += (
                f" Nominally equal beams differ as much: B10 and B11 (the same layout, connectors "
                f"and materials in the file) have measured secants {k10.measured / US_STIFFNESS[1]:.0f} "
                f"and {k11.measured / US_STIFFNESS[1]:.0f} kip/in, first slip at "
                f"{_kip(measured('B10')['first_slip'])} and {_kip(measured('B11')['first_slip'])}; the "
                f"model, which cannot tell them apart, gives both {k11.predicted / US_STIFFNESS[1]:.0f} "
                f"kip/in."
            )
        out.append(text)
    ratios = {}
    for r in rows:
        k = r.get("stiffness")[0].predicted
        if k is not None:
            ratios[r.beam] = k / elastic_bounds(r.beam)["full"]
    if ratios:
        low = min(ratios, key=lambda b: ratios[b])
        n10 = [
            100.0
            * (elastic_bounds(b, ec=materials(b)["Es"] / 10.0)["full"] / elastic_bounds(b)["full"] - 1.0)
            for b in ratios
        ]
        p14 = pushout(("P1", "P4")).points[0]
        out.append(
            f"**Partial interaction and the concrete's modulus.** The model's stiffness is "
            f"{_range(list(ratios.values()), '.3f')} × that of full interaction by hand (the transformed "
            f"section, concrete at 1.05 E_cm), lowest for {low} "
            f"({_beam(low)['connectors']['type']}). The push-out laws start stiff (the L-studs' mean "
            f"backbone at {p14[1] / p14[0] / 1e3:.0f} kN/mm per stud up to {p14[0] * 1e3:.0f} µm of "
            f"slip), and the model's connectors leave their first point well below the cycle load "
            f"(the notes give the load per beam; for B9 at the first increment: its P3 backbone's "
            f"first segment is less steep than its second, read as measured, i.e. plastic from the "
            f"first load). E_c was not measured: the rule takes EC2's E_cm from "
            f"f_c, about 1.4 × the authors' E_s/10; with E_s/10 the full-interaction stiffness would "
            f"be {_range([-v for v in n10], '.1f')} % lower, an uncertainty of that size on its own. "
            f"The authors' own "
            f"full-interaction deflection at 40 kip with n = 10, 0.324 in with shear (the file's "
            f"`authors_full_interaction_defl`), is larger than B3's measured "
            f"{measured('B3-S1')['deflection'][-1] / INCH:.3f} in: a stiffer concrete than n = 10, or "
            f"the bond, or both."
        )
    flagged = [b for b in ("B4-S1", "B8-S1") if b in err]
    if flagged:
        out.append(
            "**Flagged beams.** "
            + "; ".join(f"{b}, {_beam(b)['excluded_by_digitiser']}: {err[b]:+.1f} %" for b in flagged)
            + ". B4's loads hung from the steel through web holes of unstated size, not modelled "
            "(the holes would soften the steel's shear and bending stiffness); its first slip is not "
            "recorded. B8's secant rests on two digitised points."
        )
    low_err = [r.get("deflection")[0].error for r in rows]
    top_err = [r.get("deflection")[-1].error for r in rows]
    lo = [100.0 * e for e in low_err if e is not None]
    hi = [100.0 * e for e in top_err if e is not None]
    tol = [100.0 * reading_tolerance(r.beam) / float(measured(r.beam)["deflection"].max()) for r in rows]
    if lo and hi:
        out.append(
            f"**Digitisation.** The points were read off the reports' figures to ±0.005 in (B10–B12 "
            f"±0.01 in, B10 ±0.015 in) and ±0.2–0.3 kip: {_range(tol, '.1f')} % of the deflection at "
            f"the cycle load but up to the whole of the smallest readings. The deflection errors at "
            f"the lowest measured load ({_range(lo)} %) scatter much more than at the cycle load "
            f"({_range(hi)} %): there the reading and the bond dominate (B10's first point, 0.0104 in "
            f"at 4.9 kip, lies far off the line of its others). The least-squares secant weights the "
            f"large deflections most."
        )
    yields = [n for r in rows for n in r.notes if "steel first yields at" in n]
    no_yield = bool(yields) and all(n.endswith("steel first yields at —") for n in yields)
    out.append(
        "**No ultimate loads, no slips.** The digitisation holds neither (the file's caveats), so "
        "this programme checks the elastic partial-interaction stiffness and the start of the "
        "connector laws only. The construction (shored or not) is not stated and the dead load is "
        "not modelled."
        + (" The steel does not yield below the rule's end load in any model." if no_yield else "")
    )
    return "\n\n".join(out)


def table(rows: list[BeamResult]) -> str:
    """The comparison as a Markdown table (US units beside SI)."""
    lines = [
        "| beam | K test [kip/in] | K model | err % | w test at P_max [in] | w model | err % "
        "| shear defl. % |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for r in rows:
        k = r.get("stiffness")[0]
        d = r.get("deflection")[-1]
        m = measured(r.beam)
        share = 100.0 * shear_deflection(r.beam, float(m["load"][-1])) / float(m["deflection"][-1])
        kp = "—" if k.predicted is None else f"{k.predicted / US_STIFFNESS[1]:.0f}"
        dp = "—" if d.predicted is None else f"{d.predicted / INCH:.4f}"
        ke = "—" if k.error is None else f"{100 * k.error:+.1f}"
        de = "—" if d.error is None else f"{100 * d.error:+.1f}"
        lines.append(
            f"| {r.beam} | {k.measured / US_STIFFNESS[1]:.0f} | {kp} | {ke} "
            f"| {d.measured / INCH:.4f} ({d.level}) | {dp} | {de} | {share:.1f} |"
        )
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> None:
    """Runs the programme and prints the table and the discussion."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0] if __doc__ else None)
    parser.add_argument("--quick", action="store_true", help="leave out the mesh check")
    parser.add_argument("--rule", action="store_true", help="print the rule's values")
    args = parser.parse_args(argv)
    if args.rule:
        for key, value in asdict(RULE).items():
            print(f"{key} = {value}")
    t0 = time.perf_counter()
    rows = suite(quick=args.quick)
    print("Slutter & Driscoll (1963): predicted against measured")
    print(table(rows))
    print()
    for r in rows:
        print(f"{r.beam}: " + "; ".join(r.notes))
    print()
    print(discussion(rows))
    print(f"\n{len(rows)} beams in {time.perf_counter() - t0:.1f} s")


if __name__ == "__main__":
    main()
