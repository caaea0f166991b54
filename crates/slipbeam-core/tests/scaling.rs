//! Issue 8, scaling: the assembled system of a beam line stays sparse and banded, and the memory
//! of its factorisation grows linearly with the number of elements (no quadratic step). Counts,
//! not wall time: nonzeros, half-bandwidth and factorisation workspace per equation.

mod common;

use common::{newmark_toml, Load};
use slipbeam_core::element::Transform;
use slipbeam_core::model::limits::MAX_ELEMENTS_PER_SPAN;
use slipbeam_core::solver::internals::Structure;
use slipbeam_core::spec::ModelSpec;
use slipbeam_core::Model;

/// (equations, nonzeros, half-bandwidth, workspace bytes) of the tangent of an n-element
/// Newmark beam (locking-free element; its bubble DOFs are condensed, not global). Above the
/// per-span limit (5 000 elements) the 5 m beam is given as two spans of 2.5 m without a support
/// between them: the same beam, nodes and equations (the load puts a node at mid-span anyway).
fn system(n: usize) -> (usize, usize, usize, usize) {
    let mut text = newmark_toml(100.0, 1e6, n, "quadratic", "gauss_lobatto", 5, Load::Point(1e5));
    if n > MAX_ELEMENTS_PER_SPAN {
        text = text.replace("spans = [5000]", "spans = [2500, 2500]").replace(
            &format!("elements_per_span = {n}"),
            &format!("elements_per_span = {}", n / 2),
        );
    }
    let spec = ModelSpec::from_toml(&text).expect("valid model");
    let model = Model::from_spec(&spec).expect("model builds");
    let mut st = Structure::new(&model, Transform::Linear).expect("system");
    let u = vec![0.0; model.n_dofs()];
    let mut f = vec![0.0; model.n_dofs()];
    st.assemble(&u, &mut f, true).expect("assembly");
    st.system.factor().expect("factorisation");
    let s = &st.system;
    (s.size(), s.nonzeros(), s.bandwidth(), s.workspace_bytes())
}

#[test]
fn the_system_stays_banded_and_its_factorisation_grows_linearly() {
    let sizes = [10, 100, 1_000, 10_000];
    let data: Vec<_> = sizes.iter().map(|&n| system(n)).collect();
    for (&n, &(eq, nnz, band, work)) in sizes.iter().zip(&data) {
        // 6 DOFs per node minus the restrained ones; each node couples with itself and its two
        // neighbours: at most 3 × 6 = 18 entries per row
        assert_eq!(eq, 6 * (n + 1) - 3, "equations of {n} elements");
        assert!(nnz <= 18 * eq, "{n} elements: {nnz} nonzeros for {eq} equations");
        // DOFs numbered node by node: a row reaches at most the next node's last DOF
        assert!(band <= 11, "{n} elements: half-bandwidth {band}");
        println!("{n:6} elements: {eq:6} equations, {nnz:7} nonzeros, band {band}, workspace {work} B");
    }
    // per equation, nonzeros and workspace do not grow from 100 to 10 000 elements
    let per = |i: usize| (data[i].1 as f64 / data[i].0 as f64, data[i].3 as f64 / data[i].0 as f64);
    let (nnz_100, work_100) = per(1);
    let (nnz_10k, work_10k) = per(3);
    assert!(
        (nnz_10k - nnz_100).abs() <= 0.01 * nnz_100,
        "nonzeros per equation {nnz_100} → {nnz_10k}"
    );
    assert!(
        work_10k <= 1.1 * work_100,
        "workspace per equation {work_100} → {work_10k} B"
    );
}
