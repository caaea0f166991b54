//! Goal: a continuous beam in partial interaction.
//! Model: two equal spans L = 5000 mm (Newmark sections, theory.md §8.4), uniform load
//! q = 20 N/mm (downward) on the slab over both spans; steel pinned at the middle support,
//! rollers at the ends; kv = 1e9 N/mm² (no uplift).
//! Reference: the closed form of `analytical::two_span` (derived in its doc comment from the
//! Newmark equations with s = 0 at the middle support by symmetry); its full-interaction limit is
//! the textbook end reaction 3qL/8 (hand calculation, three-moment equation).
//! Tolerance: reactions 0.1 %, deflections 0.1 %, end slip 0.5 %.

mod common;
use common::*;
use slipbeam_core::analytical::two_span::TwoSpanUniform;
use slipbeam_core::spec::DofName;

fn two_span_toml(k: f64, n: usize) -> String {
    let layers = layers_toml(k, 1e9);
    format!(
        r#"title = "two equal spans, uniform load"
[beam]
spans = [{L}, {L}]
{layers}
[[supports]]
x = 0.0
type = "roller"
[[supports]]
x = {L}
type = "pin"
[[supports]]
x = {}
type = "roller"
[[loads]]
type = "uniform"
qy = -20.0
[mesh]
elements_per_span = {n}
"#,
        2.0 * L
    )
}

#[test]
fn closed_form_tends_to_three_eighths_ql_at_full_interaction() {
    let cf = TwoSpanUniform::new(newmark_beam(1e9), 20.0);
    assert!(
        rel(cf.end_reaction(), 3.0 / 8.0 * 20.0 * L) < 1e-4,
        "{}",
        cf.end_reaction()
    );
    // partial interaction changes the distribution: measurably different from 3qL/8
    let cf = TwoSpanUniform::new(newmark_beam(100.0), 20.0);
    assert!(rel(cf.end_reaction(), 3.0 / 8.0 * 20.0 * L) > 1e-3);
    // statics: 2 R_end + R_mid = 2 q L
    assert!(rel(2.0 * cf.end_reaction() + cf.middle_reaction(), 2.0 * 20.0 * L) < 1e-12);
}

#[test]
fn fe_matches_the_closed_form() {
    for k in [100.0, 1000.0] {
        let cf = TwoSpanUniform::new(newmark_beam(k), 20.0);
        let r = run_toml(&two_span_toml(k, 16));
        let step = r.steps.last().expect("step");
        let reaction = |x: f64| -> f64 {
            r.restraints
                .iter()
                .zip(&step.reactions)
                .filter(|(res, _)| res.dof == DofName::V && (res.x - x).abs() < 1e-6)
                .map(|(_, v)| v)
                .sum()
        };
        assert!(
            rel(reaction(0.0), cf.end_reaction()) < 1e-3,
            "k={k}: R0 {} vs {}",
            reaction(0.0),
            cf.end_reaction()
        );
        assert!(rel(reaction(L), cf.middle_reaction()) < 1e-3, "k={k}: Rmid");
        assert!(rel(reaction(2.0 * L), cf.end_reaction()) < 1e-3);
        for x in [L / 4.0, 3.0 * L / 8.0, L / 2.0, 1.5 * L] {
            assert!(
                rel(deflection_at(&r, x), cf.deflection(x)) < 1e-3,
                "k={k}: w({x}) = {} vs {}",
                deflection_at(&r, x),
                cf.deflection(x)
            );
        }
        assert!(
            rel(slip_at(&r, 0.0), cf.slip(0.0)) < 5e-3,
            "k={k}: s(0) = {} vs {}",
            slip_at(&r, 0.0),
            cf.slip(0.0)
        );
        assert!(
            slip_at(&r, L).abs() < 1e-3 * cf.slip(0.0).abs(),
            "slip at the middle support must vanish"
        );
    }
}
