"""The Sheehan, Dai & Lam (2018) programme of the validation suite
(``slipbeam.validation.sheehan``): the data read by hand, the model's pieces against hand values,
the dead-load state of the run against the closed form, and the suite's interface.

References, all independent of the program: the file's numbers typed in here; the plates' area,
centroid and I by the parallel-axis theorem; the fibres' sums with the midpoint rule's own I of a
plate in n layers, b t³/12 (1 − 1/n²); the dead-load deflection of the bare steel 5 q L⁴/(384 E I)
(exact at the nodes of cubic elements under a uniform load: 1e-8 with linear kinematics; the
rule's co-rotational run adds terms of the order of the end rotation squared, ≈ 7e-5: 5e-4);
statics of the eight point loads (their sum and the mid-span moment W L/8); the ACI pull-out
strength ψ 8 π (d_h² − d²)/4 f_c. The accuracy of the predictions is not asserted here (the
suite's test does that); the numbers are in the module's discussion.
"""

import inspect
import math

import numpy as np
import pytest

from slipbeam.validation import connectors, sheehan
from slipbeam.validation import suite as suite_

L = 11_200.0  # span [mm], the file's
B = 2_800.0  # slab width = tributary width [mm]


def test_levels_and_readings_by_hand():
    m = sheehan.measured()
    assert list(m["levels"]) == [3.0, 5.0, 7.5, 10.0, 12.0, 15.0, 18.0]
    # W = q [kN/m²] × 2.8 m × 11.2 m: 3 kN/m² is 94.08 kN, 18 kN/m² 564.48 kN
    assert m["load"][0] == pytest.approx(94_080.0, rel=1e-12)
    assert m["ultimate"] == pytest.approx(564_480.0, rel=1e-12)
    # the cumulative rows (the rule's reading), typed in from the file
    assert list(m["deflection"]) == [11.2, 19.5, 31.9, 46.2, 64.8, 94.0, 215.0]
    assert list(m["slip"]) == [0.017, 0.062, 0.3, 1.52, 3.04, 5.75, 19.21]
    assert m["failure_deflection"] == 215.0 and list(m["failure"]) == [False] * 6 + [True]
    # the file's moments are w L²/8 of the level: 3 kN/m² → 8.4 kN/m × 11.2² / 8 = 131.712 kNm
    assert sheehan._data()["beams"][sheehan.BEAM]["measured"][0]["moment_knm"] == pytest.approx(131.712)
    # what the docstring says of the rows: each cumulative slip is the cycle's maximum plus the
    # residual slips of the earlier cycles, to 0.02 mm
    earlier = np.concatenate([[0.0], np.cumsum(m["slip_residual"])[:-1]])
    assert np.max(np.abs(m["slip_cycle"] + earlier - m["slip"])) <= 0.02 + 1e-12


def test_geometry_and_plates_by_hand():
    g = sheehan.geometry()
    assert (g["span"], g["d"], g["width"], g["depth"], g["rib_depth"], g["spacing"]) == (
        L,
        450.0,
        B,
        150.0,
        80.0,
        300.0,
    )
    s = sheehan.steel_section()
    # A = 180·15 + 425·10 + 180·10 = 8750 mm² (the file's As)
    assert s["A"] == 8750.0 == s["A_file"]
    z = (2700.0 * 7.5 + 4250.0 * 227.5 + 1800.0 * 445.0) / 8750.0
    i = (
        180.0 * 15.0**3 / 12 + 2700.0 * (7.5 - z) ** 2
        + 10.0 * 425.0**3 / 12 + 4250.0 * (227.5 - z) ** 2
        + 180.0 * 10.0**3 / 12 + 1800.0 * (445.0 - z) ** 2
    )  # fmt: skip
    assert s["z"] == pytest.approx(z, rel=1e-12) and s["I"] == pytest.approx(i, rel=1e-12)


def test_steel_fibres_per_plate():
    fib = sheehan.steel_fibres()
    assert len(fib) == 4 + 16 + 4
    a = sum(f["area"] for f in fib)
    assert a == pytest.approx(8750.0, rel=1e-12)
    # about mid-depth (the reference axis, 225 mm above the underside)
    first = sum(f["area"] * f["y"] for f in fib)
    assert first == pytest.approx(8750.0 * (sheehan.steel_section()["z"] - 225.0), rel=1e-12)
    own = [(180.0, 15.0, 4), (10.0, 425.0, 16), (180.0, 10.0, 4)]
    centre = [7.5 - 225.0, 227.5 - 225.0, 445.0 - 225.0]
    i_hand = sum(
        b * t**3 / 12 * (1 - 1 / n**2) + b * t * c**2 for (b, t, n), c in zip(own, centre, strict=True)
    )
    assert sum(f["area"] * f["y"] ** 2 for f in fib) == pytest.approx(i_hand, rel=1e-12)
    # each plate in its own material: the 15 mm bottom flange 400 MPa, the 10 mm plates 440 MPa
    fy = [f["material"]["fy"] for f in fib]
    assert fy == [400.0] * 4 + [440.0] * 20
    law = fib[0]["material"]
    assert law["eps_sh"] == pytest.approx(10 * 400.0 / 210_000.0) and law["Esh"] == pytest.approx(4200.0)
    assert law["fu"] == pytest.approx(480.0)


def test_slab_loads_and_studs():
    spec = sheehan.spec()
    slab = spec["layers"]["concrete"]["section"]
    assert slab["type"] == "deck_slab" and slab["ribs"] == "transverse"
    assert slab["material"] == {"type": "concrete_ec2", "fcm": 20.0}  # 0.8 × the 25 MPa cube
    bar = slab["rebars"][0]
    assert bar["area"] == pytest.approx(193.0 * 2.8, rel=1e-12) and bar["from_top"] == 28.5
    # the eight points: at L/16, 3L/16, …, each an eighth of the reference load 1 N
    stage = spec["stages"][1]
    pts = stage["loads"]
    assert [p["x"] for p in pts] == pytest.approx([700.0 * k for k in (1, 3, 5, 7, 9, 11, 13, 15)])
    assert sum(-p["fy"] for p in pts) == pytest.approx(1.0, rel=1e-12)
    # statics: mid-span moment of a unit total load, W/2 · L/2 − Σ_left P (L/2 − x) = W L/8
    moment = 0.5 * L / 2 - sum(-p["fy"] * (L / 2 - p["x"]) for p in pts if p["x"] < L / 2)
    assert moment == pytest.approx(L / 8, rel=1e-12)
    # one stud per rib, 37 at 300 mm centred on the span: 200 mm from each support
    xs = spec["connection"]["studs"]["positions"]
    assert len(xs) == 37 and xs[0] == pytest.approx(200.0) and xs[-1] == pytest.approx(11_000.0)
    assert np.allclose(np.diff(xs), 300.0)
    # dead load by hand: 77 kN/m³ × 8750 mm² and 25 kN/m³ × 2800 × (150 − 40) mm
    q = sheehan.dead_load()
    assert q["steel"] == pytest.approx(0.67375) and q["slab"] == pytest.approx(7.7)
    assert stage["activate"] == ["slab", "connection"]


def test_the_stud_law_is_the_suite_rule():
    """The rule's connector is the suite's stud function of the push-out values alone: the same
    inputs give the same law, and no beam name is in it."""
    law = sheehan.connector()
    vu = 1.4 * 8 * math.pi * (32.0**2 - 19.0**2) / 4 * 20.0  # ACI pull-out by hand, 116.64 kN
    assert law == connectors.stud(connectors.PushOut(ultimate=68e3, stiffness=70e3), vu)
    assert law["shear"] == {"type": "elastic_plastic", "k": 70e3, "du": 68e3}
    assert law["uplift"]["vu"] == pytest.approx(vu, rel=1e-12)
    assert sheehan.BEAM not in inspect.getsource(sheehan.connector)
    assert sheehan.BEAM not in inspect.getsource(sheehan.spec)


def test_hand_helpers():
    # the eight-point deflection formula against the uniform load's in the limit of many points
    ei = 2.0e14
    uniform = 5 * 94_080.0 / L * L**4 / (384 * ei)
    assert sheehan.point_load_deflection(94_080.0, ei, n=2000) == pytest.approx(uniform, rel=1e-6)
    # one point at mid-span: P L³/(48 E I)
    assert sheehan.point_load_deflection(1e5, ei, n=1) == pytest.approx(1e5 * L**3 / (48 * ei), rel=1e-12)
    # the dead-load deflection 5 q L⁴/(384 E I) with the plates' I
    q = 0.67375 + 7.7
    w = 5 * q * L**4 / (384 * 210_000.0 * sheehan.steel_section()["I"])
    assert sheehan.dead_deflection_by_hand() == pytest.approx(w, rel=1e-12)


@pytest.fixture(scope="module")
def rows() -> list[suite_.BeamResult]:
    return sheehan.suite(quick=True)


def test_suite_interface(rows):
    assert len(rows) == 1
    row = rows[0]
    assert row.programme == "sheehan" and sheehan.BEAMS == (row.beam,)
    for q in ("deflection", "slip"):
        assert tuple(c.level for c in row.get(q)) == sheehan.LEVELS
    assert sheehan.LEVELS[2] == "q = 7.5 kN/m²"
    assert row.completed, row.stopped
    assert [c.quantity for c in row.comparisons].count("deflection") == 7
    assert len(row.get("slip")) == 7 and len(row.get("stiffness")) == 1 and len(row.get("ultimate")) == 1
    m = sheehan.measured()
    assert [c.measured for c in row.get("deflection")] == list(m["deflection"])
    assert [c.measured for c in row.get("slip")] == list(m["slip"])
    assert row.get("stiffness")[0].measured == pytest.approx(94_080.0 / 11.2, rel=1e-12)
    assert row.get("ultimate")[0].measured == pytest.approx(564_480.0, rel=1e-12)
    # the run reaches the measured deflection range: every level is read
    assert all(c.predicted is not None for c in row.comparisons)
    assert row.predicted.deflection.max() >= 215.0
    text = sheehan.discussion(rows)
    first = row.get("deflection")[0]
    assert first.error is not None and f"3: {100 * first.error:+.0f} %" in text


def test_dead_load_state_against_the_closed_form(rows):
    """The end of stage 1 (the dead load on the bare steel, elastic there: σ ≈ 120 MPa) against
    5 q L⁴/(384 E I) with the fibres' own I (the midpoint rule's, exact for the fibres)."""
    from slipbeam.validation.common import run

    rn = run("sheehan dead load", sheehan.spec())
    r = rn.results
    end = r.stage_end(0)
    own = [(180.0, 15.0, 4, 7.5), (10.0, 425.0, 16, 227.5), (180.0, 10.0, 4, 445.0)]
    z = sheehan.steel_section()["z"]
    i_fib = sum(b * t**3 / 12 * (1 - 1 / n**2) + b * t * (c - z) ** 2 for b, t, n, c in own)
    q = sum(sheehan.dead_load().values())
    w = 5 * q * L**4 / (384 * 210_000.0 * i_fib)
    # the run is co-rotational (nonlinear laws): its geometric terms are of the order of the end
    # rotation squared, θ² = (16 w/(5 L))² ≈ 7e-5, so 5e-4
    assert r.deflection(L / 2, end, layer="steel") == pytest.approx(w, rel=5e-4)
    assert float(r.fiber_values("steel", "stress", end).max()) < 400.0
    # with linear kinematics the closed form holds to the solver's convergence
    linear = run("sheehan dead load, linear kinematics", {**sheehan.spec(), "kinematics": "linear"}).results
    assert linear.deflection(L / 2, linear.stage_end(0), layer="steel") == pytest.approx(w, rel=1e-8)
