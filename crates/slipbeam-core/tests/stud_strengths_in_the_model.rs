//! Goal: connector strengths derived from stud geometry given in the model file (theory.md §4.6).
//! Model: the PI4-like composite beam, studs 1 per row every 400 mm (smeared), coupled connector
//! with `du` and `vu` left out, stud d = 19 mm, d_h = 32 mm, h_sc = 100 mm, f_u = 450 MPa.
//! References: the worked numbers of theory.md §4.6 (hand calculation, `python3` in the notes):
//! EC4 (f_ck = 30 MPa, E_cm = 32.84 GPa, α = 1, γ_V = 1) 102.07 kN, Kim 92.50 kN, AASHTO
//! (E_c = 4700 √30) 124.58 kN, ACI pull-out (ψ = 1.4) 174.96 kN; per unit length ÷ 400 mm.
//! Tolerance: 4 digits.

use slipbeam_core::connector::Connector;
use slipbeam_core::model::connection::Layout;
use slipbeam_core::spec::ModelSpec;
use slipbeam_core::{Model, ModelError};

/// The model with slab concrete `slab` and stud table `stud`.
fn model(slab: &str, stud: &str) -> Result<Model, ModelError> {
    let text = format!(
        r#"[beam]
spans = [5000.0]
[layers.steel]
section = {{ type = "catalogue", name = "IPE400", material = {{ type = "steel_bilinear", E = 210000.0, fy = 240.0 }} }}
[layers.concrete]
section = {{ type = "rectangle", width = 800.0, depth = 100.0, layers = 10, material = {slab} }}
[connection]
model = "coupled"
shear = {{ type = "elastic_plastic", k = 100.0e3 }}
uplift = {{ type = "tension_plastic", k = 50.0e3 }}
studs = {{ per_row = 1, spacing = 400.0, stud = {stud} }}
[[supports]]
x = 0.0
type = "pin"
[[supports]]
x = 5000.0
type = "roller"
[[loads]]
type = "point"
x = 2500.0
layer = "concrete"
fy = -1.0
[analysis]
type = "load_control"
steps = 1
"#
    );
    Model::from_spec(&ModelSpec::from_toml(&text).expect("parses"))
}

/// (D_u, V_u) per stud [kN] of the smeared coupled connector (per unit length × spacing).
fn strengths(m: &Model) -> (f64, f64) {
    match &m.connection {
        Layout::Smeared(Connector::Coupled { law, .. }) => (law.du * 400.0 / 1e3, law.vu * 400.0 / 1e3),
        other => panic!("unexpected layout {other:?}"),
    }
}

const EC2_38: &str = r#"{ type = "concrete_ec2", fcm = 38.0 }"#;

#[test]
fn ec4_and_aci_from_the_slab_modulus() {
    // f_c = 30 given; E_cm from the slab's EC2 concrete with f_cm = 38 MPa: 22 (3.8)^0.3 = 32.84 GPa
    let m = model(EC2_38, "{ d = 19.0, dh = 32.0, h = 100.0, fu = 450.0, fc = 30.0 }").expect("valid");
    let (du, vu) = strengths(&m);
    println!("{du:.3} kN, {vu:.3} kN; notes {:#?}", m.notes);
    assert!((du - 102.07).abs() < 0.01, "EC4 {du}");
    assert!((vu - 174.96).abs() < 0.01, "ACI {vu}");
    assert_eq!(m.notes.len(), 2);
    assert!(m.notes[0].starts_with("connection.shear.du = 102070 N per stud from EN 1994-1-1"));
}

#[test]
fn kim_and_aashto_formulas() {
    let m = model(
        EC2_38,
        "{ d = 19.0, dh = 32.0, fu = 450.0, fc = 30.0, shear_strength = \"kim\" }",
    )
    .expect("valid");
    assert!((strengths(&m).0 - 92.50).abs() < 0.01);
    // no EC2 slab: E_c = 4700 √f_c (ACI 318)
    let elastic = r#"{ type = "elastic", E = 30000.0 }"#;
    let m = model(
        elastic,
        "{ d = 19.0, dh = 32.0, fu = 450.0, fc = 30.0, shear_strength = \"aashto\" }",
    )
    .expect("valid");
    assert!((strengths(&m).0 - 124.58).abs() < 0.01);
}

#[test]
fn defaults_take_the_slab_concrete_and_explicit_strengths_win() {
    // f_c defaults to the slab's f_cm = 38: EC4 min(0.8·450·283.53, 0.29·19²·√(38·32 837)) = 102.07 kN
    // (shank failure governs), ACI 1.4·8·520.72·38 = 221.62 kN
    let m = model(EC2_38, "{ d = 19.0, dh = 32.0, h = 100.0, fu = 450.0 }").expect("valid");
    let (du, vu) = strengths(&m);
    assert!((du - 102.07).abs() < 0.01 && (vu - 221.62).abs() < 0.01, "{du} {vu}");
    let text = |du: &str| {
        format!(
            "[beam]\nspans = [5000.0]\n[layers.steel]\nh = 200.0\nsection = {{ type = \"elastic\", E = 210000.0, A = 8446.0, I = 2.313e8 }}\n\
             [layers.concrete]\nsection = {{ type = \"rectangle\", width = 800.0, depth = 100.0, layers = 10, material = {EC2_38} }}\n\
             [connection]\nshear = {{ type = \"elastic_plastic\", k = 100.0e3{du} }}\nuplift = {{ type = \"linear\", k = 1e3 }}\n\
             studs = {{ spacing = 400.0, stud = {{ d = 19.0, h = 100.0, fu = 450.0 }} }}\n\
             [[supports]]\nx = 0.0\ntype = \"pin\"\n[[supports]]\nx = 5000.0\ntype = \"roller\"\n\
             [[loads]]\ntype = \"point\"\nx = 2500.0\nfy = -1.0\n"
        )
    };
    let given = Model::from_spec(&ModelSpec::from_toml(&text(", du = 80.0e3")).expect("parses")).expect("valid");
    assert!(given.notes.is_empty(), "a given du is kept");
    let derived = Model::from_spec(&ModelSpec::from_toml(&text("")).expect("parses")).expect("valid");
    assert_eq!(derived.notes.len(), 1);
}

#[test]
fn invalid_stud_inputs_name_the_field() {
    for (stud, field, fragment) in [
        (
            "{ d = 19.0, h = 50.0, fu = 450.0, dh = 32.0 }",
            "connection.studs.stud.h",
            "h_sc/d ≥ 3",
        ),
        (
            "{ d = 19.0, h = 100.0, fu = 520.0, dh = 32.0 }",
            "connection.studs.stud.fu",
            "500 MPa",
        ),
        (
            "{ d = 30.0, h = 150.0, fu = 450.0, dh = 40.0 }",
            "connection.studs.stud.d",
            "16 ≤ d ≤ 25",
        ),
        (
            "{ d = 19.0, h = 100.0, fu = 450.0 }",
            "connection.studs.stud.dh",
            "head diameter",
        ),
        (
            "{ d = 19.0, fu = 450.0, dh = 32.0 }",
            "connection.studs.stud.h",
            "height",
        ),
        (
            "{ d = -19.0, fu = 450.0, dh = 32.0, shear_strength = \"kim\" }",
            "connection.studs.stud.d",
            "> 0",
        ),
    ] {
        match model(EC2_38, stud) {
            Err(ModelError::Invalid { issues }) => assert!(
                issues.iter().any(|i| i.path == field && i.message.contains(fragment)),
                "{stud}: {issues:?}"
            ),
            other => panic!("{stud}: {other:?}"),
        }
    }
    let elastic = r#"{ type = "elastic", E = 30000.0 }"#;
    match model(elastic, "{ d = 19.0, h = 100.0, fu = 450.0, dh = 32.0 }") {
        Err(ModelError::Invalid { issues }) => assert_eq!(issues[0].path, "connection.studs.stud.fc"),
        other => panic!("{other:?}"),
    }
}
