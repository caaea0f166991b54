//! Global DOF numbering: 6 per node, in the element's order (layer b: u, v, θ; layer a: u, v, θ).

use crate::element::shape::{DofName, LayerName};
use crate::element::shape::{TA, TB, UA, UB, VA, VB};

/// DOFs per node.
pub const PER_NODE: usize = 6;

/// Global index of DOF `dof` of `layer` at `node`.
pub fn index(node: usize, layer: LayerName, dof: DofName) -> usize {
    PER_NODE * node + offset(layer, dof)
}

/// Offset inside a node's block.
pub fn offset(layer: LayerName, dof: DofName) -> usize {
    match (layer, dof) {
        (LayerName::Concrete, DofName::U) => UB,
        (LayerName::Concrete, DofName::V) => VB,
        (LayerName::Concrete, DofName::Theta) => TB,
        (LayerName::Steel, DofName::U) => UA,
        (LayerName::Steel, DofName::V) => VA,
        (LayerName::Steel, DofName::Theta) => TA,
    }
}

/// Inverse of [`index`].
pub fn describe(global: usize) -> (usize, LayerName, DofName) {
    let node = global / PER_NODE;
    let (layer, dof) = match global % PER_NODE {
        UB => (LayerName::Concrete, DofName::U),
        VB => (LayerName::Concrete, DofName::V),
        TB => (LayerName::Concrete, DofName::Theta),
        UA => (LayerName::Steel, DofName::U),
        VA => (LayerName::Steel, DofName::V),
        _ => (LayerName::Steel, DofName::Theta),
    };
    (node, layer, dof)
}
