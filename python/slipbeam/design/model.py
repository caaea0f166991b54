"""The design checks of a model: its section read as the inputs of :mod:`slipbeam.design`
(``slipbeam_core::model::design``), checked with the strengths its analysis uses and every
γ = 1, at the section of largest sagging moment found by statics (:mod:`slipbeam.design.statics`),
and set beside the FE peak (docs/design.md "The checks of a model")."""

from __future__ import annotations

import json
from typing import TYPE_CHECKING, Any

import numpy as np

from slipbeam import _core
from slipbeam.design import Check
from slipbeam.design import statics as st

if TYPE_CHECKING:
    from slipbeam.model import Model
    from slipbeam.results import Results

#: A hogging moment below this fraction of the sagging one is not reported (the round-off of the
#: integration-point moments at an end support with stages).
HOGGING_REPORTED = 0.01


def check_model(model: Model | dict[str, Any], results: Results | None = None) -> Check:
    """The EN 1994-1-1 checks of ``model``'s section (a :class:`Model` or its normalised spec,
    :attr:`Results.spec`) with the strengths its analysis uses and every γ = 1.

    Keys: ``available`` (False with ``field`` and ``message`` when the model's section cannot be
    read, e.g. an elastic or fibre section); else ``design`` (the inputs as read, with its
    ``notes``), ``sagging`` (full connection), ``critical`` (``region`` ``{span, zero}`` of the
    largest sagging moment, the section ``x`` checked, ``n_c``, ``l_e``, ``sagging`` with η and
    M_Rd, ``eta_min``, ``ductility``; None when it is not found), ``hogging`` (with bars),
    ``shear``, ``class_sagging``, ``class_hogging``, ``elastic`` (uncracked, n₀),
    ``elastic_cracked``, ``notes``, ``region_from`` (``"results"``, ``"statics"`` or None).

    With ``results`` also ``fe``, the moment diagram at the FE peak (:meth:`Results.peak_step`):
    ``peak_step``, ``peak_total_load_N``, ``method`` (``"statics"``: from the applied loads and
    the FE reactions; ``"integration points"`` where those do not close, e.g. while a stage
    releases a removed support: :func:`slipbeam.design.statics.fe_moments`), ``m_sagging``
    [N·mm] at ``x_sagging``, ``m_hogging`` (the largest hogging magnitude; 0 if none or below
    :data:`HOGGING_REPORTED` of m_sagging) at ``x_hogging``, ``ratio_m_pl_rd`` = m_sagging /
    M_pl,Rd, ``ratio_m_rd`` = m_sagging / M_Rd (partial connection), ``ratio_hogging``, and
    ``load_at_m_pl_rd``, ``load_at_m_rd`` [N]: the total load at which the section's moment
    would reach them, scaled linearly from the peak (exact for a statically determinate beam
    without constant loads or stages; None without a sagging moment).

    Without results the region comes from statics of the model's growing loads (λ = 1; its
    constant loads when it has no other) on a statically determinate beam; on a continuous beam,
    with stages or with axial loads it is not found before the run (``critical`` None, a note).
    """
    spec = model if isinstance(model, dict) else model.spec
    first = json.loads(_core.model_design(json.dumps(spec), None))
    if "field" in first:
        return Check({"available": False, **first})
    beam = first["design"]["beam"]
    lever = beam["steel"]["h"] / 2 + beam["slab"]["gap"] + beam["slab"]["h_c"] / 2
    x = st.grid(spec)
    region: tuple[float, float, float, float] | None = None
    region_from: str | None = None
    fe: dict[str, Any] | None = None
    notes: list[str] = []
    if results is not None and results.n_steps:
        from slipbeam.results import NotStoredError

        peak = results.peak_step()
        try:
            m, method, scale = st.fe_moments(spec, results, peak, x)
        except NotStoredError as exc:  # the integration points were needed and not stored
            notes.append(f"the FE moment is not compared: {exc}")
        else:
            region = st.sagging_region(x, m, scale)
            region_from = "results" if region else None
            tiny = st.ROUND_OFF * scale
            ks, kh = int(np.argmax(m)), int(np.argmin(m))
            fe = {
                "peak_step": peak,
                "peak_total_load_N": float(results.total_load()[peak]),
                "method": method,
                "m_sagging": float(m[ks]) if m[ks] > tiny else 0.0,
                "x_sagging": float(x[ks]),
                "m_hogging": float(-m[kh]) if -m[kh] > tiny else 0.0,
                "x_hogging": float(x[kh]),
            }
    else:
        found = st.static_moments(spec, x, lever)
        if found is not None:
            region = st.sagging_region(x, *found)
            region_from = "statics" if region else None
        else:
            notes.append(
                "the section of largest sagging moment is not found before the run (a statically "
                "indeterminate beam, stages or axial loads): the degree of connection comes with the results"
            )
    out = json.loads(_core.model_design(json.dumps(spec), region)) if region else first
    out["available"] = True
    out["region_from"] = region_from
    out["notes"] = out["notes"] + notes
    if fe is not None:
        m_pl = out["sagging"]["m_pl_rd"]
        crit = out.get("critical")
        m_rd = crit["sagging"]["m_rd"] if crit else None
        fe["ratio_m_pl_rd"] = fe["m_sagging"] / m_pl
        fe["ratio_m_rd"] = fe["m_sagging"] / m_rd if m_rd else None
        hog = out.get("hogging")
        if fe["m_hogging"] < HOGGING_REPORTED * fe["m_sagging"]:
            fe["m_hogging"] = 0.0
        fe["ratio_hogging"] = fe["m_hogging"] / hog["m_pl_rd"] if hog and fe["m_hogging"] > 0 else None
        per_moment = fe["peak_total_load_N"] / fe["m_sagging"] if fe["m_sagging"] > 0 else None
        fe["load_at_m_pl_rd"] = m_pl * per_moment if per_moment else None
        fe["load_at_m_rd"] = m_rd * per_moment if per_moment and m_rd else None
        out["fe"] = fe
    return Check(out)


def summary(check: Check) -> dict[str, Any]:
    """The key numbers of :func:`check_model` as a small JSON-ready dict (the ``design`` entry
    of ``summary.json``): ``available`` (else ``field``, ``message``); ``m_pl_rd`` [N·mm],
    ``n_c_f`` [N], ``critical`` (``x``, ``n_c``, ``eta``, ``m_rd``, ``m_rd_linear``,
    ``eta_min``, ``l_e``, or None), ``m_pl_rd_hogging`` (None without bars), ``v_pl_a_rd``
    [N], ``class_sagging``, ``class_hogging``, ``fe`` (as in :func:`check_model`, or None),
    ``notes``. Every γ = 1 and the strengths of the analysis."""
    if not check["available"]:
        return {"available": False, "field": check["field"], "message": check["message"]}
    crit = check.get("critical")
    hog = check.get("hogging")
    cls_h = check.get("class_hogging")
    return {
        "available": True,
        "code": "EN 1994-1-1, every partial factor 1, the strengths of the analysis",
        "m_pl_rd": check["sagging"]["m_pl_rd"],
        "n_c_f": check["sagging"]["n_c_f"],
        "critical": None
        if not crit
        else {
            "x": crit["x"],
            "n_c": crit["n_c"],
            "eta": crit["sagging"]["eta"],
            "m_rd": crit["sagging"]["m_rd"],
            "m_rd_linear": crit["sagging"]["m_rd_linear"],
            "eta_min": crit["eta_min"]["eta_min"],
            "l_e": crit["l_e"],
        },
        "m_pl_rd_hogging": hog["m_pl_rd"] if hog else None,
        "v_pl_a_rd": check["shear"]["v_pl_a_rd"],
        "class_sagging": check["class_sagging"]["class"],
        "class_hogging": cls_h["class"] if cls_h else None,
        "fe": check["fe"].to_dict() if check.get("fe") else None,
        "notes": list(check["design"]["notes"]) + list(check["notes"]),
    }


def _kNm(v: float) -> str:
    return f"{v / 1e6:.4g} kN·m"


def report(check: Check) -> list[str]:
    """The lines ``slipbeam check`` and the run's summary print for :func:`check_model`."""
    if not check["available"]:
        return [f"design checks: not available ({check['field']}: {check['message']})"]
    s = check["sagging"]
    steel = check["design"]["beam"]["steel"]
    lines = [
        "design checks (EN 1994-1-1, every γ = 1, with the strengths of the analysis):",
        f"  M_pl,Rd = {_kNm(s['m_pl_rd'])} (full connection; N_c,f = {s['n_c_f'] / 1e3:.4g} kN, "
        f"plastic neutral axis in the {s['full']['case'].replace('_', ' ')})",
    ]
    crit = check.get("critical")
    if crit:
        p = crit["sagging"]
        where = "the FE peak's" if check["region_from"] == "results" else "statics of the loads,"
        lines.append(
            f"  at x = {crit['x']:g} mm ({where} largest sagging moment): "
            f"N_c = {crit['n_c'] / 1e3:.4g} kN, "
            f"η = {p['eta']:.3g}, M_Rd = {_kNm(p['m_rd'])} (linear rule {_kNm(p['m_rd_linear'])}); "
            f"η_min = {crit['eta_min']['eta_min']:.3g} for L_e = {crit['l_e']:g} mm"
            + ("" if p["eta"] >= crit["eta_min"]["eta_min"] else " — η < η_min (see the note)")
        )
    if check.get("hogging"):
        lines.append(f"  M_pl,Rd⁻ = {_kNm(check['hogging']['m_pl_rd'])} (with the reinforcement)")
    lines.append(
        f"  V_pl,a,Rd = {check['shear']['v_pl_a_rd'] / 1e3:.4g} kN; class in sagging "
        f"{check['class_sagging']['class']}"
        + (f", in hogging {check['class_hogging']['class']}" if check.get("class_hogging") else "")
        + f" (f_y = {steel['fy']:g} MPa)"
    )
    el = check["elastic"]
    lines.append(
        f"  elastic, short term: n₀ = {el['n']:.4g}, I = {el['second_moment']:.4g} mm⁴, neutral axis "
        f"{el['na_below_slab_top']:.4g} mm below the slab top"
    )
    fe = check.get("fe")
    if fe:
        text = (
            f"  FE peak (step {fe['peak_step']}, M by {fe['method']}): M = {_kNm(fe['m_sagging'])} at "
            f"x = {fe['x_sagging']:g} mm, M/M_pl,Rd = {fe['ratio_m_pl_rd']:.3f}"
        )
        if fe.get("ratio_m_rd") is not None:
            text += f", M/M_Rd = {fe['ratio_m_rd']:.3f}"
        lines.append(text)
        if fe.get("ratio_hogging") is not None:
            lines.append(
                f"  FE peak hogging: |M| = {_kNm(fe['m_hogging'])} at x = {fe['x_hogging']:g} mm, "
                f"|M|/M_pl,Rd⁻ = {fe['ratio_hogging']:.3f}"
            )
    for note in check["design"]["notes"] + check["notes"]:
        lines.append(f"  note: {note}")
    return lines
