//! Supports, checked and converted in one pass: where each acts, on which layers, which DOFs it
//! restrains; the restrained global DOFs once the mesh exists.

use super::dofs;
use super::mesh::Mesh;
use crate::check::Checker;
use crate::element::shape::{DofName, LayerName};
use crate::spec::SupportSpec;

/// A support of the model.
#[derive(Debug, Clone, PartialEq)]
pub struct Support {
    /// Position [mm].
    pub x: f64,
    /// The layers it holds.
    pub layers: &'static [LayerName],
    /// The DOFs it restrains on each of them.
    pub dofs: Vec<DofName>,
}

/// Checks the supports on a beam of `length` (NaN when the beam itself is invalid) and converts
/// them; the problems are in `c`.
pub(super) fn build(c: &mut Checker, supports: &[SupportSpec], length: f64) -> Vec<Support> {
    if supports.is_empty() {
        c.push(
            "supports",
            "no supports: add at least a pin and a roller (e.g. [[supports]] x = 0, type = \"pin\")",
        );
    }
    supports
        .iter()
        .enumerate()
        .map(|(i, s)| support(c, &format!("supports[{i}]"), s, length))
        .collect()
}

fn support(c: &mut Checker, path: &str, s: &SupportSpec, length: f64) -> Support {
    c.on_beam(&format!("{path}.x"), s.x, length);
    let dofs = match (&s.preset, &s.restrain) {
        (Some(_), Some(_)) => {
            c.push(path, "give either `type` (pin, roller, fixed) or `restrain`, not both");
            Vec::new()
        }
        (None, None) => {
            c.push(
                path,
                "missing `type` (pin, roller, fixed) or `restrain` (a list of u, v, theta)",
            );
            Vec::new()
        }
        (None, Some(list)) if list.is_empty() => {
            c.push(format!("{path}.restrain"), "must name at least one of u, v, theta");
            Vec::new()
        }
        (Some(p), None) => p.dofs().to_vec(),
        (None, Some(list)) => list.clone(),
    };
    Support {
        x: s.x,
        layers: s.layer.layers(),
        dofs,
    }
}

/// The restrained global DOFs, increasing, without repeats (every support has a node).
pub(super) fn restrained(supports: &[Support], mesh: &Mesh) -> Vec<usize> {
    let mut out = Vec::new();
    for s in supports {
        let Some(node) = mesh.node_at(s.x) else {
            continue;
        };
        for &layer in s.layers {
            out.extend(s.dofs.iter().map(|&d| dofs::index(node, layer, d)));
        }
    }
    out.sort_unstable();
    out.dedup();
    out
}
