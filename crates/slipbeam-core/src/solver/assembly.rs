//! The structure: elements on the beam line, the map from global DOFs to equations (supports
//! eliminated), and assembly of the internal force vector and the tangent stiffness.
//!
//! **Parallel evaluation, deterministic sums.** From [`PARALLEL_FROM`] elements on, the
//! elements are evaluated on rayon's thread pool (each into its own force and tangent buffers,
//! allocated once), and their contributions are then added into the global vector and matrix
//! by one thread, element by element in beam order: the same additions in the same order as
//! the serial loop, so the results are bit-identical whatever the number of threads
//! (`RAYON_NUM_THREADS`). Below that size the serial loop is used (the pool's overhead would
//! cost more than it saves), and also in a process forked after the pool started (a sweep
//! worker: [`process_pool`]).

use super::linear_system::{LinearError, LinearSystem};
use crate::constraint::Contact;
use crate::element::quadrature::Quadrature;
use crate::element::shape::{TA, TB, UA, UB, VA, VB};
use crate::element::{
    ConnectorPoint, Element, ElementError, ElementGeometry, Mat12, Transform, TwoLayerElement, Vec12,
};
use crate::model::connection::Layout;
use crate::model::dofs::PER_NODE;
use crate::model::Model;
use rayon::prelude::*;
use std::sync::Arc;

/// Elements from which an assembly evaluates them in parallel (measured, docs/performance.md:
/// on the 2-core machine the pool pays from about this size).
pub const PARALLEL_FROM: usize = 64;

/// Marks a restrained DOF in the equation map.
const FIXED: usize = usize::MAX;

/// Elements, the constraints on them, equation numbering and the global system.
pub struct Structure {
    /// Elements in beam order.
    pub elements: Vec<Element>,
    /// Non-penetration of the layers (no points without contact).
    pub contact: Contact,
    pub(super) connectivity: Vec<[usize; 2]>,
    pub(super) node_x: Vec<f64>,
    pub(super) eq: Vec<usize>,
    transform: Transform,
    moment_weight: f64,
    /// Distance between the layers' reference axes, h_a + h_b [mm].
    d: f64,
    /// Position tolerance [mm].
    tol: f64,
    /// The tangent on the free DOFs.
    pub system: LinearSystem,
    /// Work done so far (the systems of earlier stages included).
    work: Work,
    /// Force and tangent of every element in the last parallel assembly (empty below
    /// [`PARALLEL_FROM`] elements).
    evaluated: Vec<(Vec12, Mat12)>,
}

/// How much work the solution has taken: every assembly of the structure, every factorisation
/// of its tangent and every solve with one, discarded attempts (cut increments, Uzawa passes)
/// included.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Work {
    /// Evaluations of every element (internal forces, and tangent when asked).
    pub assemblies: usize,
    /// Numeric factorisations of the tangent.
    pub factorisations: usize,
    /// Solves with a factorisation (one right-hand side each).
    pub solves: usize,
}

impl Work {
    /// The sum of two counts.
    pub fn plus(self, other: Self) -> Self {
        Self {
            assemblies: self.assemblies + other.assemblies,
            factorisations: self.factorisations + other.factorisations,
            solves: self.solves + other.solves,
        }
    }
}

/// An element failed during state determination.
#[derive(Debug, Clone, PartialEq)]
pub struct ElementFailure {
    /// Element index.
    pub element: usize,
    /// What failed.
    pub error: ElementError,
}

impl Structure {
    /// Builds the elements of `model` with the given kinematics.
    pub fn new(model: &Model, transform: Transform) -> Result<Self, LinearError> {
        let quad = Arc::new(model.quadrature.clone());
        let geoms = model.element_geometry();
        let elements = geoms
            .iter()
            .enumerate()
            .map(|(e, geom)| {
                Element::TwoLayer(TwoLayerElement::new(
                    *geom,
                    model.axial,
                    transform,
                    quad.clone(),
                    &model.section_a,
                    &model.section_b,
                    connector_points(model, e, geom, &quad),
                ))
            })
            .collect();
        let contact = Contact::new(model.contact, &geoms, &quad);
        let connectivity = model.mesh.elements.clone();
        let (eq, system) = numbering(model.n_dofs(), &model.restrained, &connectivity)?;
        let mean_length = model.length() / connectivity.len().max(1) as f64;
        Ok(Self {
            elements,
            contact,
            connectivity,
            node_x: model.mesh.nodes.clone(),
            eq,
            transform,
            moment_weight: 1.0 / mean_length,
            d: model.h_a + model.h_b,
            tol: crate::check::tol(model.length()),
            system,
            work: Work::default(),
            evaluated: Vec::new(),
        })
    }

    /// Restrains exactly the global DOFs `restrained` (a construction stage adds or removes
    /// supports): renumbers the equations and rebuilds the system's pattern. A restrained DOF
    /// keeps the value it has.
    pub fn restrain(&mut self, restrained: &[usize]) -> Result<(), LinearError> {
        let done = self.system.work();
        (self.eq, self.system) = numbering(self.eq.len(), restrained, &self.connectivity)?;
        self.work.factorisations += done.factorisations;
        self.work.solves += done.solves;
        Ok(())
    }

    /// Assemblies, factorisations and solves so far.
    pub fn work(&self) -> Work {
        let system = self.system.work();
        Work {
            assemblies: self.work.assemblies,
            factorisations: self.work.factorisations + system.factorisations,
            solves: self.work.solves + system.solves,
        }
    }

    /// Takes the slab away from every element (before the stage that joins it).
    pub fn remove_slab(&mut self) {
        self.elements.iter_mut().for_each(Element::remove_slab);
    }

    /// Puts the slab's nodes on the steel, joined without slip or gap ([`crate::element::join`]),
    /// at the global displacements `u`: where an absent slab is drawn, and where it is joined.
    pub fn place_slab(&self, u: &mut [f64]) {
        for node in u.chunks_exact_mut(PER_NODE) {
            let [ub, vb, tb] = crate::element::join(&self.transform, self.d, [node[UA], node[VA], node[TA]]);
            (node[UB], node[VB], node[TB]) = (ub, vb, tb);
        }
    }

    /// Joins the slab stress-free on the deflected steel: places it there ([`Self::place_slab`])
    /// and makes that configuration the slab's stress-free one in every element.
    pub fn join_slab(&mut self, u: &mut [f64]) {
        self.place_slab(u);
        for e in 0..self.elements.len() {
            let p = self.element_displacements(e, u);
            self.elements[e].join_slab(&p);
        }
    }

    /// Sets the stress-free strains [[ε₀, κ₀] of the steel, of the slab's concrete, of the whole
    /// slab] [–, 1/mm] of every element (they enter at the next assembly).
    pub fn set_imposed(&mut self, imposed: [[f64; 2]; 3]) {
        self.elements.iter_mut().for_each(|el| el.set_imposed(imposed));
    }

    /// Sets the time step (age t of the committed state, Δt) [days] of every element (it enters
    /// at the next assembly).
    pub fn set_increment(&mut self, increment: crate::material::Increment) {
        self.elements.iter_mut().for_each(|el| el.set_increment(increment));
    }

    /// Takes away the connectors in the zone [from, to] [mm].
    pub fn remove_connectors(&mut self, zone: (f64, f64)) {
        let tol = self.tol;
        self.elements.iter_mut().for_each(|el| el.remove_connectors(zone, tol));
    }

    /// Joins the connectors in the zone [from, to] [mm] force-free at the displacements `u`.
    pub fn join_connectors(&mut self, u: &[f64], zone: (f64, f64)) {
        for e in 0..self.elements.len() {
            let p = self.element_displacements(e, u);
            self.elements[e].join_connectors(&p, zone, self.tol);
        }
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
        self.work.assemblies += 1;
        f_int.iter_mut().for_each(|v| *v = 0.0);
        if tangent {
            self.system.values.iter_mut().for_each(|v| *v = 0.0);
        }
        if self.elements.len() >= PARALLEL_FROM {
            // inside a pool (a caller's `install`) the elements use it; else the process's own
            if rayon::current_thread_index().is_some() {
                if rayon::current_num_threads() > 1 {
                    return self.assemble_parallel(u, f_int, tangent);
                }
            } else if let Some(pool) = process_pool().filter(|p| p.current_num_threads() > 1) {
                return pool.install(|| self.assemble_parallel(u, f_int, tangent));
            }
        }
        let mut slot = 0;
        let (mut fe, mut ke): (Vec12, Mat12) = ([0.0; 12], [[0.0; 12]; 12]);
        for e in 0..self.elements.len() {
            let dofs = element_dofs(self.connectivity[e]);
            evaluate(
                &mut self.elements[e],
                self.contact.of_element(e),
                u,
                &dofs,
                &mut fe,
                &mut ke,
            )
            .map_err(|error| ElementFailure { element: e, error })?;
            add_element(
                &dofs,
                &self.eq,
                (&fe, &ke),
                f_int,
                tangent.then_some(&mut self.system.values),
                &mut slot,
            );
        }
        Ok(())
    }

    /// [`Self::assemble`] with the elements evaluated in parallel, then added in beam order.
    fn assemble_parallel(&mut self, u: &[f64], f_int: &mut [f64], tangent: bool) -> Result<(), ElementFailure> {
        let n = self.elements.len();
        self.evaluated.resize(n, ([0.0; 12], [[0.0; 12]; 12]));
        let connectivity = &self.connectivity;
        let failures: Vec<Option<ElementFailure>> = self
            .elements
            .par_iter_mut()
            .zip(self.contact.per_element_mut().par_iter_mut())
            .zip(self.evaluated.par_iter_mut())
            .enumerate()
            .with_min_len(8)
            .map(|(e, ((el, contact), (fe, ke)))| {
                let dofs = element_dofs(connectivity[e]);
                evaluate(el, contact, u, &dofs, fe, ke)
                    .err()
                    .map(|error| ElementFailure { element: e, error })
            })
            .collect();
        // the first failing element in beam order, whatever the thread that met it
        if let Some(failure) = failures.into_iter().flatten().next() {
            return Err(failure);
        }
        let mut slot = 0;
        for (e, (fe, ke)) in self.evaluated.iter().enumerate() {
            let dofs = element_dofs(self.connectivity[e]);
            add_element(
                &dofs,
                &self.eq,
                (fe, ke),
                f_int,
                tangent.then_some(&mut self.system.values),
                &mut slot,
            );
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

    /// Global DOFs of element `e`.
    pub fn dofs_of(&self, e: usize) -> [usize; 12] {
        element_dofs(self.connectivity[e])
    }

    /// Nodes [i, j] of element `e`.
    pub fn connectivity_of(&self, e: usize) -> [usize; 2] {
        self.connectivity[e]
    }

    /// The kinematics of the elements.
    pub fn transform(&self) -> &Transform {
        &self.transform
    }

    /// The displacements of element `e` taken from the global ones.
    pub fn element_displacements(&self, e: usize, u: &[f64]) -> Vec12 {
        let dofs = self.dofs_of(e);
        std::array::from_fn(|k| u[dofs[k]])
    }

    /// Commits the trial state of every element and constraint.
    pub fn commit(&mut self) {
        self.elements.iter_mut().for_each(Element::commit);
        self.contact.commit();
    }

    /// Freezes or frees the contact status of every point.
    pub fn freeze_contact(&mut self, freeze: bool) {
        self.contact.freeze(freeze);
    }

    /// Uzawa update of every multiplier, then back to the committed material states.
    pub fn uzawa_update(&mut self) {
        self.contact.uzawa_update();
        self.elements.iter_mut().for_each(Element::revert);
    }

    /// Reverts every element and constraint to its committed state.
    pub fn revert(&mut self) {
        self.contact.revert();
        self.elements.iter_mut().for_each(Element::revert);
    }

    /// The energy the structure gives back when it unloads from its trial state to zero stress,
    /// Ψ [N·mm]: every element's [`Element::stored_energy`] (fibres, sections, connectors; the
    /// contact stores none).
    pub fn stored_energy(&self) -> f64 {
        self.elements.iter().map(Element::stored_energy).sum()
    }
}

/// The thread pool of the element evaluations (`RAYON_NUM_THREADS` threads, else one per core),
/// started on first use; `None` in a process forked after it started (its threads are not
/// there: a forked sweep worker), or if it cannot be started. Not rayon's global pool, which a
/// fork would leave unusable with no way to tell.
fn process_pool() -> Option<&'static rayon::ThreadPool> {
    static POOL: std::sync::OnceLock<(u32, Option<rayon::ThreadPool>)> = std::sync::OnceLock::new();
    let (pid, pool) = POOL.get_or_init(|| (std::process::id(), rayon::ThreadPoolBuilder::new().build().ok()));
    if *pid == std::process::id() {
        pool.as_ref()
    } else {
        None
    }
}

/// Evaluates element `el` with global DOFs `dofs` at the global displacements `u` into its
/// force `fe` and tangent `ke`; the contact `contact` acts between present layers only.
fn evaluate(
    el: &mut Element,
    contact: &mut crate::constraint::ElementContact,
    u: &[f64],
    dofs: &[usize; 12],
    fe: &mut Vec12,
    ke: &mut Mat12,
) -> Result<(), ElementError> {
    let p: Vec12 = std::array::from_fn(|k| u[dofs[k]]);
    if el.slab_present() {
        el.evaluate(&p, contact, fe, ke)
    } else {
        el.evaluate(&p, &mut (), fe, ke)
    }
}

/// Adds an element's force `fe` into `f_int` and, with `values`, its tangent `ke` into the
/// free-DOF values from position `slot` on (the assembly order of [`numbering`]'s pattern).
fn add_element(
    dofs: &[usize; 12],
    eq: &[usize],
    (fe, ke): (&Vec12, &Mat12),
    f_int: &mut [f64],
    values: Option<&mut Vec<f64>>,
    slot: &mut usize,
) {
    for (r, &dr) in dofs.iter().enumerate() {
        f_int[dr] += fe[r];
    }
    let Some(values) = values else { return };
    for (r, &dr) in dofs.iter().enumerate() {
        if eq[dr] == FIXED {
            continue;
        }
        for (c, &dc) in dofs.iter().enumerate() {
            if eq[dc] != FIXED {
                values[*slot] += ke[r][c];
                *slot += 1;
            }
        }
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
            .map(|(&xi, &w)| ConnectorPoint::new(xi, w * g.length, c.clone()))
            .collect(),
        Layout::Discrete { rows, connector } => {
            let last = e + 1 == model.mesh.elements.len();
            let (x0, x1) = (g.x_start, g.x_start + g.length);
            rows.iter()
                .filter(|(x, _)| *x >= x0 && (*x < x1 || (last && *x <= x1)))
                .map(|&(x, n)| ConnectorPoint::new(((x - x0) / g.length).clamp(0.0, 1.0), n, connector.clone()))
                .collect()
        }
    }
}

/// The equation of every global DOF (`FIXED` for the `restrained` ones) and the system on the
/// free ones, with the pattern of the elements `connectivity`.
fn numbering(
    n: usize,
    restrained: &[usize],
    connectivity: &[[usize; 2]],
) -> Result<(Vec<usize>, LinearSystem), LinearError> {
    let mut eq = vec![0; n];
    for &r in restrained {
        eq[r] = FIXED;
    }
    let mut neq = 0;
    for e in eq.iter_mut().filter(|e| **e != FIXED) {
        *e = neq;
        neq += 1;
    }
    let mut entries = Vec::new();
    for &c in connectivity {
        let dofs = element_dofs(c);
        for &r in &dofs {
            for &col in &dofs {
                if eq[r] != FIXED && eq[col] != FIXED {
                    entries.push((eq[r], eq[col]));
                }
            }
        }
    }
    Ok((eq, LinearSystem::new(neq, &entries)?))
}

fn element_dofs([i, j]: [usize; 2]) -> [usize; 12] {
    let mut d = [0; 12];
    for k in 0..PER_NODE {
        d[k] = PER_NODE * i + k;
        d[PER_NODE + k] = PER_NODE * j + k;
    }
    d
}
