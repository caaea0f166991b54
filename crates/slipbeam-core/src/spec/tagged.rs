//! Deserialisation of the `type`-tagged enums (sections, laws, loads, analyses) with field paths
//! that reach inside the chosen variant.
//!
//! serde's derived internally-tagged enums buffer their content and report errors inside it
//! without the field name ("invalid type: string, expected f64"). Here the table is read into a
//! JSON map, `type` selects the variant, and the variant struct is deserialised with
//! `serde_path_to_error`; the inner path travels inside the error message (between
//! [`PATH_MARK`]s) and [`split_nested`] joins it to the outer path.

use serde::de::{DeserializeOwned, Error};

/// Delimits an inner field path inside an error message.
pub(crate) const PATH_MARK: char = '\u{1}';

/// Implements `Deserialize` for a tagged enum whose variants are newtypes of structs.
macro_rules! tagged_enum {
    ($enum:ident { $($tag:literal => $variant:ident($ty:ty)),+ $(,)? }) => {
        impl<'de> serde::Deserialize<'de> for $enum {
            fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
                let (tag, map) = $crate::spec::tagged::split_tag::<D>(d)?;
                match tag.as_str() {
                    $($tag => $crate::spec::tagged::variant::<$ty, D::Error>(map).map($enum::$variant),)+
                    other => Err($crate::spec::tagged::nested_error(
                        "type",
                        &format!("unknown variant `{other}`, expected {}", $crate::spec::tagged::one_of(&[$($tag),+])),
                    )),
                }
            }
        }
    };
}
pub(crate) use tagged_enum;

/// Reads a table and removes its `type` entry.
pub(crate) fn split_tag<'de, D: serde::Deserializer<'de>>(
    d: D,
) -> Result<(String, serde_json::Map<String, serde_json::Value>), D::Error> {
    let mut map = <serde_json::Map<String, serde_json::Value> as serde::Deserialize>::deserialize(d)?;
    match map.remove("type") {
        Some(serde_json::Value::String(s)) => Ok((s, map)),
        Some(other) => Err(nested_error("type", &format!("must be a string, got {other}"))),
        None => Err(D::Error::missing_field("type")),
    }
}

/// Deserialises the variant struct from the rest of the table.
pub(crate) fn variant<T: DeserializeOwned, E: Error>(map: serde_json::Map<String, serde_json::Value>) -> Result<T, E> {
    serde_path_to_error::deserialize(serde_json::Value::Object(map)).map_err(|e| {
        let path = e.path().to_string();
        let message = e.inner().to_string();
        // a tagged enum nested inside this variant carries its own inner path: join them
        let (inner, message) = match split_nested(&message) {
            Some((p, m)) => (Some(p.to_string()), m.to_string()),
            None => (None, message),
        };
        let full = match (path.as_str(), inner) {
            (".", None) => return E::custom(message),
            (".", Some(p)) => p,
            (outer, None) => outer.to_string(),
            (outer, Some(p)) => format!("{outer}.{p}"),
        };
        nested_error(&full, &message)
    })
}

/// An error at `path` below the current value.
pub(crate) fn nested_error<E: Error>(path: &str, message: &str) -> E {
    E::custom(format!("{PATH_MARK}{path}{PATH_MARK}{message}"))
}

/// "`a`, `b` or `c`".
pub(crate) fn one_of(tags: &[&str]) -> String {
    let quoted: Vec<String> = tags.iter().map(|t| format!("`{t}`")).collect();
    match quoted.split_last() {
        Some((last, rest)) if !rest.is_empty() => format!("one of {}, {last}", rest.join(", ")),
        _ => quoted.join(""),
    }
}

/// Splits a message carrying an inner path into (inner path, message).
pub(crate) fn split_nested(message: &str) -> Option<(&str, &str)> {
    let rest = message.strip_prefix(PATH_MARK)?;
    let end = rest.find(PATH_MARK)?;
    Some((&rest[..end], &rest[end + PATH_MARK.len_utf8()..]))
}
