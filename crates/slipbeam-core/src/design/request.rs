//! One entry point for every check, as JSON in and JSON out: what the Python module
//! `slipbeam.design` calls. A request names its `check` and gives that check's inputs by the
//! names of its Rust arguments (all required: `null` for an absent option); the answer is the check's result struct serialised (the
//! AISC anchor strengths: `{ "qn": … }`).

use serde::{Deserialize, Serialize};

use super::{
    aisc_flexure, channel_anchor_strength, classify, effective_width, elastic_section, hogging_resistance,
    minimum_degree_of_connection, minimum_degree_of_connection_on_deck, modular_ratio, sagging_resistance,
    shear_resistance, stud_ductility, stud_resistance, stud_strength, Bending, CompositeBeam, Connection, Cracking,
    Deck, Loading, PartialFactors, Slab, SteelSection,
};

/// A check and its inputs [N, mm, MPa].
#[derive(Debug, Clone, Deserialize)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
pub enum Request {
    /// [`sagging_resistance`].
    Sagging {
        beam: CompositeBeam,
        factors: PartialFactors,
        connection: Connection,
        v_ed: f64,
    },
    /// [`hogging_resistance`].
    Hogging {
        beam: CompositeBeam,
        factors: PartialFactors,
        v_ed: f64,
    },
    /// [`shear_resistance`].
    Shear {
        steel: SteelSection,
        factors: PartialFactors,
        v_ed: f64,
    },
    /// [`classify`].
    Class {
        steel: SteelSection,
        bending: Bending,
        z_plastic: f64,
        z_elastic: f64,
        flange_restrained: bool,
    },
    /// [`effective_width`].
    EffectiveWidth { l_e: f64, b_0: f64, b_1: f64, b_2: f64 },
    /// [`stud_resistance`].
    StudResistance {
        d: f64,
        h_sc: f64,
        fu: f64,
        fck: f64,
        ecm: f64,
        deck: Deck,
        factors: PartialFactors,
    },
    /// [`minimum_degree_of_connection`].
    EtaMin { fy: f64, l_e: f64 },
    /// [`minimum_degree_of_connection_on_deck`].
    EtaMinDeck {
        fy: f64,
        l_e: f64,
        d: f64,
        h_sc: f64,
        b_0: f64,
        h_p: f64,
        studs_per_rib: u32,
    },
    /// [`stud_ductility`].
    Ductility {
        d: f64,
        h_sc: f64,
        fy: f64,
        l_e: f64,
        eta: f64,
    },
    /// [`modular_ratio`].
    ModularRatio {
        e_a: f64,
        e_cm: f64,
        loading: Loading,
        phi_t: f64,
    },
    /// [`elastic_section`].
    Elastic {
        beam: CompositeBeam,
        n: f64,
        cracking: Cracking,
    },
    /// [`aisc_flexure`].
    AiscFlexure {
        steel: SteelSection,
        slab: Slab,
        sum_qn: Option<f64>,
    },
    /// [`stud_strength`].
    AiscStud {
        d: f64,
        fc: f64,
        ec: f64,
        fu: f64,
        rg: f64,
        rp: f64,
    },
    /// [`channel_anchor_strength`].
    AiscChannel {
        tf: f64,
        tw: f64,
        la: f64,
        fc: f64,
        ec: f64,
    },
}

/// Why a request fails: the input (dotted path) and what is wrong with it.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{field}: {message}")]
pub struct RequestError {
    /// The offending input.
    pub field: String,
    /// What is wrong.
    pub message: String,
}

impl From<super::DesignError> for RequestError {
    fn from(e: super::DesignError) -> Self {
        Self {
            field: e.field.to_string(),
            message: e.message,
        }
    }
}

#[derive(Serialize)]
struct Strength {
    qn: f64,
}

fn json<T: Serialize>(value: T) -> String {
    // the result structs hold numbers, strings and enums only: serialising cannot fail
    serde_json::to_string(&value).unwrap_or_default()
}

/// Runs the check of the JSON `request`; the result as JSON text.
pub fn run(request: &str) -> Result<String, RequestError> {
    let bad = |field: &str, message: String| RequestError {
        field: field.to_string(),
        message,
    };
    let mut value: serde_json::Value = serde_json::from_str(request).map_err(|e| bad("", format!("not JSON: {e}")))?;
    let Some(map) = value.as_object_mut() else {
        return Err(bad("", "must be an object with a `check`".into()));
    };
    let check = match map.remove("check") {
        Some(serde_json::Value::String(s)) => s,
        _ => return Err(bad("check", "missing: the name of the check (a string)".into())),
    };
    // externally tagged, so that the path of an error runs into the inputs: `check.steel.b`
    let tagged = serde_json::Value::Object([(check.clone(), value)].into_iter().collect());
    let req: Request = serde_path_to_error::deserialize(tagged).map_err(|e| {
        let path = e.path().to_string();
        let field = path.strip_prefix(&check).unwrap_or(&path).trim_start_matches('.');
        bad(if field.is_empty() { "check" } else { field }, e.inner().to_string())
    })?;
    Ok(match req {
        Request::Sagging {
            beam,
            factors,
            connection,
            v_ed,
        } => json(sagging_resistance(&beam, &factors, connection, v_ed)?),
        Request::Hogging { beam, factors, v_ed } => json(hogging_resistance(&beam, &factors, v_ed)?),
        Request::Shear { steel, factors, v_ed } => json(shear_resistance(&steel, &factors, v_ed)?),
        Request::Class {
            steel,
            bending,
            z_plastic,
            z_elastic,
            flange_restrained,
        } => json(classify(&steel, bending, z_plastic, z_elastic, flange_restrained)?),
        Request::EffectiveWidth { l_e, b_0, b_1, b_2 } => json(effective_width(l_e, b_0, b_1, b_2)?),
        Request::StudResistance {
            d,
            h_sc,
            fu,
            fck,
            ecm,
            deck,
            factors,
        } => json(stud_resistance(d, h_sc, fu, fck, ecm, deck, &factors)?),
        Request::EtaMin { fy, l_e } => json(minimum_degree_of_connection(fy, l_e)?),
        Request::EtaMinDeck {
            fy,
            l_e,
            d,
            h_sc,
            b_0,
            h_p,
            studs_per_rib,
        } => json(minimum_degree_of_connection_on_deck(
            fy,
            l_e,
            d,
            h_sc,
            b_0,
            h_p,
            studs_per_rib,
        )?),
        Request::Ductility { d, h_sc, fy, l_e, eta } => json(stud_ductility(d, h_sc, fy, l_e, eta)?),
        Request::ModularRatio {
            e_a,
            e_cm,
            loading,
            phi_t,
        } => json(modular_ratio(e_a, e_cm, loading, phi_t)?),
        Request::Elastic { beam, n, cracking } => json(elastic_section(&beam, n, cracking)?),
        Request::AiscFlexure { steel, slab, sum_qn } => json(aisc_flexure(&steel, &slab, sum_qn)?),
        Request::AiscStud { d, fc, ec, fu, rg, rp } => json(Strength {
            qn: stud_strength(d, fc, ec, fu, rg, rp)?,
        }),
        Request::AiscChannel { tf, tw, la, fc, ec } => json(Strength {
            qn: channel_anchor_strength(tf, tw, la, fc, ec)?,
        }),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A request reaches the check it names with its inputs (the IPE 400 of section.rs, steel
    /// alone: V_pl,a,Rd = A_v f_y/√3 is checked in shear.rs; here only the routing), and a bad
    /// request names the field.
    #[test]
    fn requests_route_and_name_their_errors() {
        let steel = r#"{"h": 400, "b": 180, "tw": 8.6, "tf": 13.5, "r": 21, "fy": 355}"#;
        let unity = r#"{"gamma_m0": 1, "gamma_c": 1, "gamma_s": 1, "gamma_v": 1}"#;
        let out = run(&format!(
            r#"{{"check": "shear", "steel": {steel}, "factors": {unity}, "v_ed": 0}}"#
        ))
        .expect("valid");
        let v: serde_json::Value = serde_json::from_str(&out).expect("json");
        let direct = shear_resistance(
            &serde_json::from_str(steel).expect("steel"),
            &PartialFactors::UNITY,
            0.0,
        )
        .expect("valid");
        assert_eq!(v["v_pl_a_rd"].as_f64(), Some(direct.v_pl_a_rd));
        let e = run(r#"{"check": "eta_min", "fy": 355, "l_e": -1}"#).expect_err("invalid");
        assert_eq!(e.field, "l_e");
        let e = run(r#"{"check": "eta_min", "fy": 355, "le": 1}"#).expect_err("unknown field");
        assert!(e.message.contains("le"), "{e}");
        let e = run(&format!(
            r#"{{"check": "shear", "steel": {{"h": 400}}, "factors": {unity}, "v_ed": 0}}"#
        ))
        .expect_err("missing");
        assert!(e.field.starts_with("steel"), "{e}");
        let q = run(r#"{"check": "aisc_channel", "tf": 10, "tw": 6, "la": 100, "fc": 30, "ec": 25000}"#).expect("ok");
        let v: serde_json::Value = serde_json::from_str(&q).expect("json");
        let by_hand = 0.3 * (10.0 + 3.0) * 100.0 * (30.0f64 * 25000.0).sqrt();
        assert!((v["qn"].as_f64().expect("qn") / by_hand - 1.0).abs() < 1e-12);
    }
}
