//! A validated, meshed model ready to solve, built from a [`ModelSpec`].

pub mod analysis;
mod beam;
pub mod connection;
mod contact;
pub mod design;
pub mod dofs;
pub mod limits;
pub mod loads;
pub mod mechanism;
pub mod mesh;
pub mod output;
pub mod sections;
pub mod stages;
pub mod studs;
pub mod supports;
pub mod time;

/// Positions closer than this are the same point on a beam of the given length [mm]: the
/// tolerance of every check that a position lies on the beam, and of every later lookup.
pub use crate::check::tol as position_tolerance;
use crate::check::Checker;
pub use crate::constraint::contact::ContactSettings;
use crate::constraint::contact::{ContactPoints, PENETRATION_SAMPLES};
use crate::element::quadrature::Quadrature;
use crate::element::{ElementGeometry, Transform};
use crate::error::{Issue, ModelError};
use crate::section::Section;
use crate::spec::{AxialInterpolation, Kinematics, MaterialSpec, ModelSpec, SectionSpec, ShearLawSpec, UpliftLawSpec};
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
    pub analysis: analysis::Analysis,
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
    /// Construction stages (`stages` of the model file), which then replace `load`,
    /// `constant_load` and `analysis`; `restrained` holds every support of any stage.
    pub staging: Option<stages::Staging>,
    /// The slab's time-dependent concrete (with stages that have a duration).
    pub time: Option<time::TimeModel>,
    /// What the run stores (`[output]`).
    pub output: output::Output,
}

impl Model {
    /// Checks `spec` and builds the model in one pass: every part is checked where it is
    /// converted (`beam`, `sections`, `connection`, `supports`, `loads`, `mesh`, the integration
    /// rule, `analysis`, `contact`), and all field problems are reported together; then the mesh
    /// is built and a mechanism check runs on the supports.
    pub fn from_spec(spec: &ModelSpec) -> Result<Self, ModelError> {
        let (resolved, derived_values, stud_issues) = studs::resolve(spec);
        let spec = &resolved;
        let mut c = Checker::default();
        // positions can only be checked on a valid beam line (NaN otherwise)
        let length = beam::length(&mut c, &spec.beam.spans);
        let steel = sections::layer(&mut c, "layers.steel", &spec.layers.steel);
        let concrete = sections::layer(&mut c, "layers.concrete", &spec.layers.concrete);
        let layout = connection::Layout::build(&mut c, &spec.connection, length, spec.contact.is_some());
        let supports = supports::build(&mut c, &spec.supports, length);
        let loads = if spec.stages.is_empty() {
            loads::build(&mut c, &spec.loads, length)
        } else {
            loads::convert(&mut c, &spec.loads, length)
        };
        let names: Vec<Option<String>> = spec.supports.iter().map(|s| s.name.clone()).collect();
        let drafts = stages::check(&mut c, spec, &names, length);
        let raw_length: f64 = spec.beam.spans.iter().sum();
        let density = mesh::density(&mut c, &spec.mesh, spec.beam.spans.len(), raw_length);
        let mut keys: Vec<f64> = supports.iter().map(|s| s.x).collect();
        keys.extend(loads.iter().flat_map(loads::Load::key_points));
        keys.extend(analysis::positions(&spec.analysis));
        keys.extend(drafts.iter().flat_map(stages::Draft::key_points));
        if c.issues.is_empty() {
            // the exact count needs valid positions (the stud geometry does not matter for it);
            // it bounds the mesh before it is allocated
            mesh::check_size(&mut c, &spec.beam.spans, &keys, density);
        }
        let time = time::build(&mut c, spec, concrete.as_ref().map(|(s, _)| s));
        let concrete = match (&time, concrete) {
            (Some(t), Some((s, h))) => Some((s.with_creep(t.creep.clone()), h)),
            (_, concrete) => concrete,
        };
        let integration = spec.element.integration;
        let quadrature = Quadrature::checked(&mut c, integration.rule, integration.points);
        let analysis = analysis::build(&mut c, &spec.analysis, length);
        let contact = contact::build(&mut c, spec.contact.as_ref(), layout.as_ref(), length);
        let output = output::build(&mut c, &spec.output);
        // a strength that could not be derived is already reported at the stud geometry
        let derived = ["connection.shear.du", "connection.uplift.vu"];
        let underived = !stud_issues.is_empty();
        let mut issues = stud_issues;
        issues.extend(
            c.issues
                .into_iter()
                .filter(|i| !(underived && derived.contains(&i.path.as_str()) && i.message.contains("NaN"))),
        );
        let (Some((section_a, h_a)), Some((section_b, h_b)), Some(layout), Some(quadrature), Some(analysis), true) =
            (steel, concrete, layout, quadrature, analysis, issues.is_empty())
        else {
            return Err(ModelError::Invalid { issues });
        };
        // reported with the memory limit below, once the model is built (both need the mesh size)
        let fine_mesh = mesh::fine_mesh_issue(&spec.beam.spans, &keys, density);
        let mesh = mesh::build(&spec.beam.spans, &keys, density);
        let restrained = supports::restrained(&supports, &mesh);
        for d in analysis.dofs() {
            let node = mesh.node_at(d.x).unwrap_or(0);
            if restrained.binary_search(&dofs::index(node, d.layer, d.dof)).is_ok() {
                let what = format!("{:?} of the {:?} layer at x = {} mm", d.dof, d.layer, d.x).to_lowercase();
                return Err(ModelError::Invalid {
                    issues: vec![Issue::new(
                        "analysis.control",
                        format!("the controlled DOF is restrained by a support ({what}): control a free DOF, e.g. the deflection under the load"),
                    )],
                });
            }
        }
        let coupling = layout.coupling(length);
        // with stages, each stage is checked with the supports and connectors it has
        if drafts.is_empty() {
            if let Some(message) = mechanism::find(&restrained, &mesh.nodes, h_a, h_b, coupling, length) {
                return Err(ModelError::Mechanism { message });
            }
        }
        let positions = connector_positions(&layout, &mesh, &quadrature);
        let staging = stages::plan(drafts, &supports, &positions, &mesh, (h_a, h_b), coupling, length)
            .map_err(|issues| ModelError::Invalid { issues })?;
        let model = Self {
            title: spec.title.clone(),
            spans: spec.beam.spans.clone(),
            h_a,
            h_b,
            section_a,
            section_b,
            connection: layout,
            load: loads::load_vector(&loads, &mesh, false),
            constant_load: loads::load_vector(&loads, &mesh, true),
            mesh,
            restrained,
            axial: spec.element.axial,
            quadrature,
            analysis,
            transform: transform(spec, h_a + h_b),
            contact,
            notes: derived_values.iter().map(ToString::to_string).chain(c.notes).collect(),
            derived: derived_values,
            connector_strength: connection::strengths(&spec.connection),
            staging,
            time,
            output,
        };
        let mut model = model;
        let lengths: Vec<f64> = model.element_geometry().iter().map(|g| g.length).collect();
        if let Some(note) = sections::crack_band_note([&model.section_a, &model.section_b], &lengths) {
            model.notes.push(note);
        }
        let mut issues: Vec<Issue> = fine_mesh.into_iter().collect();
        match limits::available_memory() {
            Ok(available) => {
                let (steps, bytes) = (model.stored_steps(), model.result_bytes_per_step());
                if let Some(message) = limits::result_memory_issue(steps, bytes, available) {
                    let path = match &model.staging {
                        Some(_) => "stages".to_string(),
                        None => model.analysis.steps_path().to_string(),
                    };
                    issues.push(Issue::new(path, message));
                }
            }
            Err(message) => issues.push(Issue::new(limits::MEMORY_LIMIT_VAR, message)),
        }
        if !issues.is_empty() {
            return Err(ModelError::Invalid { issues });
        }
        Ok(model)
    }

    /// The global index of the DOF `d` (the mesh has a node at its position: every DOF an
    /// analysis names is a key point of the mesh).
    pub fn dof_index(&self, d: &analysis::DofAt) -> usize {
        dofs::index(self.mesh.node_at(d.x).unwrap_or(0), d.layer, d.dof)
    }

    /// Bytes of one stored converged step, on average: the nodal values and reactions of every
    /// step, and the field tables asked for (`[output]`: integration points, connectors, contact
    /// points, fibres) of one step in `output.every` (the peak, the events and the stage ends
    /// that keep them besides are few). At most: adaptive contact points are counted as if
    /// every element were refined. For the memory limit ([`limits::result_memory_issue`]).
    pub fn result_bytes_per_step(&self) -> usize {
        use crate::results::{ConnectorResult, ContactResult, NodeResult, PointResult};
        use crate::spec::FieldTable;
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
        // contact points: two per element at the nodes, one per integration point, and with
        // adaptive points at most PENETRATION_SAMPLES + 1 in every element
        let elements = self.mesh.elements.len();
        let contact = self.contact.map_or(0, |c| match c.points {
            ContactPoints::Nodes => 2 * elements,
            ContactPoints::IntegrationPoints => points,
            ContactPoints::Adaptive => (PENETRATION_SAMPLES + 1) * elements,
        });
        let nodes = self.mesh.nodes.len();
        let every_step = nodes * (size_of::<NodeResult>() + dofs::PER_NODE * size_of::<f64>())
            + self.mesh.elements.len() * size_of::<[f64; 2]>();
        let stored = |t: FieldTable, bytes: usize| if self.output.stores(t) { bytes } else { 0 };
        let tables = stored(FieldTable::Contact, contact * size_of::<ContactResult>())
            + stored(FieldTable::Points, points * size_of::<PointResult>())
            + stored(
                FieldTable::Fibers,
                points * fibre_bytes * (fibres(&self.section_a) + fibres(&self.section_b)),
            )
            + stored(FieldTable::Connectors, connectors * size_of::<ConnectorResult>());
        every_step + tables.div_ceil(self.output.every)
    }

    /// Converged steps the analysis stores at most (every stage's, with stages:
    /// [`analysis::Analysis::stored_steps`]).
    pub fn stored_steps(&self) -> usize {
        match &self.staging {
            Some(s) => s.stages.iter().map(|p| p.analysis.stored_steps()).sum(),
            None => self.analysis.stored_steps(),
        }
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

/// Where the connectors of `layout` act on `mesh` [mm]: the stud rows, or the integration
/// points of a smeared connection.
fn connector_positions(layout: &connection::Layout, mesh: &Mesh, quadrature: &Quadrature) -> Vec<f64> {
    match layout {
        connection::Layout::Discrete { rows, .. } => rows.iter().map(|r| r.0).collect(),
        connection::Layout::Smeared(_) => mesh
            .elements
            .iter()
            .flat_map(|&[i, j]| {
                let (xi, xj) = (mesh.nodes[i], mesh.nodes[j]);
                quadrature.xi.iter().map(move |t| xi + t * (xj - xi))
            })
            .collect(),
    }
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
        SectionSpec::DeckSlab(r) => {
            matches!(r.material, MaterialSpec::Elastic(_))
                && r.rebars.iter().all(|b| matches!(b.material, MaterialSpec::Elastic(_)))
        }
        SectionSpec::ISection(i) => [Some(&i.material), i.flange_material.as_ref(), i.web_material.as_ref()]
            .iter()
            .all(|m| m.is_none_or(|m| matches!(m, MaterialSpec::Elastic(_)))),
        SectionSpec::Catalogue(c) => [Some(&c.material), c.flange_material.as_ref(), c.web_material.as_ref()]
            .iter()
            .all(|m| m.is_none_or(|m| matches!(m, MaterialSpec::Elastic(_)))),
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
