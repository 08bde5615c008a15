//! The stages a file goes through (see the module above): each works for the units it is
//! given and hands on to the next; the last one's result takes effect in `Session`.

use super::progress::ImportProgress;
use super::{PARSE_BYTES, PRESET_UNITS};
use crate::platform::now_ms;
use crate::session::banner::Folder;
use crate::storage::{self, document, Namer, NamesAt, Reading, Store, UserPreset};
use smclab_core::json::Parsing;
use smclab_core::load::Applying;
use smclab_core::params::ParamError;
use smclab_core::Scenario;

/// What a file is being turned into.
pub(super) enum Stage {
    /// Its text being parsed.
    Parse(Box<Parsing>),
    /// A scenario file's keys being applied.
    Keys(Applying),
    /// A presets document's presets being read.
    Presets(Reading),
    /// The presets read being named (unique against the saved ones and each other) and
    /// written in their stored form (`document::compact_text`), after the saved presets' own
    /// stored texts are derived if the store does not keep them yet: what the store would
    /// otherwise do for all of them in the last frame.
    Compact {
        presets: Vec<UserPreset>,
        texts: Vec<String>,
        notes: Vec<ParamError>,
        namer: Namer,
        at: NamesAt,
    },
    /// The rejections being folded into banner lines; then the result takes effect.
    Fold {
        result: Done,
        items: Vec<ParamError>,
        folder: Folder,
        next: usize,
    },
}

/// What a finished import does.
pub(super) enum Done {
    Scenario(Box<Scenario>),
    /// The presets, named against the saved ones at `NamesAt`, and their stored texts.
    Presets(Vec<UserPreset>, Vec<String>, NamesAt),
}

/// An import in progress.
pub struct Import {
    pub name: String,
    pub(super) stage: Stage,
    /// Milliseconds the JSON parse took over its slices (a measurement for the hook; nothing
    /// depends on it).
    pub parse_ms: f64,
    /// The edited scenario was changed while the text was parsed: a scenario file is cancelled
    /// when the parse ends.
    pub(super) scenario_changed: bool,
}

/// Where a step of an import left it.
pub(super) enum Outcome {
    Working,
    Done(Done, Vec<ParamError>, Folder),
    /// Nothing imported, for this reason.
    Refused(String),
    /// A scenario file whose parse ended after the edited scenario changed.
    Cancelled,
}

impl Import {
    pub(super) fn progress(&self, queued: usize) -> ImportProgress {
        let (what, (done, total)) = match &self.stage {
            Stage::Parse(p) => ("bytes read", p.progress()),
            Stage::Keys(a) => ("keys", a.progress()),
            Stage::Presets(r) => ("presets", r.progress()),
            Stage::Compact { presets, texts, .. } => {
                ("presets stored", (texts.len(), presets.len()))
            }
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
    pub(super) fn step(&mut self, mut units: usize, store: &mut Store) -> Outcome {
        while units > 0 {
            match &mut self.stage {
                Stage::Parse(p) => {
                    let (before, _) = p.progress();
                    let t0 = now_ms();
                    let parsed = p.step(units.saturating_mul(PARSE_BYTES));
                    self.parse_ms += now_ms() - t0;
                    let read = p.progress().0 - before;
                    units = units.saturating_sub(read.div_ceil(PARSE_BYTES).max(1));
                    if let Some(parsed) = parsed {
                        match stage_of(parsed.map_err(storage::json_message)) {
                            Ok(Stage::Keys(_)) if self.scenario_changed => {
                                return Outcome::Cancelled
                            }
                            Ok(stage) => self.stage = stage,
                            Err(why) => return Outcome::Refused(why),
                        }
                    }
                }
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
                        let (namer, at) = store.namer();
                        self.stage = Stage::Compact {
                            texts: Vec::with_capacity(saved.presets.len()),
                            presets: saved.presets,
                            notes,
                            namer,
                            at,
                        };
                    }
                }
                Stage::Compact {
                    presets,
                    texts,
                    namer,
                    ..
                } => {
                    let slice = (units / PRESET_UNITS).max(1);
                    let missing = store.keep_compact(0);
                    if missing > 0 {
                        let n = slice.min(missing);
                        units = units.saturating_sub(n * PRESET_UNITS);
                        store.keep_compact(n);
                        continue;
                    }
                    let done = texts.len();
                    let n = slice.min(presets.len() - done);
                    units = units.saturating_sub(n * PRESET_UNITS);
                    for p in &mut presets[done..done + n] {
                        p.name = namer.claim(&p.name);
                        texts.push(document::compact_text(&p.scenario));
                    }
                    if texts.len() == presets.len() {
                        let Stage::Compact {
                            presets,
                            texts,
                            notes,
                            at,
                            ..
                        } = std::mem::replace(&mut self.stage, empty())
                        else {
                            unreachable!()
                        };
                        self.stage = fold(Done::Presets(presets, texts, at), notes);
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
                        return Outcome::Done(result, items, folder);
                    }
                }
            }
        }
        Outcome::Working
    }
}

/// Why a scenario import was cancelled.
pub(super) const CANCELLED: &str =
    "cancelled: the scenario was changed while the file was being read; \
                         nothing of it applied (import it again to load it)";

/// What a parsed file becomes: its presets read, or its keys applied; or why it is refused.
fn stage_of(parsed: Result<serde_json::Value, String>) -> Result<Stage, String> {
    match parsed {
        Ok(v @ serde_json::Value::Object(_)) if storage::is_document(&v) => Reading::start(v)
            .map(Stage::Presets)
            .map_err(|why| format!("{why}; nothing imported")),
        Ok(v @ serde_json::Value::Object(_)) => {
            Ok(Stage::Keys(Applying::from_value(Scenario::paper(), v)))
        }
        Ok(_) => Err("not a JSON object of scenario keys or presets; nothing applied".into()),
        Err(why) => Err(format!("{why}; nothing applied")),
    }
}

/// A placeholder stage while one is moved out.
fn empty() -> Stage {
    fold(
        Done::Presets(Vec::new(), Vec::new(), NamesAt::default()),
        Vec::new(),
    )
}

fn fold(result: Done, items: Vec<ParamError>) -> Stage {
    Stage::Fold {
        result,
        items,
        folder: Folder::default(),
        next: 0,
    }
}
