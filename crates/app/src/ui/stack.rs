//! How the plots panel stacks its figures in presentation mode, where every figure must be
//! whole on screen: the height of each plot row that makes the figures, their titles and one
//! time axis per column fill the panel ([`fit_height`]; a figure whose x is not time, e.g. the
//! phase portrait, draws its own x axis in every row, counted too), in one column or, where one
//! would leave the plots too flat to read, with several joints side by side or in two columns
//! ([`arrange`]); and what every figure of a frame draws from ([`Common`]).

use crate::figures::{ticks, FigureCx, FigureId, PlaneCache, Shown, TraceCache};
use crate::present::Present;
use crate::runs::Runs;
use egui::{Id, Ui};

/// How the figures are laid out in presentation mode.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Arrangement {
    /// Columns of figures (1 or 2).
    pub columns: usize,
    /// The height of each plot row, without its time axis (points).
    pub height: f32,
    /// Several joints side by side, one column each under a "joint k" header, each figure one
    /// row high (instead of one row per joint): where stacking every joint's row would leave
    /// the plots too flat.
    pub joints_across: bool,
}

/// The arrangement of `figures` of `joints` joints each in `left` points of height: one
/// column of figures; else, for several joints, the joints side by side; else two columns of
/// figures (the first `figures.len().div_ceil(2)` in the first, as the plots panel splits
/// them); whichever first leaves rows at least [`TWO_COLUMNS_BELOW`] high (else the one with
/// the highest rows).
pub fn arrange(ui: &Ui, left: f32, figures: &[FigureId], joints: usize) -> Arrangement {
    let width = ui.available_width();
    let fit = |part: &[FigureId], joints: usize, left: f32| {
        let own_axes = part.iter().filter(|f| !f.figure().time_x()).count();
        fit_height(ui, left, part.len(), joints, own_axes)
    };
    let mut options = vec![Arrangement {
        columns: 1,
        height: fit(figures, joints, left),
        joints_across: false,
    }];
    if joints > 1 && width >= joints as f32 * JOINT_COLUMN_MIN {
        // One "joint k" header above the figures, each figure one row of plots.
        let header = ui.text_style_height(&egui::TextStyle::Body) + ui.spacing().item_spacing.y;
        options.push(Arrangement {
            columns: 1,
            height: fit(figures, 1, left - header),
            joints_across: true,
        });
    }
    if figures.len() >= 3 && width >= 2.0 * COLUMN_MIN {
        let split = figures.len().div_ceil(2);
        let h = figures
            .chunks(split)
            .map(|part| fit(part, joints, left))
            .fold(f32::INFINITY, f32::min);
        options.push(Arrangement {
            columns: 2,
            height: h,
            joints_across: false,
        });
    }
    let high_enough = options.iter().find(|a| a.height >= TWO_COLUMNS_BELOW);
    let highest = options.iter().max_by(|a, b| a.height.total_cmp(&b.height));
    let mut best = *high_enough.or(highest).unwrap_or(&options[0]);
    best.height = best.height.max(FIT_MIN);
    best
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
    pub joints_across: bool,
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
            joints_across: self.joints_across,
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
/// The narrowest column of one joint's plots when the joints are side by side (points).
pub const JOINT_COLUMN_MIN: f32 = 170.0;

/// The least height of a plot row in presentation mode: three labelled y ticks in the larger
/// axis text. Below it (many joints on a small screen) the figures scroll.
pub const FIT_MIN: f32 = 56.0;

/// The height of each row (without its time axis) that makes `figures` figures of `joints`
/// rows each, their titles and the one time axis at the bottom, fill `left` points: what the
/// plots panel draws in presentation mode; `own_axes` of the figures draw an x axis of their
/// own in each of their rows. Below [`FIT_MIN`] when they do not fit (the panel then draws
/// [`FIT_MIN`] and scrolls).
pub fn fit_height(ui: &Ui, left: f32, figures: usize, joints: usize, own_axes: usize) -> f32 {
    let sp = ui.spacing().item_spacing.y;
    let (n, rows) = (
        figures.max(1) as f32,
        (figures.max(1) * joints.max(1)) as f32,
    );
    // A title row (a button, at least the interaction height), the 4-point gap between
    // figures, a "joint k" label per row when there are several joints, each followed by the
    // item spacing; the time axis; a point of slack for rounding.
    let gap = 4.0 + sp;
    let title = ui.spacing().interact_size.y + sp;
    let label = if joints > 1 {
        ui.text_style_height(&egui::TextStyle::Small) + sp
    } else {
        0.0
    };
    let axis = ticks::x_thickness(true, Present::of(ui.ctx()).text);
    let own = (own_axes * joints.max(1)) as f32 * axis;
    let fixed = n * title + (n - 1.0) * gap + rows * (label + sp) + axis + own + 2.0;
    ((left - fixed) / rows).floor()
}
