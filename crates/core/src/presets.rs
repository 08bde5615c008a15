//! Built-in scenarios. Each is a data file under `assets/presets/` (compiled in, so the core
//! stays free of I/O): `paper.json` is a complete scenario; every other preset is a set of keys
//! applied on top of `paper`, with a title and an explanation shown to users.

use crate::scenario::Scenario;
use serde::Deserialize;
use std::sync::OnceLock;

/// The preset files, in display order. `paper` must come first.
const FILES: &[(&str, &str)] = &[
    ("paper", include_str!("../../../assets/presets/paper.json")),
    (
        "chattering",
        include_str!("../../../assets/presets/chattering.json"),
    ),
    (
        "large-initial-error",
        include_str!("../../../assets/presets/large-initial-error.json"),
    ),
    (
        "inertia-error-30",
        include_str!("../../../assets/presets/inertia-error-30.json"),
    ),
    (
        "fast-trajectory",
        include_str!("../../../assets/presets/fast-trajectory.json"),
    ),
    (
        "alpha-below-half",
        include_str!("../../../assets/presets/alpha-below-half.json"),
    ),
    (
        "alpha-near-one",
        include_str!("../../../assets/presets/alpha-near-one.json"),
    ),
    (
        "eq23-violated",
        include_str!("../../../assets/presets/eq23-violated.json"),
    ),
];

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
    /// The complete scenario (paper.json) or keys applied on top of `paper`.
    scenario: serde_json::Value,
}

fn load() -> Vec<Preset> {
    let mut out: Vec<Preset> = Vec::new();
    for (name, text) in FILES {
        // The files are part of the build and checked by the tests: a broken one is a bug.
        let file: PresetFile = serde_json::from_str(text)
            .unwrap_or_else(|e| panic!("assets/presets/{name}.json: {e}"));
        let scenario = if out.is_empty() {
            let s: Scenario = serde_json::from_value(file.scenario)
                .unwrap_or_else(|e| panic!("assets/presets/{name}.json: {e}"));
            s
        } else {
            let mut s = out[0].scenario();
            let mut errs = Vec::new();
            s.apply_json_value(&file.scenario, &mut errs);
            s.preset = name.to_string();
            assert!(
                errs.is_empty(),
                "assets/presets/{name}.json: {}",
                crate::params::join_errors(&errs)
            );
            s
        };
        if let Err(errs) = scenario.validate() {
            panic!(
                "assets/presets/{name}.json: {}",
                crate::params::join_errors(&errs)
            );
        }
        out.push(Preset {
            name: name.to_string(),
            title: file.title,
            description: file.description,
            scenario,
        });
    }
    out
}

/// All built-in presets, in display order (`paper` first).
pub fn all() -> &'static [Preset] {
    static PRESETS: OnceLock<Vec<Preset>> = OnceLock::new();
    PRESETS.get_or_init(load)
}

pub fn get(name: &str) -> Option<&'static Preset> {
    all().iter().find(|p| p.name == name)
}

pub fn names() -> Vec<&'static str> {
    all().iter().map(|p| p.name.as_str()).collect()
}

/// The paper's scenario.
pub fn paper() -> Scenario {
    all()[0].scenario()
}
