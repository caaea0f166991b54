//! Layer cross-sections: generalised strain e = [ε, κ] → stress resultant s = [N, M] with the
//! consistent 2×2 tangent k = ∂s/∂e (theory.md §1.3, §3).
//!
//! Conventions: ε is the axial strain of the layer's reference axis, κ = v'' the curvature,
//! N = ∫σ dA (tension positive), M = −∫yσ dA (sagging positive), so that an elastic layer has
//! N = EA ε, M = EI κ. One `Section` value lives at each integration point and carries its own
//! committed/trial state; `commit` and `revert` follow the trial/commit contract of the solver.

pub mod builders;
mod elastic;
mod fiber;

pub use elastic::ElasticSection;
pub use fiber::{Fiber, FiberSection};

/// 2-vector of generalised section strains or forces.
pub type Vec2 = [f64; 2];
/// 2×2 section tangent.
pub type Mat2 = [[f64; 2]; 2];

/// A cross-section at one integration point.
#[derive(Debug, Clone, PartialEq)]
pub enum Section {
    /// Linear elastic section.
    Elastic(ElasticSection),
    /// Fibre section with nonlinear laws.
    Fiber(FiberSection),
}

impl Section {
    /// Sets the trial generalised strain [ε, κ] (measured from the undeformed state; path-dependent
    /// laws measure their increment from the last committed state).
    pub fn set_trial(&mut self, e: Vec2) {
        match self {
            Self::Elastic(s) => s.set_trial(e),
            Self::Fiber(s) => s.set_trial(e),
        }
    }

    /// Stress resultants [N (N), M (N·mm)] at the trial state.
    pub fn force(&self) -> Vec2 {
        match self {
            Self::Elastic(s) => s.force(),
            Self::Fiber(s) => s.force(),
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
