//! Layer and section descriptions.

use super::tagged::tagged_enum;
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
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
#[serde(tag = "type", rename_all = "snake_case")]
pub enum SectionSpec {
    /// Linear elastic section: N = E A ε, M = E I κ about the reference axis.
    Elastic(ElasticSectionSpec),
}

tagged_enum!(SectionSpec { "elastic" => Elastic(ElasticSectionSpec) });

/// Elastic section properties.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ElasticSectionSpec {
    /// Young's modulus [MPa].
    #[serde(rename = "E")]
    pub e: f64,
    /// Area [mm²].
    #[serde(rename = "A")]
    pub a: f64,
    /// Second moment of area about the reference axis [mm⁴].
    #[serde(rename = "I")]
    pub i: f64,
}
