//! Goal: large-displacement behaviour of two-layer beams with co-rotational kinematics.
//! 1. Newmark beam (theory.md §8.4): at a small load (P = 10 kN) co-rotational = linear to 1e-4;
//!    at the service load P = 100 kN co-rotational = the closed form (0.1 % deflection, 0.2 %
//!    slip; the co-rotational/linear difference there is the genuine geometric nonlinearity,
//!    measured 2e-5 in deflection and 2e-4 in end slip).
//! 2. Composite cantilever of theory.md §2.5 test 6: L = 20 m, slab 800×100 + IPE400-like steel
//!    (Newmark sections), k_s = 1e5, k_v = 1e6 N/mm², both layers clamped, fixed-direction tip
//!    load through the elastic centroid (P_b = P y_c/d on the slab, the rest on the steel),
//!    PL²/EI∞ = 10, 40 elements. Reference: the inextensible elastica (Mattiasson):
//!    u/L = 0.55500, v/L = 0.81061, θ = 1.43029. Tolerance 0.5 %.
//! 3. Pinned two-layer column, L = 20 m, no uplift (k_v = 1e6), axial load through the elastic
//!    centroid: the lateral stiffness vanishes at the closed form
//!    P_cr = (π²/L²) EI₀ (α² + π²/L²)/(k_s/EA* + π²/L²), measured by the first-mode
//!    amplification δ = δ₀/(1 − P/P_cr) under lateral loads ∝ sin(πx/L) (which excite only the
//!    buckling mode), with its limits π²EI₀/L² (k_s → 0) and π²EI∞/L² (k_s → ∞); 16 elements,
//!    within 1 %.

mod common;
use common::*;

#[test]
fn small_loads_corotational_equals_linear_and_newmark() {
    let run = |kin: &str, p: f64| {
        let base = newmark_toml(100.0, 1e6, 16, "quadratic", "gauss_lobatto", 5, Load::Point(p));
        run_toml(&format!("kinematics = \"{kin}\"\n{base}"))
    };
    let (lin, cr) = (run("linear", 10e3), run("corotational", 10e3));
    let (wl, wc) = (deflection_at(&lin, L / 2.0), deflection_at(&cr, L / 2.0));
    let (sl, sc) = (slip_at(&lin, 0.0), slip_at(&cr, 0.0));
    println!("P = 10 kN: w linear {wl:.7}, co-rotational {wc:.7}; s(0) {sl:.7}, {sc:.7}");
    assert!(rel(wc, wl) < 1e-4 && rel(sc, sl) < 1e-4);
    let cr = run("corotational", 100e3);
    let (wc, sc) = (deflection_at(&cr, L / 2.0), slip_at(&cr, 0.0));
    let b = newmark_beam(100.0);
    assert!(rel(wc, b.point_deflection(100e3, L / 2.0)) < 1e-3);
    assert!(rel(sc, b.point_slip(100e3, 0.0)) < 2e-3);
}

fn layers(ks: f64, kv: f64) -> String {
    layers_toml(ks, kv)
}

#[test]
fn composite_cantilever_follows_the_elastica() {
    let b = newmark_beam(1e5);
    let (len, d) = (20000.0, 250.0);
    let p = 10.0 * b.ei_inf() / (len * len);
    let yc = b.ea_b * d / (b.ea_a + b.ea_b);
    let (pb, pa) = (p * yc / d, p * (1.0 - yc / d));
    let text = cantilever_toml(1e5, 1e6, pb, pa, 40, 40, "");
    let r = run_toml(&text);
    let tip = r.steps.last().expect("step").nodes.last().copied().expect("tip");
    let (u, v, th) = (
        tip.u_a - yc * tip.theta_a.sin(),
        tip.v_a + yc * (tip.theta_a.cos() - 1.0),
        tip.theta_a,
    );
    println!(
        "tip: u/L = {:.5}, v/L = {:.5}, θ = {:.5} (elastica 0.55500, 0.81061, 1.43029)",
        -u / len,
        -v / len,
        -th
    );
    assert!(rel(-u / len, 0.55500) < 5e-3, "u/L");
    assert!(rel(-v / len, 0.81061) < 5e-3, "v/L");
    assert!(rel(-th, 1.43029) < 5e-3, "θ");
}

/// Mid-height lateral deflection of the column under the axial load `p` (through the elastic
/// centroid, applied to both layers at both ends so that each layer carries its share along the
/// whole length and the ends are free to slip; the steel pin then carries no horizontal
/// reaction) and lateral nodal loads ε sin(πx/L) on the steel, which excite only the first mode.
fn column_deflection(ks: f64, p: f64, eps: f64) -> f64 {
    let b = newmark_beam(ks);
    let len = 20000.0;
    let n = 16;
    let (fa, fb) = (p * b.ea_a / (b.ea_a + b.ea_b), p * b.ea_b / (b.ea_a + b.ea_b));
    let mut loads = String::new();
    for k in 1..n {
        let x = len * k as f64 / n as f64;
        let q = eps * (std::f64::consts::PI * x / len).sin();
        loads += &format!("[[loads]]\ntype = \"point\"\nx = {x}\nlayer = \"steel\"\nfy = {q}\n");
    }
    let text = format!(
        r#"kinematics = "corotational"
[beam]
spans = [{len}]
{}
[[supports]]
x = 0.0
layer = "steel"
type = "pin"
[[supports]]
x = 0.0
layer = "concrete"
type = "roller"
[[supports]]
x = {len}
layer = "both"
type = "roller"
[[loads]]
type = "point"
x = {len}
layer = "steel"
fx = {}
[[loads]]
type = "point"
x = {len}
layer = "concrete"
fx = {}
[[loads]]
type = "point"
x = 0.0
layer = "steel"
fx = {fa}
[[loads]]
type = "point"
x = 0.0
layer = "concrete"
fx = {fb}
{loads}
[mesh]
elements_per_span = {n}
[analysis]
type = "load_control"
steps = 4
"#,
        layers(ks, 1e6),
        -fa,
        -fb
    );
    let r = run_toml(&text);
    -r.steps.last().expect("step").nodes[n / 2].v_a
}

#[test]
fn pinned_column_buckles_at_the_partial_interaction_critical_load() {
    let len: f64 = 20000.0;
    let pi2 = std::f64::consts::PI.powi(2) / (len * len);
    for ks in [100.0, 1e-3, 1e6] {
        let b = newmark_beam(ks);
        let pcr = pi2 * b.ei_0() * (b.alpha().powi(2) + pi2) / (ks / b.ea_star() + pi2);
        // first-mode amplification δ = δ₀/(1 − P/P_cr) ⇒ P_cr = P/(1 − δ₀/δ)
        let d0 = column_deflection(ks, 0.0, 1.0);
        for f in [0.5, 0.9] {
            let d = column_deflection(ks, f * pcr, 1.0);
            let p_fe = f * pcr / (1.0 - d0 / d);
            println!(
                "k_s = {ks:e}: P/P_cr = {f}: δ/δ₀ = {:.4}, FE P_cr = {:.1} kN vs closed form {:.1} kN ({:+.3} %)",
                d / d0,
                p_fe / 1e3,
                pcr / 1e3,
                100.0 * (p_fe / pcr - 1.0)
            );
            assert!(rel(p_fe, pcr) < 0.01, "k_s = {ks}: {p_fe} vs {pcr}");
        }
    }
    // the limits of the closed form itself
    let (b0, binf) = (newmark_beam(1e-3), newmark_beam(1e6));
    let p0 = pi2 * b0.ei_0() * (b0.alpha().powi(2) + pi2) / (1e-3 / b0.ea_star() + pi2);
    let pinf = pi2 * binf.ei_0() * (binf.alpha().powi(2) + pi2) / (1e6 / binf.ea_star() + pi2);
    assert!(rel(p0, pi2 * b0.ei_0()) < 1e-3 && rel(pinf, pi2 * binf.ei_inf()) < 1e-3);
}
