//! Energy dissipated along the path, the control that follows it (dissipation-based arc length)
//! and the rule that refuses an elastic-unloading step.
//!
//! **The dissipated energy** G (Verhoosel, Remmers & Gutiérrez 2009, IJNME 77:1290–1321, §4 for
//! elastoplastic solids) is the work of the loads minus the energy that unloading with the
//! elastic tangent of the start of the stage, K_e, would give back:
//!
//!   G = ∫ F·du − ½ Fᵀ K_e⁻¹ F,   F = F_fixed + λ F_ref.
//!
//! With u_e = K_e⁻¹ F_ref (solved once per stage) and the two scalars a = F_fixedᵀ u_e [mm·N/N]
//! and c = F_refᵀ u_e (the compliance of the reference load), the work of an increment from
//! (u₀, λ₀) to (u, λ) by the trapezoidal rule and the change of the elastic term give
//!
//!   ΔG = (F_fixed + λ̄ F_ref)·Δu − Δλ (a + λ̄ c),   λ̄ = (λ₀ + λ)/2, Δu = u − u₀, Δλ = λ − λ₀
//!
//! [N·mm]: exact for a step along which F varies linearly with the path. Its derivatives, used
//! by Newton ([`crate::solver::newton`]): ∂ΔG/∂u = F_fixed + λ̄ F_ref and
//! ∂ΔG/∂λ = ½ F_ref·Δu − a − c λ. Without constant loads (F_fixed = 0, a = 0) this is
//! ΔG = λ̄ (F_ref·Δu − c Δλ); for a single load P with deflection δ under it and elastic
//! stiffness K_e = 1/c, ΔG = P̄ (Δδ − ΔP/K_e): the step dissipates when the point (δ, P) moves to
//! the right of the elastic unloading line through its start. (Gutiérrez 2004, Commun. Numer.
//! Meth. Engng 20:19–29, gives the secant form ½ (λ₀ Δu − Δλ u₀)·F_ref for damage, whose
//! unloading goes to the origin; the steel, the concrete in compression and the connectors of a
//! composite beam unload with their initial stiffness, so the elastoplastic form is used here.)
//!
//! What it assumes: materials that unload with the initial stiffness of the stage's start
//! (steel, concrete in compression, connectors, contact). Concrete cracked in tension unloads
//! along a secant, and a fractured connector along (1 − ω) k, both softer than K_e: there G
//! overestimates the dissipation, and a genuine snap-back in which such a zone unloads can show
//! ΔG < 0 (which is why the refusal rule below uses the exact measure). Co-rotational kinematics: the work is
//! exact (the loads keep their direction), the recoverable energy ½ Fᵀ K_e⁻¹ F is the
//! geometrically linear one; the error is of the order of the rotations squared (of the
//! geometric stiffness relative to K_e), small for beams under transverse loads. Either way it
//! only changes how the path is parametrised, never the equilibrium that is solved: this
//! estimate is smooth in (u, λ) (linear), which keeps Newton under the constraint quadratic.
//!
//! **The energy dissipated, exactly** ([`Energy`]): the work of the loads minus the energy the
//! structure would give back if every material point unloaded along its own unloading path,
//!
//!   D = ∫ F·du − Ψ(u),   ΔD = (F_fixed + λ̄ F_ref)·Δu − (Ψ(u) − Ψ₀),
//!
//! Ψ [N·mm] from every fibre, section and connector at the state
//! ([`crate::solver::assembly::Structure::stored_energy`], each law's
//! [`crate::material::UniaxialLaw::stored_energy`]: σ²/(2E) for steel, σ²/(2E₀) for concrete in
//! compression, ½σ(ε − ε_pl) along the secant of a crack, (1 − ω) times the unbroken energy of a
//! breaking connector); the energy balance of May, Vignollet & de Borst 2016 (Eng. Comput.
//! 33(1):100–115). Each point's ∫σ dε − ψ never decreases (tested for every law), so ΔD ≥ 0 on
//! any increment in which some zone softens further, whatever the cracked or broken zones do
//! while they unload. It leaves out the work of the contact forces at the small penetrations
//! the augmented Lagrangian leaves (counted as dissipated). It judges the increments (the rule
//! below); it does not parametrise the path: its gradient ∇Ψ has the kinks of the laws, and
//! with it in the constraint Newton 2-cycles where a crushing zone unloads (tried and measured:
//! PI4 with 128 elements, the retry of step 82 at 391 kN; docs/theory.md, path integrity).
//!
//! **The refusal rule** ([`Energy::unloads_elastically`]): an increment on which the load
//! factor falls in magnitude and ΔD ≤ 10⁻⁴ × the energy exchanged in it (the work
//! |(F_fixed + λ̄ F_ref)·Δu| plus the change of stored energy |Ψ(u) − Ψ₀|; the margin covers
//! the Newton tolerance and the trapezoidal work) is an elastic unloading: the structure gives
//! back energy and nothing softens further, so it is not the response to a monotonic loading
//! (by the second law a softening zone that grows dissipates, ΔD > 0). Such a step is never
//! stored.
//!
//! **The control** ([`DissipationControl`]): before anything dissipates ΔG ≡ 0 and cannot control
//! the path, so the stage starts in displacement control of one DOF (increments target/steps)
//! and switches, as Verhoosel et al. do, after the first increment that dissipates at least Δτ
//! (or when displacement control cannot advance: a snap-back, possibly right at an elastic peak,
//! where the first iteration moves the DOF by one displacement increment); from there
//! every increment dissipates ΔG = Δτ, Δτ adapted as √(desired/actual iterations) (×0.5 to ×2,
//! never above the nominal Δτ) and halved with a failed attempt. The stage ends when the DOF
//! reaches its target or after `max_steps` increments.

use super::arc_length::adapt;
use super::{clamp_to_target, At, Ended};
use crate::error::SolveError;
use crate::solver::assembly::Structure;
use crate::solver::newton::Constraint;

/// Relative margin of the refusal rule (see the module documentation).
pub const REFUSAL_MARGIN: f64 = 1e-4;

/// The elastic compliances of a stage: a = F_fixed·u_e and c = F_ref·u_e with u_e = K_e⁻¹ F_ref
/// [mm per unit load factor, times the loads: N·mm].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Compliance {
    /// a = F_fixed·K_e⁻¹F_ref [N·mm].
    pub held: f64,
    /// c = F_ref·K_e⁻¹F_ref [N·mm].
    pub reference: f64,
}

impl Compliance {
    /// The compliances with the tangent of the committed state `u` (the start of a stage),
    /// reference load `f` and constant load `held`.
    pub fn of_stage(st: &mut Structure, u: &[f64], f: &[f64], held: &[f64], step: usize) -> Result<Self, SolveError> {
        let ue = super::reference_solution(st, u, f, step)?;
        let dot = |a: &[f64]| a.iter().zip(&ue).map(|(x, y)| x * y).sum::<f64>();
        Ok(Self {
            held: dot(held),
            reference: dot(f),
        })
    }

    /// ΔG [N·mm] of the increment from (`u0`, `lambda0`) to (`u`, `lambda`).
    pub fn dissipated(&self, f: &[f64], held: &[f64], u0: &[f64], u: &[f64], lambda0: f64, lambda: f64) -> f64 {
        work(f, held, u0, u, lambda0, lambda) - self.elastic(lambda0, lambda)
    }

    /// The change of the recoverable energy ½ FᵀK_e⁻¹F over the increment, Δλ (a + λ̄ c).
    fn elastic(&self, lambda0: f64, lambda: f64) -> f64 {
        (lambda - lambda0) * (self.held + 0.5 * (lambda0 + lambda) * self.reference)
    }

    /// ∂ΔG/∂u_d = F_fixed,d + λ̄ F_ref,d.
    #[inline]
    pub fn d_u(&self, f: &[f64], held: &[f64], lambda0: f64, lambda: f64, d: usize) -> f64 {
        load(f, held, lambda0, lambda, d)
    }

    /// ∂ΔG/∂λ = ½ F_ref·Δu − a − c λ.
    pub fn d_lambda(&self, f: &[f64], u0: &[f64], u: &[f64], lambda: f64) -> f64 {
        let fdu: f64 = f.iter().zip(u.iter().zip(u0)).map(|(f, (a, b))| f * (a - b)).sum();
        0.5 * fdu - self.held - self.reference * lambda
    }
}

/// F_fixed,d + λ̄ F_ref,d: the mean load of the increment on DOF `d`.
#[inline]
fn load(f: &[f64], held: &[f64], lambda0: f64, lambda: f64, d: usize) -> f64 {
    held[d] + 0.5 * (lambda0 + lambda) * f[d]
}

/// The work of the loads over the increment by the trapezoidal rule, (F_fixed + λ̄ F_ref)·Δu
/// [N·mm].
fn work(f: &[f64], held: &[f64], u0: &[f64], u: &[f64], lambda0: f64, lambda: f64) -> f64 {
    (0..u.len())
        .map(|d| load(f, held, lambda0, lambda, d) * (u[d] - u0[d]))
        .sum()
}

/// The energy stored in the structure at the start of an increment, Ψ₀ [N·mm], from which the
/// energy the increment dissipates, ΔD, is measured (module documentation).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Energy {
    /// Ψ₀ [N·mm].
    pub stored: f64,
}

impl Energy {
    /// Ψ₀ of the structure's trial state (its committed state at the start of an increment).
    pub fn at(st: &Structure) -> Self {
        Self {
            stored: st.stored_energy(),
        }
    }

    /// Whether the increment from (`u0`, `lambda0`) to (`u`, `lambda`), where the structure
    /// stores `stored` = Ψ(u), is an elastic unloading (the refusal rule of the module
    /// documentation): |λ| falls and ΔD ≤ [`REFUSAL_MARGIN`] × the energy exchanged. Returns ΔD
    /// with the verdict.
    #[allow(clippy::too_many_arguments)]
    pub fn unloads_elastically(
        &self,
        f: &[f64],
        held: &[f64],
        u0: &[f64],
        u: &[f64],
        lambda0: f64,
        lambda: f64,
        stored: f64,
    ) -> (bool, f64) {
        let work = work(f, held, u0, u, lambda0, lambda);
        let change = stored - self.stored;
        let dd = work - change;
        let falls = lambda.abs() < lambda0.abs();
        (falls && dd <= REFUSAL_MARGIN * (work.abs() + change.abs()), dd)
    }
}

/// Which constraint the increments use.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Mode {
    /// Displacement control of the DOF, before dissipation starts.
    Start,
    /// ΔG = Δτ.
    Dissipating,
}

/// Dissipation-based arc length with a displacement-controlled elastic start.
#[derive(Debug, Clone, PartialEq)]
pub struct DissipationControl {
    dof: usize,
    target: f64,
    /// Displacement increment of the start [mm or rad].
    nominal: f64,
    /// Nominal Δτ [N·mm].
    tau: f64,
    /// Current Δτ [N·mm].
    dtau: f64,
    desired_iterations: usize,
    max_steps: usize,
    mode: Mode,
    /// Energy dissipated in the stage so far [N·mm].
    total: f64,
    /// Load factor of the last accepted increment (of the stage's start before the first).
    committed_lambda: f64,
    /// (Δλ, ΔG) of the last accepted increment, for the secant predictor; None before the
    /// first and after a switch forced by a snap-back (the last increment then points the
    /// wrong way).
    last: Option<(f64, f64)>,
}

/// Largest scale of the secant predictor (Δτ over the previous increment's ΔG): beyond it the
/// previous increment says little about the next one and the tangent predictor is used.
const SECANT_MAX_SCALE: f64 = 4.0;

impl DissipationControl {
    /// Starts with DOF `dof` in increments of `target/steps`; increments of ΔG = `tau` [N·mm]
    /// once dissipation starts; ends at `target` or after `max_steps` increments.
    pub fn new(dof: usize, target: f64, steps: usize, tau: f64, desired_iterations: usize, max_steps: usize) -> Self {
        Self {
            dof,
            target,
            nominal: target / steps as f64,
            tau,
            dtau: tau,
            desired_iterations,
            max_steps,
            mode: Mode::Start,
            total: 0.0,
            committed_lambda: 0.0,
            last: None,
        }
    }

    /// Already under the dissipation constraint from a committed state at load factor
    /// `lambda` (the retry of a displacement-controlled step that found an elastic unloading:
    /// [`super::DisplacementControl`]): increments of ΔG = `tau`, the DOF `dof` watched with
    /// increments of sign `nominal`.
    /// `last` = (Δλ, ΔG) of the last accepted increment, for the first secant predictor.
    pub(super) fn retry(
        dof: usize,
        nominal: f64,
        tau: f64,
        desired_iterations: usize,
        lambda: f64,
        last: Option<(f64, f64)>,
    ) -> Self {
        Self {
            dof,
            target: f64::INFINITY * nominal.signum(),
            nominal,
            tau,
            dtau: tau,
            desired_iterations,
            max_steps: usize::MAX,
            mode: Mode::Dissipating,
            total: 0.0,
            committed_lambda: lambda,
            last,
        }
    }

    /// The first iterate of the next increment from `at`: under the dissipation constraint,
    /// the secant predictor (the last accepted increment scaled by Δτ/ΔG_prev, both Δu and
    /// Δλ); None (start from the committed state, the tangent predictor of
    /// [`crate::solver::newton`]) without a usable last increment.
    ///
    /// Why: the tangent of a committed state is the elastic (unloading) one wherever the
    /// materials return to their yield surface only under a further strain increment, so the
    /// tangent predictor Δλ = Δτ / ((F_fixed + λ₀F_ref)·(K_t⁻¹ − K_e⁻¹)F_ref) divides by a
    /// difference of two nearly equal compliances and overshoots many times (PI4: ×25). ΔG is
    /// homogeneous of degree one in a small increment, so the scaled last increment dissipates
    /// about Δτ, and Newton starts from a state on the inelastic tangent.
    pub(super) fn predictor(&self, at: &At<'_>) -> Option<(f64, f64)> {
        if self.mode != Mode::Dissipating || at.previous.is_empty() {
            return None;
        }
        let (dlambda, dg) = self.last?;
        let scale = self.dtau / dg;
        (dg > 0.0 && scale.is_finite() && scale <= SECANT_MAX_SCALE).then_some((scale, dlambda))
    }

    /// Whether the increments are controlled by the dissipated energy (after the switch).
    pub fn dissipating(&self) -> bool {
        self.mode == Mode::Dissipating
    }

    /// The constraint of the next increment; an error when dissipating without the stage's
    /// compliance (its elastic tangent could not be solved).
    pub(super) fn constraint<'a>(
        &self,
        at: &At<'a>,
        size: f64,
        compliance: Option<Compliance>,
        step: usize,
    ) -> Result<Constraint<'a>, SolveError> {
        Ok(match (self.mode, compliance) {
            (Mode::Start, _) => Constraint::Displacement {
                dof: self.dof,
                target: clamp_to_target(at.u[self.dof] + self.nominal * size, self.target, self.nominal),
            },
            (Mode::Dissipating, Some(compliance)) => Constraint::Dissipation {
                target: self.dtau,
                lambda0: at.lambda,
                compliance,
                predictor: (self.dof, self.nominal * size),
            },
            (Mode::Dissipating, None) => {
                return Err(SolveError::Singular {
                    step,
                    detail: "the elastic tangent of the stage's start, which measures the dissipation, is singular"
                        .into(),
                })
            }
        })
    }

    /// After an accepted increment that dissipated `dg`: Ok(true) at the switch (the increments
    /// restart at full size).
    pub(super) fn accepted(&mut self, iterations: usize, at: &At<'_>, dg: f64, notes: &mut Vec<String>) -> bool {
        self.total += dg;
        self.last = Some((at.lambda - self.committed_lambda, dg));
        self.committed_lambda = at.lambda;
        match self.mode {
            Mode::Start if dg >= self.tau => {
                self.mode = Mode::Dissipating;
                notes.push(format!(
                    "step {}: the increment dissipated {dg:.6e} N·mm ≥ Δτ = {:.6e} N·mm; from here every \
                     increment dissipates Δτ (analysis.type = \"dissipation_control\")",
                    at.steps - 1,
                    self.tau
                ));
                true
            }
            Mode::Start => false,
            Mode::Dissipating => {
                self.dtau = (self.dtau * adapt(self.desired_iterations, iterations)).min(self.tau);
                false
            }
        }
    }

    pub(super) fn failed(&mut self) {
        if self.mode == Mode::Dissipating {
            self.dtau *= 0.5;
        }
    }

    /// In the start, switches to the dissipation constraint (the DOF cannot go on: `why`, at
    /// the increment after `at`); false when it has switched already.
    pub(super) fn switch(&mut self, at: &At<'_>, why: &str, notes: &mut Vec<String>) -> bool {
        if self.mode != Mode::Start {
            return false;
        }
        self.mode = Mode::Dissipating;
        self.dtau = self.tau;
        // the last increment went on along the branch that has just ended
        self.last = None;
        notes.push(format!(
            "step {}: {why} after {:.6e} N·mm had dissipated; from here every increment dissipates \
             Δτ = {:.6e} N·mm (analysis.type = \"dissipation_control\")",
            at.steps, self.total, self.tau
        ));
        true
    }

    /// Every cut failed: the switch ([`Self::switch`]) or the failure.
    pub(super) fn exhausted(
        &mut self,
        failure: SolveError,
        at: &At<'_>,
        notes: &mut Vec<String>,
    ) -> Result<(), SolveError> {
        if self.switch(at, "displacement control could not advance", notes) {
            Ok(())
        } else {
            Err(failure)
        }
    }

    pub(super) fn finished(&self, at: &At<'_>) -> Option<Ended> {
        if at.u[self.dof].abs() >= self.target.abs() * (1.0 - 1e-12) && at.u[self.dof] * self.target > 0.0 {
            return Some(Ended::target(format!("target displacement {} reached", self.target)));
        }
        (at.steps >= self.max_steps).then(|| Ended {
            reason: format!("max_steps = {} increments done", self.max_steps),
            target: false,
        })
    }

    pub(super) fn watched(&self) -> (usize, f64) {
        (self.dof, self.nominal.signum())
    }

    pub(super) fn fraction(&self, at: &At<'_>) -> f64 {
        at.u[self.dof] / self.target
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Two DOFs, a reference load and a constant load on both.
    const F: [f64; 2] = [1.0, -0.5];
    const HELD: [f64; 2] = [30.0, 10.0];
    const C: Compliance = Compliance {
        held: 0.7,
        reference: 0.02,
    };

    #[test]
    fn derivatives_match_central_differences() {
        let u0 = [0.3, -0.1];
        let (u, lambda0, lambda) = ([0.9, 0.4], 20.0, 23.0);
        let g = |u: &[f64], l: f64| C.dissipated(&F, &HELD, &u0, u, lambda0, l);
        let h = 1e-6;
        let fd_l = (g(&u, lambda + h) - g(&u, lambda - h)) / (2.0 * h);
        let an_l = C.d_lambda(&F, &u0, &u, lambda);
        assert!((fd_l - an_l).abs() <= 1e-7 * an_l.abs().max(1.0), "{fd_l} vs {an_l}");
        for d in 0..2 {
            let (mut up, mut um) = (u, u);
            up[d] += h;
            um[d] -= h;
            let fd = (g(&up, lambda) - g(&um, lambda)) / (2.0 * h);
            let an = C.d_u(&F, &HELD, lambda0, lambda, d);
            assert!((fd - an).abs() <= 1e-7 * an.abs().max(1.0), "DOF {d}: {fd} vs {an}");
        }
    }

    /// One load P on one DOF δ of a structure that stores Ψ: ΔD = P̄ Δδ − ΔΨ.
    #[test]
    fn the_rule_refuses_elastic_unloading_only() {
        let f = [1.0];
        let none = [0.0];
        // from P = 400 N, δ = 5 mm, with Ψ₀ = 400²/(2·100) = 800 N·mm stored (a spring of
        // k = 100 N/mm, elastic so far)
        let e = Energy { stored: 800.0 };
        let at = |d: f64, p: f64, stored: f64| e.unloads_elastically(&f, &none, &[5.0], &[d], 400.0, p, stored);
        // unloading along the elastic line to 300 N: ΔD = 350·(−1) − (450 − 800) = 0, refused
        let (refused, dd) = at(4.0, 300.0, 300.0 * 300.0 / 200.0);
        assert!(refused && dd.abs() < 1e-9, "{dd}");
        // a snap-back that opens a softening zone: back only 0.5 mm while the spring unloads to
        // 450 N·mm: ΔD = −175 + 350 = 175 N·mm dissipated, not refused
        let (refused, dd) = at(4.5, 300.0, 450.0);
        assert!(!refused && (dd - 175.0).abs() < 1e-9, "{dd}");
        // an open crack unloading along its secant gives back more than the elastic line: back
        // 1.5 mm, stored energy down to 200 N·mm, ΔD = −525 + 600 = 75 N·mm > 0 (a softening
        // zone grew elsewhere): not refused (the estimate with K_e, ΔG = P̄ (Δδ − ΔP/k) =
        // −175 N·mm, would refuse it)
        let (refused, dd) = at(3.5, 300.0, 200.0);
        assert!(!refused && (dd - 75.0).abs() < 1e-9, "{dd}");
        // giving back more than was stored is refused: ΔD = −525 + 350 < 0
        assert!(at(3.5, 300.0, 450.0).0);
        // a descending branch (δ grows) and a rising load are never refused
        assert!(!at(5.5, 300.0, 450.0).0);
        assert!(!at(5.0, 500.0, 1250.0).0);
    }
}
