//! Mesh generation along the beam line.
//!
//! Nodes are placed at every span end, support, point load and end of a distributed load
//! ("key points"); each piece between consecutive key points then receives elements:
//! * `elements_per_span = n`: the n elements of a span are shared among its pieces in proportion
//!   to their lengths (at least one each; largest-remainder rounding), uniform within a piece;
//! * `element_length = h`: each piece gets ceil(length / h) equal elements.

//!
//! The `mesh` field is checked where it is converted ([`density`]); the element count is checked
//! before the mesh is allocated ([`check_size`], [`fine_mesh_issue`]).

use super::limits::{MAX_ELEMENTS, MAX_ELEMENTS_PER_SPAN};
use crate::check::{short, tol, Checker};
use crate::error::Issue;
use crate::spec::MeshSpec;

/// Default number of elements per span.
pub const DEFAULT_ELEMENTS_PER_SPAN: usize = 16;

/// How each span is divided (the `mesh` field).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Density {
    /// [`DEFAULT_ELEMENTS_PER_SPAN`] per span (nothing given).
    Default,
    /// n elements per span, shared among its pieces.
    PerSpan(usize),
    /// Element length h [mm]: ceil(piece / h) per piece.
    Length(f64),
}

impl Density {
    /// The mesh field that sets the element count, and how it was given, for messages.
    pub fn field(self) -> (&'static str, String) {
        match self {
            Self::Length(h) => ("mesh.element_length", format!("element_length = {h} mm")),
            Self::PerSpan(n) => ("mesh.elements_per_span", format!("elements_per_span = {n}")),
            Self::Default => (
                "mesh.elements_per_span",
                format!("the default elements_per_span = {DEFAULT_ELEMENTS_PER_SPAN}"),
            ),
        }
    }
}

/// Checks the `mesh` field of a beam of `spans` spans and `length` [mm] and converts it.
pub(super) fn density(c: &mut Checker, mesh: &MeshSpec, spans: usize, length: f64) -> Density {
    match (mesh.elements_per_span, mesh.element_length) {
        (Some(n), Some(_)) => {
            c.push("mesh", "give either `elements_per_span` or `element_length`, not both");
            Density::PerSpan(n)
        }
        (Some(n), None) => {
            if n == 0 || n.saturating_mul(spans) > MAX_ELEMENTS {
                c.push(
                    "mesh.elements_per_span",
                    format!("must be between 1 and {MAX_ELEMENTS} in all, got {n}"),
                );
            }
            Density::PerSpan(n)
        }
        (None, Some(h)) => {
            c.positive("mesh.element_length", h, "[mm]");
            if h.is_finite() && h > 0.0 && length / h > MAX_ELEMENTS as f64 {
                c.push(
                    "mesh.element_length",
                    format!("gives more than {MAX_ELEMENTS} elements on a {length} mm beam; use a longer element"),
                );
            }
            Density::Length(h)
        }
        (None, None) => Density::Default,
    }
}

/// The exact element count of the mesh (every piece between nodes that must exist gets at least
/// one element) must not exceed [`MAX_ELEMENTS`]; counted before the mesh is built.
pub(super) fn check_size(c: &mut Checker, spans: &[f64], keys: &[f64], density: Density) {
    let total = span_counts(spans, keys, density)
        .into_iter()
        .fold(0usize, |sum, n| sum.saturating_add(n));
    if total > MAX_ELEMENTS {
        let (path, given) = density.field();
        let total = if total == usize::MAX {
            "more than 1.8e19".to_string()
        } else {
            total.to_string()
        };
        c.push(
            path,
            format!(
                "{given} gives {total} elements (at least one between nodes that must exist: span ends, \
                 supports, loads), more than the {MAX_ELEMENTS} allowed: use fewer or longer elements"
            ),
        );
    }
}

/// The first span with more than [`MAX_ELEMENTS_PER_SPAN`] elements, reported at the mesh
/// field: beyond that the assembled stiffness (condition number ∝ (span / element length)⁴)
/// cannot be solved to the tolerances in double precision.
pub(super) fn fine_mesh_issue(spans: &[f64], keys: &[f64], density: Density) -> Option<Issue> {
    let max = MAX_ELEMENTS_PER_SPAN;
    let counts = span_counts(spans, keys, density);
    let (i, &n) = counts.iter().enumerate().find(|(_, &n)| n > max)?;
    let span = spans[i];
    let (path, given) = density.field();
    Some(Issue::new(
        path,
        format!(
            "{given} gives {n} elements on beam.spans[{i}] ({span} mm), more than the {max} per span that double \
             precision resolves (the condition number of the stiffness grows as (span / element length)⁴): \
             use at most {max} elements per span, at least {} mm long",
            short((span / max as f64 * 1e4).round() / 1e4)
        ),
    ))
}

/// Node positions (increasing) and element connectivity.
#[derive(Debug, Clone, PartialEq)]
pub struct Mesh {
    /// x of every node [mm].
    pub nodes: Vec<f64>,
    /// Node pair (i, j) of every element, i < j.
    pub elements: Vec<[usize; 2]>,
}

impl Mesh {
    /// Index of the node at `x`, if there is one (within the position tolerance).
    pub fn node_at(&self, x: f64) -> Option<usize> {
        let t = tol(self.nodes.last().copied().unwrap_or(1.0));
        let i = self.nodes.partition_point(|&n| n < x - t);
        (i < self.nodes.len() && (self.nodes[i] - x).abs() <= t).then_some(i)
    }
}

/// Builds the mesh of `spans` [mm] with nodes at the positions `keys` [mm] (supports, loads,
/// controlled DOFs; the span ends are added), divided by `density` (whose element count
/// [`check_size`] has been checked).
pub fn build(spans: &[f64], keys: &[f64], density: Density) -> Mesh {
    let mut nodes = vec![0.0];
    for (p, n) in plan(spans, keys, density).into_iter().flatten() {
        for k in 1..=n {
            nodes.push(if k == n {
                p[1]
            } else {
                p[0] + (p[1] - p[0]) * k as f64 / n as f64
            });
        }
    }
    let elements = (0..nodes.len() - 1).map(|i| [i, i + 1]).collect();
    Mesh { nodes, elements }
}

/// Number of elements in every span, without building the mesh (saturating: a count that does
/// not fit a `usize` is `usize::MAX`), for the size limits checked before any allocation.
pub fn span_counts(spans: &[f64], keys: &[f64], density: Density) -> Vec<usize> {
    plan(spans, keys, density)
        .into_iter()
        .map(|pieces| pieces.iter().fold(0usize, |sum, p| sum.saturating_add(p.1)))
        .collect()
}

/// The pieces [x_start, x_end] of one span between key points, each with its element count.
type Pieces = Vec<([f64; 2], usize)>;

/// The pieces of every span, in beam order.
fn plan(spans: &[f64], keys: &[f64], density: Density) -> Vec<Pieces> {
    let ends = span_ends(spans);
    let length = *ends.last().unwrap_or(&0.0);
    let keys = key_points(keys, &ends, length);
    ends.windows(2)
        .map(|w| {
            let pieces: Vec<[f64; 2]> = pieces_in(&keys, w[0], w[1], length);
            let counts = piece_counts(density, &pieces, w[1] - w[0]);
            pieces.into_iter().zip(counts).collect()
        })
        .collect()
}

/// Cumulative span ends, starting at 0.
pub fn span_ends(spans: &[f64]) -> Vec<f64> {
    let mut ends = vec![0.0];
    for l in spans {
        ends.push(ends[ends.len() - 1] + l);
    }
    ends
}

fn key_points(given: &[f64], ends: &[f64], length: f64) -> Vec<f64> {
    let mut keys: Vec<f64> = ends.to_vec();
    keys.extend_from_slice(given);
    let t = tol(length);
    keys.iter_mut().for_each(|x| *x = x.clamp(0.0, length));
    keys.sort_by(f64::total_cmp);
    keys.dedup_by(|a, b| (*a - *b).abs() <= t);
    // Keep span ends exact where a nearby key point was merged into them.
    for x in keys.iter_mut() {
        if let Some(e) = ends.iter().find(|e| (**e - *x).abs() <= t) {
            *x = *e;
        }
    }
    keys
}

fn pieces_in(keys: &[f64], a: f64, b: f64, length: f64) -> Vec<[f64; 2]> {
    let t = tol(length);
    let inside: Vec<f64> = keys.iter().copied().filter(|&x| x >= a - t && x <= b + t).collect();
    inside.windows(2).map(|w| [w[0], w[1]]).collect()
}

/// Elements of each piece of a span: ceil(piece / h) for an element length h (a count beyond
/// `usize` saturates: `as` casts a too-large float to `usize::MAX`), else the span's n shared in
/// proportion to the piece lengths, n·(piece / span) (the ratio first: n·piece could overflow
/// to ∞ for a span near f64::MAX), at least one each.
fn piece_counts(density: Density, pieces: &[[f64; 2]], span: f64) -> Vec<usize> {
    let n = match density {
        Density::Default => DEFAULT_ELEMENTS_PER_SPAN,
        Density::PerSpan(n) => n,
        Density::Length(h) => {
            return pieces
                .iter()
                .map(|p| (((p[1] - p[0]) / h) - 1e-9).ceil().max(1.0) as usize)
                .collect()
        }
    };
    let share: Vec<f64> = pieces.iter().map(|p| n as f64 * ((p[1] - p[0]) / span)).collect();
    let mut counts: Vec<usize> = share.iter().map(|s| (s.floor() as usize).max(1)).collect();
    // Σ floor(share) ≥ n − pieces: at most one pass per piece
    while counts.iter().fold(0usize, |sum, &c| sum.saturating_add(c)) < n {
        let (i, _) = share
            .iter()
            .zip(&counts)
            .enumerate()
            .map(|(i, (s, &c))| (i, s / c as f64))
            .fold((0, f64::MIN), |best, cur| if cur.1 > best.1 { cur } else { best });
        counts[i] += 1;
    }
    counts
}
