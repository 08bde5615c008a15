//! The "Presets and files" window: the user's presets (save the running scenario under a name,
//! load, rename, export, delete), export all / import, and the built-in presets with what they
//! show. Widgets are listed in the hook only while visible in the window's scroll area.

use crate::action::{Action, ExportFormat, Why};
use crate::fonts;
use crate::format::drawable;
use crate::platform;
use crate::runs::Runs;
use crate::session::Session;
use crate::ui::gains::base_of;
use crate::widgets::Widgets;
use egui::{RichText, Ui};
use smclab_core::presets;

/// What a row of the user's presets asks for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Row {
    Load,
    Rename,
    Export,
    Delete,
    RenameOk,
    RenameCancel,
}

impl Row {
    /// The buttons of a row, with their hook names (`saved:<i>:<name>`).
    const BUTTONS: [(Row, &'static str, &'static str); 4] = [
        (Row::Load, "load", "Load"),
        (Row::Rename, "rename", "Rename"),
        (Row::Export, "export", "Export"),
        (Row::Delete, "delete", "Delete"),
    ];
}

#[derive(Default)]
pub struct PresetsWindow {
    pub open: bool,
    /// The preset being renamed and the text typed.
    renaming: Option<(usize, String)>,
    new_name: String,
    /// The "Import from path" field (native).
    import_path: String,
}

impl PresetsWindow {
    /// A preset was saved under the name typed: the field is cleared.
    pub fn saved(&mut self) {
        self.new_name.clear();
    }

    /// Draws the window when open.
    pub fn ui(
        &mut self,
        ctx: &egui::Context,
        session: &Session,
        runs: &Runs,
        widgets: &mut Widgets,
    ) -> Vec<Action> {
        let mut actions = Vec::new();
        if !self.open {
            return actions;
        }
        let mut open = true;
        // At the right, over the arm and the metrics rather than the plots; on a phone the
        // width of the screen. Constrained to the screen, so that no edge is cut off.
        let screen = ctx.content_rect();
        let width = (screen.width() - 24.0).min(400.0);
        let r = egui::Window::new("Presets and files")
            .open(&mut open)
            .default_width(width)
            .default_height((screen.height() - 140.0).max(240.0))
            .default_pos([(screen.right() - width - 28.0).max(4.0), 90.0])
            .constrain(true)
            .vscroll(true)
            .show(ctx, |ui| {
                self.contents(ui, session, runs, widgets, &mut actions)
            });
        if let Some(r) = r {
            widgets.add_zoomed(ctx.zoom_factor(), "presets_window", r.response.rect);
        }
        if !open {
            self.open = false;
        }
        actions
    }

    fn contents(
        &mut self,
        ui: &mut Ui,
        session: &Session,
        runs: &Runs,
        widgets: &mut Widgets,
        actions: &mut Vec<Action>,
    ) {
        ui.heading("Your presets");
        ui.weak(format!("Saved in {}.", session.storage()));
        ui.horizontal(|ui| {
            let t = ui.add(
                egui::TextEdit::singleline(&mut self.new_name)
                    .hint_text("name")
                    .desired_width(180.0),
            );
            widgets.add_visible(ui, "save_name", t.rect);
            let b = ui
                .button("Save current scenario")
                .on_hover_text("Saves the running scenario under this name");
            widgets.add_visible(ui, "save_preset", b.rect);
            if b.clicked()
                || (t.lost_focus()
                    && ui.input(|i| i.key_pressed(egui::Key::Enter))
                    && !self.new_name.trim().is_empty())
            {
                actions.push(Action::SavePreset {
                    name: self.new_name.clone(),
                });
            }
        });
        let mut chosen: Option<(usize, Row)> = None;
        let presets = session.presets();
        // Only the rows in view are laid out: thousands of presets cost nothing per frame.
        let row_h = ui.spacing().interact_size.y + ui.spacing().item_spacing.y;
        egui::ScrollArea::vertical()
            .id_salt("user_presets")
            .max_height(row_h * 8.0)
            .auto_shrink([false, true])
            .show_rows(ui, row_h, presets.len(), |ui, rows| {
                for i in rows {
                    let Some(p) = presets.get(i) else {
                        continue;
                    };
                    ui.horizontal(|ui| {
                        if let Some((j, text)) = &mut self.renaming {
                            if *j == i {
                                let t =
                                    ui.add(egui::TextEdit::singleline(text).desired_width(160.0));
                                widgets.add_visible(ui, &format!("saved:{i}:name"), t.rect);
                                let ok = ui.button("OK");
                                widgets.add_visible(ui, &format!("saved:{i}:ok"), ok.rect);
                                if ok.clicked()
                                    || (t.lost_focus()
                                        && ui.input(|i| i.key_pressed(egui::Key::Enter)))
                                {
                                    chosen = Some((i, Row::RenameOk));
                                }
                                if ui.button("Cancel").clicked() {
                                    chosen = Some((i, Row::RenameCancel));
                                }
                                return;
                            }
                        }
                        let l = ui.label(RichText::new(drawable(&p.name)).strong());
                        let diff = p.scenario.diff(&base_of(&p.scenario)).len();
                        let base = presets::get(&p.scenario.preset)
                            .map_or(p.scenario.preset.clone(), |b| b.title.clone());
                        l.on_hover_text(format!(
                            "{} with {diff} value(s) changed",
                            drawable(&base)
                        ));
                        for (row, what, label) in Row::BUTTONS {
                            let b = ui.small_button(label);
                            widgets.add_visible(ui, &format!("saved:{i}:{what}"), b.rect);
                            if b.clicked() {
                                chosen = Some((i, row));
                            }
                        }
                    });
                }
            });
        if let Some((i, row)) = chosen {
            match row {
                Row::Load => actions.push(Action::LoadSaved(i)),
                Row::Rename => {
                    self.renaming = presets.get(i).map(|p| (i, p.name.clone()));
                }
                Row::RenameOk => {
                    if let Some((_, name)) = self.renaming.take() {
                        actions.push(Action::RenamePreset { index: i, name });
                    }
                }
                Row::RenameCancel => self.renaming = None,
                Row::Export => actions.push(Action::Export(ExportFormat::Presets(Some(i)))),
                Row::Delete => {
                    self.renaming = None;
                    actions.push(Action::DeletePreset(i));
                }
            }
        }
        ui.horizontal(|ui| {
            let b = ui.add_enabled(!presets.is_empty(), egui::Button::new("Export all"));
            widgets.add_visible(ui, "export_presets", b.rect);
            if b.clicked() {
                actions.push(Action::Export(ExportFormat::Presets(None)));
            }
            let i = ui.button("Import…");
            widgets.add_visible(ui, "import_presets", i.rect);
            if i.clicked() {
                actions.push(Action::PickFile);
            }
        });
        ui.weak("Import reads a scenario JSON (applied now) or an exported presets file (added to your presets). You can also drop a file on the window.");
        if !platform::IS_WEB {
            ui.horizontal(|ui| {
                ui.label("Import from path:");
                ui.add(egui::TextEdit::singleline(&mut self.import_path).desired_width(220.0));
                if ui.button("Import").clicked() {
                    let path = self.import_path.trim().to_string();
                    let text = platform::read_file(&path);
                    actions.push(Action::Import { name: path, text });
                }
            });
        }
        ui.separator();
        ui.heading("Built-in presets");
        ui.weak("Each shows one effect of the paper's laws. Choosing one replaces the running scenario; the browser's Back button returns to the one before.");
        for p in presets::all() {
            let current = runs.scenario.preset == p.name;
            // Titles and descriptions in the math font: M̂ and θ̇ keep their hat and dot.
            let title = RichText::new(&p.title).family(fonts::math()).strong();
            let b = ui.selectable_label(current, title);
            widgets.add_visible(ui, &format!("preset:{}", p.name), b.rect);
            if b.clicked() {
                actions.push(Action::Load {
                    scenario: p.scenario(),
                    why: Why::Preset,
                });
                // A choice made: the window gets out of the way of the plots.
                self.open = false;
            }
            ui.label(RichText::new(&p.description).family(fonts::math()));
            ui.add_space(4.0);
        }
    }
}
