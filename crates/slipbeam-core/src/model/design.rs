//! The design checks of a model: its composite section read as the inputs of
//! [`crate::design`], and the EN 1994-1-1 checks of that section with the strengths the analysis
//! uses, all partial factors 1 (what an FE peak is compared with).
//!
//! How the model is read (docs/design.md "The checks of a model"):
//! * steel (layer a): an `i_section` or a `catalogue` section: h, b, t_w, t_f, r as the fibres
//!   are built; f_y = the yield stress of its law ([`crate::material::UniaxialLaw::yield_stress`]:
//!   f_y of `steel_bilinear` and `steel_trilinear`, the first point of a `multilinear` curve); with separate flange and web materials the smaller f_y (the design
//!   section has one f_y; said in a note); E_a of the flange law;
//! * slab (layer b): a `rectangle` with a concrete law: b_eff = its width (the slab of the model
//!   is the effective width), h_c = its depth, f_c = the law's compressive strength (f_cm of
//!   `concrete_ec2`: the mean strength the analysis uses, not f_ck), E_cm its secant modulus; the
//!   slab underside lies (h_a − h/2) + (h_b − h_c/2) above the steel top (a haunch or the ribs);
//! * reinforcement: the rebars of the rectangle as one layer, A_s = Σ A_i at the area-weighted
//!   depth, f_sk = the smallest yield stress of their laws (bars whose law has none are left out,
//!   with a note);
//! * the connection: the shear strength D_u of the connector law (as the analysis uses it,
//!   [`crate::model::connection::strengths`]), smeared (N/mm) or per row of studs (N).
//!
//! Any other section (elastic, explicit fibres, a steel law without a yield stress) cannot be
//! read: [`model_design`] says which field and why.

use serde::{Deserialize, Serialize};

use crate::design::{
    classify, elastic_section, hogging_resistance, minimum_degree_of_connection, modular_ratio, sagging_resistance,
    shear_resistance, stud_ductility, Bending, CompositeBeam, Connection, Cracking, DuctilityCheck, ElasticSection,
    EtaMin, HoggingResistance, Loading, PartialFactors, Reinforcement, SaggingResistance, SectionClass,
    ShearResistance, Slab, SteelSection,
};
use crate::spec::{MaterialSpec, ModelSpec, Placement, SectionSpec};

use super::connection::{rows, strengths};

/// Why the model's section cannot be checked: the field and the reason.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{field}: {message}")]
pub struct NotCheckable {
    /// The field of the model file (`layers.steel.section`).
    pub field: String,
    /// Why.
    pub message: String,
}

fn not_checkable(field: &str, message: impl Into<String>) -> NotCheckable {
    NotCheckable {
        field: field.to_string(),
        message: message.into(),
    }
}

/// The strength of the shear connection along the beam.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "layout", rename_all = "snake_case")]
pub enum ConnectorStrength {
    /// A strength per unit length along the whole beam [N/mm].
    Smeared {
        /// D_u per unit length [N/mm].
        strength: f64,
    },
    /// Rows of studs: [x [mm], strength of the row [N]] each.
    Rows {
        /// The rows.
        rows: Vec<[f64; 2]>,
    },
    /// No strength (a linear shear law): the degree of connection cannot be found.
    Unknown {
        /// Why.
        reason: String,
    },
}

impl ConnectorStrength {
    /// The strength of the connectors in [x0, x1] [N] (a row on a bound counts), `None` when
    /// unknown.
    pub fn between(&self, x0: f64, x1: f64) -> Option<f64> {
        let (a, b) = (x0.min(x1), x0.max(x1));
        match self {
            Self::Smeared { strength } => Some(strength * (b - a)),
            Self::Rows { rows } => {
                let tol = crate::check::tol(b.abs().max(1.0));
                Some(
                    rows.iter()
                        .filter(|r| r[0] >= a - tol && r[0] <= b + tol)
                        .map(|r| r[1])
                        .sum(),
                )
            }
            Self::Unknown { .. } => None,
        }
    }
}

/// The model read as the inputs of the design checks.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ModelDesign {
    /// The composite section (steel, slab, reinforcement) with the analysis' strengths.
    pub beam: CompositeBeam,
    /// Elastic modulus of the steel E_a [MPa].
    pub e_a: f64,
    /// Secant modulus of the concrete E_cm [MPa].
    pub e_cm: f64,
    /// The connectors' shear strength along the beam.
    pub connectors: ConnectorStrength,
    /// Stud shank diameter d and height h_sc [mm], when the model gives them (for the ductility
    /// conditions of §6.6.1.2).
    pub stud: Option<[f64; 2]>,
    /// Total length of the beam [mm].
    pub length: f64,
    /// How the model was read, where a choice was made.
    pub notes: Vec<String>,
}

fn steel_yield(field: &str, m: &MaterialSpec, thickness: f64) -> Result<(f64, f64), NotCheckable> {
    let law = m.with_default_thickness(thickness).law();
    match law.yield_stress() {
        Some(fy) if fy.is_finite() && fy > 0.0 => Ok((fy, law.initial_modulus())),
        _ => Err(not_checkable(
            field,
            format!(
                "the law `{}` has no yield stress; the design checks need steel_bilinear, steel_trilinear or a multilinear curve (f_y: its first point)",
                law.name()
            ),
        )),
    }
}

fn section_type(s: &SectionSpec) -> &'static str {
    match s {
        SectionSpec::Elastic(_) => "elastic",
        SectionSpec::Rectangle(_) => "rectangle",
        SectionSpec::DeckSlab(_) => "deck_slab",
        SectionSpec::ISection(_) => "i_section",
        SectionSpec::Catalogue(_) => "catalogue",
        SectionSpec::Fibres(_) => "fibres",
    }
}

/// The steel section, E_a and notes.
fn steel(spec: &ModelSpec, notes: &mut Vec<String>) -> Result<(SteelSection, f64), NotCheckable> {
    let p = "layers.steel.section";
    let (dims, material, flange, web) = match &spec.layers.steel.section {
        SectionSpec::ISection(s) => (
            [s.h, s.b, s.tw, s.tf, s.r],
            &s.material,
            &s.flange_material,
            &s.web_material,
        ),
        SectionSpec::Catalogue(c) => {
            let Some(r) = crate::section::builders::catalogue(&c.name) else {
                return Err(not_checkable(&format!("{p}.name"), "not in the catalogue"));
            };
            (
                [r.h, r.b, r.tw, r.tf, r.r],
                &c.material,
                &c.flange_material,
                &c.web_material,
            )
        }
        other => {
            return Err(not_checkable(
                p,
                format!(
                    "the section is of type `{}`; the design checks need an `i_section` or a `catalogue` section",
                    section_type(other)
                ),
            ))
        }
    };
    let [h, b, tw, tf, r] = dims;
    let (fy_f, e_a) = steel_yield(
        &format!(
            "{p}.{}",
            if flange.is_some() {
                "flange_material"
            } else {
                "material"
            }
        ),
        flange.as_ref().unwrap_or(material),
        tf,
    )?;
    let (fy_w, _) = steel_yield(
        &format!("{p}.{}", if web.is_some() { "web_material" } else { "material" }),
        web.as_ref().unwrap_or(material),
        tw,
    )?;
    if fy_f != fy_w {
        notes.push(format!(
            "{p}: flange f_y = {fy_f} MPa, web f_y = {fy_w} MPa; the design section takes the smaller, {} MPa",
            fy_f.min(fy_w)
        ));
    }
    Ok((
        SteelSection {
            h,
            b,
            tw,
            tf,
            r,
            fy: fy_f.min(fy_w),
        },
        e_a,
    ))
}

/// The slab, E_cm, the reinforcement and notes.
fn slab(
    spec: &ModelSpec,
    steel_depth: f64,
    notes: &mut Vec<String>,
) -> Result<(Slab, f64, Option<Reinforcement>), NotCheckable> {
    let p = "layers.concrete.section";
    let rect = match &spec.layers.concrete.section {
        SectionSpec::Rectangle(r) => r,
        other => {
            return Err(not_checkable(
                p,
                format!(
                    "the section is of type `{}`; the design checks need a `rectangle` slab",
                    section_type(other)
                ),
            ))
        }
    };
    let law = rect.material.law();
    let (Some(fc), Some(e_cm)) = (law.compressive_strength(), law.secant_modulus()) else {
        return Err(not_checkable(
            &format!("{p}.material"),
            format!(
                "the law `{}` is not a concrete law, which the design checks need",
                law.name()
            ),
        ));
    };
    let h_a = spec.layers.steel.h.unwrap_or(steel_depth / 2.0);
    let h_b = spec.layers.concrete.h.unwrap_or(rect.depth / 2.0);
    let gap = (h_a - steel_depth / 2.0) + (h_b - rect.depth / 2.0);
    let tol = crate::check::tol(steel_depth + rect.depth);
    if gap < -tol {
        return Err(not_checkable(
            "layers.steel.h",
            format!(
                "with h_a = {h_a} mm and h_b = {h_b} mm the slab overlaps the steel by {} mm",
                -gap
            ),
        ));
    }
    notes.push(format!(
        "slab: b_eff = {} mm (the width of the model's slab), h_c = {} mm, f_c = {fc} MPa (the strength \
         of the analysis' concrete law; for a concrete_ec2 law its mean f_cm, not f_ck)",
        rect.width, rect.depth
    ));
    // the bars whose law yields, as one layer
    let (mut bars, mut left_out) = (Vec::new(), Vec::new());
    for (k, bar) in rect.rebars.iter().enumerate() {
        match bar.material.law().yield_stress() {
            Some(f) => bars.push((bar.area, bar.from_top, f)),
            None => left_out.push(k),
        }
    }
    if !left_out.is_empty() {
        notes.push(format!(
            "{p}.rebars{left_out:?}: a law without a yield stress; these bars are left out of the checks"
        ));
    }
    let mut reinforcement = None;
    if !bars.is_empty() {
        let area: f64 = bars.iter().map(|b| b.0).sum();
        let depth = bars.iter().map(|b| b.0 * b.1).sum::<f64>() / area;
        let fsk = bars.iter().map(|b| b.2).fold(f64::INFINITY, f64::min);
        if bars.len() > 1 {
            notes.push(format!(
                "reinforcement: {} layers read as one, A_s = {area} mm² at {} mm below the slab top, f_sk = {fsk} \
                 MPa (the smallest)",
                bars.len(),
                crate::check::significant(depth)
            ));
        }
        reinforcement = Some(Reinforcement { area, depth, fsk });
    }
    Ok((
        Slab {
            b_eff: rect.width,
            h_c: rect.depth,
            gap: gap.max(0.0),
            fc,
        },
        e_cm,
        reinforcement,
    ))
}

/// The connectors' strength along the beam and notes.
fn connectors(spec: &ModelSpec, length: f64) -> ConnectorStrength {
    let Some(du) = strengths(&spec.connection)[0] else {
        return ConnectorStrength::Unknown {
            reason: "the shear law of the connection has no strength (linear)".to_string(),
        };
    };
    match &spec.connection.studs {
        Some(studs) if studs.placement == Placement::Discrete || studs.spacing.is_none() => ConnectorStrength::Rows {
            rows: rows(studs, length).into_iter().map(|(x, n)| [x, n * du]).collect(),
        },
        _ => ConnectorStrength::Smeared { strength: du },
    }
}

/// The model `spec` (valid: [`crate::Model::from_spec`] accepts it) read as design inputs, or
/// why it cannot be.
pub fn model_design(spec: &ModelSpec) -> Result<ModelDesign, NotCheckable> {
    let (spec, _, _) = super::studs::resolve(spec);
    let mut notes = Vec::new();
    let (steel, e_a) = steel(&spec, &mut notes)?;
    let (slab, e_cm, reinforcement) = slab(&spec, steel.h, &mut notes)?;
    let length: f64 = spec.beam.spans.iter().sum();
    let beam = CompositeBeam {
        steel,
        slab,
        reinforcement,
    };
    beam.validate().map_err(|e| not_checkable(e.field, e.message))?;
    Ok(ModelDesign {
        beam,
        e_a,
        e_cm,
        connectors: connectors(&spec, length),
        stud: spec
            .connection
            .studs
            .as_ref()
            .and_then(|s| s.stud)
            .and_then(|s| s.h.map(|h| [s.d, h])),
        length,
        notes,
    })
}

/// Where the sagging moment is largest and the points of zero moment either side [mm].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SaggingRegion {
    /// The sections of the largest moment, from and to: one section (both equal) under a point
    /// load, the span between the loads of four-point bending [mm].
    pub span: [f64; 2],
    /// The nearest points of zero moment (or the beam's ends) on its left and right [mm].
    pub zero: [f64; 2],
}

/// The degree of connection at a section of largest sagging moment.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CriticalSection {
    /// Where the moment is largest (input).
    pub region: SaggingRegion,
    /// The section checked [mm]: the end of `region.span` whose shear span has the weaker
    /// connectors.
    pub x: f64,
    /// N_c = the smaller of the connectors' strengths between the zero point left and the span's
    /// start and between its end and the zero point right [N].
    pub n_c: f64,
    /// L_e = the distance between the zero points [mm] (§6.6.1.2).
    pub l_e: f64,
    /// M_Rd with N_c (plastic theory and the linear rule).
    pub sagging: SaggingResistance,
    /// η_min for L_e and f_y.
    pub eta_min: EtaMin,
    /// The ductility conditions of studs (with the stud geometry and η < 1).
    pub ductility: Option<DuctilityCheck>,
}

/// The checks of a model's section, all factors 1 and with the strengths of the analysis.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ModelChecks {
    /// The inputs as read from the model.
    pub design: ModelDesign,
    /// M_pl,Rd with full shear connection.
    pub sagging: SaggingResistance,
    /// At the section of largest sagging moment, when given and the connectors have a strength.
    pub critical: Option<CriticalSection>,
    /// M_pl,Rd⁻, with reinforcement.
    pub hogging: Option<HoggingResistance>,
    /// V_pl,a,Rd.
    pub shear: ShearResistance,
    /// Class of the steel in sagging (compression flange held by the slab).
    pub class_sagging: SectionClass,
    /// Class of the steel in hogging (with reinforcement).
    pub class_hogging: Option<SectionClass>,
    /// The uncracked section, short term (n₀ = E_a/E_cm).
    pub elastic: ElasticSection,
    /// The cracked section (steel and bars), with reinforcement.
    pub elastic_cracked: Option<ElasticSection>,
    /// What the engineer should know.
    pub notes: Vec<String>,
}

fn design_error(e: crate::design::DesignError) -> NotCheckable {
    not_checkable(e.field, e.message)
}

/// The checks of `design` with unit partial factors; at `region` also the degree of shear
/// connection (when the connectors have a strength).
pub fn model_checks(design: &ModelDesign, region: Option<SaggingRegion>) -> Result<ModelChecks, NotCheckable> {
    let f = PartialFactors::UNITY;
    let beam = &design.beam;
    let sagging = sagging_resistance(beam, &f, Connection::Full, 0.0).map_err(design_error)?;
    let mut notes = Vec::new();
    let critical = match (region, &design.connectors) {
        (Some(_), ConnectorStrength::Unknown { reason }) => {
            notes.push(format!("the degree of shear connection is not computed: {reason}"));
            None
        }
        (Some(region), connectors) => {
            let ([z0, z1], [a, b]) = (region.zero, region.span);
            let left = connectors.between(z0, a).unwrap_or(0.0);
            let right = connectors.between(b, z1).unwrap_or(0.0);
            let (n_c, x) = if left <= right { (left, a) } else { (right, b) };
            let l_e = (z1 - z0).abs();
            if n_c > 0.0 && l_e > 0.0 {
                let partial = sagging_resistance(beam, &f, Connection::Partial { n_c }, 0.0).map_err(design_error)?;
                let eta_min = minimum_degree_of_connection(beam.steel.fy, l_e).map_err(design_error)?;
                let ductility = match design.stud {
                    Some([d, h_sc]) if partial.eta < 1.0 => {
                        Some(stud_ductility(d, h_sc, beam.steel.fy, l_e, partial.eta).map_err(design_error)?)
                    }
                    _ => None,
                };
                if partial.eta < eta_min.eta_min {
                    notes.push(format!(
                        "η = {} < η_min = {} (§6.6.1.2): the code allows neither plastic theory nor the linear rule \
                         with this partial connection (the studs do not count as ductile); M_Rd is given for comparison",
                        crate::check::significant(partial.eta),
                        crate::check::significant(eta_min.eta_min)
                    ));
                }
                Some(CriticalSection {
                    region,
                    x,
                    n_c,
                    l_e,
                    sagging: partial,
                    eta_min,
                    ductility,
                })
            } else {
                notes.push(format!(
                    "no connectors between the section at x = {} mm and a point of zero moment: the degree of \
                     connection is 0",
                    x
                ));
                None
            }
        }
        (None, _) => None,
    };
    let hogging = match beam.reinforcement {
        Some(_) => Some(hogging_resistance(beam, &f, 0.0).map_err(design_error)?),
        None => None,
    };
    let shear = shear_resistance(&beam.steel, &f, 0.0).map_err(design_error)?;
    let n0 = modular_ratio(design.e_a, design.e_cm, Loading::ShortTerm, 0.0)
        .map_err(design_error)?
        .n_l;
    let elastic = elastic_section(beam, n0, Cracking::Uncracked).map_err(design_error)?;
    let class_sagging = classify(
        &beam.steel,
        Bending::Sagging,
        sagging.full.steel_pna,
        elastic.na_below_steel_top,
        true,
    )
    .map_err(design_error)?;
    let (elastic_cracked, class_hogging) = match &hogging {
        Some(hog) => {
            let cracked = elastic_section(beam, n0, Cracking::Cracked).map_err(design_error)?;
            let z_el = cracked.na_below_steel_top;
            let class =
                classify(&beam.steel, Bending::Hogging, hog.block.steel_pna, z_el, false).map_err(design_error)?;
            (Some(cracked), Some(class))
        }
        None => (None, None),
    };
    Ok(ModelChecks {
        design: design.clone(),
        sagging,
        critical,
        hogging,
        shear,
        class_sagging,
        class_hogging,
        elastic,
        elastic_cracked,
        notes,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A simply supported IPE 400 under an 800 × 100 mm slab (PI4's section, f_y = 240, f_cm =
    /// 35), studs of 102 kN per row every 400 mm from 200 mm.
    fn spec(steel_h: &str, placement: &str, extra_rebar: bool) -> ModelSpec {
        let rebars = if extra_rebar {
            r#"rebars = [
                { area = 600.0, from_top = 20.0, material = { type = "steel_bilinear", E = 2e5, fy = 500.0 } },
                { area = 200.0, from_top = 80.0, material = { type = "steel_bilinear", E = 2e5, fy = 450.0 } },
            ]"#
        } else {
            ""
        };
        ModelSpec::from_toml(&format!(
            r#"
            [beam]
            spans = [5000.0]
            [layers.steel]
            {steel_h}
            section = {{ type = "catalogue", name = "IPE400", material = {{ type = "steel_bilinear", E = 210000.0, fy = 240.0 }} }}
            [layers.concrete.section]
            type = "rectangle"
            width = 800.0
            depth = 100.0
            material = {{ type = "concrete_ec2", fcm = 35.0 }}
            {rebars}
            [connection]
            shear = {{ type = "elastic_plastic", k = 1e5, du = 102e3 }}
            uplift = {{ type = "linear", k = 1e5 }}
            studs = {{ per_row = 1, spacing = 400.0, first = 200.0, placement = "{placement}" }}
            [[supports]]
            x = 0.0
            type = "pin"
            [[supports]]
            x = 5000.0
            type = "roller"
            [[loads]]
            type = "point"
            x = 2500.0
            fy = -1.0
            "#
        ))
        .expect("valid model")
    }

    #[test]
    fn the_section_is_read_as_built() {
        let d = model_design(&spec("", "smeared", true)).expect("checkable");
        let s = d.beam.steel;
        assert_eq!(
            [s.h, s.b, s.tw, s.tf, s.r, s.fy],
            [400.0, 180.0, 8.6, 13.5, 21.0, 240.0]
        );
        assert_eq!(
            [d.beam.slab.b_eff, d.beam.slab.h_c, d.beam.slab.gap, d.beam.slab.fc],
            [800.0, 100.0, 0.0, 35.0]
        );
        assert_eq!(d.e_a, 210000.0);
        // bars: 800 mm² at (600·20 + 200·80)/800 = 35 mm, the smaller f_sk
        let bars = d.beam.reinforcement.expect("bars");
        assert_eq!([bars.area, bars.depth, bars.fsk], [800.0, 35.0, 450.0]);
        assert_eq!(
            d.connectors,
            ConnectorStrength::Smeared {
                strength: 102e3 / 400.0
            }
        );
        // the slab lifted 30 mm above the steel top: a haunch
        let lifted = model_design(&spec("h = 230.0", "smeared", false)).expect("checkable");
        assert!((lifted.beam.slab.gap - 30.0).abs() < 1e-12);
        let overlap = model_design(&spec("h = 150.0", "smeared", false)).expect_err("overlap");
        assert_eq!(overlap.field, "layers.steel.h");
    }

    /// Discrete rows at 200, 600, …, 5000 mm (the layout places one on the end support): 6 in
    /// [0, 2500], 7 in [2500, 5000]; a row on a bound counts; N_c is the smaller side.
    #[test]
    fn connector_strength_between_two_points() {
        let d = model_design(&spec("", "discrete", false)).expect("checkable");
        assert_eq!(d.connectors.between(0.0, 2500.0), Some(6.0 * 102e3));
        assert_eq!(d.connectors.between(5000.0, 2500.0), Some(7.0 * 102e3));
        assert_eq!(d.connectors.between(200.0, 600.0), Some(2.0 * 102e3));
        let smeared = ConnectorStrength::Smeared { strength: 255.0 };
        assert_eq!(smeared.between(1000.0, 0.0), Some(255e3));
        let region = SaggingRegion {
            span: [2500.0, 2500.0],
            zero: [0.0, 5000.0],
        };
        let c = model_checks(&d, Some(region)).expect("checks");
        let crit = c.critical.expect("critical");
        assert_eq!((crit.n_c, crit.l_e), (6.0 * 102e3, 5000.0));
        assert!((crit.sagging.eta - 6.0 * 102e3 / c.sagging.n_c_f).abs() < 1e-15);
    }

    #[test]
    fn other_sections_are_not_checkable() {
        let mut s = spec("h = 200.0", "smeared", false);
        s.layers.steel.section = SectionSpec::Elastic(crate::spec::ElasticSectionSpec {
            e: 2.1e5,
            a: 8446.0,
            i: 2.3e8,
        });
        let e = model_design(&s).expect_err("elastic");
        assert_eq!(e.field, "layers.steel.section");
        assert!(e.message.contains("`elastic`"), "{e}");
    }
}
