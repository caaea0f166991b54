//! Goal: connector fracture in a beam, against a hand calculation.
//!
//! Span L = 4000 mm, point load Q at mid-span on the steel (the load factor is Q in N), linear
//! kinematics, 160 elements (25 mm: the stud rows and mid-span are nodes). Steel: two lumped
//! flanges of A_f = 500 mm² at y = ±10 mm (a `fibres` section), bilinear E = 210 000 MPa,
//! f_y = 355 MPa, E_h = 21 MPa (10⁻⁴ E: keeps a fully yielded section from losing all its
//! stiffness; its stress at the strains reached here is below 1 MPa). With two fibres the hinge
//! is sharp: under a tension F the section holds at most M_pl,N = (2 A_f f_y − F)·h/2 =
//! M_pl (1 − F/N_pl), N_pl = 2·500·355 = 355 kN, M_pl = 500·355·20 = 3.55e6 N·mm, reached as
//! soon as the tension flange yields. Axis h_a = 150 mm below the interface; EA = 2.1e8 N,
//! EI = 210 000·2·500·10² = 2.1e10 N·mm². Slab: elastic strip, E_c A_c = 30 000·4000 = 1.2e8 N,
//! h_b = 1 mm: lever arm d = 151 mm. Two stud rows per half span at x = 200, 1000 | 3000, 3800,
//! one stud each, elastic–perfectly plastic, k = 100 kN/mm, P = 23.5 kN, stiff bilateral uplift
//! (the slab is tied vertically only at the rows, so it carries no moment of its own), fracture
//! at s_u = 4 mm over Δs = 0.2 mm. Symmetry plane restrained: u of both layers at x = 2000, the
//! steel on rollers at both ends (a free slab on four plastic studs would float on the plateau,
//! its axial translation without stiffness).
//!
//! Hand calculation. Once both rows of a half carry P, the slab force at mid-span is F = 2P and
//! the hinge there holds M = 2P d + M_pl (1 − 2P/N_pl) = 7.097e6 + 3.55e6·0.86761 = 10.177e6,
//! Q₁ = 4M/L = 10 177 N. Elsewhere the steel stays elastic (its moment M(x) − F(x) d, M(x) =
//! Q₁x/2, at most 0.43 M_pl,N: 1.02e6 at x = 200⁻, −2.53e6 at 200⁺, 1.54e6 at 1000⁻,
//! −2.01e6 at 1000⁺, against M_pl,N(P) = 3.315e6 and M_pl,N(2P) = 3.080e6), so the load cannot
//! rise past Q₁: a plateau, on which every slip grows by the hinge rotation alike.
//!
//! Which row breaks first: between the rows the slab carries P and the steel M(x) − P d, so the
//! slip changes by ds/dx = κ h_a − P (1/E_cA_c + 1/EA) (κ = (M − P d)/EI; the slab does not bend),
//! and on the plateau |s(1000)| − |s(200)| = −∫₂₀₀¹⁰⁰⁰ (κ h_a − P c) dx with
//! ∫ (M − P d) dx = (Q₁/4)(1000² − 200²) − P d·800 = −0.3963e9 N·mm², κ h_a part −2.831 mm,
//! P c·800 = 23 500·800·1.3095e-8 = 0.246 mm: the inner rows slip 3.08 mm more than the outer
//! ones, and break first, at Q₁ (the outer rows at ≈ 0.92 mm, yielded since 0.235 mm).
//!
//! After them the slab force at mid-span is P (the outer rows alone) and the hinge holds
//! M = P d + M_pl (1 − P/N_pl) = 3.5485e6 + 3.55e6·0.93380 = 6.8635e6: a second plateau
//! Q₂ = 4M/L = 6 864 N (the steel elsewhere stays elastic: M(x) − P d = −2.86e6 at x = 200⁺
//! against M_pl,N(P) = 3.315e6), on which the hinge rotates again and every slip grows alike
//! until the outer rows reach s_u and break, at Q₂. Then the slab carries nothing, the steel is
//! bare and the hinge holds M_pl: a final plateau Q₃ = 4 M_pl/L = 3 550 N.
//!
//! Each drop is a snap-back. When a row loses its force P over Δs = 0.2 mm, the slab force F
//! between it and mid-span falls by P, the hinge capacity with it (Q by 4P(d − M_pl/N_pl)/L ≈
//! 3.31 kN), and the steel between the row and mid-span takes the lost P d as bending: were
//! the hinge to keep its rotation, the change of its elastic curvature (ΔQ x/2 + P d)/EI would
//! add h_a/EI·∫₁₀₀₀²⁰⁰⁰ (ΔQ x/2 + P d) dx + P c·1000 = 7.143e-9·(−2.485e9 + 3.549e9) + 0.31 ≈
//! 7.9 mm of slip at the inner rows, forty times the 0.2 mm the drop takes. So the hinge must
//! unload, and the deflection and the hinge rotation fall back while the slip of the breaking
//! row grows: displacement control of the deflection, control of the hinge rotation and the
//! cylindrical arc length all fail at the first increment past s_u however small (measured:
//! also with Δs = 2 mm; with Δs = 20 mm, longer than the 7.9 mm, hinge-rotation control passes
//! the onset), and so does the dissipation control (measured with Δτ = 2000 N·mm). The
//! snap-back bridge of displacement control passes each drop under control of the slip of the
//! row that breaks, which grows through it, then resumes.

use slipbeam_core::results::EventKind;
use slipbeam_core::spec::ModelSpec;

const STEEL: &str = "{ type = \"steel_bilinear\", E = 210000.0, fy = 355.0, Eh = 21.0 }";

fn beam(connection: &str, analysis: &str) -> String {
    format!(
        r#"kinematics = "linear"
[beam]
spans = [4000.0]
[layers.steel]
h = 150.0
section = {{ type = "fibres", fibres = [{{ y = -10.0, area = 500.0, material = {STEEL} }}, {{ y = 10.0, area = 500.0, material = {STEEL} }}] }}
[layers.concrete]
h = 1.0
section = {{ type = "elastic", E = 30000.0, A = 4000.0, I = 1333.3 }}
[connection]
{connection}
[[supports]]
x = 0.0
layer = "steel"
type = "roller"
[[supports]]
x = 4000.0
layer = "steel"
type = "roller"
[[supports]]
x = 2000.0
layer = "steel"
restrain = ["u"]
[[supports]]
x = 2000.0
layer = "concrete"
restrain = ["u"]
[[loads]]
type = "point"
x = 2000.0
layer = "steel"
fy = -1.0
[mesh]
elements_per_span = 160
[analysis]
{analysis}
"#
    )
}

const STUDS: &str = r#"shear = { type = "elastic_plastic", k = 1.0e5, du = 23500.0 }
uplift = { type = "linear", k = 1.0e5 }
studs = { per_row = 1, positions = [200.0, 1000.0, 3000.0, 3800.0], placement = "discrete" }
fracture = { slip = 4.0, drop = 0.2 }"#;

/// Q₁ = 4 (2 P d + M_pl (1 − 2P/N_pl)) / L.
const HAND_PEAK: f64 = 4.0 * (2.0 * 23_500.0 * 151.0 + 3.55e6 * (1.0 - 47_000.0 / 355_000.0)) / 4000.0;

/// |s(inner)| − |s(outer)| on the plateau: ∫₂₀₀¹⁰⁰⁰ (P d − M) dx h_a/EI + P c·800.
fn hand_slip_difference(q: f64) -> f64 {
    let p = 23_500.0;
    let integral = q / 4.0 * (1000.0_f64.powi(2) - 200.0_f64.powi(2)) - p * 151.0 * 800.0;
    -integral * 150.0 / 2.1e10 + p * 800.0 * (1.0 / 1.2e8 + 1.0 / 2.1e8)
}

/// Displacement control of the deflection that stops at the first snap-back (where the inner
/// rows reach s_u), for the state just before the first fracture.
const DC: &str = "type = \"displacement_control\"\ncontrol = { x = 2000.0, dof = \"v\", layer = \"steel\" }\ntarget = -150.0\nsteps = 300\nsnap_back = \"stop\"";

/// The largest |slip| of the rows at `x` over the last converged step, and ρ = √(s² + ⟨g⟩²).
fn last_slip(r: &slipbeam_core::Results, x: f64) -> (f64, f64) {
    let c = r
        .steps
        .last()
        .expect("steps")
        .connectors
        .iter()
        .find(|c| (c.state.x - x).abs() < 1e-6)
        .expect("a row")
        .state;
    (c.slip.abs(), c.slip.hypot(c.gap.max(0.0)))
}

/// The peak, the rows that reach s_u first and the lag of the others, by hand. With
/// `snap_back = "stop"` the path stops where the inner rows reach s_u (displacement control of
/// the deflection cannot pass the drop: see the module notes); the whole sequence, with the
/// bridge, is checked below.
#[test]
fn peak_and_first_rows_to_break_match_the_hand_calculation() {
    let spec = ModelSpec::from_toml(&beam(STUDS, DC)).expect("valid");
    let r = slipbeam_core::run(&spec).expect("builds");
    let peak = r.steps.iter().map(|s| s.load_factor).fold(0.0, f64::max);
    let err = (peak - HAND_PEAK) / HAND_PEAK;
    assert!(
        err.abs() < 0.03,
        "peak {peak:.1} N vs {HAND_PEAK:.1} N by hand ({:+.2} %)",
        100.0 * err
    );
    let (inner, outer) = (last_slip(&r, 1000.0).0, last_slip(&r, 200.0).0);
    assert!((3.99..4.2).contains(&inner), "the inner rows reach s_u: {inner}");
    assert!((last_slip(&r, 3000.0).0 - inner).abs() < 1e-6, "symmetric");
    let (lag, hand) = (inner - outer, hand_slip_difference(HAND_PEAK));
    assert!(
        ((lag - hand) / hand).abs() < 0.03,
        "inner − outer slip {lag:.3} mm vs {hand:.3} mm by hand"
    );
    let last = r.steps.last().expect("steps").load_factor;
    assert!(((last - HAND_PEAK) / HAND_PEAK).abs() < 0.03, "on the plateau: {last}");
    eprintln!(
        "peak {peak:.1} N vs {HAND_PEAK:.1} N ({:+.2} %); inner rows at {inner:.3} mm, outer at {outer:.3} mm: \
         lag {lag:.3} mm vs {hand:.3} mm by hand ({:+.2} %); {}",
        100.0 * err,
        100.0 * (lag - hand) / hand,
        r.ended
    );
}

/// Q₂ = 4 (P d + M_pl (1 − P/N_pl)) / L: the outer rows alone.
const HAND_SECOND: f64 = 4.0 * (23_500.0 * 151.0 + 3.55e6 * (1.0 - 23_500.0 / 355_000.0)) / 4000.0;

/// Q₃ = 4 M_pl / L: the bare steel hinge.
const HAND_BARE: f64 = 4.0 * 3.55e6 / 4000.0;

/// The whole sequence under displacement control of the deflection with the snap-back bridge
/// (`snap_back = "bridge"`, the default): each drop is passed under control of the slip of the
/// row that breaks, then displacement control resumes. Against the hand values: the peak Q₁,
/// the inner rows breaking first at ≈ Q₁, the plateau Q₂ on which the outer rows break, the
/// final plateau Q₃ of the bare steel; every drop is a snap-back of the deflection, its steps
/// bridged and marked.
#[test]
fn the_whole_fracture_sequence_matches_the_hand_calculation() {
    let analysis = "type = \"displacement_control\"\ncontrol = { x = 2000.0, dof = \"v\", layer = \"steel\" }\ntarget = -270.0\nsteps = 540";
    let spec = ModelSpec::from_toml(&beam(STUDS, analysis)).expect("valid");
    let r = slipbeam_core::run(&spec).expect("builds");
    assert!(r.ended.contains("target displacement"), "{}", r.ended);
    let within = |what: &str, model: f64, hand: f64| {
        let err = (model - hand) / hand;
        eprintln!("{what}: {model:.1} N vs {hand:.1} N by hand ({:+.2} %)", 100.0 * err);
        assert!(
            err.abs() < 0.03,
            "{what}: {model:.1} N vs {hand:.1} N by hand ({:+.2} %)",
            100.0 * err
        );
    };
    let peak = r.steps.iter().map(|s| s.load_factor).fold(0.0, f64::max);
    within("peak Q1", peak, HAND_PEAK);
    let events: Vec<_> = r
        .events()
        .iter()
        .filter(|e| e.kind == EventKind::ConnectorsFracture)
        .collect();
    let xs: Vec<f64> = events.iter().map(|e| e.x).collect();
    assert_eq!(
        xs,
        [1000.0, 3000.0, 200.0, 3800.0],
        "inner rows first, then the outer: {events:?}"
    );
    let (inner, outer) = (&events[0], &events[2]);
    assert_eq!(events[1].step, inner.step, "the inner rows break together");
    assert_eq!(events[3].step, outer.step, "the outer rows break together");
    within("inner rows break at", inner.load_factor, HAND_PEAK);
    within("outer rows break at", outer.load_factor, HAND_SECOND);
    // the plateau between the drops: the highest load after the inner drop, before the outer
    let between = r.steps[inner.step..outer.step]
        .iter()
        .skip_while(|s| s.bridge)
        .map(|s| s.load_factor)
        .fold(0.0, f64::max);
    within("plateau Q2", between, HAND_SECOND);
    let last = r.steps.last().expect("steps");
    within("final plateau Q3", last.load_factor, HAND_BARE);
    for c in &last.connectors {
        assert_eq!(
            c.state.shear_status,
            slipbeam_core::material::Status::Fractured,
            "{c:?}"
        );
        assert!(
            c.state.shear.abs() < 1e-6 * 23_500.0,
            "a broken row holds nothing: {c:?}"
        );
    }
    // each drop is a snap-back of the deflection, bridged: its steps are marked as such
    for e in [inner, outer] {
        let drop = &r.steps[e.step];
        assert!(drop.bridge && drop.snap_back, "step {}: {drop:?}", e.step);
    }
    let bridges = r
        .notes
        .iter()
        .filter(|n| n.contains("slip of the breaking connector"))
        .count();
    assert_eq!(bridges, 2, "{:#?}", r.notes);
}

/// The coupled model breaks on ρ = √(s² + ⟨g⟩²): with stiff uplift springs the gap is tiny, so a
/// coupled beam (k_s = 100 kN/mm, D_u = 23.5 kN, k_v = 1e5 N/mm, V_u = 1e6 N: the shear
/// strength governs) is in pure shear and follows the uncoupled one: the same peak within
/// 0.5 %, and its path stops where ρ at the inner rows reaches s_u (to the resolution of its
/// steps: measured 3.987 mm after an increment of 0.033 mm), as |s| does uncoupled.
#[test]
fn coupled_model_reaches_fracture_on_its_combined_measure_like_the_uncoupled_in_pure_shear() {
    let coupled = r#"model = "coupled"
shear = { type = "elastic_plastic", k = 1.0e5, du = 23500.0 }
uplift = { type = "tension_plastic", k = 1.0e5, vu = 1.0e6 }
studs = { per_row = 1, positions = [200.0, 1000.0, 3000.0, 3800.0], placement = "discrete" }
fracture = { slip = 4.0, drop = 0.2 }"#;
    let run = |connection: &str| {
        let spec = ModelSpec::from_toml(&beam(connection, DC)).expect("valid");
        slipbeam_core::run(&spec).expect("builds")
    };
    let (u, c) = (run(STUDS), run(coupled));
    let peak = |r: &slipbeam_core::Results| r.steps.iter().map(|s| s.load_factor).fold(0.0, f64::max);
    assert!(
        ((peak(&c) - peak(&u)) / peak(&u)).abs() < 5e-3,
        "{} vs {}",
        peak(&c),
        peak(&u)
    );
    let (s, rho) = last_slip(&c, 1000.0);
    // the path stops at s_u = 4 mm to the resolution of its steps: the last converged ρ is
    // below it, and one more increment like the last would have passed it
    let before = {
        let mut shorter = c.clone();
        shorter.steps.pop();
        last_slip(&shorter, 1000.0).1
    };
    assert!(
        rho < 4.2 && rho + (rho - before) >= 4.0,
        "ρ = {rho} after {before} (|s| = {s})"
    );
    assert!(
        (last_slip(&u, 1000.0).0 - rho).abs() < 0.02,
        "{} vs {rho}",
        last_slip(&u, 1000.0).0
    );
}

/// Smeared connection (a connector at every integration point, studs every 400 mm, long drop
/// Δs = 4 mm to r = 0.5 so that displacement control follows the progressive fracture): the
/// events group the points that break at one step into contiguous zones, each with its first and
/// last position and its count; every fractured point is in exactly one event, at the step where
/// it first reports `fractured`.
#[test]
fn smeared_fracture_events_are_zones_per_step() {
    let smeared = r#"shear = { type = "elastic_plastic", k = 1.0e5, du = 23500.0 }
uplift = { type = "linear", k = 1.0e5 }
studs = { per_row = 1, spacing = 400.0, placement = "smeared" }
fracture = { slip = 4.0, drop = 4.0, residual = 0.5 }"#;
    let analysis = "type = \"displacement_control\"\ncontrol = { x = 2000.0, dof = \"v\", layer = \"steel\" }\ntarget = -100.0\nsteps = 200";
    let text = beam(smeared, analysis).replace("elements_per_span = 160", "elements_per_span = 40");
    let spec = ModelSpec::from_toml(&text).expect("valid");
    let r = slipbeam_core::run(&spec).expect("builds");
    assert!(r.smeared_connection());
    let events: Vec<_> = r
        .events()
        .iter()
        .filter(|e| e.kind == EventKind::ConnectorsFracture)
        .collect();
    let last = r.steps.last().expect("steps");
    let broken = last
        .connectors
        .iter()
        .filter(|c| c.state.shear_status == slipbeam_core::material::Status::Fractured)
        .count();
    assert!(broken > 10, "progressive fracture: {broken} points");
    assert!(events.len() < broken, "{} events for {broken} points", events.len());
    assert_eq!(events.iter().map(|e| e.count.expect("count")).sum::<usize>(), broken);
    for e in &events {
        let (start, end) = (e.x_start, e.x_end);
        assert!(start <= e.x && e.x <= end, "{e:?}");
        // every point of the zone breaks at this step, and none broke before
        let broken = |s: usize| {
            r.steps[s]
                .connectors
                .iter()
                .filter(|c| c.state.x >= start && c.state.x <= end)
                .map(|c| c.state.shear_status == slipbeam_core::material::Status::Fractured)
                .collect::<Vec<_>>()
        };
        assert!(broken(e.step).iter().all(|&b| b), "{e:?}");
        assert!(broken(e.step - 1).iter().all(|&b| !b), "{e:?}");
        assert!(e.what().contains("connectors fracture at x = "), "{}", e.what());
    }
}

/// `fracture = {}` gives s_u = 6 mm (EN 1994-1-1 §6.6.1.1), Δs = 0.6 mm, r = 0; a
/// multilinear law takes the slip of its last point; without the option no fracture; bad
/// values name their field.
#[test]
fn fracture_option_defaults_and_checks() {
    use slipbeam_core::connector::Fracture;
    use slipbeam_core::model::connection::fracture;
    let with = |f: &str, shear: &str| {
        let text = beam(STUDS, "type = \"load_control\"")
            .replace("fracture = { slip = 4.0, drop = 0.2 }", f)
            .replace("shear = { type = \"elastic_plastic\", k = 1.0e5, du = 23500.0 }", shear);
        ModelSpec::from_toml(&text)
    };
    let ep = "shear = { type = \"elastic_plastic\", k = 1.0e5, du = 23500.0 }";
    let spec = with("fracture = {}", ep).expect("valid");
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
    assert!(with("fracture = true", ep).is_err(), "a table, not a switch");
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
