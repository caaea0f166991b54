//! Kinematic transforms between global element displacements p and the local displacements
//! d_l of the geometrically linear formulation (the OpenSees `CrdTransf` idea):
//! f_g = Bᵀ f_l, K_g = Bᵀ K_l B + Σ f_l,m H_m; and the gap measure of the interface, which
//! depends on the kinematics too (theory.md §2.6).
//!
//! [`Transform::frame`] is computed once per element evaluation; the [`Frame`] it returns holds
//! the local displacements and maps the local force and tangent back to global ones.

use super::corotational;
use super::shape::{GapRows, ALL};
use super::{Mat12, Vec12};

/// Kinematics of an element.
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize, serde::Deserialize)]
pub enum Transform {
    /// Small displacements: the beam axis is the global x axis, local = global.
    #[default]
    Linear,
    /// Large displacements and rotations (theory.md §2); `d` = h_a + h_b.
    Corotational {
        /// Distance between the layer reference axes [mm].
        d: f64,
    },
}

/// The current frame of one element: its local displacements and the map back to global.
#[derive(Debug, Clone, Copy, serde::Serialize, serde::Deserialize)]
pub enum Frame {
    /// Local = global.
    Linear(Vec12),
    /// The co-rotational frame (its `d_l` are the local displacements).
    Corotational(corotational::Frame),
}

impl Frame {
    /// Local displacements d_l.
    pub fn local(&self) -> &Vec12 {
        match self {
            Self::Linear(p) => p,
            Self::Corotational(f) => &f.d_l,
        }
    }

    /// Maps the local force and tangent to global ones, in place.
    pub fn to_global(&self, f: &mut Vec12, k: &mut Mat12) {
        match self {
            Self::Linear(_) => {}
            Self::Corotational(frame) => corotational::to_global(frame, f, k),
        }
    }
}

/// The gap at one point with the inputs of its derivatives (see [`Transform::gap`]).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Gap {
    /// g [mm] (> 0: separation).
    pub g: f64,
    /// Δu = u_b − u_a [mm].
    pub du: f64,
    /// Δv = v_b − v_a [mm].
    pub dv: f64,
    /// θ_a [rad].
    pub th: f64,
}

impl Transform {
    /// The frame of an element of initial length `l0` [mm] at global displacements `p`.
    pub fn frame(&self, l0: f64, p: &Vec12) -> Frame {
        match self {
            Self::Linear => Frame::Linear(*p),
            Self::Corotational { d } => Frame::Corotational(corotational::frame(l0, *d, p)),
        }
    }

    /// The gap of the interface, measured with the rows `rows` on the first `ncol` of the local
    /// DOFs `q` (with the bubbles).
    ///
    /// Linear kinematics: g = Δv = v_b − v_a (the g row of B).
    /// Co-rotational kinematics: the rotation-consistent gap of theory.md §2.6, measured on the
    /// normal n = (−sin θ_a, cos θ_a) of the steel section,
    /// g* = n·(x_b − x_a) − d = −Δu sin θ_a + (d + Δv) cos θ_a − d, Δu = u_b − u_a.
    /// It is invariant under the frame rotation, so at a node both adjacent elements see the
    /// same gap (the chord-normal gap Δv differs between them by ≈ d θ̄²/2) and a rigid rotation
    /// of the section pair gives g* = 0 exactly.
    pub fn gap(&self, rows: &GapRows, q: &[f64; ALL], ncol: usize) -> Gap {
        let dot = |r: &[f64; ALL]| r[..ncol].iter().zip(&q[..ncol]).map(|(a, b)| a * b).sum::<f64>();
        self.gap_of(dot(&rows.du), dot(&rows.dv), dot(&rows.th))
    }

    /// The gap for the layer differences Δu, Δv [mm] and the steel rotation θ_a [rad] at a
    /// point, in any frame (the measure is frame-invariant): the formula of [`Self::gap`].
    pub fn gap_of(&self, du: f64, dv: f64, th: f64) -> Gap {
        let g = match self {
            Self::Linear => dv,
            Self::Corotational { d } => -du * th.sin() + (d + dv) * th.cos() - d,
        };
        Gap { g, du, dv, th }
    }

    /// Adds w (p ∇g∇gᵀ − t ∇²g) to `k` and −w t ∇g to `f` over the first `ncol` local DOFs: the
    /// terms of a compressive normal force t per unit length (tangent p) on the gap measured
    /// at `gap` with `rows`, over a tributary length w [mm].
    ///
    /// ∇g = Δv row (linear); co-rotational: ∇g = −sin θ ∇Δu + cos θ ∇Δv + g_θ ∇θ with
    /// g_θ = −Δu cos θ − (d + Δv) sin θ, and
    /// ∇²g = −cos θ (Δu⊗θ + θ⊗Δu) − sin θ (Δv⊗θ + θ⊗Δv) + (Δu sin θ − (d + Δv) cos θ) θ⊗θ.
    #[allow(clippy::too_many_arguments)]
    pub fn add_normal_force(
        &self,
        rows: &GapRows,
        gap: &Gap,
        (w, t, p): (f64, f64, f64),
        ncol: usize,
        f: &mut [f64; ALL],
        k: &mut [[f64; ALL]; ALL],
    ) {
        let mut grad = rows.dv;
        let mut curv = None;
        if let Self::Corotational { d } = self {
            let (du, dv, th) = (gap.du, gap.dv, gap.th);
            let (s, co) = th.sin_cos();
            let gt = -du * co - (d + dv) * s;
            for r in 0..ncol {
                grad[r] = -s * rows.du[r] + co * rows.dv[r] + gt * rows.th[r];
            }
            curv = Some((co, s, du * s - (d + dv) * co));
        }
        for r in 0..ncol {
            f[r] -= w * t * grad[r];
            for col in 0..ncol {
                k[r][col] += w * p * grad[r] * grad[col];
            }
        }
        if let Some((co, s, tt)) = curv {
            let (a, b, h) = (&rows.du, &rows.dv, &rows.th);
            for r in 0..ncol {
                for col in 0..ncol {
                    let hess = -co * (a[r] * h[col] + h[r] * a[col]) - s * (b[r] * h[col] + h[r] * b[col])
                        + tt * h[r] * h[col];
                    k[r][col] -= w * t * hess;
                }
            }
        }
    }
}

/// The slab node joined to the steel node of the same x, rigidly and without slip or gap, for
/// the steel's displacements `a` = [u_a, v_a, θ_a] (layer reference axes `d` = h_a + h_b [mm]
/// apart): the slab's section stays on the steel's section normal at distance d,
///
/// x_b = x_a + d (−sin θ_a, cos θ_a) − (0, d):  u_b = u_a − d sin θ_a,
/// v_b = v_a − d (1 − cos θ_a), θ_b = θ_a
///
/// (co-rotational kinematics), or its linearisation u_b = u_a − d θ_a, v_b = v_a, θ_b = θ_a
/// (linear kinematics), for which the slip s = u_b − u_a + h_a θ_a + h_b θ_b and the gap
/// g = v_b − v_a vanish at the node. Where a slab is joined in a construction stage, and where
/// an absent slab is drawn.
pub fn join(transform: &Transform, d: f64, a: [f64; 3]) -> [f64; 3] {
    let [u, v, t] = a;
    match transform {
        Transform::Linear => [u - d * t, v, t],
        Transform::Corotational { .. } => [u - d * t.sin(), v - d * (1.0 - t.cos()), t],
    }
}

/// Moves the loads of one node's slab DOFs to its steel DOFs, as a rigid link of length `d`
/// [mm] from the steel's reference axis up to the slab's carries them (an absent slab rests on
/// the steel): with the node's loads `f` in the element's DOF order (u_b, v_b, θ_b, u_a, v_a,
/// θ_a), F_u,a += F_u,b, F_v,a += F_v,b, M_a += M_b − d F_u,b (a force along x at height d
/// above the steel's axis turns it clockwise), and the slab's loads become zero. The transpose
/// of the linearised [`join`].
pub fn transfer_to_steel(d: f64, f: &mut [f64]) {
    use super::shape::{TA, TB, UA, UB, VA, VB};
    f[UA] += f[UB];
    f[VA] += f[VB];
    f[TA] += f[TB] - d * f[UB];
    (f[UB], f[VB], f[TB]) = (0.0, 0.0, 0.0);
}
