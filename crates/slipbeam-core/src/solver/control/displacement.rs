//! Displacement control of one DOF (Batoz & Dhatt 1979): u_c goes from its start to `target`
//! in increments of `target / steps`; λ follows. At a snap-back (every cut of an increment
//! failed) it bridges the point under indirect control of the softening hinge, or of the slip of
//! the connector nearest to breaking where no material softens ([`super::snap_back`]), when `snap_back = "bridge"`. When an increment (of either) converges
//! to an elastic unloading, which the driver refuses ([`super::Energy::unloads_elastically`]),
//! the step is retried under the dissipation constraint ΔG = Δτ ([`super::dissipation`]; Δτ the
//! energy the last accepted increment dissipated) until the DOF has passed the point where it
//! stuck; then displacement control resumes. The steps of both bridges are marked
//! ([`crate::results::StepResult::bridge`]).

use super::snap_back::{Bridge, BRIDGE_DESIRED_ITERATIONS, BRIDGE_MAX_INCREMENTS};
use super::{clamp_to_target, At, Compliance, DissipationControl, Ended};
use crate::error::SolveError;
use crate::model::analysis::SnapBack;
use crate::solver::assembly::Structure;
use crate::solver::newton::Constraint;

/// Displacement control.
#[derive(Debug, Clone, PartialEq)]
pub struct DisplacementControl {
    dof: usize,
    target: f64,
    nominal: f64,
    /// The smallest increment the cuts reach, 2^−max_cuts of the nominal one.
    smallest: f64,
    snap_back: SnapBack,
    bridge: Option<Box<Bridge>>,
    /// The retry under the dissipation constraint, while it lasts.
    energy: Option<Box<EnergyBridge>>,
    /// Bridging increments so far in the stage.
    bridged: usize,
    /// ΔG of the last accepted increment and the total of the stage [N·mm].
    dissipated: (f64, f64),
    /// Load factor of the last accepted increment, and the one before.
    lambdas: (f64, f64),
}

/// Increments under the dissipation constraint after a refused step, until the controlled DOF
/// passes `pass`.
#[derive(Debug, Clone, PartialEq)]
struct EnergyBridge {
    control: DissipationControl,
    pass: f64,
    /// The refused step (its index from 0, as in the results).
    first_step: usize,
    increments: usize,
}

impl DisplacementControl {
    /// Global DOF `dof` to `target` in `steps` increments, cut at most `max_cuts` times.
    pub fn new(dof: usize, target: f64, steps: usize, max_cuts: u32, snap_back: SnapBack) -> Self {
        let nominal = target / steps as f64;
        Self {
            dof,
            target,
            nominal,
            smallest: nominal * 0.5_f64.powi(max_cuts as i32),
            snap_back,
            bridge: None,
            energy: None,
            bridged: 0,
            dissipated: (0.0, 0.0),
            lambdas: (0.0, 0.0),
        }
    }

    /// Whether the increments are taken by a snap-back bridge (of the hinge, or the retry
    /// under the dissipation constraint).
    pub(super) fn bridging(&self) -> bool {
        self.bridge.is_some() || self.energy.is_some()
    }

    /// The snap-back bridge under way, if any.
    pub(super) fn bridge(&self) -> Option<&Bridge> {
        self.bridge.as_deref()
    }

    /// Whether the increments are taken under the dissipation constraint.
    pub(super) fn retrying(&self) -> bool {
        self.energy.is_some()
    }

    pub(super) fn constraint<'a>(
        &self,
        at: &At<'a>,
        size: f64,
        compliance: Option<Compliance>,
        step: usize,
    ) -> Result<Constraint<'a>, SolveError> {
        if let Some(e) = &self.energy {
            return e.control.constraint(at, size, compliance, step);
        }
        Ok(match &self.bridge {
            Some(b) => b.constraint(at),
            None => Constraint::Displacement {
                dof: self.dof,
                target: clamp_to_target(at.u[self.dof] + self.nominal * size, self.target, self.nominal),
            },
        })
    }

    /// The secant predictor under the dissipation constraint ([`DissipationControl::predictor`]).
    pub(super) fn predictor(&self, at: &At<'_>) -> Option<(f64, f64)> {
        self.energy.as_ref().and_then(|e| e.control.predictor(at))
    }

    /// A converged increment from `at` (step `step`) unloaded elastically and was reverted:
    /// true when it is retried under the dissipation constraint (with a note), false when the
    /// stage ends (`snap_back = "stop"`, a retry already under way, or nothing has dissipated
    /// yet to size Δτ).
    pub(super) fn refused(&mut self, at: &At<'_>, step: usize, notes: &mut Vec<String>) -> bool {
        if self.energy.is_some() || self.snap_back == SnapBack::Stop {
            return false;
        }
        let (last, total) = self.dissipated;
        let tau = if last > 0.0 { last } else { total };
        if !(tau.is_finite() && tau > 0.0) {
            return false;
        }
        let stuck = at.u[self.dof] + self.smallest;
        let (pass, what) = match self.bridge.take() {
            Some(b) if (b.pass() - stuck) * self.nominal.signum() > 0.0 => (b.pass(), b.describe()),
            Some(b) => (stuck, b.describe()),
            None => (stuck, "displacement control".to_string()),
        };
        notes.push(format!(
            "step {step}: {what} found only an elastic unloading (refused); the step is retried under the \
             dissipation constraint, every increment dissipating Δτ = {tau:.6e} N·mm (the energy the last \
             accepted increment dissipated), until the controlled DOF passes {pass:.6}"
        ));
        self.energy = Some(Box::new(EnergyBridge {
            control: DissipationControl::retry(
                self.dof,
                self.nominal,
                tau,
                BRIDGE_DESIRED_ITERATIONS,
                at.lambda,
                Some((self.lambdas.0 - self.lambdas.1, last)),
            ),
            pass,
            first_step: step,
            increments: 0,
        }));
        true
    }

    pub(super) fn accepted(
        &mut self,
        iterations: usize,
        at: &At<'_>,
        dg: f64,
        notes: &mut Vec<String>,
    ) -> Result<bool, SolveError> {
        self.dissipated = (dg, self.dissipated.1 + dg);
        self.lambdas = (at.lambda, self.lambdas.0);
        if let Some(mut e) = self.energy.take() {
            e.control.accepted(iterations, at, dg, notes);
            e.increments += 1;
            self.bridged += 1;
            if (at.u[self.dof] - e.pass) * self.nominal.signum() >= 0.0 {
                notes.push(format!(
                    "steps {}–{}: {} increment(s) under the dissipation constraint took the path past the \
                     elastic unloading to {:.6}; displacement control resumed",
                    e.first_step,
                    at.steps - 1,
                    e.increments,
                    e.pass
                ));
                return Ok(true);
            }
            self.energy = Some(e);
            return Ok(false);
        }
        let Some(mut b) = self.bridge.take() else {
            return Ok(false);
        };
        b.adapt(iterations);
        self.bridged += 1;
        match b.passed(at, self.bridged, notes) {
            Ok(true) => Ok(true),
            Ok(false) => {
                self.bridge = Some(b);
                Ok(false)
            }
            Err(e) => Err(e),
        }
    }

    pub(super) fn failed(&mut self) {
        if let Some(e) = &mut self.energy {
            e.control.failed();
        }
        if let Some(b) = &mut self.bridge {
            b.dl *= 0.5;
        }
    }

    pub(super) fn exhausted(
        &mut self,
        st: &Structure,
        failure: SolveError,
        at: &At<'_>,
        first_step: usize,
        notes: &mut Vec<String>,
    ) -> Result<(), SolveError> {
        if let Some(e) = &self.energy {
            notes.push(format!(
                "steps {}–{}: the increments under the dissipation constraint failed before the controlled DOF \
                 came back to {:.6}",
                e.first_step,
                at.steps.saturating_sub(1),
                e.pass
            ));
            return Err(failure);
        }
        match self.bridge.take() {
            None => {
                if self.snap_back == SnapBack::Stop {
                    return Err(failure);
                }
                let pass = at.u[self.dof] + self.smallest;
                self.bridge = Some(Box::new(Bridge::start(
                    st,
                    failure,
                    at,
                    self.dof,
                    pass,
                    self.nominal,
                    first_step,
                )?));
                Ok(())
            }
            Some(b) => Err(b.failed(failure, at.steps, notes)),
        }
    }

    pub(super) fn finished(&self, at: &At<'_>) -> Option<Ended> {
        if let Some(e) = &self.energy {
            if self.bridged >= BRIDGE_MAX_INCREMENTS {
                return Some(Ended {
                    reason: format!(
                        "{BRIDGE_MAX_INCREMENTS} bridging increments in all (the last {} under the dissipation \
                         constraint from step {}) did not bring the controlled DOF back to {:.6}",
                        e.increments, e.first_step, e.pass
                    ),
                    target: false,
                });
            }
        }
        let u = at.u[self.dof];
        (u.abs() >= self.target.abs() * (1.0 - 1e-12))
            .then(|| Ended::target(format!("target displacement {} reached", self.target)))
    }

    pub(super) fn watched(&self) -> (usize, f64) {
        (self.dof, self.nominal.signum())
    }

    pub(super) fn fraction(&self, at: &At<'_>) -> f64 {
        at.u[self.dof] / self.target
    }

    pub(super) fn closing_note(&self, last_step: usize, notes: &mut Vec<String>) {
        if let Some(e) = &self.energy {
            if e.increments > 0 {
                notes.push(format!(
                    "steps {}–{last_step}: the run ended while retrying under the dissipation constraint \
                     (the controlled DOF had not come back to {:.6})",
                    e.first_step, e.pass
                ));
            }
        }
        if let Some(b) = &self.bridge {
            b.closing_note(last_step, notes);
        }
    }
}
