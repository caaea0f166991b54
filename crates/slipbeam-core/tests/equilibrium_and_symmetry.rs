//! Goal: global statics and the structure of the stiffness matrix.
//! Model: the Newmark beam (theory.md §8.4) with a mid-span point load, a uniform load on part
//! of the span, an axial force and a moment; and a two-span beam.
//! Reference: statics (hand calculation): Σ reactions + Σ loads = 0 for forces and moments about
//! x = 0 (with the layer heights: steel axis at y = 0, slab axis at y = d).
//! Tolerance: 1e-9 relative to the total load; symmetry 1e-12 relative.

mod common;
use common::*;
use slipbeam_core::element::Transform;
use slipbeam_core::model::Model;
use slipbeam_core::solver::internals::Structure;
use slipbeam_core::spec::{DofName, LayerName, ModelSpec};
use std::collections::HashMap;

fn loaded_model() -> String {
    let base = newmark_toml(100.0, 1e5, 12, "quadratic", "gauss_lobatto", 5, Load::Point(100e3));
    base + r#"
[[loads]]
type = "uniform"
from = 1000.0
to = 3200.0
qy = -15.0
[[loads]]
type = "point"
x = 4000.0
layer = "steel"
fx = 20e3
fy = 5e3
m = 3e6
"#
}

#[test]
fn reactions_balance_the_loads() {
    let r = run_toml(&loaded_model());
    let step = r.steps.last().expect("step");
    // applied: fy = −100e3 at 2500 (slab), q = −15 over [1000, 3200], fx = 20e3 and fy = 5e3,
    // m = 3e6 at 4000 (steel)
    let (fy, fx) = (-100e3 - 15.0 * 2200.0 + 5e3, 20e3);
    let m_applied = -100e3 * 2500.0 - 15.0 * 2200.0 * 2100.0 + 5e3 * 4000.0 + 3e6;
    let (mut ry, mut rx, mut rm) = (0.0, 0.0, 0.0);
    for (res, &val) in r.restraints.iter().zip(&step.reactions) {
        let y = if res.layer == LayerName::Concrete { 250.0 } else { 0.0 };
        match res.dof {
            DofName::U => {
                rx += val;
                rm -= val * y;
            }
            DofName::V => {
                ry += val;
                rm += val * res.x;
            }
            DofName::Theta => rm += val,
        }
    }
    let total = 100e3;
    assert!((ry + fy).abs() < 1e-9 * total, "vertical: {ry} + {fy}");
    assert!((rx + fx).abs() < 1e-9 * total, "horizontal: {rx} + {fx}");
    assert!(
        (rm + m_applied).abs() < 1e-9 * total * 5000.0,
        "moment: {rm} + {m_applied}"
    );
}

#[test]
fn global_stiffness_is_symmetric() {
    let spec = ModelSpec::from_toml(&loaded_model()).expect("valid");
    let model = Model::from_spec(&spec).expect("builds");
    let mut st = Structure::new(&model, Transform::Linear).expect("structure");
    let u = vec![0.0; model.n_dofs()];
    let mut f = vec![0.0; model.n_dofs()];
    st.assemble(&u, &mut f, true).expect("assembles");
    let mut k: HashMap<(usize, usize), f64> = HashMap::new();
    for (r, c, v) in st.system.triplets() {
        *k.entry((r, c)).or_default() += v;
    }
    let kmax = k.values().fold(0.0_f64, |m, v| m.max(v.abs()));
    for (&(r, c), &v) in &k {
        let t = k.get(&(c, r)).copied().unwrap_or(0.0);
        assert!((v - t).abs() <= 1e-12 * kmax, "K[{r}][{c}] = {v} but K[{c}][{r}] = {t}");
    }
}
