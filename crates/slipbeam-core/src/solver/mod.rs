//! Assembly, the global linear system, Newton–Raphson, the path controls and the driver that
//! runs an analysis as a list of stages.

pub mod assembly;
pub mod control;
mod diagnostics;
mod driver;
pub mod linear_system;
pub mod newton;
mod uzawa;

pub use assembly::Structure;
pub use driver::{analyse, analyse_observed, analyse_stages, Flow, Progress, Stage, StageKind};
pub use newton::{NewtonSettings, StepReport};
