//! Loads (reference values, multiplied by the load factor λ of the analysis), or constant loads
//! (`constant = true`: a dead load, applied before the analysis and held while λ varies).
//!
//! Signs: forces along the global axes (x to the right, y upward), moments counter-clockwise.
//! A gravity load is therefore negative: `fy = -100e3` N, `qy = -20` N/mm.

use super::tagged::tagged_enum;
use super::LayerName;
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// A load case entry.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
#[serde(tag = "type", rename_all = "snake_case")]
pub enum LoadSpec {
    /// Concentrated force and/or moment at a point of one layer.
    Point(PointLoadSpec),
    /// Uniformly distributed transverse load over [from, to].
    Uniform(UniformLoadSpec),
}

tagged_enum!(LoadSpec { "point" => Point(PointLoadSpec), "uniform" => Uniform(UniformLoadSpec) });

/// Concentrated force and/or moment at a point of one layer.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct PointLoadSpec {
    /// Position [mm].
    pub x: f64,
    /// Layer the load acts on (default: concrete, the top of the slab).
    #[serde(default = "concrete")]
    pub layer: LayerName,
    /// Axial force [N].
    #[serde(default)]
    pub fx: f64,
    /// Transverse force [N], positive upward.
    #[serde(default)]
    pub fy: f64,
    /// Moment [N·mm], counter-clockwise positive.
    #[serde(default)]
    pub m: f64,
    /// A constant (dead) load: applied in full before the analysis starts and held while the
    /// load factor multiplies the other loads (default false).
    #[serde(default, skip_serializing_if = "is_false")]
    pub constant: bool,
}

/// Uniformly distributed transverse load over [from, to].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct UniformLoadSpec {
    /// Start [mm] (default: 0).
    #[serde(default)]
    pub from: f64,
    /// End [mm] (default: the end of the beam).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub to: Option<f64>,
    /// Layer the load acts on (default: concrete).
    #[serde(default = "concrete")]
    pub layer: LayerName,
    /// Load per unit length [N/mm], positive upward.
    pub qy: f64,
    /// A constant (dead) load, as for point loads (default false).
    #[serde(default, skip_serializing_if = "is_false")]
    pub constant: bool,
}

impl LoadSpec {
    /// True for a constant (dead) load.
    pub fn is_constant(&self) -> bool {
        match self {
            Self::Point(p) => p.constant,
            Self::Uniform(u) => u.constant,
        }
    }
}

fn is_false(b: &bool) -> bool {
    !*b
}

fn concrete() -> LayerName {
    LayerName::Concrete
}
