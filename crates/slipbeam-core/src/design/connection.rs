//! Shear connection, EN 1994-1-1:2004.
//!
//! * Effective width, §5.4.1.2: b_eff = b_0 + Σ b_ei, b_ei = min(L_e/8, b_i) (Eq. 5.3); at an
//!   end support b_eff,0 = b_0 + Σ β_i b_ei, β_i = 0.55 + 0.025 L_e/b_ei ≤ 1.0 (Eq. 5.4, 5.5).
//! * Stud resistance, §6.6.3.1: P_Rd = min(0.8 f_u π d²/4, 0.29 α d² √(f_ck E_cm))/γ_V
//!   ([`crate::analytical::studs::ec4_components`]), times the decking factor of §6.6.4
//!   ([`crate::analytical::studs::k_l`], [`crate::analytical::studs::k_t`]):
//!   ribs parallel to the beam k_l = 0.6 (b_0/h_p)(h_sc/h_p − 1) ≤ 1.0 with h_sc ≤ h_p + 75 in
//!   the formula (Eq. 6.22); ribs transverse k_t = (0.7/√n_r)(b_0/h_p)(h_sc/h_p − 1) ≤ k_t,max
//!   (Eq. 6.23, n_r ≤ 2 in the formula, h_p ≤ 85 mm, b_0 ≥ h_p; k_t,max from Table 6.2, an input).
//! * Minimum degree of shear connection, §6.6.1.2(1), steel sections with equal flanges (the
//!   doubly symmetric sections of [`super::section`]), L_e in metres:
//!   L_e ≤ 25 m: η ≥ 1 − (355/f_y)(0.75 − 0.03 L_e) and η ≥ 0.4 (Eq. 6.12); L_e > 25 m: η ≥ 1.
//!   The inputs here are in mm (L_e/1000 goes into the formula).
//! * Ductile studs, §6.6.1.1(5) and §6.6.1.2(1): headed studs with 16 ≤ d ≤ 25 mm and an
//!   overall length after welding h_sc ≥ 4d may be taken as ductile within the limits of η above.
//!   (A slip capacity δ_uk ≥ 6 mm from tests, §6.6.1.1(4), is the alternative; not an input here.)

use serde::{Deserialize, Serialize};

use super::factors::PartialFactors;
use super::{non_negative, positive, DesignError};
use crate::analytical::studs;

/// Effective width of the slab, mid-span and at an end support (inputs echoed) [mm].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct EffectiveWidth {
    /// L_e, distance between points of zero moment [mm] (input).
    pub l_e: f64,
    /// b_0, distance between the outer stud rows [mm] (input).
    pub b_0: f64,
    /// b_1, b_2: from the outer studs to midway to the adjacent webs (or to a free edge) [mm] (input).
    pub b_i: [f64; 2],
    /// b_ei = min(L_e/8, b_i) [mm].
    pub b_e: [f64; 2],
    /// b_eff = b_0 + Σ b_ei [mm].
    pub b_eff: f64,
    /// β_i = 0.55 + 0.025 L_e/b_ei ≤ 1.0 (1 where b_ei = 0).
    pub beta: [f64; 2],
    /// b_eff,0 = b_0 + Σ β_i b_ei at an end support [mm].
    pub b_eff_end: f64,
}

/// §5.4.1.2 effective width for `l_e` [mm], `b_0` [mm] and the outstands `b_1`, `b_2` [mm].
pub fn effective_width(l_e: f64, b_0: f64, b_1: f64, b_2: f64) -> Result<EffectiveWidth, DesignError> {
    positive("l_e", l_e)?;
    non_negative("b_0", b_0)?;
    non_negative("b_1", b_1)?;
    non_negative("b_2", b_2)?;
    let b_e = [b_1.min(l_e / 8.0), b_2.min(l_e / 8.0)];
    let beta = b_e.map(|b| {
        if b > 0.0 {
            (0.55 + 0.025 * l_e / b).min(1.0)
        } else {
            1.0
        }
    });
    Ok(EffectiveWidth {
        l_e,
        b_0,
        b_i: [b_1, b_2],
        b_e,
        b_eff: b_0 + b_e[0] + b_e[1],
        beta,
        b_eff_end: b_0 + beta[0] * b_e[0] + beta[1] * b_e[1],
    })
}

/// Profiled steel sheeting at the studs (§6.6.4).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", tag = "type")]
pub enum Deck {
    /// Solid slab: no reduction.
    None,
    /// Ribs parallel to the beam, k_l.
    Parallel {
        /// b_0, the rib width of §6.6.4.1 (Figure 6.12) [mm].
        b_0: f64,
        /// h_p, rib depth [mm].
        h_p: f64,
    },
    /// Ribs transverse to the beam, k_t.
    Transverse {
        /// b_0 [mm].
        b_0: f64,
        /// h_p [mm], ≤ 85.
        h_p: f64,
        /// Number of studs per rib n_r (≤ 2 used in the formula).
        n_r: u32,
        /// k_t,max of Table 6.2 (0.85/1.0/0.75/0.70/0.80/0.60 by n_r, t_p and welding).
        k_t_max: f64,
    },
}

/// The design resistance of one headed stud.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct StudResistance {
    /// d, h_sc, f_u, f_ck, E_cm (inputs) [mm, MPa].
    pub d: f64,
    /// Overall height h_sc [mm].
    pub h_sc: f64,
    /// Ultimate strength f_u [MPa].
    pub fu: f64,
    /// f_ck [MPa].
    pub fck: f64,
    /// E_cm [MPa].
    pub ecm: f64,
    /// The decking (input).
    pub deck: Deck,
    /// γ_V (input).
    pub gamma_v: f64,
    /// 0.8 f_u π d²/4/γ_V [N].
    pub shank: f64,
    /// 0.29 α d² √(f_ck E_cm)/γ_V [N].
    pub concrete: f64,
    /// The decking reduction k_l or k_t (1 for a solid slab), after its cap.
    pub k: f64,
    /// P_Rd = k min(shank, concrete) [N].
    pub p_rd: f64,
    /// What the engineer should know.
    pub notes: Vec<String>,
}

/// §6.6.3.1 with the §6.6.4 decking factor.
pub fn stud_resistance(
    d: f64,
    h_sc: f64,
    fu: f64,
    fck: f64,
    ecm: f64,
    deck: Deck,
    factors: &PartialFactors,
) -> Result<StudResistance, DesignError> {
    factors.validate()?;
    let mut notes = Vec::new();
    // §6.6.4.2(1): with ribs transverse to the beam f_u is not taken above 450 MPa
    let fu_used = match deck {
        Deck::Transverse { .. } if fu > studs::TRANSVERSE_FU_MAX => {
            notes.push(format!(
                "f_u = {fu} MPa taken as {} MPa with ribs transverse to the beam (§6.6.4.2(1))",
                studs::TRANSVERSE_FU_MAX
            ));
            studs::TRANSVERSE_FU_MAX
        }
        _ => fu,
    };
    let (shank, concrete) = studs::ec4_components(d, h_sc, fu_used, fck, ecm, factors.gamma_v)?;
    let k = match deck {
        Deck::None => 1.0,
        Deck::Parallel { b_0, h_p } => {
            let (k, h) = studs::k_l(b_0, h_p, h_sc)?;
            if h < h_sc {
                notes.push(format!("h_sc limited to h_p + 75 = {h} mm in k_l"));
            }
            k
        }
        Deck::Transverse { b_0, h_p, n_r, k_t_max } => studs::k_t(b_0, h_p, h_sc, n_r, k_t_max)?,
    };
    Ok(StudResistance {
        d,
        h_sc,
        fu,
        fck,
        ecm,
        deck,
        gamma_v: factors.gamma_v,
        shank,
        concrete,
        k,
        p_rd: k * shank.min(concrete),
        notes,
    })
}

/// Which rule of §6.6.1.2 gives η_min.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum EtaMinRule {
    /// 1 − (355/f_y)(a − b L_e) for L_e ≤ 25 m: (0.75, 0.03) in (1), (1.0, 0.04) in (3).
    Formula,
    /// The floor 0.4.
    Floor,
    /// L_e > 25 m: η ≥ 1.
    LongSpan,
}

/// Minimum degree of shear connection (equal flanges).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct EtaMin {
    /// f_y [MPa] (input).
    pub fy: f64,
    /// L_e [mm] (input).
    pub l_e: f64,
    /// The clause: `6.6.1.2(1)` (any ductile studs) or `6.6.1.2(3)` (19 mm studs on transverse
    /// decking, [`minimum_degree_of_connection_on_deck`]).
    pub clause: String,
    /// 1 − (355/f_y)(a − b L_e[m]) (for L_e ≤ 25 m; 1 above).
    pub formula: f64,
    /// η_min.
    pub eta_min: f64,
    /// The rule that gives it.
    pub rule: EtaMinRule,
}

/// η_min = max(0.4, 1 − (355/f_y)(a − b L_e[m])) for L_e ≤ 25 m, else 1.
fn eta_min_rule(fy: f64, l_e: f64, clause: &'static str, a: f64, b: f64) -> Result<EtaMin, DesignError> {
    positive("fy", fy)?;
    positive("l_e", l_e)?;
    let l_m = l_e / 1000.0;
    let (formula, eta_min, rule) = if l_m > 25.0 {
        (1.0, 1.0, EtaMinRule::LongSpan)
    } else {
        let v = 1.0 - (355.0 / fy) * (a - b * l_m);
        if v >= 0.4 {
            (v, v, EtaMinRule::Formula)
        } else {
            (v, 0.4, EtaMinRule::Floor)
        }
    };
    Ok(EtaMin {
        fy,
        l_e,
        clause: clause.into(),
        formula,
        eta_min,
        rule,
    })
}

/// §6.6.1.2(1), equal flanges: `fy` [MPa], `l_e` [mm]:
/// η_min = 1 − (355/f_y)(0.75 − 0.03 L_e) ≥ 0.4 for L_e ≤ 25 m, 1 above. (§6.6.1.2(2), for unequal
/// flanges, does not arise: the steel sections here are doubly symmetric.)
pub fn minimum_degree_of_connection(fy: f64, l_e: f64) -> Result<EtaMin, DesignError> {
    eta_min_rule(fy, l_e, "6.6.1.2(1)", 0.75, 0.03)
}

/// η_min by §6.6.1.2(3), with the conditions under which it may replace (1).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct DeckEtaMin {
    /// 1 − (355/f_y)(1.0 − 0.04 L_e) ≥ 0.4 for L_e ≤ 25 m, 1 above.
    pub deck: EtaMin,
    /// §6.6.1.2(1), which governs when a condition is not met.
    pub general: EtaMin,
    /// The conditions of (3) that can be checked from the inputs, each with its result.
    pub conditions: Vec<Condition>,
    /// Every condition met: `deck` applies.
    pub applies: bool,
    /// The η_min that applies: `deck` when `applies`, else `general`.
    pub eta_min: f64,
    /// What (3) also requires and the inputs cannot show.
    pub notes: Vec<String>,
}

/// §6.6.1.2(3): headed studs of shank `d` and height `h_sc` [mm] through profiled sheeting
/// spanning perpendicular to the beam, ribs of width `b_0` and depth `h_p` [mm], `studs_per_rib`;
/// `fy` [MPa], `l_e` [mm]. The conditions: d = 19 mm, h_sc ≥ 76 mm, one stud per rib,
/// b_0/h_p ≥ 2, h_p ≤ 60 mm; (3) also asks for a rolled or welded I with equal flanges (as
/// here), ribs continuous across the beam, the studs central or alternating in the ribs, and N_c
/// by the linear method of Figure 6.5 (`m_rd_linear`): said in the notes.
pub fn minimum_degree_of_connection_on_deck(
    fy: f64,
    l_e: f64,
    d: f64,
    h_sc: f64,
    b_0: f64,
    h_p: f64,
    studs_per_rib: u32,
) -> Result<DeckEtaMin, DesignError> {
    positive("d", d)?;
    positive("h_sc", h_sc)?;
    positive("b_0", b_0)?;
    positive("h_p", h_p)?;
    let deck = eta_min_rule(fy, l_e, "6.6.1.2(3)", 1.0, 0.04)?;
    let general = minimum_degree_of_connection(fy, l_e)?;
    let condition = |requirement: &str, pass: bool, detail: String| Condition {
        clause: "6.6.1.2(3)".into(),
        requirement: requirement.into(),
        pass,
        detail,
    };
    let conditions = vec![
        condition("shank diameter d = 19 mm", d == 19.0, format!("d = {d} mm")),
        condition(
            "overall length after welding h_sc ≥ 76 mm",
            h_sc >= 76.0,
            format!("h_sc = {h_sc} mm"),
        ),
        condition(
            "one stud per rib",
            studs_per_rib == 1,
            format!("{studs_per_rib} per rib"),
        ),
        condition("b_0/h_p ≥ 2", b_0 >= 2.0 * h_p, format!("b_0/h_p = {:.4}", b_0 / h_p)),
        condition("h_p ≤ 60 mm", h_p <= 60.0, format!("h_p = {h_p} mm")),
    ];
    let applies = conditions.iter().all(|c| c.pass);
    Ok(DeckEtaMin {
        eta_min: if applies { deck.eta_min } else { general.eta_min },
        deck,
        general,
        conditions,
        applies,
        notes: vec![
            "§6.6.1.2(3) also requires: sheeting spanning perpendicular to the beam with the ribs continuous \
             across it, the studs central in the ribs or alternating left and right along the span, and N_c by \
             the linear method of Figure 6.5 (use m_rd_linear)"
                .into(),
        ],
    })
}

/// One condition of a check: which, pass or fail, why.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Condition {
    /// Clause of EN 1994-1-1.
    pub clause: String,
    /// The requirement.
    pub requirement: String,
    /// Met or not.
    pub pass: bool,
    /// The values compared.
    pub detail: String,
}

/// Whether the studs may be taken as ductile, and so plastic theory with partial connection used.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct DuctilityCheck {
    /// d [mm] (input).
    pub d: f64,
    /// h_sc [mm] (input).
    pub h_sc: f64,
    /// η (input).
    pub eta: f64,
    /// η_min for f_y and L_e.
    pub eta_min: EtaMin,
    /// The conditions, each with its result.
    pub conditions: Vec<Condition>,
    /// All conditions met.
    pub ductile: bool,
}

/// §6.6.1.1(5), §6.6.1.2(1): studs `d`, `h_sc` [mm], steel `fy` [MPa], `l_e` [mm], degree `eta`.
pub fn stud_ductility(d: f64, h_sc: f64, fy: f64, l_e: f64, eta: f64) -> Result<DuctilityCheck, DesignError> {
    positive("d", d)?;
    positive("h_sc", h_sc)?;
    positive("eta", eta)?;
    if eta > 1.0 {
        return Err(DesignError::new(
            "eta",
            format!("the degree of shear connection is at most 1, got {eta}"),
        ));
    }
    let eta_min = minimum_degree_of_connection(fy, l_e)?;
    let conditions = vec![
        Condition {
            clause: "6.6.1.2(1)".into(),
            requirement: "16 ≤ d ≤ 25 mm".into(),
            pass: (16.0..=25.0).contains(&d),
            detail: format!("d = {d} mm"),
        },
        Condition {
            clause: "6.6.1.2(1)".into(),
            requirement: "overall length after welding h_sc ≥ 4 d".into(),
            pass: h_sc >= 4.0 * d,
            detail: format!("h_sc = {h_sc} mm, 4 d = {} mm", 4.0 * d),
        },
        Condition {
            clause: "6.6.1.2(1)".into(),
            requirement: "η ≥ η_min (equal flanges)".into(),
            pass: eta >= eta_min.eta_min,
            detail: format!(
                "η = {eta:.4}, η_min = {:.4} ({:?}, L_e = {} m, f_y = {fy} MPa)",
                eta_min.eta_min,
                eta_min.rule,
                l_e / 1000.0
            ),
        },
    ];
    let ductile = conditions.iter().all(|c| c.pass);
    Ok(DuctilityCheck {
        d,
        h_sc,
        eta,
        eta_min,
        conditions,
        ductile,
    })
}
