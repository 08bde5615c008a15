//! The tool strip under the top bar: copy link (with its confirmation or fallback field), the
//! running preset, the presets window toggle, export (CSV, JSON, PNG), import, the status line,
//! the drop hint, and the banner.

use crate::action::{Action, ExportFormat};
use crate::colors;
use crate::format::drawable;
use crate::platform;
use crate::runs::Runs;
use crate::session::{Session, CONFIRM_MS};
use crate::widgets::Widgets;
use egui::{RichText, Ui};

/// Draws the strip; `presets_open` is the presets window's toggle.
pub fn ui(
    ui: &mut Ui,
    session: &Session,
    runs: &Runs,
    presets_open: &mut bool,
    now: f64,
    widgets: &mut Widgets,
) -> Vec<Action> {
    let mut actions = Vec::new();
    let dark = ui.visuals().dark_mode;
    let ok = colors::ok(dark);
    ui.horizontal_wrapped(|ui| {
        let link = smclab_core::share::link(&platform::page_url(), &runs.scenario);
        let b = ui.button("Copy link").on_hover_text(format!(
            "Copy a link to this scenario (only the values that differ from the preset):\n{link}"
        ));
        widgets.add(ui, "copy_link", b.rect);
        if b.clicked() {
            actions.push(Action::CopyLink);
        }
        let q = ui
            .button("QR")
            .on_hover_text("Show the link as a large QR code, for the room");
        widgets.add(ui, "show_qr", q.rect);
        if q.clicked() {
            actions.push(Action::ShowQr(true));
        }
        if let Some(c) = &session.copy {
            match c.outcome() {
                None => {
                    ui.weak("copying…");
                }
                Some(Ok(())) => {
                    let l = ui.label(
                        RichText::new("Link copied to the clipboard")
                            .color(ok)
                            .strong(),
                    );
                    widgets.add(ui, "copy_confirmation", l.rect);
                }
                Some(Err(e)) => {
                    ui.label("Copy it from here:").on_hover_text(drawable(&e));
                    let f = ui
                        .add(egui::TextEdit::singleline(&mut c.link.as_str()).desired_width(260.0));
                    widgets.add(ui, "copy_fallback", f.rect);
                    if ui.small_button("×").clicked() {
                        actions.push(Action::CloseCopy);
                    }
                }
            }
        }
        ui.separator();
        let (title, desc) = Session::preset_text(&runs.scenario);
        ui.label(RichText::new(format!("Preset: {}", drawable(&title))).strong())
            .on_hover_text(drawable(&desc));
        let p = ui
            .toggle_value(presets_open, "Presets & files")
            .on_hover_text(
                "Built-in scenarios with what they show, your saved presets, import and export",
            );
        widgets.add(ui, "presets_open", p.rect);
        ui.separator();
        ui.label("Export:");
        let c = ui
            .add_enabled(!runs.busy(), egui::Button::new("CSV"))
            .on_hover_text(
                "Every logged sample of the runs on screen (the same file as `smclab run --trace`)",
            )
            .on_disabled_hover_text("Wait for the runs to finish");
        widgets.add(ui, "export_csv", c.rect);
        if c.clicked() {
            actions.push(Action::Export(ExportFormat::Csv));
        }
        let j = ui.button("JSON").on_hover_text(
            "The scenario as a JSON file (every key); import it again or run it with the CLI",
        );
        widgets.add(ui, "export_json", j.rect);
        if j.clicked() {
            actions.push(Action::Export(ExportFormat::Json));
        }
        let g = ui
            .add_enabled(!session.shot_pending(), egui::Button::new("PNG"))
            .on_hover_text("A picture of the window: the plots and the 3D view");
        widgets.add(ui, "export_png", g.rect);
        if g.clicked() {
            actions.push(Action::Export(ExportFormat::Png));
        }
        let i = ui
            .button("Import…")
            .on_hover_text("Open a scenario or presets JSON file (or drop one on the window)");
        widgets.add(ui, "import", i.rect);
        if i.clicked() {
            actions.push(Action::PickFile);
        }
        if let Some(s) = &session.status {
            if now - s.at < 2.0 * CONFIRM_MS {
                let color = if s.error { colors::error(dark) } else { ok };
                ui.label(RichText::new(drawable(&s.text)).color(color).small());
            }
        }
    });
    if ui.input(|i| !i.raw.hovered_files.is_empty()) {
        ui.label(
            RichText::new("Drop the JSON file to import it")
                .strong()
                .color(ok),
        );
    }
    if !session.banner.is_empty() || session.store.held().is_some() {
        actions.extend(super::banner::ui(ui, session, widgets));
    }
    actions
}
