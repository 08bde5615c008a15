//! The figures: one file each, listed in [`FigureId`]. A figure draws itself into a panel from
//! the runs on screen ([`FigureCx`]) and reports its rectangle and a time the user clicked on
//! ([`FigureOut`]); nothing in the trait assumes time on the x axis. The paper's Figs. 2–6 are
//! time series and share one implementation (`time_series.rs`: the linked time axis,
//! min/max decimation, the playback line, click to seek); each of their files only says what
//! it plots.
//!
//! A new figure: its own file here, a variant of [`FigureId`] and its arm in
//! [`FigureId::figure`].

mod error;
mod error_rate;
mod surface;
mod theta;
pub mod time_series;
mod torque;

use crate::runs::Runs;
use smclab_core::{ControllerId, Run};
use std::sync::Arc;
pub use time_series::TraceCache;

/// One figure.
pub trait Figure: Sync {
    /// Its name in the test hook (`plot:<key>`).
    fn key(&self) -> &'static str;
    /// Heading above it and the tooltip of its toggle.
    fn title(&self) -> &'static str;
    /// Label of its toggle.
    fn short(&self) -> &'static str;
    /// Draws it, `cx.height` points tall.
    fn show(&self, ui: &mut egui::Ui, cx: &mut FigureCx<'_>) -> FigureOut;
}

/// The figures, in the order they are stacked on screen.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum FigureId {
    Theta,
    E,
    De,
    Tau,
    S,
}

impl FigureId {
    pub const ALL: [FigureId; 5] = [
        FigureId::Theta,
        FigureId::E,
        FigureId::De,
        FigureId::Tau,
        FigureId::S,
    ];

    pub fn figure(self) -> &'static dyn Figure {
        match self {
            FigureId::Theta => &theta::FIGURE,
            FigureId::E => &error::FIGURE,
            FigureId::De => &error_rate::FIGURE,
            FigureId::Tau => &torque::FIGURE,
            FigureId::S => &surface::FIGURE,
        }
    }
}

/// A controller's run on screen: the id, the run and its version (which tells a replaced run
/// from its predecessor even if the allocator hands out the same address).
pub type Shown = (ControllerId, Arc<Run>, u64);

/// What a figure draws from.
pub struct FigureCx<'a> {
    pub runs: &'a Runs,
    /// The runs on screen, in the scenario's controller order.
    pub shown: &'a [Shown],
    /// The joints selected (0-based, at least one).
    pub joints: &'a [usize],
    /// The playback time (s).
    pub t_play: f64,
    pub height: f32,
    /// The log-|e| option of the plot controls.
    pub log_e: bool,
    /// Figures with a time axis link it (pan and zoom together) under this id.
    pub link: egui::Id,
    pub dark: bool,
    /// Decimated traces of earlier frames.
    pub cache: &'a mut TraceCache,
}

/// What a figure reports.
pub struct FigureOut {
    pub rect: egui::Rect,
    /// The playback time the user clicked on.
    pub seek: Option<f64>,
}

/// The runs of `runs` that are on screen.
pub fn shown(runs: &Runs) -> Vec<Shown> {
    runs.scenario
        .controllers
        .iter()
        .filter_map(|&c| {
            let s = runs.slot(c);
            s.run.clone().map(|r| (c, r, s.version))
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn figures_have_distinct_keys() {
        let mut keys: Vec<&str> = FigureId::ALL.iter().map(|f| f.figure().key()).collect();
        keys.sort_unstable();
        keys.dedup();
        assert_eq!(keys.len(), FigureId::ALL.len());
    }
}
