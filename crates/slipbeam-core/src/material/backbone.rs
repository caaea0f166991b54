//! Plasticity with isotropic hardening along a backbone curve σ_b(ε) given for ε ≥ 0 and used
//! symmetrically: the monotonic response follows the backbone, unloading and reloading are
//! linear with the stiffness k₀, and reverse yielding starts at the stress reached (isotropic
//! hardening). Used for trilinear steel, multilinear laws (push-out curves, test data) and the
//! Ollgaard stud law.
//!
//! Return mapping (exact, explicit in 1-D): with α the accumulated plastic strain and s* the
//! backbone strain reached (α = s* − σ_b(s*)/k₀), a trial stress σ_tr = k₀(ε − ε_p) beyond
//! σ_b(s*_n) gives s* = α_n + |σ_tr|/k₀, σ = sign(σ_tr) σ_b(s*), tangent σ_b'(s*),
//! ε_p += sign(σ_tr)(α − α_n). It needs σ_b' ≤ k₀ everywhere (dα/ds* = 1 − σ_b'/k₀ ≥ 0: the
//! plastic strain never decreases while loading), so k₀ is the **steepest slope of the curve**
//! ([`Backbone::stiffest`]):
//! * a curve whose first segment is its steepest (every concave curve: the Ollgaard law,
//!   trilinear steel, the usual push-out curve) is elastic with k₀ up to its first point, the
//!   elastic limit s_y;
//! * a measured curve whose first segment is less steep than a later one (a push-out curve read
//!   off a chart, coarse near the origin; a seating slip) is taken as measured: first loading
//!   follows the points exactly, unloading and reloading use the steepest slope k₀, and the law
//!   is plastic from the first load (s_y = 0: a slip on the first segment is partly permanent,
//!   and the point reports `yielded`). The model says so in a note
//!   ([`Backbone::soft_start_note`]). Against the curve made valid by hand (the first point
//!   raised onto the line k₀ ε): both have k₀ and agree from the second point x₂ on, so once a
//!   first loading has passed x₂ they hold the same state (s* ≥ x₂, α = s* − σ_b(s*)/k₀) and
//!   respond alike on any path after it; before x₂, and on paths that reverse before it, they
//!   differ.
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
    /// The curve through the points [ε, σ] of a model file.
    pub fn from_points(points: &[[f64; 2]]) -> Self {
        Self::Points(points.iter().map(|p| (p[0], p[1])).collect())
    }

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

    /// The law's stiffness k₀ (the steepest slope of the curve) and its elastic limit s_y (the
    /// strain up to which the curve is the line k₀ ε: the first point of a concave curve, 0 for
    /// a curve that starts less steep than it later becomes). The Ollgaard curve is concave
    /// (1 − e^{−βε} is concave and increasing and x^α with α ≤ 1 concave), so its steepest slope
    /// is its linear start σ_b(s₀)/s₀.
    fn stiffest(&self) -> (f64, f64) {
        match self {
            Self::Points(pts) => {
                let Some(&(x1, y1)) = pts.first() else {
                    return (0.0, 0.0);
                };
                let first = y1 / x1;
                let later = pts
                    .windows(2)
                    .map(|w| (w[1].1 - w[0].1) / (w[1].0 - w[0].0))
                    .fold(f64::NEG_INFINITY, f64::max);
                if later <= first {
                    (first, x1)
                } else {
                    (later, 0.0)
                }
            }
            &Self::Ollgaard { s0, .. } => (self.eval(s0).0 / s0, s0),
        }
    }

    /// For a curve through points whose first segment is less steep than a later one, the note
    /// that says how it is read (module docs): its first slope y₁/x₁, its steepest slope k₀ and
    /// the point that ends the steepest segment; `None` for a concave start and for the
    /// Ollgaard curve.
    pub fn soft_start_note(&self) -> Option<String> {
        let Self::Points(pts) = self else { return None };
        let (k0, sy) = self.stiffest();
        if sy > 0.0 || pts.is_empty() {
            return None;
        }
        let steepest = (1..pts.len())
            .find(|&i| (pts[i].1 - pts[i - 1].1) / (pts[i].0 - pts[i - 1].0) == k0)
            .unwrap_or(1);
        Some(format!(
            "the first segment (slope {}) is less steep than a later one (slope {} up to point \
             [{steepest}]); read as measured: first loading follows the points, unloading and \
             reloading use the steepest slope {}, and the law is plastic from the first load (a \
             part of every slip or strain is permanent; the points report yielded)",
            crate::check::significant(pts[0].1 / pts[0].0),
            crate::check::significant(k0),
            crate::check::significant(k0)
        ))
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
    /// stress, stresses ≥ 0); k₀ and s_y by [`Backbone::stiffest`].
    pub fn new(curve: Backbone) -> Self {
        let (k0, sy) = curve.stiffest();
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

    /// The strain where the backbone's elastic part ends (ε_y = f_y/E of trilinear steel; 0 for
    /// a curve that starts less steep than it later becomes).
    pub fn elastic_limit(&self) -> f64 {
        self.sy
    }

    /// The stress of the backbone at [`BackbonePlasticity::elastic_limit`] (f_y of trilinear
    /// steel).
    pub fn elastic_limit_stress(&self) -> f64 {
        self.curve.eval(self.sy).0
    }

    /// k₀: the unloading stiffness, the steepest slope of the curve (its first slope for a
    /// concave curve).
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

    /// A push-out curve read off a chart: the first segment (slope 300) is less steep than the
    /// second (350), refused before issue 20. Read as measured (module docs): k₀ = 350, s_y = 0.
    fn measured() -> UniaxialLaw {
        UniaxialLaw::Backbone(BackbonePlasticity::new(Backbone::Points(vec![
            (0.1, 30.0),
            (0.2, 65.0),
            (1.0, 100.0),
        ])))
    }

    /// The same curve made valid by hand: the first point raised onto the steepest line,
    /// 350·0.1 = 35 (slopes 350, 300, 43.75: the first the steepest).
    fn made_concave() -> UniaxialLaw {
        UniaxialLaw::Backbone(BackbonePlasticity::new(Backbone::Points(vec![
            (0.1, 35.0),
            (0.2, 65.0),
            (1.0, 100.0),
        ])))
    }

    /// Hand calculation of the measured curve: first loading on the points (σ(0.05) = 15,
    /// σ(0.15) = 47.5, σ(0.5) = 65 + 43.75·0.3 = 78.125 with tangents 300, 350, 43.75), already
    /// plastic at 0.05 (α = 0.05 − 15/350 = 0.0071429); unloading from 0.15 with 350 (σ(0.1) =
    /// 47.5 − 17.5 = 30) to zero stress at ε_p = 0.15 − 47.5/350 = 0.0142857; the virgin tangent
    /// and the reported initial stiffness k₀ = 350.
    #[test]
    fn measured_curve_by_hand() {
        let law = measured();
        let UniaxialLaw::Backbone(b) = &law else { unreachable!() };
        assert_eq!((b.initial_stiffness(), b.elastic_limit()), (350.0, 0.0));
        let v = UniState::default();
        let st = Increment::STATIC;
        for (eps, sig, tan) in [(0.05, 15.0, 300.0), (0.15, 47.5, 350.0), (0.5, 78.125, 43.75)] {
            let s = law.trial(&v, eps, &st);
            assert!(
                (s.sig - sig).abs() < 1e-12 && (s.tan - tan).abs() < 1e-9,
                "{eps}: {s:?}"
            );
        }
        let s = law.trial(&v, 0.05, &st);
        assert!((s.v[1] - (0.05 - 15.0 / 350.0)).abs() < 1e-15, "{s:?}");
        let top = law.trial(&v, 0.15, &st);
        let down = law.trial(&top, 0.1, &st);
        assert!((down.sig - 30.0).abs() < 1e-12 && down.tan == 350.0, "{down:?}");
        let zero = law.trial(&top, 0.15 - 47.5 / 350.0, &st);
        assert!(zero.sig.abs() < 1e-12, "{zero:?}");
        assert_eq!(law.trial(&v, 0.0, &st).tan, 350.0);
    }

    /// Where both are valid the measured curve and the one made valid by hand give the same
    /// response bit for bit: along a cyclic path whose first loading goes beyond the second point
    /// (0.2), with reversals to both sides (isotropic hardening keeps s* ≥ 0.2, where the curves
    /// agree); before it they differ (σ(0.15) = 47.5 against 35 + 300·0.05 = 50), and so do
    /// paths that reverse before it. By hand, 0.05 → −0.05 → 0.5: measured, plastic at 0.05
    /// (α = 0.05 − 15/350 = 0.0071429), reverse yield at −0.05 (σ_tr = −350·0.0571429 = −20 beyond
    /// 15: s* = 0.0071429 + 20/350 = 0.0642857, α = 0.0642857 − 300·0.0642857/350 = 0.0091837,
    /// ε_p = 0.0071429 − 0.0020408 = 0.0051020), then s* = 0.0091837 + 350·0.494898/350 = 0.504082,
    /// σ = 65 + 43.75·0.304082 = 78.3036; made valid, elastic to ±17.5, then s* = 175/350 = 0.5,
    /// σ = 78.125.
    #[test]
    fn measured_and_made_valid_agree_once_past_the_second_point() {
        let (m, c) = (measured(), made_concave());
        let st = Increment::STATIC;
        let along =
            |law: &UniaxialLaw, path: &[f64]| path.iter().fold(law.initial_state(), |s, &e| law.trial(&s, e, &st)).sig;
        let early = [0.05, -0.05, 0.5];
        assert!((along(&m, &early) - 78.3036).abs() < 1e-4, "{}", along(&m, &early));
        assert!((along(&c, &early) - 78.125).abs() < 1e-12, "{}", along(&c, &early));
        let (mut sm, mut sc) = (m.initial_state(), c.initial_state());
        assert!((m.trial(&sm, 0.15, &st).sig - 47.5).abs() < 1e-12);
        assert!((c.trial(&sc, 0.15, &st).sig - 50.0).abs() < 1e-12);
        for eps in [0.25, 0.6, 0.3, -0.2, -0.9, -0.4, 0.1, 1.4, 0.0] {
            sm = m.trial(&sm, eps, &st);
            sc = c.trial(&sc, eps, &st);
            assert_eq!((sm.sig, sm.tan), (sc.sig, sc.tan), "at {eps}");
            assert_eq!((sm.v[0], sm.v[1]), (sc.v[0], sc.v[1]), "at {eps}");
        }
    }

    /// The measured curve's tangents against central differences along cyclic slips, and the
    /// dissipation never decreasing along them (hand: loaded on the first segment to 0.1, W =
    /// ½·30·0.1 = 1.5, ψ = 30²/(2·350), D = 1.5 − 1.285714 = 0.214286).
    #[test]
    fn measured_curve_tangents_and_dissipation() {
        let law = measured();
        let path = [0.05, 0.15, 0.12, 0.4, 0.3, -0.1, -0.5, 0.2, 1.5];
        check_path(&law, &path, 1e-7, 1e-5);
        check_revert(&law, &path);
        super::super::testing::check_stored_energy(&law, &path, 20);
        let d = super::super::testing::check_stored_energy(&law, &[0.1], 20);
        assert!((d - (1.5 - 900.0 / 700.0)).abs() < 1e-12, "{d}");
    }

    /// The note of a curve that starts less steep, with its slopes and the point that ends the
    /// steepest segment; none for a concave start or the Ollgaard curve.
    #[test]
    fn soft_start_note() {
        let note = Backbone::from_points(&[[0.1, 30.0], [0.2, 65.0], [1.0, 100.0]]).soft_start_note();
        let note = note.expect("a soft start");
        assert!(
            note.contains("slope 300)") && note.contains("slope 350 up to point [1]"),
            "{note}"
        );
        assert!(Backbone::from_points(&[[0.1, 35.0], [0.2, 65.0]])
            .soft_start_note()
            .is_none());
        let ollgaard = Backbone::Ollgaard {
            du: 255.0,
            beta: 0.709,
            alpha: 0.4,
            s0: 0.03,
        };
        assert!(ollgaard.soft_start_note().is_none());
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
