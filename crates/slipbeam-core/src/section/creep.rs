//! Creep of the concrete fibres of a layer (theory.md §4.1): the ageing linear viscoelastic
//! compliance of a [`DirichletSeries`] added to each concrete fibre's own law as a stress-free
//! strain that the fibre's stress history drives.
//!
//! # The compliance of a fibre
//!
//! A fibre's law (EC2, Popovics, elastic) is the short-term response of the 28-day concrete, of
//! initial modulus E_law (in compression: E₀ = 1.05 E_cm of the EC2 law,
//! [`UniaxialLaw::compression_modulus`]). With the code's modulus E(t′) at the age t′ and its creep compliance
//! C(t, t′) = φ(t, t′)/E_c (EN 1992-1-1 Annex B or MC2010, [`crate::material::creep`]), the
//! fibre follows, in its linear range,
//!
//! J(t, t′) = 1/E_law + s [1/E(t′) − 1/E_c + C(t, t′)],  s = E_c/E_law,
//!
//! which is the code's J = 1/E(t′) + φ/E_c when E_law = E_c, and otherwise keeps the law's own
//! modulus, ages it as the code ages E (E_law E(t′)/E_c) and scales the creep with it (the code's
//! φ refers to the modulus). The bracket is the creep strain ε_cr of the fibre: the law sees the
//! strain ε_law = ε_mech − ε_cr, with ε_mech the strain of the kinematics less the imposed fields
//! of [`super::Imposed`].
//!
//! # One step
//!
//! Over a step [t, t + Δt] (the exponential algorithm of [`DirichletSeries::step`]: mid-step age
//! t* = t + Δt/2, β_μ = e^{−Δt/τ_μ}, λ_μ = (1 − β_μ)τ_μ/Δt)
//!
//! Δε_cr = s [Δε″ + c Δσ],  Δε″ = Σ_μ (1 − β_μ) h_μ,  c = 1/E(t*) − 1/E_c + Σ_μ (1 − λ_μ)/D_μ(t*),
//!
//! and h_μ ← β_μ h_μ + λ_μ Δσ/D_μ(t*). The stress σ = σ_law(ε_mech − ε_cr,n − s Δε″ − s c Δσ) is
//! implicit; each fibre solves it for its law strain x by Newton's method,
//! r(x) = x − a + s c (σ_law(x) − σ_n) = 0 with a = ε_mech − ε_cr,n − s Δε″, r′ = 1 + s c E_t,
//! from x = x_n + (a − x_n)/(1 + s c E_law) (x_n the committed law strain; the root of a linear
//! law). The fibre's consistent tangent is dσ/dε_mech = E_t/(1 + s c E_t).
//! A fibre on a branch softening so steeply that 1 + s c E_t < 0.1 (an opening crack) takes its
//! creep from its past stresses only (c = 0 in the step): its stress increment does not creep
//! within the step.
//!
//! # Age-adjusted effective modulus
//!
//! With [`CreepMethod::AgeAdjusted`] a step from the committed state at the age t₀ to t₀ + Δt is
//! the method of Trost (1967) and Bažant (1972): the committed stress σ_n creeps as if applied at
//! t₀, the change of stress with the ageing coefficient χ,
//!
//! Δε_cr = s [C(t, t₀) σ_n + (1/E(t₀) − 1/E_c + χ C(t, t₀)) Δσ],
//!
//! so each time step is measured from the committed state (the start of the sustained stage),
//! never from the step before (the driver does not commit within such a stage).

use crate::material::creep::{ChainCoefficients, DirichletSeries};
use crate::material::{Increment, UniState, UniaxialLaw};
use std::sync::Arc;

/// How the creep of the concrete is integrated in time.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub enum CreepMethod {
    /// Step by step with the Dirichlet series and its exponential algorithm.
    Step,
    /// The age-adjusted effective modulus (Trost–Bažant) with the ageing coefficient χ, each step
    /// from the committed state.
    AgeAdjusted {
        /// Ageing coefficient χ (0.8 customary).
        chi: f64,
    },
}

/// The time-dependent concrete of a layer, shared by all its points.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct LayerCreep {
    /// The concrete's compliance as a Dirichlet series.
    pub series: DirichletSeries,
    /// Step by step or age-adjusted.
    pub method: CreepMethod,
}

/// What one step asks of every creeping fibre ([`LayerCreep::step`]); s = 1 here, each fibre
/// scales it by its own s.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct CreepStep {
    chain: ChainCoefficients,
    /// c of the module documentation [1/MPa].
    compliance: f64,
    /// C(t, t₀) of the age-adjusted method (the creep to come is C σ_n); 0 step by step.
    from_stress: f64,
    /// Step by step: the creep to come is Σ (1 − β) h and h advances.
    chained: bool,
}

impl LayerCreep {
    /// The coefficients of the step `inc` (age t of the committed state, Δt) [days].
    pub fn step(&self, inc: &Increment) -> CreepStep {
        let concrete = self.series.concrete();
        let e_c = concrete.creep_reference_modulus();
        match self.method {
            CreepMethod::Step => {
                let chain = self.series.coefficients(inc.t, inc.dt);
                CreepStep {
                    chain,
                    compliance: 1.0 / chain.modulus - 1.0 / e_c + chain.compliance,
                    from_stress: 0.0,
                    chained: true,
                }
            }
            CreepMethod::AgeAdjusted { chi } => {
                let chain = self.series.coefficients(inc.t, 0.0);
                let c = concrete.compliance(inc.t + inc.dt, inc.t) - 1.0 / concrete.modulus(inc.t);
                let c = if inc.dt > 0.0 { c } else { 0.0 };
                CreepStep {
                    chain,
                    compliance: 1.0 / concrete.modulus(inc.t) - 1.0 / e_c + chi * c,
                    from_stress: c,
                    chained: false,
                }
            }
        }
    }

    /// The scale s = E_c/E_law of a fibre of `law` (0 for a law that does not creep:
    /// `concrete` false).
    pub fn scale(&self, law: &UniaxialLaw, concrete: bool) -> f64 {
        if concrete {
            self.series.concrete().creep_reference_modulus() / law.compression_modulus()
        } else {
            0.0
        }
    }
}

/// The creep history of the fibres of one section: per fibre [ε_cr, h_1 … h_M], committed and
/// trial.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct FiberCreep {
    layer: Arc<LayerCreep>,
    /// s of each law (0: does not creep).
    scale: Arc<[f64]>,
    stride: usize,
    committed: Vec<f64>,
    trial: Vec<f64>,
}

impl FiberCreep {
    /// A virgin history for `fibers` fibres whose laws creep with the scales `scale`.
    pub fn new(layer: Arc<LayerCreep>, scale: Arc<[f64]>, fibers: usize) -> Self {
        let stride = 1 + layer.series.spec().units;
        Self {
            layer,
            scale,
            stride,
            committed: vec![0.0; stride * fibers],
            trial: vec![0.0; stride * fibers],
        }
    }

    /// The layer's time-dependent concrete.
    pub fn layer(&self) -> &LayerCreep {
        &self.layer
    }

    /// s of law `law` (0: the law does not creep).
    pub fn scale(&self, law: usize) -> f64 {
        self.scale[law]
    }

    /// The creep strain ε_cr of fibre `i` at the trial state.
    pub fn strain(&self, i: usize) -> f64 {
        self.trial[i * self.stride]
    }

    /// The trial state of fibre `i` of `law` with scale `s` > 0 at the mechanical strain
    /// `eps_mech` from its committed state `c`, in the step `k` ([`LayerCreep::step`]); its `tan`
    /// is the consistent dσ/dε_mech. No allocation.
    pub fn trial(
        &mut self,
        i: usize,
        law: &UniaxialLaw,
        s: f64,
        c: &UniState,
        eps_mech: f64,
        k: &CreepStep,
    ) -> UniState {
        let base = i * self.stride;
        let m = self.stride - 1;
        let (eps_cr, h) = (self.committed[base], &self.committed[base + 1..base + 1 + m]);
        let to_come = if k.chained {
            k.chain.creep_to_come(h)
        } else {
            k.from_stress * c.sig
        };
        let history = s * to_come;
        let mut sc = s * k.compliance;
        let a = eps_mech - eps_cr - history;
        let inc = Increment::STATIC;
        // the start: the committed law strain advanced by the step's linear response (exact for
        // a linear law). Starting at `a` would put a fibre whose past compression creeps in the
        // step on its tension branch, and a steep softening there would be taken for a crack
        let mut x = c.eps + (a - c.eps) / (1.0 + sc * law.compression_modulus());
        let mut st = law.trial(c, x, &inc);
        let mut solved = false;
        for _ in 0..30 {
            let r = x - a + sc * (st.sig - c.sig);
            if r.abs() <= 4.0 * f64::EPSILON * (x.abs() + a.abs()) + 1e-300 {
                solved = true;
                break;
            }
            let d = 1.0 + sc * st.tan;
            if d < 0.1 {
                break;
            }
            x -= r / d;
            st = law.trial(c, x, &inc);
        }
        if !solved {
            // an opening crack (or a kink the iteration cannot settle on): no creep of the
            // step's own stress change
            sc = 0.0;
            st = law.trial(c, a, &inc);
        }
        let d_sig = st.sig - c.sig;
        let (committed, trial) = (
            &self.committed[base..base + self.stride],
            &mut self.trial[base..base + self.stride],
        );
        trial[0] = eps_cr + history + sc * d_sig;
        trial[1..].copy_from_slice(&committed[1..]);
        if k.chained {
            k.chain.advance(&mut trial[1..], d_sig);
        }
        if sc != 0.0 {
            st.tan /= 1.0 + sc * st.tan;
        }
        st
    }

    /// Accepts the trial histories.
    pub fn commit(&mut self) {
        self.committed.copy_from_slice(&self.trial);
    }

    /// Returns to the committed histories.
    pub fn revert(&mut self) {
        self.trial.copy_from_slice(&self.committed);
    }
}
