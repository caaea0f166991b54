//! Connector strengths from stud geometry (theory.md §4.6, [P-Eq.9–12]).
//!
//! When `connection.studs.stud` is given, a shear law without `du` gets the stud shear strength
//! of the chosen formula (EC4 by default, Kim et al. or AASHTO; EC4 with `deck` times the
//! decking factor k_l or k_t of EN 1994-1-1 §6.6.4) and a `tension_plastic` uplift
//! law without `vu` gets the ACI 318 pull-out strength ψ 8 A_brg f_c. Values given in the model
//! are kept. Units: N per stud (the laws are per stud whenever studs are given).
//!
//! Concrete: f_c defaults to the compressive strength of the slab's concrete law
//! ([`UniaxialLaw::compressive_strength`]: f_cm of `concrete_ec2`, mean, as when comparing with
//! tests) and E_c to its secant modulus ([`UniaxialLaw::secant_modulus`]: the E_cm of
//! `concrete_ec2`, given or from EN 1992-1-1 Table 3.1 at its f_cm); without a concrete slab, f_c
//! must be given and E_c defaults to E_cm = 22 000 ((f_c + 8)/10)^0.3 of Table 3.1 at
//! f_cm = f_c + 8 ([`ec2_table_3_1`], for EC4) or 4700 √f_c (ACI 318, for AASHTO).

use crate::analytical::studs;
use crate::error::Issue;
use crate::material::{ec2_table_3_1, UniaxialLaw, FCM_MINUS_FCK};
use crate::spec::{ModelSpec, RibDirection, SectionSpec, StudDeckSpec, StudShearFormula, StudSpec, UpliftLawSpec};

/// A value derived from the input: `field` = `value` `unit` from `source`.
#[derive(Debug, Clone, PartialEq)]
pub struct Derived {
    /// Path of the field it fills in (`connection.shear.du`, `connection.uplift.vu`).
    pub field: &'static str,
    /// The value.
    pub value: f64,
    /// Its unit (`N per stud`).
    pub unit: &'static str,
    /// The formula and its inputs.
    pub source: String,
}

impl std::fmt::Display for Derived {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "{} = {:.0} {} from {}",
            self.field, self.value, self.unit, self.source
        )
    }
}

/// The model with the derived strengths filled in, a record per derived value, and the problems
/// found (field path and message).
pub fn resolve(spec: &ModelSpec) -> (ModelSpec, Vec<Derived>, Vec<Issue>) {
    let mut out = spec.clone();
    let (mut notes, mut issues) = (Vec::new(), Vec::new());
    let stud = spec.connection.studs.as_ref().and_then(|s| s.stud);
    let need_du = out.connection.shear.du_mut().is_some_and(|d| d.is_none());
    let need_vu = matches!(&spec.connection.uplift, UpliftLawSpec::TensionPlastic(t) if t.vu.is_none());
    let Some(stud) = stud else {
        if need_du {
            issues.push(Issue::new(
                "connection.shear.du",
                "missing: give the strength D_u, or the stud geometry in connection.studs.stud to derive it",
            ));
        }
        if need_vu {
            issues.push(Issue::new(
                "connection.uplift.vu",
                "missing: give the tensile strength V_u, or the stud geometry in connection.studs.stud to derive it",
            ));
        }
        return (out, notes, issues);
    };
    // The geometry is checked whenever it is given, used or not.
    let given = [
        ("d", Some(stud.d), "[mm]"),
        ("h", stud.h, "[mm]"),
        ("dh", stud.dh, "[mm]"),
        ("fu", Some(stud.fu), "[MPa]"),
        ("fc", stud.fc, "[MPa]"),
        ("ec", stud.ec, "[MPa]"),
        ("gamma_v", Some(stud.gamma_v), ""),
        ("psi", Some(stud.psi), ""),
        ("deck.b0", stud.deck.map(|k| k.b0), "[mm]"),
        ("deck.hp", stud.deck.map(|k| k.hp), "[mm]"),
        ("deck.kt_max", stud.deck.and_then(|k| k.kt_max), ""),
    ];
    let before = issues.len();
    for (name, value, unit) in given {
        if let Some(v) = value.filter(|v| !(v.is_finite() && *v > 0.0)) {
            issues.push(Issue::new(
                format!("connection.studs.stud.{name}"),
                format!("must be a finite number > 0 {unit}, got {v}")
                    .replace("  ", " ")
                    .replace(" ,", ","),
            ));
        }
    }
    if let Some(deck) = stud.deck {
        if deck.nr == 0 {
            issues.push(Issue::new(
                "connection.studs.stud.deck.nr",
                "must be at least one stud per rib, got 0",
            ));
        }
        if let Some(m) = deck.kt_max.filter(|m| *m > 1.0) {
            issues.push(Issue::new(
                "connection.studs.stud.deck.kt_max",
                format!("must be at most 1 (EN 1994-1-1 Table 6.2: 0.60 to 1.0), got {m}"),
            ));
        }
    }
    if issues.len() > before {
        return (out, notes, issues);
    }
    let slab = slab_concrete(&spec.layers.concrete.section);
    let fc = stud
        .fc
        .or_else(|| slab.as_ref().and_then(UniaxialLaw::compressive_strength));
    let Some(fc) = fc else {
        if need_du || need_vu {
            issues.push(Issue::new(
                "connection.studs.stud.fc",
                "missing: the slab has no concrete law (such as concrete_ec2) to take it from, so give the concrete strength f_c [MPa]",
            ));
        }
        return (out, notes, issues);
    };
    let slab_e = slab.as_ref().and_then(UniaxialLaw::secant_modulus);
    // what f_c is, for the notes: given, or the slab law's strength (f_cm of concrete_ec2: a mean
    // value, as for a comparison with tests)
    let fc_is = if stud.fc.is_some() {
        "f_c"
    } else {
        "f_c = f_cm of the slab"
    };
    if need_du {
        match shear_strength(&stud, fc, fc_is, slab_e) {
            Ok((du, how)) => {
                notes.push(Derived {
                    field: "connection.shear.du",
                    value: du,
                    unit: "N per stud",
                    source: how,
                });
                if let Some(slot) = out.connection.shear.du_mut() {
                    *slot = Some(du);
                }
            }
            Err(issue) => issues.push(issue),
        }
    }
    if need_vu {
        match stud.dh {
            None => issues.push(Issue::new(
                "connection.studs.stud.dh",
                "missing: the head diameter d_h [mm] is needed to derive connection.uplift.vu (ACI 318 pull-out)",
            )),
            Some(dh) => match studs::aci_pullout(stud.d, dh, fc, stud.psi) {
                Ok(vu) => {
                    notes.push(Derived {
                        field: "connection.uplift.vu",
                        value: vu,
                        unit: "N per stud",
                        source: format!(
                            "the ACI 318 pull-out strength ψ 8 A_brg f_c (d = {} mm, d_h = {dh} mm, {fc_is} = {fc} MPa, ψ = {})",
                            stud.d, stud.psi
                        ),
                    });
                    if let UpliftLawSpec::TensionPlastic(t) = &mut out.connection.uplift {
                        t.vu = Some(vu);
                    }
                }
                Err(e) => issues.push(stud_issue(e)),
            },
        }
    }
    (out, notes, issues)
}

/// D_u [N] of the chosen formula, with a description of how it was obtained; with `deck`, the
/// EC4 resistance times the decking factor k_l or k_t of EN 1994-1-1 §6.6.4
/// ([`studs::k_l`], [`studs::k_t`], shared with the design checks).
fn shear_strength(stud: &StudSpec, fc: f64, fc_is: &str, slab_e: Option<f64>) -> Result<(f64, String), Issue> {
    let (d, fu) = (stud.d, stud.fu);
    if stud.deck.is_some() && stud.shear_strength != StudShearFormula::Ec4 {
        return Err(Issue::new(
            "connection.studs.stud.deck",
            "the decking factors k_l and k_t are those of EN 1994-1-1 §6.6.4, for its stud resistance: use \
             shear_strength = \"ec4\" with a deck, or give the strength du in the shear law",
        ));
    }
    match stud.shear_strength {
        StudShearFormula::Kim => studs::kim(d, fu)
            .map(|v| (v, format!("Kim et al. 0.725 A_sc f_u (d = {d} mm, f_u = {fu} MPa)")))
            .map_err(stud_issue),
        StudShearFormula::Ec4 => {
            let Some(h) = stud.h else {
                return Err(Issue::new(
                    "connection.studs.stud.h",
                    "missing: EN 1994-1-1 needs the stud height after welding h_sc [mm]",
                ));
            };
            let ec = stud
                .ec
                .or(slab_e)
                .unwrap_or_else(|| ec2_table_3_1(fc + FCM_MINUS_FCK).e_cm);
            // §6.6.4.2(1): f_u ≤ 450 MPa in ribs transverse to the beam
            let transverse = stud.deck.is_some_and(|k| k.ribs == RibDirection::Transverse);
            let fu_used = if transverse {
                fu.min(studs::TRANSVERSE_FU_MAX)
            } else {
                fu
            };
            let (k, deck_how) = match stud.deck {
                None => (1.0, String::new()),
                Some(deck) => deck_factor(&deck, h)?,
            };
            studs::ec4(d, h, fu_used, fc, ec, stud.gamma_v)
                .map(|v| {
                    let g = stud.gamma_v;
                    let fu_is = if fu_used < fu {
                        format!(
                            "f_u = {fu_used} MPa (of {fu}; at most {} in transverse ribs, §6.6.4.2(1))",
                            studs::TRANSVERSE_FU_MAX
                        )
                    } else {
                        format!("f_u = {fu} MPa")
                    };
                    let how = format!(
                        "EN 1994-1-1 §6.6.3.1 (d = {d} mm, h_sc = {h} mm, {fu_is}, {fc_is} = {fc} MPa, \
                         E_cm = {ec:.0} MPa, γ_V = {g}){deck_how}"
                    );
                    (k * v, how)
                })
                .map_err(stud_issue)
        }
        StudShearFormula::Aashto => {
            let ec = stud.ec.or(slab_e).unwrap_or_else(|| 4700.0 * fc.sqrt());
            studs::aashto(d, fc, ec, fu)
                .map(|v| {
                    let how = format!(
                        "AASHTO LRFD 0.5 A_sc √(f_c E_c) ≤ A_sc f_u (d = {d} mm, {fc_is} = {fc} MPa, E_c = {ec:.0} MPa, \
                         f_u = {fu} MPa)"
                    );
                    (v, how)
                })
                .map_err(stud_issue)
        }
    }
}

/// The decking factor of EN 1994-1-1 §6.6.4 for a stud of height `h` [mm] and its description
/// (" × k_t = … (§6.6.4.2, Eq. 6.23: …)").
fn deck_factor(deck: &StudDeckSpec, h: f64) -> Result<(f64, String), Issue> {
    let (b0, hp) = (deck.b0, deck.hp);
    match deck.ribs {
        RibDirection::Parallel => {
            let (k, used) = studs::k_l(b0, hp, h).map_err(stud_issue)?;
            let limited = if used < h {
                format!(", h_sc = h_p + 75 = {used} mm in the formula")
            } else {
                String::new()
            };
            Ok((
                k,
                format!(" × k_l = {k:.4} (§6.6.4.1 Eq. 6.22, ribs parallel: b_0 = {b0} mm, h_p = {hp} mm{limited})"),
            ))
        }
        RibDirection::Transverse => {
            let Some(kt_max) = deck.kt_max else {
                return Err(Issue::new(
                    "connection.studs.stud.deck.kt_max",
                    "missing: ribs transverse to the beam need k_t,max of EN 1994-1-1 Table 6.2 (e.g. 0.85 for one \
                     stud per rib welded through sheeting of t ≤ 1 mm, d ≤ 20 mm)",
                ));
            };
            let nr = deck.nr;
            let k = studs::k_t(b0, hp, h, nr, kt_max).map_err(stud_issue)?;
            Ok((
                k,
                format!(
                    " × k_t = {k:.4} (§6.6.4.2 Eq. 6.23, ribs transverse: b_0 = {b0} mm, h_p = {hp} mm, n_r = {nr}, \
                     k_t,max = {kt_max})"
                ),
            ))
        }
    }
}

/// The issue of a formula's input error, at its field under `connection.studs.stud`.
fn stud_issue(e: studs::StudError) -> Issue {
    let field = match e.field {
        "h_sc" => "h",
        "fck" => "fc",
        "Ecm" | "Ec" => "ec",
        "deck.b_0" => "deck.b0",
        "deck.h_p" => "deck.hp",
        "deck.n_r" => "deck.nr",
        "deck.k_t_max" => "deck.kt_max",
        other => other,
    };
    Issue::new(format!("connection.studs.stud.{field}"), e.message)
}

/// The concrete law of the slab, if its section is made of one ([`crate::spec::MaterialSpec::concrete_law`]).
fn slab_concrete(section: &SectionSpec) -> Option<UniaxialLaw> {
    match section {
        SectionSpec::Rectangle(r) => r.material.concrete_law(),
        SectionSpec::DeckSlab(r) => r.material.concrete_law(),
        SectionSpec::ISection(i) => i.material.concrete_law(),
        SectionSpec::Catalogue(c) => c.material.concrete_law(),
        SectionSpec::Fibres(f) => f.fibres.iter().find_map(|f| f.material.concrete_law()),
        SectionSpec::Elastic(_) => None,
    }
}
