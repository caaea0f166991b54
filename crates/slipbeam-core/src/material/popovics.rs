//! Concrete after Popovics (1973): the compression curve of S. Popovics, "A numerical approach to
//! the complete stress-strain curve of concrete", Cement and Concrete Research 3(5):583–599,
//! 1973, with the unloading/reloading rules and the tension branch of the EC2 law
//! ([`super::concrete`], shared code). Compression negative, tension positive; the parameters
//! f_c, ε_c, ε_cu are magnitudes.
//!
//! Envelope in compression (c = −ε ≥ 0, x = c/ε_c):
//!
//! p(c) = f_c x n / (n − 1 + x^n),   dp/dc = (f_c/ε_c) n (n − 1) (1 − x^n) / (n − 1 + x^n)²,
//!
//! with n = E_c/(E_c − E_sec), E_sec = f_c/ε_c. This n (the form used with Popovics' curve by
//! Mander, Priestley & Park 1988, J. Struct. Eng. 114(8):1804–1826, Eqs. 3–6) makes the initial
//! slope of the curve E_sec n/(n − 1) equal to the given E_c, so that the curve, the tension
//! branch and the unloading lines share one modulus, and it is free of units. Popovics' own
//! n = 0.4·10⁻³ f_c[psi] + 1 (= 0.058 f_c[MPa] + 1) fixes n by the strength alone, and then the
//! initial slope is not the E_c of the model. The curve passes through (ε_c, f_c) with zero slope
//! and decays towards zero beyond (no residual); it needs E_c > E_sec (n > 1).
//!
//! Unloading and reloading: linear with E₀ = E_c (the initial slope) to zero stress at
//! ε_pl = ε_min − σ(ε_min)/E_c ≤ 0 (the curve lies below its initial tangent). Tension, measured
//! from ε_pl: linear E_c to f_ct, then linear softening to zero at `softening_factor`·ε_cr (or
//! nothing); once cracked, secant to ε_pl. Status: cracked beyond ε_cr = f_ct/E_c, crushed beyond
//! ε_cu (reporting only: the curve itself goes on).
//!
//! With a crack band ([`super::crack_band`], the default of the model file) the curve is kept
//! up to the peak and followed by a line to zero stress, and the tension line ends at
//! ε_tu = 2 G_F/(f_ct L_p): both sized by the fracture energies over the point's crack band L_p,
//! the length of its element ([`Popovics::at_length`], [`super::crack_band::band_length`]).
//!
//! Parameters left out follow from EN 1992-1-1 Table 3.1 ([`super::ec2_table_3_1`]) at
//! f_cm = f_c: E_c = 1.05 E_cm (the tangent modulus of EN 1992-1-1 §3.1.4(2), also the initial
//! slope of the EC2 curve), ε_c = ε_c1, ε_cu = ε_cu1 (but not below ε_c), f_ct = f_ctm. Units:
//! MPa, strains dimensionless.
//!
//! Internal variables: those of the shared rules (v[0] = ε_min ≤ 0, v[1] = largest tensile
//! strain from ε_pl).

use super::concrete::{concrete_status, hysteresis, regularised, stored_energy, ConcreteTension};
use super::crack_band::{self, softening_line, CrackBand, Limited, RegularisationSpec, SofteningLaw};
use super::{ec2_table_3_1, Increment, Status, TensionBranch, TensionSpec, UniState, UniaxialLaw};
use crate::check::Checker;
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// Popovics concrete parameters.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Popovics {
    /// Peak compressive stress f_c [MPa] (magnitude, > 0).
    pub fc: f64,
    /// Initial tangent modulus E_c [MPa] (> f_c/ε_c).
    pub ec: f64,
    /// Strain at the peak stress ε_c (magnitude, > 0).
    pub eps_c: f64,
    /// Strain magnitude beyond which the status is "crushed" (≥ ε_c; reporting only).
    pub eps_cu: f64,
    /// Tensile strength f_ct [MPa] (≥ 0).
    pub fct: f64,
    /// Post-cracking behaviour.
    pub tension: TensionBranch,
    /// Crack-band regularisation (`None`: the curve itself after the peak).
    pub crack_band: Option<CrackBand>,
    /// ε_r of the regularised compression line (to zero stress) at this point
    /// ([`Popovics::at_length`]); `None` until the law is placed at a point.
    pub softening_end: Option<f64>,
}

impl Popovics {
    /// The curve through (ε_c, f_c) with initial slope E_c; ε_cu = ε_cu1 of EN 1992-1-1 Table 3.1
    /// at f_cm = f_c (not below ε_c), f_ct = f_ctm of the table, softening to 10 ε_cr.
    pub fn new(fc: f64, ec: f64, eps_c: f64) -> Self {
        let t = ec2_table_3_1(fc);
        Self {
            fc,
            ec,
            eps_c,
            eps_cu: t.eps_cu1.max(eps_c),
            fct: t.f_ctm,
            tension: TensionBranch::Softening { factor: 10.0 },
            crack_band: None,
            softening_end: None,
        }
    }

    /// The law at a point whose crack band is `lp` [mm] long: with a crack band, Popovics' curve
    /// up to the peak, then a line to zero stress, and the tension softening, that dissipate
    /// G_fc/L_p and G_F/L_p ([`super::crack_band`], residual 0: the curve has none); unchanged
    /// without one.
    pub fn at_length(&self, lp: f64) -> (Self, Limited) {
        let Some(cb) = self.crack_band else {
            return (*self, Limited::default());
        };
        let law = SofteningLaw {
            eps_p: self.eps_c,
            fc: self.fc,
            residual: 0.0,
            e0: self.ec,
            fct: self.fct,
            e: self.ec,
        };
        regularised(&cb, &law, lp, self.tension, |end, tension| Self {
            softening_end: Some(end),
            tension,
            ..*self
        })
    }

    /// Popovics' n = E_c/(E_c − E_sec) with E_sec = f_c/ε_c.
    pub fn n(&self) -> f64 {
        self.ec / (self.ec - self.fc / self.eps_c)
    }

    /// Compressive envelope: (p, dp/dc) for c = −ε ≥ 0. Written so that p(ε_c) = f_c exactly
    /// (x = 1 gives n/den = 1); where x^n overflows (far beyond the peak) p and its slope are 0.
    fn compression(&self, c: f64) -> (f64, f64) {
        if let (Some(end), true) = (self.softening_end, c > self.eps_c) {
            return softening_line(c, self.eps_c, self.fc, 0.0, end);
        }
        let n = self.n();
        let x = c / self.eps_c;
        let t = x.powf(n);
        if !t.is_finite() {
            return (0.0, 0.0);
        }
        let den = n + (t - 1.0);
        let p = self.fc * (x * (n / den));
        let dp = self.fc / self.eps_c * n * (n - 1.0) * ((1.0 - t) / den) / den;
        (p, dp)
    }

    pub(super) fn tension_branch(&self) -> ConcreteTension {
        ConcreteTension {
            e: self.ec,
            fct: self.fct,
            branch: self.tension,
        }
    }

    pub(super) fn trial(&self, c: &UniState, eps: f64, _inc: &Increment) -> UniState {
        hysteresis(c, eps, |x| self.compression(x), self.ec, &self.tension_branch())
    }

    pub(super) fn status(&self, s: &UniState) -> Status {
        concrete_status(s, self.eps_cu, self.tension_branch().cracking_strain())
    }

    pub(super) fn stored_energy(&self, s: &UniState) -> f64 {
        stored_energy(s, |x| self.compression(x), self.ec)
    }

    /// The secant modulus from σ = 0 to 0.4 f_c [MPa] (E_cm as EN 1992-1-1 §3.1.3(2) defines
    /// it): 0.4 f_c/c₀.₄ with p(c₀.₄) = 0.4 f_c found by bisection on the rising branch
    /// (p increases on 0 < x < 1).
    pub fn secant_modulus(&self) -> f64 {
        let (mut lo, mut hi) = (0.0, self.eps_c);
        for _ in 0..100 {
            let mid = 0.5 * (lo + hi);
            if self.compression(mid).0 < 0.4 * self.fc {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        0.4 * self.fc / (0.5 * (lo + hi))
    }
}

/// Concrete after Popovics (1973) (`type = "concrete_popovics"`); parameters left out follow from
/// EN 1992-1-1 Table 3.1 at f_cm = `fc`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct PopovicsSpec {
    /// Peak compressive strength f_c [MPa] (a magnitude; the mean strength f_cm when comparing
    /// with tests).
    pub fc: f64,
    /// Initial tangent modulus E_c [MPa] (default 1.05 E_cm, EN 1992-1-1 §3.1.4(2) and Table 3.1);
    /// must exceed the secant fc/eps_c.
    #[serde(default, rename = "Ec", skip_serializing_if = "Option::is_none")]
    pub ec: Option<f64>,
    /// Strain at the peak stress, magnitude [-] (default ε_c1 = 0.7 f_c^0.31 ‰ ≤ 2.8 ‰ of Table
    /// 3.1).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub eps_c: Option<f64>,
    /// Strain magnitude beyond which a fibre is reported as crushed [-] (status only; default
    /// ε_cu1 of Table 3.1, not below eps_c).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub eps_cu: Option<f64>,
    /// Tensile strength [MPa] (default f_ctm of Table 3.1).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub fct: Option<f64>,
    /// Behaviour after cracking (default: linear softening).
    #[serde(default)]
    pub tension: TensionSpec,
    /// Softening after the peak (default `crack_band`: a line from the peak to zero stress and
    /// the tension softening, sized by `Gfc` and `Gf` over the length of each point's element,
    /// its crack band; `none`: Popovics' curve and the tension line to `softening_factor` × the
    /// cracking strain).
    #[serde(default)]
    pub regularisation: RegularisationSpec,
    /// Fracture energy in tension G_F [N/mm] (crack band; default 73 f_c^0.18 N/m, fib Model Code
    /// 2010 Eq. 5.1-9).
    #[serde(default, rename = "Gf", skip_serializing_if = "Option::is_none")]
    pub gf: Option<f64>,
    /// Fracture energy in compression G_fc [N/mm] (crack band; default 8.8 √f_c N/mm, Nakamura &
    /// Higai 2001).
    #[serde(default, rename = "Gfc", skip_serializing_if = "Option::is_none")]
    pub gfc: Option<f64>,
    /// ε_tu / ε_cr of the tension softening without regularisation (default 10).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub softening_factor: Option<f64>,
    /// ε_ts, the strain at which the tension stiffening reaches zero stress (`tension =
    /// "stiffening"`; default: the smallest yield strain f_y/E of the rebars of the section).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub stiffening_strain: Option<f64>,
}

impl PopovicsSpec {
    /// The parameters: the given ones, the others from EN 1992-1-1 Table 3.1 at f_cm = f_c.
    pub fn popovics(&self) -> Popovics {
        let t = ec2_table_3_1(self.fc);
        let ec = self.ec.unwrap_or(1.05 * t.e_cm);
        let eps_c = self.eps_c.unwrap_or(t.eps_c1);
        Popovics {
            fct: self.fct.unwrap_or(t.f_ctm),
            eps_cu: self.eps_cu.unwrap_or(t.eps_cu1.max(eps_c)),
            tension: self.tension.branch(
                self.softening_factor.unwrap_or(10.0),
                self.stiffening_strain.unwrap_or(f64::NAN),
            ),
            crack_band: CrackBand::from_spec(self.regularisation, self.gf, self.gfc, self.fc),
            ..Popovics::new(self.fc, ec, eps_c)
        }
    }

    /// The law (of a validated spec; [`PopovicsSpec::check`]).
    pub fn law(&self) -> UniaxialLaw {
        UniaxialLaw::Popovics(self.popovics())
    }

    /// Appends the problems of the fields at `path` to `c`: each field in its range, then
    /// E_c > f_c/ε_c (n > 1) and ε_cu ≥ ε_c for the resulting parameters.
    pub(crate) fn check(&self, c: &mut Checker, path: &str) {
        let before = c.issues.len();
        c.positive(&format!("{path}.fc"), self.fc, "[MPa]");
        if self.fc.is_finite() && self.fc > 200.0 {
            c.push(
                format!("{path}.fc"),
                format!("must be a strength in MPa (up to 200), got {} (in Pa?)", self.fc),
            );
        }
        if let Some(v) = self.ec {
            c.positive(&format!("{path}.Ec"), v, "[MPa]");
        }
        for (name, v) in [("eps_c", self.eps_c), ("eps_cu", self.eps_cu)] {
            if let Some(v) = v {
                c.positive(&format!("{path}.{name}"), v, "(a strain magnitude)");
                if v.is_finite() && v >= 0.05 {
                    c.push(
                        format!("{path}.{name}"),
                        format!("must be a strain magnitude below 0.05 (2 ‰ is 0.002), got {v}"),
                    );
                }
            }
        }
        if let Some(v) = self.fct {
            c.non_negative(&format!("{path}.fct"), v, "[MPa]");
        }
        crack_band::check_fields(
            c,
            path,
            self.regularisation,
            self.tension,
            self.gf,
            self.gfc,
            self.softening_factor,
            self.stiffening_strain,
        );
        if c.issues.len() > before {
            return;
        }
        let l = self.popovics();
        let e_sec = l.fc / l.eps_c;
        if !(l.ec > e_sec && l.n().is_finite()) {
            let given = if self.ec.is_some() {
                ""
            } else {
                " (the default 1.05 E_cm of EN 1992-1-1 Table 3.1)"
            };
            c.push(
                format!("{path}.Ec"),
                format!(
                    "must exceed the secant to the peak fc/eps_c = {e_sec:.1} MPa (Popovics' n = Ec/(Ec − fc/eps_c) \
                     must exceed 1), got {:.1}{given}: raise Ec or eps_c",
                    l.ec
                ),
            );
        }
        if l.eps_cu < l.eps_c {
            c.push(
                format!("{path}.eps_cu"),
                format!("must be ≥ eps_c = {}, got {}", l.eps_c, l.eps_cu),
            );
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::testing::{check_path, check_revert, work};
    use super::*;

    /// Defaults from Table 3.1 at f_c = 38: E_c = 1.05·32 836.6 = 34 478.4 MPa, ε_c = 2.1619 ‰,
    /// so n = 34 478.4/(34 478.4 − 38/0.0021619) = 34 478.4/16 901.1 = 2.0400; the peak is f_c
    /// with zero slope.
    #[test]
    fn defaults_and_peak() {
        let spec = PopovicsSpec {
            fc: 38.0,
            ec: None,
            eps_c: None,
            eps_cu: None,
            fct: None,
            tension: TensionSpec::Softening,
            regularisation: RegularisationSpec::None,
            gf: None,
            gfc: None,
            softening_factor: None,
            stiffening_strain: None,
        };
        let l = spec.popovics();
        assert!((l.ec - 34478.4).abs() < 1.0, "{}", l.ec);
        assert!((l.eps_c - 2.1619e-3).abs() < 1e-6);
        assert!((l.n() - 2.0400).abs() < 1e-4, "{}", l.n());
        assert_eq!((l.eps_cu, l.fct), (3.5e-3, ec2_table_3_1(38.0).f_ctm));
        let s = l.trial(&UniState::default(), -l.eps_c, &Increment::STATIC);
        assert_eq!((s.sig, s.tan), (-38.0, 0.0));
    }

    #[test]
    fn tangent_and_revert() {
        let law = UniaxialLaw::Popovics(Popovics::new(30.0, 30000.0, 2.2e-3));
        let path = [
            -5e-4, -1.5e-3, -2.5e-3, -1.2e-3, 5e-5, -3e-3, -6e-3, -4e-3, 1e-4, -2e-3, -9e-3,
        ];
        check_path(&law, &path, 1e-9, 1e-5);
        check_revert(&law, &path);
    }

    /// With a crack band: Popovics' curve to the peak, then the line to zero stress that
    /// dissipates G_fc/L_p (integrated from the computed curve: loading to ε_r, where the stress
    /// is zero and nothing is stored, less loading to the peak and unloading at E_c), the
    /// tension line G_F/L_p; tangents by finite differences on every branch.
    #[test]
    fn crack_band_energy_and_tangents() {
        let cb = CrackBand { gf: 0.12, gfc: 45.0 };
        for lp in [30.0, 200.0] {
            let l = Popovics {
                crack_band: Some(cb),
                ..Popovics::new(30.0, 30000.0, 2.2e-3)
            }
            .at_length(lp)
            .0;
            let er = l.softening_end.expect("placed at a point");
            let law = UniaxialLaw::Popovics(l);
            let (w_end, z) = work(&law, UniState::default(), -er, 200_000);
            assert!(z.sig.abs() < 1e-9);
            let (w_peak, p) = work(&law, UniState::default(), -l.eps_c, 200_000);
            let (w_back, _) = work(&law, p, p.eps - p.sig / l.ec, 10);
            let g = w_end - (w_peak + w_back);
            assert!((g * lp / cb.gfc - 1.0).abs() < 1e-6, "{} vs {}", g * lp, cb.gfc);
            let TensionBranch::Softening { factor } = l.tension else {
                panic!("softening expected")
            };
            let (w, _) = work(&law, UniState::default(), factor * l.fct / l.ec, 200_000);
            assert!((w * lp / cb.gf - 1.0).abs() < 1e-6);
            let path = [-1e-3, -2.5e-3, -0.5 * (l.eps_c + er), -0.2 * er, -1.3 * er, -0.5 * er];
            check_path(&law, &path, 1e-10, 1e-5);
            check_revert(&law, &path);
        }
    }
}
