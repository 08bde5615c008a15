//! Importing a file: a scenario (loaded through the app's one `apply`, as `Why::File`) or a
//! presets / saved-work document (its presets added to the user's, names made unique, all or
//! none). Anything unusable goes to the banner.
//!
//! A file is worked through a slice per frame, so that no frame does more than
//! [`UNITS_PER_FRAME`] units of work whatever the file holds (2 MB of text, 150 000 keys,
//! 10 000 presets): its text is parsed ([`Parsing`], [`PARSE_BYTES`] bytes a unit), then a
//! scenario's keys are applied ([`Applying`]) or a document's presets read ([`Reading`]) and
//! written out in their stored form, then the rejections folded into the banner's lines
//! ([`Folder`]); the status line shows the progress. Only the last slice has an
//! effect: the scenario is loaded, or the presets are committed to the store in one
//! all-or-nothing write, and the banner lines appear. The budget counts work, not time: no
//! clock is read to decide anything, so native tests see exactly the slices the browser does.
//!
//! While an import runs:
//! - a file that arrives waits in a queue (at most [`MAX_QUEUED`]; more are refused with a
//!   message) and is taken up when the running one ends;
//! - a change of the edited scenario from anything else (an edit, a preset, a link) cancels a
//!   *scenario* import, with a message: the file would otherwise overwrite what the user just
//!   did (a change while the text is still parsed cancels it once the parse shows a scenario
//!   file). A presets import is not affected (it does not touch the scenario; its presets are
//!   added to the user's presets as they are when it ends).

mod progress;
mod stages;

pub use progress::ImportProgress;
pub(super) use stages::Import;

use super::banner::{Folder, Source};
use super::Session;
use crate::action::{Action, Why};
use crate::format::human_bytes;
use crate::platform::MAX_IMPORT_BYTES;
use smclab_core::json::Parsing;
use smclab_core::params::ParamError;
use smclab_core::Scenario;
use stages::{Done, Outcome, Stage, CANCELLED};

/// Work allowed per frame. One unit is a key applied or a banner line folded; a preset read
/// costs [`PRESET_UNITS`]. Measured in headless Chromium on this project's machine kind
/// (docs/benchmarks.md): 16 000 units took 11–41 ms, with one frame of 104 ms on a loaded
/// machine; half that leaves the ~100 ms asked of every frame a margin for the load.
pub const UNITS_PER_FRAME: usize = 8_000;
/// Units of one preset read (its scenario built and repaired).
pub const PRESET_UNITS: usize = 16;
/// Bytes of text parsed for one unit (`json::Parsing`: 8 000 units parse 256 kB; a 1.7 MB
/// file took 45–97 ms to parse in one frame, docs/benchmarks.md).
pub const PARSE_BYTES: usize = 32;
/// Files that may wait behind a running import.
pub const MAX_QUEUED: usize = 4;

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

    /// Checks the size; the import (its text to be parsed), or `None` when it was refused.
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
        Some(Import {
            name,
            stage: Stage::Parse(Box::new(Parsing::new(text))),
            parse_ms: 0.0,
            scenario_changed: false,
        })
    }

    /// One frame of importing: takes up the next queued file, or works on the running import
    /// for [`UNITS_PER_FRAME`]. Returns the load of an imported scenario, to go through the
    /// app's `apply`.
    pub fn import_frame(&mut self, now: f64) -> Option<Action> {
        self.import_units(UNITS_PER_FRAME, now)
    }

    /// [`Session::import_frame`] with a budget of `units`.
    pub fn import_units(&mut self, units: usize, now: f64) -> Option<Action> {
        let mut job = match self.importing.take() {
            Some(job) => job,
            None => {
                let (name, text) = self.queue.pop_front()?;
                self.start_import(name, &text, now)?
            }
        };
        let outcome = job.step(units, &mut self.store);
        self.last_parse_ms = Some(job.parse_ms);
        match outcome {
            Outcome::Working => {
                let p = job.progress(self.queue.len());
                self.set_status(p.text(), false, now);
                self.importing = Some(job);
                None
            }
            Outcome::Done(result, items, folder) => {
                self.finish_import(&job.name, result, items, folder, now)
            }
            Outcome::Refused(why) => {
                self.refuse_import(&job.name, why, now);
                None
            }
            Outcome::Cancelled => {
                self.cancel_import(&job.name, now);
                None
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
            Done::Presets(presets, texts, at) => {
                let n = presets.len();
                match self.store.append(presets, texts, at) {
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
        let is_scenario = match self.importing.as_mut() {
            Some(Import {
                stage: Stage::Parse(_),
                scenario_changed,
                ..
            }) => {
                *scenario_changed = true;
                false
            }
            Some(Import {
                stage: Stage::Keys(_),
                ..
            }) => true,
            Some(Import {
                stage: Stage::Fold { result, .. },
                ..
            }) => matches!(result, Done::Scenario(_)),
            _ => false,
        };
        if is_scenario {
            let name = self.importing.take().map(|j| j.name).unwrap_or_default();
            self.cancel_import(&name, self.now);
        }
    }

    fn cancel_import(&mut self, name: &str, now: f64) {
        self.notify(Source::Import, vec![ParamError::new(name, CANCELLED)]);
        self.set_status(format!("import of {name} {CANCELLED}"), true, now);
    }

    /// A file's text imported at once (the slices of [`Session::import_frame`] run to the end in
    /// one call): the scenario to load, if it is one. Tests, and the reference the sliced
    /// import is checked against.
    pub fn import_text(&mut self, name: &str, text: &str, now: f64) -> Option<Scenario> {
        let mut job = self.start_import(name.to_string(), text, now)?;
        let action = match job.step(usize::MAX, &mut self.store) {
            Outcome::Done(result, items, folder) => {
                self.finish_import(name, result, items, folder, now)
            }
            Outcome::Refused(why) => {
                self.refuse_import(name, why, now);
                None
            }
            Outcome::Cancelled | Outcome::Working => None,
        };
        match action {
            Some(Action::Load { scenario, .. }) => Some(scenario),
            _ => None,
        }
    }
}
