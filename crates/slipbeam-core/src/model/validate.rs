//! Field-by-field validation of a [`ModelSpec`]: every problem is reported with its path.

use super::checker::{short, tol, Checker};
use super::limits::{MAX_ELEMENTS, MAX_LENGTH, MIN_LENGTH, MIN_SPAN_FRACTION};
use super::validate_analysis::check_analysis;
use super::validate_connection::check_connection;
use super::validate_section::check_layer;
use crate::element::quadrature::MAX_POINTS;
use crate::error::Issue;
use crate::spec::{LoadSpec, MeshSpec, ModelSpec, PointLoadSpec, QuadratureRule, SupportSpec, UniformLoadSpec};

/// Checks everything that can be checked field by field.
pub(super) fn check(spec: &ModelSpec) -> Vec<Issue> {
    let mut c = Checker::default();
    if spec.beam.spans.is_empty() {
        c.push("beam.spans", "must list at least one span length [mm]");
    }
    for (i, &l) in spec.beam.spans.iter().enumerate() {
        c.positive(&format!("beam.spans[{i}]"), l, "[mm]");
        c.length(&format!("beam.spans[{i}]"), l, MIN_LENGTH);
    }
    let length: f64 = spec.beam.spans.iter().sum();
    let spans_in_range = spec.beam.spans.iter().all(|l| (MIN_LENGTH..=MAX_LENGTH).contains(l));
    if spans_in_range && length > MAX_LENGTH {
        c.push(
            "beam.spans",
            format!(
                "the spans add up to {} mm: the beam must be at most {MAX_LENGTH:e} mm (10 km) long",
                short(length)
            ),
        );
    }
    // Positions are matched to within 1e-9 of the beam length; a span must be well above that.
    for (i, &l) in spec.beam.spans.iter().enumerate() {
        if spans_in_range && length <= MAX_LENGTH && l < MIN_SPAN_FRACTION * length.max(1.0) {
            c.push(
                format!("beam.spans[{i}]"),
                format!(
                    "a span of {l} mm is too short on a {length} mm beam (at least {:.3e} mm); check the units (mm)",
                    MIN_SPAN_FRACTION * length.max(1.0)
                ),
            );
        }
    }
    // Positions can only be checked on a valid beam line.
    let length = if c.issues.is_empty() { length } else { f64::NAN };
    check_layer(&mut c, "layers.steel", &spec.layers.steel);
    check_layer(&mut c, "layers.concrete", &spec.layers.concrete);
    check_connection(&mut c, &spec.connection, length);
    if spec.supports.is_empty() {
        c.push(
            "supports",
            "no supports: add at least a pin and a roller (e.g. [[supports]] x = 0, type = \"pin\")",
        );
    }
    for (i, s) in spec.supports.iter().enumerate() {
        check_support(&mut c, &format!("supports[{i}]"), s, length);
    }
    for (i, l) in spec.loads.iter().enumerate() {
        check_load(&mut c, &format!("loads[{i}]"), l, length);
    }
    if spec.loads.is_empty() {
        c.push(
            "loads",
            "give at least one load: the analysis scales the loads that are not `constant` by the load \
             factor (a point load of fy = -1 N makes the load factor the load in N)",
        );
    } else if spec.loads.iter().all(LoadSpec::is_constant) {
        c.push(
            "loads",
            "every load is constant (`constant = true`): at least one must vary with the load factor \
             (to analyse the dead load alone, give it without `constant`)",
        );
    }
    check_mesh(&mut c, &spec.mesh, spec);
    if c.issues.is_empty() {
        // the exact count needs valid positions; it bounds the mesh before it is allocated
        check_mesh_size(&mut c, spec);
    }
    check_integration(&mut c, spec);
    check_analysis(&mut c, &spec.analysis, length);
    if let Some(ct) = &spec.contact {
        if let Some(p) = ct.penalty {
            c.positive("contact.penalty", p, "[N/mm²]");
        }
        c.positive("contact.tolerance", ct.tolerance, "[mm]");
        c.count("contact.max_updates", ct.max_updates, 1, 1000);
    }
    c.issues
}

fn check_support(c: &mut Checker, path: &str, s: &SupportSpec, length: f64) {
    c.on_beam(&format!("{path}.x"), s.x, length);
    match (&s.preset, &s.restrain) {
        (Some(_), Some(_)) => c.push(path, "give either `type` (pin, roller, fixed) or `restrain`, not both"),
        (None, None) => c.push(
            path,
            "missing `type` (pin, roller, fixed) or `restrain` (a list of u, v, theta)",
        ),
        (None, Some(list)) if list.is_empty() => {
            c.push(format!("{path}.restrain"), "must name at least one of u, v, theta")
        }
        _ => {}
    }
}

fn check_load(c: &mut Checker, path: &str, l: &LoadSpec, length: f64) {
    match *l {
        LoadSpec::Point(PointLoadSpec { x, fx, fy, m, .. }) => {
            c.on_beam(&format!("{path}.x"), x, length);
            c.finite(&format!("{path}.fx"), fx);
            c.finite(&format!("{path}.fy"), fy);
            c.finite(&format!("{path}.m"), m);
        }
        LoadSpec::Uniform(UniformLoadSpec { from, to, qy, .. }) => {
            c.on_beam(&format!("{path}.from"), from, length);
            if let Some(to) = to {
                c.on_beam(&format!("{path}.to"), to, length);
            }
            let to = to.unwrap_or(length);
            if from.is_finite() && to.is_finite() && to <= from + tol(length) {
                c.push(
                    format!("{path}.to"),
                    format!("must be greater than `from` ({from} mm), got {to}"),
                );
            }
            c.finite(&format!("{path}.qy"), qy);
        }
    }
}

fn check_mesh(c: &mut Checker, mesh: &MeshSpec, spec: &ModelSpec) {
    match (mesh.elements_per_span, mesh.element_length) {
        (Some(_), Some(_)) => c.push("mesh", "give either `elements_per_span` or `element_length`, not both"),
        (Some(n), None) => {
            if n == 0 || n.saturating_mul(spec.beam.spans.len()) > MAX_ELEMENTS {
                c.push(
                    "mesh.elements_per_span",
                    format!("must be between 1 and {MAX_ELEMENTS} in all, got {n}"),
                );
            }
        }
        (None, Some(h)) => {
            c.positive("mesh.element_length", h, "[mm]");
            let length: f64 = spec.beam.spans.iter().sum();
            if h.is_finite() && h > 0.0 && length / h > MAX_ELEMENTS as f64 {
                c.push(
                    "mesh.element_length",
                    format!("gives more than {MAX_ELEMENTS} elements on a {length} mm beam; use a longer element"),
                );
            }
        }
        (None, None) => {}
    }
}

/// The mesh field that sets the element count, and how it was given, for messages.
pub(super) fn mesh_field(mesh: &MeshSpec) -> (&'static str, String) {
    match (mesh.elements_per_span, mesh.element_length) {
        (_, Some(h)) => ("mesh.element_length", format!("element_length = {h} mm")),
        (Some(n), None) => ("mesh.elements_per_span", format!("elements_per_span = {n}")),
        (None, None) => (
            "mesh.elements_per_span",
            format!(
                "the default elements_per_span = {}",
                super::mesh::DEFAULT_ELEMENTS_PER_SPAN
            ),
        ),
    }
}

/// The exact element count of the mesh (every piece between nodes that must exist gets at least
/// one element) must not exceed [`MAX_ELEMENTS`]; counted before the mesh is built.
fn check_mesh_size(c: &mut Checker, spec: &ModelSpec) {
    let total = super::mesh::span_counts(spec)
        .into_iter()
        .fold(0usize, |sum, n| sum.saturating_add(n));
    if total > MAX_ELEMENTS {
        let (path, given) = mesh_field(&spec.mesh);
        let total = if total == usize::MAX {
            "more than 1.8e19".to_string()
        } else {
            total.to_string()
        };
        c.push(
            path,
            format!(
                "{given} gives {total} elements (at least one between nodes that must exist: span ends, \
                 supports, loads), more than the {MAX_ELEMENTS} allowed: use fewer or longer elements"
            ),
        );
    }
}

fn check_integration(c: &mut Checker, spec: &ModelSpec) {
    let ig = spec.element.integration;
    let (min, name) = match ig.rule {
        QuadratureRule::GaussLegendre => (1, "gauss_legendre"),
        QuadratureRule::GaussLobatto => (2, "gauss_lobatto"),
    };
    if ig.points < min || ig.points > MAX_POINTS {
        c.push(
            "element.integration.points",
            format!("must be between {min} and {MAX_POINTS} for {name}, got {}", ig.points),
        );
    }
}
