//! The beam line: the span lengths, checked before anything is placed on them.

use super::limits::{MAX_LENGTH, MIN_LENGTH, MIN_SPAN_FRACTION};
use crate::check::{short, Checker};

/// Checks the span lengths [mm] and returns the beam length [mm], or NaN when the spans are
/// invalid (positions on the beam can then not be checked); the problems are in `c`.
pub(super) fn length(c: &mut Checker, spans: &[f64]) -> f64 {
    let before = c.issues.len();
    if spans.is_empty() {
        c.push("beam.spans", "must list at least one span length [mm]");
    }
    for (i, &l) in spans.iter().enumerate() {
        c.positive(&format!("beam.spans[{i}]"), l, "[mm]");
        c.length(&format!("beam.spans[{i}]"), l, MIN_LENGTH);
    }
    let length: f64 = spans.iter().sum();
    let spans_in_range = spans.iter().all(|l| (MIN_LENGTH..=MAX_LENGTH).contains(l));
    if spans_in_range && length > MAX_LENGTH {
        c.push(
            "beam.spans",
            format!(
                "the spans add up to {} mm: the beam must be at most {MAX_LENGTH:e} mm (10 km) long",
                short(length)
            ),
        );
    }
    // Positions are matched to within 1e-9 of the beam length; a span must be well above that.
    for (i, &l) in spans.iter().enumerate() {
        if spans_in_range && length <= MAX_LENGTH && l < MIN_SPAN_FRACTION * length.max(1.0) {
            c.push(
                format!("beam.spans[{i}]"),
                format!(
                    "a span of {l} mm is too short on a {length} mm beam (at least {:.3e} mm); check the units (mm)",
                    MIN_SPAN_FRACTION * length.max(1.0)
                ),
            );
        }
    }
    if c.issues.len() == before {
        length
    } else {
        f64::NAN
    }
}
