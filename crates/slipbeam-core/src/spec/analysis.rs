//! Solution procedure.

use super::tagged::tagged_enum;
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// The path-following procedure. More controls (displacement, arc length) come as variants.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
#[serde(tag = "type", rename_all = "snake_case")]
pub enum AnalysisSpec {
    /// Load control: the load factor λ goes from 0 to `target` in `steps` equal increments, each
    /// solved by Newton–Raphson.
    LoadControl(LoadControlSpec),
}

tagged_enum!(AnalysisSpec { "load_control" => LoadControl(LoadControlSpec) });

/// Load control settings.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct LoadControlSpec {
    /// Number of load increments (default 1).
    #[serde(default = "one")]
    pub steps: usize,
    /// Final load factor (default 1).
    #[serde(default = "unit")]
    pub target: f64,
    /// Maximum Newton iterations per increment (default 25).
    #[serde(default = "max_iter")]
    pub max_iterations: usize,
    /// Relative residual tolerance ‖r‖ ≤ tol · max(‖λF‖, ‖R‖, 1 N) (default 1e-6).
    #[serde(default = "tol")]
    pub tolerance: f64,
}

impl Default for AnalysisSpec {
    fn default() -> Self {
        Self::LoadControl(LoadControlSpec {
            steps: one(),
            target: unit(),
            max_iterations: max_iter(),
            tolerance: tol(),
        })
    }
}

fn one() -> usize {
    1
}
fn unit() -> f64 {
    1.0
}
fn max_iter() -> usize {
    25
}
fn tol() -> f64 {
    1e-6
}
