//! Goal: an event's position is its governing point, not the leftmost point that happens to
//! change status in the step, and the span and number of the points are stated.
//! Model: PI4 of `examples/pi4.toml` (reconstructed materials; simply supported, L = 5000 mm,
//! point load at mid-span; fibre sections, smeared connectors), in 20 and in 80 steps.
//! References: (1) statics — the moment of a simply supported beam under a mid-span load is
//! largest under the load, so the bottom flange first yields at the integration point nearest
//! x = L/2, whatever the step size; (2) the definition, recomputed here from the step's own
//! tables: the governing point has the largest |strain| (yielding), tensile strain (cracking) or
//! |slip| (connectors) among the points with that status, the span runs from the first to the
//! last of them, `count` is their number; (3) symmetry of the beam and of its mesh: the span of
//! the yielded points is centred on L/2 (within 1e-6 mm).

use slipbeam_core::material::Status;
use slipbeam_core::results::{EventKind, StepResult};
use slipbeam_core::spec::ModelSpec;
use slipbeam_core::Results;

const L: f64 = 5000.0;

fn pi4(steps: usize) -> Results {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../python/slipbeam/examples/pi4.toml");
    let text = std::fs::read_to_string(path).expect("examples/pi4.toml");
    let text = text.replace("steps = 100", &format!("steps = {steps}"));
    assert!(text.contains(&format!("steps = {steps}")), "pi4.toml has `steps = 100`");
    slipbeam_core::run(&ModelSpec::from_toml(&text).expect("valid")).expect("runs")
}

/// (point, x, measure) of every fibre with `status` in the chosen layer (`steel`) at step `s`.
fn fibre_points(
    r: &Results,
    s: &StepResult,
    steel: bool,
    status: Status,
    measure: fn(f64) -> f64,
) -> Vec<(usize, f64, f64)> {
    let (field, info) = if steel {
        (&s.fibers_a, &r.fibers_a)
    } else {
        (&s.fibers_b, &r.fibers_b)
    };
    let nf = info.len();
    let mut out: Vec<(usize, f64, f64)> = Vec::new();
    for (i, (&st, &eps)) in field.status.iter().zip(&field.strain).enumerate() {
        if st == status && info[i % nf].concrete != steel {
            out.push((i / nf, s.points[i / nf].state.x, measure(eps)));
        }
    }
    out
}

/// Checks the event against the points (index, x, measure): governing x, span, and the count
/// of distinct points (two fibres of one point count once; two element-end points at one x
/// twice).
fn check(kind: EventKind, r: &Results, points: &[(usize, f64, f64)]) {
    let e = r.events().iter().find(|e| e.kind == kind).expect("the event happens");
    assert!(
        !points.is_empty(),
        "{kind:?}: no point with the status at step {}",
        e.step
    );
    let best = points.iter().fold(points[0], |b, &p| if p.2 > b.2 { p } else { b });
    assert_eq!(e.x, best.1, "{kind:?}: governing point");
    let first = points.iter().map(|p| p.1).fold(f64::INFINITY, f64::min);
    let last = points.iter().map(|p| p.1).fold(f64::NEG_INFINITY, f64::max);
    assert_eq!((e.x_start, e.x_end), (first, last), "{kind:?}: span");
    let distinct: std::collections::BTreeSet<usize> = points.iter().map(|p| p.0).collect();
    assert_eq!(e.count, Some(distinct.len()), "{kind:?}: points");
}

#[test]
fn first_yield_is_at_the_governing_point_whatever_the_step_size() {
    let mut at = Vec::new();
    for steps in [20, 80] {
        let r = pi4(steps);
        let e = r
            .events()
            .iter()
            .find(|e| e.kind == EventKind::SteelYields)
            .expect("steel yields")
            .clone();
        let s = &r.steps[e.step];
        // (2) the definition, from the step's tables
        check(
            EventKind::SteelYields,
            &r,
            &fibre_points(&r, s, true, Status::Yielded, f64::abs),
        );
        // (1) statics: the point nearest mid-span
        let nearest = s
            .points
            .iter()
            .map(|p| (p.state.x - L / 2.0).abs())
            .fold(f64::INFINITY, f64::min);
        assert!(
            (e.x - L / 2.0).abs() <= nearest + 1e-9,
            "{steps} steps: steel yields at {} mm",
            e.x
        );
        // (3) symmetry of the span
        assert!((e.x_start + e.x_end - L).abs() < 1e-6, "{e:?}");
        assert!(e.what().starts_with("steel yields at x = 2500 mm"), "{}", e.what());
        at.push(e.x);
    }
    assert_eq!(at[0], at[1], "the same point with 20 and 80 steps");
}

#[test]
fn cracking_and_connector_yield_name_their_governing_point_and_span() {
    let r = pi4(20);
    let e = r
        .events()
        .iter()
        .find(|e| e.kind == EventKind::ConcreteCracks)
        .expect("cracks")
        .clone();
    check(
        EventKind::ConcreteCracks,
        &r,
        &fibre_points(&r, &r.steps[e.step], false, Status::Cracked, |x| x),
    );
    let e = r
        .events()
        .iter()
        .find(|e| e.kind == EventKind::ConnectorsYieldInShear)
        .expect("yields")
        .clone();
    let points: Vec<(usize, f64, f64)> = r.steps[e.step]
        .connectors
        .iter()
        .enumerate()
        .filter(|(_, c)| c.state.shear_status == Status::Yielded)
        .map(|(i, c)| (i, c.state.x, c.state.slip.abs()))
        .collect();
    check(EventKind::ConnectorsYieldInShear, &r, &points);
    if e.count > Some(1) {
        assert!(e.what().contains("(largest slip; "), "{}", e.what());
    }
}
