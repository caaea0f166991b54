//! Path integrity (issue 17, item 3): no stored step lies on an elastic-unloading branch, and the
//! dissipation control follows a genuine snap-back.
//!
//! **Closed-form snap-back.** Half of a simply supported beam of span L = 4000 mm (symmetry at
//! mid-span: u and θ of both layers held), two elastic layers joined only by one stud row at the
//! support, whose shear law is elastic to (s₁, D₁) = (0.2 mm, 100 kN) and then softens linearly
//! to zero at s₂ = 0.5 mm (k = 5·10⁵ N/mm, softening slope k_s = D₁/(s₂ − s₁)). With the stud
//! replaced by its force D the structure is statically determinate: N_a = −N_b = D, M_a = −D h_a,
//! M_b = P x/2 − D h_b (x ≤ L/2), and the uplift spring carries P/2. Castigliano on its
//! complementary energy
//! U* = D² L/2 (1/EA_a + 1/EA_b + h_a²/EI_a + h_b²/EI_b) − P D h_b L²/(8 EI_b) + P² L³/(96 EI_b) + P²/(4 k_v)
//! (of the whole beam) gives the stud's slip and the mid-span deflection
//!   s = α P − β D,  δ = γ P − 2 α D,
//! α = h_b L²/(16 EI_b), β = L/2 (1/EA_a + 1/EA_b + h_a²/EI_a + h_b²/EI_b),
//! γ = L³/(48 EI_b) + 1/(2 k_v). On the loading path D = φ(s) (the backbone), so
//! P = (s + β φ(s))/α: the load falls after s₁ because β k_s > 1, and the deflection falls too
//! (a snap-back) because γ (β k_s − 1) > 2 α² k_s. Elastic compliance c_e = γ − 2α²/(β + 1/k).
//!
//! **Elastic-unloading branch.** `examples/pi4.toml` with 128 locking-free elements: the
//! snap-back bridge used to store a branch down to 40 kN, below the plastic collapse load of the
//! bare IPE400, P = 4 W_pl f_y / L = 4 · 1307·10³ mm³ · 240 MPa / 5000 mm = 250.9 kN.

use slipbeam_core::spec::ModelSpec;
use slipbeam_core::Results;

const L: f64 = 4000.0;
const EA_A: f64 = 210_000.0 * 5000.0;
const EI_A: f64 = 210_000.0 * 1.0e8;
const EA_B: f64 = 30_000.0 * 100_000.0;
const EI_B: f64 = 30_000.0 * 5.0e7;
const H_A: f64 = 150.0;
const H_B: f64 = 60.0;
const K_V: f64 = 1.0e7;
const K: f64 = 5.0e5;
const S1: f64 = 0.2;
const D1: f64 = 1.0e5;
const S2: f64 = 0.5;

fn alpha() -> f64 {
    H_B * L * L / (16.0 * EI_B)
}
fn beta() -> f64 {
    L / 2.0 * (1.0 / EA_A + 1.0 / EA_B + H_A * H_A / EI_A + H_B * H_B / EI_B)
}
fn gamma() -> f64 {
    L.powi(3) / (48.0 * EI_B) + 1.0 / (2.0 * K_V)
}
/// The backbone D = φ(s).
fn phi(s: f64) -> f64 {
    if s <= S1 {
        K * s
    } else if s <= S2 {
        D1 * (S2 - s) / (S2 - S1)
    } else {
        0.0
    }
}
/// (P, δ) on the loading path at stud slip s.
fn closed_form(s: f64) -> (f64, f64) {
    let p = (s + beta() * phi(s)) / alpha();
    (p, gamma() * p - 2.0 * alpha() * phi(s))
}
fn compliance() -> f64 {
    gamma() - 2.0 * alpha() * alpha() / (beta() + 1.0 / K)
}

fn half_beam(analysis: &str) -> ModelSpec {
    ModelSpec::from_toml(&half_beam_text(analysis)).expect("valid model")
}

fn half_beam_text(analysis: &str) -> String {
    format!(
        r#"
kinematics = "linear"
[beam]
spans = [2000.0]
[layers.steel]
h = {H_A}
section = {{ type = "elastic", E = 210000.0, A = 5000.0, I = 1.0e8 }}
[layers.concrete]
h = {H_B}
section = {{ type = "elastic", E = 30000.0, A = 100000.0, I = 5.0e7 }}
[connection]
shear = {{ type = "multilinear", points = [[{S1}, {D1}], [{S2}, 0.0]] }}
uplift = {{ type = "linear", k = {K_V} }}
studs = {{ per_row = 1, positions = [0.0], placement = "discrete" }}
[[supports]]
x = 0.0
type = "roller"
[[supports]]
x = 2000.0
layer = "both"
restrain = ["u", "theta"]
[[loads]]
type = "point"
x = 2000.0
layer = "concrete"
fy = -0.5
[mesh]
elements_per_span = 4
[analysis]
{analysis}
"#
    )
}

const DISSIPATION: &str = r#"
type = "dissipation_control"
control = { x = 2000.0, layer = "concrete", dof = "v" }
target = -20.0
steps = 50
dissipation = 200.0
max_steps = 2000
"#;

/// (P, δ, s) of every stored step: the load factor is P (the half carries P/2 at 0.5 N per
/// unit), δ the slab's deflection at mid-span, s the stud's slip magnitude.
fn path(r: &Results) -> Vec<(f64, f64, f64)> {
    let mid = r.node_x.len() - 1;
    r.steps
        .iter()
        .map(|st| (st.load_factor, -st.nodes[mid].v_b, st.connectors[0].state.slip.abs()))
        .collect()
}

#[test]
fn the_closed_form_has_a_snap_back() {
    let (p1, d1) = closed_form(S1);
    let (p2, d2) = closed_form(S2);
    assert!(p2 < p1 && d2 < d1, "({p1}, {d1}) → ({p2}, {d2})");
    // the snap-back goes back by more than a third of the peak deflection
    assert!(d2 < 0.7 * d1);
}

#[test]
fn dissipation_control_follows_the_closed_form_snap_back() {
    let r = slipbeam_core::run(&half_beam(DISSIPATION)).expect("runs");
    assert!(r.stopped.is_none(), "{:?} {:?}", r.stopped, r.notes);
    assert_eq!(r.ended, "target displacement -20 reached");
    let pts = path(&r);
    let (p_peak, d_peak) = closed_form(S1);
    let mut slip = 0.0_f64;
    let mut min_after_peak = f64::INFINITY;
    for (k, &(p, d, s)) in pts.iter().enumerate() {
        // every stored step is on the loading path: the stud never unloads…
        assert!(
            s >= slip - 1e-9,
            "step {}: the stud slip fell from {slip} to {s}",
            k + 1
        );
        slip = s;
        // …and (P, δ) is the closed form at that slip
        let (pc, dc) = closed_form(s);
        assert!(
            (p - pc).abs() <= 1e-6 * p_peak,
            "step {}: P = {p}, closed form {pc}",
            k + 1
        );
        assert!(
            (d - dc).abs() <= 1e-6 * d_peak,
            "step {}: δ = {d}, closed form {dc}",
            k + 1
        );
        if s > S1 {
            min_after_peak = min_after_peak.min(d);
        }
        // a step on which the deflection went back is marked, and only such a step
        let back = k > 0 && d < pts[k - 1].1;
        assert_eq!(r.steps[k].snap_back, back, "step {}: snap_back mark", k + 1);
        assert!(
            !r.steps[k].bridge,
            "step {}: no bridge under the dissipation control",
            k + 1
        );
    }
    assert!(r.steps.iter().any(|s| s.snap_back), "no snap-back step marked");
    // the genuine snap-back is followed down to the end of softening
    let (_, d2) = closed_form(S2);
    assert!(
        min_after_peak < d2 + 0.01 * d_peak,
        "δ went back only to {min_after_peak} (closed form {d2})"
    );
    let peak = pts.iter().map(|p| p.0).fold(0.0, f64::max);
    assert!((peak - p_peak).abs() <= 1e-4 * p_peak, "peak {peak} vs {p_peak}");
    // the energy dissipated never decreases along the stored path, and reaches the closed form
    let ce = compliance();
    let (mut w, mut prev) = (0.0, (0.0, 0.0));
    let mut g_prev = 0.0;
    for &(p, d, _) in &pts {
        w += 0.5 * (p + prev.0) * (d - prev.1);
        let g = w - 0.5 * p * p * ce;
        assert!(g >= g_prev - 1e-9 * D1 * S2, "G fell from {g_prev} to {g}");
        (g_prev, prev) = (g, (p, d));
    }
    // closed form at the last step (at or just past δ = 20 mm: an increment dissipates Δτ): the
    // polyline peak → end of softening → the slab alone
    let (p2, d2) = closed_form(S2);
    let d_end = prev.1;
    assert!(d_end >= 20.0);
    let p_end = d_end / gamma();
    let w_exact = 0.5 * p_peak * d_peak + 0.5 * (p_peak + p2) * (d2 - d_peak) + 0.5 * (p2 + p_end) * (d_end - d2);
    let g_exact = w_exact - 0.5 * p_end * p_end * ce;
    assert!(
        (g_prev - g_exact).abs() <= 1e-3 * g_exact,
        "G = {g_prev}, closed form {g_exact}"
    );
    // a piecewise-linear problem: every increment under the dissipation constraint is exact
    // after its state is found
    assert!(r.steps.iter().all(|s| s.newton.iterations <= 3));
}

#[test]
fn a_bad_dissipation_names_its_field() {
    for bad in ["0.0", "-5.0", "nan", "1e-320"] {
        let analysis = DISSIPATION.replace("dissipation = 200.0", &format!("dissipation = {bad}"));
        let text = match ModelSpec::from_toml(&half_beam_text(&analysis)) {
            Ok(spec) => slipbeam_core::run(&spec).expect_err("refused").to_string(),
            // a non-finite number is refused while the file is read
            Err(e) => e.to_string(),
        };
        assert!(text.contains("analysis.dissipation"), "{bad}: {text}");
    }
}

fn pi4_fine(analysis: Option<&str>) -> Results {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../python/slipbeam/examples/pi4.toml"
    ))
    .expect("example")
    .replace("elements_per_span = 12", "elements_per_span = 128")
    .replace("axial = \"linear\"", "axial = \"quadratic\"");
    let text = match analysis {
        Some(a) => {
            let (head, tail) = text.split_at(text.find("[analysis]").expect("analysis"));
            format!(
                "{head}[analysis]\n{a}\n{}",
                &tail[tail.find("[contact]").expect("contact")..]
            )
        }
        None => text,
    };
    slipbeam_core::run(&ModelSpec::from_toml(&text).expect("valid")).expect("runs")
}

/// Bare IPE400 plastic collapse under a mid-span point load, 4 W_pl,y f_y / L [N].
const BARE_STEEL_COLLAPSE: f64 = 4.0 * 1307.0e3 * 240.0 / 5000.0;

/// Mid-span deflection (downward) of the slab, every step.
fn mid_deflection(r: &Results) -> Vec<f64> {
    let mid = r.node_x.iter().position(|&x| x == 2500.0).expect("a node at mid-span");
    r.steps.iter().map(|s| -s.nodes[mid].v_b).collect()
}

/// Displacement control of PI4 on 128 elements: where the hinge bridge finds only an elastic
/// unloading, the step is refused and retried under the dissipation constraint, and the run
/// goes on to its target. References: the bare steel's collapse load (no stored step after the
/// peak below it), the definition of the marks (a step whose deflection went back is marked
/// `snap_back`; the retried steps are marked `bridge`), the target.
#[test]
#[cfg_attr(debug_assertions, ignore = "a 128-element nonlinear run: use --release")]
fn pi4_on_a_fine_mesh_never_stores_the_elastic_unloading_branch() {
    let r = pi4_fine(None);
    assert!(r.stopped.is_none(), "{:?}", r.stopped);
    let loads: Vec<f64> = r.steps.iter().map(|s| s.load_factor).collect();
    let peak = loads.iter().copied().fold(0.0, f64::max);
    let at_peak = loads.iter().position(|&p| p == peak).expect("peak");
    for (k, &p) in loads.iter().enumerate().skip(at_peak) {
        assert!(
            p >= BARE_STEEL_COLLAPSE,
            "step {}: {p} N after the peak, below the bare steel's {BARE_STEEL_COLLAPSE} N",
            k + 1
        );
    }
    assert!(peak > 3.8e5, "peak {peak}");
    assert_eq!(r.ended, "target displacement -50 reached");
    let retry = r
        .notes
        .iter()
        .find(|n| n.contains("retried under the dissipation constraint"))
        .expect("a refused step retried under the dissipation constraint");
    assert!(retry.contains("elastic unloading"), "{retry}");
    assert!(r
        .notes
        .iter()
        .any(|n| n.contains("under the dissipation constraint took the path past")));
    let w = mid_deflection(&r);
    assert!((w[w.len() - 1] - 50.0).abs() < 1e-9);
    for k in 1..w.len() {
        assert_eq!(r.steps[k].snap_back, w[k] < w[k - 1], "step {}: snap_back mark", k + 1);
        if w[k] < w[k - 1] {
            assert!(r.steps[k].bridge, "step {} went back outside a bridge", k + 1);
        }
    }
    assert!(r.steps.iter().any(|s| s.snap_back), "no snap-back step");
    assert!(
        !r.steps.last().expect("steps").bridge,
        "ends under displacement control"
    );
}

/// The ratios r_{k+1}/r_k² of consecutive relative residuals of `res` above the round-off
/// floor 1e-9: bounded for quadratic convergence (a linear rate would make them grow as 1/r_k).
fn quadratic_ratios(res: &[f64]) -> Vec<f64> {
    res.windows(2)
        .filter(|w| w[1] > 1e-9)
        .map(|w| w[1] / (w[0] * w[0]))
        .collect()
}

/// Newton under the dissipation constraint converges quadratically on a smooth problem: a
/// composite IPE400 + slab with Ollgaard connectors (smooth laws) and EC2 concrete, simply
/// supported, L = 5 m, mid-span load, 16 elements. The constraint is linearised consistently
/// (its derivatives: the unit test of `dissipation.rs` checks them by central differences) and
/// the secant predictor starts every increment near the solution: every increment after the
/// switch converges in at most three iterations, nine in ten of them with r_{k+1} ≤ 10 r_k²
/// (relative residuals) at every iteration (the others cross a kink of the bilinear steel or a
/// cracking fibre), and the predictor starts within 0.2 of the load in residual.
#[test]
fn newton_converges_quadratically_under_the_dissipation_constraint() {
    let text = r#"
[beam]
spans = [5000.0]
[layers.steel]
section = { type = "catalogue", name = "IPE400", material = { type = "steel_bilinear", E = 210000.0, fy = 240.0, Eh = 1050.0 } }
[layers.concrete]
section = { type = "rectangle", width = 800.0, depth = 100.0, material = { type = "concrete_ec2", fcm = 38.0 } }
[connection]
shear = { type = "ollgaard", du = 255.0 }
uplift = { type = "linear", k = 1.0e5 }
[[supports]]
x = 0.0
type = "pin"
[[supports]]
x = 5000.0
type = "roller"
[[loads]]
type = "point"
x = 2500.0
layer = "concrete"
fy = -1.0
[mesh]
elements_per_span = 16
[analysis]
type = "dissipation_control"
control = { x = 2500.0, layer = "concrete", dof = "v" }
target = -40.0
steps = 40
dissipation = 5.0e4
max_steps = 400
"#;
    let r = slipbeam_core::run(&ModelSpec::from_toml(text).expect("valid")).expect("runs");
    assert!(r.stopped.is_none(), "{:?}", r.stopped);
    assert_eq!(r.ended, "target displacement -40 reached");
    let switch = r
        .notes
        .iter()
        .find_map(|n| {
            n.strip_prefix("step ")
                .filter(|t| t.contains("from here every increment dissipates"))
                .and_then(|t| t.split(':').next())
                .and_then(|k| k.parse::<usize>().ok())
        })
        .expect("the switch to the dissipation constraint");
    // the first increment under the constraint has no secant yet (the tangent predictor)
    let dissipating = &r.steps[switch + 1..];
    assert!(
        dissipating.len() >= 10,
        "{} increments under the constraint",
        dissipating.len()
    );
    let iterations: Vec<usize> = dissipating.iter().map(|s| s.newton.iterations).collect();
    let ratios: Vec<f64> = dissipating
        .iter()
        .flat_map(|s| quadratic_ratios(&s.newton.residuals))
        .collect();
    let worst = ratios.iter().copied().fold(0.0, f64::max);
    // steps whose every iteration above the floor is quadratic with r_k+1 ≤ 10 r_k²; the others
    // cross a kink of a material law (the bilinear steel yields, a fibre cracks) in the step
    let quadratic = dissipating
        .iter()
        .filter(|s| quadratic_ratios(&s.newton.residuals).iter().all(|&q| q <= 10.0))
        .count();
    // the first residual of an increment: how far the secant predictor starts from the solution
    let first = dissipating.iter().map(|s| s.newton.residuals[0]).fold(0.0, f64::max);
    for s in dissipating.iter().step_by(5) {
        let res: Vec<String> = s.newton.residuals.iter().map(|v| format!("{v:.2e}")).collect();
        println!("λ = {:10.1} N: residuals {}", s.load_factor, res.join(" "));
    }
    println!(
        "{} increments under the constraint, iterations {iterations:?}; {} ratios r_k+1/r_k² above \
         the floor, the largest {worst:.3}; {quadratic} steps quadratic; the largest first residual \
         {first:.2e}",
        dissipating.len(),
        ratios.len()
    );
    assert!(iterations.iter().all(|&i| i <= 3), "{iterations:?}");
    assert!(ratios.len() >= dissipating.len(), "{} ratios", ratios.len());
    assert!(
        10 * quadratic >= 9 * dissipating.len(),
        "{quadratic} of {} steps quadratic (largest ratio {worst})",
        dissipating.len()
    );
    assert!(first <= 0.2, "the secant predictor starts at a residual of {first}");
    // and the nonlinear range was really entered: the secant stiffness fell below 60 % of the
    // initial one
    let w = mid_deflection(&r);
    let k0 = r.steps[0].load_factor / w[0];
    let ks = r.steps.last().expect("steps").load_factor / w[w.len() - 1];
    assert!(ks < 0.6 * k0, "still elastic: {ks} vs {k0}");
}

/// PI4 on 128 elements under the dissipation control: the secant predictor keeps the
/// increments at two to three iterations up to the peak (the tangent predictor took 5–8 and
/// exhausted 400 steps at 35 mm), nothing below the bare steel's collapse load is stored, and
/// the path passes 39 mm, beyond the point where displacement control alone is refused
/// (37.9 mm). (It does not reach 50 mm: at the onset of crushing at mid-span, 39.5 mm, the
/// increments shrink to nothing; docs/theory.md §8.)
#[test]
#[cfg_attr(debug_assertions, ignore = "a 128-element nonlinear run: use --release")]
fn pi4_on_a_fine_mesh_under_the_dissipation_control() {
    let r = pi4_fine(Some(
        "type = \"dissipation_control\"\ncontrol = { x = 2500.0, layer = \"concrete\", dof = \"v\" }\n\
         target = -50.0\nsteps = 100\ndissipation = 1.0e5\nmax_steps = 200",
    ));
    let w = mid_deflection(&r);
    let loads: Vec<f64> = r.steps.iter().map(|s| s.load_factor).collect();
    let peak = loads.iter().copied().fold(0.0, f64::max);
    assert!(peak > 3.8e5, "peak {peak}");
    let at_peak = loads.iter().position(|&p| p == peak).expect("peak");
    assert!(loads[at_peak..].iter().all(|&p| p >= BARE_STEEL_COLLAPSE));
    let reached = w.iter().copied().fold(0.0, f64::max);
    assert!(
        reached > 39.0,
        "reached {reached} mm in {} steps ({})",
        w.len(),
        r.ended
    );
    // under the constraint, before the peak: at most 3 iterations in four increments of five
    let switch = r
        .notes
        .iter()
        .find_map(|n| {
            n.strip_prefix("step ")
                .filter(|t| t.contains("from here every increment dissipates"))
                .and_then(|t| t.split(':').next())
                .and_then(|k| k.parse::<usize>().ok())
        })
        .expect("the switch");
    let before_peak: Vec<usize> = r.steps[switch..at_peak].iter().map(|s| s.newton.iterations).collect();
    let easy = before_peak.iter().filter(|&&i| i <= 3).count();
    println!(
        "{} steps, reached {reached:.3} mm; iterations up to the peak {before_peak:?}",
        w.len()
    );
    assert!(5 * easy >= 4 * before_peak.len(), "{before_peak:?}");
}
