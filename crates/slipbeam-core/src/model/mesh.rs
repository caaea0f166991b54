//! Mesh generation along the beam line.
//!
//! Nodes are placed at every span end, support, point load and end of a distributed load
//! ("key points"); each piece between consecutive key points then receives elements:
//! * `elements_per_span = n`: the n elements of a span are shared among its pieces in proportion
//!   to their lengths (at least one each; largest-remainder rounding), uniform within a piece;
//! * `element_length = h`: each piece gets ceil(length / h) equal elements.

use super::checker::tol;
use crate::spec::{LoadSpec, MeshSpec, ModelSpec, PointLoadSpec, UniformLoadSpec};

/// Default number of elements per span.
pub const DEFAULT_ELEMENTS_PER_SPAN: usize = 16;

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

/// Builds the mesh of a validated spec (whose element count [`span_counts`] has been checked).
pub fn build(spec: &ModelSpec) -> Mesh {
    let mut nodes = vec![0.0];
    for (p, n) in plan(spec).into_iter().flatten() {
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
pub fn span_counts(spec: &ModelSpec) -> Vec<usize> {
    plan(spec)
        .into_iter()
        .map(|pieces| pieces.iter().fold(0usize, |sum, p| sum.saturating_add(p.1)))
        .collect()
}

/// The pieces [x_start, x_end] of one span between key points, each with its element count.
type Pieces = Vec<([f64; 2], usize)>;

/// The pieces of every span, in beam order.
fn plan(spec: &ModelSpec) -> Vec<Pieces> {
    let ends = span_ends(&spec.beam.spans);
    let length = *ends.last().unwrap_or(&0.0);
    let keys = key_points(spec, &ends, length);
    ends.windows(2)
        .map(|w| {
            let pieces: Vec<[f64; 2]> = pieces_in(&keys, w[0], w[1], length);
            let counts = piece_counts(&spec.mesh, &pieces, w[1] - w[0]);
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

fn key_points(spec: &ModelSpec, ends: &[f64], length: f64) -> Vec<f64> {
    let mut keys: Vec<f64> = ends.to_vec();
    keys.extend(spec.supports.iter().map(|s| s.x));
    for l in &spec.loads {
        match *l {
            LoadSpec::Point(PointLoadSpec { x, .. }) => keys.push(x),
            LoadSpec::Uniform(UniformLoadSpec { from, to, .. }) => {
                keys.push(from);
                keys.push(to.unwrap_or(length));
            }
        }
    }
    keys.extend(spec.analysis.dofs().iter().map(|d| d.x));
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
fn piece_counts(mesh: &MeshSpec, pieces: &[[f64; 2]], span: f64) -> Vec<usize> {
    if let Some(h) = mesh.element_length {
        return pieces
            .iter()
            .map(|p| (((p[1] - p[0]) / h) - 1e-9).ceil().max(1.0) as usize)
            .collect();
    }
    let n = mesh.elements_per_span.unwrap_or(DEFAULT_ELEMENTS_PER_SPAN);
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
