//! Goal: an analysis is a list of stages. A stage under load control followed by a stage under
//! displacement control, starting from the converged state of the first (its loads held), ends
//! in the same equilibrium state as one displacement-controlled run to the same deflection.
//! Model: PI4 of `examples/pi4.toml` (IPE400, 800 × 100 mm EC2 slab with two bar layers,
//! elastic–plastic smeared connection, contact, co-rotational), shortened to 20 mm at mid-span.
//! Stage 1: load control to P₁ = 150 kN in 5 steps (cracking begins at about 217 kN: the beam is
//! still elastic but for the concrete in tension). Stage 2: displacement control of the slab's
//! mid-span deflection to −20 mm in 20 steps. Reference run: displacement control to −20 mm in
//! 20 steps from the unloaded beam.
//! Reference: the loading is monotonic up to a deflection well past yielding of the steel; the
//! equilibrium state at a given deflection on this rising branch is unique, so the two paths
//! must reach the same state: the total load (sum of the vertical reactions = P₁ + λ₂ of the two
//! stages, λ of the single run, the reference load being 1 N) and the nodal displacements.
//! Tolerances: 1e-6 relative for the load and 1e-6 of the largest deflection for the nodal
//! values: the Newton tolerance (residual 1e-8 relative, displacement increment 1e-10) and the
//! penetration tolerance of the contact (1e-3 mm against 20 mm) bound the difference of two
//! converged states; the measured differences are printed.

mod common;
use common::nonlinear::vertical_reaction;
use slipbeam_core::solver::control::{LoadControl, PathControl};
use slipbeam_core::solver::{analyse, analyse_stages, Flow, Stage, StageKind};
use slipbeam_core::spec::ModelSpec;
use slipbeam_core::Model;

const P1: f64 = 150.0e3;

fn pi4_to(target: f64, steps: usize) -> Model {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../python/slipbeam/examples/pi4.toml"
    ))
    .expect("examples/pi4.toml");
    let mut spec = ModelSpec::from_toml(&text).expect("valid model");
    match &mut spec.analysis {
        slipbeam_core::spec::AnalysisSpec::DisplacementControl(dc) => {
            dc.target = target;
            dc.steps = steps;
            dc.newton.stop_at_load_drop = None;
        }
        other => panic!("pi4.toml is displacement controlled, got {other:?}"),
    }
    Model::from_spec(&spec).expect("model")
}

#[test]
fn load_control_then_displacement_control_equals_one_displacement_controlled_run() {
    let model = pi4_to(-20.0, 20);
    let single = analyse(&model);
    assert!(single.stopped.is_none(), "{:?}", single.stopped);

    let mut stages = Stage::of_model(&model);
    assert_eq!(stages.len(), 1, "no constant loads in PI4");
    let first = Stage {
        kind: StageKind::Loading,
        control: PathControl::Load(LoadControl::new(P1, 5)),
        stop_at_load_drop: None,
        ..stages[0].clone()
    };
    stages.insert(0, first);
    let staged = analyse_stages(&model, stages, &mut |_| Flow::Continue);
    assert!(staged.stopped.is_none(), "{:?}", staged.stopped);
    assert!(staged.ended.contains("target displacement"), "{}", staged.ended);

    // stage 1 ends at P₁ with the beam deflected; stage 2 starts there
    let end_of_first = staged
        .steps
        .iter()
        .position(|s| s.load_factor == P1)
        .expect("a step at P₁");
    assert_eq!(end_of_first, 4, "five load steps");
    assert!((vertical_reaction(&staged, end_of_first) - P1).abs() < 1e-6 * P1);
    assert!(
        staged.steps[end_of_first + 1].load_factor < P1,
        "stage 2 multiplies the load again from 0"
    );

    let (a, b) = (single.steps.last().expect("steps"), staged.steps.last().expect("steps"));
    let (pa, pb) = (
        vertical_reaction(&single, single.steps.len() - 1),
        vertical_reaction(&staged, staged.steps.len() - 1),
    );
    assert!((pa - a.load_factor).abs() < 1e-6 * pa, "single run: reactions = λ");
    assert!(
        (pb - (P1 + b.load_factor)).abs() < 1e-6 * pb,
        "staged run: reactions = P₁ + λ₂"
    );
    let scale = a.nodes.iter().map(|n| n.v_a.abs()).fold(0.0, f64::max);
    let mut worst = 0.0_f64;
    for (na, nb) in a.nodes.iter().zip(&b.nodes) {
        for (x, y) in na.values().iter().zip(nb.values()).take(6) {
            worst = worst.max((x - y).abs());
        }
    }
    println!(
        "total load: single {pa:.3} N, staged {pb:.3} N (rel {:.2e}); largest nodal difference {worst:.2e} mm \
         of {scale:.1} mm",
        (pa - pb).abs() / pa
    );
    assert!(pa > 300.0e3, "past the elastic range: {pa}");
    assert!((pa - pb).abs() < 1e-6 * pa, "{pa} vs {pb}");
    assert!(worst < 1e-6 * scale, "{worst} mm");
}
