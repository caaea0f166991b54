//! Uniaxial laws σ(ε) with history, used by the fibres of the sections and, with
//! (slip, shear flow) or (gap, normal force) in place of (ε, σ), by the connectors.
//!
//! Contract (OpenSees-like, but functional): a law is immutable parameter data; the history lives
//! in a [`UniState`]. [`UniaxialLaw::trial`] computes the trial state at a new strain from the
//! *committed* state, so trial evaluations never accumulate; committing is copying the trial
//! state, reverting is dropping it. The returned tangent is the consistent dσ/dε of the
//! algorithm. Tension positive throughout.
//!
//! Every trial also receives the [`Increment`] it belongs to (its time step Δt), so that
//! rate-dependent laws (creep) can share the contract; the rate-independent laws ignore it.

mod backbone;
mod bilinear;
mod concrete;
pub mod crack_band;
pub mod creep;
mod ec2_table;
pub mod grades;
mod popovics;
mod tension_plastic;

pub use backbone::{Backbone, BackbonePlasticity};
pub use bilinear::Bilinear;
pub use concrete::{ConcreteEc2, TensionBranch, TensionSpec};
pub use crack_band::{CrackBand, Limited, RegularisationSpec};
pub use ec2_table::{ec2_k, ec2_table_3_1, Ec2Properties, FCM_MINUS_FCK};
pub use grades::{SteelGrade, StrengthClass};
pub use popovics::{Popovics, PopovicsSpec};
pub use tension_plastic::TensionPlastic;

/// The step a trial state belongs to.
///
/// Rate-independent laws (all the uniaxial laws) ignore it; the creep of the concrete fibres
/// ([`crate::section::creep`]) integrates its history over Δt = `dt` from the committed state at
/// the age `t`. Use [`Increment::STATIC`]
/// (or `Default`) for a step without time.
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize, serde::Deserialize)]
pub struct Increment {
    /// Time t [days] of the committed state: the age of the concrete (0 in an analysis
    /// without time).
    pub t: f64,
    /// Time step Δt [days] from the committed state to the trial state (≥ 0); 0 for a
    /// rate-independent (static) step.
    pub dt: f64,
}

impl Increment {
    /// A step without time (Δt = 0): what every rate-independent analysis passes.
    pub const STATIC: Self = Self { t: 0.0, dt: 0.0 };
}

/// History and response of one law at one point.
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize, serde::Deserialize)]
pub struct UniState {
    /// Strain (or slip, gap).
    pub eps: f64,
    /// Stress (or force per unit length, or force).
    pub sig: f64,
    /// Consistent tangent dσ/dε.
    pub tan: f64,
    /// Internal variables; their meaning is the law's (documented there).
    pub v: [f64; 3],
}

/// What a law has gone through, for outputs.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, serde::Serialize, serde::Deserialize)]
pub enum Status {
    /// Never left the elastic range.
    Elastic = 0,
    /// Concrete cracked in tension at some time.
    Cracked = 1,
    /// Plastic strain has developed (steel yielded, connector beyond its elastic limit).
    Yielded = 2,
    /// Concrete beyond the crushing strain ε_cu1.
    Crushed = 3,
    /// Connector past its ultimate slip: its force drops or has dropped (connector fracture).
    Fractured = 4,
}

/// σ = E ε, the history kept as it is.
#[inline]
fn elastic_trial(e: f64, c: &UniState, eps: f64) -> UniState {
    UniState {
        eps,
        sig: e * eps,
        tan: e,
        v: c.v,
    }
}

/// `visit(k, f(&states[k]))` for every state in turn: the loop of the `_each` methods of
/// [`UniaxialLaw`], written once, with `f` the law's own code (inlined per law kind).
macro_rules! for_each_state {
    ($states:expr, $visit:expr, $f:expr) => {
        for (k, s) in $states.iter().enumerate() {
            $visit(k, $f(s));
        }
    };
}

/// A uniaxial law (parameters only).
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub enum UniaxialLaw {
    /// σ = E ε.
    Elastic {
        /// Modulus.
        e: f64,
    },
    /// Elastic–plastic with linear kinematic hardening (perfectly plastic when the hardening
    /// slope is 0).
    Bilinear(Bilinear),
    /// Plasticity with isotropic hardening along a backbone curve (trilinear steel,
    /// multilinear, Ollgaard connector).
    Backbone(BackbonePlasticity),
    /// EN 1992-1-1 §3.1.5 concrete with tension softening.
    Concrete(ConcreteEc2),
    /// Popovics (1973) concrete with the unloading and tension rules of the EC2 law.
    Popovics(Popovics),
    /// Linear in compression, elastic–perfectly plastic in tension (uplift of studs).
    TensionPlastic(TensionPlastic),
}

impl UniaxialLaw {
    /// The law's name in words, for messages.
    pub fn name(&self) -> &'static str {
        match self {
            Self::Elastic { .. } => "elastic",
            Self::Bilinear(_) => "bilinear (elastic–plastic) steel",
            Self::Backbone(_) => "backbone (trilinear or multilinear)",
            Self::Concrete(_) => "EC2 concrete",
            Self::Popovics(_) => "Popovics (1973) concrete",
            Self::TensionPlastic(_) => "tension-plastic",
        }
    }

    /// The virgin state (zero strain) with its initial tangent.
    pub fn initial_state(&self) -> UniState {
        self.trial(&UniState::default(), 0.0, &Increment::STATIC)
    }

    /// Trial state at strain `eps` from the committed state `c`, over the step `inc`.
    pub fn trial(&self, c: &UniState, eps: f64, inc: &Increment) -> UniState {
        match self {
            Self::Elastic { e } => elastic_trial(*e, c, eps),
            Self::Bilinear(l) => l.trial(c, eps, inc),
            Self::Backbone(l) => l.trial(c, eps, inc),
            Self::Concrete(l) => l.trial(c, eps, inc),
            Self::Popovics(l) => l.trial(c, eps, inc),
            Self::TensionPlastic(l) => l.trial(c, eps, inc),
        }
    }

    /// The trial states of many points of this law at once, as [`UniaxialLaw::trial`] gives
    /// them: `trial[k]` at the strain `strain(k)` from `committed[k]`, then `visit(k, &trial[k])`.
    /// The law's kind is matched once for all the points, so that the loop over them runs
    /// with the law's own code inlined (the fibres of a section that share a law).
    #[inline]
    pub fn trial_each(
        &self,
        committed: &[UniState],
        trial: &mut [UniState],
        inc: &Increment,
        mut strain: impl FnMut(usize) -> f64,
        mut visit: impl FnMut(usize, &UniState),
    ) {
        macro_rules! each {
            ($law:expr) => {
                for (k, (t, c)) in trial.iter_mut().zip(committed).enumerate() {
                    *t = $law(c, strain(k));
                    visit(k, t);
                }
            };
        }
        match self {
            Self::Elastic { e } => each!(|c: &UniState, eps| elastic_trial(*e, c, eps)),
            Self::Bilinear(l) => each!(|c, eps| l.trial(c, eps, inc)),
            Self::Backbone(l) => each!(|c, eps| l.trial(c, eps, inc)),
            Self::Concrete(l) => each!(|c, eps| l.trial(c, eps, inc)),
            Self::Popovics(l) => each!(|c, eps| l.trial(c, eps, inc)),
            Self::TensionPlastic(l) => each!(|c, eps| l.trial(c, eps, inc)),
        }
    }

    /// The law at an integration point whose crack band is `lp` [mm] long
    /// ([`crack_band::band_length`]):
    /// a regularised concrete law sized for that length ([`crack_band`]) with the branches that
    /// had to be limited, or `None` when the law does not depend on the length.
    pub fn at_length(&self, lp: f64) -> Option<(Self, Limited)> {
        match self {
            Self::Concrete(l) if l.crack_band.is_some() => {
                let (l, lim) = l.at_length(lp);
                Some((Self::Concrete(l), lim))
            }
            Self::Popovics(l) if l.crack_band.is_some() => {
                let (l, lim) = l.at_length(lp);
                Some((Self::Popovics(l), lim))
            }
            _ => None,
        }
    }

    /// The strain at which the law stops being elastic (f_y/E of steel, the first point of a
    /// backbone whose first segment is its steepest), the default end of the tension stiffening
    /// of the concrete around a rebar of this law; `None` for the laws without one (elastic,
    /// concrete, tension-plastic, a backbone plastic from the first load).
    pub fn yield_strain(&self) -> Option<f64> {
        match self {
            Self::Bilinear(b) => Some(b.fy / b.e),
            Self::Backbone(b) => Some(b.elastic_limit()).filter(|&e| e > 0.0),
            Self::Elastic { .. } | Self::Concrete(_) | Self::Popovics(_) | Self::TensionPlastic(_) => None,
        }
    }

    /// The stress at which the law stops being elastic, where [`UniaxialLaw::yield_strain`] is
    /// given: f_y of steel, the stress of the backbone's first point [MPa].
    pub fn yield_stress(&self) -> Option<f64> {
        match self {
            Self::Bilinear(b) => Some(b.fy),
            Self::Backbone(b) => Some(b.elastic_limit_stress()).filter(|_| b.elastic_limit() > 0.0),
            Self::Elastic { .. } | Self::Concrete(_) | Self::Popovics(_) | Self::TensionPlastic(_) => None,
        }
    }

    /// The branch of a concrete law after cracking and its cracking strain ε_cr = f_ct/E;
    /// `None` for the other laws.
    pub fn tension_branch(&self) -> Option<(TensionBranch, f64)> {
        match self {
            Self::Concrete(l) => Some((l.tension, l.tension_branch().cracking_strain())),
            Self::Popovics(l) => Some((l.tension, l.tension_branch().cracking_strain())),
            _ => None,
        }
    }

    /// The law with the end ε_ts of a tension stiffening left to the rebars set to `end`
    /// ([`TensionBranch::with_stiffening_end`]); any other law as it is.
    pub fn with_stiffening_end(self, end: f64) -> Self {
        match self {
            Self::Concrete(l) => Self::Concrete(ConcreteEc2 {
                tension: l.tension.with_stiffening_end(end),
                ..l
            }),
            Self::Popovics(l) => Self::Popovics(Popovics {
                tension: l.tension.with_stiffening_end(end),
                ..l
            }),
            other => other,
        }
    }

    /// The energy the point gives back when it unloads from the trial state `s` to zero stress
    /// along the law's own unloading path, ψ [N·mm/mm³ = MPa for a fibre; N·mm/mm² for a smeared
    /// connector, N·mm for a stud].
    ///
    /// * elastic, steel (bilinear, backbone), tension-plastic: unloading with the elastic modulus
    ///   k (k_c of the tension-plastic law in compression; none when it is 0),
    ///   ψ = σ²/(2k);
    /// * concrete (EC2, Popovics): in compression unloading with E₀, ψ = σ²/(2E₀); in tension
    ///   along the secant to ε_pl (cracked or not: uncracked it is the line of modulus E),
    ///   ψ = ½ σ (ε − ε_pl).
    ///
    /// What the point has dissipated since the virgin state is then ∫σ dε − ψ ≥ 0, growing only
    /// where the law yields, softens or crushes (tested for every law). With it the path
    /// controls judge whether an increment dissipates (the refusal rule of
    /// [`crate::solver::control::dissipation`]).
    pub fn stored_energy(&self, s: &UniState) -> f64 {
        let mut psi = 0.0;
        self.stored_energy_each(std::slice::from_ref(s), |_, p| psi = p);
        psi
    }

    /// [`UniaxialLaw::stored_energy`] of many points of this law at once: `visit(k, ψ_k)` for
    /// each state in turn, with the law's kind matched once (as [`UniaxialLaw::trial_each`]).
    #[inline]
    pub fn stored_energy_each(&self, states: &[UniState], mut visit: impl FnMut(usize, f64)) {
        macro_rules! each {
            ($psi:expr) => {
                for_each_state!(states, visit, $psi)
            };
        }
        let unloading = |s: &UniState, k: f64| if k > 0.0 { 0.5 * s.sig * s.sig / k } else { 0.0 };
        match self {
            Self::Elastic { e } => each!(|s| unloading(s, *e)),
            Self::Bilinear(l) => each!(|s| unloading(s, l.e)),
            Self::Backbone(l) => {
                let k = l.initial_stiffness();
                each!(|s| unloading(s, k))
            }
            Self::TensionPlastic(l) => each!(|s: &UniState| unloading(s, if s.sig > 0.0 { l.k } else { l.kc })),
            Self::Concrete(l) => each!(|s| l.stored_energy(s)),
            Self::Popovics(l) => each!(|s| l.stored_energy(s)),
        }
    }

    /// The slope of the law at the origin in compression [MPa]: E₀ = 1.05 E_cm of the EC2
    /// concrete (its curve's initial slope, EN 1992-1-1 (3.14)), the initial modulus of the
    /// others. The modulus a creeping fibre's compliance refers to ([`crate::section::creep`]).
    pub fn compression_modulus(&self) -> f64 {
        match self {
            Self::Concrete(l) => l.e0(),
            other => other.initial_modulus(),
        }
    }

    /// Initial modulus (tangent at the virgin state).
    pub fn initial_modulus(&self) -> f64 {
        match self {
            Self::Elastic { e } => *e,
            Self::Bilinear(l) => l.e,
            Self::Backbone(l) => l.initial_stiffness(),
            Self::Concrete(l) => l.e,
            Self::Popovics(l) => l.ec,
            Self::TensionPlastic(l) => l.k,
        }
    }

    /// Whether the law is a concrete (it has a [`UniaxialLaw::compressive_strength`]): its fibres
    /// are reported as concrete.
    pub fn is_concrete(&self) -> bool {
        self.compressive_strength().is_some()
    }

    /// The compressive strength of a concrete law, as a magnitude [MPa] (f_cm of the EC2 law, f_c of
    /// the Popovics law), or
    /// `None` for the other laws.
    pub fn compressive_strength(&self) -> Option<f64> {
        match self {
            Self::Concrete(l) => Some(l.fcm),
            Self::Popovics(l) => Some(l.fc),
            Self::Elastic { .. } | Self::Bilinear(_) | Self::Backbone(_) | Self::TensionPlastic(_) => None,
        }
    }

    /// The secant modulus of a concrete law [MPa] in the sense of E_cm of EN 1992-1-1 §3.1.3(2)
    /// (from σ = 0 to 0.4 f_c; what EN 1994-1-1 §6.6.3.1 takes for the stud resistance): the
    /// E_cm parameter of the EC2 law, the secant of the Popovics curve; `None` for the other laws.
    pub fn secant_modulus(&self) -> Option<f64> {
        match self {
            Self::Concrete(l) => Some(l.e),
            Self::Popovics(l) => Some(l.secant_modulus()),
            Self::Elastic { .. } | Self::Bilinear(_) | Self::Backbone(_) | Self::TensionPlastic(_) => None,
        }
    }

    /// What the history `s` amounts to.
    pub fn status(&self, s: &UniState) -> Status {
        let mut status = Status::Elastic;
        self.status_each(std::slice::from_ref(s), |_, st| status = st);
        status
    }

    /// [`UniaxialLaw::status`] of many points of this law at once: `visit(k, status_k)` for
    /// each state in turn, with the law's kind matched once (as [`UniaxialLaw::trial_each`]).
    /// Elastic: always elastic; steel and tension-plastic: yielded once a plastic variable
    /// (v₀, v₁) is not zero; concrete: the law's own ([`ConcreteEc2::status`]).
    #[inline]
    pub fn status_each(&self, states: &[UniState], mut visit: impl FnMut(usize, Status)) {
        macro_rules! each {
            ($status:expr) => {
                for_each_state!(states, visit, $status)
            };
        }
        let plastic = |s: &UniState| {
            if s.v[0] != 0.0 || s.v[1] != 0.0 {
                Status::Yielded
            } else {
                Status::Elastic
            }
        };
        match self {
            Self::Elastic { .. } => each!(|_| Status::Elastic),
            Self::Bilinear(_) | Self::Backbone(_) | Self::TensionPlastic(_) => each!(plastic),
            Self::Concrete(l) => each!(|s| l.status(s)),
            Self::Popovics(l) => each!(|s| l.status(s)),
        }
    }
}

#[cfg(test)]
pub(crate) mod testing {
    //! Shared checks for the laws: tangent by central differences along a strain path, and
    //! commit/revert semantics.

    use super::{Increment, UniState, UniaxialLaw};

    /// Follows `path` (committing at every point) and, at every point, checks the tangent against
    /// central differences of the trial stress from the same committed state.
    pub fn check_path(law: &UniaxialLaw, path: &[f64], h: f64, tol: f64) {
        let mut c = law.initial_state();
        for &eps in path {
            let inc = &Increment::STATIC;
            let t = law.trial(&c, eps, inc);
            let sp = law.trial(&c, eps + h, inc).sig;
            let sm = law.trial(&c, eps - h, inc).sig;
            let fd = (sp - sm) / (2.0 * h);
            let scale = law.initial_modulus().abs().max(1e-12);
            assert!(
                (fd - t.tan).abs() <= tol * scale,
                "{law:?} at eps = {eps}: tangent {} vs FD {fd} (sig {})",
                t.tan,
                t.sig
            );
            // trial from the same committed state is repeatable bit for bit
            assert_eq!(law.trial(&c, eps, inc), t);
            c = t;
        }
    }

    /// Work ∫σ dε along the straight strain path from the committed state `c` to `to` in `n`
    /// trapezoids (committing at every point), with the end state.
    pub fn work(law: &UniaxialLaw, c: UniState, to: f64, n: usize) -> (f64, UniState) {
        let (mut w, mut s) = (0.0, c);
        let from = c.eps;
        for i in 1..=n {
            let t = law.trial(&s, from + (to - from) * i as f64 / n as f64, &Increment::STATIC);
            w += 0.5 * (s.sig + t.sig) * (t.eps - s.eps);
            s = t;
        }
        (w, s)
    }

    /// Along `path` (committing at every point, in `n` trapezoids per segment), the energy
    /// dissipated, D = ∫σ dε − ψ, never decreases (the second law: ψ is what the law gives back
    /// on unloading; step by step, within the error of the trapezoidal work). Returns D at the
    /// end.
    pub fn check_stored_energy(law: &UniaxialLaw, path: &[f64], n: usize) -> f64 {
        let (mut c, mut w, mut d_prev) = (law.initial_state(), 0.0, 0.0);
        let scale = law.initial_modulus().abs().max(1e-12);
        for &eps in path {
            let from = c.eps;
            for i in 1..=n {
                let e = from + (eps - from) * i as f64 / n as f64;
                let t = law.trial(&c, e, &Increment::STATIC);
                let psi = law.stored_energy(&t);
                assert!(psi >= 0.0, "{law:?} at eps = {e}: stored energy {psi} < 0");
                let step = t.eps - c.eps;
                w += 0.5 * (c.sig + t.sig) * step;
                let d = w - psi;
                // the trapezoidal work errs where the step crosses a kink (by at most
                // |Δtan| step²/8 ≤ scale step²/4) or a curve; the margin is far below the energy
                // an elastic unloading exchanges, which a wrong ψ would show as a loss
                let tol = 0.25 * scale * step * step + 1e-9 * (w.abs() + psi.abs());
                assert!(d >= d_prev - tol, "{law:?} at eps = {e}: dissipated {d} after {d_prev}");
                d_prev = d;
                c = t;
            }
        }
        d_prev
    }

    /// A state is only changed by committing: evaluating trials and discarding them leaves the
    /// committed state as it was, bit for bit.
    pub fn check_revert(law: &UniaxialLaw, path: &[f64]) {
        let mut c = law.initial_state();
        for &eps in path {
            let before: UniState = c;
            let inc = &Increment::STATIC;
            let _ = law.trial(&c, eps * 3.0, inc);
            let _ = law.trial(&c, -eps, inc);
            assert_eq!(before, c);
            c = law.trial(&c, eps, inc);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::testing::check_stored_energy;
    use super::*;

    /// Every law: D = ∫σ dε − ψ never decreasing along cyclic paths through every branch (a
    /// crack unloading along its secant, concrete unloading from crushing, steel reversing); D
    /// at the end against hand calculations.
    #[test]
    fn stored_energy_of_every_law() {
        let steel = UniaxialLaw::Bilinear(Bilinear {
            e: 200_000.0,
            fy: 400.0,
            eh: 0.0,
        });
        // hand: to ε = 0.004, W = ½·400·0.002 + 400·0.002 = 1.2, ψ = 400²/(2·200 000) = 0.4
        let d = check_stored_energy(&steel, &[0.004], 20);
        assert!((d - 0.8).abs() < 1e-9, "bilinear to 4 ‰: dissipated {d}, hand 0.8");
        let hardening = UniaxialLaw::Bilinear(Bilinear {
            e: 200_000.0,
            fy: 400.0,
            eh: 2000.0,
        });
        let trilinear = UniaxialLaw::Backbone(BackbonePlasticity::trilinear(200_000.0, 300.0, 0.01, 3000.0, 420.0));
        let cyclic = [0.001, 0.003, 0.001, -0.002, -0.004, 0.0, 0.012, 0.05, 0.02];
        for law in [UniaxialLaw::Elastic { e: 30_000.0 }, hardening, trilinear] {
            check_stored_energy(&law, &cyclic, 20);
        }
        for kc in [100.0, 0.0] {
            let uplift = UniaxialLaw::TensionPlastic(TensionPlastic { k: 100.0, vu: 30.0, kc });
            let d = check_stored_energy(&uplift, &[0.1, 0.6, 0.5, 0.3, -0.1, 0.2], 20);
            // hand: yield at g = 0.3, plastic gap 0.3 at 0.6: D = V_u·0.3 = 9
            assert!(
                (d - 9.0).abs() < 1e-9,
                "tension-plastic (k_c = {kc}): dissipated {d}, hand 9"
            );
        }
        let ec2 = ConcreteEc2::from_fcm(38.0);
        let regularised = ConcreteEc2 {
            crack_band: Some(CrackBand {
                gf: CrackBand::mc2010_gf(38.0),
                gfc: CrackBand::nakamura_higai_gfc(38.0),
            }),
            ..ec2
        }
        .at_length(100.0)
        .0;
        let popovics = Popovics::new(38.0, 33_000.0, 0.0022);
        let concrete = [
            0.0003, 0.0001, 0.00035, -0.001, -0.0025, -0.001, 0.0, 0.0003, -0.0005, -0.004, -0.008, -0.004, 0.002, 0.0,
        ];
        for law in [
            UniaxialLaw::Concrete(ec2),
            UniaxialLaw::Concrete(regularised),
            UniaxialLaw::Popovics(popovics),
        ] {
            check_stored_energy(&law, &concrete, 40);
        }
        // hand: a crack opened through its whole softening branch has dissipated the area under
        // the tension curve, ½ f_ct ε_tu = G_F/L_p (the path stops at the kinks, where the
        // trapezoidal work is exact)
        let (fct, ecr) = (regularised.fct, regularised.fct / regularised.e);
        let TensionBranch::Softening { factor } = regularised.tension else {
            panic!("the regularised law softens in tension")
        };
        let d = check_stored_energy(
            &UniaxialLaw::Concrete(regularised),
            &[ecr, factor * ecr, 1.5 * factor * ecr],
            40,
        );
        let gf = CrackBand::mc2010_gf(38.0) / 100.0;
        assert!(
            (d - gf).abs() < 1e-9 * gf.max(1.0),
            "crack opened: dissipated {d}, G_F/L_p {gf}"
        );
        assert!((0.5 * fct * factor * ecr - gf).abs() < 1e-12);
    }
}
