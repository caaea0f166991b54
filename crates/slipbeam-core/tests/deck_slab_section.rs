//! Goal: the `deck_slab` section (a slab on profiled steel decking) builds the fibres its
//! geometry defines, refuses bad inputs with a message naming the field, and the stud table's
//! `deck` multiplies the derived EC4 stud resistance by the decking factor of EN 1994-1-1 §6.6.4.
//! References (hand formulas): about the section's reference axis at mid-depth of the total
//! depth h, the topping (h_c = h − h_p deep, full width b) has its centroid h_p/2 above the axis,
//! the ribs (parallel: width b b_0/pitch, h_p deep) theirs (h_p − h)/2, a bar at from_top a the
//! height h/2 − a; A = Σ areas, S = Σ area × centroid, I = Σ (own I + area × centroid²), the own
//! I of a rectangle in n equal fibre layers being the midpoint rule's b t³/12 (1 − 1/n²) (exact
//! for the fibres); k_l = 0.6 (b_0/h_p)(h/h_p − 1) ≤ 1 with h ≤ h_p + 75 (Eq. 6.22),
//! k_t = 0.7/√n_r (b_0/h_p)(h_sc/h_p − 1) ≤ k_t,max (Eq. 6.23) and f_u ≤ 450 MPa (§6.6.4.2(1)),
//! times the EC4 shank resistance 0.8 f_u π d²/4 (which governs here: the concrete's
//! 0.29 d² √(f_ck E_cm) = 103.9 kN for f_ck = 30, E_cm = 32 837 MPa).
//! Tolerance: 1e-12 relative for the section sums (exact arithmetic of the same formulas) and
//! the stud strengths.

use slipbeam_core::section::Section;
use slipbeam_core::spec::ModelSpec;
use slipbeam_core::{Model, ModelError};
use std::f64::consts::PI;

/// A simply supported beam with the slab `section` (a TOML inline table) and the connection's
/// stud table `stud`.
fn model(section: &str, stud: &str) -> Result<Model, ModelError> {
    Model::from_spec(&ModelSpec::from_toml(&model_text(section, stud))?)
}

/// The TOML of [`model`].
fn model_text(section: &str, stud: &str) -> String {
    format!(
        r#"[beam]
spans = [6000.0]
[layers.steel]
section = {{ type = "catalogue", name = "IPE400", material = {{ type = "elastic", E = 210000.0 }} }}
[layers.concrete]
section = {section}
[connection]
shear = {{ type = "elastic_plastic", k = 100.0e3 }}
uplift = {{ type = "linear", k = 1.0e5 }}
studs = {{ per_row = 1, spacing = 300.0{stud} }}
[[supports]]
x = 0.0
type = "pin"
[[supports]]
x = 6000.0
type = "roller"
[[loads]]
type = "point"
x = 3000.0
layer = "concrete"
fy = -1.0
"#
    )
}

fn slab(ribs: &str, rebar_from_top: f64) -> String {
    format!(
        r#"{{ type = "deck_slab", width = 2000.0, depth = 130.0, rib_depth = 50.0, ribs = "{ribs}", rib_width = 150.0, rib_pitch = 300.0, layers = 20, rib_layers = 8, material = {{ type = "concrete_ec2", fcm = 38.0 }}, rebars = [{{ area = 500.0, from_top = {rebar_from_top}, material = {{ type = "elastic", E = 200000.0 }} }}] }}"#
    )
}

/// (A, S, I) of the slab's fibres about its reference axis, and whether each fibre is concrete.
fn sums(m: &Model) -> (f64, f64, f64, Vec<bool>) {
    let Section::Fiber(f) = &m.section_b else {
        panic!("a deck slab is a fibre section")
    };
    let fib = f.fibers();
    let a = fib.iter().map(|f| f.area).sum();
    let s = fib.iter().map(|f| f.area * f.y).sum();
    let i = fib.iter().map(|f| f.area * f.y * f.y).sum();
    (a, s, i, (0..fib.len()).map(|k| f.is_concrete(k)).collect())
}

/// Area, first moment and second moment about y = 0 of a b × t rectangle in n fibre layers whose
/// centroid is at y = c.
fn rect(b: f64, t: f64, n: f64, c: f64) -> [f64; 3] {
    let a = b * t;
    [a, a * c, b * t.powi(3) / 12.0 * (1.0 - 1.0 / (n * n)) + a * c * c]
}

fn close(what: &str, got: f64, want: f64, rel: f64) {
    assert!(
        (got - want).abs() <= rel * want.abs().max(1.0),
        "{what}: {got} vs {want}"
    );
}

#[test]
fn parallel_ribs_count_the_ribs_concrete() {
    let m = model(&slab("parallel", 30.0), &solid_stud()).expect("valid");
    let (b, h, hp) = (2000.0, 130.0, 50.0);
    let topping = rect(b, h - hp, 20.0, hp / 2.0);
    let ribs = rect(b * 150.0 / 300.0, hp, 8.0, (hp - h) / 2.0);
    let bar = [500.0, 500.0 * (h / 2.0 - 30.0), 500.0 * (h / 2.0 - 30.0_f64).powi(2)];
    let (a, s, i, concrete) = sums(&m);
    close("A", a, topping[0] + ribs[0] + bar[0], 1e-12);
    close("S", s, topping[1] + ribs[1] + bar[1], 1e-12);
    close("I", i, topping[2] + ribs[2] + bar[2], 1e-12);
    // by the numbers: A = 2000·80 + 1000·50 + 500 = 210 500 mm²
    close("A by hand", a, 210_500.0, 1e-12);
    // the concrete's fibres are the slab's concrete (they shrink and creep), the bar's are not
    assert_eq!(concrete.len(), 20 + 8 + 1);
    assert!(concrete[..28].iter().all(|&c| c) && !concrete[28]);
    // the interface by default at the underside of the ribs: h/2 below the reference axis
    close("h_b", m.h_b, h / 2.0, 1e-15);
}

#[test]
fn transverse_ribs_count_the_topping_only() {
    let m = model(&slab("transverse", 30.0), &solid_stud()).expect("valid");
    let (b, h, hp) = (2000.0, 130.0, 50.0);
    let topping = rect(b, h - hp, 20.0, hp / 2.0);
    let bar = [500.0, 500.0 * (h / 2.0 - 30.0), 500.0 * (h / 2.0 - 30.0_f64).powi(2)];
    let (a, s, i, concrete) = sums(&m);
    assert_eq!(concrete.len(), 21);
    close("A", a, topping[0] + bar[0], 1e-12);
    close("S", s, topping[1] + bar[1], 1e-12);
    close("I", i, topping[2] + bar[2], 1e-12);
    close("h_b", m.h_b, h / 2.0, 1e-15);
    // without rib_width and rib_pitch, which transverse ribs do not use
    let bare = r#"{ type = "deck_slab", width = 2000.0, depth = 130.0, rib_depth = 50.0, ribs = "transverse", material = { type = "concrete_ec2", fcm = 38.0 } }"#;
    let m = model(bare, &solid_stud()).expect("valid");
    close("A bare", sums(&m).0, 2000.0 * 80.0, 1e-12);
}

/// The issues of a model that must be refused.
fn issues(section: &str, stud: &str) -> Vec<(String, String)> {
    match model(section, stud) {
        Err(ModelError::Invalid { issues }) => issues.into_iter().map(|i| (i.path, i.message)).collect(),
        other => panic!("{section} {stud}: expected a field error, got {other:?}"),
    }
}

fn refused(section: &str, stud: &str, field: &str, fragment: &str) {
    let found = issues(section, stud);
    assert!(
        found.iter().any(|(p, m)| p == field && m.contains(fragment)),
        "{section} {stud}: wanted {field} ({fragment}), got {found:?}"
    );
}

#[test]
fn bad_sections_name_the_field() {
    let p = "layers.concrete.section";
    let with = |from: &str, to: &str| slab("parallel", 30.0).replace(from, to);
    refused(
        &with("rib_depth = 50.0", "rib_depth = 130.0"),
        "",
        &format!("{p}.rib_depth"),
        "less than the total depth",
    );
    refused(
        &with("rib_depth = 50.0", "rib_depth = -5.0"),
        "",
        &format!("{p}.rib_depth"),
        "> 0",
    );
    refused(&with("width = 2000.0", "width = 0.0"), "", &format!("{p}.width"), "> 0");
    refused(
        &with("rib_width = 150.0", "rib_width = 350.0"),
        "",
        &format!("{p}.rib_width"),
        "rib pitch",
    );
    refused(
        &with("rib_width = 150.0, ", ""),
        "",
        &format!("{p}.rib_width"),
        "missing",
    );
    refused(
        &with("rib_pitch = 300.0, ", ""),
        "",
        &format!("{p}.rib_pitch"),
        "missing",
    );
    refused(
        &with("rib_layers = 8", "rib_layers = 0"),
        "",
        &format!("{p}.rib_layers"),
        "",
    );
    refused(&with("layers = 20,", "layers = 0,"), "", &format!("{p}.layers"), "");
    refused(
        &slab("parallel", 140.0),
        "",
        &format!("{p}.rebars[0].from_top"),
        "inside the section",
    );
    // with transverse ribs a bar must lie in the topping (above the sheeting)
    refused(
        &slab("transverse", 100.0),
        "",
        &format!("{p}.rebars[0].from_top"),
        "in the topping",
    );
    refused(
        &slab("transverse", 30.0).replace("fcm = 38.0", "fcm = -1.0"),
        "",
        &format!("{p}.material.fcm"),
        "> 0",
    );
    // an unknown rib direction is refused by the reader, naming the field and the choices
    let text = slab("diagonal", 30.0);
    let msg = model(&text, "")
        .map(|_| ())
        .map_err(|e| e.to_string())
        .expect_err("refused");
    assert!(
        msg.contains("ribs") && msg.contains("transverse") && msg.contains("parallel"),
        "{msg}"
    );
}

/// D_u per stud [N] of the smeared connection (its strength per unit length × the spacing).
fn du(m: &Model) -> f64 {
    m.connector_strength[0].expect("a strength") * 300.0
}

const STUD: &str = ", stud = { d = 19.0, h = 100.0, fu = 450.0, fc = 30.0";

/// The stud table of a stud on a solid slab (its D_u derived by EC4).
fn solid_stud() -> String {
    format!("{STUD} }}")
}

#[test]
fn the_deck_reduces_the_derived_stud_strength() {
    let section = slab("transverse", 30.0);
    let shank = |fu: f64| 0.8 * fu * PI * 19.0 * 19.0 / 4.0;
    let solid = model(&section, &format!("{STUD} }}")).expect("valid");
    close("solid", du(&solid), shank(450.0), 1e-12);
    // ribs transverse: k_t = 0.7·(150/80)·(100/80 − 1) = 0.328125 < k_t,max = 0.85
    let kt = 0.7 * (150.0 / 80.0) * (100.0 / 80.0 - 1.0);
    close("k_t by hand", kt, 0.328125, 1e-15);
    let deck = ", deck = { ribs = \"transverse\", b0 = 150.0, hp = 80.0, nr = 1, kt_max = 0.85 } }";
    let m = model(&section, &format!("{STUD}{deck}")).expect("valid");
    close("transverse", du(&m), kt * shank(450.0), 1e-12);
    assert!(m.notes.iter().any(|n| n.contains("k_t = 0.3281")), "{:?}", m.notes);
    // two studs per rib: 0.7/√2; the cap k_t,max binds when below the formula
    let two = deck.replace("nr = 1", "nr = 2");
    let m = model(&section, &format!("{STUD}{two}")).expect("valid");
    close("n_r = 2", du(&m), kt / 2.0_f64.sqrt() * shank(450.0), 1e-12);
    let capped = deck.replace("kt_max = 0.85", "kt_max = 0.2");
    let m = model(&section, &format!("{STUD}{capped}")).expect("valid");
    close("k_t,max", du(&m), 0.2 * shank(450.0), 1e-12);
    // f_u = 500 MPa is taken as 450 in transverse ribs (§6.6.4.2(1)); on a solid slab the
    // concrete, 0.29·19²·√(30·E_cm), would govern over the shank 0.8·500·A
    let strong = format!("{}{deck}", STUD.replace("fu = 450.0", "fu = 500.0"));
    let m = model(&section, &strong).expect("valid");
    close("f_u ≤ 450", du(&m), kt * shank(450.0), 1e-12);
    // ribs parallel: k_l = 0.6·(150/80)·(100/80 − 1) = 0.28125
    let par = ", deck = { ribs = \"parallel\", b0 = 150.0, hp = 80.0 } }";
    let m = model(&section, &format!("{STUD}{par}")).expect("valid");
    close("parallel", du(&m), 0.6 * (150.0 / 80.0) * 0.25 * shank(450.0), 1e-12);
    // h_sc is taken at most h_p + 75 in k_l: h = 160, h_p = 60, b_0 = 60: 0.6·(135/60 − 1) = 0.75
    let tall = STUD.replace("h = 100.0", "h = 160.0");
    let par = ", deck = { ribs = \"parallel\", b0 = 60.0, hp = 60.0 } }";
    let m = model(&section, &format!("{tall}{par}")).expect("valid");
    close("k_l with h ≤ h_p + 75", du(&m), 0.75 * shank(450.0), 1e-12);
    // a given du is kept (a push-out strength measured in the deck holds its effect already)
    let text = |du: &str| {
        let base = model_text(&section, &format!("{STUD}{deck}"));
        base.replace("k = 100.0e3 }", &format!("k = 100.0e3{du} }}"))
    };
    let given = Model::from_spec(&ModelSpec::from_toml(&text(", du = 68.0e3")).expect("parses")).expect("valid");
    close("given du", du(&given), 68.0e3, 1e-12);
    assert!(given.notes.iter().all(|n| !n.contains("k_t")), "{:?}", given.notes);
}

#[test]
fn bad_deck_inputs_name_the_field() {
    let section = slab("transverse", 30.0);
    let s = "connection.studs.stud";
    let t = |rest: &str| format!("{STUD}, deck = {{ ribs = \"transverse\", {rest} }} }}");
    refused(
        &section,
        &t("b0 = 150.0, hp = 80.0"),
        &format!("{s}.deck.kt_max"),
        "missing",
    );
    refused(
        &section,
        &t("b0 = 150.0, hp = 90.0, kt_max = 0.85"),
        &format!("{s}.deck.hp"),
        "85 mm",
    );
    refused(
        &section,
        &t("b0 = 60.0, hp = 80.0, kt_max = 0.85"),
        &format!("{s}.deck.b0"),
        "b_0 ≥ h_p",
    );
    refused(
        &section,
        &t("b0 = 150.0, hp = 80.0, nr = 0, kt_max = 0.85"),
        &format!("{s}.deck.nr"),
        "one stud",
    );
    refused(
        &section,
        &t("b0 = 150.0, hp = 80.0, kt_max = 1.2"),
        &format!("{s}.deck.kt_max"),
        "Table 6.2",
    );
    refused(
        &section,
        &t("b0 = -1.0, hp = 80.0, kt_max = 0.85"),
        &format!("{s}.deck.b0"),
        "> 0",
    );
    let short = t("b0 = 150.0, hp = 80.0, kt_max = 0.85").replace("h = 100.0", "h = 75.0");
    refused(&section, &short, &format!("{s}.h"), "project above the ribs");
    let kim = t("b0 = 150.0, hp = 80.0, kt_max = 0.85").replace("fc = 30.0", "fc = 30.0, shear_strength = \"kim\"");
    refused(&section, &kim, &format!("{s}.deck"), "ec4");
}

#[test]
fn the_deck_is_checked_when_d_u_is_given_too() {
    // the geometry is checked whenever it is given, used or not (a given D_u is kept)
    let section = slab("transverse", 30.0);
    let s = "connection.studs.stud";
    for (rest, field, fragment) in [
        ("nr = 0, kt_max = 0.85", "deck.nr", "one stud"),
        ("nr = 1, kt_max = 1.5", "deck.kt_max", "Table 6.2"),
    ] {
        let stud = format!("{STUD}, deck = {{ ribs = \"transverse\", b0 = 150.0, hp = 80.0, {rest} }} }}");
        let text = model_text(&section, &stud).replace("k = 100.0e3 }", "k = 100.0e3, du = 50.0e3 }");
        let found = match Model::from_spec(&ModelSpec::from_toml(&text).expect("toml")) {
            Err(ModelError::Invalid { issues }) => issues,
            other => panic!("{rest}: expected a field error, got {other:?}"),
        };
        assert!(
            found
                .iter()
                .any(|i| i.path == format!("{s}.{field}") && i.message.contains(fragment)),
            "{rest}: {found:?}"
        );
    }
}

#[test]
fn rib_dimensions_below_the_smallest_length_are_refused() {
    let thin = slab("parallel", 30.0).replace("rib_depth = 50.0", "rib_depth = 129.9999");
    refused(&thin, "", "layers.concrete.section.rib_depth", "topping");
    let tiny = slab("parallel", 30.0).replace("rib_width = 150.0", "rib_width = 1e-9");
    refused(&tiny, "", "layers.concrete.section.rib_width", "");
}
