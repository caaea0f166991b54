//! What a run stores (`[output]` of the model file, [`crate::spec::OutputSpec`]), checked.

use crate::check::Checker;
use crate::spec::{FieldTable, OutputSpec};

/// Largest `output.every`.
const MAX_EVERY: usize = 1_000_000;

/// The field tables a run stores and the stride of the steps that keep them.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Output {
    /// Whether each table of [`FieldTable::ALL`] is stored.
    tables: [bool; 4],
    /// Keep the tables at every n-th step of a stage (from its first step).
    pub every: usize,
}

impl Default for Output {
    fn default() -> Self {
        Self {
            tables: [true; 4],
            every: 1,
        }
    }
}

impl Output {
    /// Whether `table` is stored.
    pub fn stores(&self, table: FieldTable) -> bool {
        self.tables[table as usize]
    }

    /// The tables stored, in the order of [`FieldTable::ALL`].
    pub fn tables(&self) -> Vec<FieldTable> {
        FieldTable::ALL.into_iter().filter(|&t| self.stores(t)).collect()
    }

    /// Whether the `k`-th step of a stage (0-based) keeps the tables by the stride alone.
    pub fn on_stride(&self, k: usize) -> bool {
        k % self.every == 0
    }
}

/// Checks `output` (a stride in range, no table twice) and converts it.
pub(crate) fn build(c: &mut Checker, output: &OutputSpec) -> Output {
    c.count("output.every", output.every, 1, MAX_EVERY);
    let mut tables = [false; 4];
    for (i, &t) in output.fields.iter().enumerate() {
        if tables[t as usize] {
            c.push(
                format!("output.fields[{i}]"),
                format!("{:?} is listed twice: name each table once", t.name()),
            );
        }
        tables[t as usize] = true;
    }
    Output {
        tables,
        every: output.every.max(1),
    }
}
