//! Non-penetration of the layers (theory.md §6).

use crate::constraint::contact::{ContactMethod, ContactPoints};
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// Contact settings. With contact the uplift laws act only in separation (g > 0); where the
/// layers are closed a contact force carries the compression.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ContactSpec {
    /// `augmented_lagrangian` (Uzawa updates, the default) or `penalty` (no updates).
    #[serde(default)]
    pub method: ContactMethod,
    /// Penalty p [N/mm²] (default: 100 × the uplift stiffness per unit length, at least 1e4).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub penalty: Option<f64>,
    /// Largest penetration accepted [mm] (default 1e-3).
    #[serde(default = "tolerance")]
    pub tolerance: f64,
    /// Largest number of Uzawa updates per increment (default 25).
    #[serde(default = "updates")]
    pub max_updates: usize,
    /// Contact points: `adaptive` (the default: the nodes, and where the gap sampled between
    /// them penetrates by more than `tolerance`, every sample point of those elements and their
    /// neighbours, the analysis being run again), `nodes` (node-to-node, the paper's choice) or
    /// `integration_points`.
    #[serde(default)]
    pub points: ContactPoints,
}

fn tolerance() -> f64 {
    1e-3
}
fn updates() -> usize {
    25
}
