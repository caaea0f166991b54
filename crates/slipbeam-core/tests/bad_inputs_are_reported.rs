//! Goal: every malformed model of the corpus `tests/bad_inputs/` is rejected with a message that
//! names the field and says what was expected. Each file starts with `# expect: <fragment>`.
//! Reference: the hand-written expected fragment of each file.

use slipbeam_core::spec::ModelSpec;
use slipbeam_core::Model;

#[test]
fn every_bad_input_gives_its_expected_message() {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../../tests/bad_inputs");
    let mut files: Vec<_> = std::fs::read_dir(dir)
        .expect("corpus")
        .filter_map(|e| e.ok())
        .map(|e| e.path())
        .collect();
    files.sort();
    assert!(files.len() >= 40, "corpus too small: {}", files.len());
    for path in files {
        let text = std::fs::read_to_string(&path).expect("read");
        let expect = text
            .lines()
            .next()
            .and_then(|l| l.strip_prefix("# expect: "))
            .expect("expect header");
        let outcome = ModelSpec::from_toml(&text).and_then(|s| Model::from_spec(&s));
        match outcome {
            Ok(_) => panic!("{}: accepted, expected an error containing {expect:?}", path.display()),
            Err(e) => {
                let msg = e.to_string();
                assert!(
                    msg.contains(expect),
                    "{}: message {msg:?} lacks {expect:?}",
                    path.display()
                );
                assert!(
                    !msg.contains('\n'),
                    "{}: message spans several lines: {msg:?}",
                    path.display()
                );
            }
        }
    }
}

/// The same model as JSON (what the Python dict becomes) reports paths the same way.
#[test]
fn json_errors_name_the_field_path() {
    let text = r#"{"beam": {"spans": [5000]}, "layers": {"steel": {"h": 200, "section": {"type": "elastic", "E": 210000, "A": 8446, "I": 2.313e8}},
        "concrete": {"h": 50, "section": {"type": "elastic", "E": "high", "A": 80000, "I": 6.7e7}}},
        "connection": {"shear": {"type": "linear", "k": 100}, "uplift": {"type": "linear", "k": 1e6}}, "supports": []}"#;
    let e = ModelSpec::from_json(text).expect_err("bad E");
    assert!(
        e.to_string()
            .contains("layers.concrete.section.E: invalid type: string \"high\""),
        "{e}"
    );
    let e = ModelSpec::from_json("{\"beam\": ").expect_err("truncated");
    assert!(e.to_string().starts_with("JSON syntax error"), "{e}");
}
