//! Validation of the analysis settings.

use super::checker::{short, Checker};
use super::limits::MAX_STEPS;
use crate::spec::{AnalysisSpec, NewtonSpec};

/// Checks `analysis` on a beam of `length` (NaN when the beam itself is invalid).
pub(super) fn check_analysis(c: &mut Checker, a: &AnalysisSpec, length: f64) {
    match a {
        AnalysisSpec::LoadControl(s) => {
            c.count("analysis.steps", s.steps, 1, MAX_STEPS);
            c.finite("analysis.target", s.target);
            increment_representable(c, s.target, s.steps);
        }
        AnalysisSpec::DisplacementControl(s) => {
            c.count("analysis.steps", s.steps, 1, MAX_STEPS);
            c.on_beam("analysis.control.x", s.control.x, length);
            if !(s.target.is_finite() && s.target != 0.0) {
                c.push(
                    "analysis.target",
                    format!("must be a finite, non-zero displacement, got {}", short(s.target)),
                );
            } else {
                increment_representable(c, s.target, s.steps);
            }
        }
        AnalysisSpec::ArcLength(s) => {
            c.count("analysis.max_steps", s.max_steps, 1, MAX_STEPS);
            c.count("analysis.desired_iterations", s.desired_iterations, 1, 100);
            if !(s.initial_load_factor.is_finite() && s.initial_load_factor != 0.0) {
                c.push(
                    "analysis.initial_load_factor",
                    format!("must be finite and non-zero, got {}", short(s.initial_load_factor)),
                );
            }
            if let Some(t) = s.target_load_factor {
                c.finite("analysis.target_load_factor", t);
            }
            match (&s.control, &s.target_displacement) {
                (Some(d), Some(t)) => {
                    c.on_beam("analysis.control.x", d.x, length);
                    c.finite("analysis.target_displacement", *t);
                }
                (None, None) => {}
                _ => c.push("analysis", "`control` and `target_displacement` go together"),
            }
        }
    }
    check_newton(c, a.newton());
}

fn check_newton(c: &mut Checker, n: &NewtonSpec) {
    c.count("analysis.newton.max_iterations", n.max_iterations, 1, 1000);
    for (name, v) in [
        ("tolerance", n.tolerance),
        ("displacement_tolerance", n.displacement_tolerance),
    ] {
        if !(v.is_finite() && v > 0.0 && v < 1.0) {
            c.push(
                format!("analysis.newton.{name}"),
                format!("must be a number in (0, 1), got {}", short(v)),
            );
        }
    }
    if n.max_cuts > 30 {
        c.push(
            "analysis.newton.max_cuts",
            format!("must be at most 30, got {}", n.max_cuts),
        );
    }
    if let Some(d) = n.stop_at_load_drop {
        if !(d > 0.0 && d < 1.0) {
            c.push(
                "analysis.newton.stop_at_load_drop",
                format!("must lie in (0, 1), got {}", short(d)),
            );
        }
    }
}

/// The increment target/steps must be a normal float and must move the control when added to
/// the target (a denormal target like 5e-324 would step by zero for ever).
fn increment_representable(c: &mut Checker, target: f64, steps: usize) {
    if !target.is_finite() || target == 0.0 || steps == 0 {
        return;
    }
    let nominal = target / steps as f64;
    if !nominal.is_normal() || target.abs() < 1e-200 {
        c.push(
            "analysis.target",
            format!(
                "{} is too small to step to in {steps} steps: give the target in N or mm",
                short(target)
            ),
        );
    }
}
