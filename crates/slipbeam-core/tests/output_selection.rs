//! Goal: `[output]` stores the field tables asked for at the steps asked for, and nothing else
//! changes: the path, the nodal values, the reactions and the events are those of the run that
//! stores everything, and the steps that keep their tables hold exactly its numbers.
//! Models: `examples/pi4.toml` (fibres, smeared connectors, contact; cracking, steel and
//! connector yielding) and `examples/unshored.toml` (two construction stages).
//! Reference: the same model with the default output (every table at every step); the rule of
//! `OutputSpec` (stride from each stage's first step, each stage's last step and peak, every
//! event step).
//! Tolerance: none — the same arithmetic, compared bit for bit.

use slipbeam_core::spec::{FieldTable, ModelSpec};
use slipbeam_core::Results;

fn example(name: &str) -> String {
    std::fs::read_to_string(format!(
        "{}/../../python/slipbeam/examples/{name}",
        env!("CARGO_MANIFEST_DIR")
    ))
    .expect("example")
}

fn run(text: &str) -> Results {
    slipbeam_core::run(&ModelSpec::from_toml(text).expect("valid")).expect("runs")
}

/// The steps the rule of `[output]` keeps, from the complete run `full`.
fn expected_field_steps(full: &Results, every: usize) -> Vec<usize> {
    let mut keep = vec![false; full.steps.len()];
    for stage in &full.stages {
        let range = stage.steps.clone();
        for k in range.clone() {
            keep[k] |= (k - range.start) % every == 0;
        }
        if let Some(last) = range.clone().last() {
            keep[last] = true;
        }
        let peak = range.clone().reduce(|p, k| {
            if full.steps[k].load_factor > full.steps[p].load_factor {
                k
            } else {
                p
            }
        });
        if let Some(p) = peak {
            keep[p] = true;
        }
    }
    for e in full.events() {
        keep[e.step] = true;
    }
    (0..keep.len()).filter(|&k| keep[k]).collect()
}

fn same_path(full: &Results, thin: &Results) {
    assert_eq!(full.steps.len(), thin.steps.len());
    assert_eq!(full.events(), thin.events());
    assert_eq!(full.ended, thin.ended);
    assert_eq!(full.stages, thin.stages);
    for (a, b) in full.steps.iter().zip(&thin.steps) {
        assert_eq!(a.load_factor.to_bits(), b.load_factor.to_bits());
        assert_eq!(a.nodes, b.nodes);
        assert_eq!(a.reactions, b.reactions);
        assert_eq!(a.bubbles, b.bubbles);
        assert_eq!(a.newton, b.newton);
        assert_eq!(a.max_penetration.to_bits(), b.max_penetration.to_bits());
    }
}

#[test]
fn a_stride_keeps_the_asked_tables_at_its_steps_the_peak_the_events_and_the_end() {
    let text = example("pi4.toml");
    let full = run(&text);
    assert!(
        full.steps.iter().all(|s| s.fields),
        "the default stores every step's tables"
    );
    let thin = run(&format!(
        "{text}\n[output]\nfields = [\"points\", \"fibers\"]\nevery = 7\n"
    ));
    same_path(&full, &thin);
    let positions: Vec<(usize, f64)> = full.steps[0].points.iter().map(|p| (p.element, p.state.x)).collect();
    assert_eq!(
        thin.point_positions, positions,
        "the rows of the point tables, stored or not"
    );
    let expected = expected_field_steps(&full, 7);
    assert_eq!(thin.field_steps(), expected);
    // far fewer than all, but the events of PI4 are there (cracking, steel and connector
    // yielding, at steps off the stride)
    assert!(full.events().len() >= 3, "{:?}", full.events());
    assert!(full.events().iter().any(|e| e.step % 7 != 0));
    assert!(expected.len() < full.steps.len() / 3, "{expected:?}");
    for (k, (a, b)) in full.steps.iter().zip(&thin.steps).enumerate() {
        assert!(
            b.connectors.is_empty() && b.contact.is_empty(),
            "step {k}: tables not asked for"
        );
        if b.fields {
            assert_eq!(a.points, b.points, "step {k}");
            assert_eq!(a.fibers_a, b.fibers_a, "step {k}");
            assert_eq!(a.fibers_b, b.fibers_b, "step {k}");
        } else {
            assert!(b.points.is_empty() && b.fibers_a.status.is_empty() && b.fibers_b.status.is_empty());
        }
    }
    // no table at all: every step still has its nodal values
    let none = run(&format!("{text}\n[output]\nfields = []\n"));
    same_path(&full, &none);
    assert!(none
        .steps
        .iter()
        .all(|s| s.points.is_empty() && s.fibers_b.status.is_empty()));
}

#[test]
fn every_stage_keeps_its_first_and_last_steps() {
    let text = example("unshored.toml");
    let full = run(&text);
    assert_eq!(full.stages.len(), 2);
    let thin = run(&format!(
        "{text}\n[output]\nevery = 1000\nfields = [\"connectors\", \"contact\"]\n"
    ));
    same_path(&full, &thin);
    assert_eq!(thin.field_steps(), expected_field_steps(&full, 1000));
    for stage in &thin.stages {
        let (first, last) = (stage.steps.start, stage.steps.end - 1);
        assert!(thin.steps[first].fields && thin.steps[last].fields, "{}", stage.name);
        assert_eq!(thin.steps[last].connectors, full.steps[last].connectors);
        assert_eq!(thin.steps[last].contact, full.steps[last].contact);
        assert!(thin.steps[last].points.is_empty());
    }
    assert!(FieldTable::ALL.len() == 4);
}

#[test]
fn bad_output_requests_name_the_field() {
    let text = example("pi4.toml");
    for (output, path, words) in [
        ("every = 0", "output.every", "between 1 and"),
        ("fields = [\"points\", \"points\"]", "output.fields[1]", "twice"),
    ] {
        let spec = ModelSpec::from_toml(&format!("{text}\n[output]\n{output}\n")).expect("parses");
        let err = slipbeam_core::run(&spec).expect_err("refused").to_string();
        assert!(err.contains(path) && err.contains(words), "{output}: {err}");
    }
    let unknown = ModelSpec::from_toml(&format!("{text}\n[output]\nfields = [\"stresses\"]\n"));
    let err = unknown.expect_err("refused").to_string();
    assert!(err.contains("output.fields") && err.contains("points"), "{err}");
}
