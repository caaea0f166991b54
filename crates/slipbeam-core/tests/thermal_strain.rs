//! Goal: a temperature change of the whole beam strains every fibre of both layers, the slab's
//! rebars with its concrete. Model: a simply supported composite beam, L = 5000 mm, an IPE400
//! fibre section and an 800 × 100 mm slab of EC2 concrete with two layers of bars, studs smeared,
//! linear kinematics; one stage imposes α_T ΔT = 1.2e-5 × 20 K = 2.4e-4 on the steel
//! (`steel_strain`) and on the whole slab (`slab_thermal_strain`).
//! Reference (closed form): a statically determinate beam heated uniformly expands freely, so
//! every fibre is stress-free (|σ| ≤ 1e-9 MPa), nothing deflects or slips, and the roller end
//! moves by α_T ΔT L = 1.2 mm. Beside it, the same strain given to the slab's concrete only
//! (`slab_strain`) leaves its rebars in compression: the test of `test_stages.py` shows it for
//! shrinkage; here only that they are then stressed.

use slipbeam_core::spec::ModelSpec;

const ALPHA_DT: f64 = 1.2e-5 * 20.0;

fn model(imposed: &str) -> String {
    format!(
        r#"kinematics = "linear"
[beam]
spans = [5000.0]
[layers.steel]
section = {{ type = "catalogue", name = "IPE400", material = {{ type = "steel_bilinear", E = 210000.0, fy = 355.0 }} }}
[layers.concrete.section]
type = "rectangle"
width = 800.0
depth = 100.0
material = {{ type = "concrete_ec2", fcm = 38.0 }}
rebars = [
    {{ area = 628.0, from_top = 25.0, material = {{ type = "steel_bilinear", E = 200000.0, fy = 500.0 }} }},
    {{ area = 628.0, from_top = 75.0, material = {{ type = "steel_bilinear", E = 200000.0, fy = 500.0 }} }},
]
[connection]
shear = {{ type = "linear", k = 250.0 }}
uplift = {{ type = "linear", k = 1.0e6 }}
[[supports]]
x = 0.0
type = "pin"
[[supports]]
x = 5000.0
type = "roller"
[mesh]
elements_per_span = 8
[element]
# linear axial field: the quadratic one's bubbles cannot converge where nothing is stressed
# (their relative residual has no scale; see the issue note)
axial = "linear"
[[stages]]
name = "20 K warmer"
imposed = {{ steel_strain = {ALPHA_DT}, {imposed} = {ALPHA_DT} }}
"#
    )
}

fn run(text: &str) -> slipbeam_core::Results {
    let spec = ModelSpec::from_toml(text).expect("valid model");
    let r = slipbeam_core::run(&spec).expect("model builds");
    assert!(r.stopped.is_none(), "{:?}", r.stopped);
    r
}

fn largest_stress(r: &slipbeam_core::Results) -> f64 {
    let s = r.steps.last().expect("a step");
    s.fibers_a
        .stress
        .iter()
        .chain(s.fibers_b.stress.iter())
        .fold(0.0f64, |m, v| m.max(v.abs()))
}

#[test]
fn a_uniform_temperature_change_expands_the_beam_freely() {
    let r = run(&model("slab_thermal_strain"));
    let s = r.steps.last().expect("a step");
    let stress = largest_stress(&r);
    let end = s.nodes.last().expect("nodes");
    let (defl, slip) = s.nodes.iter().fold((0.0f64, 0.0f64), |(d, sl), n| {
        (d.max(n.v_a.abs()), sl.max(n.slip.abs()))
    });
    println!(
        "largest |σ| {stress:.2e} MPa, |v| {defl:.2e} mm, |s| {slip:.2e} mm, u(L) {} mm",
        end.u_a
    );
    assert!(stress < 1e-9, "a fibre is stressed: {stress} MPa");
    assert!(defl < 1e-9 && slip < 1e-9, "deflection {defl}, slip {slip}");
    assert!((end.u_a - ALPHA_DT * 5000.0).abs() < 1e-9, "u(L) = {}", end.u_a);
    // the same strain on the slab's concrete only: its rebars are restrained by it
    let concrete_only = run(&model("slab_strain"));
    assert!(
        largest_stress(&concrete_only) > 1.0,
        "{}",
        largest_stress(&concrete_only)
    );
}
