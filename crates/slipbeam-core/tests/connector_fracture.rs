//! Goal: connector fracture in a beam, against a hand calculation.
//!
//! Simply supported span L = 4000 mm, point load Q at mid-span on the steel, displacement
//! control. Steel: a 100 × 20 mm plate (40 fibre layers), bilinear E = 210 000, f_y = 355 MPa,
//! perfectly plastic, its axis h_a = 150 mm below the interface: N_pl = 100·20·355 = 710 kN,
//! M_pl = 100·20²·355/4 = 3.55e6 N·mm. Slab: elastic, A = 4000 mm², I = 1333 mm⁴ (2 mm thick:
//! no moment of its own), h_b = 1 mm; lever arm d = h_a + h_b = 151 mm. Two stud rows per half
//! span (x = 300, 850 | 3150, 3700), one stud each, elastic–perfectly plastic P = 23.5 kN
//! (k = 100 kN/mm), stiff bilateral uplift, fracture at s_u = 4 mm over Δs = 0.2 mm.
//!
//! Hand calculation of the peak: once both rows of a half span carry P, the slab force at
//! mid-span is F_c = 2P = 47 kN and the mid-span section holds M = F_c d + M_pl (1 − (F_c/N_pl)²)
//! (the steel plate fully plastic under its tension F_c; the slab carries no moment):
//! M = 47 000·151 + 3.55e6 (1 − (47/710)²) = 7.097e6 + 3.5344e6 = 10.631e6 N·mm, so
//! Q = 4M/L = 10 631 N. The rows are placed so that nowhere else does the plate reach M_pl
//! (M(x) − F(x) d at the rows: 0.45, 0.28 and −0.73 M_pl on the plateau), so the mid-span hinge
//! governs. The load cannot rise past it: the studs carry at most P, and the first one to reach
//! s_u breaks, the slab force falls, and so does the load.
//!
//! Which row breaks first: on the plateau the slip grows by the mid-span hinge rotation, the same
//! at every row, plus the elastic part s(x₁) − s(x₂) = ∫ (F/EA + κ d) dx between the rows, where
//! the plate carries M − P d < 0 over most of [300, 850] (from −0.55 M_pl at x₁ to
//! +0.28 M_pl at x₂): the hogging of the plate there takes slip away from the outer row, so the
//! inner rows (x = 850, 3150) slip most and break first.

use slipbeam_core::results::EventKind;
use slipbeam_core::spec::ModelSpec;

fn beam(analysis: &str, n: usize) -> String {
    format!(
        r#"kinematics = "linear"
[beam]
spans = [4000.0]
[layers.steel]
h = 150.0
section = {{ type = "rectangle", width = 100.0, depth = 20.0, layers = 40, material = {{ type = "steel_bilinear", E = 210000.0, fy = 355.0 }} }}
[layers.concrete]
h = 1.0
section = {{ type = "elastic", E = 30000.0, A = 4000.0, I = 1333.3 }}
[connection]
shear = {{ type = "elastic_plastic", k = 1.0e5, du = 23500.0 }}
uplift = {{ type = "linear", k = 1.0e5 }}
studs = {{ per_row = 1, positions = [300.0, 850.0, 3150.0, 3700.0], placement = "discrete" }}
fracture = {{ slip = 4.0, drop = 0.2 }}
[[supports]]
x = 0.0
layer = "steel"
type = "pin"
[[supports]]
x = 4000.0
layer = "steel"
type = "roller"
[[loads]]
type = "point"
x = 2000.0
layer = "steel"
fy = -1.0
[mesh]
elements_per_span = {n}
[analysis]
{analysis}
"#
    )
}

const HAND_PEAK: f64 = 10_631.0;

#[test]
fn peak_and_first_fracture_match_the_hand_calculation() {
    let a = "type = \"displacement_control\"\ncontrol = { x = 2000.0, dof = \"v\", layer = \"steel\" }\ntarget = -150.0\nsteps = 300";
    let spec = ModelSpec::from_toml(&beam(a, 32)).expect("valid");
    let r = slipbeam_core::run(&spec).expect("builds");
    let peak = r.steps.iter().map(|s| s.load_factor).fold(0.0, f64::max);
    let err = (peak - HAND_PEAK) / HAND_PEAK;
    assert!(
        err.abs() < 0.03,
        "peak {peak:.1} N vs {HAND_PEAK} N by hand ({:+.2} %)",
        100.0 * err
    );
    let fractures: Vec<_> = r
        .events()
        .into_iter()
        .filter(|e| e.kind == EventKind::ConnectorsFracture)
        .collect();
    let first = fractures.first().expect("a stud row breaks");
    assert!(
        [850.0, 3150.0].iter().any(|x| (first.x - x).abs() < 1e-6),
        "first fracture at x = {} (expected an inner row)",
        first.x
    );
    let slip = first.slip.expect("a fracture event has its slip").abs();
    assert!((4.0..4.0 + 0.2).contains(&slip), "slip {slip}");
    let err = (first.load_factor - HAND_PEAK) / HAND_PEAK;
    assert!(
        err.abs() < 0.03,
        "load at the first fracture {} vs {HAND_PEAK} ({:+.2} %)",
        first.load_factor,
        100.0 * err
    );
    eprintln!("peak {peak:.1} N ({:+.2} % of the hand value); first fracture at x = {} mm, load {:.1} N, slip {slip:.3} mm; {}", 100.0 * (peak - HAND_PEAK) / HAND_PEAK, first.x, first.load_factor, r.ended);
}

/// `fracture = true` gives s_u = 6 mm (EN 1994-1-1 §6.6.1.1), Δs = 0.6 mm, r = 0; a
/// multilinear law takes the slip of its last point; without the option no fracture; bad
/// values name their field.
#[test]
fn fracture_option_defaults_and_checks() {
    use slipbeam_core::connector::Fracture;
    use slipbeam_core::model::connection::fracture;
    let with = |f: &str, shear: &str| {
        let text = beam("type = \"load_control\"", 8)
            .replace("fracture = { slip = 4.0, drop = 0.2 }", f)
            .replace("shear = { type = \"elastic_plastic\", k = 1.0e5, du = 23500.0 }", shear);
        ModelSpec::from_toml(&text)
    };
    let ep = "shear = { type = \"elastic_plastic\", k = 1.0e5, du = 23500.0 }";
    let spec = with("fracture = true", ep).expect("valid");
    assert_eq!(
        fracture(&spec.connection),
        Some(Fracture {
            su: 6.0,
            drop: 0.1 * 6.0,
            residual: 0.0
        })
    );
    let spec = with("", ep).expect("valid");
    assert_eq!(fracture(&spec.connection), None);
    let spec = with("fracture = false", ep).expect("valid");
    assert_eq!(fracture(&spec.connection), None);
    let ml = "shear = { type = \"multilinear\", points = [[0.2, 20000.0], [8.0, 25000.0]] }";
    let spec = with("fracture = { residual = 0.1 }", ml).expect("valid");
    assert_eq!(
        fracture(&spec.connection),
        Some(Fracture {
            su: 8.0,
            drop: 0.1 * 8.0,
            residual: 0.1
        })
    );
    for (bad, field) in [
        ("fracture = { slip = -1.0 }", "connection.fracture.slip"),
        ("fracture = { drop = 0.0 }", "connection.fracture.drop"),
        ("fracture = { residual = 1.0 }", "connection.fracture.residual"),
    ] {
        let spec = with(bad, ep).expect("parses");
        let err = slipbeam_core::run(&spec).expect_err("rejected");
        assert!(format!("{err:?}").contains(field), "{bad}: {err:?}");
    }
    assert!(with("fracture = { slip = 4.0, width = 1.0 }", ep).is_err());
    assert!(with("fracture = 3", ep).is_err());
}
