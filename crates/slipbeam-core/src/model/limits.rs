//! Size limits that keep a run within memory and time on an ordinary machine.

/// Largest number of elements in a model.
pub const MAX_ELEMENTS: usize = 200_000;
/// Largest number of load steps.
pub const MAX_STEPS: usize = 1_000_000;
/// Largest number of stud rows.
pub const MAX_STUDS: usize = 1_000_000;
