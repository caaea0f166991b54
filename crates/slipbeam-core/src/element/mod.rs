//! The planar two-layer beam element (steel below, concrete above; u, v, θ per layer at each
//! node) with slip and gap at the interface, and the kinematic transforms.
//!
//! The solver and the results talk to [`Element`] and read what an element reports through
//! [`ElementOutput`]; a constraint acting on the interface (contact, `crate::constraint`) adds its
//! terms to the element's local problem through [`InterfaceTerms`], so the element knows nothing
//! of what the constraint is.

mod condense;
pub mod corotational;
pub mod fields;
pub mod quadrature;
pub mod shape;
mod transform;
mod two_layer;

use crate::material::Status;
use crate::section::Section;
pub use condense::condense_bubbles;
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};
use shape::ALL;
pub use transform::{join, transfer_to_steel, Frame, Gap, Transform};
pub use two_layer::{ConnectorPoint, ElementError, ElementGeometry, PointState, TwoLayerElement};

/// Element nodal force vector (12) in the order of [`shape`].
pub type Vec12 = [f64; shape::NODAL];
/// Element nodal stiffness (12×12).
pub type Mat12 = [[f64; shape::NODAL]; shape::NODAL];

/// Axial interpolation of each layer.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum AxialInterpolation {
    /// Linear u (the paper's displacement-based element, 12 DOFs). Subject to slip locking
    /// with stiff connections.
    Linear,
    /// Quadratic u through one internal bubble DOF per layer, condensed inside the element
    /// (locking-free; theory.md §1.5).
    #[default]
    Quadratic,
}

/// Terms that a constraint on the interface adds to an element's local force and tangent, over
/// the 14 local DOFs `q` (with the bubbles, so that they enter the condensation; `ncol` = 12
/// when the element has no bubbles).
pub trait InterfaceTerms {
    /// Adds the terms at the local displacements `q` of an element of length `length` [mm]
    /// with the kinematics `transform` (which measures the gap); updates the constraint's own
    /// trial state.
    fn add(
        &mut self,
        transform: &Transform,
        length: f64,
        q: &[f64; ALL],
        ncol: usize,
        f: &mut [f64; ALL],
        k: &mut [[f64; ALL]; ALL],
    );
}

/// No constraint.
impl InterfaceTerms for () {
    fn add(&mut self, _: &Transform, _: f64, _: &[f64; ALL], _: usize, _: &mut [f64; ALL], _: &mut [[f64; ALL]; ALL]) {}
}

/// A connector's state as an element reports it.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct ConnectorOutput {
    /// Position [mm].
    pub x: f64,
    /// Slip [mm].
    pub slip: f64,
    /// Gap [mm].
    pub gap: f64,
    /// Shear: per unit length [N/mm] (smeared) or per stud [N] (discrete).
    pub shear: f64,
    /// Normal force, same units (> 0 resists separation).
    pub normal: f64,
    /// Shear law status.
    pub shear_status: Status,
    /// Uplift law status.
    pub uplift_status: Status,
}

/// What an element reports at a converged state: everything the results need, so that no
/// kinematics are written outside the element and its transform.
#[derive(Debug, Clone)]
pub struct ElementOutput<'a> {
    /// Local displacements (12 nodal, then the bubbles ũ_a, ũ_b; zero without bubbles).
    pub local: [f64; ALL],
    /// Bubble DOFs [ũ_a, ũ_b] [mm] (zero for linear axial interpolation).
    pub bubbles: [f64; 2],
    /// Integration-point states.
    pub points: Vec<PointState>,
    /// Connector states.
    pub connectors: Vec<ConnectorOutput>,
    /// Sections of the steel and the concrete at the integration points.
    pub sections: [&'a [Section]; 2],
}

/// An element of the structure (one kind today; a force-based or mixed element is another
/// variant).
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub enum Element {
    /// The displacement-based two-layer element (linear or locking-free axial interpolation).
    TwoLayer(TwoLayerElement),
}

impl Element {
    /// Global internal force and tangent at global displacements `p`, with the interface terms
    /// of a constraint; updates the trial state.
    pub fn evaluate<T: InterfaceTerms + ?Sized>(
        &mut self,
        p: &Vec12,
        terms: &mut T,
        f: &mut Vec12,
        k: &mut Mat12,
    ) -> Result<(), ElementError> {
        match self {
            Self::TwoLayer(e) => e.evaluate_with(p, terms, f, k),
        }
    }

    /// The energy the element gives back unloading from its trial state [N·mm]
    /// ([`TwoLayerElement::stored_energy`]).
    pub fn stored_energy(&self) -> f64 {
        match self {
            Self::TwoLayer(e) => e.stored_energy(),
        }
    }

    /// Accepts the trial state.
    pub fn commit(&mut self) {
        match self {
            Self::TwoLayer(e) => e.commit(),
        }
    }

    /// Returns to the committed state.
    pub fn revert(&mut self) {
        match self {
            Self::TwoLayer(e) => e.revert(),
        }
    }

    /// What the element reports at the converged displacements `p`.
    pub fn output(&self, p: &Vec12) -> ElementOutput<'_> {
        match self {
            Self::TwoLayer(e) => e.output(p),
        }
    }

    /// Geometry.
    pub fn geometry(&self) -> &ElementGeometry {
        match self {
            Self::TwoLayer(e) => e.geometry(),
        }
    }

    /// Sections of the steel and the concrete at the integration points.
    pub fn sections(&self) -> (&[Section], &[Section]) {
        match self {
            Self::TwoLayer(e) => e.sections(),
        }
    }

    /// Whether the slab is present (joined) in the current stage.
    pub fn slab_present(&self) -> bool {
        match self {
            Self::TwoLayer(e) => e.slab_present(),
        }
    }

    /// Takes the slab away: it carries nothing until [`Self::join_slab`].
    pub fn remove_slab(&mut self) {
        match self {
            Self::TwoLayer(e) => e.remove_slab(),
        }
    }

    /// Joins the slab stress-free at the element's global displacements `p`.
    pub fn join_slab(&mut self, p: &Vec12) {
        match self {
            Self::TwoLayer(e) => e.join_slab(p),
        }
    }

    /// Sets the stress-free strains [[ε₀, κ₀] of the steel, of the slab's concrete, of the whole
    /// slab] [–, 1/mm].
    pub fn set_imposed(&mut self, imposed: [[f64; 2]; 3]) {
        match self {
            Self::TwoLayer(e) => e.set_imposed(imposed),
        }
    }

    /// Sets the time step (age of the committed state, Δt) [days] of the next trial states.
    pub fn set_increment(&mut self, increment: crate::material::Increment) {
        match self {
            Self::TwoLayer(e) => e.set_increment(increment),
        }
    }

    /// Takes away the connectors in [from, to] [mm] (positions within `tol`).
    pub fn remove_connectors(&mut self, zone: (f64, f64), tol: f64) {
        match self {
            Self::TwoLayer(e) => e.remove_connectors(zone, tol),
        }
    }

    /// Joins the absent connectors in [from, to] [mm] force-free at the displacements `p`.
    pub fn join_connectors(&mut self, p: &Vec12, zone: (f64, f64), tol: f64) {
        match self {
            Self::TwoLayer(e) => e.join_connectors(p, zone, tol),
        }
    }

    /// Connector points.
    pub fn connectors(&self) -> &[ConnectorPoint] {
        match self {
            Self::TwoLayer(e) => e.connectors(),
        }
    }

    /// Position ξ ∈ [0, 1] of integration point `i`.
    pub fn point_xi(&self, i: usize) -> f64 {
        match self {
            Self::TwoLayer(e) => e.point_xi(i),
        }
    }
}
