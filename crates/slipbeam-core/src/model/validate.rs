//! Field-by-field validation of a [`ModelSpec`]: every problem is reported with its path.

use super::limits::{MAX_ELEMENTS, MIN_SPAN_FRACTION};
use super::validate_analysis::check_analysis;
use super::validate_connection::check_connection;
use super::validate_section::check_layer;
use crate::element::quadrature::MAX_POINTS;
use crate::error::Issue;
use crate::spec::{LoadSpec, MeshSpec, ModelSpec, PointLoadSpec, QuadratureRule, SupportSpec, UniformLoadSpec};

/// Collects issues with their paths.
#[derive(Default)]
pub(super) struct Checker {
    pub issues: Vec<Issue>,
}

impl Checker {
    pub(super) fn push(&mut self, path: impl Into<String>, message: impl Into<String>) {
        self.issues.push(Issue::new(path, message));
    }

    pub(super) fn positive(&mut self, path: &str, v: f64, unit: &str) {
        if !(v.is_finite() && v > 0.0) {
            self.push(path, format!("must be a finite number > 0 {unit}, got {v}"));
        }
    }

    pub(super) fn non_negative(&mut self, path: &str, v: f64, unit: &str) {
        if !(v.is_finite() && v >= 0.0) {
            self.push(path, format!("must be a finite number ≥ 0 {unit}, got {v}"));
        }
    }

    pub(super) fn finite(&mut self, path: &str, v: f64) {
        if !v.is_finite() {
            self.push(path, format!("must be a finite number, got {v}"));
        }
    }

    pub(super) fn count(&mut self, path: &str, n: usize, min: usize, max: usize) {
        if n < min || n > max {
            self.push(path, format!("must be between {min} and {max}, got {n}"));
        }
    }

    /// A post-yield slope: 0 ≤ v < e.
    pub(super) fn slope_below(&mut self, path: &str, v: f64, e: f64) {
        if !(v.is_finite() && v >= 0.0 && v < e) {
            self.push(
                path,
                format!("must satisfy 0 ≤ slope < the elastic modulus {e}, got {v}"),
            );
        }
    }

    /// Backbone points [x, y]: increasing x > 0, first y > 0, y ≥ 0, later slopes below the first.
    pub(super) fn backbone(&mut self, path: &str, pts: &[[f64; 2]]) {
        if pts.is_empty() {
            self.push(path, "must list at least one point [strain, stress]");
            return;
        }
        if !(pts[0][0] > 0.0 && pts[0][1] > 0.0) {
            self.push(
                format!("{path}[0]"),
                format!("the first point must have x > 0 and y > 0, got {:?}", pts[0]),
            );
            return;
        }
        let k0 = pts[0][1] / pts[0][0];
        if !(k0.is_finite() && k0 < 1e12) {
            self.push(
                format!("{path}[0]"),
                format!(
                    "the initial slope y/x = {k0:e} is not a stiffness the program can use (below 1e12), got {:?}",
                    pts[0]
                ),
            );
            return;
        }
        for i in 1..pts.len() {
            let (a, b) = (pts[i - 1], pts[i]);
            if b[0] <= a[0] || b[0].is_nan() {
                self.push(
                    format!("{path}[{i}]"),
                    format!("x must increase: {} after {}", b[0], a[0]),
                );
                return;
            }
            if !(b[1] >= 0.0 && b[1].is_finite()) {
                self.push(format!("{path}[{i}]"), format!("y must be ≥ 0, got {}", b[1]));
            }
            let slope = (b[1] - a[1]) / (b[0] - a[0]);
            if slope >= k0 {
                self.push(
                    format!("{path}[{i}]"),
                    format!("slope {slope:.4} must be below the initial slope {k0:.4}"),
                );
            }
        }
    }

    pub(super) fn on_beam(&mut self, path: &str, x: f64, length: f64) {
        if length.is_nan() {
            return;
        }
        if !x.is_finite() || x < -tol(length) || x > length + tol(length) {
            self.push(path, format!("must lie on the beam (0 ≤ x ≤ {length} mm), got {x}"));
        }
    }
}

/// Positions closer than this are the same point [mm].
pub(super) fn tol(length: f64) -> f64 {
    1e-9 * length.abs().max(1.0)
}

/// Checks everything that can be checked field by field.
pub(super) fn check(spec: &ModelSpec) -> Vec<Issue> {
    let mut c = Checker::default();
    if spec.beam.spans.is_empty() {
        c.push("beam.spans", "must list at least one span length [mm]");
    }
    for (i, &l) in spec.beam.spans.iter().enumerate() {
        c.positive(&format!("beam.spans[{i}]"), l, "[mm]");
    }
    let length: f64 = spec.beam.spans.iter().sum();
    // Positions are matched to within 1e-9 of the beam length; a span must be well above that.
    for (i, &l) in spec.beam.spans.iter().enumerate() {
        if l > 0.0 && l.is_finite() && length.is_finite() && l < MIN_SPAN_FRACTION * length.max(1.0) {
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
    if !spec.loads.is_empty() && spec.loads.iter().all(LoadSpec::is_constant) {
        c.push(
            "loads",
            "every load is constant (`constant = true`): at least one must vary with the load factor \
             (to analyse the dead load alone, give it without `constant`)",
        );
    }
    check_mesh(&mut c, &spec.mesh, spec);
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
