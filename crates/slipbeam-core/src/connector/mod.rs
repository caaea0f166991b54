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
//! Either may fracture ([`fracture`]): beyond an ultimate slip the force of the model drops to
//! zero or a residual, driven by |s| (uncoupled) or by √(s² + ⟨g⟩²) (coupled).

mod coupled;
mod fracture;

pub use coupled::{CircularInteraction, CoupledState};
pub use fracture::{DamageState, Fracture, FractureState, DEFAULT_DROP_FRACTION, DEFAULT_ULTIMATE_SLIP};

use crate::material::{Increment, Status, UniState, UniaxialLaw};

/// 2×2 connector tangent ∂[D, V]/∂[s, g].
pub type Mat2 = [[f64; 2]; 2];

/// Connector model at one interface point.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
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
        /// Fracture (none: the connector never breaks).
        fracture: Option<FractureState>,
    },
}

/// Two uniaxial laws with their histories.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Uncoupled {
    shear: UniaxialLaw,
    uplift: UniaxialLaw,
    committed: [UniState; 2],
    trial: [UniState; 2],
    fracture: Option<FractureState>,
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
            fracture: None,
        })
    }

    /// Coupled connector.
    pub fn coupled(law: CircularInteraction) -> Self {
        let s = law.initial_state();
        Self::Coupled {
            law,
            committed: s,
            trial: s,
            fracture: None,
        }
    }

    /// The connector breaking by `fracture` ([`fracture`]), from its virgin state.
    pub fn with_fracture(mut self, fracture: Fracture) -> Self {
        let state = FractureState::new(fracture, self.unbroken_force(), self.unbroken_tangent());
        match &mut self {
            Self::Uncoupled(u) => u.fracture = Some(state),
            Self::Coupled { fracture, .. } => *fracture = Some(state),
        }
        self
    }

    /// The fracture parameters, if the connector can break.
    pub fn fracture(&self) -> Option<Fracture> {
        self.fracture_state().map(|f| f.law)
    }

    fn fracture_state(&self) -> Option<&FractureState> {
        match self {
            Self::Uncoupled(u) => u.fracture.as_ref(),
            Self::Coupled { fracture, .. } => fracture.as_ref(),
        }
    }

    /// [D, V] of the unbroken model at the trial state.
    fn unbroken_force(&self) -> [f64; 2] {
        match self {
            Self::Uncoupled(u) => [u.trial[0].sig, u.trial[1].sig],
            Self::Coupled { trial, .. } => trial.sig,
        }
    }

    /// Tangent of the unbroken model at the trial state.
    fn unbroken_tangent(&self) -> Mat2 {
        match self {
            Self::Uncoupled(u) => [[u.trial[0].tan, 0.0], [0.0, u.trial[1].tan]],
            Self::Coupled { trial, .. } => trial.tan,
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
                ];
                if let Some(f) = &mut u.fracture {
                    let sig = [u.trial[0].sig, u.trial[1].sig];
                    let tan = [[u.trial[0].tan, 0.0], [0.0, u.trial[1].tan]];
                    // ρ = |s|; at s = 0 (ρ cannot grow there) the direction does not matter
                    f.set_trial(slip.abs(), [slip.signum(), 0.0], sig, tan);
                }
            }
            Self::Coupled {
                law,
                committed,
                trial,
                fracture,
            } => {
                *trial = law.trial(committed, slip, gap);
                if let Some(f) = fracture {
                    // ρ = √(s² + ⟨g⟩²), ∂ρ/∂[s, g] = [s, ⟨g⟩]/ρ (0 at ρ = 0, where ρ cannot grow)
                    let gp = gap.max(0.0);
                    let rho = slip.hypot(gp);
                    let drho = if rho > 0.0 { [slip / rho, gp / rho] } else { [0.0; 2] };
                    f.set_trial(rho, drho, trial.sig, trial.tan);
                }
            }
        }
    }

    /// [D, V] at the trial state.
    pub fn force(&self) -> [f64; 2] {
        match self.fracture_state() {
            Some(f) => f.trial.sig,
            None => self.unbroken_force(),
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
        match self.fracture_state() {
            Some(f) => f.trial.tan,
            None => self.unbroken_tangent(),
        }
    }

    /// The energy the connector gives back when it unloads from the trial state to zero force,
    /// ψ [N·mm/mm smeared, N·mm per stud].
    ///
    /// Unbroken: the sum over the two directions of what each gives back, ψ⁰ᵢ: by its uniaxial
    /// law ([`UniaxialLaw::stored_energy`]) for the uncoupled model; σᵢ²/(2kᵢ) with the elastic
    /// stiffness of the circular interaction (k_s; k_v in tension, the compression stiffness in
    /// compression, none when it is 0) for the coupled one. Breaking ([`fracture`]): a damaged
    /// component unloads along (1 − ω) times its unbroken law, so ψ = Σᵢ mᵢ ψ⁰ᵢ with
    /// mᵢ = 1 − ω where the damage acts (shear, tension) and 1 where it does not.
    pub fn stored_energy(&self) -> f64 {
        let psi0 = match self {
            Self::Uncoupled(u) => [u.shear.stored_energy(&u.trial[0]), u.uplift.stored_energy(&u.trial[1])],
            Self::Coupled { law, trial, .. } => {
                let k = [
                    law.ks,
                    if trial.sig[1] > 0.0 {
                        law.kv
                    } else {
                        law.compression_stiffness
                    },
                ];
                std::array::from_fn(|i| {
                    if k[i] > 0.0 {
                        0.5 * trial.sig[i] * trial.sig[i] / k[i]
                    } else {
                        0.0
                    }
                })
            }
        };
        let Some(f) = self.fracture_state() else {
            return psi0[0] + psi0[1];
        };
        let (omega, sig0) = (f.law.damage(f.trial.kappa).0, self.unbroken_force());
        (0..2)
            .map(|i| {
                if FractureState::damages(i, sig0) {
                    (1.0 - omega) * psi0[i]
                } else {
                    psi0[i]
                }
            })
            .sum()
    }

    /// Largest slip measure reached κ [mm] at the trial state (|s| uncoupled, √(s² + ⟨g⟩²)
    /// coupled), if the connector can break.
    pub fn largest_slip(&self) -> Option<f64> {
        self.fracture_state().map(|f| f.trial.kappa)
    }

    /// Status of the shear and uplift behaviour (coupled: both yielded once γ > 0); both
    /// [`Status::Fractured`] once the drop has started (κ > s_u): a broken stud carries neither.
    /// A connector whose shear law is elastic goes from [`Status::Elastic`] straight to
    /// [`Status::Fractured`]: it never yields, so the events list its fracture without a yield
    /// (not a defect: the status is the law's, and a linear law has no yield point).
    pub fn status(&self) -> (Status, Status) {
        if self.fracture_state().is_some_and(FractureState::fractured) {
            return (Status::Fractured, Status::Fractured);
        }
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
            Self::Uncoupled(u) => {
                u.committed = u.trial;
                u.fracture.iter_mut().for_each(FractureState::commit);
            }
            Self::Coupled {
                committed,
                trial,
                fracture,
                ..
            } => {
                *committed = *trial;
                fracture.iter_mut().for_each(FractureState::commit);
            }
        }
    }

    /// Returns to the last committed state.
    pub fn revert(&mut self) {
        match self {
            Self::Uncoupled(u) => {
                u.trial = u.committed;
                u.fracture.iter_mut().for_each(FractureState::revert);
            }
            Self::Coupled {
                committed,
                trial,
                fracture,
                ..
            } => {
                *trial = *committed;
                fracture.iter_mut().for_each(FractureState::revert);
            }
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

    use crate::material::{Bilinear, TensionPlastic, UniaxialLaw};

    /// Elastic–perfectly plastic shear (k = 100, D_u = 50: yield at s = 0.5 mm) and
    /// tension-plastic uplift (k_v = 300, V_u = 30, k_c = 300) breaking at s_u = 2 mm over
    /// Δs = 0.5 mm to r.
    fn breaking(residual: f64) -> Connector {
        Connector::uncoupled(
            UniaxialLaw::Bilinear(Bilinear {
                e: 100.0,
                fy: 50.0,
                eh: 0.0,
            }),
            UniaxialLaw::TensionPlastic(TensionPlastic {
                k: 300.0,
                vu: 30.0,
                kc: 300.0,
            }),
        )
        .with_fracture(Fracture {
            su: 2.0,
            drop: 0.5,
            residual,
        })
    }

    fn breaking_stud() -> Connector {
        let Connector::Coupled { law, .. } = stud() else {
            unreachable!()
        };
        Connector::coupled(CircularInteraction {
            compression_stiffness: 125.0,
            ..law
        })
        .with_fracture(Fracture {
            su: 1.5,
            drop: 0.4,
            residual: 0.1,
        })
    }

    /// Follows `path` of (s, g), committing at every point; at every point the 2×2 tangent
    /// matches central differences of the trial forces from the same committed state.
    fn check_tangent_path(mut c: Connector, path: &[(f64, f64)]) {
        let h = 1e-7;
        let inc = &Increment::STATIC;
        for &(s, g) in path {
            c.set_trial(s, g, inc);
            let (f, t) = (c.force(), c.tangent());
            for j in 0..2 {
                let d = |x: f64| if j == 0 { (s + x, g) } else { (s, g + x) };
                let (sp, gp) = d(h);
                c.set_trial(sp, gp, inc);
                let fp = c.force();
                let (sm, gm) = d(-h);
                c.set_trial(sm, gm, inc);
                let fm = c.force();
                for i in 0..2 {
                    let fd = (fp[i] - fm[i]) / (2.0 * h);
                    assert!(
                        (fd - t[i][j]).abs() <= 1e-5 * 300.0,
                        "({s}, {g}): C[{i}][{j}] = {} vs FD {fd}",
                        t[i][j]
                    );
                }
            }
            // the trial is computed from the committed state alone: repeatable bit for bit
            c.set_trial(s, g, inc);
            assert_eq!((c.force(), c.tangent()), (f, t));
            c.commit();
        }
    }

    /// (s, g) [mm] through every branch of the uncoupled breaking connector (k = 100, D_u = 50,
    /// s_u = 2, Δs = 0.5): elastic, plastic, on the drop (with tension and with the gap
    /// closed), unloading and reverse loading after partial damage, reloading below and past κ,
    /// fully broken, the drop driven from the negative side.
    const UNCOUPLED_PATH: [(f64, f64); 15] = [
        (0.3, 0.05),
        (1.0, 0.05),
        (1.9, -0.01),
        (2.1, 0.05),
        (2.3, -0.02),
        (1.8, 0.05),
        (0.5, 0.05),
        (-0.3, 0.04),
        (1.0, 0.05),
        (2.2, 0.05),
        (2.4, 0.02),
        (2.7, 0.05),
        (3.5, -0.01),
        (-2.0, 0.05),
        (-3.7, 0.05),
    ];

    /// (s, g) [mm] through every branch of the coupled breaking stud (s_u = 1.5, Δs = 0.4):
    /// plastic before s_u, on the drop in tension, with the gap closed, unloading, reloading,
    /// fully broken.
    const COUPLED_PATH: [(f64, f64); 10] = [
        (0.8, 0.15),
        (1.3, 0.3),
        (1.5, 0.4),
        (1.55, 0.5),
        (1.0, 0.1),
        (1.7, -0.1),
        (1.2, 0.6),
        (1.75, 0.3),
        (2.2, 0.3),
        (-2.5, 0.2),
    ];

    /// Follows `path` of (s, g) in `n` straight substeps per segment, committing at every
    /// substep: ψ ≥ 0 and D = ∫[D, V]·d[s, g] − ψ never decreases by more than the error of the
    /// trapezoidal work across a kink (stiffnesses ≤ `scale`). Returns D at the end.
    fn check_energy_path(mut c: Connector, path: &[(f64, f64)], n: usize, scale: f64) -> f64 {
        let (mut at, mut w, mut d_prev) = ((0.0, 0.0), 0.0, 0.0);
        let mut force = c.force();
        for &(s1, g1) in path {
            let from = at;
            for k in 1..=n {
                let t = k as f64 / n as f64;
                let (s, g) = (from.0 + (s1 - from.0) * t, from.1 + (g1 - from.1) * t);
                c.set_trial(s, g, &Increment::STATIC);
                let (psi, f) = (c.stored_energy(), c.force());
                assert!(psi >= 0.0, "({s}, {g}): stored energy {psi} < 0");
                let (ds, dg) = (s - at.0, g - at.1);
                w += 0.5 * ((force[0] + f[0]) * ds + (force[1] + f[1]) * dg);
                let d = w - psi;
                let tol = 0.25 * scale * (ds * ds + dg * dg) + 1e-9 * (w.abs() + psi.abs());
                assert!(d >= d_prev - tol, "({s}, {g}): dissipated {d} after {d_prev}");
                (d_prev, at, force) = (d, (s, g), f);
                c.commit();
            }
        }
        d_prev
    }

    /// The stored energy of every model on every branch of the tangent tests (uncoupled and
    /// coupled, unbroken and breaking); hand calculation: a connector broken to zero force has
    /// dissipated all the work done on it.
    #[test]
    fn stored_energy_on_every_branch() {
        check_energy_path(breaking(0.2), &UNCOUPLED_PATH, 20, 300.0);
        check_energy_path(breaking_stud(), &COUPLED_PATH, 20, 300.0);
        check_energy_path(stud(), &COUPLED_PATH, 20, 300.0);
        // hand (k = 100, D_u = 50, s_u = 2, Δs = 0.5, r = 0; uplift k_v = 300 at g = 0.05,
        // V = 15): shear ½·50·0.5 + 50·1.5 + ½·50·0.5 = 100, uplift ½·15·0.05 = 0.375 given up
        // when the stud breaks; the path stops at the kinks (yield, s_u, s_u + Δs)
        let path = [(0.0, 0.05), (0.5, 0.05), (2.0, 0.05), (2.5, 0.05), (3.0, 0.05)];
        let d = check_energy_path(breaking(0.0), &path, 20, 300.0);
        assert!((d - 100.375).abs() < 1e-9, "broken stud: dissipated {d}, hand 100.375");
    }

    /// Before s_u (elastic, plastic), on the drop (with tension and with the gap closed),
    /// unloading and reverse loading after partial damage, reloading below and past κ, fully
    /// broken with a residual, and the drop driven from the negative side.
    #[test]
    fn uncoupled_fracture_tangent_on_every_branch() {
        check_tangent_path(breaking(0.2), &UNCOUPLED_PATH);
    }

    /// The same branches for the coupled model on ρ = √(s² + ⟨g⟩²) (s_u = 1.5, Δs = 0.4,
    /// r = 0.1): plastic before s_u, on the drop in tension (ρ grows through s and g), with the
    /// gap closed, unloading, reloading, fully broken.
    #[test]
    fn coupled_fracture_tangent_on_every_branch() {
        check_tangent_path(breaking_stud(), &COUPLED_PATH);
    }

    /// Monotonic slip: the backbone min(k s, D_u) up to s_u, then the linear drop
    /// D = D_u (1 − (1 − r)(s − s_u)/Δs) to r D_u at s_u + Δs, constant after (k = 100,
    /// D_u = 50, s_u = 2, Δs = 0.5); the uplift tension is scaled by the same factor, the
    /// compression is not; status Fractured past s_u.
    #[test]
    fn uncoupled_backbone_then_linear_drop() {
        for r in [0.0, 0.2] {
            let mut c = breaking(r);
            for i in 1..=80 {
                let s = 0.05 * i as f64;
                c.set_trial(s, 0.05, &Increment::STATIC);
                let factor = if s <= 2.0 {
                    1.0
                } else if s < 2.5 {
                    1.0 - (1.0 - r) * (s - 2.0) / 0.5
                } else {
                    r
                };
                let d = (100.0 * s).min(50.0) * factor;
                assert!((c.force()[0] - d).abs() < 1e-9, "s = {s}: D = {:?} vs {d}", c.force());
                assert!((c.force()[1] - 15.0 * factor).abs() < 1e-9);
                let fractured = s > 2.0 + 1e-12;
                assert_eq!(c.status().0 == Status::Fractured, fractured, "s = {s}");
                c.commit();
            }
            // compression of the interface is not the stud's: untouched by the damage
            c.set_trial(4.0, -0.1, &Increment::STATIC);
            assert!((c.force()[1] + 30.0).abs() < 1e-12);
            assert_eq!(c.largest_slip(), Some(4.0));
        }
    }

    /// A discarded trial leaves everything as committed; reverting restores the committed
    /// forces; a trial is never accumulated: reaching 2.3 in one trial or after a discarded
    /// trial at 2.1 gives the same state, and damage only grows on commit.
    #[test]
    fn fracture_commit_and_revert() {
        for (mut c, below, on, further) in [(breaking(0.0), 1.8, 2.1, 2.3), (breaking_stud(), 1.3, 1.55, 1.7)] {
            c.set_trial(below, 0.1, &Increment::STATIC);
            c.commit();
            let committed = c.clone();
            c.set_trial(further, 0.1, &Increment::STATIC);
            let direct = c.clone();
            c.revert();
            assert_eq!(c, committed);
            c.set_trial(on, 0.1, &Increment::STATIC);
            c.set_trial(further, 0.1, &Increment::STATIC);
            assert_eq!(c, direct);
            assert_eq!(c.status(), (Status::Fractured, Status::Fractured));
            c.revert();
            assert_ne!(c.status().0, Status::Fractured);
            // back below: no damage was kept from the discarded trials
            c.set_trial(1.0, 0.1, &Increment::STATIC);
            let mut fresh = committed.clone();
            fresh.set_trial(1.0, 0.1, &Increment::STATIC);
            assert_eq!(c, fresh);
        }
    }

    /// Coupled, pure shear (g = 0): the elastic–perfectly plastic law (k_s = 250, D_u = 255)
    /// then the drop on ρ = |s| from s_u = 1.5 over 0.4 to r D_u = 25.5.
    #[test]
    fn coupled_pure_shear_drop() {
        let mut c = breaking_stud();
        for (s, d) in [
            (1.0, 250.0),
            (1.5, 255.0),
            (1.7, 255.0 * (1.0 - 0.9 * 0.5)),
            (2.5, 25.5),
        ] {
            c.set_trial(s, 0.0, &Increment::STATIC);
            assert!((c.force()[0] - d).abs() < 1e-9, "s = {s}: {:?} vs {d}", c.force());
            c.commit();
        }
    }
}
