//! Goal: fibre sections reproduce catalogue properties, the plastic moment and consistent
//! tangents.
//! Reference: the published tables, A, I_y, W_pl,y (`../shared/data/ipe.md` for IPE200/IPE400;
//! for the rest the tabulated columns of the catalogue files, each citing its source:
//! ArcelorMittal via eurocodepy for IPE/HE, ArcelorMittal via structuralcodes for W, the SCI
//! Blue Book for UB/UC); W_pl f_y for the fully plastic moment (hand formula);
//! central finite differences for the section tangent.
//! Tolerances: A, first moment, I of IPE200/400 0.1 %; every catalogue row (IPE, HEA, HEB, HEM,
//! W, UB, UC) A, I and W_pl 0.5 % of its published table; M_pl 1 %; tangent 1e-6 relative.

use slipbeam_core::material::{Bilinear, ConcreteEc2, Increment, UniaxialLaw};
use slipbeam_core::section::builders::{
    catalogue, catalogue_keys, catalogue_names, catalogue_rows, i_section, rectangle,
};
use slipbeam_core::section::{Fiber, FiberSection, Imposed, Section};

fn props(f: &[Fiber]) -> (f64, f64, f64, f64) {
    let a: f64 = f.iter().map(|f| f.area).sum();
    let s: f64 = f.iter().map(|f| f.area * f.y).sum();
    let i: f64 = f.iter().map(|f| f.area * f.y * f.y).sum();
    let half: f64 = f.iter().filter(|f| f.y > 0.0).map(|f| f.area * f.y).sum();
    (a, s, i, half)
}

fn rolled(name: &str) -> Vec<Fiber> {
    let d = catalogue(name).expect("in catalogue");
    i_section(d.dims(), 4, 16, 0)
}

#[test]
fn ipe200_and_ipe400_match_the_tables() {
    // ../shared/data/ipe.md
    for (name, a_tab, i_tab, wpl_tab) in [
        ("IPE200", 2848.0, 1.943e7, 2.206e5),
        ("IPE400", 8446.0, 2.313e8, 1.307e6),
    ] {
        let (a, s, i, half) = props(&rolled(name));
        assert!((a / a_tab - 1.0).abs() < 1e-3, "{name}: A = {a}");
        assert!(s.abs() < 1e-9 * a, "{name}: first moment about the centroid {s}");
        assert!(
            (2.0 * half / wpl_tab - 1.0).abs() < 1e-2,
            "{name}: 2 S_half = {}",
            2.0 * half
        );
        assert!((i / i_tab - 1.0).abs() < 1e-3, "{name}: I = {i}");
    }
}

/// Every row of every family: the fibre section the model builds (default layers: 4 per
/// flange, 16 in the web, fillets lumped) against the published table of its file (A, I_y,
/// W_pl,y within 0.5 %; the tables print 3–4 significant figures, the Blue Book 3, so 0.05 %
/// of rounding; the rest is the fibre discretisation: I of the flange layers is their
/// parallel-axis part only, −1/(12·16) of the web's own I; the catalogue dimensions themselves
/// are rounded, e.g. the W table's to whole millimetres).
#[test]
fn whole_catalogue_is_consistent() {
    let names = catalogue_names();
    let families = ["IPE", "HEA", "HEB", "HEM", "W", "UB", "UC"];
    // [A, I_y, W_pl,y] for every family but the W table's A (below)
    let mut worst = [(0.0f64, ""); 3];
    let (mut w_area, mut w_off) = (0.0f64, 0);
    for family in families {
        let n = names
            .iter()
            .filter(|n| catalogue(n).expect("row").family == family)
            .count();
        assert!(n >= 18, "{family}: {n} rows");
    }
    for name in &names {
        let d = catalogue(name).expect("row");
        let (a, _, i, half) = props(&rolled(name));
        for (k, (got, table)) in [(a, d.area), (i, d.iy), (2.0 * half, d.wply)].into_iter().enumerate() {
            let e = (got / table - 1.0).abs();
            if k == 0 && d.family == "W" {
                // the fibres hold the area of the dimensions exactly (closed form with the
                // fillets, A = 2 b t_f + (h − 2 t_f) t_w + (4 − π) r²); the table's A is another
                let closed = 2.0 * d.b * d.tf + (d.h - 2.0 * d.tf) * d.tw + (4.0 - std::f64::consts::PI) * d.r * d.r;
                assert!((got / closed - 1.0).abs() < 1e-12, "{name}: fibre A {got} vs {closed}");
                w_area = w_area.max(e);
                w_off += usize::from(e >= 5e-3);
                continue;
            }
            if e > worst[k].0 {
                worst[k] = (e, name);
            }
        }
    }
    for (k, what) in ["A", "I_y", "W_pl,y"].iter().enumerate() {
        assert!(
            worst[k].0 < 5e-3,
            "{what}: worst {:.3} % at {}",
            100.0 * worst[k].0,
            worst[k].1
        );
    }
    println!("worst A, I, Wpl: {worst:?}; W table A: worst {w_area}, {w_off} rows beyond 0.5 %");
    // The ArcelorMittal W table's A is not the area of its own dimensions (which are rounded to
    // whole millimetres; its I and W_pl are, to 0.1 %): up to 2.0 % apart, for 84 of its 290
    // rows beyond 0.5 % (a finding about the source, docs/sections.md). The model follows the
    // dimensions; this is a fence on the disagreement as measured (an independent closed form of
    // the dimensions' areas gives the same 2.001 % at W530x315x150), so that a changed table shows.
    assert!(w_area < 0.0201 && w_off <= 84, "W table A: {w_area}, {w_off} rows");
    for (short, long) in [
        ("heb 300", "HEB300"),
        ("W12x65", "W310x310x97"),
        ("ub 457 × 191 × 67", "UB457x191x67"),
        ("UC254X254X89", "UC254x254x89"),
    ] {
        assert_eq!(catalogue(short), catalogue(long), "{short}");
        assert!(catalogue(long).is_some(), "{long}");
    }
    assert_eq!(catalogue("W12x65").and_then(|r| r.alias), Some("W12x65"));
    assert!(catalogue("IPE410").is_none());
    let unique: std::collections::HashSet<_> = names.iter().map(|n| n.to_uppercase()).collect();
    assert_eq!(unique.len(), names.len(), "designations are unique");
    // every form a row is found by (designation, US alias, AISC's short metric name) is one row's
    let keys: Vec<String> = catalogue_rows().flat_map(|r| catalogue_keys(&r)).collect();
    let distinct: std::collections::HashSet<_> = keys.iter().collect();
    assert_eq!(distinct.len(), keys.len(), "lookup keys are unique");
    assert_eq!(catalogue("W310x97"), catalogue("W310x310x97"));
}

/// Elastic–perfectly plastic S235 under pure bending: at a curvature 50 times the yield
/// curvature (ε = 0 by symmetry, N = 0) the moment is W_pl f_y within 1 %.
#[test]
fn fully_plastic_moment_is_wpl_fy() {
    for name in ["IPE200", "IPE400", "HEB300"] {
        let d = catalogue(name).expect("row");
        let law = UniaxialLaw::Bilinear(Bilinear {
            e: 210000.0,
            fy: 235.0,
            eh: 0.0,
        });
        let mut s = Section::Fiber(FiberSection::new(rolled(name), vec![law]));
        let kappa_y = 235.0 / 210000.0 / (d.h / 2.0);
        s.set_trial([0.0, 50.0 * kappa_y], &Imposed::NONE, &Increment::STATIC);
        let [n, m] = s.force();
        assert!(n.abs() < 1e-6 * d.area * 235.0, "{name}: N = {n}");
        assert!(
            (m / (d.wply * 235.0) - 1.0).abs() < 1e-2,
            "{name}: M = {m} vs {}",
            d.wply * 235.0
        );
        // elastic range: M = E I κ
        s.set_trial([0.0, 0.5 * kappa_y], &Imposed::NONE, &Increment::STATIC);
        assert!((s.force()[1] / (210000.0 * d.iy * 0.5 * kappa_y) - 1.0).abs() < 1e-2);
    }
}

/// Slab with rebars: tangent against central differences along a path with cracking,
/// crushing and unloading (committing at every state).
#[test]
fn reinforced_slab_tangent_matches_finite_differences() {
    let mut fibers = rectangle(800.0, 100.0, 20, 0);
    fibers.push(Fiber {
        y: 25.0,
        area: 628.0,
        law: 1,
    });
    fibers.push(Fiber {
        y: -25.0,
        area: 628.0,
        law: 1,
    });
    let laws = vec![
        UniaxialLaw::Concrete(ConcreteEc2::from_fcm(35.0)),
        UniaxialLaw::Bilinear(Bilinear {
            e: 200000.0,
            fy: 500.0,
            eh: 2000.0,
        }),
    ];
    let mut s = Section::Fiber(FiberSection::new(fibers, laws));
    let path = [
        [-2e-4, 1e-6],
        [-5e-4, 3e-5],
        [-1e-3, 6.1e-5], // (6e-5 would put the top bar exactly at its yield strain: a kink)
        [-2e-3, 8e-5],
        [-1e-3, 2e-5],
        [1e-4, -1e-5],
        [-3e-3, 1.2e-4],
        [-2.5e-3, 1.0e-4],
    ];
    for e in path {
        s.set_trial(e, &Imposed::NONE, &Increment::STATIC);
        let k = s.tangent();
        let kmax = k[0][0].abs().max(k[1][1].abs() * 1e-4);
        for (j, h) in [(0, 1e-9), (1, 1e-11)] {
            let (mut ep, mut em) = (e, e);
            ep[j] += h;
            em[j] -= h;
            s.set_trial(ep, &Imposed::NONE, &Increment::STATIC);
            let fp = s.force();
            s.set_trial(em, &Imposed::NONE, &Increment::STATIC);
            let fm = s.force();
            for i in 0..2 {
                let fd = (fp[i] - fm[i]) / (2.0 * h);
                let scale = kmax * if i == 1 { 100.0 } else { 1.0 } * if j == 1 { 100.0 } else { 1.0 };
                assert!(
                    (fd - k[i][j]).abs() <= 1e-6 * scale,
                    "k[{i}][{j}] = {} vs FD {fd} at {e:?}",
                    k[i][j]
                );
            }
        }
        s.set_trial(e, &Imposed::NONE, &Increment::STATIC);
        let before = s.clone();
        s.set_trial([e[0] * 3.0, -e[1]], &Imposed::NONE, &Increment::STATIC);
        s.revert();
        s.set_trial(e, &Imposed::NONE, &Increment::STATIC);
        assert_eq!(s, before, "revert must restore the trial state bit for bit");
        s.commit();
    }
}

/// Tension stiffening left to the rebars ends at their smallest yield strain: a slab with
/// rebars of f_y = 500 and 430 MPa (E = 200 000 MPa) gets ε_ts = 430/200 000 = 2.15·10⁻³ (hand);
/// a given `stiffening_strain` wins. Reference: the definition of the default (model-file.md).
#[test]
fn tension_stiffening_ends_at_the_smallest_yield_strain_of_the_rebars() {
    use slipbeam_core::material::{TensionBranch, UniaxialLaw};
    use slipbeam_core::section::Section;
    let model = |given: &str| {
        let text = format!(
            r#"
[beam]
spans = [4000.0]
[layers.steel]
section = {{ type = "catalogue", name = "IPE200", material = {{ type = "steel_bilinear", E = 210000.0, fy = 277.0 }} }}
[layers.concrete.section]
type = "rectangle"
width = 800.0
depth = 100.0
material = {{ type = "concrete_ec2", fcm = 29.0, tension = "stiffening"{given} }}
rebars = [
    {{ area = 679.0, from_top = 25.0, material = {{ type = "steel_bilinear", E = 200000.0, fy = 500.0 }} }},
    {{ area = 302.0, from_top = 75.0, material = {{ type = "steel_bilinear", E = 200000.0, fy = 430.0 }} }},
]
[connection]
shear = {{ type = "linear", k = 100.0 }}
uplift = {{ type = "linear", k = 1000.0 }}
[[supports]]
x = 0.0
type = "pin"
[[supports]]
x = 4000.0
type = "roller"
[[loads]]
type = "point"
x = 2000.0
layer = "concrete"
fy = -1.0
[analysis]
type = "load_control"
steps = 1
"#
        );
        slipbeam_core::Model::from_spec(&slipbeam_core::spec::ModelSpec::from_toml(&text).expect("valid"))
            .expect("builds")
    };
    let end = |m: &slipbeam_core::Model| {
        let Section::Fiber(f) = &m.section_b else {
            panic!("a fibre slab")
        };
        let ends: Vec<f64> = (0..f.fibers().len())
            .filter_map(|i| match f.law_of(i) {
                UniaxialLaw::Concrete(c) => match c.tension {
                    TensionBranch::Stiffening { end } => Some(end),
                    _ => None,
                },
                _ => None,
            })
            .collect();
        assert!(!ends.is_empty() && ends.iter().all(|&e| e == ends[0]), "{ends:?}");
        ends[0]
    };
    assert_eq!(end(&model("")), 430.0 / 200_000.0);
    assert_eq!(end(&model(", stiffening_strain = 0.003")), 0.003);
}

/// PI4 with its steel section replaced by `section` (a TOML inline table).
fn pi4_with_steel(section: &str) -> Result<slipbeam_core::Model, slipbeam_core::ModelError> {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../python/slipbeam/examples/pi4.toml"
    ))
    .expect("example");
    let old = r#"section = { type = "catalogue", name = "IPE400", material = { type = "steel_bilinear", E = 210000.0, fy = 240.0, Eh = 1050.0 } }"#;
    assert!(text.contains(old));
    let spec =
        slipbeam_core::spec::ModelSpec::from_toml(&text.replace(old, &format!("section = {section}"))).expect("parses");
    slipbeam_core::Model::from_spec(&spec)
}

/// A mill certificate with its own flange and web strengths (issue 20): HEB300 (h 300, b 300,
/// t_w 11, t_f 19, r 27) with flanges and fillets at f_y = 400 and the web at 300 MPa,
/// elastic–perfectly plastic. Fully plastic moment by hand, each part's |y|·A summed as the
/// fibres lump it: flanges b t_f (h − t_f) = 300·19·281 = 1 601 700 mm³, fillets
/// (4 − π) r² (h/2 − t_f − e) with e = (10 − 3π)/(12 − 3π) r = 0.22338·27 = 6.0313 mm:
/// 0.858407·729·(150 − 19 − 6.0313) = 78 202.7 mm³, web t_w h_w²/4 = 11·262²/4 = 188 771 mm³;
/// M = 400·(1 601 700 + 78 202.7) + 300·188 771 = 728.59 kN·m. Without the two keys the section
/// has one law, as before.
#[test]
fn flange_and_web_materials_give_the_split_plastic_moment() {
    let steel = |fy: f64| format!("{{ type = \"steel_bilinear\", E = 210000.0, fy = {fy}, Eh = 0.0 }}");
    let section = format!(
        "{{ type = \"catalogue\", name = \"HEB300\", material = {}, flange_material = {}, web_material = {} }}",
        steel(355.0),
        steel(400.0),
        steel(300.0)
    );
    let model = pi4_with_steel(&section).expect("valid");
    let mut s = model.section_a.clone();
    let kappa = 50.0 * 400.0 / 210000.0 / 150.0;
    s.set_trial([0.0, kappa], &Imposed::NONE, &Increment::STATIC);
    let pi = std::f64::consts::PI;
    let e = (10.0 - 3.0 * pi) / (12.0 - 3.0 * pi) * 27.0;
    let hand = 400.0 * (300.0 * 19.0 * 281.0 + (4.0 - pi) * 27.0 * 27.0 * (150.0 - 19.0 - e))
        + 300.0 * 11.0 * 262.0 * 262.0 / 4.0;
    assert!((hand - 728.59e6).abs() < 0.01e6, "hand {hand}");
    let [n, m] = s.force();
    assert!(n.abs() < 1e-9 * hand / 150.0, "N = {n}");
    assert!((m / hand - 1.0).abs() < 1e-12, "M = {m} vs {hand}");
    // one material: the same as giving it to both parts, and one law
    let one = pi4_with_steel(&format!(
        "{{ type = \"catalogue\", name = \"HEB300\", material = {} }}",
        steel(400.0)
    ));
    let both = pi4_with_steel(&format!(
        "{{ type = \"catalogue\", name = \"HEB300\", material = {}, flange_material = {}, web_material = {} }}",
        steel(300.0),
        steel(400.0),
        steel(400.0)
    ));
    assert_eq!(one.expect("valid").section_a, both.expect("valid").section_a);
    // a bad part material is reported at its own field
    let bad = format!(
        "{{ type = \"catalogue\", name = \"HEB300\", material = {}, web_material = {} }}",
        steel(355.0),
        steel(-1.0)
    );
    let err = format!("{:?}", pi4_with_steel(&bad).expect_err("refused"));
    assert!(err.contains("layers.steel.section.web_material.fy"), "{err}");
}

/// A steel grade without a thickness in a rolled section takes each part's own (EN 1993-1-1
/// Table 3.1): UC356x406x340 (t_f = 42.9, t_w = 26.6 mm) in S355 has its flanges at 335 MPa
/// (40 < t ≤ 80 mm) and its web at 355 (t ≤ 40 mm) — the same section as with the two materials
/// given by hand — with one note per part.
#[test]
fn a_grade_takes_each_parts_thickness() {
    let d = catalogue("UC356x406x340").expect("row");
    assert_eq!((d.tf, d.tw), (42.9, 26.6));
    let graded = pi4_with_steel(
        "{ type = \"catalogue\", name = \"UC356x406x340\", material = { type = \"steel_bilinear\", E = 210000.0, grade = \"S355\", Eh = 0.0 } }",
    )
    .expect("valid");
    let steel = |fy: f64| format!("{{ type = \"steel_bilinear\", E = 210000.0, fy = {fy}, Eh = 0.0 }}");
    let by_hand = pi4_with_steel(&format!(
        "{{ type = \"catalogue\", name = \"UC356x406x340\", material = {}, flange_material = {}, web_material = {} }}",
        steel(1.0),
        steel(335.0),
        steel(355.0)
    ))
    .expect("valid");
    assert_eq!(graded.section_a, by_hand.section_a);
    let notes: Vec<_> = graded
        .notes
        .iter()
        .filter(|n| n.starts_with("layers.steel.section.material: "))
        .collect();
    assert_eq!(notes.len(), 2, "{notes:?}");
    assert!(
        notes[0].contains("f_y = 335 MPa of S355 for t = 42.9 mm")
            && notes[1].contains("f_y = 355 MPa of S355 for t = 26.6 mm"),
        "{notes:?}"
    );
}
