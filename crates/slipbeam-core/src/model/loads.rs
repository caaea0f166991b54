//! Load vectors: point loads at their nodes, uniform loads as consistent (Hermite) nodal loads on
//! the chosen layer: per element of length L, q L/2 and ±q L²/12 at its ends. The reference
//! vector (× λ) holds the varying loads, the constant vector the dead loads.

use super::dofs::{index, PER_NODE};
use super::mesh::Mesh;
use crate::spec::{DofName, LoadSpec, PointLoadSpec, UniformLoadSpec};

/// Global load vector (6 per node) [N, N·mm] of the constant loads (`constant` = true) or of the
/// varying ones.
pub fn load_vector(loads: &[LoadSpec], mesh: &Mesh, constant: bool) -> Vec<f64> {
    let mut f = vec![0.0; PER_NODE * mesh.nodes.len()];
    let length = *mesh.nodes.last().unwrap_or(&0.0);
    for l in loads.iter().filter(|l| l.is_constant() == constant) {
        match *l {
            LoadSpec::Point(PointLoadSpec {
                x, layer, fx, fy, m, ..
            }) => {
                if let Some(n) = mesh.node_at(x) {
                    f[index(n, layer, DofName::U)] += fx;
                    f[index(n, layer, DofName::V)] += fy;
                    f[index(n, layer, DofName::Theta)] += m;
                }
            }
            LoadSpec::Uniform(UniformLoadSpec {
                from, to, layer, qy, ..
            }) => {
                let to = to.unwrap_or(length);
                for &[i, j] in &mesh.elements {
                    let (xi, xj) = (mesh.nodes[i], mesh.nodes[j]);
                    let mid = 0.5 * (xi + xj);
                    if mid > from && mid < to {
                        let le = xj - xi;
                        f[index(i, layer, DofName::V)] += qy * le / 2.0;
                        f[index(i, layer, DofName::Theta)] += qy * le * le / 12.0;
                        f[index(j, layer, DofName::V)] += qy * le / 2.0;
                        f[index(j, layer, DofName::Theta)] -= qy * le * le / 12.0;
                    }
                }
            }
        }
    }
    f
}
