//! Layer cross-sections: generalised strain e = [ε, κ] → stress resultant s = [N, M] with the
//! consistent 2×2 tangent k = ∂s/∂e (theory.md §1.3, §3).
//!
//! Conventions: ε is the axial strain of the layer's reference axis, κ = v'' the curvature,
//! N = ∫σ dA (tension positive), M = −∫yσ dA (sagging positive), so that an elastic layer has
//! N = EA ε, M = EI κ. One `Section` value lives at each integration point and carries its own
//! committed/trial state; `commit` and `revert` follow the trial/commit contract of the solver.
//!
//! Imposed strains (shrinkage, thermal strain, later creep) are strains the layer undergoes
//! without stress. [`Imposed`] gives them as a field linear over the depth, ε₀ − y κ₀, with the
//! kinematics of the total strain (theory.md §1.2): the stress-producing (mechanical) strain of a
//! fibre at height y is
//!
//! ε_f = (ε − ε₀) − y (κ − κ₀),
//!
//! so an elastic layer gives N = EA (ε − ε₀), M = EI (κ − κ₀). Signs as for ε and κ: ε₀ > 0 is
//! an extension (shrinkage is ε₀ < 0), κ₀ > 0 shortens the top fibres (sagging). A layer free
//! to deform takes ε = ε₀, κ = κ₀ without forces; a restrained one (ε = κ = 0) gets
//! N = −EA ε₀ (tension under shrinkage) and M = −EI κ₀.

pub mod builders;
pub mod creep;
mod elastic;
mod fiber;

pub use elastic::ElasticSection;
pub use fiber::{Fiber, FiberSection};

use crate::material::{Increment, Limited};

/// 2-vector of generalised section strains or forces.
pub type Vec2 = [f64; 2];
/// 2×2 section tangent.
pub type Mat2 = [[f64; 2]; 2];

/// A strain field imposed on a layer that produces no stress by itself: ε_imp(y) = ε₀ − y κ₀
/// (y upward from the layer's reference axis). See the module documentation for the signs.
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize, serde::Deserialize)]
pub struct Imposed {
    /// Uniform imposed strain ε₀ of the reference axis (extension positive; shrinkage ε_cs < 0).
    pub eps: f64,
    /// Imposed curvature κ₀ [1/mm] (same sign as κ: positive shortens the top fibres), e.g. for
    /// a temperature varying linearly over the depth h with T_top − T_bottom = ΔT:
    /// κ₀ = −α_T ΔT/h (a warmer top extends the top fibres).
    pub kappa: f64,
    /// A further field [ε₀, κ₀] that only the concrete fibres take (shrinkage: the rebars do
    /// not shrink, so they restrain it); an elastic section, which has no rebars, takes it
    /// whole.
    pub concrete: [f64; 2],
}

impl Imposed {
    /// No imposed strain.
    pub const NONE: Self = Self {
        eps: 0.0,
        kappa: 0.0,
        concrete: [0.0; 2],
    };
}

/// A cross-section at one integration point.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub enum Section {
    /// Linear elastic section.
    Elastic(ElasticSection),
    /// Fibre section with nonlinear laws.
    Fiber(FiberSection),
}

impl Section {
    /// The section at an integration point whose crack band is `lp` [mm] long
    /// ([`FiberSection::at_length`]; an elastic section is the same everywhere).
    pub fn at_length(&self, lp: f64) -> Self {
        match self {
            Self::Elastic(_) => self.clone(),
            Self::Fiber(s) => Self::Fiber(s.at_length(lp)),
        }
    }

    /// The section with its concrete fibres creeping by `layer` ([`FiberSection::with_creep`]);
    /// an elastic section as it is (a time-dependent slab is a fibre section: the model's checks).
    pub fn with_creep(self, layer: std::sync::Arc<creep::LayerCreep>) -> Self {
        match self {
            Self::Fiber(s) => Self::Fiber(s.with_creep(layer)),
            other => other,
        }
    }

    /// The softening branches the section's laws have to limit at a point of length `lp` [mm]
    /// ([`FiberSection::limits_at`]; none for an elastic section).
    pub fn limits_at(&self, lp: f64) -> Limited {
        match self {
            Self::Elastic(_) => Limited::default(),
            Self::Fiber(s) => s.limits_at(lp),
        }
    }

    /// Sets the trial generalised strain [ε, κ] (total, measured from the undeformed state;
    /// path-dependent laws measure their increment from the last committed state) with the strain
    /// field `imposed` on the layer at the trial state, over the step `inc`. The section responds
    /// to the mechanical strain e − [ε₀, κ₀].
    pub fn set_trial(&mut self, e: Vec2, imposed: &Imposed, inc: &Increment) {
        match self {
            Self::Elastic(s) => s.set_trial(e, imposed),
            Self::Fiber(s) => s.set_trial(e, imposed, inc),
        }
    }

    /// Stress resultants [N (N), M (N·mm)] at the trial state.
    pub fn force(&self) -> Vec2 {
        match self {
            Self::Elastic(s) => s.force(),
            Self::Fiber(s) => s.force(),
        }
    }

    /// The energy per unit length the section gives back when it unloads from the trial state
    /// to zero stress [N·mm/mm = N]: the sum of its fibres'
    /// ([`crate::material::UniaxialLaw::stored_energy`]), ½ Σ·e for an elastic section.
    pub fn stored_energy(&self) -> f64 {
        match self {
            Self::Elastic(s) => s.stored_energy(),
            Self::Fiber(s) => s.stored_energy(),
        }
    }

    /// Consistent tangent ∂[N, M]/∂[ε, κ] at the trial state.
    pub fn tangent(&self) -> Mat2 {
        match self {
            Self::Elastic(s) => s.tangent(),
            Self::Fiber(s) => s.tangent(),
        }
    }

    /// Accepts the trial state.
    pub fn commit(&mut self) {
        match self {
            Self::Elastic(s) => s.commit(),
            Self::Fiber(s) => s.commit(),
        }
    }

    /// Returns to the last committed state.
    pub fn revert(&mut self) {
        match self {
            Self::Elastic(s) => s.revert(),
            Self::Fiber(s) => s.revert(),
        }
    }
}
