//! Strength of headed stud connectors ([P-Eq.9–12], theory.md §4.6). All formulas are
//! dimensionally consistent: with d [mm], f [MPa], E [MPa] they give N.
//!
//! * Kim et al.: D_u = 0.725 A_sc f_u.
//! * EN 1994-1-1 §6.6.3.1: P_Rd = min(0.8 f_u π d²/4, 0.29 α d² √(f_ck E_cm)) / γ_V with
//!   α = 0.2 (h_sc/d + 1) for 3 ≤ h_sc/d ≤ 4, α = 1 for h_sc/d > 4; f_u ≤ 500 MPa,
//!   16 ≤ d ≤ 25 mm; γ_V = 1.25 for design, 1 (with mean strengths) to compare with tests.
//! * AASHTO LRFD 6.10.10.4.3: Q_n = 0.5 A_sc √(f'_c E_c) ≤ A_sc f_u; AISC 360-22 I8.2a the same
//!   with the cap R_g R_p A_sc F_u.
//! * ACI 318-05 D.5.3 pull-out: N_pn = ψ_c,P · 8 A_brg f'_c, A_brg = π(d_h² − d²)/4,
//!   ψ_c,P = 1.4 uncracked (the coefficient 8 is unit-free).
//! * EN 1994-1-1 §6.6.4, studs in profiled steel sheeting (the reduction of the §6.6.3.1
//!   resistance; used by the design checks and by the model's derived D_u): ribs parallel to the
//!   beam k_l = 0.6 (b_0/h_p)(h_sc/h_p − 1) ≤ 1.0 with h_sc ≤ h_p + 75 mm in the formula
//!   (§6.6.4.1, Eq. 6.22); ribs transverse k_t = (0.7/√n_r)(b_0/h_p)(h_sc/h_p − 1) ≤ k_t,max
//!   (§6.6.4.2, Eq. 6.23; n_r ≤ 2 in the formula, h_p ≤ 85 mm, b_0 ≥ h_p, k_t,max of Table 6.2),
//!   with f_u taken at most 450 MPa (§6.6.4.2(1)).

use std::f64::consts::PI;

/// Why a formula does not apply.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{field}: {message}")]
pub struct StudError {
    /// The offending input.
    pub field: &'static str,
    /// What is wrong.
    pub message: String,
}

fn positive(field: &'static str, v: f64) -> Result<(), StudError> {
    if v.is_finite() && v > 0.0 {
        Ok(())
    } else {
        Err(StudError {
            field,
            message: format!("must be a finite number > 0, got {v}"),
        })
    }
}

/// Shank area A_sc = π d²/4 [mm²].
pub fn shank_area(d: f64) -> f64 {
    PI * d * d / 4.0
}

/// Kim et al.: 0.725 A_sc f_u [N].
pub fn kim(d: f64, fu: f64) -> Result<f64, StudError> {
    positive("d", d)?;
    positive("fu", fu)?;
    Ok(0.725 * shank_area(d) * fu)
}

/// EN 1994-1-1 §6.6.3.1 stud resistance [N] (the smaller of shank failure and concrete
/// failure), divided by `gamma_v`.
pub fn ec4(d: f64, h_sc: f64, fu: f64, fck: f64, ecm: f64, gamma_v: f64) -> Result<f64, StudError> {
    let (shank, concrete) = ec4_components(d, h_sc, fu, fck, ecm, gamma_v)?;
    Ok(shank.min(concrete))
}

/// The two EN 1994-1-1 §6.6.3.1 resistances [N], each divided by `gamma_v`: shank failure
/// 0.8 f_u π d²/4 (Eq. 6.18) and concrete failure 0.29 α d² √(f_ck E_cm) (Eq. 6.19).
pub fn ec4_components(d: f64, h_sc: f64, fu: f64, fck: f64, ecm: f64, gamma_v: f64) -> Result<(f64, f64), StudError> {
    for (f, v) in [
        ("d", d),
        ("h_sc", h_sc),
        ("fu", fu),
        ("fck", fck),
        ("Ecm", ecm),
        ("gamma_v", gamma_v),
    ] {
        positive(f, v)?;
    }
    if fu > 500.0 {
        return Err(StudError {
            field: "fu",
            message: format!("EN 1994-1-1 limits f_u to 500 MPa, got {fu}"),
        });
    }
    if !(16.0..=25.0).contains(&d) {
        return Err(StudError {
            field: "d",
            message: format!("EN 1994-1-1 covers 16 ≤ d ≤ 25 mm, got {d}"),
        });
    }
    let ratio = h_sc / d;
    let alpha = if ratio > 4.0 {
        1.0
    } else if ratio >= 3.0 {
        0.2 * (ratio + 1.0)
    } else {
        return Err(StudError {
            field: "h_sc",
            message: format!("EN 1994-1-1 needs h_sc/d ≥ 3, got {ratio:.3}"),
        });
    };
    let shank = 0.8 * fu * PI * d * d / 4.0;
    let concrete = 0.29 * alpha * d * d * (fck * ecm).sqrt();
    Ok((shank / gamma_v, concrete / gamma_v))
}

/// f_u of a stud in ribs transverse to the beam is not taken above 450 MPa (EN 1994-1-1
/// §6.6.4.2(1)) [MPa].
pub const TRANSVERSE_FU_MAX: f64 = 450.0;

/// b_0/h_p of a rib, checked: both > 0 and the stud `h_sc` above the rib.
fn rib_ratio(b_0: f64, h_p: f64, h_sc: f64) -> Result<f64, StudError> {
    positive("deck.b_0", b_0)?;
    positive("deck.h_p", h_p)?;
    positive("h_sc", h_sc)?;
    if h_sc <= h_p {
        return Err(StudError {
            field: "h_sc",
            message: format!("the stud ({h_sc} mm) must project above the ribs (h_p = {h_p} mm)"),
        });
    }
    Ok(b_0 / h_p)
}

/// EN 1994-1-1 §6.6.4.1, Eq. (6.22): the reduction factor of a stud in a rib parallel to the
/// beam, k_l = 0.6 (b_0/h_p)(h/h_p − 1) ≤ 1.0 with h = min(h_sc, h_p + 75) [mm]; returns
/// (k_l, h).
pub fn k_l(b_0: f64, h_p: f64, h_sc: f64) -> Result<(f64, f64), StudError> {
    let ratio = rib_ratio(b_0, h_p, h_sc)?;
    let h = h_sc.min(h_p + 75.0);
    Ok(((0.6 * ratio * (h / h_p - 1.0)).min(1.0), h))
}

/// EN 1994-1-1 §6.6.4.2, Eq. (6.23): the reduction factor of `n_r` studs in a rib transverse to
/// the beam, k_t = (0.7/√n_r)(b_0/h_p)(h_sc/h_p − 1) ≤ k_t,max (n_r ≤ 2 in the formula), for
/// h_p ≤ 85 mm and b_0 ≥ h_p; k_t,max of Table 6.2 in (0, 1].
pub fn k_t(b_0: f64, h_p: f64, h_sc: f64, n_r: u32, k_t_max: f64) -> Result<f64, StudError> {
    let ratio = rib_ratio(b_0, h_p, h_sc)?;
    if h_p > 85.0 {
        return Err(StudError {
            field: "deck.h_p",
            message: format!("k_t applies for h_p ≤ 85 mm, got {h_p}"),
        });
    }
    if b_0 < h_p {
        return Err(StudError {
            field: "deck.b_0",
            message: format!("k_t applies for b_0 ≥ h_p = {h_p} mm, got {b_0}"),
        });
    }
    if n_r == 0 {
        return Err(StudError {
            field: "deck.n_r",
            message: "at least one stud per rib".into(),
        });
    }
    if !(k_t_max > 0.0 && k_t_max <= 1.0) {
        return Err(StudError {
            field: "deck.k_t_max",
            message: format!("must lie in (0, 1] (EN 1994-1-1 Table 6.2), got {k_t_max}"),
        });
    }
    let n = f64::from(n_r.min(2));
    Ok((0.7 / n.sqrt() * ratio * (h_sc / h_p - 1.0)).min(k_t_max))
}

/// AASHTO LRFD: 0.5 A_sc √(f'_c E_c) ≤ A_sc f_u [N] (AISC I8.2a with R_g = R_p = 1).
pub fn aashto(d: f64, fc: f64, ec: f64, fu: f64) -> Result<f64, StudError> {
    aisc(d, fc, ec, fu, 1.0, 1.0)
}

/// AISC 360-22 I8.2a (Eq. I8-1): Q_n = 0.5 A_sa √(f'_c E_c) ≤ R_g R_p A_sa F_u [N], with the
/// group factor R_g and the position factor R_p of I8.2a (1.0 and 0.75 for a stud welded to the
/// flange; 1.0 and 0.6 for one stud per rib of deck perpendicular in the weak position, …).
pub fn aisc(d: f64, fc: f64, ec: f64, fu: f64, rg: f64, rp: f64) -> Result<f64, StudError> {
    for (f, v) in [("d", d), ("fc", fc), ("Ec", ec), ("fu", fu), ("Rg", rg), ("Rp", rp)] {
        positive(f, v)?;
    }
    let a = shank_area(d);
    Ok((0.5 * a * (fc * ec).sqrt()).min(rg * rp * a * fu))
}

/// ACI 318-05 D.5.3 pull-out strength ψ 8 A_brg f'_c [N] with head diameter `dh`.
pub fn aci_pullout(d: f64, dh: f64, fc: f64, psi: f64) -> Result<f64, StudError> {
    for (f, v) in [("d", d), ("dh", dh), ("fc", fc), ("psi", psi)] {
        positive(f, v)?;
    }
    if dh <= d {
        return Err(StudError {
            field: "dh",
            message: format!("the head ({dh} mm) must be wider than the shank ({d} mm)"),
        });
    }
    Ok(psi * 8.0 * PI * (dh * dh - d * d) / 4.0 * fc)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// theory.md §4.6 worked numbers: d = 19, d_h = 32, f_c = 30, f_u = 450 MPa.
    #[test]
    fn worked_numbers_of_the_design_notes() {
        assert!((shank_area(19.0) - 283.53).abs() < 0.01);
        assert!((aci_pullout(19.0, 32.0, 30.0, 1.4).unwrap_or(0.0) / 1e3 - 174.96).abs() < 0.01);
        assert!((kim(19.0, 450.0).unwrap_or(0.0) / 1e3 - 92.50).abs() < 0.01);
        // EC4, γ_V = 1, α = 1 (h_sc/d = 100/19 > 4), E_cm = 32 837 MPa for f_cm = 38: shank governs
        let ec4v = ec4(19.0, 100.0, 450.0, 30.0, 32837.0, 1.0).unwrap_or(0.0);
        assert!((ec4v / 1e3 - 102.07).abs() < 0.01, "{ec4v}");
        let concrete = 0.29 * 19.0_f64.powi(2) * (30.0_f64 * 32837.0).sqrt();
        assert!((concrete / 1e3 - 103.91).abs() < 0.01);
        // AASHTO with E_c = 4700 √f'_c = 25 743 MPa
        let q = aashto(19.0, 30.0, 4700.0 * 30.0_f64.sqrt(), 450.0).unwrap_or(0.0);
        assert!((q / 1e3 - 124.58).abs() < 0.01, "{q}");
    }

    /// The α branch: h_sc/d = 3.5 gives α = 0.9; h_sc/d < 3 and f_u > 500 are rejected.
    #[test]
    fn ec4_alpha_branch_and_limits() {
        let full = ec4(20.0, 90.0, 450.0, 25.0, 31000.0, 1.0).unwrap_or(0.0);
        let short = ec4(20.0, 70.0, 450.0, 25.0, 31000.0, 1.0).unwrap_or(0.0);
        let concrete = |alpha: f64| 0.29 * alpha * 400.0 * (25.0_f64 * 31000.0).sqrt();
        assert!((full - concrete(1.0).min(0.8 * 450.0 * PI * 100.0)).abs() < 1e-6);
        assert!((short - concrete(0.9).min(0.8 * 450.0 * PI * 100.0)).abs() < 1e-6);
        assert_eq!(
            ec4(20.0, 50.0, 450.0, 25.0, 31000.0, 1.0).map_err(|e| e.field),
            Err("h_sc")
        );
        assert_eq!(
            ec4(20.0, 100.0, 550.0, 25.0, 31000.0, 1.0).map_err(|e| e.field),
            Err("fu")
        );
        assert_eq!(
            ec4(30.0, 150.0, 450.0, 25.0, 31000.0, 1.0).map_err(|e| e.field),
            Err("d")
        );
        assert!((ec4(20.0, 100.0, 450.0, 25.0, 31000.0, 1.25).unwrap_or(0.0) * 1.25 - full).abs() < 1e-6);
        assert_eq!(aci_pullout(19.0, 18.0, 30.0, 1.4).map_err(|e| e.field), Err("dh"));
        assert_eq!(kim(-1.0, 450.0).map_err(|e| e.field), Err("d"));
    }
}
