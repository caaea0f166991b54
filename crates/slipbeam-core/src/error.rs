//! Error types. One enum per concern; every variant carries what a user needs to fix the input
//! or understand why the analysis stopped.

use std::fmt;
use thiserror::Error;

/// One problem found in a model, located by its field path (e.g. `connection.shear.k`).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Issue {
    /// Dotted field path; empty for the document root.
    pub path: String,
    /// What is wrong and what was expected.
    pub message: String,
}

impl Issue {
    /// Creates an issue at `path`.
    pub fn new(path: impl Into<String>, message: impl Into<String>) -> Self {
        Self {
            path: path.into(),
            message: message.into(),
        }
    }
}

impl fmt::Display for Issue {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.path.is_empty() {
            write!(f, "{}", self.message)
        } else {
            write!(f, "{}: {}", self.path, self.message)
        }
    }
}

/// Errors in the model description (before any solving).
#[derive(Debug, Clone, Error, PartialEq)]
pub enum ModelError {
    /// The text is not valid TOML / JSON.
    #[error("{format} syntax error: {message}")]
    Syntax {
        /// "TOML" or "JSON".
        format: &'static str,
        /// Parser message with position.
        message: String,
    },
    /// Fields with wrong types or values.
    #[error("{}", join_issues(issues))]
    Invalid {
        /// All problems found.
        issues: Vec<Issue>,
    },
    /// The supports and connection leave a rigid-body motion free.
    #[error("the model is a mechanism: {message}")]
    Mechanism {
        /// The free motion in words and how to restrain it.
        message: String,
    },
}

fn join_issues(issues: &[Issue]) -> String {
    let lines: Vec<String> = issues.iter().map(Issue::to_string).collect();
    lines.join("; ")
}

/// Which convergence criterion a failed Newton solve did not meet, in words.
fn unmet(residual: f64, tolerance: f64, correction: f64, correction_tolerance: f64) -> &'static str {
    match (residual <= tolerance, correction <= correction_tolerance) {
        (false, false) => "neither the residual nor the correction met its tolerance",
        (false, true) => "the residual did not meet its tolerance",
        (true, false) => "the residual met its tolerance but the correction did not",
        (true, true) => "the iteration limit was reached",
    }
}

/// Why an analysis stopped before reaching its target.
#[derive(Debug, Clone, Error, PartialEq)]
pub enum SolveError {
    /// Newton did not converge within the allowed iterations.
    #[error(
        "step {step} (load factor {load_factor:.6}) did not converge in {iterations} iterations: \
         {} (residual {residual:.3e} N, tolerance {tolerance:.3e} N; last correction \
         {correction:.3e} of the increment, tolerance {correction_tolerance:.1e}; largest residual \
         at {residual_at}, largest correction at {correction_at})",
        unmet(*.residual, *.tolerance, *.correction, *.correction_tolerance)
    )]
    NotConverged {
        /// The step, numbered from 0 as in the results (the index it would have had).
        step: usize,
        /// Load factor attempted.
        load_factor: f64,
        /// Iterations performed.
        iterations: usize,
        /// Last residual norm [N].
        residual: f64,
        /// Required residual norm [N].
        tolerance: f64,
        /// Last correction relative to the increment, ‖δu‖/‖Δu‖.
        correction: f64,
        /// Its tolerance.
        correction_tolerance: f64,
        /// The DOF with the largest (weighted) residual, in words.
        residual_at: String,
        /// The DOF with the largest (weighted) last correction, in words.
        correction_at: String,
    },
    /// The tangent stiffness could not be factorised.
    #[error("step {step}: the tangent stiffness is singular ({detail})")]
    Singular {
        /// The step, numbered from 0 as in the results (the index it would have had).
        step: usize,
        /// Where / why.
        detail: String,
    },
    /// An element failed in its state determination (its internal bubble DOFs).
    #[error("step {step}: element {element} failed: {error}")]
    ElementFailed {
        /// The step, numbered from 0 as in the results (the index it would have had).
        step: usize,
        /// The element, numbered from 0 as in the results.
        element: usize,
        /// What failed.
        error: crate::element::ElementError,
    },
    /// The arc-length constraint has no real root (the arc does not cut the equilibrium path).
    #[error("step {step}: the arc-length equation has no real root at iteration {iteration}")]
    NoArcRoot {
        /// The step, numbered from 0 as in the results (the index it would have had).
        step: usize,
        /// Iteration.
        iteration: usize,
    },
    /// The constant (dead) loads could not be applied in full.
    #[error("applying the constant loads (after {:.1} % of them): {last}", 100.0 * .fraction)]
    ConstantLoads {
        /// Fraction of the constant loads in equilibrium.
        fraction: f64,
        /// The failure of the last, smallest increment.
        last: Box<SolveError>,
    },
    /// Every allowed cut of an increment failed.
    #[error("{last}{}", halving(*.fraction))]
    CutsExhausted {
        /// The failure of the smallest increment.
        last: Box<SolveError>,
        /// Cuts tried.
        cuts: u32,
        /// Size of the last try relative to the nominal increment.
        fraction: f64,
    },
    /// The Uzawa updates did not bring the penetration within tolerance.
    #[error(
        "step {step}: the penetration {penetration:.3e} mm still exceeds the tolerance {tolerance:.1e} mm after \
         {updates} Uzawa updates (raise contact.penalty or contact.max_updates)"
    )]
    UzawaNotConverged {
        /// The step, numbered from 0 as in the results (the index it would have had).
        step: usize,
        /// Largest penetration [mm].
        penetration: f64,
        /// Updates done.
        updates: usize,
        /// Tolerance [mm].
        tolerance: f64,
    },
    /// The run was stopped at a step boundary on request (Ctrl-C).
    #[error("interrupted by the user after {step} converged steps (they are kept)")]
    Interrupted {
        /// Converged steps when it stopped (their indices are 0 to `step` − 1).
        step: usize,
    },
    /// A state produced NaN or infinity.
    #[error("step {step}: {what} is not finite")]
    NonFinite {
        /// The step, numbered from 0 as in the results (the index it would have had).
        step: usize,
        /// Which quantity.
        what: String,
    },
}

/// " (after halving the increment down to f of its nominal size)", or that no cut was allowed
/// (the increment failed at its full size).
fn halving(fraction: f64) -> String {
    if fraction >= 1.0 {
        " (no step cutting: newton.max_cuts = 0)".to_string()
    } else {
        format!(" (after halving the increment down to {fraction:.3e} of its nominal size)")
    }
}
