//! How the plots panel stacks its figures in presentation mode, where every figure must be
//! whole on screen: the height of each plot row that makes the figures, their titles and one
//! time axis per column fill the panel ([`fit_height`]; a figure whose x is not time, e.g. the
//! phase portrait, draws its own x axis in every row, counted too), in one column or, where one
//! would leave the plots too flat to read, two ([`arrange`]); and what every figure of a frame
//! draws from ([`Common`]).

use crate::figures::{ticks, FigureCx, FigureId, PlaneCache, Shown, TraceCache};
use crate::present::Present;
use crate::runs::Runs;
use egui::{Id, Ui};

/// The number of columns and the height of each plot row (without its time axis) for
/// `figures` of `joints` rows each in `left` points of height. Two columns take the figures
/// in order, the first `figures.len().div_ceil(2)` in the first (as the plots panel splits them).
pub fn arrange(ui: &Ui, left: f32, figures: &[FigureId], joints: usize) -> (usize, f32) {
    let fit = |part: &[FigureId]| {
        let own_axes = part.iter().filter(|f| !f.figure().time_x()).count();
        fit_height(ui, left, part.len(), joints, own_axes)
    };
    let one = fit(figures);
    let two_fit = ui.available_width() >= 2.0 * COLUMN_MIN;
    if figures.len() >= 3 && one < TWO_COLUMNS_BELOW && two_fit {
        let split = figures.len().div_ceil(2);
        let h = figures.chunks(split).map(fit).fold(f32::INFINITY, f32::min);
        (2, h)
    } else {
        (1, one)
    }
}

/// What every figure of a frame draws from (a [`FigureCx`] without the trace cache).
pub struct Common<'a> {
    pub runs: &'a Runs,
    pub shown: &'a [Shown],
    pub reference: &'a [Shown],
    pub joints: &'a [usize],
    pub t_play: f64,
    pub height: f32,
    pub shared_time_axis: bool,
    /// The time window at the start of the frame (`PlotsPanel::figure` takes the latest).
    pub window: [f64; 2],
    pub touch: bool,
    pub active: Option<(&'static str, usize)>,
    pub log_e: bool,
    pub dark: bool,
}

impl Common<'_> {
    pub fn cx<'b>(
        &'b self,
        time_axis: bool,
        cache: &'b mut TraceCache,
        planes: &'b mut PlaneCache,
    ) -> FigureCx<'b> {
        FigureCx {
            runs: self.runs,
            shown: self.shown,
            reference: self.reference,
            joints: self.joints,
            t_play: self.t_play,
            height: self.height,
            time_axis,
            shared_time_axis: self.shared_time_axis,
            window: self.window,
            touch: self.touch,
            active: self.active,
            log_e: self.log_e,
            link: Id::unique("smclab-plots"),
            dark: self.dark,
            cache,
            planes,
        }
    }
}

/// In presentation mode the figures go into two columns when one column would leave each row
/// less than this many points high, where the panel is at least two [`COLUMN_MIN`] wide.
pub const TWO_COLUMNS_BELOW: f32 = 100.0;
/// The narrowest column of figures (points).
pub const COLUMN_MIN: f32 = 280.0;

/// The least height of a plot row in presentation mode: three labelled y ticks in the larger
/// axis text. Below it (many joints on a small screen) the figures scroll.
pub const FIT_MIN: f32 = 56.0;

/// The height of each row (without its time axis) that makes `figures` figures of `joints`
/// rows each, their titles and the one time axis at the bottom, fill `left` points: what the
/// plots panel draws in presentation mode; `own_axes` of the figures draw an x axis of their
/// own in each of their rows. At least [`FIT_MIN`].
pub fn fit_height(ui: &Ui, left: f32, figures: usize, joints: usize, own_axes: usize) -> f32 {
    let sp = ui.spacing().item_spacing.y;
    let (n, rows) = (
        figures.max(1) as f32,
        (figures.max(1) * joints.max(1)) as f32,
    );
    // A title row (a button, at least the interaction height), the 4-point gap between
    // figures, a "joint k" label per row when there are several joints, each followed by the
    // item spacing; the time axis; a point of slack for rounding.
    let title = ui.spacing().interact_size.y + sp;
    let label = if joints > 1 {
        ui.text_style_height(&egui::TextStyle::Small) + sp
    } else {
        0.0
    };
    let axis = ticks::x_thickness(true, Present::of(ui.ctx()).text);
    let own = (own_axes * joints.max(1)) as f32 * axis;
    let fixed = n * title + (n - 1.0) * 4.0 + rows * (label + sp) + axis + own + 2.0;
    ((left - fixed) / rows).floor().max(FIT_MIN)
}
