//! EN 1994-1-1:2004 design checks (`slipbeam_core::design`) against the printed numbers of
//! published worked examples and against hand calculations written out here.
//!
//! Sources (read in /tmp/research/design/REPORT.md, pages quoted there):
//! * SBE = "Steel Buildings in Europe", Multi-storey steel buildings, Part 4: Detailed design,
//!   Appendix A, Worked Example A.3 (secondary beam, IPE 270, 7.5 m; sheets 4, 5, 6, 9 of 10) and
//!   A.4 (primary beam, IPE 400, 9 m; sheets 3, 4, 5, 10 of 13). The sheets with M_Rd were not
//!   available: those moments are hand calculations here.
//! * Johnson = R. P. Johnson, Composite Structures of Steel and Concrete, 3rd ed. (2004), §3.11
//!   worked example, 406 × 178 × 60 UB (one page).
//!
//! Each tolerance is set by the rounding of the printed number (stated at each assertion).

use slipbeam_core::design::{
    class::{flange_limits, web_limits},
    classify, effective_width, elastic_section, hogging_resistance, minimum_degree_of_connection, modular_ratio,
    sagging_resistance, shear_resistance, stud_ductility, stud_resistance, Bending, CompositeBeam, Connection,
    Cracking, Deck, Loading, PartialFactors, PnaCase, Reinforcement, Slab, SteelSection,
};

const F: PartialFactors = PartialFactors::RECOMMENDED;

fn rel(a: f64, b: f64) -> f64 {
    a / b - 1.0
}

fn close(what: &str, got: f64, want: f64, tol: f64) {
    let e = rel(got, want);
    println!("{what}: {got:.6} vs {want:.6} ({:+.4} %)", 100.0 * e);
    assert!(
        e.abs() <= tol,
        "{what}: {got} vs {want}: {:+.4} % > {} %",
        100.0 * e,
        100.0 * tol
    );
}

fn ipe270() -> SteelSection {
    SteelSection {
        h: 270.0,
        b: 135.0,
        tw: 6.6,
        tf: 10.2,
        r: 15.0,
        fy: 355.0,
    }
}

fn ipe400() -> SteelSection {
    SteelSection {
        h: 400.0,
        b: 180.0,
        tw: 8.6,
        tf: 13.5,
        r: 21.0,
        fy: 355.0,
    }
}

/// SBE A.3: slab 120 mm on decking h_p = 58 mm (ribs transverse), C25/30, b_eff = 1875 mm.
fn sbe_a3() -> CompositeBeam {
    CompositeBeam {
        steel: ipe270(),
        slab: Slab::on_deck(1875.0, 120.0, 58.0, 25.0),
        reinforcement: None,
    }
}

/// SBE A.4: slab 140 mm on decking h_p = 58 mm (ribs parallel), C25/30, b_eff = 2250 mm.
fn sbe_a4() -> CompositeBeam {
    CompositeBeam {
        steel: ipe400(),
        slab: Slab::on_deck(2250.0, 140.0, 58.0, 25.0),
        reinforcement: None,
    }
}

/// SBE A.3 printed: b_eff = 2 × 7.5/8 = 1.875 m, β = 0.55 + 0.025·7.5/0.9375 = 0.75 and
/// b_eff,0 = 1.406 m (printed to 1 mm: 0.04 %). The beams are 3 m apart: b_1 = b_2 = 1.5 m, one
/// stud row (b_0 = 0).
/// Johnson printed: b_eff = 8.6/4 + 0.1 = 2.25 m (two rows 0.1 m apart, L = 8.6 m).
#[test]
fn effective_width_sbe_a3_and_johnson() {
    let w = effective_width(7500.0, 0.0, 1500.0, 1500.0).expect("valid");
    close("A.3 b_eff", w.b_eff, 1875.0, 1e-12);
    close("A.3 beta", w.beta[0], 0.75, 1e-12);
    close("A.3 b_eff,0", w.b_eff_end, 1406.0, 4e-4);
    let j = effective_width(8600.0, 100.0, 3000.0, 3000.0).expect("valid");
    close("Johnson b_eff", j.b_eff, 2250.0, 1e-12);
    assert_eq!(
        effective_width(0.0, 0.0, 1.0, 1.0).map(|_| ()).map_err(|e| e.field),
        Err("l_e")
    );
    assert_eq!(
        effective_width(1.0, -1.0, 1.0, 1.0).map(|_| ()).map_err(|e| e.field),
        Err("b_0")
    );
    assert_eq!(
        effective_width(1.0, 0.0, f64::NAN, 1.0)
            .map(|_| ())
            .map_err(|e| e.field),
        Err("b_1")
    );
    assert_eq!(
        effective_width(1.0, 0.0, 1.0, -2.0).map(|_| ()).map_err(|e| e.field),
        Err("b_2")
    );
}

/// SBE A.3 printed: P_Rd,shank = 0.8·450·π·19²/4/1.25 = 81.66 kN, P_Rd,concrete =
/// 0.29·1·19²·√(25·31000)/1.25 = 73.73 kN (both to 0.01 kN: 0.007 %), k_t = 0.7/√1·(82/58)·
/// (100/58 − 1) = 0.717 (3 digits: 0.07 %; exact 0.71665), P_Rd = 0.717 × 73.73 = 52.86 kN
/// (the source multiplies the rounded k_t: exact 52.84 kN, −0.04 %: tolerance 0.1 %).
/// SBE A.4 printed: P_Rd = 45.27 kN, ribs parallel: k_l = 0.6·(82/58)·(100/58 − 1) = 0.61427,
/// 0.61427 × 73.730 = 45.29 kN (+0.04 %, the source's rounding of k_l: tolerance 0.1 %).
#[test]
fn stud_resistance_on_decking_sbe() {
    let stud = |deck: Deck, h_sc: f64| stud_resistance(19.0, h_sc, 450.0, 25.0, 31000.0, deck, &F);
    let s = stud(transverse(82.0, 58.0, 1, 0.75), 100.0).expect("valid");
    close("A.3 P_Rd shank", s.shank, 81.66e3, 1e-4);
    close("A.3 P_Rd concrete", s.concrete, 73.73e3, 1e-4);
    close("A.3 k_t", s.k, 0.717, 7e-4);
    close("A.3 P_Rd", s.p_rd, 52.86e3, 1e-3);
    let p = stud(Deck::Parallel { b_0: 82.0, h_p: 58.0 }, 100.0).expect("valid");
    close("A.4 P_Rd", p.p_rd, 45.27e3, 1e-3);
    // a cap below the formula value 0.7166 binds
    assert_eq!(stud(transverse(82.0, 58.0, 1, 0.6), 100.0).expect("valid").k, 0.6);
    // two studs per rib: 0.7/√2; three count as two
    let k2 = 0.7 / 2.0_f64.sqrt() * (82.0 / 58.0) * (100.0 / 58.0 - 1.0);
    close(
        "k_t n_r = 2",
        stud(transverse(82.0, 58.0, 2, 1.0), 100.0).expect("valid").k,
        k2,
        1e-12,
    );
    close(
        "k_t n_r = 3",
        stud(transverse(82.0, 58.0, 3, 1.0), 100.0).expect("valid").k,
        k2,
        1e-12,
    );
    // k_l: h_sc limited to h_p + 75 in the formula, and k_l ≤ 1
    let long = stud(Deck::Parallel { b_0: 150.0, h_p: 40.0 }, 125.0).expect("valid");
    assert_eq!(long.k, 1.0);
    let field = |deck: Deck, h_sc: f64| stud(deck, h_sc).map(|_| ()).map_err(|e| e.field);
    assert_eq!(field(transverse(100.0, 90.0, 1, 0.75), 150.0), Err("deck.h_p"));
    assert_eq!(field(transverse(50.0, 58.0, 1, 0.75), 100.0), Err("deck.b_0"));
    assert_eq!(field(transverse(82.0, 58.0, 0, 0.75), 100.0), Err("deck.n_r"));
    assert_eq!(field(transverse(82.0, 58.0, 1, 0.0), 100.0), Err("deck.k_t_max"));
    assert_eq!(field(Deck::Parallel { b_0: 0.0, h_p: 58.0 }, 100.0), Err("deck.b_0"));
    assert_eq!(field(Deck::Parallel { b_0: 82.0, h_p: -1.0 }, 100.0), Err("deck.h_p"));
    assert_eq!(field(Deck::Parallel { b_0: 82.0, h_p: 58.0 }, 57.0), Err("h_sc"));
    assert_eq!(field(Deck::None, 40.0), Err("h_sc")); // h_sc/d < 3 (studs.rs)
    let bad = PartialFactors { gamma_v: -1.0, ..F };
    assert_eq!(
        stud_resistance(19.0, 100.0, 450.0, 25.0, 31000.0, Deck::None, &bad)
            .map(|_| ())
            .map_err(|e| e.field),
        Err("factors.gamma_v")
    );
}

fn transverse(b_0: f64, h_p: f64, n_r: u32, k_t_max: f64) -> Deck {
    Deck::Transverse { b_0, h_p, n_r, k_t_max }
}

/// Ribs transverse to the beam take f_u ≤ 450 MPa (EN 1994-1-1 §6.6.4.2(1)): d = 19, h_sc = 100,
/// f_u = 500 MPa, C40 (f_ck = 40, E_cm = 35 000), γ_V = 1: solid slab, the shank governs,
/// 0.8·500·283.529 = 113.41 kN (concrete 0.29·361·√(40·35 000) = 123.87 kN); on the deck
/// (b_0 = 82, h_p = 58, one stud per rib: k_t = 0.7·(82/58)·(100/58 − 1) = 0.71665, below
/// k_t,max = 0.85) the shank with 450 MPa, 0.8·450·283.529 = 102.07 kN, times k_t = 73.148 kN.
#[test]
fn transverse_ribs_take_fu_at_most_450() {
    let unity = PartialFactors::UNITY;
    let solid = stud_resistance(19.0, 100.0, 500.0, 40.0, 35000.0, Deck::None, &unity).expect("valid");
    close(
        "solid shank",
        solid.p_rd,
        0.8 * 500.0 * std::f64::consts::PI * 19.0 * 19.0 / 4.0,
        1e-12,
    );
    let deck = stud_resistance(
        19.0,
        100.0,
        500.0,
        40.0,
        35000.0,
        transverse(82.0, 58.0, 1, 0.85),
        &unity,
    )
    .expect("valid");
    let kt = 0.7 * (82.0 / 58.0) * (100.0 / 58.0 - 1.0);
    close("k_t", deck.k, kt, 1e-12);
    close(
        "deck P_Rd",
        deck.p_rd,
        kt * 0.8 * 450.0 * std::f64::consts::PI * 19.0 * 19.0 / 4.0,
        1e-12,
    );
    close("deck P_Rd by hand", deck.p_rd, 73.148e3, 1e-4);
    assert!(deck.notes.iter().any(|n| n.contains("450 MPa")), "{:?}", deck.notes);
    let bad = stud_resistance(
        19.0,
        100.0,
        450.0,
        40.0,
        35000.0,
        transverse(82.0, 58.0, 1, 1.2),
        &unity,
    );
    assert_eq!(bad.map(|_| ()).map_err(|e| e.field), Err("deck.k_t_max"));
}

/// S460 reduces M_pl,Rd by β (EN 1994-1-1 §6.2.1.2(2), Figure 6.2): SBE A.4's section with
/// f_y = 460 MPa, full connection. By hand: A = 2·180·13.5 + 373·8.6 + (4 − π)·21² = 8446.36 mm²,
/// N_pl,a = 3 885 327 N > N_c,s = 0.85·(25/1.5)·2250·82 = 2 613 750 N: the steel compression
/// (3 885 327 − 2 613 750)/2 = 635 789 N lies in the flange, z = 635 789/(180·460) = 7.6786 mm;
/// x_pl = 140 + 7.6786 = 147.679 mm of h = 540 mm, x_pl/h = 0.27348, β = 1 − 0.15·(0.27348 −
/// 0.15)/0.25 = 0.92591. Above x_pl/h = 0.4 the plastic resistance is refused.
#[test]
fn s460_takes_beta() {
    let mut beam = sbe_a4();
    beam.steel.fy = 460.0;
    let r = sagging_resistance(&beam, &F, Connection::Full, 0.0).expect("valid");
    close("S460 z", r.full.steel_pna, 7.6786, 2e-5);
    close("S460 beta", r.beta, 0.92591, 2e-5);
    close("S460 M_pl,Rd", r.m_pl_rd, r.beta * r.full.moment, 1e-12);
    assert!(r.notes.iter().any(|n| n.contains("reduced by β")), "{:?}", r.notes);
    assert_eq!(
        sagging_resistance(&sbe_a4(), &F, Connection::Full, 0.0)
            .expect("valid")
            .beta,
        1.0
    );
    // a thin slab on a deep S460 section: the PNA deep in the web
    let mut deep = sbe_a4();
    deep.steel.fy = 460.0;
    deep.slab = Slab {
        b_eff: 600.0,
        ..deep.slab
    };
    let err = sagging_resistance(&deep, &F, Connection::Full, 0.0).map(|r| r.beta);
    assert_eq!(err.map_err(|e| e.field), Err("steel.fy"));
}

/// SBE A.3, IPE 270 S355, γ_M0 = 1, γ_C = 1.5, 18 studs per half span at P_Rd.
///
/// Printed: N_c,f = 0.85·(25/1.5)·116 250 = 1647 kN (4 digits: 0.03 %; the source's N_c,f is the
/// concrete capacity, `n_c_slab` here), N_c = 0.5 × 36 × 52.86 = 952 kN (our P_Rd is 0.04 % lower,
/// tolerance 0.1 %), η = 952/1647 = 0.578 (3 digits: 0.09 %; the source's definition:
/// N_c/n_c_slab, tolerance 0.15 %).
///
/// Hand calculation with the code's N_c,f (own, exact IPE 270 geometry):
/// A = 2·135·10.2 + 249.6·6.6 + (4 − π)·15² = 2754 + 1647.36 + 193.14 = 4594.50 mm²;
/// N_pl,a = 4594.50·355 = 1 631 048 N < 0.85·16.667·1875·62 = 1 646 875 N, so
/// N_c,f = N_pl,a and η = 951 095/1 631 048 = 0.58312.
/// Full connection: PNA in the slab, x = 1 631 048/(0.85·16.667·1875) = 61.404 mm < 62;
/// M_pl,Rd = N_pl,a (120 − x/2 + 135) = 1 631 048 × 224.298 = 365.84 kN m.
/// Partial, plastic: x = 951 095/26 562.5 = 35.806 mm; the steel compression
/// (1 631 048 − 951 095)/2 = 339 977 N < b t_f f_y = 488 835 N: PNA in the flange at
/// z = 339 977/(135·355) = 7.0939 mm; M = N_c (120 − x/2) + N_pl,a·135 − 355·135·z² =
/// 951 095 × 102.097 + 220.192e6 − 2.4117e6 = 314.88 kN m.
/// W_pl = 135·10.2·259.8 + 6.6·249.6²/4 + 4(1 − π/4)·225·(124.8 − 3.351) = 357 745 + 102 797 +
/// 23 455 = 483 997 mm³ (tabulated 484 cm³); M_pl,a,Rd = 171.82 kN m; linear interpolation
/// 171.82 + 0.58312 (365.84 − 171.82) = 284.96 kN m. (REPORT.md: 365.9, 315.0, 285.1 kN m with
/// A = 4595 mm² rounded.) η_min = 1 − (355/355)(0.75 − 0.03·7.5) = 0.475.
#[test]
fn sbe_a3_secondary_beam_partial_connection() {
    let stud = stud_resistance(19.0, 100.0, 450.0, 25.0, 31000.0, transverse(82.0, 58.0, 1, 0.75), &F).expect("valid");
    let r = sagging_resistance(&sbe_a3(), &F, Connection::Partial { n_c: 18.0 * stud.p_rd }, 0.0).expect("valid");
    close("A.3 0.85 f_cd A_c (SBE's N_c,f)", r.n_c_slab, 1647e3, 3e-4);
    close("A.3 N_c", r.n_c, 952e3, 1e-3);
    close("A.3 eta (SBE's definition)", r.n_c / r.n_c_slab, 0.578, 1.5e-3);
    close("A.3 N_pl,a", r.n_pl_a, 1_631_048.0, 1e-6);
    close("A.3 N_c,f (code)", r.n_c_f, r.n_pl_a, 1e-12);
    close("A.3 eta (code)", r.eta, 0.58312, 2e-5);
    assert_eq!(r.full.case, PnaCase::Slab);
    close("A.3 x full", r.full.block_depth, 61.404, 2e-5);
    close("A.3 M_pl,Rd", r.m_pl_rd, 365.84e6, 2e-5);
    assert_eq!(r.partial.case, PnaCase::TopFlange);
    close("A.3 x partial", r.partial.block_depth, 35.806, 3e-5);
    close("A.3 z partial", r.partial.steel_pna, 7.0939, 2e-5);
    close("A.3 M_Rd plastic", r.m_rd, 314.88e6, 2e-5);
    close("A.3 M_pl,a,Rd", r.m_pl_a_rd, 171.82e6, 3e-5);
    close("A.3 M_Rd linear", r.m_rd_linear, 284.96e6, 2e-5);
    // the printed M_Ed = 172.13 kN m is below both
    assert!(172.13e6 < r.m_rd_linear);
    let e = minimum_degree_of_connection(355.0, 7500.0).expect("valid");
    close("A.3 eta_min", e.eta_min, 0.475, 1e-12);
    let d = stud_ductility(19.0, 100.0, 355.0, 7500.0, r.eta).expect("valid");
    assert!(d.ductile && d.conditions.len() == 3, "{d:?}");
    assert!(
        r.notes.iter().any(|n| n.contains("partial connection")),
        "{:?}",
        r.notes
    );
}

/// SBE A.3 printed classification of the IPE 270 (S355, ε = 0.81 printed, exact 0.8136):
/// flange c = (135 − 6.6 − 30)/2 = 49.2 mm, c/t_f = 4.82 ≤ 9ε = 7.29; web c = 270 − 20.4 − 30 =
/// 219.6 mm, c/t_w = 33.3 < 72ε = 58.3: Class 1 (the steel alone in bending, α = 0.5, ψ = −1).
/// c/t to 3 digits (0.1 %); the limits with the source's rounded ε = 0.81 (printed to 3 digits).
#[test]
fn sbe_a3_classification() {
    let s = ipe270();
    let c = classify(&s, Bending::Sagging, 135.0, 135.0, false).expect("valid");
    close("A.3 flange c", c.flange.c, 49.2, 1e-12);
    close("A.3 flange c/t", c.flange.slenderness, 4.82, 1e-3);
    close("A.3 web c", c.web.c, 219.6, 1e-12);
    close("A.3 web c/t", c.web.slenderness, 33.3, 1.5e-3);
    close(
        "A.3 9 eps (eps = 0.81)",
        c.flange.limits[0] / c.epsilon * 0.81,
        7.29,
        1e-12,
    );
    close(
        "A.3 72 eps (eps = 0.81)",
        c.web.limits[0] / c.epsilon * 0.81,
        58.3,
        5e-4,
    );
    assert_eq!((c.class, c.flange.class, c.web.class), (1, 1, 1));
    assert!((c.web.alpha - 0.5).abs() < 1e-12 && (c.web.psi + 1.0).abs() < 1e-12);
}

/// SBE A.3 printed: n_0 = 210 000/33 000 = 6.36 (3 digits: 0.06 %), b_equ = 1.875/6.36 = 0.295 m
/// (3 digits: 0.12 %), I_y = 24 540 cm⁴ (equivalent section). Hand calculation: I_a = 5790.0 cm⁴
/// (exact geometry; tabulated 5790), A_c/n_0 = 1875·62/6.3636 = 18 267.9 mm² at 58 + 31 = 89 mm
/// above the steel top; z_el = (4594.5·135 − 18 267.9·89)/22 862.4 = −43.98 mm (76.0 mm below the
/// slab top); I = 5790.0e4 + 4594.5·178.98² + 18 267.9·62²/12 + 18 267.9·45.02² = 24 795.6 cm⁴.
/// The printed 24 540 cm⁴ is 1.0 % lower: not reproduced (neither the ribs, nor n = 6.36, nor the
/// rounded b_equ explain it; the sheet with its derivation was not read), so this test asserts
/// the hand value and records the gap. A reviewer's hypothesis: with n = 210 000/31 000 = 6.774
/// (the E_cm the source takes for P_Rd) the same calculation gives 24 526 cm⁴, 0.06 % from the
/// printed value, so the source may have used 31 GPa here while printing n_0 = 6.36.
#[test]
fn sbe_a3_elastic_section() {
    let m = modular_ratio(210_000.0, 33_000.0, Loading::ShortTerm, 0.0).expect("valid");
    close("A.3 n_0", m.n0, 6.36, 6e-4);
    close("A.3 b_equ", sbe_a3().slab.b_eff / m.n0, 295.0, 1.5e-3);
    let e = elastic_section(&sbe_a3(), m.n0, Cracking::Uncracked).expect("valid");
    close("A.3 I_a", ipe270().second_moment(), 5790e4, 5e-4);
    close("A.3 z_el", e.na_below_slab_top, 76.016, 1e-4);
    close("A.3 I_y (hand)", e.second_moment, 24_795.6e4, 1e-5);
    println!(
        "A.3 I_y printed 24 540 cm4: {:+.2} %",
        100.0 * rel(e.second_moment, 24_540e4)
    );
}

/// SBE A.4, IPE 400 S355, ribs parallel; at the load point 31 studs between it and the support.
/// Printed: N_c,f = 2614 kN (4 digits: 0.02 %), N_pl,a = 2998 kN (0.02 %), N_c = 31 × 45.27 =
/// 1403 kN (our P_Rd is 0.04 % higher: 0.1 %), η = 1403/2614 = 0.537 (0.1 %), η_min =
/// 1 − (0.75 − 0.03·9) = 0.520 (exact).
/// Hand calculation: A = 8446.36 mm², N_pl,a = 2 998 457 N > 0.85·16.667·2250·82 = 2 613 750 N
/// = N_c,f (here both definitions agree). Full: the steel compression (2 998 457 − 2 613 750)/2 =
/// 192 353 N < 180·13.5·355 = 862 650 N: PNA in the flange, z = 192 353/63 900 = 3.0102 mm;
/// M_pl,Rd = 2 613 750 (140 − 41) + 2 998 457·200 − 355·180·3.0102² = 258.76e6 + 599.69e6 −
/// 0.579e6 = 857.87 kN m. Partial (N_c = 31 × 45 290.2 = 1 403 997 N): x = 1 403 997/31 875 =
/// 44.047 mm, z = (2 998 457 − 1 403 997)/2/63 900 = 12.476 mm (< 13.5: flange),
/// M = 1 403 997 (140 − 22.023) + 599.69e6 − 355·180·12.476² = 755.38 kN m;
/// M_pl,a,Rd = 1 307 148·355 = 464.04 kN m, linear 464.04 + 0.53716 (857.87 − 464.04) =
/// 675.59 kN m (REPORT.md: 857.8, 755.3, 675.5).
#[test]
fn sbe_a4_primary_beam() {
    let stud = stud_resistance(
        19.0,
        100.0,
        450.0,
        25.0,
        31000.0,
        Deck::Parallel { b_0: 82.0, h_p: 58.0 },
        &F,
    )
    .expect("valid");
    let r = sagging_resistance(&sbe_a4(), &F, Connection::Partial { n_c: 31.0 * stud.p_rd }, 0.0).expect("valid");
    close("A.4 N_c,f", r.n_c_f, 2614e3, 2e-4);
    close("A.4 N_pl,a", r.n_pl_a, 2998e3, 2e-4);
    close("A.4 N_c", r.n_c, 1403e3, 1e-3);
    close("A.4 eta", r.eta, 0.537, 1e-3);
    assert_eq!(r.full.case, PnaCase::TopFlange);
    close("A.4 z full", r.full.steel_pna, 3.0102, 3e-5);
    close("A.4 M_pl,Rd", r.m_pl_rd, 857.87e6, 1e-5);
    close("A.4 x partial", r.partial.block_depth, 44.047, 2e-5);
    close("A.4 z partial", r.partial.steel_pna, 12.476, 3e-5);
    close("A.4 M_Rd plastic", r.m_rd, 755.38e6, 1e-5);
    close("A.4 M_pl,a,Rd", r.m_pl_a_rd, 464.04e6, 1e-5);
    close("A.4 M_Rd linear", r.m_rd_linear, 675.59e6, 1e-5);
    let d = stud_ductility(19.0, 100.0, 355.0, 9000.0, r.eta).expect("valid");
    close("A.4 eta_min", d.eta_min.eta_min, 0.520, 1e-12);
    assert!(d.ductile);
    // printed M_Ed = 465.6 kN m and V_Ed = 156.20 kN; V_pl,a,Rd = 4269.458·355/√3 = 875.065 kN
    assert!(465.6e6 < r.m_rd);
    close("A.4 V_pl,a,Rd", r.v_pl_a_rd, 875.065e3, 1e-6);
    assert_eq!(r.rho, 0.0);
}

/// Johnson §3.11 (printed): A_a = 7600 mm², f_y = 355, b_eff = 2.25 m, h_c = 80 mm with the steel
/// top 150 mm below the slab top, f_cd = 16.7 (the source's rounded 25/1.5: γ_C = 25/16.7 here).
/// N_a,pl = 7600 × 0.355 = 2698 kN, N_c,f = 2.25 × 80 × 0.85 × 16.7 = 2555 kN (4 digits: 0.02 %),
/// the trial x = 2698/(2.25·0.85·16.7) = 84.6 mm > 80 (the source's 84.6 is 25/1.5-exact; with
/// 16.7 it is 84.47: 0.2 %), N_ac = 2698 − 2555 = 143 kN (3 digits: 0.35 %) = 2 × 178 (x_c − 150)
/// × 0.355, so x_c − 150 = 143/126.38 = 1.1315 mm (derived from printed values: 0.35 %).
/// The 406 × 178 × 60 UB: b = 178, t_f = 12.8, r = 10.2 (tables), h = 406; t_w = 7.765 mm is set
/// so that the geometric area is the source's 7600 mm² (tabulated 7.9 mm, A = 7650): the flange,
/// which holds the PNA, is as printed.
/// Own: M_pl,Rd = 2 555 100 (150 − 40) + 2 698 000·203 − 355·178·1.1307² = 828.67 kN m.
#[test]
fn johnson_full_connection_pna_in_the_flange() {
    let tw = (7600.0 - 2.0 * 178.0 * 12.8 - (4.0 - std::f64::consts::PI) * 10.2 * 10.2) / (406.0 - 25.6);
    let beam = CompositeBeam {
        steel: SteelSection {
            h: 406.0,
            b: 178.0,
            tw,
            tf: 12.8,
            r: 10.2,
            fy: 355.0,
        },
        slab: Slab {
            b_eff: 2250.0,
            h_c: 80.0,
            gap: 70.0,
            fc: 25.0,
        },
        reinforcement: None,
    };
    let factors = PartialFactors {
        gamma_c: 25.0 / 16.7,
        ..F
    };
    let r = sagging_resistance(&beam, &factors, Connection::Full, 0.0).expect("valid");
    close("Johnson A_a", beam.steel.area(), 7600.0, 1e-12);
    close("Johnson N_a,pl", r.n_pl_a, 2698e3, 1e-9);
    close("Johnson N_c,f", r.n_c_f, 2555e3, 2e-4);
    close("Johnson trial x", r.n_pl_a / r.n_c_slab * beam.slab.h_c, 84.6, 2e-3);
    close("Johnson N_ac", r.n_pl_a - r.n_c_f, 143e3, 3.5e-3);
    close(
        "Johnson N_ac (twice the steel compression)",
        2.0 * r.full.steel_upper_force,
        143e3,
        3.5e-3,
    );
    assert_eq!(r.full.case, PnaCase::TopFlange);
    close(
        "Johnson x_c - 150",
        r.full.steel_pna,
        143e3 / (2.0 * 178.0 * 355.0),
        3.5e-3,
    );
    close("Johnson PNA below slab top", r.full.pna_below_slab_top, 151.1307, 1e-5);
    close("Johnson M_pl,Rd (own)", r.m_pl_rd, 828.674e6, 1e-5);
}

/// A.4's section with 1000 mm² of B500 bars 30 mm below the slab top (e_s = 140 − 30 = 110 mm
/// above the steel top), γ_S = 1.15.
fn hogging_beam() -> CompositeBeam {
    CompositeBeam {
        reinforcement: Some(Reinforcement {
            area: 1000.0,
            depth: 30.0,
            fsk: 500.0,
        }),
        ..sbe_a4()
    }
}

/// Hogging, hand calculation (no published example was found):
/// f_sd = 500/1.15 = 434.783 MPa, N_s = 434 783 N; N_pl,a = 2 998 457 N; the steel above z in
/// tension carries (2 998 457 − 434 783)/2 = 1 281 837 N > the flange's 862 650 N; the top flange,
/// its fillets (2(1 − π/4)·21² = 189.279 mm²) and the web over r: 355 (2430 + 189.279 + 8.6·21) =
/// 993 957 N < 1 281 837: PNA in the web below the fillets at
/// z = 34.5 + (1 281 837 − 993 957)/(8.6·355) = 34.5 + 94.294 = 128.794 mm.
/// S(z) = 355 [180·13.5²/2 + 189.279 (13.5 + 4.6907) + 8.6 (128.794² − 13.5²)/2] = 32.0885e6 N mm
/// (spandrel centroid e = (10 − 3π)/(12 − 3π)·21 = 4.6907 mm from the flange face);
/// M_pl,Rd⁻ = 434 783·110 + 2 998 457·200 − 2·32.0885e6 = 47.826e6 + 599.691e6 − 64.177e6 =
/// 583.34 kN m.
/// Class (hogging, bottom flange and lower web in compression): α = (365.5 − 128.794)/331 =
/// 0.71512 > 0.5, Class 1 limit 396·0.81362/(13·0.71512 − 1) = 38.834 ≥ c/t_w = 331/8.6 = 38.488:
/// Class 1; bottom flange c/t = 64.7/13.5 = 4.793 ≤ 9ε = 7.323: Class 1.
#[test]
fn hogging_with_reinforcement_pna_in_the_web() {
    let r = hogging_resistance(&hogging_beam(), &F, 0.0).expect("valid");
    close("hog f_sd", r.fsd, 434.7826, 1e-6);
    close("hog N_s", r.n_s, 434_782.6, 1e-6);
    assert_eq!(r.block.case, PnaCase::Web);
    close("hog z", r.block.steel_pna, 128.7942, 1e-6);
    close("hog steel tension", r.block.steel_upper_force, 1_281_837.2, 1e-6);
    close("hog M_pl,Rd-", r.m_pl_rd, 583.3405e6, 1e-6);
    let c = classify(&hogging_beam().steel, Bending::Hogging, r.block.steel_pna, 200.0, true).expect("valid");
    close("hog alpha", c.web.alpha, 0.715123, 1e-5);
    close("hog web Class 1 limit", c.web.limits[0], 38.8342, 1e-5);
    close("hog flange c/t", c.flange.slenderness, 4.79259, 1e-5);
    assert_eq!((c.class, c.web.class, c.flange.class), (1, 1, 1));
    // the slab restraint does not hold the bottom flange: it is checked (and not "restrained")
    assert!(c.flange.note.contains("outstand"));
}

/// Hogging, edge cases: bars stronger than the steel (N_s ≥ N_pl,a: PNA at the bars, M =
/// N_pl,a (e_s + h/2) = 2 998 457 × 310 = 929.52 kN m); a small bar force leaving the PNA in the
/// tension flange (A_s = 3000 mm², f_sk = 900, γ_S = 1: N_s = 2.7 MN, the tension above z is
/// (2 998 457 − 2 700 000)/2 = 149 228 N < 862 650 N: z = 149 228/63 900 = 2.3353 mm,
/// M = 2.7e6·110 + 599.691e6 − 355·180·2.3353² = 896.34 kN m); no reinforcement → error.
#[test]
fn hogging_edge_cases() {
    let mut beam = hogging_beam();
    beam.reinforcement = Some(Reinforcement {
        area: 10_000.0,
        depth: 30.0,
        fsk: 500.0,
    });
    let r = hogging_resistance(&beam, &F, 0.0).expect("valid");
    assert_eq!(r.block.case, PnaCase::Slab);
    close("hog all steel compressed", r.m_pl_rd, 2_998_457.0 * 310.0, 1e-6);
    assert!(r.notes.iter().any(|n| n.contains("fully compressed")));
    beam.reinforcement = Some(Reinforcement {
        area: 3000.0,
        depth: 30.0,
        fsk: 900.0,
    });
    let r = hogging_resistance(&beam, &PartialFactors::UNITY, 0.0).expect("valid");
    assert_eq!(r.block.case, PnaCase::TopFlange);
    close("hog z in the flange", r.block.steel_pna, 2.33534, 1e-5);
    close("hog M flange case", r.m_pl_rd, 896.340e6, 1e-5);
    let none = hogging_resistance(&sbe_a4(), &F, 0.0);
    assert_eq!(none.map(|_| ()).map_err(|e| e.field), Err("reinforcement"));
}

/// M–V interaction, V_Ed = 0.75 V_pl,a,Rd (V_pl,a,Rd = 875 065 N): ρ = (1.5 − 1)² = 0.25, the web
/// strip (373 × 8.6 = 3207.8 mm²) at 0.75·355 = 266.25 MPa.
/// Hogging: N_pl,a = 355 (2·2430 + 2·189.279) + 266.25·3207.8 = 1 859 688 + 854 077 =
/// 2 713 765 N; tension above z (2 713 765 − 434 783)/2 = 1 139 491 N; to below the fillets
/// 355 (2430 + 189.279) + 266.25·8.6·21 = 977 929 N; z = 34.5 + 161 562/(8.6·266.25) = 105.059 mm;
/// S(z) = 355 (2430·6.75 + 189.279·18.1907) + 266.25·8.6 (105.059² − 13.5²)/2 = 19.4730e6;
/// M = 434 783·110 + 2 713 765·200 − 2·19.4730e6 = 551.633 kN m (583.34 without V).
/// Sagging (A.4, N_c = 1 403 997 N): N_pl,a = 2 713 765 > N_c,s, so N_c,f = 2 613 750 still;
/// steel compression (2 713 765 − 1 403 997)/2 = 654 884 N < 862 650: z = 654 884/63 900 =
/// 10.2486 mm; M = 1 403 997 × 117.977 + 2 713 765·200 − 355·180·10.2486² = 701.680 kN m.
#[test]
fn moment_shear_interaction() {
    let v_pl = shear_resistance(&ipe400(), &F, 0.0).expect("valid").v_pl_a_rd;
    close("V_pl,a,Rd", v_pl, 875_065.2, 1e-6);
    let v = 0.75 * v_pl;
    let h = hogging_resistance(&hogging_beam(), &F, v).expect("valid");
    close("hog rho", h.rho, 0.25, 1e-12);
    close("hog N_pl,a reduced", h.n_pl_a, 2_713_764.7, 1e-6);
    close("hog z reduced", h.block.steel_pna, 105.0589, 1e-6);
    close("hog M_V", h.m_pl_rd, 551.6331e6, 1e-6);
    let stud = stud_resistance(
        19.0,
        100.0,
        450.0,
        25.0,
        31000.0,
        Deck::Parallel { b_0: 82.0, h_p: 58.0 },
        &F,
    )
    .expect("valid");
    let s = sagging_resistance(&sbe_a4(), &F, Connection::Partial { n_c: 31.0 * stud.p_rd }, v).expect("valid");
    close("sag rho", s.rho, 0.25, 1e-12);
    close("sag N_c,f", s.n_c_f, 2_613_750.0, 1e-9);
    close("sag z reduced", s.partial.steel_pna, 10.24857, 1e-5);
    close("sag M_V", s.m_rd, 701.680e6, 1e-6);
    // at V_Ed = 0.5 V_pl no reduction; above V_pl an error naming v_ed
    let s50 = sagging_resistance(&sbe_a4(), &F, Connection::Full, 0.5 * v_pl).expect("valid");
    assert_eq!(s50.rho, 0.0);
    let over = sagging_resistance(&sbe_a4(), &F, Connection::Full, 1.01 * v_pl);
    assert_eq!(over.map(|_| ()).map_err(|e| e.field), Err("v_ed"));
    let over = hogging_resistance(&hogging_beam(), &F, 1.01 * v_pl);
    assert_eq!(over.map(|_| ()).map_err(|e| e.field), Err("v_ed"));
}

/// §6.6.1.2(1), equal flanges: η_min = 1 − (355/f_y)(0.75 − 0.03 L_e) ≥ 0.4 for L_e ≤ 25 m, 1 above.
/// f_y = 355: L_e = 25 m → 1 − 0 = 1 (formula); 25.001 m → 1 (long span); 24.999 m →
/// 1 − 0.03·0.001 = 0.99997. Floor: L_e = 5 m → 1 − 0.60 = 0.40 (formula meets the floor);
/// 4 m → 1 − 0.63 = 0.37 → 0.4 (floor); 6 m → 0.43. f_y = 460, L_e = 10 m: 1 − 0.77174·0.45 =
/// 0.65272; f_y = 235, 10 m: 1 − 1.51064·0.45 = 0.32021 → 0.4.
#[test]
fn minimum_degree_of_connection_edges() {
    let e = |fy: f64, l: f64| minimum_degree_of_connection(fy, l).expect("valid");
    use slipbeam_core::design::connection::EtaMinRule::{Floor, Formula, LongSpan};
    assert_eq!((e(355.0, 25_000.0).eta_min, e(355.0, 25_000.0).rule), (1.0, Formula));
    assert_eq!((e(355.0, 25_001.0).eta_min, e(355.0, 25_001.0).rule), (1.0, LongSpan));
    close("eta_min 24.999 m", e(355.0, 24_999.0).eta_min, 0.99997, 1e-12);
    close("eta_min 5 m", e(355.0, 5000.0).eta_min, 0.4, 1e-12);
    assert_eq!(e(355.0, 4000.0).rule, Floor);
    assert_eq!(e(355.0, 4000.0).eta_min, 0.4);
    close("formula 4 m", e(355.0, 4000.0).formula, 0.37, 1e-12);
    close("eta_min 6 m", e(355.0, 6000.0).eta_min, 0.43, 1e-12);
    close(
        "eta_min S460",
        e(460.0, 10_000.0).eta_min,
        1.0 - 355.0 / 460.0 * 0.45,
        1e-12,
    );
    close("eta_min S460 (hand)", e(460.0, 10_000.0).eta_min, 0.652717, 1e-6);
    assert_eq!(e(235.0, 10_000.0).eta_min, 0.4);
    assert_eq!(
        minimum_degree_of_connection(0.0, 1.0).map(|_| ()).map_err(|x| x.field),
        Err("fy")
    );
    assert_eq!(
        minimum_degree_of_connection(355.0, -1.0)
            .map(|_| ())
            .map_err(|x| x.field),
        Err("l_e")
    );
}

/// §6.6.1.2(1) ductility conditions, each reported: d = 16 and 25 pass, 15.9 and 25.1 fail;
/// h_sc = 4d passes, less fails; η below η_min fails (A.4: 0.519 < 0.520).
#[test]
fn stud_ductility_conditions() {
    let c = |d: f64, h: f64, eta: f64| stud_ductility(d, h, 355.0, 9000.0, eta).expect("valid");
    assert!(c(16.0, 64.0, 0.6).ductile && c(25.0, 100.0, 0.6).ductile);
    let small = c(15.9, 100.0, 0.6);
    assert!(!small.ductile && !small.conditions[0].pass && small.conditions[1].pass && small.conditions[2].pass);
    assert!(small.conditions[0].detail.contains("15.9"));
    assert!(!c(25.1, 120.0, 0.6).conditions[0].pass);
    let short = c(19.0, 75.0, 0.6);
    assert!(!short.ductile && !short.conditions[1].pass && short.conditions[0].pass);
    assert!(c(19.0, 76.0, 0.6).conditions[1].pass);
    let low = c(19.0, 100.0, 0.519);
    assert!(!low.ductile && !low.conditions[2].pass);
    assert!(c(19.0, 100.0, 0.52).ductile);
    let field =
        |d: f64, h: f64, fy: f64, l: f64, eta: f64| stud_ductility(d, h, fy, l, eta).map(|_| ()).map_err(|e| e.field);
    assert_eq!(field(0.0, 100.0, 355.0, 9000.0, 0.5), Err("d"));
    assert_eq!(field(19.0, -1.0, 355.0, 9000.0, 0.5), Err("h_sc"));
    assert_eq!(field(19.0, 100.0, 355.0, 9000.0, 0.0), Err("eta"));
    assert_eq!(field(19.0, 100.0, 355.0, 9000.0, 1.2), Err("eta"));
    assert_eq!(field(19.0, 100.0, f64::NAN, 9000.0, 0.5), Err("fy"));
    assert_eq!(field(19.0, 100.0, 355.0, 0.0, 0.5), Err("l_e"));
}

/// A section with ε = 1 (f_y = 235) and round numbers: t_f = 10, r = 12, t_w = 5, h = 404 (web
/// c = 404 − 20 − 24 = 360, c/t_w = 72), flange c = (b − 5 − 24)/2.
fn round_section(b: f64, tw: f64) -> SteelSection {
    SteelSection {
        h: 404.0,
        b,
        tw,
        tf: 10.0,
        r: 12.0,
        fy: 235.0,
    }
}

/// Class boundaries of Table 5.2, exactly on them (ε = 1): flange c/t = 9 (b = 209) is Class 1,
/// just above Class 2; 10 (b = 229) Class 2; 14 (b = 309) Class 3, above it Class 4. A sagging
/// flange restrained by the slab is Class 1 whatever c/t.
#[test]
fn flange_class_boundaries() {
    let class = |b: f64| classify(&round_section(b, 5.0), Bending::Hogging, 202.0, 202.0, false).expect("valid");
    assert_eq!(class(209.0).flange.slenderness, 9.0);
    assert_eq!(class(209.0).flange.class, 1);
    assert_eq!(class(209.001).flange.class, 2);
    assert_eq!(class(229.0).flange.class, 2);
    assert_eq!(class(229.001).flange.class, 3);
    assert_eq!(class(309.0).flange.class, 3);
    assert_eq!(class(309.001).flange.class, 4);
    assert_eq!(flange_limits(1.0), [9.0, 10.0, 14.0]);
    let c4 = class(309.001);
    assert_eq!(
        (c4.class, c4.governing),
        (4, slipbeam_core::design::class::Element::Flange)
    );
    let restrained = classify(&round_section(309.001, 5.0), Bending::Sagging, 202.0, 202.0, true).expect("valid");
    assert_eq!(restrained.flange.class, 1);
    assert!(restrained.flange.note.contains("5.5.2"));
    let free = classify(&round_section(309.001, 5.0), Bending::Sagging, 202.0, 202.0, false).expect("valid");
    assert_eq!(free.flange.class, 4);
}

/// Web boundaries (ε = 1, c = 360 from y1 = 22 to y2 = 382): at α = 0.5 (z = 202, both branches
/// 36/0.5 = 396/5.5 = 72) c/t_w = 72 is Class 1; z = 201.9 (hogging: α = 180.1/360 > 0.5, limit
/// 396/(13·0.500278 − 1) = 71.953) Class 2; z = 202.1 (α < 0.5, 36/α = 72.04) Class 1.
/// Class 3 with ψ: t_w = 3.6 (c/t = 100) at α = 0.5 fails Class 2 (456/5.5 = 82.9); ψ = −1
/// (z_el = 202): 62 (1 + 1)·1 = 124 ≥ 100 → Class 3; z_el = 262: ψ = (22 − 262)/(382 − 262) = −2,
/// 62·3·√2 = 263.04; z_el = 22: ψ = 0, 42/0.67 = 62.687 < 100 → Class 4. t_w = 2.8 (c/t = 128.57)
/// at ψ = −1 → Class 4. Sagging mirrors hogging (compression above z).
#[test]
fn web_class_boundaries() {
    let s = round_section(209.0, 5.0);
    let hog = |s: &SteelSection, z: f64, z_el: f64| classify(s, Bending::Hogging, z, z_el, false).expect("valid");
    let at = hog(&s, 202.0, 202.0);
    assert_eq!((at.web.slenderness, at.web.alpha), (72.0, 0.5));
    assert_eq!(at.web.limits[0], 72.0);
    assert_eq!(at.web.class, 1);
    close(
        "both branches at alpha = 0.5",
        web_limits(0.5 + 1e-15, -1.0, 1.0)[0],
        72.0,
        1e-12,
    );
    let above = hog(&s, 201.9, 201.9);
    close(
        "Class 1 limit, alpha > 0.5",
        above.web.limits[0],
        396.0 / (13.0 * 180.1 / 360.0 - 1.0),
        1e-12,
    );
    assert_eq!(above.web.class, 2);
    assert_eq!(hog(&s, 202.1, 202.1).web.class, 1);
    let sag = classify(&s, Bending::Sagging, 201.9, 201.9, true).expect("valid");
    assert_eq!(sag.web.class, 1); // compression above: α = 179.9/360 < 0.5
    assert_eq!(
        classify(&s, Bending::Sagging, 202.1, 202.1, true)
            .expect("valid")
            .web
            .class,
        2
    );
    let thin = round_section(209.0, 3.6);
    let c3 = hog(&thin, 202.0, 202.0);
    close("psi = -1", c3.web.psi, -1.0, 1e-12);
    close("Class 3 limit psi = -1", c3.web.limits[2], 124.0, 1e-12);
    assert_eq!(
        (c3.web.class, c3.class, c3.governing),
        (3, 3, slipbeam_core::design::class::Element::Web)
    );
    let psi2 = hog(&thin, 202.0, 262.0);
    close("psi = -2", psi2.web.psi, -2.0, 1e-12);
    close(
        "Class 3 limit psi = -2",
        psi2.web.limits[2],
        62.0 * 3.0 * 2.0_f64.sqrt(),
        1e-12,
    );
    let psi0 = hog(&thin, 202.0, 22.0);
    close("Class 3 limit psi = 0", psi0.web.limits[2], 42.0 / 0.67, 1e-12);
    assert_eq!(psi0.web.class, 4);
    assert_eq!(hog(&round_section(209.0, 2.8), 202.0, 202.0).web.class, 4);
    // web in tension (sagging PNA in the flange): Class 1
    let t = classify(&thin, Bending::Sagging, 5.0, -30.0, true).expect("valid");
    assert_eq!(t.web.class, 1);
    assert!(t.web.note.contains("tension"));
    let field = |z: f64, z_el: f64| {
        classify(&s, Bending::Sagging, z, z_el, true)
            .map(|_| ())
            .map_err(|e| e.field)
    };
    assert_eq!(field(-1.0, 0.0), Err("z_plastic"));
    assert_eq!(field(500.0, 0.0), Err("z_plastic"));
    assert_eq!(field(100.0, f64::NAN), Err("z_elastic"));
    assert_eq!(
        classify(&SteelSection { fy: -1.0, ..s }, Bending::Sagging, 1.0, 1.0, true)
            .map(|_| ())
            .map_err(|e| e.field),
        Err("steel.fy")
    );
}

/// §5.4.2.2: n_0 = 210 000/31 000 = 6.7742; φ_t = 2: permanent n_L = 6.7742 (1 + 2.2) = 21.677,
/// shrinkage 6.7742 (1 + 1.1) = 14.226, imposed deformation 6.7742·4 = 27.097.
/// Cracked section (hogging_beam: IPE 400 + 1000 mm² at 110 mm above the steel top, E_s = E_a):
/// A = 8446.36 + 1000 = 9446.36 mm², z_el = (8446.36·200 − 1000·110)/9446.36 = 167.183 mm,
/// I = 23 128.4e4 + 8446.36·32.817² + 1000·277.183² = 31 721.0 cm⁴ (I_a = 23 128.37 cm⁴ exact
/// geometry, tabulated 23 130).
#[test]
fn modular_ratios_and_cracked_section() {
    let m = |l: Loading| modular_ratio(210_000.0, 31_000.0, l, 2.0).expect("valid");
    close("n0", m(Loading::ShortTerm).n_l, 6.774194, 1e-6);
    close("n_L permanent", m(Loading::Permanent).n_l, 21.677419, 1e-6);
    close("n_L shrinkage", m(Loading::Shrinkage).n_l, 14.225806, 1e-6);
    close("n_L imposed", m(Loading::ImposedDeformation).n_l, 27.096774, 1e-6);
    let c = elastic_section(&hogging_beam(), 6.77, Cracking::Cracked).expect("valid");
    close("cracked A", c.area, 9446.358, 1e-6);
    close("cracked z_el", c.na_below_steel_top, 167.1831, 1e-6);
    close("cracked I", c.second_moment, 31_721.05e4, 1e-5);
    assert_eq!(c.concrete_area, 0.0);
    let field = |ea: f64, ecm: f64, phi: f64| {
        modular_ratio(ea, ecm, Loading::Permanent, phi)
            .map(|_| ())
            .map_err(|e| e.field)
    };
    assert_eq!(field(0.0, 1.0, 1.0), Err("e_a"));
    assert_eq!(field(1.0, -1.0, 1.0), Err("e_cm"));
    assert_eq!(field(1.0, 1.0, -0.1), Err("phi_t"));
    assert_eq!(
        elastic_section(&sbe_a3(), 0.0, Cracking::Uncracked)
            .map(|_| ())
            .map_err(|e| e.field),
        Err("n")
    );
}

/// Errors name the offending field; partial connection beyond N_c,f is full (with a note).
#[test]
fn sagging_inputs() {
    let field = |beam: &CompositeBeam, f: &PartialFactors, c: Connection| {
        sagging_resistance(beam, f, c, 0.0).map(|_| ()).map_err(|e| e.field)
    };
    let b = sbe_a4();
    assert_eq!(field(&b, &F, Connection::Partial { n_c: 0.0 }), Err("connection.n_c"));
    assert_eq!(field(&b, &F, Connection::Degree { eta: -0.1 }), Err("connection.eta"));
    assert_eq!(field(&b, &F, Connection::Degree { eta: 1.1 }), Err("connection.eta"));
    for (name, bad) in [
        ("factors.gamma_m0", PartialFactors { gamma_m0: 0.0, ..F }),
        ("factors.gamma_c", PartialFactors { gamma_c: f64::NAN, ..F }),
        ("factors.gamma_s", PartialFactors { gamma_s: -1.0, ..F }),
        ("factors.gamma_v", PartialFactors { gamma_v: 0.0, ..F }),
    ] {
        assert_eq!(field(&b, &bad, Connection::Full), Err(name));
    }
    let thin_slab = CompositeBeam {
        slab: Slab { h_c: 0.0, ..b.slab },
        ..b
    };
    assert_eq!(field(&thin_slab, &F, Connection::Full), Err("slab.h_c"));
    let e = sagging_resistance(&b, &F, Connection::Degree { eta: 1.5 }, 0.0).map_err(|e| e.to_string());
    assert!(e.is_err_and(|m| m.starts_with("connection.eta:")));
    assert_eq!(
        sagging_resistance(&b, &F, Connection::Full, -5.0)
            .map(|_| ())
            .map_err(|e| e.field),
        Err("v_ed")
    );
    let over = sagging_resistance(&b, &F, Connection::Partial { n_c: 1e9 }, 0.0).expect("valid");
    assert_eq!(over.eta, 1.0);
    assert_eq!(over.m_rd, over.m_pl_rd);
    assert!(over.notes.iter().any(|n| n.contains("full shear connection")));
    let half = sagging_resistance(&b, &F, Connection::Degree { eta: 0.5 }, 0.0).expect("valid");
    close("Degree eta = 0.5", half.n_c, 0.5 * half.n_c_f, 1e-12);
    // a degree of connection so low that the steel PNA is in the web: η = 0.1, N_c = 261 375 N,
    // steel compression (2 998 457 − 261 375)/2 = 1 368 541 N > 993 957 N (flange + fillets + r of web):
    // z = 34.5 + 374 584/3053 = 157.194 mm, S(z) = 355 (16 402.5 + 3443.10 + 8.6 (157.194² − 182.25)/2)
    // = 355 × 125 314.5 = 44.4867e6; x = 261 375/31 875 = 8.2 mm;
    // M = 261 375 (140 − 4.1) + 599.691e6 − 88.9733e6 = 35.521e6 + 510.718e6 = 546.24 kN m
    let web = sagging_resistance(&b, &F, Connection::Degree { eta: 0.1 }, 0.0).expect("valid");
    assert_eq!(web.partial.case, PnaCase::Web);
    close("web PNA z", web.partial.steel_pna, 157.194, 5e-6);
    close("web PNA M", web.m_rd, 546.24e6, 1e-5);
    // serde: the result serialises with the case names
    let json = serde_json::to_string(&web).expect("serialises");
    assert!(json.contains("\"case\":\"web\"") && json.contains("\"eta\""), "{json}");
}

/// §6.6.1.2(3), 19 mm studs through transverse decking: η_min = 1 − (355/f_y)(1.0 − 0.04 L_e) ≥ 0.4
/// for L_e ≤ 25 m, 1 above. f_y = 355: 25 m → 1.0 (formula), 25.001 m → 1 (long span); 15 m →
/// 1 − 0.40 = 0.60; the floor at 1 − 1.0 + 0.04 L_e = 0.4, L_e = 10 m → 0.4 (formula), 9 m → 0.36
/// → 0.4. f_y = 275, 20 m: 1 − 1.290909·0.2 = 0.741818. Each condition at its edge: h_sc = 76 /
/// 75.9, b_0/h_p = 2 / 1.99, h_p = 60 / 60.1, d = 19 / 22, one / two studs per rib; when one
/// fails, (1) applies (15 m: 1 − 0.30 = 0.70).
#[test]
fn minimum_degree_of_connection_on_transverse_decking() {
    use slipbeam_core::design::connection::EtaMinRule::{Floor, Formula, LongSpan};
    use slipbeam_core::design::minimum_degree_of_connection_on_deck as deck;
    let ok = |fy: f64, l: f64| deck(fy, l, 19.0, 100.0, 150.0, 58.0, 1).expect("valid");
    let r = ok(355.0, 25_000.0);
    assert!(r.applies);
    assert_eq!(
        (r.deck.eta_min, r.deck.rule, r.deck.clause.as_str()),
        (1.0, Formula, "6.6.1.2(3)")
    );
    assert_eq!(
        (ok(355.0, 25_001.0).eta_min, ok(355.0, 25_001.0).deck.rule),
        (1.0, LongSpan)
    );
    close("deck 15 m", ok(355.0, 15_000.0).eta_min, 0.60, 1e-12);
    close("deck 10 m", ok(355.0, 10_000.0).eta_min, 0.40, 1e-12);
    assert_eq!(ok(355.0, 10_000.0).deck.rule, Formula);
    assert_eq!((ok(355.0, 9000.0).eta_min, ok(355.0, 9000.0).deck.rule), (0.4, Floor));
    close("deck S275 20 m", ok(275.0, 20_000.0).eta_min, 0.741818, 1e-6);
    let with =
        |d: f64, h_sc: f64, b_0: f64, h_p: f64, n: u32| deck(355.0, 15_000.0, d, h_sc, b_0, h_p, n).expect("valid");
    assert!(with(19.0, 76.0, 120.0, 60.0, 1).applies);
    for (failing, r) in [
        ("h_sc", with(19.0, 75.9, 150.0, 58.0, 1)),
        ("b_0/h_p", with(19.0, 100.0, 119.4, 60.0, 1)),
        ("h_p", with(19.0, 100.0, 150.0, 60.1, 1)),
        ("d", with(22.0, 100.0, 150.0, 58.0, 1)),
        ("per rib", with(19.0, 100.0, 150.0, 58.0, 2)),
    ] {
        assert!(!r.applies, "{failing}");
        assert_eq!(r.conditions.iter().filter(|c| !c.pass).count(), 1, "{failing}");
        close(&format!("(1) governs when {failing} fails"), r.eta_min, 0.70, 1e-12);
        assert_eq!(r.general.clause, "6.6.1.2(1)");
    }
    assert_eq!(
        deck(355.0, 15_000.0, 19.0, 100.0, 0.0, 58.0, 1)
            .map(|_| ())
            .map_err(|e| e.field),
        Err("b_0")
    );
}
