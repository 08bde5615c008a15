//! Share links, presets, saved work, import and export, and the banner that reports what a
//! link, a file or the saved data could not carry. One [`Work`] lives in the app; it is called
//! once per frame before the panels ([`Work::frame`]) and draws a tool strip under the top bar,
//! the banner, and the "Presets and files" window.
//!
//! Order of things in a frame: (1) the running scenario of the previous frame is compared with
//! the last one seen → the fragment and the saved work follow it
//! ([`crate::share::FragmentSync`]), with the kind of change recorded by whatever caused it;
//! (2) the address bar changed under the app (back/forward, a typed link) → decode and apply;
//! (3) files that arrived (picker, drag-and-drop) and a finished screenshot are handled;
//! (4) the UI.

use crate::clock::now_ms;
use crate::gains::drawable;
use crate::hook::Hook;
use crate::runs::Runs;
use crate::share::{self, Change, CopyResult, FragmentSync, Nav};
use crate::storage::{self, Backend, SaveError, Saved, Store, UserPreset};
use crate::{export, png};
use egui::{Color32, RichText, Ui};
use serde::Serialize;
use smclab_core::params::ParamError;
use smclab_core::{presets, Scenario};
use std::collections::HashMap;
use std::sync::{Arc, Mutex};

/// Largest file imported (bytes).
pub const MAX_IMPORT_BYTES: usize = 2 * 1024 * 1024;
/// How long the "copied" confirmation and status lines stay (ms).
const CONFIRM_MS: f64 = 4000.0;
/// Lines of the banner drawn (the rest: "… and N more", and the whole list as a download).
pub const BANNER_LINES: usize = 12;
/// Banner entries listed in the test hook (its `banner_total` counts them all).
pub const HOOK_BANNER_ITEMS: usize = 200;

/// What the test hook shows of this module (flattened into `window.__smclab`).
#[derive(Clone, Debug, Default, Serialize)]
pub struct WorkHook {
    /// The fragment in the address bar (without `#`), as the app last wrote or read it.
    pub fragment: String,
    /// A fragment write is waiting for the debounce.
    pub fragment_pending: bool,
    /// The share link of the running scenario.
    pub link: String,
    /// History entries pushed and replaced by the app since the page loaded.
    pub history_pushes: u32,
    pub history_replaces: u32,
    /// The banner's entries (`key: reason`, the first [`HOOK_BANNER_ITEMS`]), empty when no
    /// banner is shown, how many there are in all, and its sources (`link`, `import`,
    /// `saved work`, `saving`).
    pub banner: Vec<String>,
    pub banner_total: usize,
    pub banner_sources: Vec<String>,
    /// Saved data found at start-up could not be read nor backed up: it is held (not
    /// overwritten) until downloaded from the banner.
    pub saved_held: bool,
    /// The running scenario's preset and its title.
    pub preset: String,
    pub preset_title: String,
    /// Names of the user's saved presets.
    pub saved_presets: Vec<String>,
    /// Copy-link state: `copied`, `copying`, or `fallback: <reason>` (the link is then shown in
    /// a selectable field); null when nothing is shown.
    pub copy_link: Option<String>,
    /// The last status line (exports, imports), and the number of files exported.
    pub status: Option<String>,
    pub exports: u32,
    pub last_export: Option<String>,
    /// Whether the presets window is open.
    pub presets_open: bool,
    /// Where saved work goes (`localStorage`, a directory, or memory).
    pub storage: String,
    /// The size of the wasm memory (bytes; 0 natively): what any input may grow it to is
    /// bounded, and the browser tests check it.
    pub memory_bytes: u64,
}

/// A group of lines in the banner.
#[derive(Clone, Debug, PartialEq)]
pub struct Notice {
    /// `link`, `import`, `saved work`, `saving`.
    pub source: String,
    /// Heading, e.g. "This link: 2 entries were rejected, the rest applies".
    pub title: String,
    pub items: Vec<ParamError>,
    /// `items` as lines with repeats folded into a count (computed once, not per frame).
    pub lines: Vec<(String, usize)>,
}

struct CopyState {
    link: String,
    at: f64,
    result: CopyResult,
}

type Inbox = Arc<Mutex<Vec<(String, Result<String, String>)>>>;

pub struct Work {
    sync: FragmentSync,
    /// The running scenario last seen (the fragment and the saved work follow it).
    seen: Option<Scenario>,
    /// How the next change of the running scenario reaches the history.
    next_change: Change,
    pub store: Store,
    save_due: Option<f64>,
    pub banner: Vec<Notice>,
    pub show_panel: bool,
    renaming: Option<(usize, String)>,
    new_name: String,
    copy: Option<CopyState>,
    inbox: Inbox,
    shot: Arc<Mutex<Option<Arc<egui::ColorImage>>>>,
    /// A screenshot was requested (when, ms): it arrives a frame or two later.
    shot_pending: Option<f64>,
    status: Option<(String, f64, bool)>,
    exports: u32,
    last_export: Option<String>,
    #[cfg_attr(target_arch = "wasm32", allow(dead_code))]
    import_path: String,
    listening: bool,
    /// Whether the address bar is driven (false in native tests without a browser).
    browser: bool,
    #[cfg(target_arch = "wasm32")]
    file_input: Option<web_sys::HtmlInputElement>,
}

impl Default for Work {
    /// No storage (memory) and no link: what tests and `TunerApp::with_scenario` use.
    fn default() -> Self {
        Work::with_store(Store::memory(), "")
    }
}

impl Work {
    fn with_store(store: Store, fragment: &str) -> Work {
        Work {
            sync: FragmentSync::new(fragment),
            seen: None,
            next_change: Change::Immediate,
            store,
            save_due: None,
            banner: Vec::new(),
            show_panel: false,
            renaming: None,
            new_name: String::new(),
            copy: None,
            inbox: Arc::default(),
            shot: Arc::default(),
            shot_pending: None,
            status: None,
            exports: 0,
            last_export: None,
            import_path: String::new(),
            listening: false,
            browser: cfg!(target_arch = "wasm32"),
            #[cfg(target_arch = "wasm32")]
            file_input: None,
        }
    }

    /// Loads the saved work and picks the first scenario: a link in the address bar wins over
    /// the stored last scenario, which wins over the paper's. Rejections go to the banner.
    pub fn startup(store: Box<dyn Backend>, fragment: &str) -> (Work, Scenario) {
        let (store, notes) = Store::open(store);
        let mut w = Work::with_store(store, fragment);
        let scenario = if !fragment.trim().is_empty() {
            let d = smclab_core::share::decode(fragment);
            w.notify("link", d.rejected);
            d.scenario
        } else {
            w.store.saved().last.clone().unwrap_or_else(Scenario::paper)
        };
        w.notify("saved work", notes);
        (w, scenario)
    }

    /// The fragment the address bar holds (without `#`) and the history writes so far
    /// (pushes, replaces).
    pub fn fragment(&self) -> &str {
        self.sync.shown()
    }
    pub fn history_counts(&self) -> (u32, u32) {
        (self.sync.pushes, self.sync.replaces)
    }

    /// Natively, drive a pretend address bar (tests).
    pub fn set_browser(&mut self, on: bool) {
        self.browser = on;
    }

    /// Replaces the banner's lines from `source` (removed when `items` is empty).
    pub fn notify(&mut self, source: &str, items: Vec<ParamError>) {
        self.banner.retain(|n| n.source != source);
        if items.is_empty() {
            return;
        }
        let n = items.len();
        let title = match source {
            "link" => format!(
                "This link: {n} entr{} could not be used and {} skipped; the rest applies.",
                if n == 1 { "y" } else { "ies" },
                if n == 1 { "was" } else { "were" }
            ),
            "import" => format!(
                "Imported file: {n} entr{} could not be used; the rest applies.",
                if n == 1 { "y" } else { "ies" }
            ),
            "saving" => "Your work was not saved:".to_string(),
            _ => "Saved work:".to_string(),
        };
        let lines = dedup_lines(&items);
        self.banner.push(Notice {
            source: source.to_string(),
            title,
            items,
            lines,
        });
    }

    fn set_status(&mut self, msg: impl Into<String>, error: bool) {
        let msg = msg.into();
        log::info!("{msg}");
        self.status = Some((msg, now_ms(), error));
    }

    /// Applies a scenario chosen deliberately (a preset, a file): one history entry.
    fn choose(&mut self, edit: &mut Scenario, scn: Scenario) {
        *edit = scn;
        self.next_change = Change::Deliberate;
    }

    /// A file's text: a scenario (applied) or a presets/saved-work document (presets added, all
    /// or none). Returns true when `edit` was replaced.
    pub fn import_text(&mut self, name: &str, text: &str, edit: &mut Scenario) -> bool {
        let refuse = |w: &mut Work, why: String| {
            w.notify("import", vec![ParamError::new(name, why.clone())]);
            w.set_status(format!("import of {name} failed: {why}"), true);
            false
        };
        if text.len() > MAX_IMPORT_BYTES {
            let why = format!(
                "{} is larger than the {} limit; not read",
                export::human_bytes(text.len()),
                export::human_bytes(MAX_IMPORT_BYTES)
            );
            return refuse(self, why);
        }
        let text = text.strip_prefix('\u{feff}').unwrap_or(text);
        let value: serde_json::Value = match serde_json::from_str(text) {
            Ok(v @ serde_json::Value::Object(_)) => v,
            Ok(_) => {
                return refuse(
                    self,
                    "not a JSON object of scenario keys or presets; nothing applied".into(),
                )
            }
            Err(e) => return refuse(self, format!("not valid JSON ({e}); nothing applied")),
        };
        if storage::is_document(&value) {
            match storage::parse_document(text) {
                Ok((saved, notes)) => {
                    let n = saved.presets.len();
                    match self.store.add_presets(saved.presets) {
                        Ok(_) => {
                            self.notify("import", notes);
                            self.set_status(format!("imported {n} preset(s) from {name}"), false);
                        }
                        Err(e) => {
                            refuse(self, format!("{n} preset(s) not imported: {e}"));
                        }
                    }
                }
                Err(why) => {
                    refuse(self, format!("{why}; nothing imported"));
                }
            }
            false
        } else {
            let (scn, errs) = Scenario::from_json_lenient(text);
            self.notify("import", errs);
            self.set_status(format!("loaded {name}"), false);
            self.choose(edit, scn);
            true
        }
    }

    /// Writes the running scenario with the saved presets (the debounced save).
    fn save_now(&mut self, last: &Scenario) {
        self.save_due = None;
        match self.store.commit(self.store.with_last(last)) {
            // While unreadable data is held, the banner already says why nothing is saved.
            Ok(()) | Err(SaveError::Held) => self.notify("saving", Vec::new()),
            Err(e) => self.notify("saving", vec![ParamError::new("saved work", e.to_string())]),
        }
    }

    /// Reports the outcome of a change to the user's presets.
    fn report(&mut self, r: Result<String, SaveError>) {
        match r {
            Ok(msg) => {
                self.notify("saving", Vec::new());
                self.set_status(msg, false);
            }
            Err(e) => {
                self.set_status(format!("not saved: {e}"), true);
                self.notify("saving", vec![ParamError::new("saved work", e.to_string())]);
            }
        }
    }

    fn export(&mut self, name: &str, mime: &str, bytes: &[u8]) {
        match export::save_file(name, mime, bytes) {
            Ok(msg) => {
                self.exports += 1;
                self.last_export = Some(name.to_string());
                self.set_status(msg, false);
            }
            Err(e) => self.set_status(format!("export of {name} failed: {e}"), true),
        }
    }

    /// One frame: see the module doc. Returns true when the edited scenario was replaced
    /// wholesale (the gain panel then forgets its text buffers).
    pub fn frame(
        &mut self,
        ui: &mut Ui,
        edit: &mut Scenario,
        runs: &Runs,
        gains_deliberate: bool,
        hook: &mut Hook,
    ) -> bool {
        let ctx = ui.ctx().clone();
        let now = now_ms();
        let mut replaced = false;
        if !self.listening {
            self.listening = true;
            share::listen(&ctx);
        }

        // (1) The fragment and the saved work follow the running scenario of the previous frame
        // (first, so that what (2) and (4) change is seen, with its kind, on the next frame).
        let kind = std::mem::replace(&mut self.next_change, Change::Edit);
        if self.seen.as_ref() != Some(&runs.scenario) {
            let preset_changed = self
                .seen
                .as_ref()
                .is_some_and(|s| s.preset != runs.scenario.preset);
            let kind = match kind {
                Change::Edit if gains_deliberate || preset_changed => Change::Deliberate,
                k => k,
            };
            let frag = smclab_core::share::encode(&runs.scenario);
            let navs = self.sync.change(&frag, now, kind);
            self.write(navs);
            self.seen = Some(runs.scenario.clone());
            self.save_due = Some(if kind == Change::Edit {
                now + share::DEBOUNCE_MS
            } else {
                now
            });
        }
        let navs = self.sync.tick(now);
        self.write(navs);
        if self.save_due.is_some_and(|t| now >= t) {
            self.save_now(&runs.scenario);
        }
        if self.sync.is_pending() || self.save_due.is_some() {
            ctx.request_repaint_after(std::time::Duration::from_millis(100));
        }

        // (2) The address bar changed under the app.
        if self.browser && cfg!(target_arch = "wasm32") {
            let frag = share::read_fragment();
            if self.sync.external(&frag) {
                let d = smclab_core::share::decode(&frag);
                self.notify("link", d.rejected);
                // The address bar shows the canonical form at once (even when the scenario
                // equals the one running, so no change would be observed).
                let canonical = smclab_core::share::encode(&d.scenario);
                let navs = self.sync.change(&canonical, now, Change::Immediate);
                self.write(navs);
                *edit = d.scenario;
                replaced = true;
            }
        }

        // (3) Files and screenshots.
        let dropped: Vec<egui::DroppedFileHandle> = ui.input(|i| i.raw.dropped_files.clone());
        for f in dropped {
            let name = f
                .path()
                .file_name()
                .map(|n| n.to_string_lossy().to_string())
                .unwrap_or_else(|| "dropped file".into());
            #[cfg(target_arch = "wasm32")]
            {
                let inbox = self.inbox.clone();
                let ctx = ctx.clone();
                wasm_bindgen_futures::spawn_local(async move {
                    let r = f
                        .bytes_async()
                        .await
                        .map(|b| String::from_utf8_lossy(&b).into_owned());
                    if let Ok(mut q) = inbox.lock() {
                        q.push((name, r));
                    }
                    ctx.request_repaint();
                });
            }
            #[cfg(not(target_arch = "wasm32"))]
            {
                let r = f.bytes().map(|b| String::from_utf8_lossy(&b).into_owned());
                if let Ok(mut q) = self.inbox.lock() {
                    q.push((name, r));
                }
            }
        }
        let arrived: Vec<(String, Result<String, String>)> = self
            .inbox
            .lock()
            .map(|mut q| std::mem::take(&mut *q))
            .unwrap_or_default();
        for (name, r) in arrived {
            match r {
                Ok(text) => replaced |= self.import_text(&name, &text, edit),
                Err(e) => self.notify(
                    "import",
                    vec![ParamError::new(name, format!("could not be read: {e}"))],
                ),
            }
        }
        let shot = self.shot.lock().ok().and_then(|mut s| s.take());
        if let Some(img) = shot {
            self.shot_pending = None;
            let bytes = png::encode_image(&img);
            self.export("smclab.png", "image/png", &bytes);
        } else if let Some(t) = self.shot_pending {
            if now - t > 10_000.0 {
                self.shot_pending = None;
                self.set_status(
                    "PNG export failed: the renderer did not deliver a screenshot",
                    true,
                );
            } else {
                // The screenshot is taken when a frame is painted: keep painting (an idle,
                // paused app would otherwise never deliver it).
                ctx.request_repaint();
            }
        }

        // (4) UI.
        replaced |= self.ui(ui, edit, runs, hook, now);
        self.fill_hook(hook, runs);
        replaced
    }

    fn write(&mut self, navs: Vec<Nav>) {
        for nav in navs {
            if self.browser {
                share::write(&nav);
                #[cfg(target_arch = "wasm32")]
                {
                    let back = share::read_fragment();
                    self.sync.normalised(&back);
                }
            }
        }
    }

    fn fill_hook(&self, hook: &mut Hook, runs: &Runs) {
        let w = &mut hook.work;
        w.fragment = self.sync.shown().to_string();
        // A change recorded this frame is written on the next one.
        w.fragment_pending = self.sync.is_pending() || self.next_change != Change::Edit;
        w.link = smclab_core::share::link(&share::page_url(), &runs.scenario);
        w.history_pushes = self.sync.pushes;
        w.history_replaces = self.sync.replaces;
        w.banner = self
            .banner
            .iter()
            .flat_map(|n| n.items.iter())
            .take(HOOK_BANNER_ITEMS)
            .map(|e| e.to_string())
            .collect();
        w.banner_total = self.banner.iter().map(|n| n.items.len()).sum();
        w.banner_sources = self.banner.iter().map(|n| n.source.clone()).collect();
        w.preset = runs.scenario.preset.clone();
        w.preset_title = presets::get(&runs.scenario.preset)
            .map(|p| p.title.clone())
            .unwrap_or_default();
        w.saved_presets = self
            .store
            .saved()
            .presets
            .iter()
            .map(|p| p.name.clone())
            .collect();
        w.saved_held = self.store.held().is_some();
        w.memory_bytes = memory_bytes();
        w.copy_link =
            self.copy
                .as_ref()
                .map(|c| match c.result.lock().ok().and_then(|r| r.clone()) {
                    None => "copying".to_string(),
                    Some(Ok(())) => "copied".to_string(),
                    Some(Err(e)) => format!("fallback: {e}"),
                });
        w.status = self.status.as_ref().map(|s| s.0.clone());
        w.exports = self.exports;
        w.last_export = self.last_export.clone();
        w.presets_open = self.show_panel;
        w.storage = self.store.describe();
    }

    fn ui(
        &mut self,
        ui: &mut Ui,
        edit: &mut Scenario,
        runs: &Runs,
        hook: &mut Hook,
        now: f64,
    ) -> bool {
        let mut replaced = false;
        let zoom = ui.ctx().zoom_factor();
        let dark = ui.visuals().dark_mode;
        let ok = if dark {
            Color32::from_rgb(120, 220, 120)
        } else {
            Color32::from_rgb(20, 120, 30)
        };
        egui::Panel::top("work").show(ui, |ui| {
            ui.horizontal_wrapped(|ui| {
                let link = smclab_core::share::link(&share::page_url(), &runs.scenario);
                let b = ui.button("Copy link").on_hover_text(format!("Copy a link to this scenario (only the values that differ from the preset):\n{link}"));
                hook.widget("copy_link", b.rect, zoom);
                if b.clicked() {
                    let result: CopyResult = Arc::default();
                    share::copy_to_clipboard(ui.ctx(), &link, result.clone());
                    self.copy = Some(CopyState { link, at: now, result });
                }
                let mut close_copy = false;
                if let Some(c) = &mut self.copy {
                    let r = c.result.lock().ok().and_then(|r| r.clone());
                    match r {
                        None => {
                            ui.weak("copying…");
                        }
                        Some(Ok(())) => {
                            let l = ui.label(RichText::new("Link copied to the clipboard").color(ok).strong());
                            hook.widget("copy_confirmation", l.rect, zoom);
                            if now - c.at > CONFIRM_MS {
                                close_copy = true;
                            } else {
                                ui.ctx().request_repaint_after(std::time::Duration::from_millis(250));
                            }
                        }
                        Some(Err(e)) => {
                            ui.label("Copy it from here:").on_hover_text(drawable(&e));
                            let f = ui.add(egui::TextEdit::singleline(&mut c.link.as_str()).desired_width(260.0));
                            hook.widget("copy_fallback", f.rect, zoom);
                            if ui.small_button("×").clicked() {
                                close_copy = true;
                            }
                        }
                    }
                }
                if close_copy {
                    self.copy = None;
                }
                ui.separator();
                let (title, desc) = presets::get(&runs.scenario.preset).map(|p| (p.title.clone(), p.description.clone())).unwrap_or_default();
                ui.label(RichText::new(format!("Preset: {}", drawable(&title))).strong()).on_hover_text(drawable(&desc));
                let p = ui.toggle_value(&mut self.show_panel, "Presets & files").on_hover_text("Built-in scenarios with what they show, your saved presets, import and export");
                hook.widget("presets_open", p.rect, zoom);
                ui.separator();
                ui.label("Export:");
                let busy = runs.busy();
                let c = ui.add_enabled(!busy, egui::Button::new("CSV")).on_hover_text("Every logged sample of the runs on screen (the same file as `smclab run --trace`)").on_disabled_hover_text("Wait for the runs to finish");
                hook.widget("export_csv", c.rect, zoom);
                if c.clicked() {
                    match export::csv(runs) {
                        Some(text) => self.export("smclab-trace.csv", "text/csv", text.as_bytes()),
                        None => self.set_status("the runs are not complete yet: try again in a moment", true),
                    }
                }
                let j = ui.button("JSON").on_hover_text("The scenario as a JSON file (every key); import it again or run it with the CLI");
                hook.widget("export_json", j.rect, zoom);
                if j.clicked() {
                    let name = format!("smclab-{}.json", export::file_stem(&runs.scenario.preset));
                    self.export(&name, "application/json", runs.scenario.to_json_pretty().as_bytes());
                }
                let g = ui.add_enabled(self.shot_pending.is_none(), egui::Button::new("PNG")).on_hover_text("A picture of the window: the plots and the 3D view");
                hook.widget("export_png", g.rect, zoom);
                if g.clicked() {
                    self.shot_pending = Some(now);
                    let slot = self.shot.clone();
                    let ctx = ui.ctx().clone();
                    ui.ctx().send_viewport_cmd(egui::ViewportCommand::Screenshot(egui::ScreenshotCallback::new(move |img| {
                        if let Ok(mut s) = slot.lock() {
                            *s = Some(img);
                        }
                        ctx.request_repaint();
                    })));
                }
                let i = ui.button("Import…").on_hover_text("Open a scenario or presets JSON file (or drop one on the window)");
                hook.widget("import", i.rect, zoom);
                if i.clicked() {
                    self.pick_file(ui.ctx());
                }
                if let Some((msg, at, err)) = &self.status {
                    if now - at < 2.0 * CONFIRM_MS {
                        let color = if *err { crate::colors::error(dark) } else { ok };
                        ui.label(RichText::new(drawable(msg)).color(color).small());
                    }
                }
            });
            if ui.input(|i| !i.raw.hovered_files.is_empty()) {
                ui.label(RichText::new("Drop the JSON file to import it").strong().color(ok));
            }
            if !self.banner.is_empty() || self.store.held().is_some() {
                self.banner_ui(ui, hook, zoom, dark);
            }
        });
        if self.show_panel {
            let mut open = true;
            let r = egui::Window::new("Presets and files")
                .open(&mut open)
                .default_width(440.0)
                .default_height((ui.ctx().content_rect().height() - 140.0).max(240.0))
                .default_pos([360.0, 90.0])
                .vscroll(true)
                .show(ui.ctx(), |ui| self.panel_ui(ui, edit, runs, hook, zoom));
            if let Some(r) = r {
                hook.widget("presets_window", r.response.rect, zoom);
                replaced |= r.inner.unwrap_or(false);
            }
            if !open {
                self.show_panel = false;
            }
        }
        replaced
    }

    fn banner_ui(&mut self, ui: &mut Ui, hook: &mut Hook, zoom: f32, dark: bool) {
        let (bg, fg) = if dark {
            (
                Color32::from_rgb(90, 40, 20),
                Color32::from_rgb(255, 225, 200),
            )
        } else {
            (
                Color32::from_rgb(255, 236, 210),
                Color32::from_rgb(110, 40, 0),
            )
        };
        let r = egui::Frame::new()
            .fill(bg)
            .inner_margin(6.0)
            .corner_radius(4.0)
            .show(ui, |ui| {
                ui.set_width(ui.available_width());
                let mut close = false;
                ui.horizontal(|ui| {
                    ui.label(RichText::new("(!)").color(fg).strong());
                    ui.label(
                        RichText::new(
                            self.banner
                                .iter()
                                .map(|n| n.title.as_str())
                                .collect::<Vec<_>>()
                                .join("  "),
                        )
                        .color(fg)
                        .strong(),
                    );
                    ui.with_layout(egui::Layout::right_to_left(egui::Align::Center), |ui| {
                        let b = ui.button("Dismiss");
                        hook.widget("banner_close", b.rect, zoom);
                        close = b.clicked();
                    });
                });
                let mut download = None;
                if let Some(held) = self.store.held() {
                    ui.horizontal_wrapped(|ui| {
                        ui.label(
                            RichText::new(
                                "Your saved data could not be read and is kept unchanged; \
                                 nothing is saved until you have a copy.",
                            )
                            .color(fg),
                        )
                        .on_hover_text(drawable(&held.why));
                        if held.text.is_some() {
                            let b = ui.button("Download it");
                            hook.widget("banner_download_saved", b.rect, zoom);
                            if b.clicked() {
                                download = Some(BannerDownload::Held);
                            }
                        }
                    });
                }
                // Only the first lines are laid out (an import can be rejected 150 000
                // times); the whole list is a download.
                let total: usize = self.banner.iter().map(|n| n.lines.len()).sum();
                egui::ScrollArea::vertical()
                    .id_salt("banner")
                    .max_height(110.0)
                    .show(ui, |ui| {
                        let lines = self.banner.iter().flat_map(|n| n.lines.iter());
                        for (line, count) in lines.take(BANNER_LINES) {
                            let text = if *count > 1 {
                                format!("• {line}  (×{count})")
                            } else {
                                format!("• {line}")
                            };
                            ui.label(RichText::new(drawable(&text)).color(fg));
                        }
                    });
                // Below the scrolled lines, so that it is always in view.
                if total > BANNER_LINES {
                    ui.horizontal(|ui| {
                        let more = total - BANNER_LINES;
                        ui.label(
                            RichText::new(format!("… and {more} more"))
                                .color(fg)
                                .strong(),
                        );
                        let b = ui.small_button("Download the full list");
                        hook.widget("banner_download_list", b.rect, zoom);
                        if b.clicked() {
                            download = Some(BannerDownload::List);
                        }
                    });
                }
                (close, download)
            });
        hook.widget("banner", r.response.rect, zoom);
        let (close, download) = r.inner;
        match download {
            Some(BannerDownload::Held) => self.download_held(),
            Some(BannerDownload::List) => {
                let mut text = String::new();
                for n in &self.banner {
                    text.push_str(&n.title);
                    text.push('\n');
                    for e in &n.items {
                        text.push_str(&format!("{}: {}\n", e.key, e.message));
                    }
                }
                self.export("smclab-rejections.txt", "text/plain", text.as_bytes());
            }
            None => {}
        }
        if close {
            self.banner.clear();
        }
    }

    /// Saves a copy of the held (unreadable) saved data as a file; once that worked, the store
    /// may be written again, and the work of this session is saved at once.
    fn download_held(&mut self) {
        let Some(text) = self.store.held().and_then(|h| h.text.clone()) else {
            return;
        };
        let name = "smclab-saved-unreadable.json";
        match export::save_file(name, "application/json", text.as_bytes()) {
            Ok(msg) => {
                self.exports += 1;
                self.last_export = Some(name.to_string());
                self.store.release();
                self.banner.retain(|n| n.source != "saved work");
                self.save_due = Some(0.0);
                self.set_status(format!("{msg}; saving resumes"), false);
            }
            Err(e) => self.set_status(format!("the download of {name} failed: {e}"), true),
        }
    }

    fn panel_ui(
        &mut self,
        ui: &mut Ui,
        edit: &mut Scenario,
        runs: &Runs,
        hook: &mut Hook,
        zoom: f32,
    ) -> bool {
        let mut replaced = false;
        ui.heading("Your presets");
        ui.weak(format!("Saved in {}.", self.store.describe()));
        ui.horizontal(|ui| {
            let t = ui.add(
                egui::TextEdit::singleline(&mut self.new_name)
                    .hint_text("name")
                    .desired_width(180.0),
            );
            visible_widget(ui, hook, "save_name", t.rect, zoom);
            let b = ui
                .button("Save current scenario")
                .on_hover_text("Saves the running scenario under this name");
            visible_widget(ui, hook, "save_preset", b.rect, zoom);
            if b.clicked()
                || (t.lost_focus()
                    && ui.input(|i| i.key_pressed(egui::Key::Enter))
                    && !self.new_name.trim().is_empty())
            {
                let p = UserPreset {
                    name: self.new_name.clone(),
                    scenario: runs.scenario.clone(),
                };
                let r = self.store.add_presets(vec![p]);
                if r.is_ok() {
                    self.new_name.clear();
                }
                self.report(r.map(|n| format!("saved preset '{}'", n.join(""))));
            }
        });
        let mut action: Option<(usize, &'static str)> = None;
        let count = self.store.saved().presets.len();
        // Only the rows in view are laid out: thousands of presets cost nothing per frame.
        let row_h = ui.spacing().interact_size.y + ui.spacing().item_spacing.y;
        egui::ScrollArea::vertical()
            .id_salt("user_presets")
            .max_height(row_h * 8.0)
            .auto_shrink([false, true])
            .show_rows(ui, row_h, count, |ui, rows| {
                for i in rows {
                    let Some(p) = self.store.saved().presets.get(i) else {
                        continue;
                    };
                    ui.horizontal(|ui| {
                        if let Some((j, text)) = &mut self.renaming {
                            if *j == i {
                                let t =
                                    ui.add(egui::TextEdit::singleline(text).desired_width(160.0));
                                visible_widget(ui, hook, &format!("saved:{i}:name"), t.rect, zoom);
                                let ok = ui.button("OK");
                                visible_widget(ui, hook, &format!("saved:{i}:ok"), ok.rect, zoom);
                                if ok.clicked()
                                    || (t.lost_focus()
                                        && ui.input(|i| i.key_pressed(egui::Key::Enter)))
                                {
                                    action = Some((i, "rename_ok"));
                                }
                                if ui.button("Cancel").clicked() {
                                    action = Some((i, "rename_cancel"));
                                }
                                return;
                            }
                        }
                        let l = ui.label(RichText::new(drawable(&p.name)).strong());
                        let diff = p.scenario.diff(&crate::gains::base_of(&p.scenario)).len();
                        l.on_hover_text(format!(
                            "preset {} + {diff} changed value(s)",
                            p.scenario.preset
                        ));
                        for (what, label) in [
                            ("load", "Load"),
                            ("rename", "Rename"),
                            ("export", "Export"),
                            ("delete", "Delete"),
                        ] {
                            let b = ui.small_button(label);
                            visible_widget(ui, hook, &format!("saved:{i}:{what}"), b.rect, zoom);
                            if b.clicked() {
                                action = Some((i, what));
                            }
                        }
                    });
                }
            });
        if let Some((i, what)) = action {
            let presets = &self.store.saved().presets;
            match what {
                "load" => {
                    if let Some(p) = presets.get(i) {
                        let scn = p.scenario.clone();
                        self.set_status(format!("loaded preset '{}'", p.name), false);
                        self.choose(edit, scn);
                        replaced = true;
                    }
                }
                "rename" => self.renaming = presets.get(i).map(|p| (i, p.name.clone())),
                "rename_ok" => {
                    if let Some((_, text)) = self.renaming.take() {
                        if !text.trim().is_empty() {
                            let r = self.store.rename(i, &text);
                            self.report(r.map(|n| format!("renamed to '{n}'")));
                        }
                    }
                }
                "rename_cancel" => self.renaming = None,
                "export" => {
                    if let Some(p) = presets.get(i).cloned() {
                        let doc = storage::to_document(&Saved {
                            last: None,
                            presets: vec![p.clone()],
                        });
                        self.export(
                            &format!("{}.smclab-presets.json", export::file_stem(&p.name)),
                            "application/json",
                            doc.as_bytes(),
                        );
                    }
                }
                "delete" => {
                    self.renaming = None;
                    let r = self.store.delete(i);
                    if let Ok(Some(p)) = &r {
                        let msg = format!("deleted preset '{}'", p.name);
                        self.report(Ok(msg));
                    } else if let Err(e) = r {
                        self.report(Err(e));
                    }
                }
                _ => {}
            }
        }
        ui.horizontal(|ui| {
            let b = ui.add_enabled(
                !self.store.saved().presets.is_empty(),
                egui::Button::new("Export all"),
            );
            visible_widget(ui, hook, "export_presets", b.rect, zoom);
            if b.clicked() {
                let doc = storage::to_document(&Saved {
                    last: None,
                    presets: self.store.saved().presets.clone(),
                });
                self.export("smclab-presets.json", "application/json", doc.as_bytes());
            }
            let i = ui.button("Import…");
            visible_widget(ui, hook, "import_presets", i.rect, zoom);
            if i.clicked() {
                self.pick_file(ui.ctx());
            }
        });
        ui.weak("Import reads a scenario JSON (applied now) or an exported presets file (added to your presets). You can also drop a file on the window.");
        #[cfg(not(target_arch = "wasm32"))]
        ui.horizontal(|ui| {
            ui.label("Import from path:");
            ui.add(egui::TextEdit::singleline(&mut self.import_path).desired_width(220.0));
            if ui.button("Import").clicked() {
                let path = self.import_path.trim().to_string();
                match std::fs::read_to_string(&path) {
                    Ok(text) => replaced |= self.import_text(&path, &text, edit),
                    Err(e) => self.notify(
                        "import",
                        vec![ParamError::new(path, format!("could not be read: {e}"))],
                    ),
                }
            }
        });
        ui.separator();
        ui.heading("Built-in presets");
        ui.weak("Each is a data file under assets/presets/, read by the app and by `smclab run --set preset=…`.");
        for p in presets::all() {
            ui.horizontal(|ui| {
                let current = runs.scenario.preset == p.name;
                let b = ui.selectable_label(current, RichText::new(drawable(&p.title)).strong());
                visible_widget(ui, hook, &format!("preset:{}", p.name), b.rect, zoom);
                if b.clicked() {
                    self.choose(edit, p.scenario());
                    replaced = true;
                }
                ui.weak(&p.name);
            });
            ui.label(drawable(&p.description));
            ui.add_space(4.0);
        }
        replaced
    }

    /// Opens the browser's file picker (its result arrives through the inbox). Natively the
    /// presets window's path field does the job.
    fn pick_file(&mut self, ctx: &egui::Context) {
        #[cfg(target_arch = "wasm32")]
        {
            if self.file_input.is_none() {
                self.file_input = make_file_input(ctx, self.inbox.clone());
            }
            match &self.file_input {
                Some(input) => input.click(),
                None => self.set_status("the browser has no file picker here", true),
            }
        }
        #[cfg(not(target_arch = "wasm32"))]
        {
            let _ = ctx;
            self.show_panel = true;
            self.set_status(
                "type the file's path under \"Import from path\" (or drop the file on the window)",
                false,
            );
        }
    }
}

#[cfg(target_arch = "wasm32")]
fn make_file_input(ctx: &egui::Context, inbox: Inbox) -> Option<web_sys::HtmlInputElement> {
    use wasm_bindgen::closure::Closure;
    use wasm_bindgen::JsCast as _;
    let document = web_sys::window()?.document()?;
    let input: web_sys::HtmlInputElement =
        document.create_element("input").ok()?.dyn_into().ok()?;
    input.set_type("file");
    input.set_accept(".json,application/json");
    input.set_id("smclab_import");
    let _ = input.style().set_property("display", "none");
    document.body()?.append_child(&input).ok()?;
    let ctx = ctx.clone();
    let el = input.clone();
    let cb = Closure::<dyn FnMut()>::new(move || {
        let Some(files) = el.files() else { return };
        for i in 0..files.length() {
            let Some(file) = files.get(i) else { continue };
            let inbox = inbox.clone();
            let ctx = ctx.clone();
            wasm_bindgen_futures::spawn_local(async move {
                let name = file.name();
                let r = if file.size() > MAX_IMPORT_BYTES as f64 {
                    Err(format!(
                        "{} is larger than the {} limit",
                        export::human_bytes(file.size() as usize),
                        export::human_bytes(MAX_IMPORT_BYTES)
                    ))
                } else {
                    wasm_bindgen_futures::JsFuture::from(file.text())
                        .await
                        .map(|v| v.as_string().unwrap_or_default())
                        .map_err(|e| format!("{e:?}"))
                };
                if let Ok(mut q) = inbox.lock() {
                    q.push((name, r));
                }
                ctx.request_repaint();
            });
        }
        el.set_value("");
    });
    input.set_onchange(Some(cb.as_ref().unchecked_ref()));
    cb.forget();
    Some(input)
}

/// What a banner button downloads.
enum BannerDownload {
    /// The unreadable saved data the store holds.
    Held,
    /// Every line of the banner.
    List,
}

/// The banner's lines, `key: reason`, with repeats of the same line folded into a count (a
/// link of junk repeats one complaint many times), in first-seen order; linear in the number
/// of items.
pub fn dedup_lines(items: &[ParamError]) -> Vec<(String, usize)> {
    let mut out: Vec<(String, usize)> = Vec::new();
    let mut at: HashMap<String, usize> = HashMap::new();
    for e in items {
        let line = format!("{}: {}", e.key, e.message);
        match at.get(&line) {
            Some(&i) => out[i].1 += 1,
            None => {
                at.insert(line.clone(), out.len());
                out.push((line, 1));
            }
        }
    }
    out
}

/// The wasm memory's size in bytes (0 natively).
fn memory_bytes() -> u64 {
    #[cfg(target_arch = "wasm32")]
    {
        core::arch::wasm32::memory_size(0) as u64 * 65_536
    }
    #[cfg(not(target_arch = "wasm32"))]
    {
        0
    }
}

/// Records a widget in the hook only when its centre is visible (the presets window scrolls:
/// a test must not click a widget scrolled out of view).
fn visible_widget(ui: &Ui, hook: &mut Hook, name: &str, rect: egui::Rect, zoom: f32) {
    // A new window's first frame is an invisible sizing pass: its rectangles are not final.
    if !ui.is_sizing_pass() && ui.clip_rect().contains(rect.center()) {
        hook.widget(name, rect, zoom);
    }
}

/// The app at start-up: saved work and the address bar's link (wasm) or the data directory
/// (native) decide the first scenario.
pub fn startup_app(backend: String) -> crate::TunerApp {
    let (work, scn) = Work::startup(storage::default_backend(), &share::read_fragment());
    let mut app = crate::TunerApp::with_scenario(scn, backend);
    app.work = work;
    app
}

#[cfg(test)]
mod tests {
    use super::*;

    fn mem_with(key: &str, text: &str) -> Box<dyn Backend> {
        let mut m = storage::Memory::default();
        m.set(key, text).expect("set");
        Box::new(m)
    }

    #[test]
    fn a_link_wins_over_the_saved_scenario() {
        let mut saved = Scenario::paper();
        saved.smc.c = [4.0; 3];
        let doc = storage::to_document(&Saved {
            last: Some(saved.clone()),
            presets: vec![],
        });
        let (w, scn) = Work::startup(
            mem_with(storage::KEY, &doc),
            "v=1&preset=paper&ftsmc.alpha=0.7",
        );
        assert_eq!(scn.ftsmc.alpha, [0.7; 3]);
        assert_eq!(scn.smc.c, [2.0; 3]);
        assert!(w.banner.is_empty());
        let (_, scn) = Work::startup(mem_with(storage::KEY, &doc), "");
        assert_eq!(scn, saved, "no link: the saved scenario");
        let (_, scn) = Work::startup(Box::new(storage::Memory::default()), "");
        assert_eq!(scn, Scenario::paper());
    }

    #[test]
    fn hostile_links_fill_the_banner_and_apply_the_rest() {
        let junk = "x".repeat(100_000);
        for frag in [
            "v=1&preset=paper&bogus=1&smc.c=3",
            "v=1&ftsmc.alpha=banana&smc.c=3",
            "v=1&q0=1e400&smc.c=3",
            "v=1&ftsmc.sigma1=-5&smc.c=3",
            "v=1&smc.c=3&ftsmc.mu1=%zz",
            "v=1&smc.c=3&ftsmc.al",
            junk.as_str(),
        ] {
            let (w, scn) = Work::startup(Box::new(storage::Memory::default()), frag);
            assert_eq!(w.banner.len(), 1, "{}", &frag[..frag.len().min(60)]);
            assert_eq!(w.banner[0].source, "link");
            assert!(scn.validate().is_ok());
            if frag.len() < 1000 {
                assert_eq!(scn.smc.c, [3.0; 3], "{frag}: the rest applies");
            }
        }
    }

    #[test]
    fn repeated_banner_lines_are_counted() {
        let e = |k: &str| ParamError::new(k, "expected key=value");
        let lines = dedup_lines(&[e("junk"), e("x"), e("junk"), e("junk")]);
        assert_eq!(
            lines,
            vec![
                ("junk: expected key=value".to_string(), 3),
                ("x: expected key=value".to_string(), 1)
            ]
        );
    }

    #[test]
    fn unreadable_saved_data_is_reported_in_the_banner() {
        let (w, scn) = Work::startup(mem_with(storage::KEY, "{broken"), "");
        assert_eq!(scn, Scenario::paper());
        assert_eq!(w.banner.len(), 1);
        assert!(
            w.banner[0].items[0].message.contains("smclab.backup.1"),
            "{:?}",
            w.banner
        );
    }

    #[test]
    fn importing_a_scenario_or_a_presets_file() {
        let mut w = Work::default();
        let mut edit = Scenario::paper();
        // A scenario file (the JSON export) with one bad key.
        let mut s = Scenario::paper();
        s.ftsmc.sigma1 = [33.0; 3];
        let mut v: serde_json::Value = serde_json::from_str(&s.to_json_pretty()).expect("json");
        v["ftsmc"]["alpha"] = serde_json::json!("banana");
        assert!(w.import_text("s.json", &v.to_string(), &mut edit));
        assert_eq!(edit.ftsmc.sigma1, [33.0; 3]);
        assert_eq!(edit.ftsmc.alpha, [0.6; 3]);
        assert_eq!(w.banner.len(), 1);
        assert_eq!(w.banner[0].source, "import");
        assert_eq!(w.next_change, Change::Deliberate);
        // The exported JSON of a scenario imports back to the same scenario.
        let mut w = Work::default();
        let mut e2 = Scenario::paper();
        assert!(w.import_text("t.json", &s.to_json_pretty(), &mut e2));
        assert_eq!(e2, s);
        assert!(w.banner.is_empty());
        // A presets file: added, names made unique, scenario untouched.
        w.store
            .add_presets(vec![UserPreset {
                name: "mine".into(),
                scenario: Scenario::paper(),
            }])
            .expect("saved");
        let doc = storage::to_document(&Saved {
            last: None,
            presets: vec![UserPreset {
                name: "mine".into(),
                scenario: s.clone(),
            }],
        });
        assert!(!w.import_text("p.json", &doc, &mut e2));
        assert_eq!(
            w.store
                .saved()
                .presets
                .iter()
                .map(|p| p.name.as_str())
                .collect::<Vec<_>>(),
            ["mine", "mine (2)"]
        );
        assert_eq!(w.store.saved().presets[1].scenario, s);
        // Garbage: nothing applied, the banner says why.
        let before = e2.clone();
        assert!(!w.import_text("g.json", "\u{0}\u{1}garbage", &mut e2));
        assert_eq!(e2, before);
        assert!(w
            .banner
            .iter()
            .any(|n| n.items.iter().any(|e| e.message.contains("not valid JSON"))));
        // The status line names the failed import, not the previous one.
        let status = w.status.as_ref().map(|s| s.0.clone()).unwrap_or_default();
        assert!(
            status.contains("import of g.json failed"),
            "status: {status}"
        );
    }
}
