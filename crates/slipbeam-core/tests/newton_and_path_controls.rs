//! Goal: the solver's contract — quadratic convergence of Newton with the consistent tangent,
//! path controls through a load maximum, step cutting with exact reverts.
//! Models: simply supported L = 5000 mm, mid-span load, 16 elements:
//! * composite IPE400 + slab (EC2 f_cm = 38 MPa), bilinear steel with hardening, Ollgaard
//!   connectors (smooth laws) — quadratic convergence;
//! * IPE300 alone with a softening multilinear steel (f_y = 235 MPa at ε_y, down to 0.5 f_y at
//!   40 ε_y): the load peaks and falls. Reference for the peak: the stress never exceeds that of
//!   elastic–perfectly plastic steel, so the peak cannot exceed the elastic–plastic collapse load
//!   computed on the same mesh, and it must be close to it (the softening starts at yield).
//!

mod common;
use common::nonlinear::{disp_control, run_any, simply_supported, vertical_reaction};
use slipbeam_core::spec::ModelSpec;
use slipbeam_core::Results;

const L: f64 = 5000.0;

fn run(text: &str) -> Results {
    run_any(text)
}

fn beam(steel: &str, slab: &str, connection: &str, analysis: &str) -> String {
    simply_supported(steel, slab, connection, analysis, 16)
}

const NEGLIGIBLE_SLAB: &str = "h = 50.0\nsection = { type = \"elastic\", E = 1.0, A = 1000.0, I = 1.0e6 }";
const WEAK_CONNECTION: &str = "shear = { type = \"linear\", k = 1.0e-3 }\nuplift = { type = \"linear\", k = 1.0e3 }";
const SOFTENING_STEEL: &str = r#"{ type = "catalogue", name = "IPE300", material = { type = "multilinear", points = [[0.00111905, 235.0], [0.0447619, 117.5]] } }"#;

#[test]
fn newton_converges_quadratically_in_the_nonlinear_range() {
    let steel = r#"{ type = "catalogue", name = "IPE400", material = { type = "steel_bilinear", E = 210000.0, fy = 240.0, Eh = 1050.0 } }"#;
    let slab = r#"section = { type = "rectangle", width = 800.0, depth = 100.0, material = { type = "concrete_ec2", fcm = 38.0 } }"#;
    let conn = "shear = { type = \"ollgaard\", du = 255.0 }\nuplift = { type = \"linear\", k = 1.0e5 }";
    let r = run(&beam(steel, slab, conn, &disp_control(-40.0, 20)));
    assert!(r.stopped.is_none(), "{:?}", r.stopped);
    let floor = 1e-9;
    let quadratic = |res: &[f64]| {
        let pairs: Vec<bool> = res
            .windows(2)
            .filter(|w| w[1] > floor)
            .map(|w| w[1] <= 1.0 * w[0] * w[0])
            .collect();
        pairs.windows(2).any(|p| p[0] && p[1])
    };
    let hits: Vec<&Vec<f64>> = r
        .steps
        .iter()
        .map(|s| &s.newton.residuals)
        .filter(|res| quadratic(res))
        .collect();
    for s in r.steps.iter().step_by(4) {
        let res: Vec<String> = s.newton.residuals.iter().map(|v| format!("{v:.2e}")).collect();
        println!("λ = {:10.1} N: residuals {}", s.load_factor, res.join(" "));
    }
    assert!(!hits.is_empty(), "no step shows two consecutive quadratic iterations");
    // and the nonlinear range was really entered: the secant stiffness fell below 60 % of the initial
    let k0 = r.steps[0].load_factor / (40.0 / 20.0);
    let ks = r.steps.last().map(|s| s.load_factor).unwrap_or(0.0) / 40.0;
    assert!(ks < 0.6 * k0, "still elastic: {ks} vs {k0}");
}

fn softening(analysis: &str) -> Results {
    run(&beam(SOFTENING_STEEL, NEGLIGIBLE_SLAB, WEAK_CONNECTION, analysis))
}

fn peak_and_end(r: &Results) -> (f64, f64) {
    let peak = r.steps.iter().map(|s| s.load_factor).fold(0.0, f64::max);
    (peak, r.steps.last().map(|s| s.load_factor).unwrap_or(0.0))
}

#[test]
fn displacement_control_and_arc_length_pass_the_peak_where_load_control_fails() {
    let epp =
        r#"{ type = "catalogue", name = "IPE300", material = { type = "steel_bilinear", E = 210000.0, fy = 235.0 } }"#;
    let (upper, _) = peak_and_end(&run(&beam(
        epp,
        NEGLIGIBLE_SLAB,
        WEAK_CONNECTION,
        &disp_control(-120.0, 60),
    )));
    let d = softening(&disp_control(-120.0, 60));
    assert!(d.stopped.is_none(), "displacement control: {:?}", d.stopped);
    let (peak_d, end_d) = peak_and_end(&d);
    println!(
        "displacement control: peak {peak_d:.0} N, end {end_d:.0} N ({})",
        d.ended
    );
    assert!(
        peak_d < upper && peak_d > 0.9 * upper,
        "peak {peak_d} vs the elastic–plastic collapse load {upper}"
    );
    assert!(
        end_d < 0.9 * peak_d,
        "no softening branch traced: end {end_d} vs peak {peak_d}"
    );

    let a = softening(
        "type = \"arc_length\"\ninitial_load_factor = 20000.0\nmax_steps = 400\ncontrol = { x = 2500.0, dof = \"v\" }\ntarget_displacement = -120.0",
    );
    assert!(a.stopped.is_none(), "arc length: {:?}", a.stopped);
    let (peak_a, end_a) = peak_and_end(&a);
    println!(
        "arc length: peak {peak_a:.0} N, end {end_a:.0} N after {} steps ({})",
        a.steps.len(),
        a.ended
    );
    assert!(
        (peak_a / peak_d - 1.0).abs() < 0.01,
        "arc-length peak {peak_a} vs {peak_d}"
    );
    assert!(end_a < 0.9 * peak_a);

    // load control to 1.2 × the peak must stop at the peak with a clear reason
    let l = softening(&format!(
        "type = \"load_control\"\ntarget = {}\nsteps = 24",
        1.2 * peak_d
    ));
    let reason = l.stopped.as_ref().map(|e| e.to_string()).unwrap_or_default();
    println!("load control: {reason}");
    assert!(
        reason.contains("did not converge") || reason.contains("singular"),
        "{reason}"
    );
    assert!(reason.contains("of its nominal size"), "{reason}");
    let (peak_l, _) = peak_and_end(&l);
    assert!(
        peak_l <= peak_d * 1.001 && peak_l > 0.9 * peak_d,
        "converged part kept up to {peak_l}"
    );
}

#[test]
fn load_drop_stop_condition() {
    let spec = disp_control(-120.0, 60) + "\nnewton = { stop_at_load_drop = 0.1 }";
    let r = softening(&spec);
    let (peak, end) = peak_and_end(&r);
    assert!(r.stopped.is_none() && r.ended.contains("fell"), "{}", r.ended);
    assert!(
        end < 0.9 * peak && end > 0.8 * peak,
        "stopped at {end} for a peak {peak}"
    );
}

/// One load step to 98 % of the (hardening-free) collapse load with only 3 iterations allowed:
/// the increment fails at full size, is cut, and the analysis completes.
#[test]
fn failed_increments_are_cut_and_the_analysis_continues() {
    let steel = r#"{ type = "catalogue", name = "IPE300", material = { type = "steel_bilinear", E = 210000.0, fy = 235.0, Eh = 2100.0 } }"#;
    let target = 0.98 * 4.0 * 628.4e3 * 235.0 / L;
    let r = run(&beam(
        steel,
        NEGLIGIBLE_SLAB,
        WEAK_CONNECTION,
        &format!("type = \"load_control\"\ntarget = {target}\nsteps = 1\nnewton = {{ max_iterations = 3 }}"),
    ));
    assert!(r.stopped.is_none(), "{:?}", r.stopped);
    let cuts: u32 = r.steps.iter().map(|s| s.newton.cuts).sum();
    println!(
        "steps {}, cuts {cuts}, λ {:?}",
        r.steps.len(),
        r.steps.iter().map(|s| s.load_factor).collect::<Vec<_>>()
    );
    assert!(cuts > 0 && r.steps.len() > 2, "no cut happened");
    assert!((r.steps.last().map(|s| s.load_factor).unwrap_or(0.0) / target - 1.0).abs() < 1e-12);
}

/// Revert restores every element (fibre histories, connector histories, bubble DOFs) bit for
/// bit: commit a plastic state, evaluate a very different trial state, revert, compare; then
/// the internal forces at the committed displacements are the same as before the excursion.
#[test]
fn revert_restores_the_committed_state_exactly() {
    use slipbeam_core::element::Transform;
    use slipbeam_core::solver::internals::Structure;
    let steel = r#"{ type = "catalogue", name = "IPE400", material = { type = "steel_bilinear", E = 210000.0, fy = 240.0, Eh = 1050.0 } }"#;
    // the displacement field below is arbitrary, not an equilibrium: with the long regularised
    // softening branches of the crack band the bubble's internal Newton does not converge at it,
    // so the slab keeps the law's own (short) softening here
    let slab = r#"section = { type = "rectangle", width = 800.0, depth = 100.0, material = { type = "concrete_ec2", fcm = 38.0, regularisation = "none" } }"#;
    let conn =
        "shear = { type = \"ollgaard\", du = 255.0 }\nuplift = { type = \"tension_plastic\", k = 125.0, vu = 300.0 }";
    let spec = ModelSpec::from_toml(&beam(steel, slab, conn, &disp_control(-40.0, 20))).expect("valid");
    let model = slipbeam_core::Model::from_spec(&spec).expect("builds");
    let mut st = Structure::new(&model, Transform::Linear).expect("structure");
    let n = model.n_dofs();
    // a plastic state: a deflected shape with slip (rotations and axial displacements)
    let u1: Vec<f64> = (0..n)
        .map(|d| ((d as f64) * 0.37).sin() * if d % 3 == 2 { 2e-3 } else { 0.5 })
        .collect();
    let mut f1 = vec![0.0; n];
    st.assemble(&u1, &mut f1, true).expect("assembles");
    st.commit();
    let snapshot = st.elements.clone();
    // the internal forces at u1 evaluated from the committed state, before any excursion
    st.assemble(&u1, &mut f1, true).expect("assembles");
    st.revert();
    let u2: Vec<f64> = u1.iter().map(|v| -1.5 * v).collect();
    let mut f2 = vec![0.0; n];
    st.assemble(&u2, &mut f2, true).expect("assembles");
    assert!(
        st.elements != snapshot,
        "the trial evaluation must change the trial state"
    );
    st.revert();
    assert!(
        st.elements == snapshot,
        "revert must restore the committed state bit for bit"
    );
    let mut f3 = vec![0.0; n];
    st.assemble(&u1, &mut f3, true).expect("assembles");
    assert_eq!(f1, f3);
}

/// PI4 (`examples/pi4.toml`, reconstructed inputs) on 48 locking-free elements in 400 steps to
/// 50 mm: the slab crushes over one integration point and the path snaps back (the mid-span
/// deflection has to fall back), so plain displacement control stops. The bridge (indirect
/// control of the softening hinge's rotation) passes it. References: the same steps as the
/// stopped run up to the snap-back (bit for bit), vertical equilibrium of every state
/// (reactions = applied load), a deflection that falls back inside a bridge (no displacement-
/// controlled increment can produce that), and the target reached.
#[test]
fn displacement_control_bridges_a_local_snap_back() {
    let text = include_str!("../../../python/slipbeam/examples/pi4.toml")
        .replace("elements_per_span = 12", "elements_per_span = 48")
        .replace("axial = \"linear\"", "axial = \"quadratic\"")
        .replace("steps = 100", "steps = 400");
    let stop = run(&text.replace("steps = 400", "steps = 400\nsnap_back = \"stop\""));
    assert!(
        stop.stopped.is_some(),
        "plain displacement control passed the snap-back"
    );
    let bridged = run(&text);
    assert!(bridged.stopped.is_none(), "{:?}", bridged.stopped);
    let bridges: Vec<&String> = bridged.notes.iter().filter(|n| n.contains("snap-back")).collect();
    assert!(!bridges.is_empty(), "no bridge reported: {:?}", bridged.notes);
    let n = stop.steps.len();
    for (a, b) in stop.steps.iter().zip(&bridged.steps[..n]) {
        assert_eq!(a.load_factor, b.load_factor);
    }
    let mid = bridged
        .node_x
        .iter()
        .position(|&x| x == 2500.0)
        .expect("a node at mid-span");
    let w: Vec<f64> = bridged.steps.iter().map(|s| -s.nodes[mid].v_b).collect();
    assert!((w[w.len() - 1] - 50.0).abs() < 1e-9, "ended at {} mm", w[w.len() - 1]);
    assert!(
        w[n..].windows(2).any(|p| p[1] < p[0]),
        "the deflection never fell back: no snap-back was bridged"
    );
    // the bridged steps are marked, and only they: none before the snap-back, and every step
    // whose deflection fell back (which no displacement-controlled increment can give) is one
    assert!(
        bridged.steps[..n].iter().all(|s| !s.bridge),
        "a step before the snap-back is marked"
    );
    assert!(bridged.steps.iter().any(|s| s.bridge), "no bridged step is marked");
    for k in 1..w.len() {
        if w[k] < w[k - 1] {
            assert!(
                bridged.steps[k].bridge,
                "step {k} fell back but is not marked as bridged"
            );
        }
    }
    assert!(
        !bridged.steps.last().expect("steps").bridge,
        "the run ends under displacement control"
    );
    for (k, s) in bridged.steps.iter().enumerate() {
        let vertical = vertical_reaction(&bridged, k);
        assert!(
            (vertical / s.load_factor - 1.0).abs() < 1e-6,
            "{vertical} vs {}",
            s.load_factor
        );
    }
}
