//! What a run stores (`[output]`): which field tables, and at which steps.

use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// A field table of a converged step, beyond the nodal values, reactions and step data that
/// every step stores.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum FieldTable {
    /// Strains and stress resultants at the integration points.
    Points,
    /// Connector slips, gaps, forces and statuses.
    Connectors,
    /// Contact points: gaps and forces.
    Contact,
    /// Fibre strains, stresses and statuses (the largest table by far).
    Fibers,
}

impl FieldTable {
    /// Every table, in the order of the model file's documentation.
    pub const ALL: [Self; 4] = [Self::Points, Self::Connectors, Self::Contact, Self::Fibers];

    /// Its name in the model file (`points`, …).
    pub fn name(self) -> &'static str {
        match self {
            Self::Points => "points",
            Self::Connectors => "connectors",
            Self::Contact => "contact",
            Self::Fibers => "fibers",
        }
    }
}

/// What a run stores. Every converged step keeps its load factor, nodal values (displacements,
/// slip, gap), reactions, Newton report and marks; the field tables (`fields`) are kept at every
/// `every`-th step of each stage counted from its first step, and always at the last step of
/// each stage, at the step of each stage's largest load factor (the peak) and at every step
/// where an event happens (first yielding, cracking, crushing, connector yielding and every
/// connector fracture: the events are found while the run goes, from every step's complete
/// state). By default everything is stored at every step.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct OutputSpec {
    /// The field tables to store: any of `points`, `connectors`, `contact`, `fibers` (default
    /// all four; `[]` stores none).
    #[serde(default = "all_tables")]
    pub fields: Vec<FieldTable>,
    /// Keep the field tables at every n-th step of each stage (1 to 1e6; default 1: at every
    /// step).
    #[serde(default = "every_step")]
    pub every: usize,
}

impl Default for OutputSpec {
    fn default() -> Self {
        Self {
            fields: all_tables(),
            every: every_step(),
        }
    }
}

impl OutputSpec {
    /// Whether this is the default (everything at every step): the model file then leaves
    /// `[output]` out.
    pub fn is_default(&self) -> bool {
        *self == Self::default()
    }
}

fn all_tables() -> Vec<FieldTable> {
    FieldTable::ALL.to_vec()
}

fn every_step() -> usize {
    1
}
