//! The section under the arm view (and at the end of the phone's column): one of Table 2, the
//! paper's conditions (`theory.rs`) and the controllers' equations (`equations.rs`), chosen by
//! tabs. Widget names: `side_tab:<tab>`, and each section's own.

use super::theory::TheoryPanel;
use super::SideTab;
use crate::action::Action;
use crate::reference::Compare;
use crate::runs::Runs;
use crate::widgets::Widgets;
use egui::Ui;
use smclab_core::{Scenario, NJ};

/// What the section draws from, for one frame.
pub struct Side<'a> {
    pub runs: &'a Runs,
    pub compare: &'a Compare,
    pub edit: &'a Scenario,
    /// The joints selected in the plots.
    pub joints: [bool; NJ],
    /// Playback time (s).
    pub t: f64,
    pub theory: &'a mut TheoryPanel,
    pub widgets: &'a mut Widgets,
}

/// Draws the tabs and the chosen section. `rows_height`: the height Table 2's rows scroll in
/// (`f32::INFINITY`: what is left); `own_scroll`: the theory and equations sections scroll by
/// themselves (a side column), else the page does (a phone).
pub fn ui(
    ui: &mut Ui,
    tab: &mut SideTab,
    s: Side<'_>,
    rows_height: f32,
    own_scroll: bool,
) -> Vec<Action> {
    ui.horizontal(|ui| {
        for (t, label, key, tip) in [
            (
                SideTab::Table2,
                "Table 2",
                "table2",
                "The paper's Table 2: E_j of every run",
            ),
            (
                SideTab::Theory,
                "Theory",
                "theory",
                "Reaching, sliding, convergence, eq. 15 and eq. 23, live",
            ),
            (
                SideTab::Equations,
                "Equations",
                "equations",
                "Each controller's equations, its gains and its values at the playback time",
            ),
        ] {
            let r = ui.selectable_value(tab, t, label).on_hover_text(tip);
            s.widgets.add(ui, &format!("side_tab:{key}"), r.rect);
        }
    });
    let mut actions = Vec::new();
    let mut section = |ui: &mut Ui| match tab {
        SideTab::Table2 => table(ui, s.runs, s.compare, rows_height, s.widgets),
        SideTab::Theory => actions.extend(s.theory.ui(ui, s.runs, s.edit, &s.joints, s.widgets)),
        SideTab::Equations => actions.extend(super::equations::ui(
            ui, s.runs, s.edit, &s.joints, s.t, s.widgets,
        )),
    };
    if own_scroll && *tab != SideTab::Table2 {
        egui::ScrollArea::vertical()
            .id_salt("side-section")
            .show(ui, section);
    } else {
        section(ui);
    }
    actions
}

/// The metrics table, its whole size recorded as `metrics_table` (the scroll area around it is
/// `metrics`: a table wider than that is cut or scrolls).
fn table(ui: &mut Ui, runs: &Runs, compare: &Compare, rows_height: f32, widgets: &mut Widgets) {
    let r = ui
        .scope(|ui| super::metrics::show(ui, runs, compare, rows_height, widgets))
        .response
        .rect;
    widgets.add(ui, "metrics_table", r);
}
