//! Importing a file: a scenario (loaded through the app's one `apply`, as `Why::File`) or a
//! presets / saved-work document (its presets added to the user's, names made unique, all or
//! none). Anything unusable goes to the banner.
//!
//! A file is parsed once (`smclab_core::json::parse`, in the frame it is taken up), then worked
//! through a slice per frame, so that no frame does more than [`UNITS_PER_FRAME`] units of work
//! whatever the file holds (150 000 keys, 10 000 presets): a scenario's keys are applied
//! ([`Applying`]), a document's presets read ([`Reading`]), then the rejections folded into the
//! banner's lines ([`Folder`]); the status line shows the progress. Only the last slice has an
//! effect: the scenario is loaded, or the presets are committed to the store in one
//! all-or-nothing write, and the banner lines appear. The budget counts work, not time: no
//! clock is read to decide anything, so native tests see exactly the slices the browser does.
//!
//! While an import runs:
//! - a file that arrives waits in a queue (at most [`MAX_QUEUED`]; more are refused with a
//!   message) and is taken up when the running one ends;
//! - a change of the edited scenario from anything else (an edit, a preset, a link) cancels a
//!   *scenario* import, with a message: the file would otherwise overwrite what the user just
//!   did. A presets import is not affected (it does not touch the scenario; its presets are
//!   added to the user's presets as they are when it ends).

use super::banner::{Folder, Source};
use super::Session;
use crate::action::{Action, Why};
use crate::format::human_bytes;
use crate::platform::{now_ms, MAX_IMPORT_BYTES};
use crate::storage::{self, Reading, UserPreset};
use smclab_core::load::Applying;
use smclab_core::params::ParamError;
use smclab_core::Scenario;

/// Work allowed per frame. One unit is a key applied or a banner line folded; a preset read
/// costs [`PRESET_UNITS`]. Measured in headless Chromium on this project's machine kind
/// (docs/benchmarks.md): a frame's slice stays well under the ~100 ms asked of every frame.
pub const UNITS_PER_FRAME: usize = 16_000;
/// Units of one preset read (its scenario built and repaired).
pub const PRESET_UNITS: usize = 16;
/// Files that may wait behind a running import.
pub const MAX_QUEUED: usize = 4;

/// What a file is being turned into.
enum Stage {
    /// A scenario file's keys being applied.
    Keys(Applying),
    /// A presets document's presets being read.
    Presets(Reading),
    /// The rejections being folded into banner lines; then the result takes effect.
    Fold {
        result: Done,
        items: Vec<ParamError>,
        folder: Folder,
        next: usize,
    },
}

/// What a finished import does.
enum Done {
    Scenario(Box<Scenario>),
    Presets(Vec<UserPreset>),
}

/// An import in progress.
pub struct Import {
    pub name: String,
    stage: Stage,
    /// Milliseconds the JSON parse took (a measurement for the hook; nothing depends on it).
    pub parse_ms: f64,
}

/// Where an import stands, for the status line and the hook.
#[derive(Clone, Debug, PartialEq)]
pub struct ImportProgress {
    pub name: String,
    /// What is being counted: "keys", "presets", "rejected entries".
    pub what: &'static str,
    pub done: usize,
    pub total: usize,
    /// Files waiting behind it.
    pub queued: usize,
}

impl ImportProgress {
    /// "Importing big.json… 4 200 of 10 000 presets".
    pub fn text(&self) -> String {
        let mut t = format!(
            "Importing {}… {} of {} {}",
            self.name,
            group(self.done),
            group(self.total),
            self.what
        );
        if self.queued > 0 {
            t.push_str(&format!(" ({} more file(s) waiting)", self.queued));
        }
        t
    }
}

/// `12345` as `12 345`.
fn group(n: usize) -> String {
    let digits = n.to_string();
    let mut out = String::new();
    for (i, c) in digits.chars().enumerate() {
        if i > 0 && (digits.len() - i).is_multiple_of(3) {
            out.push(' ');
        }
        out.push(c);
    }
    out
}

impl Import {
    fn progress(&self, queued: usize) -> ImportProgress {
        let (what, (done, total)) = match &self.stage {
            Stage::Keys(a) => ("keys", a.progress()),
            Stage::Presets(r) => ("presets", r.progress()),
            Stage::Fold { items, next, .. } => ("rejected entries", (*next, items.len())),
        };
        ImportProgress {
            name: self.name.clone(),
            what,
            done,
            total,
            queued,
        }
    }

    /// Works for up to `units`; the result once everything is done.
    fn step(&mut self, mut units: usize) -> Option<(Done, Vec<ParamError>, Folder)> {
        while units > 0 {
            match &mut self.stage {
                Stage::Keys(a) => {
                    let (done, total) = a.progress();
                    let n = units.min(total - done);
                    units -= n;
                    if a.step(n) {
                        let Stage::Keys(a) = std::mem::replace(&mut self.stage, empty()) else {
                            unreachable!()
                        };
                        let (scn, mut errs) = a.finish();
                        let scn = scn.repaired(&mut errs);
                        self.stage = fold(Done::Scenario(Box::new(scn)), errs);
                    }
                }
                Stage::Presets(r) => {
                    let (done, total) = r.progress();
                    let n = (units / PRESET_UNITS).max(1).min(total - done);
                    units = units.saturating_sub(n * PRESET_UNITS);
                    if r.step(n) {
                        let Stage::Presets(r) = std::mem::replace(&mut self.stage, empty()) else {
                            unreachable!()
                        };
                        let (saved, notes) = r.finish();
                        self.stage = fold(Done::Presets(saved.presets), notes);
                    }
                }
                Stage::Fold {
                    items,
                    folder,
                    next,
                    ..
                } => {
                    let n = units.min(items.len() - *next);
                    folder.fold(&items[*next..*next + n]);
                    *next += n;
                    units -= n;
                    if *next == items.len() {
                        let Stage::Fold {
                            result,
                            items,
                            folder,
                            ..
                        } = std::mem::replace(&mut self.stage, empty())
                        else {
                            unreachable!()
                        };
                        return Some((result, items, folder));
                    }
                }
            }
        }
        None
    }
}

/// A placeholder stage while one is moved out.
fn empty() -> Stage {
    fold(Done::Presets(Vec::new()), Vec::new())
}

fn fold(result: Done, items: Vec<ParamError>) -> Stage {
    Stage::Fold {
        result,
        items,
        folder: Folder::default(),
        next: 0,
    }
}

impl Session {
    /// A file's text arrived: taken up at the next frame, or queued behind the running
    /// import (refused when the queue is full).
    pub fn queue_import(&mut self, name: String, text: String, now: f64) {
        if self.queue.len() >= MAX_QUEUED {
            let why = format!(
                "{MAX_QUEUED} files are already waiting behind {}; not read (import it again when they are done)",
                self.importing.as_ref().map_or("the running import", |i| i.name.as_str())
            );
            self.refuse_import(&name, why, now);
            return;
        }
        self.queue.push_back((name, text));
    }

    fn refuse_import(&mut self, name: &str, why: String, now: f64) {
        self.notify(Source::Import, vec![ParamError::new(name, why.clone())]);
        self.set_status(format!("import of {name} failed: {why}"), true, now);
    }

    /// Checks the size and parses the text (once); the import, or `None` when it was refused.
    fn start_import(&mut self, name: String, text: &str, now: f64) -> Option<Import> {
        if text.len() > MAX_IMPORT_BYTES {
            let why = format!(
                "{} is larger than the {} limit; not read",
                human_bytes(text.len()),
                human_bytes(MAX_IMPORT_BYTES)
            );
            self.refuse_import(&name, why, now);
            return None;
        }
        let t0 = now_ms();
        let parsed = storage::parse_json(text);
        let parse_ms = now_ms() - t0;
        let stage = match parsed {
            Ok(v @ serde_json::Value::Object(_)) if storage::is_document(&v) => {
                match Reading::start(v) {
                    Ok(r) => Stage::Presets(r),
                    Err(why) => {
                        self.refuse_import(&name, format!("{why}; nothing imported"), now);
                        return None;
                    }
                }
            }
            Ok(v @ serde_json::Value::Object(_)) => {
                Stage::Keys(Applying::new(Scenario::paper(), &v))
            }
            Ok(_) => {
                let why = "not a JSON object of scenario keys or presets; nothing applied";
                self.refuse_import(&name, why.into(), now);
                return None;
            }
            Err(why) => {
                self.refuse_import(&name, format!("{why}; nothing applied"), now);
                return None;
            }
        };
        Some(Import {
            name,
            stage,
            parse_ms,
        })
    }

    /// One frame of importing: takes up the next queued file (its parse is this frame's work)
    /// or works on the running import for [`UNITS_PER_FRAME`]. Returns the load of an imported
    /// scenario, to go through the app's `apply`.
    pub fn import_frame(&mut self, now: f64) -> Option<Action> {
        self.import_units(UNITS_PER_FRAME, now)
    }

    /// [`Session::import_frame`] with a budget of `units`.
    pub fn import_units(&mut self, units: usize, now: f64) -> Option<Action> {
        let Some(mut job) = self.importing.take() else {
            let (name, text) = self.queue.pop_front()?;
            self.importing = self.start_import(name, &text, now);
            if let Some(job) = &self.importing {
                self.last_parse_ms = Some(job.parse_ms);
                let p = job.progress(self.queue.len());
                self.set_status(p.text(), false, now);
            }
            return None;
        };
        match job.step(units) {
            None => {
                let p = job.progress(self.queue.len());
                self.set_status(p.text(), false, now);
                self.importing = Some(job);
                None
            }
            Some((result, items, folder)) => {
                self.finish_import(&job.name, result, items, folder, now)
            }
        }
    }

    fn finish_import(
        &mut self,
        name: &str,
        result: Done,
        items: Vec<ParamError>,
        folder: Folder,
        now: f64,
    ) -> Option<Action> {
        match result {
            Done::Scenario(scenario) => {
                self.banner.notify_folded(Source::Import, items, folder);
                self.set_status(format!("loaded {name}"), false, now);
                Some(Action::Load {
                    scenario: *scenario,
                    why: Why::File,
                })
            }
            Done::Presets(presets) => {
                let n = presets.len();
                match self.store.add_presets(presets) {
                    Ok(_) => {
                        self.banner.notify_folded(Source::Import, items, folder);
                        self.set_status(format!("imported {n} preset(s) from {name}"), false, now);
                    }
                    Err(e) => {
                        self.refuse_import(name, format!("{n} preset(s) not imported: {e}"), now)
                    }
                }
                None
            }
        }
    }

    /// Where the running import stands (`None` when none runs).
    pub fn import_progress(&self) -> Option<ImportProgress> {
        self.importing
            .as_ref()
            .map(|j| j.progress(self.queue.len()))
    }

    /// The edited scenario was replaced by something other than an imported file (an edit, a
    /// preset, a link): a running scenario import is cancelled, with a message, so that it
    /// does not overwrite it. A presets import goes on.
    pub fn scenario_replaced(&mut self, why: Why) {
        if why == Why::File {
            return;
        }
        let is_scenario = match self.importing.as_ref().map(|j| &j.stage) {
            Some(Stage::Keys(_)) => true,
            Some(Stage::Fold { result, .. }) => matches!(result, Done::Scenario(_)),
            _ => false,
        };
        if is_scenario {
            let name = self.importing.take().map(|j| j.name).unwrap_or_default();
            let why = "cancelled: the scenario was changed while the file was being read; \
                       nothing of it applied (import it again to load it)";
            self.notify(Source::Import, vec![ParamError::new(name.as_str(), why)]);
            self.set_status(format!("import of {name} {why}"), true, self.now);
        }
    }

    /// A file's text imported at once (the slices of [`Session::import_frame`] run to the end in
    /// one call): the scenario to load, if it is one. Tests, and the reference the sliced
    /// import is checked against.
    pub fn import_text(&mut self, name: &str, text: &str, now: f64) -> Option<Scenario> {
        let mut job = self.start_import(name.to_string(), text, now)?;
        let (result, items, folder) = job.step(usize::MAX)?;
        match self.finish_import(name, result, items, folder, now) {
            Some(Action::Load { scenario, .. }) => Some(scenario),
            _ => None,
        }
    }
}
