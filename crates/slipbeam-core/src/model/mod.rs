//! A validated, meshed model ready to solve, built from a [`ModelSpec`].

mod checker;
pub mod connection;
pub mod dofs;
pub mod limits;
mod loads;
pub mod mechanism;
pub mod mesh;
pub mod sections;
pub mod studs;
mod validate;
mod validate_analysis;
mod validate_connection;
mod validate_section;

use crate::element::quadrature::Quadrature;
use crate::element::{ElementGeometry, Transform};
use crate::error::ModelError;
use crate::section::Section;
use crate::spec::{
    AnalysisSpec, AxialInterpolation, ContactMethod, ContactPoints, Kinematics, MaterialSpec, ModelSpec, SectionSpec,
    ShearLawSpec, UpliftLawSpec,
};
/// Positions closer than this are the same point on a beam of the given length [mm]: the
/// tolerance of every check that a position lies on the beam, and of every later lookup.
pub use checker::tol as position_tolerance;
pub(crate) use checker::Checker;
pub use mesh::Mesh;
pub use studs::Derived;

/// Everything the solver needs.
#[derive(Debug, Clone)]
pub struct Model {
    /// Title from the model file.
    pub title: String,
    /// Span lengths [mm].
    pub spans: Vec<f64>,
    /// Steel reference axis to interface, h_a [mm].
    pub h_a: f64,
    /// Interface to slab reference axis, h_b [mm].
    pub h_b: f64,
    /// Steel section prototype (copied to every integration point).
    pub section_a: Section,
    /// Concrete section prototype.
    pub section_b: Section,
    /// Connectors and where they act.
    pub connection: connection::Layout,
    /// Nodes and elements.
    pub mesh: Mesh,
    /// Restrained global DOFs, increasing, without repeats.
    pub restrained: Vec<usize>,
    /// Reference load vector (6 per node) [N, N·mm]: the loads the load factor multiplies.
    pub load: Vec<f64>,
    /// Constant (dead) loads (6 per node) [N, N·mm], applied before the analysis; all zero if none.
    pub constant_load: Vec<f64>,
    /// Axial interpolation.
    pub axial: AxialInterpolation,
    /// Integration rule.
    pub quadrature: Quadrature,
    /// Solution procedure.
    pub analysis: AnalysisSpec,
    /// Element kinematics.
    pub transform: Transform,
    /// Non-penetration contact, with the penalty resolved.
    pub contact: Option<ContactSettings>,
    /// Values derived from the input (e.g. stud strengths), one sentence each.
    pub notes: Vec<String>,
    /// The same derived values as records.
    pub derived: Vec<Derived>,
    /// Shear and uplift strengths of the connection in the units of its connectors
    /// ([`connection::strengths`]).
    pub connector_strength: [Option<f64>; 2],
}

/// Contact settings of a model.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactSettings {
    /// Enforcement.
    pub method: ContactMethod,
    /// Penalty [N/mm²].
    pub penalty: f64,
    /// Penetration tolerance [mm].
    pub tolerance: f64,
    /// Uzawa updates per increment.
    pub max_updates: usize,
    /// Where.
    pub points: ContactPoints,
}

impl Model {
    /// Validates `spec` and builds the model; all field problems are reported together, then a
    /// mechanism check runs on the supports.
    pub fn from_spec(spec: &ModelSpec) -> Result<Self, ModelError> {
        let (resolved, derived_values, mut issues) = studs::resolve(spec);
        let spec = &resolved;
        // a strength that could not be derived is already reported at the stud geometry
        let derived = ["connection.shear.du", "connection.uplift.vu"];
        let underived = !issues.is_empty();
        issues.extend(
            validate::check(spec)
                .into_iter()
                .filter(|i| !(underived && derived.contains(&i.path.as_str()) && i.message.contains("NaN"))),
        );
        if !issues.is_empty() {
            return Err(ModelError::Invalid { issues });
        }
        // reported with the memory limit below, once the model is built (both need the mesh size)
        let fine_mesh = fine_mesh_issue(spec);
        let mesh = mesh::build(spec);
        let restrained = restrained_dofs(spec, &mesh);
        for d in spec.analysis.dofs() {
            let node = mesh.node_at(d.x).unwrap_or(0);
            if restrained.binary_search(&dofs::index(node, d.layer, d.dof)).is_ok() {
                let what = format!("{:?} of the {:?} layer at x = {} mm", d.dof, d.layer, d.x).to_lowercase();
                return Err(ModelError::Invalid {
                    issues: vec![crate::error::Issue::new(
                        "analysis.control",
                        format!("the controlled DOF is restrained by a support ({what}): control a free DOF, e.g. the deflection under the load"),
                    )],
                });
            }
        }
        let length: f64 = spec.beam.spans.iter().sum();
        let layout = connection::Layout::new(&spec.connection, length, spec.contact.is_some());
        let connector_strength = connection::strengths(&spec.connection);
        let coupling = layout.coupling(length);
        let layout_kv = layout.clone();
        let unknown = |path: &str| ModelError::Invalid {
            issues: vec![crate::error::Issue::new(path, "unknown catalogue section")],
        };
        let (section_a, h_a) =
            sections::section(&spec.layers.steel).ok_or_else(|| unknown("layers.steel.section.name"))?;
        let (section_b, h_b) =
            sections::section(&spec.layers.concrete).ok_or_else(|| unknown("layers.concrete.section.name"))?;
        if let Some(message) = mechanism::find(&restrained, &mesh.nodes, h_a, h_b, coupling, length) {
            return Err(ModelError::Mechanism { message });
        }
        let model = Self {
            title: spec.title.clone(),
            spans: spec.beam.spans.clone(),
            h_a,
            h_b,
            section_a,
            section_b,
            connection: layout,
            load: loads::load_vector(&spec.loads, &mesh, false),
            constant_load: loads::load_vector(&spec.loads, &mesh, true),
            mesh,
            restrained,
            axial: spec.element.axial,
            quadrature: Quadrature::new(spec.element.integration.rule, spec.element.integration.points),
            analysis: spec.analysis.clone(),
            transform: transform(spec, h_a + h_b),
            contact: spec.contact.map(|c| ContactSettings {
                method: c.method,
                penalty: c.penalty.unwrap_or_else(|| default_penalty(&layout_kv, length)),
                tolerance: c.tolerance,
                max_updates: c.max_updates,
                points: c.points,
            }),
            notes: derived_values.iter().map(ToString::to_string).collect(),
            derived: derived_values,
            connector_strength,
        };
        let mut issues: Vec<crate::error::Issue> = fine_mesh.into_iter().collect();
        match limits::available_memory() {
            Ok(available) => {
                let (steps, bytes) = (model.analysis.stored_steps(), model.result_bytes_per_step());
                if let Some(message) = limits::result_memory_issue(steps, bytes, available) {
                    issues.push(crate::error::Issue::new(model.analysis.steps_path(), message));
                }
            }
            Err(message) => issues.push(crate::error::Issue::new(limits::MEMORY_LIMIT_VAR, message)),
        }
        if !issues.is_empty() {
            return Err(ModelError::Invalid { issues });
        }
        Ok(model)
    }

    /// Bytes of one stored converged step (nodes, integration points, connectors, contact points,
    /// fibres and reactions), for the memory limit ([`limits::result_memory_issue`]).
    pub fn result_bytes_per_step(&self) -> usize {
        use crate::results::{ConnectorResult, ContactResult, NodeResult, PointResult};
        use std::mem::size_of;
        let points = self.mesh.elements.len() * self.quadrature.len();
        let fibres = |s: &Section| match s {
            Section::Elastic(_) => 0,
            Section::Fiber(f) => f.fibers().len(),
        };
        let fibre_bytes = 2 * size_of::<f64>() + size_of::<crate::material::Status>();
        let connectors = match &self.connection {
            connection::Layout::Smeared(_) => points,
            connection::Layout::Discrete { rows, .. } => rows.len(),
        };
        let nodes = self.mesh.nodes.len();
        nodes * (size_of::<NodeResult>() + size_of::<ContactResult>() + dofs::PER_NODE * size_of::<f64>())
            + points * (size_of::<PointResult>() + fibre_bytes * (fibres(&self.section_a) + fibres(&self.section_b)))
            + connectors * size_of::<ConnectorResult>()
            + self.mesh.elements.len() * size_of::<[f64; 2]>()
    }

    /// Geometry of every element: length, position of node i, h_a, h_b [mm].
    pub fn element_geometry(&self) -> Vec<ElementGeometry> {
        let nodes = &self.mesh.nodes;
        self.mesh
            .elements
            .iter()
            .map(|&[i, j]| ElementGeometry {
                length: nodes[j] - nodes[i],
                x_start: nodes[i],
                h_a: self.h_a,
                h_b: self.h_b,
            })
            .collect()
    }

    /// Total length [mm].
    pub fn length(&self) -> f64 {
        self.spans.iter().sum()
    }

    /// Number of global DOFs.
    pub fn n_dofs(&self) -> usize {
        dofs::PER_NODE * self.mesh.nodes.len()
    }
}

/// The first span with more than [`limits::MAX_ELEMENTS_PER_SPAN`] elements, reported at the mesh
/// field: beyond that the assembled stiffness (condition number ∝ (span / element length)⁴)
/// cannot be solved to the tolerances in double precision.
fn fine_mesh_issue(spec: &ModelSpec) -> Option<crate::error::Issue> {
    let max = limits::MAX_ELEMENTS_PER_SPAN;
    let counts = mesh::span_counts(spec);
    let (i, &n) = counts.iter().enumerate().find(|(_, &n)| n > max)?;
    let span = spec.beam.spans[i];
    let (path, given) = validate::mesh_field(&spec.mesh);
    Some(crate::error::Issue::new(
        path,
        format!(
            "{given} gives {n} elements on beam.spans[{i}] ({span} mm), more than the {max} per span that double \
             precision resolves (the condition number of the stiffness grows as (span / element length)⁴): \
             use at most {max} elements per span, at least {} mm long",
            checker::short((span / max as f64 * 1e4).round() / 1e4)
        ),
    ))
}

/// Linear for `linear`, and for `auto` when every section and connector law is linear elastic;
/// co-rotational otherwise.
fn transform(spec: &ModelSpec, d: f64) -> Transform {
    let elastic = |s: &SectionSpec| match s {
        SectionSpec::Elastic(_) => true,
        SectionSpec::Rectangle(r) => {
            matches!(r.material, MaterialSpec::Elastic(_))
                && r.rebars.iter().all(|b| matches!(b.material, MaterialSpec::Elastic(_)))
        }
        SectionSpec::ISection(i) => matches!(i.material, MaterialSpec::Elastic(_)),
        SectionSpec::Catalogue(c) => matches!(c.material, MaterialSpec::Elastic(_)),
        SectionSpec::Fibres(f) => f.fibres.iter().all(|f| matches!(f.material, MaterialSpec::Elastic(_))),
    };
    let linear_laws = matches!(spec.connection.shear, ShearLawSpec::Linear(_))
        && matches!(spec.connection.uplift, UpliftLawSpec::Linear(_));
    let all_linear = elastic(&spec.layers.steel.section) && elastic(&spec.layers.concrete.section) && linear_laws;
    match spec.kinematics {
        Kinematics::Linear => Transform::Linear,
        Kinematics::Corotational => Transform::Corotational { d },
        Kinematics::Auto if all_linear => Transform::Linear,
        Kinematics::Auto => Transform::Corotational { d },
    }
}

/// 100 × the uplift stiffness per unit length (studs: per stud × rows / length), at least 1e4 N/mm²
/// (theory.md §6.4: 10–100 × k_v, or 1e4–1e5 N/mm² for such beams).
fn default_penalty(layout: &connection::Layout, length: f64) -> f64 {
    let kv = match layout {
        connection::Layout::Smeared(c) => c.initial_stiffness().1,
        connection::Layout::Discrete { rows, connector } => {
            connector.initial_stiffness().1 * rows.iter().map(|r| r.1).sum::<f64>() / length
        }
    };
    (100.0 * kv).max(1e4)
}

fn restrained_dofs(spec: &ModelSpec, mesh: &Mesh) -> Vec<usize> {
    let mut out = Vec::new();
    for s in &spec.supports {
        let Some(node) = mesh.node_at(s.x) else {
            continue;
        };
        let list = match (&s.preset, &s.restrain) {
            (Some(p), _) => p.dofs().to_vec(),
            (None, Some(l)) => l.clone(),
            (None, None) => Vec::new(),
        };
        for &layer in s.layer.layers() {
            out.extend(list.iter().map(|&d| dofs::index(node, layer, d)));
        }
    }
    out.sort_unstable();
    out.dedup();
    out
}
