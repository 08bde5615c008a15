//! The tool strip under the top bar: copy link (with its confirmation or fallback field), the
//! running preset ("— modified", with what differs, once the scenario left it), undo and redo
//! (and their keys: Ctrl+Z, Ctrl+Shift+Z, Ctrl+Y), pin as reference, the presets window
//! toggle, export (CSV, JSON, PNG), import, the status line, the drop hint, and the banner.

use crate::action::{Action, ExportFormat, PngPart};
use crate::colors;
use crate::format::drawable;
use crate::history::History;
use crate::modified;
use crate::platform;
use crate::reference::Compare;
use crate::runs::Runs;
use crate::session::{Session, CONFIRM_MS};
use crate::widgets::Widgets;
use egui::{Key, KeyboardShortcut, Modifiers, RichText, Ui};

/// Undo and redo by keyboard: Ctrl+Z, Ctrl+Shift+Z and Ctrl+Y (⌘ on macOS). Not while a text
/// field has the focus: there the keys undo the typing (egui's text edit), not the scenario.
/// (A focused slider or button does not count: after a drag the slider keeps the focus, and
/// Ctrl+Z must undo the drag.)
/// Every press in the frame counts (two quick presses can arrive in one frame).
pub fn keys(ctx: &egui::Context) -> Vec<Action> {
    if ctx.text_edit_focused() {
        return Vec::new();
    }
    let redo = [
        KeyboardShortcut::new(Modifiers::COMMAND | Modifiers::SHIFT, Key::Z),
        KeyboardShortcut::new(Modifiers::COMMAND, Key::Y),
    ];
    let undo = KeyboardShortcut::new(Modifiers::COMMAND, Key::Z);
    let mut out = Vec::new();
    ctx.input_mut(|i| loop {
        // Ctrl+Shift+Z first: Ctrl+Z matches it too (shift is ignored when not asked for).
        if redo.iter().any(|k| i.consume_shortcut(k)) {
            out.push(Action::Redo);
        } else if i.consume_shortcut(&undo) {
            out.push(Action::Undo);
        } else {
            break;
        }
    });
    out
}

/// The widest the running preset's label gets (points).
const PRESET_LABEL_MAX: f32 = 140.0;

/// Draws the strip; `presets_open` and `sweep_open` are the presets and the sweep-and-tune
/// windows' toggles.
pub fn ui(
    ui: &mut Ui,
    session: &Session,
    runs: &Runs,
    history: &History,
    compare: &Compare,
    presets_open: &mut bool,
    sweep_open: &mut bool,
    recording: Option<f64>,
    now: f64,
    widgets: &mut Widgets,
) -> Vec<Action> {
    let mut actions = keys(ui.ctx());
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
        let changes = modified::from_preset(&runs.scenario);
        let tip = if changes.is_empty() {
            format!("The preset: {title}\n{desc}")
        } else {
            format!(
                "The preset: {title}\n{desc}\n\nDiffers from the preset (preset value → current value):\n{}",
                modified::lines(&changes).join("\n")
            )
        };
        // At most PRESET_LABEL_MAX wide (a long preset title would wrap the strip), the whole
        // title in the tooltip.
        let label = egui::Label::new(RichText::new(drawable(&modified::label(&title, &changes))).strong())
            .truncate();
        let l = ui
            .scope(|ui| {
                ui.set_max_width(PRESET_LABEL_MAX);
                ui.add(label)
            })
            .inner
            .on_hover_text(drawable(&tip));
        widgets.add(ui, "preset_label", l.rect);
        for (name, what, act, keys) in [
            ("Undo", history.undo_what(), Action::Undo, "Ctrl+Z"),
            (
                "Redo",
                history.redo_what(),
                Action::Redo,
                "Ctrl+Shift+Z or Ctrl+Y",
            ),
        ] {
            let b = ui
                .add_enabled(what.is_some(), egui::Button::new(name))
                .on_hover_text(format!("{name} the {} ({keys})", what.unwrap_or("")))
                .on_disabled_hover_text(format!("Nothing to {}", name.to_lowercase()));
            widgets.add(ui, &name.to_lowercase(), b.rect);
            if b.clicked() {
                actions.push(act);
            }
        }
        ui.separator();
        if compare.pinned.is_some() {
            let b = ui.button("Unpin reference").on_hover_text(
                "Stop comparing with the pinned runs (drawn faded, and Δ in Table 2)",
            );
            widgets.add(ui, "unpin_reference", b.rect);
            if b.clicked() {
                actions.push(Action::UnpinReference);
            }
        } else {
            let b = ui
                .add_enabled(!runs.busy(), egui::Button::new("Pin reference"))
                .on_hover_text(
                    "Keep these runs to compare with: after a change they are drawn faded and \
                     Table 2 shows each value's change (Δ and %)",
                )
                .on_disabled_hover_text("Wait for the runs to finish");
            widgets.add(ui, "pin_reference", b.rect);
            if b.clicked() {
                actions.push(Action::PinReference);
            }
        }
        if let Some(n) = &compare.notice {
            ui.label(
                RichText::new(drawable(n))
                    .color(colors::error(dark))
                    .small(),
            );
            if ui.small_button("×").on_hover_text("Dismiss").clicked() {
                actions.push(Action::UnpinReference);
            }
        }
        let p = ui
            .toggle_value(presets_open, "Presets")
            .on_hover_text(
                "Built-in scenarios with what they show, your saved presets, import and export",
            );
        widgets.add(ui, "presets_open", p.rect);
        actions.extend(super::lesson_bar::menu(ui, widgets));
        let t = ui.toggle_value(sweep_open, "Tune").on_hover_text(
            "Sweep and tune. Gain map: sweep two gains over a grid, see a metric as a map and \
             the tracking vs chattering trade-off, click a cell to load it. Auto-tune: let a \
             seeded optimiser find the gains",
        );
        widgets.add(ui, "sweep_open", t.rect);
        ui.separator();
        // The export buttons name their format (their tooltips say what each holds).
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
        let g = ui.add_enabled_ui(!session.shot_pending(), |ui| {
            // One line, or the next row: squeezed at a row's end on a phone it stood in a column.
            ui.style_mut().wrap_mode = Some(egui::TextWrapMode::Extend);
            ui.menu_button("PNG", |ui| {
                for (part, label, key) in [
                    (PngPart::Window, "The whole window", "png:window"),
                    (PngPart::Plots, "The plots", "png:plots"),
                    (PngPart::Arm, "The 3D view", "png:arm"),
                ] {
                    let b = ui.button(label);
                    widgets.add(ui, key, b.rect);
                    if b.clicked() {
                        actions.push(Action::Export(ExportFormat::Png(part)));
                        ui.close();
                    }
                }
            })
            .response
            .on_hover_text("A picture (compressed PNG) of the window, the plots or the 3D view")
        });
        widgets.add(ui, "export_png", g.inner.rect);
        // The playback as a video (`recording.rs`): from t = 0 to the end, then a download.
        let v = match recording {
            None => ui.button("Video").on_hover_text(
                "Record the playback from the start to the end as a WebM video (for slides), at the playback speed",
            ),
            Some(p) => ui
                .button(
                    RichText::new(format!("Stop ({:.0} %)", 100.0 * p)).color(colors::error(dark)),
                )
                .on_hover_text("Recording: stop now and download what was recorded"),
        };
        widgets.add(ui, "record", v.rect);
        if v.clicked() {
            actions.push(Action::Record(recording.is_none()));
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
