//! Mesh options.

use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// How each span is divided. Nodes are always placed at span ends, supports, point loads and the
/// ends of distributed loads; the elements are then distributed over the pieces in between.
/// Give `elements_per_span` or `element_length`, not both; default 16 elements per span. At most
/// 200 000 elements in all and 5 000 in a span: finer meshes ask more than double precision
/// resolves (the condition number of the stiffness grows as (span / element length)⁴).
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct MeshSpec {
    /// Number of elements in each span (at least one per piece between nodes that must exist).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub elements_per_span: Option<usize>,
    /// Target element length [mm]; each piece gets ceil(length / target) elements.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub element_length: Option<f64>,
}
