//! Goal: verify the closed form and the two-layer element against Newmark, Siess & Viest (1951).
//! Model: simply supported beam, L = 5000 mm, slab 800×100 (E = 30 GPa) on a steel section
//! (A = 8446 mm², I = 2.313e8 mm⁴, E = 210 GPa), h_a = 200, h_b = 50 mm.
//! BCs: steel pinned at x = 0, roller at x = L; load on the slab.
//! Parameters: k = 100 N/mm² (also 1000), kv = 1e6 N/mm² (stiff bilateral: "no uplift").
//! Reference: theory.md §8 formulas and the 7-digit table of ../shared/data/newmark_oracle.md.
//! Tolerances: formulas vs table 1e-6; FE vs formulas 0.1 % deflection, 0.2 % end slip.

mod common;
use common::*;

const P: f64 = 100e3;

#[test]
fn closed_form_reproduces_the_oracle_table() {
    let b = newmark_beam(100.0);
    assert!(rel(b.ea_star(), 1.019916332e9) < 1e-9);
    assert!(rel(b.ei_inf(), 1.143177708e14) < 1e-9);
    assert!(rel(b.alpha(), 4.707770052e-4) < 1e-9);
    assert!(rel(b.point_deflection(P, L / 2.0), 4.129711) < 1e-6);
    assert!(rel(b.point_slip(P, 0.0), -0.4873976) < 1e-6);
    assert!(rel(b.point_slip(P, L), 0.4873976) < 1e-6);
    for (x, s, w) in [
        (L / 8.0, -0.4600242, 1.5032173),
        (L / 4.0, -0.3755170, 2.8222286),
        (3.0 * L / 8.0, -0.2265068, 3.7660763),
    ] {
        assert!(rel(b.point_slip(P, x), s) < 1e-6, "s({x})");
        assert!(rel(b.point_deflection(P, x), w) < 1e-6, "w({x})");
    }
    assert!(rel(b.point_steel_force(P, L / 2.0), 83019.64) < 1e-6);
    assert!(rel(b.point_deflection_full(P), 2.278007) < 1e-6);
    assert!(rel(b.point_deflection_none(P), 5.149322) < 1e-6);
    assert!(rel(b.uniform_deflection(20.0, L / 2.0), 2.571026) < 1e-6);
    assert!(rel(b.uniform_slip(20.0, 0.0), -0.3320786) < 1e-6);
    let b = newmark_beam(1000.0);
    assert!(rel(b.point_deflection(P, L / 2.0), 2.732976) < 1e-6);
    assert!(rel(b.point_slip(P, 0.0), -0.1061298) < 1e-6);
}

/// The closed form satisfies its own differential equation: F'' − α²F = −(k d/EI₀) M and
/// s = −F'/k, checked by finite differences (independent of the table).
#[test]
fn closed_form_satisfies_the_governing_equations() {
    let b = newmark_beam(250.0);
    let h = 1e-1;
    for x in [300.0, 1200.0, 2100.0] {
        let f = |x: f64| b.point_steel_force(P, x);
        let d2f = (f(x + h) - 2.0 * f(x) + f(x - h)) / (h * h);
        let m = P / 2.0 * x;
        let lhs = d2f - b.alpha().powi(2) * f(x);
        let rhs = -b.k * b.d / b.ei_0() * m;
        assert!(rel(lhs, rhs) < 1e-4, "ODE at {x}: {lhs} vs {rhs}");
        let df = (f(x + h) - f(x - h)) / (2.0 * h);
        assert!(rel(b.point_slip(P, x), -df / b.k) < 1e-6);
    }
}

fn fe_vs_closed_form(n: usize, axial: &str, k: f64, load: Load, tol_w: f64, tol_s: f64) {
    let r = run_toml(&newmark_toml(k, 1e6, n, axial, "gauss_legendre", 4, load));
    let b = newmark_beam(k);
    for x in [L / 8.0, L / 4.0, 3.0 * L / 8.0, L / 2.0, 3.0 * L / 4.0] {
        let (w, s) = match load {
            Load::Point(p) => (b.point_deflection(p, x), b.point_slip(p, x)),
            Load::Uniform(q) => (b.uniform_deflection(q, x), b.uniform_slip(q, x)),
        };
        let wf = deflection_at(&r, x);
        assert!(rel(wf, w) < tol_w, "{axial} n={n} k={k}: w({x}) = {wf} vs {w}");
        if x < L / 2.0 {
            let sf = slip_at(&r, x);
            // interior slips are smaller; compare against the end slip magnitude
            let s0 = slip_at(&r, 0.0);
            assert!((sf - s).abs() < tol_s * s0.abs(), "{axial} n={n}: s({x}) = {sf} vs {s}");
        }
    }
    let (s0, se) = match load {
        Load::Point(p) => (b.point_slip(p, 0.0), b.point_slip(p, L)),
        Load::Uniform(q) => (b.uniform_slip(q, 0.0), b.uniform_slip(q, L)),
    };
    assert!(
        rel(slip_at(&r, 0.0), s0) < tol_s,
        "{axial} n={n}: s(0) = {} vs {s0}",
        slip_at(&r, 0.0)
    );
    assert!(rel(slip_at(&r, L), se) < tol_s);
}

#[test]
fn point_load_32_linear_and_16_quadratic_elements() {
    fe_vs_closed_form(32, "linear", 100.0, Load::Point(P), 1e-3, 2e-3);
    fe_vs_closed_form(16, "quadratic", 100.0, Load::Point(P), 1e-3, 2e-3);
}

#[test]
fn uniform_load_32_linear_and_16_quadratic_elements() {
    fe_vs_closed_form(32, "linear", 100.0, Load::Uniform(20.0), 1e-3, 2e-3);
    fe_vs_closed_form(16, "quadratic", 100.0, Load::Uniform(20.0), 1e-3, 2e-3);
}

#[test]
fn stiffer_connection_k_1000() {
    fe_vs_closed_form(16, "quadratic", 1000.0, Load::Point(P), 1e-3, 2e-3);
}

/// k → ∞ tends to full interaction P L³/(48 EI∞); k → 0 to two independent beams P L³/(48 EI₀)
/// (k = 1e-3 N/mm²: exactly 0 leaves the slab free to slide, a mechanism).
#[test]
fn full_and_no_interaction_limits() {
    let b = newmark_beam(1.0);
    for axial in ["linear", "quadratic"] {
        let n = if axial == "linear" { 64 } else { 16 };
        let full = run_toml(&newmark_toml(1e7, 1e8, n, axial, "gauss_lobatto", 5, Load::Point(P)));
        let w = deflection_at(&full, L / 2.0);
        assert!(rel(w, b.point_deflection_full(P)) < 5e-3, "{axial} full: {w}");
        let none = run_toml(&newmark_toml(1e-3, 1e6, n, axial, "gauss_lobatto", 5, Load::Point(P)));
        let w = deflection_at(&none, L / 2.0);
        assert!(rel(w, b.point_deflection_none(P)) < 5e-3, "{axial} none: {w}");
    }
}

/// The error decreases monotonically with refinement for both variants (k = 100 and 1000), until
/// it reaches the model-error floor of the finite uplift stiffness (kv = 1e10 N/mm²: the closed
/// form has a rigid one), taken as 1e-6 relative.
#[test]
fn mesh_convergence_is_monotonic() {
    for k in [100.0, 1000.0] {
        let b = newmark_beam(k);
        for axial in ["linear", "quadratic"] {
            let mut last = (f64::INFINITY, f64::INFINITY);
            for n in [2, 4, 8, 16, 32] {
                let r = run_toml(&newmark_toml(k, 1e10, n, axial, "gauss_legendre", 4, Load::Point(P)));
                let ew = rel(deflection_at(&r, L / 2.0), b.point_deflection(P, L / 2.0));
                let es = rel(slip_at(&r, 0.0), b.point_slip(P, 0.0));
                assert!(
                    ew < last.0 || ew < 1e-6,
                    "{axial} k={k} n={n}: deflection error {ew} not below {}",
                    last.0
                );
                assert!(
                    es < last.1 || es < 1e-6,
                    "{axial} k={k} n={n}: slip error {es} not below {}",
                    last.1
                );
                last = (ew, es);
            }
        }
    }
}

/// Slip locking (theory.md §1.5 table, k = 1e4 N/mm², αL = 23.5): with 8 elements the linear-u
/// element is off by ≈ 0.8 % in deflection and ≈ 30 % in end slip; quadratic u is within
/// 0.05 % / 1 %. The trend, not the digits, is asserted.
#[test]
fn quadratic_axial_removes_slip_locking() {
    let k = 1e4;
    let b = newmark_beam(k);
    let errors = |axial: &str, n: usize| {
        let r = run_toml(&newmark_toml(k, 1e7, n, axial, "gauss_legendre", 4, Load::Point(P)));
        (
            rel(deflection_at(&r, L / 2.0), b.point_deflection(P, L / 2.0)),
            rel(slip_at(&r, 0.0), b.point_slip(P, 0.0)),
        )
    };
    let (lin_w, lin_s) = errors("linear", 8);
    let (quad_w, quad_s) = errors("quadratic", 8);
    assert!(lin_w > 4e-3 && lin_s > 0.1, "linear u should lock: {lin_w} {lin_s}");
    assert!(
        quad_w < 5e-4 && quad_s < 0.01,
        "quadratic u should not lock: {quad_w} {quad_s}"
    );
    assert!(quad_w < lin_w / 10.0 && quad_s < lin_s / 10.0);
}

/// The independent prototype of theory.md §8.4 (same element, kv = 1e6 N/mm², 4 Gauss–Legendre
/// points, load on the slab node) tabulates w(L/2) and s(0) to 6 digits for 2–32 elements.
#[test]
fn matches_the_independent_prototype_table() {
    let table = [
        (2, 4.09482, -0.47856, 4.12743, -0.48652),
        (4, 4.12132, -0.48508, 4.12953, -0.48733),
        (8, 4.12762, -0.48678, 4.12969, -0.48736),
        (16, 4.12918, -0.48716, 4.12970, -0.48730),
        (32, 4.12956, -0.48725, 4.12969, -0.48728),
    ];
    for (n, wl, sl, wq, sq) in table {
        for (axial, w, s) in [("linear", wl, sl), ("quadratic", wq, sq)] {
            let r = run_toml(&newmark_toml(100.0, 1e6, n, axial, "gauss_legendre", 4, Load::Point(P)));
            assert!(
                (deflection_at(&r, L / 2.0) - w).abs() < 1.5e-5,
                "{axial} n={n}: w = {}",
                deflection_at(&r, L / 2.0)
            );
            assert!(
                (slip_at(&r, 0.0) - s).abs() < 1.5e-5,
                "{axial} n={n}: s = {}",
                slip_at(&r, 0.0)
            );
        }
    }
}
