//! Lessons: an ordered list of steps a teacher walks a class through, as data
//! (`assets/lessons/*.json`, compiled in by [`files`]). Each step has a title, a short text, the
//! scenario (a preset and/or keys, as a scenario file), the view (the `view.*` keys of the share
//! link: figures, joints, playback time, zoom, focus …), optionally something for the viewer to
//! try (keys to change and what they should then see), and numeric claims ([`claim`]) that
//! `smclab lesson check` and the tests evaluate.
//!
//! Decoding is strict: every unknown or missing field, every bad scenario key and every claim
//! naming an unknown metric or a controller the step does not run is an error naming the lesson,
//! the step and the field. Written by hand over `serde_json::Value` (not serde's derive) because
//! the messages must carry that path (`lesson 'alpha', step 2, checks[0].lt[1]: …`), which
//! serde's `deny_unknown_fields` errors do not.
//!
//! ```json
//! { "title": "…", "summary": "…",
//!   "steps": [ { "title": "…", "text": "…",
//!                "scenario": { "preset": "chattering", "smc.sigma": 30 },
//!                "view": { "view.figures": "torque", "view.t": 2 },
//!                "try": { "text": "…", "set": { "smc.sigma": 5 }, "checks": [ … ] },
//!                "checks": [ { "claim": "FTSMC's E1 is below SMC's", "lt": ["ftsmc.E1", "smc.E1"] } ] } ] }
//! ```

pub mod claim;
pub mod files;

use crate::json;
use crate::params::ParamError;
use crate::Scenario;
use claim::Check;
use serde_json::{Map, Value};
use std::fmt;

/// The view keys a step may set: the share link's `view.*` keys (the app's view link decodes
/// their values; here only their shape is checked).
pub const VIEW_KEYS: &[&str] = &[
    "view.figures",
    "view.joints",
    "view.log_e",
    "view.focus",
    "view.zoom",
    "view.t",
    "view.ref",
];

/// At most this many steps per lesson, and characters per text (read aloud in a class, a
/// step's text is a few sentences).
pub const MAX_STEPS: usize = 40;
pub const MAX_TEXT: usize = 1200;

/// A lesson.
#[derive(Clone, Debug)]
pub struct Lesson {
    /// The file's name without `.json` (the `lesson=` of a link).
    pub name: String,
    pub title: String,
    /// One or two sentences: what the lesson is about.
    pub summary: String,
    pub steps: Vec<Step>,
}

/// One step of a lesson.
#[derive(Clone, Debug)]
pub struct Step {
    pub title: String,
    pub text: String,
    /// The scenario shown, valid (checked at load).
    pub scenario: Scenario,
    /// The view keys (`view.t` → `"2"`), in the file's order, values as link text.
    pub view: Vec<(String, String)>,
    pub try_this: Option<Try>,
    pub checks: Vec<Check>,
}

/// Something the viewer is asked to change, and what they should then see.
#[derive(Clone, Debug)]
pub struct Try {
    pub text: String,
    /// The keys to change, as given (`smc.sigma` → `"5"`).
    pub set: Vec<(String, String)>,
    /// The step's scenario with them applied, valid.
    pub scenario: Scenario,
    /// Claims about that scenario.
    pub checks: Vec<Check>,
}

/// A problem with a lesson file: where (lesson, step, field) and what.
#[derive(Clone, Debug, PartialEq)]
pub struct LessonError {
    pub lesson: String,
    /// 1-based, as a lesson bar counts them.
    pub step: Option<usize>,
    /// The field's path inside the lesson or step (`checks[0].lt[1]`, `scenario.smc.sigma`).
    pub field: String,
    pub message: String,
}

impl fmt::Display for LessonError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "lesson '{}'", self.lesson)?;
        if let Some(s) = self.step {
            write!(f, ", step {s}")?;
        }
        if !self.field.is_empty() {
            write!(f, ", {}", self.field)?;
        }
        write!(f, ": {}", self.message)
    }
}

impl std::error::Error for LessonError {}

/// Collects errors with the lesson and step they belong to.
struct Errors<'a> {
    lesson: &'a str,
    step: Option<usize>,
    list: Vec<LessonError>,
}

impl Errors<'_> {
    fn push(&mut self, field: impl Into<String>, message: impl Into<String>) {
        self.list.push(LessonError {
            lesson: self.lesson.to_string(),
            step: self.step,
            field: crate::params::clip(&field.into()),
            message: crate::params::escape_controls(message.into()),
        });
    }
}

/// The fields of one JSON object, read by name; what is left unread is reported as unknown.
struct Fields<'v> {
    path: String,
    map: &'v Map<String, Value>,
    read: Vec<&'static str>,
}

impl<'v> Fields<'v> {
    fn of(path: &str, v: &'v Value, errs: &mut Errors<'_>) -> Option<Fields<'v>> {
        match v {
            Value::Object(map) => Some(Fields {
                path: path.to_string(),
                map,
                read: Vec::new(),
            }),
            _ => {
                errs.push(path, "expected a JSON object");
                None
            }
        }
    }

    fn at(&self, key: &str) -> String {
        if self.path.is_empty() {
            key.to_string()
        } else {
            format!("{}.{key}", self.path)
        }
    }

    fn get(&mut self, key: &'static str) -> Option<&'v Value> {
        self.read.push(key);
        self.map.get(key)
    }

    /// A non-empty string of at most [`MAX_TEXT`] characters.
    fn text(&mut self, key: &'static str, required: bool, errs: &mut Errors<'_>) -> String {
        match self.get(key) {
            Some(Value::String(s)) if s.trim().is_empty() => {
                errs.push(self.at(key), "is empty");
                String::new()
            }
            Some(Value::String(s)) if s.chars().count() > MAX_TEXT => {
                errs.push(self.at(key), format!("longer than {MAX_TEXT} characters"));
                String::new()
            }
            Some(Value::String(s)) => s.clone(),
            Some(_) => {
                errs.push(self.at(key), "expected a string");
                String::new()
            }
            None if required => {
                errs.push(self.at(key), "missing");
                String::new()
            }
            None => String::new(),
        }
    }

    /// Reports every key that was not read, naming the ones that are allowed.
    fn finish(self, errs: &mut Errors<'_>) {
        for k in self.map.keys() {
            if !self.read.contains(&k.as_str()) {
                errs.push(
                    self.at(k),
                    format!("unknown field (expected one of: {})", self.read.join(", ")),
                );
            }
        }
    }
}

/// A scenario object applied on top of `base` (a `preset` key starts from that preset), valid.
fn scenario(base: &Scenario, path: &str, v: &Value, errs: &mut Errors<'_>) -> Scenario {
    let mut scn = base.clone();
    if !v.is_object() {
        errs.push(path, "expected a JSON object of scenario keys");
        return scn;
    }
    let mut bad: Vec<ParamError> = Vec::new();
    scn.apply_json_value(v, &mut bad);
    if bad.is_empty() {
        if let Err(e) = scn.validate() {
            bad = e;
        }
    }
    for e in bad {
        errs.push(format!("{path}.{}", e.key), e.message);
    }
    scn
}

/// An object's entries as (key, value text) pairs: strings, finite numbers and booleans.
fn pairs(path: &str, v: &Value, errs: &mut Errors<'_>) -> Vec<(String, String)> {
    let Value::Object(map) = v else {
        errs.push(path, "expected a JSON object");
        return Vec::new();
    };
    let mut out = Vec::new();
    for (k, v) in map {
        let text = match v {
            Value::String(s) => s.clone(),
            Value::Number(n) => n.to_string(),
            // As a link writes a flag (`view.log_e=1`).
            Value::Bool(b) => if *b { "1" } else { "0" }.to_string(),
            Value::Array(items) if items.iter().all(|i| i.is_number() || i.is_string()) => items
                .iter()
                .map(|i| i.as_str().map_or_else(|| i.to_string(), str::to_string))
                .collect::<Vec<_>>()
                .join(","),
            _ => {
                errs.push(
                    format!("{path}.{k}"),
                    "expected a string, a number, a boolean or a list",
                );
                continue;
            }
        };
        out.push((k.clone(), text));
    }
    out
}

/// The view keys: known names, values of the right shape for the ones the core can judge.
fn view(v: &Value, errs: &mut Errors<'_>) -> Vec<(String, String)> {
    let out = pairs("view", v, errs);
    for (k, val) in &out {
        let at = format!("view.{k}");
        let num = |s: &str| s.trim().parse::<f64>().ok().filter(|x| x.is_finite());
        match k.as_str() {
            k if !VIEW_KEYS.contains(&k) => errs.push(
                at,
                format!("unknown view key (one of: {})", VIEW_KEYS.join(", ")),
            ),
            "view.t" if num(val).is_none_or(|t| t < 0.0) => {
                errs.push(at, "expected a playback time ≥ 0 (s)")
            }
            "view.zoom" => {
                // The link's form (the app's `view_link`): `t0:t1`.
                let ends: Vec<Option<f64>> = val.split(':').map(num).collect();
                match ends[..] {
                    [Some(a), Some(b)] if a >= 0.0 && b > a => {}
                    _ => errs.push(at, "expected a time window t0:t1 with 0 ≤ t0 < t1 (s)"),
                }
            }
            "view.log_e" | "view.ref" if val != "1" && val != "0" => {
                errs.push(at, "expected true or false (or 1 or 0)")
            }
            _ => {}
        }
    }
    out
}

fn checks(path: &str, v: Option<&Value>, scn: &Scenario, errs: &mut Errors<'_>) -> Vec<Check> {
    match v {
        None => Vec::new(),
        Some(Value::Array(items)) => items
            .iter()
            .enumerate()
            .filter_map(|(i, c)| Check::decode(&format!("{path}[{i}]"), c, scn, errs))
            .collect(),
        Some(_) => {
            errs.push(path, "expected a list of claims");
            Vec::new()
        }
    }
}

fn step(v: &Value, errs: &mut Errors<'_>) -> Option<Step> {
    let mut f = Fields::of("", v, errs)?;
    let title = f.text("title", true, errs);
    let text = f.text("text", true, errs);
    let scn = match f.get("scenario") {
        Some(s) => scenario(&Scenario::paper(), "scenario", s, errs),
        None => {
            errs.push("scenario", "missing (a preset name and/or keys)");
            Scenario::paper()
        }
    };
    let view = f.get("view").map(|v| view(v, errs)).unwrap_or_default();
    let try_this = f.get("try").and_then(|t| try_this(t, &scn, errs));
    let checks = checks("checks", f.get("checks"), &scn, errs);
    f.finish(errs);
    Some(Step {
        title,
        text,
        scenario: scn,
        view,
        try_this,
        checks,
    })
}

fn try_this(v: &Value, base: &Scenario, errs: &mut Errors<'_>) -> Option<Try> {
    let mut f = Fields::of("try", v, errs)?;
    let text = f.text("text", true, errs);
    let (set, scn) = match f.get("set") {
        Some(s) => (
            pairs("try.set", s, errs),
            scenario(base, "try.set", s, errs),
        ),
        None => {
            errs.push("try.set", "missing (the keys the viewer changes)");
            (Vec::new(), base.clone())
        }
    };
    let checks = checks("try.checks", f.get("checks"), &scn, errs);
    f.finish(errs);
    Some(Try {
        text,
        set,
        scenario: scn,
        checks,
    })
}

impl Lesson {
    /// Reads a lesson file named `name` (its file name without `.json`). Every problem is
    /// reported, each naming the lesson, the step and the field.
    pub fn from_json(name: &str, text: &str) -> Result<Lesson, Vec<LessonError>> {
        let mut errs = Errors {
            lesson: name,
            step: None,
            list: Vec::new(),
        };
        let value = match json::parse(text) {
            Ok(v) => v,
            Err(e) => {
                errs.push(e.key, e.message);
                return Err(errs.list);
            }
        };
        let Some(mut f) = Fields::of("", &value, &mut errs) else {
            return Err(errs.list);
        };
        let title = f.text("title", true, &mut errs);
        let summary = f.text("summary", true, &mut errs);
        let mut steps = Vec::new();
        match f.get("steps") {
            Some(Value::Array(items)) if items.is_empty() => errs.push("steps", "no steps"),
            Some(Value::Array(items)) if items.len() > MAX_STEPS => {
                errs.push("steps", format!("more than {MAX_STEPS} steps"))
            }
            Some(Value::Array(items)) => {
                for (i, s) in items.iter().enumerate() {
                    errs.step = Some(i + 1);
                    steps.extend(step(s, &mut errs));
                }
                errs.step = None;
            }
            Some(_) => errs.push("steps", "expected a list of steps"),
            None => errs.push("steps", "missing"),
        }
        f.finish(&mut errs);
        if errs.list.is_empty() {
            Ok(Lesson {
                name: name.to_string(),
                title,
                summary,
                steps,
            })
        } else {
            Err(errs.list)
        }
    }
}

impl Step {
    /// The step as a share-link fragment: the scenario (`share::encode`), then the view keys.
    /// (A lesson bar adds `lesson=…&step=…`.)
    pub fn fragment(&self) -> String {
        let mut s = crate::share::encode(&self.scenario);
        for (k, v) in &self.view {
            s.push('&');
            s.push_str(k);
            s.push('=');
            s.push_str(&crate::share::percent_encode(v));
        }
        s
    }
}

/// The shipped lessons (`assets/lessons/`), decoded; the first error of a broken one.
pub fn all() -> Vec<Result<Lesson, Vec<LessonError>>> {
    files::FILES
        .iter()
        .map(|(name, text)| Lesson::from_json(name, text))
        .collect()
}

/// One shipped lesson by name.
pub fn get(name: &str) -> Option<Result<Lesson, Vec<LessonError>>> {
    files::FILES
        .iter()
        .find(|(n, _)| *n == name)
        .map(|(n, text)| Lesson::from_json(n, text))
}
