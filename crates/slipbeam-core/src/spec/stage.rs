//! Construction stages: the order in which the beam is built and loaded.
//!
//! Each stage first changes the structure (the parts it activates and removes), then applies its
//! own loads under its own path control; the loads of the stages before are held. A part named
//! in some stage's `activate` is absent before that stage; a support named in some stage's
//! `remove` is present from the start (unless a stage activates it) until that stage.

use super::{AnalysisSpec, LoadSpec};
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// One construction or loading stage.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct StageSpec {
    /// Name shown in outputs (default: "stage k", k its index counted from 0).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub name: Option<String>,
    /// Parts joined to the structure at the start of the stage, stress-free in the configuration
    /// they are joined in: `"slab"` (before: the slab is a load on the steel only, its loads
    /// acting on the steel below them), `"connection"` (all of it), a zone of the connection
    /// (`{ part = "connection", from = 0, to = 2000 }` [mm]), or the `name` of a support (a prop
    /// placed under the deflected beam holds the position it has then).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub activate: Vec<PartSpec>,
    /// Supports (by `name`) taken away at the start of the stage: each is replaced by its
    /// reaction, which the stage's load factor releases (from all of it at λ = 0 to none at
    /// λ = 1).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub remove: Vec<String>,
    /// Loads of the stage, multiplied by its load factor λ and held at their final values by the
    /// stages after it (`constant` is not used in stages).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub loads: Vec<LoadSpec>,
    /// Path control of the stage (default: load control, λ from 0 to 1 in one increment).
    #[serde(default)]
    pub analysis: AnalysisSpec,
    /// Time [days] the stage lasts after its loads are applied: they are held while the
    /// concrete creeps and shrinks (`layers.concrete.time` needed), in `time_steps` steps growing
    /// logarithmically from 0.1 day (0 < duration ≤ 36 500; one step when 0.1 day or less).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub duration: Option<f64>,
    /// Time steps over the duration, 1 to 1000 (default 20).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub time_steps: Option<usize>,
    /// Strains the layers undergo without stress during the stage (shrinkage, a temperature
    /// change), reached at λ = 1 and held by the stages after it; under load control only.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub imposed: Option<ImposedSpec>,
}

/// Stress-free strains of the layers, uniform along the beam and linear over each layer's depth
/// (theory.md §1.2): a fibre at height y above the layer's reference axis has the free strain
/// ε₀ − y κ₀. Signs as for the strains: extension and sagging curvature positive.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ImposedSpec {
    /// Free strain ε₀ of the slab's concrete at its reference axis (shrinkage: negative, e.g.
    /// −3e-4); the rebars do not take it (they do not shrink, and restrain the concrete).
    #[serde(default)]
    pub slab_strain: f64,
    /// Free curvature κ₀ of the slab's concrete [1/mm] (differential shrinkage; the rebars do
    /// not take it).
    #[serde(default)]
    pub slab_curvature: f64,
    /// Free strain ε₀ of the whole slab, its concrete and its rebars (a temperature change of
    /// the slab: α_T ΔT).
    #[serde(default)]
    pub slab_thermal_strain: f64,
    /// Free curvature κ₀ of the whole slab [1/mm] (a temperature gradient over the slab:
    /// −α_T ΔT/h with ΔT = T_top − T_bottom).
    #[serde(default)]
    pub slab_thermal_curvature: f64,
    /// Free strain ε₀ of the steel's reference axis (a temperature change: α_T ΔT).
    #[serde(default)]
    pub steel_strain: f64,
    /// Free curvature κ₀ of the steel [1/mm].
    #[serde(default)]
    pub steel_curvature: f64,
}

/// A part of the structure a stage activates.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
#[serde(untagged)]
pub enum PartSpec {
    /// `"slab"`, `"connection"`, or the name of a support.
    Name(String),
    /// A zone of a part along the beam.
    Zone(ZoneSpec),
}

/// A zone of a part: the connectors whose position lies in [from, to].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ZoneSpec {
    /// The part: `"connection"` (the only part with zones).
    pub part: String,
    /// Start of the zone [mm].
    pub from: f64,
    /// End of the zone [mm].
    pub to: f64,
}

impl<'de> Deserialize<'de> for PartSpec {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct Visitor;
        impl<'de> serde::de::Visitor<'de> for Visitor {
            type Value = PartSpec;
            fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
                f.write_str(
                    "a part: \"slab\", \"connection\", a support's name, or a zone { part = \"connection\", from, to }",
                )
            }
            fn visit_str<E: serde::de::Error>(self, v: &str) -> Result<PartSpec, E> {
                Ok(PartSpec::Name(v.to_string()))
            }
            fn visit_map<A: serde::de::MapAccess<'de>>(self, map: A) -> Result<PartSpec, A::Error> {
                ZoneSpec::deserialize(serde::de::value::MapAccessDeserializer::new(map)).map(PartSpec::Zone)
            }
        }
        d.deserialize_any(Visitor)
    }
}
