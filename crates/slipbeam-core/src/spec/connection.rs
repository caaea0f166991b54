//! The shear connection between the layers.

use super::tagged::tagged_enum;
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// Smeared connection along the whole interface: a slip law D(s) and an uplift law V(g).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ConnectionSpec {
    /// Law of the shear flow D [N/mm] against the slip s [mm].
    pub shear: ShearLawSpec,
    /// Law of the normal (uplift) force V [N/mm] against the gap g [mm].
    pub uplift: UpliftLawSpec,
}

/// Connector shear law.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
#[serde(tag = "type", rename_all = "snake_case")]
pub enum ShearLawSpec {
    /// D = k s.
    Linear(LinearLawSpec),
}

tagged_enum!(ShearLawSpec { "linear" => Linear(LinearLawSpec) });

/// Connector uplift law.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
#[serde(tag = "type", rename_all = "snake_case")]
pub enum UpliftLawSpec {
    /// V = k g, in tension and in compression (bilateral: the layers neither separate freely nor
    /// penetrate without resistance).
    Linear(LinearLawSpec),
}

tagged_enum!(UpliftLawSpec { "linear" => Linear(LinearLawSpec) });

/// A linear law per unit length of interface.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct LinearLawSpec {
    /// Stiffness per unit length [N/mm²], ≥ 0.
    pub k: f64,
}
