//! Coupled shear–tension connector: circular interaction (D/D_u)² + (V/V_u)² ≤ r(γ)²
//! (Takami et al. 1999, [P-Eq.13]) integrated by return mapping — the closest point in the
//! elastic metric, backward Euler — with the consistent (algorithmic) tangent (theory.md §5).
//!
//! Elasticity σ = [D, V] = C(ε − ε_p), ε = [s, g], C = diag(k_s, k_v*), k_v* = k_v while the
//! elastic gap g − g_p > 0 (the stud in tension). In compression the stud is not loaded:
//! V = k_c (g − g_p) with k_c = `compression_stiffness`, outside the interaction (0 when
//! non-penetration contact carries the compression; the bilateral k_v until then), and the
//! return mapping acts on D alone.
//! Yield φ(σ) = √(σᵀAσ) ≤ r(γ), A = diag(1/D_u², 1/V_u²); associative flow ε̇_p = γ̇ Aσ/φ.
//! Perfect plasticity r ≡ 1; isotropic hardening r = min(1, r₀ + H_r γ).
//! Return (A, C diagonal): D = D_tr/(1 + μk_s/D_u²), V = V_tr/(1 + μk_v*/V_u²), μ = Δγ/φ, with
//! φ(μ) = r(γ_n + Δγ): solved by Newton in μ (perfect plasticity, monotone from μ = 0) or
//! bisection in Δγ (hardening).
//! Tangent: Ξ = (C⁻¹ + Δγ (A − nnᵀ)/φ)⁻¹, C_alg = Ξ − (Ξn)(Ξn)ᵀ/(nᵀΞn + H), H = dr/dγ.
//! Internal variables (committed/trial): s_p, g_p, γ.

use super::Mat2;

/// Parameters of the coupled law.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct CircularInteraction {
    /// Shear stiffness k_s.
    pub ks: f64,
    /// Uplift stiffness k_v (tension).
    pub kv: f64,
    /// Shear strength D_u.
    pub du: f64,
    /// Tensile strength V_u.
    pub vu: f64,
    /// Isotropic hardening (r₀, H_r), or perfect plasticity when `None`.
    pub hardening: Option<(f64, f64)>,
    /// Stiffness in compression (g − g_p ≤ 0), outside the interaction.
    pub compression_stiffness: f64,
}

/// State of the coupled law.
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize, serde::Deserialize)]
pub struct CoupledState {
    /// Slip and gap.
    pub eps: [f64; 2],
    /// Forces [D, V].
    pub sig: [f64; 2],
    /// Consistent tangent.
    pub tan: Mat2,
    /// Plastic slip, plastic gap, accumulated plastic multiplier γ.
    pub plastic: [f64; 3],
}

impl CircularInteraction {
    fn r(&self, gamma: f64) -> (f64, f64) {
        match self.hardening {
            None => (1.0, 0.0),
            Some((r0, hr)) => {
                let r = r0 + hr * gamma;
                if r < 1.0 {
                    (r, hr)
                } else {
                    (1.0, 0.0)
                }
            }
        }
    }

    /// The virgin state.
    pub fn initial_state(&self) -> CoupledState {
        self.trial(&CoupledState::default(), 0.0, 0.0)
    }

    /// Trial state at slip `s` and gap `g` from the committed state `c`.
    pub fn trial(&self, c: &CoupledState, s: f64, g: f64) -> CoupledState {
        let [sp, gp, gamma_n] = c.plastic;
        let kv = if g - gp > 0.0 { self.kv } else { 0.0 };
        let (dtr, vtr) = (self.ks * (s - sp), kv * (g - gp));
        // compression: carried outside the interaction (contact, or the bilateral spring)
        let (vc, kc) = if kv == 0.0 {
            (self.compression_stiffness * (g - gp), self.compression_stiffness)
        } else {
            (0.0, 0.0)
        };
        let phi_tr = ((dtr / self.du).powi(2) + (vtr / self.vu).powi(2)).sqrt();
        let (rn, _) = self.r(gamma_n);
        if phi_tr <= rn {
            return CoupledState {
                eps: [s, g],
                sig: [dtr, vtr + vc],
                tan: [[self.ks, 0.0], [0.0, kv + kc]],
                plastic: c.plastic,
            };
        }
        let (a, b) = (self.ks / (self.du * self.du), kv / (self.vu * self.vu));
        let phi =
            |mu: f64| ((dtr / self.du / (1.0 + mu * a)).powi(2) + (vtr / self.vu / (1.0 + mu * b)).powi(2)).sqrt();
        let (mu, dgamma) = match self.hardening {
            None => {
                // F(μ) = φ(μ)² − 1, convex decreasing: Newton from 0 converges monotonically
                let mut mu = 0.0;
                for _ in 0..100 {
                    let (x, y) = (1.0 + mu * a, 1.0 + mu * b);
                    let (pd, pv) = ((dtr / self.du).powi(2), (vtr / self.vu).powi(2));
                    let f = pd / (x * x) + pv / (y * y) - 1.0;
                    let df = -2.0 * pd * a / (x * x * x) - 2.0 * pv * b / (y * y * y);
                    let step = f / df;
                    mu -= step;
                    if step.abs() <= 1e-15 * mu.abs().max(1e-300) {
                        break;
                    }
                }
                (mu, mu)
            }
            Some(_) => {
                // R(Δγ) = φ(Δγ/r(γ_n+Δγ)) − r(γ_n+Δγ): bisection on a bracket
                let res = |dg: f64| {
                    let (r, _) = self.r(gamma_n + dg);
                    phi(dg / r) - r
                };
                let (mut lo, mut hi) = (0.0, 1.0);
                while res(hi) > 0.0 && hi < 1e300 {
                    hi *= 2.0;
                }
                for _ in 0..200 {
                    let mid = 0.5 * (lo + hi);
                    if res(mid) > 0.0 {
                        lo = mid;
                    } else {
                        hi = mid;
                    }
                }
                let dg = 0.5 * (lo + hi);
                (dg / self.r(gamma_n + dg).0, dg)
            }
        };
        let (d, v) = (dtr / (1.0 + mu * a), vtr / (1.0 + mu * b));
        let gamma = gamma_n + dgamma;
        let (r, h) = self.r(gamma);
        let plastic = [
            sp + mu * d / (self.du * self.du),
            gp + mu * v / (self.vu * self.vu),
            gamma,
        ];
        let mut tan = self.algorithmic_tangent(d, v, kv, dgamma, r, h);
        tan[1][1] += kc;
        CoupledState {
            eps: [s, g],
            sig: [d, v + vc],
            tan,
            plastic,
        }
    }

    fn algorithmic_tangent(&self, d: f64, v: f64, kv: f64, dgamma: f64, phi: f64, h: f64) -> Mat2 {
        let (a1, a2) = (1.0 / (self.du * self.du), 1.0 / (self.vu * self.vu));
        let n = [a1 * d / phi, a2 * v / phi];
        if kv == 0.0 {
            // pure shear branch: V ≡ 0
            let c11 = if h == 0.0 {
                0.0
            } else {
                self.ks * h / (self.ks * n[0] * n[0] + h)
            };
            return [[c11, 0.0], [0.0, 0.0]];
        }
        // Ξ⁻¹ = C⁻¹ + Δγ (A − n nᵀ)/φ
        let m = [
            [
                1.0 / self.ks + dgamma * (a1 - n[0] * n[0]) / phi,
                -dgamma * n[0] * n[1] / phi,
            ],
            [
                -dgamma * n[0] * n[1] / phi,
                1.0 / kv + dgamma * (a2 - n[1] * n[1]) / phi,
            ],
        ];
        let det = m[0][0] * m[1][1] - m[0][1] * m[1][0];
        let xi = [[m[1][1] / det, -m[0][1] / det], [-m[1][0] / det, m[0][0] / det]];
        let xn = [xi[0][0] * n[0] + xi[0][1] * n[1], xi[1][0] * n[0] + xi[1][1] * n[1]];
        let den = n[0] * xn[0] + n[1] * xn[1] + h;
        [
            [xi[0][0] - xn[0] * xn[0] / den, xi[0][1] - xn[0] * xn[1] / den],
            [xi[1][0] - xn[1] * xn[0] / den, xi[1][1] - xn[1] * xn[1] / den],
        ]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn law(hardening: Option<(f64, f64)>) -> CircularInteraction {
        CircularInteraction {
            ks: 100.0,
            kv: 300.0,
            du: 50.0,
            vu: 30.0,
            hardening,
            compression_stiffness: 0.0,
        }
    }

    fn rel(a: f64, b: f64) -> f64 {
        (a - b).abs() / b.abs().max(1e-12)
    }

    /// theory.md §5 reference values (k_s = 100, k_v = 300, D_u = 50, V_u = 30, virgin state).
    #[test]
    fn reference_values_of_the_design_notes() {
        let l = law(None);
        let s = l.trial(&CoupledState::default(), 0.8, 0.15);
        assert!(
            rel(s.sig[0], 48.60023276) < 1e-6 && rel(s.sig[1], 7.04884779) < 1e-6,
            "{:?}",
            s.sig
        );
        for (x, y) in s.plastic.iter().zip([0.313998, 0.126504, 16.15207]) {
            assert!(rel(*x, y) < 1e-5, "{:?}", s.plastic);
        }
        let c = [[6.776646, -16.820447], [-16.820447, 41.750363]];
        for i in 0..2 {
            for j in 0..2 {
                assert!(rel(s.tan[i][j], c[i][j]) < 1e-6, "{:?}", s.tan);
            }
        }
        let s = l.trial(&CoupledState::default(), 0.2, 0.4);
        assert!(
            rel(s.sig[0], 14.47721538) < 1e-6 && rel(s.sig[1], 28.71493835) < 1e-6,
            "{:?}",
            s.sig
        );
        for (x, y) in s.plastic.iter().zip([0.055228, 0.304284, 9.53703]) {
            assert!(rel(*x, y) < 1e-5, "{:?}", s.plastic);
        }
        let s = l.trial(&CoupledState::default(), 1.5, -0.1);
        assert!(rel(s.sig[0], 50.0) < 1e-12 && s.sig[1] == 0.0 && s.tan == [[0.0, 0.0], [0.0, 0.0]]);
        // with a compression spring the closed gap carries V = k_c g outside the interaction
        let kc = CircularInteraction {
            compression_stiffness: 300.0,
            ..l
        }
        .trial(&CoupledState::default(), 1.5, -0.1);
        assert!(rel(kc.sig[0], 50.0) < 1e-12 && rel(kc.sig[1], -30.0) < 1e-12 && kc.tan == [[0.0, 0.0], [0.0, 300.0]]);
        assert!(rel(s.plastic[0], 1.0) < 1e-12 && rel(s.plastic[2], 50.0) < 1e-12);
        let h = law(Some((0.6, 2e-5))).trial(&CoupledState::default(), 0.8, 0.15);
        assert!(
            rel(h.sig[0], 29.616088) < 1e-6 && rel(h.sig[1], 2.965022) < 1e-6,
            "{:?}",
            h.sig
        );
    }

    /// The returned state lies on the (hardened) surface, and the tangent matches central
    /// differences, with and without hardening, from virgin and from plastic committed states.
    #[test]
    fn consistency_and_tangent() {
        for hardening in [None, Some((0.6, 2e-5))] {
            let l = CircularInteraction {
                compression_stiffness: 300.0,
                ..law(hardening)
            };
            let mut c = CoupledState::default();
            for (s, g) in [(0.8, 0.15), (1.1, 0.3), (0.9, 0.5), (1.4, 0.2), (1.6, -0.3), (0.2, 0.4)] {
                let t = l.trial(&c, s, g);
                // compression (V < 0) is outside the interaction
                let phi = ((t.sig[0] / 50.0).powi(2) + (t.sig[1].max(0.0) / 30.0).powi(2)).sqrt();
                let (r, _) = l.r(t.plastic[2]);
                if t.plastic != c.plastic {
                    assert!((phi - r).abs() < 1e-10, "off the surface: {phi} vs {r}");
                }
                let hstep = 1e-7;
                for j in 0..2 {
                    let (mut ep, mut em) = ([s, g], [s, g]);
                    ep[j] += hstep;
                    em[j] -= hstep;
                    let (p, m) = (l.trial(&c, ep[0], ep[1]), l.trial(&c, em[0], em[1]));
                    for i in 0..2 {
                        let fd = (p.sig[i] - m.sig[i]) / (2.0 * hstep);
                        assert!(
                            (fd - t.tan[i][j]).abs() < 1e-6 * 300.0,
                            "{hardening:?} ({s}, {g}): C[{i}][{j}] = {} vs {fd}",
                            t.tan[i][j]
                        );
                    }
                }
                c = t;
            }
        }
    }

    /// Pure shear (g ≤ g_p) is the uniaxial elastic–perfectly plastic law (k_s, D_u); pure
    /// tension (s = 0) is the tension-plastic law (k_v, V_u).
    #[test]
    fn pure_shear_and_pure_tension_limits() {
        let l = law(None);
        for s in [0.2, 0.5, 0.7, 2.0] {
            let t = l.trial(&CoupledState::default(), s, 0.0);
            assert!((t.sig[0] - (100.0 * s).min(50.0)).abs() < 1e-12 && t.sig[1] == 0.0);
        }
        for g in [0.05, 0.1, 0.2, 1.0] {
            let t = l.trial(&CoupledState::default(), 0.0, g);
            assert!(
                (t.sig[1] - (300.0 * g).min(30.0)).abs() < 1e-9 && t.sig[0].abs() < 1e-12,
                "{:?}",
                t.sig
            );
        }
    }
}
