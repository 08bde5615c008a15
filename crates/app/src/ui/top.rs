//! The top bar: title, playback (transport and scrubber, `playback.rs`), the re-simulation
//! progress bar, and the view toggles (gains, metrics, theme, presentation).

use super::View;
use crate::action::Action;
use crate::playback::{self, Playback};
use crate::runs::Runs;
use crate::widgets::Widgets;
use egui::{RichText, Ui};

/// Draws the bar: one row on a wide screen (wrapping only where even the shortest scrubber
/// leaves no room); on a phone (`narrow`) three rows that fit 390 px: title, transport and a
/// "View" menu with the toggles; speed and progress; the scrubber across the width.
pub fn ui(
    ui: &mut Ui,
    view: &mut View,
    play: &mut Playback,
    runs: &Runs,
    narrow: bool,
    widgets: &mut Widgets,
) -> Vec<Action> {
    let mut actions = Vec::new();
    let t_end = runs.scenario.t_end;
    let step = playback::step_size(runs.scenario.dt);
    let title = |ui: &mut Ui, widgets: &mut Widgets| {
        let t = ui.heading(RichText::new("SMC Lab").strong());
        widgets.add(ui, "title", t.rect);
    };
    if narrow {
        ui.horizontal_wrapped(|ui| {
            title(ui, widgets);
            play.transport_ui(ui, t_end, step, false, widgets);
            let m = ui
                .menu_button("View", |ui| toggles(ui, view, widgets, &mut actions))
                .response
                .on_hover_text("Gains, metrics, theme, presentation");
            widgets.add(ui, "view_menu", m.rect);
        });
        ui.horizontal_wrapped(|ui| {
            play.speed_ui(ui, widgets);
            progress(
                ui,
                runs,
                (ui.available_width() - 8.0).clamp(60.0, 140.0),
                widgets,
            );
        });
        ui.horizontal(|ui| {
            let room = ui.available_width();
            play.scrubber_ui(ui, t_end, room, f32::INFINITY, widgets)
        });
    } else {
        // One row: the scrubber takes the room the pieces after it leave (measured in the
        // last frame; egui lays a row out in one pass), so that the row does not wrap.
        let id = egui::Id::unique("top-bar-trailing-width");
        let trailing: f32 = ui.ctx().data(|d| d.get_temp(id)).unwrap_or(TRAILING_GUESS);
        ui.horizontal_wrapped(|ui| {
            title(ui, widgets);
            ui.separator();
            play.transport_ui(ui, t_end, step, true, widgets);
            let room = ui.available_rect_before_wrap().width() - trailing - 8.0;
            play.scrubber_ui(ui, t_end, room, 600.0, widgets);
            let mut rects = vec![progress(ui, runs, 140.0, widgets), ui.separator().rect];
            rects.extend(toggles(ui, view, widgets, &mut actions));
            let gap = ui.spacing().item_spacing.x;
            let w: f32 = rects.iter().map(|r| r.width() + gap).sum::<f32>().ceil();
            if w != trailing {
                // Lay the row out again with the width measured (the first frame, a toggle
                // whose label changed), rather than wait for the next input.
                ui.ctx().data_mut(|d| d.insert_temp(id, w));
                ui.ctx().request_repaint();
            }
        });
    }
    actions
}

/// The width of the progress bar and the view toggles before they were first measured.
const TRAILING_GUESS: f32 = 420.0;

/// Always the same size, so the layout never shifts when runs start or finish. Returns its
/// rectangle.
fn progress(ui: &mut Ui, runs: &Runs, width: f32, widgets: &mut Widgets) -> egui::Rect {
    let (frac, text) = match runs.progress() {
        Some((p, ids)) => {
            let names: Vec<String> = ids.iter().map(|c| c.as_str().to_uppercase()).collect();
            (
                p as f32,
                format!("simulating {} {:.0}%", names.join("+"), p * 100.0),
            )
        }
        None => (1.0, "runs up to date".to_string()),
    };
    let bar = ui
        .add(egui::ProgressBar::new(frac).desired_width(width).text(text))
        .on_hover_text(
            "Re-simulation progress: the previous runs stay on screen until the new ones are complete",
        );
    widgets.add(ui, "progress", bar.rect);
    bar.rect
}

/// The view toggles; returns their rectangles.
fn toggles(
    ui: &mut Ui,
    view: &mut View,
    widgets: &mut Widgets,
    actions: &mut Vec<Action>,
) -> [egui::Rect; 5] {
    let g = ui
        .toggle_value(&mut view.show_gains, "Gains")
        .on_hover_text("Show / hide the gain panel");
    widgets.add(ui, "gains_toggle", g.rect);
    let m = ui
        .toggle_value(&mut view.show_metrics, "Metrics")
        .on_hover_text("Show / hide the metrics table");
    widgets.add(ui, "metrics_toggle", m.rect);

    let theme = ui
        .button(if view.dark { "Light" } else { "Dark" })
        .on_hover_text("Light / dark theme");
    widgets.add(ui, "theme", theme.rect);
    if theme.clicked() {
        actions.push(Action::SetDark(!view.dark));
    }
    let mut presentation = view.presentation;
    let pres = ui
        .toggle_value(&mut presentation, "Present")
        .on_hover_text("Presentation mode for projectors: the plots take most of the screen, with larger text and thicker lines");
    widgets.add(ui, "presentation", pres.rect);
    if pres.changed() {
        actions.push(Action::SetPresentation(presentation));
    }
    let k = ui
        .button("?")
        .on_hover_text("Keys and display: every key, and a colour-blind-safe palette (?)");
    widgets.add(ui, "help_open", k.rect);
    if k.clicked() {
        actions.push(Action::ToggleHelp);
    }
    [g.rect, m.rect, theme.rect, pres.rect, k.rect]
}
