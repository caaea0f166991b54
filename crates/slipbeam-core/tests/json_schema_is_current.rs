//! Goal: the committed JSON Schema (`schema/model.schema.json`) is the one generated from the
//! model types, so editors and the Python side validate against what the program accepts.
//! Regenerate with `UPDATE_SCHEMA=1 cargo test -p slipbeam-core --test json_schema_is_current`.

use slipbeam_core::spec::ModelSpec;

#[test]
fn committed_schema_matches_the_types() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../schema/model.schema.json");
    let generated = ModelSpec::json_schema() + "\n";
    if std::env::var_os("UPDATE_SCHEMA").is_some() {
        std::fs::write(path, &generated).expect("write schema");
    }
    let committed = std::fs::read_to_string(path).unwrap_or_default();
    assert!(
        committed == generated,
        "schema/model.schema.json is out of date: regenerate it with UPDATE_SCHEMA=1 cargo test -p slipbeam-core --test json_schema_is_current"
    );
}
