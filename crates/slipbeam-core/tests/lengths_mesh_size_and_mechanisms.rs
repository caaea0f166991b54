//! Goal: models the program cannot represent are refused at the field that makes them so, before
//! any allocation of their size and before the mechanism check, and a mechanism is described by
//! the restraint that is really missing.
//! * Lengths (spans, h, section dimensions) lie in 0.001–1e7 mm (limits.rs): a span of 5e307 mm
//!   once overflowed n·piece to ∞ in the mesh and allocated without bound; spans of 1e20 mm and
//!   h = 1e308 mm were called mechanisms (supports 5 m apart merge on a 1e20 mm beam; the lever
//!   arm h/L hid the other entries of the rank test).
//! * The element count is exact (at least one element between nodes that must exist) and bounded
//!   before the mesh is built; a span holds at most 5 000 elements.
//! * One discrete connector row: the slab turns about that row.
//!
//! Reference: the limits and messages of docs/model-file.md; for the single row, the rigid
//! motion by hand (gap g(x_r) = 0 leaves ω_b free with T_yb = −ω_b x_r: rotation about x_r).

mod common;

use common::{layers_toml, newmark_toml, Load};
use slipbeam_core::model::limits::{MAX_ELEMENTS, MAX_ELEMENTS_PER_SPAN};
use slipbeam_core::spec::ModelSpec;
use slipbeam_core::{Model, ModelError};

/// The Newmark model file with `from` replaced by `to` (each must occur).
fn newmark_with(pairs: &[(&str, &str)]) -> String {
    let mut text = newmark_toml(100.0, 1e6, 16, "quadratic", "gauss_lobatto", 5, Load::Point(1e5));
    for (from, to) in pairs {
        assert!(text.contains(from), "{from:?} not in the model");
        text = text.replacen(from, to, 1);
    }
    text
}

fn error(text: &str) -> String {
    let spec = ModelSpec::from_toml(text).expect("the document reads");
    match Model::from_spec(&spec) {
        Ok(_) => panic!("accepted:\n{text}"),
        Err(e) => e.to_string(),
    }
}

fn field_error(text: &str) -> String {
    let spec = ModelSpec::from_toml(text).expect("the document reads");
    match Model::from_spec(&spec) {
        Err(ModelError::Invalid { issues }) => issues.iter().map(ToString::to_string).collect::<Vec<_>>().join("; "),
        Err(e) => panic!("not a field error: {e}"),
        Ok(_) => panic!("accepted:\n{text}"),
    }
}

/// Huge spans are refused at `beam.spans[0]` (before the fix: an unbounded allocation for 5e307,
/// a false mechanism for 1e20); so is h = 1e308.
#[test]
fn lengths_outside_the_range_are_refused_at_their_field() {
    for span in ["1e20", "1e307", "5e307", "9e307", "1e308"] {
        let m = field_error(&newmark_with(&[("spans = [5000]", &format!("spans = [{span}]"))]));
        assert_eq!(
            m,
            format!("beam.spans[0]: must be a length between 0.001 and 1e7 mm (10 km; lengths are in mm), got {span}")
        );
    }
    let m = field_error(&newmark_with(&[("h = 200.0", "h = 1e308")]));
    assert_eq!(
        m,
        "layers.steel.h: must be a length between 0 and 1e7 mm (10 km; lengths are in mm), got 1e308"
    );
    let m = field_error(&newmark_with(&[
        ("spans = [5000]", "spans = [0.0001]"),
        ("x = 5000", "x = 0.0001"),
    ]));
    assert!(
        m.starts_with("beam.spans[0]: must be a length between 0.001 and 1e7 mm"),
        "{m}"
    );
    let m = field_error(&newmark_with(&[("spans = [5000]", "spans = [6e6, 6e6]")]));
    assert!(
        m.contains("beam.spans: the spans add up to 1.2e7 mm: the beam must be at most 1e7 mm"),
        "{m}"
    );
}

/// The ends of the range build (no false mechanism): a 1e7 mm beam with the Newmark supports
/// 5 m apart, a 1e7 mm span, and h = 1e7 mm on the 5 m beam.
#[test]
fn lengths_at_the_ends_of_the_range_build() {
    for text in [
        newmark_with(&[("spans = [5000]", "spans = [5000, 9995000]")]),
        newmark_with(&[("spans = [5000]", "spans = [1e7]"), ("x = 5000", "x = 1e7")]),
        newmark_with(&[("h = 200.0", "h = 1e7")]),
        newmark_with(&[("h = 50.0", "h = 0.0")]),
    ] {
        let spec = ModelSpec::from_toml(&text).expect("reads");
        if let Err(e) = Model::from_spec(&spec) {
            panic!("{e}\n{text}");
        }
    }
}

/// The exact count is bounded before the mesh exists: length / h = 200 000 passes the quick
/// test, but a load at 2500.01 mm splits the span into pieces of ceil(100 000.4) + ceil(99 999.6)
/// = 200 001 elements.
#[test]
fn the_exact_element_count_is_bounded_before_meshing() {
    let text = newmark_with(&[
        ("elements_per_span = 16", "element_length = 0.025"),
        ("x = 2500\n", "x = 2500.01\n"),
    ]);
    let m = field_error(&text);
    assert_eq!(
        m,
        format!(
            "mesh.element_length: element_length = 0.025 mm gives 200001 elements (at least one between nodes \
             that must exist: span ends, supports, loads), more than the {MAX_ELEMENTS} allowed: use fewer or \
             longer elements"
        )
    );
}

/// More than 5 000 elements in a span (16 000: Newton diverged; 200 000: no result in 15 min)
/// are refused at the mesh field, with the reason.
#[test]
fn a_span_holds_at_most_the_elements_double_precision_resolves() {
    for n in [MAX_ELEMENTS_PER_SPAN + 1, 16_000, 200_000] {
        let m = field_error(&newmark_with(&[(
            "elements_per_span = 16",
            &format!("elements_per_span = {n}"),
        )]));
        assert!(
            m.starts_with(&format!(
                "mesh.elements_per_span: elements_per_span = {n} gives {n} elements on beam.spans[0] (5000 mm), \
                 more than the {MAX_ELEMENTS_PER_SPAN} per span that double precision resolves"
            )),
            "{m}"
        );
        assert!(
            m.contains("use at most 5000 elements per span, at least 1 mm long"),
            "{m}"
        );
    }
    let m = field_error(&newmark_with(&[("elements_per_span = 16", "element_length = 0.5")]));
    assert!(
        m.starts_with("mesh.element_length: element_length = 0.5 mm gives 10000 elements on beam.spans[0]"),
        "{m}"
    );
    // the limit holds per span: 40 spans of 5 000 elements are 200 000 in all and build
    let spans = vec!["5000.0"; 40].join(", ");
    let text = format!(
        "[beam]\nspans = [{spans}]\n{}[[supports]]\nx = 0.0\ntype = \"pin\"\n[[supports]]\nx = 200000.0\n\
         type = \"roller\"\n[[loads]]\ntype = \"point\"\nx = 2500.0\nfy = -1.0\n[mesh]\nelements_per_span = 5000\n",
        layers_toml(100.0, 1e6)
    );
    let model = Model::from_spec(&ModelSpec::from_toml(&text).expect("reads")).expect("builds");
    assert_eq!(model.mesh.elements.len(), MAX_ELEMENTS);
}

/// A single discrete row (k_v = 421 kN/mm per stud): the slab rotates about the row at
/// x = 2500 mm, not about x = 0, and k_v ≠ 0 (before the fix: "connection.uplift.k = 0" and
/// "about x = 0.0 mm"). Two rows tie it.
#[test]
fn a_single_connector_row_lets_the_slab_turn_about_it() {
    let one_row = newmark_with(&[
        ("shear = { type = \"linear\", k = 100 }", "shear = { type = \"linear\", k = 1e5 }"),
        (
            "uplift = { type = \"linear\", k = 1000000 }",
            "uplift = { type = \"linear\", k = 421e3 }\nstuds = { per_row = 2, positions = [2500.0], placement = \"discrete\" }",
        ),
    ]);
    assert_eq!(
        error(&one_row),
        "the model is a mechanism: the concrete slab can rotate rigidly about x = 2500.0 mm: it is tied to the steel \
         at only one connector row (x = 2500.0 mm) and can rotate about that row; add a second row \
         (connection.studs) or a support restraining v on the concrete"
    );
    // rows from a spacing: one row at 4000 mm on the 5 m beam (spacing 8000, first 4000)
    let spaced = one_row.replace("positions = [2500.0]", "spacing = 8000.0, first = 4000.0");
    assert!(
        error(&spaced).contains(
            "rotate rigidly about x = 4000.0 mm: it is tied to the steel at only one connector row (x = 4000.0 mm)"
        ),
        "{}",
        error(&spaced)
    );
    let two_rows = one_row.replace("positions = [2500.0]", "positions = [1000.0, 4000.0]");
    assert!(Model::from_spec(&ModelSpec::from_toml(&two_rows).expect("reads")).is_ok());
}
