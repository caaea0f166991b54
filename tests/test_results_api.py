"""The Results API: fields between the nodes (value_at), histories with their coordinates, tidy
tables and the key-number summary.

value_at is checked against independent references: the Newmark closed form under a uniform
load (mid-span between nodes with 15 elements), exact reproduction of polynomial fields of the
element's degree, and the element's own nodal and integration-point values.
"""

import copy
import json
import math
import sys

import numpy as np
import pytest
from conftest import EXAMPLES, pi4_spec

import slipbeam
from slipbeam import _core
from slipbeam.output import summary_document
from slipbeam.results import CONNECTOR_FIELDS, NODE_FIELDS, POINT_FIELDS, STEP_FIELDS, Results

# Newmark beam of tests/conftest.py: EA, EI of both layers, d = h_a + h_b, k; closed form of
# crates/slipbeam-core/src/analytical/newmark.rs (uniform load q downward).
L, EA_A, EI_A, EA_B, EI_B, D, K = (
    5000.0,
    210e3 * 8446.0,
    210e3 * 2.313e8,
    30e3 * 80e3,
    30e3 * 800e6 / 12,
    250.0,
    100.0,
)
EA_S = 1.0 / (1.0 / EA_A + 1.0 / EA_B)
EI_0 = EI_A + EI_B
EI_INF = EI_0 + EA_S * D * D
ALPHA = math.sqrt(K * EI_INF / (EA_S * EI_0))
C = D * EA_S / EI_INF


def newmark_uniform_deflection(q: float, x: np.ndarray) -> np.ndarray:
    cosh = np.cosh(ALPHA * (x - L / 2)) / np.cosh(ALPHA * L / 2)
    return q * x * (L**3 - 2 * L * x * x + x**3) / (24 * EI_INF) + C * C * q / K * (
        x * (L - x) / 2 - (1 - cosh) / ALPHA**2
    )


def newmark_uniform_slip(q: float, x: np.ndarray) -> np.ndarray:
    return -C * q / K * ((L / 2 - x) + np.sinh(ALPHA * (x - L / 2)) / np.cosh(ALPHA * L / 2) / ALPHA)


def run_with_spec(spec: dict) -> Results:
    return slipbeam.Model.from_dict(spec).run()


@pytest.fixture(scope="module")
def pi4(request):
    """PI4 (fibre sections, contact, displacement control) to 20 mm in 20 steps."""
    return run_with_spec(pi4_spec(request.config.rootpath))


@pytest.fixture(scope="module")
def newmark(request):
    return run_with_spec(slipbeam.Model.from_file(EXAMPLES / "newmark.toml").spec)


@pytest.fixture
def uniform_spec(newmark_spec):
    spec = copy.deepcopy(newmark_spec)
    spec["loads"] = [{"type": "uniform", "qy": -40.0}]
    spec["mesh"] = {"elements_per_span": 15}  # odd: mid-span lies inside an element
    return spec


# ---------------------------------------------------------------- value_at against references


def test_value_at_matches_the_newmark_closed_form_between_the_nodes(uniform_spec):
    r = slipbeam.run(uniform_spec)
    xs = np.array([2500.0, 1234.5, 4321.0, 777.0])
    assert not np.isin(xs, r.x).any()
    exact = newmark_uniform_deflection(40.0, xs)
    w = -r.value_at("v_a", xs)
    assert w == pytest.approx(exact, rel=2e-5)
    # Hermite, not a chord between the nodes: the chord is a thousand times further off
    chord = -np.interp(xs, r.x, r.node_values("v_a"))
    assert np.abs(chord / exact - 1).max() > 1e-3
    assert r.deflection(2500.0) == pytest.approx(w[0], rel=1e-14)
    assert r.value_at("slip", xs) == pytest.approx(newmark_uniform_slip(40.0, xs), abs=1e-4)


@pytest.mark.parametrize("kinematics", ["linear", "corotational"])
@pytest.mark.parametrize("axial", ["quadratic", "linear"])
def test_value_at_reproduces_the_element_fields(uniform_spec, axial, kinematics):
    """value_at (the core's element interpolation, with the bubbles) against the element's own
    evaluations: the nodal DOFs, and the slip and gap the element and its constraint computed
    at the integration points (5 Gauss–Lobatto points: arbitrary ξ inside the element) while
    they integrated; to 1e-12 of each field's largest value (of the deflection for the gap, a
    difference of deflections). Co-rotational: the gap of the fields is the rotation-consistent
    measure of the contact (the integration-point strain g is the chord-normal one the
    connectors see), so it is compared with the contact gap at the same points. With linear
    kinematics also du/dx = ε and dv/dx = θ."""
    uniform_spec["element"] = {"axial": axial}
    uniform_spec["kinematics"] = kinematics
    uniform_spec["loads"] = [{"type": "uniform", "qy": -400.0}]  # rotations ~1e-2 rad
    uniform_spec["contact"] = {"points": "integration_points"}
    r = slipbeam.run(uniform_spec)
    for f in NODE_FIELDS:
        ref = r.node_values(f)
        assert np.allclose(r.value_at(f, r.x), ref, rtol=0, atol=1e-12 * np.abs(ref).max()), f
    # per element (at a shared Lobatto point the co-rotational frames of the two elements differ)
    fields = r.fields_at(r.point_element, r.point_xi)
    assert np.array_equal(r.contact_values("x"), r.point_x)
    assert np.array_equal(r.contact_values("element"), r.point_element)
    reference = {"slip": r.point_values("slip"), "gap": r.contact_values("gap")}
    scale = {"slip": np.abs(reference["slip"]).max(), "gap": np.abs(r.node_values("v_a")).max()}
    for f in ("slip", "gap"):
        got = fields[:, NODE_FIELDS.index(f)]
        assert np.abs(got).max() > 1e-6, f  # not trivially zero
        assert np.allclose(got, reference[f], rtol=0, atol=1e-12 * scale[f]), f
    if kinematics == "corotational":
        return
    for f in ("slip", "gap"):  # value_at at x is the same evaluation
        assert np.allclose(r.value_at(f, r.point_x), r.point_values(f), rtol=0, atol=1e-12 * scale[f]), f
    inner = (r.point_xi > 0) & (r.point_xi < 1)
    xp, h = r.point_x[inner], 1e-3
    for u, eps in (("u_a", "eps_a"), ("u_b", "eps_b")):  # du/dx = ε, with the bubble
        du = (r.value_at(u, xp + h) - r.value_at(u, xp - h)) / (2 * h)
        assert np.allclose(du, r.point_values(eps)[inner], rtol=0, atol=1e-9 * np.abs(du).max())
    dv = (r.value_at("v_b", xp + h) - r.value_at("v_b", xp - h)) / (2 * h)
    assert np.allclose(dv, r.value_at("theta_b", xp), rtol=0, atol=1e-9 * np.abs(dv).max())
    if axial == "linear":  # no bubble: u linear between the nodes
        assert np.allclose(r.value_at("u_a", xp), np.interp(xp, r.x, r.node_values("u_a")), atol=1e-14)


@pytest.mark.parametrize("rule", [("gauss_lobatto", 5), ("gauss_legendre", 3)])
def test_polynomial_fields_are_interpolated_exactly(newmark_spec, rule):
    """Fields of the element's degree are reproduced: u linear, v cubic with θ = v', and a linear
    integration-point field (extrapolated to the element ends for Gauss–Legendre points)."""
    newmark_spec["element"] = {"integration": {"rule": rule[0], "points": rule[1]}}
    raw = copy.deepcopy(_core.run(json.dumps(slipbeam.Model.from_dict(newmark_spec).spec)))
    x, xp = raw["node_x"], raw["point_x"]
    nodes, points = raw["nodes"][-1], raw["points"][-1]
    nodes[:, NODE_FIELDS.index("u_a")] = 0.1 + 2e-4 * x
    raw["bubbles"][-1] = 0.0  # u linear: no bubble
    points[:, POINT_FIELDS.index("eps_a")] = 2e-4
    nodes[:, NODE_FIELDS.index("v_a")] = 1.0 + 1e-3 * x - 2e-7 * x**2 + 3e-11 * x**3
    nodes[:, NODE_FIELDS.index("theta_a")] = 1e-3 - 4e-7 * x + 9e-11 * x**2
    points[:, POINT_FIELDS.index("M_a")] = 5e6 - 1.5e3 * xp
    r = Results(raw)
    xs = np.random.default_rng(7).uniform(0.0, 5000.0, 200)
    assert np.allclose(r.value_at("u_a", xs), 0.1 + 2e-4 * xs, rtol=1e-12)
    assert np.allclose(r.value_at("v_a", xs), 1.0 + 1e-3 * xs - 2e-7 * xs**2 + 3e-11 * xs**3, rtol=1e-12)
    assert np.allclose(r.value_at("theta_a", xs), 1e-3 - 4e-7 * xs + 9e-11 * xs**2, rtol=1e-10)
    ends = np.append(xs, x)
    assert np.allclose(r.value_at("M_a", ends), 5e6 - 1.5e3 * ends, rtol=1e-12)


@pytest.mark.parametrize(
    ("element", "xi", "message"),
    [
        ([-1], [0.5], "element = -1 is not an element index"),
        ([1e9], [0.5], "is not an element index"),
        ([0.5], [0.5], "element = 0.5 is not an element index"),
        ([float("nan")], [0.5], "element = nan is not an element index"),
        ([0], [1.5], "xi = 1.5 is outside the element"),
        ([0], [float("nan")], "xi = nan is outside the element"),
        ([0, 1], [0.5], "differ in length"),
    ],
)
def test_fields_at_refuses_what_is_not_a_point_of_an_element(newmark, element, xi, message):
    with pytest.raises(ValueError, match=message):
        newmark.fields_at(element, xi)


def test_value_at_shapes_and_errors(newmark):
    assert isinstance(newmark.value_at("v_a", 1000.0), float)
    grid = np.linspace(0, 5000, 12).reshape(3, 4)
    assert newmark.value_at("M_a", grid).shape == (3, 4)
    with pytest.raises(ValueError, match="outside the beam"):
        newmark.value_at("v_a", [100.0, 5001.0])
    with pytest.raises(KeyError, match="unknown field"):
        newmark.value_at("w", 100.0)
    with pytest.raises(ValueError, match="outside the beam"):  # deflection keeps its behaviour
        newmark.deflection(-1.0)


# ---------------------------------------------------------------- histories and coordinates


def test_histories_with_their_coordinates(pi4):
    n = pi4.n_steps
    assert pi4.history("v_a").shape == (n, len(pi4.x))
    assert np.array_equal(pi4.history("slip")[5], pi4.node_values("slip", 5))
    assert np.array_equal(pi4.history("M_b", "points")[3], pi4.point_values("M_b", 3))
    assert np.array_equal(pi4.history("shear", "connectors")[-1], pi4.connector_values("shear"))
    assert np.array_equal(pi4.history("force", "contact")[-1], pi4.contact_values("force"))
    assert np.array_equal(pi4.history("stress", "fibers", "steel")[2], pi4.fiber_values("steel", "stress", 2))
    assert np.array_equal(pi4.history("load_factor", "steps"), pi4.load_factor)
    pts = pi4.coordinates("points")
    assert np.array_equal(pts["x"], pi4.point_x) and pts["point"].max() == 4
    assert np.allclose(pi4.x[pi4.elements[pts["element"], 0]] + pts["xi"] * 5000 / 12, pi4.point_x)
    fib = pi4.coordinates("fibers", "concrete")
    assert fib["y"].shape == fib["area"].shape and fib["concrete"].sum() == 20
    assert np.array_equal(pi4.coordinates("connectors")["x"], pi4.connector_values("x"))
    assert pi4.total_load() == pytest.approx(pi4.load_factor, rel=1e-6)  # reference load 1 N
    assert pi4.history_at("v_b", 2500.0)[-1] == pytest.approx(-20.0, rel=1e-9)
    with pytest.raises(KeyError):
        pi4.history("nope", "points")


def test_model_facts(pi4, newmark):
    assert pi4.control_point() == (2500.0, "concrete")
    assert pi4.layer_offsets() == pytest.approx((200.0, 50.0))  # IPE400 (400/2) and the 100 mm slab
    assert newmark.layer_offsets() == (200.0, 50.0)  # given in the model
    assert pi4.connector_strength() == pytest.approx((102e3 / 400, 127.6e3 / 400))  # smeared per mm
    assert newmark.connector_strength() is None  # linear connector laws have no strength
    bare = Results(pi4._raw)  # no spec: what the core resolved is still there
    assert bare.control_point() == (2500.0, "steel")
    assert bare.layer_offsets() == pi4.layer_offsets()
    assert bare.connector_strength() == pi4.connector_strength()
    assert pi4.nearest_point(2500.0) in np.nonzero(pi4.point_x == 2500.0)[0]
    assert pi4.point_element[pi4.nearest_point(2500.0)] == 6  # the element value_at uses


# ---------------------------------------------------------------- summary


def test_summary_dict(pi4):
    d = pi4.summary_dict()
    json.dumps(d, allow_nan=False)
    assert d["peak_load_factor"] == pi4.load_factor.max() and d["peak_step"] == pi4.n_steps - 1
    assert d["deflection_at_peak_mm"] == pytest.approx(20.0, rel=1e-9)  # the controlled DOF
    assert (d["control_x_mm"], d["control_layer"]) == (2500.0, "concrete")
    assert d["peak_total_load_N"] == pytest.approx(d["peak_load_factor"], rel=1e-6)
    gaps = pi4.history("gap")
    assert d["max_uplift_mm"] == gaps.max() > 0
    assert gaps[d["max_uplift_step"]][list(pi4.x).index(d["max_uplift_x_mm"])] == d["max_uplift_mm"]
    assert d["max_nodal_penetration_mm"] == pytest.approx(max(0.0, -gaps.min()))
    assert d["max_abs_slip_all_steps_mm"] == np.abs(pi4.history("slip")).max()
    first = d["first_yield"]
    assert first["kind"] == "steel_yields" and first["layer"] == "steel"
    # at the governing point: under the load, where statics puts the largest moment; the span of
    # the yielded points is symmetric about it (a symmetric beam and mesh)
    assert first["what"].startswith("steel yields at x = 2500 mm") and first["x"] == 2500.0
    assert first["x_start"] + first["x_end"] == pytest.approx(5000.0, abs=1e-6) and first["count"] >= 1
    assert first["x"] in pi4.point_x  # at an integration point, not parsed from the sentence
    assert first["load_factor"] == next(e["load_factor"] for e in pi4.events if "yield" in e["what"])
    assert d["first_nonlinearity"]["what"].startswith("concrete cracks")
    assert pi4.first_event("connectors yield")["step"] > first["step"]
    assert pi4.first_event("concrete crushes") is None
    assert summary_document(pi4) == d  # summary.json is this dict
    text = pi4.summary()
    assert f"load factor {pi4.load_factor[-1]:.6g}" in text and "sum of vertical reactions" in text


def test_summary_of_the_elastic_example(newmark):
    d = newmark.summary_dict()
    assert d["max_deflection_mm"] == pytest.approx(4.1297, abs=1e-4)
    assert d["first_yield"] is None and d["first_nonlinearity"] is None
    assert "max deflection (steel): 4.1297 mm at x = 2500 mm" in newmark.summary()


# ---------------------------------------------------------------- tables


def test_to_dataframe(pi4):
    pytest.importorskip("pandas")
    n = pi4.n_steps
    df = pi4.to_dataframe("nodes")
    assert list(df.columns[:4]) == ["step", "load_factor", "x", "node"] and len(df) == n * len(pi4.x)
    for f in NODE_FIELDS:
        assert np.array_equal(df[df.step == 7][f].to_numpy(), pi4.node_values(f, 7)), f
    assert np.array_equal(df[df.step == 7]["x"].to_numpy(), pi4.x)
    pts = pi4.to_dataframe("points")
    assert list(pts.columns) == ["step", "load_factor", "x", "element", "point", *POINT_FIELDS]
    assert np.array_equal(pts[pts.step == n - 1]["N_a"].to_numpy(), pi4.point_values("N_a"))
    con = pi4.to_dataframe("connectors")
    assert set(CONNECTOR_FIELDS) <= set(con.columns) and {"shear_status", "uplift_status"} <= set(con.columns)
    assert (con[con.step == n - 1]["shear_status"] == [s for s, _ in pi4.connector_status()]).all()
    ct = pi4.to_dataframe("contact")
    assert list(ct.columns) == ["step", "load_factor", "x", "element", "weight", "gap", "force", "status"]
    assert ct[ct.step == n - 1]["status"].tolist() == pi4.contact_status()
    st = pi4.to_dataframe("steps")
    assert list(st.columns) == ["step", *STEP_FIELDS] and len(st) == n
    assert np.array_equal(st["iterations"].to_numpy(), pi4.iterations)
    fib = pi4.to_dataframe("fibers")
    n_fib = len(pi4.fiber_layout("steel")["y"]) + len(pi4.fiber_layout("concrete")["y"])
    assert len(fib) == n * len(pi4.point_x) * n_fib
    one = fib[(fib.step == 3) & (fib.layer == "steel") & (fib.element == 2) & (fib.point == 1)]
    k = int(np.nonzero((pi4.point_element == 2) & (pi4.point_index == 1))[0][0])
    assert np.array_equal(one["stress"].to_numpy(), pi4.fiber_values("steel", "stress", 3)[k])
    assert np.array_equal(one["y"].to_numpy(), pi4.fiber_layout("steel")["y"])
    re = pi4.to_dataframe("reactions")
    assert len(re) == n * len(pi4.restraints) and re["value"].iloc[-1] == pi4.reactions()[-1]["value"]
    with pytest.raises(ValueError, match="unknown kind"):
        pi4.to_dataframe("elements")


def test_to_dataframe_without_pandas(pi4, monkeypatch):
    monkeypatch.setitem(sys.modules, "pandas", None)
    with pytest.raises(ImportError, match=r"to_dataframe needs pandas: pip install pandas"):
        pi4.to_dataframe("nodes")
