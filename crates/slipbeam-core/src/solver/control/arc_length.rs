//! Arc length (Crisfield 1981, cylindrical): ‖Δu‖ = Δl (weighted norm), passing load and
//! displacement maxima. The first Δl = |Δλ₁| ‖K⁻¹ F_ref‖ with the tangent of the committed state;
//! after each increment Δl is scaled by √(desired / actual iterations) (×0.5 to ×2), and halved
//! with a failed attempt.

use super::{At, Ended};
use crate::error::SolveError;
use crate::solver::assembly::Structure;
use crate::solver::newton::Constraint;

/// Arc-length control.
#[derive(Debug, Clone, PartialEq)]
pub struct ArcLength {
    initial_load_factor: f64,
    desired_iterations: usize,
    max_steps: usize,
    target_load_factor: Option<f64>,
    /// (global DOF, target) of the displacement that ends the stage.
    target_displacement: Option<(usize, f64)>,
    /// Current arc length (0 until the first increment).
    dl: f64,
}

impl ArcLength {
    /// First increment at λ = `initial_load_factor`, at most `max_steps` increments, Δl adapted
    /// to `desired_iterations`; ends at `target_load_factor` or when the global DOF reaches its
    /// target (`target_displacement`).
    pub fn new(
        initial_load_factor: f64,
        max_steps: usize,
        desired_iterations: usize,
        target_load_factor: Option<f64>,
        target_displacement: Option<(usize, f64)>,
    ) -> Self {
        Self {
            initial_load_factor,
            desired_iterations,
            max_steps,
            target_load_factor,
            target_displacement,
            dl: 0.0,
        }
    }

    pub(super) fn constraint<'a>(
        &mut self,
        st: &mut Structure,
        at: &At<'a>,
        f: &[f64],
        step: usize,
    ) -> Result<Constraint<'a>, SolveError> {
        if self.dl == 0.0 {
            self.dl = initial_arc(st, at.u, f, self.initial_load_factor, step)?;
        }
        Ok(Constraint::Arc {
            dl: self.dl,
            previous: at.previous,
            sign: self.initial_load_factor.signum(),
        })
    }

    pub(super) fn accepted(&mut self, iterations: usize) {
        self.dl *= adapt(self.desired_iterations, iterations);
    }

    pub(super) fn failed(&mut self) {
        self.dl *= 0.5;
    }

    pub(super) fn finished(&self, at: &At<'_>) -> Option<Ended> {
        if let Some(t) = self.target_load_factor {
            if at.lambda.abs() >= t.abs() {
                return Some(Ended::target(format!("target load factor {t} reached")));
            }
        }
        if let Some((dof, t)) = self.target_displacement {
            if at.u[dof].abs() >= t.abs() {
                return Some(Ended::target(format!("target displacement {t} reached")));
            }
        }
        (at.steps >= self.max_steps).then(|| Ended {
            reason: format!("max_steps = {} increments done", self.max_steps),
            target: false,
        })
    }

    pub(super) fn watched(&self) -> Option<(usize, f64)> {
        self.target_displacement.map(|(d, t)| (d, t.signum()))
    }

    pub(super) fn fraction(&self, at: &At<'_>) -> f64 {
        at.steps as f64 / self.max_steps as f64
    }
}

/// The factor √(desired/actual) on an adaptive increment, within ×0.5 to ×2.
pub(super) fn adapt(desired: usize, iterations: usize) -> f64 {
    (desired as f64 / iterations.max(1) as f64).sqrt().clamp(0.5, 2.0)
}

/// Δl = |Δλ₁| ‖K⁻¹ F_ref‖ (weighted) with the tangent of the committed state `u` (the virgin
/// tangent, or the one under the loads held from earlier stages).
fn initial_arc(st: &mut Structure, u: &[f64], f: &[f64], dlambda: f64, step: usize) -> Result<f64, SolveError> {
    let ue = super::reference_solution(st, u, f, step)?;
    let norm: f64 = (0..f.len())
        .filter(|&d| st.equation(d).is_some())
        .map(|d| (ue[d] / st.norm_weight(d)).powi(2))
        .sum::<f64>()
        .sqrt();
    Ok(dlambda.abs() * norm)
}
