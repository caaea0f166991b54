//! Validation of the connection: laws and stud layout.

use super::checker::Checker;
use super::limits::MAX_STUDS;
use crate::spec::{ConnectionSpec, ConnectorModel, Placement, ShearLawSpec, UpliftLawSpec};

/// Checks `connection` on a beam of `length` (NaN when the beam itself is invalid).
pub(super) fn check_connection(c: &mut Checker, spec: &ConnectionSpec, length: f64) {
    let unit = if spec.studs.is_some() {
        "(per stud)"
    } else {
        "(per unit length)"
    };
    match &spec.shear {
        ShearLawSpec::Linear(s) => c.non_negative("connection.shear.k", s.k, unit),
        ShearLawSpec::ElasticPlastic(s) => {
            c.positive("connection.shear.k", s.k, unit);
            c.positive("connection.shear.du", s.du.unwrap_or(f64::NAN), unit);
        }
        ShearLawSpec::Hardening(s) => {
            c.positive("connection.shear.k", s.k, unit);
            c.positive("connection.shear.du", s.du.unwrap_or(f64::NAN), unit);
            c.slope_below("connection.shear.kh", s.kh, s.k);
        }
        ShearLawSpec::Ollgaard(s) => {
            c.positive("connection.shear.du", s.du.unwrap_or(f64::NAN), unit);
            c.positive("connection.shear.beta", s.beta, "[1/mm]");
            if !(s.alpha > 0.0 && s.alpha <= 1.0) {
                c.push("connection.shear.alpha", format!("must lie in (0, 1], got {}", s.alpha));
            }
            c.positive("connection.shear.s0", s.s0, "[mm]");
        }
        ShearLawSpec::Multilinear(s) => c.backbone("connection.shear.points", &s.points),
    }
    match &spec.uplift {
        UpliftLawSpec::Linear(s) => c.non_negative("connection.uplift.k", s.k, unit),
        UpliftLawSpec::TensionPlastic(s) => {
            c.positive("connection.uplift.k", s.k, unit);
            c.positive("connection.uplift.vu", s.vu.unwrap_or(f64::NAN), unit);
        }
    }
    if spec.model == ConnectorModel::Coupled {
        if !matches!(spec.shear, ShearLawSpec::ElasticPlastic(_)) {
            c.push(
                "connection.shear",
                "the coupled model needs type = \"elastic_plastic\" (k, du)",
            );
        }
        if !matches!(spec.uplift, UpliftLawSpec::TensionPlastic(_)) {
            c.push(
                "connection.uplift",
                "the coupled model needs type = \"tension_plastic\" (k, vu)",
            );
        }
    }
    if let Some(h) = spec.hardening {
        if spec.model != ConnectorModel::Coupled {
            c.push("connection.hardening", "only used with model = \"coupled\"");
        }
        if !(h.r0 > 0.0 && h.r0 <= 1.0) {
            c.push("connection.hardening.r0", format!("must lie in (0, 1], got {}", h.r0));
        }
        c.non_negative("connection.hardening.hr", h.hr, "(per unit of γ)");
    }
    let Some(studs) = &spec.studs else { return };
    c.count("connection.studs.per_row", studs.per_row, 1, 1000);
    match (&studs.spacing, &studs.positions) {
        (Some(_), Some(_)) => c.push("connection.studs", "give either `spacing` or `positions`, not both"),
        (None, None) => c.push(
            "connection.studs",
            "missing `spacing` (uniform rows) or `positions` (a list of x [mm])",
        ),
        (Some(e), None) => {
            c.positive("connection.studs.spacing", *e, "[mm]");
            if e.is_finite() && *e > 0.0 && length / e > MAX_STUDS as f64 {
                c.push(
                    "connection.studs.spacing",
                    format!("gives more than {MAX_STUDS} stud rows"),
                );
            }
            if let Some(f) = studs.first {
                c.on_beam("connection.studs.first", f, length);
            }
        }
        (None, Some(p)) => {
            if studs.placement == Placement::Smeared {
                c.push(
                    "connection.studs.positions",
                    "explicit positions need placement = \"discrete\" (smeared studs use a uniform spacing)",
                );
            }
            if p.is_empty() || p.len() > MAX_STUDS {
                c.push(
                    "connection.studs.positions",
                    format!("must list between 1 and {MAX_STUDS} positions"),
                );
            }
            for (i, &x) in p.iter().enumerate() {
                c.on_beam(&format!("connection.studs.positions[{i}]"), x, length);
            }
        }
    }
    if studs.first.is_some() && studs.positions.is_some() {
        c.push("connection.studs.first", "only used with `spacing`");
    }
}
