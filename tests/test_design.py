"""``slipbeam.design`` from Python, against hand calculations written out here: the stress blocks
of EN 1994-1-1 §6.2.1 for sections whose neutral axis lies in the slab, the top flange and the web
(welded sections without fillets where the hand calculation is to be short), the AISC anchor
formulas, η_min at its edges; then a model's checks: the section read from examples/pi4.toml, the
degree of connection from its studs, the FE moment at the peak against statics (P L/4), the
cantilever's hogging moment P L, the continuous beam's zero-moment point, the command line, the
summary and the figure. The textbook examples (SCI, Johnson, AISC I.1) are in the Rust tests
``crates/slipbeam-core/tests/design_en1994.rs`` and ``design_aisc360.rs``."""

import doctest
import math

import numpy as np
import pytest
from conftest import EXAMPLES

import slipbeam
from slipbeam import design
from tests.conftest import ROOT, pi4_spec

IPE400 = {"h": 400.0, "b": 180.0, "tw": 8.6, "tf": 13.5, "r": 21.0}


def rolled_area(h, b, tw, tf, r):
    """A = 2 b t_f + (h − 2 t_f) t_w + (4 − π) r² (the four spandrels r² − π r²/4)."""
    return 2 * b * tf + (h - 2 * tf) * tw + (4 - math.pi) * r**2


def test_module_examples_run():
    assert doctest.testmod(design).failed == 0


def test_full_connection_with_the_neutral_axis_in_the_slab_and_a_haunch():
    """N_pl,a = A f_yd < 0.85 f_cd b_eff h_c: x = N_pl,a/(0.85 f_cd b_eff), M = N_pl,a (h/2 + gap +
    h_c − x/2)."""
    steel = design.Steel(**IPE400, fy=355.0)
    for gap in (0.0, 50.0):
        beam = design.Beam(steel, design.Slab(b_eff=2000.0, h_c=130.0, fc=25.0, gap=gap))
        r = design.sagging(beam, factors=design.RECOMMENDED)
        n = rolled_area(**IPE400) * 355.0
        x = n / (0.85 * 25.0 / 1.5 * 2000.0)
        assert r.full.case == "slab"
        assert r.n_pl_a == pytest.approx(n, rel=1e-12)
        assert r.full.block_depth == pytest.approx(x, rel=1e-12)
        assert r.m_pl_rd == pytest.approx(n * (200.0 + gap + 130.0 - x / 2), rel=1e-12)


def test_partial_connection_with_the_neutral_axis_in_the_top_flange():
    """η = 0.6: the slab carries N_c = η N_pl,a in a block x = N_c/(0.85 f_cd b_eff); the steel's
    compressed strip F_c = (N_pl,a − N_c)/2 of depth z = F_c/(b f_y) < t_f; moments about the
    steel top of the tension T = N_pl,a − F_c at the centroid of the rest."""
    steel = design.Steel(**IPE400, fy=355.0)
    beam = design.Beam(steel, design.Slab(b_eff=2000.0, h_c=130.0, fc=25.0))
    r = design.sagging(beam, factors=design.RECOMMENDED, eta=0.6)
    a = rolled_area(**IPE400)
    n_pl = a * 355.0
    n_c = 0.6 * n_pl
    x = n_c / (0.85 * 25.0 / 1.5 * 2000.0)
    f_c = (n_pl - n_c) / 2
    z = f_c / (180.0 * 355.0)
    assert z < 13.5
    t = n_pl - f_c
    t_depth = (n_pl * 200.0 - f_c * z / 2) / t
    m = t * t_depth - f_c * z / 2 + n_c * (130.0 - x / 2)
    assert r.partial.case == "top_flange"
    assert r.partial.steel_pna == pytest.approx(z, rel=1e-9)
    assert r.m_rd == pytest.approx(m, rel=1e-9)
    by_force = design.sagging(beam, factors=design.RECOMMENDED, n_c=n_c)
    assert by_force.m_rd == pytest.approx(m, rel=1e-9)
    # the linear rule §6.2.1.3(5) between M_pl,a,Rd = W_pl f_yd and M_pl,Rd
    assert r.m_rd_linear == pytest.approx(r.m_pl_a_rd + 0.6 * (r.m_pl_rd - r.m_pl_a_rd), rel=1e-12)


def test_hogging_with_the_neutral_axis_in_the_web():
    """Welded I (r = 0), f_y = 240; bars A_s f_s = 628 kN: the steel above the PNA is in tension,
    T_a = (N_pl,a − N_s)/2, the flange takes b t_f f_y and the web the rest over d = (T_a −
    b t_f f_y)/(t_w f_y); M⁻ about the steel top: compression C = N_pl,a − T_a at the centroid
    of the part below, minus the bars and the tension strips above."""
    steel = design.Steel(h=400.0, b=180.0, tw=8.6, tf=13.5, r=0.0, fy=240.0)
    bars = design.Reinforcement(area=1256.0, depth=50.0, fsk=500.0)
    beam = design.Beam(steel, design.Slab(b_eff=800.0, h_c=100.0, fc=35.0), bars)
    r = design.hogging(beam, factors=design.UNITY)
    n_pl = rolled_area(400.0, 180.0, 8.6, 13.5, 0.0) * 240.0
    n_s = 1256.0 * 500.0
    t_a = (n_pl - n_s) / 2
    flange = 180.0 * 13.5 * 240.0
    d = (t_a - flange) / (8.6 * 240.0)
    z = 13.5 + d
    c = n_pl - t_a
    c_depth = (n_pl * 200.0 - flange * 13.5 / 2 - (t_a - flange) * (13.5 + d / 2)) / c
    # hogging magnitude: compression below, tension above (bars 50 mm above the steel top)
    m = c * c_depth - flange * 13.5 / 2 - (t_a - flange) * (13.5 + d / 2) + n_s * 50.0
    assert r.block.steel_pna == pytest.approx(z, rel=1e-9)
    assert r.m_pl_rd == pytest.approx(m, rel=1e-9)


def test_shear_area_and_modular_ratio():
    """V_pl,a,Rd = A_v f_y/(√3 γ_M0) with A_v = A − 2 b t_f + (t_w + 2 r) t_f ≥ η h_w t_w
    (EN 1993-1-1 §6.2.6(3)(a)); n₀ = E_a/E_cm, n_L = n₀ (1 + ψ_L φ_t)."""
    steel = design.Steel(**IPE400, fy=355.0)
    a_v = rolled_area(**IPE400) - 2 * 180.0 * 13.5 + (8.6 + 42.0) * 13.5
    assert design.shear(steel, factors=design.UNITY).v_pl_a_rd == pytest.approx(
        a_v * 355.0 / math.sqrt(3), rel=1e-12
    )
    n = design.modular_ratio(210000.0, 31000.0, "permanent", 2.5)
    assert (n.n0, n.n_l) == (pytest.approx(210 / 31), pytest.approx(210 / 31 * (1 + 1.1 * 2.5)))


def test_eta_min_at_its_edges():
    """η_min = 1 − (355/f_y)(0.75 − 0.03 L_e) ≥ 0.4 for L_e ≤ 25 m, 1 beyond."""
    assert design.eta_min(fy=355.0, l_e=25000.0).eta_min == pytest.approx(1.0)
    assert design.eta_min(fy=355.0, l_e=25001.0).eta_min == 1.0
    assert design.eta_min(fy=355.0, l_e=5000.0).eta_min == 0.4
    edge = (0.75 - 0.6) / 0.03 * 1000.0  # 1 − 0.75 + 0.03 L = 0.4 at L = 5 m
    assert design.eta_min(fy=355.0, l_e=edge + 10.0).eta_min == pytest.approx(0.4 + 0.0003)
    # §6.6.1.2(3), transverse decking: 1 − (355/f_y)(1.0 − 0.04 L_e) = 0.6 at 15 m; with two studs per
    # rib it does not apply and (1) gives 1 − 0.30 = 0.7
    on_deck = design.eta_min_on_deck(355.0, 15000.0, d=19.0, h_sc=100.0, b_0=150.0, h_p=58.0)
    assert on_deck.applies and on_deck.eta_min == pytest.approx(0.6)
    two = design.eta_min_on_deck(355.0, 15000.0, d=19.0, h_sc=100.0, b_0=150.0, h_p=58.0, studs_per_rib=2)
    assert not two.applies and two.eta_min == pytest.approx(0.7)


def test_aisc_anchor_formulas():
    """I8.2a Q_n = 0.5 A_sa √(f'_c E_c) ≤ R_g R_p A_sa F_u; I8.2b 0.3 (t_f + 0.5 t_w) l_a √(f'_c E_c)."""
    a = math.pi * 19.0**2 / 4
    assert design.aisc_stud_strength(19.0, 28.0, 25000.0, 450.0) == pytest.approx(
        min(0.5 * a * math.sqrt(28.0 * 25000.0), 0.75 * a * 450.0), rel=1e-12
    )
    assert design.aisc_channel_strength(9.0, 6.0, 100.0, 28.0, 25000.0) == pytest.approx(
        0.3 * 12.0 * 100.0 * math.sqrt(28.0 * 25000.0), rel=1e-12
    )


def test_bad_inputs_name_the_field():
    steel = design.Steel(h=400.0, b=180.0, tw=8.6, tf=200.0, r=21.0, fy=355.0)
    with pytest.raises(design.DesignError) as e:
        design.shear(steel, factors=design.UNITY)
    assert e.value.field == "steel.tf" and isinstance(e.value, ValueError)
    with pytest.raises(design.DesignError, match="eta or n_c"):
        design.sagging(
            design.Beam(steel, design.Slab(1000.0, 100.0, 30.0)), factors=design.UNITY, eta=0.5, n_c=1.0
        )
    with pytest.raises(design.DesignError) as e:
        design.eta_min(fy=355.0, l_e=float("nan"))
    assert e.value.field == "l_e"
    with pytest.raises(design.DesignError) as e:
        design.modular_ratio(210000.0, 31000.0, loading="forever")
    assert e.value.field == "loading" and "short_term" in e.value.message
    r = design.eta_min(fy=355.0, l_e=9000.0)
    with pytest.raises(AttributeError, match="read-only"):
        r.eta_min = 1.0  # type: ignore[misc]
    with pytest.raises(AttributeError, match="has no 'm_rd'"):
        _ = r.m_rd


def pi4_hand():
    """examples/pi4.toml by hand: IPE400 (A with its fillets), f_y = 240, slab 800 × 100 of
    f_cm = 35 (the analysis' strength), smeared studs of 102 kN every 400 mm."""
    n_pl = rolled_area(**IPE400) * 240.0
    x = n_pl / (0.85 * 35.0 * 800.0)
    return {"n_pl": n_pl, "m_pl": n_pl * (200.0 + 100.0 - x / 2), "n_c": 102e3 / 400.0 * 2500.0}


def test_the_checks_of_a_model_before_the_run():
    c = design.check_model(slipbeam.Model.from_file(EXAMPLES / "pi4.toml"))
    h = pi4_hand()
    assert c.available and c.region_from == "statics"
    assert c.design.beam.steel.fy == 240.0 and c.design.beam.slab.to_dict() == {
        "b_eff": 800.0,
        "h_c": 100.0,
        "gap": 0.0,
        "fc": 35.0,
    }
    # two layers of 628 mm² at 25 and 75 mm read as one at 50 mm
    assert c.design.beam.reinforcement.to_dict() == {"area": 1256.0, "depth": 50.0, "fsk": 500.0}
    assert c.sagging.m_pl_rd == pytest.approx(h["m_pl"], rel=1e-12)
    crit = c.critical
    assert crit.region.to_dict() == {"span": [2500.0, 2500.0], "zero": [0.0, 5000.0]}
    assert crit.x == 2500.0
    assert crit.n_c == pytest.approx(h["n_c"], rel=1e-12)
    assert crit.sagging.eta == pytest.approx(h["n_c"] / h["n_pl"], rel=1e-12)
    assert crit.l_e == 5000.0 and crit.eta_min.eta_min == 0.4
    # the linear rule with the published W_pl of IPE 400 (1307 cm³, 4 digits)
    m_pl_a = 1307e3 * 240.0
    eta = h["n_c"] / h["n_pl"]
    assert crit.sagging.m_rd_linear == pytest.approx(m_pl_a + eta * (h["m_pl"] - m_pl_a), rel=5e-4)
    assert any("f_cm, not f_ck" in n for n in c.design.notes)


def test_discrete_studs_count_the_rows_in_each_shear_span():
    """Rows at 200, 600, …, 5000 mm: six left of the load at 2500 mm, seven right of it (one on
    the support): N_c = 6 × 102 kN, the smaller side."""
    spec = pi4_spec(ROOT)
    spec["connection"]["studs"]["placement"] = "discrete"
    c = design.check_model(slipbeam.Model.from_dict(spec))
    assert c.critical.n_c == pytest.approx(6 * 102e3, rel=1e-12)


def test_separate_flange_and_web_strengths_take_the_smaller():
    spec = pi4_spec(ROOT)
    section = spec["layers"]["steel"]["section"]
    section["flange_material"] = dict(section["material"], fy=300.0)
    c = design.check_model(slipbeam.Model.from_dict(spec))
    assert c.design.beam.steel.fy == 240.0
    assert any("flange f_y = 300 MPa, web f_y = 240 MPa" in n for n in c.design.notes)


def test_an_offset_slab_is_a_haunch():
    """h_b = 80 mm above the interface for a 100 mm slab: its underside 30 mm above the steel."""
    spec = pi4_spec(ROOT)
    spec["layers"]["concrete"]["h"] = 80.0
    c = design.check_model(slipbeam.Model.from_dict(spec))
    assert c.design.beam.slab.gap == pytest.approx(30.0)
    spec["layers"]["concrete"]["h"] = 40.0
    c = design.check_model(slipbeam.Model.from_dict(spec))
    assert not c.available and c.field == "layers.steel.h" and "overlaps" in c.message


def test_a_section_that_cannot_be_read_says_why(newmark_spec):
    c = design.check_model(slipbeam.Model.from_dict(newmark_spec))
    assert not c.available
    assert c.field == "layers.steel.section" and "`elastic`" in c.message
    assert design.report(c) == [f"design checks: not available ({c.field}: {c.message})"]
    r = slipbeam.Model.from_dict(newmark_spec).run()
    assert r.summary_dict()["design"]["available"] is False
    assert "design checks: not available" in r.summary()


@pytest.fixture(scope="module")
def pi4_run():
    return slipbeam.run(EXAMPLES / "pi4.toml")


def test_the_fe_peak_beside_the_resistances(pi4_run):
    """Simply supported, one point load at mid-span: the FE moment there is P L/4 at every step."""
    r = pi4_run
    h = pi4_hand()
    peak = int(np.argmax(r.load_factor))
    p = r.total_load()[peak]
    d = r.summary_dict()["design"]
    fe = d["fe"]
    assert fe["x_sagging"] == 2500.0 and fe["m_hogging"] == 0.0
    assert fe["m_sagging"] == pytest.approx(p * 5000.0 / 4, rel=1e-9)
    assert fe["ratio_m_pl_rd"] == pytest.approx(p * 5000.0 / 4 / h["m_pl"], rel=1e-9)
    assert fe["load_at_m_pl_rd"] == pytest.approx(4 * h["m_pl"] / 5000.0, rel=1e-9)
    assert d["critical"]["eta"] == pytest.approx(h["n_c"] / h["n_pl"], rel=1e-12)
    assert f"M/M_pl,Rd = {fe['ratio_m_pl_rd']:.3f}" in r.summary()


def test_the_figure_draws_the_resistances(pi4_run):
    from slipbeam import plots

    fig = plots.load_displacement(pi4_run, design=True)
    lines = {
        ln.get_label(): ln.get_ydata()[0] for ln in fig.axes[0].get_lines() if "EN 1994" in ln.get_label()
    }
    h = pi4_hand()
    (pl,) = [y for k, y in lines.items() if "M_pl,Rd" in k]
    assert pl == pytest.approx(4 * h["m_pl"] / 5000.0 / 1e3, rel=1e-9)
    assert len(lines) == 2
    assert not [
        ln for ln in plots.load_displacement(pi4_run).axes[0].get_lines() if "EN 1994" in ln.get_label()
    ]


def test_a_cantilever_hogs_by_p_l():
    """Fixed at x = 0, 2 kN down at the tip: M(x) = −P (L − x), largest magnitude P L at the
    support (the θ reaction enters the statics with its sign); no sagging region."""
    spec = pi4_spec(ROOT)
    spec["supports"] = [{"x": 0.0, "type": "fixed"}]
    spec["loads"] = [{"type": "point", "x": 5000.0, "fy": -2000.0}]
    spec["analysis"] = {"type": "load_control", "steps": 2}
    spec["kinematics"] = "linear"  # the reactions in the undeformed geometry, as the statics
    spec.pop("contact")
    r = slipbeam.Model.from_dict(spec).run()
    fe = r.design_check().fe
    assert fe.m_sagging == 0.0 and fe.load_at_m_pl_rd is None and fe.ratio_m_pl_rd == 0.0
    assert fe.x_hogging == 0.0
    assert fe.m_hogging == pytest.approx(2000.0 * 5000.0, rel=1e-9)
    assert r.design_check().critical is None
    # fixed at the right end, the load at the left: the largest |M| at x = L (the limit from the left)
    spec["supports"] = [{"x": 5000.0, "type": "fixed"}]
    spec["loads"] = [{"type": "point", "x": 0.0, "fy": -2000.0}]
    fe = slipbeam.Model.from_dict(spec).run().design_check().fe
    assert (fe.x_hogging, fe.m_sagging) == (5000.0, 0.0)
    assert fe.m_hogging == pytest.approx(2000.0 * 5000.0, rel=1e-9)
    # before the run, statics of the cantilever: no sagging region, and no note about indeterminacy
    before = design.check_model(slipbeam.Model.from_dict(spec))
    assert before.critical is None and before.region_from is None and not before.notes


def test_a_continuous_beam_finds_its_zero_moment_point():
    """CTB1 (examples/ctb1.toml, reconstructed inputs): the load P at 2000 mm of the 4000 mm span;
    with the end reaction R_A, M = R_A x up to the load and R_A x − P (x − 2000) beyond, zero at
    x₀ = 2000 P/(P − R_A): the sagging region is [0, x₀], L_e = x₀."""
    r = slipbeam.run(EXAMPLES / "ctb1.toml")
    c = r.design_check()
    peak = c.fe.peak_step
    r_a = next(x["value"] for x in r.reactions(peak) if x["x"] == 0.0 and x["dof"] == "v")
    p = -sum(ld["fy"] for ld in r.spec["loads"]) * r.load_factor[peak]
    x0 = 2000.0 * p / (p - r_a)
    assert c.region_from == "results"
    assert c.critical.x == 2000.0 and c.fe.method == "statics"
    assert c.critical.region.zero[0] == 0.0
    assert c.critical.region.zero[1] == pytest.approx(x0, rel=1e-6)
    assert c.critical.l_e == pytest.approx(x0, rel=1e-6)
    assert c.fe.m_sagging == pytest.approx(r_a * 2000.0, rel=1e-9)
    assert c.fe.x_hogging == pytest.approx(4000.0)
    # a continuous beam has no statics before the run
    before = design.check_model(slipbeam.Model.from_file(EXAMPLES / "ctb1.toml"))
    assert before.critical is None and "indeterminate" in " ".join(before.notes)


def test_the_command_line_check_prints_them(tmp_path):
    from click.testing import CliRunner

    from slipbeam.cli import main

    out = CliRunner().invoke(main, ["check", str(EXAMPLES / "pi4.toml")])
    assert out.exit_code == 0, out.output
    h = pi4_hand()
    assert f"M_pl,Rd = {h['m_pl'] / 1e6:.4g} kN·m" in out.output
    assert f"η = {h['n_c'] / h['n_pl']:.3g}" in out.output


def test_the_docs_example_runs_as_printed(capsys):
    """docs/design.md: its python block runs and prints its text block (the numbers of the hand
    calculations above: 830.8 and 770.8 kN·m; AISC I.2 M_n = 16 874 kip-in, design_aisc360.rs)."""
    import re

    text = (ROOT / "docs" / "design.md").read_text(encoding="utf-8")
    code, printed = re.search(r"^```python\n(.*?)^```\n\n```text\n(.*?)^```", text, re.S | re.M).groups()
    exec(compile(code, "docs/design.md", "exec"), {})
    out = capsys.readouterr().out.splitlines()
    assert out == printed.splitlines()


def test_staged_and_upward_reference_loads_take_the_peak_of_the_total_load():
    """examples/unshored.toml: stage 1 puts q = 2.65 N/mm on the steel (λ = 1), stage 2 a point
    load P = λ at mid-span; λ restarts in each stage, so the peak is that of the total load, and
    M = q L²/8 + P L/4 (statics of both stages' loads with the FE reactions). PI4 with an upward
    reference load and a downward target: λ < 0, M = |P| L/4."""
    r = slipbeam.run(EXAMPLES / "unshored.toml")
    fe = r.design_check().fe
    peak = int(np.argmax(np.abs(r.total_load())))
    assert fe.peak_step == peak and r.stage[peak] == 1 and fe.method == "statics"
    p = -r.load_factor[peak] * -1.0
    assert fe.m_sagging == pytest.approx(2.65 * 5000.0**2 / 8 + p * 5000.0 / 4, rel=1e-9)
    assert r.design_check().critical.l_e == 5000.0
    spec = pi4_spec(ROOT)
    spec["loads"][0]["fy"] = 1.0
    up = slipbeam.Model.from_dict(spec).run()
    fe = up.design_check().fe
    # to 20 mm the load still rises (the knee is near 10 mm, the curve hardens): the peak is the
    # last step, in the design check and in the summary alike
    assert fe.peak_step == up.n_steps - 1 == up.summary_dict()["peak_step"]
    assert up.load_factor[fe.peak_step] < 0
    assert fe.m_sagging == pytest.approx(-up.load_factor[fe.peak_step] * 5000.0 / 4, rel=1e-9)


def test_where_the_largest_moment_lies_before_the_run():
    """Statics of the model's loads: a uniform load peaks at mid-span; four-point bending has a
    span of equal moments whose weaker shear span governs (N_c = q_c × 1600 mm each side); a
    constant load does not move the section of the growing one (a point load at 1000 mm); a θ
    restraint given on its own makes the beam indeterminate, and axial loads leave the region to
    the results."""
    spec = pi4_spec(ROOT)
    spec["loads"] = [{"type": "uniform", "qy": -10.0}]
    c = design.check_model(slipbeam.Model.from_dict(spec))
    assert c.critical.x == 2500.0 and c.region_from == "statics"
    spec["loads"] = [{"type": "point", "x": x, "fy": -1.0} for x in (1600.0, 3400.0)]
    c = design.check_model(slipbeam.Model.from_dict(spec))
    assert c.critical.region.span == [1600.0, 3400.0]
    assert c.critical.x == 1600.0
    assert c.critical.n_c == pytest.approx(102e3 / 400.0 * 1600.0, rel=1e-12)
    # unequal shear spans: 3 N at 2000 mm and 5 N at 3800 mm give the reactions 3 and 5 N and
    # M = 6000 N·mm all between the loads; the shorter span, 1200 mm on the right, governs
    spec["loads"] = [{"type": "point", "x": x, "fy": -f} for x, f in ((2000.0, 3.0), (3800.0, 5.0))]
    c = design.check_model(slipbeam.Model.from_dict(spec))
    assert c.critical.region.span == [2000.0, 3800.0]
    assert c.critical.x == 3800.0
    assert c.critical.n_c == pytest.approx(102e3 / 400.0 * 1200.0, rel=1e-12)
    spec["loads"] = [
        {"type": "point", "x": 1000.0, "fy": -1.0},
        {"type": "uniform", "qy": -10.0, "constant": True},
    ]
    assert design.check_model(slipbeam.Model.from_dict(spec)).critical.x == 1000.0
    spec["supports"].append({"x": 0.0, "restrain": ["theta"]})
    c = design.check_model(slipbeam.Model.from_dict(spec))
    assert c.critical is None and "not found before the run" in " ".join(c.notes)
    spec = pi4_spec(ROOT)
    spec["loads"].append({"type": "point", "x": 5000.0, "fx": -1000.0})
    assert design.check_model(slipbeam.Model.from_dict(spec)).critical is None


def test_an_axial_load_on_the_slab_is_a_couple():
    """A pin–roller beam pulled by F along the slab's axis at the roller end, the pull taken by the
    pin on the steel: the two horizontal forces make the couple −F e (e = h_a + h_b), which the
    vertical reactions ∓F e/L balance, so M(x) = −F e x/L (hogging, largest at x = L); the FE
    moment by statics equals it."""
    spec = pi4_spec(ROOT)
    spec["loads"] = [{"type": "point", "x": 5000.0, "fx": 10e3, "layer": "concrete"}]
    spec["analysis"] = {"type": "load_control", "steps": 1}
    spec["kinematics"] = "linear"
    spec.pop("contact")
    r = slipbeam.Model.from_dict(spec).run()
    h_a, h_b = r.layer_offsets()
    fe = r.design_check().fe
    assert fe.method == "statics" and fe.m_sagging == 0.0
    assert fe.x_hogging == 5000.0
    assert fe.m_hogging == pytest.approx(10e3 * (h_a + h_b), rel=1e-9)


def test_bars_without_a_yield_stress_are_left_out():
    spec = pi4_spec(ROOT)
    bars = spec["layers"]["concrete"]["section"]["rebars"]
    bars[0]["material"] = {"type": "elastic", "E": 200000.0}
    c = design.check_model(slipbeam.Model.from_dict(spec))
    # the other layer (628 mm² at 75 mm, f_y = 500) is the reinforcement
    assert c.design.beam.reinforcement.to_dict() == {"area": 628.0, "depth": 75.0, "fsk": 500.0}
    assert any("rebars[0]" in n and "left out" in n for n in c.design.notes)
    bars[1]["material"] = {"type": "elastic", "E": 200000.0}
    c = design.check_model(slipbeam.Model.from_dict(spec))
    assert c.available and c.hogging is None and c.design.beam.reinforcement is None


def test_a_stage_with_a_duration_holds_its_loads():
    """examples/unshored_50_years.toml with its composite stage held for 100 days (λ = 0 on the
    held steps) and a point load P after it instead of the 50 years: the stages' loads stand at
    q = 0.65 + 2.0 + 8.0 N/mm, so M = q L²/8 + P L/4 by statics of the FE reactions."""
    spec = slipbeam.Model.from_file(EXAMPLES / "unshored_50_years.toml").to_dict()
    spec["stages"][2].update(duration=100.0, time_steps=2)
    spec["stages"][3] = {
        "name": "point load",
        "loads": [{"type": "point", "x": 2500.0, "fy": -20e3}],
        "analysis": {"type": "load_control", "steps": 2},
    }
    r = slipbeam.Model.from_dict(spec).run()
    fe = r.design_check().fe
    assert fe.method == "statics" and r.stage[fe.peak_step] == 3
    assert fe.m_sagging == pytest.approx(10.65 * 5000.0**2 / 8 + 20e3 * 5000.0 / 4, rel=1e-9)


def test_a_resumed_run_takes_the_integration_points(tmp_path):
    """A run resumed after the first stage does not hold the loads before its checkpoint: its
    moment comes from the integration points, and says so."""
    spec = slipbeam.Model.from_file(EXAMPLES / "unshored.toml").to_dict()
    spec["stages"][1]["analysis"].update(target=-10.0, steps=10)
    cp = tmp_path / "after.ckpt"
    slipbeam.Model.from_dict(spec).run(save_after=0, checkpoint=cp)
    r = slipbeam.resume(cp)
    fe = r.design_check().fe
    assert fe.method == "integration points"
    assert "M by integration points" in r.summary()


def test_an_axial_load_alone_has_no_moment_to_compare():
    """A pull along the steel's axis: the moment is zero everywhere (round-off only), so there is
    no sagging region and no load at M_pl,Rd."""
    spec = pi4_spec(ROOT)
    spec["loads"] = [{"type": "point", "x": 5000.0, "fx": 300e3, "layer": "steel"}]
    spec["analysis"] = {"type": "load_control", "steps": 1}
    spec.pop("contact")
    c = slipbeam.Model.from_dict(spec).run().design_check()
    assert c.fe.m_sagging == 0.0 and c.fe.m_hogging == 0.0
    assert c.critical is None and c.region_from is None and c.fe.load_at_m_pl_rd is None
