//! Shear connection at one interface point: slip s and gap g → shear D and normal force V with
//! the consistent 2×2 tangent (theory.md §4–5). Smeared connectors work per unit length
//! (D, V in N/mm, stiffness N/mm²); discrete studs per stud (N, N/mm), the element weighting
//! them by the number of studs in the row.
//!
//! Signs: s > 0 when the slab underside moves in +x relative to the steel top; g > 0 is
//! separation. D is conjugate to s and V to g, so V > 0 resists separation.
//!
//! The uncoupled model: independent uniaxial laws D(s) and V(g) (crate::material), each with
//! committed/trial history. (The coupled circular-interaction model comes as a second variant.)

mod coupled;

pub use coupled::{CircularInteraction, CoupledState};

use crate::material::{Status, UniState, UniaxialLaw};

/// 2×2 connector tangent ∂[D, V]/∂[s, g].
pub type Mat2 = [[f64; 2]; 2];

/// Connector model at one interface point.
#[derive(Debug, Clone, PartialEq)]
pub struct Connector {
    shear: UniaxialLaw,
    uplift: UniaxialLaw,
    committed: [UniState; 2],
    trial: [UniState; 2],
}

impl Connector {
    /// Uncoupled connector with shear law D(s) and uplift law V(g).
    pub fn uncoupled(shear: UniaxialLaw, uplift: UniaxialLaw) -> Self {
        let s = [shear.initial_state(), uplift.initial_state()];
        Self {
            shear,
            uplift,
            committed: s,
            trial: s,
        }
    }

    /// Initial stiffnesses (k_s, k_v).
    pub fn initial_stiffness(&self) -> (f64, f64) {
        (self.shear.initial_modulus(), self.uplift.initial_modulus())
    }

    /// Sets the trial slip [mm] and gap [mm].
    pub fn set_trial(&mut self, slip: f64, gap: f64) {
        self.trial = [
            self.shear.trial(&self.committed[0], slip),
            self.uplift.trial(&self.committed[1], gap),
        ];
    }

    /// [D, V] at the trial state.
    pub fn force(&self) -> [f64; 2] {
        [self.trial[0].sig, self.trial[1].sig]
    }

    /// Slip and gap of the trial state [mm].
    pub fn strains(&self) -> (f64, f64) {
        (self.trial[0].eps, self.trial[1].eps)
    }

    /// Consistent tangent at the trial state.
    pub fn tangent(&self) -> Mat2 {
        [[self.trial[0].tan, 0.0], [0.0, self.trial[1].tan]]
    }

    /// Status of the shear and uplift laws.
    pub fn status(&self) -> (Status, Status) {
        (self.shear.status(&self.trial[0]), self.uplift.status(&self.trial[1]))
    }

    /// Accepts the trial state.
    pub fn commit(&mut self) {
        self.committed = self.trial;
    }

    /// Returns to the last committed state.
    pub fn revert(&mut self) {
        self.trial = self.committed;
    }
}
