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
    for (k, v) in diff(s, &base) {
        m.insert(k.to_string(), Value::String(v));
    }
    Value::Object(m)
}

/// `s.diff(base)` (the keys whose values differ, with their text), without formatting the keys
/// that are equal: `Scenario::diff` formats every key of both scenarios, about 100 values a
/// preset, and every save writes all the user's presets (14 000 of them took ~0.7 s in wasm).
/// Values with the same bits format the same, so only the others are formatted and compared
/// as text, as `diff` does.
pub fn diff(s: &Scenario, base: &Scenario) -> Vec<(&'static str, String)> {
    use smclab_core::scenario::FieldMut as F;
    let (mut a, mut b) = (s.clone(), base.clone());
    let bits = |x: &[f64], y: &[f64]| x.iter().zip(y).all(|(x, y)| x.to_bits() == y.to_bits());
    smclab_core::params::PARAMS
        .iter()
        .filter(|p| p.key != "preset")
        .filter_map(|p| {
            let same = match (a.field_mut(p.key)?, b.field_mut(p.key)) {
                (F::Number(x), Some(F::Number(y))) => x.to_bits() == y.to_bits(),
                (F::Joint(x), Some(F::Joint(y))) => bits(&x[..], &y[..]),
                (F::Integrator(x), Some(F::Integrator(y))) => x == y,
                (F::Controllers(x), Some(F::Controllers(y))) => x == y,
                (F::Text(x), Some(F::Text(y))) => x == y,
                _ => false,
            };
            if same {
                return None;
            }
            let v = s.get(p.key)?;
            (base.get(p.key).as_deref() != Some(v.as_str())).then_some((p.key, v))
        })
        .collect()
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

/// A scenario's compact form (see [`compact_scenario`]) as JSON text.
pub fn compact_text(s: &Scenario) -> String {
    serde_json::to_string(&compact_scenario(s)).unwrap_or_default()
}

/// The document as written to the store (compact JSON).
pub fn to_stored(saved: &Saved) -> String {
    let compact: Vec<String> = saved
        .presets
        .iter()
        .map(|p| compact_text(&p.scenario))
        .collect();
    stored_text(saved, &compact)
}

/// The stored document from its parts, `compact[i]` being [`compact_text`] of preset `i`'s
/// scenario: the same content as [`to_document`], written piece by piece rather than through
/// one `serde_json::Value` of the whole document (every save writes all the user's presets;
/// building that value for 14 000 presets cost several times writing them, and the store
/// keeps the presets' texts from its last write, see `Store::commit`).
pub fn stored_text(saved: &Saved, compact: &[String]) -> String {
    let entries = saved.presets.iter().zip(compact);
    stored_entries(
        saved.last.as_ref(),
        &saved.view,
        entries.map(|(p, c)| (p.name.as_str(), c.as_str())),
    )
}

/// [`stored_text`] of the last scenario, its view (written when not the default one) and the
/// presets' (name, compact text) pairs.
pub fn stored_entries<'a>(
    last: Option<&Scenario>,
    view: &str,
    presets: impl ExactSizeIterator<Item = (&'a str, &'a str)>,
) -> String {
    let name = |n: &str| serde_json::to_string(n).unwrap_or_default();
    let mut out = String::with_capacity(64 + 56 * presets.len());
    out.push_str(&format!(
        "{{\"schema\":{SCHEMA},\"app\":\"smclab\",\"last\":"
    ));
    match last {
        Some(s) => out.push_str(&compact_text(s)),
        None => out.push_str("null"),
    }
    if !view.is_empty() {
        out.push_str(",\"view\":");
        out.push_str(&name(view));
    }
    out.push_str(",\"presets\":[");
    for (i, (n, c)) in presets.enumerate() {
        if i > 0 {
            out.push(',');
        }
        out.push_str("{\"name\":");
        out.push_str(&name(n));
        out.push_str(",\"scenario\":");
        out.push_str(c);
        out.push('}');
    }
    out.push_str("]}");
    out
}

/// The document as an exported presets file (the same content, indented for people).
pub fn to_document(saved: &Saved) -> String {
    serde_json::to_string_pretty(&document_value(saved)).unwrap_or_default()
}

/// Whether a JSON value looks like a saved-work / presets document (rather than a scenario).
pub fn is_document(v: &Value) -> bool {
    v.get("schema").is_some() || v.get("presets").is_some() || v.get("last_link").is_some()
}

/// A JSON text parsed by the project's one reader (`smclab_core::json::parse`: a byte-order
/// mark is skipped, a key given twice is refused by name), with a message for people.
pub fn parse_json(text: &str) -> Result<Value, String> {
    smclab_core::json::parse(text).map_err(json_message)
}

/// The message of a JSON text's error (`json::parse`'s, or a parse spread over frames).
pub fn json_message(e: ParamError) -> String {
    if e.key == "json" {
        format!("not valid JSON ({})", e.message)
    } else {
        format!("the key '{}' is {}", e.key, e.message)
    }
}

/// A scenario from its stored JSON value, leniently (a key this version no longer knows is
/// reported and skipped, the rest applies).
fn scenario_of(v: &Value, what: &str, notes: &mut Vec<ParamError>) -> Scenario {
    let (scn, errs) = Scenario::from_json_value_lenient(v);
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
    let mut r = Reading::start(parse_json(text)?)?;
    r.step(usize::MAX);
    Ok(r.finish())
}

/// The presets still to read: schema 1's list, or format 0's (name, fragment) pairs.
enum Items {
    V1(std::vec::IntoIter<Value>),
    V0(std::vec::IntoIter<(String, Value)>),
}

/// The longest saved view read (bytes): every view key at its longest is far shorter.
const MAX_VIEW_BYTES: usize = 4096;

/// A parsed document being read a slice of presets at a time (an import of 10 000 presets is
/// spread over frames); [`parse_document`] reads it to the end at once, so both are one path.
pub struct Reading {
    last: Option<Scenario>,
    view: String,
    items: Items,
    total: usize,
    done: usize,
    presets: Vec<UserPreset>,
    notes: Vec<ParamError>,
    /// Format 0: the migration note is added by [`Reading::finish`].
    v0: bool,
}

impl Reading {
    /// Checks the document's shape and schema and reads its last scenario; `Err` when it
    /// cannot be read at all.
    pub fn start(v: Value) -> Result<Reading, String> {
        let Value::Object(mut map) = v else {
            return Err("not a JSON object".into());
        };
        match map.get("schema") {
            None => start_v0(map),
            Some(s) => match s.as_u64() {
                Some(1) => {
                    let mut notes = Vec::new();
                    let last = match map.get("last") {
                        None | Some(Value::Null) => None,
                        Some(s @ Value::Object(_)) => {
                            Some(scenario_of(s, "last scenario", &mut notes))
                        }
                        Some(_) => {
                            notes.push(note("the last scenario is not a JSON object; skipped"));
                            None
                        }
                    };
                    let view = match map.get("view") {
                        None | Some(Value::Null) => String::new(),
                        Some(Value::String(v)) if v.len() <= MAX_VIEW_BYTES => v.clone(),
                        Some(_) => {
                            notes.push(note("the saved view is not a short text; skipped"));
                            String::new()
                        }
                    };
                    let items = match map.remove("presets") {
                        None | Some(Value::Null) => Vec::new(),
                        Some(Value::Array(items)) => items,
                        Some(_) => return Err("'presets' is not a list".into()),
                    };
                    let mut r = Reading::new(last, Items::V1(items.into_iter()), notes, false);
                    r.view = view;
                    Ok(r)
                }
                Some(n) if n > SCHEMA => Err(format!(
                    "written by a newer SMC Lab (schema {n}; this version reads up to {SCHEMA})"
                )),
                _ => Err(format!("unknown schema {s}")),
            },
        }
    }

    fn new(last: Option<Scenario>, items: Items, notes: Vec<ParamError>, v0: bool) -> Reading {
        let total = match &items {
            Items::V1(i) => i.len(),
            Items::V0(i) => i.len(),
        };
        Reading {
            last,
            view: String::new(),
            items,
            total,
            done: 0,
            presets: Vec::with_capacity(total),
            notes,
            v0,
        }
    }

    /// Reads up to `n` more presets; true when all are read.
    pub fn step(&mut self, n: usize) -> bool {
        for _ in 0..n {
            let i = self.done;
            match &mut self.items {
                Items::V1(it) => {
                    let Some(item) = it.next() else { break };
                    self.v1_item(i, &item);
                }
                Items::V0(it) => {
                    let Some((name, frag)) = it.next() else { break };
                    self.v0_item(&name, &frag);
                }
            }
            self.done += 1;
        }
        self.done == self.total
    }

    fn v1_item(&mut self, i: usize, item: &Value) {
        let name = item
            .get("name")
            .and_then(Value::as_str)
            .map(str::trim)
            .filter(|n| !n.is_empty());
        match (name, item.get("scenario")) {
            (Some(name), Some(s @ Value::Object(_))) => {
                let name = clip_name(name);
                let scenario = scenario_of(s, &format!("preset '{name}'"), &mut self.notes);
                self.presets.push(UserPreset { name, scenario });
            }
            _ => self.notes.push(note(format!(
                "preset #{} has no name or no scenario object; skipped",
                i + 1
            ))),
        }
    }

    fn v0_item(&mut self, name: &str, frag: &Value) {
        match frag {
            Value::String(frag) if !name.trim().is_empty() => {
                let scenario = decode_v0(frag, &format!("preset '{name}'"), &mut self.notes);
                self.presets.push(UserPreset {
                    name: clip_name(name.trim()),
                    scenario,
                });
            }
            _ => self.notes.push(note(format!(
                "format 0: preset '{name}' is not a link fragment; skipped"
            ))),
        }
    }

    /// Presets read so far, and in the document.
    pub fn progress(&self) -> (usize, usize) {
        (self.done, self.total)
    }

    /// Reads what is left; the saved work and the notes (migration, keys skipped).
    pub fn finish(mut self) -> (Saved, Vec<ParamError>) {
        self.step(usize::MAX);
        let mut notes = self.notes;
        if self.v0 {
            notes.insert(
                0,
                note(format!(
                    "migrated from format 0 (no schema version) to schema {SCHEMA}: {} preset(s)",
                    self.presets.len()
                )),
            );
        }
        let saved = Saved {
            last: self.last,
            view: self.view,
            presets: self.presets,
        };
        (saved, notes)
    }
}

/// A format-0 fragment decoded with the share-link decoder (rejections become notes).
fn decode_v0(frag: &str, what: &str, notes: &mut Vec<ParamError>) -> Scenario {
    let d = smclab_core::share::decode(frag);
    for e in d.rejected {
        notes.push(ParamError::new(format!("{what}: {}", e.key), e.message));
    }
    d.scenario
}

/// Format 0, written before the document had a schema version: the state as share-link
/// fragments, `{"last_link": "v=1&preset=paper&…", "presets": {"<name>": "<fragment>", …}}`.
/// Migrated by decoding every fragment with the share-link decoder (rejections become notes);
/// presets come out sorted by name (a JSON object has no order).
fn start_v0(mut map: Map<String, Value>) -> Result<Reading, String> {
    if !map.contains_key("last_link") && !map.contains_key("presets") {
        return Err(
            "no schema version and not format 0 (neither 'last_link' nor 'presets')".into(),
        );
    }
    let mut notes = Vec::new();
    let last = match map.get("last_link") {
        None | Some(Value::Null) => None,
        Some(Value::String(s)) => Some(decode_v0(s, "last scenario", &mut notes)),
        Some(_) => return Err("format 0: 'last_link' is not a string".into()),
    };
    let mut items: Vec<(String, Value)> = match map.remove("presets") {
        None | Some(Value::Null) => Vec::new(),
        Some(Value::Object(m)) => m.into_iter().collect(),
        Some(_) => return Err("format 0: 'presets' is not an object".into()),
    };
    items.sort_by(|a, b| a.0.cmp(&b.0));
    Ok(Reading::new(
        last,
        Items::V0(items.into_iter()),
        notes,
        true,
    ))
}

/// A preset name as kept: no control characters, at most 80 characters.
pub fn clip_name(s: &str) -> String {
    s.chars().filter(|c| !c.is_control()).take(80).collect()
}
