"""slipbeam against OpenSeesPy on one PI4-size composite beam: the same answer, then the time.

Install and run (Linux, Python 3.10+; slipbeam installed)::

    pip install openseespy==3.7.1.2
    python bench/opensees_pi4.py               # equivalence, timing, accuracy-for-cost tables
    python bench/opensees_pi4.py --check-only  # equivalence only (a few seconds)

OpenSeesPy's ``opensees.so`` needs the libraries bundled in ``site-packages/openseespylinux/lib``;
:func:`opensees` preloads them with ctypes, so ``LD_LIBRARY_PATH`` need not be set.
:func:`equivalence` returns the largest relative load difference of the two codes (for a test).
The OpenSees model is :func:`slipbeam.opensees.equivalent` of the slipbeam model (the same
calls that ``Model.to_opensees()`` writes as a script); only the alternative connectors
(``"link"``, ``"rigid"``, ``"arms"``) are built here.

The mechanical model (both codes; N, mm, MPa):

* simply supported, L = 5000 mm (pin at x = 0, roller at x = L, on the steel), point load on the
  slab at mid-span; displacement control of the slab's mid-span deflection to -50 mm in 100
  equal steps, full Newton;
* steel IPE400 (h 400, b 180, t_w 8.6, t_f 13.5, r 21) as slipbeam's catalogue fibres (4 layers
  per flange, 16 in the web, the root fillets as two lumped fibres; OpenSees gets the same
  fibres, read from slipbeam's core), bilinear with kinematic hardening E = 210 000,
  f_y = 240, post-yield slope E_h = 1050: slipbeam ``steel_bilinear`` Eh = E_h, OpenSees
  ``Steel01(f_y, E, b)`` with b = E_h / E = 0.005 -- both take the post-yield *tangent*
  (bilinear.rs derives the plastic modulus H = E E_h / (E - E_h) itself; Eh = b E / (1 - b)
  would give a wrong slope);
* slab 800 x 100 in 20 elastic fibre layers (E = 32 000) and two rebar layers of 628 mm2, 25 mm
  from each face (E = 200 000, f_y = 500, E_h = 2000, i.e. ``Steel01(500, 2e5, 0.01)``);
* reference axes at the steel centroid and the slab mid-depth: h_a = 200, h_b = 50, d = 250 mm;
* 12 discrete stud rows at x = (2k + 1) L / 24 = 208.3, 625, ..., 4791.7 mm (spacing 416.7 mm:
  the uniform layout nearest PI4's 400 mm that puts every stud and the mid-span on nodes of a
  uniform mesh), per stud: shear elastic-perfectly plastic k_s = 100 kN/mm, D_u = 102 kN
  (``elastic_plastic`` / ``ElasticPP``), uplift linear bilateral k_v = 50 kN/mm, no contact;
* elements: slipbeam ``axial = "linear"`` (the paper's DB element) and OpenSees two lines of
  ``dispBeamColumn`` (the same interpolations), 5 Gauss-Lobatto points, co-rotational
  kinematics (``Corotational`` transformations), the same nodes (a multiple of 24 elements).

The studs in OpenSees (``connector="stud"``, the default): one element per stud from the steel
node to the slab node above it -- a ``forceBeamColumn`` of length d, ``Corotational``, with a
single ``UserDefined`` integration point at h_a / d from the steel node (weight 1) and the
section ``Aggregator(P: k_v d, Mz: 1e-9 k_s d^3, Vy: k_s d)``. Three section forces for three basic
forces make it a kinematic map: elongation = gap, h_a theta_i + h_b theta_j of its basic
rotations = slip u_b - u_a + h_a theta_a + h_b theta_b at the interface, and the (almost) free
hinge makes the end moments D h_a and D h_b: the rigid offsets from the layer axes to the
interface are built in, rotate with the stud, and need no constraints or extra nodes. The
``Vy`` law is ``ElasticPP`` in parallel with 1e-10 k_s (a force-based element inverts the
section tangent, which is 0 once ElasticPP yields). Alternatives for comparison: ``"link"``
(``twoNodeLink`` with ``-shearDist``: same offsets, geometrically linear), ``"rigid"``
(``rigidLink('beam')`` to interface nodes + ``zeroLength``, handler ``constraints``), ``"arms"``
(stiff co-rotational elastic beams as offsets + ``zeroLength``).

What it shows (report in the project's notes): with small-displacement kinematics in both codes
the whole nonlinear path agrees to ~1e-12 with the ``link`` and to 6e-11 with the ``stud``
element, whose almost free hinge is the one extra term (laws, fibres, integration, studs and
offsets are the same); with co-rotational kinematics the codes differ by a second-order geometric term that
grows linearly with the deflection in the elastic range (5e-5 at 0.5 mm, 1.2e-3 at 12.5 mm,
within 0.13 % over the path) and does not fall with the mesh: slipbeam measures the slab in the
steel chord's frame with a geometrically linear local element, so the slab force N_b has no
geometric stiffness for the slab's rotation beta relative to the steel chord (energy
N_b L beta^2 / 2 per element, beta = gap difference / L); OpenSees' slab elements have their
own chords. The term vanishes when the layers cannot separate (studs at every node, stiff k_v).
"""

from __future__ import annotations

import argparse
import functools
import os
import statistics
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np

import slipbeam
from slipbeam.opensees import (
    NORM_DISP_INCR,
    REFERENCE_PATTERN,
    TRANSFORMATION,
    Equivalent,
    equivalent,
    load_openseespy,
    run_calls,
)

# ---------------------------------------------------------------------------------------------
# The model's data (N, mm, MPa)
# ---------------------------------------------------------------------------------------------
L = 5000.0
HA, HB = 200.0, 50.0
D = HA + HB
FLANGE_LAYERS, WEB_LAYERS = 4, 16
STEEL = {"E": 210000.0, "fy": 240.0, "Eh": 1050.0}
SLAB_WIDTH, SLAB_DEPTH, SLAB_LAYERS = 800.0, 100.0, 20
CONCRETE_E = 32000.0
REBAR = {"E": 200000.0, "fy": 500.0, "Eh": 2000.0}
REBARS = [(628.0, 25.0), (628.0, 75.0)]  # (area, depth below the top face)
KS, DU, KV = 100.0e3, 102.0e3, 50.0e3  # per stud: N/mm, N, N/mm
N_STUDS = 12
TARGET, STEPS = -50.0, 100
#: slipbeam's Newton tolerances (its defaults): residual and last correction, relative
NEWTON_TOL = 1e-6
#: OpenSees' test: NormDispIncr (mm and rad), comparable in solves per step to slipbeam's
OPS_TOL = NORM_DISP_INCR

#: A mesh: a number of equal elements (two equal halves, as slipbeam meshes a span with a
#: mid-span load), or "studs" = nodes only at the supports, the studs and the mid-span (14).
Mesh = int | str


def stud_positions() -> list[float]:
    """x of the 12 stud rows, (2k + 1) L / 24, computed as slipbeam computes its mesh nodes
    (so that a stud at a node is bit-for-bit at the node)."""
    half = L / 2.0
    out = []
    for k in range(N_STUDS):
        j = 2 * k + 1
        out.append(half * j / 12 if j < 12 else half + half * (j - 12) / 12)
    return out


def node_positions(mesh: Mesh) -> list[float]:
    """Node positions of a mesh (slipbeam's rule: equal elements in each half)."""
    if mesh == "studs":
        return sorted([0.0, L / 2, L, *stud_positions()])
    if not isinstance(mesh, int) or mesh < 2 or mesh % 2:
        raise ValueError(f"mesh must be an even number of elements or 'studs', got {mesh!r}")
    m, half = mesh // 2, L / 2.0
    return [half * k / m for k in range(m)] + [half + half * k / m for k in range(m)] + [L]


def elements(mesh: Mesh) -> int:
    return len(node_positions(mesh)) - 1


@dataclass
class Path:
    """Converged steps: mid-span slab deflection v [mm], load p [N], Newton iterations as the
    code counts them, linear solves (tangent factorisations) per step."""

    v: np.ndarray
    p: np.ndarray
    iterations: np.ndarray
    solves: np.ndarray
    extra: dict[str, Any] = field(default_factory=dict)


# ---------------------------------------------------------------------------------------------
# slipbeam
# ---------------------------------------------------------------------------------------------
def slipbeam_spec(
    mesh: Mesh,
    *,
    kinematics: str = "corotational",
    target: float = TARGET,
    steps: int = STEPS,
    placement: str = "discrete",
    axial: str = "linear",
    tables: bool = True,
) -> dict[str, Any]:
    """The model as a slipbeam dict. ``placement = "smeared"`` spreads the 12 studs uniformly
    (per-stud laws x 12 / L); ``axial = "quadratic"`` is slipbeam's default element. Discrete
    studs need not be at nodes in slipbeam (they are integrated inside the elements).
    ``tables = False`` asks for no field tables (``[output] fields = []``): what the OpenSees
    run records, which is only the mid-span deflection (slipbeam keeps the nodal values of
    every step anyway)."""
    steel = {"type": "steel_bilinear", **STEEL}
    rebar = {"type": "steel_bilinear", **REBAR}
    if placement == "discrete":
        studs = {"per_row": 1, "positions": stud_positions(), "placement": "discrete"}
    else:
        studs = {"per_row": 1, "spacing": L / N_STUDS, "first": L / N_STUDS / 2, "placement": "smeared"}
    loads: list[dict[str, Any]] = [{"type": "point", "x": L / 2, "layer": "concrete", "fy": -1.0}]
    if mesh == "studs":  # zero loads make nodes at the studs
        loads += [{"type": "point", "x": x, "layer": "concrete", "fy": 0.0} for x in stud_positions()]
    return {
        "title": f"PI4-size benchmark, {elements(mesh)} elements, {placement} studs",
        "kinematics": kinematics,
        "beam": {"spans": [L]},
        "layers": {
            "steel": {
                "h": HA,
                "section": {
                    "type": "catalogue",
                    "name": "IPE400",
                    "material": steel,
                    "flange_layers": FLANGE_LAYERS,
                    "web_layers": WEB_LAYERS,
                },
            },
            "concrete": {
                "h": HB,
                "section": {
                    "type": "rectangle",
                    "width": SLAB_WIDTH,
                    "depth": SLAB_DEPTH,
                    "layers": SLAB_LAYERS,
                    "material": {"type": "elastic", "E": CONCRETE_E},
                    "rebars": [{"area": a, "from_top": c, "material": rebar} for a, c in REBARS],
                },
            },
        },
        "connection": {
            "shear": {"type": "elastic_plastic", "k": KS, "du": DU},
            "uplift": {"type": "linear", "k": KV},
            "studs": studs,
        },
        "supports": [{"x": 0.0, "type": "pin"}, {"x": L, "type": "roller"}],
        "loads": loads,
        "mesh": {"elements_per_span": elements(mesh)},
        "element": {"axial": axial, "integration": {"rule": "gauss_lobatto", "points": 5}},
        "analysis": {
            "type": "displacement_control",
            "control": {"x": L / 2, "layer": "concrete", "dof": "v"},
            "target": target,
            "steps": steps,
            "newton": {"tolerance": NEWTON_TOL, "displacement_tolerance": NEWTON_TOL},
        },
        **({} if tables else {"output": {"fields": []}}),
    }


def run_slipbeam(spec: dict[str, Any]) -> Path:
    r = slipbeam.Model.from_dict(spec).run()
    if not r.completed:
        raise RuntimeError(f"slipbeam stopped: {r.stopped}")
    if int(np.sum(r.cuts)):
        raise RuntimeError("slipbeam cut increments: the paths have different steps")
    mid = int(np.argmin(np.abs(r.x - L / 2)))
    v = np.array([r.node_values("v_b", step=s)[mid] for s in range(r.n_steps)])
    # slipbeam counts linear solves, the predictor included
    its = np.asarray(r.iterations)
    return Path(v, np.asarray(r.load_factor), its, its, {"results": r})


# ---------------------------------------------------------------------------------------------
# OpenSeesPy
# ---------------------------------------------------------------------------------------------
_OPS: Any = None


def opensees() -> Any:
    """``openseespy.opensees``, after preloading the shared libraries it bundles."""
    global _OPS
    if _OPS is None:
        _OPS = load_openseespy()
    return _OPS


def build_opensees(
    mesh: Mesh,
    *,
    kinematics: str = "corotational",
    connector: str = "stud",
    constraints: str = "Transformation",
    target: float = TARGET,
    steps: int = STEPS,
) -> int:
    """Builds the model in OpenSees' domain (wiping it first); returns the control node.

    The beam lines, supports, studs and loads are :func:`slipbeam.opensees.equivalent` of
    :func:`slipbeam_spec`. ``connector``: ``"stud"`` (its co-rotational force-based stud
    element), or instead ``"link"`` (``twoNodeLink`` with ``-shearDist``), ``"rigid"``
    (``rigidLink`` + ``zeroLength``, handler ``constraints``: Transformation, Lagrange or
    Penalty) or ``"arms"`` (stiff co-rotational offset beams + ``zeroLength``)."""
    eq = opensees_model(mesh, kinematics, target, steps)
    ops = opensees()
    run_calls(ops, eq.beam)
    if connector == "stud":
        run_calls(ops, eq.studs)
    else:
        alternative_connectors(ops, eq, connector)
    run_calls(ops, eq.solver)
    if connector == "rigid":
        if constraints == "Penalty":
            ops.constraints("Penalty", 1e12, 1e12)
        else:
            ops.constraints(constraints)
    run_calls(ops, eq.reference_loads)
    mid, dof = eq.control
    ops.integrator("DisplacementControl", mid, dof, target / steps)
    ops.analysis("Static")
    return mid


@functools.cache
def opensees_model(mesh: Mesh, kinematics: str, target: float, steps: int) -> Equivalent:
    """:func:`slipbeam.opensees.equivalent` of :func:`slipbeam_spec` (once per model: the
    timings are of OpenSees' build and analysis, as they were when the bench built it itself)."""
    spec = slipbeam_spec(mesh, kinematics=kinematics, target=target, steps=steps)
    return equivalent(slipbeam.Model.from_dict(spec))


def alternative_connectors(ops: Any, eq: Equivalent, connector: str) -> None:
    """The studs as ``twoNodeLink``, ``rigidLink`` + ``zeroLength`` or offset beams +
    ``zeroLength`` (material, transformation, node and element tags clear of ``eq``'s)."""
    xs, transf = eq.x, TRANSFORMATION[eq.kinematics]
    ops.uniaxialMaterial("ElasticPP", 9010, KS, DU / KS)  # shear per stud
    ops.uniaxialMaterial("Elastic", 9011, KV)  # uplift per stud
    steel, slab = eq.steel_nodes, eq.slab_nodes
    if connector == "link":
        for k, i in enumerate(eq.stud_nodes):
            ops.element(
                "twoNodeLink", 5001 + k, steel[i], slab[i], "-mat", 9011, 9010, "-dir", 1, 2,
                "-orient", 0.0, 1.0, 0.0, -1.0, 0.0, 0.0, "-shearDist", HA / D,
            )  # fmt: skip
    elif connector in ("rigid", "arms"):
        ops.geomTransf(transf, 30)
        for k, i in enumerate(eq.stud_nodes):
            a, b = 3001 + k, 4001 + k
            ops.node(a, xs[i], HA)
            ops.node(b, xs[i], HA)
            if connector == "rigid":
                ops.rigidLink("beam", steel[i], a)
                ops.rigidLink("beam", slab[i], b)
            else:
                ops.element("elasticBeamColumn", 6001 + k, steel[i], a, 1e6, STEEL["E"], 1e12, 30)
                ops.element("elasticBeamColumn", 7001 + k, slab[i], b, 1e6, STEEL["E"], 1e12, 30)
            ops.element("zeroLength", 5001 + k, a, b, "-mat", 9010, 9011, "-dir", 1, 2)
    else:
        raise ValueError(f"unknown connector {connector!r}")


def run_opensees(mesh: Mesh, **kw: Any) -> Path:
    steps = kw.get("steps", STEPS)
    mid = build_opensees(mesh, **kw)
    ops = opensees()
    v, p, its = [], [], []
    for _ in range(steps):
        if ops.analyze(1) != 0:
            raise RuntimeError(f"OpenSees failed after {len(v)} steps")
        v.append(ops.nodeDisp(mid, 2))
        p.append(ops.getLoadFactor(REFERENCE_PATTERN))
        its.append(ops.testIter())
    its_a = np.array(its)
    # DisplacementControl.newStep factorises the tangent and solves once before Newton's
    # iterations, which testIter does not count
    return Path(np.array(v), np.array(p), its_a, its_a + 1)


# ---------------------------------------------------------------------------------------------
# Comparison and timing
# ---------------------------------------------------------------------------------------------
def compare(a: Path, b: Path) -> tuple[float, int]:
    """Largest relative load difference |P_a - P_b| / |P_b| at equal deflection, and its step
    (both paths have the same deflection steps: checked)."""
    if len(a.v) != len(b.v) or np.max(np.abs(a.v - b.v)) > 1e-9 * np.max(np.abs(b.v)):
        raise RuntimeError("the two paths do not have the same deflection steps")
    rel = np.abs(a.p - b.p) / np.abs(b.p)
    k = int(np.argmax(rel))
    return float(rel[k]), k


def equivalence(n_elements: int = 24, **kw: Any) -> float:
    """Largest relative difference of the load at equal mid-span deflection between slipbeam and
    OpenSees over the 100 steps to 50 mm, co-rotational, ``n_elements`` a multiple of 24
    (keywords go to :func:`build_opensees`; ``kinematics`` to both)."""
    a = run_slipbeam(slipbeam_spec(n_elements, kinematics=kw.get("kinematics", "corotational")))
    return compare(a, run_opensees(n_elements, **kw))[0]


def median_times(cases: dict[str, Callable[[], Path]], repeat: int) -> dict[str, tuple[float, float, Path]]:
    """(median, min, last path) of the wall time of every case, the cases run alternately."""
    times: dict[str, list[float]] = {k: [] for k in cases}
    paths: dict[str, Path] = {}
    for _ in range(repeat):
        for name, fn in cases.items():
            t0 = time.perf_counter()
            paths[name] = fn()
            times[name].append(time.perf_counter() - t0)
    return {k: (statistics.median(t), min(t), paths[k]) for k, t in times.items()}


def print_timing(res: dict[str, tuple[float, float, Path]], accuracy: dict[str, float] | None = None) -> None:
    head = f"  {'case':44s} {'median s':>9s} {'min s':>8s} {'iters':>6s} {'solves':>7s} {'ms/solve':>9s}"
    print(head + ("  max err" if accuracy else ""))
    for name, (med, lo, p) in res.items():
        solves = int(p.solves.sum())
        its = int(p.iterations.sum())
        line = f"  {name:44s} {med:9.4f} {lo:8.4f} {its:6d} {solves:7d} {1e3 * med / solves:9.3f}"
        print(line + (f"  {100 * accuracy[name]:6.2f} %" if accuracy else ""))


def check(n: int) -> None:
    print(f"Equivalence on {n} elements: largest |P_slipbeam - P_OpenSees| / P_OpenSees at equal deflection")
    print(f"  {'kinematics / OpenSees connector':36s} {'elastic 0.5 mm':>14s} {'path to 50 mm':>14s}  where")
    for kin, con in (
        ("linear", "stud"),
        ("linear", "link"),
        ("corotational", "stud"),
        ("corotational", "link"),
        ("corotational", "arms"),
    ):
        el = compare(
            run_slipbeam(slipbeam_spec(n, kinematics=kin, target=-0.5, steps=1)),
            run_opensees(n, kinematics=kin, connector=con, target=-0.5, steps=1),
        )[0]
        sb = run_slipbeam(slipbeam_spec(n, kinematics=kin))
        os_ = run_opensees(n, kinematics=kin, connector=con)
        e, k = compare(sb, os_)
        where = f"v = {sb.v[k]:.1f} mm, P = {sb.p[k] / 1e3:.2f} / {os_.p[k] / 1e3:.2f} kN"
        print(f"  {kin + ' / ' + con:36s} {el:14.2e} {e:14.2e}  {where}")


def first_within(
    meshes: list[Mesh], run: Callable[[Mesh], Path], ref: Path, tol: float
) -> tuple[Mesh, float]:
    """The first (coarsest) mesh of ``meshes`` whose path is within ``tol`` of ``ref``."""
    for m in meshes:
        err = compare(run(m), ref)[0]
        if err <= tol:
            return m, err
    raise RuntimeError(f"no mesh within {tol}")


def main() -> None:
    parser = argparse.ArgumentParser(description=(__doc__ or "").split("\n")[0])
    parser.add_argument("--check-only", action="store_true", help="the equivalence table only")
    parser.add_argument("--repeat", type=int, default=7, help="timing repetitions (default 7)")
    parser.add_argument("--elements", type=int, default=24, help="mesh of the check (multiple of 24)")
    args = parser.parse_args()
    ops = opensees()
    print(f"slipbeam {slipbeam.__version__} ({os.path.dirname(slipbeam.__file__)}), OpenSees {ops.version()}")
    print(f"{N_STUDS} studs, {STEPS} steps to {TARGET} mm; Newton: slipbeam tolerances {NEWTON_TOL}, ")
    print(f"OpenSees NormDispIncr {OPS_TOL}; solves = linear solves (OpenSees: testIter + 1 per step)\n")
    check(args.elements)
    if args.check_only:
        return

    print(f"\nSame model, {args.repeat} alternating runs, wall time of build + analysis + results")
    cases: dict[str, Callable[[], Path]] = {}
    for n in (24, 96):
        cases[f"slipbeam DB discrete, {n} el."] = lambda n=n: run_slipbeam(slipbeam_spec(n, tables=False))
        cases[f"slipbeam, all tables, {n} el."] = lambda n=n: run_slipbeam(slipbeam_spec(n))
        cases[f"OpenSees dispBeamColumn + stud, {n} el."] = lambda n=n: run_opensees(n)
    res = median_times(cases, args.repeat)
    print_timing(res)
    print("  (slipbeam: no field tables, as OpenSees records none; 'all tables': every table of every step)")
    for n in (24, 96):
        os_ = res[f"OpenSees dispBeamColumn + stud, {n} el."][0]
        sb, sb_all = res[f"slipbeam DB discrete, {n} el."][0], res[f"slipbeam, all tables, {n} el."][0]
        ratio, ratio_all = os_ / sb, os_ / sb_all
        print(f"  {n} elements: OpenSees / slipbeam time = {ratio:.2f} (with all tables {ratio_all:.2f})")

    print("\nAccuracy for cost: coarsest mesh within 1 % of each model's converged reference")
    ref_smeared = run_slipbeam(slipbeam_spec(192, placement="smeared", axial="quadratic"))
    ref_discrete = run_opensees(240)
    ref_db = run_slipbeam(slipbeam_spec(240))
    print(
        "  references (each code's own): slipbeam smeared quadratic 192 el. and DB discrete 240 el.,"
        " OpenSees 240 el.;\n  smeared against discrete differ by"
        f" {100 * compare(ref_smeared, ref_db)[0]:.2f} % at most"
    )
    m_sq, e_sq = first_within(
        [2, 4, 6, 8, 12, 16],
        lambda m: run_slipbeam(slipbeam_spec(m, placement="smeared", axial="quadratic")),
        ref_smeared,
        0.01,
    )
    meshes: list[Mesh] = [2, 4, 6, 8, 12, 16]
    m_sd, e_sd = first_within(meshes, lambda m: run_slipbeam(slipbeam_spec(m)), ref_db, 0.01)
    m_os, e_os = first_within(["studs", 24, 48, 96], run_opensees, ref_discrete, 0.01)
    cases = {
        f"slipbeam default (smeared, quadratic) {elements(m_sq)} el.": lambda: run_slipbeam(
            slipbeam_spec(m_sq, placement="smeared", axial="quadratic", tables=False)
        ),
        f"slipbeam DB discrete {elements(m_sd)} el.": lambda: run_slipbeam(slipbeam_spec(m_sd, tables=False)),
        f"OpenSees dispBeamColumn + stud {elements(m_os)} el.": lambda: run_opensees(m_os),
    }
    res = median_times(cases, args.repeat)
    print_timing(res, dict(zip(res, (e_sq, e_sd, e_os), strict=True)))
    print("  (slipbeam without field tables, as above)")
    t = [r[0] for r in res.values()]
    print(
        f"  OpenSees / slipbeam default time = {t[2] / t[0]:.2f}, OpenSees / slipbeam DB = {t[2] / t[1]:.2f}"
    )


if __name__ == "__main__":
    main()
