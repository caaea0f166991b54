//! Shared builders of the nonlinear tests: a simply supported beam with a mid-span reference
//! load of 1 N (so the load factor is the load in N), and the fibre sections used by the element
//! tests (IPE400 bilinear steel; 800 × 100 EC2 slab with one bar layer pair).

use slipbeam_core::element::TwoLayerElement;
use slipbeam_core::material::{Bilinear, ConcreteEc2, Status, UniaxialLaw};
use slipbeam_core::section::builders::{catalogue, i_section, rectangle};
use slipbeam_core::section::{Fiber, FiberSection, Section};
use slipbeam_core::spec::ModelSpec;
use slipbeam_core::Results;

/// Simply supported span of 5000 mm, pin and roller on the steel, 1 N downward at mid-span on the
/// slab, `n` elements, small-displacement kinematics (the references are small-displacement
/// theory); `analysis` is the body of the `[analysis]` table.
pub fn simply_supported(steel: &str, slab: &str, connection: &str, analysis: &str, n: usize) -> String {
    format!(
        r#"kinematics = "linear"
[beam]
spans = [5000.0]
[layers.steel]
section = {steel}
[layers.concrete]
{slab}
[connection]
{connection}
[[supports]]
x = 0.0
type = "pin"
[[supports]]
x = 5000.0
type = "roller"
[[loads]]
type = "point"
x = 2500.0
fy = -1.0
[mesh]
elements_per_span = {n}
[analysis]
{analysis}
"#
    )
}

/// Displacement control of the mid-span slab deflection.
pub fn disp_control(target: f64, steps: usize) -> String {
    format!(
        "type = \"displacement_control\"\ncontrol = {{ x = 2500.0, dof = \"v\" }}\ntarget = {target}\nsteps = {steps}"
    )
}

/// Runs a model that may stop early (panics only on model errors: test helper).
pub fn run_any(text: &str) -> Results {
    let spec = ModelSpec::from_toml(text).expect("valid model");
    slipbeam_core::run(&spec).expect("model builds")
}

/// Largest load factor reached.
pub fn peak(r: &Results) -> f64 {
    r.steps.iter().map(|s| s.load_factor).fold(0.0, f64::max)
}

/// Sum of the vertical (v) reactions of step `s` [N], positive upward.
pub fn vertical_reaction(r: &Results, s: usize) -> f64 {
    r.restraints
        .iter()
        .zip(&r.steps[s].reactions)
        .filter(|(d, _)| d.dof == slipbeam_core::spec::DofName::V)
        .map(|(_, v)| v)
        .sum()
}

/// IPE400 (bilinear f_y = 240, E_h = 0.005 E) and an 800 × 100 slab (EC2 f_cm = 35, 10 layers)
/// with a 628 mm² bar layer 25 mm above and below its axis.
pub fn fibre_sections() -> (Section, Section) {
    let d = catalogue("IPE400").expect("IPE400");
    let steel = FiberSection::new(
        i_section(d.dims(), 4, 16, 0),
        vec![UniaxialLaw::Bilinear(Bilinear {
            e: 210000.0,
            fy: 240.0,
            eh: 1050.0,
        })],
    );
    let mut fibers = rectangle(800.0, 100.0, 10, 0);
    fibers.push(Fiber {
        y: 25.0,
        area: 628.0,
        law: 1,
    });
    fibers.push(Fiber {
        y: -25.0,
        area: 628.0,
        law: 1,
    });
    let slab = FiberSection::new(
        fibers,
        vec![
            UniaxialLaw::Concrete(ConcreteEc2::from_fcm(35.0)),
            UniaxialLaw::Bilinear(Bilinear {
                e: 200000.0,
                fy: 500.0,
                eh: 2000.0,
            }),
        ],
    );
    (Section::Fiber(steel), Section::Fiber(slab))
}

/// Asserts that an element's state is really beyond the elastic range: some steel fibre yielded,
/// some concrete fibre cracked, some connector yielded in shear.
pub fn assert_really_nonlinear(el: &TwoLayerElement) {
    let worst = |s: &[Section]| {
        s.iter()
            .map(|s| {
                if let Section::Fiber(f) = s {
                    f.worst_status()
                } else {
                    Status::Elastic
                }
            })
            .max()
    };
    let (a, b) = el.sections();
    assert!(worst(a) >= Some(Status::Yielded), "steel never yielded");
    assert!(worst(b) >= Some(Status::Cracked), "slab never cracked");
    assert!(
        el.connectors()
            .iter()
            .any(|c| c.connector.status().0 == Status::Yielded),
        "connectors elastic"
    );
}
