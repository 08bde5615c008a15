//! Reading a scenario from outside: a JSON object of PARAMETERS.md keys applied on top of the
//! preset its `preset` key names (default `paper`). The layer above `scenario` (pure data) and
//! `presets` (the built-in table): the only place that resolves a `preset` key of a file.
//!
//! [`Applying`] is the one path: it resolves `preset` first, then walks the object and applies
//! its other keys in the object's order, as many at a time as the caller asks (the app spreads
//! a file of 150 000 keys over frames; everything else runs it to the end at once).

use crate::flat::leaf_text;
use crate::params::ParamError;
use crate::presets;
use crate::scenario::Scenario;
use serde_json::Value;

/// A JSON object's keys being applied on top of a scenario, a slice at a time.
pub struct Applying {
    scn: Scenario,
    /// The objects being walked, innermost last: each one's dotted key and its entries left
    /// (the value is consumed as it is applied: no list of every key is built up front).
    stack: Vec<(String, serde_json::map::IntoIter)>,
    done: usize,
    total: usize,
    errs: Vec<ParamError>,
}

impl Applying {
    /// [`Applying::from_value`] of a copy of `value`.
    pub fn new(base: Scenario, value: &Value) -> Applying {
        Applying::from_value(base, value.clone())
    }

    /// Applies `value`'s `preset` key, if any: `base` becomes that preset and the other keys
    /// (nested objects for dotted keys; numbers, per-joint arrays, strings), applied by
    /// [`Applying::step`] in the object's order, override it.
    pub fn from_value(base: Scenario, value: Value) -> Applying {
        let mut errs = Vec::new();
        let mut scn = base;
        let mut map = match value {
            Value::Object(map) => map,
            other => {
                // Not an object: one value of no key (reported by `Scenario::set`).
                let mut map = serde_json::Map::new();
                map.insert(String::new(), other);
                map
            }
        };
        if map.get("preset").is_some_and(|p| !p.is_object()) {
            let preset = map.remove("preset").unwrap_or(Value::Null);
            match leaf_text("preset", &preset) {
                Ok(name) => match presets::base(&name) {
                    Some(s) => scn = s,
                    None => errs.push(ParamError::new(
                        "preset",
                        format!(
                            "unknown preset '{}' (one of: {})",
                            crate::params::clip(&name),
                            presets::names().join(", ")
                        ),
                    )),
                },
                Err(e) => errs.push(e),
            }
        }
        let total = map.values().map(leaves).sum();
        Applying {
            scn,
            stack: vec![(String::new(), map.into_iter())],
            done: 0,
            total,
            errs,
        }
    }

    /// Applies up to `n` more keys; true when every key has been applied.
    pub fn step(&mut self, n: usize) -> bool {
        let mut left = n;
        while left > 0 {
            let Some((prefix, entries)) = self.stack.last_mut() else {
                break;
            };
            let Some((k, v)) = entries.next() else {
                self.stack.pop();
                continue;
            };
            let key = if prefix.is_empty() {
                k
            } else {
                format!("{prefix}.{k}")
            };
            if let Value::Object(inner) = v {
                self.stack.push((key, inner.into_iter()));
                continue;
            }
            left -= 1;
            self.done += 1;
            let applied = leaf_text(&key, &v).and_then(|text| self.scn.set(&key, &text));
            if let Err(e) = applied {
                self.errs.push(e);
            }
        }
        self.done == self.total
    }

    /// Keys applied so far, and in all (the `preset` key not counted).
    pub fn progress(&self) -> (usize, usize) {
        (self.done, self.total)
    }

    /// Applies what is left; the scenario (not yet validated) and everything rejected.
    pub fn finish(mut self) -> (Scenario, Vec<ParamError>) {
        self.step(usize::MAX);
        (self.scn, self.errs)
    }
}

/// The keys a value holds once flattened (an object's leaves; any other value is one).
fn leaves(v: &Value) -> usize {
    match v {
        Value::Object(m) => m.values().map(leaves).sum(),
        _ => 1,
    }
}

impl Scenario {
    /// Applies key/value pairs from a JSON object (nested objects for dotted keys; numbers,
    /// per-joint arrays, strings), on top of `self`. A `preset` key applies first: the
    /// scenario becomes that preset and the other keys override it. Unknown keys and bad
    /// values are collected and skipped; the rest applies.
    pub fn apply_json_value(&mut self, value: &Value, errs: &mut Vec<ParamError>) {
        let (scn, e) = Applying::new(self.clone(), value).finish();
        *self = scn;
        errs.extend(e);
    }

    /// A scenario from a parsed JSON value (see [`Scenario::from_json_lenient`]): an object
    /// applied on top of `paper` (or of its `preset`), then repaired against its preset.
    pub fn from_json_value_lenient(value: &Value) -> (Scenario, Vec<ParamError>) {
        let mut errs = Vec::new();
        let mut scn = Scenario::paper();
        match value {
            Value::Object(_) => scn.apply_json_value(value, &mut errs),
            _ => errs.push(ParamError::new(
                "json",
                "expected a JSON object of keys and values",
            )),
        }
        let scn = scn.repaired(&mut errs);
        (scn, errs)
    }

    /// Reads a scenario file: a JSON object whose keys follow PARAMETERS.md, applied on top of
    /// its `preset` (default `paper`). Returns the scenario and everything that was rejected
    /// (the rest still applies; an invalid combination leaves the offending keys at the base).
    pub fn from_json_lenient(text: &str) -> (Scenario, Vec<ParamError>) {
        match crate::json::parse(text) {
            Ok(v) => Scenario::from_json_value_lenient(&v),
            Err(e) => (Scenario::paper(), vec![e]),
        }
    }

    /// Like [`Scenario::from_json_lenient`] but all-or-nothing.
    pub fn from_json(text: &str) -> Result<Scenario, Vec<ParamError>> {
        let (scn, errs) = Self::from_json_lenient(text);
        if errs.is_empty() {
            Ok(scn)
        } else {
            Err(errs)
        }
    }
}
