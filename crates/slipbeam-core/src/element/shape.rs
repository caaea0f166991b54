//! Shape functions and the generalised-strain operator B(ξ) of the two-layer element
//! (theory.md §1.4–1.5).
//!
//! Local DOF order (the paper's Eq. 1, 0-based), then the two condensed bubble DOFs:
//!
//! | index | 0 | 1 | 2 | 3 | 4 | 5 | 6 | 7 | 8 | 9 | 10 | 11 | 12 | 13 |
//! |---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|
//! | DOF | u_bⁱ | v_bⁱ | θ_bⁱ | u_aⁱ | v_aⁱ | θ_aⁱ | u_bʲ | v_bʲ | θ_bʲ | u_aʲ | v_aʲ | θ_aʲ | ũ_a | ũ_b |
//!
//! Generalised strains e = [ε_a, κ_a, ε_b, κ_b, s, g] with
//! s = u_b − u_a + h_a θ_a + h_b θ_b (slip) and g = v_b − v_a (gap).
//! Axial fields: u = (1−ξ)uⁱ + ξuʲ [+ 4ξ(1−ξ)ũ]; transverse: cubic Hermite.

use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// Number of nodal DOFs of the element.
pub const NODAL: usize = 12;
/// Nodal plus internal (bubble) DOFs.
pub const ALL: usize = 14;
/// Rows of the generalised strain vector.
pub const STRAINS: usize = 6;
/// Row of the slip s in the generalised strains e (module documentation).
pub const SLIP: usize = 4;

/// Index of the bubble DOF of layer a (steel) and b (concrete).
pub const BUBBLE_A: usize = 12;
/// See [`BUBBLE_A`].
pub const BUBBLE_B: usize = 13;

/// Nodal DOF offsets inside one node's block of 6: layer b (u, v, θ) then layer a (u, v, θ).
pub const UB: usize = 0;
/// See [`UB`].
pub const VB: usize = 1;
/// See [`UB`].
pub const TB: usize = 2;
/// See [`UB`].
pub const UA: usize = 3;
/// See [`UB`].
pub const VA: usize = 4;
/// See [`UB`].
pub const TA: usize = 5;

/// A nodal DOF of one layer.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum DofName {
    /// Axial displacement [mm].
    U,
    /// Transverse displacement (upward) [mm].
    V,
    /// Rotation (counter-clockwise) [rad].
    Theta,
}

/// One layer.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum LayerName {
    /// Layer a, bottom.
    #[serde(alias = "a")]
    Steel,
    /// Layer b, top (the slab).
    #[serde(alias = "b", alias = "slab")]
    Concrete,
}

/// B(ξ): rows e = B·q over the 14 element DOFs.
pub type BMatrix = [[f64; ALL]; STRAINS];

/// Hermite functions [N₁, N₂, N₃, N₄] and their first and second x-derivatives at ξ for an
/// element of length `l` [mm].
pub fn hermite(xi: f64, l: f64) -> [[f64; 4]; 3] {
    let (x2, x3) = (xi * xi, xi * xi * xi);
    [
        [
            1.0 - 3.0 * x2 + 2.0 * x3,
            l * (xi - 2.0 * x2 + x3),
            3.0 * x2 - 2.0 * x3,
            l * (x3 - x2),
        ],
        [
            (-6.0 * xi + 6.0 * x2) / l,
            1.0 - 4.0 * xi + 3.0 * x2,
            (6.0 * xi - 6.0 * x2) / l,
            -2.0 * xi + 3.0 * x2,
        ],
        [
            (-6.0 + 12.0 * xi) / (l * l),
            (-4.0 + 6.0 * xi) / l,
            (6.0 - 12.0 * xi) / (l * l),
            (-2.0 + 6.0 * xi) / l,
        ],
    ]
}

/// Fills `b` with B(ξ) for an element of length `l`, interface distances `h_a`, `h_b` [mm].
/// The bubble columns are filled too; an element with linear axial interpolation ignores them.
pub fn fill_b(b: &mut BMatrix, xi: f64, l: f64, h_a: f64, h_b: f64) {
    *b = [[0.0; ALL]; STRAINS];
    let [n, dn, ddn] = hermite(xi, l);
    let (l1, l2) = (1.0 - xi, xi);
    let bubble = 4.0 * xi * (1.0 - xi);
    let dbubble = 4.0 * (1.0 - 2.0 * xi) / l;
    let va = [VA, TA, 6 + VA, 6 + TA];
    let vb = [VB, TB, 6 + VB, 6 + TB];
    // ε_a, ε_b
    b[0][UA] = -1.0 / l;
    b[0][6 + UA] = 1.0 / l;
    b[0][BUBBLE_A] = dbubble;
    b[2][UB] = -1.0 / l;
    b[2][6 + UB] = 1.0 / l;
    b[2][BUBBLE_B] = dbubble;
    for k in 0..4 {
        // κ = v''
        b[1][va[k]] = ddn[k];
        b[3][vb[k]] = ddn[k];
        // slip: h_a θ_a + h_b θ_b
        b[4][va[k]] += h_a * dn[k];
        b[4][vb[k]] += h_b * dn[k];
        // gap: v_b − v_a
        b[5][vb[k]] = n[k];
        b[5][va[k]] = -n[k];
    }
    // slip: u_b − u_a
    b[4][UB] += l1;
    b[4][6 + UB] += l2;
    b[4][UA] -= l1;
    b[4][6 + UA] -= l2;
    b[4][BUBBLE_A] = -bubble;
    b[4][BUBBLE_B] = bubble;
}

/// Rows over the 14 element DOFs of Δu = u_b − u_a, Δv = v_b − v_a and θ_a = v_a′ at ξ: the
/// inputs of the gap measure ([`super::Transform::gap`]), from the same interpolation as B.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct GapRows {
    /// Δu = u_b − u_a (linear, plus the bubbles).
    pub du: [f64; ALL],
    /// Δv = v_b − v_a (Hermite).
    pub dv: [f64; ALL],
    /// θ_a = v_a′ (Hermite derivative).
    pub th: [f64; ALL],
}

impl GapRows {
    /// The rows at ξ ∈ [0, 1] of an element of length `l` [mm].
    pub fn new(xi: f64, l: f64) -> Self {
        let [n, dn, _] = hermite(xi, l);
        let (mut du, mut dv, mut th) = ([0.0; ALL], [0.0; ALL], [0.0; ALL]);
        let bubble = 4.0 * xi * (1.0 - xi);
        (du[UB], du[6 + UB], du[UA], du[6 + UA]) = (1.0 - xi, xi, xi - 1.0, -xi);
        (du[BUBBLE_B], du[BUBBLE_A]) = (bubble, -bubble);
        for (k, (ia, ib)) in [(VA, VB), (TA, TB), (6 + VA, 6 + VB), (6 + TA, 6 + TB)]
            .into_iter()
            .enumerate()
        {
            dv[ib] = n[k];
            dv[ia] = -n[k];
            th[ia] = dn[k];
        }
        Self { du, dv, th }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Central differences of the Hermite functions reproduce the tabulated derivatives.
    #[test]
    fn hermite_derivatives_match_finite_differences() {
        let l = 1234.0;
        let h = 1e-5;
        for &xi in &[0.0, 0.17, 0.5, 0.83, 1.0] {
            let [_, d, dd] = hermite(xi, l);
            let [np, dp, _] = hermite(xi + h, l);
            let [nm, dm, _] = hermite(xi - h, l);
            for k in 0..4 {
                let fd1 = (np[k] - nm[k]) / (2.0 * h * l);
                let fd2 = (dp[k] - dm[k]) / (2.0 * h * l);
                assert!((fd1 - d[k]).abs() < 1e-7 * (1.0 + d[k].abs()));
                assert!((fd2 - dd[k]).abs() < 1e-7 * (1.0 + dd[k].abs()) / l);
            }
        }
    }

    /// A rigid rotation about a point on the interface gives zero strains, slip and gap
    /// (small rotation ω: steel u_a = ω h_a, slab u_b = −ω h_b, v = ω x, θ = ω).
    #[test]
    fn rigid_rotation_is_strain_free() {
        let (l, ha, hb, w, x0) = (800.0, 200.0, 50.0, 1e-3, 300.0);
        let mut q = [0.0; ALL];
        for (node, x) in [(0, x0), (6, x0 + l)] {
            q[node + UA] = w * ha;
            q[node + UB] = -w * hb;
            q[node + VA] = w * x;
            q[node + VB] = w * x;
            q[node + TA] = w;
            q[node + TB] = w;
        }
        let mut b = [[0.0; ALL]; STRAINS];
        for &xi in &[0.0, 0.3, 1.0] {
            fill_b(&mut b, xi, l, ha, hb);
            for row in &b {
                let e: f64 = row.iter().zip(&q).map(|(a, b)| a * b).sum();
                assert!(e.abs() < 1e-15, "strain {e}");
            }
        }
    }
}
