"""CTB1 (the paper's §3.2): two-span continuous beam under one load at the middle of the short
span; coupled against uncoupled connectors, slip and uplift along both spans at the ultimate load,
the penetration left by the contact algorithm.

Inputs: ``models/ctb1.toml`` (= ``examples/ctb1.toml``): geometry from the paper, f_c and f_y from
a published digitisation, the rest **reconstructed** (``shared/data/ctb1.md``). The ultimate load
is the peak of the load–deflection path under displacement control of the loaded slab node.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from slipbeam.validation.common import (
    Figure,
    Run,
    Section,
    curves_table,
    load_at,
    load_deflection,
    nodal_penetration,
    packaged_model,
    penetration_table,
    run,
    variant,
)

LOAD_X = 2000.0
#: The paper's ultimate load for both connector models [N].
PAPER_ULTIMATE = 143e3
#: Deflection of the extended runs [mm] (past the peak, where the connector models drift apart).
EXTENDED = 70.0
MODELS = ("uncoupled", "coupled")


@dataclass
class Ctb1:
    """All CTB1 runs: to the peak (the model file's analysis) and extended past it."""

    peak: dict[str, Run]
    extended: dict[str, Run]

    def runs(self) -> list[Run]:
        """Every run of the study."""
        return [*self.peak.values(), *self.extended.values()]


def compute() -> Ctb1:
    """Runs every analysis of the study (a few seconds)."""
    base = packaged_model("ctb1")
    peak = {m: run(f"{m}, to the peak", variant(base, **{"connection.model": m})) for m in MODELS}
    steps = round(base["analysis"]["steps"] * EXTENDED / -base["analysis"]["target"])
    extended = {
        m: run(
            f"{m}, to {EXTENDED:.0f} mm",
            variant(
                base,
                **{
                    "connection.model": m,
                    "analysis.target": -EXTENDED,
                    "analysis.steps": steps,
                    "analysis.newton": {},
                },
            ),
        )
        for m in MODELS
    }
    return Ctb1(peak, extended)


def peak_step(r: Any) -> int:
    """The converged step with the largest load."""
    return int(np.argmax(r.load_factor))


def connectors_elastic_until(r: Any) -> float:
    """Deflection under the load [mm] before the first connector yields (in shear or uplift)."""
    hits = [e["load_factor"] for e in r.events if e["layer"] == "interface"]
    w, lam = load_deflection(r, LOAD_X)
    return float(np.interp(min(hits), lam, w)) if hits else float(w[-1])


def findings(c: Ctb1) -> dict[str, Any]:
    """The paper's findings, measured on the computed results."""
    unc, cpl = c.extended["uncoupled"].results, c.extended["coupled"].results
    w_el = min(connectors_elastic_until(unc), connectors_elastic_until(cpl))
    grid = np.linspace(0.5, w_el, 20)
    wide = np.linspace(0.5, EXTENDED, 140)
    out: dict[str, Any] = {
        "connectors_elastic_until_mm": w_el,
        "elastic_difference": float(
            np.abs(load_at(cpl, LOAD_X, grid) / load_at(unc, LOAD_X, grid) - 1.0).max()
        ),
        "max_difference": float(np.abs(load_at(cpl, LOAD_X, wide) / load_at(unc, LOAD_X, wide) - 1.0).max()),
        "ultimate_N": {},
        "deflection_at_ultimate_mm": {},
        "max_slip_at_ultimate_mm": {},
        "max_uplift_at_ultimate_mm": {},
        "max_slip_at_end_mm": {},
        "nodal_penetration_mm": {r.label: nodal_penetration(r.results) for r in c.runs()},
        "sampled_penetration_mm": {r.label: float(r.results.max_penetration.max()) for r in c.runs()},
    }
    for m in MODELS:
        r = c.peak[m].results
        k = peak_step(r)
        w, _ = load_deflection(r, LOAD_X)
        out["ultimate_N"][m] = float(r.load_factor[k])
        out["deflection_at_ultimate_mm"][m] = float(w[k + 1])
        out["max_slip_at_ultimate_mm"][m] = float(np.abs(r.node_values("slip", k)).max())
        out["max_uplift_at_ultimate_mm"][m] = float(r.node_values("gap", k).max())
        out["max_slip_at_end_mm"][m] = float(np.abs(c.extended[m].results.node_values("slip")).max())
    return out


def section(c: Ctb1) -> Section:
    """The report section of the study."""
    f = findings(c)
    length = 9000.0
    xs = np.linspace(0.0, length, 901)

    def draw_curves(ax: Any) -> None:
        for m in MODELS:
            w, lam = load_deflection(c.extended[m].results, LOAD_X)
            ax.plot(w, lam / 1e3, label=f"{m} connector model")
        ax.axhline(PAPER_ULTIMATE / 1e3, color="k", ls="--", lw=0.8, label="paper: ultimate ≈ 143 kN")
        ax.set_xlabel("deflection of the steel under the load [mm]")
        ax.set_ylabel("load P [kN]")
        ax.legend()

    def draw_slip(ax: Any) -> None:
        for m in MODELS:
            r = c.peak[m].results
            ax.plot(r.point_x, r.point_values("slip", peak_step(r)), label=m)
        ax.set_xlabel("x [mm] (supports at 0, 4000, 9000)")
        ax.set_ylabel("slip s [mm]")
        ax.legend()

    def draw_gap(ax: Any) -> None:
        for m in MODELS:
            r = c.peak[m].results
            k = peak_step(r)
            g = [r.deflection(x, k, "steel") - r.deflection(x, k, "concrete") for x in xs]
            ax.plot(xs, np.array(g) * 1e3, label=m)
        ax.axhline(0.0, color="k", lw=0.5)
        ax.set_xlabel("x [mm] (supports at 0, 4000, 9000)")
        ax.set_ylabel("uplift g [µm] (> 0 separation)")
        ax.legend()

    u, cp = f["ultimate_N"], f["deflection_at_ultimate_mm"]
    rows = [
        [
            m,
            f"{u[m] / 1e3:.1f}",
            f"{100 * (u[m] / PAPER_ULTIMATE - 1):+.0f}",
            f"{cp[m]:.1f}",
            f"{f['max_slip_at_ultimate_mm'][m]:.3f}",
            f"{f['max_uplift_at_ultimate_mm'][m]:.3f}",
            f"{f['max_slip_at_end_mm'][m]:.3f}",
        ]
        for m in MODELS
    ]
    body = (
        f"""\
Two-span continuous beam, spans 4 m + 5 m, slab 800 × 100 mm on an IPE200, one load at the middle of
the short span (paper §3.2). f_c = 29 MPa and f_y = 277 MPa come from a published digitisation of
Ansourian's tables; **the rest is reconstructed** (`shared/data/ctb1.md`). 16 DB elements per span,
contact at the nodes, displacement control of the slab under the load.

{{fig:ctb1_curves}}

| connector model | ultimate [kN] | vs paper 143 kN [%] | deflection at ultimate [mm] \\
| max slip at ultimate [mm] | max uplift at ultimate [mm] | max slip at {EXTENDED:.0f} mm [mm] |
|---|---|---|---|---|---|---|
"""
        + "\n".join("| " + " | ".join(row) + " |" for row in rows)
        + f"""

* While every connector is elastic (deflection ≤ {f["connectors_elastic_until_mm"]:.1f} mm) the two
  models agree within {100 * f["elastic_difference"]:.3f} %; over the whole path to {EXTENDED:.0f} mm
  they differ by up to {100 * f["max_difference"]:.2f} %.
* The model's ultimate load is well above the paper's 143 kN. The paper's own data are not
  consistent (by statics, 143 kN at the middle of the 4 m span cannot produce the published sagging
  moment of 166 kNm; `shared/data/ctb1.md`), and the reinforcement, stud layout and laws here are
  reconstructed, so the paper's number cannot be reproduced from these inputs.
* With these inputs the peak is governed by crushing of the slab at the load, when the studs have
  only begun to yield and the slab hardly lifts off, so the circular interaction barely lowers the
  stud strength there; the coupled model's larger slip (the paper's finding) shows beyond the peak.

{{fig:ctb1_slip}}

{{fig:ctb1_uplift}}

Penetration (largest over all steps) at the contact points and sampled between the nodes (paper:
0.0015 mm):

"""
        + penetration_table(f)
    )
    figures = [
        Figure(
            "ctb1_curves",
            "CTB1 (partly reconstructed inputs): load against deflection under the load, coupled and "
            "uncoupled connector models (paper Fig. 10), with the paper's ultimate load.",
            draw_curves,
        ),
        Figure(
            "ctb1_slip",
            "CTB1 (partly reconstructed inputs): slip along both spans at the ultimate load (paper Fig. 11).",
            draw_slip,
        ),
        Figure(
            "ctb1_uplift",
            "CTB1 (partly reconstructed inputs): uplift along both spans at the ultimate load "
            "(paper Fig. 12); positive = separation.",
            draw_gap,
        ),
    ]
    return Section(
        "CTB1: two-span continuous beam (paper §3.2)",
        body,
        figures,
        {"ctb1_load_deflection": curves_table(list(c.extended.values()), LOAD_X)},
        f,
    )
