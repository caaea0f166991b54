//! Layer and section descriptions.

use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// The two layers of the composite beam.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct LayersSpec {
    /// Layer a: the steel beam (bottom).
    pub steel: LayerSpec,
    /// Layer b: the concrete slab (top).
    pub concrete: LayerSpec,
}

/// One layer: its cross-section and where its reference axis lies relative to the interface.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct LayerSpec {
    /// Distance [mm] from the layer's reference (centroidal) axis to the interface, ≥ 0:
    /// h_a for the steel (interface above its axis), h_b for the slab (interface below its axis).
    pub h: f64,
    /// The cross-section.
    pub section: SectionSpec,
}

/// A layer cross-section. More kinds (fibre sections) come as further variants.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(tag = "type", rename_all = "snake_case", deny_unknown_fields)]
pub enum SectionSpec {
    /// Linear elastic section: N = E A ε, M = E I κ about the reference axis.
    Elastic {
        /// Young's modulus [MPa].
        #[serde(rename = "E")]
        e: f64,
        /// Area [mm²].
        #[serde(rename = "A")]
        a: f64,
        /// Second moment of area about the reference axis [mm⁴].
        #[serde(rename = "I")]
        i: f64,
    },
}
