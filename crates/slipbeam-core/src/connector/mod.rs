//! Shear connection at one interface point: slip s and gap g → shear D and normal force V with
//! the consistent 2×2 tangent (theory.md §4–5). Smeared connectors work per unit length
//! (D, V in N/mm, stiffness N/mm²); discrete studs per stud (N, N/mm), the element weighting
//! them by the number of studs in the row.
//!
//! Signs: s > 0 when the slab underside moves in +x relative to the steel top; g > 0 is
//! separation. D is conjugate to s and V to g, so V > 0 resists separation.
//!
//! Two models: uncoupled (independent uniaxial laws D(s) and V(g) of crate::material, each with
//! committed/trial history) and coupled (circular shear–tension interaction, [`coupled`]).

mod coupled;

pub use coupled::{CircularInteraction, CoupledState};

use crate::material::{Increment, Status, UniState, UniaxialLaw};

/// 2×2 connector tangent ∂[D, V]/∂[s, g].
pub type Mat2 = [[f64; 2]; 2];

/// Connector model at one interface point.
#[derive(Debug, Clone, PartialEq)]
pub enum Connector {
    /// Independent laws D(s) and V(g).
    Uncoupled(Uncoupled),
    /// Circular shear–tension interaction.
    Coupled {
        /// Parameters.
        law: CircularInteraction,
        /// Committed state.
        committed: CoupledState,
        /// Trial state.
        trial: CoupledState,
    },
}

/// Two uniaxial laws with their histories.
#[derive(Debug, Clone, PartialEq)]
pub struct Uncoupled {
    shear: UniaxialLaw,
    uplift: UniaxialLaw,
    committed: [UniState; 2],
    trial: [UniState; 2],
}

impl Connector {
    /// Uncoupled connector with shear law D(s) and uplift law V(g).
    pub fn uncoupled(shear: UniaxialLaw, uplift: UniaxialLaw) -> Self {
        let s = [shear.initial_state(), uplift.initial_state()];
        Self::Uncoupled(Uncoupled {
            shear,
            uplift,
            committed: s,
            trial: s,
        })
    }

    /// Coupled connector.
    pub fn coupled(law: CircularInteraction) -> Self {
        let s = law.initial_state();
        Self::Coupled {
            law,
            committed: s,
            trial: s,
        }
    }

    /// Initial stiffnesses (k_s, k_v).
    pub fn initial_stiffness(&self) -> (f64, f64) {
        match self {
            Self::Uncoupled(u) => (u.shear.initial_modulus(), u.uplift.initial_modulus()),
            Self::Coupled { law, .. } => (law.ks, law.kv),
        }
    }

    /// Sets the trial slip [mm] and gap [mm] over the step `inc` (passed to the uniaxial laws;
    /// the circular interaction is rate-independent).
    pub fn set_trial(&mut self, slip: f64, gap: f64, inc: &Increment) {
        match self {
            Self::Uncoupled(u) => {
                u.trial = [
                    u.shear.trial(&u.committed[0], slip, inc),
                    u.uplift.trial(&u.committed[1], gap, inc),
                ]
            }
            Self::Coupled { law, committed, trial } => *trial = law.trial(committed, slip, gap),
        }
    }

    /// [D, V] at the trial state.
    pub fn force(&self) -> [f64; 2] {
        match self {
            Self::Uncoupled(u) => [u.trial[0].sig, u.trial[1].sig],
            Self::Coupled { trial, .. } => trial.sig,
        }
    }

    /// Slip and gap of the trial state [mm].
    pub fn strains(&self) -> (f64, f64) {
        match self {
            Self::Uncoupled(u) => (u.trial[0].eps, u.trial[1].eps),
            Self::Coupled { trial, .. } => (trial.eps[0], trial.eps[1]),
        }
    }

    /// Consistent tangent at the trial state.
    pub fn tangent(&self) -> Mat2 {
        match self {
            Self::Uncoupled(u) => [[u.trial[0].tan, 0.0], [0.0, u.trial[1].tan]],
            Self::Coupled { trial, .. } => trial.tan,
        }
    }

    /// Status of the shear and uplift behaviour (coupled: both yielded once γ > 0).
    pub fn status(&self) -> (Status, Status) {
        match self {
            Self::Uncoupled(u) => (u.shear.status(&u.trial[0]), u.uplift.status(&u.trial[1])),
            Self::Coupled { law, trial, .. } => {
                // one interaction surface: once the stud has yielded (γ > 0), a direction counts
                // as yielded if its utilisation |D|/D_u (V/V_u) is at least half the surface
                // radius, so a stud yielding in shear with a little tension is not reported as
                // yielded in uplift, and one yielding under both is reported in both
                let yielded = trial.plastic[2] > 0.0;
                let (d, v) = (trial.sig[0].abs() / law.du, trial.sig[1] / law.vu);
                let radius = d.hypot(v.max(0.0));
                let status = |u: f64| {
                    if yielded && u >= 0.5 * radius {
                        Status::Yielded
                    } else {
                        Status::Elastic
                    }
                };
                (status(d), status(v))
            }
        }
    }

    /// Accepts the trial state.
    pub fn commit(&mut self) {
        match self {
            Self::Uncoupled(u) => u.committed = u.trial,
            Self::Coupled { committed, trial, .. } => *committed = *trial,
        }
    }

    /// Returns to the last committed state.
    pub fn revert(&mut self) {
        match self {
            Self::Uncoupled(u) => u.trial = u.committed,
            Self::Coupled { committed, trial, .. } => *trial = *committed,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn stud() -> Connector {
        Connector::coupled(CircularInteraction {
            ks: 250.0,
            kv: 125.0,
            du: 255.0,
            vu: 319.0,
            hardening: None,
            compression_stiffness: 0.0,
        })
    }

    /// Shear beyond D_u with a little tension yields in shear only; tension beyond V_u with a
    /// little slip yields in uplift only; both large: both (elastic limits s = 1.02, g = 2.552 mm).
    #[test]
    fn coupled_status_names_the_yielding_direction() {
        let mut c = stud();
        c.set_trial(3.0, 0.2, &Increment::STATIC);
        assert_eq!(c.status(), (Status::Yielded, Status::Elastic));
        let mut c = stud();
        c.set_trial(0.1, 6.0, &Increment::STATIC);
        assert_eq!(c.status(), (Status::Elastic, Status::Yielded));
        let mut c = stud();
        c.set_trial(0.5, 0.5, &Increment::STATIC);
        assert_eq!(c.status(), (Status::Elastic, Status::Elastic));
        let mut c = stud();
        c.set_trial(2.0, 4.0, &Increment::STATIC);
        assert_eq!(c.status(), (Status::Yielded, Status::Yielded));
    }
}
