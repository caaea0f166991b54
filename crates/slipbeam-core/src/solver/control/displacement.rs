//! Displacement control of one DOF (Batoz & Dhatt 1979): u_c goes from its start to `target`
//! in increments of `target / steps`; λ follows. At a snap-back (every cut of an increment
//! failed) it bridges the point under indirect control of the softening hinge
//! ([`super::snap_back`]) when `snap_back = "bridge"`.

use super::arc_length::adapt;
use super::snap_back::{Bridge, BRIDGE_DESIRED_ITERATIONS};
use super::{clamp_to_target, At, Ended};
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
    bridge: Option<Bridge>,
    /// Bridging increments so far in the stage.
    bridged: usize,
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
            bridged: 0,
        }
    }

    /// Whether the increments are taken by a snap-back bridge.
    pub(super) fn bridging(&self) -> bool {
        self.bridge.is_some()
    }

    pub(super) fn constraint<'a>(&self, at: &At<'a>, size: f64) -> Constraint<'a> {
        match &self.bridge {
            Some(b) => b.constraint(at),
            None => Constraint::Displacement {
                dof: self.dof,
                target: clamp_to_target(at.u[self.dof] + self.nominal * size, self.target, self.nominal),
            },
        }
    }

    pub(super) fn accepted(
        &mut self,
        iterations: usize,
        at: &At<'_>,
        notes: &mut Vec<String>,
    ) -> Result<bool, SolveError> {
        let Some(mut b) = self.bridge.take() else {
            return Ok(false);
        };
        b.dl *= adapt(BRIDGE_DESIRED_ITERATIONS, iterations);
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
        match self.bridge.take() {
            None => {
                if self.snap_back == SnapBack::Stop {
                    return Err(failure);
                }
                let pass = at.u[self.dof] + self.smallest;
                self.bridge = Some(Bridge::start(
                    st,
                    failure,
                    at,
                    self.dof,
                    pass,
                    self.nominal,
                    first_step,
                )?);
                Ok(())
            }
            Some(b) => Err(b.failed(failure, at.steps, notes)),
        }
    }

    pub(super) fn finished(&self, at: &At<'_>) -> Option<Ended> {
        let u = at.u[self.dof];
        (u.abs() >= self.target.abs() * (1.0 - 1e-12))
            .then(|| Ended::target(format!("target displacement {} reached", self.target)))
    }

    pub(super) fn fraction(&self, at: &At<'_>) -> f64 {
        at.u[self.dof] / self.target
    }

    pub(super) fn closing_note(&self, last_step: usize, notes: &mut Vec<String>) {
        if let Some(b) = &self.bridge {
            b.closing_note(last_step, notes);
        }
    }
}
