//! The session, without UI: the address bar and the saved work follow the running scenario;
//! the banner; files that arrive (picker, drop) and the screenshot being waited for; the
//! status line and the export counters. The app calls it at three points of a frame:
//! [`Session::input`] (before the panels: the address bar changed under the app, files,
//! the screenshot), [`Session::apply`] (the actions that are its business) and
//! [`Session::follow`] (after the runs took the new scenario: history and saved work, in the
//! same frame). Times are the frame time the app is given (ms), never a clock read here.

pub mod banner;
mod exports;
mod import;
mod input;

pub use import::{ImportProgress, MAX_QUEUED, PARSE_BYTES, PRESET_UNITS, UNITS_PER_FRAME};

use crate::action::{Action, Why};
use crate::platform::{self, CopyResult, FilePicker, Inbox};
use crate::png;
use crate::runs::Runs;
use crate::share::{self, Change, FragmentSync, Nav};
use crate::storage::{Backend, SaveError, Store, UserPreset};
use crate::view_link::{self, ViewState};
use banner::{Banner, Source};
use import::Import;
use smclab_core::params::ParamError;
use smclab_core::{presets, Scenario};
use std::collections::VecDeque;
use std::sync::{Arc, Mutex};

/// How long the "copied" confirmation stays, and twice that the status line (ms).
pub const CONFIRM_MS: f64 = 4000.0;
/// How long a screenshot is waited for (ms).
const SHOT_TIMEOUT_MS: f64 = 10_000.0;

/// The copy-link state.
pub struct Copy {
    pub link: String,
    /// When the copy was asked for (ms, frame time).
    pub at: f64,
    pub result: CopyResult,
}

impl Copy {
    /// `None` while the browser decides, then the outcome.
    pub fn outcome(&self) -> Option<Result<(), String>> {
        self.result.lock().ok().and_then(|r| r.clone())
    }
}

/// A status line (exports, imports).
#[derive(Clone, Debug)]
pub struct Status {
    pub text: String,
    /// When it was set (ms, frame time).
    pub at: f64,
    pub error: bool,
}

/// What applying an action asks of the app.
#[derive(Default)]
pub struct Outcome {
    /// A scenario to load, and why.
    pub load: Option<(Scenario, Why)>,
    /// Open the presets window (natively, where the file picker is its path field).
    pub open_presets: bool,
    /// A preset was saved (the window clears its name field).
    pub saved: bool,
}

type Shot = Arc<Mutex<Option<Arc<egui::ColorImage>>>>;

pub struct Session {
    sync: FragmentSync,
    /// The running scenario last seen (the fragment and the saved work follow it).
    seen: Option<Scenario>,
    /// The view last seen (`view_link`; the fragment follows it) and a link's view to apply.
    seen_view: String,
    view_in: Option<ViewState>,
    pub store: Store,
    save_due: Option<f64>,
    pub banner: Banner,
    pub copy: Option<Copy>,
    inbox: Inbox,
    picker: FilePicker,
    shot: Shot,
    /// A screenshot was requested (when, ms): it arrives a frame or two later.
    /// A PNG export waiting for its screenshot: when it was asked, the part (CSS pixels of
    /// the page; `None`: the whole window) and the file's name.
    shot_pending: Option<(f64, Option<[f32; 4]>, &'static str)>,
    pub status: Option<Status>,
    pub exports: u32,
    pub last_export: Option<String>,
    listening: bool,
    /// Whether the address bar is driven (false in native tests without a browser).
    browser: bool,
    /// The import being worked through a slice per frame, and the files waiting behind it.
    importing: Option<Import>,
    queue: VecDeque<(String, String)>,
    /// How long the last import's JSON parse took (ms; a measurement for the hook).
    pub last_parse_ms: Option<f64>,
    /// The frame time last seen (ms).
    now: f64,
}

impl Default for Session {
    /// No storage (memory) and no link: what tests and `TunerApp::with_scenario` use.
    fn default() -> Self {
        Session::with_store(Store::memory(), "")
    }
}

impl Session {
    fn with_store(store: Store, fragment: &str) -> Session {
        Session {
            sync: FragmentSync::new(fragment),
            seen: None,
            seen_view: String::new(),
            view_in: None,
            store,
            save_due: None,
            banner: Banner::default(),
            copy: None,
            inbox: Arc::default(),
            picker: FilePicker::default(),
            shot: Arc::default(),
            shot_pending: None,
            status: None,
            exports: 0,
            last_export: None,
            listening: false,
            browser: platform::IS_WEB,
            importing: None,
            queue: VecDeque::new(),
            last_parse_ms: None,
            now: 0.0,
        }
    }

    /// Loads the saved work and picks the first scenario and view: a link in the address bar
    /// wins over the stored last scenario and its view, which win over the paper's. Rejections
    /// go to the banner.
    pub fn startup(backend: Box<dyn Backend>, fragment: &str) -> (Session, Scenario) {
        let (store, mut notes) = Store::open(backend);
        let mut s = Session::with_store(store, fragment);
        let scenario =
            if !fragment.trim().is_empty() {
                let (scenario, rejected, view) = view_link::decode_link(fragment);
                s.notify(Source::Link, rejected);
                s.view_in = Some(view);
                scenario
            } else {
                match &s.store.saved().last {
                    Some(last) => {
                        // The saved view is read as a link's (same keys, same rejections).
                        let view = &s.store.saved().view;
                        if !view.is_empty() {
                            let frag = view_link::fragment(last, view);
                            let (_, rejected, view) = view_link::decode_link(&frag);
                            notes.extend(rejected.into_iter().map(|e| {
                                ParamError::new(format!("saved view: {}", e.key), e.message)
                            }));
                            s.view_in = Some(view);
                        }
                        last.clone()
                    }
                    None => Scenario::paper(),
                }
            };
        s.notify(Source::SavedWork, notes);
        (s, scenario)
    }

    /// The session of this platform: its storage and the address bar's link.
    pub fn for_platform() -> (Session, Scenario) {
        Session::startup(platform::default_backend(), &platform::read_fragment())
    }

    /// A view to show from the next frame, after any scenario loaded in it (a link's view; a
    /// lesson step's).
    pub fn show_view(&mut self, view: ViewState) {
        self.view_in = Some(view);
    }

    /// The fragment the address bar holds (without `#`) and the history writes so far
    /// (pushes, replaces).
    pub fn fragment(&self) -> &str {
        self.sync.shown()
    }
    pub fn history_counts(&self) -> (u32, u32) {
        (self.sync.pushes, self.sync.replaces)
    }
    /// A fragment write is waiting for the debounce.
    pub fn fragment_pending(&self) -> bool {
        self.sync.is_pending()
    }
    /// Where saved work goes.
    pub fn storage(&self) -> String {
        self.store.describe()
    }
    /// The user's presets.
    pub fn presets(&self) -> &[UserPreset] {
        &self.store.saved().presets
    }
    /// A screenshot is being waited for.
    pub fn shot_pending(&self) -> bool {
        self.shot_pending.is_some()
    }

    /// Natively, drive a pretend address bar (tests).
    pub fn set_browser(&mut self, on: bool) {
        self.browser = on;
    }

    /// Replaces the banner's lines from `source` (removed when `items` is empty).
    pub fn notify(&mut self, source: Source, items: Vec<ParamError>) {
        self.banner.notify(source, items);
    }

    pub fn set_status(&mut self, text: impl Into<String>, error: bool, now: f64) {
        let text = text.into();
        log::info!("{text}");
        self.status = Some(Status {
            text,
            at: now,
            error,
        });
    }

    /// Writes the running scenario with the saved presets (the debounced save).
    fn save_now(&mut self, last: &Scenario) {
        self.save_due = None;
        match self.store.save_last(last, &self.seen_view) {
            // While unreadable data is held, the banner already says why nothing is saved.
            Ok(()) | Err(SaveError::Held) => self.notify(Source::Saving, Vec::new()),
            Err(e) => self.notify(
                Source::Saving,
                vec![ParamError::new("saved work", e.to_string())],
            ),
        }
    }

    /// Reports the outcome of a change to the user's presets.
    fn report(&mut self, r: Result<String, SaveError>, now: f64) {
        match r {
            Ok(msg) => {
                self.notify(Source::Saving, Vec::new());
                self.set_status(msg, false, now);
            }
            Err(e) => {
                self.set_status(format!("not saved: {e}"), true, now);
                self.notify(
                    Source::Saving,
                    vec![ParamError::new("saved work", e.to_string())],
                );
            }
        }
    }

    fn write(&mut self, navs: Vec<Nav>) {
        for nav in navs {
            if self.browser {
                platform::write_history(&nav);
                if platform::IS_WEB {
                    let back = platform::read_fragment();
                    self.sync.normalised(&back);
                }
            }
        }
    }

    /// After the runs took the frame's scenario: the fragment and the saved work follow the
    /// running scenario and the view (`view.encode()`), `why` saying how the history records a
    /// change of the scenario; a change of the view alone replaces the entry, debounced.
    pub fn follow(
        &mut self,
        ctx: &egui::Context,
        running: &Scenario,
        view: &str,
        why: Why,
        now: f64,
    ) {
        if self.seen.as_ref() == Some(running) && self.seen_view != view {
            self.seen_view = view.to_string();
            let frag = view_link::fragment(running, view);
            let navs = self.sync.change(&frag, now, Change::Edit);
            self.write(navs);
            // The saved work keeps the view too (debounced as an edit).
            self.save_due.get_or_insert(now + share::DEBOUNCE_MS);
        }
        if self.seen.as_ref() != Some(running) {
            self.seen_view = view.to_string();
            let preset_changed = self
                .seen
                .as_ref()
                .is_some_and(|s| s.preset != running.preset);
            let kind = match why {
                // The first scenario (a link, the saved one): the address bar shows its
                // canonical form at once.
                _ if self.seen.is_none() => Change::Immediate,
                Why::Edit if preset_changed => Change::Deliberate,
                Why::Edit => Change::Edit,
                Why::Link | Why::Undo => Change::Immediate,
                _ => Change::Deliberate,
            };
            let frag = view_link::fragment(running, view);
            let navs = self.sync.change(&frag, now, kind);
            self.write(navs);
            self.seen = Some(running.clone());
            self.save_due = Some(if kind == Change::Edit {
                now + share::DEBOUNCE_MS
            } else {
                now
            });
        }
        let navs = self.sync.tick(now);
        self.write(navs);
        if self.save_due.is_some_and(|t| now >= t) {
            self.save_now(running);
        }
        if self.sync.is_pending() || self.save_due.is_some() {
            ctx.request_repaint_after(std::time::Duration::from_millis(100));
        }
        if self
            .copy
            .as_ref()
            .is_some_and(|c| c.outcome() == Some(Ok(())))
        {
            // The confirmation goes away after a while, also in an idle app.
            ctx.request_repaint_after(std::time::Duration::from_millis(250));
        }
    }

    /// Applies an action that is the session's business (the others are ignored).
    pub fn apply(&mut self, action: Action, runs: &Runs, ctx: &egui::Context, now: f64) -> Outcome {
        let mut out = Outcome::default();
        self.now = now;
        match action {
            Action::Import { name, text } => match text {
                Ok(text) => self.queue_import(name, text, now),
                Err(e) => self.notify(
                    Source::Import,
                    vec![ParamError::new(name, format!("could not be read: {e}"))],
                ),
            },
            Action::LoadSaved(i) => {
                if let Some(p) = self.store.saved().presets.get(i) {
                    let scn = p.scenario.clone();
                    let msg = format!("loaded preset '{}'", p.name);
                    self.set_status(msg, false, now);
                    out.load = Some((scn, Why::SavedPreset));
                }
            }
            Action::SavePreset { name } => {
                let p = UserPreset {
                    name,
                    scenario: runs.scenario.clone(),
                };
                let r = self.store.add_presets(vec![p]);
                out.saved = r.is_ok();
                self.report(r.map(|n| format!("saved preset '{}'", n.join(""))), now);
            }
            Action::RenamePreset { index, name } if !name.trim().is_empty() => {
                let r = self.store.rename(index, &name);
                self.report(r.map(|n| format!("renamed to '{n}'")), now);
            }
            Action::DeletePreset(i) => match self.store.delete(i) {
                Ok(Some(p)) => self.report(Ok(format!("deleted preset '{}'", p.name)), now),
                Ok(None) => {}
                Err(e) => self.report(Err(e), now),
            },
            Action::Export(format) => self.export_as(format, runs, ctx, now),
            Action::PickFile => match self.picker.open(ctx, &self.inbox) {
                Ok(true) => {}
                Ok(false) => {
                    out.open_presets = true;
                    self.set_status(
                        "type the file's path under \"Import from path\" (or drop the file on the window)",
                        false,
                        now,
                    );
                }
                Err(e) => self.set_status(e, true, now),
            },
            Action::CopyLink => {
                let link = self.link(&runs.scenario);
                let result: CopyResult = Arc::default();
                platform::copy_to_clipboard(ctx, &link, result.clone());
                self.copy = Some(Copy {
                    link,
                    at: now,
                    result,
                });
            }
            Action::CloseCopy => self.copy = None,
            Action::DismissBanner => self.banner.clear(),
            _ => {}
        }
        out
    }

    /// The share link of the running scenario with the view last seen.
    pub fn link(&self, running: &Scenario) -> String {
        view_link::link(&platform::page_url(), running, &self.seen_view)
    }

    /// The running scenario's preset title and description (empty for an unknown preset).
    pub fn preset_text(running: &Scenario) -> (String, String) {
        presets::get(&running.preset)
            .map(|p| (p.title.clone(), p.description.clone()))
            .unwrap_or_default()
    }
}

#[cfg(test)]
mod tests;
