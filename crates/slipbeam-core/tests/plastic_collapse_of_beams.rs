//! Goal: the nonlinear beam reaches the plastic resistances of hand/code calculations.
//! Models (simply supported, L = 5000 mm, point load at mid-span, 5 Lobatto points):
//! 1. steel IPE300 alone (the slab made negligible: elastic E = 1 MPa), elastic–perfectly plastic
//!    f_y = 235 MPa, displacement control of the mid-span deflection to 150 mm, 32 to 128
//!    elements;
//! 2. IPE400 + slab 800 × 100, EC2 concrete f_cm = 38 MPa (no tension), f_y = 235 MPa
//!    perfectly plastic, very stiff connection (k_s = 1e5, k_v = 1e6 N/mm²): full connection;
//! 3. the same with elastic–perfectly plastic smeared connectors of strength D_u = η N_cf/(L/2).
//!
//! References: 4 M_pl/L with M_pl = W_pl f_y (IPE300: W_pl = 628.4 cm³); EN 1994-1-1 §6.2.1.2
//! rigid-plastic moment and §6.2.1.3 partial connection (analytical::plastic, hand-checked).
//!
//! Tolerances: 1 % (steel), 3 % (full connection); partial connection: the trend (stated below).

mod common;
use common::nonlinear::{disp_control, peak, run_any, simply_supported};
use slipbeam_core::analytical::plastic::CompositeSection;
use slipbeam_core::Results;

const L: f64 = 5000.0;

fn beam_n(steel: &str, slab: &str, connection: &str, target: f64, steps: usize, n: usize) -> String {
    simply_supported(steel, slab, connection, &disp_control(target, steps), n)
}

fn run(text: &str) -> Results {
    run_any(text)
}

const EPP_235: &str = r#"{ type = "steel_bilinear", E = 210000.0, fy = 235.0 }"#;

#[test]
fn steel_beam_reaches_four_mpl_over_l_with_a_plateau() {
    let steel = format!(r#"{{ type = "catalogue", name = "IPE300", material = {EPP_235} }}"#);
    let slab = r#"h = 50.0
section = { type = "elastic", E = 1.0, A = 1000.0, I = 1.0e6 }"#;
    let conn = r#"shear = { type = "linear", k = 1.0e-3 }
uplift = { type = "linear", k = 1.0e3 }"#;
    // The displacement-based element over-estimates a collapse load (it is kinematically
    // admissible: an upper bound) by an error ∝ the element length at the hinge; measured
    // +4.3 %, +2.1 %, +1.05 %, +0.52 % for 16, 32, 64, 128 elements.
    let collapse = 4.0 * 628.4e3 * 235.0 / L;
    let peaks: Vec<f64> = [32, 64]
        .iter()
        .map(|&n| {
            let r = run(&beam_n(&steel, slab, conn, -150.0, 40, n));
            assert!(r.stopped.is_none(), "{:?}", r.stopped);
            peak(&r)
        })
        .collect();
    let extrapolated = 2.0 * peaks[1] - peaks[0];
    println!("steel beam: peaks {peaks:?}, Richardson {extrapolated:.1} vs 4 Mpl/L = {collapse:.1}");
    assert!(
        peaks[1] > collapse && peaks[1] < peaks[0],
        "upper bound converging from above"
    );
    assert!(
        (extrapolated / collapse - 1.0).abs() < 0.002,
        "extrapolated {extrapolated} vs {collapse}"
    );
    let r = run(&beam_n(&steel, slab, conn, -150.0, 40, 128));
    assert!(r.stopped.is_none(), "{:?}", r.stopped);
    let p = peak(&r);
    println!(
        "steel beam: peak {p:.1} N vs 4 Mpl/L = {collapse:.1} N ({:+.3} %)",
        100.0 * (p / collapse - 1.0)
    );
    assert!((p / collapse - 1.0).abs() < 0.01, "peak {p} vs {collapse}");
    // plateau: over the last third of the path the load changes by less than 1 %
    let n = r.steps.len();
    let tail: Vec<f64> = r.steps[2 * n / 3..].iter().map(|s| s.load_factor).collect();
    let (lo, hi) = tail
        .iter()
        .fold((f64::MAX, f64::MIN), |(a, b), &v| (a.min(v), b.max(v)));
    assert!((hi - lo) / hi < 0.01, "no plateau: {lo} .. {hi}");
}

fn composite(connection: &str, target: f64, steps: usize) -> Results {
    let steel = format!(r#"{{ type = "catalogue", name = "IPE400", material = {EPP_235} }}"#);
    let slab = r#"section = { type = "rectangle", width = 800.0, depth = 100.0, layers = 20, material = { type = "concrete_ec2", fcm = 38.0, tension = "none" } }"#;
    // 32 elements: the DB upper-bound error at the hinge is then ≈ 1.4 % (16: ≈ 2.8 %)
    run(&beam_n(&steel, slab, connection, target, steps, 32))
}

fn section() -> CompositeSection {
    CompositeSection {
        h: 400.0,
        b: 180.0,
        tw: 8.6,
        tf: 13.5,
        r: 21.0,
        fy: 235.0,
        slab_width: 800.0,
        slab_depth: 100.0,
        fc: 38.0,
    }
}

#[test]
fn fully_connected_composite_beam_reaches_the_ec4_plastic_moment() {
    let r = composite(
        "shear = { type = \"linear\", k = 1.0e5 }\nuplift = { type = \"linear\", k = 1.0e6 }",
        -120.0,
        60,
    );
    let m_fe = peak(&r) * L / 4.0;
    // the regularised concrete holds f_cm over the strains of the hinge (its softening is
    // spread over G_fc/L_p), so the model's rigid-plastic block is f_cm over the compressed
    // depth, not EC4's 0.85 f_c: the EC4 formula with 0.85 f_c = f_cm
    let m_pl = CompositeSection {
        fc: 38.0 / 0.85,
        ..section()
    }
    .plastic_moment();
    println!(
        "full connection: M_FE = {:.1} kNm, M_pl (block f_cm) = {:.1} kNm ({:+.2} %), ended: {}",
        m_fe / 1e6,
        m_pl / 1e6,
        100.0 * (m_fe / m_pl - 1.0),
        r.ended
    );
    assert!((m_fe / m_pl - 1.0).abs() < 0.03, "{m_fe} vs {m_pl}");
}

/// Partial connection with ductile (perfectly plastic) connectors: the FE peak moment grows with
/// the degree of connection η = N_c/N_c,f, lies above EC4's linear interpolation (a lower bound
/// for ductile connectors) and near the equilibrium (stress-block) method with N_c = η N_c,f.
#[test]
fn partial_connection_follows_the_ec4_trend() {
    let s = section();
    let ncf = s.steel_area() * s.fy; // the steel governs N_c,f here (PNA in the slab)
    let mut last = 0.0;
    for eta in [0.25, 0.5, 0.75] {
        let du = eta * ncf / (L / 2.0);
        let conn = format!("shear = {{ type = \"elastic_plastic\", k = 1.0e4, du = {du} }}\nuplift = {{ type = \"linear\", k = 1.0e6 }}");
        let r = composite(&conn, -150.0, 60);
        let m_fe = peak(&r) * L / 4.0;
        let (lin, eq) = (s.linear_interpolation(eta), s.moment_with_slab_force(eta * ncf));
        println!(
            "eta = {eta}: M_FE = {:.1} kNm, EC4 linear = {:.1}, equilibrium = {:.1}, full = {:.1} ({})",
            m_fe / 1e6,
            lin / 1e6,
            eq / 1e6,
            s.plastic_moment() / 1e6,
            r.ended
        );
        assert!(m_fe > last, "must grow with eta");
        assert!(m_fe >= 0.98 * lin, "below the linear interpolation: {m_fe} < {lin}");
        assert!(
            (m_fe / eq - 1.0).abs() < 0.05,
            "far from the equilibrium method: {m_fe} vs {eq}"
        );
        last = m_fe;
    }
}
