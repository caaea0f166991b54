//! The snap-back bridge of displacement control (`snap_back = "bridge"`, the default): when an
//! increment fails at the smallest size, the driver looks for the element and layer where the
//! material softens most (a crushing or cracking hinge, [`Structure::softening_hinge`]) and goes
//! on from the last converged state under indirect displacement control (de Borst 1987) of that
//! element's relative rotation θ_j − θ_i, which keeps growing while the hinge opens and the rest
//! of the beam unloads, so the load and the controlled DOF may both fall back. Where no material
//! softens, it controls instead the slip s = u_b − u_a + h_a θ_a + h_b θ_b of the connector
//! nearest to breaking ([`Structure::breaking_connector`]): through the drop of a stud row its
//! slip grows while the hinge of the beam unloads and the deflection, the load and the slips of
//! the other rows fall back (a snap-back of every measure but that slip). Its increment starts
//! at the change of the controlled measure in the last converged increment and adapts to the
//! Newton iterations like an arc length (for a connector, at most a quarter of its drop width
//! Δs per increment, so that the drop and the next row's ultimate slip are not stepped over).
//! Once the controlled DOF has passed the point where it stuck,
//! displacement control resumes. A bridge that fails, or more than [`BRIDGE_MAX_INCREMENTS`]
//! bridging increments in a stage, end the analysis; the results' notes list every bridge. (A
//! cylindrical arc length is not used for this: at such a point it follows the elastic
//! unloading branch.)

use super::At;
use crate::error::SolveError;
use crate::solver::assembly::Structure;
use crate::solver::newton::{Constraint, Terms};

/// Bridging increments a stage may take before the analysis gives up.
pub const BRIDGE_MAX_INCREMENTS: usize = 1000;

/// Newton iterations a bridging increment aims at; its size adapts as √(desired/actual).
pub(super) const BRIDGE_DESIRED_ITERATIONS: usize = 5;

/// What a bridge controls.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Bridged {
    /// The relative rotation of the element where the material softens most.
    Hinge,
    /// The slip of the connector nearest to breaking, at x [mm].
    Connector {
        /// Position [mm].
        x: f64,
    },
}

/// A snap-back of the controlled DOF being bridged by indirect displacement control.
#[derive(Debug, Clone, PartialEq)]
pub struct Bridge {
    /// Global index of the controlled DOF.
    dof: usize,
    /// Value the controlled DOF must pass (in the direction `sign`) to resume.
    pass: f64,
    /// Sign of the displacement-control increments.
    sign: f64,
    /// The controlled measure Σ c_k u_k: θ_j − θ_i of the softening element's layer, or the
    /// breaking connector's slip (unused terms have c = 0).
    terms: Terms,
    /// What is controlled, for the notes.
    what: Bridged,
    /// Direction in which the measure grows.
    opening: f64,
    /// Largest increment of the measure (∞ for a hinge, Δs/4 for a connector).
    max_dl: f64,
    /// Index of the first bridged step (from 0, as in the results).
    first_step: usize,
    /// Converged bridging increments so far.
    increments: usize,
    /// Increment of the measure [rad or mm].
    pub(super) dl: f64,
    /// The failure that started the bridge (reported if the bridge cannot even start).
    cause: SolveError,
}

impl Bridge {
    /// Starts bridging after `failure` (every cut of a displacement-control increment failed
    /// at step `first_step`), to go on until DOF `dof` passes `pass`; or `failure` when there
    /// is nothing to bridge with (no converged increment yet, no softening material, or a hinge
    /// that did not rotate in the last increment).
    pub(super) fn start(
        st: &Structure,
        failure: SolveError,
        at: &At<'_>,
        dof: usize,
        pass: f64,
        nominal: f64,
        first_step: usize,
    ) -> Result<Self, SolveError> {
        if at.previous.is_empty() {
            return Err(failure);
        }
        let (terms, what, max_dl) = if let Some([i, j]) = st.softening_hinge() {
            ([(j, 1.0), (i, -1.0), (j, 0.0), (j, 0.0)], Bridged::Hinge, f64::INFINITY)
        } else if let Some((x, drop, terms)) = st.breaking_connector() {
            (terms, Bridged::Connector { x }, 0.25 * drop)
        } else {
            return Err(failure);
        };
        let opened: f64 = terms.iter().map(|&(d, c)| c * at.previous[d]).sum();
        if !opened.is_finite() || opened == 0.0 {
            return Err(failure);
        }
        Ok(Self {
            dof,
            pass,
            sign: nominal.signum(),
            terms,
            what,
            opening: opened.signum(),
            max_dl,
            first_step,
            increments: 0,
            dl: opened.abs().min(max_dl),
            cause: failure,
        })
    }

    /// The measure it controls, in words.
    pub(super) fn describe(&self) -> String {
        match self.what {
            Bridged::Hinge => "control of the softening hinge's rotation".into(),
            Bridged::Connector { x } => format!("control of the slip of the breaking connector at x = {x:.1} mm"),
        }
    }

    /// After a converged increment of `iterations` Newton iterations: Δl × √(desired/actual)
    /// (×0.5 to ×2), at most the largest increment.
    pub(super) fn adapt(&mut self, iterations: usize) {
        self.dl = (self.dl * super::arc_length::adapt(BRIDGE_DESIRED_ITERATIONS, iterations)).min(self.max_dl);
    }

    /// The value the controlled DOF must pass to resume.
    pub(super) fn pass(&self) -> f64 {
        self.pass
    }

    /// The indirect constraint Σ c_k u_k = (Σ c_k u_k)₀ ± Δl.
    pub(super) fn constraint<'a>(&self, at: &At<'a>) -> Constraint<'a> {
        let now: f64 = self.terms.iter().map(|&(d, c)| c * at.u[d]).sum();
        Constraint::Indirect {
            terms: self.terms,
            target: now + self.opening * self.dl,
        }
    }

    /// After a converged bridging increment (the `bridged`-th of the stage), at `at`: Ok(true)
    /// with a note once the controlled DOF has passed the point where it stuck; the failure
    /// that started the bridge when the stage has bridged [`BRIDGE_MAX_INCREMENTS`] times.
    pub(super) fn passed(&mut self, at: &At<'_>, bridged: usize, notes: &mut Vec<String>) -> Result<bool, SolveError> {
        self.increments += 1;
        // `at.steps` steps are stored, this increment's the last: its index is one less
        let (first, last) = (self.first_step, at.steps - 1);
        if (at.u[self.dof] - self.pass) * self.sign >= 0.0 {
            notes.push(format!(
                "steps {first}–{last}: the controlled DOF could not reach {:.6} (a snap-back of \
                 the equilibrium path); {} increments under {} bridged it, then displacement control \
                 resumed (analysis.snap_back = \"bridge\")",
                self.pass,
                self.increments,
                self.describe()
            ));
            return Ok(true);
        }
        if bridged >= BRIDGE_MAX_INCREMENTS {
            notes.push(format!(
                "steps {first}–{last}: {BRIDGE_MAX_INCREMENTS} bridging increments in all did not bring \
                 the controlled DOF back to {:.6}; the analysis stops",
                self.pass
            ));
            return Err(self.cause.clone());
        }
        Ok(false)
    }

    /// The bridge failed with `failure` at its smallest increment, `steps` stored: the error
    /// that ends the analysis, with a note.
    pub(super) fn failed(self, failure: SolveError, steps: usize, notes: &mut Vec<String>) -> SolveError {
        if self.increments == 0 {
            notes.push(format!(
                "the displacement control could not advance, and {} could not bridge the point either",
                self.describe()
            ));
            return self.cause;
        }
        notes.push(format!(
            "steps {}–{}: the bridge of a snap-back of the controlled DOF failed before the DOF came \
             back to {:.6}",
            self.first_step,
            steps.saturating_sub(1),
            self.pass
        ));
        failure
    }

    /// The analysis ended inside this bridge at `last_step`.
    pub(super) fn closing_note(&self, last_step: usize, notes: &mut Vec<String>) {
        if self.increments > 0 {
            notes.push(format!(
                "steps {}–{last_step}: the run ended while bridging a snap-back of the controlled DOF \
                 (increments under {})",
                self.first_step,
                self.describe()
            ));
        }
    }
}
