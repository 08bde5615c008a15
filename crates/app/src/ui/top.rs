//! The top bar: title, playback (transport and scrubber, `playback.rs`), the re-simulation
//! progress bar, and the view toggles (gains, metrics, theme, presentation).

use super::View;
use crate::action::Action;
use crate::playback::{self, Playback};
use crate::runs::Runs;
use crate::widgets::Widgets;
use egui::{RichText, Ui};

/// Draws the bar: one wrapping row on a wide screen; on a phone (`narrow`) three rows that fit
/// 390 px: title, transport and a "View" menu with the toggles; speed and progress; the
/// scrubber across the width.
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
        ui.horizontal(|ui| play.scrubber_ui(ui, t_end, true, widgets));
    } else {
        ui.horizontal_wrapped(|ui| {
            title(ui, widgets);
            ui.separator();
            play.transport_ui(ui, t_end, step, true, widgets);
            play.scrubber_ui(ui, t_end, false, widgets);
            progress(ui, runs, 140.0, widgets);
            ui.separator();
            toggles(ui, view, widgets, &mut actions);
        });
    }
    actions
}

/// Always the same size, so the layout never shifts when runs start or finish.
fn progress(ui: &mut Ui, runs: &Runs, width: f32, widgets: &mut Widgets) {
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
}

fn toggles(ui: &mut Ui, view: &mut View, widgets: &mut Widgets, actions: &mut Vec<Action>) {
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
}
