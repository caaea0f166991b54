//! Fields along an element at any ξ: the displacements u, v, θ of both layers, the slip and the
//! gap, from the element's global nodal displacements and its bubble DOFs. The one evaluation of
//! the element's interpolation outside its integration loop: the results (nodal slip and gap), the
//! Python binding (`Results.value_at`) and the plots all read the fields through it.
//!
//! Local fields (the interpolation of [`super::shape`], theory.md §1.4):
//! u = (1−ξ)uⁱ + ξuʲ + 4ξ(1−ξ)ũ, v = Σ Nₖ(ξ) (v, θ)ₖ (cubic Hermite), θ = dv/dx,
//! s = B_s(ξ)·q (the slip row of B: u_b − u_a + h_a θ_a + h_b θ_b) and g the gap measure of the
//! transform ([`super::Transform::gap`]).
//!
//! Linear kinematics: global = local. Co-rotational kinematics ([`super::corotational`],
//! theory.md §2.2): the local fields are displacements in the element frame, whose origin is the
//! current position of the steel node aⁱ and whose axis e₁ = (cos α, sin α) follows the current
//! steel chord. A point of layer k at initial local position X = (ξL₀, y_k) (y_a = 0, y_b = d)
//! is at x_aⁱ + R(α)(X + (ū_k, v̄_k)), so its global displacement is
//! (u, v) = p_aⁱ + R(α)(X + (ū_k, v̄_k)) − X and its rotation θ_k = α + θ̄_k (plus the multiple
//! of 2π that the nodal rotations carry). Slip and gap stay frame measures, as the element
//! evaluates them. Units: mm, rad.

use super::shape::{fill_b, hermite, BMatrix, GapRows, ALL, BUBBLE_A, BUBBLE_B, NODAL, STRAINS};
use super::shape::{TA, TB, UA, UB, VA, VB};
use super::{ElementGeometry, Frame, Transform, Vec12};
use std::f64::consts::TAU;

/// Number of fields of [`fields_at`].
pub const N_FIELDS: usize = 8;

/// Names of the fields of [`fields_at`], in its order (a = steel, b = concrete).
pub const FIELDS: [&str; N_FIELDS] = ["u_a", "v_a", "theta_a", "u_b", "v_b", "theta_b", "slip", "gap"];

/// The fields [u_a, v_a, θ_a, u_b, v_b, θ_b, s, g] [mm, rad] at ξ ∈ [0, 1] of an element with
/// geometry `g` and kinematics `transform`, at global nodal displacements `p` (element DOF order
/// of [`super::shape`]) and bubble DOFs `bubbles` = [ũ_a, ũ_b] (zero for linear axial
/// interpolation). See the module documentation for the formulas.
pub fn fields_at(transform: &Transform, g: &ElementGeometry, p: &Vec12, bubbles: [f64; 2], xi: f64) -> [f64; N_FIELDS] {
    let frame = transform.frame(g.length, p);
    let mut q = [0.0; ALL];
    q[..NODAL].copy_from_slice(frame.local());
    (q[BUBBLE_A], q[BUBBLE_B]) = (bubbles[0], bubbles[1]);
    let [n, dn, _] = hermite(xi, g.length);
    let bubble = 4.0 * xi * (1.0 - xi);
    // (u, v, θ) of a layer in the local frame
    let layer = |u: usize, v: usize, t: usize, ub: usize| {
        let nodal = [q[v], q[t], q[6 + v], q[6 + t]];
        let dot = |w: &[f64; 4]| w.iter().zip(&nodal).map(|(a, b)| a * b).sum::<f64>();
        [(1.0 - xi) * q[u] + xi * q[6 + u] + bubble * q[ub], dot(&n), dot(&dn)]
    };
    let a = layer(UA, VA, TA, BUBBLE_A);
    let b = layer(UB, VB, TB, BUBBLE_B);
    let mut bm: BMatrix = [[0.0; ALL]; STRAINS];
    fill_b(&mut bm, xi, g.length, g.h_a, g.h_b);
    let slip = bm[4].iter().zip(&q).map(|(r, v)| r * v).sum::<f64>();
    let gap = transform.gap(&GapRows::new(xi, g.length), &q, ALL).g;
    let ([ua, va, ta], [ubb, vbb, tbb]) = match frame {
        Frame::Linear(_) => (a, b),
        Frame::Corotational(f) => {
            let (c, s) = f.chord_direction();
            let alpha = s.atan2(c);
            let d = g.h_a + g.h_b;
            let x = xi * g.length;
            let global = |[u, v, t]: [f64; 3], y: f64, th: usize| {
                let (px, py) = (x + u, y + v);
                let theta = alpha + t;
                // the 2π multiple of the nodal rotations (the frame wraps θ − α to (−π, π])
                let nodal = (1.0 - xi) * p[th] + xi * p[6 + th];
                [
                    p[UA] + c * px - s * py - x,
                    p[VA] + s * px + c * py - y,
                    theta + TAU * ((nodal - theta) / TAU).round(),
                ]
            };
            (global(a, 0.0, TA), global(b, d, TB))
        }
    };
    [ua, va, ta, ubb, vbb, tbb, slip, gap]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::element::shape::STRAINS;

    fn geometry() -> ElementGeometry {
        ElementGeometry {
            length: 750.0,
            x_start: 1500.0,
            h_a: 150.0,
            h_b: 60.0,
        }
    }

    /// A smooth, non-trivial set of nodal values and bubbles.
    fn displacements() -> (Vec12, [f64; 2]) {
        let mut p = [0.0; 12];
        for (k, v) in p.iter_mut().enumerate() {
            *v = 0.3 * (k as f64 + 1.0).sin() * if k % 3 == 2 { 1e-3 } else { 1.0 };
        }
        (p, [0.07, -0.02])
    }

    /// Linear kinematics: the nodal values are reproduced at the ends, and the derivatives of the
    /// fields (central differences) are the element's generalised strains ε = u′, θ = v′,
    /// κ = θ′ from B(ξ); slip and gap are the B rows.
    #[test]
    fn linear_fields_are_the_element_interpolation() {
        let (g, (p, bub)) = (geometry(), displacements());
        let t = Transform::Linear;
        for (xi, o) in [(0.0, 0), (1.0, 6)] {
            let f = fields_at(&t, &g, &p, bub, xi);
            let expect = [p[o + UA], p[o + VA], p[o + TA], p[o + UB], p[o + VB], p[o + TB]];
            for k in 0..6 {
                assert!((f[k] - expect[k]).abs() < 1e-15, "ξ = {xi}, field {}", FIELDS[k]);
            }
        }
        let mut q = [0.0; ALL];
        q[..12].copy_from_slice(&p);
        (q[BUBBLE_A], q[BUBBLE_B]) = (bub[0], bub[1]);
        let mut bm = [[0.0; ALL]; STRAINS];
        let h = 1e-6;
        for xi in [0.1, 0.37, 0.5, 0.93] {
            fill_b(&mut bm, xi, g.length, g.h_a, g.h_b);
            let e: Vec<f64> = bm.iter().map(|r| r.iter().zip(&q).map(|(a, b)| a * b).sum()).collect();
            let f = fields_at(&t, &g, &p, bub, xi);
            let fp = fields_at(&t, &g, &p, bub, xi + h);
            let fm = fields_at(&t, &g, &p, bub, xi - h);
            let d = |k: usize| (fp[k] - fm[k]) / (2.0 * h * g.length);
            assert!((d(0) - e[0]).abs() < 1e-9, "ε_a");
            assert!((d(3) - e[2]).abs() < 1e-9, "ε_b");
            assert!((d(1) - f[2]).abs() < 1e-9, "θ_a = v_a′");
            assert!((d(2) - e[1]).abs() < 1e-10, "κ_a");
            assert!((d(5) - e[3]).abs() < 1e-10, "κ_b");
            assert!((f[6] - e[4]).abs() < 1e-15 && (f[7] - e[5]).abs() < 1e-15, "slip, gap");
            assert!((f[6] - (f[3] - f[0] + g.h_a * f[2] + g.h_b * f[5])).abs() < 1e-13);
        }
    }

    /// Co-rotational kinematics: a rigid motion of the element (rotation ω about node aⁱ, then a
    /// translation t) gives the exact rigid displacement field at every ξ, θ = ω, and no slip or
    /// gap — also past π, where the nodal rotations carry a multiple of 2π.
    #[test]
    fn corotational_fields_of_a_rigid_motion_are_exact() {
        let g = geometry();
        let d = g.h_a + g.h_b;
        let t = Transform::Corotational { d };
        for omega in [0.3, -1.2, 2.9, 4.0] {
            let (c, s) = (f64::cos(omega), f64::sin(omega));
            let (tx, ty) = (12.0, -40.0);
            // displacement of the initial local point (x, y) relative to node aⁱ
            let rigid = |x: f64, y: f64| (c * x - s * y - x + tx, s * x + c * y - y + ty);
            let mut p = [0.0; 12];
            for (o, x) in [(0, 0.0), (6, g.length)] {
                (p[o + UA], p[o + VA]) = rigid(x, 0.0);
                (p[o + UB], p[o + VB]) = rigid(x, d);
                (p[o + TA], p[o + TB]) = (omega, omega);
            }
            for xi in [0.0, 0.25, 0.6, 1.0] {
                let f = fields_at(&t, &g, &p, [0.0; 2], xi);
                let x = xi * g.length;
                let (ua, va) = rigid(x, 0.0);
                let (ub, vb) = rigid(x, d);
                let expect = [ua, va, omega, ub, vb, omega, 0.0, 0.0];
                for k in 0..N_FIELDS {
                    assert!(
                        (f[k] - expect[k]).abs() < 1e-10,
                        "ω = {omega}, ξ = {xi}: {} = {} (rigid {})",
                        FIELDS[k],
                        f[k],
                        expect[k]
                    );
                }
            }
        }
    }
}
