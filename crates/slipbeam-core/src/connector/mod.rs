//! Shear connection laws: slip s and gap g → shear flow D [N/mm] and normal force V [N/mm]
//! with the consistent 2×2 tangent (theory.md §4–5). Smeared along the interface: forces per unit
//! length, stiffnesses per unit length (N/mm²).
//!
//! Signs: s > 0 when the slab underside moves in +x relative to the steel top; g > 0 is
//! separation. D is conjugate to s and V to g, so V > 0 resists separation.

mod linear;

pub use linear::LinearLaw;

/// 2×2 connector tangent ∂[D, V]/∂[s, g].
pub type Mat2 = [[f64; 2]; 2];

/// Connector model at one interface point. More laws (nonlinear shear, tension-only uplift,
/// coupled circular interaction) come as further variants or law kinds.
#[derive(Debug, Clone, PartialEq)]
pub enum Connector {
    /// Independent shear and uplift laws.
    Uncoupled {
        /// D(s).
        shear: LinearLaw,
        /// V(g).
        uplift: LinearLaw,
    },
}

impl Connector {
    /// Sets the trial slip [mm] and gap [mm].
    pub fn set_trial(&mut self, slip: f64, gap: f64) {
        match self {
            Self::Uncoupled { shear, uplift } => {
                shear.set_trial(slip);
                uplift.set_trial(gap);
            }
        }
    }

    /// [D, V] at the trial state [N/mm].
    pub fn force(&self) -> [f64; 2] {
        match self {
            Self::Uncoupled { shear, uplift } => [shear.force(), uplift.force()],
        }
    }

    /// Consistent tangent at the trial state [N/mm²].
    pub fn tangent(&self) -> Mat2 {
        match self {
            Self::Uncoupled { shear, uplift } => [[shear.tangent(), 0.0], [0.0, uplift.tangent()]],
        }
    }

    /// Accepts the trial state.
    pub fn commit(&mut self) {
        match self {
            Self::Uncoupled { shear, uplift } => {
                shear.commit();
                uplift.commit();
            }
        }
    }

    /// Returns to the last committed state.
    pub fn revert(&mut self) {
        match self {
            Self::Uncoupled { shear, uplift } => {
                shear.revert();
                uplift.revert();
            }
        }
    }
}
