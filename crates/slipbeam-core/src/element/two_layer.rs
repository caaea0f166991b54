//! The two-layer element in its local frame (theory.md §1): for local displacements q,
//!
//! f_l = ∫₀ᴸ Bᵀ Σ dx,   K_l = ∫₀ᴸ Bᵀ k B dx,   k = blockdiag(k_a, k_b, C_c),
//!
//! with Σ = [N_a, M_a, N_b, M_b, D, V] from the section of each layer at each integration point
//! and from the connectors at their own points: the integration points for a smeared connection
//! (weight w·L), the stud rows inside the element for discrete studs (weight = studs per row,
//! the integral becoming Σ_rows n Bᵀ[D, V]). With quadratic axial interpolation the two bubble DOFs are solved inside
//! the element (inner Newton to ‖r_i‖ ≤ 1e-13·‖f‖) and condensed out, so the element always
//! presents 12 nodal DOFs to the assembly.

use super::condense::{bubble_correction, condense_bubbles};
use super::quadrature::Quadrature;
use super::shape::{fill_b, BMatrix, ALL, BUBBLE_A, BUBBLE_B, NODAL, STRAINS};
use super::AxialInterpolation;
use super::{ConnectorOutput, ElementOutput, InterfaceTerms, Mat12, Transform, Vec12};
use crate::connector::Connector;
use crate::material::crack_band::band_length;
use crate::section::Section;
use std::sync::Arc;

/// Maximum inner iterations of the bubble condensation.
const MAX_INNER: usize = 20;
/// Relative tolerance of the internal (bubble) residual.
const INNER_TOL: f64 = 1e-13;

/// Geometry of one element.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct ElementGeometry {
    /// Initial length L [mm].
    pub length: f64,
    /// Global x of node i [mm].
    pub x_start: f64,
    /// Steel reference axis to interface [mm].
    pub h_a: f64,
    /// Interface to slab reference axis [mm].
    pub h_b: f64,
}

/// Generalised strains and stresses at one integration point.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct PointState {
    /// Global position [mm].
    pub x: f64,
    /// [ε_a, κ_a (1/mm), ε_b, κ_b (1/mm), s (mm), g (mm)]: the slab's strains counted from the
    /// configuration it was joined in (zero while it is absent), slip and gap from the layers'
    /// displacements.
    pub strain: [f64; STRAINS],
    /// [N_a (N), M_a (N·mm), N_b (N), M_b (N·mm), D (N/mm), V (N/mm)].
    pub force: [f64; STRAINS],
}

/// Element failure during state determination.
#[derive(Debug, Clone, Copy, PartialEq, Eq, thiserror::Error, serde::Serialize, serde::Deserialize)]
pub enum ElementError {
    /// The bubble stiffness K_ii is singular.
    #[error("the internal axial stiffness (bubble DOFs of the locking-free element) is not finite")]
    SingularBubble,
    /// The bubble inner iteration did not converge.
    #[error(
        "the internal axial DOF (bubble) of the {layer} layer did not converge: that layer is losing its axial \
         stiffness there"
    )]
    BubbleNotConverged {
        /// "steel" or "concrete": the layer with the larger internal residual.
        layer: &'static str,
    },
}

/// A connector inside an element.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct ConnectorPoint {
    /// Position ξ ∈ [0, 1].
    pub xi: f64,
    /// Integration weight: w·L [mm] (smeared) or the number of studs (discrete).
    pub weight: f64,
    /// The connector with its history.
    pub connector: Connector,
    /// Present (joined) in the current stage; an absent connector carries nothing.
    pub present: bool,
    /// [s, g] [mm] when it was joined (zero unless joined in a construction stage): the connector
    /// sees the slip and gap measured from there.
    pub joined_at: [f64; 2],
}

impl ConnectorPoint {
    /// A connector present from the start.
    pub fn new(xi: f64, weight: f64, connector: Connector) -> Self {
        Self {
            xi,
            weight,
            connector,
            present: true,
            joined_at: [0.0; 2],
        }
    }
}

/// Two-layer element with its integration-point states.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct TwoLayerElement {
    geom: ElementGeometry,
    axial: AxialInterpolation,
    transform: Transform,
    quad: Arc<Quadrature>,
    sections_a: Vec<Section>,
    sections_b: Vec<Section>,
    connectors: Vec<ConnectorPoint>,
    /// The slab is present (joined) in the current stage.
    slab: bool,
    /// [ε_b, κ_b] of the slab at each integration point when it was joined (zero unless joined
    /// in a construction stage): the slab is stress-free there.
    slab_joined_at: Vec<[f64; 2]>,
    /// Stress-free strains [[ε₀, κ₀] of the steel, of the slab's concrete, of the whole slab]
    /// [–, 1/mm], uniform along the element (shrinkage, temperature: [`crate::section::Imposed`]).
    imposed: [[f64; 2]; 3],
    /// The time step the trial states belong to (age of the committed state, Δt) [days].
    increment: crate::material::Increment,
    bubble: [f64; 2],
    bubble_committed: [f64; 2],
    b: BMatrix,
}

impl TwoLayerElement {
    /// New element; the section prototypes are copied to every integration point, sized for the
    /// crack band of the element ([`band_length`] = L; [`Section::at_length`]: regularised
    /// concrete).
    pub fn new(
        geom: ElementGeometry,
        axial: AxialInterpolation,
        transform: Transform,
        quad: Arc<Quadrature>,
        section_a: &Section,
        section_b: &Section,
        connectors: Vec<ConnectorPoint>,
    ) -> Self {
        let at = |s: &Section| vec![s.at_length(band_length(geom.length)); quad.weight.len()];
        let (sections_a, sections_b) = (at(section_a), at(section_b));
        let points = quad.weight.len();
        Self {
            geom,
            axial,
            transform,
            quad,
            sections_a,
            sections_b,
            connectors,
            slab: true,
            slab_joined_at: vec![[0.0; 2]; points],
            imposed: [[0.0; 2]; 3],
            increment: crate::material::Increment::STATIC,
            bubble: [0.0; 2],
            bubble_committed: [0.0; 2],
            b: [[0.0; ALL]; STRAINS],
        }
    }

    /// Local displacements (with the current bubble DOFs for quadratic axial interpolation).
    fn local_q(&self, p: &Vec12) -> [f64; ALL] {
        let mut q = [0.0; ALL];
        q[..NODAL].copy_from_slice(self.transform.frame(self.geom.length, p).local());
        if self.axial == AxialInterpolation::Quadratic {
            q[12] = self.bubble[0];
            q[13] = self.bubble[1];
        }
        q
    }

    /// Geometry.
    pub fn geometry(&self) -> &ElementGeometry {
        &self.geom
    }

    /// Whether the slab is present (joined).
    pub fn slab_present(&self) -> bool {
        self.slab
    }

    /// Takes the slab away (before a construction stage joins it): it carries nothing and its
    /// bubble DOF is held at zero.
    pub fn remove_slab(&mut self) {
        self.slab = false;
        self.bubble[1] = 0.0;
        self.bubble_committed[1] = 0.0;
    }

    /// Joins the slab stress-free at the element's global displacements `p` (its sections
    /// measure their strains from those of `p` from now on).
    pub fn join_slab(&mut self, p: &Vec12) {
        let q = self.local_q(p);
        let g = self.geom;
        for ip in 0..self.quad.len() {
            fill_b(&mut self.b, self.quad.xi[ip], g.length, g.h_a, g.h_b);
            let e = strains(&self.b, &q, ALL);
            self.slab_joined_at[ip] = [e[2], e[3]];
        }
        self.slab = true;
    }

    /// Sets the stress-free strains [[ε₀, κ₀] of the steel, of the slab] [–, 1/mm] (the slab's
    /// add to those of its joining).
    pub fn set_imposed(&mut self, imposed: [[f64; 2]; 3]) {
        self.imposed = imposed;
    }

    /// Sets the time step of the next trial states (it enters at the next assembly).
    pub fn set_increment(&mut self, increment: crate::material::Increment) {
        self.increment = increment;
    }

    /// Whether the connector at ξ lies in [from, to] [mm] (within `tol`).
    fn in_zone(&self, xi: f64, (from, to): (f64, f64), tol: f64) -> bool {
        let x = self.geom.x_start + xi * self.geom.length;
        x >= from - tol && x <= to + tol
    }

    /// Takes away the connectors in the zone [from, to] [mm] (positions within `tol`).
    pub fn remove_connectors(&mut self, zone: (f64, f64), tol: f64) {
        for k in 0..self.connectors.len() {
            if self.in_zone(self.connectors[k].xi, zone, tol) {
                self.connectors[k].present = false;
            }
        }
    }

    /// Joins the absent connectors in the zone [from, to] [mm] at the element's global
    /// displacements `p`, force-free at their slip and gap there.
    pub fn join_connectors(&mut self, p: &Vec12, zone: (f64, f64), tol: f64) {
        let q = self.local_q(p);
        let g = self.geom;
        for k in 0..self.connectors.len() {
            let xi = self.connectors[k].xi;
            if self.connectors[k].present || !self.in_zone(xi, zone, tol) {
                continue;
            }
            fill_b(&mut self.b, xi, g.length, g.h_a, g.h_b);
            let e = strains(&self.b, &q, ALL);
            let cp = &mut self.connectors[k];
            (cp.present, cp.joined_at) = (true, [e[4], e[5]]);
        }
    }

    /// Global internal force and tangent for global element displacements `p`. Updates the
    /// trial state of every point (and the bubble DOFs).
    pub fn evaluate(&mut self, p: &Vec12, f: &mut Vec12, k: &mut Mat12) -> Result<(), ElementError> {
        self.evaluate_with(p, &mut (), f, k)
    }

    /// As [`Self::evaluate`], with the interface terms of a constraint added inside the
    /// element's local problem (so that they enter the bubble condensation).
    pub fn evaluate_with<T: InterfaceTerms + ?Sized>(
        &mut self,
        p: &Vec12,
        terms: &mut T,
        f: &mut Vec12,
        k: &mut Mat12,
    ) -> Result<(), ElementError> {
        let frame = self.transform.frame(self.geom.length, p);
        let mut q = [0.0; ALL];
        q[..NODAL].copy_from_slice(frame.local());
        let mut f14 = [0.0; ALL];
        let mut k14 = [[0.0; ALL]; ALL];
        match self.axial {
            AxialInterpolation::Linear => {
                self.integrate(terms, &q, &mut f14, &mut k14, false);
                for r in 0..NODAL {
                    f[r] = f14[r];
                    k[r].copy_from_slice(&k14[r][..NODAL]);
                }
            }
            AxialInterpolation::Quadratic => {
                self.solve_bubbles(terms, &mut q, &mut f14, &mut k14)?;
                condense_bubbles(&f14, &k14, f, k).ok_or(ElementError::SingularBubble)?;
            }
        }
        frame.to_global(f, k);
        Ok(())
    }

    /// Inner Newton on the bubble DOFs, starting from the current trial values, with
    /// backtracking (the step is halved while it does not reduce the internal residual: the
    /// internal problem is non-smooth with yielding, cracking and softening fibres).
    fn solve_bubbles<T: InterfaceTerms + ?Sized>(
        &mut self,
        terms: &mut T,
        q: &mut [f64; ALL],
        f14: &mut [f64; ALL],
        k14: &mut [[f64; ALL]; ALL],
    ) -> Result<(), ElementError> {
        let eval = |el: &mut Self, terms: &mut T, q: &mut [f64; ALL], f: &mut [f64; ALL], k: &mut [[f64; ALL]; ALL]| {
            q[12] = el.bubble[0];
            q[13] = el.bubble[1];
            el.integrate(terms, q, f, k, true);
            let scale = f.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
            (f[12].abs().max(f[13].abs()), scale)
        };
        let (mut res, mut scale) = eval(self, terms, q, f14, k14);
        for _ in 0..MAX_INNER {
            if res <= INNER_TOL * scale {
                return Ok(());
            }
            let d = bubble_correction(f14, k14).ok_or(ElementError::SingularBubble)?;
            let start = self.bubble;
            let mut step = 1.0;
            loop {
                self.bubble = [start[0] + step * d[0], start[1] + step * d[1]];
                let (r, sc) = eval(self, terms, q, f14, k14);
                if r < res || step < 1e-3 {
                    (res, scale) = (r, sc);
                    break;
                }
                step *= 0.5;
            }
        }
        if res <= 1e-9 * scale {
            // converged to well below what the global Newton can see (f_c is corrected by
            // −K_ei K_ii⁻¹ r_i to first order)
            return Ok(());
        }
        let layer = if f14[12].abs() >= f14[13].abs() {
            "steel"
        } else {
            "concrete"
        };
        Err(ElementError::BubbleNotConverged { layer })
    }

    /// Σ over the points of w Bᵀ Σ and w Bᵀ k B (14 DOFs; bubble columns zero if unused):
    /// sections (rows ε_a … κ_b) at the integration points, connectors (rows s, g) at theirs;
    /// then the interface terms of a constraint (`terms`).
    fn integrate<T: InterfaceTerms + ?Sized>(
        &mut self,
        terms: &mut T,
        q: &[f64; ALL],
        f: &mut [f64; ALL],
        k: &mut [[f64; ALL]; ALL],
        bubbles: bool,
    ) {
        *f = [0.0; ALL];
        *k = [[0.0; ALL]; ALL];
        let g = self.geom;
        let ncol = if bubbles { ALL } else { NODAL };
        for ip in 0..self.quad.len() {
            fill_b(&mut self.b, self.quad.xi[ip], g.length, g.h_a, g.h_b);
            let e = strains(&self.b, q, ncol);
            let [[eps_a, kappa_a], [eps_b, kappa_b], [eps_t, kappa_t]] = self.imposed;
            self.sections_a[ip].set_trial(
                [e[0], e[1]],
                &crate::section::Imposed {
                    eps: eps_a,
                    kappa: kappa_a,
                    concrete: [0.0; 2],
                },
                &self.increment,
            );
            let w = self.quad.weight[ip] * g.length;
            let b = &self.b;
            add_block(
                b,
                0,
                self.sections_a[ip].force(),
                self.sections_a[ip].tangent(),
                w,
                ncol,
                f,
                k,
            );
            if !self.slab {
                continue;
            }
            let [eps0, kappa0] = self.slab_joined_at[ip];
            self.sections_b[ip].set_trial(
                [e[2], e[3]],
                &crate::section::Imposed {
                    // joined stress-free and a temperature: every fibre; shrinkage: the concrete's
                    eps: eps0 + eps_t,
                    kappa: kappa0 + kappa_t,
                    concrete: [eps_b, kappa_b],
                },
                &self.increment,
            );
            add_block(
                b,
                2,
                self.sections_b[ip].force(),
                self.sections_b[ip].tangent(),
                w,
                ncol,
                f,
                k,
            );
        }
        if !self.slab && bubbles {
            // an absent slab's bubble DOF is held at zero by a spring as stiff as the steel's
            let kb = if k[BUBBLE_A][BUBBLE_A] > 0.0 {
                k[BUBBLE_A][BUBBLE_A]
            } else {
                1.0
            };
            k[BUBBLE_B][BUBBLE_B] = kb;
            f[BUBBLE_B] = kb * q[BUBBLE_B];
        }
        for cp in self.connectors.iter_mut().filter(|cp| cp.present) {
            fill_b(&mut self.b, cp.xi, g.length, g.h_a, g.h_b);
            let e = strains(&self.b, q, ncol);
            cp.connector
                .set_trial(e[4] - cp.joined_at[0], e[5] - cp.joined_at[1], &self.increment);
            add_block(
                &self.b,
                4,
                cp.connector.force(),
                cp.connector.tangent(),
                cp.weight,
                ncol,
                f,
                k,
            );
        }
        terms.add(&self.transform, g.length, q, ncol, f, k);
    }

    /// The energy the element gives back when it unloads from its trial state to zero stress
    /// [N·mm]: Σ_points w L (ψ_a + ψ_b) of the sections plus Σ weight ψ of the connectors
    /// ([`Section::stored_energy`], [`Connector::stored_energy`]).
    pub fn stored_energy(&self) -> f64 {
        let l = self.geom.length;
        let sections: f64 = (0..self.quad.len())
            .map(|ip| {
                self.quad.weight[ip] * l * (self.sections_a[ip].stored_energy() + self.sections_b[ip].stored_energy())
            })
            .sum();
        let connectors: f64 = self
            .connectors
            .iter()
            .map(|cp| cp.weight * cp.connector.stored_energy())
            .sum();
        sections + connectors
    }

    /// Connector points (position, weight, state).
    pub fn connectors(&self) -> &[ConnectorPoint] {
        &self.connectors
    }

    /// Position ξ ∈ [0, 1] of integration point `i`.
    pub fn point_xi(&self, i: usize) -> f64 {
        self.quad.xi[i]
    }

    /// Sections of the steel and the concrete at the integration points.
    pub fn sections(&self) -> (&[Section], &[Section]) {
        (&self.sections_a, &self.sections_b)
    }

    /// Connector force at integration point `ip` per unit length: the smeared connector there, or
    /// zero for discrete studs (their forces are reported per stud row).
    fn connector_force_at(&self, ip: usize) -> [f64; 2] {
        match self.connectors.get(ip) {
            Some(cp) if self.connectors.len() == self.quad.len() && cp.xi == self.quad.xi[ip] => cp.connector.force(),
            _ => [0.0; 2],
        }
    }

    /// Strains and stresses at every integration point for the (converged) displacements `p`.
    /// Uses the trial state set by the last [`Self::evaluate`] at `p`.
    pub fn point_states(&self, p: &Vec12) -> Vec<PointState> {
        let q = self.local_q(p);
        let g = self.geom;
        let mut b = [[0.0; ALL]; STRAINS];
        (0..self.quad.len())
            .map(|ip| {
                let xi = self.quad.xi[ip];
                fill_b(&mut b, xi, g.length, g.h_a, g.h_b);
                let mut strain = [0.0; STRAINS];
                for (er, row) in strain.iter_mut().zip(&b) {
                    *er = row.iter().zip(&q).map(|(a, b)| a * b).sum();
                }
                // the slab's strains count from where it was joined (none while it is absent)
                let [eps0, kappa0] = if self.slab {
                    self.slab_joined_at[ip]
                } else {
                    [strain[2], strain[3]]
                };
                (strain[2], strain[3]) = (strain[2] - eps0, strain[3] - kappa0);
                let (fa, fb) = (self.sections_a[ip].force(), self.sections_b[ip].force());
                let fc = self.connector_force_at(ip);
                PointState {
                    x: g.x_start + xi * g.length,
                    strain,
                    force: [fa[0], fa[1], fb[0], fb[1], fc[0], fc[1]],
                }
            })
            .collect()
    }

    /// What the element reports at the converged displacements `p` (using the trial state of
    /// the last [`Self::evaluate`] at `p`): its local displacements with the bubbles, the point
    /// states, its connectors and its sections. The fields between the nodes (slip and gap at
    /// the nodes too) come from [`super::fields::fields_at`].
    pub fn output(&self, p: &Vec12) -> ElementOutput<'_> {
        ElementOutput {
            local: self.local_q(p),
            bubbles: self.bubble,
            points: self.point_states(p),
            connectors: self
                .connectors
                .iter()
                .map(|cp| {
                    let c = &cp.connector;
                    let (slip, gap) = c.strains();
                    let [shear, normal] = c.force();
                    let (shear_status, uplift_status) = c.status();
                    ConnectorOutput {
                        x: self.geom.x_start + cp.xi * self.geom.length,
                        slip,
                        gap,
                        shear,
                        normal,
                        shear_status,
                        uplift_status,
                    }
                })
                .collect(),
            sections: [&self.sections_a, &self.sections_b],
        }
    }

    /// Accepts the trial state of every point and the bubble DOFs.
    pub fn commit(&mut self) {
        self.sections_a.iter_mut().for_each(Section::commit);
        self.sections_b.iter_mut().for_each(Section::commit);
        self.connectors.iter_mut().for_each(|c| c.connector.commit());
        self.bubble_committed = self.bubble;
    }

    /// Returns every point and the bubble DOFs to the last committed state.
    pub fn revert(&mut self) {
        self.sections_a.iter_mut().for_each(Section::revert);
        self.sections_b.iter_mut().for_each(Section::revert);
        self.connectors.iter_mut().for_each(|c| c.connector.revert());
        self.bubble = self.bubble_committed;
    }
}

/// e = B q over the first `ncol` DOFs.
fn strains(b: &BMatrix, q: &[f64; ALL], ncol: usize) -> [f64; STRAINS] {
    let mut e = [0.0; STRAINS];
    for (er, row) in e.iter_mut().zip(b) {
        *er = row[..ncol].iter().zip(&q[..ncol]).map(|(a, b)| a * b).sum();
    }
    e
}

/// Adds w·B_rᵀ s and w·B_rᵀ c B_r for the two strain rows r0, r0 + 1 (one section or the
/// connector): the block-diagonal structure of k means each block only touches its own rows.
#[allow(clippy::too_many_arguments)]
fn add_block(
    b: &BMatrix,
    r0: usize,
    s: [f64; 2],
    c: [[f64; 2]; 2],
    w: f64,
    ncol: usize,
    f: &mut [f64; ALL],
    k: &mut [[f64; ALL]; ALL],
) {
    let (b0, b1) = (&b[r0], &b[r0 + 1]);
    let mut cb = [[0.0; ALL]; 2];
    for col in 0..ncol {
        cb[0][col] = c[0][0] * b0[col] + c[0][1] * b1[col];
        cb[1][col] = c[1][0] * b0[col] + c[1][1] * b1[col];
    }
    for r in 0..ncol {
        if b0[r] == 0.0 && b1[r] == 0.0 {
            continue;
        }
        f[r] += w * (b0[r] * s[0] + b1[r] * s[1]);
        for col in 0..ncol {
            k[r][col] += w * (b0[r] * cb[0][col] + b1[r] * cb[1][col]);
        }
    }
}
