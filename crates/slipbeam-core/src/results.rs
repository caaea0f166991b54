//! What a converged step stores: nodal displacements of both layers, slip and gap at the nodes,
//! the bubble DOFs, generalised strains and stresses at every integration point, and support
//! reactions; and what the results carry of the model: the element geometry and kinematics (so
//! that the fields between the nodes are evaluated by the element's own interpolation,
//! [`Results::fields_at`]), the connector strengths and the derived input values, and the events
//! of the path as typed records.
//!
//! Units: mm, rad, N, N·mm, N/mm.

use crate::element::fields::{fields_at, N_FIELDS};
use crate::element::shape::{DofName, LayerName};
use crate::element::shape::{TA, TB, UA, UB, VA, VB};
use crate::element::{ConnectorOutput, ElementGeometry, PointState, Transform, Vec12};
use crate::error::SolveError;
use crate::material::Status;
use crate::model::dofs::PER_NODE;
use crate::model::output::Output;
use crate::model::studs::Derived;
use crate::section::Section;
use crate::solver::{StepReport, Structure};
use crate::spec::FieldTable;

/// Names of the integration-point values: the generalised strains
/// ([`PointState::strain`]), then the stresses ([`PointState::force`]).
pub const POINT_FIELDS: [&str; 12] = [
    "eps_a", "kappa_a", "eps_b", "kappa_b", "slip", "gap", "N_a", "M_a", "N_b", "M_b", "D", "V",
];

pub use crate::constraint::contact::PENETRATION_SAMPLES;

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

impl NodeResult {
    /// The values in the order of [`crate::element::fields::FIELDS`].
    pub fn values(&self) -> [f64; N_FIELDS] {
        [
            self.u_a,
            self.v_a,
            self.theta_a,
            self.u_b,
            self.v_b,
            self.theta_b,
            self.slip,
            self.gap,
        ]
    }

    /// The node from values in the order of [`crate::element::fields::FIELDS`].
    pub fn from_values(v: &[f64; N_FIELDS]) -> Self {
        let [u_a, v_a, theta_a, u_b, v_b, theta_b, slip, gap] = *v;
        Self {
            u_a,
            v_a,
            theta_a,
            u_b,
            v_b,
            theta_b,
            slip,
            gap,
        }
    }

    /// The six displacements in the element's nodal DOF order ([`crate::element::shape`]).
    fn dofs(&self) -> [f64; PER_NODE] {
        let mut d = [0.0; PER_NODE];
        (d[UA], d[VA], d[TA], d[UB], d[VB], d[TB]) =
            (self.u_a, self.v_a, self.theta_a, self.u_b, self.v_b, self.theta_b);
        d
    }
}

/// The fields [u_a, v_a, θ_a, u_b, v_b, θ_b, s, g] at ξ ∈ [0, 1] of an element with geometry
/// `g` and kinematics `transform` between the nodes `ends` = [i, j] with bubble DOFs `bubbles`:
/// [`fields_at`] on the element's nodal displacements.
pub fn element_fields(
    transform: &Transform,
    g: &ElementGeometry,
    ends: [&NodeResult; 2],
    bubbles: [f64; 2],
    xi: f64,
) -> [f64; N_FIELDS] {
    let mut p: Vec12 = [0.0; 12];
    p[..PER_NODE].copy_from_slice(&ends[0].dofs());
    p[PER_NODE..].copy_from_slice(&ends[1].dofs());
    fields_at(transform, g, &p, bubbles, xi)
}

/// An integration point state with its element.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PointResult {
    /// Element index.
    pub element: usize,
    /// Strains and stresses.
    pub state: PointState,
}

/// A connector's state at a converged step, with its element.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ConnectorResult {
    /// Element index.
    pub element: usize,
    /// Position, slip, gap, forces and statuses.
    pub state: ConnectorOutput,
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
    /// Taken by a snap-back bridge of displacement control, not by the path control of the
    /// analysis: indirect control of the softening hinge ([`crate::solver::control::Bridge`]),
    /// or the retry under the dissipation constraint after a refused elastic unloading
    /// ([`crate::solver::control::DisplacementControl`]); a converged equilibrium state on the
    /// snap-back branch, where the controlled DOF may fall back ([`Self::snap_back`]).
    pub bridge: bool,
    /// The controlled deflection went back in this step (against the direction of its target,
    /// or of the largest reference load under arc length without a target): a step on a
    /// snap-back branch, whatever the control that took it (the snap-back bridges, the arc
    /// length, the dissipation control). A displacement-controlled test of the same beam
    /// records a vertical drop instead of these steps.
    pub snap_back: bool,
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
    /// Largest penetration [mm]: at the contact points and sampled along every element with
    /// contact points ([`PENETRATION_SAMPLES`] + 1 points each).
    pub max_penetration: f64,
    /// Bubble DOFs [ũ_a, ũ_b] of every element [mm] (zero for linear axial interpolation).
    pub bubbles: Vec<[f64; 2]>,
    /// Fibres of the steel (empty for an elastic section).
    pub fibers_a: FiberField,
    /// Fibres of the concrete layer.
    pub fibers_b: FiberField,
    /// The stage the step belongs to (index into [`Results::stages`]).
    pub stage: usize,
    /// The time of the step: the age of the slab's concrete [days] (none without time-dependent
    /// concrete).
    pub time: Option<f64>,
    /// The step keeps its field tables (those `[output]` asks for: [`Self::points`],
    /// [`Self::connectors`], [`Self::contact`], the fibres); else they are empty
    /// ([`Results::record`]).
    pub fields: bool,
}

impl StepResult {
    /// Captures the converged state from what the elements and the contact report (no
    /// kinematics here: [`crate::element::ElementOutput`]); the contact keeps the deepest
    /// penetration sampled between its points ([`crate::constraint::Contact::sampled_min_gap`]).
    pub fn capture(
        st: &mut Structure,
        load_factor: f64,
        newton: StepReport,
        u: &[f64],
        f_int: &[f64],
        f_ext: &[f64],
        restrained: &[usize],
    ) -> Self {
        let mut nodes: Vec<NodeResult> = u
            .chunks_exact(PER_NODE)
            .map(|d| NodeResult {
                u_a: d[UA],
                v_a: d[VA],
                theta_a: d[TA],
                u_b: d[UB],
                v_b: d[VB],
                theta_b: d[TB],
                slip: 0.0,
                gap: 0.0,
            })
            .collect();
        let (mut points, mut connectors, mut bubbles) = (Vec::new(), Vec::new(), Vec::new());
        let (mut fibers_a, mut fibers_b) = (FiberField::default(), FiberField::default());
        let (mut contact, mut max_penetration) = (Vec::new(), 0.0_f64);
        let n_el = st.elements.len();
        let transform = *st.transform();
        for (e, el) in st.elements.iter().enumerate() {
            let p = st.element_displacements(e, u);
            let out = el.output(&p);
            let g = el.geometry();
            let [i, j] = st.connectivity_of(e);
            // node i of every element, and node j of the last one
            for (xi, node) in [(0.0, i), (1.0, j)] {
                if xi == 0.0 || e + 1 == n_el {
                    let [.., slip, gap] = fields_at(&transform, g, &p, out.bubbles, xi);
                    (nodes[node].slip, nodes[node].gap) = (slip, gap);
                }
            }
            bubbles.push(out.bubbles);
            points.extend(out.points.into_iter().map(|state| PointResult { element: e, state }));
            for c in st.contact.points(e) {
                contact.push(ContactResult {
                    element: e,
                    x: g.x_start + c.xi * g.length,
                    gap: c.gap,
                    force: c.force(),
                    weight: c.weight,
                });
            }
            // no contact acts on an absent slab (construction stages): no penetration there
            if el.slab_present() {
                max_penetration = st.contact.points(e).iter().fold(max_penetration, |m, c| m.max(-c.gap));
                let sampled = st.contact.sampled_min_gap(e, &transform, g.length, &out.local);
                max_penetration = max_penetration.max(-sampled);
            }
            connectors.extend(
                out.connectors
                    .into_iter()
                    .map(|state| ConnectorResult { element: e, state }),
            );
            let [sa, sb] = out.sections;
            sa.iter().for_each(|s| fibers_a.push(s));
            sb.iter().for_each(|s| fibers_b.push(s));
        }
        let reactions = restrained.iter().map(|&d| f_int[d] - f_ext[d]).collect();
        Self {
            load_factor,
            bridge: false,
            snap_back: false,
            newton,
            nodes,
            points,
            reactions,
            connectors,
            contact,
            max_penetration,
            bubbles,
            fibers_a,
            fibers_b,
            stage: 0,
            time: None,
            fields: true,
        }
    }

    /// Drops the field tables not in `output` (all of them with `all`).
    fn drop_tables(&mut self, output: &Output, all: bool) {
        if all || !output.stores(FieldTable::Points) {
            self.points = Vec::new();
        }
        if all || !output.stores(FieldTable::Connectors) {
            self.connectors = Vec::new();
        }
        if all || !output.stores(FieldTable::Contact) {
            self.contact = Vec::new();
        }
        if all || !output.stores(FieldTable::Fibers) {
            (self.fibers_a, self.fibers_b) = (FiberField::default(), FiberField::default());
        }
        if all {
            self.fields = false;
        }
    }
}

/// A stage of the run: its name, its steps and why it ended.
#[derive(Debug, Clone, PartialEq)]
pub struct StageRecord {
    /// Name (a construction stage's, or "constant loads", "loading").
    pub name: String,
    /// Its steps (0-based indices into [`Results::steps`]).
    pub steps: std::ops::Range<usize>,
    /// Why it ended (its target, or why the run stopped there).
    pub ended: String,
}

/// The fibre layout of a section prototype (empty for an elastic section).
pub fn fiber_layout(s: &Section) -> Vec<FiberInfo> {
    match s {
        Section::Elastic(_) => Vec::new(),
        Section::Fiber(f) => f
            .fibers()
            .iter()
            .enumerate()
            .map(|(i, fb)| FiberInfo {
                y: fb.y,
                area: fb.area,
                concrete: f.is_concrete(i),
            })
            .collect(),
    }
}

impl FiberField {
    fn push(&mut self, s: &Section) {
        if let Section::Fiber(f) = s {
            let states = f.fiber_states();
            self.strain.extend(states.iter().map(|st| st.eps));
            self.stress.extend(states.iter().map(|st| st.sig));
            self.status.reserve(states.len());
            f.statuses(|_, st| self.status.push(st));
        }
    }
}

/// What can happen for the first time along the path (the kinds of [`Event`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum EventKind {
    /// A steel fibre of the steel layer yields.
    SteelYields,
    /// A reinforcement (non-concrete) fibre of the slab yields.
    ReinforcementYields,
    /// A concrete fibre cracks.
    ConcreteCracks,
    /// A concrete fibre crushes (past its strain at the peak stress).
    ConcreteCrushes,
    /// A connector yields in shear.
    ConnectorsYieldInShear,
    /// A connector yields in uplift.
    ConnectorsYieldInUplift,
    /// Connectors reach their ultimate slip and start to break ([`Status::Fractured`]): one
    /// event per stud row (discrete studs); with a smeared connection one event per step and
    /// contiguous zone of integration points that break at that step ([`Results::events`]).
    ConnectorsFracture,
}

impl EventKind {
    /// Every kind, in the order events are looked for at a step.
    pub const ALL: [Self; 7] = [
        Self::SteelYields,
        Self::ReinforcementYields,
        Self::ConcreteCracks,
        Self::ConcreteCrushes,
        Self::ConnectorsYieldInShear,
        Self::ConnectorsYieldInUplift,
        Self::ConnectorsFracture,
    ];

    /// Identifier (`steel_yields`, …).
    pub fn name(self) -> &'static str {
        match self {
            Self::SteelYields => "steel_yields",
            Self::ReinforcementYields => "reinforcement_yields",
            Self::ConcreteCracks => "concrete_cracks",
            Self::ConcreteCrushes => "concrete_crushes",
            Self::ConnectorsYieldInShear => "connectors_yield_in_shear",
            Self::ConnectorsYieldInUplift => "connectors_yield_in_uplift",
            Self::ConnectorsFracture => "connectors_fracture",
        }
    }

    /// Words for a report (`steel yields`, …).
    pub fn description(self) -> &'static str {
        match self {
            Self::SteelYields => "steel yields",
            Self::ReinforcementYields => "reinforcement yields",
            Self::ConcreteCracks => "concrete cracks",
            Self::ConcreteCrushes => "concrete crushes",
            Self::ConnectorsYieldInShear => "connectors yield in shear",
            Self::ConnectorsYieldInUplift => "connectors yield in uplift",
            Self::ConnectorsFracture => "connectors fracture",
        }
    }

    /// Where it happens: `steel` (layer a), `concrete` (layer b, reinforcement included) or
    /// `interface` (the connectors).
    pub fn layer(self) -> &'static str {
        match self {
            Self::SteelYields => "steel",
            Self::ReinforcementYields | Self::ConcreteCracks | Self::ConcreteCrushes => "concrete",
            Self::ConnectorsYieldInShear | Self::ConnectorsYieldInUplift | Self::ConnectorsFracture => "interface",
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
    /// What happened.
    pub kind: EventKind,
    /// Where [mm]: the governing point, the one of largest exceedance among the points where it
    /// happens at that step (the fibre of largest |strain| for yielding, of largest tensile
    /// strain for cracking, of largest compressive strain for crushing, the connector of largest
    /// |slip| for yielding in shear, |gap| in uplift, and for a fracture).
    pub x: f64,
    /// The largest slip in magnitude [mm] (with its sign) for a fracture; `None` for the other kinds.
    pub slip: Option<f64>,
    /// How many points it happens at, at that step: integration points (fibres; a point with
    /// several such fibres counts once, and the two Gauss–Lobatto points of neighbouring
    /// elements at one node count as two), connectors (stud rows, or the points of a smeared
    /// connection).
    pub count: Option<usize>,
    /// The first and last position of those points [mm] (`x_start = x_end = x` for one point).
    pub x_start: f64,
    /// See [`Self::x_start`].
    pub x_end: f64,
}

impl Event {
    /// A sentence: "steel yields at x = 2500 mm (largest strain; 3 points at x = 2375–2625 mm)",
    /// "connectors fracture at x = 150 mm (slip 6.020 mm)", "connectors fracture at x =
    /// 1950–2050 mm (12 points, largest slip 6.020 mm at x = 2000 mm)".
    pub fn what(&self) -> String {
        let n = self.count.unwrap_or(1);
        let spread = n > 1 && self.x_end - self.x_start >= 0.5;
        let span = format!("{:.0}–{:.0}", self.x_start, self.x_end);
        let what = self.kind.description();
        match self.slip {
            Some(s) if spread => {
                format!(
                    "{what} at x = {span} mm ({n} points, largest slip {s:.3} mm at x = {:.0} mm)",
                    self.x
                )
            }
            Some(s) => format!("{what} at x = {:.0} mm (slip {s:.3} mm)", self.x),
            None if spread => {
                let measure = match self.kind {
                    EventKind::ConnectorsYieldInShear => "slip",
                    EventKind::ConnectorsYieldInUplift => "gap",
                    _ => "strain",
                };
                format!(
                    "{what} at x = {:.0} mm (largest {measure}; {n} points at x = {span} mm)",
                    self.x
                )
            }
            None => format!("{what} at x = {:.0} mm", self.x),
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
    /// Fibre layout of the steel (same at every integration point).
    pub fibers_a: Vec<FiberInfo>,
    /// Fibre layout of the concrete layer.
    pub fibers_b: Vec<FiberInfo>,
    /// Integration points per element.
    pub points_per_element: usize,
    /// (element, x [mm]) of every integration point, element by element: the rows of
    /// [`StepResult::points`] and of the fibre tables, also when no step stores them.
    pub point_positions: Vec<(usize, f64)>,
    /// Whether the connection is smeared (a connector at every integration point) rather than
    /// discrete stud rows.
    pub smeared: bool,
    /// Notes, one sentence each: values derived from the input (e.g. stud strengths), the
    /// constant-load stage and the snap-back bridges of the path.
    pub notes: Vec<String>,
    /// Geometry of every element (length, position, h_a, h_b).
    pub geometry: Vec<ElementGeometry>,
    /// Element kinematics.
    pub transform: Transform,
    /// Steel reference axis to interface h_a and interface to slab reference axis h_b [mm].
    pub h: [f64; 2],
    /// Shear and uplift strengths of the connection [D_u, V_u] in the units of the connector
    /// outputs (per unit length [N/mm] when smeared, per stud [N] when discrete); `None` for a
    /// law without a strength (linear).
    pub connector_strength: [Option<f64>; 2],
    /// Values derived from the input (stud strengths), as records.
    pub derived: Vec<Derived>,
    /// The stages run, in order, each with its steps (a model without construction stages has
    /// "loading", after "constant loads" when it has constant loads).
    pub stages: Vec<StageRecord>,
    /// The model has construction stages (`stages` in the model file).
    pub staged: bool,
    /// Assemblies, factorisations and solves the run took, discarded attempts included (cut
    /// increments, Uzawa passes, the repetitions with refined contact).
    pub work: crate::solver::Work,
    /// What the run stores (`[output]`).
    pub output: Output,
    /// The events found so far ([`Self::events`]).
    pub(crate) events: Vec<Event>,
    /// The connectors broken so far (for the fracture events).
    pub(crate) broken: Vec<bool>,
    /// Whether each step keeps its tables for a reason that does not change (the stride, an
    /// event, the end of a stage).
    pub(crate) keep: Vec<bool>,
    /// The first step of the current stage.
    pub(crate) stage_start: usize,
    /// The step of the largest load factor of the current stage so far.
    pub(crate) peak: Option<usize>,
}

impl Results {
    /// Whether the connection is smeared: a connector at every integration point of every
    /// element (discrete studs sit only at their rows), as the model says.
    pub fn smeared_connection(&self) -> bool {
        self.smeared
    }

    /// First occurrences along the path: steel yielding, concrete cracking and crushing,
    /// reinforcement yielding, connectors yielding in shear or in uplift; with the step, the load
    /// factor, the governing point `x` (largest exceedance, [`Event::x`]) and the span
    /// `x_start`–`x_end` of the `count` points where it happens at that step. Then every
    /// connector fracture, at the step where the connector passes its ultimate slip, in the order
    /// of x within a step: with discrete studs one event per row, with its slip; with a smeared
    /// connection (a connector at every integration point, [`Results::smeared_connection`]) one
    /// event per contiguous zone of points that break at that step (no unbroken-before point
    /// between them), from `x_start` to `x_end`, with the number of points `count` and the slip
    /// of largest magnitude (at `x`).
    /// Found from every step's complete state as it is recorded ([`Self::record`]), whatever
    /// the tables the steps keep.
    pub fn events(&self) -> &[Event] {
        &self.events
    }

    /// Starts a stage: the step recorded last (the end of the stage before) keeps its tables,
    /// and the stride and the peak of `[output]` count from the next step.
    pub fn begin_stage(&mut self) {
        if let Some(last) = self.keep.last_mut() {
            *last = true;
        }
        self.stage_start = self.steps.len();
        self.peak = None;
    }

    /// Stores a converged step: finds its events, drops the tables `[output]` does not ask for,
    /// and settles which earlier steps keep theirs. A step keeps its tables when it is on the
    /// stride (`output.every` from the stage's first step), has an event, is the stage's peak
    /// (largest load factor, the first of equal ones) or is the last one recorded (the end of
    /// the stage, or of the run, so far).
    pub fn record(&mut self, mut step: StepResult) {
        let k = self.steps.len();
        let event = find_events(
            k,
            &step,
            (&self.fibers_a, &self.fibers_b),
            self.smeared,
            &mut self.broken,
            &mut self.events,
        );
        step.drop_tables(&self.output, false);
        let peak = match self.peak {
            Some(p) if self.steps[p].load_factor >= step.load_factor => p,
            _ => k,
        };
        let fixed = event || self.output.on_stride(k - self.stage_start);
        // the step before is no longer the last one, and the old peak may no longer be one
        for j in [k.checked_sub(1), self.peak].into_iter().flatten() {
            if j >= self.stage_start && j != peak && !self.keep[j] && self.steps[j].fields {
                self.steps[j].drop_tables(&self.output, true);
            }
        }
        self.peak = Some(peak);
        self.keep.push(fixed);
        self.steps.push(step);
    }

    /// The steps (0-based) that keep their field tables, in order.
    pub fn field_steps(&self) -> Vec<usize> {
        (0..self.steps.len()).filter(|&k| self.steps[k].fields).collect()
    }

    /// The fields [u_a, v_a, θ_a, u_b, v_b, θ_b, s, g] of converged step `step` at ξ ∈ [0, 1]
    /// of element `e` ([`element_fields`]).
    pub fn fields_at(&self, step: usize, e: usize, xi: f64) -> [f64; N_FIELDS] {
        let s = &self.steps[step];
        let [i, j] = self.elements[e];
        element_fields(
            &self.transform,
            &self.geometry[e],
            [&s.nodes[i], &s.nodes[j]],
            s.bubbles[e],
            xi,
        )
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

/// Where an event of `kind` is, among the points that have its status at one step: the
/// governing point (largest measure), the span of all of them and how many they are.
#[derive(Debug, Clone)]
struct Spot {
    /// The governing point [mm] and its measure.
    x: f64,
    measure: f64,
    /// The first and last position of the points with the status [mm].
    first: f64,
    last: f64,
    /// Which points (integration points, or connectors) have it: a point with several fibres of
    /// the status counts once.
    points: Vec<bool>,
}

impl Spot {
    fn new(n: usize) -> Self {
        Self {
            x: f64::NAN,
            measure: f64::NEG_INFINITY,
            first: f64::INFINITY,
            last: f64::NEG_INFINITY,
            points: vec![false; n],
        }
    }

    /// Adds point `index` at `x` with `measure`.
    fn add(&mut self, index: usize, x: f64, measure: f64) {
        if index >= self.points.len() {
            self.points.resize(index + 1, false);
        }
        self.points[index] = true;
        self.first = self.first.min(x);
        self.last = self.last.max(x);
        if measure > self.measure {
            self.x = x;
            self.measure = measure;
        }
    }

    fn count(&self) -> usize {
        self.points.iter().filter(|&&p| p).count()
    }
}

/// The events of step `k` (each kind's first occurrence, every fracture); true when there is one.
///
/// Where a first occurrence is: the **governing point**, the one of largest exceedance among
/// the points that have the status at that step — the fibre of largest |ε| for yielding steel
/// and reinforcement (for one material, the largest strain beyond the yield strain), of largest
/// tensile ε for cracking, largest compressive |ε| for crushing, the connector of largest |s|
/// (slip) for yielding in shear and largest |g| (gap) in uplift — plus the span from the first to
/// the last of those points and their number (`x_start`, `x_end`, `count`). A fracture event is
/// one stud row, or one contiguous smeared zone of newly broken points, with its largest slip.
fn find_events(
    k: usize,
    s: &StepResult,
    (layout_a, layout_b): (&[FiberInfo], &[FiberInfo]),
    smeared: bool,
    broken: &mut Vec<bool>,
    out: &mut Vec<Event>,
) -> bool {
    let before = out.len();
    let mut found: Vec<(EventKind, Spot)> = Vec::new();
    let mut note = |kind: EventKind, n: usize, index: usize, x: f64, measure: f64| {
        if out.iter().any(|e| e.kind == kind) {
            return;
        }
        let at = match found.iter().position(|(kd, _)| *kd == kind) {
            Some(at) => at,
            None => {
                found.push((kind, Spot::new(n)));
                found.len() - 1
            }
        };
        found[at].1.add(index, x, measure);
    };
    let n_points = s.points.len();
    for (field, info, layer) in [(&s.fibers_a, layout_a, 0), (&s.fibers_b, layout_b, 1)] {
        let nf = info.len().max(1);
        for (i, (st, &eps)) in field.status.iter().zip(&field.strain).enumerate() {
            let (point, fiber) = (i / nf, i % nf);
            let x = s.points.get(point).map_or(0.0, |p| p.state.x);
            let concrete = info[fiber].concrete;
            let kind = match (st, concrete, layer) {
                (Status::Yielded, false, 0) => (EventKind::SteelYields, eps.abs()),
                (Status::Yielded, false, _) => (EventKind::ReinforcementYields, eps.abs()),
                (Status::Cracked, true, _) => (EventKind::ConcreteCracks, eps),
                (Status::Crushed, true, _) => (EventKind::ConcreteCrushes, -eps),
                _ => continue,
            };
            note(kind.0, n_points, point, x, kind.1);
        }
    }
    let n_connectors = s.connectors.len();
    for (i, c) in s.connectors.iter().map(|c| &c.state).enumerate() {
        if c.shear_status == Status::Yielded {
            note(EventKind::ConnectorsYieldInShear, n_connectors, i, c.x, c.slip.abs());
        }
        if c.uplift_status == Status::Yielded {
            note(EventKind::ConnectorsYieldInUplift, n_connectors, i, c.x, c.gap.abs());
        }
    }
    // in the order of the kinds' first points along the mesh, as before
    for (kind, spot) in found {
        out.push(Event {
            step: k,
            load_factor: s.load_factor,
            kind,
            x: spot.x,
            slip: None,
            count: Some(spot.count()),
            x_start: spot.first,
            x_end: spot.last,
        });
    }
    broken.resize(s.connectors.len(), false);
    // connectors newly broken at this step, in the order of x (element by element)
    let mut fresh: Vec<usize> = Vec::new();
    for (i, (c, was)) in s.connectors.iter().map(|c| &c.state).zip(broken.iter_mut()).enumerate() {
        if c.shear_status == Status::Fractured && !*was {
            *was = true;
            fresh.push(i);
        }
    }
    let mut zones: Vec<Vec<usize>> = Vec::new();
    for i in fresh {
        match zones.last_mut() {
            Some(z) if smeared && z.last() == Some(&(i - 1)) => z.push(i),
            _ => zones.push(vec![i]),
        }
    }
    for z in zones {
        let states: Vec<_> = z.iter().map(|&i| &s.connectors[i].state).collect();
        let mut spot = Spot::new(s.connectors.len());
        for (&i, c) in z.iter().zip(&states) {
            spot.add(i, c.x, c.slip.abs());
        }
        let slip = states
            .iter()
            .map(|c| c.slip)
            .fold(0.0, |m: f64, v| if v.abs() > m.abs() { v } else { m });
        out.push(Event {
            step: k,
            load_factor: s.load_factor,
            kind: EventKind::ConnectorsFracture,
            x: spot.x,
            slip: Some(slip),
            count: Some(z.len()),
            x_start: spot.first,
            x_end: spot.last,
        });
    }
    out.len() > before
}
