//! Assembly, the global linear system, Newton–Raphson, the path controls and the driver that
//! runs an analysis as a list of stages.

//!
//! The public API is what runs an analysis and what a stage is made of (`analyse*`, `Stage`,
//! `control`, `NewtonSettings`, `Progress`, `Flow`, `StepReport`); assembly, the linear system,
//! Newton, the Uzawa loop and the diagnostics are crate-private. [`internals`] re-exports the
//! assembled structure for the integration tests only (not part of the API).

mod assembly;
pub mod checkpoint;
pub mod control;
mod diagnostics;
mod driver;
mod linear_system;
mod newton;
mod uzawa;

pub(crate) use assembly::Structure;
pub use assembly::Work;
pub use checkpoint::{Checkpoint, CheckpointError};
pub use driver::{
    analyse, analyse_observed, analyse_restarting, analyse_stages, Flow, Progress, Restart, Stage, StageKind,
};
pub use newton::{NewtonSettings, StepReport};

/// For the integration tests: the assembled structure (elements, contact, DOF maps). Not part of
/// the public API; it may change without notice.
#[doc(hidden)]
pub mod internals {
    pub use super::assembly::{ElementFailure, Structure, Work, PARALLEL_FROM};
    pub use super::linear_system::{LinearError, LinearSystem, Solver};
}
