//! The top bar: title, playback (transport and scrubber, `playback.rs`), the re-simulation
//! progress bar, and the view toggles (gains, metrics, theme, presentation).

use super::View;
use crate::action::Action;
use crate::playback::{self, Playback};
use crate::runs::Runs;
use crate::widgets::Widgets;
use egui::{RichText, Ui};

/// Draws the bar (three rows when `narrow`).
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
    let transport = |ui: &mut Ui, play: &mut Playback, widgets: &mut Widgets| {
        ui.heading(RichText::new("SMC Lab").strong());
        ui.separator();
        play.transport_ui(ui, t_end, step, widgets);
    };
    if narrow {
        ui.horizontal_wrapped(|ui| transport(ui, play, widgets));
        ui.horizontal(|ui| {
            play.scrubber_ui(ui, t_end, true, widgets);
            progress(ui, runs, widgets);
        });
        ui.horizontal_wrapped(|ui| toggles(ui, view, widgets, &mut actions));
    } else {
        ui.horizontal_wrapped(|ui| {
            transport(ui, play, widgets);
            play.scrubber_ui(ui, t_end, false, widgets);
            progress(ui, runs, widgets);
            ui.separator();
            toggles(ui, view, widgets, &mut actions);
        });
    }
    actions
}

/// Always the same size, so the layout never shifts when runs start or finish.
fn progress(ui: &mut Ui, runs: &Runs, widgets: &mut Widgets) {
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
        .add(egui::ProgressBar::new(frac).desired_width(140.0).text(text))
        .on_hover_text(
            "Re-simulation progress: the previous runs stay on screen until the new ones are complete",
        );
    widgets.add(ui, "progress", bar.rect);
}

fn toggles(ui: &mut Ui, view: &mut View, widgets: &mut Widgets, actions: &mut Vec<Action>) {
    ui.toggle_value(&mut view.show_gains, "Gains")
        .on_hover_text("Show / hide the gain panel");
    ui.toggle_value(&mut view.show_metrics, "Metrics");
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
        .on_hover_text("Presentation mode: larger text for projectors");
    widgets.add(ui, "presentation", pres.rect);
    if pres.changed() {
        actions.push(Action::SetPresentation(presentation));
    }
}
