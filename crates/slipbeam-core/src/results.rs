//! What a converged step stores: nodal displacements of both layers, slip and gap at the nodes,
//! generalised strains and stresses at every integration point, and support reactions.
//!
//! Units: mm, rad, N, N·mm, N/mm.

use crate::element::PointState;
use crate::error::SolveError;
use crate::model::dofs::{describe, PER_NODE};
use crate::model::Model;
use crate::solver::{StepReport, Structure};
use crate::spec::{DofName, LayerName};

/// A restrained DOF.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Restraint {
    /// Node index.
    pub node: usize,
    /// Node position [mm].
    pub x: f64,
    /// Layer.
    pub layer: LayerName,
    /// DOF.
    pub dof: DofName,
}

/// Values at one node, both layers.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NodeResult {
    /// Steel (layer a) axial displacement, deflection (up), rotation.
    pub u_a: f64,
    /// See `u_a`.
    pub v_a: f64,
    /// See `u_a`.
    pub theta_a: f64,
    /// Concrete (layer b) axial displacement, deflection (up), rotation.
    pub u_b: f64,
    /// See `u_b`.
    pub v_b: f64,
    /// See `u_b`.
    pub theta_b: f64,
    /// Slip s = u_b − u_a + h_a θ_a + h_b θ_b [mm].
    pub slip: f64,
    /// Gap g = v_b − v_a [mm] (> 0 separation).
    pub gap: f64,
}

/// An integration point state with its element.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PointResult {
    /// Element index.
    pub element: usize,
    /// Strains and stresses.
    pub state: PointState,
}

/// One converged step.
#[derive(Debug, Clone, PartialEq)]
pub struct StepResult {
    /// Load factor λ.
    pub load_factor: f64,
    /// Newton report.
    pub newton: StepReport,
    /// Per node.
    pub nodes: Vec<NodeResult>,
    /// Per integration point, element by element.
    pub points: Vec<PointResult>,
    /// Reaction at each restrained DOF (same order as [`Results::restraints`]) [N, N·mm].
    pub reactions: Vec<f64>,
}

impl StepResult {
    /// Captures the converged state.
    pub fn capture(
        st: &Structure,
        model: &Model,
        load_factor: f64,
        newton: StepReport,
        u: &[f64],
        f_int: &[f64],
        f_ext: &[f64],
    ) -> Self {
        let nodes = u
            .chunks_exact(PER_NODE)
            .map(|d| {
                let (ub, vb, tb, ua, va, ta) = (d[0], d[1], d[2], d[3], d[4], d[5]);
                NodeResult {
                    u_a: ua,
                    v_a: va,
                    theta_a: ta,
                    u_b: ub,
                    v_b: vb,
                    theta_b: tb,
                    slip: ub - ua + model.h_a * ta + model.h_b * tb,
                    gap: vb - va,
                }
            })
            .collect();
        let mut points = Vec::new();
        for (e, el) in st.elements.iter().enumerate() {
            let dofs = st.dofs_of(e);
            let p: [f64; 12] = std::array::from_fn(|k| u[dofs[k]]);
            points.extend(
                el.point_states(&p)
                    .into_iter()
                    .map(|state| PointResult { element: e, state }),
            );
        }
        let reactions = model.restrained.iter().map(|&d| f_int[d] - f_ext[d]).collect();
        Self {
            load_factor,
            newton,
            nodes,
            points,
            reactions,
        }
    }
}

/// The outcome of an analysis.
#[derive(Debug, Clone, PartialEq)]
pub struct Results {
    /// Model title.
    pub title: String,
    /// Node positions [mm].
    pub node_x: Vec<f64>,
    /// Element node pairs.
    pub elements: Vec<[usize; 2]>,
    /// Restrained DOFs, in the order of [`StepResult::reactions`].
    pub restraints: Vec<Restraint>,
    /// Converged steps in order.
    pub steps: Vec<StepResult>,
    /// Why the analysis stopped before its target, if it failed.
    pub stopped: Option<SolveError>,
    /// Why the analysis ended (target reached, load drop, max steps, or the failure).
    pub ended: String,
}

impl Results {
    /// Empty results for `model`.
    pub fn new(model: &Model) -> Self {
        let restraints = model
            .restrained
            .iter()
            .map(|&d| {
                let (node, layer, dof) = describe(d);
                Restraint {
                    node,
                    x: model.mesh.nodes[node],
                    layer,
                    dof,
                }
            })
            .collect();
        Self {
            title: model.title.clone(),
            node_x: model.mesh.nodes.clone(),
            elements: model.mesh.elements.clone(),
            restraints,
            steps: Vec::new(),
            stopped: None,
            ended: String::new(),
        }
    }

    /// Records a failure that ends the analysis.
    pub fn fail(&mut self, e: SolveError) {
        self.ended = format!("stopped: {e}");
        self.stopped = Some(e);
    }

    /// The last converged step.
    pub fn last(&self) -> Option<&StepResult> {
        self.steps.last()
    }
}
