//! Reading a scenario from outside: a JSON object of PARAMETERS.md keys applied on top of the
//! preset its `preset` key names (default `paper`). The layer above `scenario` (pure data) and
//! `presets` (the built-in table): the only place that resolves a `preset` key of a file.
//!
//! [`Applying`] is the one path: it flattens the value once, resolves `preset` first, then
//! applies the other keys in document order, as many at a time as the caller asks (the app
//! spreads a file of 150 000 keys over frames; everything else runs it to the end at once).

use crate::params::ParamError;
use crate::presets;
use crate::scenario::{flatten_json, Scenario};
use serde_json::Value;

/// A JSON object's keys being applied on top of a scenario, a slice at a time.
pub struct Applying {
    scn: Scenario,
    pairs: std::vec::IntoIter<(String, String)>,
    total: usize,
    errs: Vec<ParamError>,
}

impl Applying {
    /// Flattens `value` (nested objects for dotted keys; numbers, per-joint arrays, strings)
    /// and applies its `preset` key, if any: `base` becomes that preset and the other keys
    /// (applied by [`Applying::step`]) override it.
    pub fn new(base: Scenario, value: &Value) -> Applying {
        let mut errs = Vec::new();
        let mut scn = base;
        let mut pairs = flatten_json(value, &mut errs);
        if let Some(pos) = pairs.iter().position(|(k, _)| k == "preset") {
            let (_, name) = pairs.remove(pos);
            match presets::base(&name) {
                Some(s) => scn = s,
                None => errs.push(ParamError::new(
                    "preset",
                    format!(
                        "unknown preset '{}' (one of: {})",
                        crate::params::clip(&name),
                        presets::names().join(", ")
                    ),
                )),
            }
        }
        let total = pairs.len();
        Applying {
            scn,
            pairs: pairs.into_iter(),
            total,
            errs,
        }
    }

    /// Applies up to `n` more keys; true when every key has been applied.
    pub fn step(&mut self, n: usize) -> bool {
        for (k, v) in self.pairs.by_ref().take(n) {
            if let Err(e) = self.scn.set(&k, &v) {
                self.errs.push(e);
            }
        }
        self.pairs.len() == 0
    }

    /// Keys applied so far, and in all (the `preset` key not counted).
    pub fn progress(&self) -> (usize, usize) {
        (self.total - self.pairs.len(), self.total)
    }

    /// Applies what is left; the scenario (not yet validated) and everything rejected.
    pub fn finish(mut self) -> (Scenario, Vec<ParamError>) {
        self.step(usize::MAX);
        (self.scn, self.errs)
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
