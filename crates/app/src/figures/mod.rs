//! The figures: one file each, listed in [`FigureId`]. A figure draws itself into a panel from
//! the runs on screen ([`FigureCx`]) and reports its rectangle and a time the user clicked on
//! ([`FigureOut`]); nothing in the trait assumes time on the x axis. The paper's Figs. 2–6 are
//! time series and share one implementation (`time_series.rs`: one row per joint on the
//! panel's time window, min/max decimation, robust y limits (`limits.rs`), readable ticks
//! (`ticks.rs`), reference runs faded, the playback line, click to seek); each of their files
//! only says what it plots. The figures that plot two quantities against each other (the phase
//! portrait `phase.rs`, FTSMC's (s, v) plane `sv.rs`) share `plane.rs`: trajectories decimated
//! in screen units (`polyline.rs`), the reaching and sliding phases in two shades, the manifold
//! s = 0 from the running gains, the playback time as a dot. [`FigureId::PAPER`] are the
//! paper's five, the default view; [`FigureId::ALL`] every figure.
//!
//! A new figure: its own file here, a variant of [`FigureId`] and its arm in
//! [`FigureId::figure`].

mod error;
mod error_rate;
pub mod limits;
pub mod log_ticks;
pub mod marks;
mod phase;
pub mod plane;
pub mod slope;
mod surface;
mod sv;
mod theta;
pub mod ticks;
pub mod tile_ticks;
pub mod time_series;
mod torque;

use crate::runs::Runs;
pub use plane::PlaneCache;
use smclab_core::{ControllerId, Run};
use std::collections::BTreeMap;
use std::sync::Arc;
pub use time_series::TraceCache;

/// One figure.
pub trait Figure: Sync {
    /// Its name in the test hook (`plot:<key>`).
    fn key(&self) -> &'static str;
    /// Heading above it (the panel draws it) and the tooltip of its toggle.
    fn title(&self) -> &'static str;
    /// Label of its toggle.
    fn short(&self) -> &'static str;
    /// More about it, for the tooltips of its title and toggle.
    fn about(&self) -> Option<&'static str> {
        None
    }
    /// Its x axis is the panel's time window (the time series): in presentation mode it shares
    /// the column's one time axis. A figure with another x draws its own axis in every row.
    fn time_x(&self) -> bool {
        true
    }
    /// Draws it, each of its rows `cx.height` points tall.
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
    Phase,
    Sv,
}

impl FigureId {
    /// Every figure, in the order they are stacked (and of the keys 1–7 that focus them).
    pub const ALL: [FigureId; 7] = [
        FigureId::Theta,
        FigureId::E,
        FigureId::De,
        FigureId::Tau,
        FigureId::S,
        FigureId::Phase,
        FigureId::Sv,
    ];

    /// The paper's Figs. 2–6: the figures a freshly opened tuner shows.
    pub const PAPER: [FigureId; 5] = [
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
            FigureId::Phase => &phase::FIGURE,
            FigureId::Sv => &sv::FIGURE,
        }
    }
}

/// A controller's run on screen: the id, the run and its version (which tells a replaced run
/// from its predecessor even if the allocator hands out the same address).
pub type Shown = (ControllerId, Arc<Run>, u64);

/// What a figure draws from.
pub struct FigureCx<'a> {
    pub runs: &'a Runs,
    /// The runs on screen, in the scenario's controller order (hidden controllers left out).
    pub shown: &'a [Shown],
    /// Runs pinned as a reference, drawn faded beneath the current ones.
    pub reference: &'a [Shown],
    /// The joints selected (0-based, at least one).
    pub joints: &'a [usize],
    /// The playback time (s).
    pub t_play: f64,
    /// Height of one row (one joint) of a figure, axes included; with `shared_time_axis`, of
    /// a row without the time axis (the row with it is taller by the axis).
    pub height: f32,
    /// This figure's last row draws the time axis (tick labels and "t (s)").
    pub time_axis: bool,
    /// The stacked figures share the bottom one's time axis: rows without it draw no x labels
    /// (presentation mode, where every figure must fit the screen).
    pub shared_time_axis: bool,
    /// The joints side by side, one column each (the panel draws their "joint k" header):
    /// each figure is one row of plots (presentation mode with several joints).
    pub joints_across: bool,
    /// The visible time window [t0, t1] (s), the same for every figure.
    pub window: [f64; 2],
    /// The last input came from a touch screen: one finger pans only the active plot.
    pub touch: bool,
    /// The plot (figure key, joint) tapped to activate it for touch gestures.
    pub active: Option<(&'static str, usize)>,
    /// The log-|e| option of the plot controls.
    pub log_e: bool,
    /// Figures with a time axis link their hover cursor under this id.
    pub link: egui::Id,
    pub dark: bool,
    /// Decimated traces of earlier frames.
    pub cache: &'a mut TraceCache,
    /// Decimated trajectories and limits of the plane figures of earlier frames.
    pub planes: &'a mut PlaneCache,
}

/// What a figure reports.
pub struct FigureOut {
    /// The union of its rows' plot rectangles.
    pub rect: egui::Rect,
    pub rows: Vec<RowOut>,
    /// The playback time the user clicked on.
    pub seek: Option<f64>,
    /// The time window after the user panned or zoomed this frame.
    pub window: Option<[f64; 2]>,
    /// The user double-clicked (double-tapped): back to the whole run.
    pub reset: bool,
    /// With touch, the joint row tapped while not active: activate it.
    pub activate: Option<usize>,
}

/// One row of a figure as drawn.
pub struct RowOut {
    pub joint: usize,
    /// The plot rectangle (axes excluded).
    pub rect: egui::Rect,
    /// [x0, x1, y0, y1] in plot units.
    pub bounds: [f64; 4],
    /// What it drew, bottom to top: controller ids, `reference:<id>` for faded runs.
    pub traces: Vec<String>,
    /// Values beyond the y range, marked at its edge (a clipped spike); a plane figure's beyond
    /// its x or y range.
    pub clipped: Vec<f64>,
    /// A few points of each other curve drawn, by name: a plane figure's manifold
    /// (`manifold:<controller>`, every 32nd point of the curve and its last) and playback dots
    /// (`dot:<controller>`).
    pub curves: BTreeMap<String, Vec<[f64; 2]>>,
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

/// Draws `row` for each joint side by side, one column each (presentation mode with several
/// joints: the plots panel draws their "joint k" header once above the figures).
pub fn across(ui: &mut egui::Ui, joints: &[usize], mut row: impl FnMut(&mut egui::Ui, usize)) {
    ui.columns(joints.len(), |cols| {
        for (ui, &j) in cols.iter_mut().zip(joints) {
            row(ui, j);
        }
    });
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

    #[test]
    fn the_paper_figures_come_first_and_all_holds_every_figure() {
        assert_eq!(FigureId::ALL[..5], FigureId::PAPER);
        let mut sorted = FigureId::ALL;
        sorted.sort();
        assert_eq!(sorted, FigureId::ALL, "ALL is in the order of the enum");
        assert!(FigureId::PAPER.iter().all(|f| f.figure().time_x()));
        assert!(!FigureId::Phase.figure().time_x() && !FigureId::Sv.figure().time_x());
    }

    #[test]
    fn the_plane_titles_state_the_sliding_criterion() {
        let tol = smclab_core::theory::DEFAULT_SLIDING_TOL.to_string();
        for f in [FigureId::Phase, FigureId::Sv] {
            let about = f.figure().about().unwrap_or_default();
            assert!(about.contains(&format!("|s| ≤ {tol}")), "{about}");
        }
        assert!(FigureId::Sv.figure().title().contains("FTSMC"));
    }
}
