"""PI4 (the paper's §3.1): mesh study of the displacement-based (DB) element against a converged
reference, slip and uplift along the beam at P = 297 kN, coupled vs uncoupled connectors, and the
penetration left by the contact algorithm.

Inputs: ``models/pi4.toml`` (= ``examples/pi4.toml``): geometry from the paper, materials and
connection **reconstructed** (``shared/data/pi4.md``). Every run uses displacement control of the
slab under the load to 50 mm in 100 steps; curves are compared at equal deflections.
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

MID = 2500.0
#: The paper's DB meshes, and 16 elements beyond them.
MESHES = (2, 4, 8, 12, 16)
#: Converged reference: the locking-free (quadratic-u) element, 48 elements.
REFERENCE = 48
#: Load of the slip and uplift distributions (paper Figs. 8–9) [N].
P_DIST = 297e3
#: Deflection grid of the comparisons [mm].
GRID = np.linspace(0.5, 50.0, 100)


@dataclass
class Pi4:
    """All PI4 runs."""

    db: dict[int, Run]
    reference: Run
    db_fine: Run
    free2: Run
    coupled: Run
    at_load: dict[str, Run]

    def runs(self) -> list[Run]:
        """Every run of the study."""
        return [
            *self.db.values(),
            self.reference,
            self.db_fine,
            self.free2,
            self.coupled,
            *self.at_load.values(),
        ]


def compute() -> Pi4:
    """Runs every analysis of the study (about 2 s)."""
    base = packaged_model("pi4")
    db = {
        n: run(f"DB, {n} elements", variant(base, **{"mesh.elements_per_span": n, "element.axial": "linear"}))
        for n in MESHES
    }
    ref_spec = variant(base, **{"mesh.elements_per_span": REFERENCE, "element.axial": "quadratic"})
    reference = run(f"locking-free, {REFERENCE} elements (reference)", ref_spec)
    fine_spec = variant(base, **{"mesh.elements_per_span": 48, "element.axial": "linear"})
    db_fine = run("DB, 48 elements", fine_spec)
    free2_spec = variant(base, **{"mesh.elements_per_span": 2, "element.axial": "quadratic"})
    free2 = run("locking-free, 2 elements", free2_spec)
    coupled = run("DB, 12 elements, coupled", variant(base, **{"connection.model": "coupled"}))
    load_control = {"type": "load_control", "target": P_DIST, "steps": 30}
    at_load = {
        model: run(
            f"DB, 12 elements, {model}, P = 297 kN",
            variant(base, **{"connection.model": model, "analysis": load_control}),
        )
        for model in ("uncoupled", "coupled")
    }
    at_load["reference"] = run(
        "reference, uncoupled, P = 297 kN", variant(ref_spec, **{"analysis": load_control})
    )
    return Pi4(db, reference, db_fine, free2, coupled, at_load)


def first_event(r: Any, kind: str) -> float:
    """Load factor of the first event whose kind starts with ``kind`` (inf if none)."""
    hits = [e["load_factor"] for e in r.events if e["kind"].startswith(kind)]
    return min(hits) if hits else float("inf")


def elastic_limit(p: Pi4) -> float:
    """Deflection [mm] of the reference at its first nonlinearity (cracking, yielding of steel,
    bars or connectors, whichever comes first)."""
    r = p.reference.results
    events = ("concrete_cracks", "steel_yields", "connectors_yield", "reinforcement_yields")
    load = min(first_event(r, w) for w in events)
    w, lam = load_deflection(r, MID)
    return float(np.interp(load, lam, w))


def yield_deflection(p: Pi4) -> float:
    """Deflection [mm] of the reference when the steel first yields."""
    r = p.reference.results
    w, lam = load_deflection(r, MID)
    return float(np.interp(first_event(r, "steel_yields"), lam, w))


def connectors_elastic_until(p: Pi4) -> float:
    """Deflection [mm] of the 12-element uncoupled and coupled runs before any connector yields."""
    out = np.inf
    for r in (p.db[12].results, p.coupled.results):
        w, lam = load_deflection(r, MID)
        out = min(out, float(np.interp(first_event(r, "connectors_yield"), lam, w)))
    return out


def findings(p: Pi4) -> dict[str, Any]:
    """The paper's findings, measured on the computed results."""
    ref = load_at(p.reference.results, MID, GRID)
    w_el = elastic_limit(p)
    elastic = GRID[GRID <= w_el]
    ref_el = load_at(p.reference.results, MID, elastic)
    w_y = yield_deflection(p)
    beyond = GRID[GRID >= w_y]
    w_c = connectors_elastic_until(p)
    conn_el = GRID[GRID <= w_c]
    unc, cpl = p.db[12].results, p.coupled.results
    pairs = (("uncoupled", unc), ("coupled", cpl))
    slip_max = {m: float(np.abs(r.node_values("slip")).max()) for m, r in pairs}
    return {
        "elastic_limit_mm": w_el,
        "steel_yield_mm": w_y,
        "connectors_elastic_until_mm": w_c,
        "elastic_max_difference": {
            n: float(np.abs(load_at(p.db[n].results, MID, elastic) / ref_el - 1.0).max()) for n in MESHES
        },
        "db2_minus_reference_beyond_yield_min": float(
            (load_at(p.db[2].results, MID, beyond) - load_at(p.reference.results, MID, beyond)).min()
        ),
        "max_difference": {
            n: float(np.abs(load_at(p.db[n].results, MID, GRID) / ref - 1.0).max()) for n in MESHES
        },
        "db48_vs_reference": float(np.abs(load_at(p.db_fine.results, MID, GRID) / ref - 1.0).max()),
        "locking_free_2_elastic_difference": float(
            np.abs(load_at(p.free2.results, MID, elastic) / ref_el - 1.0).max()
        ),
        "coupled_vs_uncoupled_elastic": float(
            np.abs(load_at(cpl, MID, conn_el) / load_at(unc, MID, conn_el) - 1.0).max()
        ),
        "ultimate": {"uncoupled": float(unc.load_factor.max()), "coupled": float(cpl.load_factor.max())},
        "max_slip_at_ultimate_mm": slip_max,
        "nodal_penetration_mm": {r.label: nodal_penetration(r.results) for r in p.runs()},
        "sampled_penetration_mm": {r.label: float(r.results.max_penetration.max()) for r in p.runs()},
    }


def distributions(r: Any) -> dict[str, np.ndarray]:
    """Slip at the integration points and the gap (uplift) on a fine grid from the element fields."""
    xs = np.linspace(0.0, 5000.0, 501)
    gap = np.array([r.deflection(x, layer="steel") - r.deflection(x, layer="concrete") for x in xs])
    return {"x_slip": r.point_x, "slip": r.point_values("slip"), "x_gap": xs, "gap": gap}


def section(p: Pi4) -> Section:
    """The report section of the study."""
    f = findings(p)
    curves = [*p.db.values(), p.reference]

    def draw_mesh(ax: Any) -> None:
        for rn in curves:
            w, lam = load_deflection(rn.results, MID)
            ax.plot(w, lam / 1e3, label=rn.label, lw=2.0 if rn is p.reference else 1.2)
        ax.set_xlabel("mid-span deflection of the steel [mm]")
        ax.set_ylabel("load P [kN]")
        ax.legend()

    def draw_coupled(ax: Any) -> None:
        for rn in (p.db[12], p.coupled):
            w, lam = load_deflection(rn.results, MID)
            ax.plot(w, lam / 1e3, label=rn.label)
        ax.set_xlabel("mid-span deflection of the steel [mm]")
        ax.set_ylabel("load P [kN]")
        ax.legend()

    def draw_slip(ax: Any) -> None:
        for rn in p.at_load.values():
            d = distributions(rn.results)
            ax.plot(d["x_slip"], d["slip"], label=rn.label.removesuffix(", P = 297 kN"))
        ax.set_xlabel("x [mm]")
        ax.set_ylabel("slip s [mm]")
        ax.legend()

    def draw_gap(ax: Any) -> None:
        for rn in p.at_load.values():
            d = distributions(rn.results)
            ax.plot(d["x_gap"], d["gap"] * 1e3, label=rn.label.removesuffix(", P = 297 kN"))
        ax.axhline(0.0, color="k", lw=0.5)
        ax.set_xlabel("x [mm]")
        ax.set_ylabel("uplift g [µm] (> 0 separation)")
        ax.legend()

    ult = f["ultimate"]
    mesh_rows = [
        [
            p.db[n].label,
            f"{100 * f['elastic_max_difference'][n]:.2f}",
            f"{100 * f['max_difference'][n]:.2f}",
            f"{p.db[n].results.load_factor[-1] / 1e3:.1f}",
            p.db[n].iterations,
        ]
        for n in MESHES
    ]
    body = (
        f"""\
Simply supported, L = 5 m, slab 800 × 100 mm on an IPE400, point load at mid-span on the slab
(paper §3.1). **Materials and connection are reconstructed** (`shared/data/pi4.md`): the paper's
tables are not available, so the curves show the paper's findings, not its numbers. Displacement
control of the slab under the load to 50 mm in 100 steps; contact at the nodes (augmented
Lagrangian, tolerance 1e-3 mm); uncoupled connectors unless stated.

{{fig:pi4_mesh}}

Elastic range: w ≤ {f["elastic_limit_mm"]:.2f} mm (first cracking of the reference).

| mesh | elastic range: max difference to the reference [%] | 0.5–50 mm: max difference [%] \
| P at 50 mm [kN] | Newton iterations |
|---|---|---|---|---|
"""
        + "\n".join("| " + " | ".join(map(str, row)) + " |" for row in mesh_rows)
        + f"""
| {p.reference.label} | — | — | {p.reference.results.load_factor[-1] / 1e3:.1f} | {p.reference.iterations} |

* In the elastic range 4, 8 and 12 DB elements agree with the reference within
  {100 * max(f["elastic_max_difference"][n] for n in (4, 8, 12)):.2f} % (the paper: "essentially the
  same curve"). The 2-element DB mesh is {100 * f["elastic_max_difference"][2]:.2f} % stiffer: slip
  locking of the linear-u element (its slip field cannot follow the exponential slip of partial
  interaction over a 2.5 m element; theory.md §1.5); the locking-free element with the same 2
  elements is within {100 * f["locking_free_2_elastic_difference"]:.2f} %. It is the element's own
  elastic error at this connection stiffness (k = 250 N/mm², αL = 3.7): on an elastic beam of
  PI4's proportions the 2-element DB mesh is as much stiffer than Newmark's closed form
  (`tests/test_validation_pi4.py`); within 1 % it would need αL ≲ 2.5 (k ≲ 110 N/mm²).
* Beyond the first yield of the steel (w = {f["steel_yield_mm"]:.1f} mm) the 2-element DB mesh is
  stiffer than the reference at every deflection (by at least
  {f["db2_minus_reference_beyond_yield_min"] / 1e3:.1f} kN): the linear-u element smears the plastic
  zone at mid-span over its length, and more elements are needed (the paper: 8 or 12).
* 12 DB elements stay within {100 * f["max_difference"][12]:.2f} % of the reference at every
  deflection (largest near the knee of the curve; {100 * f["max_difference"][16]:.2f} % with 16), and
  48 DB elements within {100 * f["db48_vs_reference"]:.2f} %: both elements converge to the same curve.
* Against the bounds of the validation: 1 % in the elastic range holds for 4, 8 and 12 DB elements
  but not for 2 ({100 * f["elastic_max_difference"][2]:.2f} %, the element's elastic error above),
  and 2 % at every deflection does not hold for 12 DB elements
  ({100 * f["max_difference"][12]:.2f} %, between the first yield and the knee, where yielding
  spreads from mid-span and the axial strain of each layer varies along an element more than the
  linear-u element's constant axial strain can follow); it holds for 16. Neither depends on the
  step size or the reference mesh, and the inputs are fixed by the data file, so these are
  properties of the paper's element with these inputs, not errors of the model.

{{fig:pi4_coupled}}

Coupled (circular shear–tension interaction) and uncoupled connectors agree within
{f["coupled_vs_uncoupled_elastic"]:.1e} (relative) while every connector is elastic (w ≤
{f["connectors_elastic_until_mm"]:.1f} mm). At 50 mm: P = {ult["uncoupled"] / 1e3:.1f} kN
(uncoupled) and {ult["coupled"] / 1e3:.1f} kN (coupled); largest slip
{f["max_slip_at_ultimate_mm"]["uncoupled"]:.4f} mm and {f["max_slip_at_ultimate_mm"]["coupled"]:.4f} mm.
With the reconstructed stud data the slab hardly lifts off, so the studs carry little tension and
the interaction changes the response only slightly.

{{fig:pi4_slip}}

{{fig:pi4_uplift}}

Penetration (largest over all steps) at the contact points, which the augmented Lagrangian
enforces, and sampled between the nodes (21 points per element; the cubic Hermite fields of the two
layers may cross between contact points, more so on coarse meshes):

"""
        + penetration_table(f)
    )
    figures = [
        Figure(
            "pi4_mesh",
            "PI4 (reconstructed inputs): load against mid-span deflection for 2, 4, 8, 12 and 16 DB elements "
            "and the converged reference (paper Fig. 7). Coarse DB meshes are too stiff beyond yield.",
            draw_mesh,
        ),
        Figure(
            "pi4_coupled",
            "PI4 (reconstructed inputs): coupled and uncoupled connector models, 12 DB elements.",
            draw_coupled,
        ),
        Figure(
            "pi4_slip",
            "PI4 (reconstructed inputs): slip along the beam at P = 297 kN, 12 DB elements "
            "(uncoupled, coupled) and the reference (paper Fig. 8).",
            draw_slip,
        ),
        Figure(
            "pi4_uplift",
            "PI4 (reconstructed inputs): uplift along the beam at P = 297 kN, 12 DB elements and the "
            "reference (paper Fig. 9); positive = separation, the layers do not penetrate.",
            draw_gap,
        ),
    ]
    tables = {"pi4_load_deflection": curves_table([*curves, p.db_fine, p.coupled], MID)}
    return Section("PI4: simply supported beam (paper §3.1)", body, figures, tables, f)
