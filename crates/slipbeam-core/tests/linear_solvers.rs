//! Goal: the banded and the sparse LU solve the assembled systems alike, and the sparse path is
//! chosen where the band would be wide.
//! Model: every analysis example in `examples/` (PI4, CTB1, Newmark, two-span, unshored), its
//! tangent assembled at the state of its first step at 80 % of the largest load (deformed geometry, inelastic
//! materials) with virgin histories; and the PI4 tangent with a tie (a spring of the tangent's
//! own stiffness scale) coupling the first and the last equations.
//! Reference: the other factorisation (faer's sparse LU with COLAMD against LAPACK's dgbtf2
//! algorithm) and the residual ‖K x − b‖.
//! Tolerance: backward error 1e-14 (‖K x − b‖∞ / ‖K‖∞‖x‖∞; measured ≤ 1.4e-18) for both; the
//! two solutions differ by at most 10 ε κ∞(K), the forward error that round-off allows (κ∞
//! computed exactly from K⁻¹). A relative 1e-12 on the solutions themselves is not attainable
//! for these systems: κ∞ is 1e10 to 1e13 (mm and rad, stiff connectors), and the two
//! factorisations' solutions differ by 5e-13 (PI4) to 8e-9 (two-span) of ‖x‖∞, the same with a
//! symmetric diagonal scaling.

use slipbeam_core::element::shape::{TA, TB, UA, UB, VA, VB};
use slipbeam_core::model::dofs::PER_NODE;
use slipbeam_core::model::Model;
use slipbeam_core::solver::internals::{LinearSystem, Solver, Structure};
use slipbeam_core::spec::ModelSpec;

/// The state of the first step at this fraction of the largest load factor (inelastic, and
/// short of the limit point where the tangent is singular).
const FRACTION: f64 = 0.8;

const EXAMPLES: [&str; 5] = ["pi4", "ctb1", "newmark", "two_span", "unshored"];

fn example(name: &str) -> ModelSpec {
    let path = format!(
        "{}/../../python/slipbeam/examples/{name}.toml",
        env!("CARGO_MANIFEST_DIR")
    );
    ModelSpec::from_toml(&std::fs::read_to_string(&path).expect("example")).expect("valid example")
}

/// The (row, col) entries and values of the free-DOF tangent of `spec` at its step of largest
/// load, and the number of equations.
fn assembled(spec: &ModelSpec) -> (usize, Vec<(usize, usize)>, Vec<f64>) {
    let model = Model::from_spec(spec).expect("model");
    let results = slipbeam_core::solver::analyse(&model);
    let largest = results.steps.iter().map(|s| s.load_factor).fold(0.0, f64::max);
    let peak = results
        .steps
        .iter()
        .find(|s| s.load_factor >= FRACTION * largest)
        .expect("a step");
    let mut u = vec![0.0; model.n_dofs()];
    for (node, d) in peak.nodes.iter().zip(u.chunks_exact_mut(PER_NODE)) {
        (d[UA], d[VA], d[TA], d[UB], d[VB], d[TB]) =
            (node.u_a, node.v_a, node.theta_a, node.u_b, node.v_b, node.theta_b);
    }
    let mut st = Structure::new(&model, model.transform).expect("structure");
    let mut f = vec![0.0; model.n_dofs()];
    st.assemble(&u, &mut f, true).expect("assembles");
    let (entries, values): (Vec<_>, Vec<_>) = st.system.triplets().map(|(r, c, v)| ((r, c), v)).unzip();
    (st.n_equations(), entries, values)
}

/// x = K⁻¹ b by the given factorisation, with b_q = 1 + q mod 7 (every equation loaded).
fn solve(n: usize, entries: &[(usize, usize)], values: &[f64], solver: Solver) -> (Vec<f64>, Vec<f64>) {
    let mut system = LinearSystem::with_solver(n, entries, Some(solver)).expect("pattern");
    assert_eq!(system.solver(), solver);
    system.values.copy_from_slice(values);
    system.factor().expect("factorises");
    let b: Vec<f64> = (0..n).map(|q| 1.0 + (q % 7) as f64).collect();
    let mut x = b.clone();
    system.solve_in_place(&mut x).expect("solves");
    (x, b)
}

fn max_abs(v: impl Iterator<Item = f64>) -> f64 {
    v.fold(0.0, |m, x| m.max(x.abs()))
}

/// ‖K‖∞ of the entries (duplicates summed, as [`LinearSystem`] does).
fn infinity_norm(n: usize, entries: &[(usize, usize)], values: &[f64]) -> f64 {
    let mut dense = vec![0.0; n * n];
    for (&(r, c), &v) in entries.iter().zip(values) {
        dense[r * n + c] += v;
    }
    max_abs(dense.chunks_exact(n).map(|row| row.iter().map(|v| v.abs()).sum()))
}

/// κ∞(K) = ‖K‖∞ ‖K⁻¹‖∞, with K⁻¹ column by column from the sparse factorisation.
fn condition(n: usize, entries: &[(usize, usize)], values: &[f64]) -> f64 {
    let mut system = LinearSystem::with_solver(n, entries, Some(Solver::Sparse)).expect("pattern");
    system.values.copy_from_slice(values);
    system.factor().expect("factorises");
    let mut row_sums = vec![0.0; n];
    for j in 0..n {
        let mut e = vec![0.0; n];
        e[j] = 1.0;
        system.solve_in_place(&mut e).expect("solves");
        row_sums.iter_mut().zip(&e).for_each(|(s, v)| *s += v.abs());
    }
    infinity_norm(n, entries, values) * max_abs(row_sums.into_iter())
}

/// Both factorisations are backward stable to 1e-14 (‖K x − b‖∞ ≤ 1e-14 ‖K‖∞ ‖x‖∞), and their
/// solutions differ by no more than the round-off that conditioning allows, 10 ε κ∞(K).
fn agree(name: &str, n: usize, entries: &[(usize, usize)], values: &[f64]) {
    let (banded, b) = solve(n, entries, values, Solver::Banded);
    let (sparse, _) = solve(n, entries, values, Solver::Sparse);
    let k_norm = infinity_norm(n, entries, values);
    for (x, path) in [(&banded, "banded"), (&sparse, "sparse")] {
        let mut kx = b.iter().map(|v| -v).collect::<Vec<_>>();
        for (&(r, c), &v) in entries.iter().zip(values) {
            kx[r] += v * x[c];
        }
        let residual = max_abs(kx.into_iter());
        let scale = k_norm * max_abs(x.iter().copied());
        println!("{name}, {path}: backward error {:.2e}", residual / scale);
        assert!(
            residual <= 1e-14 * scale,
            "{name}, {path}: residual {residual:e} against ‖K‖‖x‖ {scale:e}"
        );
    }
    let scale = max_abs(sparse.iter().copied());
    let difference = max_abs(banded.iter().zip(&sparse).map(|(a, s)| a - s)) / scale;
    let bound = 10.0 * f64::EPSILON * condition(n, entries, values);
    println!("{name}: {n} equations, ‖x_band − x_sparse‖∞/‖x‖∞ = {difference:.2e}, 10 ε κ∞ = {bound:.2e}");
    assert!(
        difference <= bound,
        "{name}: the solutions differ by {difference:e} (bound {bound:e})"
    );
}

#[test]
fn banded_and_sparse_lu_agree_on_the_examples() {
    for name in EXAMPLES {
        let (n, entries, values) = assembled(&example(name));
        // a beam line is banded: the band LU is the automatic choice
        let system = LinearSystem::new(n, &entries).expect("pattern");
        assert_eq!(
            system.solver(),
            Solver::Banded,
            "{name}: half-bandwidth {}",
            system.bandwidth()
        );
        agree(name, n, &entries, &values);
    }
}

#[test]
fn a_tie_between_far_apart_equations_takes_the_sparse_path() {
    let (n, mut entries, mut values) = assembled(&example("pi4"));
    let k = max_abs(values.iter().copied());
    for (r, c, v) in [(0, 0, k), (n - 1, n - 1, k), (0, n - 1, -k), (n - 1, 0, -k)] {
        entries.push((r, c));
        values.push(v);
    }
    let system = LinearSystem::new(n, &entries).expect("pattern");
    assert_eq!(system.bandwidth(), n - 1);
    assert_eq!(system.solver(), Solver::Sparse, "{} nonzeros", system.nonzeros());
    // the band path still solves it (as a dense band), and both agree
    agree("pi4 with a tie", n, &entries, &values);
}
