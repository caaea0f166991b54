//! The analysis driver: increments along the load path under load, displacement or arc-length
//! control, with automatic step cutting and stop conditions (theory.md §7).
//!
//! * An increment that fails (no convergence, singular tangent, no arc root) reverts every trial
//!   state and is retried at half its size, down to 2^−max_cuts of the nominal increment; after
//!   three consecutive easy increments (≤ 4 iterations) the size grows ×1.5 back towards the
//!   nominal one.
//! * Displacement control at a snap-back (`snap_back = "bridge"`, the default): when an
//!   increment fails at the smallest size, the driver looks for the element and layer where the
//!   material softens most (a crushing or cracking hinge) and goes on from the last converged
//!   state under indirect displacement control (de Borst 1987) of that element's relative
//!   rotation θ_j − θ_i, which keeps growing while the hinge opens and the rest of the beam
//!   unloads, so the load and the controlled DOF may both fall back. Its increment starts at the
//!   relative rotation of the last converged increment and adapts to the Newton iterations like an
//!   arc length. Once the controlled DOF has passed the point where it stuck, displacement
//!   control resumes. A bridge that fails, or more than [`BRIDGE_MAX_INCREMENTS`] bridging
//!   increments in a run, end the analysis; the results' notes list every bridge. (A cylindrical
//!   arc length is not used for this: at such a point it follows the elastic unloading branch.)
//! * Constant (dead) loads come first: load-controlled increments from none to all of them (one
//!   increment, cut like any other), after which they are held in every residual,
//!   r = λ F_ref + F_fixed − F_int; that state is stored as the first step, with λ = 0.
//! * The analysis ends when the target is reached, at `max_steps` (arc length), when λ falls below
//!   (1 − `stop_at_load_drop`) × its peak, or when an increment cannot be solved even at the
//!   smallest size: the converged steps are kept in every case, and `Results::ended` says why.

use super::assembly::Structure;
use super::newton::{solve_increment, Constraint, NewtonSettings, Start, StepReport, Workspace};
use crate::error::SolveError;
use crate::model::dofs::index;
use crate::model::Model;
use crate::results::{Results, StepResult};
use crate::spec::{AnalysisSpec, ContactMethod, DofSpec, SnapBack};

/// Where a running analysis is, handed to the observer of [`analyse_observed`] after every
/// converged increment, and after every failed attempt at one (before it is cut), so that a
/// user's Ctrl-C is honoured within one attempt even while a step keeps failing.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Progress {
    /// True after a converged increment; false after a failed attempt (the fields then describe
    /// the last converged increment).
    pub converged: bool,
    /// Converged increments so far.
    pub step: usize,
    /// Load factor of the last converged increment.
    pub load_factor: f64,
    /// Newton iterations of that increment.
    pub iterations: usize,
    /// How far along the path, 0 to 1: the control (load factor or displacement) over its target,
    /// or for arc length the increments over `max_steps`.
    pub fraction: f64,
}

/// The observer's answer: go on, or stop at this step boundary.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Flow {
    /// Go on with the next increment.
    Continue,
    /// Stop here; the converged steps are kept.
    Stop,
}

/// Iterations at or below which an increment counts as easy.
const EASY_ITERATIONS: usize = 4;

/// Bridging increments a run may take before the analysis gives up.
pub const BRIDGE_MAX_INCREMENTS: usize = 1000;

/// Newton iterations a bridging increment aims at; its size adapts as √(desired/actual).
const BRIDGE_DESIRED_ITERATIONS: usize = 5;

/// A snap-back of the controlled DOF being bridged by indirect displacement control.
struct Bridge {
    /// Global index of the controlled DOF.
    dof: usize,
    /// Value the controlled DOF must pass (in the direction `sign`) to resume.
    pass: f64,
    /// Sign of the displacement-control increments.
    sign: f64,
    /// Rotation DOFs [θ_i, θ_j] of the softening element's layer.
    hinge: [usize; 2],
    /// Direction in which θ_j − θ_i grows.
    opening: f64,
    /// Number of the first bridged step (1-based, as in the results).
    first_step: usize,
    /// Converged bridging increments so far.
    increments: usize,
    /// The failure that started the bridge (reported if the bridge cannot even start).
    cause: SolveError,
}

/// Runs the analysis of `model`.
pub fn analyse(model: &Model) -> Results {
    analyse_observed(model, &mut |_| Flow::Continue)
}

/// Runs the analysis of `model`, calling `observer` after every converged increment and every
/// failed attempt ([`Progress::converged`]); the analysis stops at that point when the observer
/// answers [`Flow::Stop`] (a user's Ctrl-C), with the converged steps kept (a failed attempt is
/// reverted first) and `stopped` = [`SolveError::Interrupted`].
pub fn analyse_observed(model: &Model, observer: &mut dyn FnMut(&Progress) -> Flow) -> Results {
    let mut results = Results::new(model);
    let mut st = match Structure::new(model, model.transform) {
        Ok(st) => st,
        Err(e) => {
            results.fail(SolveError::Singular {
                step: 0,
                detail: format!("{e:?}"),
            });
            return results;
        }
    };
    let mut run = Run::new(model, &st);
    let outcome = run.go(model, &mut st, &mut results, observer);
    if let Some(b) = &run.bridge {
        if b.increments > 0 {
            results.notes.push(format!(
                "steps {}–{}: the run ended while bridging a snap-back of the controlled DOF \
                 (increments controlling the rotation of the softening hinge)",
                b.first_step,
                results.steps.len()
            ));
        }
    }
    match outcome {
        Ok(reason) => results.ended = reason,
        Err(e) => results.fail(e),
    }
    results
}

/// State of a running analysis.
struct Run {
    ws: Workspace,
    u: Vec<f64>,
    lambda: f64,
    previous: Vec<f64>,
    peak: f64,
    settings: NewtonSettings,
    bridge: Option<Bridge>,
    /// Bridging increments so far in the run.
    bridged: usize,
}

impl Run {
    fn new(model: &Model, st: &Structure) -> Self {
        let n = model.n_dofs();
        let ns = model.analysis.newton();
        Self {
            ws: Workspace::new(n, st.n_equations()),
            u: vec![0.0; n],
            lambda: 0.0,
            previous: Vec::new(),
            peak: 0.0,
            settings: NewtonSettings {
                max_iterations: ns.max_iterations,
                tolerance: ns.tolerance,
                displacement_tolerance: ns.displacement_tolerance,
            },
            bridge: None,
            bridged: 0,
        }
    }

    /// Runs to the end; returns why it ended, or the failure.
    fn go(
        &mut self,
        model: &Model,
        st: &mut Structure,
        results: &mut Results,
        observer: &mut dyn FnMut(&Progress) -> Flow,
    ) -> Result<String, SolveError> {
        let max_cuts = model.analysis.newton().max_cuts;
        let drop = model.analysis.newton().stop_at_load_drop;
        self.apply_constant_loads(model, st, results)?;
        let (mut size, mut cuts, mut easy) = (1.0_f64, 0_u32, 0_usize);
        let mut dl = 0.0;
        // step numbers in messages are those of the results
        let mut step = results.steps.len();
        loop {
            // Remaining distance to the target, or None for arc length (no fixed end).
            if let Some(done) = self.finished(model, results.steps.len()) {
                return Ok(done);
            }
            step += 1;
            let u0 = self.u.clone();
            let lambda0 = self.lambda;
            let attempt = self.increment(model, st, &u0, lambda0, size, &mut dl, step);
            match attempt {
                Ok(mut report) => {
                    st.commit();
                    report.cuts = cuts;
                    let f_ext: Vec<f64> = model
                        .load
                        .iter()
                        .zip(self.ws.fixed_load())
                        .map(|(f, fc)| self.lambda * f + fc)
                        .collect();
                    results.steps.push(StepResult::capture(
                        st,
                        model,
                        self.lambda,
                        report.clone(),
                        &self.u,
                        self.ws.internal_force(),
                        &f_ext,
                    ));
                    self.previous = self.u.iter().zip(&u0).map(|(a, b)| a - b).collect();
                    easy = if report.iterations <= EASY_ITERATIONS {
                        easy + 1
                    } else {
                        0
                    };
                    cuts = 0;
                    if easy >= 3 && size < 1.0 {
                        size = (size * 1.5).min(1.0);
                        easy = 0;
                    }
                    if let Some(desired) = self.adaptive_iterations(model) {
                        let ratio = (desired as f64 / report.iterations.max(1) as f64).sqrt();
                        dl *= ratio.clamp(0.5, 2.0);
                    }
                    if self.bridge_passed(results)? {
                        size = 1.0;
                    }
                    self.peak = self.peak.max(self.lambda.abs());
                    let progress = Progress {
                        converged: true,
                        step: results.steps.len(),
                        load_factor: self.lambda,
                        iterations: report.iterations,
                        fraction: self.fraction_done(model, results.steps.len()),
                    };
                    if observer(&progress) == Flow::Stop {
                        return Err(SolveError::Interrupted { step: progress.step });
                    }
                    if let Some(d) = drop {
                        if self.lambda.abs() < (1.0 - d) * self.peak {
                            return Ok(format!(
                                "the load factor fell to {:.4} after the peak {:.4} (stop_at_load_drop = {d})",
                                self.lambda, self.peak
                            ));
                        }
                    }
                }
                Err(e) => {
                    st.revert();
                    self.u = u0;
                    self.lambda = lambda0;
                    step -= 1;
                    let progress = Progress {
                        converged: false,
                        step: results.steps.len(),
                        load_factor: self.lambda,
                        iterations: 0,
                        fraction: self.fraction_done(model, results.steps.len()),
                    };
                    if observer(&progress) == Flow::Stop {
                        return Err(SolveError::Interrupted { step: progress.step });
                    }
                    if size * 0.5 < 0.5_f64.powi(max_cuts as i32) {
                        let failure = SolveError::CutsExhausted {
                            last: Box::new(e),
                            cuts,
                            fraction: size,
                        };
                        match self.bridge.take() {
                            None => match self.start_bridge(model, st, failure, results.steps.len() + 1) {
                                Ok(first_dl) => {
                                    dl = first_dl;
                                    (size, cuts, easy) = (1.0, 0, 0);
                                    continue;
                                }
                                Err(failure) => return Err(failure),
                            },
                            Some(b) => {
                                if b.increments == 0 {
                                    results.notes.push(
                                        "the displacement control could not advance, and control of the softening \
                                         hinge could not bridge the point either"
                                            .into(),
                                    );
                                    return Err(b.cause);
                                }
                                results.notes.push(format!(
                                    "steps {}–{}: the bridge of a snap-back of the controlled DOF failed \
                                     before the DOF came back to {:.6}",
                                    b.first_step,
                                    results.steps.len(),
                                    b.pass
                                ));
                                return Err(failure);
                            }
                        }
                    }
                    cuts += 1;
                    easy = 0;
                    size *= 0.5;
                    if self.adaptive_iterations(model).is_some() {
                        dl *= 0.5;
                    }
                }
            }
        }
    }

    /// Applies the constant loads (if any) by load-controlled increments of their fraction μ from
    /// 0 to 1, starting with one increment and cutting on failure like the analysis, then holds
    /// them (F_fixed) and stores that state as the first step, with λ = 0.
    fn apply_constant_loads(
        &mut self,
        model: &Model,
        st: &mut Structure,
        results: &mut Results,
    ) -> Result<(), SolveError> {
        if model.constant_load.iter().all(|&f| f == 0.0) {
            return Ok(());
        }
        let max_cuts = model.analysis.newton().max_cuts;
        let (mut mu, mut size, mut easy, mut increments) = (0.0_f64, 1.0_f64, 0_usize, 0_usize);
        let mut total = StepReport::default();
        while mu < 1.0 {
            let u0 = self.u.clone();
            let next = if mu + size >= 1.0 - 1e-9 { 1.0 } else { mu + size };
            self.lambda = next;
            let start = Start { u: &u0, lambda: mu };
            let solved = Self::solve(
                model,
                st,
                &mut self.ws,
                (&mut self.u, &mut self.lambda),
                self.settings,
                &start,
                &model.constant_load,
                Constraint::Load,
                1,
            );
            match solved {
                Ok(report) => {
                    st.commit();
                    mu = next;
                    increments += 1;
                    total.iterations += report.iterations;
                    total.uzawa += report.uzawa;
                    total.residuals = report.residuals;
                    easy = if report.iterations <= EASY_ITERATIONS {
                        easy + 1
                    } else {
                        0
                    };
                    if easy >= 3 && size < 1.0 {
                        size = (size * 1.5).min(1.0);
                        easy = 0;
                    }
                }
                Err(e) => {
                    st.revert();
                    self.u = u0;
                    if size * 0.5 < 0.5_f64.powi(max_cuts as i32) {
                        return Err(SolveError::ConstantLoads {
                            fraction: mu,
                            last: Box::new(e),
                        });
                    }
                    size *= 0.5;
                    total.cuts += 1;
                    easy = 0;
                }
            }
        }
        self.lambda = 0.0;
        self.ws.set_fixed_load(&model.constant_load);
        results.steps.push(StepResult::capture(
            st,
            model,
            0.0,
            total,
            &self.u,
            self.ws.internal_force(),
            &model.constant_load,
        ));
        results.notes.push(format!(
            "step 1: the constant loads alone (load factor 0), applied in {increments} increment{}; \
             from there the load factor multiplies the other loads",
            if increments == 1 { "" } else { "s" }
        ));
        Ok(())
    }

    /// The desired iterations of adaptive increments in use (an arc-length analysis or a
    /// snap-back bridge), or None under load or displacement control.
    fn adaptive_iterations(&self, model: &Model) -> Option<usize> {
        match &model.analysis {
            AnalysisSpec::ArcLength(a) => Some(a.desired_iterations),
            _ if self.bridge.is_some() => Some(BRIDGE_DESIRED_ITERATIONS),
            _ => None,
        }
    }

    /// Starts bridging a snap-back of the controlled DOF after `failure` (every cut of a
    /// displacement-control increment failed at step `first_step`); returns the first increment
    /// of the hinge rotation, or `failure` when there is nothing to bridge with (load or
    /// arc-length control, `snap_back = "stop"`, no converged increment yet, no softening
    /// material, or a hinge that did not rotate in the last increment).
    fn start_bridge(
        &mut self,
        model: &Model,
        st: &Structure,
        failure: SolveError,
        first_step: usize,
    ) -> Result<f64, SolveError> {
        let AnalysisSpec::DisplacementControl(s) = &model.analysis else {
            return Err(failure);
        };
        if s.snap_back == SnapBack::Stop || self.previous.is_empty() {
            return Err(failure);
        }
        let Some(hinge) = st.softening_hinge() else {
            return Err(failure);
        };
        let opened = self.previous[hinge[1]] - self.previous[hinge[0]];
        if !opened.is_finite() || opened == 0.0 {
            return Err(failure);
        }
        let dof = global(model, &s.control);
        let nominal = s.target / s.steps as f64;
        let smallest = nominal * 0.5_f64.powi(s.newton.max_cuts as i32);
        self.bridge = Some(Bridge {
            dof,
            pass: self.u[dof] + smallest,
            sign: nominal.signum(),
            hinge,
            opening: opened.signum(),
            first_step,
            increments: 0,
            cause: failure,
        });
        Ok(opened.abs())
    }

    /// After a converged increment: counts it if a bridge is on, and ends the bridge (with a
    /// note) once the controlled DOF has passed the point where it stuck; Ok(true) when it
    /// ended. More than [`BRIDGE_MAX_INCREMENTS`] bridging increments in the whole run end the
    /// analysis with the failure that started the bridge.
    fn bridge_passed(&mut self, results: &mut Results) -> Result<bool, SolveError> {
        let Some(mut b) = self.bridge.take() else {
            return Ok(false);
        };
        b.increments += 1;
        self.bridged += 1;
        let (first, last) = (b.first_step, results.steps.len());
        if (self.u[b.dof] - b.pass) * b.sign >= 0.0 {
            results.notes.push(format!(
                "steps {first}–{last}: the controlled DOF could not reach {:.6} (a snap-back of \
                 the equilibrium path); {} increments controlling the rotation of the softening \
                 hinge bridged it, then displacement control resumed (analysis.snap_back = \"bridge\")",
                b.pass, b.increments
            ));
            return Ok(true);
        }
        if self.bridged >= BRIDGE_MAX_INCREMENTS {
            results.notes.push(format!(
                "steps {first}–{last}: {BRIDGE_MAX_INCREMENTS} bridging increments in all did not bring \
                 the controlled DOF back to {:.6}; the analysis stops",
                b.pass
            ));
            return Err(b.cause);
        }
        self.bridge = Some(b);
        Ok(false)
    }

    /// How far along the path the analysis is, 0 to 1 (arc length: increments of `max_steps`).
    fn fraction_done(&self, model: &Model, steps: usize) -> f64 {
        let f = match &model.analysis {
            AnalysisSpec::LoadControl(s) => self.lambda / s.target,
            AnalysisSpec::DisplacementControl(s) => self.u[global(model, &s.control)] / s.target,
            AnalysisSpec::ArcLength(s) => steps as f64 / s.max_steps as f64,
        };
        if f.is_finite() {
            f.clamp(0.0, 1.0)
        } else {
            0.0
        }
    }

    /// Why the analysis is finished, if it is.
    fn finished(&self, model: &Model, steps: usize) -> Option<String> {
        match &model.analysis {
            AnalysisSpec::LoadControl(s) => (self.lambda.abs() >= s.target.abs() * (1.0 - 1e-12))
                .then(|| format!("target load factor {} reached", s.target)),
            AnalysisSpec::DisplacementControl(s) => {
                let u = self.u[global(model, &s.control)];
                (u.abs() >= s.target.abs() * (1.0 - 1e-12)).then(|| format!("target displacement {} reached", s.target))
            }
            AnalysisSpec::ArcLength(s) => {
                if let Some(t) = s.target_load_factor {
                    if self.lambda.abs() >= t.abs() {
                        return Some(format!("target load factor {t} reached"));
                    }
                }
                if let (Some(c), Some(t)) = (&s.control, s.target_displacement) {
                    if self.u[global(model, c)].abs() >= t.abs() {
                        return Some(format!("target displacement {t} reached"));
                    }
                }
                (steps >= s.max_steps).then(|| format!("max_steps = {} increments done", s.max_steps))
            }
        }
    }

    /// One increment of relative size `size`.
    #[allow(clippy::too_many_arguments)]
    fn increment(
        &mut self,
        model: &Model,
        st: &mut Structure,
        u0: &[f64],
        lambda0: f64,
        size: f64,
        dl: &mut f64,
        step: usize,
    ) -> Result<StepReport, SolveError> {
        let start = Start { u: u0, lambda: lambda0 };
        let f = &model.load;
        let bridge = self.bridge.as_ref().map(|b| (b.hinge, b.opening));
        let constraint = match (&model.analysis, bridge) {
            (AnalysisSpec::DisplacementControl(_), Some((hinge, opening))) => Constraint::Indirect {
                terms: [(hinge[1], 1.0), (hinge[0], -1.0)],
                target: u0[hinge[1]] - u0[hinge[0]] + opening * *dl,
            },
            (AnalysisSpec::LoadControl(s), _) => {
                let nominal = s.target / s.steps as f64;
                self.lambda = clamp_to_target(lambda0 + nominal * size, s.target, nominal);
                Constraint::Load
            }
            (AnalysisSpec::DisplacementControl(s), None) => {
                let dof = global(model, &s.control);
                let nominal = s.target / s.steps as f64;
                Constraint::Displacement {
                    dof,
                    target: clamp_to_target(u0[dof] + nominal * size, s.target, nominal),
                }
            }
            (AnalysisSpec::ArcLength(s), _) => {
                if *dl == 0.0 {
                    *dl = initial_arc(st, &self.u, f, s.initial_load_factor, step)?;
                }
                Constraint::Arc {
                    dl: *dl,
                    previous: &self.previous,
                    sign: s.initial_load_factor.signum(),
                }
            }
        };
        Self::solve(
            model,
            st,
            &mut self.ws,
            (&mut self.u, &mut self.lambda),
            self.settings,
            &start,
            f,
            constraint,
            step,
        )
    }

    /// Newton under `constraint` from `start`, inside the Uzawa loop (theory.md §6.4): the
    /// multipliers fixed during Newton, updated λ ← ⟨λ − p g⟩ until the penetration is within
    /// tolerance; material histories restart from the committed state at every update, the
    /// multipliers are committed with the increment.
    #[allow(clippy::too_many_arguments)]
    fn solve(
        model: &Model,
        st: &mut Structure,
        ws: &mut Workspace,
        (u, lambda): (&mut [f64], &mut f64),
        settings: NewtonSettings,
        start: &Start<'_>,
        f: &[f64],
        constraint: Constraint<'_>,
        step: usize,
    ) -> Result<StepReport, SolveError> {
        let uzawa = model.contact.filter(|c| c.method == ContactMethod::AugmentedLagrangian);
        let mut updates = 0;
        loop {
            let mut report = solve_increment(st, ws, start, u, lambda, f, constraint, settings, step)?;
            let pen = st.max_penetration();
            let tension = st.contact_in_tension();
            st.freeze_contact(false);
            match uzawa {
                Some(c) if pen > c.tolerance || tension => {
                    if updates >= c.max_updates {
                        return Err(SolveError::UzawaNotConverged {
                            step,
                            penetration: pen,
                            updates,
                            tolerance: c.tolerance,
                        });
                    }
                    st.uzawa_update();
                    updates += 1;
                }
                _ => {
                    report.uzawa = updates;
                    return Ok(report);
                }
            }
        }
    }
}

/// `next`, or `target` if `next` went past it (increments of sign `nominal`).
/// The next control value, snapped to the target when it would pass it or fall short of it by
/// less than 1e-6 of a nominal increment (round-off of many summed increments must not leave a
/// sliver step at the end).
fn clamp_to_target(next: f64, target: f64, nominal: f64) -> f64 {
    if (next - target) * nominal.signum() > -1e-6 * nominal.abs() {
        target
    } else {
        next
    }
}

/// Δl = |Δλ₁| ‖K⁻¹ F_ref‖ (weighted) with the tangent of the committed state `u` (the virgin
/// tangent, or the one under the constant loads).
fn initial_arc(st: &mut Structure, u: &[f64], f: &[f64], dlambda: f64, step: usize) -> Result<f64, SolveError> {
    let mut fi = vec![0.0; f.len()];
    st.assemble(u, &mut fi, true)
        .map_err(|e| SolveError::Singular { step, detail: e.reason })?;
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
    st.revert();
    let norm: f64 = (0..f.len())
        .filter_map(|d| st.equation(d).map(|q| (rhs[q] / st.norm_weight(d)).powi(2)))
        .sum::<f64>()
        .sqrt();
    Ok(dlambda.abs() * norm)
}

/// Global index of a DOF given by position (the mesh has a node there).
fn global(model: &Model, d: &DofSpec) -> usize {
    let node = model.mesh.node_at(d.x).unwrap_or(0);
    index(node, d.layer, d.dof)
}
