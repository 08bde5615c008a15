//! The plots panel: which figures and joints are shown, then the figures stacked (see
//! `figures/`). Returns a time the user clicked on.

use crate::action::Action;
use crate::figures::{self, FigureCx, FigureId, Shown, TraceCache};
use crate::runs::Runs;
use crate::widgets::Widgets;
use egui::{Id, Ui};
use std::sync::{Arc, Mutex};

/// What the plots show.
#[derive(Clone, Debug)]
pub struct PlotsPanel {
    /// The figures shown, in [`FigureId::ALL`] order.
    pub figures: Vec<FigureId>,
    pub joints: [bool; 3],
    /// Fig. 3 as log10 |e|.
    pub log_e: bool,
}

impl Default for PlotsPanel {
    fn default() -> Self {
        PlotsPanel {
            figures: FigureId::ALL.to_vec(),
            joints: [true, false, false],
            log_e: false,
        }
    }
}

impl PlotsPanel {
    fn controls(&mut self, ui: &mut Ui) {
        ui.horizontal_wrapped(|ui| {
            ui.label("Plots:");
            for id in FigureId::ALL {
                let f = id.figure();
                let mut on = self.figures.contains(&id);
                if ui
                    .toggle_value(&mut on, f.short())
                    .on_hover_text(f.title())
                    .changed()
                {
                    self.figures.retain(|x| *x != id);
                    if on {
                        self.figures.push(id);
                        self.figures.sort();
                    }
                }
            }
            ui.separator();
            ui.label("Joints:");
            for j in 0..3 {
                let mut on = self.joints[j];
                if ui.toggle_value(&mut on, format!("{}", j + 1)).changed()
                    && (on || self.joints.iter().filter(|x| **x).count() > 1)
                {
                    self.joints[j] = on;
                }
            }
            ui.separator();
            ui.checkbox(&mut self.log_e, "log |e|")
                .on_hover_text("Fig. 3 on a log scale, so that 1e-7 rad is visible");
        });
    }

    /// Controls and figures in `total_height` points. `reference`: the runs pinned as a
    /// reference (`reference.rs`), for the figures to draw faded (not drawn yet).
    pub fn ui(
        &mut self,
        ui: &mut Ui,
        runs: &Runs,
        reference: &[Shown],
        t_play: f64,
        total_height: f32,
        widgets: &mut Widgets,
    ) -> Vec<Action> {
        let _ = reference;
        self.controls(ui);
        let n = self.figures.len().max(1) as f32;
        let height = ((total_height - 34.0) / n - 24.0).max(110.0);
        let mut actions = Vec::new();
        egui::ScrollArea::vertical()
            .id_salt("plots")
            .show(ui, |ui| {
                let cache: Arc<Mutex<TraceCache>> = ui.ctx().memory_mut(|m| {
                    m.data
                        .get_temp_mut_or_default::<Arc<Mutex<TraceCache>>>(Id::unique(
                            "smclab-trace-cache",
                        ))
                        .clone()
                });
                let Ok(mut cache) = cache.lock() else {
                    return;
                };
                let shown = figures::shown(runs);
                let joints: Vec<usize> = (0..3).filter(|&j| self.joints[j]).collect();
                let mut cx = FigureCx {
                    runs,
                    shown: &shown,
                    joints: &joints,
                    t_play,
                    height,
                    log_e: self.log_e,
                    link: Id::unique("smclab-plots"),
                    dark: ui.visuals().dark_mode,
                    cache: &mut cache,
                };
                for id in &self.figures {
                    let f = id.figure();
                    let out = f.show(ui, &mut cx);
                    widgets.add(ui, &format!("plot:{}", f.key()), out.rect);
                    if let Some(t) = out.seek {
                        actions.push(Action::Seek(t));
                    }
                }
                if shown.is_empty() {
                    ui.weak("Computing the first runs…");
                }
            });
        actions
    }
}
