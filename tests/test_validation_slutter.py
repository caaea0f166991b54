"""Slutter & Driscoll (1963): the rule of ``slipbeam.validation.slutter`` against values by hand.

References, all independent of the program's output: the published file's numbers re-converted
with the exact unit definitions; the beam formulas of statics (simply supported span, point
loads); the transformed section (full interaction) and the two separate beams (no interaction)
computed here from the layers' own numbers; the authors' printed shear and full-interaction
deflections; the least-squares secant summed by hand. The validation accuracy itself (10 % on
the stiffness) is the suite's to assert, not this file's."""

import inspect
import math
import re

import numpy as np
import pytest

from slipbeam.validation import connectors, slutter
from slipbeam.validation.common import run, variant

IN = 25.4  # mm, exact
LBF = 4.4482216152605  # N, exact (0.45359237 kg × 9.80665 m/s²)
KIP = 1000.0 * LBF
PSI = LBF / IN**2  # MPa
KSI = 1000.0 * PSI


@pytest.fixture(scope="module")
def rows():
    return slutter.suite(quick=True)


# ----------------------------------------------------------------------------- units, geometry
def test_unit_conversions():
    assert slutter.INCH == IN
    assert slutter.KIP == pytest.approx(KIP, rel=1e-14)
    assert slutter.PSI == pytest.approx(PSI, rel=1e-14)
    m = slutter.materials("B7-S1")
    assert m["fc"] == pytest.approx(3300 * PSI, rel=1e-14)  # 22.75 MPa
    assert m["fy_flange"] == pytest.approx(37.4 * KSI, rel=1e-14)
    assert m["fy_web"] == pytest.approx(41.9 * KSI, rel=1e-14)
    assert m["Es"] == pytest.approx(30_000 * KSI, rel=1e-14)  # 206 843 MPa
    assert m["fu"] == pytest.approx(60 * KSI, rel=1e-14)
    # EN 1992-1-1 Table 3.1 at f_cm = f_c: E_cm = 22 000 (f_cm/10)^0.3 MPa
    assert m["Ecm"] == pytest.approx(22_000 * (3300 * PSI / 10) ** 0.3, rel=1e-14)
    d = slutter.measured("B3-S1")
    assert np.allclose(d["load"], np.array([4.9, 9.87, 19.99, 40.04]) * KIP, rtol=1e-14)
    assert np.allclose(d["deflection"], np.array([0.0476, 0.0765, 0.1563, 0.2891]) * IN, rtol=1e-14)
    assert d["cycle_load"] == pytest.approx(40 * KIP) and d["first_slip"] == pytest.approx(50 * KIP)
    assert slutter.measured("B4-S1")["first_slip"] is None
    assert slutter.US_STIFFNESS[1] == pytest.approx(KIP / IN, rel=1e-14)


def test_geometry_by_hand():
    g = slutter.geometry("B3-S1")
    assert g["span"] == pytest.approx(180 * IN)
    assert g["length"] == pytest.approx(186 * IN)  # 3 in beyond each support
    assert (g["x_left"], g["mid"], g["x_right"]) == pytest.approx((3 * IN, 93 * IN, 183 * IN))
    s = slutter.steel_section("B3-S1")
    d, bf, tf, tw = 11.95 * IN, 6.497 * IN, 0.4 * IN, 0.24 * IN
    assert s["A"] == pytest.approx(2 * bf * tf + (d - 2 * tf) * tw, rel=1e-12)  # 7.874 in²
    assert s["I"] == pytest.approx(bf * d**3 / 12 - (bf - tw) * (d - 2 * tf) ** 3 / 12, rel=1e-12)
    # the plates without fillets are within 2 % of the rolled section's A = 7.97 in², I = 204.1 in⁴
    assert s["A"] == pytest.approx(7.97 * IN**2, rel=0.02)
    assert s["I"] == pytest.approx(204.1 * IN**4, rel=0.02)
    # slab bars: the file's 0.393 in² is eight 1/4 in rods (48 in / 6 in), π/4 (6.35 mm)² each
    for beam, depth in (("B3-S1", 2.0 * IN), ("B7-S1", 1.0 * IN), ("B12", 1.0 * IN)):
        (bar,) = slutter.rebars(beam)
        assert bar["area"] == pytest.approx(8 * math.pi / 4 * (0.25 * IN) ** 2, rel=1e-3)
        assert bar["from_top"] == pytest.approx(depth), beam  # mid-depth / 1 in below the top


def test_loads_and_connector_rows_by_hand():
    two = slutter.load_points("B3-S1")
    assert two["x"] == pytest.approx([84 * IN, 102 * IN]) and two["share"] == 0.5
    assert two["layer"] == "concrete"
    assert slutter.load_points("B4-S1")["layer"] == "steel"  # hung from the steel beam
    five = slutter.load_points("B11")
    assert five["x"] == pytest.approx([(3 + 30 * k) * IN for k in range(1, 6)]) and five["share"] == 0.2
    s = slutter.spec("B3-S1")
    assert [ld["fy"] for ld in s["loads"]] == [-0.5, -0.5]
    assert s["analysis"]["target"] == pytest.approx(1.05 * 40 * KIP)
    rows_ = s["connection"]["studs"]
    assert rows_["placement"] == "discrete" and rows_["per_row"] == 2
    assert rows_["positions"] == pytest.approx([(3 + 7.5 * k) * IN for k in range(25)])
    assert slutter.spec("B6-S1")["connection"]["studs"]["per_row"] == 1  # single row
    b5 = slutter.spec("B5-S1")["connection"]["studs"]
    assert b5["per_row"] == 1 and b5["positions"] == pytest.approx([(3 + 20 * k) * IN for k in range(10)])
    # flange and web each of their own measured yield strength
    sec = s["layers"]["steel"]["section"]
    assert sec["flange_material"]["fy"] == pytest.approx(39.0 * KSI)
    assert sec["web_material"]["fy"] == pytest.approx(44.0 * KSI)
    assert sec["r"] == 0.0 and sec["h"] == pytest.approx(11.95 * IN)


# ----------------------------------------------------------------------------- the connector rule
def test_the_rule_names_no_beam():
    for fn in (slutter.connector_law, slutter.pushout, slutter.specimens, slutter.connector_kind):
        assert not re.search(r"\bB\d+", inspect.getsource(fn)), fn.__name__
    assert "beam" not in inspect.signature(slutter.connector_law).parameters


def test_equal_pushout_data_give_equal_laws():
    """Every beam's law is the rule's function of its inputs (connector type, push-out source,
    f_c); beams whose specimens are the same (P1 and P4 for all the L-stud beams, whatever the
    wording of their source) get the same shear law, and with the same connector the same uplift."""
    groups: dict[tuple[str, ...], list[str]] = {}
    for b in slutter.BEAMS:
        d = slutter._beam(b)
        law = slutter.spec(b)["connection"]
        want = slutter.connector_law(
            d["connectors"]["type"], d["connector_strength_source"], d["fc_psi"] * PSI
        )
        assert law["shear"] == want["shear"] and law["uplift"] == want["uplift"], b
        groups.setdefault(slutter.specimens(d["connector_strength_source"]), []).append(b)
    assert groups[("P1", "P4")] == ["B3-S1", "B4-S1", "B6-S1", "B7-S1", "B10", "B11", "B12"]
    assert groups[("P3",)] == ["B9-S1"] and groups[("P8",)] == ["B8-S1"] and groups[("P2",)] == ["B5-S1"]
    laws = [slutter.spec(b)["connection"] for b in groups[("P1", "P4")]]
    for law in laws[1:]:
        # L-studs: the uplift strength is the shank's, the same at f_c = 3300 and 3600 psi
        assert law["shear"] == laws[0]["shear"] and law["uplift"] == laws[0]["uplift"]


def test_mean_backbone_of_two_specimens_by_hand():
    p = slutter.pushout(("P1", "P4"))
    assert p.ultimate == pytest.approx((11.0 + 10.4) / 2 * KIP, rel=1e-14)
    slips = dict(p.points)
    # at P4's first slip P1 is on its line from the origin to (0.00243 in, 4.1 kip)
    assert slips[0.00141 * IN] == pytest.approx((4.06 + 4.1 * 0.00141 / 0.00243) / 2 * KIP, rel=1e-12)
    # at P1's first slip P4 is between its (0.00232, 5.07) and (0.00534, 6.08)
    p4 = 5.07 + (6.08 - 5.07) * (0.00243 - 0.00232) / (0.00534 - 0.00232)
    assert slips[0.00243 * IN] == pytest.approx((4.1 + p4) / 2 * KIP, rel=1e-12)
    # beyond P4's last point (0.06963 in, 10.4 kip) P4 stays at 10.4 kip
    assert slips[0.09636 * IN] == pytest.approx((10.9 + 10.4) / 2 * KIP, rel=1e-12)
    assert len(p.points) == 7 + 8  # the union of the slips (none shared)
    # one specimen: its own backbone and ultimate
    p8 = slutter.pushout(("P8",))
    assert p8.ultimate == pytest.approx(12.1 * KIP)
    assert p8.points[0] == pytest.approx((0.00191 * IN, 1.96 * KIP)) and len(p8.points) == 8
    # the law is connectors.stud's: the points, then the ultimate at 6 mm
    law = slutter.spec("B3-S1")["connection"]["shear"]
    assert law["type"] == "multilinear"
    assert law["points"][-1] == pytest.approx([connectors.ULTIMATE_SLIP, 10.7 * KIP])


def test_the_sources_name_their_specimens():
    # the bracketed, rejected specimens are left out
    assert slutter.specimens("first-series P1/P4 (P7 rejected)") == ("P1", "P4")
    assert slutter.specimens("P3 (P9 16.0 rejected)") == ("P3",)
    assert slutter.specimens("mean P1 11.0 / P4 10.4") == ("P1", "P4")


def test_uplift_strengths_by_hand():
    # L-stud: the shank, π/4 (1/2 in)² × the mean f_u of the 1/2 in bar stock (66.9–67.7 ksi)
    vu = slutter.spec("B3-S1")["connection"]["uplift"]["vu"]
    assert vu == pytest.approx(math.pi / 4 * (0.5 * IN) ** 2 * 67.3 * KSI, rel=1e-12)
    # 3/4 in headed stud, head 1.25 in: ACI 318-05 D.5.3, 1.4 × 8 A_brg f_c, f_c = 3300 psi
    vu = slutter.spec("B9-S1")["connection"]["uplift"]["vu"]
    a_brg = math.pi / 4 * ((1.25 * IN) ** 2 - (0.75 * IN) ** 2)
    assert vu == pytest.approx(1.4 * 8 * a_brg * 3300 * PSI, rel=1e-12)
    # channels: the push-out loads of P2, the stiff bilateral spring
    c = slutter.spec("B5-S1")["connection"]
    assert c["uplift"] == {"type": "linear", "k": connectors.STIFF_UPLIFT_K}
    assert c["shear"]["points"][0] == pytest.approx([0.00287 * IN, 15.07 * KIP])
    assert c["shear"]["points"][-1] == pytest.approx([6.0, 47.5 * KIP])


# ----------------------------------------------------------------------------- hand deflections
def test_shear_deflection_is_the_authors():
    # the authors: 0.052 in of shear deflection at 40 kip (two loads) and 60 kip (five loads),
    # printed to 3 decimals (±0.0005 in, 1 %)
    assert slutter.shear_deflection("B3-S1", 40 * KIP) / IN == pytest.approx(0.052, abs=0.0005)
    assert slutter.shear_deflection("B10", 60 * KIP) / IN == pytest.approx(0.052, abs=0.0005)
    # by hand: V = P/2 over each 81 in shear span, the unit load's V = 1/2: δ = P·81/2 / (G A_w)
    ga = 30_000 * KSI / 2.6 * (11.95 - 0.8) * 0.24 * IN**2
    assert slutter.shear_deflection("B3-S1", 1.0) == pytest.approx(81 * IN / 2 / ga, rel=1e-12)


def _transformed(ec_top: float, ec_slab: float, full: bool, beam: str = "B3-S1") -> float:
    """EI [N·mm²] by hand: steel plates (E_s), 48 × 4 in slab, one bar layer (200 GPa)."""
    es, hc, bw = 30_000 * KSI, 4 * IN, 48 * IN
    d, bf, tf, tw = 11.95 * IN, 6.497 * IN, 0.4 * IN, 0.24 * IN
    a_s = 2 * bf * tf + (d - 2 * tf) * tw
    i_s = bf * d**3 / 12 - (bf - tw) * (d - 2 * tf) ** 3 / 12
    bar = 0.393 * IN**2  # the file's assumed area of the longitudinal rods
    y_bar = 2 * IN if beam == "B3-S1" else 1 * IN
    parts = [  # (E, A, I about own centroid, depth of centroid below slab top)
        (ec_top if full else ec_slab, bw * hc, bw * hc**3 / 12, hc / 2),
        (200_000.0, bar, 0.0, y_bar),
    ]
    steel = (es, a_s, i_s, hc + d / 2)

    def ei(ps):
        ea = sum(e * a for e, a, _, _ in ps)
        z = sum(e * a * y for e, a, _, y in ps) / ea
        return sum(e * (i + a * (y - z) ** 2) for e, a, i, y in ps)

    return ei([*parts, steel]) if full else ei(parts) + es * i_s


def _two_point(load: float, ei: float) -> float:
    """Mid-span deflection of a simply supported span L = 180 in under two loads load/2 at
    a = 81 in from each support: (load/2) a (3L² − 4a²)/(24 EI)."""
    span, a = 180 * IN, 81 * IN
    return load / 2 * a * (3 * span**2 - 4 * a**2) / (24 * ei)


def test_hand_formula_gives_the_authors_full_interaction():
    """The authors' bending deflection of full interaction, 0.272 in at 40 kip (n = 10, the
    rolled A = 7.97 in², I = 204.1 in⁴), by the transformed section by hand (printed to 3
    decimals: ±0.0005 in)."""
    es, ec = 30_000.0, 3_000.0  # ksi, n = 10
    ac, ic, zc = 48 * 4 / 10, 48 * 4**3 / 12 / 10, 2.0  # transformed slab, in units
    a_s, i_s, zs = 7.97, 204.1, 4 + 11.95 / 2
    z = (ac * zc + a_s * zs) / (ac + a_s)
    i_c = ic + ac * (zc - z) ** 2 + i_s + a_s * (zs - z) ** 2
    w = 20 * 81 * (3 * 180**2 - 4 * 81**2) / (24 * es * i_c)
    assert w == pytest.approx(0.272, abs=0.0005)
    assert ec == es / 10
    # the module's full-interaction stiffness at E_s/10 (plates, no fillets, with the bars) is
    # within 2 % of it (the rolled I is 1.5 % larger than the plates')
    k = slutter.elastic_bounds("B3-S1", ec=30_000 * KSI / 10)["full"]
    assert k == pytest.approx(40 * KIP / (0.272 * IN), rel=0.02)


def test_elastic_deflection_lies_between_full_and_no_interaction():
    """B3-S1's model at 1 kip: between the transformed section (concrete at its stiffest, the
    EC2 law's initial modulus 1.05 E_cm) and the steel and slab bending apart (slab at E_cm).
    With a rigid smeared connection the model must give the transformed section, its concrete
    between E_cm (in tension below the neutral axis) and 1.05 E_cm (in compression): the
    two hand values 0.9 % apart bound it, ±0.2 % for the discretisation and the penalty."""
    ecm = 22_000 * (3600 * PSI / 10) ** 0.3
    load = 1.0 * KIP
    w_full = _two_point(load, _transformed(1.05 * ecm, ecm, full=True))
    w_full_soft = _two_point(load, _transformed(ecm, ecm, full=True))
    w_none = _two_point(load, _transformed(ecm, ecm, full=False))
    base = slutter.spec("B3-S1")
    mid = slutter.geometry("B3-S1")["mid"]
    one = {"type": "load_control", "target": load, "steps": 1}
    r = run("B3 1 kip", variant(base, analysis=one)).results
    w = r.deflection(mid, 0, layer="steel")
    assert w_full < w < w_none, (w_full, w, w_none)
    rigid = variant(
        base,
        analysis=one,
        connection={"shear": {"type": "linear", "k": 1e7}, "uplift": {"type": "linear", "k": 1e7}},
    )
    del rigid["contact"]
    w_rigid = run("B3 rigid", rigid).results.deflection(mid, 0, layer="steel")
    assert w_full * (1 - 2e-3) < w_rigid < w_full_soft * (1 + 2e-3), (w_full, w_rigid, w_full_soft)
    assert w_rigid < w


# ----------------------------------------------------------------------------- readings
def test_stiffness_reading_is_the_least_squares_secant(rows):
    # measured, by hand in kip and in: Σ P w / Σ w² over B3's four first-loading points
    p = [4.9, 9.87, 19.99, 40.04]
    w = [0.0476, 0.0765, 0.1563, 0.2891]
    k_hand = sum(a * b for a, b in zip(p, w, strict=True)) / sum(b * b for b in w)  # kip/in
    row = next(r for r in rows if r.beam == "B3-S1")
    (k,) = row.get("stiffness")
    assert k.measured == pytest.approx(k_hand * KIP / IN, rel=1e-12)
    assert k.us == ("kip/in", pytest.approx(KIP / IN))
    # predicted: the model's deflections at the measured loads, interpolated on its own path
    load, defl = row.predicted.load, row.predicted.deflection
    w_model = [float(np.interp(pi * KIP, load, defl)) for pi in p]
    k_model = sum(pi * KIP * wi for pi, wi in zip(p, w_model, strict=True)) / sum(wi * wi for wi in w_model)
    assert k.predicted == pytest.approx(k_model, rel=1e-12)
    assert [c.predicted for c in row.get("deflection")] == pytest.approx(w_model, rel=1e-12)
    assert [c.level for c in row.get("deflection")] == [f"P = {pi:.1f} kip" for pi in p]


def test_every_beam_runs_to_its_cycle_load(rows):
    assert [r.beam for r in rows] == list(slutter.BEAMS)
    for r in rows:
        assert r.programme == "slutter" and r.completed, (r.beam, r.stopped)
        m = slutter.measured(r.beam)
        assert r.predicted.load[-1] == pytest.approx(1.05 * m["cycle_load"], rel=1e-9)
        assert r.predicted.load[-1] > m["load"].max()
        assert all(c.predicted is not None for c in r.comparisons), r.beam
        assert len(r.get("deflection")) == len(m["load"])
        assert all(c.us == ("in", IN) for c in r.get("deflection"))


def test_discussion_quotes_the_rows(rows):
    text = slutter.discussion(rows)
    for r in rows:
        (k,) = r.get("stiffness")
        assert f"{r.beam} {100 * k.error:+.1f} %" in text
