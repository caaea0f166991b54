//! Goal: a linear beam converges to its closed form on every mesh up to the per-span limit
//! (`limits::MAX_ELEMENTS_PER_SPAN` = 5 000), without a cut, in one iteration on coarse meshes
//! and in a few on fine ones. Newton's extra iterations on fine meshes are iterative refinement
//! of a solve that loses digits: the stiffness's condition number grows as (span / element
//! length)⁴ (measured first-solve errors: 2.5e-6 at 1 000 elements, 6.5e-4 at 2 000, 5.5e-3 at
//! 4 000, 6e-2 at 10 000; at 16 000 Newton diverges, hence the limit).
//! Model: Newmark's beam (L = 5000 mm, k = 100 N/mm², k_v = 1e6 N/mm², P = 100 kN at mid-span).
//! Reference: the closed form of Newmark, Siess & Viest (1951), theory.md §8 (common::newmark_beam);
//! w(L/2) = 4.129711 mm, s(0) = −0.4873976 mm. The finite uplift stiffness k_v makes the converged
//! FE deflection 6e-6 below the closed form (rigid k_v), its end slip 2e-4 (hence the tolerances).

mod common;

use common::*;
use slipbeam_core::model::limits::MAX_ELEMENTS_PER_SPAN;

const P: f64 = 100e3;

fn check_against_closed_form(n: usize, load: Load, analysis: &str) -> Vec<usize> {
    let text = newmark_toml(100.0, 1e6, n, "quadratic", "gauss_lobatto", 5, load) + analysis;
    let r = run_toml(&text);
    let b = newmark_beam(100.0);
    let (w, s) = match load {
        Load::Point(p) => (b.point_deflection(p, L / 2.0), b.point_slip(p, 0.0)),
        Load::Uniform(q) => (b.uniform_deflection(q, L / 2.0), b.uniform_slip(q, 0.0)),
    };
    let (wf, sf) = (deflection_at(&r, L / 2.0), slip_at(&r, 0.0));
    assert!(rel(wf, w) < 2e-5, "n = {n}: w(L/2) = {wf} mm, closed form {w} mm");
    assert!(rel(sf, s) < 1e-3, "n = {n}: s(0) = {sf} mm, closed form {s} mm");
    assert!(
        r.steps.iter().all(|s| s.newton.cuts == 0),
        "n = {n}: an increment was cut"
    );
    r.steps.iter().map(|s| s.newton.iterations).collect()
}

#[test]
fn one_iteration_on_coarse_meshes() {
    for n in [16, 100] {
        assert_eq!(
            check_against_closed_form(n, Load::Point(P), ""),
            vec![1],
            "point load, n = {n}"
        );
        assert_eq!(
            check_against_closed_form(n, Load::Uniform(20.0), ""),
            vec![1],
            "uniform load, n = {n}"
        );
    }
}

/// Fine meshes up to the per-span limit: the same answer, with a few refining iterations, and
/// under load control in 4 steps on 500 elements.
#[test]
fn fine_meshes_up_to_the_limit_converge_to_the_closed_form() {
    for n in [500, 2_000, MAX_ELEMENTS_PER_SPAN] {
        let its = check_against_closed_form(n, Load::Point(P), "");
        assert!(its[0] <= 10, "n = {n}: {its:?} iterations");
        println!("{n} elements: {its:?} iterations");
    }
    let steps = "[analysis]\ntype = \"load_control\"\nsteps = 4\n";
    let its = check_against_closed_form(500, Load::Point(P), steps);
    assert!(its.iter().all(|&i| i <= 10), "{its:?}");
}

/// Displacement control drives w(L/2) to the closed-form value: λ must come out as P.
#[test]
fn displacement_control_reaches_the_closed_form_load() {
    let w = newmark_beam(100.0).point_deflection(1.0, L / 2.0); // per N
    let target = -4.129711;
    let analysis = format!(
        "[analysis]\ntype = \"displacement_control\"\ncontrol = {{ x = {}, layer = \"steel\" }}\ntarget = {target}\nsteps = 2\n",
        L / 2.0
    );
    let text = newmark_toml(100.0, 1e6, 100, "quadratic", "gauss_lobatto", 5, Load::Point(1.0)) + &analysis;
    let r = run_toml(&text);
    let lambda = r.steps.last().map_or(0.0, |s| s.load_factor);
    assert!(
        rel(lambda, -target / w) < 2e-5,
        "λ = {lambda} N, closed form {} N",
        -target / w
    );
    let its: Vec<usize> = r.steps.iter().map(|s| s.newton.iterations).collect();
    println!("displacement control, 100 elements: {its:?} iterations");
    assert!(its.iter().all(|&i| i <= 2), "{its:?}");
}
