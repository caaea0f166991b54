//! Plasticity with isotropic hardening along a backbone curve σ_b(ε) given for ε ≥ 0 and used
//! symmetrically: the monotonic response follows the backbone, unloading and reloading are
//! linear with the initial stiffness k₀, and reverse yielding starts at the stress reached
//! (isotropic hardening). Used for trilinear steel, multilinear laws (push-out curves, test
//! data) and the Ollgaard stud law.
//!
//! Return mapping (exact, explicit in 1-D): with α the accumulated plastic strain and s* the
//! backbone strain reached (α = s* − σ_b(s*)/k₀), a trial stress σ_tr = k₀(ε − ε_p) beyond
//! σ_b(s*_n) gives s* = α_n + |σ_tr|/k₀, σ = sign(σ_tr) σ_b(s*), tangent σ_b'(s*),
//! ε_p += sign(σ_tr)(α − α_n). Requires σ_b' < k₀ beyond the elastic limit s_y.
//!
//! Internal variables: v[0] = ε_p, v[1] = α, v[2] = s* − s_y (0 in the virgin state).

use super::{Increment, UniState};

/// The shape of the backbone for ε ≥ 0.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub enum Backbone {
    /// Piecewise linear through (0, 0) and the points (ε_i, σ_i), constant beyond the last one.
    Points(Vec<(f64, f64)>),
    /// Ollgaard et al. (1971): σ_b = D_u (1 − e^{−β ε})^α for ε ≥ s₀, linear k₀ ε below
    /// with k₀ = σ_b(s₀)/s₀ (removes the infinite initial tangent of α < 1).
    Ollgaard {
        /// Strength D_u.
        du: f64,
        /// β [1/mm].
        beta: f64,
        /// Exponent α (0 < α ≤ 1).
        alpha: f64,
        /// End of the linear start s₀ [mm].
        s0: f64,
    },
}

impl Backbone {
    /// σ_b(ε) and σ_b'(ε), ε ≥ 0.
    fn eval(&self, e: f64) -> (f64, f64) {
        match self {
            Self::Points(pts) => {
                let (mut x0, mut y0) = (0.0, 0.0);
                for &(x1, y1) in pts {
                    if e <= x1 {
                        let slope = (y1 - y0) / (x1 - x0);
                        return (y0 + slope * (e - x0), slope);
                    }
                    (x0, y0) = (x1, y1);
                }
                (y0, 0.0)
            }
            &Self::Ollgaard { du, beta, alpha, s0 } => {
                if e < s0 {
                    let k0 = du * (1.0 - (-beta * s0).exp()).powf(alpha) / s0;
                    return (k0 * e, k0);
                }
                let x = 1.0 - (-beta * e).exp();
                (
                    du * x.powf(alpha),
                    du * alpha * beta * (-beta * e).exp() * x.powf(alpha - 1.0),
                )
            }
        }
    }

    /// End of the initial linear branch s_y.
    fn elastic_limit(&self) -> f64 {
        match self {
            Self::Points(pts) => pts.first().map_or(0.0, |p| p.0),
            Self::Ollgaard { s0, .. } => *s0,
        }
    }
}

/// A backbone law with its initial stiffness.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct BackbonePlasticity {
    curve: Backbone,
    k0: f64,
    sy: f64,
}

impl BackbonePlasticity {
    /// Law with backbone `curve` (validated by the model: increasing strains, positive first
    /// stress, later slopes below the first).
    pub fn new(curve: Backbone) -> Self {
        let sy = curve.elastic_limit();
        let k0 = curve.eval(sy).0 / sy;
        Self { curve, k0, sy }
    }

    /// Trilinear steel: elastic to f_y at ε_y = f_y/E, plateau to ε_sh, hardening E_sh to f_u,
    /// constant beyond.
    pub fn trilinear(e: f64, fy: f64, eps_sh: f64, esh: f64, fu: f64) -> Self {
        let mut pts = vec![(fy / e, fy), (eps_sh, fy)];
        if fu > fy && esh > 0.0 {
            pts.push((eps_sh + (fu - fy) / esh, fu));
        }
        Self::new(Backbone::Points(pts))
    }

    /// The strain where the backbone's elastic part ends (ε_y = f_y/E of trilinear steel).
    pub fn elastic_limit(&self) -> f64 {
        self.sy
    }

    /// k₀.
    pub fn initial_stiffness(&self) -> f64 {
        self.k0
    }

    pub(super) fn trial(&self, c: &UniState, eps: f64, _inc: &Increment) -> UniState {
        let (ep, alpha, s_star) = (c.v[0], c.v[1], self.sy + c.v[2]);
        let sig_tr = self.k0 * (eps - ep);
        let (yield_stress, _) = self.curve.eval(s_star);
        if sig_tr.abs() <= yield_stress {
            return UniState {
                eps,
                sig: sig_tr,
                tan: self.k0,
                v: c.v,
            };
        }
        let sign = sig_tr.signum();
        let s_new = alpha + sig_tr.abs() / self.k0;
        let (sb, dsb) = self.curve.eval(s_new);
        let alpha_new = s_new - sb / self.k0;
        UniState {
            eps,
            sig: sign * sb,
            tan: dsb,
            v: [ep + sign * (alpha_new - alpha), alpha_new, s_new - self.sy],
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::testing::{check_path, check_revert};
    use super::super::{UniState, UniaxialLaw};
    use super::*;

    /// Hand calculation, trilinear S235-like: E = 210 GPa, f_y = 240, ε_sh = 0.012,
    /// E_sh = 4200, f_u = 360. Monotonic: σ(0.02) = 240 + 4200·0.008 = 273.6; σ(0.06) = 360
    /// (cap reached at ε = 0.012 + 120/4200 = 0.04057). Unloading from 0.02 by 0.002: elastic,
    /// σ = 273.6 − 420 = −146.4. Reverse yield at −273.6 (isotropic): at ε = 0.02 − 0.003 … the
    /// stress is bounded by −273.6 − hardening.
    #[test]
    fn trilinear_hand_calculation() {
        let l = BackbonePlasticity::trilinear(210000.0, 240.0, 0.012, 4200.0, 360.0);
        let s = l.trial(&UniState::default(), 0.02, &Increment::STATIC);
        assert!((s.sig - 273.6).abs() < 1e-9, "{}", s.sig);
        assert!((s.tan - 4200.0).abs() < 1e-9);
        assert!((l.trial(&UniState::default(), 0.06, &Increment::STATIC).sig - 360.0).abs() < 1e-9);
        let u = l.trial(&s, 0.018, &Increment::STATIC);
        assert!((u.sig + 146.4).abs() < 1e-9, "{}", u.sig);
        // plateau: yielded at 0.005 stays at f_y with zero tangent
        let p = l.trial(&UniState::default(), 0.005, &Increment::STATIC);
        assert!((p.sig - 240.0).abs() < 1e-9 && p.tan == 0.0);
        // reverse loading far enough yields at the hardened stress −273.6 first
        let r = l.trial(&s, 0.02 - 547.2 / 210000.0 - 1e-9, &Increment::STATIC);
        assert!((r.sig + 273.6).abs() < 1e-3, "{}", r.sig);
    }

    #[test]
    fn tangents_match_finite_differences_with_reversals() {
        let laws = [
            UniaxialLaw::Backbone(BackbonePlasticity::trilinear(210000.0, 240.0, 0.012, 4200.0, 360.0)),
            UniaxialLaw::Backbone(BackbonePlasticity::new(Backbone::Points(vec![
                (0.5, 50.0),
                (2.0, 80.0),
                (6.0, 60.0),
            ]))),
            UniaxialLaw::Backbone(BackbonePlasticity::new(Backbone::Ollgaard {
                du: 255.0,
                beta: 0.709,
                alpha: 0.4,
                s0: 0.03,
            })),
        ];
        let steel = [
            0.0005, 0.002, 0.006, 0.015, 0.03, 0.028, 0.0, -0.02, -0.05, -0.01, 0.02, 0.05,
        ];
        let slip = [0.01, 0.2, 0.7, 1.5, 3.0, 2.5, 0.0, -1.0, -4.0, -3.5, 1.0, 7.0];
        check_path(&laws[0], &steel, 1e-9, 1e-6);
        check_revert(&laws[0], &steel);
        for law in &laws[1..] {
            check_path(law, &slip, 1e-7, 1e-5);
            check_revert(law, &slip);
        }
    }

    /// Ollgaard in SI (theory.md §4.4): D(s) = D_u (1 − e^{−0.709 s})^0.4; at s = 2 mm:
    /// (1 − e^{−1.418})^0.4 = 0.75782^0.4 = 0.89499 → D = 228.22 N/mm for D_u = 255.
    #[test]
    fn ollgaard_value() {
        let l = BackbonePlasticity::new(Backbone::Ollgaard {
            du: 255.0,
            beta: 0.709,
            alpha: 0.4,
            s0: 0.03,
        });
        let d = l.trial(&UniState::default(), 2.0, &Increment::STATIC).sig;
        let exact = 255.0 * (1.0 - (-0.709_f64 * 2.0).exp()).powf(0.4);
        assert!((d - exact).abs() < 1e-9 && (d - 228.22).abs() < 0.01, "{d}");
    }
}
