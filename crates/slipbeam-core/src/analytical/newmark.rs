//! Newmark, Siess & Viest (1951): elastic simply supported composite beam with a continuous
//! elastic shear connection of stiffness k [N/mm²] and no uplift (theory.md §8).
//!
//! 1/EA* = 1/EA_a + 1/EA_b, EI₀ = EI_a + EI_b, EI∞ = EI₀ + EA* d², d = h_a + h_b,
//! α² = k EI∞ / (EA* EI₀), c = d EA* / EI∞.
//! F (steel tension = slab compression) solves F'' − α²F = −(k d / EI₀) M with F(0) = F(L) = 0;
//! the slip is s = −F'/k and the deflection w (downward positive) follows from
//! v'' = (M − F d)/EI₀.

/// sinh(a)/cosh(b) for b ≥ 0 without overflow (αL reaches thousands for stiff connections).
pub(crate) fn sinh_over_cosh(a: f64, b: f64) -> f64 {
    ((a - b).exp() - (-a - b).exp()) / (1.0 + (-2.0 * b).exp())
}

/// cosh(a)/cosh(b) for b ≥ 0 without overflow.
pub(crate) fn cosh_over_cosh(a: f64, b: f64) -> f64 {
    ((a - b).exp() + (-a - b).exp()) / (1.0 + (-2.0 * b).exp())
}

/// Section and connection data of the composite beam.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CompositeBeam {
    /// Span [mm].
    pub length: f64,
    /// Steel axial rigidity EA_a [N].
    pub ea_a: f64,
    /// Steel flexural rigidity EI_a [N·mm²].
    pub ei_a: f64,
    /// Slab axial rigidity EA_b [N].
    pub ea_b: f64,
    /// Slab flexural rigidity EI_b [N·mm²].
    pub ei_b: f64,
    /// Centroid-to-centroid distance d = h_a + h_b [mm].
    pub d: f64,
    /// Connection stiffness k [N/mm²].
    pub k: f64,
}

impl CompositeBeam {
    /// EA* [N].
    pub fn ea_star(&self) -> f64 {
        1.0 / (1.0 / self.ea_a + 1.0 / self.ea_b)
    }

    /// EI₀ = EI_a + EI_b [N·mm²] (no interaction).
    pub fn ei_0(&self) -> f64 {
        self.ei_a + self.ei_b
    }

    /// EI∞ = EI₀ + EA* d² [N·mm²] (full interaction).
    pub fn ei_inf(&self) -> f64 {
        self.ei_0() + self.ea_star() * self.d * self.d
    }

    /// α [1/mm].
    pub fn alpha(&self) -> f64 {
        (self.k * self.ei_inf() / (self.ea_star() * self.ei_0())).sqrt()
    }

    /// c = d EA* / EI∞ [1/mm].
    pub fn c(&self) -> f64 {
        self.d * self.ea_star() / self.ei_inf()
    }

    /// Point load P [N] (downward) at mid-span: deflection w(x) [mm], downward positive.
    pub fn point_deflection(&self, p: f64, x: f64) -> f64 {
        let (l, a, c) = (self.length, self.alpha(), self.c());
        let x = x.min(l - x);
        p * x * (3.0 * l * l - 4.0 * x * x) / (48.0 * self.ei_inf())
            + c * c * p / (2.0 * self.k) * (x - sinh_over_cosh(a * x, a * l / 2.0) / a)
    }

    /// Point load at mid-span: slip s(x) [mm] (negative near x = 0).
    pub fn point_slip(&self, p: f64, x: f64) -> f64 {
        let (l, a, c) = (self.length, self.alpha(), self.c());
        let (xs, sign) = if x <= l / 2.0 { (x, 1.0) } else { (l - x, -1.0) };
        -sign * c * p / (2.0 * self.k) * (1.0 - cosh_over_cosh(a * xs, a * l / 2.0))
    }

    /// Point load at mid-span: steel axial force F(x) [N] (tension).
    pub fn point_steel_force(&self, p: f64, x: f64) -> f64 {
        let (l, a, c) = (self.length, self.alpha(), self.c());
        let x = x.min(l - x);
        c * p / 2.0 * (x - sinh_over_cosh(a * x, a * l / 2.0) / a)
    }

    /// Uniform load q [N/mm] (downward): deflection w(x) [mm].
    pub fn uniform_deflection(&self, q: f64, x: f64) -> f64 {
        let (l, a, c) = (self.length, self.alpha(), self.c());
        q * x * (l.powi(3) - 2.0 * l * x * x + x.powi(3)) / (24.0 * self.ei_inf())
            + c * c * q / self.k
                * (x * (l - x) / 2.0 - (1.0 - cosh_over_cosh(a * (x - l / 2.0), a * l / 2.0)) / (a * a))
    }

    /// Uniform load: slip s(x) [mm].
    pub fn uniform_slip(&self, q: f64, x: f64) -> f64 {
        let (l, a, c) = (self.length, self.alpha(), self.c());
        -c * q / self.k * ((l / 2.0 - x) + sinh_over_cosh(a * (x - l / 2.0), a * l / 2.0) / a)
    }

    /// Point load P at mid-span, full interaction: w(L/2) = P L³ / (48 EI∞).
    pub fn point_deflection_full(&self, p: f64) -> f64 {
        p * self.length.powi(3) / (48.0 * self.ei_inf())
    }

    /// Point load P at mid-span, no interaction: w(L/2) = P L³ / (48 EI₀).
    pub fn point_deflection_none(&self, p: f64) -> f64 {
        p * self.length.powi(3) / (48.0 * self.ei_0())
    }
}
