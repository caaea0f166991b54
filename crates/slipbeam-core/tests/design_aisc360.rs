//! AISC 360-22 Chapter I checks (`slipbeam_core::design::aisc`) against AISC Design Examples
//! Example I.1 (W21×50, 45 ft span, 10 ft spacing, 3 in deck + 4½ in concrete, f'_c = 4 ksi) and
//! hand calculations. The module works in N, mm, MPa: the US units are converted here with
//! 1 in = 25.4 mm, 1 kip = 4448.2216 N, 1 ksi = 6.894757 MPa.
//!
//! Source quality (REPORT.md §6): the AISC PDF itself was not read; the printed values come from
//! a scan of the v13/14 example's first page (loads, b_eff = 120 in) and a secondary paraphrase
//! of the current edition (ΣQ_n = 386 kips, a = 0.95 in, Q_n = 17.2 kips, φ_b M_n = 769 kip-ft,
//! M_n/Ω_b = 512 kip-ft), each confirmed by the hand calculation below.
//!
//! W21×50 (AISC Manual Table 1-1): d = 20.8, b_f = 6.53, t_f = 0.535, t_w = 0.380 in,
//! k_des = 1.02 in, so the root radius r = k_des − t_f = 0.485 in; with the fillets
//! A = 2·6.53·0.535 + 19.73·0.380 + (4 − π)·0.485² = 6.9871 + 7.4974 + 0.2019 = 14.686 in²
//! (tabulated 14.7).

use slipbeam_core::design::{
    aisc::{Governs, OMEGA_B, PHI_B},
    aisc_flexure, channel_anchor_strength, stud_strength, PnaCase, Slab, SteelSection,
};

const IN: f64 = 25.4;
const KIP: f64 = 4448.2216;
const KSI: f64 = 6.894757;
const KIP_FT: f64 = KIP * 12.0 * IN;

fn close(what: &str, got: f64, want: f64, tol: f64) {
    let e = got / want - 1.0;
    println!("{what}: {got:.6} vs {want:.6} ({:+.4} %)", 100.0 * e);
    assert!(
        e.abs() <= tol,
        "{what}: {got} vs {want}: {:+.4} % > {} %",
        100.0 * e,
        100.0 * tol
    );
}

fn w21x50() -> SteelSection {
    SteelSection {
        h: 20.8 * IN,
        b: 6.53 * IN,
        tw: 0.380 * IN,
        tf: 0.535 * IN,
        r: (1.02 - 0.535) * IN,
        fy: 50.0 * KSI,
    }
}

/// b_eff = min(2 × 45/8 = 11.25 ft, 10 ft) = 120 in, 4.5 in of concrete above a 3 in deck (ribs
/// perpendicular: the concrete in the ribs is neglected, I3.2c).
fn slab() -> Slab {
    Slab {
        b_eff: 120.0 * IN,
        h_c: 4.5 * IN,
        gap: 3.0 * IN,
        fc: 4.0 * KSI,
    }
}

/// Example I.1 with ΣQ_n = 386 kips. Hand calculation (kips, in):
/// a = 386/(0.85·4·120) = 0.94608 in, Y2 = 7.5 − a/2 = 7.02696 in;
/// C_s = (14.6864·50 − 386)/2 = 174.160 kips < b_f t_f F_y = 6.53·0.535·50 = 174.677 kips, so
/// the PNA is in the top flange, just above its underside (the Manual's BFL location):
/// Y1 = 174.160/(6.53·50) = 0.53342 in (t_f = 0.535);
/// M_n = 386·(10.4 + 7.02696) + 2·174.160·(10.4 − 0.26671) = 6726.8 + 3529.7 = 10 256.4 kip-in
/// = 854.70 kip-ft; φ_b M_n = 0.9·854.70 = 769.23 kip-ft, M_n/Ω_b = 854.70/1.67 = 511.80 kip-ft.
/// Printed: a = 0.95 in (2 digits: ±0.5 %, tolerance 0.5 %), φ_b M_n = 769 kip-ft and
/// M_n/Ω_b = 512 kip-ft (3 digits: ±0.07 %; with A = 14.7 in² rounded by the Manual, 0.1 % more:
/// tolerance 0.2 %); Y1 against t_f (the BFL location of Table 3-19: 0.3 %).
#[test]
fn example_i1_partial_composite() {
    let q = 386.0 * KIP;
    let r = aisc_flexure(&w21x50(), &slab(), Some(q)).expect("valid");
    close("I.1 A_s [in2]", w21x50().area() / (IN * IN), 14.6864, 1e-5);
    assert_eq!(r.governs, Governs::Anchors);
    close("I.1 a [in] (printed)", r.a / IN, 0.95, 5e-3);
    close("I.1 a [in] (hand)", r.a / IN, 0.946078, 1e-6);
    close("I.1 Y2 [in]", r.y2 / IN, 7.026961, 1e-6);
    close("I.1 C_s [kips]", r.c_s / KIP, 174.1605, 1e-6);
    assert_eq!(r.block.case, PnaCase::TopFlange);
    close("I.1 Y1 [in] (hand)", r.y1 / IN, 0.533416, 1e-6);
    close("I.1 Y1 vs t_f (BFL)", r.y1 / IN, 0.535, 3e-3);
    close("I.1 M_n [kip-ft] (hand)", r.mn / KIP_FT, 854.704, 1e-6);
    close("I.1 phi_b M_n [kip-ft]", r.phi_mn / KIP_FT, 769.0, 2e-3);
    close("I.1 M_n/Omega_b [kip-ft]", r.mn_over_omega / KIP_FT, 512.0, 2e-3);
    assert_eq!((PHI_B, OMEGA_B), (0.90, 1.67));
    // the printed M_u = 678 kip-ft (current loads) is below φ_b M_n
    assert!(678.0 * KIP_FT < r.phi_mn);
    // the web is compact for the plastic distribution: h/t_w = (20.8 − 1.07 − 0.97)/0.38 = 49.37
    // ≤ 3.76 √(29 000/50) = 90.55
    close("I.1 h/t_w", r.web_slenderness, 18.76 / 0.38, 1e-9);
    close(
        "I.1 3.76 sqrt(E/Fy)",
        r.web_limit,
        3.76 * (29_000.0_f64 / 50.0).sqrt(),
        1e-9,
    );
}

/// The PNA exactly at the flange/web boundary: ΣQ_n = A_s F_y − 2 b_f t_f F_y (= 734.32 − 349.35 =
/// 384.97 kips) puts it at z = t_f; the moment is smooth across: its slope over C ± 1 N is
/// dM/dC = Y2 − a/2 + z (d(C Y2)/dC = Y2 − a/2 as a grows with C; d(S(h) − 2 S(z))/dC = z), and ΣQ_n 0.5 kips lower moves the PNA into the web (C_s = 174.93 > 174.68 kips).
#[test]
fn pna_at_the_flange_web_boundary() {
    let s = w21x50();
    let boundary = s.area() * s.fy - 2.0 * s.b * s.tf * s.fy;
    close("boundary Q [kips]", boundary / KIP, 384.97, 1e-4);
    let r = aisc_flexure(&s, &slab(), Some(boundary)).expect("valid");
    assert!((r.y1 - s.tf).abs() < 1e-9 * s.tf, "{} vs {}", r.y1, s.tf);
    assert_eq!(r.block.case, PnaCase::TopFlange);
    let m = |q: f64| aisc_flexure(&s, &slab(), Some(q)).expect("valid").mn;
    let slope = (m(boundary + 1.0) - m(boundary - 1.0)) / 2.0;
    close("dM/dC at the boundary", slope, r.y2 - 0.5 * r.a + s.tf, 1e-6);
    let web = aisc_flexure(&s, &slab(), Some(boundary - 0.5 * KIP)).expect("valid");
    assert_eq!(web.block.case, PnaCase::Web);
    assert!(web.y1 > s.tf);
}

/// Full composite action (no ΣQ_n): C = min(A_s F_y = 734.32, 0.85·4·120·4.5 = 1836 kips) =
/// A_s F_y: PNA in the slab, a = 734.32/408 = 1.79981 in, M_n = 734.32 (10.4 + 7.5 − 0.89990) =
/// 12 483.5 kip-in = 1040.29 kip-ft. With a thin slab (1.5 in: 612 kips < 734.32) the concrete
/// governs and the PNA is in the flange: C_s = (734.32 − 612)/2 = 61.16 kips, Y1 = 61.16/326.5 =
/// 0.18732 in, a = 1.5 in, Y2 = 3 + 1.5 − 0.75 = 3.75 in.
#[test]
fn full_composite_and_concrete_governing() {
    let r = aisc_flexure(&w21x50(), &slab(), None).expect("valid");
    assert_eq!((r.governs, r.block.case, r.y1), (Governs::Steel, PnaCase::Slab, 0.0));
    close("full C [kips]", r.c / KIP, 734.3209, 1e-6);
    close("full a [in]", r.a / IN, 1.799806, 1e-6);
    close("full M_n [kip-ft]", r.mn / KIP_FT, 1040.294, 1e-6);
    let thin = Slab {
        h_c: 1.5 * IN,
        ..slab()
    };
    let t = aisc_flexure(&w21x50(), &thin, Some(1000.0 * KIP)).expect("valid");
    assert_eq!((t.governs, t.block.case), (Governs::Concrete, PnaCase::TopFlange));
    close("thin C [kips]", t.c / KIP, 0.85 * 4.0 * 120.0 * 1.5, 1e-6);
    close(
        "thin Y1 [in]",
        t.y1 / IN,
        (734.3209 - 612.0) / 2.0 / (6.53 * 50.0),
        1e-6,
    );
    close("thin Y2 [in]", t.y2 / IN, 3.75, 1e-9);
}

/// I8.2a, Example I.1's stud: d = 3/4 in (A_sa = 0.44179 in²), F_u = 65 ksi, E_c = 3490 ksi
/// (printed, w_c^1.5 √f'_c rounded), one stud per rib in the weak position: R_g = 1.0, R_p = 0.6.
/// 0.5·0.44179·√(4·3490) = 26.10 kips (printed 26.1), R_g R_p A_sa F_u = 0.6·0.44179·65 =
/// 17.230 kips (printed 17.2, 3 digits: 0.3 %): Q_n = 17.2 kips; n = ⌈386/17.2⌉ = 23 per half span.
#[test]
fn example_i1_stud_strength() {
    let d = 0.75 * IN;
    let (fc, ec, fu) = (4.0 * KSI, 3490.0 * KSI, 65.0 * KSI);
    let q = stud_strength(d, fc, ec, fu, 1.0, 0.6).expect("valid");
    close("I.1 Q_n [kips]", q / KIP, 17.2, 3e-3);
    close("I.1 Q_n [kips] (hand)", q / KIP, 17.2297, 1e-5);
    let concrete = stud_strength(d, fc, ec, fu, 1.0, 10.0).expect("valid");
    close("I.1 concrete [kips]", concrete / KIP, 26.1, 2e-3);
    assert_eq!((386.0 / (q / KIP)).ceil(), 23.0);
    assert_eq!(stud_strength(d, fc, ec, fu, 0.0, 0.6).map_err(|e| e.field), Err("Rg"));
    assert_eq!(stud_strength(d, fc, ec, fu, 1.0, -0.6).map_err(|e| e.field), Err("Rp"));
    assert_eq!(stud_strength(0.0, fc, ec, fu, 1.0, 0.6).map_err(|e| e.field), Err("d"));
}

/// I8.2b channel anchor, hand calculation: t_f = 7.5, t_w = 4.7, l_a = 100 mm, f'_c = 30,
/// E_c = 25 000 MPa: Q_n = 0.3 (7.5 + 2.35)·100·√750 000 = 295.5 × 866.025 = 255 910.5 N.
#[test]
fn channel_anchor() {
    let q = channel_anchor_strength(7.5, 4.7, 100.0, 30.0, 25_000.0).expect("valid");
    close("channel Q_n", q, 255_910.5, 1e-7);
    for (field, args) in [
        ("tf", [0.0, 4.7, 100.0, 30.0, 25e3]),
        ("tw", [7.5, -1.0, 100.0, 30.0, 25e3]),
        ("la", [7.5, 4.7, f64::NAN, 30.0, 25e3]),
        ("fc", [7.5, 4.7, 100.0, 0.0, 25e3]),
        ("ec", [7.5, 4.7, 100.0, 30.0, -1.0]),
    ] {
        let e = channel_anchor_strength(args[0], args[1], args[2], args[3], args[4]);
        assert_eq!(e.map_err(|e| e.field), Err(field));
    }
}

#[test]
fn flexure_inputs() {
    let field =
        |s: &SteelSection, slab: &Slab, q: Option<f64>| aisc_flexure(s, slab, q).map(|_| ()).map_err(|e| e.field);
    assert_eq!(field(&w21x50(), &slab(), Some(0.0)), Err("sum_qn"));
    assert_eq!(field(&w21x50(), &slab(), Some(f64::NAN)), Err("sum_qn"));
    assert_eq!(
        field(&SteelSection { tf: -1.0, ..w21x50() }, &slab(), None),
        Err("steel.tf")
    );
    assert_eq!(
        field(&w21x50(), &Slab { b_eff: 0.0, ..slab() }, None),
        Err("slab.b_eff")
    );
    let e = aisc_flexure(&w21x50(), &slab(), Some(-1.0))
        .map(|_| ())
        .map_err(|e| e.to_string());
    assert!(e.is_err_and(|m| m.starts_with("sum_qn: must be")));
    // a slender web is refused (the plastic distribution does not apply: I3.2a(b))
    let slender = SteelSection {
        tw: 0.15 * IN,
        ..w21x50()
    };
    let e = aisc_flexure(&slender, &slab(), None)
        .map(|_| ())
        .map_err(|e| e.to_string());
    assert!(e.is_err_and(|m| m.starts_with("steel.tw:") && m.contains("I3.2a(b)")));
}

/// W24×76 (AISC Manual Table 1-1): d = 23.9, b_f = 8.99, t_f = 0.680, t_w = 0.440 in,
/// k_des = 1.18 in, r = k_des − t_f = 0.50 in; with the fillets
/// A = 2·8.99·0.680 + 22.54·0.440 + (4 − π)·0.25 = 12.2264 + 9.9176 + 0.2146 = 22.3586 in²
/// (tabulated 22.4: the Manual's A is of the exact, unrounded section).
fn w24x76() -> SteelSection {
    SteelSection {
        h: 23.9 * IN,
        b: 8.99 * IN,
        tw: 0.440 * IN,
        tf: 0.680 * IN,
        r: (1.18 - 0.680) * IN,
        fy: 50.0 * KSI,
    }
}

/// Example I.2's slab: b = 2 × 30/8 = 7.5 ft = 90 in (L/8 each side governs over half the 45 ft
/// spacing), 4.5 in of concrete above a 3 in deck (ribs parallel to the girder: the example counts
/// the ribs in A_c, which only matters once a > 4.5 in; here a < 2 in).
fn slab_i2() -> Slab {
    Slab {
        b_eff: 90.0 * IN,
        h_c: 4.5 * IN,
        gap: 3.0 * IN,
        fc: 4.0 * KSI,
    }
}

/// AISC Design Examples (v16) Example I.2, composite girder W24×76, 30 ft span, beams at the
/// third points; source: a secondary transcription of the example (the AISC PDF itself was not
/// read), every number confirmed by the hand calculation here (kips, in).
///
/// Method 2 (direct), ΣQ_n = 560 kips (50 % of A_s F_y): a = 560/(0.85·4·90) = 1.830065 in
/// (printed 1.83), Y2 = d_1 = 7.5 − a/2 = 6.584967 in (printed 6.59); C_s = (22.3586·50 − 560)/2 =
/// 278.965 kips < b_f t_f F_y = 305.66: PNA in the flange at Y1 = 278.965/(8.99·50) = 0.620612 in
/// (printed x = 0.623 with A = 22.4: 0.4 %); M_n = 560 (11.95 + 6.584967) + 2·278.965
/// (11.95 − 0.310306) = 10 379.58 + 6 494.10 = 16 873.68 kip-in. The printed M_n = 17 000 kip-in
/// (1420 kip-ft) rounds d_3 = d/2 to 12.0 in: its own terms with d_3 = 11.95, 560 (6.59 + 0.312) +
/// 1120 (11.95 − 0.312) = 16 899.7 kip-in, are what is compared (0.5 %).
///
/// Method 1 (Manual Table 3-19), PNA location 5 (bottom of the top flange), ΣQ_n = 509 kips:
/// C_s = (1117.93 − 509)/2 = 304.465 kips (just inside the flange), a = 509/306 = 1.663399 in;
/// M_n = 509 (11.95 + 6.668301) + 2·304.465 (11.95 − 0.338672) = 16 547.2 kip-in: φ_b M_n =
/// 1241.04 kip-ft (printed 1240, with the table's Y2 = 6.59 from the trial a), M_n/Ω_b =
/// 825.70 kip-ft (printed 823): both within 0.5 %.
#[test]
fn example_i2_composite_girder() {
    let s = w24x76();
    close("I.2 A_s [in2]", s.area() / (IN * IN), 22.3586, 1e-5);
    close("I.2 A_s [in2] (tabulated)", s.area() / (IN * IN), 22.4, 5e-3);
    let r = aisc_flexure(&s, &slab_i2(), Some(560.0 * KIP)).expect("valid");
    assert_eq!((r.governs, r.block.case), (Governs::Anchors, PnaCase::TopFlange));
    close("I.2 a [in] (printed)", r.a / IN, 1.83, 5e-3);
    close("I.2 a [in] (hand)", r.a / IN, 1.830065, 1e-6);
    close("I.2 Y2 [in] (printed d1)", r.y2 / IN, 6.59, 5e-3);
    close("I.2 Y1 [in] (printed x)", r.y1 / IN, 0.623, 5e-3);
    close("I.2 Y1 [in] (hand)", r.y1 / IN, 0.620612, 1e-5);
    close("I.2 M_n [kip-in] (hand)", r.mn / (KIP * IN), 16_873.68, 1e-5);
    close("I.2 M_n [kip-in] (printed terms)", r.mn / (KIP * IN), 16_899.7, 5e-3);
    let t1 = aisc_flexure(&s, &slab_i2(), Some(509.0 * KIP)).expect("valid");
    assert_eq!(t1.block.case, PnaCase::TopFlange);
    close("I.2 method 1 Y1 [in] (≈ t_f)", t1.y1 / IN, 0.680, 5e-3);
    close("I.2 method 1 M_n [kip-in] (hand)", t1.mn / (KIP * IN), 16_547.2, 1e-5);
    close("I.2 method 1 φ_b M_n [kip-ft]", t1.phi_mn / KIP_FT, 1240.0, 5e-3);
    close("I.2 method 1 M_n/Ω_b [kip-ft]", t1.mn_over_omega / KIP_FT, 823.0, 5e-3);
    close(
        "I.2 method 1 φ_b M_n [kip-ft] (hand)",
        t1.phi_mn / KIP_FT,
        PHI_B * 16_547.2 / 12.0,
        1e-5,
    );
    close(
        "I.2 method 1 M_n/Ω_b (hand)",
        t1.mn_over_omega / KIP_FT,
        16_547.2 / 12.0 / OMEGA_B,
        1e-5,
    );
}
