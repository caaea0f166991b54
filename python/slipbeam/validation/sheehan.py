"""Sheehan, Dai & Lam (2018): the 11.2 m asymmetric composite beam on profiled steel decking with a
low degree of shear connection (η = 0.33) of the RFCS project DISCCO, under a simulated uniform
load: mid-span deflection and end slip at seven load levels.

Data: ``data/sheehan2018.json`` (a verbatim copy of ``shared/data/experiments/sheehan2018.json``,
the public digitisation of Sheehan et al., JCSR 141 (2018) 251–261, Tables 1–2). The file is in
SI (mm, kN, MPa, kN/m²); it is read here in N, mm, MPa. Its caveats: the deck and the steel
section are asymmetric/profiled, the loading was cycled at each level, the concrete strength is a
cube strength, and the geometry is as summarised by the digitiser's source code, not re-read from
the paper.

**The rule** (:class:`Rule`, :func:`spec`) was fixed before any comparison with the test. The
values the file gives are used as they are (span, plates and their yield strengths, slab width,
depths, cube strength, the A193 mesh, the stud diameter, spacing, stiffness and resistance); for
what it does not give:

* **Geometry.** Simply supported over the 11.2 m span on the steel, pin at the left end, roller
  at the right; the steel and the slab end at the supports (no overhang: not given). The steel is
  the three plates of the file as one ``fibres`` section, each plate in its own material (top
  flange 180 × 10 and web 425 × 10 with f_y = 440 MPa, bottom flange 180 × 15 with 400 MPa): 4
  fibre layers per flange, 16 in the web, the reference axis at mid-depth (225 mm below the
  interface); no welds, no residual stresses.
* **Steel.** E = 210 GPa (EN 1993-1-1 §3.2.6), trilinear with the Chapman rule's hardening
  (ε_sh = 10 ε_y, E_sh = E/50) to f_u = 1.2 f_y (not measured: between EN 1993-1-1 §3.2.2's least
  ductility ratio 1.10 and S355's nominal 490/355 = 1.38), constant beyond.
* **Slab.** A ``deck_slab`` 2800 wide and 150 deep on 80 mm ribs *transverse* to the beam (one
  stud per rib across the beam: the sheeting spans between the beams), so the concrete below the
  top of the sheeting is not counted (AISC 360-22 §I3.2c.2) and the slab's fibres are the 70 mm
  topping in 20 layers; the sheeting is not counted. Concrete: the cube strength of the file is a
  measured (mean) strength; the mean cylinder strength is taken by EN 1992-1-1 Table 3.1's
  cylinder/cube ratio of the class whose cube strength it is (C20/25: 20/25 = 0.8), f_cm =
  0.8 × 25 = 20 MPa; the EN 1992-1-1 law of the program at that f_cm (E_cm = 22 (f_cm/10)^0.3 GPa =
  27.1 GPa, tension softening, the crack band). The A193 mesh (193 mm²/m, 7 mm wires) as one bar
  layer of 193 × 2.8 = 540.4 mm² at 25 mm cover + half a wire (28.5 mm below the top), B500:
  bilinear, E = 200 GPa, f_y = 500 MPa, E_h = 0.01 E.
* **Connection.** One 19 mm stud per rib at the file's 300 mm: ⌊11 200/300⌋ = 37 studs centred
  on the span (the first and the last 200 mm from the supports; the rib positions are not given),
  each a discrete connector. Per stud the suite's stud law
  (:func:`slipbeam.validation.connectors.stud`) from the programme's push-out values: the
  resistance 68 kN and the stiffness 70 kN/mm (DISCCO) → elastic–plastic; uplift
  ``tension_plastic`` with the stud's tensile strength by :func:`connectors.stud_tension`
  (ACI pull-out of a head of 32 mm, EN ISO 13918's for 19 mm studs, in the slab's f_cm), and
  non-penetration by contact at the nodes. The 68 kN is the resistance in the deck (the decking
  reduction is in it): no further k_t.
* **Construction: unshored** (not stated; the usual practice for long-span beams on decking; the
  readings are of the applied load only, from zero, either way). Stage 1, the dead load on the
  bare steel: the steel's area 8750 mm² × 77 kN/m³ and the wet slab 25 kN/m³ (EN 1991-1-1
  Table A.1, 24 + 1 for fresh concrete) × 2800 × (150 − 80/2) mm (the ribs taken as half
  concrete: the sheeting's profile is not given; its own weight is left out). Stage 2 joins the
  slab and the connection stress-free on the deflected steel and applies the test load.
* **Load.** The file's eight evenly spaced points: eight equal point loads on the slab at the
  middle of eight equal lengths, x_i = (i − ½) L/8 (they give the uniform load's mid-span
  moment w L²/8 exactly), under displacement control of the slab at mid-span to 1.1 × the
  largest measured deflection (215 mm) beyond the hand value of the dead-load deflection, in 1 mm
  steps, Crisfield's line search, the run ending when the load has dropped 10 % from its peak.
  The load level q [kN/m²] is the total load W = q × 2.8 m × 11.2 m.
* **Element.** Quadratic axial field, Gauss–Lobatto 5 points, elements of at most 100 mm.
  Euler–Bernoulli: no shear deformation (:func:`shear_deflection`).

**Readings** (:func:`readings`): the deflection is the steel's at mid-span and the end slip the
slip at the slab end (x = 0, over the support; LVDT-11), both from the end of the dead load (the
test measured the applied load only), read on the rising branch of the load at each level. The
comparison uses the file's **cumulative** rows: the total deflection and slip from the start of the
test at the peak of each level's cycle, which lie on the envelope of the cyclic test, the path a
monotonic model follows. (The ``cycle_max`` rows count from the start of each cycle, after the
residual set of the cycles before: each cumulative slip is the cycle's maximum plus the residual
slips of the earlier cycles, to 0.02 mm; the two rows agree at the first level only.)

* stiffness: the secant W/w at the first level (3 kN/m²), the only point not preceded by a load
  cycle, and the model's at that load;
* deflection and end slip at each of the seven levels;
* ultimate: the test failed in the cycle of 18 kN/m² (the file's ``is_failure_cycle``), with a
  cumulative deflection of 215 mm (span/52) and an end slip of 19 mm: 18 kN/m² is the largest load
  the beam carried, a measured ultimate in the sense of the highest level reached, not the peak
  of a load–deflection curve (the higher load it might have carried is not known). Against it the
  model's largest load up to that deflection.

Run ``python -m slipbeam.validation.sheehan`` for the table (``--full`` adds the mesh check and the
propped alternative).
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

from slipbeam.validation import connectors
from slipbeam.validation import suite as suite_
from slipbeam.validation.common import Run, run

#: The one beam of the programme.
BEAM = "DISCCO-11.2m"
#: The beams of the programme (the suite's interface).
BEAMS = (BEAM,)
#: The readings compared: the file's cumulative rows (module docstring).
ROWS = ("slip_cumulative_mm", "defl_cumulative_mm")


@dataclass(frozen=True)
class Rule:
    """The uniform modelling rule: every value the data leave open (see the module docstring)."""

    # geometry and loading
    steel_unit_weight_n_mm3: float = 77e-6
    wet_concrete_unit_weight_n_mm3: float = 25e-6
    rib_concrete_fraction: float = 0.5
    load_points: int = 8
    construction: str = "unshored"
    # steel beam
    steel_e_mpa: float = 210_000.0
    eps_sh_over_eps_y: float = 10.0
    esh_over_e: float = 1.0 / 50.0
    fu_over_fy: float = 1.2
    flange_layers: int = 4
    web_layers: int = 16
    # slab
    cylinder_over_cube: float = 20.0 / 25.0
    concrete_layers: int = 20
    mesh_area_per_m_mm2: float = 193.0
    mesh_wire_mm: float = 7.0
    mesh_cover_mm: float = 25.0
    bar_e_mpa: float = 200_000.0
    bar_fy_mpa: float = 500.0
    bar_hardening: float = 0.01
    # shear connection
    stud_fu_mpa: float = 450.0
    stud_head_mm: float = 32.0
    contact: bool = True
    # element, mesh and path
    element_length_mm: float = 100.0
    lobatto_points: int = 5
    beyond_factor: float = 1.1
    step_mm: float = 1.0
    stop_at_load_drop: float = 0.1
    line_search: bool = True


#: The rule of the validation.
RULE = Rule()


@cache
def _data() -> dict[str, Any]:
    text = resources.files("slipbeam.validation").joinpath("data", "sheehan2018.json").read_text("utf-8")
    data: dict[str, Any] = json.loads(text)
    return data


def _common() -> dict[str, Any]:
    c: dict[str, Any] = _data()["common"]
    return c


def _plate(text: str) -> tuple[float, float]:
    """(width, thickness) [mm] of a plate written "180 x 10"."""
    b, _, t = text.partition("x")
    return float(b), float(t)


def geometry() -> dict[str, float]:
    """Lengths [mm]: ``span``, ``mid``, the plates ``bt``, ``tt`` (top flange), ``hw``, ``tw``
    (web), ``bb``, ``tb`` (bottom flange), the steel ``d``, the slab ``width``, ``depth``,
    ``rib_depth``, ``topping`` and the stud ``spacing``."""
    c = _common()
    s, sl = c["steel"], c["slab"]
    bt, tt = _plate(s["top_flange_mm"])
    hw, tw = _plate(s["web_mm"])
    bb, tb = _plate(s["bottom_flange_mm"])
    spacing = float(c["studs"]["layout"].split("at")[1].split("mm")[0])
    return {
        "span": float(c["span_mm"]),
        "mid": float(c["span_mm"]) / 2.0,
        "bt": bt,
        "tt": tt,
        "hw": hw,
        "tw": tw,
        "bb": bb,
        "tb": tb,
        "d": tt + hw + tb,
        "width": float(sl["width_mm"]),
        "depth": float(sl["total_depth_mm"]),
        "rib_depth": float(sl["deck_rib_depth_mm"]),
        "topping": float(sl["topping_mm"]),
        "spacing": spacing,
    }


def steel_section() -> dict[str, float]:
    """Area [mm²], the centroid's height above the bottom [mm] and I about it [mm⁴] of the three
    plates, by hand, beside the file's DISCCO ``As`` and ``Is``."""
    g = geometry()
    parts = [
        (g["bb"] * g["tb"], g["tb"] / 2.0, g["bb"] * g["tb"] ** 3 / 12.0),
        (g["tw"] * g["hw"], g["tb"] + g["hw"] / 2.0, g["tw"] * g["hw"] ** 3 / 12.0),
        (g["bt"] * g["tt"], g["d"] - g["tt"] / 2.0, g["bt"] * g["tt"] ** 3 / 12.0),
    ]
    a = sum(p[0] for p in parts)
    z = sum(p[0] * p[1] for p in parts) / a
    i = sum(p[2] + p[0] * (p[1] - z) ** 2 for p in parts)
    props = _common()["DISCCO_props"]
    return {"A": a, "z": z, "I": i, "A_file": float(props["As_mm2"]), "I_file": float(props["Is_mm4"])}


def materials(rule: Rule = RULE) -> dict[str, float]:
    """The material values [MPa]: ``fy_10``, ``fy_15`` (the plates' yield strengths of the file),
    ``fcu`` (the cube strength), ``fcm`` (the mean cylinder strength of the rule), ``Es``."""
    s, sl = _common()["steel"], _common()["slab"]
    fcu = float(sl["concrete_cube_MPa"])
    return {
        "fy_10": float(s["fy_10mm_plate_MPa"]),
        "fy_15": float(s["fy_15mm_plate_MPa"]),
        "fcu": fcu,
        "fcm": rule.cylinder_over_cube * fcu,
        "Es": rule.steel_e_mpa,
    }


def plate_fy(t: float) -> float:
    """The yield strength [MPa] of a plate of thickness ``t`` [mm] by the file (10 or 15 mm)."""
    m = materials()
    if t == 10.0:
        return m["fy_10"]
    if t == 15.0:
        return m["fy_15"]
    raise ValueError(f"the file gives f_y for 10 and 15 mm plates only, got {t} mm")


def steel_law(fy: float, rule: Rule = RULE) -> dict[str, Any]:
    """The trilinear law of a plate of yield strength ``fy`` [MPa] by the rule."""
    e = rule.steel_e_mpa
    return {
        "type": "steel_trilinear",
        "E": e,
        "fy": fy,
        "eps_sh": rule.eps_sh_over_eps_y * fy / e,
        "Esh": rule.esh_over_e * e,
        "fu": rule.fu_over_fy * fy,
    }


def steel_fibres(rule: Rule = RULE) -> list[dict[str, Any]]:
    """The fibres of the three plates, heights from mid-depth of the steel (y up), each plate in
    equal layers (``rule.flange_layers`` per flange, ``rule.web_layers`` in the web)."""
    g = geometry()
    half = g["d"] / 2.0
    plates = [  # (width, thickness, bottom face above the underside, layers)
        (g["bb"], g["tb"], 0.0, rule.flange_layers),
        (g["tw"], g["hw"], g["tb"], rule.web_layers),
        (g["bt"], g["tt"], g["tb"] + g["hw"], rule.flange_layers),
    ]
    out = []
    for b, t, z0, n in plates:
        law = steel_law(plate_fy(min(b, t)), rule)
        dt = t / n
        out += [{"y": z0 + dt * (k + 0.5) - half, "area": b * dt, "material": law} for k in range(n)]
    return out


def mesh_area(rule: Rule = RULE) -> float:
    """Area of the slab's A193 mesh across the width [mm²]."""
    return rule.mesh_area_per_m_mm2 * geometry()["width"] / 1000.0


def stud_positions() -> list[float]:
    """x of the studs [mm]: ⌊L/s⌋ at the spacing s, centred on the span."""
    g = geometry()
    n = math.floor(g["span"] / g["spacing"] + 1e-9)
    return [g["mid"] + (i - (n - 1) / 2.0) * g["spacing"] for i in range(n)]


def connector(rule: Rule = RULE) -> dict[str, Any]:
    """The shear and uplift laws of one stud by the suite's stud rule."""
    st = _common()["studs"]
    push = connectors.PushOut(ultimate=st["resistance_kN"] * 1e3, stiffness=st["k_kN_per_mm_DISCCO"] * 1e3)
    d = float(st["diameter_mm"])
    return connectors.stud(
        push, connectors.stud_tension(d, rule.stud_fu_mpa, materials(rule)["fcm"], rule.stud_head_mm)
    )


def dead_load(rule: Rule = RULE) -> dict[str, float]:
    """Dead load per unit length [N/mm]: ``steel`` (A × γ_s) and ``slab`` (the wet slab:
    γ_c × width × (depth − (1 − fraction) × rib depth))."""
    g = geometry()
    concrete_depth = g["depth"] - (1.0 - rule.rib_concrete_fraction) * g["rib_depth"]
    return {
        "steel": rule.steel_unit_weight_n_mm3 * steel_section()["A"],
        "slab": rule.wet_concrete_unit_weight_n_mm3 * g["width"] * concrete_depth,
    }


def dead_deflection_by_hand(rule: Rule = RULE) -> float:
    """Mid-span deflection [mm] of the bare steel under the whole dead load, 5 q L⁴/(384 E I)."""
    q = sum(dead_load(rule).values())
    return 5.0 * q * geometry()["span"] ** 4 / (384.0 * rule.steel_e_mpa * steel_section()["I"])


def point_load_deflection(load: float, ei: float, n: int = RULE.load_points) -> float:
    """Mid-span deflection [mm] of a simply supported beam of bending stiffness ``ei`` [N mm²]
    under ``n`` equal point loads summing to ``load`` [N] at x_i = (i − ½) L/n: each load P at a
    from the nearer support deflects the middle by P a (3 L² − 4 a²)/(48 E I)."""
    span = geometry()["span"]
    total = 0.0
    for i in range(n):
        a = (i + 0.5) * span / n
        a = min(a, span - a)
        total += load / n * a * (3.0 * span**2 - 4.0 * a**2) / (48.0 * ei)
    return total


def composite_ei(rule: Rule = RULE) -> float:
    """E I [N mm²] of the fully connected, uncracked section by hand: the steel's three plates,
    the 70 mm topping at E_cm = 22 000 (f_cm/10)^0.3 (EN 1992-1-1 Table 3.1) and the mesh, about
    their elastic centroid (Σ E (I + A d²))."""
    g, m = geometry(), materials(rule)
    sec = steel_section()
    e_c = 22_000.0 * (m["fcm"] / 10.0) ** 0.3
    hc = g["depth"] - g["rib_depth"]
    top = g["d"] + g["rib_depth"]  # the topping's underside above the steel's underside
    parts = [  # (E, A, own I, centroid above the steel's underside)
        (rule.steel_e_mpa, sec["A"], sec["I"], sec["z"]),
        (e_c, g["width"] * hc, g["width"] * hc**3 / 12.0, top + hc / 2.0),
        (
            rule.bar_e_mpa,
            mesh_area(rule),
            0.0,
            g["d"] + g["depth"] - rule.mesh_cover_mm - rule.mesh_wire_mm / 2.0,
        ),
    ]
    ea = sum(e * a for e, a, _, _ in parts)
    z = sum(e * a * y for e, a, _, y in parts) / ea
    return sum(e * (i + a * (y - z) ** 2) for e, a, i, y in parts)


def shear_deflection(load: float, rule: Rule = RULE) -> float:
    """Mid-span shear deflection [mm] of the steel web under a uniform total load ``load`` [N],
    W L/(8 G A_w), G = E/2.6, A_w = d t_w: what an Euler–Bernoulli model leaves out (not a part
    of the rule)."""
    g = geometry()
    return load * g["span"] / (8.0 * rule.steel_e_mpa / 2.6 * g["d"] * g["tw"])


def total_load(level_kn_m2: float) -> float:
    """The total test load W [N] of a load level q [kN/m²]: q × tributary width × span."""
    g = geometry()
    return level_kn_m2 * 1e-3 * g["width"] * g["span"]


def measured() -> dict[str, Any]:
    """The test results in SI: ``levels`` [kN/m²], ``load`` [N] (:func:`total_load`),
    ``deflection`` and ``slip`` [mm] (the cumulative rows), ``deflection_cycle`` and
    ``slip_cycle`` [mm] (the cycle-max rows, not compared), ``slip_residual`` [mm], ``failure``
    (the flags of the failure cycle), ``ultimate`` [N] (the failure cycle's load) and
    ``failure_deflection`` [mm] (its cumulative deflection)."""
    rows = _data()["beams"][BEAM]["measured"]
    failure = np.array([str(r["is_failure_cycle"]) == "True" for r in rows])
    levels = np.array([float(r["load_kn_per_m2"]) for r in rows])
    out: dict[str, Any] = {
        "levels": levels,
        "load": np.array([total_load(q) for q in levels]),
        "deflection": np.array([float(r["defl_cumulative_mm"]) for r in rows]),
        "slip": np.array([float(r["slip_cumulative_mm"]) for r in rows]),
        "deflection_cycle": np.array([float(r["defl_cycle_max_mm"]) for r in rows]),
        "slip_cycle": np.array([float(r["slip_cycle_max_mm"]) for r in rows]),
        "slip_residual": np.array([float(r["slip_residual_mm"]) for r in rows]),
        "failure": failure,
    }
    k = int(np.flatnonzero(failure)[0])
    out["ultimate"] = float(out["load"][k])
    out["failure_deflection"] = float(out["deflection"][k])
    return out


def target(rule: Rule = RULE) -> float:
    """Total mid-span deflection [mm] of the slab the test load is taken to: ``beyond_factor`` ×
    the largest measured deflection, plus the hand dead-load deflection of the bare steel (for the
    propped alternative a margin over its smaller composite one)."""
    return rule.beyond_factor * float(measured()["deflection"].max()) + dead_deflection_by_hand(rule)


def spec(rule: Rule = RULE) -> dict[str, Any]:
    """The model of the beam as a dict for :meth:`slipbeam.Model.from_dict`."""
    if rule.construction not in ("unshored", "propped"):
        raise ValueError(f"unknown construction {rule.construction!r}: expected unshored or propped")
    g, m = geometry(), materials(rule)
    span, mid = g["span"], g["mid"]
    concrete = {"type": "concrete_ec2", "fcm": m["fcm"]}
    bar = {
        "type": "steel_bilinear",
        "E": rule.bar_e_mpa,
        "fy": rule.bar_fy_mpa,
        "Eh": rule.bar_hardening * rule.bar_e_mpa,
    }
    slab = {
        "type": "deck_slab",
        "width": g["width"],
        "depth": g["depth"],
        "rib_depth": g["rib_depth"],
        "ribs": "transverse",
        "layers": rule.concrete_layers,
        "material": concrete,
        "rebars": [
            {
                "area": mesh_area(rule),
                "from_top": rule.mesh_cover_mm + rule.mesh_wire_mm / 2.0,
                "material": bar,
            }
        ],
    }
    n = rule.load_points
    points = [
        {"type": "point", "x": (i + 0.5) * span / n, "layer": "concrete", "fy": -1.0 / n} for i in range(n)
    ]
    q = dead_load(rule)
    dead = [
        {"type": "uniform", "layer": "steel", "qy": -q["steel"]},
        {"type": "uniform", "layer": "concrete", "qy": -q["slab"]},
    ]
    w_target = target(rule)
    analysis = {
        "type": "displacement_control",
        "control": {"x": mid, "layer": "concrete", "dof": "v"},
        "target": -w_target,
        "steps": math.ceil(w_target / rule.step_mm),
        "newton": {"stop_at_load_drop": rule.stop_at_load_drop, "line_search": rule.line_search},
    }
    st = _common()["studs"]
    title = (
        f"Sheehan, Dai & Lam (2018) {BEAM}, {rule.construction}: plates f_y = {m['fy_10']:.0f} / "
        f"{m['fy_15']:.0f} MPa, cube {m['fcu']:.0f} MPa → f_cm = {m['fcm']:.0f} MPa, "
        f"{len(stud_positions())} studs d = {st['diameter_mm']} mm (k = {st['k_kN_per_mm_DISCCO']} kN/mm, "
        f"D_u = {st['resistance_kN']} kN), slab on transverse 80 mm ribs"
    )
    model: dict[str, Any] = {
        "title": title,
        "beam": {"spans": [span]},
        "layers": {
            "steel": {"h": g["d"] / 2.0, "section": {"type": "fibres", "fibres": steel_fibres(rule)}},
            "concrete": {"section": slab},
        },
        "connection": {
            **connector(rule),
            "studs": {"per_row": 1, "positions": stud_positions(), "placement": "discrete"},
        },
        "supports": [
            {"x": 0.0, "layer": "steel", "type": "pin"},
            {"x": span, "layer": "steel", "type": "roller"},
        ],
        "mesh": {"element_length": rule.element_length_mm},
        "element": {
            "axial": "quadratic",
            "integration": {"rule": "gauss_lobatto", "points": rule.lobatto_points},
        },
    }
    if rule.contact:
        model["contact"] = {"method": "augmented_lagrangian", "tolerance": 1e-3, "points": "nodes"}
    if rule.construction == "unshored":
        model["stages"] = [
            {"name": "steel and wet concrete", "loads": dead},
            {"name": "composite", "activate": ["slab", "connection"], "loads": points, "analysis": analysis},
        ]
    else:
        model["loads"] = points + [{**load, "constant": True} for load in dead]
        model["analysis"] = analysis
    return model


def curve(rn: Run) -> dict[str, np.ndarray]:
    """Along the test load's path, from the end of the dead load: ``load`` [N] (from 0),
    ``deflection`` [mm] (the steel's at mid-span, minus its value at the end of the dead load)
    and ``slip`` [mm] (|slip| at the slab end x = 0, likewise)."""
    r, mid = rn.results, geometry()["mid"]
    first = r.stage_end(0) if rn.spec.get("stages") else 0
    w = np.array([r.deflection(mid, s, layer="steel") for s in range(first, r.n_steps)])
    s = np.array([r.node_values("slip", k)[0] for k in range(first, r.n_steps)])
    if rn.spec.get("stages"):
        load = np.concatenate([[0.0], r.load_factor[first + 1 :]])
    else:
        # the constant dead load is the state of step 0 (λ = 0); the steps after carry λ
        load = r.load_factor[first:].copy()
    return {"load": load, "deflection": w - w[0], "slip": np.abs(s - s[0])}


def _rising(load: np.ndarray, value: np.ndarray, at: np.ndarray) -> np.ndarray:
    """``value`` where the rising branch of ``load`` (to its peak) reaches each of ``at``; NaN
    beyond the peak."""
    k = int(np.argmax(load))
    lam = np.maximum.accumulate(load[: k + 1])
    return np.interp(at, lam, value[: k + 1], right=math.nan)


def readings(rn: Run) -> dict[str, Any]:
    """The predictions of a finished run: ``deflection`` and ``slip`` [mm] at the measured
    levels' loads (NaN past the model's peak), ``stiffness`` [N/mm] (W/w at the first level),
    ``ultimate`` [N] (the largest load up to the measured failure deflection), ``peak`` [N] and
    ``peak_deflection`` [mm] (of the whole path), ``first_yield`` [N] (the test load at the first
    ``steel_yields`` event after the dead load, None if none), ``connectors_yield`` [N] (the
    first ``connectors_yield_in_shear`` event), ``path`` (:func:`curve`), ``seconds``,
    ``stopped``, ``ended``."""
    r = rn.results
    m = measured()
    c = curve(rn)
    w = _rising(c["load"], c["deflection"], m["load"])
    s = _rising(c["load"], c["slip"], m["load"])
    within = c["deflection"] <= m["failure_deflection"] + 1e-9
    first = r.stage_end(0) if rn.spec.get("stages") else 0
    ev = {
        kind: next((e for e in r.events if e["kind"] == kind and e["step"] > first), None)
        for kind in ("steel_yields", "connectors_yield_in_shear")
    }
    k = int(np.argmax(c["load"]))
    return {
        "deflection": w,
        "slip": s,
        "stiffness": float(m["load"][0] / w[0]) if math.isfinite(w[0]) else math.nan,
        "ultimate": float(c["load"][within].max()),
        "peak": float(c["load"][k]),
        "peak_deflection": float(c["deflection"][k]),
        "first_yield": None if ev["steel_yields"] is None else float(ev["steel_yields"]["load_factor"]),
        "connectors_yield": None
        if ev["connectors_yield_in_shear"] is None
        else float(ev["connectors_yield_in_shear"]["load_factor"]),
        "path": c,
        "seconds": rn.seconds,
        "stopped": r.stopped,
        "ended": r.ended,
    }


def level_label(q: float) -> str:
    """The label of a load level q [kN/m²] in the comparisons ("q = 7.5 kN/m²")."""
    return f"q = {q:g} kN/m²"


#: The labels of the seven load levels, of the deflections and the end slips alike.
LEVELS = tuple(level_label(float(r["load_kn_per_m2"])) for r in _data()["beams"][BEAM]["measured"])


def pct(pred: float | None, meas: float) -> float:
    if pred is None or not math.isfinite(pred):
        return math.nan
    return 100.0 * (pred - meas) / meas


def predict(rule: Rule = RULE) -> dict[str, Any]:
    """Runs the model by ``rule`` and returns its :func:`readings`."""
    return readings(run(f"{BEAM} {rule.construction}", spec(rule)))


def _finite(v: float) -> float | None:
    return float(v) if math.isfinite(v) else None


def suite_row(p: dict[str, Any], extra: list[str] | None = None) -> suite_.BeamResult:
    """The beam of the suite from its :func:`readings` ``p``: the stiffness at the first level, the
    deflection and the end slip at each of the seven levels, the ultimate (failure-cycle) load."""
    m = measured()
    comps = [
        suite_.Comparison(
            "stiffness", "at 3 kN/m²", float(m["load"][0] / m["deflection"][0]), _finite(p["stiffness"])
        )
    ]
    comps.append(suite_.Comparison("ultimate", "failure cycle, 18 kN/m²", m["ultimate"], p["ultimate"]))
    for q, wm, wp in zip(m["levels"], m["deflection"], p["deflection"], strict=True):
        comps.append(suite_.Comparison("deflection", level_label(q), float(wm), _finite(float(wp))))
    for q, sm, sp in zip(m["levels"], m["slip"], p["slip"], strict=True):
        comps.append(suite_.Comparison("slip", level_label(q), float(sm), _finite(float(sp))))
    notes = [
        f"peak {p['peak'] / 1e3:.0f} kN at {p['peak_deflection']:.0f} mm",
        "first steel yield "
        + ("none" if p["first_yield"] is None else f"at {p['first_yield'] / 1e3:.0f} kN")
        + ", first stud at D_u "
        + ("none" if p["connectors_yield"] is None else f"at {p['connectors_yield'] / 1e3:.0f} kN"),
        *(extra or []),
    ]
    return suite_.BeamResult(
        programme="sheehan",
        beam=BEAM,
        comparisons=comps,
        measured=suite_.Curve(np.concatenate([[0.0], m["deflection"]]), np.concatenate([[0.0], m["load"]])),
        predicted=suite_.Curve(p["path"]["deflection"], p["path"]["load"]),
        completed=p["stopped"] is None,
        stopped=p["ended"],
        seconds=p["seconds"],
        notes=notes,
    )


def alternatives() -> dict[str, dict[str, Any]]:
    """The checks that are not the comparison: ``fine`` (elements of 50 mm, steps of 0.5 mm) and
    ``propped`` (the dead load as constant loads on the composite beam), each its
    :func:`readings`."""
    return {
        "fine": predict(replace(RULE, element_length_mm=50.0, step_mm=0.5)),
        "propped": predict(replace(RULE, construction="propped")),
    }


def _change(a: dict[str, Any], b: dict[str, Any]) -> float:
    """Largest change [%] of the deflection and slip readings from ``a`` to ``b`` (levels both
    reach)."""
    out = 0.0
    for key in ("deflection", "slip"):
        for x, y in zip(a[key], b[key], strict=True):
            if math.isfinite(x) and math.isfinite(y) and x != 0.0:
                out = max(out, abs(100.0 * (y - x) / x))
    return out


def suite(quick: bool = False) -> list[suite_.BeamResult]:
    """The beam of the suite by the rule; without ``quick`` also the mesh check and the propped
    alternative (in the notes)."""
    p = predict()
    extra: list[str] = []
    if not quick:
        alt = alternatives()
        extra.append(
            f"mesh check (50 mm elements, 0.5 mm steps): deflections and slips change by at most "
            f"{_change(p, alt['fine']):.2f} %, the ultimate by "
            f"{pct(alt['fine']['ultimate'], p['ultimate']):+.2f} %"
        )
        pr = alt["propped"]
        extra.append(
            "propped alternative (dead load on the composite beam): deflection errors "
            + ", ".join(
                f"{pct(w, wm):+.0f}" for w, wm in zip(pr["deflection"], measured()["deflection"], strict=True)
            )
            + " %, end-slip errors "
            + ", ".join(f"{pct(s, sm):+.0f}" for s, sm in zip(pr["slip"], measured()["slip"], strict=True))
            + " %"
        )
    return [suite_row(p, extra)]


def _errs(row: suite_.BeamResult, quantity: str) -> list[tuple[str, float | None]]:
    return [(c.level, None if c.error is None else 100.0 * c.error) for c in row.get(quantity)]


def _fmt(v: float | None, spec_: str = "+.0f") -> str:
    return "—" if v is None else f"{v:{spec_}}"


def _note_load(row: suite_.BeamResult, what: str) -> str:
    """The load of the note "first steel yield at … kN, first stud at D_u at … kN" of ``row``:
    ``what`` = "yield" or "stud" ("none" when the event did not occur)."""
    found = re.search(r"yield (at \S+ kN|none), first stud at D_u (at \S+ kN|none)", row.notes[1])
    if found is None:
        raise ValueError(f"not a note of the events: {row.notes[1]!r}")
    return found.group(1 if what == "yield" else 2)


def _by_level(errs: list[tuple[str, float | None]]) -> str:
    """ "3 +5 %, 5 −2 %, …": the errors by load level [kN/m²]."""
    return ", ".join(f"{level.split('= ')[1].split(' ')[0]}: {_fmt(e)} %" for level, e in errs)


def discussion(rows: list[suite_.BeamResult]) -> str:
    """What limits the agreement, from the suite's numbers (Markdown)."""
    row = rows[0]
    m = measured()
    w = _errs(row, "deflection")
    s = _errs(row, "slip")
    k = row.get("stiffness")[0]
    u = row.get("ultimate")[0]
    pred_w = [c.predicted for c in row.get("deflection")]
    pred_s = [c.predicted for c in row.get("slip")]
    shear = [100.0 * shear_deflection(load) / wp for load, wp in zip(m["load"], pred_w, strict=True) if wp]
    within = sum(abs(e) <= 15.0 for _, e in w + s if e is not None)
    full = point_load_deflection(float(m["load"][0]), composite_ei())
    props = _common()["DISCCO_props"]
    discco = point_load_deflection(float(m["load"][0]), RULE.steel_e_mpa * float(props["Icomp_mm4"]))
    bare = point_load_deflection(float(m["load"][0]), RULE.steel_e_mpa * steel_section()["I"])

    def against(pred: list[float | None], meas: np.ndarray) -> str:
        return _by_level(
            [(f"= {q:g}", pct(p, float(x))) for q, p, x in zip(m["levels"], pred, meas, strict=True)]
        )

    def pct_or_none(v: float | None) -> float | None:
        return None if v is None else 100.0 * v

    lines = [
        f"The 11.2 m DISCCO beam by the rule (unshored, the cumulative rows): {within} of the "
        f"{len(w) + len(s)} deflections and end slips are within 15 % of the test"
        + ("." if within == len(w) + len(s) else "; the target (all within 15 %) is not met."),
        f"* **Service stiffness.** At the first level (3 kN/m², W = {m['load'][0] / 1e3:.1f} kN) the "
        f"test deflected {m['deflection'][0]:.1f} mm with an end slip of only {m['slip'][0]:.3f} mm "
        f"(residual {m['slip_residual'][0]:.3f} mm): the slab was practically fully connected, by bond "
        "and friction on the sheeting and the flange as much as by the studs. Yet the deflection is "
        f"larger than the full-interaction one by hand, {full:.1f} mm (the section of the rule, "
        f"uncracked), or {discco:.1f} mm with DISCCO's own I = "
        f"{float(props['Icomp_mm4']) / 1e6:.0f} × 10⁶ mm⁴ "
        f"(n = 6), far below the bare steel's {bare:.1f} mm. The model, whose connection is "
        f"the studs alone at 70 kN/mm, slips {pred_s[0]:.2f} mm there and deflects "
        f"{_fmt(pred_w[0], '.1f')} mm: stiffer than the test by "
        f"{_fmt(pct_or_none(k.error), '+.1f')} % although its connection is far softer. What softens "
        "the test at low load is not in the data: an effective concrete modulus below E_cm (shrinkage "
        "cracking of a 70 mm topping, a lower modulus of a 25 MPa cube concrete), the bedding of the "
        "supports and of the eight-point spreader in the first cycle, the web's shear deformation "
        f"({min(shear):.1f}–{max(shear):.1f} % of the predicted deflections, left out by the "
        "Euler–Bernoulli model).",
        f"* **Deflections** ({_by_level(w)}): the model stays stiffer at every level. The cumulative "
        "readings hold the residual set of the earlier cycles, which a monotonic model has only as its "
        "own plasticity; against the cycle-max rows (the increments from the start of each cycle, not "
        f"the rule's reading) the errors would be {against(pred_w, m['deflection_cycle'])}. At the "
        f"failure cycle the test deflected {m['failure_deflection']:.0f} mm against the model's "
        f"{_fmt(pred_w[-1], '.0f')} mm.",
        f"* **End slips** ({_by_level(s)}): below 10 kN/m² the measured slips are hundredths of a "
        "millimetre, where bond and friction carry the interface (not modelled), so the relative "
        "errors are large and say little about the studs; from 10 to 15 kN/m², once the end studs "
        "have passed their resistance (the model's first stud reaches D_u "
        f"{_note_load(row, 'stud')}), the model's slips come nearer the test's but stay smaller "
        f"(against the cycle-max rows: {against(pred_s, m['slip_cycle'])}). At 18 kN/m² the test's "
        f"slip ({m['slip'][-1]:.1f} mm) is well past 6 mm, the slip capacity EN 1994-1-1 §6.6.1.1(5) "
        "asks of a ductile connector (no capacity was measured for these studs), and the model's "
        "studs keep their 68 kN to any slip (no fracture in the rule).",
        f"* **Ultimate** ({_fmt(pct_or_none(u.error), '+.1f')} % against the failure cycle's "
        f"{m['ultimate'] / 1e3:.0f} kN; the model's own {row.notes[0]}): the test load is the highest "
        "level reached, not a peak. At η = 0.33 the capacity is set by the studs' 68 kN times their "
        "number in a half-span and by the steel's hardening (the model's steel first yields "
        f"{_note_load(row, 'yield')}), so the push-out resistance decides it.",
        "* **Assumptions** the file leaves open, fixed once in the rule: unshored construction; the "
        "cube strength read as a mean (f_cm = 0.8 × 25 = 20 MPa; read as a class C20/25, f_cm would be "
        "28 MPa and E_cm 10 % higher, stiffer still); f_u = 1.2 f_y; the rib concrete of the dead "
        "load; the studs centred on the span; the steel's I by the plates is "
        f"{100 * (steel_section()['I'] / steel_section()['I_file'] - 1):+.1f} % off DISCCO's "
        f"{steel_section()['I_file'] / 1e6:.0f} × 10⁶ mm⁴."
        + "".join(f" {n[0].upper()}{n[1:]}." for n in row.notes[2:]),
    ]
    return "\n".join(lines)


def table(row: suite_.BeamResult) -> str:
    """The comparisons as a Markdown table (predicted against measured, with the error)."""
    lines = ["| quantity | level | measured | predicted | error |", "|---|---|---|---|---|"]
    for c in row.comparisons:
        unit, scale = suite_.QUANTITIES[c.quantity]
        pred = "—" if c.predicted is None else f"{c.predicted / scale:.3g}"
        err = "—" if c.error is None else f"{100 * c.error:+.1f} %"
        lines.append(f"| {c.quantity} [{unit}] | {c.level} | {c.measured / scale:.3g} | {pred} | {err} |")
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> None:
    """Runs the beam by the rule and prints the comparison and the discussion."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0] if __doc__ else None)
    parser.add_argument("--full", action="store_true", help="add the mesh check and the propped alternative")
    parser.add_argument("--rule", action="store_true", help="print the rule's values")
    args = parser.parse_args(argv)
    if args.rule:
        for key, value in asdict(RULE).items():
            print(f"{key} = {value}")
    t0 = time.perf_counter()
    rows = suite(quick=not args.full)
    print(f"Sheehan, Dai & Lam (2018), {BEAM}: predicted against measured")
    print(table(rows[0]))
    print()
    print(discussion(rows))
    print(f"({time.perf_counter() - t0:.1f} s)")


if __name__ == "__main__":
    main()
