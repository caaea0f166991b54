//! The analysis driver (theory.md §7): an analysis is a list of [`Stage`]s, each a path control
//! ([`super::control`]) with its reference load; one step-cutting loop runs every stage.
//!
//! * **Stages.** A stage's load factor λ multiplies its own reference load F; the loads of the
//!   stages before it are held at their final values, F_held, in every residual
//!   r = λ F + F_held − F_int. Each stage starts from the converged state of the one before, with
//!   λ = 0. A stage that reaches its target passes on to the next; one that ends otherwise (load
//!   drop, `max_steps`) ends the analysis. The model's construction stages
//!   (`crate::model::stages`) are stages with [`Changes`] applied at their start ([`Run::change`]:
//!   removed supports replaced by their reactions, released by the stage's λ; the stage's
//!   restraints and equations; the slab and connectors it activates joined stress-free). Without
//!   construction stages the model's analysis is one stage, preceded by the constant (dead)
//!   loads when there are any: a load-controlled stage from none to all of them (one increment,
//!   cut like any other), stored once at its end as the first step, with λ = 0.
//! * **Step cutting** ([`Cutter`]): an increment that fails (no convergence, singular tangent, no
//!   arc root) reverts every trial state and is retried at half its size, down to 2^−max_cuts of
//!   the nominal increment; after three consecutive easy increments (≤ 4 iterations) the size
//!   grows ×1.5 back towards the nominal one. At the smallest size the path control may go on
//!   another way (the snap-back bridge of displacement control) or the analysis stops.
//! * **Path integrity:** a converged increment on which the structure unloads elastically (the
//!   load factor falls and it dissipates nothing, [`Energy::unloads_elastically`]) is not
//!   the response to the loading: it is reverted, never stored, and the path control either goes
//!   on another way (the dissipation control switches to its dissipation constraint) or ends the
//!   stage with that reason ([`PathControl::refused`]).
//! * **Stopping:** at the target, at `max_steps` (arc length, dissipation control), when λ falls
//!   below (1 − `stop_at_load_drop`) × its peak in the stage, when an increment cannot be solved
//!   even at the smallest size, at a refused elastic unloading, or when the observer says stop:
//!   the converged steps are kept in every case, and `Results::ended` says why.

use super::assembly::Structure;
use super::checkpoint::{Checkpoint, RunState};
use super::control::{At, Compliance, Ended, Energy, First, PathControl};
use super::newton::Constraint;
use super::newton::{NewtonSettings, Start, StepReport, Workspace};
use super::uzawa;
use crate::error::SolveError;
use crate::material::Increment;
use crate::model::dofs::describe;
use crate::model::stages::{Changes, Sustain};
use crate::model::Model;
use crate::results::{fiber_layout, Restraint, Results, StageRecord, StepResult, PENETRATION_SAMPLES};

/// Where a running analysis is, handed to the observer of [`analyse_observed`] after every
/// stored increment, and after every failed attempt at one (before it is cut), so that a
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
    /// How far along the stage, 0 to 1: the control (load factor or displacement) over its
    /// target, or for arc length the increments over `max_steps`; with construction stages, how
    /// far along the run, (k + that)/n in stage k of n.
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

/// What a stage is for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StageKind {
    /// The constant loads: stored once, at the end (λ = 0 from there on), with a note.
    ConstantLoads,
    /// A loading stage: every converged increment is stored.
    Loading,
}

/// One stage of an analysis.
#[derive(Debug, Clone, PartialEq)]
pub struct Stage {
    /// What it is for.
    pub kind: StageKind,
    /// Its path control.
    pub control: PathControl,
    /// The reference load its λ multiplies (6 per node) [N, N·mm].
    pub load: Vec<f64>,
    /// Newton settings.
    pub newton: NewtonSettings,
    /// Cuts allowed per increment.
    pub max_cuts: u32,
    /// Stop when λ falls below (1 − this) × its peak.
    pub stop_at_load_drop: Option<f64>,
    /// Name shown in outputs.
    pub name: String,
    /// What a construction stage changes at its start (none for the model's own analysis).
    pub changes: Option<Changes>,
    /// How long its loads are then held while the concrete creeps and shrinks (none: no time
    /// passes).
    pub sustain: Option<Sustain>,
}

impl Stage {
    /// A stage that only holds the loads for a time: nothing to load, release or impose.
    fn holds_only(&self) -> bool {
        self.sustain.is_some()
            && self.load.iter().all(|&f| f == 0.0)
            && self
                .changes
                .as_ref()
                .is_none_or(|c| c.imposed.iter().flatten().all(|&v| v == 0.0))
    }
}

fn newton_settings(ns: &crate::model::analysis::Newton) -> NewtonSettings {
    NewtonSettings {
        max_iterations: ns.max_iterations,
        tolerance: ns.tolerance,
        displacement_tolerance: ns.displacement_tolerance,
        line_search: ns.line_search,
    }
}

impl Stage {
    /// The stages of `model`: its construction stages, or else its constant loads (if any), then
    /// its analysis.
    pub fn of_model(model: &Model) -> Vec<Self> {
        if let Some(staging) = &model.staging {
            return staging
                .stages
                .iter()
                .map(|p| Self {
                    kind: StageKind::Loading,
                    control: PathControl::of_analysis(model, &p.analysis),
                    load: p.load.clone(),
                    newton: newton_settings(&p.analysis.newton),
                    max_cuts: p.analysis.newton.max_cuts,
                    stop_at_load_drop: p.analysis.newton.stop_at_load_drop,
                    name: p.name.clone(),
                    changes: Some(p.changes.clone()),
                    sustain: p.sustain,
                })
                .collect();
        }
        let ns = model.analysis.newton;
        let newton = newton_settings(&ns);
        let mut stages = Vec::new();
        if model.constant_load.iter().any(|&f| f != 0.0) {
            stages.push(Self {
                kind: StageKind::ConstantLoads,
                control: PathControl::Load(super::control::LoadControl::new(1.0, 1)),
                load: model.constant_load.clone(),
                newton,
                max_cuts: ns.max_cuts,
                stop_at_load_drop: None,
                name: "constant loads".into(),
                changes: None,
                sustain: None,
            });
        }
        stages.push(Self {
            kind: StageKind::Loading,
            control: PathControl::of_model(model),
            load: model.load.clone(),
            newton,
            max_cuts: ns.max_cuts,
            stop_at_load_drop: ns.stop_at_load_drop,
            name: "loading".into(),
            changes: None,
            sustain: None,
        });
        stages
    }
}

/// Iterations at or below which an increment counts as easy.
const EASY_ITERATIONS: usize = 4;

/// The size of the next increment relative to the nominal one: halved on failure, grown back
/// after easy increments.
struct Cutter {
    size: f64,
    cuts: u32,
    easy: usize,
    max_cuts: u32,
}

impl Cutter {
    fn new(max_cuts: u32) -> Self {
        Self {
            size: 1.0,
            cuts: 0,
            easy: 0,
            max_cuts,
        }
    }

    /// After a converged increment of `iterations`.
    fn converged(&mut self, iterations: usize) {
        self.easy = if iterations <= EASY_ITERATIONS {
            self.easy + 1
        } else {
            0
        };
        self.cuts = 0;
        if self.easy >= 3 && self.size < 1.0 {
            self.size = (self.size * 1.5).min(1.0);
            self.easy = 0;
        }
    }

    /// False when the size is already the smallest allowed.
    fn can_halve(&self) -> bool {
        self.size * 0.5 >= 0.5_f64.powi(self.max_cuts as i32)
    }

    fn halve(&mut self) {
        self.cuts += 1;
        self.easy = 0;
        self.size *= 0.5;
    }

    fn restart(&mut self) {
        (self.size, self.cuts, self.easy) = (1.0, 0, 0);
    }
}

/// Runs the analysis of `model`.
pub fn analyse(model: &Model) -> Results {
    analyse_observed(model, &mut |_| Flow::Continue)
}

/// Runs the analysis of `model`, calling `observer` after every stored increment and every
/// failed attempt ([`Progress::converged`]); the analysis stops at that point when the observer
/// answers [`Flow::Stop`] (a user's Ctrl-C), with the converged steps kept (a failed attempt is
/// reverted first) and `stopped` = [`SolveError::Interrupted`].
pub fn analyse_observed(model: &Model, observer: &mut dyn FnMut(&Progress) -> Flow) -> Results {
    analyse_stages(model, Stage::of_model(model), observer)
}

/// Runs `stages` one after the other on `model` (whose own analysis and constant loads are not
/// used: see [`Stage::of_model`] for those).
///
/// With adaptive contact points (`contact.points = "adaptive"`, the default) the run is repeated
/// from the start, at most [`MAX_CONTACT_REPEATS`] times, while the gap sampled between the
/// contact points of some element penetrated by more than the tolerance at a stored step: each
/// repetition enforces contact at every sample point of those elements
/// ([`crate::constraint::Contact::to_refine`]). The results are those of the last run, with a
/// note on the elements refined; an interrupted run is not repeated.
pub fn analyse_stages(model: &Model, stages: Vec<Stage>, observer: &mut dyn FnMut(&Progress) -> Flow) -> Results {
    analyse_restarting(model, stages, observer, Restart::default()).0
}

/// Where a run starts and what it saves ([`analyse_restarting`]).
#[derive(Debug, Clone, Copy, Default)]
pub struct Restart<'a> {
    /// Continue after the stage of this checkpoint (its state replaces the unloaded one; the
    /// model must be the checkpoint's, [`crate::resume`] checks it).
    pub from: Option<&'a Checkpoint>,
    /// Take a checkpoint at the end of this stage (0-based).
    pub save_after: Option<usize>,
}

/// As [`analyse_stages`], from a checkpoint or from the unloaded state, with a checkpoint at the
/// end of the stage `restart.save_after` (none when the run does not finish that stage). A
/// continued run is not repeated with refined contact elements (the stages before it are not
/// run again): it keeps the checkpoint's and says so in a note if it would need more.
pub fn analyse_restarting(
    model: &Model,
    stages: Vec<Stage>,
    observer: &mut dyn FnMut(&Progress) -> Flow,
    restart: Restart<'_>,
) -> (Results, Option<Checkpoint>) {
    let mut refined: Vec<usize> = restart.from.map(|c| c.refined.clone()).unwrap_or_default();
    let mut runs = 1;
    // the work of the runs repeated with refined contact counts too
    let mut earlier = crate::solver::Work::default();
    loop {
        let (mut results, st, saved) = analyse_once(model, stages.clone(), &refined, observer, restart);
        results.work = results.work.plus(earlier);
        earlier = results.work;
        let Some(st) = st else { return (results, saved) };
        let interrupted = matches!(results.stopped, Some(SolveError::Interrupted { .. }));
        let more = st.contact.to_refine();
        if restart.from.is_some() && !more.is_empty() {
            results.notes.push(format!(
                "contact: the gap sampled between the nodes penetrated by more than the tolerance in {} element{} \
                 after the checkpoint; a continued run is not repeated with contact at their sample points (the \
                 stages before it would have to run again): run the whole model for that",
                more.len(),
                if more.len() == 1 { "" } else { "s" }
            ));
            return (results, saved);
        }
        if interrupted || more.is_empty() || runs > MAX_CONTACT_REPEATS {
            if !refined.is_empty() {
                results
                    .notes
                    .push(contact_note(model, &refined, runs, st.contact.deepest()));
            }
            return (results, saved);
        }
        refined.extend(more);
        refined.sort_unstable();
        runs += 1;
    }
}

/// Repetitions of a run with refined contact elements, at most ([`analyse_stages`]).
pub const MAX_CONTACT_REPEATS: usize = 3;

/// The note on the contact elements refined by the repetitions of a run, with the deepest
/// penetration left between the points (`depth` [mm] in element `e`).
fn contact_note(model: &Model, refined: &[usize], runs: usize, (depth, e): (f64, usize)) -> String {
    let short = crate::check::short;
    let tolerance = model.contact.map_or(0.0, |c| c.tolerance);
    let geometry = model.element_geometry();
    let outcome = if depth > tolerance {
        let g = &geometry[e];
        format!(
            "the sampled gap still penetrates by {depth:.3e} mm in element {e} (x = {}–{} mm), more than the \
             tolerance {tolerance} mm: refine the mesh there",
            short(g.x_start),
            short(g.x_start + g.length)
        )
    } else {
        format!("the sampled gap now penetrates by at most {depth:.3e} mm")
    };
    let span: Vec<String> = refined.iter().map(|&e| e.to_string()).collect();
    format!(
        "contact: the gap sampled between the nodes penetrated by more than the tolerance in {} element{} ({}): \
         there contact is enforced at all {} sample points; the analysis was run {runs} times and these are the \
         results of the last run; {outcome}",
        refined.len(),
        if refined.len() == 1 { "" } else { "s" },
        span.join(", "),
        PENETRATION_SAMPLES + 1,
    )
}

/// One run of `stages` from the unloaded state, with contact at every sample point of the
/// elements `refined`; the structure at its end (none when it could not be assembled).
fn analyse_once(
    model: &Model,
    mut stages: Vec<Stage>,
    refined: &[usize],
    observer: &mut dyn FnMut(&Progress) -> Flow,
    restart: Restart<'_>,
) -> (Results, Option<Structure>, Option<Checkpoint>) {
    let mut results = empty_results(model);
    let mut st = match Structure::new(model, model.transform) {
        Ok(st) => st,
        Err(e) => {
            results.fail(SolveError::Singular {
                step: 0,
                detail: format!("{e:?}"),
            });
            return (results, None, None);
        }
    };
    for &e in refined {
        st.contact.refine(e, results.geometry[e].length);
    }
    if let Some(staging) = &model.staging {
        if staging.slab_absent {
            st.remove_slab();
        }
        for &zone in &staging.connection_absent {
            st.remove_connectors(zone);
        }
    }
    let n = model.n_dofs();
    let mut run = Run {
        ws: Workspace::new(n, st.n_equations()),
        u: vec![0.0; n],
        lambda: 0.0,
        previous: Vec::new(),
        held: vec![0.0; n],
        slab: true,
        imposed_held: [[0.0; 2]; 3],
        stage_of: (0, 1),
        time: model.time.as_ref().map_or(0.0, |t| t.age),
        slab_joined: match &model.staging {
            Some(staging) if staging.slab_absent => None,
            _ => model.time.as_ref().map(|t| t.age),
        },
        shrinkage: 0.0,
    };
    st.set_increment(Increment { t: run.time, dt: 0.0 });
    // a continued run: the checkpoint's state, and the stages after its stage
    let (skip, before) = match restart.from {
        Some(cp) => {
            st.elements.clone_from(&cp.elements);
            st.contact = cp.contact.clone();
            run.restore(&cp.run);
            (cp.stage + 1, cp.steps)
        }
        None => (0, 0),
    };
    let mut saved = None;
    let mut outcome = Ok(Ended {
        reason: "no stage to run".into(),
        target: true,
    });
    let mut last = None;
    let stages_len = stages.len();
    for (k, stage) in stages.iter_mut().enumerate().skip(skip) {
        last = Some(k);
        let first = results.steps.len();
        results.begin_stage();
        if model.staging.is_some() {
            run.stage_of = (k, stages_len);
        }
        outcome = run.change(stage, &mut st, first).and_then(|()| {
            if stage.holds_only() {
                Ok(Ended::target("nothing to load".into()))
            } else {
                run.stage(model, stage, &mut st, &mut results, observer)
            }
        });
        if let (Some(sustain), Ok(ended)) = (stage.sustain, &outcome) {
            if ended.target {
                outcome = run.sustain(model, stage, sustain, &mut st, &mut results, observer);
            }
        }
        for s in &mut results.steps[first..] {
            s.stage = results.stages.len();
        }
        results.stages.push(StageRecord {
            name: stage.name.clone(),
            steps: first..results.steps.len(),
            ended: match &outcome {
                Ok(e) => e.reason.clone(),
                Err(e) => e.to_string(),
            },
        });
        if !matches!(&outcome, Ok(e) if e.target) {
            break;
        }
        if restart.save_after == Some(k) {
            let steps = before + results.steps.len();
            saved = Some(Checkpoint::take(&st, run.state(), k, &stage.name, steps, refined));
        }
    }
    if let Some(k) = last {
        stages[k]
            .control
            .closing_note(results.steps.len().saturating_sub(1), &mut results.notes);
    }
    match outcome {
        Ok(ended) => results.ended = ended.reason,
        Err(e) => results.fail(e),
    }
    results.work = st.work();
    (results, Some(st), saved)
}

/// The results of `model` before its first step: what they carry of the model.
fn empty_results(model: &Model) -> Results {
    let restraints = model
        .restrained
        .iter()
        .map(|&d| {
            let (node, layer, dof) = describe(d);
            Restraint {
                node,
                x: model.mesh.nodes[node],
                layer,
                dof,
            }
        })
        .collect();
    Results {
        title: model.title.clone(),
        node_x: model.mesh.nodes.clone(),
        elements: model.mesh.elements.clone(),
        restraints,
        steps: Vec::new(),
        stopped: None,
        ended: String::new(),
        fibers_a: fiber_layout(&model.section_a),
        fibers_b: fiber_layout(&model.section_b),
        points_per_element: model.quadrature.len(),
        point_positions: model
            .element_geometry()
            .iter()
            .enumerate()
            .flat_map(|(e, g)| {
                model
                    .quadrature
                    .xi
                    .iter()
                    .map(move |&xi| (e, g.x_start + xi * g.length))
            })
            .collect(),
        smeared: matches!(model.connection, crate::model::connection::Layout::Smeared(_)),
        notes: model.notes.clone(),
        geometry: model.element_geometry(),
        transform: model.transform,
        h: [model.h_a, model.h_b],
        connector_strength: model.connector_strength,
        derived: model.derived.clone(),
        stages: Vec::new(),
        staged: model.staging.is_some(),
        work: Default::default(),
        output: model.output,
        events: Vec::new(),
        broken: Vec::new(),
        keep: Vec::new(),
        stage_start: 0,
        peak: None,
    }
}

/// State of a running analysis.
struct Run {
    ws: Workspace,
    u: Vec<f64>,
    /// Load factor of the current stage.
    lambda: f64,
    /// The last converged increment Δu of the current stage (empty before the first).
    previous: Vec<f64>,
    /// Loads held from the stages before, F_held.
    held: Vec<f64>,
    /// The slab is present (else it is drawn on the steel before every stored step).
    slab: bool,
    /// Stress-free strains held from the stages before.
    imposed_held: [[f64; 2]; 3],
    /// (k, n): the run is in construction stage k of n ((0, 1) without construction stages).
    stage_of: (usize, usize),
    /// The time: the age of the slab's concrete [days] at the committed state (0 without
    /// time-dependent concrete).
    time: f64,
    /// The age at which the slab was joined (none while it is absent, or without time).
    slab_joined: Option<f64>,
    /// The code's shrinkage of the slab's concrete since it was joined, at the committed state.
    shrinkage: f64,
}

impl Run {
    /// The state a checkpoint keeps ([`Checkpoint`]), at a stage boundary.
    fn state(&self) -> RunState {
        RunState {
            u: self.u.clone(),
            held: self.held.clone(),
            slab: self.slab,
            imposed_held: self.imposed_held,
            time: self.time,
            slab_joined: self.slab_joined,
            shrinkage: self.shrinkage,
        }
    }

    /// Takes the state of a checkpoint.
    fn restore(&mut self, r: &RunState) {
        self.u.clone_from(&r.u);
        self.held.clone_from(&r.held);
        self.slab = r.slab;
        self.imposed_held = r.imposed_held;
        self.time = r.time;
        self.slab_joined = r.slab_joined;
        self.shrinkage = r.shrinkage;
    }

    /// Applies what a construction stage changes at its start (none for other stages): the
    /// removed supports' reactions become held loads that the stage's load releases, the
    /// restraints and equations become the stage's, then the slab and connectors it activates are
    /// joined, stress-free, at the current displacements. `step` is the number of the stage's
    /// first step, for messages.
    fn change(&mut self, stage: &mut Stage, st: &mut Structure, step: usize) -> Result<(), SolveError> {
        let Some(ch) = stage.changes.clone() else {
            return Ok(());
        };
        let n = self.u.len();
        let mut f_int = vec![0.0; n];
        let failed = |e: crate::solver::assembly::ElementFailure| SolveError::ElementFailed {
            step,
            element: e.element,
            error: e.error,
        };
        if !ch.released.is_empty() {
            st.assemble(&self.u, &mut f_int, false).map_err(failed)?;
            for &d in &ch.released {
                // the reaction R = F_int − F_held becomes a held load, released by −R
                let r = f_int[d] - self.held[d];
                self.held[d] += r;
                stage.load[d] -= r;
            }
        }
        st.restrain(&ch.restrained).map_err(|e| SolveError::Singular {
            step,
            detail: format!("{e:?}"),
        })?;
        self.ws = Workspace::new(n, st.n_equations());
        self.ws.set_fixed_load(&self.held);
        if ch.activate_slab {
            st.join_slab(&mut self.u);
            self.slab_joined = Some(self.time);
        }
        for &zone in &ch.activate_connection {
            st.join_connectors(&self.u, zone);
        }
        // the trial states at the joined configuration are the committed ones
        st.assemble(&self.u, &mut f_int, false).map_err(failed)?;
        st.commit();
        self.slab = ch.slab;
        Ok(())
    }

    /// Sets the structure's stress-free strains at load factor `lambda` of `stage`: those held
    /// plus λ times the stage's.
    fn impose(&self, stage: &Stage, st: &mut Structure, lambda: f64) {
        if let Some(ch) = &stage.changes {
            let mut at = self.imposed_held;
            for (a, s) in at.iter_mut().flatten().zip(ch.imposed.iter().flatten()) {
                *a += lambda * s;
            }
            // the code's shrinkage is the slab's concrete's own
            at[1][0] += self.shrinkage;
            st.set_imposed(at);
        }
    }

    /// Holds the loads of a finished stage for the time of `sustain` while the slab's concrete
    /// creeps and shrinks ([`crate::section::creep`], [`crate::model::time`]): time steps of the
    /// load factor's equilibrium (λ stays 0, the loads are held), each stored at its time.
    ///
    /// Step by step, each step starts from the step before and is halved (up to the stage's
    /// cuts) when it fails; with the age-adjusted method each step is one from the stage's
    /// start, which stays the committed state until the last.
    fn sustain(
        &mut self,
        model: &Model,
        stage: &Stage,
        sustain: Sustain,
        st: &mut Structure,
        results: &mut Results,
        observer: &mut dyn FnMut(&Progress) -> Flow,
    ) -> Result<Ended, SolveError> {
        let Some(time) = &model.time else {
            return Ok(Ended::target("no time-dependent concrete".into()));
        };
        let from_start = matches!(
            time.creep.method,
            crate::section::creep::CreepMethod::AgeAdjusted { .. }
        );
        let start = self.time;
        let times: Vec<f64> = sustain.times().collect();
        let last = sustain.duration;
        // the elapsed time of the committed state
        let mut done = 0.0_f64;
        // the size of the next step after a failure (none: to the next output time), and the
        // halvings since the last output time
        let mut sub: Option<f64> = None;
        let mut cuts = 0_u32;
        let mut k = 0;
        while k < times.len() {
            let step = results.steps.len(); // the index it would have in the results (from 0)
            let target = times[k];
            let mut reach = sub.map_or(target, |h| (done + h).min(target));
            if target - reach <= 1e-12 * target {
                reach = target;
            }
            let (t0, dt) = if from_start {
                (start, reach)
            } else {
                (start + done, reach - done)
            };
            st.set_increment(Increment { t: t0, dt });
            let shrinkage = self.shrinkage;
            if let Some(joined) = self.slab_joined {
                self.shrinkage = time.shrinkage_since(joined, start + reach);
            }
            self.impose(stage, st, self.lambda);
            let u0 = self.u.clone();
            let attempt = uzawa::solve(
                st,
                &mut self.ws,
                (&mut self.u, &mut self.lambda),
                stage.newton,
                &Start { u: &u0 },
                &stage.load,
                Constraint::Load,
                step,
            );
            match attempt {
                Ok(mut report) => {
                    report.cuts = cuts;
                    let iterations = report.iterations;
                    let final_step = k + 1 == times.len() && reach == target;
                    if !from_start || final_step {
                        st.commit();
                        done = reach;
                    }
                    let at = start + reach;
                    self.time = if from_start && !final_step { start } else { at };
                    self.store(st, model, report, &stage.load, results);
                    if let Some(s) = results.steps.last_mut() {
                        s.time = Some(at);
                    }
                    if from_start && !final_step {
                        // the next step starts again from the stage's start
                        st.revert();
                        self.shrinkage = shrinkage;
                    }
                    if reach == target {
                        (k, cuts, sub) = (k + 1, 0, None);
                    } else {
                        // grow back after a converged sub-step
                        sub = sub.map(|h| 2.0 * h);
                    }
                    let progress = Progress {
                        converged: true,
                        step: results.steps.len(),
                        load_factor: self.lambda,
                        iterations,
                        fraction: self.along(reach / last),
                    };
                    if observer(&progress) == Flow::Stop {
                        self.finish_time(stage, st);
                        return Err(SolveError::Interrupted { step: progress.step });
                    }
                }
                Err(e) => {
                    st.revert();
                    self.u = u0;
                    self.shrinkage = shrinkage;
                    if from_start {
                        // each step goes from the stage's start: there is no shorter one to try
                        self.finish_time(stage, st);
                        return Err(e);
                    }
                    if cuts >= stage.max_cuts {
                        self.finish_time(stage, st);
                        return Err(SolveError::CutsExhausted {
                            last: Box::new(e),
                            cuts,
                            fraction: (reach - done) / (target - done),
                        });
                    }
                    cuts += 1;
                    sub = Some(0.5 * (reach - done));
                }
            }
        }
        self.finish_time(stage, st);
        Ok(Ended::target(format!(
            "the loads held for {} days, to the age {} days",
            crate::check::short(last),
            crate::check::short(self.time)
        )))
    }

    /// After a stage's time: the next trial states are instantaneous at the committed time,
    /// under the committed shrinkage.
    fn finish_time(&mut self, stage: &Stage, st: &mut Structure) {
        st.set_increment(Increment { t: self.time, dt: 0.0 });
        self.impose(stage, st, self.lambda);
    }

    /// How far along the run a stage's `fraction` is ([`Progress::fraction`]).
    fn along(&self, fraction: f64) -> f64 {
        let (k, n) = self.stage_of;
        (k as f64 + fraction) / n as f64
    }

    fn at<'a>(&'a self, u: &'a [f64], lambda: f64, steps: usize) -> At<'a> {
        At {
            u,
            lambda,
            previous: &self.previous,
            steps,
        }
    }

    /// Runs one stage to its end; returns why it ended, or the failure. Its loads are held
    /// afterwards.
    fn stage(
        &mut self,
        model: &Model,
        stage: &mut Stage,
        st: &mut Structure,
        results: &mut Results,
        observer: &mut dyn FnMut(&Progress) -> Flow,
    ) -> Result<Ended, SolveError> {
        self.ws.set_fixed_load(&self.held);
        (self.lambda, self.previous) = (0.0, Vec::new());
        let mut cut = Cutter::new(stage.max_cuts);
        let mut peak = 0.0_f64;
        // the energy stored at the start of the next increment, from which the energy it
        // dissipates is measured (the committed state: after a commit or a revert the trial state
        // is the committed one)
        let mut energy = Energy::at(st);
        // the elastic compliances with which the dissipation control parametrises the path (none
        // for the constant loads, or when the tangent of the start is singular)
        let compliance = match stage.kind {
            StageKind::Loading => Compliance::of_stage(st, &self.u, &stage.load, &self.held, results.steps.len()).ok(),
            StageKind::ConstantLoads => None,
        };
        // the DOF whose going back marks a snap-back step: the control's, else the largest
        // component of the reference load, in its direction
        let watched = stage.control.watched().or_else(|| {
            (0..stage.load.len())
                .filter(|&d| st.equation(d).is_some() && stage.load[d] != 0.0)
                .max_by(|&a, &b| stage.load[a].abs().total_cmp(&stage.load[b].abs()))
                .map(|d| (d, stage.load[d].signum()))
        });
        // the constant loads: one stored step for all their increments
        let (mut total, mut increments) = (StepReport::default(), 0_usize);
        loop {
            if let Some(done) = stage
                .control
                .finished(&self.at(&self.u, self.lambda, results.steps.len()))
            {
                self.hold(stage);
                if stage.kind == StageKind::ConstantLoads {
                    self.store_constant_loads(model, st, results, total, increments);
                }
                return Ok(done);
            }
            // step numbers in messages are those of the results
            let step = results.steps.len(); // the index it would have in the results (from 0)
            let u0 = self.u.clone();
            let lambda0 = self.lambda;
            let attempt = self.increment(stage, st, &u0, lambda0, cut.size, step, compliance);
            match attempt {
                Ok(mut report) => {
                    let stored = st.stored_energy();
                    // the constant loads are not a loading path: none of their steps is judged
                    let (refuse, dissipated) = match stage.kind {
                        StageKind::Loading => energy.unloads_elastically(
                            &stage.load,
                            &self.held,
                            &u0,
                            &self.u,
                            lambda0,
                            self.lambda,
                            stored,
                        ),
                        StageKind::ConstantLoads => (false, 0.0),
                    };
                    // the increment in the measure of the dissipation control
                    let dg = compliance.map_or(0.0, |c| {
                        c.dissipated(&stage.load, &self.held, &u0, &self.u, lambda0, self.lambda)
                    });
                    if refuse {
                        // an elastic unloading is not the response: revert, never store
                        st.revert();
                        self.u = u0;
                        self.lambda = lambda0;
                        self.impose(stage, st, lambda0);
                        let at = self.at(&self.u, self.lambda, results.steps.len());
                        match stage.control.refused(&at, step, dissipated, &mut results.notes) {
                            Ok(()) => {
                                cut.restart();
                                continue;
                            }
                            Err(ended) => return Ok(ended),
                        }
                    }
                    st.commit();
                    energy = Energy { stored };
                    increments += 1;
                    match stage.kind {
                        StageKind::Loading => {
                            report.cuts = cut.cuts;
                            self.store(st, model, report.clone(), &stage.load, results);
                            // before `accepted`, which ends a bridge once it has passed
                            let back = watched.is_some_and(|(d, sign)| (self.u[d] - u0[d]) * sign < 0.0);
                            if let Some(stored) = results.steps.last_mut() {
                                stored.bridge = stage.control.bridging();
                                stored.snap_back = back;
                            }
                        }
                        StageKind::ConstantLoads => {
                            total.iterations += report.iterations;
                            total.uzawa += report.uzawa;
                            total.residuals = report.residuals.clone();
                        }
                    }
                    self.previous = self.u.iter().zip(&u0).map(|(a, b)| a - b).collect();
                    cut.converged(report.iterations);
                    let at = At {
                        u: &self.u,
                        lambda: self.lambda,
                        previous: &self.previous,
                        steps: results.steps.len(),
                    };
                    if stage.control.accepted(report.iterations, &at, dg, &mut results.notes)? {
                        cut.size = 1.0;
                    }
                    if stage.kind == StageKind::ConstantLoads {
                        continue;
                    }
                    peak = peak.max(self.lambda.abs());
                    let progress = Progress {
                        converged: true,
                        step: results.steps.len(),
                        load_factor: self.lambda,
                        iterations: report.iterations,
                        fraction: self.along(stage.control.fraction(&at)),
                    };
                    if observer(&progress) == Flow::Stop {
                        return Err(SolveError::Interrupted { step: progress.step });
                    }
                    if let Some(d) = stage.stop_at_load_drop {
                        if self.lambda.abs() < (1.0 - d) * peak {
                            return Ok(Ended {
                                reason: format!(
                                    "the load factor fell to {:.4} after the peak {:.4} (stop_at_load_drop = {d})",
                                    self.lambda, peak
                                ),
                                target: false,
                            });
                        }
                    }
                }
                Err(e) => {
                    st.revert();
                    self.u = u0;
                    self.lambda = lambda0;
                    self.impose(stage, st, lambda0);
                    let at = self.at(&self.u, self.lambda, results.steps.len());
                    let progress = Progress {
                        converged: false,
                        step: results.steps.len(),
                        load_factor: self.lambda,
                        iterations: 0,
                        fraction: self.along(stage.control.fraction(&at)),
                    };
                    if observer(&progress) == Flow::Stop {
                        return Err(SolveError::Interrupted { step: progress.step });
                    }
                    if !cut.can_halve() {
                        if stage.kind == StageKind::ConstantLoads {
                            return Err(SolveError::ConstantLoads {
                                fraction: lambda0,
                                last: Box::new(e),
                            });
                        }
                        let failure = SolveError::CutsExhausted {
                            last: Box::new(e),
                            cuts: cut.cuts,
                            fraction: cut.size,
                        };
                        stage.control.exhausted(st, failure, &at, step, &mut results.notes)?;
                        cut.restart();
                        continue;
                    }
                    cut.halve();
                    total.cuts += 1;
                    stage.control.failed();
                }
            }
        }
    }

    /// One increment of relative size `size` from (`u0`, `lambda0`), inside the Uzawa loop.
    #[allow(clippy::too_many_arguments)]
    fn increment(
        &mut self,
        stage: &mut Stage,
        st: &mut Structure,
        u0: &[f64],
        lambda0: f64,
        size: f64,
        step: usize,
        compliance: Option<Compliance>,
    ) -> Result<StepReport, SolveError> {
        let at = At {
            u: u0,
            lambda: lambda0,
            previous: &self.previous,
            steps: step,
        };
        let (constraint, first) = stage.control.constraint(st, &at, &stage.load, size, step, compliance)?;
        match first {
            First::Committed => {}
            First::LoadFactor(l) => self.lambda = l,
            First::Secant { scale, dlambda } => {
                for ((u, &u0), &du) in self.u.iter_mut().zip(u0).zip(&self.previous) {
                    *u = u0 + scale * du;
                }
                self.lambda = lambda0 + scale * dlambda;
            }
        }
        // the imposed strains follow λ (load control only: the model's checks)
        self.impose(stage, st, self.lambda);
        let start = Start { u: u0 };
        uzawa::solve(
            st,
            &mut self.ws,
            (&mut self.u, &mut self.lambda),
            stage.newton,
            &start,
            &stage.load,
            constraint,
            step,
        )
    }

    /// Stores the converged state: external load λ F + F_held. An absent slab is drawn on the
    /// steel first; a support that is not there in the stage has no reaction.
    fn store(&mut self, st: &mut Structure, model: &Model, report: StepReport, load: &[f64], results: &mut Results) {
        if !self.slab {
            st.place_slab(&mut self.u);
        }
        let f_ext: Vec<f64> = load
            .iter()
            .zip(self.ws.fixed_load())
            .map(|(f, fc)| self.lambda * f + fc)
            .collect();
        results.record(StepResult::capture(
            st,
            self.lambda,
            report,
            &self.u,
            self.ws.internal_force(),
            &f_ext,
            &model.restrained,
        ));
        if let Some(stored) = results.steps.last_mut() {
            stored.time = model.time.as_ref().map(|_| self.time);
            for (r, &d) in stored.reactions.iter_mut().zip(&model.restrained) {
                if st.equation(d).is_some() {
                    *r = 0.0;
                }
            }
        }
    }

    /// Holds the loads of a finished stage: F_held += λ F, and λ = 0.
    fn hold(&mut self, stage: &Stage) {
        for (h, f) in self.held.iter_mut().zip(&stage.load) {
            *h += self.lambda * f;
        }
        if let Some(ch) = &stage.changes {
            for (h, s) in self.imposed_held.iter_mut().flatten().zip(ch.imposed.iter().flatten()) {
                *h += self.lambda * s;
            }
        }
        self.lambda = 0.0;
        self.ws.set_fixed_load(&self.held);
    }

    /// Stores the state under the constant loads alone (after [`Self::hold`]) as one step.
    fn store_constant_loads(
        &self,
        model: &Model,
        st: &mut Structure,
        results: &mut Results,
        total: StepReport,
        increments: usize,
    ) {
        results.record(StepResult::capture(
            st,
            0.0,
            total,
            &self.u,
            self.ws.internal_force(),
            &self.held,
            &model.restrained,
        ));
        results.notes.push(format!(
            "step {}: the constant loads alone (load factor 0), applied in {increments} increment{}; \
             from there the load factor multiplies the other loads",
            results.steps.len() - 1,
            if increments == 1 { "" } else { "s" }
        ));
    }
}
