//! Goal: constant (dead) loads, `constant = true`: applied before the analysis, held while the
//! load factor multiplies the other loads, and stored as the first step (λ = 0).
//! References:
//! * elastic Newmark beam (theory.md §8.4, k = 100 N/mm²): a uniform dead load q = 20 N/mm, then
//!   a mid-span point load P to 100 kN. The first step is the closed form under q alone, the last
//!   one q + P by superposition (the closed forms of §8.2 and §8.3); the reactions carry both.
//! * steel IPE300 alone, elastic–perfectly plastic (f_y = 235 MPa, W_pl = 628.4 cm³), span
//!   5000 mm, a uniform dead load q, then a mid-span point load under displacement control: the
//!   mechanism with a hinge at mid-span gives P_c = 4 M_pl/L − q L/2 (virtual work by hand).
//! * every load constant: refused before solving, naming `loads`.

mod common;
use common::nonlinear::{peak, run_any, vertical_reaction};
use common::{newmark_beam, newmark_toml, rel, Load, L};
use slipbeam_core::spec::ModelSpec;

/// The Newmark beam (locking-free element, 5 Lobatto points) with its 20 N/mm as a dead load and
/// a 1 N live load at mid-span; `analysis` is the body of the `[analysis]` table.
fn newmark_dead_and_live(analysis: &str, n: usize) -> String {
    let dead_then_live = "qy = -20\nconstant = true\n[[loads]]\ntype = \"point\"\nx = 2500.0\nfy = -1.0\n";
    let text = newmark_toml(100.0, 1.0e6, n, "quadratic", "gauss_lobatto", 5, Load::Uniform(20.0));
    assert!(
        text.contains("qy = -20\n"),
        "the uniform load line of newmark_toml changed"
    );
    text.replace("qy = -20\n", dead_then_live) + "[analysis]\n" + analysis + "\n"
}

#[test]
fn a_dead_load_then_a_live_load_superpose_in_the_elastic_range() {
    let r = run_any(&newmark_dead_and_live(
        "type = \"load_control\"\ntarget = 100.0e3\nsteps = 4",
        32,
    ));
    assert!(r.stopped.is_none(), "{:?}", r.stopped);
    assert_eq!(r.steps.len(), 5, "the dead-load state and four increments");
    let mid = r.node_x.iter().position(|&x| x == 2500.0).expect("mid-span node");
    let beam = newmark_beam(100.0);
    let dead = -r.steps[0].nodes[mid].v_a;
    let total = -r.steps[4].nodes[mid].v_a;
    let (wq, wp) = (
        beam.uniform_deflection(20.0, 2500.0),
        beam.point_deflection(100.0e3, 2500.0),
    );
    println!(
        "dead {dead:.6} mm (closed form {wq:.6}); dead + live {total:.6} mm ({:.6})",
        wq + wp
    );
    assert_eq!(r.steps[0].load_factor, 0.0);
    assert!(rel(dead, wq) < 1e-4, "{dead} vs {wq}");
    assert!(rel(total, wq + wp) < 1e-4, "{total} vs {}", wq + wp);
    for (k, s) in r.steps.iter().enumerate() {
        let vertical = vertical_reaction(&r, k);
        let applied = s.load_factor + 20.0 * L;
        assert!(rel(vertical, applied) < 1e-9, "step {k}: {vertical} vs {applied}");
    }
    assert!(r.notes.iter().any(|n| n.contains("constant loads")), "{:?}", r.notes);
}

#[test]
fn a_dead_load_lowers_the_plastic_collapse_load_by_q_l_over_2() {
    let q = 15.0;
    let text = format!(
        r#"kinematics = "linear"
[beam]
spans = [{L}]
[layers.steel]
section = {{ type = "catalogue", name = "IPE300", material = {{ type = "steel_bilinear", E = 210000.0, fy = 235.0 }} }}
[layers.concrete]
h = 50.0
section = {{ type = "elastic", E = 1.0, A = 1000.0, I = 1.0e6 }}
[connection]
shear = {{ type = "linear", k = 1.0e-3 }}
uplift = {{ type = "linear", k = 1.0e3 }}
[[supports]]
x = 0.0
type = "pin"
[[supports]]
x = {L}
type = "roller"
[[loads]]
type = "uniform"
layer = "steel"
qy = {}
constant = true
[[loads]]
type = "point"
x = 2500.0
layer = "steel"
fy = -1.0
[mesh]
elements_per_span = 128
[analysis]
type = "displacement_control"
control = {{ x = 2500.0, layer = "steel", dof = "v" }}
target = -150.0
steps = 40
"#,
        -q
    );
    let r = run_any(&text);
    assert!(r.stopped.is_none(), "{:?}", r.stopped);
    let m_pl = 628.4e3 * 235.0;
    let collapse = 4.0 * m_pl / L - q * L / 2.0;
    let p = peak(&r);
    println!(
        "P_c with q = {q} N/mm: {p:.1} N vs 4 M_pl/L − qL/2 = {collapse:.1} N ({:+.3} %)",
        100.0 * (p / collapse - 1.0)
    );
    // the displacement-based element over-estimates a collapse load by about 0.5 % on 128
    // elements (plastic_collapse_of_beams.rs); the dead load must come off in full
    assert!(p > collapse && p / collapse - 1.0 < 0.01, "{p} vs {collapse}");
}

#[test]
fn every_load_constant_is_refused() {
    let text = newmark_dead_and_live("type = \"load_control\"", 8).replace("fy = -1.0", "fy = -1.0\nconstant = true");
    let spec = ModelSpec::from_toml(&text).expect("parses");
    let err = slipbeam_core::run(&spec).expect_err("refused");
    let text = err.to_string();
    assert!(
        text.contains("loads") && text.contains("at least one must vary"),
        "{text}"
    );
}
