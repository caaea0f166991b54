//! Goal: studs given by layout, smeared or at their positions.
//! Model: the Newmark beam (theory.md §8.4), P = 100 kN at mid-span, 20 elements, stud rows of
//! 2 studs at spacing e with k_stud = 100 N/mm² · e / 2 per stud (so k_s = 100 N/mm² smeared),
//! uplift 1e6 N/mm² · e / 2 per stud.
//! Reference: Newmark's closed form for k = 100 N/mm²: w(L/2) = 4.129711 mm, |s(0)| = 0.4873976.
//! Findings asserted: smeared studs reproduce the closed form (0.1 %); discrete studs converge to
//! it as the spacing falls (measured +0.074 %, +0.006 %, 0.000 % for e = 500, 250, 100 mm), and
//! at e = 500 mm they are measurably softer (ten springs instead of a continuous medium) — the
//! difference the option shows; the stud forces of the left half add up to Newmark's slab force
//! F(L/2) = 83 019.64 N.

mod common;
use common::*;

fn studs_toml(spacing: f64, placement: &str) -> String {
    let (ks, kv) = (100.0 * spacing / 2.0, 1e6 * spacing / 2.0);
    let base = newmark_toml(1.0, 1.0, 20, "quadratic", "gauss_lobatto", 5, Load::Point(100e3));
    base.replace(
        "[connection]\nshear = { type = \"linear\", k = 1 }\nuplift = { type = \"linear\", k = 1 }",
        &format!(
            "[connection]\nshear = {{ type = \"linear\", k = {ks} }}\nuplift = {{ type = \"linear\", k = {kv} }}\nstuds = {{ per_row = 2, spacing = {spacing}, placement = \"{placement}\" }}"
        ),
    )
}

#[test]
fn smeared_and_discrete_studs_against_newmark() {
    let b = newmark_beam(100.0);
    let (w_ref, s_ref) = (b.point_deflection(100e3, L / 2.0), b.point_slip(100e3, 0.0));
    let text = studs_toml(250.0, "smeared");
    assert!(text.contains("studs = "), "template did not match");
    let r = run_toml(&text);
    assert!(rel(deflection_at(&r, L / 2.0), w_ref) < 1e-3);
    assert!(rel(slip_at(&r, 0.0), s_ref) < 3e-3);
    let mut errors = Vec::new();
    let mut sums = Vec::new();
    for e in [500.0, 250.0, 100.0, 50.0] {
        let r = run_toml(&studs_toml(e, "discrete"));
        let ew = rel(deflection_at(&r, L / 2.0), w_ref);
        let n = r.steps[0].connectors.len();
        // the rows carry the slab force: Σ stud shear over the left half = F(L/2) of Newmark
        let left: f64 = r.steps[0]
            .connectors
            .iter()
            .filter(|c| c.state.x < L / 2.0)
            .map(|c| 2.0 * c.state.shear)
            .sum();
        println!(
            "e = {e}: {n} rows, w = {:.5} mm ({:+.3} %), Σ shear left half = {left:.0} N",
            deflection_at(&r, L / 2.0),
            100.0 * ew
        );
        errors.push(ew);
        sums.push(left);
    }
    // monotonic down to the finite-kv floor (≈ 1e-6)
    assert!(
        errors.windows(2).all(|w| w[1] < w[0] || w[1] < 1e-5),
        "discrete studs do not converge with spacing: {errors:?}"
    );
    assert!(errors[0] > 5e-4 && errors[2] < 1e-5, "{errors:?}");
    assert!(
        rel(-sums[3], b.point_steel_force(100e3, L / 2.0)) < 2e-3,
        "Σ stud shear {} vs F(L/2)",
        sums[3]
    );
}
