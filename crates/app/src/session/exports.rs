//! The session's exports: the runs as CSV, the scenario as JSON, a screenshot as PNG (waited
//! for over frames, see `Session::input`), the user's presets, the banner's full list, and the
//! saved data held unreadable.

use super::banner::Source;
use super::Session;
use crate::action::ExportFormat;
use crate::export;
use crate::platform;
use crate::runs::Runs;
use crate::storage::{self, Saved};

impl Session {
    /// Saves a copy of the held (unreadable) saved data as a file; once that worked, the store
    /// may be written again, and the work of this session is saved at once.
    fn download_held(&mut self, now: f64) {
        let Some(text) = self.store.held().and_then(|h| h.text.clone()) else {
            return;
        };
        let name = "smclab-saved-unreadable.json";
        match platform::save_file(name, "application/json", text.as_bytes()) {
            Ok(msg) => {
                self.exports += 1;
                self.last_export = Some(name.to_string());
                self.store.release();
                self.banner.remove(Source::SavedWork);
                self.save_due = Some(0.0);
                self.set_status(format!("{msg}; saving resumes"), false, now);
            }
            Err(e) => self.set_status(format!("the download of {name} failed: {e}"), true, now),
        }
    }

    pub(super) fn export(&mut self, name: &str, mime: &str, bytes: &[u8], now: f64) {
        match platform::save_file(name, mime, bytes) {
            Ok(msg) => {
                self.exports += 1;
                self.last_export = Some(name.to_string());
                self.set_status(msg, false, now);
            }
            Err(e) => self.set_status(format!("export of {name} failed: {e}"), true, now),
        }
    }

    pub(super) fn export_as(
        &mut self,
        format: ExportFormat,
        runs: &Runs,
        ctx: &egui::Context,
        now: f64,
    ) {
        match format {
            ExportFormat::Csv => match export::csv(runs) {
                Some(text) => self.export("smclab-trace.csv", "text/csv", text.as_bytes(), now),
                None => self.set_status(
                    "the runs are not complete yet: try again in a moment",
                    true,
                    now,
                ),
            },
            ExportFormat::Json => {
                let name = format!("smclab-{}.json", export::file_stem(&runs.scenario.preset));
                let text = runs.scenario.to_json_pretty();
                self.export(&name, "application/json", text.as_bytes(), now);
            }
            // The app gives the part's rectangle (`export_png`); without it, the window.
            ExportFormat::Png(part) => self.export_png(part, None, ctx, now),
            ExportFormat::Rejections => {
                let text = self.banner.full_text();
                self.export("smclab-rejections.txt", "text/plain", text.as_bytes(), now);
            }
            ExportFormat::HeldSavedData => self.download_held(now),
            ExportFormat::Presets(which) => {
                let saved = self.store.saved();
                let (name, presets) = match which {
                    None => ("smclab-presets.json".to_string(), saved.presets.clone()),
                    Some(i) => match saved.presets.get(i) {
                        Some(p) => (
                            format!("{}.smclab-presets.json", export::file_stem(&p.name)),
                            vec![p.clone()],
                        ),
                        None => return,
                    },
                };
                let doc = storage::to_document(&Saved {
                    presets,
                    ..Saved::default()
                });
                self.export(&name, "application/json", doc.as_bytes(), now);
            }
        }
    }

    /// Asks the renderer for a screenshot and, when it arrives (`input.rs`), offers `part` of
    /// it (`rect`, CSS pixels of the page; `None`: the whole window) as a compressed PNG.
    pub fn export_png(
        &mut self,
        part: crate::action::PngPart,
        rect: Option<[f32; 4]>,
        ctx: &egui::Context,
        now: f64,
    ) {
        if self.shot_pending.is_some() {
            return;
        }
        self.shot_pending = Some((now, rect, part.file_name()));
        let slot = self.shot.clone();
        let repaint = ctx.clone();
        ctx.send_viewport_cmd(egui::ViewportCommand::Screenshot(
            egui::ScreenshotCallback::new(move |img| {
                if let Ok(mut s) = slot.lock() {
                    *s = Some(img);
                }
                repaint.request_repaint();
            }),
        ));
    }
}
