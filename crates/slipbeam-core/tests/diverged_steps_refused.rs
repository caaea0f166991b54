//! Goal: a step whose Newton iterate diverged is never stored as converged.
//! Model: PI4 of `examples/pi4.toml` (reconstructed materials) with small-displacement
//! kinematics under load control to 600 kN in 12 steps — beyond the load it carries at these
//! deflections, so the iteration of some increment runs away (before the fix of the round-off
//! waiver, a step at λ = 481 kN was stored with a mid-span deflection of −7 360 mm and
//! reactions summing to 2.3 MN).
//! Reference: statics — the point load λ·(1 N) at mid-span is carried by the supports, so in every
//! stored step the vertical reactions sum to λ (relative 1e-6, the residual tolerance); and a run
//! that stops says why and keeps its converged steps.

use slipbeam_core::spec::{DofName, ModelSpec};

#[test]
fn every_stored_step_is_in_equilibrium_with_its_load() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../python/slipbeam/examples/pi4.toml");
    let text = std::fs::read_to_string(path).expect("examples/pi4.toml");
    let analysis = "[analysis]\ntype = \"load_control\"\ntarget = 600e3\nsteps = 12\n";
    let start = text.find("[analysis]").expect("pi4.toml has [analysis]");
    let end = text[start..].find("steps = 100").expect("and steps = 100") + start + "steps = 100".len();
    let text = format!(
        "kinematics = \"linear\"\n{}{}{}",
        &text[..start],
        analysis,
        &text[end..]
    );
    let r = slipbeam_core::run(&ModelSpec::from_toml(&text).expect("valid")).expect("runs");
    assert!(
        r.steps.len() >= 5,
        "the elastic range converges: {} steps",
        r.steps.len()
    );
    for (k, s) in r.steps.iter().enumerate() {
        let sum: f64 = s
            .reactions
            .iter()
            .zip(&r.restraints)
            .filter(|(_, d)| d.dof == DofName::V)
            .map(|(f, _)| f)
            .sum();
        assert!(
            (sum - s.load_factor).abs() <= 1e-6 * s.load_factor,
            "step {k}: λ = {}, reactions {sum}, mid-span deflection {}",
            s.load_factor,
            s.nodes[s.nodes.len() / 2].v_a
        );
    }
    let last = r.steps.last().expect("steps").load_factor;
    if last < 600e3 {
        let why = r.stopped.as_ref().expect("a run short of its target says why");
        assert!(!why.to_string().is_empty());
    }
}
