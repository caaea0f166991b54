//! Goal: a sustained load on a composite beam creeps its slab as the design code says. A beam in
//! near-full interaction under a uniform load applied at 28 days and held for 30 years, against
//! the age-adjusted effective modulus (AEMM) hand calculation of its transformed section
//! (Gilbert & Ranzi 2011, *Time-dependent behaviour of concrete structures*, §5.3; Bažant 1972).
//!
//! Model: L = 8000 mm, simply supported; steel elastic (E_a = 210 000 MPa, A = 8446 mm²,
//! I = 2.313e8 mm⁴, h_a = 200 mm); slab 800 × 100 mm in 20 fibre layers of an elastic material of
//! modulus E_c = 1.05 E_cm (EN 1992-1-1 Table 3.1 and §3.1.4(2) for f_cm = 38 MPa, so that the
//! fibre's compliance is the code's J(t, t₀) = 1/E(t₀) + φ(t, t₀)/E_c); the time-dependent
//! concrete by EN 1992-1-1 Annex B, RH 50 %, h₀ = 200 mm, cement N, no shrinkage; a stiff smeared
//! connection k = 1e5 N/mm² (αL ≈ 100), uplift spring 1e6 N/mm²; q = 20 N/mm at 28 days.
//!
//! Reference (independent of the program's series, integrator, fibres and driver): the section at
//! mid-span by hand. At t₀ the transformed section with E(t₀); from t₀ to t the concrete's stress
//! changes by Δσ = Ē (Δε − φ σ₀/E(t₀)), Ē = E(t₀)/(1 + χ φ), the steel's by E_a Δε, and the
//! section stays in equilibrium (ΔN = ΔM = 0). The deflection of the fully composite beam is
//! (5/48) L² κ at mid-span. φ(t, t₀) is the code's (B.1), here through `ec2_creep_factors`
//! (checked against EN 1992-1-1's formulas by hand in its own tests); χ is the ageing coefficient
//! of the code's J by Bažant's (1972) relation χ = E₀/(E₀ − R) − 1/φ, with the relaxation R(t, t₀)
//! solved in this file from the Volterra equation ∫ J(t, τ) dR(τ) = 1 by the trapezoidal rule (the
//! numerical method of Bažant 1972), or the customary χ = 0.8 for the program's own age-adjusted
//! method.
//!
//! Tolerances: the step-by-step creep within 3 % of the AEMM hand calculation at 30 years (the
//! issue's bound: the AEMM is an approximation of the step-by-step solution, and the near-full
//! interaction is not full); the instantaneous deflection within 0.5 % of full interaction; the
//! program's age-adjusted method with χ = 0.8 within 0.5 % of the same hand calculation with
//! χ = 0.8 (the same method; the difference is the connection's slip). A second reference, the
//! general method (the section's integral equations solved step by step with the code's J,
//! [`general_method`]), checks the load's and the code's shrinkage's deflections at 30 years
//! within 0.5 % and 1 %. Measured values printed.

use slipbeam_core::material::creep::{ec2_creep_factors, CementClass};
use slipbeam_core::spec::ModelSpec;
use slipbeam_core::Results;

const L: f64 = 8000.0;
const Q: f64 = 20.0;
const FCM: f64 = 38.0;
const T0: f64 = 28.0;
const YEARS_30: f64 = 30.0 * 365.25;
const E_A: f64 = 210_000.0;
const A_A: f64 = 8446.0;
const I_A: f64 = 2.313e8;
const H_A: f64 = 200.0;
const B: f64 = 800.0;
const D: f64 = 100.0;
const LAYERS: usize = 20;

/// E_c = 1.05 E_cm, E_cm = 22 000 (f_cm/10)^0.3 MPa (EN 1992-1-1 Table 3.1, §3.1.4(2)).
fn e_c() -> f64 {
    1.05 * 22_000.0 * (FCM / 10.0).powf(0.3)
}

/// E(t) = 1.05 (f_cm(t)/f_cm)^0.3 E_cm with f_cm(t)/f_cm = exp(s (1 − √(28/t))), s = 0.25 (N)
/// (EN 1992-1-1 (3.1), (3.2), (3.5)).
fn e_at(t: f64) -> f64 {
    (0.25 * (1.0 - (28.0 / t).sqrt())).exp().powf(0.3) * e_c()
}

fn phi(t: f64, t0: f64) -> f64 {
    ec2_creep_factors(FCM, 50.0, 200.0, CementClass::N, t, t0, t0).phi
}

/// J(t, τ) = 1/E(τ) + φ(t, τ)/E_c.
fn j(t: f64, tau: f64) -> f64 {
    1.0 / e_at(tau) + phi(t, tau) / e_c()
}

/// R(t, t₀) from J(t_k, t₀) R₀ + Σ_i ½ [J(t_k, t_{i−1}) + J(t_k, t_i)] (R_i − R_{i−1}) = 1 on
/// durations growing from 1e-3 d by 20 per decade.
fn relaxation(t0: f64, t: f64) -> f64 {
    let mut times = vec![t0];
    let mut k = 0.0;
    loop {
        let d = 1e-3 * 10f64.powf(k / 20.0);
        if d >= t - t0 {
            times.push(t);
            break;
        }
        times.push(t0 + d);
        k += 1.0;
    }
    let mut r = vec![1.0 / j(t0, t0)];
    for kk in 1..times.len() {
        let tk = times[kk];
        let mut sum = j(tk, t0) * r[0];
        for i in 1..kk {
            sum += 0.5 * (j(tk, times[i - 1]) + j(tk, times[i])) * (r[i] - r[i - 1]);
        }
        // the unknown R_k enters with ½ [J(t_k, t_{k−1}) + J(t_k, t_k)]
        let w = 0.5 * (j(tk, times[kk - 1]) + j(tk, tk));
        r.push(r[kk - 1] + (1.0 - sum) / w);
    }
    *r.last().expect("a point")
}

/// Generalised section properties about the interface (y upward): [A, S = ∫y dA, I = ∫y² dA].
fn steel_geometry() -> [f64; 3] {
    [A_A, -A_A * H_A, I_A + A_A * H_A * H_A]
}

fn slab_geometry() -> [f64; 3] {
    // the 20 fibre layers of the model (their I is b d³/12 (1 − 1/n²))
    let t = D / LAYERS as f64;
    let mut g = [0.0; 3];
    for i in 0..LAYERS {
        let y = t * (i as f64 + 0.5);
        let a = B * t;
        g[0] += a;
        g[1] += a * y;
        g[2] += a * y * y;
    }
    g
}

/// [[EA, −ES], [−ES, EI]] of the section with slab modulus `e_b`.
fn rigidity(e_b: f64) -> [[f64; 2]; 2] {
    let (s, c) = (steel_geometry(), slab_geometry());
    let a = E_A * s[0] + e_b * c[0];
    let sy = E_A * s[1] + e_b * c[1];
    let i = E_A * s[2] + e_b * c[2];
    [[a, -sy], [-sy, i]]
}

fn solve(k: [[f64; 2]; 2], f: [f64; 2]) -> [f64; 2] {
    let det = k[0][0] * k[1][1] - k[0][1] * k[1][0];
    [
        (f[0] * k[1][1] - k[0][1] * f[1]) / det,
        (k[0][0] * f[1] - k[1][0] * f[0]) / det,
    ]
}

/// Mid-span deflection [mm] (downward positive) at t₀ and at t by the AEMM with `chi`.
fn aemm_deflections(t: f64, chi: f64) -> (f64, f64) {
    let m = Q * L * L / 8.0;
    let e0 = e_at(T0);
    let e0_strain = solve(rigidity(e0), [0.0, m]);
    let c = slab_geometry();
    // the concrete's forces at t₀: N_c = E₀ (A ε_r − S κ), M_c = E₀ (−S ε_r + I κ)
    let n_c = e0 * (c[0] * e0_strain[0] - c[1] * e0_strain[1]);
    let m_c = e0 * (-c[1] * e0_strain[0] + c[2] * e0_strain[1]);
    let ph = phi(t, T0) * e0 / e_c();
    let e_bar = e0 / (1.0 + chi * ph);
    let f = e_bar * ph / e0;
    let d = solve(rigidity(e_bar), [f * n_c, f * m_c]);
    let defl = |kappa: f64| 5.0 / 48.0 * L * L * kappa;
    (defl(e0_strain[1]), defl(e0_strain[1] + d[1]))
}

/// The code's total shrinkage ε_cs(t) (negative), EN 1992-1-1 (3.8)–(3.13) and Annex B.2 for
/// f_cm = 38 MPa, RH 50 %, h₀ = 200 mm, cement N, drying from t_s = 7 days, by hand.
fn eps_cs(t: f64) -> f64 {
    let (fck, ts, h0, rh): (f64, f64, f64, f64) = (FCM - 8.0, 7.0, 200.0, 50.0);
    // drying: ε_cd,0 (B.11) with α_ds1 = 4, α_ds2 = 0.12 (N), β_RH (B.12); k_h (Table 3.3) at 200 mm
    let beta_rh = 1.55 * (1.0 - (rh / 100.0_f64).powi(3));
    let eps_cd0 = 0.85 * ((220.0 + 110.0 * 4.0) * (-0.12 * FCM / 10.0).exp()) * 1e-6 * beta_rh;
    let kh = 0.85;
    let beta_ds = (t - ts) / ((t - ts) + 0.04 * h0.powf(1.5));
    // autogenous (3.12), (3.13)
    let eps_ca_inf = 2.5 * (fck - 10.0) * 1e-6;
    let beta_as = 1.0 - (-0.2 * t.sqrt()).exp();
    -(beta_ds * kh * eps_cd0 + beta_as * eps_ca_inf)
}

/// The shrinkage deflection [mm] (downward positive: the slab shortens on top) of the
/// fully composite beam from t₀ to t by the AEMM: Δσ_c = Ē (Δε − ε_sh), K̄ Δe = Ē ε_sh [A_c, −S_c];
/// the curvature is uniform, the deflection κ L²/8 (downward positive).
fn aemm_shrinkage_deflection(t: f64, chi: f64) -> f64 {
    let e0 = e_at(T0);
    let c = slab_geometry();
    let ph = phi(t, T0) * e0 / e_c();
    let e_bar = e0 / (1.0 + chi * ph);
    let sh = eps_cs(t) - eps_cs(T0);
    let d = solve(rigidity(e_bar), [e_bar * sh * c[0], -e_bar * sh * c[1]]);
    d[1] * L * L / 8.0
}

/// The section at mid-span by the general method (Bažant 1972; Gilbert & Ranzi 2011 §4.4): the
/// concrete's stress σ(y, t) = p(t) + y q(t) (the strain and J are linear, resp. the same over the
/// slab), its strain ε_r − y κ = ∫ J(t, τ) dσ(y, τ) + ε_sh(t) by the trapezoidal rule on times from
/// t₀ growing from 1e-3 d by 30 per decade, the steel elastic, N = 0 and M = `m` throughout;
/// `shrinkage`: with ε_sh = ε_cs(t) − ε_cs(t₀). Returns κ(t).
fn general_method(t: f64, m: f64, shrinkage: bool) -> f64 {
    let mut times = vec![T0];
    let mut k = 0.0;
    loop {
        let d = 1e-3 * 10f64.powf(k / 30.0);
        if d >= t - T0 {
            times.push(t);
            break;
        }
        times.push(T0 + d);
        k += 1.0;
    }
    let (sg, c) = (steel_geometry(), slab_geometry());
    // per step i: the stress increments Δp_i, Δq_i; at the end ε_r, κ
    let (mut dp, mut dq) = (Vec::<f64>::new(), Vec::<f64>::new());
    let mut kappa = 0.0;
    for (kk, &tk) in times.iter().enumerate() {
        // the weight of increment i in ∫ J(t_k, τ) dσ: J(t_k, t₀) for i = 0, ½ [J(t_k, t_{i−1}) + J(t_k, t_i)]
        let w = |i: usize| {
            if i == 0 {
                j(tk, T0)
            } else {
                0.5 * (j(tk, times[i - 1]) + j(tk, times[i]))
            }
        };
        let past_p: f64 = (0..kk).map(|i| w(i) * dp[i]).sum();
        let past_q: f64 = (0..kk).map(|i| w(i) * dq[i]).sum();
        let (p0, q0) = (dp.iter().sum::<f64>(), dq.iter().sum::<f64>());
        let sh = if shrinkage { eps_cs(tk) - eps_cs(T0) } else { 0.0 };
        let wk = w(kk);
        // ε_r = past_p + wk Δp + sh, −κ = past_q + wk Δq; unknowns Δp, Δq from the equilibrium:
        // E_a (A_s ε_r − S_s κ) + (p A_c + q S_c) = 0, E_a (−S_s ε_r + I_s κ) − (p S_c + q I_c) = m
        // with p = p0 + Δp, q = q0 + Δq, ε_r and κ linear in Δp, Δq.
        let eps = |dp: f64| past_p + wk * dp + sh;
        let kap = |dq: f64| -(past_q + wk * dq);
        let f = |x: [f64; 2]| {
            let (er, ka) = (eps(x[0]), kap(x[1]));
            let (p, q) = (p0 + x[0], q0 + x[1]);
            [
                E_A * (sg[0] * er - sg[1] * ka) + p * c[0] + q * c[1],
                E_A * (-sg[1] * er + sg[2] * ka) - (p * c[1] + q * c[2]) - m,
            ]
        };
        // linear in (Δp, Δq): one Newton step with the exact Jacobian
        let r0 = f([0.0, 0.0]);
        let (r1, r2) = (f([1.0, 0.0]), f([0.0, 1.0]));
        let jac = [[r1[0] - r0[0], r2[0] - r0[0]], [r1[1] - r0[1], r2[1] - r0[1]]];
        let x = solve(jac, [-r0[0], -r0[1]]);
        dp.push(x[0]);
        dq.push(x[1]);
        kappa = kap(x[1]);
    }
    kappa
}

fn model(method: &str) -> String {
    format!(
        r#"title = "sustained load, 30 years"
kinematics = "linear"
[beam]
spans = [{L}]
[layers.steel]
h = {H_A}
section = {{ type = "elastic", E = {E_A}, A = {A_A}, I = {I_A} }}
[layers.concrete]
section = {{ type = "rectangle", width = {B}, depth = {D}, layers = {LAYERS}, material = {{ type = "elastic", E = {ec} }} }}
[layers.concrete.time]
fcm = {FCM}
rh = 50.0
h0 = 200.0
age = {T0}
{method}
[connection]
shear = {{ type = "linear", k = 1.0e5 }}
uplift = {{ type = "linear", k = 1.0e6 }}
[[supports]]
x = 0.0
type = "pin"
[[supports]]
x = {L}
type = "roller"
[mesh]
elements_per_span = 32
[element]
integration = {{ rule = "gauss_lobatto", points = 5 }}
[[stages]]
name = "load at 28 days"
loads = [{{ type = "uniform", qy = -{Q} }}]
[[stages]]
name = "30 years"
duration = {YEARS_30}
time_steps = 30
"#,
        ec = e_c()
    )
}

fn run(text: &str) -> Results {
    let spec = ModelSpec::from_toml(text).expect("valid model");
    let r = slipbeam_core::run(&spec).expect("model builds");
    assert!(r.stopped.is_none(), "analysis stopped: {:?}", r.stopped);
    r
}

/// (time, downward mid-span deflection) of every step.
fn history(r: &Results) -> Vec<(f64, f64)> {
    let mid = r
        .node_x
        .iter()
        .position(|&x| (x - L / 2.0).abs() < 1e-6)
        .expect("mid-span node");
    r.steps
        .iter()
        .map(|s| (s.time.expect("a time"), -s.nodes[mid].v_b))
        .collect()
}

#[test]
fn step_by_step_creep_matches_the_age_adjusted_hand_calculation() {
    let t = T0 + YEARS_30;
    let r0 = 1.0 / j(T0, T0);
    let ph = phi(t, T0) * e_at(T0) / e_c();
    let chi = e_at(T0) / (e_at(T0) - relaxation(T0, t)) - 1.0 / ph;
    let (w0, wt) = aemm_deflections(t, chi);
    let r = run(&model("shrinkage = false"));
    let h = history(&r);
    let (t_first, fe0) = h[0];
    let (t_last, fet) = *h.last().expect("steps");
    assert!(
        (t_first - T0).abs() < 1e-9 && (t_last - t).abs() < 1e-6,
        "times {t_first} {t_last}"
    );
    let e_inst = fe0 / w0 - 1.0;
    let e_long = fet / wt - 1.0;
    println!(
        "E(t0) = {:.0} (1/J: {r0:.0}), phi0 = {ph:.4}, chi = {chi:.4}; deflection at t0 FE {fe0:.4} hand {w0:.4} \
         ({:+.3} %), at 30 years FE {fet:.4} hand {wt:.4} ({:+.3} %)",
        e_at(T0),
        100.0 * e_inst,
        100.0 * e_long
    );
    assert!(e_inst.abs() < 5e-3, "instantaneous deflection off by {e_inst}");
    assert!(e_long.abs() < 0.03, "30-year deflection off by {e_long}");
    // the deflection grows monotonically under the sustained load
    assert!(h.windows(2).all(|w| w[1].0 > w[0].0 && w[1].1 >= w[0].1 - 1e-12));
}

#[test]
fn age_adjusted_method_matches_its_hand_calculation() {
    let t = T0 + YEARS_30;
    let (w0, wt) = aemm_deflections(t, 0.8);
    let r = run(&model("shrinkage = false\nmethod = \"age_adjusted\""));
    let h = history(&r);
    let (_, fe0) = h[0];
    let (_, fet) = *h.last().expect("steps");
    let e_long = fet / wt - 1.0;
    println!(
        "AEMM chi = 0.8: at t0 FE {fe0:.4} hand {w0:.4}; at 30 years FE {fet:.4} hand {wt:.4} ({:+.4} %)",
        100.0 * e_long
    );
    assert!(e_long.abs() < 5e-3, "30-year deflection off by {e_long}");
}

/// The code's shrinkage from 28 days on adds the deflection of the restrained slab's shrinkage
/// (uniform curvature in full interaction: κ L²/8), against the general method of the
/// full-interaction section, within 1 % (the connection's end zones, about 1/α = 80 mm long,
/// take a little of it; the series fits J within 0.2 %); the load's part against the general
/// method too, within 0.5 %. The AEMM
/// hand calculation of the shrinkage, with the χ of a sudden strain, is printed beside: the
/// shrinkage develops gradually, so it creeps less than the AEMM assumes.
#[test]
fn shrinkage_and_load_over_time_match_the_general_method() {
    let t = T0 + YEARS_30;
    let ph = phi(t, T0) * e_at(T0) / e_c();
    let chi = e_at(T0) / (e_at(T0) - relaxation(T0, t)) - 1.0 / ph;
    let without = history(&run(&model("shrinkage = false")));
    let with = history(&run(&model("")));
    let part = with.last().expect("steps").1 - without.last().expect("steps").1;
    let general = general_method(t, 0.0, true) * L * L / 8.0;
    let aemm = aemm_shrinkage_deflection(t, chi);
    let e = part / general - 1.0;
    let load = 5.0 / 48.0 * L * L * general_method(t, Q * L * L / 8.0, false);
    let e_load = without.last().expect("steps").1 / load - 1.0;
    println!(
        "shrinkage eps_cs(t) - eps_cs(t0) = {:.4e}; its deflection at 30 years FE {part:.4}, general method \
         {general:.4} ({:+.3} %), AEMM {aemm:.4}; the load's FE {:.4}, general method {load:.4} ({:+.3} %)",
        eps_cs(t) - eps_cs(T0),
        100.0 * e,
        without.last().expect("steps").1,
        100.0 * e_load
    );
    assert!(general > 0.5, "the shrinkage deflects the beam downward: {general}");
    assert!(e.abs() < 0.01, "shrinkage deflection off by {e}");
    assert!(e_load.abs() < 5e-3, "load's deflection off by {e_load}");
    // at 28 days no shrinkage has acted yet (it counts from the joining age)
    assert!((with[0].1 - without[0].1).abs() < 1e-12);
}
