"""Chapman & Balakrishnan (1964): the six simply supported composite beams A1–A6, the
computations of the study ``studies/chapman.toml`` that cannot be data.

Each beam is modelled from the published data in ``data/chapman1964.json`` by **one uniform
rule** (:class:`Rule`, :func:`spec`): the same material laws, the same stud law and the same mesh
and path control for all six beams; the only per-beam values are the measured ones of the json
(f_c, f_y of the flange, E_c, E_s, the stud pair spacing, the slab reinforcement). The rule and
every assumption it makes are written out in the study file (the report's text). Units: N, mm,
MPa (the json keeps the original in, kip, ksi, long tons and tsi; they are converted here).

Measured (:func:`measured`): mid-span deflection at W = 5 and 20 tons, the maximum load, the slab
end slip at the maximum load and the load at which end slip was first recorded. Predicted
(:func:`readings` of a run): the same, read on the model's path; :func:`compare_row` sets them
side by side. :func:`rigid_plastic_load` checks the model's peaks by hand (EN 1994-1-1 stress
blocks), :func:`non_softening_spec` and :func:`ductility` are the concrete-ductility probe.

**[assumed]** for the comparison of the first end slip: the test's dial gauges resolved 1e-4 in
(0.0025 mm), so the predicted "first end slip" load is where the end slip exceeds that.
Deflections are of the steel at mid-span (under the load), interpolated on the rising branch at
the loads of 5 and 20 tons. The end slip is the slip at the slab end (x = 0, 12 in outside the
support, where the test measured it), also given at the support. The element is
Euler–Bernoulli in both layers: the steel's shear deformation, about 10 % of the 5 t deflection
in the thesis's full-interaction calculation (75 of 711 × 10⁻⁴ in for A1), is not in the model.

Run ``python -m slipbeam.validation.chapman`` for the table; ``--mesh`` adds the mesh study and
``--sensitivity`` the sensitivity of the ultimate load to the open assumptions.
"""

from __future__ import annotations

import argparse
import json
import math
import re
from dataclasses import asdict, dataclass, replace
from functools import cache
from importlib import resources
from typing import Any

import numpy as np

from slipbeam import _core, studs, units
from slipbeam.validation import connectors
from slipbeam.validation import suite as suite_
from slipbeam.validation.common import Run, i_beam_and_slab, run

#: The six beams.
BEAMS = ("A1", "A2", "A3", "A4", "A5", "A6")

# ----------------------------------------------------------------------------- units (exact)
#: One inch [mm], one pound-force [N], one kip per square inch [MPa] (slipbeam.units).
INCH, LBF, KSI = units.inch, units.lbf, units.ksi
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
    # the softening after the peak: "crack_band" (the program's default) or "none" (the EC2 law
    # as written, the rule before issue 17)
    concrete_regularisation: str = "crack_band"
    bar_cover_in: float = 1.25
    bar_fy_mpa: float = 250.0
    bar_e_mpa: float = 200_000.0
    bar_hardening: float = 0.01
    include_rebar: bool = True
    # shear connection
    # the stud law is connectors.stud (the suite's rule for studs); these two are its values,
    # varied only by the sensitivity study
    du_n: float | None = None
    beta: float = connectors.OLLGAARD_BETA
    kv_n_per_mm: float = connectors.STUD_UPLIFT_K
    head_diameter_in: float = 1.25
    placement: str = "smeared"
    contact: bool = True
    # element, mesh and path
    element_length_mm: float = 100.0
    lobatto_points: int = 5
    step_mm: float = 0.5
    target_mm: float = 200.0
    stop_at_load_drop: float = 0.1
    # Crisfield's line search (a solver setting, the suite's for every run to failure: without it
    # A3–A5 stopped after their peaks; with it the peaks move by at most 0.4 %)
    line_search: bool = True


#: The rule of the validation.
RULE = Rule()
#: The deflection the rule's runs go to [mm] (for the report).
RULE_TARGET_MM = RULE.target_mm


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
        "regularisation": rule.concrete_regularisation,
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
        "layers": i_beam_and_slab(g, rule.fillet_r_mm, rule.concrete_layers, steel, concrete, rebars),
        "connection": {
            **connectors.stud(
                connectors.PushOut(stud_strength(rule)), vu, uplift_k=rule.kv_n_per_mm, beta=rule.beta
            ),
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
            "newton": {"stop_at_load_drop": rule.stop_at_load_drop, "line_search": rule.line_search},
        },
    }
    if rule.contact:
        model["contact"] = {"method": "augmented_lagrangian", "tolerance": 1e-3, "points": "nodes"}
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


def readings(rn: Run, rule: Rule = RULE) -> dict[str, Any]:
    """The predictions of a finished run of one beam (the model of :func:`spec` with ``rule``) in SI.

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
    r = rn.results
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
        "seconds": rn.seconds,
        "notes": list(r.notes),
    }


def predict(beam: str, rule: Rule = RULE) -> dict[str, Any]:
    """Runs the model of one beam by ``rule`` and returns its :func:`readings`."""
    return readings(run(beam, spec(beam, rule), must_complete=False), rule)


def pct(pred: float | None, meas: float | None) -> float:
    if pred is None or meas is None or not math.isfinite(pred) or meas == 0.0:
        return math.nan
    return 100.0 * (pred - meas) / meas


def compare(rule: Rule = RULE, beams: tuple[str, ...] = BEAMS) -> list[dict[str, Any]]:
    """Predicted against measured for every beam: one dict per beam with ``beam``,
    ``predicted`` (:func:`predict`), ``measured`` (:func:`measured`) and ``error_ultimate`` [%]."""
    return [compare_row(b, run(b, spec(b, rule), must_complete=False), rule) for b in beams]


def compare_row(beam: str, rn: Run, rule: Rule = RULE) -> dict[str, Any]:
    """Predicted (:func:`readings` of ``rn``, the run of ``beam`` by ``rule``) against measured
    (:func:`measured`): ``beam``, ``predicted``, ``measured`` and ``error_ultimate`` [%]."""
    p, m = readings(rn, rule), measured(beam)
    return {"beam": beam, "predicted": p, "measured": m, "error_ultimate": pct(p["ultimate"], m["ultimate"])}


def mean_absolute_error(rows: list[dict[str, Any]]) -> float:
    """Mean absolute error of the ultimate load over ``rows`` of :func:`compare` [%]."""
    return float(np.mean([abs(r["error_ultimate"]) for r in rows]))


def mesh_study(
    lengths: tuple[float, ...] = (200.0, 100.0, 50.0, 25.0), beams: tuple[str, ...] = BEAMS
) -> dict[str, list[float]]:
    """Peak load [N] of every beam for the target element lengths ``lengths`` [mm]."""
    return {b: [predict(b, replace(RULE, element_length_mm=h))["ultimate"] for h in lengths] for b in beams}


def rigid_plastic_load(
    beam: str, rule: Rule = RULE, steel_stress: float | None = None, block: float = 0.85
) -> dict[str, float]:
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

    ``steel_stress`` [MPa] replaces the measured f_y of the steel I (e.g. the rule's f_u, for the
    mechanism with the steel fully hardened), ``block`` the 0.85 of the concrete block (1.0: the
    slab at f_c).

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
    fc, fy = block * m["fc"], m["fy"] if steel_stress is None else steel_stress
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


def unregularised_spec(beam: str, rule: Rule = RULE) -> dict[str, Any]:
    """:func:`spec` with the slab concrete unregularised (``regularisation = "none"``): the rule
    as it was before the crack band became the program's default, for the report's before/after
    table."""
    return spec(beam, replace(rule, concrete_regularisation="none"))


def non_softening_spec(beam: str, target_mm: float, rule: Rule = RULE) -> dict[str, Any]:
    """:func:`spec` with a slab concrete that never softens: the EN 1992-1-1 curve up to f_cm at
    ε_c1 = 0.7 f_cm^0.31 ‰ (≤ 2.8 ‰, Table 3.1), then constant (ε_cu1 = ε_c1), and the path to
    ``target_mm`` without the load-drop stop. Not a rule of the validation: a probe of how much
    concrete ductility the tests' maximum loads imply."""
    model = spec(beam, replace(rule, target_mm=target_mm))
    concrete = model["layers"]["concrete"]["section"]["material"]
    eps_c1 = _core.ec2_table_3_1(concrete["fcm"])["eps_c1"]  # the core's EC2 Table 3.1
    concrete["eps_c1"] = eps_c1
    concrete["eps_cu1"] = eps_c1
    concrete["regularisation"] = "none"  # the held peak is the unregularised law's
    model["analysis"]["newton"] = {}
    return model


def ductility(beam: str, rn: Run, strains: list[float]) -> dict[str, Any]:
    """Load [N] and mid-span deflection [mm] when the most compressed concrete fibre of the slab
    first reaches each of ``strains`` (magnitudes) on ``rn``, the run of :func:`non_softening_spec`
    of ``beam``; None where the path never reaches it.

    Returns ``loads``, ``deflections`` (one per strain), ``test_load_at`` (the deflection [mm] and
    top-fibre strain where the path first reaches the test's maximum load, or None), ``end_load``
    [N] (at the end of the path), ``completed`` and ``stopped``."""
    r = rn.results
    mask = r.fiber_layout("concrete")["concrete"]
    top = np.array([-r.fiber_values("concrete", "strain", s)[:, mask].min() for s in range(r.n_steps)])
    mid = rn.spec["analysis"]["control"]["x"]
    # deflections from the dead-load state (step 1) when there is self-weight
    w0 = r.deflection(mid, 0, layer="steel") if RULE.self_weight else 0.0
    row: dict[str, Any] = {"completed": r.completed, "stopped": r.stopped, "loads": [], "deflections": []}
    for eps in strains:
        hit = np.nonzero(top >= eps)[0]
        row["loads"].append(float(r.load_factor[hit[0]]) if hit.size else None)
        w = float(r.deflection(mid, int(hit[0]), layer="steel")) - w0 if hit.size else None
        row["deflections"].append(w)
    reach = np.nonzero(r.load_factor >= measured(beam)["ultimate"])[0]
    row["test_load_at"] = (
        {
            "deflection": float(r.deflection(mid, int(reach[0]), layer="steel")) - w0,
            "strain": float(top[reach[0]]),
        }
        if reach.size
        else None
    )
    row["end_load"] = float(r.load_factor[-1])
    return row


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
        out.append((label, [pct(predict(b, rule)["ultimate"], base[b]) for b in beams]))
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
            f"{_fmt(pct(p['deflection_5t'], m['deflection_5t']), '+5.1f')} | "
            f"{_fmt(p['deflection_20t'], '9.2f')} {m['deflection_20t']:5.2f} "
            f"{_fmt(pct(p['deflection_20t'], m['deflection_20t']), '+5.1f')} | "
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
            print(f"{b}: " + "  ".join(f"{p / 1e3:7.1f} ({pct(p, ref):+.1f}%)" for p in loads))
    if args.sensitivity:
        print("\nsensitivity of the ultimate load [% change against the rule]")
        print(f"{'variation':42} " + " ".join(f"{b:>6}" for b in BEAMS))
        for label, changes in sensitivity():
            print(f"{label:42} " + " ".join(_fmt(c, "+6.1f") for c in changes))


if __name__ == "__main__":
    main()


# ----------------------------------------------------------------------------- the suite
_UK_LOAD = ("ton", TON)
_UK_W = ("in", INCH)
_UK_K = ("ton/in", TON / INCH)


def suite_row(row: dict[str, Any]) -> suite_.BeamResult:
    """One beam of the validation suite from a row of :func:`compare`: the secant stiffness at
    5 tons (the measured service point), the deflections at 5 and 20 tons, the ultimate load and
    the end slip at the ultimate."""
    p, m = row["predicted"], row["measured"]

    def finite(v: float | None) -> float | None:
        return None if v is None or not math.isfinite(v) else float(v)

    w5 = finite(p["deflection_5t"])
    k5 = None if w5 is None else LOAD_5T / w5
    slip = m["end_slip_ultimate"]
    comps = [
        suite_.Comparison("stiffness", "at 5 t", LOAD_5T / m["deflection_5t"], k5, _UK_K),
        suite_.Comparison("ultimate", "", m["ultimate"], p["ultimate"], _UK_LOAD),
        suite_.Comparison("deflection", "P = 5 t", m["deflection_5t"], w5, _UK_W),
        suite_.Comparison("deflection", "P = 20 t", m["deflection_20t"], finite(p["deflection_20t"]), _UK_W),
        suite_.Comparison("slip", "end, at the ultimate", slip, p["end_slip_ultimate"], _UK_W),
    ]
    return suite_.BeamResult(
        programme="chapman",
        beam=row["beam"],
        comparisons=comps,
        measured=suite_.Curve(
            np.array([0.0, m["deflection_5t"], m["deflection_20t"]]), np.array([0.0, LOAD_5T, LOAD_20T])
        ),
        predicted=suite_.Curve(p["deflection"], p["load"]),
        completed=p["stopped"] is None,
        stopped=p["ended"],
        seconds=p["seconds"],
        notes=[f"peak at {p['deflection_at_peak']:.0f} mm"],
    )


def suite(quick: bool = False) -> list[suite_.BeamResult]:
    """The six beams of the suite by the rule (:func:`compare`); ``quick`` changes nothing here
    (the before/after, mesh and ductility studies are the report's Chapman section)."""
    return [suite_row(row) for row in compare()]


def discussion(rows: list[suite_.BeamResult]) -> str:
    """What limits the agreement, from the suite's numbers (Markdown)."""

    def errs(q: str) -> list[tuple[str, float]]:
        out = []
        for r in rows:
            for c in r.get(q):
                if c.error is not None:
                    out.append((r.beam, 100.0 * c.error))
        return out

    ult = errs("ultimate")
    k = errs("stiffness")
    slip = errs("slip")
    worst = max(ult, key=lambda t: abs(t[1]))
    return "\n".join(
        [
            "The rule, its runs and the studies behind it (before/after the crack band, the hand "
            "stress-block capacity, the concrete-ductility probe) are the Chapman section of the "
            "[validation report](validation.md).",
            f"* **Ultimate** ({', '.join(f'{b} {e:+.1f} %' for b, e in ult)}; worst {worst[0]}): the "
            "peak comes by crushing of the slab at mid-span, after the steel has hardened; the energy "
            "a crushing slab dissipates under the load plate is the crack band's cylinder value over "
            "one element, which the data give nothing to check. The spread (over-predicted for the "
            "closely connected A1–A2, under-predicted for A3–A5) follows the connection: the model's "
            "studs reach the push-out ultimate, the tests' studs at wide spacing may have carried more.",
            f"* **Stiffness at 5 t** ({', '.join(f'{b} {e:+.1f} %' for b, e in k)}): the Euler–Bernoulli "
            "model leaves out the steel's shear deformation, about 10 % of the 5 t deflection by the "
            "thesis's own calculation.",
            f"* **End slip at the ultimate** ({', '.join(f'{b} {e:+.0f} %' for b, e in slip)}): the "
            "measured slips of the closely connected beams are a few hundredths of a millimetre, at "
            "the dial gauges' resolution (0.0025 mm), so their relative errors say little; the "
            "model's slips at the peak depend on how far past first slip the peak comes.",
        ]
    )
