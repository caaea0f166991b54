//! Assembly, the global linear system, Newton–Raphson and path control.

pub mod assembly;
pub mod linear_system;
pub mod newton;
mod path;

pub use assembly::Structure;
pub use newton::{NewtonSettings, StepReport};
pub use path::{analyse, analyse_observed, Flow, Progress};
