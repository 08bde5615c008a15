//! Built-in scenarios. Each is a data file under `assets/presets/` (listed in
//! `preset_files`): `paper.json` is a complete scenario; every other preset is a set of keys
//! applied on top of `paper` (or of the earlier preset its `preset` key names), with a title and
//! an explanation shown to users.
//!
//! Loading never consults the preset table it is building: a `preset` key inside a preset file
//! is resolved against the presets loaded before it, so a file copied from another (or naming
//! itself) cannot re-enter the table's initialisation.

use crate::flat::flatten_json;
use crate::params::{join_errors, ParamError};
use crate::preset_files::FILES;
use crate::scenario::Scenario;
use serde::Deserialize;
use std::sync::OnceLock;

/// A built-in scenario.
#[derive(Clone, Debug)]
pub struct Preset {
    pub name: String,
    pub title: String,
    pub description: String,
    scenario: Scenario,
}

impl Preset {
    pub fn scenario(&self) -> Scenario {
        self.scenario.clone()
    }
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct PresetFile {
    title: String,
    description: String,
    /// The complete scenario (the first file) or keys applied on top of a base.
    scenario: serde_json::Value,
}

/// Reads preset files `(name, JSON text)`: the first is a complete scenario, each later one a
/// set of keys on top of the first or of the earlier preset its `preset` key names. Pure (no
/// table, no lock): the built-in table is this function over `assets/presets/`. Every problem
/// is an error naming the file.
pub fn load_from(files: &[(&str, &str)]) -> Result<Vec<Preset>, String> {
    let mut out: Vec<Preset> = Vec::new();
    for (name, text) in files {
        let fail = |what: String| format!("assets/presets/{name}.json: {what}");
        let value = crate::json::parse(text).map_err(|e| fail(e.to_string()))?;
        let file: PresetFile = serde_json::from_value(value).map_err(|e| fail(e.to_string()))?;
        let scenario = if out.is_empty() {
            let mut s: Scenario =
                serde_json::from_value(file.scenario).map_err(|e| fail(e.to_string()))?;
            s.preset = name.to_string();
            s
        } else {
            let mut errs: Vec<ParamError> = Vec::new();
            let mut pairs = flatten_json(&file.scenario, &mut errs);
            let mut s = out[0].scenario();
            if let Some(pos) = pairs.iter().position(|(k, _)| k == "preset") {
                let (_, base) = pairs.remove(pos);
                match out.iter().find(|p| p.name == base.trim()) {
                    Some(p) => s = p.scenario(),
                    None => {
                        return Err(fail(format!(
                            "preset: '{}' is not a preset listed before this one (a preset applies \
                             on top of an earlier one: {})",
                            crate::params::clip(&base),
                            out.iter().map(|p| p.name.as_str()).collect::<Vec<_>>().join(", ")
                        )))
                    }
                }
            }
            s.apply_pairs(&pairs, &mut errs);
            s.preset = name.to_string();
            if !errs.is_empty() {
                return Err(fail(join_errors(&errs)));
            }
            s
        };
        scenario
            .validate()
            .map_err(|errs| fail(join_errors(&errs)))?;
        out.push(Preset {
            name: name.to_string(),
            title: file.title,
            description: file.description,
            scenario,
        });
    }
    if out.is_empty() {
        return Err("no preset files".into());
    }
    Ok(out)
}

/// All built-in presets, in display order (`paper` first).
pub fn all() -> &'static [Preset] {
    static PRESETS: OnceLock<Vec<Preset>> = OnceLock::new();
    // The files are part of the build and checked by the tests: a broken one is a bug.
    PRESETS.get_or_init(|| load_from(FILES).unwrap_or_else(|e| panic!("{e}")))
}

pub fn get(name: &str) -> Option<&'static Preset> {
    all().iter().find(|p| p.name == name)
}

pub fn names() -> Vec<&'static str> {
    all().iter().map(|p| p.name.as_str()).collect()
}

/// The scenario of a built-in preset by name: the base that share links, scenario files and
/// repairs apply on top of. `None` for an unknown name.
pub fn base(name: &str) -> Option<Scenario> {
    get(name.trim()).map(Preset::scenario)
}

/// The paper's scenario.
pub fn paper() -> Scenario {
    all()[0].scenario()
}

impl Scenario {
    /// The paper's scenario (Table 1, θ(0) = 0), from `assets/presets/paper.json`.
    pub fn paper() -> Scenario {
        paper()
    }

    /// [`Scenario::repaired_against`] the scenario's preset (the paper's for an unknown one).
    pub fn repaired(self, errs: &mut Vec<ParamError>) -> Scenario {
        let base = base(&self.preset).unwrap_or_else(paper);
        self.repaired_against(&base, errs)
    }
}
