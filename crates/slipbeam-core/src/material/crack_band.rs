//! Crack-band regularisation of the softening of concrete (Bažant & Oh 1983 in tension; Coleman &
//! Spacone 2001 in compression): the energy a point dissipates while it softens is a fracture
//! energy per unit area G [N/mm] spread over the length of the band the softening localises in,
//! L_p [mm] ([`band_length`]), so that the energy dissipated in a localised zone is G·A whatever
//! the mesh.
//!
//! **The band of a displacement-based element is the element.** Its strains are interpolated
//! (axial strain constant or linear, curvature linear over the element), so a softening point
//! cannot strain alone: where a section softens, the whole element deforms with it, and the
//! zone that localises is one element long, L_p = L for every point of it. (Coleman & Spacone's
//! L_p = w·L, the weight of the end point times L, is the band of a force-based element, whose
//! end section localises alone.) Measured on Chapman & Balakrishnan's beam A3, which crushes,
//! with 8 to 128 elements (docs/validation.md, "Mesh objectivity"): with L_p = w·L (5 Lobatto
//! points, end weight 0.05; run to 250 mm) the peak load grows with the mesh by 14 % from 8 to
//! 64 elements, each softening point dissipating G; with L_p = L (to 200 mm) the peaks of all
//! five meshes agree within 2 %.
//!
//! Tension (linear softening, secant unloading): the whole area under the curve is dissipated,
//! ∫σ dε = f_ct ε_tu/2 = G_F/L_p, so
//!
//! ε_tu = 2 G_F/(f_ct L_p).
//!
//! Compression: the law's own curve up to its peak (ε_p, f_c), then a line to the residual r·f_c
//! at ε_r, then constant. The energy dissipated from the peak to the residual, with unloading at
//! the law's modulus E₀ (the elastic energy σ²/(2E₀) released counts as dissipated),
//!
//! g_c = (1 + r) f_c (ε_r − ε_p)/2 + (1 − r²) f_c²/(2 E₀) = G_fc/L_p,
//!
//! gives ε_r. (With r = 0.2 this is the definition of Coleman & Spacone 2001, J. Struct. Eng.
//! 127(11):1257–1265, Eq. 6, from the peak to 20 % of the strength.)
//!
//! A point so long that its branch would be steeper than its unloading line gets the slope −E₀
//! (−E in tension) instead, and dissipates more than G/L_p: in tension when L_p > G_F E/f_ct²
//! (ε_tu < 2 ε_cr), in compression when L_p > G_fc E₀/((1 − r²) f_c²); the model says so in a
//! note. This is a choice for robustness, not a limit of the energy balance (the energy could be
//! matched, with steeper drops down to a vertical one, for points up to twice those lengths): a
//! near-vertical drop is a jump that Newton cannot follow.
//!
//! Defaults: G_F = 73 f_cm^0.18 N/m (fib Model Code 2010, Eq. 5.1-9, f_cm in MPa) and
//! G_fc = 8.8 √f_c N/mm (Nakamura & Higai 2001, "Compressive fracture energy and fracture zone
//! length of concrete", in Modeling of Inelastic Behavior of RC Structures under Seismic Loads,
//! ASCE, pp. 471–487; f_c in MPa).

use super::concrete::TensionSpec;
use crate::check::Checker;
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// How a concrete law softens after its peak.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum RegularisationSpec {
    /// Crack band: the softening dissipates the fracture energies `Gf` (tension) and `Gfc`
    /// (compression) over the length of each integration point.
    #[default]
    CrackBand,
    /// The law's own softening branches, whatever the mesh (the response after the peak then
    /// depends on the mesh).
    None,
}

/// L_p [mm] of every integration point of a two-layer element of length `element_length` [mm]:
/// the element length (module documentation).
pub fn band_length(element_length: f64) -> f64 {
    element_length
}

/// Fracture energies of a regularised concrete law, and the length of the point it acts at.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct CrackBand {
    /// Fracture energy in tension G_F [N/mm].
    pub gf: f64,
    /// Fracture energy in compression G_fc [N/mm].
    pub gfc: f64,
}

/// Softening branches of a law at one point: the strain where the compression line reaches
/// its residual, and ε_tu/ε_cr of the tension line.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct PointSoftening {
    /// ε_r: strain magnitude where the compression softening line reaches r·f_c.
    pub compression_end: f64,
    /// ε_tu/ε_cr of the linear tension softening.
    pub tension_factor: f64,
}

/// Which branches of a law at a point are limited by the steepest branch allowed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
pub struct Limited {
    /// The compression branch (the point is longer than G_fc allows).
    pub compression: bool,
    /// The tension branch.
    pub tension: bool,
}

impl Limited {
    /// The branches limited in either.
    pub fn or(self, other: Self) -> Self {
        Self {
            compression: self.compression || other.compression,
            tension: self.tension || other.tension,
        }
    }
}

impl CrackBand {
    /// G_F = 73 f_cm^0.18 N/m of fib Model Code 2010 Eq. 5.1-9, in N/mm (f_cm in MPa).
    pub fn mc2010_gf(fcm: f64) -> f64 {
        73.0 * fcm.powf(0.18) * 1e-3
    }

    /// G_fc = 8.8 √f_c N/mm of Nakamura & Higai 2001 (f_c in MPa).
    pub fn nakamura_higai_gfc(fc: f64) -> f64 {
        8.8 * fc.sqrt()
    }

    /// From the spec's fields: `None` when not regularised; the defaults of the module for the
    /// energies not given.
    pub fn from_spec(reg: RegularisationSpec, gf: Option<f64>, gfc: Option<f64>, fc: f64) -> Option<Self> {
        match reg {
            RegularisationSpec::None => None,
            RegularisationSpec::CrackBand => Some(Self {
                gf: gf.unwrap_or_else(|| Self::mc2010_gf(fc)),
                gfc: gfc.unwrap_or_else(|| Self::nakamura_higai_gfc(fc)),
            }),
        }
    }

    /// ε_r of the compression line from the peak (ε_p, f_c) to r·f_c for a point of length
    /// `lp` [mm] with unloading modulus `e0` (module documentation), and whether it was limited
    /// to the slope −E₀: ε_r − ε_p = 2 (G_fc/L_p − (1 − r²) f_c²/(2E₀)) / ((1 + r) f_c), at least
    /// (1 − r) f_c/E₀.
    pub fn compression_end(&self, eps_p: f64, fc: f64, r: f64, e0: f64, lp: f64) -> (f64, bool) {
        let g = self.gfc / lp;
        let span = 2.0 * (g - (1.0 - r * r) * fc * fc / (2.0 * e0)) / ((1.0 + r) * fc);
        let min = (1.0 - r) * fc / e0;
        if span >= min {
            (eps_p + span, false)
        } else {
            (eps_p + min, true)
        }
    }

    /// ε_tu/ε_cr of the tension line for a point of length `lp` [mm]: ε_tu = 2 G_F/(f_ct L_p),
    /// at least 2 ε_cr (slope −E), and whether it was limited.
    pub fn tension_factor(&self, fct: f64, e: f64, lp: f64) -> (f64, bool) {
        let ecr = fct / e;
        let factor = 2.0 * self.gf / (fct * lp) / ecr;
        if factor >= 2.0 {
            (factor, false)
        } else {
            (2.0, true)
        }
    }

    /// The softening branches at a point of length `lp` (with the limits applied).
    pub fn at(&self, law: &SofteningLaw, lp: f64) -> (PointSoftening, Limited) {
        let (compression_end, c) = self.compression_end(law.eps_p, law.fc, law.residual, law.e0, lp);
        let (tension_factor, t) = if law.fct > 0.0 {
            self.tension_factor(law.fct, law.e, lp)
        } else {
            (2.0, false)
        };
        (
            PointSoftening {
                compression_end,
                tension_factor,
            },
            Limited {
                compression: c,
                tension: t,
            },
        )
    }
}

/// What the regularisation needs of a concrete law.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct SofteningLaw {
    /// Strain magnitude at the peak ε_p.
    pub eps_p: f64,
    /// Peak stress f_c [MPa].
    pub fc: f64,
    /// Residual fraction r of f_c.
    pub residual: f64,
    /// Unloading modulus E₀ from the compression envelope [MPa].
    pub e0: f64,
    /// Tensile strength f_ct [MPa].
    pub fct: f64,
    /// Modulus up to cracking [MPa].
    pub e: f64,
}

/// The compression line beyond the peak: (p, dp/dc) for c ≥ ε_p, from (ε_p, f_c) to
/// (ε_r, r·f_c), then r·f_c.
pub fn softening_line(c: f64, eps_p: f64, fc: f64, r: f64, eps_r: f64) -> (f64, f64) {
    if c >= eps_r {
        return (r * fc, 0.0);
    }
    let slope = -(1.0 - r) * fc / (eps_r - eps_p);
    (fc + slope * (c - eps_p), slope)
}

/// Checks the regularisation and tension fields of a concrete spec at `path`: energies positive
/// and given only with the crack band (G_F only where the concrete softens in tension);
/// `softening_factor` only without the crack band and with tension softening;
/// `stiffening_strain` positive and only with tension stiffening.
#[allow(clippy::too_many_arguments)]
pub(crate) fn check_fields(
    c: &mut Checker,
    path: &str,
    reg: RegularisationSpec,
    tension: TensionSpec,
    gf: Option<f64>,
    gfc: Option<f64>,
    softening_factor: Option<f64>,
    stiffening_strain: Option<f64>,
) {
    for (name, v) in [("Gf", gf), ("Gfc", gfc)] {
        if let Some(v) = v {
            if reg == RegularisationSpec::None {
                c.push(
                    format!("{path}.{name}"),
                    "applies only with regularisation = \"crack_band\" (the default); remove it or the line \
                     regularisation = \"none\""
                        .to_string(),
                );
            } else if name == "Gf" && tension != TensionSpec::Softening {
                c.push(
                    format!("{path}.Gf"),
                    format!(
                        "applies only with tension = \"softening\" (the default), got tension = \"{}\": remove it",
                        tension.name()
                    ),
                );
            } else {
                c.positive(&format!("{path}.{name}"), v, "[N/mm]");
            }
        }
    }
    if let Some(f) = softening_factor {
        if tension != TensionSpec::Softening {
            c.push(
                format!("{path}.softening_factor"),
                format!(
                    "applies only with tension = \"softening\" (the default), got tension = \"{}\": remove it",
                    tension.name()
                ),
            );
        } else if reg == RegularisationSpec::CrackBand {
            c.push(
                format!("{path}.softening_factor"),
                "applies only with regularisation = \"none\": with the crack band (the default) the tension \
                 softening ends at eps_tu = 2 Gf/(fct L_p) for a point of length L_p"
                    .to_string(),
            );
        } else if !(f > 1.0 && f.is_finite()) {
            c.push(
                format!("{path}.softening_factor"),
                format!("must be a number > 1, got {f}"),
            );
        }
    }
    if let Some(e) = stiffening_strain {
        if tension != TensionSpec::Stiffening {
            c.push(
                format!("{path}.stiffening_strain"),
                format!(
                    "applies only with tension = \"stiffening\", got tension = \"{}\": remove it or set tension = \
                     \"stiffening\"",
                    tension.name()
                ),
            );
        } else if e.is_finite() && e >= 0.05 {
            c.push(
                format!("{path}.stiffening_strain"),
                format!("must be a strain below 0.05 (2 ‰ is 0.002), got {e}"),
            );
        } else {
            c.positive(&format!("{path}.stiffening_strain"), e, "(a strain)");
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// fib MC2010 at f_cm = 38: 73·38^0.18 = 73·1.9253 = 140.5 N/m; Nakamura–Higai at 38:
    /// 8.8·6.1644 = 54.25 N/mm.
    #[test]
    fn default_energies() {
        assert!((CrackBand::mc2010_gf(38.0) - 0.14055).abs() < 1e-4);
        assert!((CrackBand::nakamura_higai_gfc(38.0) - 54.247).abs() < 1e-2);
    }

    /// The compression line dissipates G_fc/L_p (closed form of the module) and is limited to
    /// slope −E₀ for points too long.
    #[test]
    fn compression_energy_and_limit() {
        let cb = CrackBand { gf: 0.1, gfc: 50.0 };
        let (fc, r, e0, ep) = (30.0, 0.2, 34000.0, 2.2e-3);
        let (er, lim) = cb.compression_end(ep, fc, r, e0, 100.0);
        assert!(!lim);
        let g = (1.0 + r) * fc * (er - ep) / 2.0 + (1.0 - r * r) * fc * fc / (2.0 * e0);
        assert!((g - 0.5).abs() < 1e-12, "{g}");
        let (er, lim) = cb.compression_end(ep, fc, r, e0, 1e5);
        assert!(lim && (er - ep - (1.0 - r) * fc / e0).abs() < 1e-15);
        let (f, lim) = cb.tension_factor(3.0, 30000.0, 100.0);
        assert!(!lim && (f * 1e-4 - 2.0 * 0.1 / 300.0).abs() < 1e-15);
        assert_eq!(cb.tension_factor(3.0, 30000.0, 1e4), (2.0, true));
    }
}
