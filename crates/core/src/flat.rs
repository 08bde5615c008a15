//! A JSON object as the key/value texts of PARAMETERS.md: nested objects give dotted keys, a
//! value's text is what `Scenario::set` parses. Shared by the scenario files' reader
//! (`load::Applying`, which walks the object itself) and the presets table (`presets`).

use crate::params::{clip, ParamError};

/// The (key, value text) pairs of a JSON object, dotted keys for nested objects, in document
/// order; values that are neither numbers, strings nor arrays of them are reported and skipped.
pub fn flatten_json(v: &serde_json::Value, errs: &mut Vec<ParamError>) -> Vec<(String, String)> {
    let mut out = Vec::new();
    flatten("", v, &mut out, errs);
    out
}

fn flatten(
    prefix: &str,
    v: &serde_json::Value,
    out: &mut Vec<(String, String)>,
    errs: &mut Vec<ParamError>,
) {
    match v {
        serde_json::Value::Object(map) => {
            for (k, v) in map {
                let key = if prefix.is_empty() {
                    k.clone()
                } else {
                    format!("{prefix}.{k}")
                };
                flatten(&key, v, out, errs);
            }
        }
        v => match leaf_text(prefix, v) {
            Ok(text) => out.push((prefix.to_string(), text)),
            Err(e) => errs.push(e),
        },
    }
}

/// The text of a value that is not an object, as a key's value: a number, a string, or an
/// array of them joined by commas (per-joint values); anything else is an error keyed `key`.
pub fn leaf_text(key: &str, v: &serde_json::Value) -> Result<String, ParamError> {
    use serde_json::Value as V;
    match v {
        V::Number(n) => Ok(n.to_string()),
        V::String(s) => Ok(s.clone()),
        V::Array(items) => {
            let mut parts = Vec::with_capacity(items.len());
            for it in items {
                match it {
                    V::Number(n) => parts.push(n.to_string()),
                    V::String(s) => parts.push(s.clone()),
                    _ => {
                        return Err(ParamError::new(
                            clip(key),
                            "array items must be numbers or strings",
                        ))
                    }
                }
            }
            Ok(parts.join(","))
        }
        V::Bool(_) | V::Null | V::Object(_) => Err(ParamError::new(
            clip(key),
            "expected a number, a list of numbers or a string",
        )),
    }
}
