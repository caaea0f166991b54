//! Static condensation of the two internal (bubble) DOFs of the quadratic-axial element
//! (theory.md §1.5):
//!
//! K_c = K_ee − K_ei K_ii⁻¹ K_ie,   f_c = f_e − K_ei K_ii⁻¹ r_i,
//!
//! where r_i is the (small, after the inner iteration) internal residual.
//!
//! When a layer has lost all axial stiffness at every point of the element (a slab cracked
//! through and crushed to its residual plateau), K_ii is singular and the bubble is
//! indeterminate; then 1e-12 × the largest entry of K is added to its diagonal, which fixes the
//! bubble without changing any force.

use super::shape::{ALL, NODAL};
use super::{Mat12, Vec12};

/// Condenses the 14-DOF force `f` and tangent `k` onto the 12 nodal DOFs. Returns `None` when
/// K_ii is singular (cannot happen for positive axial rigidities).
pub fn condense_bubbles(f: &[f64; ALL], k: &[[f64; ALL]; ALL], fc: &mut Vec12, kc: &mut Mat12) -> Option<()> {
    let inv = kii_inverse(k)?;
    // X = K_ii⁻¹ K_ie (2×12), y = K_ii⁻¹ r_i
    let mut x = [[0.0; NODAL]; 2];
    for (r, xr) in x.iter_mut().enumerate() {
        for (c, xv) in xr.iter_mut().enumerate() {
            *xv = inv[r][0] * k[12][c] + inv[r][1] * k[13][c];
        }
    }
    let y = [
        inv[0][0] * f[12] + inv[0][1] * f[13],
        inv[1][0] * f[12] + inv[1][1] * f[13],
    ];
    for r in 0..NODAL {
        fc[r] = f[r] - k[r][12] * y[0] - k[r][13] * y[1];
        for c in 0..NODAL {
            kc[r][c] = k[r][c] - k[r][12] * x[0][c] - k[r][13] * x[1][c];
        }
    }
    Some(())
}

/// Newton update of the bubble DOFs that zeroes the internal residual: Δũ = −K_ii⁻¹ r_i.
/// Returns `None` when K_ii is singular.
pub(super) fn bubble_correction(f: &[f64; ALL], k: &[[f64; ALL]; ALL]) -> Option<[f64; 2]> {
    let inv = kii_inverse(k)?;
    Some([
        -(inv[0][0] * f[12] + inv[0][1] * f[13]),
        -(inv[1][0] * f[12] + inv[1][1] * f[13]),
    ])
}

/// K_ii⁻¹, regularised when singular (see the module doc); `None` only for NaN.
fn kii_inverse(k: &[[f64; ALL]; ALL]) -> Option<[[f64; 2]; 2]> {
    let mut kii = [[k[12][12], k[12][13]], [k[13][12], k[13][13]]];
    let det = kii[0][0] * kii[1][1] - kii[0][1] * kii[1][0];
    let scale = kii[0][0].abs().max(kii[1][1].abs());
    if det.is_nan() {
        return None;
    }
    if det.abs() <= 1e-14 * scale * scale {
        let kmax = k.iter().flatten().fold(0.0_f64, |m, v| m.max(v.abs()));
        let reg = 1e-12 * kmax.max(f64::MIN_POSITIVE);
        kii[0][0] += reg;
        kii[1][1] += reg;
    }
    let det = kii[0][0] * kii[1][1] - kii[0][1] * kii[1][0];
    (det != 0.0 && det.is_finite()).then(|| [[kii[1][1] / det, -kii[0][1] / det], [-kii[1][0] / det, kii[0][0] / det]])
}
