//! Goal: steel by grade and concrete by strength class or f_ck give the laws of the code tables'
//! numbers, and say so in the model's notes.
//! Reference: EN 1993-1-1:2005 Table 3.1 (EN 10025-2: S355 f_y = 355, f_u = 510 MPa for t ≤ 40 mm,
//! 335 / 470 for 40 < t ≤ 80 mm; S235 235 / 360) and EN 1992-1-1:2004 Table 3.1 (C30/37: f_ck = 30,
//! f_cm = f_ck + 8 = 38 MPa), by hand.

use slipbeam_core::spec::ModelSpec;
use slipbeam_core::Model;

const STEEL: &str = r#"material = { type = "steel_bilinear", E = 210000.0, fy = 240.0, Eh = 1050.0 }"#;
const CONCRETE: &str = "fcm = 35.0, Ecm = 32000.0";

/// PI4 with the steel material and the concrete strength keys replaced.
fn pi4(steel: &str, concrete: &str) -> Model {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../python/slipbeam/examples/pi4.toml"
    ))
    .expect("example");
    assert!(text.contains(STEEL) && text.contains(CONCRETE));
    let text = text
        .replace(STEEL, &format!("material = {steel}"))
        .replace(CONCRETE, concrete);
    Model::from_spec(&ModelSpec::from_toml(&text).expect("parses")).expect("valid")
}

#[test]
fn steel_by_grade_is_the_table_value() {
    let given = |fy: f64| format!("{{ type = \"steel_bilinear\", E = 210000.0, fy = {fy}, Eh = 1050.0 }}");
    let graded = |g: &str, t: f64| {
        format!("{{ type = \"steel_bilinear\", E = 210000.0, grade = \"{g}\", thickness = {t}, Eh = 1050.0 }}")
    };
    for (grade, t, fy) in [
        ("S355", 13.5, 355.0),
        ("S355", 40.0, 355.0),
        ("S355", 50.0, 335.0),
        ("S235", 80.0, 215.0),
    ] {
        let (a, b) = (pi4(&graded(grade, t), CONCRETE), pi4(&given(fy), CONCRETE));
        assert_eq!(a.section_a, b.section_a, "{grade} t = {t}");
        let note = a
            .notes
            .iter()
            .find(|n| n.starts_with("layers.steel.section.material: "))
            .expect("a note");
        assert!(
            note.contains(&format!(
                "f_y = {fy} MPa of {grade} for t = {t} mm (EN 1993-1-1 Table 3.1"
            )),
            "{note}"
        );
    }
    let tri =
        |keys: &str| format!("{{ type = \"steel_trilinear\", E = 210000.0, {keys}, eps_sh = 0.012, Esh = 4200.0 }}");
    let (a, b) = (
        pi4(&tri("grade = \"S355\", thickness = 13.5"), CONCRETE),
        pi4(&tri("fy = 355.0, fu = 510.0"), CONCRETE),
    );
    assert_eq!(a.section_a, b.section_a);
    assert!(
        a.notes
            .iter()
            .any(|n| n.contains("f_y = 355 MPa, f_u = 510 MPa of S355")),
        "{:?}",
        a.notes
    );
}

#[test]
fn concrete_by_class_or_fck_is_fcm_plus_8() {
    let explicit = pi4(&STEEL["material = ".len()..], "fcm = 38.0, Ecm = 32000.0");
    for keys in [
        "strength_class = \"C30/37\", Ecm = 32000.0",
        "fck = 30.0, Ecm = 32000.0",
    ] {
        let m = pi4(&STEEL["material = ".len()..], keys);
        assert_eq!(m.section_b, explicit.section_b, "{keys}");
        let note = m
            .notes
            .iter()
            .find(|n| n.starts_with("layers.concrete.section.material: "))
            .expect("a note");
        assert!(note.contains("f_cm = f_ck + 8 = 38 MPa with f_ck = 30 MPa"), "{note}");
        assert_eq!(note.contains("of C30/37"), keys.contains("C30/37"), "{note}");
    }
    assert!(!explicit
        .notes
        .iter()
        .any(|n| n.starts_with("layers.concrete.section.material: ")));
}
