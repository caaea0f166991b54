//! Non-penetration contact of a model: the `contact` table checked and its penalty resolved.

use super::connection::Layout;
use crate::check::Checker;
use crate::constraint::contact::ContactSettings;
use crate::spec::ContactSpec;

/// Checks `contact` and resolves its penalty (given, or [`default_penalty`] of the connection
/// `layout` on a beam of `length`; NaN when the connection is invalid and the model is not
/// built); `None` without contact. The problems are in `c`.
pub(super) fn build(
    c: &mut Checker,
    spec: Option<&ContactSpec>,
    layout: Option<&Layout>,
    length: f64,
) -> Option<ContactSettings> {
    let ct = spec?;
    if let Some(p) = ct.penalty {
        c.positive("contact.penalty", p, "[N/mm²]");
    }
    c.positive("contact.tolerance", ct.tolerance, "[mm]");
    c.count("contact.max_updates", ct.max_updates, 1, 1000);
    let penalty = ct
        .penalty
        .unwrap_or_else(|| layout.map_or(f64::NAN, |l| default_penalty(l, length)));
    Some(ContactSettings {
        method: ct.method,
        penalty,
        tolerance: ct.tolerance,
        max_updates: ct.max_updates,
        points: ct.points,
    })
}

/// 100 × the uplift stiffness per unit length (studs: per stud × rows / length), at least 1e4 N/mm²
/// (theory.md §6.4: 10–100 × k_v, or 1e4–1e5 N/mm² for such beams).
fn default_penalty(layout: &Layout, length: f64) -> f64 {
    let kv = match layout {
        Layout::Smeared(c) => c.initial_stiffness().1,
        Layout::Discrete { rows, connector } => {
            connector.initial_stiffness().1 * rows.iter().map(|r| r.1).sum::<f64>() / length
        }
    };
    (100.0 * kv).max(1e4)
}
