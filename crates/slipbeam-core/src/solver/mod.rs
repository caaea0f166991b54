//! Assembly, the global linear system, Newton–Raphson and path control.

pub mod assembly;
mod control;
pub mod linear_system;
pub mod newton;

pub use assembly::Structure;
pub use control::analyse;
pub use newton::{NewtonSettings, StepReport};
