//! Two equal spans, continuous over the middle support, uniform load q [N/mm] (downward) on both
//! spans, elastic partial interaction with connection stiffness k (no uplift). Derived here in
//! the notation of [`super::newmark`]; by symmetry only the span 0 ≤ x ≤ L is needed.
//!
//! With R the end reaction, M(x) = R x − q x²/2, and F (steel tension) solves
//! F'' − α²F = −(k d/EI₀) M with F(0) = 0 (free layer ends) and F'(L) = 0 (s = 0 at the middle
//! support by symmetry). The particular solution is c(M + M''/α²), so with M = M₀ + R·x:
//!
//! F₁(x) = c [x − sinh αx / (α cosh αL)]                              (part proportional to R)
//! F₀(x) = c(−q x²/2 − q/α²) + (c q L/α) sinh αx / cosh αL + (c q/α²) cosh α(L−x) / cosh αL
//! (every hyperbolic function appears as a bounded ratio, so stiff connections do not overflow).
//!
//! v'' = (M − F d)/EI₀ with v(0) = v(L) = v'(L) = 0 ⇒ ∫₀ᴸ x v''(x) dx = 0, which fixes R;
//! then v'(0) = −∫₀ᴸ v'' dx and v(x) = v'(0) x + ∫₀ˣ (x − t) v''(t) dt.
//! The integrals of these smooth closed-form functions are evaluated by composite 10-point
//! Gauss–Legendre quadrature (error ≪ 1e-12 relative). Limit k → ∞: R = 3qL/8.

use super::newmark::{cosh_over_cosh, sinh_over_cosh, CompositeBeam};
use crate::element::quadrature::Quadrature;
use crate::element::quadrature::QuadratureRule;

/// Sub-intervals of the composite quadrature.
const PANELS: usize = 200;

/// Solution of the symmetric two-span beam; `beam.length` is the length of one span.
#[derive(Debug, Clone)]
pub struct TwoSpanUniform {
    beam: CompositeBeam,
    q: f64,
    end_reaction: f64,
    rotation_at_end: f64,
    quad: Quadrature,
}

impl TwoSpanUniform {
    /// Solves for the end reaction under a downward load `q` [N/mm].
    pub fn new(beam: CompositeBeam, q: f64) -> Self {
        let quad = Quadrature::new(QuadratureRule::GaussLegendre, 10);
        let mut s = Self {
            beam,
            q,
            end_reaction: 0.0,
            rotation_at_end: 0.0,
            quad,
        };
        // R enters linearly: ∫ x v'' = a + b R = 0.
        let a = s.integrate(0.0, beam.length, |t, me| t * me.curvature_parts(t).0);
        let b = s.integrate(0.0, beam.length, |t, me| t * me.curvature_parts(t).1);
        s.end_reaction = -a / b;
        s.rotation_at_end = -s.integrate(0.0, beam.length, |t, me| me.curvature(t));
        s
    }

    /// End support reaction (upward) [N].
    pub fn end_reaction(&self) -> f64 {
        self.end_reaction
    }

    /// Middle support reaction (upward) [N].
    pub fn middle_reaction(&self) -> f64 {
        2.0 * (self.q * self.beam.length - self.end_reaction)
    }

    /// Deflection (downward positive) at 0 ≤ x ≤ 2L [mm].
    pub fn deflection(&self, x: f64) -> f64 {
        let l = self.beam.length;
        let x = if x > l { 2.0 * l - x } else { x };
        let v = self.rotation_at_end * x + self.integrate(0.0, x, |t, me| (x - t) * me.curvature(t));
        -v
    }

    /// Slip s = −F'/k at 0 ≤ x ≤ L [mm] (antisymmetric about the middle support).
    pub fn slip(&self, x: f64) -> f64 {
        let (l, a, c, q, r) = (
            self.beam.length,
            self.beam.alpha(),
            self.beam.c(),
            self.q,
            self.end_reaction,
        );
        let df0 =
            -c * q * x + c * q * l * cosh_over_cosh(a * x, a * l) - c * q / a * sinh_over_cosh(a * (l - x), a * l);
        let df1 = c * (1.0 - cosh_over_cosh(a * x, a * l));
        -(df0 + r * df1) / self.beam.k
    }

    /// The steel axial force F(x) = f₀(x) + R f₁(x) [N] for the end reaction R, as (f₀, f₁).
    fn force_parts(&self, x: f64) -> (f64, f64) {
        let (l, a, c, q) = (self.beam.length, self.beam.alpha(), self.beam.c(), self.q);
        let f0 = c * (-q * x * x / 2.0 - q / (a * a))
            + c * q * l / a * sinh_over_cosh(a * x, a * l)
            + c * q / (a * a) * cosh_over_cosh(a * (l - x), a * l);
        let f1 = c * (x - sinh_over_cosh(a * x, a * l) / a);
        (f0, f1)
    }

    /// v'' split as (part independent of R, coefficient of R).
    fn curvature_parts(&self, x: f64) -> (f64, f64) {
        let (f0, f1) = self.force_parts(x);
        let (d, ei0) = (self.beam.d, self.beam.ei_0());
        ((-self.q * x * x / 2.0 - d * f0) / ei0, (x - d * f1) / ei0)
    }

    fn curvature(&self, x: f64) -> f64 {
        let (c0, c1) = self.curvature_parts(x);
        c0 + self.end_reaction * c1
    }

    fn integrate(&self, a: f64, b: f64, f: impl Fn(f64, &Self) -> f64) -> f64 {
        let h = (b - a) / PANELS as f64;
        let mut sum = 0.0;
        for p in 0..PANELS {
            let x0 = a + h * p as f64;
            for (xi, w) in self.quad.xi.iter().zip(&self.quad.weight) {
                sum += w * h * f(x0 + xi * h, self);
            }
        }
        sum
    }
}
