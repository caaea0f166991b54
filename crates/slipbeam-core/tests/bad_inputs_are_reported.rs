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
        .filter(|p| p.extension().is_some_and(|x| x == "toml" || x == "json"))
        .collect();
    files.sort();
    assert!(files.len() >= 110, "corpus too small: {}", files.len());
    for path in files {
        let bytes = std::fs::read(&path).expect("read");
        // the header is the first line, or in NAME.expect for files that cannot carry a comment
        let sidecar = std::fs::read(format!("{}.expect", path.display())).ok();
        let header = String::from_utf8_lossy(sidecar.as_deref().unwrap_or(&bytes)).into_owned();
        let expect = header
            .lines()
            .next()
            .and_then(|l| l.strip_prefix("# expect: "))
            .expect("expect header")
            .to_string();
        let Ok(text) = String::from_utf8(bytes) else {
            // not UTF-8: rejected by the reader before the core sees it (tests/test_cli.py)
            continue;
        };
        let json = path.extension().is_some_and(|x| x == "json");
        let outcome = if json {
            ModelSpec::from_json(&text)
        } else {
            ModelSpec::from_toml(&text)
        }
        .and_then(|s| Model::from_spec(&s));
        let expect = expect.as_str();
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
