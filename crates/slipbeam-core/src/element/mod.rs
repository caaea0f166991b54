//! The planar two-layer beam element (steel below, concrete above; u, v, θ per layer at each
//! node) with slip and gap at the interface, and the kinematic transforms.

mod condense;
pub mod corotational;
pub mod quadrature;
pub mod shape;
mod transform;
mod two_layer;

pub use condense::condense_bubbles;
pub use transform::Transform;
pub use two_layer::{ConnectorPoint, ContactPoint, ElementGeometry, PointState, TwoLayerElement};

/// Element nodal force vector (12) in the order of [`shape`].
pub type Vec12 = [f64; shape::NODAL];
/// Element nodal stiffness (12×12).
pub type Mat12 = [[f64; shape::NODAL]; shape::NODAL];
