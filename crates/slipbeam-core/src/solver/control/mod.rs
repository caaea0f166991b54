//! Path controls (theory.md §7): each one owns its state, builds the constraint of the next
//! increment, adapts itself after an accepted or failed increment, and says when its stage is
//! finished. The driver ([`super::driver`]) runs any of them with one step-cutting loop.
//!
//! | control | constraint of an increment | state | ends |
//! |---|---|---|---|
//! | [`LoadControl`] | λ = λ₀ + Δλ (fixed) | — | λ reaches its target |
//! | [`DisplacementControl`] | u_c = u_c,0 + Δu_c; at a snap-back the [`Bridge`] of [`snap_back`] | the bridge | u_c reaches its target |
//! | [`ArcLength`] | ‖Δu‖ = Δl (cylindrical) | Δl, adapted to the iterations | a target, or `max_steps` |
//! | [`DissipationControl`] | u_c = u_c,0 + Δu_c until dissipation starts, then ΔG = Δτ ([`dissipation`]) | the mode, Δτ | u_c reaches its target, or `max_steps` |
//!
//! Whatever the control, an increment that unloads elastically (the load factor falls and
//! nothing dissipates: [`Energy::unloads_elastically`]) is not stored: the driver reverts it
//! and asks the control ([`PathControl::refused`]) to go on another way or to end the stage.
//!
//! Adding a control: a module with its state and the five methods below, one variant here, its
//! spec (`spec/analysis.rs`), its model settings with their checks (`model/analysis.rs`) and the
//! conversion of those in [`PathControl::of_model`].

mod arc_length;
mod displacement;
pub mod dissipation;
mod load;
pub mod snap_back;

pub use arc_length::ArcLength;
pub use displacement::DisplacementControl;
pub use dissipation::{Compliance, DissipationControl, Energy};
pub use load::LoadControl;
pub use snap_back::{Bridge, BRIDGE_MAX_INCREMENTS};

use super::assembly::Structure;
use super::newton::Constraint;
use crate::error::SolveError;
use crate::model::analysis::Control;
use crate::model::Model;

/// The committed state an increment starts from, as a path control sees it.
#[derive(Debug, Clone, Copy)]
pub struct At<'a> {
    /// Displacements (global DOFs).
    pub u: &'a [f64],
    /// Load factor of the stage.
    pub lambda: f64,
    /// The last converged increment Δu of the stage (empty before the first).
    pub previous: &'a [f64],
    /// Steps stored so far in the whole analysis.
    pub steps: usize,
}

/// Where Newton starts an increment from the committed state (u₀, λ₀).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum First {
    /// At (u₀, λ₀).
    Committed,
    /// At (u₀, λ) (load control).
    LoadFactor(f64),
    /// At (u₀ + s Δu_prev, λ₀ + s Δλ_prev): the last accepted increment scaled (the secant
    /// predictor of the dissipation constraint, [`DissipationControl`]).
    Secant {
        /// s.
        scale: f64,
        /// Δλ_prev.
        dlambda: f64,
    },
}

/// Why a stage ended without a failure.
#[derive(Debug, Clone, PartialEq)]
pub struct Ended {
    /// In words, for `Results::ended`.
    pub reason: String,
    /// True when the stage reached its target (the next stage may start from there).
    pub target: bool,
}

impl Ended {
    pub(crate) fn target(reason: String) -> Self {
        Self { reason, target: true }
    }
}

/// A path control with its state.
#[derive(Debug, Clone, PartialEq)]
pub enum PathControl {
    /// Load control.
    Load(LoadControl),
    /// Displacement control, with the snap-back bridge.
    Displacement(DisplacementControl),
    /// Arc length.
    ArcLength(ArcLength),
    /// Dissipation-based arc length with a displacement-controlled start.
    Dissipation(DissipationControl),
}

impl PathControl {
    /// The control of the analysis of `model` (its DOFs located on the mesh).
    pub fn of_model(model: &Model) -> Self {
        Self::of_analysis(model, &model.analysis)
    }

    /// The path control of `analysis` (the model's, or a stage's) on `model`.
    pub fn of_analysis(model: &Model, analysis: &crate::model::analysis::Analysis) -> Self {
        let max_cuts = analysis.newton.max_cuts;
        match analysis.control {
            Control::Load { target, steps } => Self::Load(LoadControl::new(target, steps)),
            Control::Displacement {
                dof,
                target,
                steps,
                snap_back,
            } => Self::Displacement(DisplacementControl::new(
                model.dof_index(&dof),
                target,
                steps,
                max_cuts,
                snap_back,
            )),
            Control::ArcLength {
                initial_load_factor,
                max_steps,
                desired_iterations,
                target_load_factor,
                target_displacement,
            } => Self::ArcLength(ArcLength::new(
                initial_load_factor,
                max_steps,
                desired_iterations,
                target_load_factor,
                target_displacement.map(|(d, t)| (model.dof_index(&d), t)),
            )),
            Control::Dissipation {
                dof,
                target,
                steps,
                dissipation,
                desired_iterations,
                max_steps,
            } => Self::Dissipation(DissipationControl::new(
                model.dof_index(&dof),
                target,
                steps,
                dissipation,
                desired_iterations,
                max_steps,
            )),
        }
    }

    /// The constraint of the next increment of relative size `size` from `at` with reference
    /// load `f` and the stage's elastic `compliance`, and where Newton starts. An error is a
    /// failed attempt (cut like any other).
    pub fn constraint<'a>(
        &mut self,
        st: &mut Structure,
        at: &At<'a>,
        f: &[f64],
        size: f64,
        step: usize,
        compliance: Option<Compliance>,
    ) -> Result<(Constraint<'a>, First), SolveError> {
        let first =
            |p: Option<(f64, f64)>| p.map_or(First::Committed, |(scale, dlambda)| First::Secant { scale, dlambda });
        match self {
            Self::Load(c) => Ok((Constraint::Load, First::LoadFactor(c.next(at, size)))),
            Self::Displacement(c) => {
                let constraint = c.constraint(at, size, compliance, step)?;
                Ok((constraint, first(c.predictor(at))))
            }
            Self::ArcLength(c) => Ok((c.constraint(st, at, f, step)?, First::Committed)),
            Self::Dissipation(c) => Ok((c.constraint(at, size, compliance, step)?, first(c.predictor(at)))),
        }
    }

    /// After an accepted increment with `iterations` Newton iterations that dissipated `dg`
    /// [N·mm], now at `at`: adapts the increment, ends a bridge, switches to the dissipation
    /// constraint. Ok(true) when the increments go back to the nominal size.
    pub fn accepted(
        &mut self,
        iterations: usize,
        at: &At<'_>,
        dg: f64,
        notes: &mut Vec<String>,
    ) -> Result<bool, SolveError> {
        match self {
            Self::Load(_) => Ok(false),
            Self::Displacement(c) => c.accepted(iterations, at, dg, notes),
            Self::ArcLength(c) => {
                c.accepted(iterations);
                Ok(false)
            }
            Self::Dissipation(c) => Ok(c.accepted(iterations, at, dg, notes)),
        }
    }

    /// After a failed attempt that will be retried at half the size.
    pub fn failed(&mut self) {
        match self {
            Self::Load(_) => {}
            Self::Displacement(c) => c.failed(),
            Self::ArcLength(c) => c.failed(),
            Self::Dissipation(c) => c.failed(),
        }
    }

    /// A converged increment from `at` (step `step`) unloaded elastically, dissipating `dg`
    /// [N·mm] ([`Energy::unloads_elastically`]); it was reverted and is not stored. Ok
    /// when the control goes on another way (the dissipation control, in its start, switches
    /// to the dissipation constraint; displacement control and its snap-back bridge retry the
    /// step under the dissipation constraint), else why the stage ends here (with a note).
    pub fn refused(&mut self, at: &At<'_>, step: usize, dg: f64, notes: &mut Vec<String>) -> Result<(), Ended> {
        let how = match self {
            Self::Dissipation(c) if !c.dissipating() => {
                if c.switch(at, "displacement control found only an elastic unloading", notes) {
                    return Ok(());
                }
                "displacement control".to_string()
            }
            Self::Dissipation(_) => "the dissipation control".to_string(),
            Self::Displacement(c) if c.retrying() => "the retry under the dissipation constraint".to_string(),
            Self::Displacement(c) => {
                let how = match c.bridge() {
                    Some(b) => format!("the snap-back bridge ({})", b.describe()),
                    None => "displacement control".to_string(),
                };
                if c.refused(at, step, notes) {
                    return Ok(());
                }
                how
            }
            Self::ArcLength(_) => "the arc length".to_string(),
            Self::Load(_) => "load control".to_string(),
        };
        let reason = format!(
            "step {step}: the equilibrium {how} found next lies on an elastic unloading branch (the load factor \
             fell from {:.6} while the increment dissipated {dg:.4e} N·mm ≤ 0): it is not the response to the \
             loading and was not stored; the run ends {} (analysis.type = \"dissipation_control\" follows \
             a snap-back by the energy dissipated)",
            at.lambda,
            step.checked_sub(1)
                .map_or_else(|| "before its first step".to_string(), |last| format!("at step {last}"))
        );
        notes.push(reason.clone());
        Err(Ended { reason, target: false })
    }

    /// After an attempt failed at the smallest size with `failure` (step `first_step`): Ok when
    /// the control goes on another way (a snap-back bridge starts; the increments restart at
    /// full size), else the error that ends the analysis.
    pub fn exhausted(
        &mut self,
        st: &Structure,
        failure: SolveError,
        at: &At<'_>,
        first_step: usize,
        notes: &mut Vec<String>,
    ) -> Result<(), SolveError> {
        match self {
            Self::Displacement(c) => c.exhausted(st, failure, at, first_step, notes),
            Self::Dissipation(c) => c.exhausted(failure, at, notes),
            Self::Load(_) | Self::ArcLength(_) => Err(failure),
        }
    }

    /// Why the stage is finished at `at`, if it is.
    pub fn finished(&self, at: &At<'_>) -> Option<Ended> {
        match self {
            Self::Load(c) => c.finished(at),
            Self::Displacement(c) => c.finished(at),
            Self::ArcLength(c) => c.finished(at),
            Self::Dissipation(c) => c.finished(at),
        }
    }

    /// Whether the next (or just accepted) increment is taken by a snap-back bridge rather than
    /// by the control itself (the steps are marked: [`crate::results::StepResult::bridge`]).
    pub fn bridging(&self) -> bool {
        match self {
            Self::Displacement(c) => c.bridging(),
            Self::Load(_) | Self::ArcLength(_) | Self::Dissipation(_) => false,
        }
    }

    /// The DOF whose going back marks a snap-back step, and the direction it is driven in:
    /// the controlled DOF and the sign of its target; under arc length the target DOF, else
    /// none (the driver then watches the largest component of the reference load).
    pub fn watched(&self) -> Option<(usize, f64)> {
        match self {
            Self::Displacement(c) => Some(c.watched()),
            Self::Dissipation(c) => Some(c.watched()),
            Self::ArcLength(c) => c.watched(),
            Self::Load(_) => None,
        }
    }

    /// How far along the stage, 0 to 1 (arc length: stored steps over `max_steps`).
    pub fn fraction(&self, at: &At<'_>) -> f64 {
        let f = match self {
            Self::Load(c) => c.fraction(at),
            Self::Displacement(c) => c.fraction(at),
            Self::ArcLength(c) => c.fraction(at),
            Self::Dissipation(c) => c.fraction(at),
        };
        if f.is_finite() {
            f.clamp(0.0, 1.0)
        } else {
            0.0
        }
    }

    /// When the analysis ends in this stage with `last_step` stored: a note if it ended inside
    /// a bridge.
    pub fn closing_note(&self, last_step: usize, notes: &mut Vec<String>) {
        if let Self::Displacement(c) = self {
            c.closing_note(last_step, notes);
        }
    }
}

/// The next control value, snapped to the target when it would pass it or fall short of it by
/// less than 1e-6 of a nominal increment (round-off of many summed increments must not leave a
/// sliver step at the end); increments have the sign of `nominal`.
fn clamp_to_target(next: f64, target: f64, nominal: f64) -> f64 {
    if (next - target) * nominal.signum() > -1e-6 * nominal.abs() {
        target
    } else {
        next
    }
}

/// u_e = K⁻¹ F_ref on the global DOFs (zero on the restrained ones) with the tangent of the
/// committed state `u`; the trial states are reverted after the assembly.
fn reference_solution(st: &mut Structure, u: &[f64], f: &[f64], step: usize) -> Result<Vec<f64>, SolveError> {
    let mut fi = vec![0.0; f.len()];
    let assembled = st.assemble(u, &mut fi, true);
    let solved = assembled
        .map_err(|e| SolveError::Singular {
            step,
            detail: e.error.to_string(),
        })
        .and_then(|()| {
            st.system.factor().map_err(|e| SolveError::Singular {
                step,
                detail: format!("{e:?}"),
            })?;
            let mut rhs = vec![0.0; st.n_equations()];
            for (d, &fd) in f.iter().enumerate() {
                if let Some(q) = st.equation(d) {
                    rhs[q] = fd;
                }
            }
            st.system.solve_in_place(&mut rhs).map_err(|e| SolveError::Singular {
                step,
                detail: format!("{e:?}"),
            })?;
            Ok((0..f.len()).map(|d| st.equation(d).map_or(0.0, |q| rhs[q])).collect())
        });
    st.revert();
    solved
}
