//! Loads (reference values, multiplied by the load factor λ of the analysis).
//!
//! Signs: forces along the global axes (x to the right, y upward), moments counter-clockwise.
//! A gravity load is therefore negative: `fy = -100e3` N, `qy = -20` N/mm.

use super::LayerName;
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// A load case entry.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(tag = "type", rename_all = "snake_case", deny_unknown_fields)]
pub enum LoadSpec {
    /// Concentrated force and/or moment at a point of one layer.
    Point {
        /// Position [mm].
        x: f64,
        /// Layer the load acts on (default: concrete, the top of the slab).
        #[serde(default = "concrete")]
        layer: LayerName,
        /// Axial force [N].
        #[serde(default)]
        fx: f64,
        /// Transverse force [N], positive upward.
        #[serde(default)]
        fy: f64,
        /// Moment [N·mm], counter-clockwise positive.
        #[serde(default)]
        m: f64,
    },
    /// Uniformly distributed transverse load over [from, to].
    Uniform {
        /// Start [mm] (default: 0).
        #[serde(default)]
        from: f64,
        /// End [mm] (default: the end of the beam).
        #[serde(default, skip_serializing_if = "Option::is_none")]
        to: Option<f64>,
        /// Layer the load acts on (default: concrete).
        #[serde(default = "concrete")]
        layer: LayerName,
        /// Load per unit length [N/mm], positive upward.
        qy: f64,
    },
}

fn concrete() -> LayerName {
    LayerName::Concrete
}
