//! The view a share link carries, read from the panels and applied to them.

use super::TunerApp;
use crate::view_link::ViewState;

impl TunerApp {
    /// The view a share link carries (`view_link`): the plots' figures, joints, log |e|, focus
    /// and window, the playback time when paused, whether a reference is pinned.
    pub fn view_state(&self) -> ViewState {
        ViewState {
            figures: self.plots.figures.clone(),
            joints: self.plots.joints,
            log_e: self.plots.log_e,
            focus: self.plots.focus,
            zoom: self.plots.zoom,
            t: (!self.playback.playing).then_some(self.playback.t),
            reference: self.compare.is_on(),
            lesson: self.lesson.as_ref().map(|(at, _)| at.clone()),
            // The map on screen (its window open), as the address bar and links carry it.
            sweep: self
                .sweeps
                .job
                .as_ref()
                .filter(|_| self.view.show_sweep)
                .map(|j| j.sweep().clone()),
        }
    }

    /// Shows a link's view (decoded and checked by `view_link`); without a time it plays.
    pub(super) fn apply_view(&mut self, v: ViewState) {
        (self.plots.figures, self.plots.joints) = (v.figures, v.joints);
        (self.plots.log_e, self.plots.focus, self.plots.zoom) = (v.log_e, v.focus, v.zoom);
        match v.t {
            Some(t) => self.playback.seek(t, self.edit.t_end),
            None => self.playback.playing = true,
        }
        if v.reference != self.compare.is_on() {
            if v.reference {
                self.compare.pin_when_ready = true;
            } else {
                self.compare.unpin();
            }
        }
        // The lesson bar stands where the link says (a link without lesson keys closes it).
        self.lesson = v.lesson.and_then(|at| at.lesson().map(|l| (at, l)));
        // A link's map opens the window on it and computes it (unless it is the one shown).
        if let Some(s) = v.sweep {
            self.open_map(s);
        }
    }
}
