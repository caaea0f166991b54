//! What a converged step stores: nodal displacements of both layers, slip and gap at the nodes,
//! generalised strains and stresses at every integration point, and support reactions.
//!
//! Units: mm, rad, N, N·mm, N/mm.

use crate::element::{corotational, PointState, Transform};
use crate::error::SolveError;
use crate::material::Status;
use crate::model::dofs::{describe, PER_NODE};
use crate::model::Model;
use crate::section::Section;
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
    /// Slip s = u_b − u_a + h_a θ_a + h_b θ_b [mm] (co-rotational: measured in the element frame).
    pub slip: f64,
    /// Gap [mm] (> 0 separation): v_b − v_a; co-rotational: on the steel section normal,
    /// n(θ_a)·(x_b − x_a) − d, as the contact measures it.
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

/// A connector's state at a converged step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ConnectorResult {
    /// Element index.
    pub element: usize,
    /// Position [mm].
    pub x: f64,
    /// Slip [mm].
    pub slip: f64,
    /// Gap [mm].
    pub gap: f64,
    /// Shear: per unit length [N/mm] (smeared) or per stud [N] (discrete).
    pub shear: f64,
    /// Normal force, same units (> 0 resists separation).
    pub normal: f64,
    /// Shear law status.
    pub shear_status: Status,
    /// Uplift law status.
    pub uplift_status: Status,
}

/// A contact point at a converged step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactResult {
    /// Element index.
    pub element: usize,
    /// Position [mm].
    pub x: f64,
    /// Gap [mm] (negative: penetration).
    pub gap: f64,
    /// Contact force per unit length [N/mm] (compressive, ≥ 0).
    pub force: f64,
    /// Tributary length [mm].
    pub weight: f64,
}

/// Fibre strains, stresses and statuses of one layer at all integration points, point by point
/// (element-major), fibre by fibre in the order of [`Results::fibers_a`] / `fibers_b`.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct FiberField {
    /// Strains.
    pub strain: Vec<f64>,
    /// Stresses [MPa].
    pub stress: Vec<f64>,
    /// Status of each fibre.
    pub status: Vec<Status>,
}

/// A fibre of the layout shared by all integration points.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FiberInfo {
    /// Height above the layer's reference axis [mm].
    pub y: f64,
    /// Area [mm²].
    pub area: f64,
    /// True for concrete fibres.
    pub concrete: bool,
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
    /// Connector states.
    pub connectors: Vec<ConnectorResult>,
    /// Contact points (empty without contact).
    pub contact: Vec<ContactResult>,
    /// Largest penetration [mm]: at the contact points and sampled along every element (21
    /// points each).
    pub max_penetration: f64,
    /// Fibres of the steel (empty for an elastic section).
    pub fibers_a: FiberField,
    /// Fibres of the concrete layer.
    pub fibers_b: FiberField,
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
        let nodes: Vec<NodeResult> = u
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
        let mut nodes: Vec<NodeResult> = nodes;
        if let Transform::Corotational { d } = model.transform {
            // slip in the element frames (the global-DOF formula is only first order in the
            // rotations): node i of every element, and node j of the last one
            for (e, &[i, j]) in model.mesh.elements.iter().enumerate() {
                let dofs = st.dofs_of(e);
                let p: [f64; 12] = std::array::from_fn(|k| u[dofs[k]]);
                let l = &corotational::frame(st.elements[e].geometry().length, d, &p).d_l;
                let (ha, hb) = (model.h_a, model.h_b);
                nodes[i].slip = l[0] + ha * l[5] + hb * l[2];
                if e + 1 == model.mesh.elements.len() {
                    nodes[j].slip = l[6] - l[9] + ha * l[11] + hb * l[8];
                }
            }
            // gap on the steel section normal, g = n(θ_a)·(x_b − x_a) − d: the frame-invariant
            // gap the contact enforces (the chord-normal gap of an element frame is off by
            // ≈ d θ̄²/2)
            for n in nodes.iter_mut() {
                let (du, dv, (s, c)) = (n.u_b - n.u_a, n.v_b - n.v_a, n.theta_a.sin_cos());
                n.gap = -du * s + (d + dv) * c - d;
            }
        }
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
        let (mut connectors, mut fibers_a, mut fibers_b) = (Vec::new(), FiberField::default(), FiberField::default());
        let (mut contact, mut max_penetration) = (Vec::new(), 0.0_f64);
        for (e, el) in st.elements.iter().enumerate() {
            let g = el.geometry();
            for c in el.contact() {
                contact.push(ContactResult {
                    element: e,
                    x: g.x_start + c.xi * g.length,
                    gap: c.gap,
                    force: c.force(),
                    weight: c.weight,
                });
                max_penetration = max_penetration.max(-c.gap);
            }
            if !el.contact().is_empty() {
                let dofs = st.dofs_of(e);
                let p: [f64; 12] = std::array::from_fn(|k| u[dofs[k]]);
                max_penetration = max_penetration.max(-el.min_gap(&p, 20));
            }
            for cp in el.connectors() {
                let c = &cp.connector;
                let [shear, normal] = c.force();
                let (slip, gap) = c.strains();
                let (shear_status, uplift_status) = c.status();
                connectors.push(ConnectorResult {
                    element: e,
                    x: g.x_start + cp.xi * g.length,
                    slip,
                    gap,
                    shear,
                    normal,
                    shear_status,
                    uplift_status,
                });
            }
            let (sa, sb) = el.sections();
            sa.iter().for_each(|s| fibers_a.push(s));
            sb.iter().for_each(|s| fibers_b.push(s));
        }
        Self {
            load_factor,
            newton,
            nodes,
            points,
            reactions,
            connectors,
            contact,
            max_penetration,
            fibers_a,
            fibers_b,
        }
    }
}

fn layout(s: &Section) -> Vec<FiberInfo> {
    match s {
        Section::Elastic(_) => Vec::new(),
        Section::Fiber(f) => f
            .fibers()
            .iter()
            .enumerate()
            .map(|(i, fb)| FiberInfo {
                y: fb.y,
                area: fb.area,
                concrete: f.law_of(i).is_concrete(),
            })
            .collect(),
    }
}

impl FiberField {
    fn push(&mut self, s: &Section) {
        if let Section::Fiber(f) = s {
            for (i, st) in f.fiber_states().iter().enumerate() {
                self.strain.push(st.eps);
                self.stress.push(st.sig);
                self.status.push(f.law_of(i).status(st));
            }
        }
    }
}

/// Something that happened for the first time along the path.
#[derive(Debug, Clone, PartialEq)]
pub struct Event {
    /// 0-based index of the converged step.
    pub step: usize,
    /// Load factor of that step.
    pub load_factor: f64,
    /// What happened ("steel yields", "concrete cracks", …) and where (x [mm]).
    pub what: String,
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
    /// Fibre layout of the steel (same at every integration point).
    pub fibers_a: Vec<FiberInfo>,
    /// Fibre layout of the concrete layer.
    pub fibers_b: Vec<FiberInfo>,
    /// Integration points per element.
    pub points_per_element: usize,
    /// Notes, one sentence each: values derived from the input (e.g. stud strengths), the
    /// constant-load stage and the snap-back bridges of the path.
    pub notes: Vec<String>,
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
            fibers_a: layout(&model.section_a),
            fibers_b: layout(&model.section_b),
            points_per_element: model.quadrature.len(),
            notes: model.notes.clone(),
        }
    }

    /// First occurrences along the path: steel yielding, concrete cracking and crushing,
    /// reinforcement yielding, connectors yielding in shear or in uplift; with the step, the load
    /// factor and the position.
    pub fn events(&self) -> Vec<Event> {
        let mut seen: Vec<&'static str> = Vec::new();
        let mut out = Vec::new();
        for (k, s) in self.steps.iter().enumerate() {
            let mut note = |what: &'static str, x: f64| {
                if !seen.contains(&what) {
                    seen.push(what);
                    out.push(Event {
                        step: k,
                        load_factor: s.load_factor,
                        what: format!("{what} at x = {x:.0} mm"),
                    });
                }
            };
            for (field, info, layer) in [(&s.fibers_a, &self.fibers_a, 0), (&s.fibers_b, &self.fibers_b, 1)] {
                let nf = info.len().max(1);
                for (i, st) in field.status.iter().enumerate() {
                    let (point, fiber) = (i / nf, i % nf);
                    let x = s.points.get(point).map_or(0.0, |p| p.state.x);
                    let concrete = info[fiber].concrete;
                    match (st, concrete, layer) {
                        (Status::Yielded, false, 0) => note("steel yields", x),
                        (Status::Yielded, false, _) => note("reinforcement yields", x),
                        (Status::Cracked, true, _) => note("concrete cracks", x),
                        (Status::Crushed, true, _) => note("concrete crushes", x),
                        _ => {}
                    }
                }
            }
            for c in &s.connectors {
                if c.shear_status == Status::Yielded {
                    note("connectors yield in shear", c.x);
                }
                if c.uplift_status == Status::Yielded {
                    note("connectors yield in uplift", c.x);
                }
            }
        }
        out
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
