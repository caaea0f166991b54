//! Construction stages, checked and converted (`stages` of the model file, [`StageSpec`]):
//! what each stage changes at its start and what it loads, as plans the solver runs
//! ([`crate::solver::driver`]).
//!
//! * **Presence.** A part named in a stage's `activate` is absent before that stage; a support
//!   named in a stage's `remove` is present from the start (or from its activation) until that
//!   stage. Absent parts carry nothing: an absent slab is a load on the steel (its loads act on
//!   the steel node below them, [`crate::element::transfer_to_steel`]; its DOFs are held and
//!   drawn on the steel, [`crate::element::join`]); absent connectors have no stiffness; an
//!   absent support restrains nothing.
//! * **Activation** joins a part stress-free in the configuration of the end of the stage before
//!   (the slab on the deflected steel, a connector at its current slip and gap, a prop at the
//!   current deflection).
//! * **Removal** frees the support's DOFs and puts its reaction R there as a held load; the
//!   stage's reference load gets −R, so that its load factor releases the support gradually.
//! * **Imposed strains** (shrinkage, temperature) of a load-controlled stage follow its load
//!   factor and are held afterwards.
//! * Each stage is checked alone for a mechanism with the supports and connectors present in it.

use super::analysis::{self, Analysis, Control};
use super::dofs::{self, PER_NODE};
use super::limits::MAX_STAGES;
use super::loads::{self, Load};
use super::mechanism::{self, Coupling, NormalTie};
use super::mesh::Mesh;
use super::supports::Support;
use crate::check::{short, tol, Checker};
use crate::element::shape::{DofName, LayerName};
use crate::error::Issue;
use crate::spec::{AnalysisSpec, ModelSpec, PartSpec, StageSpec};

/// A part of the structure a stage activates.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Part {
    /// The slab layer.
    Slab,
    /// The connectors in [from, to] [mm] (the whole connection: the whole beam).
    Connection {
        /// Start [mm].
        from: f64,
        /// End [mm].
        to: f64,
    },
    /// Support `k` of `supports`.
    Support(usize),
}

/// A stage as checked before the mesh exists.
#[derive(Debug, Clone)]
pub(super) struct Draft {
    name: String,
    activate: Vec<Part>,
    remove: Vec<usize>,
    loads: Vec<Load>,
    analysis: Option<Analysis>,
    /// [[ε₀, κ₀] of the steel, of the slab's concrete, of the whole slab] at λ = 1.
    imposed: [[f64; 2]; 3],
    /// How long the stage's loads are held, if they are.
    sustain: Option<Sustain>,
}

impl Draft {
    /// Positions that need a node: the stage's loads, its controlled DOF, its zone ends.
    pub(super) fn key_points(&self) -> Vec<f64> {
        let mut keys: Vec<f64> = self.loads.iter().flat_map(Load::key_points).collect();
        if let Some(a) = &self.analysis {
            keys.extend(a.dofs().iter().map(|d| d.x));
        }
        for p in &self.activate {
            if let Part::Connection { from, to } = *p {
                keys.extend([from, to].into_iter().filter(|x| x.is_finite()));
            }
        }
        keys
    }
}

/// The time a stage's loads are held while the concrete creeps and shrinks.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sustain {
    /// Duration [days].
    pub duration: f64,
    /// Time steps, growing logarithmically from 0.1 day ([`Sustain::times`]).
    pub steps: usize,
}

impl Sustain {
    /// The longest duration of a stage [days] (100 years).
    pub const MAX_DURATION: f64 = 36_500.0;
    /// The time steps of a stage when it gives none.
    pub const DEFAULT_STEPS: usize = 20;

    /// The times τ_k [days] after the stage's start at the end of its steps, k = 1 … n:
    /// τ_k = τ₁ (D/τ₁)^((k−1)/(n−1)) with τ₁ = 0.1 day, the last exactly the duration D (one
    /// step, τ₁ = D, when n = 1 or D ≤ 0.1 day).
    pub fn times(&self) -> impl Iterator<Item = f64> + '_ {
        let first = 0.1;
        let n = if self.duration <= first { 1 } else { self.steps.max(1) };
        (1..=n).map(move |k| {
            if k == n {
                self.duration
            } else {
                first * (self.duration / first).powf((k - 1) as f64 / (n - 1) as f64)
            }
        })
    }
}

/// A stage ready to run.
#[derive(Debug, Clone, PartialEq)]
pub struct StagePlan {
    /// Name shown in outputs.
    pub name: String,
    /// Path control and Newton settings.
    pub analysis: Analysis,
    /// The stage's reference load (6 per node) [N, N·mm], without the released reactions (the
    /// solver adds −R when it removes a support).
    pub load: Vec<f64>,
    /// What the stage changes at its start.
    pub changes: Changes,
    /// How long its loads are then held while the concrete creeps and shrinks (none: no time
    /// passes).
    pub sustain: Option<Sustain>,
}

/// What a construction stage changes at its start, in this order: the supports it removes are
/// replaced by their reactions, the restraints become its own, the slab and the connectors it
/// activates are joined stress-free where they are (the solver's `Run::change`).
#[derive(Debug, Clone, PartialEq)]
pub struct Changes {
    /// Restrained global DOFs during the stage (the supports present, and the slab's DOFs while
    /// the slab is absent), increasing.
    pub restrained: Vec<usize>,
    /// The slab is present during the stage (else it is drawn on the steel after every step).
    pub slab: bool,
    /// The slab is joined at the start of the stage.
    pub activate_slab: bool,
    /// Connection zones [from, to] [mm] joined at the start of the stage.
    pub activate_connection: Vec<(f64, f64)>,
    /// DOFs of the supports removed at the start of the stage (replaced by their reactions).
    pub released: Vec<usize>,
    /// Stress-free strains [[ε₀, κ₀] of the steel, of the slab's concrete (shrinkage), of the
    /// whole slab (temperature)] [–, 1/mm] the stage's load factor multiplies (held afterwards).
    pub imposed: [[f64; 2]; 3],
}

/// The stages of a model.
#[derive(Debug, Clone, PartialEq)]
pub struct Staging {
    /// The slab is absent at the start.
    pub slab_absent: bool,
    /// Connection zones [from, to] [mm] absent at the start.
    pub connection_absent: Vec<(f64, f64)>,
    /// The stages in order.
    pub stages: Vec<StagePlan>,
}

/// Names of the parts that are not supports.
const SLAB: &str = "slab";
const CONNECTION: &str = "connection";

/// Checks `stages` (and that `loads` and `analysis` are not given beside them) on a beam of
/// `length` whose supports have the `names`; the problems are in `c`.
pub(super) fn check(c: &mut Checker, spec: &ModelSpec, names: &[Option<String>], length: f64) -> Vec<Draft> {
    if spec.stages.is_empty() {
        return Vec::new();
    }
    if !spec.loads.is_empty() {
        c.push(
            "loads",
            "with `stages` every load belongs to a stage: move these loads to `stages[k].loads`",
        );
    }
    if spec.analysis != AnalysisSpec::default() {
        c.push(
            "analysis",
            "with `stages` each stage has its own path control: move `analysis` to `stages[k].analysis`",
        );
    }
    if spec.stages.len() > MAX_STAGES {
        c.push(
            "stages",
            format!("must hold at most {MAX_STAGES} stages, got {}", spec.stages.len()),
        );
        return Vec::new();
    }
    support_names(c, names);
    let mut drafts: Vec<Draft> = Vec::new();
    for (k, s) in spec.stages.iter().enumerate() {
        let d = draft(c, k, s, names, length);
        drafts.push(d);
    }
    presence(c, &drafts, names);
    drafts
}

/// Support names must be unique and differ from the other parts.
fn support_names(c: &mut Checker, names: &[Option<String>]) {
    for (i, n) in names.iter().enumerate() {
        let Some(n) = n else { continue };
        if n.trim().is_empty() || n == SLAB || n == CONNECTION {
            c.push(
                format!("supports[{i}].name"),
                format!("must be a non-empty name other than \"{SLAB}\" and \"{CONNECTION}\", got \"{n}\""),
            );
        } else if let Some(j) = names[..i].iter().position(|m| m.as_deref() == Some(n.as_str())) {
            c.push(
                format!("supports[{i}].name"),
                format!("\"{n}\" is already the name of supports[{j}]: names must be unique"),
            );
        }
    }
}

/// One stage's fields, with the paths of its loads and analysis under `stages[k]`.
fn draft(c: &mut Checker, k: usize, s: &StageSpec, names: &[Option<String>], length: f64) -> Draft {
    let path = format!("stages[{k}]");
    let name = s.name.clone().unwrap_or_else(|| format!("stage {k}"));
    if name.trim().is_empty() {
        c.push(format!("{path}.name"), "must not be empty");
    }
    let activate = s
        .activate
        .iter()
        .enumerate()
        .filter_map(|(i, p)| part(c, &format!("{path}.activate[{i}]"), p, names, length))
        .collect();
    let remove = s
        .remove
        .iter()
        .enumerate()
        .filter_map(|(i, n)| {
            let at = format!("{path}.remove[{i}]");
            if n == SLAB || n == CONNECTION {
                c.push(at, format!("only supports can be removed, got \"{n}\""));
                return None;
            }
            let found = names.iter().position(|m| m.as_deref() == Some(n.as_str()));
            if found.is_none() {
                c.push(at, format!("no support is named \"{n}\"{}", known(names)));
            }
            found
        })
        .collect();
    let mut sub = Checker::default();
    let loads = loads::convert(&mut sub, &s.loads, length);
    for (i, l) in s.loads.iter().enumerate() {
        if l.is_constant() {
            sub.push(
                format!("loads[{i}].constant"),
                "is not used in stages: a stage's loads are held by the stages after it",
            );
        }
    }
    let analysis = analysis::build(&mut sub, &s.analysis, length);
    let imposed = imposed_strains(&mut sub, s);
    let sustain = sustain(&mut sub, s);
    if !s.remove.is_empty() && !matches!(s.analysis, AnalysisSpec::LoadControl(_)) {
        // λ = 1 is where the reaction is gone: a control that solves for λ would scale it
        sub.push(
            "remove",
            "removing a support needs load control, whose load factor releases its reaction (λ = 1: \
             gone): remove it in a load-controlled stage of its own, before the stage under this control",
        );
    }
    c.issues.extend(sub.issues.into_iter().map(|i| Issue {
        path: format!("{path}.{}", i.path),
        message: i.message,
    }));
    c.notes.extend(sub.notes.into_iter().map(|n| format!("{path}.{n}")));
    Draft {
        name,
        activate,
        remove,
        loads,
        analysis,
        imposed,
        sustain,
    }
}

/// The stage's duration and time steps, checked.
fn sustain(c: &mut Checker, s: &StageSpec) -> Option<Sustain> {
    let steps = s.time_steps.unwrap_or(Sustain::DEFAULT_STEPS);
    c.count("time_steps", steps, 1, 1000);
    let Some(duration) = s.duration else {
        if s.time_steps.is_some() {
            c.push(
                "time_steps",
                "is for a stage with a `duration` [days]: give one, or leave time_steps out",
            );
        }
        return None;
    };
    if !(duration.is_finite() && duration > 0.0 && duration <= Sustain::MAX_DURATION) {
        c.push(
            "duration",
            format!(
                "must be a time in days, 0 < duration ≤ {} (100 years), got {}",
                Sustain::MAX_DURATION,
                short(duration)
            ),
        );
        return None;
    }
    Some(Sustain { duration, steps })
}

/// The stage's imposed strains, checked: strains (not per mille), finite curvatures, under load
/// control (λ sets them, so a control that solves for λ cannot).
fn imposed_strains(c: &mut Checker, s: &StageSpec) -> [[f64; 2]; 3] {
    let Some(i) = s.imposed else {
        return [[0.0; 2]; 3];
    };
    for (key, v) in [
        ("slab_strain", i.slab_strain),
        ("steel_strain", i.steel_strain),
        ("slab_thermal_strain", i.slab_thermal_strain),
    ] {
        if !(v.is_finite() && v.abs() < 0.05) {
            c.push(
                format!("imposed.{key}"),
                format!(
                    "must be a strain, |ε| < 0.05 (e.g. -3e-4 for shrinkage, not in per mille), got {}",
                    short(v)
                ),
            );
        }
    }
    for (key, v) in [
        ("slab_curvature", i.slab_curvature),
        ("steel_curvature", i.steel_curvature),
        ("slab_thermal_curvature", i.slab_thermal_curvature),
    ] {
        if !(v.is_finite() && v.abs() < 1e-2) {
            c.push(
                format!("imposed.{key}"),
                format!("must be a curvature in 1/mm, |κ| < 0.01, got {}", short(v)),
            );
        }
    }
    if !matches!(s.analysis, AnalysisSpec::LoadControl(_)) {
        c.push(
            "imposed",
            "imposed strains need load control, whose load factor sets them: give this stage analysis = { type = \
             \"load_control\" } (and its loads, if any, there too)",
        );
    }
    [
        [i.steel_strain, i.steel_curvature],
        [i.slab_strain, i.slab_curvature],
        [i.slab_thermal_strain, i.slab_thermal_curvature],
    ]
}

fn known(names: &[Option<String>]) -> String {
    let list: Vec<String> = names.iter().flatten().map(|n| format!("\"{n}\"")).collect();
    if list.is_empty() {
        " (no support has a `name`)".into()
    } else {
        format!(" (support names: {})", list.join(", "))
    }
}

fn part(c: &mut Checker, path: &str, p: &PartSpec, names: &[Option<String>], length: f64) -> Option<Part> {
    match p {
        PartSpec::Name(n) if n == SLAB => Some(Part::Slab),
        PartSpec::Name(n) if n == CONNECTION => Some(Part::Connection {
            from: f64::NEG_INFINITY,
            to: f64::INFINITY,
        }),
        PartSpec::Name(n) => {
            let found = names.iter().position(|m| m.as_deref() == Some(n.as_str()));
            if found.is_none() {
                c.push(
                    path,
                    format!(
                        "no part named \"{n}\": give \"{SLAB}\", \"{CONNECTION}\" or a support's name{}",
                        known(names)
                    ),
                );
            }
            found.map(Part::Support)
        }
        PartSpec::Zone(z) => {
            if z.part != CONNECTION {
                c.push(
                    format!("{path}.part"),
                    format!(
                        "only the connection has zones: give part = \"{CONNECTION}\", got \"{}\"",
                        z.part
                    ),
                );
                return None;
            }
            let before = c.issues.len();
            c.on_beam(&format!("{path}.from"), z.from, length);
            c.on_beam(&format!("{path}.to"), z.to, length);
            if c.issues.len() == before && z.to <= z.from + tol(length) {
                c.push(
                    format!("{path}.to"),
                    format!(
                        "must be greater than `from` ({} mm), got {}",
                        short(z.from),
                        short(z.to)
                    ),
                );
            }
            (c.issues.len() == before).then_some(Part::Connection { from: z.from, to: z.to })
        }
    }
}

/// Every part is activated at most once, removed only while present, and the connection only
/// joins a slab that is there.
fn presence(c: &mut Checker, drafts: &[Draft], names: &[Option<String>]) {
    let mut slab_at: Option<usize> = None;
    let mut zones: Vec<(f64, f64, usize)> = Vec::new();
    let mut support_on: Vec<Option<usize>> = vec![None; names.len()];
    for (k, d) in drafts.iter().enumerate() {
        for (i, p) in d.activate.iter().enumerate() {
            let path = format!("stages[{k}].activate[{i}]");
            match *p {
                Part::Slab => match slab_at {
                    Some(j) => c.push(path, format!("the slab is already activated by stages[{j}]")),
                    None => slab_at = Some(k),
                },
                Part::Connection { from, to } => {
                    if let Some(&(_, _, j)) = zones.iter().find(|z| from < z.1 && to > z.0) {
                        c.push(
                            path,
                            format!("activates connectors that stages[{j}] already activates (the zones overlap)"),
                        );
                    } else {
                        zones.push((from, to, k));
                    }
                }
                Part::Support(s) => match support_on[s] {
                    Some(j) => c.push(
                        path,
                        format!("support \"{}\" is already activated by stages[{j}]", label(names, s)),
                    ),
                    None => support_on[s] = Some(k),
                },
            }
        }
    }
    // the connection needs the slab: no zone before (or without) the slab's stage
    if let Some(j) = slab_at {
        for &(_, _, k) in &zones {
            if k < j {
                c.push(
                    format!("stages[{k}].activate"),
                    format!("the connection joins the slab, which stages[{j}] activates: activate it there or later"),
                );
            }
        }
    }
    let mut removed: Vec<Option<usize>> = vec![None; names.len()];
    for (k, d) in drafts.iter().enumerate() {
        for (i, &s) in d.remove.iter().enumerate() {
            let path = format!("stages[{k}].remove[{i}]");
            if let Some(j) = removed[s] {
                c.push(
                    path,
                    format!("support \"{}\" is already removed by stages[{j}]", label(names, s)),
                );
            } else if support_on[s].is_some_and(|a| a >= k) {
                c.push(
                    path,
                    format!(
                        "support \"{}\" is not there yet: stages[{}] activates it",
                        label(names, s),
                        support_on[s].unwrap_or(k)
                    ),
                );
            } else {
                removed[s] = Some(k);
            }
        }
    }
}

fn label(names: &[Option<String>], s: usize) -> String {
    names[s].clone().unwrap_or_else(|| format!("supports[{s}]"))
}

/// The plans of checked `drafts` on `mesh` with the model's `supports`; the mechanism of any
/// stage is reported as an issue at that stage. `coupling` is that of the whole connection,
/// `connectors` the positions of its connectors [mm] (rows, or points along a smeared one).
pub(super) fn plan(
    drafts: Vec<Draft>,
    supports: &[Support],
    connectors: &[f64],
    mesh: &Mesh,
    h: (f64, f64),
    coupling: Coupling,
    length: f64,
) -> Result<Option<Staging>, Vec<Issue>> {
    if drafts.is_empty() {
        return Ok(None);
    }
    let mut issues = Vec::new();
    let activated = |part: &dyn Fn(&Part) -> bool| drafts.iter().position(|d| d.activate.iter().any(part));
    let slab_from = activated(&|p| *p == Part::Slab);
    let zones_of = |k: usize| -> Vec<(f64, f64)> {
        drafts[k]
            .activate
            .iter()
            .filter_map(|p| match *p {
                Part::Connection { from, to } => Some((from, to)),
                _ => None,
            })
            .collect()
    };
    let zones: Vec<Vec<(f64, f64)>> = (0..drafts.len()).map(zones_of).collect();
    let connection_absent: Vec<(f64, f64)> = zones.iter().flatten().copied().collect();
    let activations: Vec<(f64, f64, usize)> = zones
        .iter()
        .enumerate()
        .flat_map(|(k, z)| z.iter().map(move |&(a, b)| (a, b, k)))
        .collect();
    let t = tol(length);
    // the stage at which the connector at x joins: the first zone that holds it (a connector on
    // the boundary of two zones joins with the earlier, as the elements join it); none if no
    // zone holds it (there from the start)
    let joins_at = |x: f64| {
        activations
            .iter()
            .filter(|&&(a, b, _)| x >= a - t && x <= b + t)
            .map(|&(_, _, k)| k)
            .min()
    };
    // connectors there from the start would join a slab that is absent
    if let Some(j) = slab_from {
        if let Some(x) = connectors.iter().find(|&&x| joins_at(x).is_none_or(|k| k < j)) {
            issues.push(Issue::new(
                format!("stages[{j}].activate"),
                format!(
                    "the slab is absent before this stage, so the connection must be too: activate \"connection\" \
                     (or zones holding all of it) in this stage or later (the connector at x = {} mm is in none)",
                    short(*x)
                ),
            ));
        }
    }
    for &(a, b, k) in &activations {
        if !connectors.iter().any(|&x| x >= a - t && x <= b + t) {
            issues.push(Issue::new(
                format!("stages[{k}].activate"),
                format!("no connector lies in the zone from {} to {} mm", short(a), short(b)),
            ));
        }
    }
    // the connector at x is there in stage k unless a zone joined after k holds it
    let present_at = |x: f64, k: usize| joins_at(x).is_none_or(|j| j <= k);
    let support_from: Vec<Option<usize>> = (0..supports.len())
        .map(|s| activated(&|p| *p == Part::Support(s)))
        .collect();
    let support_to: Vec<Option<usize>> = (0..supports.len())
        .map(|s| drafts.iter().position(|d| d.remove.contains(&s)))
        .collect();
    let slab_dofs: Vec<usize> = (0..mesh.nodes.len())
        .flat_map(|n| [DofName::U, DofName::V, DofName::Theta].map(|d| dofs::index(n, LayerName::Concrete, d)))
        .collect();
    let mut plans = Vec::new();
    let mut slab_held: Vec<usize> = Vec::new();
    for (k, d) in drafts.into_iter().enumerate() {
        let slab = slab_from.is_none_or(|j| j <= k);
        let present: Vec<Support> = (0..supports.len())
            .filter(|&s| support_from[s].is_none_or(|j| j <= k) && support_to[s].is_none_or(|j| j > k))
            .map(|s| supports[s].clone())
            .collect();
        let mut restrained = super::supports::restrained(&present, mesh);
        if !slab {
            // a support that holds the slab alone would hold nothing while the slab is absent
            for s in 0..supports.len() {
                let there = support_from[s].is_none_or(|j| j <= k) && support_to[s].is_none_or(|j| j > k);
                if there && *supports[s].layers == [LayerName::Concrete] && !slab_held.contains(&s) {
                    slab_held.push(s);
                    issues.push(Issue::new(
                        format!("supports[{s}].layer"),
                        format!(
                            "holds the slab, which is absent in stage \"{}\": put the support on the steel (or \
                             both layers), or activate it with the slab",
                            d.name
                        ),
                    ));
                }
            }
            restrained.extend(&slab_dofs);
            restrained.sort_unstable();
            restrained.dedup();
        }
        let released: Vec<usize> = (0..supports.len())
            .filter(|&s| support_to[s] == Some(k))
            .flat_map(|s| super::supports::restrained(std::slice::from_ref(&supports[s]), mesh))
            .filter(|dof| restrained.binary_search(dof).is_err())
            .collect();
        // the connectors present in the stage tie the layers as the whole connection does, if
        // any is present
        let any_connector = slab && connectors.iter().any(|&x| present_at(x, k));
        let stage_coupling = if any_connector {
            coupling
        } else {
            Coupling {
                shear: false,
                normal: NormalTie::None,
                rows: coupling.rows,
            }
        };
        if let Some(message) = mechanism::find(&restrained, &mesh.nodes, h.0, h.1, stage_coupling, length) {
            let path = if d.remove.is_empty() {
                format!("stages[{k}]")
            } else {
                format!("stages[{k}].remove")
            };
            issues.push(Issue::new(path, format!("in stage \"{}\" {message}", d.name)));
        }
        if !slab && (d.imposed[1] != [0.0; 2] || d.imposed[2] != [0.0; 2]) {
            issues.push(Issue::new(
                format!("stages[{k}].imposed"),
                format!("the slab is absent in stage \"{}\": it has no strain to impose", d.name),
            ));
        }
        let Some(analysis) = d.analysis else { continue };
        for dof in analysis.dofs() {
            let node = mesh.node_at(dof.x).unwrap_or(0);
            if restrained.binary_search(&dofs::index(node, dof.layer, dof.dof)).is_ok() {
                issues.push(Issue::new(
                    format!("stages[{k}].analysis.control"),
                    format!(
                        "the controlled DOF ({} of the {} layer at x = {} mm) is held in stage \"{}\" (by a \
                         support, or the slab is absent): control a free DOF",
                        format!("{:?}", dof.dof).to_lowercase(),
                        format!("{:?}", dof.layer).to_lowercase(),
                        short(dof.x),
                        d.name
                    ),
                ));
            }
        }
        let mut load = loads::load_vector(&d.loads, mesh, false);
        if !matches!(analysis.control, Control::Load { .. }) && released.is_empty() && load.iter().all(|&f| f == 0.0) {
            issues.push(Issue::new(
                format!("stages[{k}].loads"),
                format!(
                    "stage \"{}\" solves for its load factor but has no load for it to multiply: give it loads \
                     (e.g. a point load of fy = -1 N), or load control",
                    d.name
                ),
            ));
        }
        if !slab {
            // an absent slab is a load on the steel below it
            for node in load.chunks_exact_mut(PER_NODE) {
                crate::element::transfer_to_steel(h.0 + h.1, node);
            }
        }
        plans.push(StagePlan {
            name: d.name,
            analysis,
            load,
            sustain: d.sustain,
            changes: Changes {
                restrained,
                slab,
                activate_slab: slab_from == Some(k),
                activate_connection: zones[k].clone(),
                released,
                imposed: d.imposed,
            },
        });
    }
    if !issues.is_empty() {
        return Err(issues);
    }
    Ok(Some(Staging {
        slab_absent: slab_from.is_some(),
        connection_absent,
        stages: plans,
    }))
}
