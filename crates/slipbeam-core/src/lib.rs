//! # slipbeam-core
//!
//! Analysis of planar two-layer steel–concrete composite beams in partial interaction: the slab
//! (layer b, top) and the steel beam (layer a, bottom) are Euler–Bernoulli beams joined by a
//! deformable connection, so they can slip along the interface and separate.
//!
//! Units everywhere: N, mm, MPa (forces per unit length in N/mm, connection stiffness N/mm²).
//! Equations and sources: `theory.md` of the design notes; each module states its own.
//!
//! ```
//! use slipbeam_core::{run, spec::ModelSpec};
//! let spec = ModelSpec::from_toml(r#"
//!     [beam]
//!     spans = [5000.0]
//!     [layers.steel]
//!     h = 200.0
//!     section = { type = "elastic", E = 210000.0, A = 8446.0, I = 2.313e8 }
//!     [layers.concrete]
//!     h = 50.0
//!     section = { type = "elastic", E = 30000.0, A = 80000.0, I = 6.6666667e7 }
//!     [connection]
//!     shear = { type = "linear", k = 100.0 }
//!     uplift = { type = "linear", k = 1e6 }
//!     [[supports]]
//!     x = 0.0
//!     type = "pin"
//!     [[supports]]
//!     x = 5000.0
//!     type = "roller"
//!     [[loads]]
//!     type = "point"
//!     x = 2500.0
//!     fy = -100e3
//! "#).unwrap();
//! let results = run(&spec).unwrap();
//! assert!(results.stopped.is_none());
//! ```

pub mod analytical;
pub(crate) mod check;
pub mod connector;
pub mod constraint;
pub mod design;
pub mod element;
pub mod error;
pub mod material;
pub mod model;
pub mod results;
pub mod section;
pub mod solver;
pub mod spec;

pub use error::{Issue, ModelError, SolveError};
pub use model::Model;
pub use results::Results;

/// Validates, meshes and analyses a model. Model errors come back as `Err`; an analysis that
/// stops early comes back as `Ok` with `stopped` set and the converged steps kept.
pub fn run(spec: &spec::ModelSpec) -> Result<Results, ModelError> {
    let model = Model::from_spec(spec)?;
    Ok(solver::analyse(&model))
}

/// As [`run`], with an observer called after every converged increment (progress display, and
/// stopping at a step boundary on Ctrl-C: see [`solver::analyse_observed`]).
pub fn run_observed(
    spec: &spec::ModelSpec,
    observer: &mut dyn FnMut(&solver::Progress) -> solver::Flow,
) -> Result<Results, ModelError> {
    let model = Model::from_spec(spec)?;
    Ok(solver::analyse_observed(&model, observer))
}

/// As [`run_observed`], with a checkpoint at the end of stage `save_after` (0-based) of a staged
/// model ([`solver::Checkpoint`]; none when the run does not finish that stage, e.g. when it
/// stops in it). The run goes on through its later stages as without the checkpoint.
pub fn run_saving(
    spec: &spec::ModelSpec,
    save_after: usize,
    observer: &mut dyn FnMut(&solver::Progress) -> solver::Flow,
) -> Result<(Results, Option<solver::Checkpoint>), ModelError> {
    let model = Model::from_spec(spec)?;
    let stages = spec.stages.len();
    if save_after >= stages {
        let message = if stages == 0 {
            "a checkpoint is taken at the end of a construction stage: the model has no `stages`".to_string()
        } else {
            format!(
                "must name one of the model's {stages} stages (0 to {}), got {save_after}",
                stages - 1
            )
        };
        return Err(ModelError::Invalid {
            issues: vec![Issue::new("save_after", message)],
        });
    }
    let restart = solver::Restart {
        from: None,
        save_after: Some(save_after),
    };
    let (results, saved) = solver::analyse_restarting(&model, solver::Stage::of_model(&model), observer, restart);
    Ok((
        results,
        saved.map(|mut c| {
            c.spec = spec.to_json();
            c
        }),
    ))
}

/// Continues a checkpoint ([`run_saving`]) with the stages after its stage: of its own model
/// (`spec` none), or of `spec`, which must be the same model up to and including that stage
/// (only the title and the later stages may differ) on the same mesh. The results hold the
/// stages run here; they equal, bit for bit, those of the same stages in the uninterrupted run.
pub fn resume(
    checkpoint: &solver::Checkpoint,
    spec: Option<&spec::ModelSpec>,
    observer: &mut dyn FnMut(&solver::Progress) -> solver::Flow,
) -> Result<Results, ModelError> {
    let own = spec::ModelSpec::from_json(&checkpoint.spec)?;
    let spec = spec.unwrap_or(&own);
    let k = checkpoint.stage;
    let head = |s: &spec::ModelSpec| {
        let mut s = s.clone();
        s.title.clear();
        s.stages.truncate(k + 1);
        s
    };
    let invalid = |path: &str, message: String| ModelError::Invalid {
        issues: vec![Issue::new(path, message)],
    };
    if head(spec) != head(&own) {
        return Err(invalid(
            "stages",
            format!(
                "the model differs from the checkpoint's up to its stage {} (\"{}\"): a continued run needs the same \
                 model up to there; only the title and the stages after it may change",
                k, checkpoint.stage_name
            ),
        ));
    }
    if spec.stages.len() <= k + 1 {
        return Err(invalid(
            "stages",
            format!(
                "the model has no stage after the checkpoint's stage {} (\"{}\"): add the stages to continue with",
                k, checkpoint.stage_name
            ),
        ));
    }
    let model = Model::from_spec(spec)?;
    // what the stages up to the checkpoint's are also depends on the later ones (a part that a
    // later stage activates is absent from the start): the plans must be the same
    let own_model = Model::from_spec(&own)?;
    let plans = |m: &Model| {
        m.staging
            .as_ref()
            .map(|s| (s.slab_absent, s.connection_absent.clone(), s.stages[..=k].to_vec()))
    };
    if model.mesh.nodes == checkpoint.node_x && (plans(&model) != plans(&own_model) || model.time != own_model.time) {
        return Err(invalid(
            "stages",
            format!(
                "the later stages change what the stages up to the checkpoint's stage {} (\"{}\") were: a part they \
                 activate was present there, or absent from the start (give the parts present at the checkpoint \
                 the same stages of activation)",
                k, checkpoint.stage_name
            ),
        ));
    }
    if model.mesh.nodes != checkpoint.node_x {
        return Err(invalid(
            "stages",
            format!(
                "the later stages change the mesh ({} nodes, the checkpoint's {}): the loads and controls of the stages \
                 after the checkpoint must lie at nodes of its mesh (run the first part with them, or with a mesh \
                 fine enough, e.g. mesh.element_length)",
                model.mesh.nodes.len(),
                checkpoint.node_x.len()
            ),
        ));
    }
    let restart = solver::Restart {
        from: Some(checkpoint),
        save_after: None,
    };
    Ok(solver::analyse_restarting(&model, solver::Stage::of_model(&model), observer, restart).0)
}
