//! Shared builders for the verification tests: the Newmark worked example of theory.md §8.4
//! (L = 5000 mm, slab 800×100 E = 30 000 MPa, steel A = 8446 mm², I = 2.313e8 mm⁴,
//! E = 210 000 MPa, h_a = 200, h_b = 50 mm).

#![allow(dead_code)]

pub mod nonlinear;

use slipbeam_core::analytical::newmark::CompositeBeam;
use slipbeam_core::spec::ModelSpec;
use slipbeam_core::Results;

pub const L: f64 = 5000.0;
pub const SLAB_I: f64 = 800.0 * 100.0 * 100.0 * 100.0 / 12.0;

/// Load case of the Newmark example.
#[derive(Clone, Copy)]
pub enum Load {
    /// Point load P [N] (downward) at mid-span on the slab.
    Point(f64),
    /// Uniform load q [N/mm] (downward) on the slab over the span.
    Uniform(f64),
}

/// The Newmark beam as a TOML model; `axial` = "linear" | "quadratic".
pub fn newmark_toml(k: f64, kv: f64, n: usize, axial: &str, rule: &str, points: usize, load: Load) -> String {
    let load = match load {
        Load::Point(p) => format!(
            "[[loads]]\ntype = \"point\"\nx = {}\nlayer = \"concrete\"\nfy = {}\n",
            L / 2.0,
            -p
        ),
        Load::Uniform(q) => format!("[[loads]]\ntype = \"uniform\"\nqy = {}\n", -q),
    };
    let layers = layers_toml(k, kv);
    format!(
        r#"title = "Newmark 1951 worked example"
[beam]
spans = [{L}]
{layers}
[[supports]]
x = 0.0
layer = "steel"
type = "pin"
[[supports]]
x = {L}
layer = "steel"
type = "roller"
{load}
[mesh]
elements_per_span = {n}
[element]
axial = "{axial}"
integration = {{ rule = "{rule}", points = {points} }}
"#
    )
}

/// The `[layers]` and `[connection]` tables of the Newmark example.
pub fn layers_toml(k: f64, kv: f64) -> String {
    format!(
        r#"[layers.steel]
h = 200.0
section = {{ type = "elastic", E = 210000.0, A = 8446.0, I = 2.313e8 }}
[layers.concrete]
h = 50.0
section = {{ type = "elastic", E = 30000.0, A = 80000.0, I = {SLAB_I} }}
[connection]
shear = {{ type = "linear", k = {k} }}
uplift = {{ type = "linear", k = {kv} }}
"#
    )
}

/// Runs a TOML model and returns its results (panics on model errors: test helper).
pub fn run_toml(text: &str) -> Results {
    let spec = ModelSpec::from_toml(text).expect("valid model");
    let r = slipbeam_core::run(&spec).expect("model builds");
    assert!(r.stopped.is_none(), "analysis stopped: {:?}", r.stopped);
    r
}

/// The closed-form beam with connection stiffness k.
pub fn newmark_beam(k: f64) -> CompositeBeam {
    CompositeBeam {
        length: L,
        ea_a: 210000.0 * 8446.0,
        ei_a: 210000.0 * 2.313e8,
        ea_b: 30000.0 * 80000.0,
        ei_b: 30000.0 * SLAB_I,
        d: 250.0,
        k,
    }
}

/// Downward deflection of the steel at node position x (the node must exist).
pub fn deflection_at(r: &Results, x: f64) -> f64 {
    let i = r.node_x.iter().position(|&n| (n - x).abs() < 1e-6).expect("node at x");
    -r.steps.last().expect("a step").nodes[i].v_a
}

/// Slip at node position x.
pub fn slip_at(r: &Results, x: f64) -> f64 {
    let i = r.node_x.iter().position(|&n| (n - x).abs() < 1e-6).expect("node at x");
    r.steps.last().expect("a step").nodes[i].slip
}

/// Relative difference.
pub fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

/// The 20 m composite cantilever of theory.md §2.5 test 6 (co-rotational, Newmark sections,
/// k_s, k_v): both layers clamped at x = 0, fixed-direction tip loads `p_slab` and `p_steel` [N]
/// (downward), `n` linear-u elements, load control in `steps`; `extra` is appended (e.g. a
/// `[contact]` table).
pub fn cantilever_toml(ks: f64, kv: f64, p_slab: f64, p_steel: f64, n: usize, steps: usize, extra: &str) -> String {
    let len = 20000.0;
    format!(
        r#"kinematics = "corotational"
[beam]
spans = [{len}]
{}
[[supports]]
x = 0.0
layer = "both"
type = "fixed"
[[loads]]
type = "point"
x = {len}
layer = "concrete"
fy = {}
[[loads]]
type = "point"
x = {len}
layer = "steel"
fy = {}
[mesh]
elements_per_span = {n}
[element]
axial = "linear"
[analysis]
type = "load_control"
steps = {steps}
{extra}"#,
        layers_toml(ks, kv),
        -p_slab,
        -p_steel
    )
}
