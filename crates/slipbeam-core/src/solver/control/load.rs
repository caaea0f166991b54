//! Load control: λ goes from its start to `target` in increments of `target / steps`; fails at
//! a limit point.

use super::{clamp_to_target, At, Ended};

/// Load control.
#[derive(Debug, Clone, PartialEq)]
pub struct LoadControl {
    target: f64,
    nominal: f64,
}

impl LoadControl {
    /// λ to `target` in `steps` equal increments.
    pub fn new(target: f64, steps: usize) -> Self {
        Self {
            target,
            nominal: target / steps as f64,
        }
    }

    /// λ of the next increment of relative size `size`.
    pub(super) fn next(&self, at: &At<'_>, size: f64) -> f64 {
        clamp_to_target(at.lambda + self.nominal * size, self.target, self.nominal)
    }

    pub(super) fn finished(&self, at: &At<'_>) -> Option<Ended> {
        (at.lambda.abs() >= self.target.abs() * (1.0 - 1e-12))
            .then(|| Ended::target(format!("target load factor {} reached", self.target)))
    }

    pub(super) fn fraction(&self, at: &At<'_>) -> f64 {
        at.lambda / self.target
    }
}
