//! Reading a scenario from outside: a JSON object of PARAMETERS.md keys applied on top of the
//! preset its `preset` key names (default `paper`). The layer above `scenario` (pure data) and
//! `presets` (the built-in table): the only place that resolves a `preset` key of a file.

use crate::params::ParamError;
use crate::presets;
use crate::scenario::{flatten_json, Scenario};

impl Scenario {
    /// Applies key/value pairs from a JSON object (nested objects for dotted keys; numbers,
    /// per-joint arrays, strings), on top of `self`. A `preset` key applies first: the
    /// scenario becomes that preset and the other keys override it. Unknown keys and bad
    /// values are collected and skipped; the rest applies.
    pub fn apply_json_value(&mut self, value: &serde_json::Value, errs: &mut Vec<ParamError>) {
        let mut pairs = flatten_json(value, errs);
        if let Some(pos) = pairs.iter().position(|(k, _)| k == "preset") {
            let (_, name) = pairs.remove(pos);
            match presets::base(&name) {
                Some(s) => *self = s,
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
        self.apply_pairs(&pairs, errs);
    }

    /// Reads a scenario file: a JSON object whose keys follow PARAMETERS.md, applied on top of
    /// its `preset` (default `paper`). Returns the scenario and everything that was rejected
    /// (the rest still applies; an invalid combination leaves the offending keys at the base).
    pub fn from_json_lenient(text: &str) -> (Scenario, Vec<ParamError>) {
        let mut errs = Vec::new();
        let mut scn = Scenario::paper();
        match crate::json::parse(text) {
            Ok(v @ serde_json::Value::Object(_)) => scn.apply_json_value(&v, &mut errs),
            Ok(_) => errs.push(ParamError::new(
                "json",
                "expected a JSON object of keys and values",
            )),
            Err(e) => errs.push(e),
        }
        let scn = scn.repaired(&mut errs);
        (scn, errs)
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
