//! The saved-work document: what is written to the store and to exported presets files, and how
//! documents of every known schema are read back.
//!
//! A scenario is written as the differences from its preset, as share links carry it:
//! `{"preset": "chattering", "smc.sigma": "33"}` (dotted keys, values formatted exactly as in
//! links, so they read back bit for bit). Schema 1 readers apply any scenario object on top of
//! its preset, so this compact form is still schema 1; documents written with every key (by
//! earlier versions) read as before.

use super::{Saved, UserPreset, SCHEMA};
use serde_json::{json, Map, Value};
use smclab_core::params::ParamError;
use smclab_core::{presets, Scenario};

fn note(msg: impl Into<String>) -> ParamError {
    ParamError::new("saved work", msg)
}

/// A scenario as the keys that differ from its preset (plus the preset's name).
pub fn compact_scenario(s: &Scenario) -> Value {
    let base = presets::base(&s.preset).unwrap_or_else(Scenario::paper);
    let mut m = Map::new();
    m.insert("preset".into(), Value::String(s.preset.clone()));
    for (k, v) in s.diff(&base) {
        m.insert(k.to_string(), Value::String(v));
    }
    Value::Object(m)
}

fn document_value(saved: &Saved) -> Value {
    json!({
        "schema": SCHEMA,
        "app": "smclab",
        "last": saved.last.as_ref().map(compact_scenario),
        "presets": saved.presets.iter()
            .map(|p| json!({ "name": p.name, "scenario": compact_scenario(&p.scenario) }))
            .collect::<Vec<_>>(),
    })
}

/// The document as written to the store (compact JSON).
pub fn to_stored(saved: &Saved) -> String {
    serde_json::to_string(&document_value(saved)).unwrap_or_default()
}

/// The document as an exported presets file (the same content, indented for people).
pub fn to_document(saved: &Saved) -> String {
    serde_json::to_string_pretty(&document_value(saved)).unwrap_or_default()
}

/// Whether a JSON value looks like a saved-work / presets document (rather than a scenario).
pub fn is_document(v: &Value) -> bool {
    v.get("schema").is_some() || v.get("presets").is_some() || v.get("last_link").is_some()
}

/// A scenario from its stored JSON, leniently (a key this version no longer knows is reported
/// and skipped, the rest applies).
fn scenario_of(v: &Value, what: &str, notes: &mut Vec<ParamError>) -> Scenario {
    let (scn, errs) = Scenario::from_json_lenient(&v.to_string());
    for e in errs {
        notes.push(ParamError::new(format!("{what}: {}", e.key), e.message));
    }
    scn
}

/// Reads a document of any known schema. `Err` when it cannot be read at all; otherwise the
/// saved work and notes (migration, keys skipped).
pub fn parse_document(text: &str) -> Result<(Saved, Vec<ParamError>), String> {
    if text.len() > super::MAX_DOC_BYTES {
        return Err(format!(
            "{} bytes is larger than the {}-byte limit of what is read",
            text.len(),
            super::MAX_DOC_BYTES
        ));
    }
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let v: Value = serde_json::from_str(text).map_err(|e| format!("not valid JSON ({e})"))?;
    if !v.is_object() {
        return Err("not a JSON object".into());
    }
    match v.get("schema") {
        None => {
            let (saved, mut notes) = migrate_v0(&v)?;
            notes.insert(
                0,
                note(format!(
                    "migrated from format 0 (no schema version) to schema {SCHEMA}: {} preset(s)",
                    saved.presets.len()
                )),
            );
            Ok((saved, notes))
        }
        Some(s) => match s.as_u64() {
            Some(1) => parse_v1(&v),
            Some(n) if n > SCHEMA => Err(format!(
                "written by a newer SMC Lab (schema {n}; this version reads up to {SCHEMA})"
            )),
            _ => Err(format!("unknown schema {s}")),
        },
    }
}

fn parse_v1(v: &Value) -> Result<(Saved, Vec<ParamError>), String> {
    let mut notes = Vec::new();
    let last = match v.get("last") {
        None | Some(Value::Null) => None,
        Some(s @ Value::Object(_)) => Some(scenario_of(s, "last scenario", &mut notes)),
        Some(_) => {
            notes.push(note("the last scenario is not a JSON object; skipped"));
            None
        }
    };
    let mut presets = Vec::new();
    match v.get("presets") {
        None | Some(Value::Null) => {}
        Some(Value::Array(items)) => {
            for (i, item) in items.iter().enumerate() {
                let name = item
                    .get("name")
                    .and_then(Value::as_str)
                    .map(str::trim)
                    .filter(|n| !n.is_empty());
                match (name, item.get("scenario")) {
                    (Some(name), Some(s @ Value::Object(_))) => {
                        let name = clip_name(name);
                        let scenario = scenario_of(s, &format!("preset '{name}'"), &mut notes);
                        presets.push(UserPreset { name, scenario });
                    }
                    _ => notes.push(note(format!(
                        "preset #{} has no name or no scenario object; skipped",
                        i + 1
                    ))),
                }
            }
        }
        Some(_) => return Err("'presets' is not a list".into()),
    }
    Ok((Saved { last, presets }, notes))
}

/// Format 0, written before the document had a schema version: the state as share-link
/// fragments, `{"last_link": "v=1&preset=paper&…", "presets": {"<name>": "<fragment>", …}}`.
/// Migrated by decoding every fragment with the share-link decoder (rejections become notes);
/// presets come out sorted by name (a JSON object has no order).
pub fn migrate_v0(v: &Value) -> Result<(Saved, Vec<ParamError>), String> {
    let mut notes = Vec::new();
    let decode = |frag: &str, what: &str, notes: &mut Vec<ParamError>| {
        let d = smclab_core::share::decode(frag);
        for e in d.rejected {
            notes.push(ParamError::new(format!("{what}: {}", e.key), e.message));
        }
        d.scenario
    };
    let last = match v.get("last_link") {
        None | Some(Value::Null) => None,
        Some(Value::String(s)) => Some(decode(s, "last scenario", &mut notes)),
        Some(_) => return Err("format 0: 'last_link' is not a string".into()),
    };
    let mut presets = Vec::new();
    match v.get("presets") {
        None | Some(Value::Null) => {}
        Some(Value::Object(map)) => {
            let mut names: Vec<&String> = map.keys().collect();
            names.sort();
            for name in names {
                match map.get(name.as_str()) {
                    Some(Value::String(frag)) if !name.trim().is_empty() => {
                        let scenario = decode(frag, &format!("preset '{name}'"), &mut notes);
                        presets.push(UserPreset {
                            name: clip_name(name.trim()),
                            scenario,
                        });
                    }
                    _ => notes.push(note(format!(
                        "format 0: preset '{name}' is not a link fragment; skipped"
                    ))),
                }
            }
        }
        Some(_) => return Err("format 0: 'presets' is not an object".into()),
    }
    if last.is_none()
        && presets.is_empty()
        && v.get("last_link").is_none()
        && v.get("presets").is_none()
    {
        return Err(
            "no schema version and not format 0 (neither 'last_link' nor 'presets')".into(),
        );
    }
    Ok((Saved { last, presets }, notes))
}

/// A preset name as kept: no control characters, at most 80 characters.
pub fn clip_name(s: &str) -> String {
    s.chars().filter(|c| !c.is_control()).take(80).collect()
}
