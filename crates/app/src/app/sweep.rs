//! `TunerApp::apply`'s part for the gain map and the auto-tune: open or close their window,
//! start a map or a tune on the running scenario, cancel, stop, resume; and a link's map.

use super::TunerApp;
use crate::action::Action;
use crate::sweeps::form::SweepForm;
use crate::sweeps::tune::TuneAsk;
use smclab_core::sweep::Sweep;

impl TunerApp {
    pub(super) fn sweep_action(&mut self, a: Action, ctx: &egui::Context, now: f64) {
        match a {
            Action::StartSweep(s) => {
                self.sweep_window.form = SweepForm::of(&s);
                let base = self.runs.scenario.clone();
                if let Err(e) = self.sweeps.start(&s, &base, ctx, now) {
                    self.sweep_window.error = Some(e);
                }
            }
            Action::CancelSweep => self.sweeps.cancel(),
            Action::Tune(TuneAsk::Start(spec)) => {
                let base = self.runs.scenario.clone();
                if let Err(e) = self.sweeps.start_tune(&spec, &base, ctx) {
                    self.sweep_window.tune_error = Some(e);
                }
            }
            Action::Tune(TuneAsk::Stop) => self.sweeps.stop_tune(),
            Action::Tune(TuneAsk::Resume) => self.sweeps.resume_tune(),
            _ => {}
        }
    }

    /// A link's map: the window opens on it and, unless it is the map already shown, it is
    /// computed (from the next frame, when the link's scenario runs).
    pub(super) fn open_map(&mut self, s: Sweep) {
        self.view.show_sweep = true;
        self.sweep_window.form = SweepForm::of(&s);
        if self.sweeps.job.as_ref().map(|j| j.sweep()) != Some(&s) {
            self.sweep_window.pending = Some(s);
        }
    }

    /// After the runs: the workers start when the window is open (before its Run); a link's
    /// map starts once its scenario runs; the map takes what the workers finished and hands
    /// them more.
    pub(super) fn sweep_frame(&mut self, ctx: &egui::Context, now: f64) {
        if self.view.show_sweep {
            self.sweeps.warm(ctx);
        }
        if self.sweep_window.pending.is_some() {
            if self.edit == self.runs.scenario {
                if let Some(s) = self.sweep_window.pending.take() {
                    self.sweep_window.error = None;
                    self.sweep_action(Action::StartSweep(s), ctx, now);
                }
            } else if let Err(errs) = self.edit.validate() {
                // Not silently waiting: the window says what keeps the map from starting.
                if let Some(e) = errs.first() {
                    self.sweep_window.error = Some(format!(
                        "The map starts once the scenario is valid: {}: {}",
                        e.key, e.message
                    ));
                }
            }
        }
        self.sweeps.frame(now);
    }
}
