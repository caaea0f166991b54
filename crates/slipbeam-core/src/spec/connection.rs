//! The shear connection between the layers.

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
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(tag = "type", rename_all = "snake_case", deny_unknown_fields)]
pub enum ShearLawSpec {
    /// D = k s.
    Linear {
        /// Slip stiffness per unit length [N/mm²], ≥ 0.
        k: f64,
    },
}

/// Connector uplift law.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(tag = "type", rename_all = "snake_case", deny_unknown_fields)]
pub enum UpliftLawSpec {
    /// V = k g, in tension and in compression (bilateral: the layers neither separate freely nor
    /// penetrate without resistance).
    Linear {
        /// Uplift stiffness per unit length [N/mm²], ≥ 0.
        k: f64,
    },
}
