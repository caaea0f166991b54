//! Fracture of a connector: beyond an ultimate slip s_u the connector loses its force over a
//! linear drop of slip width Δs, to zero or to a residual fraction r of the force of its
//! (unbroken) law.
//!
//! Damage ω(κ), driven by the largest slip measure reached κ = max over the history of ρ
//! (ρ = |s| for the uncoupled model, ρ = √(s² + ⟨g⟩²) for the coupled model, ⟨g⟩ = max(g, 0),
//! slips and gaps in mm):
//!
//! ω(κ) = 0 for κ ≤ s_u, ω = (1 − r)(κ − s_u)/Δs for s_u < κ < s_u + Δs, ω = 1 − r beyond.
//!
//! The connector force is the force σ⁰ = [D⁰, V⁰] of the unbroken law (the uniaxial laws, or
//! the circular interaction, with their own history) scaled by (1 − ω): D = (1 − ω) D⁰, and
//! V = (1 − ω) V⁰ when V⁰ > 0 (a broken stud holds no tension), V = V⁰ when V⁰ ≤ 0 (the
//! compression of the interface is carried by the layers in contact, not by the stud).
//!
//! Consistent tangent, with C⁰ = ∂σ⁰/∂[s, g] and, while the damage grows (ρ > κ_n on the
//! drop), ω' = (1 − r)/Δs and ∂ρ/∂[s, g] = [s, ⟨g⟩]/ρ (uncoupled: [sign s, 0]):
//!
//! ∂σ_i/∂ε_j = (1 − ω) C⁰_ij − ω' σ⁰_i ∂ρ/∂ε_j   (rows scaled by the damage),
//!
//! with ω' = 0 when κ does not grow: unloading and reloading below κ_n follow the unbroken law
//! scaled by the fixed (1 − ω_n).
//!
//! Defaults (the `fracture` option of the model file): s_u = 6 mm, the characteristic slip
//! capacity δ_uk of a ductile stud (EN 1994-1-1 §6.6.1.1(5)), or the slip of the last point of a
//! multilinear (push-out) backbone; Δs = s_u / 10 (a numerical regularisation: the tests give
//! no width, the drop is short); r = 0.

/// Parameters of the drop.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Fracture {
    /// Ultimate slip s_u [mm] (> 0), where the drop starts.
    pub su: f64,
    /// Slip width Δs of the drop [mm] (> 0).
    pub drop: f64,
    /// Residual fraction r of the force after the drop (0 ≤ r < 1).
    pub residual: f64,
}

/// The default ultimate slip [mm]: the characteristic slip capacity δ_uk = 6 mm of a ductile
/// stud (EN 1994-1-1 §6.6.1.1(5)).
pub const DEFAULT_ULTIMATE_SLIP: f64 = 6.0;

/// The default width of the drop as a fraction of s_u.
pub const DEFAULT_DROP_FRACTION: f64 = 0.1;

impl Fracture {
    /// ω(κ) and dω/dκ (0 outside the drop).
    pub fn damage(&self, kappa: f64) -> (f64, f64) {
        let t = (kappa - self.su) / self.drop;
        if t <= 0.0 {
            (0.0, 0.0)
        } else if t < 1.0 {
            ((1.0 - self.residual) * t, (1.0 - self.residual) / self.drop)
        } else {
            (1.0 - self.residual, 0.0)
        }
    }
}

/// κ and the damaged response at one state.
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize, serde::Deserialize)]
pub struct DamageState {
    /// Largest slip measure reached κ [mm].
    pub kappa: f64,
    /// Damaged forces [D, V].
    pub sig: [f64; 2],
    /// Their consistent tangent.
    pub tan: super::Mat2,
}

/// Committed and trial damage of one connector.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct FractureState {
    /// Parameters.
    pub law: Fracture,
    /// Committed state.
    pub committed: DamageState,
    /// Trial state.
    pub trial: DamageState,
}

impl FractureState {
    /// The virgin state of a connector whose unbroken response is (`sig`, `tan`).
    pub fn new(law: Fracture, sig: [f64; 2], tan: super::Mat2) -> Self {
        let s = DamageState { kappa: 0.0, sig, tan };
        Self {
            law,
            committed: s,
            trial: s,
        }
    }

    /// Sets the trial state from the committed κ_n: slip measure `rho` [mm] with its gradient
    /// `drho` = ∂ρ/∂[s, g], unbroken forces `sig0` and tangent `tan0`.
    pub fn set_trial(&mut self, rho: f64, drho: [f64; 2], sig0: [f64; 2], tan0: super::Mat2) {
        let growing = rho > self.committed.kappa;
        let t = &mut self.trial;
        t.kappa = if growing { rho } else { self.committed.kappa };
        let (omega, slope) = self.law.damage(t.kappa);
        let slope = if growing { slope } else { 0.0 };
        for i in 0..2 {
            // the tension of the uplift force only; shear in both directions
            if Self::damages(i, sig0) {
                t.sig[i] = (1.0 - omega) * sig0[i];
                for j in 0..2 {
                    t.tan[i][j] = (1.0 - omega) * tan0[i][j] - slope * sig0[i] * drho[j];
                }
            } else {
                t.sig[i] = sig0[i];
                t.tan[i] = tan0[i];
            }
        }
    }

    /// Whether component `i` (0: shear, 1: normal force) of the unbroken force `sig0` is
    /// damaged: the shear always, the normal force in tension only.
    pub fn damages(i: usize, sig0: [f64; 2]) -> bool {
        i == 0 || sig0[1] > 0.0
    }

    /// Whether the drop has started (κ > s_u) at the trial state.
    pub fn fractured(&self) -> bool {
        self.trial.kappa > self.law.su
    }

    /// Accepts the trial state.
    pub fn commit(&mut self) {
        self.committed = self.trial;
    }

    /// Returns to the committed state.
    pub fn revert(&mut self) {
        self.trial = self.committed;
    }
}
