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
