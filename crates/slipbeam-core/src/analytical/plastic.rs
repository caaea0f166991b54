//! Rigid-plastic resistances (stress blocks), EN 1994-1-1 §6.2.1.2 and §6.2.1.3, for a steel
//! I-section (layer a) under a concrete slab (layer b) in sagging bending.
//!
//! Full connection: the slab carries N_c = min(N_a, N_c,f) with N_c,f = 0.85 f_c b h_c (concrete
//! block 0.85 f_c over the compressed depth, tension neglected) and N_a = A_a f_y.
//! * Plastic neutral axis in the slab (N_a ≤ N_c,f): x = N_a/(0.85 f_c b),
//!   M_pl = N_a (h_a,tot/2 + h_c − x/2).
//! * In the steel: the slab is fully compressed; the steel balances with a compressed part of
//!   its own (found numerically on the fibre-free section geometry).
//!
//! Partial connection (ductile connectors, N_c = η N_c,f):
//! * linear interpolation (§6.2.1.3(5)): M = M_pl,a + η (M_pl − M_pl,a);
//! * the equilibrium (stress-block) method with N_c = η N_c,f is given by
//!   [`CompositeSection::moment_with_slab_force`].
//!
//! Units: N, mm, MPa; moments N·mm.

/// Geometry and strengths of the composite section.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CompositeSection {
    /// Steel depth h [mm].
    pub h: f64,
    /// Flange width b [mm].
    pub b: f64,
    /// Web thickness [mm].
    pub tw: f64,
    /// Flange thickness [mm].
    pub tf: f64,
    /// Root radius [mm].
    pub r: f64,
    /// Steel yield stress [MPa].
    pub fy: f64,
    /// Slab width [mm].
    pub slab_width: f64,
    /// Slab depth h_c [mm].
    pub slab_depth: f64,
    /// Concrete strength used in the block (f_cd, or f_cm for mean-value comparisons) [MPa].
    pub fc: f64,
}

impl CompositeSection {
    /// Steel area including the root fillets [mm²].
    pub fn steel_area(&self) -> f64 {
        2.0 * self.b * self.tf + (self.h - 2.0 * self.tf) * self.tw + (4.0 - std::f64::consts::PI) * self.r * self.r
    }

    /// Plastic modulus of the steel section W_pl [mm³] (strips plus fillets).
    pub fn steel_plastic_modulus(&self) -> f64 {
        let (h, b, tw, tf, r) = (self.h, self.b, self.tw, self.tf, self.r);
        let hw = h - 2.0 * tf;
        let pi = std::f64::consts::PI;
        let e = (10.0 - 3.0 * pi) / (12.0 - 3.0 * pi) * r;
        2.0 * b * tf * (h - tf) / 2.0 + tw * hw * hw / 4.0 + 4.0 * (1.0 - pi / 4.0) * r * r * (hw / 2.0 - e)
    }

    /// M_pl,a = W_pl f_y [N·mm].
    pub fn steel_plastic_moment(&self) -> f64 {
        self.steel_plastic_modulus() * self.fy
    }

    /// N_c,f = 0.85 f_c b h_c [N].
    pub fn slab_capacity(&self) -> f64 {
        0.85 * self.fc * self.slab_width * self.slab_depth
    }

    /// Full-connection plastic moment [N·mm].
    pub fn plastic_moment(&self) -> f64 {
        self.moment_with_slab_force(self.steel_area() * self.fy)
    }

    /// EC4 §6.2.1.3(5) linear interpolation for the degree of connection η ∈ [0, 1].
    pub fn linear_interpolation(&self, eta: f64) -> f64 {
        let ma = self.steel_plastic_moment();
        ma + eta.clamp(0.0, 1.0) * (self.plastic_moment() - ma)
    }

    /// Stress-block moment about the top of the slab when the slab carries the compression
    /// `nc` ≤ min(N_a, N_c,f): block depth x = N_c/(0.85 f_c b) from the slab top; the steel
    /// (top at depth h_c) carries tension N_a − N_c,a and compression N_c,a with N_c − N_a +
    /// 2 N_c,a·… solved by bisection on the steel's plastic neutral axis.
    pub fn moment_with_slab_force(&self, nc: f64) -> f64 {
        let na = self.steel_area() * self.fy;
        let nc = nc.clamp(0.0, na.min(self.slab_capacity()));
        let x = nc / (0.85 * self.fc * self.slab_width);
        let slab_moment = nc * x / 2.0; // compression resultant at x/2 below the top
                                        // steel: compressed above depth z (measured from the steel top), tension below;
                                        // equilibrium: C_s − T_s + nc = 0 with C_s = f_y A(z), T_s = f_y (A − A(z))
        let target = (na - nc) / (2.0 * self.fy); // area in compression
        let (mut lo, mut hi) = (0.0, self.h);
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            if self.area_above(mid) < target {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        let z = 0.5 * (lo + hi);
        // moments about the slab top (sagging positive): tension × depth − compression × depth
        let (a_c, s_c) = self.area_and_moment_above(z);
        let (a_t, s_t) = {
            let (a, s) = self.area_and_moment_above(self.h);
            (a - a_c, s - s_c)
        };
        let d0 = self.slab_depth;
        self.fy * (s_t + a_t * d0) - self.fy * (s_c + a_c * d0) - slab_moment
    }

    fn area_above(&self, z: f64) -> f64 {
        self.area_and_moment_above(z).0
    }

    /// Area of the steel between its top and depth z, and its first moment about the steel top
    /// (fillets lumped at their centroids, as in the fibre model).
    fn area_and_moment_above(&self, z: f64) -> (f64, f64) {
        let (h, b, tw, tf, r) = (self.h, self.b, self.tw, self.tf, self.r);
        let strip = |from: f64, to: f64, width: f64| -> (f64, f64) {
            let (a, c) = (from.max(0.0).min(z), to.min(z));
            if c <= a {
                (0.0, 0.0)
            } else {
                (width * (c - a), width * (c * c - a * a) / 2.0)
            }
        };
        let pi = std::f64::consts::PI;
        let e = (10.0 - 3.0 * pi) / (12.0 - 3.0 * pi) * r;
        let af = 2.0 * (1.0 - pi / 4.0) * r * r;
        let mut parts = vec![strip(0.0, tf, b), strip(tf, h - tf, tw), strip(h - tf, h, b)];
        for depth in [tf + e, h - tf - e] {
            if depth <= z {
                parts.push((af, af * depth));
            }
        }
        parts.iter().fold((0.0, 0.0), |acc, p| (acc.0 + p.0, acc.1 + p.1))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ipe400() -> CompositeSection {
        CompositeSection {
            h: 400.0,
            b: 180.0,
            tw: 8.6,
            tf: 13.5,
            r: 21.0,
            fy: 235.0,
            slab_width: 800.0,
            slab_depth: 100.0,
            fc: 38.0,
        }
    }

    /// Hand calculation: A = 8446 mm², N_a = 1.9848 MN < N_c,f = 0.85·38·800·100 = 2.584 MN ⇒
    /// PNA in the slab, x = 1.9848e6/25840 = 76.81 mm, M_pl = N_a (200 + 100 − 38.41) = 519.2 kN m.
    #[test]
    fn plastic_neutral_axis_in_the_slab() {
        let s = ipe400();
        assert!((s.steel_area() - 8446.4).abs() < 0.5);
        let na = s.steel_area() * 235.0;
        let x = na / (0.85 * 38.0 * 800.0);
        let hand = na * (200.0 + 100.0 - x / 2.0);
        assert!(
            (s.plastic_moment() / hand - 1.0).abs() < 1e-9,
            "{} vs {hand}",
            s.plastic_moment()
        );
        assert!((s.plastic_moment() - 519.2e6).abs() < 0.2e6);
    }

    /// No connection: the steel alone, M = W_pl f_y (IPE400: W_pl = 1307 cm³ tabulated).
    #[test]
    fn zero_slab_force_is_the_steel_plastic_moment() {
        let s = ipe400();
        assert!((s.moment_with_slab_force(0.0) / s.steel_plastic_moment() - 1.0).abs() < 1e-6);
        assert!((s.steel_plastic_modulus() / 1.307e6 - 1.0).abs() < 2e-3);
        // the equilibrium method lies above the linear interpolation for 0 < η < 1
        let ncf = s.steel_area() * 235.0;
        let m = s.moment_with_slab_force(0.5 * ncf);
        assert!(m > s.linear_interpolation(0.5) && m < s.plastic_moment());
    }
}
