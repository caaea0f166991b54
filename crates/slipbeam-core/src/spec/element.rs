//! Element formulation options.

use crate::element::quadrature::QuadratureRule;
use crate::element::AxialInterpolation;
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// Element options.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ElementSpec {
    /// Interpolation of the axial displacements (default: quadratic, locking-free).
    #[serde(default)]
    pub axial: AxialInterpolation,
    /// Integration along the element.
    #[serde(default)]
    pub integration: IntegrationSpec,
}

/// Integration rule along the element.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct IntegrationSpec {
    /// Point family.
    #[serde(default)]
    pub rule: QuadratureRule,
    /// Number of points: 1–10 (Gauss–Legendre) or 2–10 (Gauss–Lobatto). The elastic element is
    /// integrated exactly by 4 Legendre or 5 Lobatto points.
    #[serde(default = "default_points")]
    pub points: usize,
}

impl Default for IntegrationSpec {
    fn default() -> Self {
        Self {
            rule: QuadratureRule::default(),
            points: default_points(),
        }
    }
}

fn default_points() -> usize {
    5
}
