//! Diagnostics of a failing state in words, for the messages of [`crate::SolveError`]: where an
//! equation lives, where a NaN first appears, where the material softens most (the hinge the
//! snap-back bridge controls), which connector is about to break (the slip the bridge controls
//! where no material softens) and which DOF has lost its stiffness.

use super::assembly::Structure;
use super::newton::Terms;
use crate::element::shape::{fill_b, ALL, SLIP, STRAINS, TA, TB};
use crate::model::dofs::{describe, PER_NODE};
use crate::section::Section;

/// Smallest κ/s_u of a connector the snap-back bridge controls ([`Structure::breaking_connector`]):
/// a stuck displacement control far from any ultimate slip has another cause.
pub const BREAKING_FRACTION: f64 = 0.5;

impl Structure {
    /// Words for equation `q`: node position, layer and DOF.
    pub fn describe_equation(&self, q: usize) -> String {
        match self.eq.iter().position(|&e| e == q) {
            Some(d) => {
                let (node, layer, dof) = describe(d);
                // positions to 0.001 mm: 4833.333 rather than 4833.333333333333
                let x = (self.node_x[node] * 1000.0).round() / 1000.0;
                format!("{dof:?} of the {layer:?} layer at x = {x} mm").to_lowercase()
            }
            None => format!("equation {q}"),
        }
    }

    /// Where the trial state first holds a NaN or an infinity, in words: a fibre (layer, height,
    /// law, position) or a layer's section force, or a connector. `None` if everything is finite.
    pub fn locate_non_finite(&self) -> Option<String> {
        for (e, el) in self.elements.iter().enumerate() {
            let g = el.geometry();
            let (sa, sb) = el.sections();
            for (layer, sections) in [("steel", sa), ("concrete", sb)] {
                for (i, section) in sections.iter().enumerate() {
                    let x = g.x_start + el.point_xi(i) * g.length;
                    let at = format!("x = {x:.1} mm (element {e}, point {i})");
                    if let Section::Fiber(f) = section {
                        for (k, st) in f.fiber_states().iter().enumerate() {
                            if !(st.sig.is_finite() && st.tan.is_finite()) {
                                return Some(format!(
                                    "the stress of the {layer} fibre at y = {} mm ({} law) at {at}",
                                    f.fibers()[k].y,
                                    f.law_of(k).name()
                                ));
                            }
                        }
                    }
                    if section.force().iter().any(|v| !v.is_finite()) {
                        return Some(format!("the section force of the {layer} layer at {at}"));
                    }
                }
            }
            for c in el.connectors() {
                if c.connector.force().iter().any(|v| !v.is_finite()) {
                    let x = g.x_start + c.xi * g.length;
                    return Some(format!("the connector force at x = {x:.1} mm (element {e})"));
                }
            }
        }
        None
    }

    /// Where the material softens most at the current (trial) state: the element and layer with
    /// the largest Σ −E_t A over the fibres with a negative tangent E_t (all its integration
    /// points), as the global rotation DOFs [θ_i, θ_j] of that layer at the element's two nodes,
    /// whose difference (the element's relative rotation, free of rigid rotation) grows while a
    /// crushing or cracking hinge opens there. `None` if no fibre softens.
    pub fn softening_hinge(&self) -> Option<[usize; 2]> {
        let mut best: Option<(f64, usize, usize)> = None;
        for (e, el) in self.elements.iter().enumerate() {
            let (sa, sb) = el.sections();
            for (offset, sections) in [(TA, sa), (TB, sb)] {
                let softening: f64 = sections
                    .iter()
                    .filter_map(|section| match section {
                        Section::Fiber(f) => Some(f),
                        Section::Elastic(_) => None,
                    })
                    .flat_map(|f| f.fiber_states().iter().zip(f.fibers().iter()))
                    .map(|(st, fib)| (-st.tan).max(0.0) * fib.area)
                    .sum();
                if softening > 0.0 && best.is_none_or(|(w, _, _)| softening > w) {
                    best = Some((softening, e, offset));
                }
            }
        }
        best.map(|(_, e, offset)| {
            let [i, j] = self.connectivity[e];
            [PER_NODE * i + offset, PER_NODE * j + offset]
        })
    }

    /// The connector nearest to breaking at the current (trial) state, for the snap-back bridge
    /// where no material softens: among the connectors that can break ([`crate::connector`]'s
    /// fracture) and have not finished their drop (κ < s_u + Δs), the one with the largest
    /// κ/s_u, if that is at least [`BREAKING_FRACTION`] (κ the largest slip measure reached).
    /// Returns its position x [mm], the width Δs of its drop [mm], and the slip at the nearer end
    /// of its element as a linear combination of that node's global DOFs: the slip row of the
    /// element's B ([`fill_b`], s = u_b − u_a + h_a θ_a + h_b θ_b at a node, where the bubbles
    /// vanish; geometrically linear, which only parametrises the path). That slip grows through
    /// the drop while the deflection and the load may fall back: the steel takes the slab force
    /// the row loses as bending over the lever arm, and its curvature adds slip at the row
    /// (`tests/connector_fracture.rs`).
    pub fn breaking_connector(&self) -> Option<(f64, f64, Terms)> {
        // (κ/s_u, x, Δs, element, ξ of the connector)
        let mut best: Option<(f64, f64, f64, usize, f64)> = None;
        for (e, el) in self.elements.iter().enumerate() {
            let g = el.geometry();
            for c in el.connectors() {
                let (Some(f), Some(kappa)) = (c.connector.fracture(), c.connector.largest_slip()) else {
                    continue;
                };
                let ratio = kappa / f.su;
                if kappa < f.su + f.drop && ratio >= BREAKING_FRACTION && best.is_none_or(|b| ratio > b.0) {
                    best = Some((ratio, g.x_start + c.xi * g.length, f.drop, e, c.xi));
                }
            }
        }
        let (_, x, drop, e, xi) = best?;
        let g = self.elements[e].geometry();
        let end = usize::from(xi > 0.5);
        let mut b = [[0.0; ALL]; STRAINS];
        fill_b(&mut b, end as f64, g.length, g.h_a, g.h_b);
        let node = self.connectivity[e][end];
        let mut terms: Terms = [(PER_NODE * node, 0.0); 4];
        let nonzero = (0..PER_NODE).filter(|&k| b[SLIP][PER_NODE * end + k] != 0.0);
        for (slot, k) in nonzero.enumerate() {
            *terms.get_mut(slot)? = (PER_NODE * node + k, b[SLIP][PER_NODE * end + k]);
        }
        Some((x, drop, terms))
    }

    /// The free DOF with the smallest diagonal stiffness relative to the largest, in words
    /// (where a numerically singular tangent has lost its stiffness).
    pub fn weakest_equation(&self) -> Option<String> {
        let mut diag = vec![0.0_f64; self.system.size()];
        for (r, c, v) in self.system.triplets() {
            if r == c {
                diag[r] += v;
            }
        }
        let max = diag.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
        let (q, d) = diag.iter().enumerate().min_by(|a, b| a.1.abs().total_cmp(&b.1.abs()))?;
        Some(format!(
            "{} (diagonal stiffness {:.1e} of the largest)",
            self.describe_equation(q),
            d.abs() / max.max(f64::MIN_POSITIVE)
        ))
    }
}
