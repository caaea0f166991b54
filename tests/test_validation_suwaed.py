"""Suwaed & Karavasilis (2020): the rule of ``slipbeam.validation.suwaed`` against values by hand
(geometry, units, the dead-load moment, the friction-bolt law from the file's polynomial), the
model's elastic deflection against hand partial-interaction references, and the suite's readings.

Nothing here compares with numbers the program printed: the references are the published file's
values, re-done conversions, statics, the transformed section and Newmark's closed form."""

import copy
import inspect
import math

import numpy as np
import pytest

from slipbeam import Model, sections
from slipbeam.validation import connectors, suwaed
from slipbeam.validation.suite import BeamResult

# ---------------------------------------------------------------- the file's numbers, by hand
SPAN, LENGTH, A = 8500.0, 9000.0, 250.0  # mm: span, slab (= model) length, overhang
A_P = 2750.0  # mm: support to load point
ES, FY, FU = 210_100.0, 355.0, 457.0  # MPa
FCM, ECM = 52.0, 31_000.0  # MPa
H, B, TW, TF, R = 463.4, 191.9, 10.5, 17.7, 10.2  # mm, UB457x191x89
A_STEEL = 11_400.0  # mm², the file's
SLAB_W, SLAB_H = 1250.0, 150.0
# bars: 6 Ø10 at the top, 6 Ø12 at the bottom, cover 25 mm (the rule), E = 200 GPa
BARS = [(6 * math.pi * 10**2 / 4, 25.0 + 5.0), (6 * math.pi * 12**2 / 4, 150.0 - 25.0 - 6.0)]
E_BAR = 200_000.0
# the push-out law eq. 6.1 [kN, mm], per bolt, and the stiffness range [kN/mm]
EQ61 = (-1.04e-2, 3.88e-1, -4.93, 29.5, 72.0)
K_LO, K_HI = 230.0, 900.0
# cycle-1 curve (P kN, jack-only deflection mm, elastic)
CURVE = [
    (50, 2.62, True),
    (100, 5.1, True),
    (150, 7.6, True),
    (200, 10.01, True),
    (250, 12.52, True),
    (300, 15.26, True),
    (350, 18.33, True),
    (400, 21.83, True),
    (445, 24.95, True),
    (500, 30.16, False),
    (550, 35.75, False),
    (600, 42.04, False),
    (650, 51.18, False),
    (700, 63.75, False),
    (750, 81.11, False),
    (800, 104.91, False),
]


def eq61(s):
    """The file's fitted curve, written out term by term [N]."""
    return (-1.04e-2 * s**4 + 0.388 * s**3 - 4.93 * s**2 + 29.5 * s + 72.0) * 1e3


def test_units_and_materials():
    assert suwaed.KN == 1e3 and suwaed.KNM == 1e6 and suwaed.GPA == 1e3
    m = suwaed.materials()
    assert (m["fy"], m["fu"], m["Es"], m["fc"], m["Ec"]) == (FY, FU, ES, FCM, ECM)
    steel = suwaed.spec()["layers"]["steel"]["section"]["material"]
    assert steel["eps_sh"] == pytest.approx(10 * FY / ES, rel=1e-12)
    assert steel["Esh"] == pytest.approx(ES / 50, rel=1e-12)
    # the stitch's sensitivity factor: cubes 61 against 66 MPa
    assert suwaed.stitch_factor() == pytest.approx(61 / 66, rel=1e-12)


def test_geometry_by_hand():
    g = suwaed.geometry()
    assert (g["span"], g["length"], g["a"]) == (SPAN, LENGTH, A)
    assert (g["x_left"], g["x_right"], g["mid"]) == (A, A + SPAN, LENGTH / 2)
    assert g["loads"] == [A + 2750.0, A + 5750.0]
    # 15 rows of 2 bolts at 600 mm, the first 50 mm from the left support
    assert g["rows"] == [A + 50.0 + 600.0 * k for k in range(15)]
    assert g["per_row"] == 2 and g["per_row"] * len(g["rows"]) == 30
    s = suwaed.spec()
    assert s["connection"]["studs"] == {"per_row": 2, "positions": g["rows"], "placement": "discrete"}
    assert [(x["x"], x["type"]) for x in s["supports"]] == [(250.0, "pin"), (8750.0, "roller")]
    jack = [x for x in s["loads"] if not x.get("constant")]
    assert [(x["x"], x["fy"]) for x in jack] == [(3000.0, -0.5), (6000.0, -0.5)]  # λ = P [N]


def test_sections_by_hand():
    # the catalogue row is the file's section
    c = sections.get(suwaed.RULE.section)
    assert (c.h, c.b, c.tw, c.tf, c.r, c.A) == (H, B, TW, TF, R, A_STEEL)
    # plates and four fillets (1 − π/4) r², centroid r (10 − 3π)/(12 − 3π) from the faces
    hw = H - 2 * TF
    af = (1 - math.pi / 4) * R * R
    yf = H / 2 - TF - R * (10 - 3 * math.pi) / (12 - 3 * math.pi)
    area = 2 * B * TF + hw * TW + 4 * af
    inertia = (B * H**3 - (B - TW) * hw**3) / 12 + 4 * af * yf**2
    st = suwaed.steel_section()
    assert st["A"] == pytest.approx(area, rel=1e-12) and st["I"] == pytest.approx(inertia, rel=1e-12)
    # within 0.5 % of the Blue Book's A and I_y (rounded tables)
    assert area == pytest.approx(A_STEEL, rel=0.005) and inertia == pytest.approx(c.Iy, rel=0.005)
    # the bars: 6 Ø10 top, 6 Ø12 bottom at cover 25 mm + d/2
    rb = suwaed.rebars()
    assert [(r["area"], r["from_top"]) for r in rb] == [pytest.approx(b, rel=1e-12) for b in BARS]


def test_dead_load_moment_by_hand():
    q_steel = A_STEEL * 77e-6  # N/mm
    q_slab = SLAB_W * SLAB_H * 25e-6
    q = q_steel + q_slab
    m_self = q * SPAN**2 / 8 - q * A**2 / 2  # N·mm at mid-span, loaded overhangs
    spreader = (57e6 - m_self) / (A_P / 2)  # two W/2 at the load points: M = W/2 · a_P
    d = suwaed.dead_load()
    assert d["steel"] == pytest.approx(q_steel, rel=1e-12) and d["slab"] == pytest.approx(q_slab, rel=1e-12)
    assert d["spreader"] == pytest.approx(spreader, rel=1e-12)
    assert spreader == pytest.approx(5027.1, abs=0.1)  # 57 − 50.09 kN·m over 1.375 m
    # the file's moment relation: 1.375 m = a_P/2, and its M columns obey it
    m0, c = suwaed.moment_relation()
    assert (m0, c) == (57e6, A_P / 2)
    for p in suwaed._beam()["load_deflection_cycle1"]:
        assert p["M_jack_kNm"] == pytest.approx(1.375 * p["P_kN"], abs=0.06)
        assert p["M_total_kNm"] == pytest.approx(57 + 1.375 * p["P_kN"], abs=0.06)


def test_measured_readings_by_hand():
    m = suwaed.measured()
    assert np.array_equal(m["load"], [p * 1e3 for p, _, _ in CURVE])
    assert np.array_equal(m["deflection"], [w for _, w, _ in CURVE])
    assert list(m["elastic"]) == [e for _, _, e in CURVE]
    # jack only = as plotted − δ₀ (2.07 mm), to the file's rounding
    assert m["delta0"] == 2.07
    assert np.allclose(m["as_plotted"] - 2.07, m["deflection"], atol=0.006)
    # the elastic flag is M_total ≤ 0.5 × 1348 kN·m
    assert list(m["elastic"]) == [57 + 1.375 * p <= 674 for p, _, _ in CURVE]
    assert (m["peak_load"], m["peak_deflection"]) == (838e3, 135.0)
    s = m["slip"]
    assert s["at"] == [(800e6, 1.0), (860e6, 1.7), (1023e6, 3.3), (1180e6, 6.2)]
    assert (s["none_below"], s["below_2mm_to"]) == (500e6, 900e6)
    # the moment of the statements is M_total (with the dead load): the text points pair them
    for m_kNm, p_kN in ((860, 584.0), (1023, 702.5), (1180, 816.7)):
        assert suwaed.load_of_moment(m_kNm * 1e6) == pytest.approx(p_kN * 1e3, abs=0.1e3)


def test_friction_bolt_law_by_hand():
    law = connectors.friction_bolt(suwaed.pushout())
    pts = np.array(law["shear"]["points"])
    k0 = math.sqrt(K_LO * K_HI) * 1e3  # N/mm, geometric mean of the range
    assert pts[0] == pytest.approx([72e3 / k0, 72e3], rel=1e-12)
    assert pts[0][0] == pytest.approx(0.15825, abs=1e-5)
    # from S = 1 mm to the slip capacity 15.7 mm, every 0.5 mm or less (30 intervals)
    s = np.linspace(1.0, 15.7, 31)
    assert pts[1:, 0] == pytest.approx(s, rel=1e-12)
    assert pts[1:, 1] == pytest.approx(eq61(s), rel=1e-12)
    assert pts[1][1] == pytest.approx(96947.6, abs=0.1)  # −0.0104 + 0.388 − 4.93 + 29.5 + 72 kN
    # at the slip capacity the curve gives the push-out mean (190 kN) within the fit's 0.3 %
    assert pts[-1][1] == pytest.approx(190e3, rel=0.003)
    assert law["uplift"] == {"type": "linear", "k": 1e6}


def test_same_pushout_data_same_law():
    """The rule's law comes from the push-out data alone (no beam name): the file's law equals
    the shared rule applied to the numbers typed by hand, and the model carries it as is."""
    hand = connectors.FrictionPushOut(
        friction=72e3,
        k_initial=(K_LO * 1e3, K_HI * 1e3),
        curve=tuple(c * 1e3 for c in EQ61),
        curve_from=1.0,
        slip_capacity=15.7,
    )
    assert suwaed.pushout() == hand
    assert inspect.signature(suwaed.pushout).parameters == {}
    law = connectors.friction_bolt(hand)
    conn = suwaed.spec()["connection"]
    assert conn["shear"] == law["shear"] and conn["uplift"] == law["uplift"]
    with pytest.raises(KeyError):
        suwaed.spec("B1")


def _hand_section(ec):
    """(EI_a + EI_c, EA_a, EA_c, d) by hand with concrete modulus ec (bars in the slab)."""
    hw = H - 2 * TF
    af = (1 - math.pi / 4) * R * R
    yf = H / 2 - TF - R * (10 - 3 * math.pi) / (12 - 3 * math.pi)
    ea_a = ES * (2 * B * TF + hw * TW + 4 * af)
    ei_a = ES * ((B * H**3 - (B - TW) * hw**3) / 12 + 4 * af * yf**2)
    ea_c = ec * SLAB_W * SLAB_H + sum(E_BAR * a for a, _ in BARS)
    z = (ec * SLAB_W * SLAB_H * SLAB_H / 2 + sum(E_BAR * a * y for a, y in BARS)) / ea_c
    ei_c = ec * SLAB_W * SLAB_H**3 / 12 + ec * SLAB_W * SLAB_H * (SLAB_H / 2 - z) ** 2
    ei_c += sum(E_BAR * a * (y - z) ** 2 for a, y in BARS)
    return ei_a + ei_c, ea_a, ea_c, SLAB_H + H / 2 - z


def _two_points(p, ei):
    """Mid-span deflection under P/2 at a_P from each support: (P/2) a (3L² − 4a²)/(24 EI)."""
    return p / 2 * A_P * (3 * SPAN**2 - 4 * A_P**2) / (24 * ei)


def _newmark(p, ec, ks):
    """Newmark's partial interaction, smeared connection ks [N/mm²] over the slab's whole
    length (its ends free: N = 0 at x = 0, L), under the jack load p: the slab force solves
    N'' − α² N = −β M, α² = ks (1/EA + d²/EI₀), β = ks d/EI₀, by its Green's function
    G(x, ξ) = sinh(α x<) sinh(α (L − x>))/(α sinh αL)
            = e^{−α(x> − x<)} (1 − e^{−2α x<}) (1 − e^{−2α(L − x>)}) / (2α (1 − e^{−2αL}))
    (the second form does not overflow), the two convolutions with e^{−α|x − ξ|} integrated
    exactly for a right-hand side linear between the points (0.5 mm apart); then
    w = ∫ (M − N d)/EI₀ · m̄ dx (m̄: the moment of a unit load at mid-span; trapezoids)."""
    ei0, ea_a, ea_c, d = _hand_section(ec)
    ea = 1 / (1 / ea_a + 1 / ea_c)
    al, be = math.sqrt(ks * (1 / ea + d * d / ei0)), ks * d / ei0
    x = np.linspace(0.0, LENGTH, 18001)
    dx = x[1] - x[0]
    inside = (x >= A) & (x <= A + SPAN)
    moment = np.where(
        inside, p / 2 * (x - A) - p / 2 * np.clip(x - 3000, 0, None) - p / 2 * np.clip(x - 6000, 0, None), 0.0
    )
    f = be * moment
    decay = math.exp(-al * dx)
    phi1 = -math.expm1(-al * dx) / al  # ∫₀^Δ e^{−α(Δ−t)} dt
    phi2 = 1 / al - phi1 / (al * dx)  # (1/Δ) ∫₀^Δ t e^{−α(Δ−t)} dt

    def convolve(g):
        """I_i = ∫_{x₀}^{x_i} e^{−α(x_i − ξ)} g dξ, g linear between the points."""
        out = np.zeros_like(g)
        for i in range(1, len(g)):
            out[i] = decay * out[i - 1] + g[i - 1] * (phi1 - phi2) + g[i] * phi2
        return out

    left = convolve(-np.expm1(-2 * al * x) * f)  # ξ < x
    right = convolve((-np.expm1(-2 * al * (LENGTH - x)) * f)[::-1])[::-1]  # ξ > x
    n = (-np.expm1(-2 * al * (LENGTH - x)) * left - np.expm1(-2 * al * x) * right) / (
        -2 * al * math.expm1(-2 * al * LENGTH)
    )
    integrand = (moment - n * d) / ei0 * np.where(inside, 0.5 * np.minimum(x - A, A + SPAN - x), 0.0)
    return float(np.sum((integrand[1:] + integrand[:-1]) / 2 * dx))


P_SMALL = 50e3  # N: the first measured level, inside every bolt's friction phase (by hand below)


def _jack_run(spec, load=P_SMALL):
    s = copy.deepcopy(spec)
    s["analysis"] = {"type": "load_control", "steps": 2, "target": load}
    r = Model.from_dict(s).run()
    assert r.completed
    return r


@pytest.fixture(scope="module")
def small_load_run():
    return _jack_run(suwaed.spec())


def test_elastic_deflection_between_interaction_bounds(small_load_run):
    """The rule's model under P = 50 kN from its dead-load state: between full interaction
    (transformed section, with E_c = 1.05 E_cm, the EC2 law's initial tangent, an upper bound of
    the slab's stiffness) and no interaction (E_c = E_cm, the secant at 0.4 f_cm, a lower bound
    at these stresses), both by hand; and the module's hand values are these."""
    r = small_load_run
    w = r.deflection(4500.0, -1) - r.deflection(4500.0, 0)
    ei0_hi, ea_a, ea_c, d = _hand_section(1.05 * ECM)
    ei_full = ei0_hi + d * d / (1 / ea_a + 1 / ea_c)
    ei0_lo, *_ = _hand_section(ECM)
    w_full, w_none = _two_points(P_SMALL, ei_full), _two_points(P_SMALL, ei0_lo)
    assert w_full < w < w_none
    # the bolts stay in their friction phase: the largest force per bolt is below 72 kN
    assert np.abs(r.connector_values("shear", -1)).max() < 72e3
    # the module's bounds (E_c = E_cm for both) by hand, exact formulas
    ei0, ea_a, ea_c, d = _hand_section(ECM)
    b = suwaed.elastic_bounds(P_SMALL)
    assert b["full"] == pytest.approx(_two_points(P_SMALL, ei0 + d * d / (1 / ea_a + 1 / ea_c)), rel=1e-12)
    assert b["none"] == pytest.approx(_two_points(P_SMALL, ei0), rel=1e-12)


def test_smeared_friction_phase_is_newmark():
    """The rule's model with its bolt rows smeared (2 bolts per 600 mm over the slab's length;
    only the placement changed) against Newmark's closed form with k_s = 2 · √(230 · 900) kN/mm
    / 600 mm: within the range that E_c = E_cm … 1.05 E_cm gives (0.9 %), widened by 0.3 % for
    the quadrature and the element (this pins the per-row count and the friction stiffness)."""
    spec = suwaed.spec()
    spec["connection"]["studs"] = {"per_row": 2, "spacing": 600.0, "placement": "smeared"}
    r = _jack_run(spec)
    w = r.deflection(4500.0, -1) - r.deflection(4500.0, 0)
    ks = 2 * math.sqrt(K_LO * K_HI) * 1e3 / 600.0
    hi, lo = _newmark(P_SMALL, ECM, ks), _newmark(P_SMALL, 1.05 * ECM, ks)
    assert lo * 0.997 < w < hi * 1.003
    # Newmark's limits: stiff connection → full interaction, by hand
    ei0, ea_a, ea_c, d = _hand_section(ECM)
    full = _two_points(P_SMALL, ei0 + d * d / (1 / ea_a + 1 / ea_c))
    assert _newmark(P_SMALL, ECM, 1e9) == pytest.approx(full, rel=1e-4)
    # and no connection → no interaction
    assert _newmark(P_SMALL, ECM, 1e-9) == pytest.approx(_two_points(P_SMALL, ei0), rel=1e-6)


def test_dead_load_state_by_hand(small_load_run):
    r = small_load_run
    d = suwaed.dead_load()
    total = (d["steel"] + d["slab"]) * LENGTH + d["spreader"]
    vertical = sum(x["value"] for x in r.reactions(0) if x["dof"] == "v")
    assert vertical == pytest.approx(total, rel=1e-9)
    assert r.load_factor[0] == 0.0
    md = r.moment_diagram(0)
    assert np.interp(4500.0, md["x"], md["M"]) == pytest.approx(57e6, rel=1e-9)  # M_0 of the file
    # the dead-load deflection between full interaction (1.05 E_cm) and none (E_cm), by hand:
    # 5 q L⁴/(384 EI) − (q a²/2) L²/(8 EI) + the spreader's two points
    q = d["steel"] + d["slab"]
    ei0_hi, ea_a, ea_c, dd = _hand_section(1.05 * ECM)
    ei_full = ei0_hi + dd * dd / (1 / ea_a + 1 / ea_c)
    ei0_lo, *_ = _hand_section(ECM)

    def dead(ei):
        return (
            5 * q * SPAN**4 / (384 * ei) - q * A * A / 2 * SPAN**2 / (8 * ei) + _two_points(d["spreader"], ei)
        )

    w0 = r.deflection(4500.0, 0)
    assert dead(ei_full) < w0 < dead(ei0_lo)
    assert suwaed.dead_deflection_bound() == pytest.approx(dead(ei0_lo), rel=1e-12)
    assert suwaed.target() == pytest.approx(135.0 + dead(ei0_lo), rel=1e-12)


@pytest.fixture(scope="module")
def rows():
    return suwaed.suite(quick=True)


def test_suite_result(rows):
    (row,) = rows
    assert isinstance(row, BeamResult)
    assert (row.programme, row.beam, row.completed) == ("suwaed", "FBSC-beam", True)
    names = [c.quantity for c in row.comparisons]
    assert names == ["stiffness"] + ["deflection"] * 16 + ["ultimate"] + ["slip"] * 4
    # measured values by hand: the secant Σ P w / Σ w² of the elastic points, the peak, the slips
    el = [(p * 1e3, w) for p, w, e in CURVE if e]
    k = sum(p * w for p, w in el) / sum(w * w for _, w in el)
    assert row.get("stiffness")[0].measured == pytest.approx(k, rel=1e-12)
    assert [c.measured for c in row.get("deflection")] == [w for _, w, _ in CURVE]
    assert row.get("ultimate")[0].measured == 838e3
    assert [c.measured for c in row.get("slip")] == [1.0, 1.7, 3.3, 6.2]
    # the predictions re-read from the predicted curve: deflections at the loads on the rising
    # path, and the ultimate the largest load up to 135 mm (jack only)
    w, p = row.predicted.deflection, row.predicted.load
    assert w[0] == 0.0 and p[0] == 0.0 and w.max() > 135.0
    top = int(np.argmax(p))
    for c, (load, _, _) in zip(row.get("deflection"), CURVE, strict=True):
        if load * 1e3 <= p[top]:
            rising = np.maximum.accumulate(p[: top + 1])
            assert c.predicted == pytest.approx(np.interp(load * 1e3, rising, w[: top + 1]), rel=1e-9)
        else:
            assert c.predicted is None
    assert row.get("ultimate")[0].predicted >= p[w <= 135.0].max()
    assert row.get("ultimate")[0].predicted <= p.max()
    # the stiffness reading is the secant of the model's deflections at the elastic loads
    wp = np.array([c.predicted for c, (_, _, e) in zip(row.get("deflection"), CURVE, strict=True) if e])
    lp = np.array([load for load, _ in el])
    assert row.get("stiffness")[0].predicted == pytest.approx(lp @ wp / (wp @ wp), rel=1e-9)
    text = suwaed.discussion(rows)
    assert "FBSC-beam" in text and f"{k / 1e3:.2f} kN/mm" in text
