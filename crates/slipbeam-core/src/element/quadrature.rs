//! Quadrature rules on the element parameter ξ ∈ [0, 1] (weights sum to 1).
//!
//! * Gauss–Legendre, n points: exact for polynomials of degree 2n − 1.
//! * Gauss–Lobatto, n points (includes both ends): exact for degree 2n − 3.
//!
//! Nodes are computed by Newton's method on the Legendre polynomials (three-term recurrence),
//! to machine precision, once per model.

use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// Quadrature families.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum QuadratureRule {
    /// Gauss–Legendre (interior points).
    GaussLegendre,
    /// Gauss–Lobatto (includes the element ends, where moments peak).
    #[default]
    GaussLobatto,
}

/// Largest number of points supported by either rule.
pub const MAX_POINTS: usize = 10;

/// Points and weights on [0, 1].
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Quadrature {
    /// Positions ξ ∈ [0, 1], increasing.
    pub xi: Vec<f64>,
    /// Weights, summing to 1.
    pub weight: Vec<f64>,
}

impl Quadrature {
    /// Checks the `element.integration` field (1–[`MAX_POINTS`] Gauss–Legendre points,
    /// 2–[`MAX_POINTS`] Gauss–Lobatto) and builds the rule when it is valid; the problem is in `c`.
    pub(crate) fn checked(c: &mut crate::check::Checker, rule: QuadratureRule, n: usize) -> Option<Self> {
        let (min, name) = match rule {
            QuadratureRule::GaussLegendre => (1, "gauss_legendre"),
            QuadratureRule::GaussLobatto => (2, "gauss_lobatto"),
        };
        if n < min || n > MAX_POINTS {
            c.push(
                "element.integration.points",
                format!("must be between {min} and {MAX_POINTS} for {name}, got {n}"),
            );
            return None;
        }
        Some(Self::new(rule, n))
    }

    /// The rule `rule` with `n` points. `n` must lie in the supported range (checked by
    /// [`Quadrature::checked`]: 1–10 Legendre, 2–10 Lobatto).
    pub fn new(rule: QuadratureRule, n: usize) -> Self {
        let (x, w) = match rule {
            QuadratureRule::GaussLegendre => gauss_legendre(n),
            QuadratureRule::GaussLobatto => gauss_lobatto(n),
        };
        // Map from [-1, 1] to [0, 1].
        let mut pts: Vec<(f64, f64)> = x.iter().zip(&w).map(|(&x, &w)| (0.5 * (x + 1.0), 0.5 * w)).collect();
        pts.sort_by(|a, b| a.0.total_cmp(&b.0));
        Self {
            xi: pts.iter().map(|p| p.0).collect(),
            weight: pts.iter().map(|p| p.1).collect(),
        }
    }

    /// Number of points.
    pub fn len(&self) -> usize {
        self.xi.len()
    }

    /// True if there are no points.
    pub fn is_empty(&self) -> bool {
        self.xi.is_empty()
    }
}

/// Legendre P_n(x) and P_n'(x) by the three-term recurrence.
fn legendre(n: usize, x: f64) -> (f64, f64) {
    let (mut p0, mut p1) = (1.0, x);
    if n == 0 {
        return (1.0, 0.0);
    }
    for k in 2..=n {
        let kf = k as f64;
        let p2 = ((2.0 * kf - 1.0) * x * p1 - (kf - 1.0) * p0) / kf;
        p0 = p1;
        p1 = p2;
    }
    // P_n' = n (x P_n − P_{n−1}) / (x² − 1), valid for |x| < 1.
    let dp = n as f64 * (x * p1 - p0) / (x * x - 1.0);
    (p1, dp)
}

fn gauss_legendre(n: usize) -> (Vec<f64>, Vec<f64>) {
    let mut x = Vec::with_capacity(n);
    let mut w = Vec::with_capacity(n);
    for i in 0..n {
        let mut t = (std::f64::consts::PI * (i as f64 + 0.75) / (n as f64 + 0.5)).cos();
        for _ in 0..100 {
            let (p, dp) = legendre(n, t);
            let dt = p / dp;
            t -= dt;
            if dt.abs() < 1e-16 {
                break;
            }
        }
        let (_, dp) = legendre(n, t);
        x.push(t);
        w.push(2.0 / ((1.0 - t * t) * dp * dp));
    }
    (x, w)
}

fn gauss_lobatto(n: usize) -> (Vec<f64>, Vec<f64>) {
    let m = n - 1; // interior nodes are the roots of P_m'
    let nf = n as f64;
    let end_w = 2.0 / (nf * (nf - 1.0));
    let mut x = vec![-1.0, 1.0];
    let mut w = vec![end_w, end_w];
    for i in 1..m {
        let mut t = -(std::f64::consts::PI * i as f64 / m as f64).cos();
        for _ in 0..100 {
            let (p, dp) = legendre(m, t);
            // (1 − t²) P'' = 2t P' − m(m+1) P
            let d2p = (2.0 * t * dp - (m * (m + 1)) as f64 * p) / (1.0 - t * t);
            let dt = dp / d2p;
            t -= dt;
            if dt.abs() < 1e-16 {
                break;
            }
        }
        let (p, _) = legendre(m, t);
        x.push(t);
        w.push(end_w / (p * p));
    }
    (x, w)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// ∫₀¹ ξ^k dξ = 1/(k+1): each rule must be exact up to its stated degree.
    fn check_exactness(rule: QuadratureRule, n: usize, degree: usize) {
        let q = Quadrature::new(rule, n);
        for k in 0..=degree {
            let sum: f64 = q.xi.iter().zip(&q.weight).map(|(x, w)| w * x.powi(k as i32)).sum();
            let exact = 1.0 / (k as f64 + 1.0);
            assert!((sum - exact).abs() < 1e-14, "{rule:?} n={n} k={k}: {sum} vs {exact}");
        }
    }

    #[test]
    fn legendre_rules_exact_to_degree_2n_minus_1() {
        for n in 1..=MAX_POINTS {
            check_exactness(QuadratureRule::GaussLegendre, n, 2 * n - 1);
        }
    }

    #[test]
    fn lobatto_rules_exact_to_degree_2n_minus_3_and_include_ends() {
        for n in 2..=MAX_POINTS {
            check_exactness(QuadratureRule::GaussLobatto, n, 2 * n - 3);
            let q = Quadrature::new(QuadratureRule::GaussLobatto, n);
            assert_eq!(q.xi[0], 0.0);
            assert_eq!(q.xi[n - 1], 1.0);
        }
    }

    #[test]
    fn known_two_point_legendre_nodes() {
        // ±1/√3 on [−1, 1] → 0.5 ∓ 0.5/√3 on [0, 1]
        let q = Quadrature::new(QuadratureRule::GaussLegendre, 2);
        assert!((q.xi[0] - (0.5 - 0.5 / 3f64.sqrt())).abs() < 1e-15);
        assert!((q.weight[0] - 0.5).abs() < 1e-15);
    }
}
