//! Checks on the raw document before it is read into the spec: what serde cannot say in words.
//!
//! * TOML `nan` and `inf` would pass through the JSON spec as `null` ("invalid type: null", or an
//!   optional value silently taken as not given): every float must be finite.
//! * A key with a control character (a newline, or the internal path mark) would break the
//!   one-line message that names it.
//! * A JSON model must be an object: serde would read an array as the fields in order.

use crate::error::Issue;

/// `s` with control characters escaped (`\n`, `\u{1}`), so a message stays on one line.
pub fn printable(s: &str) -> String {
    if !s.chars().any(char::is_control) {
        return s.to_string();
    }
    s.chars()
        .map(|c| {
            if c.is_control() {
                c.escape_default().to_string()
            } else {
                c.to_string()
            }
        })
        .collect()
}

fn join(path: &str, key: &str) -> String {
    if path.is_empty() {
        key.to_string()
    } else {
        format!("{path}.{key}")
    }
}

fn check_key(path: &str, key: &str, issues: &mut Vec<Issue>) -> bool {
    if key.chars().any(char::is_control) {
        issues.push(Issue::new(
            printable(&join(path, key)),
            "a key must not contain control characters (newline, tab, …)",
        ));
        return false;
    }
    true
}

fn non_finite(path: &str, x: f64, issues: &mut Vec<Issue>) {
    if !x.is_finite() {
        issues.push(Issue::new(path, format!("must be a finite number, got {x}")));
    }
}

/// Checks a TOML table (recursively); `path` is the dotted path of the table.
pub fn toml_table(table: &toml::Table, path: &str, issues: &mut Vec<Issue>) {
    for (key, value) in table {
        if check_key(path, key, issues) {
            toml_value(value, &join(path, key), issues);
        }
    }
}

fn toml_value(value: &toml::Value, path: &str, issues: &mut Vec<Issue>) {
    match value {
        toml::Value::Float(x) => non_finite(path, *x, issues),
        toml::Value::Table(t) => toml_table(t, path, issues),
        toml::Value::Array(items) => {
            for (i, v) in items.iter().enumerate() {
                toml_value(v, &format!("{path}[{i}]"), issues);
            }
        }
        _ => {}
    }
}

/// Checks a JSON model document: an object, keys without control characters.
pub fn json_document(value: &serde_json::Value, issues: &mut Vec<Issue>) {
    match value {
        serde_json::Value::Object(_) => json_value(value, "", issues),
        other => issues.push(Issue::new(
            "",
            format!("the model must be a table (a JSON object), got {}", json_kind(other)),
        )),
    }
}

fn json_kind(v: &serde_json::Value) -> &'static str {
    match v {
        serde_json::Value::Null => "null",
        serde_json::Value::Bool(_) => "a boolean",
        serde_json::Value::Number(_) => "a number",
        serde_json::Value::String(_) => "text",
        serde_json::Value::Array(_) => "an array",
        serde_json::Value::Object(_) => "an object",
    }
}

fn json_value(value: &serde_json::Value, path: &str, issues: &mut Vec<Issue>) {
    match value {
        serde_json::Value::Object(map) => {
            for (key, v) in map {
                if check_key(path, key, issues) {
                    json_value(v, &join(path, key), issues);
                }
            }
        }
        serde_json::Value::Array(items) => {
            for (i, v) in items.iter().enumerate() {
                json_value(v, &format!("{path}[{i}]"), issues);
            }
        }
        _ => {}
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn non_finite_floats_and_control_keys_are_named() {
        let t: toml::Table = "a = { b = [1.0, nan] }\n\"x\\ny\" = 1\nc = -inf".parse().expect("TOML");
        let mut issues = Vec::new();
        toml_table(&t, "", &mut issues);
        let text: Vec<String> = issues.iter().map(|i| format!("{}: {}", i.path, i.message)).collect();
        assert!(
            text.contains(&"a.b[1]: must be a finite number, got NaN".to_string()),
            "{text:?}"
        );
        assert!(
            text.contains(&"c: must be a finite number, got -inf".to_string()),
            "{text:?}"
        );
        assert!(text.iter().any(|t| t.starts_with("x\\ny: a key must not")), "{text:?}");
    }

    #[test]
    fn a_json_model_must_be_an_object() {
        let mut issues = Vec::new();
        json_document(&serde_json::json!([1, 2]), &mut issues);
        assert_eq!(
            issues[0].message,
            "the model must be a table (a JSON object), got an array"
        );
    }
}
