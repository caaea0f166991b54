//! Goal: with the default contact points (`adaptive`) non-penetration holds along the interface,
//! not only at the nodes: the gap sampled at 21 points per element stays within the tolerance at
//! every stored step.
//! Model: PI4 of `examples/pi4.toml` (12 elements, contact at the nodes by choice there, the
//! paper's) with its `points` line removed, i.e. the default; and the same with `points = "nodes"`.
//! References: the Signorini conditions (penetration ≤ tolerance, contact force ≥ 0) sampled
//! between the points; the trapezoidal rule (the tributary lengths of an element's points add up
//! to its length); node contact alone penetrates between the nodes by more than the tolerance
//! (so the adaptive points are needed here, not a no-op).

use slipbeam_core::spec::ModelSpec;
use slipbeam_core::Results;

const TOLERANCE: f64 = 1e-3;

fn pi4(points: Option<&str>) -> Results {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../python/slipbeam/examples/pi4.toml"
    ))
    .expect("examples/pi4.toml");
    assert!(text.contains("points = \"nodes\"\n"), "the example sets its points");
    let text = text.replace(
        "points = \"nodes\"\n",
        &points.map_or(String::new(), |p| format!("points = \"{p}\"\n")),
    );
    slipbeam_core::run(&ModelSpec::from_toml(&text).expect("reads")).expect("builds")
}

#[test]
fn node_contact_penetrates_between_the_nodes() {
    let r = pi4(Some("nodes"));
    assert!(r.stopped.is_none(), "{:?}", r.stopped);
    let deepest = r.steps.iter().map(|s| s.max_penetration).fold(0.0, f64::max);
    println!("node contact: sampled penetration {deepest:.3e} mm");
    assert!(deepest > 10.0 * TOLERANCE, "{deepest}");
    assert!(r.notes.iter().all(|n| !n.starts_with("contact:")));
}

#[test]
fn adaptive_points_keep_the_sampled_gap_within_the_tolerance() {
    let r = pi4(None);
    assert!(r.stopped.is_none(), "{:?}", r.stopped);
    for (i, s) in r.steps.iter().enumerate() {
        assert!(
            s.max_penetration <= TOLERANCE * (1.0 + 1e-9),
            "step {i}: sampled penetration {} mm",
            s.max_penetration
        );
        assert!(
            s.contact.iter().all(|c| c.force >= 0.0),
            "step {i}: a pulling contact force"
        );
    }
    let note = r
        .notes
        .iter()
        .find(|n| n.starts_with("contact:"))
        .expect("a note on the refined elements");
    println!("{note}");
    assert!(note.contains("the analysis was run 2 times"), "{note}");
    // every element's points: at its ends, or at its 21 sample points with trapezoidal weights
    let last = r.steps.last().expect("steps");
    let mut refined = 0;
    for (e, g) in r.geometry.iter().enumerate() {
        let points: Vec<_> = last.contact.iter().filter(|c| c.element == e).collect();
        let total: f64 = points.iter().map(|c| c.weight).sum();
        assert!(
            (total - g.length).abs() <= 1e-12 * g.length,
            "element {e}: Σw = {total}"
        );
        assert!(
            points.len() == 2 || points.len() == 21,
            "element {e}: {} points",
            points.len()
        );
        if points.len() == 21 {
            refined += 1;
            for (k, c) in points.iter().enumerate() {
                let x = g.x_start + g.length * k as f64 / 20.0;
                assert!((c.x - x).abs() <= 1e-9 * g.length, "element {e}, point {k}");
            }
        }
    }
    assert!(refined > 0 && refined < r.geometry.len(), "{refined} elements refined");
}

#[test]
fn adaptive_points_change_nothing_where_node_contact_suffices() {
    // a shallow load: node contact keeps the sampled gap within the tolerance, so one run, the
    // same to the last bit as node contact
    let shallow = |points: Option<&str>| {
        let text = std::fs::read_to_string(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../../python/slipbeam/examples/pi4.toml"
        ))
        .expect("examples/pi4.toml")
        .replace("target = -50.0", "target = -1.0")
        .replace(
            "points = \"nodes\"\n",
            &points.map_or(String::new(), |p| format!("points = \"{p}\"\n")),
        );
        slipbeam_core::run(&ModelSpec::from_toml(&text).expect("reads")).expect("builds")
    };
    let (nodes, adaptive) = (shallow(Some("nodes")), shallow(None));
    let deepest = nodes.steps.iter().map(|s| s.max_penetration).fold(0.0, f64::max);
    assert!(
        deepest <= TOLERANCE,
        "the shallow case penetrates {deepest} mm between nodes"
    );
    assert_eq!(nodes.steps, adaptive.steps);
    assert_eq!(nodes.notes, adaptive.notes);
}
