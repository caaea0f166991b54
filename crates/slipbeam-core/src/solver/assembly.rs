//! The structure: elements on the beam line, the map from global DOFs to equations (supports
//! eliminated), and assembly of the internal force vector and the tangent stiffness.

use super::linear_system::{LinearError, SparseSystem};
use crate::element::quadrature::Quadrature;
use crate::element::shape::{TA, TB};
use crate::element::{ConnectorPoint, ContactPoint, ElementGeometry, Mat12, Transform, TwoLayerElement, Vec12};
use crate::model::connection::Layout;
use crate::model::dofs::{describe, PER_NODE};
use crate::model::Model;
use crate::spec::ContactPoints;
use std::sync::Arc;

/// Marks a restrained DOF in the equation map.
const FIXED: usize = usize::MAX;

/// Elements, equation numbering and the global system.
pub struct Structure {
    /// Elements in beam order.
    pub elements: Vec<TwoLayerElement>,
    connectivity: Vec<[usize; 2]>,
    node_x: Vec<f64>,
    eq: Vec<usize>,
    moment_weight: f64,
    /// The tangent on the free DOFs.
    pub system: SparseSystem,
}

/// An element failed during state determination.
#[derive(Debug, Clone, PartialEq)]
pub struct ElementFailure {
    /// Element index.
    pub element: usize,
    /// What failed.
    pub reason: String,
}

impl Structure {
    /// Builds the elements of `model` with the given kinematics.
    pub fn new(model: &Model, transform: Transform) -> Result<Self, LinearError> {
        let quad = Arc::new(model.quadrature.clone());
        let nodes = &model.mesh.nodes;
        let elements = model
            .mesh
            .elements
            .iter()
            .enumerate()
            .map(|(e, &[i, j])| {
                let geom = ElementGeometry {
                    length: nodes[j] - nodes[i],
                    x_start: nodes[i],
                    h_a: model.h_a,
                    h_b: model.h_b,
                };
                let connectors = connector_points(model, e, &geom, &quad);
                TwoLayerElement::new(
                    geom,
                    model.axial,
                    transform,
                    quad.clone(),
                    &model.section_a,
                    &model.section_b,
                    connectors,
                )
                .with_contact(contact_points(model, &geom, &quad))
            })
            .collect();
        let mut eq = vec![0; model.n_dofs()];
        for &r in &model.restrained {
            eq[r] = FIXED;
        }
        let mut neq = 0;
        for e in eq.iter_mut().filter(|e| **e != FIXED) {
            *e = neq;
            neq += 1;
        }
        let connectivity = model.mesh.elements.clone();
        let mut entries = Vec::new();
        for &c in &connectivity {
            let dofs = element_dofs(c);
            for &r in &dofs {
                for &col in &dofs {
                    if eq[r] != FIXED && eq[col] != FIXED {
                        entries.push((eq[r], eq[col]));
                    }
                }
            }
        }
        let system = SparseSystem::new(neq, &entries)?;
        let mean_length = model.length() / connectivity.len().max(1) as f64;
        Ok(Self {
            elements,
            connectivity,
            node_x: nodes.clone(),
            eq,
            moment_weight: 1.0 / mean_length,
            system,
        })
    }

    /// Number of free equations.
    pub fn n_equations(&self) -> usize {
        self.system.size()
    }

    /// Equation number of a global DOF, `None` if it is restrained.
    pub fn equation(&self, dof: usize) -> Option<usize> {
        (self.eq[dof] != FIXED).then_some(self.eq[dof])
    }

    /// Evaluates every element at the global displacements `u`: fills the internal force
    /// `f_int` (all global DOFs) and, if `tangent`, the values of the free-DOF tangent.
    pub fn assemble(&mut self, u: &[f64], f_int: &mut [f64], tangent: bool) -> Result<(), ElementFailure> {
        f_int.iter_mut().for_each(|v| *v = 0.0);
        if tangent {
            self.system.values.iter_mut().for_each(|v| *v = 0.0);
        }
        let mut slot = 0;
        let mut p: Vec12 = [0.0; 12];
        let mut fe: Vec12 = [0.0; 12];
        let mut ke: Mat12 = [[0.0; 12]; 12];
        for (e, el) in self.elements.iter_mut().enumerate() {
            let dofs = element_dofs(self.connectivity[e]);
            for (pk, &d) in p.iter_mut().zip(&dofs) {
                *pk = u[d];
            }
            el.evaluate(&p, &mut fe, &mut ke).map_err(|err| ElementFailure {
                element: e,
                reason: err.to_string(),
            })?;
            for (r, &dr) in dofs.iter().enumerate() {
                f_int[dr] += fe[r];
            }
            if tangent {
                for (r, &dr) in dofs.iter().enumerate() {
                    if self.eq[dr] == FIXED {
                        continue;
                    }
                    for (c, &dc) in dofs.iter().enumerate() {
                        if self.eq[dc] != FIXED {
                            self.system.values[slot] += ke[r][c];
                            slot += 1;
                        }
                    }
                }
            }
        }
        Ok(())
    }

    /// Weight of DOF `dof` in residual norms: 1 for forces [N], 1/ℓ for moments [N·mm]
    /// (ℓ = mean element length [mm]).
    pub fn norm_weight(&self, dof: usize) -> f64 {
        match dof % PER_NODE {
            TA | TB => self.moment_weight,
            _ => 1.0,
        }
    }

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
        use crate::section::Section;
        for (e, el) in self.elements.iter().enumerate() {
            let g = el.geometry();
            let (sa, sb) = el.sections();
            for (layer, sections) in [("steel", sa), ("concrete", sb)] {
                for (i, section) in sections.iter().enumerate() {
                    let x = g.x_start + el.point_xi(i) * g.length;
                    let at = format!("x = {x:.1} mm (element {}, point {})", e + 1, i + 1);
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
                    return Some(format!("the connector force at x = {x:.1} mm (element {})", e + 1));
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
        use crate::section::Section;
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

    /// Global DOFs of element `e`.
    pub fn dofs_of(&self, e: usize) -> [usize; 12] {
        element_dofs(self.connectivity[e])
    }

    /// Commits the trial state of every element.
    pub fn commit(&mut self) {
        self.elements.iter_mut().for_each(TwoLayerElement::commit);
    }

    /// Largest penetration at the contact points [mm].
    pub fn max_penetration(&self) -> f64 {
        self.elements.iter().fold(0.0_f64, |m, e| m.max(e.max_penetration()))
    }

    /// Freezes or frees the contact status of every point.
    pub fn freeze_contact(&mut self, freeze: bool) {
        self.elements.iter_mut().for_each(|e| e.freeze_contact(freeze));
    }

    /// True if a frozen-closed contact point carries tension.
    pub fn contact_in_tension(&self) -> bool {
        self.elements.iter().any(TwoLayerElement::contact_in_tension)
    }

    /// Uzawa update of every multiplier, then back to the committed material states.
    pub fn uzawa_update(&mut self) {
        for e in self.elements.iter_mut() {
            e.uzawa_update();
            e.revert_history();
        }
    }

    /// Reverts every element to its committed state.
    pub fn revert(&mut self) {
        self.elements.iter_mut().for_each(TwoLayerElement::revert);
    }
}

/// The connectors of element `e`: at its integration points (smeared) or at the stud rows in
/// [x_i, x_j) (the last element also takes a row at its end).
fn connector_points(model: &Model, e: usize, g: &ElementGeometry, quad: &Quadrature) -> Vec<ConnectorPoint> {
    match &model.connection {
        Layout::Smeared(c) => quad
            .xi
            .iter()
            .zip(&quad.weight)
            .map(|(&xi, &w)| ConnectorPoint {
                xi,
                weight: w * g.length,
                connector: c.clone(),
            })
            .collect(),
        Layout::Discrete { rows, connector } => {
            let last = e + 1 == model.mesh.elements.len();
            let (x0, x1) = (g.x_start, g.x_start + g.length);
            rows.iter()
                .filter(|(x, _)| *x >= x0 && (*x < x1 || (last && *x <= x1)))
                .map(|&(x, n)| ConnectorPoint {
                    xi: ((x - x0) / g.length).clamp(0.0, 1.0),
                    weight: n,
                    connector: connector.clone(),
                })
                .collect()
        }
    }
}

/// Contact points of an element: its ends (weight L/2 each) or its integration points (w·L).
fn contact_points(model: &Model, g: &ElementGeometry, quad: &Quadrature) -> Vec<ContactPoint> {
    let Some(c) = model.contact else { return Vec::new() };
    let penalty = c.penalty;
    let point = |xi: f64, weight: f64| ContactPoint {
        xi,
        weight,
        penalty,
        lambda: 0.0,
        lambda_trial: 0.0,
        gap: 0.0,
        frozen: None,
    };
    match c.points {
        ContactPoints::Nodes => vec![point(0.0, g.length / 2.0), point(1.0, g.length / 2.0)],
        ContactPoints::IntegrationPoints => quad
            .xi
            .iter()
            .zip(&quad.weight)
            .map(|(&xi, &w)| point(xi, w * g.length))
            .collect(),
    }
}

fn element_dofs([i, j]: [usize; 2]) -> [usize; 12] {
    let mut d = [0; 12];
    for k in 0..PER_NODE {
        d[k] = PER_NODE * i + k;
        d[PER_NODE + k] = PER_NODE * j + k;
    }
    d
}
